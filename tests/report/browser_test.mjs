// Browser test of the HTML report: headless Debian Chromium driven by playwright-core opens reports of a
// generated example and checks what a user would see: both canvases rendered, one cycle object per basis
// cycle on each side, the matrix panel showing result.json's numbers, the potentials and camera-link controls
// working. Screenshots go to OUT_DIR.
//
// usage: node browser_test.mjs --homap HOMAP --out OUT_DIR --viewer-build DIR --viewer-source DIR [--infer]
//   --viewer-build: where CMake ran `npm ci` (playwright-core is installed there if missing)
//   --infer: test the report of `homap example` + `homap infer --report` instead of hand-made results
//   --field: test the report of `homap field --report` (harmonic + 4-direction field on the example)
//   --homeomorphism: test the report of `homap homeomorphism --report` (cut loops, carried checker texture)
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';

const args = {};
for (let i = 2; i < process.argv.length; ++i) {
  const key = process.argv[i].replace(/^--/, '');
  if (key === 'infer' || key === 'field' || key === 'homeomorphism') args[key] = true;
  else args[key] = process.argv[++i];
}
for (const key of ['homap', 'out', 'viewer-build', 'viewer-source'])
  if (!args[key]) { console.error(`missing --${key}`); process.exit(2); }

const chromiumPath = '/usr/bin/chromium';
if (!fs.existsSync(chromiumPath)) { console.error(`${chromiumPath} not found (Debian package chromium)`); process.exit(1); }

// playwright-core from the committed lockfile (installed by the build; reinstalled here if it is missing).
const viewerBuild = path.resolve(args['viewer-build']);
if (!fs.existsSync(path.join(viewerBuild, 'node_modules', 'playwright-core'))) {
  fs.mkdirSync(viewerBuild, { recursive: true });
  for (const f of ['package.json', 'package-lock.json']) fs.copyFileSync(path.join(args['viewer-source'], f), path.join(viewerBuild, f));
  execFileSync('npm', ['ci', '--no-audit', '--no-fund', '--loglevel=error'], { cwd: viewerBuild, stdio: 'inherit' });
}
const { chromium } = createRequire(path.join(viewerBuild, 'node_modules', 'noop.js'))('playwright-core');

const out = path.resolve(args.out);
fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });
const homap = (...a) => execFileSync(args.homap, a, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });

let failures = 0;
function check(ok, message) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${message}`);
  if (!ok) failures += 1;
}
const equalMatrix = (x, y) => JSON.stringify(x) === JSON.stringify(y);

// ---------------------------------------------------------------------------------------------- inputs
/// B: A re-embedded (bent, stretched, turned) with A's connectivity, so the identity is the true homology map.
function deformObj(src, dst) {
  const lines = fs.readFileSync(src, 'utf8').split('\n').map((line) => {
    if (!line.startsWith('v ')) return line;
    const [x, y, z] = line.slice(2).trim().split(/\s+/).map(Number);
    const a = 0.35 * x;
    return `v ${1.3 * (x * Math.cos(a) - z * Math.sin(a))} ${0.8 * y + 0.15 * x * x} ${x * Math.sin(a) + z * Math.cos(a)}`;
  });
  fs.writeFileSync(dst, lines.join('\n'));
}

function handMadeCase() {
  const meshA = path.join(out, 'A.obj'), meshB = path.join(out, 'B.obj');
  // A generated genus-2 surface: `homap generate` when the CLI has it, else A of the bundled example.
  if (/^\s+generate\s/m.test(homap('--help'))) {
    homap('generate', '--genus', '2', '--resolution', '4000', '--family', 'plate', '-o', meshA);
  } else {
    const dir = path.join(out, 'generated');
    homap('example', '--out', dir);
    fs.copyFileSync(path.join(dir, 'A.obj'), meshA);
  }
  deformObj(meshA, meshB);
  const basisJson = path.join(out, 'basis_a.json');
  homap('basis', meshA, '-q', '-o', basisJson);
  const basis = JSON.parse(fs.readFileSync(basisJson, 'utf8'));
  const n = basis.basis.length;
  const I = Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => (i === j ? 1 : 0)));
  const C = I.map((row, i) => row.map((x, j) => x + 0.01 * Math.sin(7 * i + 3 * j)));
  const result = {
    genus: basis.genus, homology_map: I, cohomology_map: I,
    intersection_form_a: basis.intersection_form, intersection_form_b: basis.intersection_form,
    basis_a: basis.basis, basis_b: basis.basis, unconstrained_cohomology_map: C,
    objective: 0.0042, lower_bound: 0.0042, status: 'optimal',
    runner_up: { cohomology_map: I.map((row, i) => row.map((x, j) => x + (i === 0 && j === 1 ? 1 : 0))), objective: 2.75 },
    confidence: { support: 'completed', resamples: 3, margin: 1.5, target_spread: 0.01, evidence: 40,
      columns: I.map((_, j) => ({ agreement: 1, fit: j === 1 ? 0.8 : 0.05, support: j === 1 ? 'completed' : 'determined' })),
      warnings: ['column 1: the map carries little information about this class'] },
    map: { kind: 'v2v', samples: 4000, clamped: 0 },
    timings: { load: 0.01, basis: 0.02, harmonic: 0.03, transport: 0.04, solve: 0.001, total: 0.1 },
  };
  const resultPath = path.join(out, 'result.json');
  fs.writeFileSync(resultPath, JSON.stringify(result, null, 1));
  const loopsB = path.join(out, 'image_cycles_b.txt');
  fs.writeFileSync(loopsB, basis.basis.map((l) => l.join(' ')).join('\n') + '\n');
  homap('view', resultPath, meshA, meshB, '-o', path.join(out, 'report_images.html'), '--image-cycles', loopsB,
    '--potentials', '--export', path.join(out, 'export'));
  homap('view', resultPath, meshA, meshB, '-o', path.join(out, 'report_basis.html'));
  return [
    { name: 'report_images', result, imageCycles: true, potentials: true },
    { name: 'report_basis', result, imageCycles: false, potentials: false },
  ];
}

function inferCase() {
  const dir = path.join(out, 'example');
  homap('example', '--out', dir);
  execFileSync(args.homap, ['infer', path.join(dir, 'A.obj'), path.join(dir, 'B.obj'), '--vtpm', path.join(dir, 'twist.vtpm'),
    '-o', path.join(out, 'result.json'), '--report', path.join(out, 'report_infer.html'), '--quiet'],
  { stdio: ['ignore', 'inherit', 'inherit'] });
  const result = JSON.parse(fs.readFileSync(path.join(out, 'result.json'), 'utf8'));
  return [{ name: 'report_infer', result, imageCycles: null, potentials: true }];
}

/// The per-face `vx vy vz` rows of an ASCII PLY written by `homap field`.
function plyFaceVectors(file) {
  const lines = fs.readFileSync(file, 'utf8').split('\n');
  const header = lines.indexOf('end_header');
  const vertices = Number(lines.find((l) => l.startsWith('element vertex')).split(' ')[2]);
  const faces = Number(lines.find((l) => l.startsWith('element face')).split(' ')[2]);
  return lines.slice(header + 1 + vertices, header + 1 + vertices + faces).map((l) => l.trim().split(/\s+/).slice(-3).map(Number));
}

/// `homap example` and `homap infer` on it: [A.obj, B.obj, twist.vtpm, result.json].
function inferredExample() {
  const dir = path.join(out, 'example');
  homap('example', '--out', dir);
  const files = [path.join(dir, 'A.obj'), path.join(dir, 'B.obj'), path.join(dir, 'twist.vtpm'), path.join(out, 'result.json')];
  homap('infer', files[0], files[1], '--vtpm', files[2], '-o', files[3], '--quiet');
  return files;
}

function fieldCase() {
  const [meshA, meshB, vtpm, resultPath] = inferredExample();
  // The direction field on A: the harmonic field of coefficients (1 0 0 0) (its zeros become the cones).
  const first = path.join(out, 'harmonic');
  homap('field', resultPath, meshA, meshB, '--coefficients', '1 0 0 0', '--out', first, '-q');
  const direction = path.join(out, 'direction_a.txt');
  fs.writeFileSync(direction, plyFaceVectors(path.join(first, 'harmonic_a.ply')).map((v) => v.join(' ')).join('\n') + '\n');
  const fieldOut = path.join(out, 'field');
  homap('field', resultPath, meshA, meshB, '--coefficients', '0 1 0 0', '--direction-field', direction, '--n', '4',
    '--vtpm', vtpm, '--check', '--out', fieldOut, '--report', path.join(out, 'report_field.html'), '-q');
  const result = JSON.parse(fs.readFileSync(resultPath, 'utf8'));
  const summary = JSON.parse(fs.readFileSync(path.join(fieldOut, 'field.json'), 'utf8'));
  const vectors = {};
  for (const f of ['harmonic_a', 'harmonic_b', 'direction_a', 'direction_b']) vectors[f] = plyFaceVectors(path.join(fieldOut, `${f}.ply`));
  // The same directions as a line field (n = 2) alone: segments, no harmonic field, no image loops.
  const linesOut = path.join(out, 'field_lines');
  homap('field', resultPath, meshA, meshB, '--direction-field', direction, '--n', '2', '--vtpm', vtpm, '--out', linesOut,
    '--report', path.join(out, 'report_field_lines.html'), '-q');
  const lines = JSON.parse(fs.readFileSync(path.join(linesOut, 'field.json'), 'utf8'));
  return [{ name: 'report_field', result, imageCycles: true, potentials: true, field: { summary, vectors } },
    { name: 'report_field_lines', result, imageCycles: false, potentials: false, field: { summary: lines, lines: true } }];
}

/// `homap homeomorphism --report` on the example (handle twist), with its loop files and checker PLYs.
function homeomorphismCase() {
  const [meshA, meshB, vtpm, resultPath] = inferredExample();
  const homeo = path.join(out, 'homeomorphism');
  homap('homeomorphism', resultPath, meshA, meshB, '--vtpm', vtpm, '-o', homeo, '--report', path.join(out, 'report_homeomorphism.html'), '-q');
  const loops = (side) => fs.readFileSync(path.join(homeo, `loops_${side}.txt`), 'utf8').split('\n')
    .filter((l) => l.trim() && !l.startsWith('#')).map((l) => l.trim().split(/\s+/).map(Number));
  const objVertex = (file, v) => fs.readFileSync(file, 'utf8').split('\n').filter((l) => l.startsWith('v '))[v].slice(2).trim().split(/\s+/).map(Number);
  const summary = JSON.parse(fs.readFileSync(path.join(homeo, 'homeomorphism.json'), 'utf8'));
  const result = JSON.parse(fs.readFileSync(resultPath, 'utf8'));
  return [{ name: 'report_homeomorphism', result, imageCycles: false, potentials: false, cyclesHidden: true,
    homeomorphism: { summary, loops: { a: loops('a'), b: loops('b') }, roots: { a: objVertex(meshA, summary.root_a), b: objVertex(meshB, summary.root_b) },
      colorsB: plyVertexColors(path.join(homeo, 'b_refined_checker.ply')) } }];
}

/// The per-vertex red green blue of a binary PLY written by write_mesh_with_colors_ply (float x y z, uchar rgb).
function plyVertexColors(file) {
  const data = fs.readFileSync(file);
  const end = data.indexOf('end_header\n') + 'end_header\n'.length;
  const header = data.subarray(0, end).toString('latin1');
  if (!/property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face/.test(header))
    throw new Error(`${file}: unexpected PLY header`);
  const count = Number(/element vertex (\d+)/.exec(header)[1]);
  return Array.from({ length: count }, (_, v) => [0, 1, 2].map((c) => data[end + 15 * v + 12 + c]));
}

// ---------------------------------------------------------------------------------------------- browser
/// Pixel statistics of a WebGL canvas: fraction not equal to the background, fraction close to a palette color
/// and, for arg = [id, rgb], fraction within 40 (sum of |dr|, |dg|, |db|) of rgb.
function canvasStats(arg) {
  const [id, color] = Array.isArray(arg) ? arg : [arg, null];
  const src = document.getElementById(id);
  const c = document.createElement('canvas');
  c.width = src.width; c.height = src.height;
  const ctx = c.getContext('2d');
  ctx.drawImage(src, 0, 0);
  const d = ctx.getImageData(0, 0, c.width, c.height).data;
  const bg = [245, 245, 243], palette = window.homapViewer.meta.palette;
  let foreground = 0, cycle = 0, dark = 0, hash = 0, colored = 0;
  for (let i = 0; i < d.length; i += 4) {
    const r = d[i], g = d[i + 1], b = d[i + 2];
    if (color && Math.abs(r - color[0]) + Math.abs(g - color[1]) + Math.abs(b - color[2]) < 40) colored += 1;
    hash = (hash * 31 + r * 3 + g * 5 + b * 7) >>> 0;
    if (Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) > 6) foreground += 1;
    if (r + g + b < 90) dark += 1;
    for (const p of palette) if (Math.abs(r - p[0]) + Math.abs(g - p[1]) + Math.abs(b - p[2]) < 40) { cycle += 1; break; }
  }
  const total = d.length / 4;
  return { width: c.width, height: c.height, foreground: foreground / total, cycle: cycle / total, dark: dark / total, hash,
    colored: colored / total };
}

async function settle(page) {  // wait until both views have rendered the latest change
  const before = await page.evaluate(() => window.homapViewer.viewList.map((v) => v.renderCount));
  await page.waitForFunction((b) => window.homapViewer.viewList.every((v, i) => v.renderCount > b[i] || !v.pending), before);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/// A line field alone: one field of n = 2, one segment per glyph, its singular vertices drawn.
async function testLineField(page, c) {
  const { summary } = c.field;
  const r = await page.evaluate(() => {
    const v = window.homapViewer;
    return { fields: v.meta.fields.map((f) => [f.name, f.n]), faces: [v.meta.a.faces, v.meta.b.faces],
      toggle: document.getElementById('show-field-0')?.checked, potentials: v.meta.a.potential_count,
      shapes: ['a', 'b'].map((s) => { const g = v.views[s].fieldGroups[0].children[0]; return [g.geometry.attributes.instanceStart.count, g.userData.glyphs]; }),
      singular: ['a', 'b'].map((s) => v.singularityCount(s, 0)) };
  });
  check(JSON.stringify(r.fields) === JSON.stringify([['2-direction field', 2]]) && r.toggle && r.potentials === 0,
    `line field alone, shown at load, no potentials ${JSON.stringify(r.fields)}`);
  check(r.shapes.every(([segments, glyphs], k) => segments === glyphs && glyphs === Math.min(4000, r.faces[k])),
    `one segment per glyph, min(|F|, 4000) glyphs ${JSON.stringify(r.shapes)}`);
  check(r.singular[0] === summary.direction.on_a.singularities.length && r.singular[1] === summary.direction.on_b.singularities.length,
    `singular vertices drawn = field.json (A ${r.singular[0]}, B ${r.singular[1]})`);
  const pixels = (await page.evaluate(canvasStats, ['canvas-b', await page.evaluate(() => window.homapViewer.fieldColor(0))])).colored;
  check(pixels > 0.002, `segments visible on B (${(100 * pixels).toFixed(2)}%)`);
}

/// The fields of `homap field --report`: meta blobs = the PLY vectors, glyphs and singularities drawn, toggles work.
async function testFields(page, c) {
  if (c.field.lines) return testLineField(page, c);
  const { summary, vectors } = c.field;
  const info = await page.evaluate(() => {
    const v = window.homapViewer;
    return { fields: v.meta.fields.map((f) => ({ name: f.name, n: f.n, a: f.a && f.a.singularity_count, b: f.b && f.b.singularity_count })),
      faces: { a: v.meta.a.faces, b: v.meta.b.faces }, labels: v.meta.labels,
      samplesLabel: document.getElementById('show-samples').parentElement.textContent,
      potentialsNote: document.getElementById('potentials-note')?.textContent ?? '' };
  });
  check(info.fields.length === 2 && info.fields[0].n === 1 && info.fields[1].n === 4,
    `meta lists the harmonic and the 4-direction field ${JSON.stringify(info.fields)}`);
  check(info.fields[1].a === summary.direction.on_a.singularities.length && info.fields[1].b === summary.direction.on_b.singularities.length,
    `singularity counts = field.json (A ${info.fields[1].a}, B ${info.fields[1].b})`);
  // The blobs as the viewer decoded them equal the PLY files (to float precision).
  for (const [j, name] of [[0, 'harmonic'], [1, 'direction']])
    for (const side of ['a', 'b']) {
      const ply = vectors[`${name}_${side}`];
      const worst = await page.evaluate(([jj, sd, rows]) => {
        const v = window.homapViewer.fieldVectors(sd, jj);  // as the viewer decoded the blob
        if (!v || v.length !== 3 * rows.length) return Infinity;
        let w = 0;
        rows.forEach((r, f) => r.forEach((x, k) => { w = Math.max(w, Math.abs(v[3 * f + k] - x) / Math.max(1, Math.abs(x))); }));
        return w;
      }, [j, side, ply]);
      check(worst < 1e-6, `field ${j} on ${side.toUpperCase()}: blob = ${name}_${side}.ply (max rel. difference ${worst})`);
    }
  check(info.samplesLabel.includes('cones') && !info.samplesLabel.includes('map samples'), `samples labelled as cones: "${info.samplesLabel.trim()}"`);
  check(info.potentialsNote.includes('harmonic field') && !info.potentialsNote.includes('dual 1-form'), `potentials note: "${info.potentialsNote}"`);
  const toggles = await page.evaluate(() => [...document.querySelectorAll('[id^=show-field-]')].map((e) => ({ id: e.id, checked: e.checked })));
  check(toggles.length === 2 && toggles[0].checked && !toggles[1].checked, `a toggle per field, the first on ${JSON.stringify(toggles)}`);

  const glyphs = () => page.evaluate(() => ['a', 'b'].map((s) => [0, 1].map((j) => window.homapViewer.fieldGlyphCount(s, j))));
  const expected = (side) => Math.min(4000, info.faces[side]);
  let g = await glyphs();
  check(g[0][0] === expected('a') && g[1][0] === expected('b') && g[0][1] === 0 && g[1][1] === 0,
    `harmonic arrows drawn on ${g[0][0]} / ${g[1][0]} faces (of ${info.faces.a} / ${info.faces.b}), cross field hidden`);
  const color = await page.evaluate(() => [0, 1].map((j) => window.homapViewer.fieldColor(j)));
  const pixels = async (side, j) => (await page.evaluate(canvasStats, [`canvas-${side}`, color[j]])).colored;
  const arrowsOn = await pixels('a', 0);
  check(arrowsOn > 0.002, `arrows visible on A (${(100 * arrowsOn).toFixed(2)}% field-colored pixels)`);
  await page.click('#show-field-0');
  await page.click('#show-field-1');
  await settle(page);
  g = await glyphs();
  check(g[0][0] === 0 && g[0][1] === expected('a') && g[1][1] === expected('b'), `toggles: arrows off, crosses on (${JSON.stringify(g)})`);
  const arrowsOff = await pixels('a', 0);
  check(arrowsOff < 0.2 * arrowsOn, `arrow pixels gone on A (${(100 * arrowsOff).toFixed(2)}%)`);
  for (const side of ['a', 'b']) {
    const crosses = await pixels(side, 1);
    check(crosses > 0.002, `crosses visible on ${side.toUpperCase()} (${(100 * crosses).toFixed(2)}%)`);
  }
  // Glyph shapes: an arrow is 3 segments (shaft + head), a cross 2 perpendicular segments of equal length.
  const shapes = await page.evaluate(() => ['a', 'b'].map((s) => [0, 1].map((j) => {
    const glyphs = window.homapViewer.views[s].fieldGroups[j].children[0];
    const start = glyphs.geometry.attributes.instanceStart, end = glyphs.geometry.attributes.instanceEnd;
    let worst = 0;
    if (j === 1)
      for (let i = 0; i + 1 < start.count; i += 2) {
        const d = [0, 1].map((k) => [end.getX(i + k) - start.getX(i + k), end.getY(i + k) - start.getY(i + k), end.getZ(i + k) - start.getZ(i + k)]);
        const len = d.map((v) => Math.hypot(...v));
        worst = Math.max(worst, Math.abs(d[0][0] * d[1][0] + d[0][1] * d[1][1] + d[0][2] * d[1][2]) / (len[0] * len[1]), Math.abs(len[0] - len[1]) / len[0]);
      }
    return { segments: start.count, glyphs: glyphs.userData.glyphs, worst };
  })));
  for (const [k, side] of [[0, 'A'], [1, 'B']]) {
    const [arrows, crosses] = shapes[k];
    check(arrows.segments === 3 * arrows.glyphs && crosses.segments === 2 * crosses.glyphs && crosses.worst < 1e-3,
      `${side}: arrows of 3 segments, crosses of 2 perpendicular equal segments (${JSON.stringify(shapes[k])})`);
  }
  const sing = await page.evaluate(() => ['a', 'b'].map((s) => window.homapViewer.singularityCount(s, 1)));
  check(sing[0] === info.fields[1].a && sing[1] === info.fields[1].b, `singular vertices drawn: A ${sing[0]}, B ${sing[1]}`);
  const legend = await page.evaluate(() => ['a', 'b'].map((s) => [...document.querySelectorAll(`#legend-${s} .field-legend[data-field="1"] .cone`)]
    .map((e) => [Number(e.dataset.index), Number(e.dataset.count)])));
  for (const [k, side] of [[0, 'on_a'], [1, 'on_b']]) {
    const expectedCounts = {};
    for (const s of summary.direction[side].singularities) expectedCounts[s.index] = (expectedCounts[s.index] ?? 0) + 1;
    const shown = Object.fromEntries(legend[k]);
    check(JSON.stringify(Object.keys(shown).sort()) === JSON.stringify(Object.keys(expectedCounts).sort()) &&
          Object.entries(expectedCounts).every(([i, cnt]) => shown[i] === cnt), `legend ${side}: singularities by index ${JSON.stringify(shown)}`);
  }
  await page.screenshot({ path: path.join(out, `${c.name}_crosses.png`) });
  await page.evaluate(() => { window.homapViewer.setFieldVisible(1, false); window.homapViewer.setFieldVisible(0, true); });
  await settle(page);
}

