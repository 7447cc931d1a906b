// Validates glTF/GLB files with the Khronos glTF validator (npm package
// gltf-validator, installed by `npm ci --prefix tests/cli`).
// Usage: node validate_gltf.js FILE...
// Prints one line per file: "FILE: errors E, warnings W, infos I, hints H"
// followed by the error and warning messages. Exit status: 0 when every file
// has no errors and no warnings, 1 otherwise, 77 (skip) when the validator
// package is not installed.
'use strict';
const fs = require('fs');
const path = require('path');

let validator;
try {
  validator = require(path.join(__dirname, 'node_modules', 'gltf-validator'));
} catch (e) {
  console.log('gltf-validator is not installed (run: npm ci --prefix tests/cli): ' + e.message);
  process.exit(77);
}

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
      fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) => {
        if (err) reject(err.toString()); else resolve(new Uint8Array(data));
      });
    }),
  });
  const i = report.issues;
  console.log(`${file}: errors ${i.numErrors}, warnings ${i.numWarnings}, infos ${i.numInfos}, ` +
              `hints ${i.numHints} (validator ${report.validatorVersion})`);
  for (const m of i.messages) {
    if (m.severity <= 1)
      console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer || ''}: ${m.message}`);
  }
  return i.numErrors === 0 && i.numWarnings === 0;
}

(async () => {
  let ok = true;
  for (const f of process.argv.slice(2)) {
    try {
      if (!(await validate(f))) ok = false;
    } catch (e) {
      console.log(`${f}: validator failed: ${e}`);
      ok = false;
    }
  }
  process.exit(ok ? 0 : 1);
})();
