# Configuration variants: every option of include/fixlight/fxl_config.h
# (read from the header at run time, so new options are picked up) built
# with -Wundef -Werror into build/variant-*/ and tested (unit, eval
# contract, accuracy). Report: build/variants.md. See tools/variants.sh.
.PHONY: variants
variants:
	sh tools/variants.sh
