// Plays a VRM Animation that `vnect --vrma` wrote on the VRM avatar that `vnect avatar` wrote, the
// way VRM web apps do (@pixiv/three-vrm loads the avatar, @pixiv/three-vrm-animation turns the VRMA
// into a clip for it), and checks that no console error or warning comes up, the clip has one key
// per pose line, the VRM Animation maps every humanoid bone the avatar has, and, played to frame
// k, every humanoid bone of the avatar (the fingers' too, with a fit with hands) points from its
// joint to each child joint in the direction the pose line of frame k has (its world joints,
// load_gltf_strictly.mjs), within TOLERANCE_DEG, at FRAMES frames spread over the clip. A VRM
// Animation carries rotations and an avatar keeps its own shape, so the rigid groups (the hips',
// the chest's and the hands' children) point as the pose line's only on an avatar of the fitted
// proportions: `vnect avatar --skeleton-of FILE.vrma`.
// Usage: node check_vrma.mjs AVATAR.vrm FILE.vrma POSES.jsonl TOLERANCE_DEG FRAMES
import { AnimationMixer, LoopOnce, Vector3 } from 'three';
import { VRMLoaderPlugin } from '@pixiv/three-vrm';
import { VRMAnimationLoaderPlugin, createVRMAnimationClip } from '@pixiv/three-vrm-animation';
import {
  JOINT_NAMES, framesToCheck, loadGltfStrictly, loadProblems, readPoseLines, worldJoints,
} from './load_gltf_strictly.mjs';

const [avatarFile, vrmaFile, posesFile, toleranceArg, framesArg] = process.argv.slice(2);
if (!avatarFile || !vrmaFile || !posesFile || !toleranceArg || !framesArg) {
  console.log('usage: node check_vrma.mjs AVATAR.vrm FILE.vrma POSES.jsonl TOLERANCE_DEG FRAMES');
  process.exit(2);
}
const toleranceDeg = Number(toleranceArg);
const poses = readPoseLines(posesFile);
const problems = loadProblems();
const avatar = await loadGltfStrictly(avatarFile, [(parser) => new VRMLoaderPlugin(parser)]);
const animation = await loadGltfStrictly(vrmaFile, [(parser) => new VRMAnimationLoaderPlugin(parser)]);
const vrm = avatar?.userData.vrm;
const vrmAnimation = animation?.userData.vrmAnimations?.[0];
if (avatar && !vrm) problems.push(`${avatarFile}: no VRM in it`);
if (vrm && vrm.meta.metaVersion !== '1') problems.push(`${avatarFile}: VRM ${vrm.meta.metaVersion}, not 1.0`);
if (animation && !vrmAnimation) problems.push(`${vrmaFile}: no VRM Animation in it`);
let worstDeg = 0;
let bonesChecked = 0;
let humanoidBones = 0;
const checked = [];
if (vrm && vrmAnimation) {
  const clip = createVRMAnimationClip(vrmAnimation, vrm);
  for (const track of clip.tracks) {
    if (track.times.length !== poses.length) {
      problems.push(`${track.name}: ${track.times.length} keys for ${poses.length} pose lines`);
    }
  }
  const bones = Object.entries(vrm.humanoid.humanBones).map(([bone, { node }]) => ({ bone, node }));
  humanoidBones = bones.length;
  const animated = new Set(vrmAnimation.humanoidTracks.rotation.keys());
  for (const { bone } of bones) {
    if (!animated.has(bone)) problems.push(`${vrmaFile}: no rotation track for the avatar's ${bone}`);
  }
  const frameTime = clip.tracks[0].times.length > 1 ? clip.tracks[0].times[1] : 0;
  const mixer = new AnimationMixer(vrm.scene);
  // Played once and held at the end: a looping action is back at its first key at the last.
  mixer.clipAction(clip).setLoop(LoopOnce).play().clampWhenFinished = true;
  const frames = framesToCheck(poses, Number(framesArg));
  if (frames.length < Number(framesArg)) problems.push(`only ${frames.length} pose lines have world joints`);
  for (const k of frames) {
    mixer.setTime(k * frameTime);
    vrm.update(0);  // Normalized bones onto the model's bones.
    vrm.scene.updateMatrixWorld(true);
    const world = worldJoints(poses[k]);
    for (const { bone, node } of bones) {
      const joint = JOINT_NAMES.indexOf(node.name);
      const children = node.children.filter((c) => JOINT_NAMES.includes(c.name));
      if (joint < 0 || children.length === 0) problems.push(`humanoid bone ${bone} is node ${node.name}`);
      for (const child of children) {
        const from = node.getWorldPosition(new Vector3());
        const got = child.getWorldPosition(new Vector3()).sub(from).normalize();
        const c = JOINT_NAMES.indexOf(child.name);
        if (!world[c]) { problems.push(`frame ${k}: the pose line has no ${child.name}`); continue; }
        const want = new Vector3(...world[c]).sub(new Vector3(...world[joint])).normalize();
        const deg = (got.angleTo(want) * 180) / Math.PI;
        worstDeg = Math.max(worstDeg, deg);
        bonesChecked += 1;
        if (!(deg <= toleranceDeg)) problems.push(`frame ${k} ${bone} → ${child.name}: ${deg.toFixed(2)}° off`);
      }
    }
    checked.push(k);
  }
}
if (problems.length > 0) {
  console.log(`FAIL ${vrmaFile} on ${avatarFile}\n  ${problems.slice(0, 20).join('\n  ')}`);
  process.exit(1);
}
console.log(`OK ${vrmaFile} on ${avatarFile}: ${humanoidBones} humanoid bones, ` +
            `${bonesChecked / checked.length} bone directions at ` +
            `frames ${checked.join(', ')} within ${worstDeg.toFixed(3)}° of the pose lines`);
