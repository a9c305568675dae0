#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""validate_tileset.py DIR: checks an ocast-tiles folder.

- tileset.json and surface/*.json against the vendored 3D Tiles 1.1 JSON schemas
  (tests/data/3d-tiles-schema), and the voxel tileset against what CesiumJS 1.145's
  Cesium3DTilesVoxelProvider reads (CesiumGS/cesium issue 11021): root content with
  3DTILES_content_voxels naming a class of the schema, implicit OCTREE tiling, a region (no
  sphere), min/max statistics for every property of the class;
- every .subtree file with a reader of our own against the specification's byte layout
  (magic "subt", version 1, uint64 JSON and binary lengths, both padded to 8 bytes), its JSON
  against Subtree/subtree.schema.json, its bitstreams' availableCount against their bits, and
  the tiles on disk against the available bits (no tile missing, none extra);
- every voxel tile's glTF: EXT_primitive_voxels dimensions and padding as the tileset's, each
  attribute's count the padded voxel count, the metadata class and properties as the
  tileset's, and water in the tile (no empty tiles).
Prints one JSON line; exits 1 naming the first failure."""
import json
import os
import struct
import sys

import jsonschema

HERE = os.path.dirname(os.path.abspath(__file__))
SCHEMAS = os.path.join(HERE, '..', 'data', '3d-tiles-schema')


def fail(msg):
    print(f'validate_tileset.py: error: {msg}', file=sys.stderr)
    sys.exit(1)


def validator(name):
    store = {}
    for root, _, files in os.walk(SCHEMAS):
        for f in files:
            if f.endswith('.schema.json'):
                path = os.path.abspath(os.path.join(root, f))
                s = json.load(open(path))
                s['$id'] = 'file://' + path
                store[s['$id']] = s
    top = store['file://' + os.path.abspath(os.path.join(SCHEMAS, name))]
    return jsonschema.Draft202012Validator(top, resolver=jsonschema.RefResolver.from_schema(top, store=store))


def check_schema(v, doc, where):
    errors = sorted(v.iter_errors(doc), key=lambda e: list(e.path))
    if errors:
        e = errors[0]
        fail(f'{where}: /{"/".join(str(p) for p in e.path)}: {e.message}')


def read_subtree(path):
    data = open(path, 'rb').read()
    if len(data) < 24:
        fail(f'{path}: {len(data)} bytes, shorter than the 24-byte header')
    magic, version, jlen, blen = struct.unpack('<4sIQQ', data[:24])
    if magic != b'subt' or version != 1:
        fail(f'{path}: magic {magic!r} version {version}, expected b"subt" 1')
    if jlen % 8 or blen % 8:
        fail(f'{path}: JSON {jlen} and binary {blen} bytes must both be multiples of 8')
    if 24 + jlen + blen != len(data):
        fail(f'{path}: header says {24 + jlen + blen} bytes, the file has {len(data)}')
    return json.loads(data[24:24 + jlen].decode('utf-8')), data[24 + jlen:]


def bits_of(doc, binary, availability, count, where):
    if 'constant' in availability:
        return [availability['constant'] == 1] * count
    view = doc['bufferViews'][availability['bitstream']]
    buf = doc['buffers'][view['buffer']]
    if 'uri' in buf:
        fail(f'{where}: external subtree buffers are not written by ocast-tiles')
    if view['byteOffset'] + view['byteLength'] > buf['byteLength'] or buf['byteLength'] > len(binary):
        fail(f'{where}: bufferView {availability["bitstream"]} runs past its buffer')
    raw = binary[view['byteOffset']:view['byteOffset'] + view['byteLength']]
    if len(raw) * 8 < count:
        fail(f'{where}: {len(raw) * 8} bits for {count} tiles')
    bits = [(raw[i // 8] >> (i % 8)) & 1 == 1 for i in range(count)]
    if availability.get('availableCount') is not None and availability['availableCount'] != sum(bits):
        fail(f'{where}: availableCount {availability["availableCount"]}, the bitstream has {sum(bits)}')
    return bits


def read_glb(path):
    data = open(path, 'rb').read()
    magic, version, length = struct.unpack('<4sII', data[:12])
    if magic != b'glTF' or version != 2 or length != len(data):
        fail(f'{path}: not a glTF 2.0 binary of {len(data)} bytes')
    jlen, jtype = struct.unpack('<I4s', data[12:20])
    gltf = json.loads(data[20:20 + jlen])
    blen, btype = struct.unpack('<I4s', data[20 + jlen:28 + jlen])
    return gltf, data[28 + jlen:28 + jlen + blen]


def demorton(m, level):
    x = y = z = 0
    for b in range(level):
        x |= ((m >> (3 * b)) & 1) << b
        y |= ((m >> (3 * b + 1)) & 1) << b
        z |= ((m >> (3 * b + 2)) & 1) << b
    return x, y, z


def main():
    d = sys.argv[1]
    tv, sv = validator('tileset.schema.json'), validator(os.path.join('Subtree', 'subtree.schema.json'))
    ts = json.load(open(os.path.join(d, 'tileset.json')))
    check_schema(tv, ts, 'tileset.json')
    for f in sorted(os.listdir(os.path.join(d, 'surface'))) if os.path.isdir(os.path.join(d, 'surface')) else []:
        if f.endswith('.json'):
            check_schema(tv, json.load(open(os.path.join(d, 'surface', f))), f'surface/{f}')
    root = ts['root']
    vox = root.get('content', {}).get('extensions', {}).get('3DTILES_content_voxels')
    if vox is None:
        fail('tileset.json: root.content has no 3DTILES_content_voxels')
    if '3DTILES_content_voxels' not in ts.get('extensionsUsed', []):
        fail('tileset.json: extensionsUsed lacks 3DTILES_content_voxels')
    cls = ts['schema']['classes'].get(vox['class'])
    if cls is None:
        fail(f'tileset.json: class {vox["class"]} is not in the schema')
    stats = ts['statistics']['classes'][vox['class']]['properties']
    for p in cls['properties']:
        if 'min' not in stats.get(p, {}) or 'max' not in stats.get(p, {}):
            fail(f'tileset.json: statistics lack min/max of {p}')
    if 'region' not in root['boundingVolume']:
        fail('tileset.json: the root bounding volume is not a region')
    it = root['implicitTiling']
    if it['subdivisionScheme'] != 'OCTREE':
        fail('tileset.json: implicit tiling is not OCTREE')
    dims = vox['dimensions']
    before, after = vox['padding']['before'], vox['padding']['after']
    padded = 1
    for k in range(3):
        padded *= dims[k] + before[k] + after[k]
    levels = it['availableLevels']
    if it['subtreeLevels'] < levels:
        fail('tileset.json: ocast-tiles writes one subtree for all levels')
    doc, binary = read_subtree(os.path.join(d, 'subtrees', '0', '0', '0', '0.subtree'))
    check_schema(sv, doc, 'subtrees/0/0/0/0.subtree')
    total = sum(8 ** lv for lv in range(levels))
    tiles = bits_of(doc, binary, doc['tileAvailability'], total, 'tileAvailability')
    content = bits_of(doc, binary, doc['contentAvailability'][0], total, 'contentAvailability')
    if tiles != content:
        fail('subtree: a tile without content (no empty tiles)')
    on_disk = set()
    for r, _, files in os.walk(os.path.join(d, 'tiles')):
        for f in files:
            on_disk.add(os.path.relpath(os.path.join(r, f), d))
    expected, start = set(), 0
    for lv in range(levels):
        for m in range(8 ** lv):
            if tiles[start + m]:
                x, y, z = demorton(m, lv)
                expected.add(os.path.join('tiles', str(lv), str(x), str(y), f'{z}.glb'))
        start += 8 ** lv
    if on_disk != expected:
        fail(f'tiles on disk {sorted(on_disk - expected)[:3]} not available, {sorted(expected - on_disk)[:3]} available but missing')
    for rel in sorted(expected):
        gltf, _ = read_glb(os.path.join(d, rel))
        prim = gltf['meshes'][0]['primitives'][0]
        ext = prim['extensions']['EXT_primitive_voxels']
        if ext['dimensions'] != dims or ext['padding'] != vox['padding']:
            fail(f'{rel}: EXT_primitive_voxels dimensions/padding differ from the tileset')
        meta = gltf['extensions']['EXT_structural_metadata']
        pa = meta['propertyAttributes'][0]
        if pa['class'] != vox['class'] or set(pa['properties']) != set(cls['properties']):
            fail(f'{rel}: property attributes differ from the tileset class')
        for name, acc in prim['attributes'].items():
            if gltf['accessors'][acc]['count'] != padded:
                fail(f'{rel}: attribute {name} has {gltf["accessors"][acc]["count"]} values, expected {padded}')
        water = [p for p in pa['properties'] if p.startswith('water')]
        if water:
            acc = gltf['accessors'][prim['attributes'][pa['properties'][water[0]]['attribute']]]
            if acc['max'][0] <= 0:
                fail(f'{rel}: an empty tile (no water)')
    print(json.dumps({'tileset': d, 'levels': levels, 'tiles': len(expected), 'voxels_per_tile': padded,
                      'subtree_bytes': os.path.getsize(os.path.join(d, 'subtrees', '0', '0', '0', '0.subtree'))}))
    return 0


if __name__ == '__main__':
    sys.exit(main())
