// Bundles the viewer (three.js + OrbitControls + src/viewer.js, CSS as text) into one minified IIFE, the
// committed dist/viewer.js that embed.cmake compiles into homap, so reports need no network. Run through
// bundle.cmake (`cmake --build build --target viewer_bundle`), which also checks the committed copy.
// usage: node build.mjs NODE_MODULES_DIR OUT.js   (node_modules of `npm ci` in this folder's lockfile)
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const [modules, outJs] = process.argv.slice(2);
if (!modules || !outJs) {
  console.error('usage: node build.mjs NODE_MODULES_DIR OUT.js');
  process.exit(2);
}
const modulesDir = path.resolve(modules);
const esbuild = createRequire(path.join(modulesDir, 'noop.js'))('esbuild');
const result = await esbuild.build({
  entryPoints: [path.join(here, 'src', 'viewer.js')],
  bundle: true, minify: true, format: 'iife', target: 'es2020', write: false, legalComments: 'none',
  loader: { '.css': 'text' }, logLevel: 'warning', nodePaths: [modulesDir],
});
const js = result.outputFiles[0].text;
// The script is inlined in <script>; esbuild escapes "</script" in strings, but make sure.
if (/<\/script/i.test(js)) {
  console.error('build.mjs: the bundle contains "</script" and cannot be inlined');
  process.exit(1);
}
if (/[^\x00-\x7f]/.test(js)) {  // esbuild's default charset is ASCII; embed.cmake's chunking relies on it
  console.error('build.mjs: the bundle is not ASCII');
  process.exit(1);
}
if (js.includes(')homap_js"')) {  // embed.cmake's raw-string delimiter
  console.error('build.mjs: raw-string delimiter occurs in the bundle');
  process.exit(1);
}
fs.mkdirSync(path.dirname(path.resolve(outJs)), { recursive: true });
fs.writeFileSync(outJs + '.tmp', js);
fs.renameSync(outJs + '.tmp', outJs);
console.log(`viewer bundle: ${js.length} bytes`);
