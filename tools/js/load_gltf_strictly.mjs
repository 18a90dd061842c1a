// Loads a binary glTF (.glb, .vrm, .vrma) with three.js's GLTFLoader, the way web viewers do, and
// collects what a strict importer would complain about: console errors and warnings (GLTFLoader
// and the VRM plugins report doubtful files there) and a load that fails. Shared by the
// check_gltf / check_vrma tools.
import { readFileSync } from 'node:fs';
import { Matrix3, Vector3 } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

// vnect's joint names by joint id (docs/data_formats.md): the body's 21 (a pose line's joint
// arrays), then, for a fit with hands, the right hand's 20 and the left's (hand_joints_3d_global;
// skeleton/hand_topology.h).
export const BODY_JOINT_NAMES = [
  'head_top', 'neck', 'r_shoulder', 'r_elbow', 'r_wrist', 'l_shoulder', 'l_elbow', 'l_wrist',
  'r_hip', 'r_knee', 'r_ankle', 'l_hip', 'l_knee', 'l_ankle', 'pelvis', 'spine', 'head',
  'r_hand', 'l_hand', 'r_toe', 'l_toe'];
const HAND_JOINT_NAMES = ['thumb_cmc', 'thumb_mcp', 'thumb_ip', 'thumb_tip'].concat(
  ...['index', 'middle', 'ring', 'pinky'].map((f) => ['mcp', 'pip', 'dip', 'tip'].map((j) => `${f}_${j}`)));
export const JOINT_NAMES = BODY_JOINT_NAMES.concat(
  HAND_JOINT_NAMES.map((n) => `r_${n}`), HAND_JOINT_NAMES.map((n) => `l_${n}`));

const problems = [];
for (const level of ['error', 'warn']) {
  const original = console[level];
  console[level] = (...args) => {
    problems.push(`console.${level}: ${args.join(' ')}`);
    original(...args);
  };
}

// The problems of every load so far, and of what the caller did afterwards.
export function loadProblems() {
  return problems;
}

// Resolves to GLTFLoader's result, or undefined (the reason in loadProblems()). `plugins`: parser
// plugin factories, e.g. (parser) => new VRMLoaderPlugin(parser).
export async function loadGltfStrictly(file, plugins = []) {
  const loader = new GLTFLoader();
  for (const plugin of plugins) loader.register(plugin);
  const bytes = readFileSync(file);
  const data = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  try {
    return await loader.parseAsync(data, '');
  } catch (e) {
    problems.push(`${file}: load failed: ${e}`);
    return undefined;
  }
}

// The pose lines of a JSON Lines file.
export function readPoseLines(file) {
  return readFileSync(file, 'utf8').split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));
}

// The floor-frame rotation R and translation t (world = R·camera + t) of a pose line: the rigid
// motion that takes its joints_3d_global onto its joints_3d_world (the same 21 points; least
// squares: the polar factor of their cross-covariance, by Newton's iteration).
function worldFromCamera(pose) {
  const camera = pose.joints_3d_global.map((p) => new Vector3(...p));
  const world = pose.joints_3d_world.map((p) => new Vector3(...p));
  const mean = (points) => points.reduce((s, p) => s.add(p), new Vector3()).divideScalar(points.length);
  const [cameraMean, worldMean] = [mean(camera), mean(world)];
  const h = new Array(9).fill(0);  // Σ (w − w̄)(c − c̄)ᵀ, row-major.
  camera.forEach((c, i) => {
    const [dc, dw] = [c.clone().sub(cameraMean).toArray(), world[i].clone().sub(worldMean).toArray()];
    for (let r = 0; r < 3; ++r) for (let k = 0; k < 3; ++k) h[3 * r + k] += dw[r] * dc[k];
  });
  const rotation = new Matrix3().set(...h);
  for (let i = 0; i < 30; ++i) {
    const inverseTranspose = rotation.clone().invert().transpose();
    rotation.elements.forEach((v, e) => { rotation.elements[e] = 0.5 * (v + inverseTranspose.elements[e]); });
  }
  return { rotation, translation: worldMean.clone().sub(cameraMean.clone().applyMatrix3(rotation)) };
}

// Every joint of a pose line in the floor frame, mm, in JOINT_NAMES order: joints_3d_world, then,
// where the line has fitted fingers, hand_joints_3d_global moved into the floor frame (the line
// has them in camera space only). Undefined without world joints.
export function worldJoints(pose) {
  if (!pose.joints_3d_world) return undefined;
  if (!pose.hand_joints_3d_global) return pose.joints_3d_world;
  const { rotation, translation } = worldFromCamera(pose);
  return pose.joints_3d_world.concat(pose.hand_joints_3d_global.map(
    (p) => new Vector3(...p).applyMatrix3(rotation).add(translation).toArray()));
}

// Up to `count` frames spread over those whose pose line has world joints (first, last, between).
export function framesToCheck(poses, count) {
  const withWorld = poses.map((p, i) => (p.joints_3d_world ? i : -1)).filter((i) => i >= 0);
  if (withWorld.length <= count) return withWorld;
  return Array.from({ length: count }, (_, i) =>
    withWorld[Math.round((i * (withWorld.length - 1)) / (count - 1))]);
}
