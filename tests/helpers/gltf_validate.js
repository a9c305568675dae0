// SPDX-License-Identifier: MIT
// node gltf_validate.js [--voxels] FILE.glb: Khronos' glTF validator (npm gltf-validator,
// installed by tools/install-deps.sh) over a file; prints the issue counts and every error and
// warning as JSON, exits 1 when there is an error or a warning.
// --voxels: an EXT_primitive_voxels tile (ocast-tiles). The validator does not know that draft
// extension, so two of its reports are what the extension specifies, and are dropped: a
// primitive mode in the extension's range 0x80000000-0x800000FF (VALUE_NOT_IN_RANGE at
// /meshes/M/primitives/P/mode) and no POSITION attribute (MESH_PRIMITIVE_NO_POSITION). Every
// other report counts.
const fs = require('fs');
const validator = require(process.env.OCAST_GLTF_VALIDATOR || '/usr/local/share/oceancast/gltf-validator');
const voxels = process.argv[2] === '--voxels';
const file = process.argv[voxels ? 3 : 2];
const bytes = new Uint8Array(fs.readFileSync(file));
// The primitive modes of the file (from its JSON chunk), to drop only the extension's own.
const json = JSON.parse(Buffer.from(bytes.subarray(20, 20 + new DataView(bytes.buffer, bytes.byteOffset).getUint32(12, true))).toString());
const voxelMode = (pointer) => {
  const m = pointer.match(/^\/meshes\/(\d+)\/primitives\/(\d+)\/mode$/);
  if (!m) return false;
  const mode = json.meshes[Number(m[1])].primitives[Number(m[2])].mode;
  return mode >= 0x80000000 && mode <= 0x800000FF;
};
const expected = (msg) => voxels && ((msg.code === 'VALUE_NOT_IN_RANGE' && voxelMode(msg.pointer)) || msg.code === 'MESH_PRIMITIVE_NO_POSITION');
validator.validateBytes(bytes, {maxIssues: 50})
  .then((report) => {
    const n = report.issues;
    const dropped = n.messages.filter(expected);
    for (const m of dropped) {
      if (m.severity === 0) n.numErrors -= 1;
      if (m.severity === 1) n.numWarnings -= 1;
    }
    const bad = n.messages.filter((m) => m.severity <= 1 && !expected(m));
    console.log(JSON.stringify({file, errors: n.numErrors, warnings: n.numWarnings, infos: n.numInfos,
                                hints: n.numHints, messages: bad, dropped: dropped.map((m) => m.code), info: report.info}));
    process.exit(n.numErrors + n.numWarnings > 0 ? 1 : 0);
  })
  .catch((e) => { console.error(`${file}: ${e}`); process.exit(2); });
