# SPDX-License-Identifier: MIT
# Yellow and Bohai Seas (the paper's ROMS region 117.6E-127.1E, 31.9N-41N, 0-120 m): the shallow
# shelf, where fusing the volume with the seabed matters most. From public data:
# NOAA's Levitus climatology (1 degree, annual mean) and ETOPO5 relief from Debian's
# ferret-datasets, Natural Earth 10m land from the npm package world-atlas. All three are
# installed by tools/install-deps.sh. Safe under make -j2; every target is written last by its
# tool, atomically, so an interrupted run is redone and nothing half-written looks up to date.
#   make [OUT=out] [BIN=../../build/tools] [RBIN=../../build/renderer]
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
REGION := 117.6,31.9,127.1,41
DEPTH := 120
include $(HERE)/../levitus.mk

FIGURES := render-temp render-salt render-temp-shelf-minimal-seabed render-temp-shelf-shell-trilinear render-salt-fresh-plumes
all: $(addprefix $(OUT)/,$(addsuffix .png,$(FIGURES))) $(OUT)/stats.md

$(OUT)/render-temp.png: $(OUT)/scene.json
	$(RENDER) --var TEMP
$(OUT)/render-salt.png: $(OUT)/scene.json
	$(RENDER) --var SALT
# The paper's Fig 9 on the shelf: minimal proxy and seabed rule against the double shell with
# plain trilinear interpolation, looking north-west over the Yellow Sea to the Bohai Sea.
CLOSE := 123,35.5,700,320,60
$(OUT)/render-temp-shelf-minimal-seabed.png: $(OUT)/scene.json
	$(RENDER) --var TEMP --camera $(CLOSE)
$(OUT)/render-temp-shelf-shell-trilinear.png: $(OUT)/scene.json
	$(RENDER) --var TEMP --camera $(CLOSE) --proxy shell --interp trilinear
# Low-salinity water (normalized salinity below 0.4) only.
$(OUT)/render-salt-fresh-plumes.png: $(OUT)/scene.json
	$(RENDER) --var SALT --camera $(CLOSE) --opacity 0-0.4:0.5