/// Fraction of strongly colored pixels (max - min channel > 40): the checker texture colors the surface.
function colorfulness(id) {
  const src = document.getElementById(id);
  const c = document.createElement('canvas');
  c.width = src.width; c.height = src.height;
  const ctx = c.getContext('2d');
  ctx.drawImage(src, 0, 0);
  const d = ctx.getImageData(0, 0, c.width, c.height).data;
  let count = 0;
  for (let i = 0; i < d.length; i += 4) if (Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) > 40) count += 1;
  return count / (d.length / 4);
}

/// The homeomorphism report: the cut loops drawn on both sides in matching colors with the roots marked, the
/// checker texture on both (B's = the colors of b_refined_checker.ply), toggles for both.
async function testHomeomorphism(page, c) {
  const { summary, loops, roots, colorsB } = c.homeomorphism;
  const n = 2 * c.result.genus;
  const r = await page.evaluate(() => {
    const v = window.homapViewer;
    const markAt = (s) => {
      const m = v.views[s].curveGroups[0].children.find((o) => o.userData.homapKind === 'curve-marks');
      const mat = new Float32Array(16);
      m.instanceMatrix.array.slice(0, 16).forEach((x, i) => { mat[i] = x; });
      return [mat[12], mat[13], mat[14]];
    };
    return { sets: v.curveSetCount, lengths: ['a', 'b'].map((s) => v.meta.curves[0][s].lengths),
      drawn: ['a', 'b'].map((s) => v.curveCount(s, 0)), colors: ['a', 'b'].map((s) => v.curveColors(s, 0)),
      marks: ['a', 'b'].map((s) => v.markCount(s, 0)), markAt: ['a', 'b'].map(markAt),
      cycles: ['a', 'b'].map((s) => v.cycleCount(s)), section: document.querySelector('#section-0 td[data-key=root_a]')?.textContent,
      toggles: ['show-curves-0', 'show-texture', 'show-cycles'].map((id) => document.getElementById(id)?.checked) };
  });
  check(r.sets === 1 && JSON.stringify(r.lengths) === JSON.stringify([loops.a.map((l) => l.length), loops.b.map((l) => l.length)]),
    `one curve set, lengths = loops_a/b.txt ${JSON.stringify(r.lengths)}`);
  check(r.drawn[0] === n && r.drawn[1] === n, `${n} cut loops drawn on each side (${r.drawn})`);
  check(JSON.stringify(r.colors[0]) === JSON.stringify([...Array(n).keys()]) && JSON.stringify(r.colors[1]) === JSON.stringify(r.colors[0]),
    `loop k in color k on A and on B ${JSON.stringify(r.colors)}`);
  const off = ['a', 'b'].map((s, k) => Math.hypot(...r.markAt[k].map((x, i) => x - roots[s][i])));
  check(r.marks[0] === 1 && r.marks[1] === 1 && off.every((d) => d < 1e-4), `the roots marked (${r.marks}; off by ${off.map((d) => d.toExponential(1))})`);
  check(r.cycles[0] === 0 && r.cycles[1] === 0 && JSON.stringify(r.toggles) === '[true,true,false]',
    `basis cycles hidden at load, loops and texture on ${JSON.stringify(r.toggles)}`);
  check(Number(r.section) === summary.root_a, `panel section shows homeomorphism.json (root_a ${r.section})`);

  // The texture: B's coordinates give, through the viewer's checker, the colors of b_refined_checker.ply.
  const viewerColors = await page.evaluate(() => {
    const v = window.homapViewer, t = v.textureCoords('b');
    return Array.from({ length: t.length / 3 }, (_, i) => v.checkerColor([t[3 * i], t[3 * i + 1], t[3 * i + 2]]));
  });
  const same = viewerColors.filter((col, v) => col.every((x, k) => x === colorsB[v][k])).length;
  check(viewerColors.length === c.result.meshes.b.vertices && same >= 0.999 * viewerColors.length,
    `B's checker colors = b_refined_checker.ply on ${same} of ${viewerColors.length} vertices`);
  const distinct = new Set(viewerColors.map((col) => col.join())).size;
  check(distinct > 100, `B's checker is not constant (${distinct} colors)`);

  const colorful = async () => Promise.all(['canvas-a', 'canvas-b'].map((id) => page.evaluate(colorfulness, id)));
  const withTexture = await colorful();
  await page.screenshot({ path: path.join(out, `${c.name}_texture.png`) });
  await page.evaluate(() => window.homapViewer.setTextureVisible(false));
  await settle(page);
  const plain = await colorful();
  check(withTexture.every((x, k) => x > 0.05 && x > 3 * plain[k]),
    `checker colors the surfaces (colored pixels A ${(100 * withTexture[0]).toFixed(1)}% / B ${(100 * withTexture[1]).toFixed(1)}%, without ${(100 * plain[0]).toFixed(1)}% / ${(100 * plain[1]).toFixed(1)}%)`);
  // Without the texture only the loops are palette-colored: toggling them off removes those pixels.
  const loopPixels = async () => Promise.all(['canvas-a', 'canvas-b'].map(async (id) => (await page.evaluate(canvasStats, id)).cycle));
  const on = await loopPixels();
  await page.evaluate(() => window.homapViewer.setCurvesVisible(0, false));
  await settle(page);
  const hidden = await loopPixels();
  const drawnOff = await page.evaluate(() => ['a', 'b'].map((s) => window.homapViewer.curveCount(s, 0)));
  check(on.every((x, k) => x > 0.001 && hidden[k] < 0.3 * x) && drawnOff.every((x) => x === 0),
    `loop pixels on A ${(100 * on[0]).toFixed(2)}% / B ${(100 * on[1]).toFixed(2)}%, toggled off ${(100 * hidden[0]).toFixed(2)}% / ${(100 * hidden[1]).toFixed(2)}%`);
  await page.evaluate(() => { window.homapViewer.setCurvesVisible(0, true); window.homapViewer.setTextureVisible(true); window.homapViewer.setCyclesVisible(true); });
  await settle(page);
  const cycles = await page.evaluate(() => ['a', 'b'].map((s) => window.homapViewer.cycleCount(s)));
  check(cycles[0] === n && cycles[1] === n, `basis cycles toggle on (${cycles})`);
}

