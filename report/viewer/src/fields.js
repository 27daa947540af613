// Per-face fields as glyphs at face barycenters: arrows (n = 1), line segments (n = 2) or crosses (n = 4), and
// their singular vertices as spheres colored by the sign of the index (docs/report.md "Fields").
import * as THREE from 'three';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';

/// Glyph colors per field (none of them in the cycle palette), and the colors of positive / negative indices.
export const FIELD_COLORS = [[25, 25, 25], [190, 0, 120], [0, 120, 90], [125, 65, 0]];
export const SIGN_COLORS = { positive: [230, 60, 20], negative: [20, 90, 230] };
export const MAX_GLYPHS = 4000;
export const fieldColor = (j) => FIELD_COLORS[j % FIELD_COLORS.length];
export const glyphKind = (n) => (n === 1 ? 'arrows' : n === 2 ? 'lines' : 'crosses');
const color3 = ([r, g, b]) => new THREE.Color().setRGB(r / 255, g / 255, b / 255, THREE.SRGBColorSpace);

/// Up to `max` distinct faces out of `count`, a fixed pseudo-random choice (the same at every load).
export function chooseFaces(count, max) {
  const order = new Uint32Array(count);
  for (let i = 0; i < count; ++i) order[i] = i;
  if (count <= max) return order;
  let seed = 0x9e3779b9;
  const random = () => {  // mulberry32
    seed = (seed + 0x6d2b79f5) >>> 0;
    let t = seed;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  for (let i = 0; i < max; ++i) {  // partial Fisher-Yates
    const k = i + Math.floor(random() * (count - i));
    const t = order[i]; order[i] = order[k]; order[k] = t;
  }
  return order.subarray(0, max).sort();
}

function meanEdgeLength(p, tri) {
  let sum = 0;
  for (let f = 0; f < tri.length; f += 3)
    for (let k = 0; k < 3; ++k) {
      const u = 3 * tri[f + k], v = 3 * tri[f + (k + 1) % 3];
      sum += Math.hypot(p[u] - p[v], p[u + 1] - p[v + 1], p[u + 2] - p[v + 2]);
    }
  return tri.length ? sum / tri.length : 1;
}

/// The glyphs of one field on one surface as one LineSegments2. Glyph length 0.6 ē √(|F| / faces drawn), ē the
/// mean edge length (so glyphs keep their spacing when subsampled); arrows scale with |v| / mean |v| in
/// [0.25, 1.5]. Faces with a zero vector get no glyph.
export function fieldGlyphs(positions, triangles, vectors, n, color) {
  const p = positions, tri = triangles, faceCount = tri.length / 3;
  let maxNorm = 0;
  for (let f = 0; f < faceCount; ++f) maxNorm = Math.max(maxNorm, Math.hypot(vectors[3 * f], vectors[3 * f + 1], vectors[3 * f + 2]));
  const chosen = [...chooseFaces(faceCount, MAX_GLYPHS)].filter((f) =>
    Math.hypot(vectors[3 * f], vectors[3 * f + 1], vectors[3 * f + 2]) > 1e-9 * maxNorm);
  let meanNorm = 0;
  for (const f of chosen) meanNorm += Math.hypot(vectors[3 * f], vectors[3 * f + 1], vectors[3 * f + 2]) / chosen.length;
  const edge = meanEdgeLength(p, tri);
  const length = 0.6 * edge * Math.sqrt(faceCount / Math.max(1, chosen.length));
  const segments = [];
  const c = new THREE.Vector3(), e1 = new THREE.Vector3(), e2 = new THREE.Vector3(), normal = new THREE.Vector3();
  const u = new THREE.Vector3(), w = new THREE.Vector3(), a = new THREE.Vector3(), b = new THREE.Vector3();
  const push = (x, y) => segments.push(x.x, x.y, x.z, y.x, y.y, y.z);
  for (const f of chosen) {
    const i = 3 * tri[3 * f], j = 3 * tri[3 * f + 1], k = 3 * tri[3 * f + 2];
    e1.set(p[j] - p[i], p[j + 1] - p[i + 1], p[j + 2] - p[i + 2]);
    e2.set(p[k] - p[i], p[k + 1] - p[i + 1], p[k + 2] - p[i + 2]);
    normal.crossVectors(e1, e2).normalize();
    c.set(p[i] + p[j] + p[k], p[i + 1] + p[j + 1] + p[k + 1], p[i + 2] + p[j + 2] + p[k + 2]).divideScalar(3)
      .addScaledVector(normal, 0.05 * edge);  // just off the surface
    u.set(vectors[3 * f], vectors[3 * f + 1], vectors[3 * f + 2]);
    const norm = u.length();
    u.addScaledVector(normal, -u.dot(normal)).normalize();  // in the face plane
    w.crossVectors(normal, u);
    if (n === 1) {
      const l = length * Math.min(1.5, Math.max(0.25, norm / meanNorm));
      a.copy(c).addScaledVector(u, -0.5 * l);
      b.copy(c).addScaledVector(u, 0.5 * l);
      push(a, b);
      for (const side of [1, -1]) {
        a.copy(b).addScaledVector(u, -0.3 * l).addScaledVector(w, side * 0.15 * l);
        push(b, a);
      }
    } else {
      for (const dir of n === 2 ? [u] : [u, w]) {
        a.copy(c).addScaledVector(dir, -0.5 * length);
        b.copy(c).addScaledVector(dir, 0.5 * length);
        push(a, b);
      }
    }
  }
  const geometry = new LineSegmentsGeometry();
  geometry.setPositions(segments);
  const glyphs = new LineSegments2(geometry, new LineMaterial({ color: color3(color), linewidth: 2, worldUnits: false }));
  glyphs.userData = { homapKind: 'field-glyphs', glyphs: chosen.length };
  return glyphs;
}

/// Singular vertices (pairs vertex, index numerator) as spheres of the given radius, colored by sign.
export function singularitySpheres(positions, pairs, radius) {
  const count = pairs.length / 2;
  const spheres = new THREE.InstancedMesh(new THREE.SphereGeometry(radius, 16, 12), new THREE.MeshBasicMaterial(), count);
  const m = new THREE.Matrix4();
  const positive = color3(SIGN_COLORS.positive), negative = color3(SIGN_COLORS.negative);
  for (let s = 0; s < count; ++s) {
    const v = 3 * pairs[2 * s];
    m.makeTranslation(positions[v], positions[v + 1], positions[v + 2]);
    spheres.setMatrixAt(s, m);
    spheres.setColorAt(s, pairs[2 * s + 1] > 0 ? positive : negative);
  }
  spheres.userData = { homapKind: 'field-singularities', count };
  return spheres;
}

/// "+1/4", "−1/2", "+1": the index numerator k in units of 1/n as a reduced fraction.
export function indexText(k, n) {
  const gcd = (x, y) => (y ? gcd(y, x % y) : x);
  const g = gcd(Math.abs(k), n), num = Math.abs(k) / g, den = n / g;
  return (k > 0 ? '+' : '\u2212') + num + (den === 1 ? '' : `/${den}`);
}
