#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""make_big_grid.py OUT.nc W S E N NX NY NZ: a large model-like NetCDF-3 file (64-bit offsets)
on a regular NX x NY grid with NZ depth levels over W,S,E,N (E may exceed 180), its land and
seabed taken from ETOPO5 (ferret-datasets) resampled by gdalwarp. The field is analytic:
temp = 28 - 20 * (1 - exp(-z / 800)) - 4 * |lat| / 60 + sin(lon) (degrees C); missing
(_FillValue) on land and below the seabed. Pure Python (no numpy): one row at a time."""
import array, math, os, struct, subprocess, sys, tempfile

out, w, s, e, n, nx, ny, nz = sys.argv[1], *map(float, sys.argv[2:6]), *map(int, sys.argv[6:9])
ETOPO = "/usr/share/ferret-vis/data/etopo5.cdf"
FILL = 1.0e20
dx, dy = (e - w) / nx, (n - s) / ny
lons = [w + (i + 0.5) * dx for i in range(nx)]
lats = [s + (j + 0.5) * dy for j in range(ny)]  # south to north
depths = [round(5000 * (k / (nz - 1)) ** 2, 3) for k in range(nz)]

with tempfile.TemporaryDirectory() as tmp:
    raw = os.path.join(tmp, "relief.bin")
    # ETOPO5 covers 0..360; the window is shifted into it (wrapping handled by gdalwarp's -wo).
    subprocess.run(["gdalwarp", "-q", "-of", "ENVI", "-ot", "Float32", "-r", "bilinear", "-te", str(w), str(s), str(e), str(n),
                    "-ts", str(nx), str(ny), "-wo", "SOURCE_EXTRA=2", "--config", "CENTER_LONG", "180", ETOPO, raw], check=True)
    relief = array.array("f")
    with open(raw, "rb") as f:
        relief.frombytes(f.read())
    if sys.byteorder != "little":
        relief.byteswap()
rows = [relief[(ny - 1 - j) * nx:(ny - j) * nx] for j in range(ny)]  # gdal writes north first

def name(t):
    b = t.encode()
    return struct.pack(">i", len(b)) + b + b"\0" * (-len(b) % 4)

def att_text(k, v):
    b = v.encode()
    return name(k) + struct.pack(">ii", 2, len(b)) + b + b"\0" * (-len(b) % 4)

def att_float(k, v):
    return name(k) + struct.pack(">iif", 5, 1, v)

dims = [("depth", nz), ("lat", ny), ("lon", nx)]
vars_ = [("depth", [0], [att_text("units", "m"), att_text("positive", "down"), att_text("standard_name", "depth")], 6, nz * 8),
         ("lat", [1], [att_text("units", "degrees_north"), att_text("standard_name", "latitude")], 6, ny * 8),
         ("lon", [2], [att_text("units", "degrees_east"), att_text("standard_name", "longitude")], 6, nx * 8),
         ("temp", [0, 1, 2], [att_text("units", "degC"), att_text("long_name", "sea water temperature"),
                               att_float("_FillValue", FILL)], 5, nx * ny * nz * 4)]

def header(offsets):
    h = b"CDF\x02" + struct.pack(">i", 0)
    h += struct.pack(">ii", 10, len(dims)) + b"".join(name(d) + struct.pack(">i", l) for d, l in dims)
    h += struct.pack(">ii", 0, 0)  # no global attributes
    h += struct.pack(">ii", 11, len(vars_))
    for (v, ds, atts, t, size), off in zip(vars_, offsets):
        h += name(v) + struct.pack(">i", len(ds)) + b"".join(struct.pack(">i", d) for d in ds)
        h += struct.pack(">ii", 12, len(atts)) + b"".join(atts) if atts else struct.pack(">ii", 0, 0)
        h += struct.pack(">ii", t, min(size, 2**31 - 4)) + struct.pack(">q", off)
    return h

hlen = len(header([0] * len(vars_)))
offsets, pos = [], hlen
for v in vars_:
    offsets.append(pos)
    pos += v[4]
tmp_out = out + ".tmp"
with open(tmp_out, "wb") as f:
    f.write(header(offsets))
    f.write(struct.pack(f">{nz}d", *depths))
    f.write(struct.pack(f">{ny}d", *lats))
    f.write(struct.pack(f">{nx}d", *lons))
    lon_term = [math.sin(math.radians(x)) for x in lons]
    for z in depths:
        base = 28 - 20 * (1 - math.exp(-z / 800))
        for j in range(ny):
            b = base - 4 * abs(lats[j]) / 60
            row = array.array("f", [b + lt if r < -z else FILL for r, lt in zip(rows[j], lon_term)])
            if sys.byteorder == "little":
                row.byteswap()
            f.write(row.tobytes())
os.replace(tmp_out, out)
print(f"{out}: {nx} x {ny} x {nz} over {w},{s},{e},{n}")
