# SPDX-License-Identifier: MIT
# The Yellow and Bohai Seas from a ROMS history file as ROMS writes it, the paper's DataSet1 as it
# comes out of the model rather than regridded: ocast-synth --kind roms-native writes one (a
# rotated, curved 160 x 140 rho grid over ETOPO5 bathymetry, 20 Vtransform-2 s-levels with their
# formula_terms, zeta, mask_rho, two daily steps; temperature and salinity analytic functions of
# position and depth), and every tool reads it directly: pack and stats resample nothing by hand,
# depthid derives the same levels, dem takes the file's h, proxy the wet mask. The resampling and
# its error estimate are in each pack's descriptor and in resampling.md.
#   make -f roms.mk [OUT=out-roms] [BIN=../../build/tools] [RBIN=../../build/renderer]
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
BIN ?= $(HERE)/../../build/tools
RBIN ?= $(HERE)/../../build/renderer
LAND ?= /usr/local/share/oceancast/world-atlas/land-10m.json
OUT ?= out-roms
REGION := 117.6,31.9,127.1,41
ROMS := $(OUT)/roms_his.nc
RENDER = $(RBIN)/ocast-render $(OUT)/scene.json --legend outside-right --scale-note --stats-json $(basename $@).json --out $@
CLOSE := 123,35.5,700,320,60

all: $(OUT)/render-temp.png $(OUT)/render-salt.png $(OUT)/render-temp-shelf.png $(OUT)/resampling.md
.DEFAULT_GOAL := all

$(OUT)/.dir:
	mkdir -p $(OUT) && touch $@
$(ROMS): | $(OUT)/.dir
	$(BIN)/ocast-synth --kind roms-native --out $@
$(OUT)/temp.png.json: $(ROMS)
	$(BIN)/ocast-pack $< --var temp --region $(REGION) --time all --out $(OUT)/temp.png
$(OUT)/salt.png.json: $(ROMS)
	$(BIN)/ocast-pack $< --var salt --region $(REGION) --time all --out $(OUT)/salt.png
$(OUT)/depth.png.json: $(ROMS)
	$(BIN)/ocast-depthid $< --var temp --out $(OUT)/depth.png
$(OUT)/dem.png.json: $(ROMS)
	$(BIN)/ocast-dem $< --region $(REGION) --out $(OUT)/dem.png
$(OUT)/temp.stats.json: $(ROMS)
	$(BIN)/ocast-stats $< --var temp --region $(REGION) --time all --out $@
$(OUT)/salt.stats.json: $(ROMS)
	$(BIN)/ocast-stats $< --var salt --region $(REGION) --time all --out $@
$(OUT)/proxy.ply.json: $(LAND) $(OUT)/temp.png.json $(OUT)/dem.png.json
	$(BIN)/ocast-proxy --land $< --region $(REGION) --pack $(OUT)/temp.png.json --dem $(OUT)/dem.png.json --out $(OUT)/proxy.ply

DESCRIPTORS := temp.png.json salt.png.json depth.png.json dem.png.json temp.stats.json salt.stats.json proxy.ply.json
$(OUT)/scene.json: $(addprefix $(OUT)/,$(DESCRIPTORS))
	$(BIN)/ocast-manifest $^ --out $@

$(OUT)/render-temp.png: $(OUT)/scene.json
	$(RENDER) --var temp
$(OUT)/render-salt.png: $(OUT)/scene.json
	$(RENDER) --var salt --time 1
$(OUT)/render-temp-shelf.png: $(OUT)/scene.json
	$(RENDER) --var temp --camera $(CLOSE)

$(OUT)/resampling.md: $(OUT)/temp.png.json $(OUT)/salt.png.json $(OUT)/temp.stats.json $(OUT)/salt.stats.json
	python3 $(HERE)/resampling_table.py $^ > $@.tmp && mv $@.tmp $@

clean:
	rm -rf $(OUT)
.PHONY: all clean
