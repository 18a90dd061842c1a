// Imports a BVH with three.js's BVHLoader and checks that every joint named in EXPECTED.json is a
// bone and, posed at the clip's last frame, lies where vnect put it (BVH units), within TOLERANCE.
// Fails on any console error or warning. Usage:
//   node check_bvh_joints.mjs FILE.bvh EXPECTED.json TOLERANCE
// EXPECTED.json: {"frames": N, "joints": {"name": [x, y, z], ...}} (every joint of the file).
import { readFileSync } from 'node:fs';
import { Quaternion, Vector3 } from 'three';
import { parseBvhStrictly } from './parse_bvh_strictly.mjs';

const [file, expectedFile, toleranceArg] = process.argv.slice(2);
if (!file || !expectedFile || !toleranceArg) {
  console.log('usage: node check_bvh_joints.mjs FILE.bvh EXPECTED.json TOLERANCE');
  process.exit(2);
}
const expected = JSON.parse(readFileSync(expectedFile, 'utf8'));
const tolerance = Number(toleranceArg);

const { result, problems } = parseBvhStrictly(file);
let worst = 0;
if (result) {
  const bones = new Map(result.skeleton.bones.filter((b) => b.name !== 'ENDSITE').map((b) => [b.name, b]));
  const names = Object.keys(expected.joints);
  if (bones.size !== names.length) problems.push(`expected ${names.length} joints, got ${bones.size}`);
  // Pose every bone at the last frame from its tracks (what an AnimationMixer would apply).
  const last = expected.frames - 1;
  for (const track of result.clip.tracks) {
    const [name, property] = track.name.split('.');
    const bone = bones.get(name);
    if (!bone) continue;
    if (track.times.length !== expected.frames) {
      problems.push(`${track.name}: expected ${expected.frames} frames, got ${track.times.length}`);
    }
    if (property === 'position') bone.position.fromArray(track.values, 3 * last);
    if (property === 'quaternion') bone.quaternion.copy(new Quaternion().fromArray(track.values, 4 * last));
  }
  result.skeleton.bones[0].updateMatrixWorld(true);
  for (const name of names) {
    const bone = bones.get(name);
    if (!bone) {
      problems.push(`joint ${name} is missing`);
      continue;
    }
    const position = bone.getWorldPosition(new Vector3());
    const error = position.distanceTo(new Vector3(...expected.joints[name]));
    worst = Math.max(worst, error);
    if (!(error <= tolerance)) problems.push(`${name}: ${error.toFixed(4)} from where vnect put it`);
  }
}
if (problems.length > 0) {
  console.log(`FAIL ${file}\n  ${problems.join('\n  ')}`);
  process.exit(1);
}
console.log(`OK ${file}: ${Object.keys(expected.joints).length} joints at their positions ` +
            `(worst ${worst.toExponential(2)} units)`);
