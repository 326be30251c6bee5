// The polyaffine editor page. It draws and sends requests; every solve happens in the Rust
// session behind the WebSocket (see crates/polyaffine-server/src/protocol.rs).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import './style.css';

// Planarity colour scale: viridis over [0, 1] % (values above 1 % and NaN take the top
// colour), the same scale as the `render` command: the eleven stops at t = 0, 0.1, …, 1 of
// VIRIDIS_STOPS in crates/polyaffine-render/src/colormap.rs, interpolated linearly in sRGB
// (crates/polyaffine-render/tests/web_scale.rs checks that this list equals those stops).
const VIRIDIS = ['#440154', '#482475', '#414487', '#355f8d', '#2a788e', '#21918c', '#22a884', '#44bf70', '#7ad151', '#bddf26', '#fde725'];
const VIRIDIS_SRGB = VIRIDIS.map((h) => [1, 3, 5].map((k) => parseInt(h.slice(k, k + 2), 16) / 255));
const SCALE_MAX_PERCENT = 1.0;
function viridis(value, out) {
  const t = Number.isNaN(value) ? 1 : Math.min(Math.max(value / SCALE_MAX_PERCENT, 0), 1);
  const x = t * (VIRIDIS.length - 1);
  const i = Math.min(Math.floor(x), VIRIDIS.length - 2);
  const s = x - i;
  const [a, b] = [VIRIDIS_SRGB[i], VIRIDIS_SRGB[i + 1]];
  return out.setRGB(...[0, 1, 2].map((k) => a[k] * (1 - s) + b[k] * s), THREE.SRGBColorSpace);
}
// CSS gradients interpolate in sRGB too.
document.getElementById('legend-bar').style.background =
  `linear-gradient(to right, ${VIRIDIS.join(', ')})`;

const $ = (id) => document.getElementById(id);
const view = $('view');

// ---------- three.js scene ----------
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color('#1b1d22');
const camera = new THREE.PerspectiveCamera(40, 1, 0.001, 1000);
camera.up.set(0, 0, 1); // meshes are z-up; OrbitControls reads this when constructed
scene.add(new THREE.HemisphereLight('#ffffff', '#445', 1.6));
const sun = new THREE.DirectionalLight('#ffffff', 1.4);
scene.add(sun);
const orbit = new OrbitControls(camera, renderer.domElement);
orbit.enableDamping = false;
const gizmo = new TransformControls(camera, renderer.domElement);
const gizmoHelper = gizmo.getHelper ? gizmo.getHelper() : gizmo;
scene.add(gizmoHelper);
const proxy = new THREE.Object3D();
scene.add(proxy);

const surfaceMaterial = new THREE.MeshStandardMaterial({
  vertexColors: true, flatShading: true, side: THREE.DoubleSide, roughness: 0.8, metalness: 0.0,
  polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
});
const edgeMaterial = new THREE.LineBasicMaterial({ color: '#101214' });
const handleMaterial = new THREE.PointsMaterial({ color: '#ff5a36', size: 9, sizeAttenuation: false, depthTest: false });
const activeHandleMaterial = new THREE.PointsMaterial({ color: '#ffe14d', size: 11, sizeAttenuation: false, depthTest: false });
const roiMaterial = new THREE.PointsMaterial({ color: '#7fd4ff', size: 4, sizeAttenuation: false });

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);

// ---------- editor state ----------
const editor = {
  mesh: null,        // { name, faces, boundaryLoops, info }
  positions: null,   // Float32Array 3 nv
  planarity: null,   // Float32Array nf
  stats: null,
  groups: [],        // handle groups (vertex lists)
  active: -1,        // group the gizmo moves
  roi: null,         // null = all
  modes: [],
  updates: 0,        // positions frames received
  modesReceived: 0,  // shape-space mode lists received
  errors: [],        // error messages shown
  ready: false,
};
window.editor = editor; // for the end-to-end test and the curious

let surface = null, edges = null, handlePoints = null, activePoints = null, roiPoints = null;
let triCorner = null; // vertex index of every triangle corner
let triFace = null;   // face of every triangle
let edgeList = null;  // vertex pairs

