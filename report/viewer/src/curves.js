// Curve sets: polylines on a surface with a color per curve (the cut loops of a homeomorphism, a layout's
// edges) and marked points (a root, a layout's nodes), and the checker texture carried by a map
// (docs/report.md "Curves and textures").
import * as THREE from 'three';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';

export const MARK_COLOR = [20, 20, 20];
const color3 = ([r, g, b]) => new THREE.Color().setRGB(r / 255, g / 255, b / 255, THREE.SRGBColorSpace);

/// One curve set on one surface as a group: a Line2 per curve (points pushed off the surface along their
/// normals by a quarter of the curve's mean segment length, as the basis cycles) and a sphere per mark.
/// side: {lengths, colors} of the metadata; points, normals, marks: decoded Float32Arrays (or null).
export function curveGroup(side, points, normals, marks, closed, rgb, markRadius) {
  const group = new THREE.Group();
  let first = 0;
  side.lengths.forEach((count, k) => {
    const at = (i) => 3 * (first + (i % count));
    let length = 0;
    for (let i = 0; i + 1 < count + (closed ? 1 : 0); ++i) {
      const p = at(i), q = at(i + 1);
      length += Math.hypot(points[p] - points[q], points[p + 1] - points[q + 1], points[p + 2] - points[q + 2]);
    }
    const offset = 0.25 * length / Math.max(1, count - (closed ? 0 : 1));
    const xyz = [];
    for (let i = 0; i < count + (closed ? 1 : 0); ++i) {
      const p = at(i);
      for (let c = 0; c < 3; ++c) xyz.push(points[p + c] + offset * normals[p + c]);
    }
    const geometry = new LineGeometry();
    geometry.setPositions(xyz);
    const line = new Line2(geometry, new LineMaterial({ color: color3(rgb(side.colors[k])), linewidth: 4, worldUnits: false }));
    line.userData = { homapKind: 'curve', index: k, color: side.colors[k], points: count };
    group.add(line);
    first += count;
  });
  if (marks && marks.length) {
    const count = marks.length / 3;
    const spheres = new THREE.InstancedMesh(new THREE.SphereGeometry(markRadius, 16, 12),
      new THREE.MeshBasicMaterial({ color: color3(MARK_COLOR) }), count);
    const m = new THREE.Matrix4();
    for (let i = 0; i < count; ++i) spheres.setMatrixAt(i, m.makeTranslation(marks[3 * i], marks[3 * i + 1], marks[3 * i + 2]));
    spheres.userData = { homapKind: 'curve-marks', count };
    group.add(spheres);
  }
  return group;
}

/// The checker of a texture (meta.texture: low, high, cell) at point p, RGB 0..255: the formula of
/// checker_color in C++ (report.h) and of the surface shader.
export function checkerColor(texture, p) {
  let parity = 0;
  const rgb = [0, 1, 2].map((c) => {
    const span = texture.high[c] - texture.low[c];
    const t = span > 0 ? Math.min(1, Math.max(0, (p[c] - texture.low[c]) / span)) : 0.5;
    parity += Math.floor((p[c] - texture.low[c]) / texture.cell);
    return Math.round(255 * (0.25 + 0.7 * t));
  });
  return (parity & 1) ? rgb.map((x) => Math.round(0.45 * x)) : rgb;
}

/// GLSL of the same checker (uniforms checkLow, checkHigh, checkCell), for the surface's fragment shader.
export const CHECKER_GLSL = /* glsl */`
uniform vec3 checkLow;
uniform vec3 checkHigh;
uniform float checkCell;
vec3 checker(vec3 p) {
  vec3 span = checkHigh - checkLow;
  vec3 t = mix(vec3(0.5), clamp((p - checkLow) / max(span, vec3(1e-30)), 0.0, 1.0), step(1e-30, span));
  vec3 cell = floor((p - checkLow) / checkCell);
  vec3 color = 0.25 + 0.7 * t;
  return mod(cell.x + cell.y + cell.z, 2.0) > 0.5 ? 0.45 * color : color;
}`;