async function testReport(browser, c) {
  const file = path.join(out, `${c.name}.html`);
  const size = fs.statSync(file).size;
  console.log(`-- ${c.name}: ${(size / 1e6).toFixed(2)} MB`);
  const page = await browser.newPage();
  await page.setViewportSize({ width: 1500, height: 820 });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  const requests = [];
  page.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) requests.push(r.url()); });
  const t0 = Date.now();
  await page.goto('file://' + file);
  await page.waitForFunction(() => window.homapViewer && window.homapViewer.ready, null, { timeout: 60000 });
  console.log(`   ready after ${Date.now() - t0} ms`);
  check(errors.length === 0, `no page errors ${errors.join(' | ')}`);
  check(requests.length === 0, `no network requests ${requests.join(' ')}`);
  const n = 2 * c.result.genus;

  for (const side of ['a', 'b']) {
    const s = await page.evaluate(canvasStats, `canvas-${side}`);
    check(s.width > 100 && s.height > 100, `canvas ${side} has a size (${s.width} x ${s.height})`);
    check(s.foreground > 0.05, `canvas ${side} shows the surface (${(100 * s.foreground).toFixed(1)}% non-background)`);
    check(s.cycle > 0.001, `canvas ${side} shows colored cycles (${(100 * s.cycle).toFixed(2)}% palette pixels)`);
    const count = await page.evaluate((sd) => window.homapViewer.cycleCount(sd), side);
    if (c.cyclesHidden) check(count === 0, `cycles hidden at load on ${side.toUpperCase()}`);
    else check(count === n, `${n} cycle objects on ${side.toUpperCase()} (found ${count})`);
  }

  // The panel shows the numbers of result.json.
  const tableOf = (id) => page.evaluate((tid) => {
    const t = document.getElementById(tid);
    return t ? [...t.querySelectorAll('tr')].slice(1).map((tr) => [...tr.querySelectorAll('td')].map((td) => ({ text: td.textContent, value: td.dataset.value }))) : null;
  }, id);
  for (const key of ['homology_map', 'cohomology_map', 'intersection_form_a', 'intersection_form_b']) {
    const t = await tableOf(`matrix-${key}`);
    check(t && equalMatrix(t.map((r) => r.map((x) => Number(x.text))), c.result[key]), `panel ${key} = result.json ${JSON.stringify(c.result[key])}`);
  }
  const u = await tableOf('matrix-unconstrained_cohomology_map');
  check(u && equalMatrix(u.map((r) => r.map((x) => Number(x.value))), c.result.unconstrained_cohomology_map) &&
        u.every((r, i) => r.every((x, j) => Math.abs(Number(x.text) - c.result.unconstrained_cohomology_map[i][j]) <= 5e-4)),
  'panel unconstrained solution = result.json');
  const solver = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#solver td[data-key]')].map((td) => [td.dataset.key, td.textContent])));
  check(solver.status === c.result.status, `panel status ${solver.status}`);
  check(Math.abs(Number(solver.objective) - c.result.objective) <= 1e-5 * Math.max(1, Math.abs(c.result.objective)), `panel objective ${solver.objective}`);
  if (c.result.runner_up) {
    check(Math.abs(Number(solver['runner_up objective']) - c.result.runner_up.objective) <= 1e-5 * Math.max(1, c.result.runner_up.objective), `panel runner-up objective ${solver['runner_up objective']}`);
    const r = await tableOf('matrix-runner_up');
    check(r && equalMatrix(r.map((row) => row.map((x) => Number(x.text))), c.result.runner_up.cohomology_map), 'panel runner-up matrix = result.json');
  }
  if (c.result.confidence) {
    const cf = await page.evaluate(() => ({
      support: document.getElementById('confidence-support')?.textContent,
      columns: [...document.querySelectorAll('#confidence-columns td[data-key=support]')].map((td) => td.textContent),
      warnings: document.querySelectorAll('.confidence-warning').length }));
    check(cf.support === c.result.confidence.support, `panel confidence ${cf.support}`);
    check(JSON.stringify(cf.columns) === JSON.stringify(c.result.confidence.columns.map((x) => x.support)),
      `panel confidence per column ${cf.columns.join(' ')}`);
    check(cf.warnings === c.result.confidence.warnings.length, `panel confidence warnings (${cf.warnings})`);
  }
  if (c.result.orientation) {
    const shown = await page.evaluate(() => document.getElementById('orientation')?.textContent);
    check(shown === c.result.orientation, `header orientation ${shown}`);
    const rows = await page.evaluate(() => document.querySelectorAll('#orientation-evidence tr').length);
    check(rows >= 4, `orientation evidence panel (${rows} rows)`);
  }
  const timings = await page.evaluate(() => document.querySelectorAll('#timings tr').length);
  check(timings === Object.keys(c.result.timings).length, `panel timings (${timings} rows)`);

  const imageMode = await page.evaluate(() => !!window.homapViewer.meta.image_cycles_b);
  if (c.imageCycles !== null) check(imageMode === c.imageCycles, `image cycles ${c.imageCycles ? 'shown' : 'absent'} on B`);
  if (!imageMode) {
    const readouts = await page.evaluate(() => [...document.querySelectorAll('#legend-b .readout')].map((e) => e.textContent));
    check(readouts.length === n, `legend reads out f_*[a_j] for all ${n} cycles: ${readouts.join('; ')}`);
    const dashed = await page.evaluate(() => window.homapViewer.views.b.cycleGroup.children.every((l) => l.material.dashed));
    check(dashed, "B's own basis cycles are dashed");
  }
  await page.screenshot({ path: path.join(out, `${c.name}.png`) });
  if (c.field) await testFields(page, c);
  if (c.homeomorphism) await testHomeomorphism(page, c);
  if (!c.field) {
    const extra = await page.evaluate(() => ({ fields: window.homapViewer.fieldCount, toggles: document.querySelectorAll('[id^=show-field]').length,
      meta: 'fields' in window.homapViewer.meta || 'labels' in window.homapViewer.meta }));
    check(extra.fields === 0 && extra.toggles === 0 && !extra.meta, 'no fields: no field keys in the meta, no field toggles');
  }

  // Potentials: isolines darken pixels; cycles toggle off.
  if (c.potentials) {
    const before = await page.evaluate(canvasStats, 'canvas-a');
    await page.evaluate(() => window.homapViewer.setPotentials('isolines', 0, 8));
    await settle(page);
    const iso = await page.evaluate(canvasStats, 'canvas-a');
    check(iso.hash !== before.hash && iso.dark > before.dark, `isolines drawn on A (dark pixels ${(100 * before.dark).toFixed(2)}% -> ${(100 * iso.dark).toFixed(2)}%)`);
    const isoB = await page.evaluate(canvasStats, 'canvas-b');
    check(isoB.dark > 0.002, `isolines drawn on B (${(100 * isoB.dark).toFixed(2)}% dark)`);
    await page.screenshot({ path: path.join(out, `${c.name}_isolines.png`) });
    await page.evaluate(() => window.homapViewer.setPotentials('color', 1));
    await settle(page);
    await page.screenshot({ path: path.join(out, `${c.name}_color.png`) });
    await page.evaluate(() => window.homapViewer.setPotentials('off'));
  }
  await page.evaluate(() => window.homapViewer.setCyclesVisible(false));
  await settle(page);
  check((await page.evaluate(() => window.homapViewer.cycleCount('a'))) === 0, 'cycles toggle off');
  const noCycles = await page.evaluate(canvasStats, 'canvas-a');
  await page.evaluate(() => window.homapViewer.setCyclesVisible(true));

  // Mouse drag on A rotates A and, linked, B to the same camera.
  const box = await page.locator('#canvas-a').boundingBox();
  const camBefore = await page.evaluate(() => window.homapViewer.views.b.camera.position.toArray());
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 40, { steps: 8 });
  await page.mouse.up();
  await settle(page);
  const cams = await page.evaluate(() => ['a', 'b'].map((s) => window.homapViewer.views[s].camera.position.toArray()));
  const moved = Math.hypot(...cams[1].map((x, i) => x - camBefore[i]));
  const linked = Math.hypot(...cams[0].map((x, i) => x - cams[1][i]));
  check(moved > 0.1 && linked < 1e-9, `drag on A rotates both linked cameras (moved ${moved.toFixed(3)}, mismatch ${linked.toExponential(1)})`);
  await page.click('#link-cameras');
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 - 100, box.y + box.height / 2, { steps: 8 });
  await page.mouse.up();
  await settle(page);
  const cams2 = await page.evaluate(() => ['a', 'b'].map((s) => window.homapViewer.views[s].camera.position.toArray()));
  check(Math.hypot(...cams2[1].map((x, i) => x - cams[1][i])) < 1e-9 && Math.hypot(...cams2[0].map((x, i) => x - cams[0][i])) > 0.1,
    'unlinked: drag on A leaves B');
  await page.mouse.wheel(0, -400);  // zoom with the wheel over A
  await settle(page);
  const zoomed = await page.evaluate(() => window.homapViewer.views.a.camera.position.length());
  check(zoomed < Math.hypot(...cams2[0]) - 1e-3, `wheel zooms A (${Math.hypot(...cams2[0]).toFixed(3)} -> ${zoomed.toFixed(3)})`);
  void noCycles;
  await page.close();
}

const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'homap-chromium-'));
let browser;
try {
  const cases = args.homeomorphism ? homeomorphismCase() : args.field ? fieldCase() : args.infer ? inferCase() : handMadeCase();
  browser = await chromium.launchPersistentContext(userDataDir, {
    executablePath: chromiumPath, headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  for (const c of cases) await testReport(browser, c);
} catch (e) {
  console.error(e);
  failures += 1;
} finally {
  if (browser) await browser.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
console.log(failures ? `${failures} check(s) failed; screenshots in ${out}` : `all checks passed; screenshots in ${out}`);
process.exit(failures ? 1 : 0);