function buildMesh(msg) {
  editor.mesh = { name: msg.name, faces: msg.faces, boundaryLoops: msg.boundary_loops, info: msg.info };
  editor.groups = []; editor.active = -1; editor.roi = null; editor.modes = [];
  for (const o of [surface, edges]) if (o) { scene.remove(o); o.geometry.dispose(); }
  const corners = [], faceOf = [], seen = new Set(), el = [];
  msg.faces.forEach((f, fi) => {
    for (let k = 1; k + 1 < f.length; k++) { corners.push(f[0], f[k], f[k + 1]); faceOf.push(fi); }
    for (let k = 0; k < f.length; k++) {
      const a = f[k], b = f[(k + 1) % f.length];
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      if (!seen.has(key)) { seen.add(key); el.push(a, b); }
    }
  });
  triCorner = Uint32Array.from(corners); triFace = Uint32Array.from(faceOf); edgeList = Uint32Array.from(el);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * corners.length), 3));
  g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * corners.length), 3));
  surface = new THREE.Mesh(g, surfaceMaterial);
  const ge = new THREE.BufferGeometry();
  ge.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * el.length), 3));
  edges = new THREE.LineSegments(ge, edgeMaterial);
  scene.add(surface, edges);
  $('mesh-name').textContent = msg.name;
  $('mesh-size').textContent = `${msg.info.vertices} vertices, ${msg.info.faces} faces`;
  const loops = $('planar-loop');
  loops.innerHTML = '<option value="">none</option>' + msg.boundary_loops
    .map((l, i) => `<option value="${i}">loop ${i} (${l.length} vertices)</option>`).join('');
  $('modes').innerHTML = ''; $('mode-a').innerHTML = ''; $('mode-b').innerHTML = '';
  $('recentre').disabled = true;
  gizmo.detach();
  editor.needsFraming = true;
  updateSelectionViews();
}

function frameCamera() {
  surface.geometry.computeBoundingSphere();
  const s = surface.geometry.boundingSphere;
  orbit.target.copy(s.center);
  const fov = THREE.MathUtils.degToRad(Math.min(camera.fov, camera.fov * camera.aspect) / 2);
  const d = s.radius / Math.sin(fov) * 1.3;
  camera.position.copy(s.center).add(new THREE.Vector3(0.55, -0.75, 0.75).normalize().multiplyScalar(d));
  camera.near = s.radius / 100; camera.far = s.radius * 100;
  camera.updateProjectionMatrix();
  sun.position.copy(camera.position);
  orbit.update();
  gizmo.size = 0.9;
}

const tmpColor = new THREE.Color();
function applyPositions(buf) {
  const dv = new DataView(buf);
  const nv = dv.getUint32(0, true), nf = dv.getUint32(4, true);
  const data = new Float32Array(buf, 8, 3 * nv + nf);
  editor.positions = data.subarray(0, 3 * nv);
  editor.planarity = data.subarray(3 * nv);
  const p = surface.geometry.attributes.position.array, c = surface.geometry.attributes.color.array;
  for (let i = 0; i < triCorner.length; i++) {
    const v = triCorner[i];
    p[3 * i] = editor.positions[3 * v]; p[3 * i + 1] = editor.positions[3 * v + 1]; p[3 * i + 2] = editor.positions[3 * v + 2];
    viridis(editor.planarity[triFace[Math.floor(i / 3)]], tmpColor);
    c[3 * i] = tmpColor.r; c[3 * i + 1] = tmpColor.g; c[3 * i + 2] = tmpColor.b;
  }
  surface.geometry.attributes.position.needsUpdate = true;
  surface.geometry.attributes.color.needsUpdate = true;
  surface.geometry.computeVertexNormals();
  surface.geometry.computeBoundingSphere();
  const e = edges.geometry.attributes.position.array;
  for (let i = 0; i < edgeList.length; i++) {
    const v = edgeList[i];
    e[3 * i] = editor.positions[3 * v]; e[3 * i + 1] = editor.positions[3 * v + 1]; e[3 * i + 2] = editor.positions[3 * v + 2];
  }
  edges.geometry.attributes.position.needsUpdate = true;
  edges.geometry.computeBoundingSphere();
  if (editor.needsFraming) { frameCamera(); editor.needsFraming = false; }
  updateSelectionViews();
  editor.updates++;
}

