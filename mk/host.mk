# host_sim: the scene parser and `host_sim eval` (built by the top Makefile
# from host_sim/*.c). Contract test: tests/test_eval.sh with tests/eval/.
ifeq ($(filter tests/test_eval.sh,$(TESTS)),)
TESTS += tests/test_eval.sh
endif
