// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The live viewer's page: loads the scene's models, applies the poses Enliven computes in
// the viewer process (GET /api/pose) to them every frame, and posts the controls back.
// The page computes nothing of the character's motion itself.
//
// URL options: ?focus=<id> frames that NPC's face; ?test=1 hides the panel and draws only
// when window.enliven.sync() is called (the browser test drives it frame by frame).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { VRMLoaderPlugin } from '@pixiv/three-vrm';

const params = new URLSearchParams(location.search);
const testMode = params.has('test');
if (testMode) document.body.classList.add('test');

const canvas = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: !testMode, preserveDrawingBuffer: testMode });
renderer.setPixelRatio(testMode ? 1 : window.devicePixelRatio);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x20242a);
const camera = new THREE.PerspectiveCamera(30, 1, 0.01, 100);
const orbit = new OrbitControls(camera, canvas);
scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 2.0);
sun.position.set(1, 2, 3);
scene.add(sun);
const grid = new THREE.GridHelper(10, 20, 0x555555, 0x333333);
scene.add(grid);

async function getJson(url, body) {
  const response = await fetch(url, body === undefined ? undefined : {
    method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) });
  const json = await response.json();
  if (!response.ok) throw new Error(`${url}: ${json.error}`);
  return json;
}

// One loaded NPC: its three.js root, the nodes of Enliven's driven bones (in pose order)
// and, for each Enliven morph, the [mesh, target index] pairs that carry a target of that
// name (a rig may repeat one target list on several meshes).
class Npc {
  constructor(info, gltf) {
    this.info = info;
    this.root = new THREE.Group();
    this.root.position.fromArray(info.position);
    this.root.rotation.y = THREE.MathUtils.degToRad(info.yaw_deg);
    this.root.scale.setScalar(info.scale);
    const model = gltf.userData.vrm ? gltf.userData.vrm.scene : gltf.scene;
    this.root.add(model);
    scene.add(this.root);
    // three.js renames nodes as PropertyBinding requires ("Shoulder.L" -> "ShoulderL").
    this.bones = info.bones.map((b) => model.getObjectByName(THREE.PropertyBinding.sanitizeNodeName(b.name)) || null);
    this.role = {};
    info.bones.forEach((b, i) => { if (b.role && this.bones[i]) this.role[b.role] = this.bones[i]; });
    const targets = new Map();
    model.traverse((o) => {
      if (!o.isMesh || !o.morphTargetDictionary) return;
      o.frustumCulled = false;  // skinned and morphed: its bounds move
      for (const [name, index] of Object.entries(o.morphTargetDictionary)) {
        if (!targets.has(name)) targets.set(name, []);
        targets.get(name).push([o, index]);
      }
    });
    this.morphs = info.morphs.map((name) => targets.get(name) || []);
    const missing = info.bones.filter((b, i) => !this.bones[i]).map((b) => b.name);
    if (missing.length) console.warn(`${info.id}: no node for bones ${missing.join(', ')}`);
    model.updateMatrixWorld(true);
    // A point 12 cm in front of the face at rest, in the head's frame: where it goes on
    // screen shows where the head turns.
    const head = this.role.head;
    if (head) {
      const forward = new THREE.Vector3().fromArray(info.forward).applyQuaternion(this.root.quaternion);
      const headWorld = head.getWorldPosition(new THREE.Vector3());
      this.noseLocal = head.worldToLocal(headWorld.clone().addScaledVector(forward, 0.12 * info.scale));
    }
  }

  apply(pose) {
    // [rotation xyzw, translation xyz, scale xyz], the bone's local transform.
    pose.bones.forEach((b, i) => {
      const node = this.bones[i];
      if (!node) return;
      node.quaternion.set(b[0], b[1], b[2], b[3]);
      node.position.set(b[4], b[5], b[6]);
      node.scale.set(b[7], b[8], b[9]);
    });
    pose.morphs.forEach((w, i) => { for (const [mesh, index] of this.morphs[i]) mesh.morphTargetInfluences[index] = w; });
    this.pose = pose;
  }

  // Screen points (CSS pixels) of the head, the eyes and the point in front of the face.
  probe() {
    this.root.updateMatrixWorld(true);
    const rect = canvas.getBoundingClientRect();
    const screen = (v) => {
      const p = v.clone().project(camera);
      return [rect.left + (p.x + 1) / 2 * rect.width, rect.top + (1 - p.y) / 2 * rect.height];
    };
    const at = (node) => (node ? screen(node.getWorldPosition(new THREE.Vector3())) : null);
    const head = this.role.head;
    return {
      head: at(head),
      nose: head && this.noseLocal ? screen(head.localToWorld(this.noseLocal.clone())) : null,
      leftEye: at(this.role.leftEye), rightEye: at(this.role.rightEye),
    };
  }
}

