// homap report viewer: reads the JSON metadata and base64 binary arrays embedded in the page and shows A and B
// side by side with their cycles, samples, periodic potentials, fields, curve sets and a carried checker
// texture, plus the matrices of the result.
// Bundled with three.js into one IIFE by build.mjs and inlined into every report by the C++ writer.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import css from './viewer.css';
import { fieldColor, fieldGlyphs, glyphKind, indexText, SIGN_COLORS, singularitySpheres } from './fields.js';
import { CHECKER_GLSL, checkerColor, curveGroup, MARK_COLOR } from './curves.js';

const meta = JSON.parse(document.getElementById('homap-meta').textContent);
const result = meta.result;
const n = 2 * result.genus;
const fields = meta.fields ?? [];  // only in reports with fields (homap field --report)
const labels = meta.labels ?? {};
const curveSets = meta.curves ?? [];  // only in reports with curves (homap homeomorphism --report)
const texture = meta.texture ?? null;

// ---------- embedded binary arrays ----------
function decodeBlob(desc) {
  if (!desc) return null;
  const el = document.getElementById(desc.id);
  const text = el.textContent;
  let bytes;
  if (typeof Uint8Array.fromBase64 === 'function') {
    bytes = Uint8Array.fromBase64(text);
  } else {
    const bin = atob(text);
    bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  }
  el.textContent = '';  // release the text copy
  const Type = { u32: Uint32Array, i32: Int32Array, f32: Float32Array }[desc.dtype];
  if (!Type) throw new Error(`blob ${desc.id}: unknown dtype ${desc.dtype}`);
  const array = new Type(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
  if (array.length !== desc.count) throw new Error(`blob ${desc.id}: ${array.length} values, expected ${desc.count}`);
  return array;
}

// ---------- DOM ----------
function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'style' && typeof v === 'object') Object.assign(el.style, v);
    else if (k.startsWith('on')) el.addEventListener(k.slice(2), v);
    else if (v !== undefined && v !== null && v !== false) el.setAttribute(k, v === true ? '' : v);
  }
  for (const c of children.flat()) if (c !== null && c !== undefined) el.append(c instanceof Node ? c : String(c));
  return el;
}
const style = document.createElement('style');
style.textContent = css;
document.head.append(style);

const baseName = (p) => String(p || '').split(/[\\/]/).pop();
const rgb = (j) => meta.palette[j] || [0, 0, 0];
const cssColor = (j) => `rgb(${rgb(j).join(',')})`;
const swatch = (j, dashed) => h('span', { class: 'swatch' + (dashed ? ' dashed' : ''), style: { background: cssColor(j) } });
const sub = (s, i) => [s, h('sub', {}, String(i))];  // 0-based, as in result.json and the files

function formatNumber(x, digits = 4) {
  if (typeof x !== 'number') return String(x);
  if (Number.isInteger(x)) return String(x);
  const a = Math.abs(x);
  return a !== 0 && (a < 1e-3 || a >= 1e6) ? x.toExponential(digits - 1) : x.toFixed(digits);
}

/// A matrix as a table; every cell keeps its exact value in data-value.
function matrixTable(id, m, rowLabel, colLabel, digits) {
  const head = h('tr', {}, h('th'), m.length ? m[0].map((_, j) => h('th', {}, colLabel(j))) : []);
  const rows = m.map((row, i) => h('tr', {}, h('th', {}, rowLabel(i)),
    row.map((x) => h('td', { 'data-value': String(x) }, formatNumber(x, digits)))));
  return h('table', { class: 'matrix', id }, head, rows);
}

const app = h('div', { id: 'homap' });
document.body.append(app);
const status = result.status ?? 'unknown';
app.append(h('header', {},
  h('h1', {}, meta.title),
  h('span', {}, 'genus ', h('b', {}, String(result.genus))),
  h('span', {}, 'status ', h('span', { id: 'status', class: status === 'optimal' ? 'status-optimal' : 'status-other' }, status)),
  result.orientation ? h('span', {}, 'orientation ', h('b', { id: 'orientation' }, result.orientation)) : null,
  result.objective !== undefined ? h('span', {}, 'objective ', h('span', { class: 'mono', id: 'objective' }, formatNumber(result.objective, 6))) : null));
