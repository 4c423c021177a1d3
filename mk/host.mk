# host_sim: the scene parser and `host_sim eval` (built by the top Makefile
# from host_sim/*/*.c). Contract test: tests/cli/test_eval.sh with tests/data/eval/.
ifeq ($(filter tests/cli/test_eval.sh,$(TESTS)),)
TESTS += tests/cli/test_eval.sh
endif
