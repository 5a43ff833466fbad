// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
//
// Runs the Khronos glTF Validator (npm package gltf-validator) on one .glb or .gltf file,
// prints a summary and exits 1 when the report has errors (0 otherwise, 2 on bad usage or
// when the validator cannot be found or run).
//
//   node validate_gltf.mjs [--modules DIR] [--verbose] FILE
//
// Where gltf-validator is looked for, first match wins:
//   1. --modules DIR                           (DIR is a node_modules folder or its parent)
//   2. environment ENLIVEN_GLTF_VALIDATOR_MODULES (same meaning)
//   3. NODE_PATH and node's usual lookup from this script's folder.
// Install it with: npm install --no-save --no-package-lock gltf-validator@2.0.0-dev.3.10
// (in DIR, e.g. build/tools). --verbose also lists warnings, infos and hints.
// --json prints instead one line of JSON, {"numErrors": N, "errorCodes": [...]} (the codes
// of the errors, sorted, each once), and exits 0 whenever the validator ran: for callers
// that compare two reports (a bake must add no error its source did not have).

import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';

function usage(message) {
  if (message) console.error(`validate_gltf: ${message}`);
  console.error('usage: node validate_gltf.mjs [--modules DIR] [--verbose] [--json] FILE');
  process.exit(2);
}

let modulesDir = process.env.ENLIVEN_GLTF_VALIDATOR_MODULES || '';
let verbose = false;
let jsonOutput = false;
let file = '';
const args = process.argv.slice(2);
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--modules') {
    if (i + 1 >= args.length) usage('--modules needs a folder');
    modulesDir = args[++i];
  } else if (args[i] === '--verbose') {
    verbose = true;
  } else if (args[i] === '--json') {
    jsonOutput = true;
  } else if (args[i].startsWith('--')) {
    usage(`unknown option ${args[i]}`);
  } else if (!file) {
    file = args[i];
  } else {
    usage('only one file at a time');
  }
}
if (!file) usage('no file given');

// ES modules ignore NODE_PATH, so the package is loaded through a CommonJS require, which
// honours both an explicit search folder and NODE_PATH.
const require = createRequire(import.meta.url);
let validator;
try {
  const resolved = modulesDir
    ? require.resolve('gltf-validator', { paths: [path.resolve(modulesDir)] })
    : require.resolve('gltf-validator');
  validator = require(resolved);
} catch (e) {
  console.error(`validate_gltf: cannot load gltf-validator (${modulesDir ? `--modules ${modulesDir}` : 'NODE_PATH'}): ${e.message}`);
  process.exit(2);
}

let bytes;
try {
  bytes = new Uint8Array(fs.readFileSync(file));
} catch (e) {
  console.error(`validate_gltf: cannot read ${file}: ${e.message}`);
  process.exit(2);
}

// A .gltf may point at .bin files and images next to it.
const externalResourceFunction = (uri) =>
  new Promise((resolve, reject) => {
    const resource = path.resolve(path.dirname(file), decodeURIComponent(uri));
    fs.readFile(resource, (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
  });

let report;
try {
  report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,  // no limit
    externalResourceFunction,
  });
} catch (e) {
  console.error(`validate_gltf: the validator could not read ${file}: ${e}`);
  process.exit(2);
}

const issues = report.issues;
if (jsonOutput) {
  const codes = [...new Set(issues.messages.filter((m) => m.severity === 0).map((m) => m.code))];
  console.log(JSON.stringify({ numErrors: issues.numErrors, errorCodes: codes.sort() }));
  process.exit(0);
}
console.log(`${file}: validator ${report.validatorVersion}: ` +
            `numErrors ${issues.numErrors}, numWarnings ${issues.numWarnings}, ` +
            `numInfos ${issues.numInfos}, numHints ${issues.numHints}`);
const severities = ['error', 'warning', 'info', 'hint'];
for (const message of issues.messages) {
  if (message.severity !== 0 && !verbose) continue;
  const where = message.pointer ? ` at ${message.pointer}` : '';
  console.log(`  ${severities[message.severity] ?? message.severity} ${message.code}${where}: ${message.message}`);
}
process.exit(issues.numErrors > 0 ? 1 : 0);
