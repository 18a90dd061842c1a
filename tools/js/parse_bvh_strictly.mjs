// Parses a BVH with three.js's BVHLoader, the way web viewers do, and collects what a strict
// importer would complain about: console errors and warnings (BVHLoader reports malformed files
// there rather than throwing) and a parse that throws. Shared by the check_bvh*.mjs tools.
import { readFileSync } from 'node:fs';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';

// Returns {result, problems}: result is BVHLoader's {skeleton, clip}, or undefined if it threw.
// Console errors and warnings raised later (while the caller poses the skeleton) are added to
// the same problems list.
export function parseBvhStrictly(file) {
  const problems = [];
  for (const level of ['error', 'warn']) {
    const original = console[level];
    console[level] = (...args) => {
      problems.push(`console.${level}: ${args.join(' ')}`);
      original(...args);
    };
  }
  let result;
  try {
    result = new BVHLoader().parse(readFileSync(file, 'utf8'));
  } catch (e) {
    problems.push(`parse threw: ${e}`);
  }
  return { result, problems };
}
