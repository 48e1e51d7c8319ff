// Reliquary walkthrough viewer: walk (gravity + capsule collision on a BVH), orbit, measure,
// annotations; the simplified model first, the full model streamed in after. Everything it loads
// comes from its own folder (site config inline in index.html, models beside it).
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { MeshoptDecoder } from 'three/examples/jsm/libs/meshopt_decoder.module.js';
import { computeBoundsTree, disposeBoundsTree, acceleratedRaycast } from 'three-mesh-bvh';

THREE.BufferGeometry.prototype.computeBoundsTree = computeBoundsTree;
THREE.BufferGeometry.prototype.disposeBoundsTree = disposeBoundsTree;
THREE.Mesh.prototype.raycast = acceleratedRaycast;

// Scan colours are stored as captured (sRGB bytes) and shown unlit, unchanged.
THREE.ColorManagement.enabled = false;

const site = JSON.parse(document.getElementById('site').textContent);
const $ = (id) => document.getElementById(id);

// --- walking: units are metres and seconds ----------------------------------------------------
const WALK = {
  eyeHeight: site.camera.eye_height || 1.6,
  radius: 0.25,        // capsule radius: how close you get to a wall
  speed: 1.4,          // m/s walking (Shift: x2.5)
  gravity: -9.81,      // m/s^2
  maxStep: 1 / 120,    // s, physics sub-step (no tunnelling through thin walls)
  lookSpeed: 0.0025,   // rad per pixel of mouse movement
};

const state = {
  mode: 'walk',        // 'walk' | 'orbit'
  measuring: false,
  level: null,         // 'web' | 'full'
  ready: false,
  firstFrameMs: null,
  errors: [],
  lastMeasure: null,
  frameTimes: [],
};

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.setSize(window.innerWidth, window.innerHeight);
renderer.setClearColor(0x202020);
$('view').appendChild(renderer.domElement);

const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(site.camera.fov || 60, window.innerWidth / window.innerHeight, 0.02, 500);
scene.add(new THREE.AmbientLight(0xffffff, 1));

const orbit = new OrbitControls(camera, renderer.domElement);
orbit.enabled = false;
orbit.enableDamping = true;

// Player: the eye point; yaw about +y, pitch about the camera's x.
const player = {
  eye: new THREE.Vector3().fromArray(site.camera.position),
  velocity: new THREE.Vector3(),
  yaw: 0,
  pitch: 0,
  onGround: false,
};
{
  const d = new THREE.Vector3().fromArray(site.camera.direction).normalize();
  player.yaw = Math.atan2(-d.x, -d.z);
  player.pitch = Math.asin(THREE.MathUtils.clamp(d.y, -1, 1));
}

let collider = null;   // the Mesh whose BVH walking and picking use (the current level)
let model = null;      // the displayed Object3D
const keys = new Set();
const touch = { move: null, look: null };

// --- loading ----------------------------------------------------------------------------------
const loader = new GLTFLoader();
loader.setMeshoptDecoder(MeshoptDecoder);

function setBar(fraction, text) {
  $('bar').style.width = (100 * Math.max(0, Math.min(1, fraction))).toFixed(1) + '%';
  $('loading-text').textContent = text;
}

function load(level, label, onProgress) {
  return new Promise((resolve, reject) => {
    loader.load(level.file, resolve, (e) => {
      const total = e.total || level.bytes || 0;
      onProgress(total ? e.loaded / total : 0);
    }, reject);
  });
}

