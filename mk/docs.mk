# Documentation (docs/lighting.md, the API reference).
#   make docs        renders every docs/scenes/*.scene with host_sim and
#                    converts it to docs/images/NAME.png (netpbm's pnmtopng;
#                    the PNGs are committed so that the Markdown shows them),
#                    then builds the HTML API reference from the public
#                    headers into build/docs/html with Doxygen (docs/Doxyfile:
#                    any warning, an undocumented public symbol included,
#                    fails).
#   make docs-images / make docs-api   either half alone
# Every image is re-rendered on each run (a few ms each); pnmtopng's output
# depends on the pixels only, so unchanged pixels give unchanged files.

DOC_SCENES := $(wildcard docs/scenes/*.scene)

.PHONY: docs docs-images docs-api
docs: docs-images docs-api

docs-images: $(BUILD)/host_sim
	@mkdir -p $(BUILD)/docs/ppm docs/images
	@set -e; for s in $(DOC_SCENES); do \
	    n=$$(basename $$s .scene); \
	    echo "render $$s -> docs/images/$$n.png"; \
	    $(BUILD)/host_sim render $$s -o $(BUILD)/docs/ppm/$$n.ppm; \
	    pnmtopng -compression 9 $(BUILD)/docs/ppm/$$n.ppm > $(BUILD)/docs/ppm/$$n.png; \
	    mv $(BUILD)/docs/ppm/$$n.png docs/images/$$n.png; \
	done

docs-api:
	@mkdir -p $(BUILD)/docs
	rm -rf $(BUILD)/docs/html
	doxygen docs/Doxyfile
	@echo "API reference: $(BUILD)/docs/html/index.html"