const sceneInfo = await getJson('/api/scene');
const loader = new GLTFLoader();
loader.register((parser) => new VRMLoaderPlugin(parser));
const npcs = [];
for (const info of sceneInfo.characters) npcs.push(new Npc(info, await loader.loadAsync(info.model)));
const npcById = Object.fromEntries(npcs.map((n) => [n.info.id, n]));

// Camera: on ?focus=<id>, that face fills the view; otherwise every NPC is in view.
function frame(focusId) {
  const npc = npcById[focusId];
  if (npc && npc.role.head) {
    const head = npc.role.head.getWorldPosition(new THREE.Vector3());
    const forward = new THREE.Vector3().fromArray(npc.info.forward).applyQuaternion(npc.root.quaternion);
    const eyes = npc.role.leftEye ? npc.role.leftEye.getWorldPosition(new THREE.Vector3()) : head;
    // The head bone sits low in the head (at the top of the neck): aim just below the eyes.
    const centre = head.clone().lerp(eyes, 0.7);
    camera.position.copy(centre).addScaledVector(forward, 0.7 * npc.info.scale);
    orbit.target.copy(centre);
  } else {
    const box = new THREE.Box3();
    for (const n of npcs) box.expandByObject(n.root);
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length();
    centre.y = box.max.y - 0.25 * (box.max.y - box.min.y);
    // From where the NPCs face on average (VRM 0.x models face -Z); NPCs facing each
    // other are seen from the side of the line between them.
    const view = new THREE.Vector3();
    for (const n of npcs) view.add(new THREE.Vector3().fromArray(n.info.forward).applyQuaternion(n.root.quaternion));
    view.y = 0;
    if (view.length() < 0.5 * npcs.length && npcs.length > 1) {
      const between = npcs[1].root.position.clone().sub(npcs[0].root.position);
      view.crossVectors(new THREE.Vector3(0, 1, 0), between);
      if (view.dot(new THREE.Vector3().fromArray(npcs[0].info.forward).applyQuaternion(npcs[0].root.quaternion)) < 0) view.negate();
    }
    if (view.lengthSq() < 1e-6) view.set(0, 0, 1);
    view.normalize();
    camera.position.copy(centre).addScaledVector(view, 1.6 * size + 0.5);
    camera.position.y += 0.1 * size;
    orbit.target.copy(centre);
  }
  orbit.update();
}
frame(params.get('focus'));

function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== w || canvas.height !== h) renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}

// The attention target: a ball dragged on the plane facing the camera through it.
const targetBall = new THREE.Mesh(new THREE.SphereGeometry(0.04, 16, 12),
                                  new THREE.MeshBasicMaterial({ color: 0xffd23f }));
targetBall.visible = false;
scene.add(targetBall);
const raycaster = new THREE.Raycaster();
const dragPlane = new THREE.Plane();
let dragging = false;
let lastTargetPost = 0;
function pointerRay(event) {
  const rect = canvas.getBoundingClientRect();
  raycaster.setFromCamera(new THREE.Vector2((event.clientX - rect.left) / rect.width * 2 - 1,
                                            -(event.clientY - rect.top) / rect.height * 2 + 1), camera);
}
canvas.addEventListener('pointerdown', (event) => {
  pointerRay(event);
  if (!targetBall.visible || raycaster.intersectObject(targetBall).length === 0) return;
  dragging = true;
  orbit.enabled = false;
  dragPlane.setFromNormalAndCoplanarPoint(camera.getWorldDirection(new THREE.Vector3()).negate(), targetBall.position);
  canvas.setPointerCapture(event.pointerId);
});
canvas.addEventListener('pointermove', (event) => {
  if (!dragging) return;
  pointerRay(event);
  const hit = raycaster.ray.intersectPlane(dragPlane, new THREE.Vector3());
  if (!hit) return;
  targetBall.position.copy(hit);
  const now = performance.now();
  if (now - lastTargetPost > 30) {  // about a post per frame, not per mouse event
    lastTargetPost = now;
    control({ target: hit.toArray() });
  }
});
canvas.addEventListener('pointerup', () => {
  if (!dragging) return;
  dragging = false;
  orbit.enabled = true;
  control({ target: targetBall.position.toArray() });
});

// The panel: one set of controls, for the NPC chosen in the list.
const npcSelect = document.getElementById('npc');
for (const n of npcs) npcSelect.add(new Option(n.info.id, n.info.id));
const controlsDiv = document.getElementById('controls');
const inputs = {};
function slider(key, label, min, max, send) {
  const wrap = document.createElement('label');
  wrap.textContent = `${label} `;
  const value = document.createElement('span');
  const input = Object.assign(document.createElement('input'), { type: 'range', min, max, step: 0.01, value: 0 });
  input.addEventListener('input', () => { value.textContent = Number(input.value).toFixed(2); send(Number(input.value)); });
  wrap.append(value, input);
  controlsDiv.append(wrap);
  inputs[key] = { input, value };
}
function choice(key, label, options, send) {
  const wrap = document.createElement('label');
  wrap.textContent = `${label} `;
  const select = document.createElement('select');
  options.forEach((o, i) => select.add(new Option(o, String(i))));
  select.addEventListener('change', () => send(Number(select.value), options[Number(select.value)]));
  wrap.append(select);
  controlsDiv.append(wrap);
  inputs[key] = { select };
}
slider('fatigue', 'fatigue', 0, 1, (v) => control({ fatigue: v }));
slider('pain', 'pain', 0, 1, (v) => control({ pain: v }));
for (const e of sceneInfo.characters[0].emotions) slider(`emotion.${e}`, e, 0, 1, (v) => control({ emotions: { [e]: v } }));
const conversations = ['idle', 'listening', 'speaking'];
choice('conversation', 'conversation', conversations, (i, name) => control({ conversation: name }));
choice('lod', 'LOD', ['full', 'no fingers', 'face only', 'off screen'], (i) => control({ lod: i }));