function prepare(gltf) {
  const root = gltf.scene;
  const meshes = [];
  root.updateMatrixWorld(true);
  root.traverse((o) => {
    if (!o.isMesh) return;
    const m = o.material;
    const mat = new THREE.MeshBasicMaterial({ vertexColors: !m.map && !!o.geometry.attributes.color, map: m.map || null, side: THREE.DoubleSide });
    if (mat.map) { mat.map.colorSpace = THREE.NoColorSpace; mat.map.needsUpdate = true; }
    o.material = mat;
    meshes.push(o);
  });
  // one world-space geometry for the BVH (quantised positions dequantised by the node transform)
  const geoms = meshes.map((o) => {
    const g = new THREE.BufferGeometry();
    const p = o.geometry.attributes.position;
    const pos = new Float32Array(p.count * 3);
    const v = new THREE.Vector3();
    for (let i = 0; i < p.count; i++) { v.fromBufferAttribute(p, i).applyMatrix4(o.matrixWorld); v.toArray(pos, 3 * i); }
    g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    g.setIndex(o.geometry.index ? o.geometry.index.clone() : null);
    return g;
  });
  let geometry = geoms[0];
  if (geoms.length > 1) {
    let nv = 0, ni = 0;
    for (const g of geoms) { nv += g.attributes.position.count; ni += g.index.count; }
    const pos = new Float32Array(nv * 3), idx = new Uint32Array(ni);
    let ov = 0, oi = 0;
    for (const g of geoms) {
      pos.set(g.attributes.position.array, ov * 3);
      const src = g.index.array;
      for (let i = 0; i < src.length; i++) idx[oi + i] = src[i] + ov;
      ov += g.attributes.position.count; oi += src.length;
    }
    geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    geometry.setIndex(new THREE.BufferAttribute(idx, 1));
  }
  geometry.computeBoundsTree();
  const col = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial());
  col.visible = false;
  return { root, collider: col, triangles: geometry.index.count / 3 };
}

function show(level, prepared) {
  if (model) { scene.remove(model); model.traverse((o) => { if (o.isMesh) { o.geometry.dispose(); } }); }
  if (collider) collider.geometry.disposeBoundsTree();
  model = prepared.root;
  collider = prepared.collider;
  scene.add(model);
  state.level = level;
  state.triangles = prepared.triangles;
  $('level').textContent = (level === 'full' ? 'full detail' : 'simplified') + ', ' + prepared.triangles.toLocaleString('en') + ' triangles';
}

async function start() {
  // ?level=web or ?level=full loads that level only (low-memory kiosks, image comparisons)
  const only = new URLSearchParams(window.location.search).get('level');
  const levels = only === 'web' ? site.levels.slice(0, 1) : only === 'full' ? site.levels.slice(-1) : site.levels;
  try {
    const first = await load(levels[0], 'simplified model', (f) => setBar(f * (levels.length > 1 ? 0.5 : 1), 'Loading ' + site.title + '…'));
    show(only === 'full' || site.levels.length === 1 ? 'full' : 'web', prepare(first));
    settle();
    state.ready = true;
    renderOnce();
    state.firstFrameMs = performance.now();
    if (levels.length > 1) {
      $('loading').classList.add('small');
      const full = await load(levels[1], 'full model', (f) => setBar(0.5 + 0.5 * f, 'Loading full detail…'));
      show('full', prepare(full));
      state.fullMs = performance.now();
    }
    $('loading').classList.add('done');
  } catch (err) {
    const why = location.protocol === 'file:'
      ? ' (this browser does not let a page opened from file:// read the files beside it: serve the folder, '
        + 'e.g. python3 -m http.server, or start Chromium with --allow-file-access-from-files)'
      : '';
    $('loading-text').textContent = 'Could not load the model: ' + (err && err.message ? err.message : err) + why;
    state.errors.push(String(err && err.message ? err.message : err));
    console.error(err);
  }
}

// Drop the player onto the floor below the start point (the camera may sit above a sloped floor).
function settle() {
  const ray = new THREE.Raycaster(player.eye.clone(), new THREE.Vector3(0, -1, 0), 0, 50);
  ray.firstHitOnly = true;
  const hit = ray.intersectObject(collider)[0];
  if (hit) player.eye.y = hit.point.y + WALK.eyeHeight;
}

// --- walk physics: capsule (feet to just below the eye) against the BVH ------------------------
const seg = new THREE.Line3();
const box = new THREE.Box3();
const triPoint = new THREE.Vector3();
const capPoint = new THREE.Vector3();