const viewsEl = h('div', { class: 'views' });
const panel = h('aside', { id: 'panel' });
app.append(h('main', {}, viewsEl, panel));

// ---------- rendering ----------
const surfaceVertexShader = /* glsl */`
attribute vec2 zfield;
attribute vec3 tcoord;
varying vec3 vNormal;
varying vec3 vViewPosition;
varying vec2 vZ;
varying vec3 vT;
void main() {
  vNormal = normalize(normalMatrix * normal);
  vZ = zfield;
  vT = tcoord;
  vec4 mv = modelViewMatrix * vec4(position, 1.0);
  vViewPosition = mv.xyz;
  gl_Position = projectionMatrix * mv;
}`;
// Potentials arrive as unit vectors z = exp(2πiφ) per vertex, so interpolation never sees φ's integer jumps;
// the angle is recovered per fragment. mode 0: plain, 1: cyclic color, 2: isolines φ ∈ Z/isolines. With
// textureOn the plain color is the checker at the interpolated texture coordinate (curves.js).
const surfaceFragmentShader = /* glsl */`
uniform int mode;
uniform int textureOn;
uniform float isolines;
uniform vec3 baseColor;
varying vec3 vNormal;
varying vec3 vViewPosition;
varying vec2 vZ;
varying vec3 vT;
${CHECKER_GLSL}
vec3 cyclic(float t) { return 0.55 + 0.45 * cos(6.2831853 * (t + vec3(0.0, 0.3333, 0.6667))); }
void main() {
  vec3 normal = normalize(vNormal);
  vec3 toEye = normalize(-vViewPosition);
  float lambert = abs(dot(normal, toEye));
  float light = 0.3 + 0.7 * lambert + 0.15 * pow(lambert, 24.0);
  vec3 color = textureOn == 1 ? checker(vT) : baseColor;
  if (mode > 0) {
    if (length(vZ) < 0.15) {
      color = vec3(0.55);
    } else {
      float t = atan(vZ.y, vZ.x) / 6.2831853;
      if (mode == 1) {
        color = cyclic(t);
      } else {
        float s = t * isolines;
        float d = abs(fract(s + 0.5) - 0.5) / max(fwidth(s), 1e-6);
        float line = 1.0 - clamp(d - 0.75, 0.0, 1.0);
        color = mix(mix(baseColor, cyclic(t), 0.25), vec3(0.08), line);
      }
    }
  }
  gl_FragColor = vec4(color * light, 1.0);
}`;

function vertexNormalsOf(geometry) {
  geometry.computeVertexNormals();
  return geometry.getAttribute('normal').array;
}

