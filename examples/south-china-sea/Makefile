# SPDX-License-Identifier: MIT
# South China Sea (the paper's HYCOM region 98.8E-130E, 9S-28N, 0-300 m) from public data:
# NOAA's Levitus climatology (1 degree, annual mean) and ETOPO5 relief from Debian's
# ferret-datasets, Natural Earth 10m land from the npm package world-atlas. All three are
# installed by tools/install-deps.sh. Safe under make -j2; every target is written last by its
# tool, atomically, so an interrupted run is redone and nothing half-written looks up to date.
#   make [OUT=out] [BIN=../../build/tools] [RBIN=../../build/renderer]
HERE := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
REGION := 98.8,-9,130,28
DEPTH := 300
include $(HERE)/../levitus.mk

FIGURES := fig11-temp-linear fig11-temp-nonlinear fig11-salt-linear fig11-salt-nonlinear \
           fig12-temp-warm-pool fig12-temp-two-bands fig13-salt-middle fig13-salt-high fig13-salt-narrow-range \
           fig9-minimal-seabed fig9-shell-trilinear
all: $(addprefix $(OUT)/,$(addsuffix .png,$(FIGURES))) $(OUT)/stats.md

# Fig 11: linear against skewness-driven nonlinear colour mapping (L from ocast-stats).
$(OUT)/fig11-temp-linear.png: $(OUT)/scene.json
	$(RENDER) --var TEMP --nonlinear off
$(OUT)/fig11-temp-nonlinear.png: $(OUT)/scene.json
	$(RENDER) --var TEMP
$(OUT)/fig11-salt-linear.png: $(OUT)/scene.json
	$(RENDER) --var SALT --nonlinear off
$(OUT)/fig11-salt-nonlinear.png: $(OUT)/scene.json
	$(RENDER) --var SALT
# Fig 12: feature extraction on temperature (the warm pool from a transfer-function file).
$(OUT)/fig12-temp-warm-pool.png: $(OUT)/scene.json $(HERE)/warm-pool.tf.json
	$(RENDER) --var TEMP --tf $(HERE)/warm-pool.tf.json
$(OUT)/fig12-temp-two-bands.png: $(OUT)/scene.json
	$(RENDER) --var TEMP --opacity 0.2-0.3:0.6,0.6-0.9:0.25
# Fig 13: feature extraction on salinity.
$(OUT)/fig13-salt-middle.png: $(OUT)/scene.json
	$(RENDER) --var SALT --opacity 0.4-0.7:0.3
$(OUT)/fig13-salt-high.png: $(OUT)/scene.json
	$(RENDER) --var SALT --opacity 0.95-1:1
# Fig 13d: the salinity range narrowed to 33.8-34.8 psu (the 30th to 92nd percentiles) to show
# the fresher shelf water against the basin; a saved view (camera, range, L, transfer function).
$(OUT)/fig13-salt-narrow-range.png: $(OUT)/scene.json $(HERE)/salt-narrow.view.json
	$(RENDER) --view $(HERE)/salt-narrow.view.json
# Fig 9: minimal proxy with the seabed rule against the double shell with plain trilinear.
CLOSE := 109,20,1100,330,55
$(OUT)/fig9-minimal-seabed.png: $(OUT)/scene.json
	$(RENDER) --var TEMP --camera $(CLOSE)
$(OUT)/fig9-shell-trilinear.png: $(OUT)/scene.json
	$(RENDER) --var TEMP --camera $(CLOSE) --proxy shell --interp trilinear

# The README's picture (committed): make preview
preview: $(OUT)/scene.json
	$(RBIN)/ocast-render $< --var TEMP --camera 114,12,3300,350,38 --width 960 --height 540 --legend outside-right --title "South China Sea, Levitus annual mean" --scale-note --out $(HERE)/preview.png

.PHONY: preview

# The scene as 3D Tiles voxels for CesiumJS (ocast-tiles), and the web viewer on it:
#   make tiles; make serve   then open the URL it prints (http://127.0.0.1:8765/?tiles=tiles/)
tiles: $(OUT)/tiles/ocast-tiles.json
$(OUT)/tiles/ocast-tiles.json: $(OUT)/scene.json
	$(RBIN)/ocast-tiles $< --var TEMP --subdivide 4 --out $(OUT)/tiles
serve: $(OUT)/tiles/ocast-tiles.json
	python3 $(HERE)/../web-viewer/serve.py $(OUT)/tiles

.PHONY: tiles serve
