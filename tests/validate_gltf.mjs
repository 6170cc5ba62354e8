// Validates glTF files with the Khronos glTF validator (npm package gltf-validator, installed
// by third_party/setup.sh into BUILD/node). Exits 1 if any file has an issue of severity error
// (0), printing every issue of every file; warnings are printed too but do not fail.
//
// usage: node tests/validate_gltf.mjs [--validator DIR]... FILE.glb...
//   --validator DIR  a folder holding node_modules/gltf-validator; the first that has it is
//                    used (several may be given: the build's own, then the default build's)
import { createRequire } from "node:module";
import { existsSync, readFileSync } from "node:fs";
import path from "node:path";

const dirs = [];
const files = [];
const argv = process.argv.slice(2);
for (let i = 0; i < argv.length; ++i) {
  if (argv[i] === "--validator") dirs.push(argv[++i]);
  else files.push(argv[i]);
}
if (files.length === 0) {
  console.error("validate_gltf: no files given");
  process.exit(2);
}

const home = dirs.find((d) => existsSync(path.join(d, "node_modules", "gltf-validator", "package.json")));
if (!home) {
  console.error(
    "validate_gltf: the npm package gltf-validator is not installed (looked in " +
      (dirs.length ? dirs.join(", ") : "no folder") +
      "); run third_party/setup.sh, which installs it into BUILD/node",
  );
  process.exit(1);
}
const require = createRequire(path.join(path.resolve(home), "package.json"));
const validator = require("gltf-validator");
const severities = ["error", "warning", "info", "hint"];

let failed = false;
for (const file of files) {
  let bytes;
  try {
    bytes = new Uint8Array(readFileSync(file));
  } catch (e) {
    console.error(`${file}: cannot read: ${e.message}`);
    failed = true;
    continue;
  }
  let report;
  try {
    report = await validator.validateBytes(bytes, { uri: path.basename(file), maxIssues: 0 });
  } catch (e) {
    console.error(`${file}: the validator refused it: ${e}`);
    failed = true;
    continue;
  }
  const issues = report.issues;
  console.log(
    `${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ${issues.numInfos} infos, ` +
      `${issues.numHints} hints (gltf-validator ${validator.version()})`,
  );
  for (const m of issues.messages) {
    if (m.severity > 1) continue;
    console.log(`  ${severities[m.severity]} ${m.code} at ${m.pointer ?? "?"}: ${m.message}`);
  }
  if (issues.numErrors > 0) failed = true;
}
process.exit(failed ? 1 : 0);
