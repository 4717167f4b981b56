// Runs the Khronos glTF validator (npm gltf-validator) over every .gltf and .glb in a folder;
// exits non-zero if any reports an error. Usage: node validate_scenes.js NODE_MODULES SCENES_DIR
const fs = require('fs');
const path = require('path');
const validator = require(path.join(process.argv[2], 'gltf-validator'));
const dir = process.argv[3];

async function main() {
  const files = fs.readdirSync(dir).filter((f) => f.endsWith('.gltf') || f.endsWith('.glb')).sort();
  if (files.length === 0) throw new Error('no scenes in ' + dir);
  let failed = 0;
  for (const file of files) {
    const full = path.join(dir, file);
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(full)), {
      uri: file,
      maxIssues: 50,
      externalResourceFunction: (uri) =>
        new Promise((resolve, reject) => {
          const p = path.resolve(dir, decodeURIComponent(uri));
          fs.readFile(p, (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
        }),
    });
    const n = report.issues;
    console.log(`${file}: ${n.numErrors} errors, ${n.numWarnings} warnings, ${n.numInfos} infos`);
    for (const m of n.messages.filter((m) => m.severity === 0)) console.log(`  error ${m.code} at ${m.pointer}: ${m.message}`);
    for (const m of n.messages.filter((m) => m.severity === 1)) console.log(`  warning ${m.code} at ${m.pointer}: ${m.message}`);
    if (n.numErrors > 0) failed++;
  }
  console.log(`${files.length - failed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}
main().catch((e) => { console.error(e); process.exit(2); });
