// Runs the Khronos glTF Validator (npm gltf-validator) on binary glTF files and fails on any error
// or warning it reports (infos, e.g. "extension not validated" for VRMC_vrm, are printed only).
// Usage: node validate_gltf.mjs FILE.glb|.vrm|.vrma ...
import { readFileSync } from 'node:fs';
import validator from 'gltf-validator';

const files = process.argv.slice(2);
if (files.length === 0) {
  console.log('usage: node validate_gltf.mjs FILE...');
  process.exit(2);
}
let failed = false;
for (const file of files) {
  const { issues } = await validator.validateBytes(new Uint8Array(readFileSync(file)));
  const bad = issues.numErrors + issues.numWarnings > 0;
  failed ||= bad;
  console.log(`${bad ? 'FAIL' : 'OK'} ${file}: glTF Validator ${issues.numErrors} errors, ` +
              `${issues.numWarnings} warnings, ${issues.numInfos} infos`);
  for (const m of issues.messages.filter((m) => m.severity <= 1 || bad)) {
    console.log(`  ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  }
}
process.exit(failed ? 1 : 0);
