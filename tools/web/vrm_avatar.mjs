// A VRM 1.0 avatar (vnect avatar's mannequin, or any other) posed from vnect's pose lines, for
// viewer.html?vrm=URL: three.js and @pixiv/three-vrm render it into a transparent WebGL canvas over
// the viewer's drawing, with the viewer's orthographic view, beside the stick figure.
// The pose line's world joints (joints_3d_world, floor frame, mm) give every humanoid bone's
// direction: each bone of the avatar's normalized rig (rest: no rotation, world-aligned axes) is
// turned, from its rest direction, to point from its joint to its child joint as the pose line's
// bone does; the hips and the chest, which carry several children, take the frame of their upward
// bone and their left-right axis. Twist about a bone is not in joint positions: it stays the
// avatar's rest twist. The avatar stands where the person does, its height scaled to its legs.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { VRMHumanBoneParentMap, VRMLoaderPlugin } from '@pixiv/three-vrm';

// vnect's joint ids (src/vnect/core/joints.h).
const J = {
  head_top: 0, neck: 1, r_shoulder: 2, r_elbow: 3, r_wrist: 4, l_shoulder: 5, l_elbow: 6,
  l_wrist: 7, r_hip: 8, r_knee: 9, r_ankle: 10, l_hip: 11, l_knee: 12, l_ankle: 13, pelvis: 14,
  spine: 15, head: 16, r_hand: 17, l_hand: 18, r_toe: 19, l_toe: 20,
};
// The humanoid bones, parents first, as skeleton/humanoid_bones.h maps them. A bone with `to`
// points from joint `from` to `to`; its rest direction is towards the avatar's bone `towards`
// (null: along its parent's, as a T-pose hand continues its forearm; up for the head). A group
// (hips, chest) takes the frame of `up` (from its joint) and of `right` → `left`.
const BONES = [
  { bone: 'hips', from: J.pelvis, up: J.spine, right: J.r_hip, left: J.l_hip,
    restUp: 'spine', restRight: 'rightUpperLeg', restLeft: 'leftUpperLeg' },
  { bone: 'spine', from: J.spine, to: J.neck, towards: 'chest' },
  { bone: 'chest', from: J.neck, up: J.head, right: J.r_shoulder, left: J.l_shoulder,
    restUp: 'head', restRight: 'rightUpperArm', restLeft: 'leftUpperArm' },
  { bone: 'head', from: J.head, to: J.head_top, towards: null },
  { bone: 'rightUpperArm', from: J.r_shoulder, to: J.r_elbow, towards: 'rightLowerArm' },
  { bone: 'rightLowerArm', from: J.r_elbow, to: J.r_wrist, towards: 'rightHand' },
  { bone: 'rightHand', from: J.r_wrist, to: J.r_hand, towards: null },
  { bone: 'leftUpperArm', from: J.l_shoulder, to: J.l_elbow, towards: 'leftLowerArm' },
  { bone: 'leftLowerArm', from: J.l_elbow, to: J.l_wrist, towards: 'leftHand' },
  { bone: 'leftHand', from: J.l_wrist, to: J.l_hand, towards: null },
  { bone: 'rightUpperLeg', from: J.r_hip, to: J.r_knee, towards: 'rightLowerLeg' },
  { bone: 'rightLowerLeg', from: J.r_knee, to: J.r_ankle, towards: 'rightFoot' },
  { bone: 'rightFoot', from: J.r_ankle, to: J.r_toe, towards: 'rightToes' },
  { bone: 'leftUpperLeg', from: J.l_hip, to: J.l_knee, towards: 'leftLowerLeg' },
  { bone: 'leftLowerLeg', from: J.l_knee, to: J.l_ankle, towards: 'leftFoot' },
  { bone: 'leftFoot', from: J.l_ankle, to: J.l_toe, towards: 'leftToes' },
];

const vec = (p) => new THREE.Vector3(p[0], p[1], p[2]);

// The rotation of the frame whose y is along `up` and whose x is `leftward` made orthogonal to it.
function frameOf(up, leftward) {
  const y = up.clone().normalize();
  const x = leftward.clone().addScaledVector(y, -leftward.dot(y)).normalize();
  const z = new THREE.Vector3().crossVectors(x, y);
  return new THREE.Quaternion().setFromRotationMatrix(new THREE.Matrix4().makeBasis(x, y, z));
}

