// Browser test of the demo: serves www/ on 127.0.0.1, opens it in headless Chromium
// (Debian's /usr/bin/chromium, driven by playwright-core), checks that both wasm builds
// (scalar and simd128) return the conformance bits of tests/data/ on the scalar, 8-lane and
// batch paths, values (noiseN.txt) and values with gradients (dnoiseN.txt), checks that
// frames render, and saves a screenshot.
//
// usage: node test.mjs [screenshot.png]      (after ./build.sh; exits 1 on any mismatch)
import { chromium } from 'playwright-core';
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const shot = process.argv[2] ?? join(here, 'target', 'screenshot.png');
const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm' };

const server = createServer(async (req, res) => {
  const path = new URL(req.url, 'http://x').pathname;
  try {
    const body = await readFile(join(here, 'www', path === '/' ? 'index.html' : path));
    res.writeHead(200, { 'content-type': types[extname(path)] ?? 'text/html' });
    res.end(body);
  } catch {
    res.writeHead(404);
    res.end();
  }
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const url = `http://127.0.0.1:${server.address().port}/`;

// A data file's cases, per dimension: { dim, input: [bits...], want: [bits or null for NaN]
// (outs(dim) of them) }.
async function readCases(name, outs) {
  const cases = [];
  for (const dim of [1, 2, 3, 4]) {
    const text = await readFile(join(here, '..', '..', 'tests', 'data', `${name}${dim}.txt`), 'utf8');
    for (const line of text.split('\n')) {
      if (!line.trim() || line.startsWith('#')) continue;
      const f = line.trim().split(/\s+/);
      const input = f.slice(0, dim).map((h) => parseInt(h, 16) >>> 0);
      const want = f.slice(dim, dim + outs(dim)).map((h) => (h === 'nan' ? null : parseInt(h, 16) >>> 0));
      if (want.length !== outs(dim)) throw new Error(`short line in ${name}${dim}.txt: ${line}`);
      cases.push({ dim, input, want });
    }
  }
  return cases;
}
// The conformance vectors (one value each) and the derivative vectors (value and gradient).
const cases = (await readCases('noise', () => 1)).map((c) => ({ ...c, want: c.want[0] }));
const dcases = await readCases('dnoise', (dim) => dim + 1);

if (cases.length === 0 || dcases.length === 0) throw new Error('no conformance vectors read');

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
let failed = 0;
try {
  const page = await browser.newPage({ viewport: { width: 760, height: 560 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForSelector('body[data-ready="1"]', { timeout: 30000 });
  const result = await page.evaluate(([cases, dcases]) => {
    const isNan = (b) => (b & 0x7f800000) === 0x7f800000 && (b & 0x7fffff) !== 0;
    const out = { checked: 0, mismatches: [], lanes: {} };
    for (const [name, m] of Object.entries(window.mnoise)) {
      out.lanes[name] = m.simd_lanes();
      for (const { dim, input, want } of cases) {
        const a = [...input, 0, 0, 0, 0].slice(0, 4);
        const scalar = m[`noise${dim}_bits`](...a.slice(0, dim)) >>> 0;
        const lanes = m.lanes_bits(dim, ...a) >>> 0;
        for (const [path, got] of [['scalar', scalar], ['x8 + batch', lanes]]) {
          const ok = want === null ? isNan(got) && got !== 0x7f800bad : got === want;
          if (!ok) out.mismatches.push(`${name} ${path} noise${dim}(${input.map((b) => b.toString(16))}) = ${got.toString(16)}, want ${want === null ? 'nan' : want.toString(16)}`);
          out.checked++;
        }
      }
    }
    out.dchecked = 0;
    for (const [name, m] of Object.entries(window.mnoise)) {
      for (const { dim, input, want } of dcases) {
        const a = [...input, 0, 0, 0, 0].slice(0, 4);
        for (let k = 0; k <= dim; k++) {
          const got = m.dnoise_bits(dim, k, ...a) >>> 0;
          const w = want[k];
          const ok = w === null ? isNan(got) && got !== 0x7f800bad : got === w;
          if (!ok) out.mismatches.push(`${name} noise${dim}_d(${input.map((b) => b.toString(16))}) component ${k} = ${got.toString(16)}, want ${w === null ? 'nan' : w.toString(16)}`);
          out.dchecked++;
        }
      }
    }
    return out;
  }, [cases, dcases]);
  console.log(`lanes per build: ${JSON.stringify(result.lanes)}`);
  console.log(`checked ${result.checked} values (${cases.length} conformance vectors x 2 builds x 2 paths)`);
  console.log(`checked ${result.dchecked} value and gradient components (${dcases.length} derivative vectors x 2 builds, scalar = x8 = batch fill)`);
  for (const m of result.mismatches.slice(0, 20)) console.log(`MISMATCH ${m}`);
  failed += result.mismatches.length;
  if (result.lanes.simd128 !== 4 || result.lanes.scalar !== 1) {
    console.log('the two builds are not scalar and simd128');
    failed++;
  }
  // Frames render with both builds, and the readout reports them.
  for (const backend of ['scalar', 'simd128']) {
    await page.selectOption('#backend', backend);
    await page.selectOption('#mode', '1');
    await page.waitForFunction((b) => document.getElementById('readout').textContent.startsWith(`${b} build`), backend, { timeout: 10000 });
    await page.waitForTimeout(500);
    console.log(await page.textContent('#readout'));
  }
  await page.selectOption('#mode', '1');
  await page.waitForTimeout(500);
  await page.screenshot({ path: shot });
  console.log(`screenshot: ${shot}`);
  const drawn = await page.evaluate(() => {
    const d = document.getElementById('c').getContext('2d').getImageData(0, 0, 512, 256).data;
    let distinct = new Set();
    for (let i = 0; i < d.length; i += 4 * 97) distinct.add(d[i] << 16 | d[i + 1] << 8 | d[i + 2]);
    return distinct.size;
  });
  if (drawn < 20) {
    console.log(`the canvas has only ${drawn} distinct colours: nothing was drawn`);
    failed++;
  }
  for (const e of errors) {
    console.log(`page error: ${e}`);
    failed++;
  }
} finally {
  await browser.close();
  server.close();
}
console.log(failed === 0 ? 'browser test: 1 passed, 0 failed' : `browser test: 0 passed, 1 failed (${failed} problems)`);
process.exit(failed === 0 ? 0 : 1);
