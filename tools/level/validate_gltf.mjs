// Runs the Khronos glTF validator on each file given and prints its issues.
// Exit codes: 0 every file has 0 errors; 1 some file has errors, cannot be read, or the
// gltf-validator package is not installed (an install error, not a reason to skip);
// 2 bad usage. The CTest skips only when node itself is missing.
//
//   node tools/level/validate_gltf.mjs assets/levels/*.gltf
//
// The package comes from tools/level/package-lock.json: npm ci --prefix tools/level
import { readFile } from "node:fs/promises";
import path from "node:path";

let validator;
try {
    validator = await import("gltf-validator");
} catch (error) {
    console.error("validate_gltf: the gltf-validator package is missing; run: npm ci --prefix tools/level");
    process.exit(1);
}

const files = process.argv.slice(2);
if (files.length === 0) {
    console.error("usage: node validate_gltf.mjs FILE.gltf|FILE.glb...");
    process.exit(2);
}

const severityNames = ["error", "warning", "info", "hint"];
let failed = false;
for (const file of files) {
    let report;
    try {
        const bytes = new Uint8Array(await readFile(file));
        report = await validator.validateBytes(bytes, {
            uri: path.basename(file),
            maxIssues: 200,
            // Levels embed everything as data URIs; an external reference is a mistake.
            externalResourceFunction: (uri) => Promise.reject(`external resource '${uri}' (levels embed their data)`),
        });
    } catch (error) {
        console.error(`${file}: cannot validate: ${error}`);
        failed = true;
        continue;
    }
    const counts = report.issues;
    console.log(`${file}: ${counts.numErrors} errors, ${counts.numWarnings} warnings, ${counts.numInfos} infos, ${counts.numHints} hints`);
    for (const message of counts.messages) {
        console.log(`  ${severityNames[message.severity] ?? message.severity} ${message.code} at ${message.pointer ?? "-"}: ${message.message}`);
    }
    if (counts.numErrors > 0) failed = true;
}
process.exit(failed ? 1 : 0);
