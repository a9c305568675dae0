# SPDX-License-Identifier: MIT
# The HYCOM-size synthetic scene (391 x 463 x 40, 98.8E-130E, 9S-28N), 0-300 m: every
# preprocessing step as a rule, then the renderer at 1280x720. Safe under make -j; each rule's
# target is the file its tool writes last (a descriptor, or the image after its statistics), so
# an interrupted step is redone.
#   make [OUT=out] [BIN=../../build/tools] [RBIN=../../build/renderer]
BIN ?= $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../../build/tools)
RBIN ?= $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../../build/renderer)
OUT ?= out
REGION := 98.8,-9,130,28
DEPTH := 300

all: $(OUT)/temperature.png $(OUT)/salinity.png

$(OUT)/.dir:
	mkdir -p $(OUT) && touch $@

$(OUT)/hycom.nc: | $(OUT)/.dir
	$(BIN)/ocast-synth --kind hycom --out $@
$(OUT)/gebco.nc: | $(OUT)/.dir
	$(BIN)/ocast-synth --kind gebco --region $(REGION) --out $@
$(OUT)/land.geojson: | $(OUT)/.dir
	$(BIN)/ocast-synth --kind land --out $@

$(OUT)/temp.png.json: $(OUT)/hycom.nc
	$(BIN)/ocast-pack $< --var water_temp --depth-max $(DEPTH) --out $(OUT)/temp.png
$(OUT)/salt.png.json: $(OUT)/hycom.nc
	$(BIN)/ocast-pack $< --var salinity --depth-max $(DEPTH) --out $(OUT)/salt.png
$(OUT)/depth.png.json: $(OUT)/hycom.nc
	$(BIN)/ocast-depthid $< --depth-max $(DEPTH) --out $(OUT)/depth.png
$(OUT)/dem.png.json: $(OUT)/gebco.nc
	$(BIN)/ocast-dem $< --region $(REGION) --out $(OUT)/dem.png
$(OUT)/temp.stats.json: $(OUT)/hycom.nc
	$(BIN)/ocast-stats $< --var water_temp --depth-max $(DEPTH) --out $@
$(OUT)/salt.stats.json: $(OUT)/hycom.nc
	$(BIN)/ocast-stats $< --var salinity --depth-max $(DEPTH) --out $@
$(OUT)/proxy.ply.json: $(OUT)/land.geojson $(OUT)/temp.png.json $(OUT)/dem.png.json
	$(BIN)/ocast-proxy --land $< --region $(REGION) --pack $(OUT)/temp.png.json --dem $(OUT)/dem.png.json --out $(OUT)/proxy.ply

DESCRIPTORS := temp.png.json salt.png.json depth.png.json dem.png.json temp.stats.json salt.stats.json proxy.ply.json
$(OUT)/scene.json: $(addprefix $(OUT)/,$(DESCRIPTORS))
	$(BIN)/ocast-manifest $^ --out $@

# The benchmark's view: the whole region from above at 30 degrees, adaptive sampling, sf 4.
$(OUT)/temperature.png: $(OUT)/scene.json
	$(RBIN)/ocast-render $< --var water_temp --legend outside-right --scale-note --frames 3 --stats-json $(OUT)/temperature.render.json --out $@
$(OUT)/salinity.png: $(OUT)/scene.json
	$(RBIN)/ocast-render $< --var salinity --legend outside-right --scale-note --frames 3 --stats-json $(OUT)/salinity.render.json --out $@

clean:
	rm -rf $(OUT)
.PHONY: all clean
