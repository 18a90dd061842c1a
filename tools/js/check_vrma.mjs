// Plays a VRM Animation that `vnect --vrma` wrote on the VRM avatar that `vnect avatar` wrote, the
// way VRM web apps do (@pixiv/three-vrm loads the avatar, @pixiv/three-vrm-animation turns the VRMA
// into a clip for it), and checks that no console error or warning comes up, the clip has one key
// per pose line, and, played to frame k, every humanoid bone of the avatar points from its joint to
// each child joint in the direction the pose line of frame k has (joints_3d_world), within
// TOLERANCE_DEG, at FRAMES frames spread over the clip. With `limbs`, only the bones with one child
// joint (limbs, spine, neck): an avatar keeps its own shape of the rigid groups (the hips' and the
// chest's children), so those point as the pose line's only on an avatar of the fitted proportions.
// Usage: node check_vrma.mjs AVATAR.vrm FILE.vrma POSES.jsonl TOLERANCE_DEG FRAMES [limbs]
import { AnimationMixer, LoopOnce, Vector3 } from 'three';
import { VRMLoaderPlugin } from '@pixiv/three-vrm';
import { VRMAnimationLoaderPlugin, createVRMAnimationClip } from '@pixiv/three-vrm-animation';
import {
  JOINT_NAMES, framesToCheck, loadGltfStrictly, loadProblems, readPoseLines,
} from './load_gltf_strictly.mjs';

const [avatarFile, vrmaFile, posesFile, toleranceArg, framesArg, limbsArg] = process.argv.slice(2);
const limbsOnly = limbsArg === 'limbs';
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
const checked = [];
if (vrm && vrmAnimation) {
  const clip = createVRMAnimationClip(vrmAnimation, vrm);
  for (const track of clip.tracks) {
    if (track.times.length !== poses.length) {
      problems.push(`${track.name}: ${track.times.length} keys for ${poses.length} pose lines`);
    }
  }
  // The avatar's joints by name: its humanoid bones' nodes and the leaves below them.
  const nodes = new Map();
  vrm.scene.traverse((o) => { if (JOINT_NAMES.includes(o.name)) nodes.set(o.name, o); });
  const bones = Object.entries(vrm.humanoid.humanBones).map(([bone, { node }]) => ({ bone, node }));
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
    const world = poses[k].joints_3d_world;
    for (const { bone, node } of bones) {
      const joint = JOINT_NAMES.indexOf(node.name);
      const children = node.children.filter((c) => JOINT_NAMES.includes(c.name));
      if (joint < 0 || children.length === 0) problems.push(`humanoid bone ${bone} is node ${node.name}`);
      if (limbsOnly && children.length > 1) continue;
      for (const child of children) {
        const from = node.getWorldPosition(new Vector3());
        const got = child.getWorldPosition(new Vector3()).sub(from).normalize();
        const c = JOINT_NAMES.indexOf(child.name);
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
console.log(`OK ${vrmaFile} on ${avatarFile}: ${bonesChecked / checked.length} bone directions at ` +
            `frames ${checked.join(', ')} within ${worstDeg.toFixed(3)}° of the pose lines`);
