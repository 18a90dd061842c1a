// Imports a BVH with three.js's BVHLoader, plays it with an AnimationMixer as a web viewer (or
// Blender) would, and measures in every frame the lowest of the foot joints (r_ankle, r_toe,
// l_ankle, l_toe) in the scene's frame: the share of frames in which it is within TOLERANCE_CM of
// the grid (y = 0) must be at least MIN_FRACTION.
// Usage: node check_bvh_floor.mjs FILE.bvh MIN_FRACTION [TOLERANCE_CM=3]
// Exit 0 = holds, 1 = it does not (the measured share is printed either way), 2 = usage.
import * as THREE from 'three';
import { parseBvhStrictly } from './parse_bvh_strictly.mjs';

const [file, fractionArg, toleranceArg] = process.argv.slice(2);
if (!file || !fractionArg) {
  console.log('usage: node check_bvh_floor.mjs FILE.bvh MIN_FRACTION [TOLERANCE_CM=3]');
  process.exit(2);
}
const minFraction = Number(fractionArg);
const toleranceCm = toleranceArg === undefined ? 3 : Number(toleranceArg);
const FEET = ['r_ankle', 'r_toe', 'l_ankle', 'l_toe'];

const { result, problems } = parseBvhStrictly(file);
if (!result || problems.length > 0) {
  console.log(`FAIL ${file}: ${problems.join('; ')}`);
  process.exit(1);
}
const scene = new THREE.Group();
scene.add(result.skeleton.bones[0]);
const feet = FEET.map(name => result.skeleton.bones.find(b => b.name === name));
if (feet.some(b => !b)) {
  console.log(`FAIL ${file}: the BVH lacks one of ${FEET.join(', ')}`);
  process.exit(1);
}
const mixer = new THREE.AnimationMixer(scene);
const action = mixer.clipAction(result.clip);
action.setLoop(THREE.LoopOnce, 1);
action.clampWhenFinished = true;
action.play();
const times = result.clip.tracks[0].times;
const position = new THREE.Vector3();
let onFloor = 0;
const lowest = [];
for (const t of times) {
  mixer.setTime(t);
  scene.updateMatrixWorld(true);
  const y = Math.min(...feet.map(b => b.getWorldPosition(position).y));
  lowest.push(y);
  if (Math.abs(y) <= toleranceCm) ++onFloor;
}
const fraction = onFloor / times.length;
const sorted = [...lowest].sort((a, b) => a - b);
const at = q => sorted[Math.round(q * (sorted.length - 1))].toFixed(1);
console.log(`${file}: lowest foot joint within ${toleranceCm} cm of the grid in ${onFloor} of ` +
            `${times.length} frames (${(100 * fraction).toFixed(1)} %); ` +
            `its height p5 ${at(0.05)}, median ${at(0.5)}, p95 ${at(0.95)} cm`);
if (fraction < minFraction) {
  console.log(`FAIL: expected at least ${(100 * minFraction).toFixed(1)} %`);
  process.exit(1);
}
console.log('OK');
