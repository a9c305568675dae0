# SPDX-License-Identifier: MIT
"""gmt_segments.py IN.txt OUT.geojson: GMT's multisegment text (`gmt coast -M`: '>' headers,
then 'lon lat' rows) as GeoJSON, one LineString feature per segment, the way GMT's coastlines
reach users who convert them without closing them into polygons."""
import json
import sys

features, points, name = [], [], None


def flush():
    if len(points) >= 2:
        features.append({"type": "Feature", "properties": {"segment": name},
                         "geometry": {"type": "LineString", "coordinates": list(points)}})


for line in open(sys.argv[1]):
    if line.startswith('>'):
        flush()
        points.clear()
        name = line[1:].strip()
    elif line.strip() and not line.startswith('#'):
        x, y = map(float, line.split()[:2])
        points.append([x, y])
flush()
json.dump({"type": "FeatureCollection", "features": features}, open(sys.argv[2], 'w'))
print(len(features))