function vertex(v) {
  const p = editor.positions;
  return new THREE.Vector3(p[3 * v], p[3 * v + 1], p[3 * v + 2]);
}

function pointsOf(list, material) {
  const g = new THREE.BufferGeometry();
  const a = new Float32Array(3 * list.length);
  list.forEach((v, i) => { a[3 * i] = editor.positions[3 * v]; a[3 * i + 1] = editor.positions[3 * v + 1]; a[3 * i + 2] = editor.positions[3 * v + 2]; });
  g.setAttribute('position', new THREE.BufferAttribute(a, 3));
  const o = new THREE.Points(g, material);
  o.renderOrder = 2;
  return o;
}

function updateSelectionViews() {
  for (const o of [handlePoints, activePoints, roiPoints]) if (o) { scene.remove(o); o.geometry.dispose(); }
  handlePoints = activePoints = roiPoints = null;
  if (!editor.positions) return;
  const others = editor.groups.filter((_, i) => i !== editor.active).flat();
  handlePoints = pointsOf(others, handleMaterial);
  activePoints = pointsOf(editor.active >= 0 ? editor.groups[editor.active] : [], activeHandleMaterial);
  roiPoints = pointsOf(editor.roi || [], roiMaterial);
  scene.add(handlePoints, activePoints, roiPoints);
  const nh = editor.groups.length;
  $('selection-info').textContent =
    `${nh} handle group${nh === 1 ? '' : 's'}` +
    (nh ? ` (${editor.groups.map((g) => g.length).join(', ')} vertices; active ${editor.active})` : '') +
    `; ROI: ${editor.roi ? editor.roi.length + ' vertices' : 'all'}`;
}

// ---------- readout ----------
function fmt(x) {
  if (x === 0) return '0';
  return Math.abs(x) < 1e-3 || Math.abs(x) >= 1e4 ? x.toExponential(2) : x.toPrecision(3);
}
function showStats(s) {
  editor.stats = s;
  $('pl-max').textContent = fmt(s.planarity.max);
  $('pl-mean').textContent = fmt(s.planarity.mean);
  $('iters').textContent = s.iterations;
  $('solve-ms').textContent = s.solve_ms.toFixed(1);
  $('converged').textContent = s.converged ? '(converged)' : '(refining…)';
  $('source').textContent = `${s.source}; constraint error ${fmt(s.max_constraint_error)}`;
}
function showError(message) {
  editor.errors.push(message);
  $('error-text').textContent = message;
  $('error').hidden = false;
}
$('error-close').onclick = () => { $('error').hidden = true; };

// ---------- connection ----------
let ws = null;
function send(msg) {
  if (ws && ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(msg));
}
function connect() {
  ws = new WebSocket(`${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`);
  ws.binaryType = 'arraybuffer';
  ws.onmessage = (ev) => {
    if (ev.data instanceof ArrayBuffer) { applyPositions(ev.data); return; }
    const msg = JSON.parse(ev.data);
    switch (msg.type) {
      case 'mesh': buildMesh(msg); break;
      case 'stats': showStats(msg); editor.ready = true; break;
      case 'state':
        $('undo').disabled = !msg.can_undo; $('redo').disabled = !msg.can_redo;
        $('energy').value = msg.energy;
        syncSelection(msg);
        break;
      case 'modes': showModes(msg); break;
      case 'error': showError(msg.message); break;
    }
  };
  ws.onclose = () => { showError('connection to the server lost; reload the page'); };
}

