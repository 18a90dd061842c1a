// Imports a BVH with three.js's BVHLoader, the way web viewers do, and fails on any console error
// or warning, or when the bone, track or frame counts are not what vnect writes.
// Usage: node check_bvh.mjs FILE.bvh EXPECTED_JOINTS EXPECTED_FRAMES
import { parseBvhStrictly } from './parse_bvh_strictly.mjs';

const [file, jointsArg, framesArg] = process.argv.slice(2);
if (!file || !jointsArg || !framesArg) {
  console.log('usage: node check_bvh.mjs FILE.bvh EXPECTED_JOINTS EXPECTED_FRAMES');
  process.exit(2);
}
const expectedJoints = Number(jointsArg);
const expectedFrames = Number(framesArg);

const { result, problems } = parseBvhStrictly(file);
if (result) {
  const joints = result.skeleton.bones.filter((b) => b.name !== 'ENDSITE');
  if (joints.length !== expectedJoints) {
    problems.push(`expected ${expectedJoints} joints, got ${joints.length}`);
  }
  if (new Set(joints.map((b) => b.name)).size !== joints.length) problems.push('joint names repeat');
  // One position and one quaternion track per joint.
  if (result.clip.tracks.length !== 2 * expectedJoints) {
    problems.push(`expected ${2 * expectedJoints} tracks, got ${result.clip.tracks.length}`);
  }
  for (const track of result.clip.tracks) {
    if (track.times.length !== expectedFrames) {
      problems.push(`${track.name}: expected ${expectedFrames} frames, got ${track.times.length}`);
      break;
    }
    if (!track.values.every(Number.isFinite)) problems.push(`${track.name}: non-finite values`);
  }
}
if (problems.length > 0) {
  console.log(`FAIL ${file}\n  ${problems.join('\n  ')}`);
  process.exit(1);
}
console.log(`OK ${file}: ${expectedJoints} joints, ${expectedFrames} frames, ` +
            `${result.clip.duration.toFixed(3)} s`);