function capsuleAt(eye) {
  seg.start.set(eye.x, eye.y - WALK.eyeHeight + WALK.radius, eye.z);  // bottom sphere centre
  seg.end.set(eye.x, eye.y - 0.1, eye.z);
}

function collide() {
  capsuleAt(player.eye);
  box.makeEmpty();
  box.expandByPoint(seg.start); box.expandByPoint(seg.end);
  box.min.addScalar(-WALK.radius); box.max.addScalar(WALK.radius);
  collider.geometry.boundsTree.shapecast({
    intersectsBounds: (b) => b.intersectsBox(box),
    intersectsTriangle: (tri) => {
      const d = tri.closestPointToSegment(seg, triPoint, capPoint);
      if (d < WALK.radius) {
        const depth = WALK.radius - d;
        const dir = capPoint.sub(triPoint).normalize();
        seg.start.addScaledVector(dir, depth);
        seg.end.addScaledVector(dir, depth);
      }
    },
  });
  const newEye = new THREE.Vector3(seg.start.x, seg.start.y + WALK.eyeHeight - WALK.radius, seg.start.z);
  const delta = newEye.clone().sub(player.eye);
  player.eye.copy(newEye);
  return delta;
}

function walkInput() {
  const f = (keys.has('KeyW') || keys.has('ArrowUp') ? 1 : 0) - (keys.has('KeyS') || keys.has('ArrowDown') ? 1 : 0);
  const s = (keys.has('KeyD') || keys.has('ArrowRight') ? 1 : 0) - (keys.has('KeyA') || keys.has('ArrowLeft') ? 1 : 0);
  let fx = f, sx = s;
  if (touch.move) { fx += -touch.move.dy / 60; sx += touch.move.dx / 60; }
  const v = new THREE.Vector3(sx, 0, -fx);
  if (v.lengthSq() > 1) v.normalize();
  v.applyAxisAngle(new THREE.Vector3(0, 1, 0), player.yaw);
  return v.multiplyScalar(WALK.speed * (keys.has('ShiftLeft') || keys.has('ShiftRight') ? 2.5 : 1));
}

function physics(dt) {
  const move = walkInput();
  player.velocity.y = player.onGround ? 0 : player.velocity.y + WALK.gravity * dt;
  player.eye.addScaledVector(move, dt);
  player.eye.y += player.velocity.y * dt;
  const delta = collide();
  player.onGround = delta.y > Math.abs(dt * player.velocity.y * 0.25);
  if (player.onGround) player.velocity.y = 0;
  if (player.eye.y < -100) { player.eye.fromArray(site.camera.position); player.velocity.set(0, 0, 0); }
}

function applyWalkCamera() {
  camera.position.copy(player.eye);
  camera.rotation.set(player.pitch, player.yaw, 0, 'YXZ');
}

// --- fly to (annotations) -----------------------------------------------------------------------
let flight = null;
function flyTo(target) {
  const t = new THREE.Vector3().fromArray(target);
  if (state.mode === 'orbit') {
    flight = { kind: 'orbit', from: camera.position.clone(), fromTarget: orbit.target.clone(), target: t,
      to: t.clone().add(camera.position.clone().sub(t).normalize().multiplyScalar(1.5)), t: 0 };
    return;
  }
  const away = player.eye.clone().sub(t); away.y = 0;
  if (away.lengthSq() < 1e-6) away.set(0, 0, 1);
  away.normalize();
  const dist = Math.min(1.2, Math.max(0.3, player.eye.distanceTo(t) - 0.3));
  const to = new THREE.Vector3(t.x + away.x * dist, player.eye.y, t.z + away.z * dist);
  const look = t.clone().sub(to);
  flight = { kind: 'walk', from: player.eye.clone(), to, fromYaw: player.yaw, fromPitch: player.pitch,
    yaw: Math.atan2(-look.x, -look.z), pitch: Math.atan2(look.y, Math.hypot(look.x, look.z)), t: 0 };
  let dy = flight.yaw - flight.fromYaw;
  while (dy > Math.PI) dy -= 2 * Math.PI;
  while (dy < -Math.PI) dy += 2 * Math.PI;
  flight.yaw = flight.fromYaw + dy;
}