// ---------- selection ----------
const raycaster = new THREE.Raycaster();
function ndc(ev) {
  const r = renderer.domElement.getBoundingClientRect();
  return new THREE.Vector2(((ev.clientX - r.left) / r.width) * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1);
}
function pickVertex(ev) {
  raycaster.setFromCamera(ndc(ev), camera);
  const hit = raycaster.intersectObject(surface, false)[0];
  if (!hit) return -1;
  const f = editor.mesh.faces[triFace[hit.faceIndex]];
  let best = -1, bd = Infinity;
  for (const v of f) { const d = vertex(v).distanceToSquared(hit.point); if (d < bd) { bd = d; best = v; } }
  return best;
}
function verticesInBox(x0, y0, x1, y1) {
  const r = renderer.domElement.getBoundingClientRect();
  const out = [], p = new THREE.Vector3();
  const nv = editor.positions.length / 3;
  for (let v = 0; v < nv; v++) {
    p.set(editor.positions[3 * v], editor.positions[3 * v + 1], editor.positions[3 * v + 2]).project(camera);
    const sx = r.left + (p.x + 1) / 2 * r.width, sy = r.top + (1 - p.y) / 2 * r.height;
    if (p.z < 1 && sx >= x0 && sx <= x1 && sy >= y0 && sy <= y1) out.push(v);
  }
  return out;
}
// The session's handles and ROI are the truth (undo/redo restore them); a fresh empty group
// the user just opened stays until it gets vertices.
function syncSelection(msg) {
  const openEmpty = editor.active >= 0 && editor.active === editor.groups.length - 1 && editor.groups[editor.active].length === 0;
  editor.groups = msg.handles.map((g) => g.slice());
  if (openEmpty) editor.groups.push([]);
  if (editor.active >= editor.groups.length) editor.active = editor.groups.length - 1;
  editor.roi = msg.roi;
  // Re-seat the gizmo on the active group (undo/redo may have moved it).
  if (!gizmo.dragging && gizmo.object) attachGizmo();
  updateSelectionViews();
}
function mode() { return document.querySelector('input[name=mode]:checked').value; }

function sendHandles() {
  send({ type: 'set_handles', groups: editor.groups.filter((g) => g.length) });
  attachGizmo();
}
function attachGizmo() {
  if (editor.active < 0 || !editor.groups[editor.active]?.length) { gizmo.detach(); return; }
  const c = new THREE.Vector3();
  for (const v of editor.groups[editor.active]) c.add(vertex(v));
  c.divideScalar(editor.groups[editor.active].length);
  proxy.position.copy(c); proxy.quaternion.identity(); proxy.scale.set(1, 1, 1);
  proxy.updateMatrix();
  gizmo.attach(proxy);
  updateSelectionViews();
}
function addToHandle(list, additive) {
  if (!list.length) return;
  if (editor.active < 0) { editor.groups.push([]); editor.active = editor.groups.length - 1; }
  const g = editor.groups[editor.active];
  const taken = new Set(editor.groups.filter((_, i) => i !== editor.active).flat());
  const fresh = list.filter((v) => !taken.has(v));
  editor.groups[editor.active] = additive ? [...new Set([...g, ...fresh])] : fresh;
  sendHandles();
}
$('new-group').onclick = () => { editor.groups = editor.groups.filter((g) => g.length); editor.groups.push([]); editor.active = editor.groups.length - 1; gizmo.detach(); updateSelectionViews(); };
$('clear-handles').onclick = () => { editor.groups = []; editor.active = -1; sendHandles(); updateSelectionViews(); };
$('roi-all').onclick = () => { editor.roi = null; send({ type: 'set_roi', vertices: null }); updateSelectionViews(); };

// Clicks and boxes (a click that does not move is a pick; orbit otherwise).
let press = null;
const selbox = document.createElement('div');
selbox.id = 'selbox'; selbox.hidden = true; document.body.appendChild(selbox);
renderer.domElement.addEventListener('pointerdown', (ev) => {
  if (gizmo.dragging || gizmo.axis) return;
  press = { x: ev.clientX, y: ev.clientY, box: mode() !== 'handle' && ev.button === 0 };
  if (press.box) { orbit.enabled = false; }
});
renderer.domElement.addEventListener('pointermove', (ev) => {
  if (!press || !press.box) return;
  const x0 = Math.min(press.x, ev.clientX), y0 = Math.min(press.y, ev.clientY);
  Object.assign(selbox.style, { left: `${x0}px`, top: `${y0}px`, width: `${Math.abs(ev.clientX - press.x)}px`, height: `${Math.abs(ev.clientY - press.y)}px` });
  selbox.hidden = false;
});
renderer.domElement.addEventListener('pointerup', (ev) => {
  if (!press || !editor.positions) { press = null; return; }
  const moved = Math.hypot(ev.clientX - press.x, ev.clientY - press.y);
  const m = mode();
  if (press.box) {
    selbox.hidden = true; orbit.enabled = true;
    const list = verticesInBox(Math.min(press.x, ev.clientX), Math.min(press.y, ev.clientY), Math.max(press.x, ev.clientX), Math.max(press.y, ev.clientY));
    if (m === 'roi-box' && list.length) { editor.roi = list; send({ type: 'set_roi', vertices: list }); updateSelectionViews(); }
    if (m === 'handle-box') addToHandle(list, ev.shiftKey);
  } else if (moved < 4 && ev.button === 0) {
    const v = pickVertex(ev);
    if (v >= 0) {
      const owner = editor.groups.findIndex((g) => g.includes(v));
      if (owner >= 0 && !ev.shiftKey) { editor.active = owner; attachGizmo(); } else addToHandle([v], ev.shiftKey);
    }
  }
  press = null;
});