class View {
  constructor(side, info) {
    this.side = side;
    this.info = info;
    this.renderCount = 0;
    this.canvas = h('canvas', { id: `canvas-${side}`, tabindex: 0 });
    this.label = h('div', { class: 'label', title: info.name }, h('b', {}, side.toUpperCase()), ': ', baseName(info.name) || '(unnamed)',
      h('span', { class: 'note' }, `  ${info.vertices.toLocaleString()} vertices, ${info.faces.toLocaleString()} faces`));
    this.legend = h('div', { class: 'legend', id: `legend-${side}` });
    this.el = h('div', { class: 'view', id: `view-${side}` }, this.canvas, this.label, this.legend);
    viewsEl.append(this.el);

    this.renderer = new THREE.WebGLRenderer({ canvas: this.canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf5f5f3);
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.addEventListener('change', () => this.onControlsChange());
    this.root = new THREE.Group();
    this.scene.add(this.root);

    const positions = decodeBlob(info.positions);
    const triangles = decodeBlob(info.triangles);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setIndex(new THREE.BufferAttribute(triangles, 1));
    this.normals = vertexNormalsOf(geometry);
    this.positions = positions;
    this.triangles = triangles;
    this.zfield = new THREE.BufferAttribute(new Float32Array(2 * info.vertices), 2);
    geometry.setAttribute('zfield', this.zfield);
    this.textureCoords = texture ? decodeBlob(texture[side]) : null;
    geometry.setAttribute('tcoord', new THREE.BufferAttribute(this.textureCoords || new Float32Array(3 * info.vertices), 3));
    geometry.computeBoundingSphere();
    this.material = new THREE.ShaderMaterial({
      vertexShader: surfaceVertexShader,
      fragmentShader: surfaceFragmentShader,
      uniforms: { mode: { value: 0 }, isolines: { value: 8 }, baseColor: { value: new THREE.Color(0.86, 0.86, 0.84) },
        textureOn: { value: this.textureCoords ? 1 : 0 }, checkCell: { value: texture ? texture.cell : 1 },
        checkLow: { value: new THREE.Vector3(...(texture ? texture.low : [0, 0, 0])) },
        checkHigh: { value: new THREE.Vector3(...(texture ? texture.high : [1, 1, 1])) } },
      side: THREE.DoubleSide,
      polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
    });
    this.mesh = new THREE.Mesh(geometry, this.material);
    this.mesh.userData.homapKind = 'surface';
    this.root.add(this.mesh);
    // Normalize to the unit sphere around the origin, so linked cameras mean the same thing on A and B.
    const sphere = geometry.boundingSphere;
    const scale = 1 / (sphere.radius || 1);
    this.root.scale.setScalar(scale);
    this.root.position.copy(sphere.center).multiplyScalar(-scale);
    this.potentials = decodeBlob(info.potentials);
    this.cycleGroup = new THREE.Group();
    this.root.add(this.cycleGroup);
    this.samples = null;
    const samples = decodeBlob(info.samples);
    if (samples) this.addSamples(samples);
    this.fieldGroups = fields.map((field, j) => this.addField(field, j));
    this.curveGroups = curveSets.map((set) => {
      const desc = set[side];
      if (!desc) return null;
      const group = curveGroup(desc, decodeBlob(desc.points), decodeBlob(desc.normals), decodeBlob(desc.marks), set.closed, rgb,
        0.018 * this.mesh.geometry.boundingSphere.radius);
      this.root.add(group);
      return group;
    });
    this.resetCamera();
    new ResizeObserver(() => this.resize()).observe(this.el);
    this.resize();
  }

  resetCamera() {
    this.camera.position.set(0, 0.4, 3.4);
    this.camera.up.set(0, 1, 0);
    this.controls.target.set(0, 0, 0);
    this.controls.update();
  }

  resize() {
    const w = Math.max(1, this.el.clientWidth), hgt = Math.max(1, this.el.clientHeight);
    this.renderer.setSize(w, hgt, false);
    this.camera.aspect = w / hgt;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.renderer.render(this.scene, this.camera);
      this.renderCount += 1;
    });
  }

  onControlsChange() {
    this.requestRender();
    if (!viewer.linked || viewer.syncing) return;
    viewer.syncing = true;
    for (const other of viewer.viewList) if (other !== this) other.copyCameraFrom(this);
    viewer.syncing = false;
  }

  copyCameraFrom(view) {
    this.camera.position.copy(view.camera.position);
    this.camera.up.copy(view.camera.up);
    this.controls.target.copy(view.controls.target);
    this.controls.update();
    this.requestRender();
  }

  /// A closed vertex loop as a thick polyline, pushed off the surface along the vertex normals.
  addCycle(loop, colorIndex, { dashed = false, label = '' } = {}) {
    const p = this.positions, nrm = this.normals;
    let length = 0;
    for (let i = 0; i < loop.length; ++i) {
      const u = loop[i], v = loop[(i + 1) % loop.length];
      length += Math.hypot(p[3 * u] - p[3 * v], p[3 * u + 1] - p[3 * v + 1], p[3 * u + 2] - p[3 * v + 2]);
    }
    const offset = 0.25 * length / loop.length;
    const points = [];
    for (let i = 0; i <= loop.length; ++i) {
      const v = loop[i % loop.length];
      for (let c = 0; c < 3; ++c) points.push(p[3 * v + c] + offset * nrm[3 * v + c]);
    }
    const geometry = new LineGeometry();
    geometry.setPositions(points);
    const [r, g, b] = rgb(colorIndex);
    const material = new LineMaterial({
      color: new THREE.Color().setRGB(r / 255, g / 255, b / 255, THREE.SRGBColorSpace), linewidth: 4, worldUnits: false,
      dashed, dashSize: 0.025 * this.mesh.geometry.boundingSphere.radius, gapSize: 0.015 * this.mesh.geometry.boundingSphere.radius,
    });
    const line = new Line2(geometry, material);
    if (dashed) line.computeLineDistances();
    line.userData = { homapKind: 'cycle', index: colorIndex, label, vertices: loop.length };
    this.cycleGroup.add(line);
    return line;
  }

  addSamples(points) {
    const count = points.length / 3;
    const colors = new Float32Array(points.length);
    const color = new THREE.Color();
    for (let i = 0; i < count; ++i) {  // golden-angle hues: sample i has the same color on A and B
      color.setHSL((i * 0.618034) % 1, 0.85, 0.45, THREE.SRGBColorSpace);
      colors.set([color.r, color.g, color.b], 3 * i);
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(points, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    this.samples = new THREE.Points(geometry, new THREE.PointsMaterial({ size: 5, sizeAttenuation: false, vertexColors: true }));
    this.samples.userData.homapKind = 'samples';
    this.samples.visible = false;
    this.root.add(this.samples);
  }

  /// Field j on this side (null when it has no vectors here): glyphs and singular vertices in one group.
  addField(field, j) {
    const desc = field[this.side];
    if (!desc) return null;
    const group = new THREE.Group();
    group.userData = { homapKind: 'field', index: j };
    const vectors = decodeBlob(desc.vectors);
    group.add(fieldGlyphs(this.positions, this.triangles, vectors, field.n, fieldColor(j)));
    group.userData.vectors = vectors;  // all faces, as decoded (for scripting and tests)
    const pairs = decodeBlob(desc.singularities);
    this.singularPairs = this.singularPairs || [];
    this.singularPairs[j] = pairs || new Int32Array(0);
    if (pairs) group.add(singularitySpheres(this.positions, pairs, 0.014 * this.mesh.geometry.boundingSphere.radius));
    group.visible = j === 0;  // one field at a time by default: glyphs of two fields share the barycenters
    this.root.add(group);
    return group;
  }

  /// mode: 'off' | 'color' | 'isolines'; j: which potential.
  showPotential(mode, j, isolines) {
    const k = this.info.potential_count;
    if (!this.potentials || mode === 'off' || j >= k) {
      this.material.uniforms.mode.value = 0;
    } else {
      const nv = this.info.vertices, z = this.zfield.array, phi = this.potentials.subarray(j * nv, (j + 1) * nv);
      for (let v = 0; v < nv; ++v) {
        const t = phi[v];
        if (Number.isNaN(t)) { z[2 * v] = 0; z[2 * v + 1] = 0; continue; }
        const a = 2 * Math.PI * (t - Math.floor(t));
        z[2 * v] = Math.cos(a);
        z[2 * v + 1] = Math.sin(a);
      }
      this.zfield.needsUpdate = true;
      this.material.uniforms.mode.value = mode === 'color' ? 1 : 2;
      this.material.uniforms.isolines.value = isolines;
    }
    this.requestRender();
  }
}

const viewer = {
  meta, result, linked: true, syncing: false, ready: false,
  views: {}, viewList: [],
  curveSetCount: curveSets.length,
  cycleCount(side) {
    let count = 0;
    this.views[side].scene.traverse((o) => { if (o.userData && o.userData.homapKind === 'cycle' && o.visible && o.parent.visible) count += 1; });
    return count;
  },
};
window.homapViewer = viewer;

for (const side of ['a', 'b']) {
  const view = new View(side, meta[side]);
  viewer.views[side] = view;
  viewer.viewList.push(view);
}
const A = viewer.views.a, B = viewer.views.b;

// ---------- cycles and legends ----------
const M = result.homology_map;
function imageReadout(j) {  // f_*[a_j] = Σ_i M_ij [b_i]
  const terms = [];
  for (let i = 0; i < n; ++i) {
    const c = M[i][j];
    if (c === 0) continue;
    const sign = c < 0 ? '−' : (terms.length ? '+' : '');
    const mag = Math.abs(c) === 1 ? '' : String(Math.abs(c));
    terms.push(h('span', {}, terms.length ? ` ${sign} ` : sign, mag, swatch(i, true), ...sub('b', i)));
  }
  return terms.length ? terms : ['0'];
}

// The cycles' legends go into their own box per view, hidden with the cycles.
for (const v of viewer.viewList) { v.cycleLegend = h('div', { class: 'cycle-legend' }); v.legend.append(v.cycleLegend); }
result.basis_a.forEach((loop, j) => A.addCycle(loop, j, { label: `a${j + 1}` }));
A.cycleLegend.append(h('div', {}, h('b', {}, 'Basis cycles of A: '),
  ...result.basis_a.map((_, j) => h('span', { style: { marginRight: '8px' } }, swatch(j), ...sub('a', j)))));
const imageCycles = meta.image_cycles_b;
if (imageCycles) {
  imageCycles.forEach((loop, j) => B.addCycle(loop, j, { label: `f*[a${j + 1}]` }));
  B.cycleLegend.append(h('div', {}, h('b', {}, 'Images: '), 'same color as on A = a representative cycle of f', h('sub', {}, '*'), '[a', h('sub', {}, 'j'), ']'),
    h('div', {}, ...imageCycles.map((_, j) => h('span', { style: { marginRight: '8px' } }, swatch(j), 'f', h('sub', {}, '*'), '[a', h('sub', {}, String(j + 1)), ']'))));
} else {
  result.basis_b.forEach((loop, i) => B.addCycle(loop, i, { dashed: true, label: `b${i + 1}` }));
  B.cycleLegend.append(h('div', {}, h('b', {}, 'Dashed: B\u2019s own basis cycles b', h('sub', {}, 'i'), ' (no image cycles given); '), 'images read from M:'),
    ...result.basis_a.map((_, j) => h('div', { class: 'readout', 'data-j': j }, swatch(j), 'f', h('sub', {}, '*'), '[a', h('sub', {}, String(j + 1)), '] = ', ...imageReadout(j))));
}

// ---------- curve sets and texture: legends ----------
const markDot = () => h('span', { class: 'dot', style: { background: `rgb(${MARK_COLOR.join(',')})` } });
for (const view of viewer.viewList) {
  curveSets.forEach((set, j) => {
    const desc = set[view.side];
    if (!desc) return;
    view.legend.append(h('div', { class: 'curve-legend', 'data-set': j }, h('b', {}, `${set.name}: `),
      ...desc.colors.map((c, k) => h('span', { style: { marginRight: '8px' } }, swatch(c), String(k))),
      desc.mark_count ? [markDot(), ` ${desc.mark_count} marked`] : ''));
  });
  if (view.textureCoords) view.legend.append(h('div', { class: 'texture-legend' }, h('b', {}, 'Texture: '), texture.name));
}
if (meta.cycles_visible === false) for (const v of viewer.viewList) { v.cycleGroup.visible = false; v.cycleLegend.style.display = 'none'; }

// ---------- fields: legends ----------
const fieldSwatch = (j) => h('span', { class: 'swatch', style: { background: `rgb(${fieldColor(j).join(',')})` } });
const signDot = (k) => h('span', { class: 'dot', style: { background: `rgb(${(k > 0 ? SIGN_COLORS.positive : SIGN_COLORS.negative).join(',')})` } });
for (const view of viewer.viewList) {
  fields.forEach((field, j) => {
    if (!view.fieldGroups[j]) return;
    const counts = new Map();  // index numerator -> vertices
    const pairs = view.singularPairs[j];
    for (let s = 0; s < pairs.length; s += 2) counts.set(pairs[s + 1], (counts.get(pairs[s + 1]) ?? 0) + 1);
    const cones = [...counts.entries()].sort((x, y) => x[0] - y[0])
      .map(([k, c]) => h('span', { class: 'cone', 'data-index': k, 'data-count': c }, signDot(k), `${indexText(k, field.n)} \u00d7${c} `));
    const el = h('div', { class: 'field-legend', 'data-field': j }, fieldSwatch(j), h('b', {}, field.name), ` (${glyphKind(field.n)})`,
      cones.length ? [': singularities ', ...cones] : (field.n === 1 ? '' : ': no singularities'));
    el.style.display = view.fieldGroups[j].visible ? '' : 'none';
    view.fieldLegends = view.fieldLegends || [];
    view.fieldLegends[j] = el;
    view.legend.append(el);
  });
}

// ---------- panel: controls ----------
function checkbox(id, text, checked, onchange, disabled = false) {
  const input = h('input', { type: 'checkbox', id, checked, disabled, onchange: (e) => onchange(e.target.checked) });
  return h('label', {}, input, ' ', text);
}
function renderAll() { for (const v of viewer.viewList) v.requestRender(); }

const potentialCount = Math.max(A.info.potential_count, B.info.potential_count);
const potentialMode = h('select', { id: 'potential-mode', disabled: potentialCount === 0 },
  h('option', { value: 'off' }, 'off'), h('option', { value: 'color' }, 'color'), h('option', { value: 'isolines' }, 'isolines'));
const potentialIndex = h('select', { id: 'potential-index', disabled: potentialCount === 0 },
  Array.from({ length: potentialCount }, (_, j) => h('option', { value: j }, `\u03c6${j + 1}`)));
const isolineCount = h('input', { id: 'isoline-count', type: 'number', min: 1, max: 64, value: 8, style: { width: '4em' }, disabled: potentialCount === 0 });
function updatePotentials() {
  const mode = potentialMode.value, j = Number(potentialIndex.value || 0), k = Number(isolineCount.value) || 8;
  for (const v of viewer.viewList) v.showPotential(mode, j, k);
}
for (const el of [potentialMode, potentialIndex, isolineCount]) el.addEventListener('change', updatePotentials);
viewer.setPotentials = (mode, j = 0, isolines = 8) => {
  potentialMode.value = mode; potentialIndex.value = String(j); isolineCount.value = String(isolines); updatePotentials();
};
const hasSamples = !!(A.samples || B.samples);
const samplesLabel = labels.samples || 'map samples';
viewer.setSamplesVisible = (on) => { for (const v of viewer.viewList) if (v.samples) v.samples.visible = on; renderAll(); };
viewer.setCyclesVisible = (on) => {
  for (const v of viewer.viewList) { v.cycleGroup.visible = on; v.cycleLegend.style.display = on ? '' : 'none'; }
  const box = document.getElementById('show-cycles');
  if (box) box.checked = on;
  renderAll();
};
/// Curves (and marked points) of set j drawn on a side (0 while the set is hidden or not on that side).
const curvePart = (side, j) => { const g = viewer.views[side].curveGroups[j]; return g && g.visible ? g : null; };
viewer.curveCount = (side, j) => curvePart(side, j)?.children.filter((o) => o.userData.homapKind === 'curve').length ?? 0;
viewer.curveColors = (side, j) => viewer.views[side].curveGroups[j]?.children.filter((o) => o.userData.homapKind === 'curve').map((o) => o.userData.color) ?? null;
viewer.markCount = (side, j) => curvePart(side, j)?.children.find((o) => o.userData.homapKind === 'curve-marks')?.userData.count ?? 0;
viewer.setCurvesVisible = (j, on) => {
  for (const v of viewer.viewList) if (v.curveGroups[j]) v.curveGroups[j].visible = on;
  const box = document.getElementById(`show-curves-${j}`);
  if (box) box.checked = on;
  renderAll();
};
viewer.texture = texture;
viewer.checkerColor = (p) => checkerColor(texture, p);
viewer.textureCoords = (side) => viewer.views[side].textureCoords;
viewer.setTextureVisible = (on) => {
  for (const v of viewer.viewList) v.material.uniforms.textureOn.value = on && v.textureCoords ? 1 : 0;
  const box = document.getElementById('show-texture');
  if (box) box.checked = on;
  renderAll();
};
const curveControls = curveSets.map((set, j) => checkbox(`show-curves-${j}`, set.name, true, (on) => viewer.setCurvesVisible(j, on)));
const textureControls = texture ? [checkbox('show-texture', texture.name, true, (on) => viewer.setTextureVisible(on))] : [];
viewer.fieldCount = fields.length;
viewer.fieldColor = fieldColor;
viewer.setFieldVisible = (j, on) => {
  for (const v of viewer.viewList) {
    if (!v.fieldGroups[j]) continue;
    v.fieldGroups[j].visible = on;
    v.fieldLegends[j].style.display = on ? '' : 'none';
  }
  const box = document.getElementById(`show-field-${j}`);
  if (box) box.checked = on;
  renderAll();
};
const fieldPart = (side, j, kind) => {
  const group = viewer.views[side].fieldGroups[j];
  const part = group && group.children.find((o) => o.userData.homapKind === kind);
  return part && group.visible ? part.userData : null;
};
/// Glyphs / singular vertices of field j drawn on a side (0 while the field is hidden or not on that side).
viewer.fieldGlyphCount = (side, j) => fieldPart(side, j, 'field-glyphs')?.glyphs ?? 0;
viewer.fieldVectors = (side, j) => viewer.views[side].fieldGroups[j]?.userData.vectors ?? null;
viewer.singularityCount = (side, j) => fieldPart(side, j, 'field-singularities')?.count ?? 0;
function fieldToggle(field, j) {
  const faces = (side) => {
    const group = viewer.views[side].fieldGroups[j];
    if (!group) return `not on ${side.toUpperCase()}`;
    const glyphs = group.children[0].userData.glyphs, all = viewer.views[side].info.faces;
    return `${side.toUpperCase()}: ${glyphs === all ? 'every face' : `${glyphs.toLocaleString()} of ${all.toLocaleString()} faces`}`;
  };
  return h('label', {}, h('input', { type: 'checkbox', id: `show-field-${j}`, checked: j === 0,
    onchange: (e) => viewer.setFieldVisible(j, e.target.checked) }), ' ', fieldSwatch(j), `${field.name} (${glyphKind(field.n)}; ${faces('a')}, ${faces('b')})`);
}
const fieldControls = fields.length === 0 ? [] : [h('div', { id: 'fields' }, h('b', {}, 'Fields'), ...fields.map(fieldToggle),
  h('div', { class: 'note' }, 'glyphs at face barycenters (a sample when there are more than 4000 faces); ',
    signDot(1), 'positive and ', signDot(-1), 'negative singular vertices, index in the legend'))];

panel.append(h('h2', {}, 'View'),
  checkbox('link-cameras', 'link cameras', true, (on) => { viewer.linked = on; if (on) B.copyCameraFrom(A); }),
  checkbox('show-cycles', 'cycles', meta.cycles_visible !== false, (on) => viewer.setCyclesVisible(on)),
  ...curveControls, ...textureControls,
  checkbox('show-samples', hasSamples ? `${samplesLabel} (${(A.info.samples?.count ?? B.info.samples.count) / 3})` : `${samplesLabel} (none embedded)`, false,
    (on) => viewer.setSamplesVisible(on), !hasSamples),
  ...fieldControls,
  h('label', {}, 'potentials ', potentialMode, ' ', potentialIndex, ' isolines/period ', isolineCount),
  potentialCount === 0 ? h('div', { class: 'note' }, 'no potentials embedded') :
    labels.potentials ? h('div', { class: 'note', id: 'potentials-note' }, labels.potentials) :
    h('div', { class: 'note', id: 'potentials-note' }, 'A: periodic potential \u03c6', h('sub', {}, 'j'), ' of a', h('sub', {}, 'j'), '\u2019s dual 1-form; B: its transport f(z', h('sub', {}, 'j'), ') (Fig. 5c\u2013d). Gray: undefined.'),
  h('button', { id: 'reset-view', onclick: () => { for (const v of viewer.viewList) v.resetCamera(); } }, 'reset view'),
  h('div', { class: 'note' }, 'drag: rotate \u00b7 wheel: zoom \u00b7 right-drag: pan'));

// ---------- panel: the result ----------
const aLabel = (j) => h('span', {}, swatch(j), ...sub('a', j));
const bLabel = (i) => h('span', {}, imageCycles ? '' : swatch(i, true), ...sub('b', i));
const plainLabel = (s) => (i) => h('span', {}, ...sub(s, i));
panel.append(h('h2', {}, 'Homology map M = f', h('sub', {}, '*'), ' (columns: a', h('sub', {}, 'j'), ', rows: b', h('sub', {}, 'i'), ')'),
  matrixTable('matrix-homology_map', M, bLabel, aLabel));
const sections = [
  ['cohomology_map', 'Cohomology map M\u0304 = M\u207b\u1d40', plainLabel('\u03b2'), plainLabel('\u03b1'), 0],
  ['intersection_form_a', '\u03a9_A (intersection form of A)', plainLabel('a'), plainLabel('a'), 0],
  ['intersection_form_b', '\u03a9_B (intersection form of B)', plainLabel('b'), plainLabel('b'), 0],
  ['unconstrained_cohomology_map', 'Unconstrained real solution C', plainLabel('\u03b2'), plainLabel('\u03b1'), 3],
  ['period_matrix', 'Period matrix \u222e_{b_i} f(a_j) (Eq. 16)', plainLabel('b'), plainLabel('a'), 3],
];
for (const [key, title, rl, cl, digits] of sections)
  if (result[key]) panel.append(h('h2', {}, title), matrixTable(`matrix-${key}`, result[key], rl, cl, digits));

function kvTable(id, entries) {
  return h('table', { class: 'kv', id }, entries.filter(([, v]) => v !== undefined && v !== null)
    .map(([k, v]) => h('tr', {}, h('td', {}, k), h('td', { class: 'mono', 'data-key': k }, typeof v === 'object' ? JSON.stringify(v) : formatNumber(v, 6)))));
}
panel.append(h('h2', {}, 'Solver'), kvTable('solver', [
  ['status', result.status], ['objective', result.objective], ['lower_bound', result.lower_bound],
  ['residual_constant', result.residual_constant], ['runner_up objective', result.runner_up ? result.runner_up.objective : undefined],
  ['runner_up_lower_bound', result.runner_up_lower_bound], ['nodes', result.solver?.nodes], ['solver seconds', result.solver?.seconds],
  ['objective kind', result.settings?.objective], ['metric', result.settings?.metric]]));
if (result.orientation_evidence) {
  // Mᵀ Ω_B M = Ω_A (preserving) or −Ω_A (reversing); the evidence is the other constraint's best answer.
  const e = result.orientation_evidence;
  panel.append(h('h2', {}, 'Orientation: ', result.orientation ?? 'unknown'), kvTable('orientation-evidence', [
    ['mode', e.mode], ['decided', String(e.decided)], ['margin (lattice units)', e.margin],
    ['other orientation objective', e.other_objective], ['form sign of C', e.form_sign]]));
  if (!e.decided) panel.append(h('div', { class: 'note', id: 'orientation-undecided' }, 'the data do not decide the orientation'));
}
if ('runner_up' in result) {
  if (result.runner_up) {
    const gap = result.runner_up.objective - (result.objective ?? 0);
    panel.append(h('h2', {}, 'Runner-up M\u0304 (objective ', formatNumber(result.runner_up.objective, 6), ', gap ', formatNumber(gap, 4), ')'),
      matrixTable('matrix-runner_up', result.runner_up.cohomology_map, plainLabel('\u03b2'), plainLabel('\u03b1'), 0));
  } else {
    panel.append(h('h2', {}, 'Runner-up'), h('div', { class: 'note', id: 'runner-up-none' }, 'none within the searched gap'));
  }
}
if (result.confidence) {
  const cf = result.confidence;
  panel.append(h('h2', {}, 'Confidence: ', h('span', { id: 'confidence-support', class: cf.support === 'determined' ? 'status-optimal' : 'status-other' }, cf.support)));
  if (cf.columns) {
    panel.append(h('table', { class: 'kv', id: 'confidence-columns' },
      h('tr', {}, h('th', {}, 'column'), h('th', {}, 'support'), h('th', {}, 'agreement'), h('th', {}, 'fit')),
      cf.columns.map((c, j) => h('tr', {}, h('td', {}, plainLabel('\u03b1')(j)), h('td', { 'data-key': 'support' }, c.support),
        h('td', { class: 'mono' }, formatNumber(c.agreement, 3)), h('td', { class: 'mono' }, formatNumber(c.fit, 3))))));
  }
  for (const w of cf.warnings ?? []) panel.append(h('div', { class: 'note confidence-warning' }, w));
}
for (const [k, section] of (meta.sections ?? []).entries())
  panel.append(h('h2', {}, section.title), kvTable(`section-${k}`, Object.entries(section.values)));
if (result.map) panel.append(h('h2', {}, 'Map'), kvTable('map', Object.entries(result.map)));
if (result.timings) panel.append(h('h2', {}, 'Timings (s)'), kvTable('timings', Object.entries(result.timings)));
panel.append(h('div', { class: 'note', style: { marginTop: '12px' } }, `from ${meta.result_source}; homap report format ${meta.format}`));

// Ready once both views have drawn a frame.
B.copyCameraFrom(A);
renderAll();
(function waitForFirstFrames() {
  if (viewer.viewList.every((v) => v.renderCount > 0)) viewer.ready = true;
  else requestAnimationFrame(waitForFirstFrames);
})();