function stepFlight(dt) {
  flight.t = Math.min(1, flight.t + dt / 1.0);
  const k = flight.t * flight.t * (3 - 2 * flight.t);
  if (flight.kind === 'orbit') {
    camera.position.lerpVectors(flight.from, flight.to, k);
    orbit.target.lerpVectors(flight.fromTarget, flight.target, k);
  } else {
    player.eye.lerpVectors(flight.from, flight.to, k);
    player.yaw = flight.fromYaw + (flight.yaw - flight.fromYaw) * k;
    player.pitch = flight.fromPitch + (flight.pitch - flight.fromPitch) * k;
  }
  if (flight.t >= 1) { flight = null; player.velocity.set(0, 0, 0); player.onGround = false; }
}

// --- annotations --------------------------------------------------------------------------------
const hotspots = (site.annotations || []).map((a, i) => {
  const el = document.createElement('div');
  el.className = 'hotspot';
  el.dataset.index = String(i);
  el.innerHTML = '<span class="dot"></span><span class="label"></span>';
  el.querySelector('.label').textContent = a.label;
  el.title = a.text || a.label;
  el.addEventListener('click', (e) => {
    e.stopPropagation();
    $('note-title').textContent = a.label;
    $('note-text').textContent = a.text || '';
    $('note').classList.add('open');
    flyTo(a.position);
  });
  $('hotspots').appendChild(el);
  return { a, el, p: new THREE.Vector3().fromArray(a.position), visible: true };
});

const occlusionRay = new THREE.Raycaster();
occlusionRay.firstHitOnly = true;
function placeHotspots() {
  const w = renderer.domElement.clientWidth, h = renderer.domElement.clientHeight;
  const check = !!collider;  // one BVH ray per hotspot and frame: cheap
  for (const hs of hotspots) {
    const v = hs.p.clone().project(camera);
    let on = v.z > -1 && v.z < 1 && Math.abs(v.x) <= 1.05 && Math.abs(v.y) <= 1.05;
    if (on && check) {
      const dir = hs.p.clone().sub(camera.position);
      const dist = dir.length();
      occlusionRay.set(camera.position, dir.normalize());
      occlusionRay.far = dist - 0.05;
      hs.visible = occlusionRay.intersectObject(collider).length === 0;
    }
    on = on && hs.visible;
    hs.el.style.display = on ? 'block' : 'none';
    if (on) hs.el.style.transform = `translate(${((v.x + 1) / 2 * w).toFixed(1)}px, ${((1 - v.y) / 2 * h).toFixed(1)}px)`;
  }
}

// --- measure ------------------------------------------------------------------------------------
const measureGroup = new THREE.Group();
scene.add(measureGroup);
let measurePoints = [];
const raycaster = new THREE.Raycaster();
raycaster.firstHitOnly = true;

function pick(clientX, clientY) {
  if (!collider) return null;
  const r = renderer.domElement.getBoundingClientRect();
  const ndc = new THREE.Vector2((clientX - r.left) / r.width * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
  raycaster.setFromCamera(ndc, camera);
  const hit = raycaster.intersectObject(collider)[0];
  return hit ? hit.point.clone() : null;
}

function marker(p) {
  const m = new THREE.Mesh(new THREE.SphereGeometry(0.015, 12, 8), new THREE.MeshBasicMaterial({ color: 0xffcc00, depthTest: false }));
  m.position.copy(p);
  m.renderOrder = 10;
  measureGroup.add(m);
}

function measureClick(clientX, clientY) {
  const p = pick(clientX, clientY);
  if (!p) return;
  if (measurePoints.length === 2) { measurePoints = []; measureGroup.clear(); }
  measurePoints.push(p);
  marker(p);
  if (measurePoints.length === 2) {
    const [a, b] = measurePoints;
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints([a, b]), new THREE.LineBasicMaterial({ color: 0xffcc00, depthTest: false }));
    line.renderOrder = 10;
    measureGroup.add(line);
    state.lastMeasure = a.distanceTo(b);
    $('measure-result').textContent = state.lastMeasure.toFixed(3) + ' m';
  } else {
    $('measure-result').textContent = 'click the second point';
  }
}