// Shows the selected NPC's settings as the server echoes them.
function showSettings(pose) {
  const set = (key, v) => { const s = inputs[key]; if (s && document.activeElement !== s.input) { s.input.value = v; s.value.textContent = v.toFixed(2); } };
  set('fatigue', pose.state.fatigue);
  set('pain', pose.state.pain);
  for (const [e, v] of Object.entries(pose.emotions)) set(`emotion.${e}`, v);
  inputs.conversation.select.value = String(conversations.indexOf(pose.conversation));
  inputs.lod.select.value = String(pose.lod);
  if (!dragging) {
    if (pose.target) targetBall.position.fromArray(pose.target);
    else {
      // No target yet: the ball waits 1 m in front of the NPC's face, ready to be dragged.
      const npc = npcById[pose.id];
      const head = npc.role.head ? npc.role.head.getWorldPosition(new THREE.Vector3()) : npc.root.position.clone();
      const forward = new THREE.Vector3().fromArray(npc.info.forward).applyQuaternion(npc.root.quaternion);
      targetBall.position.copy(head).addScaledVector(forward, 1.0);
    }
    targetBall.visible = !testMode;
  }
}

function control(body) {
  return getJson('/api/control', { id: npcSelect.value, ...body }).catch((e) => console.error(e.message));
}
document.getElementById('blink').addEventListener('click', () => control({ blink: true }));
document.getElementById('clear-target').addEventListener('click', () => control({ target: null }));
const playButton = document.getElementById('play');
let playing = sceneInfo.playing;
playButton.textContent = playing ? 'Pause' : 'Play';
playButton.addEventListener('click', async () => {
  playing = (await getJson('/api/play', { playing: !playing })).playing;
  playButton.textContent = playing ? 'Pause' : 'Play';
});
document.getElementById('step').addEventListener('click', () => { if (!playing) getJson('/api/step', { frames: 1 }); });
const cost = document.getElementById('cost');

function applyPose(pose) {
  for (const p of pose.characters) npcById[p.id].apply(p);
  const selected = pose.characters.find((p) => p.id === npcSelect.value);
  if (selected) showSettings(selected);
  cost.textContent = `frame ${pose.frame}  t ${pose.time.toFixed(2)} s\n` +
    `enl_context_update ${(pose.update_ns / 1000).toFixed(1)} us\n` +
    `  (mean ${(pose.update_ns_mean / 1000).toFixed(1)} us, ${npcs.length} NPCs)`;
}

function render() {
  resize();
  renderer.render(scene, camera);
}

// Live: one poll in flight at a time, drawn when it lands.
let polling = false;
function tick() {
  requestAnimationFrame(tick);
  if (!polling) {
    polling = true;
    getJson('/api/pose').then(applyPose).catch((e) => console.error(e.message)).finally(() => { polling = false; });
  }
  render();
}

// What the browser test calls (docs/watch_it.md).
window.enliven = {
  ids: npcs.map((n) => n.info.id),
  async sync() { applyPose(await getJson('/api/pose')); render(); },
  probe(id) { return npcById[id].probe(); },
  pose(id) { return npcById[id].pose; },
  // The head's world position, the NPC's forward and left (world, unit), and its left as a
  // screen direction (pixels per 10 cm at the head).
  worldPoints(id) {
    const npc = npcById[id];
    const head = npc.role.head.getWorldPosition(new THREE.Vector3());
    const forward = new THREE.Vector3().fromArray(npc.info.forward).applyQuaternion(npc.root.quaternion).normalize();
    const left = new THREE.Vector3(0, 1, 0).cross(forward).normalize();
    const a = head.clone().project(camera), b = head.clone().addScaledVector(left, 0.1).project(camera);
    const rect = canvas.getBoundingClientRect();
    return { head: head.toArray(), forward: forward.toArray(), left: left.toArray(),
             leftScreen: [(b.x - a.x) / 2 * rect.width, -(b.y - a.y) / 2 * rect.height] };
  },
  select(id) { npcSelect.value = id; },
};
if (testMode) { render(); } else { tick(); }
window.enlivenReady = true;
