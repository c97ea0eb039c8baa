// Builds the viewer's script: src/main.js with three.js (from package-lock.json's exact
// version) bundled and minified into crates/viewer/assets/viewer.js, which the Rust
// binary embeds. esbuild's output depends only on its version and the inputs, so
// `npm ci && npm run build` reproduces the committed file byte for byte (checked by
// scripts/browser-test.sh).
import { build } from 'esbuild';

// `--out FILE` writes elsewhere (the reproducibility check compares the two).
const at = process.argv.indexOf('--out');
const outfile = at > 0 ? process.argv[at + 1] : '../crates/viewer/assets/viewer.js';

await build({
  entryPoints: ['src/main.js'],
  bundle: true,
  format: 'esm',
  minify: true,
  target: 'es2020',
  legalComments: 'eof',
  banner: { js: '// graspkit viewer (web/src, built by web/build.mjs); includes three.js, MIT licence.' },
  outfile,
  logLevel: 'info',
});
