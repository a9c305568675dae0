// SPDX-License-Identifier: MIT
// node gltf_validate.js FILE.glb: Khronos' glTF validator (npm gltf-validator, installed by
// tools/install-deps.sh) over a file; prints the issue counts and every error and warning as
// JSON, exits 1 when there is an error or a warning.
const fs = require('fs');
const validator = require(process.env.OCAST_GLTF_VALIDATOR || '/usr/local/share/oceancast/gltf-validator');
const file = process.argv[2];
validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {maxIssues: 50})
  .then((report) => {
    const n = report.issues;
    const bad = n.messages.filter((m) => m.severity <= 1);
    console.log(JSON.stringify({file, errors: n.numErrors, warnings: n.numWarnings, infos: n.numInfos,
                                hints: n.numHints, messages: bad, info: report.info}));
    process.exit(n.numErrors + n.numWarnings > 0 ? 1 : 0);
  })
  .catch((e) => { console.error(`${file}: ${e}`); process.exit(2); });