export async function loadVrmAvatar(url, overlay) {
  const loader = new GLTFLoader();
  loader.register((parser) => new VRMLoaderPlugin(parser));
  const gltf = await loader.loadAsync(url);
  const vrm = gltf.userData.vrm;
  if (!vrm) throw new Error(`${url} holds no VRM`);
  // preserveDrawingBuffer: what is drawn stays readable (screenshots, tools/js/check_viewer.mjs).
  const renderer = new THREE.WebGLRenderer({
    canvas: overlay, alpha: true, antialias: true, preserveDrawingBuffer: true });
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(1, 3, 2);
  scene.add(sun);
  scene.add(vrm.scene);
  const camera = new THREE.OrthographicCamera();

  // The avatar's rest (the normalized rig's), read once: rest directions and group frames.
  const node = (name) => vrm.humanoid.getNormalizedBoneNode(name);
  vrm.scene.updateMatrixWorld(true);
  const at = (name) => node(name)?.getWorldPosition(new THREE.Vector3());
  const rest = new Map();
  for (const b of BONES) {
    if (!node(b.bone)) continue;
    if (b.up !== undefined) {
      rest.set(b.bone, frameOf(at(b.restUp).sub(at(b.bone)), at(b.restLeft).sub(at(b.restRight))));
    } else {
      const towards = b.towards && at(b.towards);
      const parent = BONES.find((p) => p.towards === b.bone);
      rest.set(b.bone, towards ? towards.sub(at(b.bone)).normalize()
                              : (rest.get(parent?.bone) ?? new THREE.Vector3(0, 1, 0)).clone());
    }
  }
  const avatarLegM = at('rightUpperLeg').distanceTo(at('rightLowerLeg')) +
                     at('rightLowerLeg').distanceTo(at('rightFoot'));

  // Poses the avatar as `world` (the 21 joints, mm) and draws it with the viewer's view: `yaw`,
  // `elevation`, `pxPerMm`, about `centre` ([x, z] of the floor, mm), `offsetMm` right on the screen.
  function render(world, { yaw, elevation, pxPerMm, centre, offsetMm }) {
    const worldRotation = new Map();
    // A bone's world rotation: its own once posed, else its parent's (an unposed bone keeps its
    // rest, no rotation, in the normalized rig).
    const worldOf = (bone) => worldRotation.get(bone) ??
      (VRMHumanBoneParentMap[bone] ? worldOf(VRMHumanBoneParentMap[bone]) : new THREE.Quaternion());
    for (const b of BONES) {
      const n = node(b.bone);
      if (!n) continue;
      const q = b.up !== undefined
        ? frameOf(vec(world[b.up]).sub(vec(world[b.from])), vec(world[b.left]).sub(vec(world[b.right])))
          .multiply(rest.get(b.bone).clone().invert())
        : new THREE.Quaternion().setFromUnitVectors(
          rest.get(b.bone), vec(world[b.to]).sub(vec(world[b.from])).normalize());
      const parent = VRMHumanBoneParentMap[b.bone];
      n.quaternion.copy((parent ? worldOf(parent).clone() : new THREE.Quaternion()).invert().multiply(q));
      worldRotation.set(b.bone, q);
    }
    // Where the person stands, the hips' height scaled from the person's legs (their bones' lengths,
    // whatever the knee's bend) to the avatar's.
    const personLegM = (vec(world[J.r_hip]).distanceTo(vec(world[J.r_knee])) +
                        vec(world[J.r_knee]).distanceTo(vec(world[J.r_ankle]))) / 1000;
    const pelvis = vec(world[J.pelvis]).multiplyScalar(1 / 1000);
    node('hips').position.set(pelvis.x, (pelvis.y * avatarLegM) / personLegM, pelvis.z);
    const right = new THREE.Vector3(Math.cos(yaw), 0, Math.sin(yaw));
    vrm.scene.position.copy(right.multiplyScalar(offsetMm / 1000));
    vrm.update(0);

    // The viewer's orthographic view (viewer.html, projectWorld): the floor point `centre` seen
    // from `elevation` above, turned by `yaw`, 0.85 m above the floor at the window's centre.
    const width = overlay.clientWidth, height = overlay.clientHeight;
    renderer.setSize(width, height, false);
    const halfW = width / 2 / pxPerMm / 1000, halfH = height / 2 / pxPerMm / 1000;
    Object.assign(camera, { left: -halfW, right: halfW, top: halfH, bottom: -halfH, near: 0.01, far: 100 });
    camera.updateProjectionMatrix();
    const target = new THREE.Vector3(centre[0] / 1000, 0.85, centre[1] / 1000);
    const back = new THREE.Vector3(-Math.sin(yaw), 0, Math.cos(yaw)).multiplyScalar(Math.cos(elevation))
      .add(new THREE.Vector3(0, Math.sin(elevation), 0));
    camera.position.copy(target).addScaledVector(back, 10);
    camera.up.set(0, 1, 0);
    camera.lookAt(target);
    renderer.render(scene, camera);
  }
  return { render };
}
