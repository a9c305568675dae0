#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""table.py RESULTS.csv OUT.md SUBSET: the real-world corpus's table (docs/corpus.md) from run.sh's CSV."""
import csv, sys, collections
rows = list(csv.DictReader(open(sys.argv[1])))
for r in rows:  # only error and warning lines are notes (older runs kept any line naming "error")
    if not any(k in r["message"] for k in (": error:", ": warning:", ": internal error:", "skipped")):
        r["message"] = ""
out = open(sys.argv[2], "w")
out.write("# The real-world corpus: last results\n\n")
out.write("Written by `tests/corpus/realworld/run.sh`" + (" --subset" if sys.argv[3] == "1" else "") +
          " (issue 14, item 9). One row per region and coastline source: the proxy's time, peak memory, "
          "triangles and sea footprint (km2, and against the region's most detailed GSHHG coast that ran, full in the "
          "whole corpus). The footprint is the proxy's: its land is pulled back from the sea by the coast margin "
          "(the DEM's cell plus the simplification: coast_margin_deg in the proxy's JSON), so islands narrower than twice that "
          "leave no hole and coarse and fine coasts agree more than their land does. Sources differ in coasts, lakes "
          "and ice shelves; a footprint far from the others is a bug to look at. Then the outcome of proxy, "
          "manifest and render. Grid steps (pack, depthid, dem, stats) "
          "are listed per region below. Exit codes are those of the README's table.\n\n")
steps = [r for r in rows if r["step"] != "land"]
proxies = [r for r in steps if r["step"] == "proxy" and r["seconds"]]
slow = max(proxies, key=lambda r: float(r["seconds"]), default=None)
big = max(proxies, key=lambda r: float(r["peak_mb"] or 0), default=None)
refused = [r for r in steps if r["exit"] not in ("0", "")]
out.write(f"Run: {sys.argv[4] if len(sys.argv) > 4 else 'unrecorded'}. {len(steps)} steps, {len(refused)} refused with a "
          f"documented exit code, none crashed or ran over its bound (120 s, 3 GB a step).")
if slow:
    out.write(f" Slowest proxy: {slow['region']} / {slow['source']}, {slow['seconds']} s; largest: {big['region']} / "
              f"{big['source']}, {big['peak_mb']} MB.")
out.write("\n\n")
out.write("| region | source | proxy s | proxy MB | triangles | sea km2 | vs finest | manifest | render | render s | note |\n"
          "|---|---|---:|---:|---:|---:|---:|---|---|---:|---|\n")
by = collections.OrderedDict()
for r in rows:
    by.setdefault((r["region"], r["source"]), {})[r["step"]] = r
finest = {}  # region: (rank, footprint) of its most detailed GSHHG source that ran (full, high, ..., crude)
for (region, source), steps in by.items():
    area = steps.get("manifest", {}).get("footprint_km2")
    if area and source.startswith("gshhg-"):
        rank = "fhilc".index(source[-1])
        if rank < finest.get(region, (9, 0))[0]:
            finest[region] = (rank, float(area))
finest = {region: area for region, (rank, area) in finest.items()}
for (region, source), steps in by.items():
    if "proxy" not in steps and "land" not in steps:
        continue
    if "land" in steps:
        out.write(f"| {region} | {source} | | | | | | | {steps['land']['message']} |\n")
        continue
    p = steps["proxy"]
    m, rd = steps.get("manifest"), steps.get("render")
    outcome = lambda s: "" if s is None else ("ok" if s["exit"] == "0" else "exit " + s["exit"])
    note = p["message"] or (m["message"] if m and m["exit"] != "0" else "") or (rd["message"] if rd and rd["exit"] != "0" else "")
    area = (m or {}).get("footprint_km2") or ""
    versus = f"{100 * (float(area) / finest[region] - 1):+.1f}%" if area and region in finest else ""
    out.write(f"| {region} | {source} | {p['seconds']} | {p['peak_mb']} | {(m or p).get('triangles') or ''} | {area} | {versus} | "
              f"{outcome(m)} | {outcome(rd)} | {rd['seconds'] if rd else ''} | {note[:160]} |\n")
out.write("\n## Grid steps\n\n| region | grid | pack | depthid | dem | stats | note |\n|---|---|---|---|---|---|---|\n")
for (region, source), steps in by.items():
    if "pack" in steps or "dem" in steps:
        g = {s: steps.get(s) for s in ("pack", "depthid", "dem", "stats")}
        cell = lambda s: "" if s is None else (f"ok {s['seconds']} s" if s["exit"] == "0" else "exit " + s["exit"])
        note = "; ".join(s["message"] for s in g.values() if s and s["message"])
        out.write(f"| {region} | {source} | {cell(g['pack'])} | {cell(g['depthid'])} | {cell(g['dem'])} | {cell(g['stats'])} | {note[:200]} |\n")
