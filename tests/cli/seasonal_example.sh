# SPDX-License-Identifier: MIT
# examples/seasonal-cycle (issue 12) as a user runs it: the Makefile under make -j2, the Snakefile's
# dry run and a local Snakemake run; months differ, the same step is byte-identical between the
# two runs (frames, MP4), the MP4 has 12 H.264 frames and the strip is a 4 x 3 tiling. (The Slurm
# run: tests/slurm/run.sh, ctest slurm.seasonal.)
source "$(dirname "$0")/lib.sh"
EX="$OCAST_TESTS/../examples/seasonal-cycle"
cfg=(--config bin="$OCAST_BIN" rbin="${OCAST_RENDER_BIN:-$OCAST_BIN}")
snakemake -s "$EX/Snakefile" --directory "$T/snk" -n "${cfg[@]}" > dry.txt 2>&1 || fail "snakemake -n: $(tail -5 dry.txt)"
grep -Eq "^frame +12 " dry.txt || fail "the dry run does not plan 12 frame jobs: $(cat dry.txt)"
grep -Eq "^total +21 " dry.txt || fail "the dry run does not plan 21 jobs"
echo "ok: snakemake -n plans 21 jobs (12 frames)"
make -C "$EX" -j2 OUT="$T/make" BIN="$OCAST_BIN" RBIN="${OCAST_RENDER_BIN:-$OCAST_BIN}" > make.txt 2>&1 || fail "make: $(tail -5 make.txt)"
[ "$(ls "$T/make/frames" | wc -l)" -eq 12 ] || fail "make wrote $(ls "$T/make/frames" | wc -l) frames"
! cmp -s "$T/make/frames/month_00.png" "$T/make/frames/month_06.png" || fail "January and July frames are identical"
got=$(ffprobe -v error -select_streams v -count_frames -show_entries stream=codec_name,pix_fmt,nb_read_frames -of csv=p=0 "$T/make/seasonal.mp4")
[ "$got" = "h264,yuv420p,12" ] || fail "seasonal.mp4: $got"
python3 -c "
import sys; sys.path.insert(0, '$OCAST_TESTS/cli'); from png import read_png
w, h, ch, rows = read_png('$T/make/strip.png'); sys.exit(0 if (w, h) == (1280, 600) else f'strip {w} x {h}')" || fail "strip size"
echo "ok: make -j2: 12 frames, January differs from July, MP4 h264 yuv420p 12 frames, strip 1280 x 600"
snakemake -s "$EX/Snakefile" --directory "$T/snk" --cores 2 --quiet "${cfg[@]}" > snk.txt 2>&1 || fail "snakemake: $(tail -5 snk.txt)"
for m in $(seq -w 0 11); do
  cmp -s "$T/make/frames/month_$m.png" "$T/snk/out/frames/month_$m.png" || fail "month $m: Snakemake's frame differs from make's"
done
cmp -s "$T/make/seasonal.mp4" "$T/snk/out/seasonal.mp4" || fail "Snakemake's MP4 differs from make's"
echo "ok: Snakemake --cores 2 gives byte-identical frames and MP4"
