# Figures quoted in README.md and docs/ (instruction counts, sizes, stack
# depths) against their measurements (tools/figures/, figures.list says
# which figure sits where). All of them are deterministic: QEMU's exact
# instruction counts, the cross toolchain's sizes, GCC's call graph.
#   make stack          worst-case stack depth of each public function per core
#   make figures        measure, then rewrite the quoted figures and docs/bench.md
#   make check-figures  measure, then fail on any quoted figure that differs
#                       (tests/system/test_figures.sh, in `make test`)
ifeq ($(MCU),)
.PHONY: stack figures check-figures figures-measure
stack:
	@sh tools/mcu/stack.sh $(BUILD) > $(BUILD)/stack.log 2>&1 || { cat $(BUILD)/stack.log; exit 1; }
	@cat $(BUILD)/stack.log

figures-measure: size stack bench-measure

figures: figures-measure
	sh tools/figures/figures.sh $(BUILD) write

check-figures: figures-measure
	sh tools/figures/figures.sh $(BUILD) check
tests/system/test_figures.sh: figures-measure $(BUILD)/test_accuracy

# not in sanitized runs (make sanitize): the figures come from cross builds
# and QEMU, which a host sanitizer does not reach
ifeq ($(findstring -fsanitize,$(CFLAGS)),)
TESTS += tests/system/test_figures.sh
endif
endif
