#!/usr/bin/env node
// Runs the Khronos glTF validator on each file named on the command line and prints every
// issue it reports. Exits 0 when no file has an error, 1 when one has (or cannot be read or
// validated), 2 on bad usage. Warnings, infos and hints are printed but do not fail.
//
//   node tools/gltf-validator/validate.js model.glb [more.glb ...]
'use strict';

const fs = require('fs');
const path = require('path');

let validator;
try {
  validator = require('gltf-validator');
} catch (error) {
  console.error(`validate.js: the npm package 'gltf-validator' is missing (${error.code || error.message}).`);
  console.error(`Run scripts/setup-debian, or 'npm ci' in ${__dirname}.`);
  process.exit(1);
}

const kSeverities = ['error', 'warning', 'info', 'hint'];

async function validateFile(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    writeTimestamp: false,
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints ` +
              `(validator ${report.validatorVersion})`);
  for (const message of issues.messages) {
    const where = message.pointer ? ` at ${message.pointer}` : (message.offset !== undefined ? ` at byte ${message.offset}` : '');
    console.log(`  ${kSeverities[message.severity] || message.severity} ${message.code}${where}: ${message.message}`);
  }
  return issues.numErrors;
}

async function main() {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: node validate.js FILE.glb [FILE.glb ...]');
    return 2;
  }
  let failed = 0;
  for (const file of files) {
    try {
      if ((await validateFile(file)) > 0) ++failed;
    } catch (error) {
      console.log(`${file}: cannot validate: ${error && error.message ? error.message : error}`);
      ++failed;
    }
  }
  if (files.length > 1) console.log(`${files.length - failed} valid, ${failed} with errors`);
  return failed > 0 ? 1 : 0;
}

main().then((code) => process.exit(code));