// ---------- gizmo drags ----------
let dragStart = null, pendingDrag = null;
gizmo.addEventListener('dragging-changed', (ev) => {
  orbit.enabled = !ev.value;
  if (ev.value) { proxy.updateMatrix(); dragStart = proxy.matrix.clone().invert(); }
  else { flushDrag(); send({ type: 'drag_end' }); dragStart = null; }
});
gizmo.addEventListener('objectChange', () => {
  if (!dragStart) return;
  proxy.updateMatrix();
  // Targets = (current proxy pose) · (pose at drag start)⁻¹ applied to the base positions.
  pendingDrag = new THREE.Matrix4().multiplyMatrices(proxy.matrix, dragStart);
});
function flushDrag() {
  if (pendingDrag) { send({ type: 'drag', handle: editor.active, matrix: Array.from(pendingDrag.elements) }); pendingDrag = null; }
}
for (const b of document.querySelectorAll('[data-gizmo]')) b.onclick = () => gizmo.setMode(b.dataset.gizmo);
window.addEventListener('keydown', (ev) => {
  if (ev.target.tagName === 'INPUT' && ev.target.type !== 'range') return;
  if (ev.key === 'w') gizmo.setMode('translate');
  if (ev.key === 'e') gizmo.setMode('rotate');
  if (ev.key === 'r') gizmo.setMode('scale');
  if ((ev.ctrlKey || ev.metaKey) && ev.key === 'z') { ev.preventDefault(); undoRedo(ev.shiftKey ? 'redo' : 'undo'); }
  if ((ev.ctrlKey || ev.metaKey) && ev.key === 'y') { ev.preventDefault(); undoRedo('redo'); }
});

// ---------- deformation controls ----------
$('energy').onchange = () => send({ type: 'set_energy', energy: $('energy').value });
$('lambda').oninput = () => {
  const l = 10 ** Number($('lambda').value);
  $('lambda-value').textContent = l.toPrecision(2);
  send({ type: 'set_lambda', lambda: l });
};
$('planar-loop').onchange = () => {
  const v = $('planar-loop').value;
  send({ type: 'set_planar_loop', boundary_loop: v === '' ? null : Number(v) });
};
$('planarize').onclick = () => send({ type: 'planarize' });
function undoRedo(which) {
  // The session restores handles too; the page forgets its gizmo pose and reselects.
  send({ type: which });
  gizmo.detach();
}
$('undo').onclick = () => undoRedo('undo');
$('redo').onclick = () => undoRedo('redo');
$('reset').onclick = () => send({ type: 'reset' });
$('interp').oninput = () => {
  const t = Number($('interp').value);
  $('interp-value').textContent = t.toFixed(2);
  send({ type: 'interpolate', t });
};

