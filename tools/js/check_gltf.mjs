// Loads a glTF that `vnect --gltf` wrote with three.js's GLTFLoader and checks it is what vnect
// means to write: no console error or warning, one SkinnedMesh whose skin's joints are the
// skeleton's (joint ids in order, named by vnect's joint names: the body's 21, and the fingers' 40
// when the pose lines have fitted hands), one AnimationClip with one key per pose line and joint;
// and, played by an AnimationMixer to frame k, every skin joint, body and fingers, lies where the
// pose line of frame k puts it in the floor frame (mm; load_gltf_strictly.mjs, worldJoints), within
// TOLERANCE_MM, at FRAMES frames spread over the clip. Usage: node check_gltf.mjs FILE.glb POSES.jsonl TOLERANCE_MM FRAMES
import { AnimationMixer, LoopOnce, SkinnedMesh, Vector3 } from 'three';
import {
  BODY_JOINT_NAMES, JOINT_NAMES, framesToCheck, loadGltfStrictly, loadProblems, readPoseLines,
  worldJoints,
} from './load_gltf_strictly.mjs';

const [file, posesFile, toleranceArg, framesArg] = process.argv.slice(2);
if (!file || !posesFile || !toleranceArg || !framesArg) {
  console.log('usage: node check_gltf.mjs FILE.glb POSES.jsonl TOLERANCE_MM FRAMES');
  process.exit(2);
}
const toleranceMm = Number(toleranceArg);
const poses = readPoseLines(posesFile);
const jointNames = poses.some((p) => p.hand_joints_3d_global) ? JOINT_NAMES : BODY_JOINT_NAMES;
const problems = loadProblems();
const gltf = await loadGltfStrictly(file);
let worstMm = 0;
const checked = [];
if (gltf) {
  const meshes = [];
  gltf.scene.traverse((o) => { if (o instanceof SkinnedMesh) meshes.push(o); });
  if (meshes.length !== 1) problems.push(`expected one SkinnedMesh, got ${meshes.length}`);
  if (gltf.animations.length !== 1) problems.push(`expected one AnimationClip, got ${gltf.animations.length}`);
  const mesh = meshes[0];
  const clip = gltf.animations[0];
  if (mesh && clip) {
    const bones = mesh.skeleton.bones;
    const names = bones.map((b) => b.name);
    if (names.join() !== jointNames.join()) problems.push(`skin joints: ${names.join()}`);
    // The root's translation and every joint's rotation.
    if (clip.tracks.length !== 1 + jointNames.length) {
      problems.push(`expected ${1 + jointNames.length} tracks, got ${clip.tracks.length}`);
    }
    for (const track of clip.tracks) {
      if (track.times.length !== poses.length) {
        problems.push(`${track.name}: ${track.times.length} keys for ${poses.length} pose lines`);
      }
    }
    const frameTime = clip.tracks[0].times.length > 1 ? clip.tracks[0].times[1] : 0;
    const mixer = new AnimationMixer(gltf.scene);
    // Played once and held at the end: a looping action is back at its first key at the last.
    mixer.clipAction(clip).setLoop(LoopOnce).play().clampWhenFinished = true;
    const frames = framesToCheck(poses, Number(framesArg));
    if (frames.length < Number(framesArg)) problems.push(`only ${frames.length} pose lines have world joints`);
    for (const k of frames) {
      mixer.setTime(k * frameTime);
      gltf.scene.updateMatrixWorld(true);
      const world = worldJoints(poses[k]);
      if (world.length !== bones.length) problems.push(`frame ${k}: ${world.length} joints in the pose line`);
      bones.forEach((bone, j) => {
        const mm = bone.getWorldPosition(new Vector3()).multiplyScalar(1000);
        const error = mm.distanceTo(new Vector3(...(world[j] ?? [NaN, NaN, NaN])));
        worstMm = Math.max(worstMm, error);
        if (!(error <= toleranceMm)) problems.push(`frame ${k} ${bone.name}: ${error.toFixed(3)} mm off`);
      });
      checked.push(k);
    }
  }
}
if (problems.length > 0) {
  console.log(`FAIL ${file}\n  ${problems.slice(0, 20).join('\n  ')}`);
  process.exit(1);
}
console.log(`OK ${file}: one SkinnedMesh, one clip of ${poses.length} keys; all ${jointNames.length} ` +
            `joints at frames ${checked.join(', ')} within ${worstMm.toFixed(4)} mm of the pose lines`);
