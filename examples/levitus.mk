# SPDX-License-Identifier: MIT
# The preprocessing rules shared by the Levitus examples (included by their Makefiles, which set
# REGION and DEPTH first): temperature and salinity packs, depth-identification texture, ETOPO5
# DEM, statistics, the Natural Earth 10m proxy and the manifest. Every target is written last by
# its tool, atomically, so make -j is safe and an interrupted run is redone.
BIN ?= $(HERE)/../../build/tools
RBIN ?= $(HERE)/../../build/renderer
DATA ?= /usr/share/ferret-vis/data
LAND ?= /usr/local/share/oceancast/world-atlas/land-10m.json
OUT ?= out
LEVITUS := $(DATA)/levitus_climatology.cdf
# The including Makefile's first rule, all, stays the default goal.
.DEFAULT_GOAL := all
# The legend goes right of the data, with round ticks; the scale note names region, depths and exaggeration.
RENDER = $(RBIN)/ocast-render $(OUT)/scene.json --legend outside-right --scale-note --stats-json $(basename $@).json --out $@

$(OUT)/.dir:
	mkdir -p $(OUT) && touch $@

$(OUT)/temp.png.json: $(LEVITUS) | $(OUT)/.dir
	$(BIN)/ocast-pack $< --var TEMP --region $(REGION) --depth-max $(DEPTH) --out $(OUT)/temp.png
$(OUT)/salt.png.json: $(LEVITUS) | $(OUT)/.dir
	$(BIN)/ocast-pack $< --var SALT --region $(REGION) --depth-max $(DEPTH) --out $(OUT)/salt.png
$(OUT)/depth.png.json: $(LEVITUS) | $(OUT)/.dir
	$(BIN)/ocast-depthid $< --var TEMP --depth-max $(DEPTH) --out $(OUT)/depth.png
$(OUT)/dem.png.json: $(DATA)/etopo5.cdf | $(OUT)/.dir
	$(BIN)/ocast-dem $< --var ROSE --region $(REGION) --out $(OUT)/dem.png
$(OUT)/temp.stats.json: $(LEVITUS) | $(OUT)/.dir
	$(BIN)/ocast-stats $< --var TEMP --region $(REGION) --depth-max $(DEPTH) --out $@
$(OUT)/salt.stats.json: $(LEVITUS) | $(OUT)/.dir
	$(BIN)/ocast-stats $< --var SALT --region $(REGION) --depth-max $(DEPTH) --out $@
$(OUT)/proxy.ply.json: $(LAND) $(OUT)/temp.png.json $(OUT)/dem.png.json
	$(BIN)/ocast-proxy --land $< --region $(REGION) --pack $(OUT)/temp.png.json --dem $(OUT)/dem.png.json --out $(OUT)/proxy.ply

DESCRIPTORS := temp.png.json salt.png.json depth.png.json dem.png.json temp.stats.json salt.stats.json proxy.ply.json
$(OUT)/scene.json: $(addprefix $(OUT)/,$(DESCRIPTORS))
	$(BIN)/ocast-manifest $^ --out $@

$(OUT)/stats.md: $(OUT)/temp.stats.json $(OUT)/salt.stats.json
	python3 $(HERE)/../stats_table.py $^ > $@.tmp && mv $@.tmp $@

clean:
	rm -rf $(OUT)
.PHONY: all clean