// --- modes and input ----------------------------------------------------------------------------
function setMode(mode) {
  state.mode = mode;
  flight = null;
  if (mode === 'orbit') {
    if (document.pointerLockElement) document.exitPointerLock();
    // orbit about the surface point at the centre of the view (3 m ahead when there is none)
    const dir = new THREE.Vector3(); camera.getWorldDirection(dir);
    raycaster.set(camera.position, dir);
    const hit = collider ? raycaster.intersectObject(collider)[0] : null;
    orbit.target.copy(camera.position).addScaledVector(dir, hit ? hit.distance : 3);
    orbit.enabled = true;
  } else {
    orbit.enabled = false;
  }
  $('btn-walk').classList.toggle('on', mode === 'walk');
  $('btn-orbit').classList.toggle('on', mode === 'orbit');
}

function setMeasuring(on) {
  state.measuring = on;
  if (on && document.pointerLockElement) document.exitPointerLock();
  $('btn-measure').classList.toggle('on', on);
  $('measure-result').textContent = on ? 'click the first point' : '';
  if (!on) { measurePoints = []; measureGroup.clear(); }
}

$('btn-walk').addEventListener('click', () => setMode('walk'));
$('btn-orbit').addEventListener('click', () => setMode('orbit'));
$('btn-measure').addEventListener('click', () => setMeasuring(!state.measuring));
$('note-close').addEventListener('click', () => $('note').classList.remove('open'));

window.addEventListener('keydown', (e) => {
  if (e.code === 'KeyM') setMeasuring(!state.measuring);
  else if (e.code === 'KeyO') setMode(state.mode === 'orbit' ? 'walk' : 'orbit');
  keys.add(e.code);
  if (e.code.startsWith('Arrow')) e.preventDefault();
});
window.addEventListener('keyup', (e) => keys.delete(e.code));
window.addEventListener('blur', () => keys.clear());

const canvas = renderer.domElement;
let drag = null;
canvas.addEventListener('mousedown', (e) => { drag = { x: e.clientX, y: e.clientY, moved: 0 }; });
window.addEventListener('mouseup', (e) => {
  if (!drag) return;
  const click = drag.moved < 4;
  drag = null;
  if (!click) return;
  if (state.measuring) measureClick(e.clientX, e.clientY);
  else if (state.mode === 'walk' && !document.pointerLockElement && canvas.requestPointerLock) {
    try { const p = canvas.requestPointerLock(); if (p && p.catch) p.catch(() => {}); } catch (err) { /* not allowed here */ }
  }
});
window.addEventListener('mousemove', (e) => {
  if (state.mode !== 'walk') return;
  if (document.pointerLockElement === canvas) look(e.movementX, e.movementY);
  else if (drag && e.buttons) { drag.moved += Math.abs(e.movementX) + Math.abs(e.movementY); if (drag.moved >= 4) look(e.movementX, e.movementY); }
});
function look(dx, dy) {
  player.yaw -= dx * WALK.lookSpeed;
  player.pitch = THREE.MathUtils.clamp(player.pitch - dy * WALK.lookSpeed, -1.5, 1.5);
}

