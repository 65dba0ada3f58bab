// Validates a .glb with the Khronos glTF Validator; prints its report's issue counts and
// messages as one JSON object. Exit 0 when the file was read, whatever it found.
//   node tests/gltf/validate.mjs FILE.glb
import { readFileSync } from 'node:fs';
import validator from 'gltf-validator';

const file = process.argv[2];
const report = await validator.validateBytes(new Uint8Array(readFileSync(file)), { maxIssues: 100 });
const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
console.log(JSON.stringify({ numErrors, numWarnings, numInfos, numHints, messages: messages.map((m) => `${m.code} ${m.pointer ?? ''} ${m.message}`) }));
