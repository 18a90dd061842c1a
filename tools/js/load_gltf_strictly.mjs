// Loads a binary glTF (.glb, .vrm, .vrma) with three.js's GLTFLoader, the way web viewers do, and
// collects what a strict importer would complain about: console errors and warnings (GLTFLoader
// and the VRM plugins report doubtful files there) and a load that fails. Shared by the
// check_gltf / check_vrma tools.
import { readFileSync } from 'node:fs';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

// vnect's joint names by joint id (docs/data_formats.md): the order of a pose line's joint arrays.
export const JOINT_NAMES = [
  'head_top', 'neck', 'r_shoulder', 'r_elbow', 'r_wrist', 'l_shoulder', 'l_elbow', 'l_wrist',
  'r_hip', 'r_knee', 'r_ankle', 'l_hip', 'l_knee', 'l_ankle', 'pelvis', 'spine', 'head',
  'r_hand', 'l_hand', 'r_toe', 'l_toe'];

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

// Up to `count` frames spread over those whose pose line has world joints (first, last, between).
export function framesToCheck(poses, count) {
  const withWorld = poses.map((p, i) => (p.joints_3d_world ? i : -1)).filter((i) => i >= 0);
  if (withWorld.length <= count) return withWorld;
  return Array.from({ length: count }, (_, i) =>
    withWorld[Math.round((i * (withWorld.length - 1)) / (count - 1))]);
}