// touch: left half of the screen is a joystick, right half looks; a tap measures when measuring
canvas.addEventListener('touchstart', (e) => {
  for (const t of e.changedTouches) {
    const entry = { id: t.identifier, x0: t.clientX, y0: t.clientY, x: t.clientX, y: t.clientY, dx: 0, dy: 0, t0: performance.now() };
    if (t.clientX < window.innerWidth / 2 && !touch.move) touch.move = entry;
    else if (!touch.look) touch.look = entry;
  }
  e.preventDefault();
}, { passive: false });
canvas.addEventListener('touchmove', (e) => {
  for (const t of e.changedTouches) {
    if (touch.move && t.identifier === touch.move.id) { touch.move.dx = t.clientX - touch.move.x0; touch.move.dy = t.clientY - touch.move.y0; }
    if (touch.look && t.identifier === touch.look.id) { if (state.mode === 'walk') look((t.clientX - touch.look.x) * 2, (t.clientY - touch.look.y) * 2); touch.look.x = t.clientX; touch.look.y = t.clientY; }
  }
  e.preventDefault();
}, { passive: false });
canvas.addEventListener('touchend', (e) => {
  for (const t of e.changedTouches) {
    for (const k of ['move', 'look']) {
      const en = touch[k];
      if (en && t.identifier === en.id) {
        if (state.measuring && Math.hypot(t.clientX - en.x0, t.clientY - en.y0) < 10) measureClick(t.clientX, t.clientY);
        touch[k] = null;
      }
    }
  }
});

window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
});

// --- frame loop ---------------------------------------------------------------------------------
let last = performance.now();
function renderOnce() {
  if (state.mode === 'walk') applyWalkCamera();
  placeHotspots();
  renderer.render(scene, camera);
}

function frame(now) {
  const dt = Math.min(0.1, (now - last) / 1000);
  state.frameTimes.push(now - last);
  if (state.frameTimes.length > 600) state.frameTimes.shift();
  last = now;
  if (state.ready) {
    state.flying = !!flight;
    if (flight) stepFlight(dt);
    else if (state.mode === 'walk' && !(state.frozen && keys.size === 0)) {
      state.frozen = false;
      const n = Math.max(1, Math.ceil(dt / WALK.maxStep));
      for (let i = 0; i < n; i++) physics(dt / n);
    }
    if (state.mode === 'orbit' && !flight) orbit.update();
    renderOnce();
  }
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);

// --- a small read-only handle for tests and kiosks ----------------------------------------------
window.reliquary = {
  state,
  site,
  eye: () => player.eye.toArray(),
  direction: () => { const d = new THREE.Vector3(); camera.getWorldDirection(d); return d.toArray(); },
  // screen position (CSS pixels) of a point in the model's (glTF, y up) frame
  project: (p) => {
    const v = new THREE.Vector3().fromArray(p).project(camera);
    const r = renderer.domElement.getBoundingClientRect();
    return [r.left + (v.x + 1) / 2 * r.width, r.top + (1 - v.y) / 2 * r.height];
  },
  // pixel statistics of the last frame: distinct colours (of a coarse sample) and the luminance spread
  frameStats: () => {
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const seen = new Set();
    let sum = 0, sum2 = 0, n = 0;
    for (let i = 0; i < px.length; i += 4 * 97) {
      const l = 0.299 * px[i] + 0.587 * px[i + 1] + 0.114 * px[i + 2];
      sum += l; sum2 += l * l; n++;
      seen.add((px[i] >> 3) << 10 | (px[i + 1] >> 3) << 5 | (px[i + 2] >> 3));
    }
    const mean = sum / n;
    return { width: w, height: h, colours: seen.size, mean, std: Math.sqrt(Math.max(0, sum2 / n - mean * mean)) };
  },
  // place the walk camera (no physics until the next key press moves it): eye (3,), direction (3,)
  setView: (eye, dir) => {
    flight = null;
    player.eye.fromArray(eye);
    const d = new THREE.Vector3().fromArray(dir).normalize();
    player.yaw = Math.atan2(-d.x, -d.z);
    player.pitch = Math.asin(THREE.MathUtils.clamp(d.y, -1, 1));
    state.frozen = true;
    renderOnce();
  },
  // the current frame's RGBA pixels, bottom row first, base64 (for image comparisons)
  pixels: () => {
    renderOnce();
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    let s = '';
    for (let i = 0; i < px.length; i += 0x8000) s += String.fromCharCode.apply(null, px.subarray(i, i + 0x8000));
    return { width: w, height: h, rgba: btoa(s) };
  },
  // the surface point under a screen position (CSS pixels), glTF frame, or null
  pickAt: (x, y) => { const p = pick(x, y); return p ? p.toArray() : null; },
  setMode,
  setMeasuring,
};

start();
