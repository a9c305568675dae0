#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Serves the OceanCast web viewer on localhost: the page from this folder, CesiumJS from the
folder tools/install-deps.sh installed it in (/cesium/...), and one ocast-tiles folder
(/tiles/...). No network beyond localhost, no build step.

  python3 examples/web-viewer/serve.py TILES_DIR [--port 8765] [--cesium DIR]
  then open http://localhost:8765/?tiles=tiles/
"""
import argparse
import functools
import http.server
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


class Handler(http.server.SimpleHTTPRequestHandler):
    def __init__(self, *args, roots=None, **kwargs):
        self.roots = roots
        super().__init__(*args, directory=HERE, **kwargs)

    def translate_path(self, path):
        clean = path.split('?', 1)[0].split('#', 1)[0]
        for prefix, root in self.roots.items():
            if clean.startswith(prefix):
                rel = os.path.normpath(clean[len(prefix):]).lstrip('/')
                if rel.startswith('..'):
                    return os.path.join(root, '__forbidden__')
                return os.path.join(root, rel)
        return super().translate_path(path)

    def log_message(self, fmt, *args):
        if os.environ.get('OCAST_SERVE_LOG'):
            super().log_message(fmt, *args)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('tiles', help='an ocast-tiles output folder')
    ap.add_argument('--port', type=int, default=8765, help='0: any free port (printed)')
    ap.add_argument('--cesium', default=os.environ.get('OCAST_CESIUM', '/usr/local/share/oceancast/cesium'))
    a = ap.parse_args()
    for what, d, f in (('tiles', a.tiles, 'ocast-tiles.json'), ('cesium', a.cesium, 'Cesium.js')):
        if not os.path.isfile(os.path.join(d, f)):
            print(f'serve.py: error: {d}: no {f} (the {what} folder)', file=sys.stderr)
            return 3
    roots = {'/cesium/': os.path.abspath(a.cesium), '/tiles/': os.path.abspath(a.tiles)}
    httpd = http.server.ThreadingHTTPServer(('127.0.0.1', a.port), functools.partial(Handler, roots=roots))
    print(f'serve.py: http://127.0.0.1:{httpd.server_address[1]}/?tiles=tiles/', flush=True)
    try:
        httpd.serve_forever()
    except KeyboardInterrupt:
        pass
    return 0


if __name__ == '__main__':
    sys.exit(main())