// ---------- shape space ----------
const pad = $('pad'), padCtx = pad.getContext('2d');
const PAD_RANGE = 0.15; // amplitudes in bbox diagonals at the pad's edge
let padPoint = { u: 0, v: 0 };
function drawPad() {
  const w = pad.width, h = pad.height;
  padCtx.clearRect(0, 0, w, h);
  padCtx.strokeStyle = '#445'; padCtx.beginPath();
  padCtx.moveTo(w / 2, 0); padCtx.lineTo(w / 2, h); padCtx.moveTo(0, h / 2); padCtx.lineTo(w, h / 2); padCtx.stroke();
  const x = (padPoint.u / PAD_RANGE + 1) / 2 * w, y = (1 - padPoint.v / PAD_RANGE) / 2 * h;
  padCtx.fillStyle = '#ffe14d'; padCtx.beginPath(); padCtx.arc(x, y, 5, 0, 2 * Math.PI); padCtx.fill();
}
function showModes(msg) {
  editor.modes = msg.eigenvalues;
  editor.modesReceived++;
  $('modes').innerHTML = msg.eigenvalues.map((e, i) => `<li>mode ${i}: λ = ${e.toExponential(3)}</li>`).join('') +
    `<li style="list-style:none">null-space dimension ${msg.dimension}</li>`;
  const opts = msg.eigenvalues.map((_, i) => `<option value="${i}">${i}</option>`).join('');
  const a = $('mode-a').value, b = $('mode-b').value;
  $('mode-a').innerHTML = opts; $('mode-b').innerHTML = opts;
  $('mode-a').value = a || '0'; $('mode-b').value = b || (msg.eigenvalues.length > 1 ? '1' : '0');
  $('recentre').disabled = msg.eigenvalues.length === 0;
  padPoint = { u: 0, v: 0 }; drawPad();
}
function pair() { return [Number($('mode-a').value), Number($('mode-b').value)]; }
let padDown = false;
function padMove(ev) {
  if (!editor.modes.length) return;
  const r = pad.getBoundingClientRect();
  padPoint = {
    u: ((ev.clientX - r.left) / r.width * 2 - 1) * PAD_RANGE,
    v: (1 - (ev.clientY - r.top) / r.height * 2) * PAD_RANGE,
  };
  drawPad();
  send({ type: 'shape_space_point', pair: pair(), u: padPoint.u, v: padPoint.v });
}
pad.addEventListener('pointerdown', (ev) => { padDown = true; pad.setPointerCapture(ev.pointerId); padMove(ev); });
pad.addEventListener('pointermove', (ev) => { if (padDown) padMove(ev); });
pad.addEventListener('pointerup', () => { padDown = false; });
$('modes-compute').onclick = () => send({ type: 'shape_space', modes: 8 });
$('recentre').onclick = () => send({ type: 'recentre', pair: pair(), u: padPoint.u, v: padPoint.v });
drawPad();

// ---------- open and drop ----------
async function openFile(file) {
  $('error').hidden = true;
  let res;
  try {
    res = await fetch(`/api/mesh?name=${encodeURIComponent(file.name)}`, { method: 'POST', body: file });
  } catch (e) { showError(`upload failed: ${e}`); return; }
  const body = await res.json().catch(() => ({ error: `HTTP ${res.status}` }));
  if (!res.ok) { showError(body.error || `HTTP ${res.status}`); return; }
  send({ type: 'reload' });
}
$('file-input').onchange = (ev) => { if (ev.target.files[0]) openFile(ev.target.files[0]); ev.target.value = ''; };
window.addEventListener('dragover', (ev) => { ev.preventDefault(); $('drop-hint').hidden = false; });
window.addEventListener('dragleave', () => { $('drop-hint').hidden = true; });
window.addEventListener('drop', (ev) => {
  ev.preventDefault(); $('drop-hint').hidden = true;
  const f = ev.dataTransfer.files[0];
  if (f) openFile(f);
});
editor.openFile = openFile;

// ---------- loop ----------
function animate() {
  flushDrag(); // at most one drag message per frame; the server coalesces the rest
  renderer.render(scene, camera);
  requestAnimationFrame(animate);
}
resize();
connect();
animate();

// Screen position of a mesh vertex or of the gizmo centre (for the end-to-end test).
editor.screenOf = (p) => {
  const r = renderer.domElement.getBoundingClientRect();
  camera.updateMatrixWorld(); // it may not have been rendered since it last moved
  const q = p.clone().project(camera);
  return { x: r.left + (q.x + 1) / 2 * r.width, y: r.top + (1 - q.y) / 2 * r.height };
};
editor.vertexScreen = (v) => editor.screenOf(vertex(v));
editor.gizmoScreen = () => editor.screenOf(proxy.position);
