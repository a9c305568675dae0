# SPDX-License-Identifier: MIT
# The seasonal cycle of the Arabian Sea's upper 300 m (NOAA's monthly World Ocean Atlas subset in
# ferret-datasets, 12 climatological months): the summer monsoon's upwelling cools the Somali and
# Omani coasts and the whole basin, the spring and autumn inter-monsoons warm it. One frame per
# target, so make -j renders months in parallel; then the MP4 and a PNG strip of the 12 months.
#   make -j2            (the Snakefile next to this runs the same pipeline under Snakemake / Slurm)
HERE := $(dir $(abspath $(lastword $(MAKEFILE_LIST))))
BIN ?= $(HERE)../../build/tools
RBIN ?= $(HERE)../../build/renderer
DATA ?= /usr/share/ferret-vis/data
LAND ?= /usr/local/share/oceancast/world-atlas/land-50m.json
OUT ?= out
ATLAS := $(DATA)/ocean_atlas_subset.nc
REGION := 45,-5,80,28
DEPTH := 300
FPS := 2
MONTHS := 00 01 02 03 04 05 06 07 08 09 10 11
VIEW := --camera 62,11,4300,0,25 --width 640 --height 400 --legend outside-right --scale-note --title "Arabian Sea, upper 300 m"
FRAMES := $(foreach m,$(MONTHS),$(OUT)/frames/month_$(m).png)

all: $(OUT)/seasonal.mp4 $(OUT)/strip.png

$(OUT)/.dir:
	mkdir -p $(OUT)/frames && touch $@

# Every month on one encoding range (one atlas per month), the statistics of all months pooled:
# a colour means the same temperature in every frame.
$(OUT)/temp.png.json: $(ATLAS) | $(OUT)/.dir
	$(BIN)/ocast-pack $< --var TEMP --region $(REGION) --depth-max $(DEPTH) --time all --out $(OUT)/temp.png
$(OUT)/temp.stats.json: $(ATLAS) | $(OUT)/.dir
	$(BIN)/ocast-stats $< --var TEMP --region $(REGION) --depth-max $(DEPTH) --time all --out $@
$(OUT)/depth.png.json: $(ATLAS) | $(OUT)/.dir
	$(BIN)/ocast-depthid $< --var TEMP --depth-max $(DEPTH) --out $(OUT)/depth.png
$(OUT)/dem.png.json: $(DATA)/etopo5.cdf | $(OUT)/.dir
	$(BIN)/ocast-dem $< --var ROSE --region $(REGION) --out $(OUT)/dem.png
# The proxy's footprint is the union of the 12 months' valid cells.
$(OUT)/proxy.ply.json: $(LAND) $(OUT)/temp.png.json $(OUT)/dem.png.json
	$(BIN)/ocast-proxy --land $< --region $(REGION) --pack $(OUT)/temp.png.json --dem $(OUT)/dem.png.json --out $(OUT)/proxy.ply
$(OUT)/scene.json: $(addprefix $(OUT)/,temp.png.json depth.png.json dem.png.json temp.stats.json proxy.ply.json)
	$(BIN)/ocast-manifest $^ --out $@

# One frame per month (the legend carries the month's date).
$(OUT)/frames/month_%.png: $(OUT)/scene.json
	$(RBIN)/ocast-render $< --time $(patsubst 0%,%,$*) $(VIEW) --out $@

# H.264 in yuv420p (plays in browsers), bit-exact flags for byte-identical reruns; and the strip.
$(OUT)/seasonal.mp4: $(FRAMES)
	ffmpeg -nostdin -loglevel error -y -framerate $(FPS) -i $(OUT)/frames/month_%02d.png -c:v libx264 -pix_fmt yuv420p \
	  -crf 18 -movflags +faststart -map_metadata -1 -fflags +bitexact -flags:v +bitexact $@.tmp.mp4 && mv $@.tmp.mp4 $@
$(OUT)/strip.png: $(FRAMES)
	ffmpeg -nostdin -loglevel error -y -i $(OUT)/frames/month_%02d.png -vf "scale=320:-1,tile=4x3" -frames:v 1 \
	  -fflags +bitexact -flags:v +bitexact $@.tmp.png && mv $@.tmp.png $@

clean:
	rm -rf $(OUT)
.PHONY: all clean
