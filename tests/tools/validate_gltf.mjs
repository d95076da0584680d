// Runs the Khronos glTF-Validator (npm package gltf-validator) on each file named and prints one
// JSON report per line: {"file", "errors", "warnings", "infos", "hints", "messages": [...]}.
//
//   node validate_gltf.mjs FILE...
//   node validate_gltf.mjs --serve
//
// With --serve it validates many batches in this one process: each line of stdin a JSON list of
// files, answered by one line, {"reports": [one report a file]}, or {"failed": the error}.
// Starting node and loading the validator is most of the cost of a small file (0.3 s).
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { createInterface } from "node:readline";

const require = createRequire(import.meta.url);
const validator = require("gltf-validator");

async function validate(file) {
  const report = await validator.validateBytes(new Uint8Array(readFileSync(file)), {
    uri: file,
    maxIssues: 200,
  });
  const issues = report.issues;
  return {
    file,
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    hints: issues.numHints,
    messages: issues.messages.map((m) => `${m.code} ${m.pointer ?? ""} ${m.message}`),
  };
}

if (process.argv[2] === "--serve") {
  for await (const line of createInterface({ input: process.stdin })) {
    if (!line.trim()) continue;
    const [files] = JSON.parse(line);
    let answer;
    try {
      const reports = [];
      for (const file of files) reports.push(await validate(file));
      answer = { reports };
    } catch (error) {
      answer = { failed: String(error && error.stack || error) };
    }
    console.log(JSON.stringify(answer));
  }
} else {
  for (const file of process.argv.slice(2)) {
    console.log(JSON.stringify(await validate(file)));
  }
}
