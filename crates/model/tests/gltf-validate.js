#!/usr/bin/env node
// Validates .glb files with the Khronos glTF validator (npm package `gltf-validator`).
// Usage: NODE_PATH=<dir>/node_modules node gltf-validate.js FILE.glb...
// Prints one line per file (errors, warnings); exits 1 when any file has an error.
'use strict';
const fs = require('fs');
let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.error('gltf-validate: the npm package gltf-validator is not installed (npm install gltf-validator; set NODE_PATH)');
  process.exit(3);
}
(async () => {
  let failed = false;
  for (const file of process.argv.slice(2)) {
    const bytes = new Uint8Array(fs.readFileSync(file));
    const report = await validator.validateBytes(bytes, { maxIssues: 100 });
    const { numErrors, numWarnings } = report.issues;
    console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings`);
    for (const m of report.issues.messages) {
      if (m.severity <= 1) console.log(`  ${['error', 'warning'][m.severity]} ${m.code}: ${m.message} (${m.pointer || ''})`);
    }
    if (numErrors > 0) failed = true;
  }
  process.exit(failed ? 1 : 0);
})().catch((e) => {
  console.error(`gltf-validate: ${e}`);
  process.exit(2);
});
