#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""footprint.py A.png B.png [--background R,G,B] [--threshold T]: compares two pictures of a
volume over one background colour. A pixel belongs to a picture's footprint where any channel
differs from the background by more than T (default 12 of 255). Prints JSON: both footprints'
pixel counts, their intersection over union, and the mean RGB of each footprint and of each
picture over the intersection, and the largest channel difference of those means."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'cli'))
from png import read_png  # noqa: E402


def pixels(path):
    w, h, ch, rows = read_png(path)
    return w, h, [tuple(row[x * ch:x * ch + 3]) for row in rows for x in range(w)]


def main():
    args = sys.argv[1:]
    bg, t = (5, 6, 13), 12
    if '--background' in args:
        i = args.index('--background')
        bg = tuple(int(v) for v in args[i + 1].split(','))
        del args[i:i + 2]
    if '--threshold' in args:
        i = args.index('--threshold')
        t = int(args[i + 1])
        del args[i:i + 2]
    (wa, ha, a), (wb, hb, b) = pixels(args[0]), pixels(args[1])
    if (wa, ha) != (wb, hb):
        print(f'footprint.py: error: {args[0]} is {wa}x{ha}, {args[1]} is {wb}x{hb}', file=sys.stderr)
        return 3
    inside = lambda p: max(abs(p[k] - bg[k]) for k in range(3)) > t  # noqa: E731
    fa = [inside(p) for p in a]
    fb = [inside(p) for p in b]
    both = [x and y for x, y in zip(fa, fb)]
    union = sum(x or y for x, y in zip(fa, fb))

    def mean(img, mask):
        n = sum(mask)
        return [round(sum(p[k] for p, m in zip(img, mask) if m) / max(n, 1), 2) for k in range(3)]

    ma, mb = mean(a, both), mean(b, both)
    print(json.dumps({'a_pixels': sum(fa), 'b_pixels': sum(fb), 'intersection': sum(both), 'union': union,
                      'iou': round(sum(both) / max(union, 1), 4), 'a_mean_rgb': mean(a, fa), 'b_mean_rgb': mean(b, fb),
                      'a_mean_rgb_over_both': ma, 'b_mean_rgb_over_both': mb,
                      'mean_rgb_difference': round(max(abs(x - y) for x, y in zip(ma, mb)), 2)}))
    return 0


if __name__ == '__main__':
    sys.exit(main())
