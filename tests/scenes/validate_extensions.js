// Checks the OBSCURA_* JSON Schemas (docs/extensions/*/schema/) with an outside validator, ajv
// (npm ajv@8, which tools/run-tests.sh installs into build/node_modules):
//  - every extension object of every scene in scenes/, of the extensions' examples and of the
//    good test data (tests/data/**, except tests/data/bad) validates;
//  - every bad-input case of tests/data/bad/cases.json that is a schema matter (its expected path
//    is inside an OBSCURA_* object: an unknown field, a wrong enum, a value out of range, a wrong
//    type or count) fails with an error at the expected JSON path;
//  - the other bad cases naming an OBSCURA_* path (an index that does not exist, two extensions
//    that cannot be combined: rules only the loader can check) validate, so the schemas are not
//    stricter than the contract.
// Usage: node validate_extensions.js NODE_MODULES SOURCE_DIR
const fs = require('fs');
const path = require('path');
const Ajv = require(path.resolve(process.argv[2], 'ajv'));
const root = process.argv[3];

const ajv = new Ajv({ allErrors: true, strict: true, strictRequired: false }) // required inside oneOf names the parent's properties;
const materialExtensions = ['OBSCURA_texgen', 'OBSCURA_bump', 'OBSCURA_texture_shading'];
const validators = {};
for (const name of [...materialExtensions, 'OBSCURA_environment']) {
  const dir = path.join(root, 'docs', 'extensions', name, 'schema');
  const files = fs.readdirSync(dir).filter((f) => f.endsWith('.schema.json'));
  if (files.length !== 1) throw new Error(`${dir}: expected one schema, found ${files.length}`);
  validators[name] = ajv.compile(JSON.parse(fs.readFileSync(path.join(dir, files[0]), 'utf8')));
}

// A .gltf's JSON, or a .glb's JSON chunk; null where it is not JSON (some bad inputs).
function gltfJson(file) {
  const bytes = fs.readFileSync(file);
  let text = bytes.toString('utf8');
  if (bytes.length >= 20 && bytes.toString('latin1', 0, 4) === 'glTF') {
    const length = bytes.readUInt32LE(12);
    if (bytes.toString('latin1', 16, 20) !== 'JSON' || 20 + length > bytes.length) return null;
    text = bytes.toString('utf8', 20, 20 + length);
  }
  try {
    const doc = JSON.parse(text);
    return doc !== null && typeof doc === 'object' && !Array.isArray(doc) ? doc : null;
  } catch (e) {
    return null;
  }
}

// "/s/plane/1" under "materials[0].extensions.OBSCURA_texgen" -> "materials[0]....OBSCURA_texgen.s.plane[1]"
function dotted(base, pointer) {
  let out = base;
  for (const raw of pointer.split('/').slice(1)) {
    const part = raw.replace(/~1/g, '/').replace(/~0/g, '~');
    out += /^\d+$/.test(part) ? `[${part}]` : `.${part}`;
  }
  return out;
}

// Every error of every OBSCURA_* object in a document: { path, paths (where it may be reported), text }.
function extensionErrors(doc) {
  const objects = [];
  (Array.isArray(doc.materials) ? doc.materials : []).forEach((m, i) => {
    const ext = m && m.extensions;
    if (!ext || typeof ext !== 'object') return;
    for (const name of materialExtensions)
      if (name in ext) objects.push([name, ext[name], `materials[${i}].extensions.${name}`]);
  });
  if (doc.extensions && typeof doc.extensions === 'object' && 'OBSCURA_environment' in doc.extensions)
    objects.push(['OBSCURA_environment', doc.extensions.OBSCURA_environment, 'extensions.OBSCURA_environment']);
  const errors = [];
  for (const [name, value, base] of objects) {
    const validate = validators[name];
    if (validate(value)) continue;
    for (const e of validate.errors) {
      const at = dotted(base, e.instancePath);
      const paths = [at];
      for (const key of ['additionalProperty', 'missingProperty', 'property'])
        if (e.params && typeof e.params[key] === 'string') paths.push(`${at}.${e.params[key]}`);
      errors.push({ paths, text: `${at}: ${e.message} (${e.schemaPath}, ${JSON.stringify(e.params)})` });
    }
  }
  return errors;
}

let failed = 0;
function check(ok, message) {
  if (!ok) {
    failed++;
    console.log('FAIL ' + message);
  }
}

// The good files.
function gltfFilesUnder(dir, skip) {
  const out = [];
  for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
    const full = path.join(dir, entry.name);
    if (entry.isDirectory()) {
      if (full !== skip) out.push(...gltfFilesUnder(full, skip));
    } else if (/\.(gltf|glb)$/.test(entry.name)) {
      out.push(full);
    }
  }
  return out.sort();
}
const good = [
  ...gltfFilesUnder(path.join(root, 'scenes')),
  ...gltfFilesUnder(path.join(root, 'docs', 'extensions')),
  ...gltfFilesUnder(path.join(root, 'tests', 'data'), path.join(root, 'tests', 'data', 'bad')),
];
let withExtensions = 0;
for (const file of good) {
  const rel = path.relative(root, file);
  const doc = gltfJson(file);
  check(doc !== null, `${rel}: not a glTF JSON document`);
  if (doc === null) continue;
  if (JSON.stringify(doc).includes('"OBSCURA_')) withExtensions++;
  const errors = extensionErrors(doc);
  check(errors.length === 0, `${rel}: ${errors.length} schema errors:\n  ${errors.map((e) => e.text).join('\n  ')}`);
}
console.log(`${good.length} good files (${withExtensions} with OBSCURA_* extensions) checked`);
check(withExtensions >= 20, `only ${withExtensions} good files use OBSCURA_* extensions`);

// The bad cases. The loader reports these where the schema reports them differently: the rule
// a schema states at the object that holds both fields.
const reportedAt = {
  'env_background_environment_no_source.gltf': 'extensions.OBSCURA_environment.source', // "environment" needs a source
};
const loaderOnly = /does not exist|cannot be combined/;
const bad = JSON.parse(fs.readFileSync(path.join(root, 'tests', 'data', 'bad', 'cases.json'), 'utf8'));
let schemaCases = 0;
let loaderCases = 0;
for (const c of bad) {
  const where = c.expect[1] || '';
  if (!/^(materials\[\d+\]\.extensions\.OBSCURA_|extensions\.OBSCURA_environment)/.test(where)) continue;
  const doc = gltfJson(path.join(root, 'tests', 'data', 'bad', c.file));
  check(doc !== null, `bad/${c.file}: not a glTF JSON document`);
  if (doc === null) continue;
  const errors = extensionErrors(doc);
  if (c.expect.some((e) => loaderOnly.test(e))) {
    loaderCases++;
    check(errors.length === 0, `bad/${c.file} (a loader rule): the schemas reject it:\n  ${errors.map((e) => e.text).join('\n  ')}`);
    continue;
  }
  schemaCases++;
  const expected = reportedAt[c.file] || where;
  check(errors.some((e) => e.paths.includes(expected)),
    `bad/${c.file}: no schema error at ${expected}; got:\n  ${errors.map((e) => e.text).join('\n  ') || '(none)'}`);
}
console.log(`${schemaCases} bad cases refused by the schemas at their path, ${loaderCases} left to the loader`);
check(schemaCases >= 50, `only ${schemaCases} bad cases are schema matters`);
console.log(failed ? `${failed} failed` : 'all passed');
process.exit(failed ? 1 : 0);
