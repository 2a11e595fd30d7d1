// Headless-Chromium tests of the browser build, as deployed (README "In the browser"). The whole
// page suite runs once per serving mode:
//   threads-headers         scripts/serve-web.py (COOP/COEP): the threaded build
//   threads-service-worker  a plain static server (python3 -m http.server, no special headers):
//                           the page's service worker isolates it, the threaded build
//   single                  the same plain server with service workers bypassed (a browser where
//                           none can run): the automatic fallback, the single-threaded build
// Each checks the mode the page says it runs in; then for each lab the page's `&shot=1` screenshot
// is compared with the native `cglab shot` of the same lab, size, frames and inputs (mean absolute
// difference over R, G, B and the share of pixels whose channels all lie within 24 levels); then
// the launcher's keys, and keys and panel clicks sent to the interactive page must arrive as
// Controls events. Prints one line per test, a summary per mode and "N passed, N failed"; exit
// status 1 on a failure.
//   node tests/web/web_test.mjs   (tests/web/run.sh installs puppeteer-core and calls this)
// Environment: CGLAB_BINARY (native cglab, default build/bin/cglab), CGLAB_WEB_DIR (build-web),
// CHROMIUM (default /usr/bin/chromium), CGLAB_WEB_OUT (where PNGs of each comparison go),
// CGLAB_WEB_MODES (comma-separated subset of the modes above; default all three).
import { execFileSync, spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..', '..');
const cglab = process.env.CGLAB_BINARY || path.join(root, 'build', 'bin', 'cglab');
const webDir = process.env.CGLAB_WEB_DIR || path.join(root, 'build-web');
const outDir = process.env.CGLAB_WEB_OUT || path.join(webDir, 'test-output');
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
fs.mkdirSync(outDir, { recursive: true });

// The tolerance: the two rasterisers (llvmpipe, SwiftShader) differ in edge and
// interpolation rounding, the particles' additive splats more.
const shots = [
  { lab: 'raster', input: 'random random random' },
  { lab: 'raster', set: ['zoom=2', 'overlay=true'], input: 'random' },
  { lab: 'rotations' },
  { lab: 'rotations', input: '+X +Y +Y -Z' },
  { lab: 'flight' },
  { lab: 'raytrace' },
  { lab: 'particles', frames: 60 },
  { lab: 'particles' },
  { lab: 'homework' },
  { lab: 'homework', input: 'show.rotated' },
];
const size = { width: 640, height: 480 };

let passed = 0, failed = 0;
let mode = null;  // the serving mode being tested: its name and counts
function report(name, ok, detail) {
  if (ok) passed++; else failed++;
  if (mode) { if (ok) mode.passed++; else mode.failed++; }
  console.log(`${ok ? 'PASS' : 'FAIL'} ${mode ? '[' + mode.name + '] ' : ''}${name}${detail ? ': ' + detail : ''}`);
}

// A server of webDir on 127.0.0.1: serve-web.py (with COOP/COEP) or Python's plain one (no
// special headers at all, like GitHub Pages or a university web folder).
function startServer(isolating) {
  return new Promise((resolve, reject) => {
    const port = 18000 + Math.floor(Math.random() * 2000);
    const args = isolating ? [path.join(root, 'scripts', 'serve-web.py'), '--port', String(port), '--dir', webDir]
                           : ['-m', 'http.server', '--bind', '127.0.0.1', '--directory', webDir, String(port)];
    const server = spawn('python3', args, { stdio: ['ignore', 'pipe', 'ignore'] });
    server.on('exit', (code) => reject(new Error(`the server (python3 ${args.join(' ')}) exited with ${code}`)));
    // Ready when it answers.
    const url = `http://127.0.0.1:${port}/`;
    const poll = (tries) => fetch(url + 'index.html').then(() => resolve({ server, url }), () => {
      if (tries <= 0) reject(new Error(`no answer from ${url}`));
      else setTimeout(() => poll(tries - 1), 200);
    });
    poll(100);
  });
}

function nativeShot(s, file) {
  const args = ['shot', s.lab, '--size', `${size.width}x${size.height}`, '--frames', String(s.frames || 5), '-q', '-o', file];
  for (const a of s.set || []) args.push('--set', a);
  if (s.input) args.push('--input', s.input);
  execFileSync(cglab, args, { env: { ...process.env, EGL_PLATFORM: 'surfaceless' }, stdio: ['ignore', 'ignore', 'inherit'] });
  return args.slice(1).join(' ');
}

function pageQuery(s) {
  const q = new URLSearchParams({ lab: s.lab, size: `${size.width}x${size.height}`, frames: String(s.frames || 5) });
  if (s.set) q.set('set', s.set.join(','));
  if (s.input) q.set('input', s.input);
  q.set('shot', '1');
  return '?' + q.toString();
}

async function loaded(page, timeout = 180000) {
  // The page may reload itself once (index.html, to come back under its service worker).
  for (let attempt = 0; ; ++attempt) {
    try {
      await page.waitForFunction(() => document.body && document.body.dataset.done, { timeout });
      break;
    } catch (e) {
      if (attempt > 0 || !/context|navigat|detached/i.test(e.message)) throw e;
    }
  }
  const done = await page.evaluate(() => [document.body.dataset.done, document.title, document.getElementById('log').textContent]);
  if (done[0] !== 'ok') throw new Error(`page failed: ${done[1]} ${done[2]}`);
}

// Both PNGs decoded by the browser itself; the statistics computed there.
async function compare(page, webPng, nativePng) {
  return page.evaluate(async (a, b) => {
    const pixels = async (base64) => {
      const bitmap = await createImageBitmap(await (await fetch('data:image/png;base64,' + base64)).blob());
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const context = canvas.getContext('2d');
      context.drawImage(bitmap, 0, 0);
      return { w: bitmap.width, h: bitmap.height, data: context.getImageData(0, 0, bitmap.width, bitmap.height).data };
    };
    const x = await pixels(a), y = await pixels(b);
    if (x.w !== y.w || x.h !== y.h) return { error: `sizes differ: ${x.w}x${x.h} and ${y.w}x${y.h}` };
    let sum = 0, close = 0;
    const n = x.w * x.h;
    for (let i = 0; i < n; ++i) {
      let worst = 0;
      for (let k = 0; k < 3; ++k) {
        const d = Math.abs(x.data[4 * i + k] - y.data[4 * i + k]);
        sum += d;
        if (d > worst) worst = d;
      }
      if (worst <= 24) close++;
    }
    return { mean: sum / (3 * n), within24: close / n };
  }, webPng.toString('base64'), nativePng.toString('base64'));
}

// Key names as Action::key spells them → puppeteer's.
const namedKeys = { Left: 'ArrowLeft', Right: 'ArrowRight', Up: 'ArrowUp', Down: 'ArrowDown', Space: ' ', Enter: 'Enter', Tab: 'Tab',
                    PageUp: 'PageUp', PageDown: 'PageDown', Home: 'Home', End: 'End', Delete: 'Delete', Backspace: 'Backspace' };

function keyedActions(lab) {
  const markdown = execFileSync(cglab, ['shot', lab, '--describe-markdown'], { encoding: 'utf8' });
  const actions = [];
  for (const line of markdown.split('\n')) {
    const m = line.match(/^\| `([^`]+)` \| `([^`:]+)` \|/);
    if (m) actions.push({ key: m[1], name: m[2] });
  }
  return actions;
}

// Where the native panel draws its buttons and checkboxes at WxH: [{id, x, y}] (`shot --panel-items`).
function panelItems(lab, width, height) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'cglab-items-'));
  try {
    execFileSync(cglab, ['shot', lab, '--panel', '--size', `${width}x${height}`, '-q', '-o', path.join(dir, 'p.png'), '--panel-items', path.join(dir, 'items.txt')]);
    return fs.readFileSync(path.join(dir, 'items.txt'), 'utf8').split('\n').filter((l) => l && !l.startsWith('#')).map((l) => {
      const [id, at] = l.split(' ');
      const [x, y] = at.split(',').map(Number);
      return { id, x, y };
    });
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

// A new tab; in the single mode it bypasses service workers, as a browser without them would.
async function newPage(browser) {
  const page = await browser.newPage();
  if (mode.bypassServiceWorker) await page.setBypassServiceWorker(true);
  return page;
}

async function openInteractive(browser, url, lab) {
  const page = await newPage(browser);
  await page.setViewport({ width: 1300, height: 800, deviceScaleFactor: 1 });
  await page.goto(url + `?lab=${lab}&size=1280x720`);
  await loaded(page);
  await page.waitForFunction((l) => document.body.dataset.lab === l, { timeout: 30000 }, lab);
  await page.focus('#canvas');
  return page;
}

async function events(page) { return page.evaluate(() => Module.events.slice()); }
async function frames(page, n) { for (let i = 0; i < n; ++i) await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r()))); }

const modes = [
  { name: 'threads-headers', isolating: true, expect: { mode: 'threads', isolation: 'server' } },
  { name: 'threads-service-worker', isolating: false, expect: { mode: 'threads', isolation: 'service-worker' } },
  { name: 'single', isolating: false, bypassServiceWorker: true, expect: { mode: 'single', isolation: 'none' } },
];

// The mode the page says it runs in (index.html: body's data-mode, data-isolation and the text at
// the top), on the launcher; the first visit of the service-worker mode registers the worker (the
// page reloads itself once), so every later tab of that origin is isolated from its first load.
async function checkMode(browser, url) {
  const name = `the page runs ${mode.expect.mode === 'threads' ? 'threaded' : 'single-threaded'} (isolation: ${mode.expect.isolation})`;
  try {
    const page = await newPage(browser);
    await page.setViewport({ width: 1300, height: 800, deviceScaleFactor: 1 });
    await page.goto(url + '?size=1280x720');
    await loaded(page);
    const got = await page.evaluate(() => ({ mode: document.body.dataset.mode, isolation: document.body.dataset.isolation,
                                             text: document.getElementById('threads').textContent,
                                             sab: typeof SharedArrayBuffer !== 'undefined' }));
    await page.close();
    const ok = got.mode === mode.expect.mode && got.isolation === mode.expect.isolation && got.sab === (mode.expect.mode === 'threads');
    report(name, ok, `the page says "${got.text}" (data-mode ${got.mode}, data-isolation ${got.isolation}, SharedArrayBuffer ${got.sab ? 'present' : 'absent'})`);
  } catch (e) {
    report(name, false, e.message);
  }
  if (mode.expect.mode !== 'threads') return;
  // ?threads=0 runs the single-threaded build on an isolated page too.
  try {
    const page = await newPage(browser);
    await page.goto(url + '?lab=raytrace&size=320x240&frames=2&shot=1&threads=0');
    await loaded(page);
    const got = await page.evaluate(() => [document.body.dataset.mode, [...document.scripts].map((s) => s.src).join(' ')]);
    await page.close();
    report('?threads=0 runs cglab-single.js', got[0] === 'single' && got[1].includes('cglab-single.js'), `data-mode ${got[0]}, scripts ${got[1]}`);
  } catch (e) {
    report('?threads=0 runs cglab-single.js', false, e.message);
  }
}

async function runSuite(browser, url) {
  await checkMode(browser, url);
  for (const s of shots) {
    const name = `shot ${s.lab}${s.set ? ' set=' + s.set.join(',') : ''}${s.input ? ' input="' + s.input + '"' : ''}${s.frames ? ' frames=' + s.frames : ''}`;
    const stem = path.join(outDir, mode.name + '-' + name.replace(/[^a-z0-9]+/gi, '-'));
    try {
      nativeShot(s, stem + '-native.png');
      const page = await newPage(browser);
      await page.setViewport({ ...size, deviceScaleFactor: 1 });
      const started = Date.now();
      await page.goto(url + pageQuery(s));
      await loaded(page);
      const seconds = (Date.now() - started) / 1000;
      const [threads, pageMode] = await page.evaluate(() => [document.body.dataset.threads, document.body.dataset.mode]);
      const web = await page.screenshot({ clip: { x: 0, y: 0, ...size }, type: 'png' });
      fs.writeFileSync(stem + '-web.png', web);
      const result = await compare(page, web, fs.readFileSync(stem + '-native.png'));
      await page.close();
      if (result.error) { report(name, false, result.error); continue; }
      const limit = s.lab === 'particles' ? 14 : 8;
      const ok = result.mean <= limit && result.within24 >= 0.9 && pageMode === mode.expect.mode;
      report(name, ok, `mean difference ${result.mean.toFixed(2)} (<= ${limit}), ${(100 * result.within24).toFixed(1)} % within 24 (>= 90 %), page ${seconds.toFixed(1)} s, ${pageMode === 'threads' ? threads + ' threads' : 'single-threaded'}`);
    } catch (e) {
      report(name, false, e.message);
    }
  }

  // Every registered lab, in the launcher's order (`cglab labs --json`).
  const registered = JSON.parse(execFileSync(cglab, ['labs', '--json'], { encoding: 'utf8' })).map((l) => l.name);
  // The launcher's keys (app/launcher_input.h): 2 opens the second lab and the last lab's number
  // the last one (1-9 for the first nine), Esc comes back.
  for (const number of [2, Math.min(registered.length, 9)]) {
    const name = `launcher keys (${number} opens ${registered[number - 1]}, Esc returns)`;
    try {
      const page = await newPage(browser);
      await page.setViewport({ width: 1300, height: 800, deviceScaleFactor: 1 });
      await page.goto(url + '?size=1280x720');
      await loaded(page);
      await page.focus('#canvas');
      await frames(page, 3);
      await page.keyboard.type(String(number));
      await page.waitForFunction((lab) => document.body.dataset.lab === lab, { timeout: 20000 }, registered[number - 1]);
      await page.keyboard.press('Escape');
      await page.waitForFunction(() => document.body.dataset.lab === '', { timeout: 20000 });
      report(name, true);
      await page.close();
    } catch (e) {
      report(name, false, e.message);
    }
  }

  for (const lab of registered) {
    // A key bound to an action invokes it through Controls.
    const chosen = keyedActions(lab).filter((a) => a.key.length === 1 || namedKeys[a.key]).slice(0, 2);
    try {
      const page = await openInteractive(browser, url, lab);
      await frames(page, 3);
      for (const a of chosen) {
        const before = (await events(page)).length;
        if (a.key.length === 1) await page.keyboard.type(a.key);
        else await page.keyboard.press(namedKeys[a.key]);
        await page.waitForFunction((n) => Module.events.length > n, { timeout: 20000 }, before);
        const got = (await events(page)).slice(before);
        if (!got.includes('action ' + a.name)) throw new Error(`key ${a.key}: expected "action ${a.name}", got ${JSON.stringify(got)}`);
        await frames(page, 2);
      }
      report(`keys ${lab} (${chosen.map((a) => a.key + ' → ' + a.name).join(', ')})`, chosen.length > 0, chosen.length ? '' : 'no keyed action');
      // A click on the docked panel's first checkbox toggles its parameter: where the native
      // `shot --panel --panel-items` drew it at the same size (the page's panel is the same code).
      const box = panelItems(lab, 1280, 720).find((item) => item.id.startsWith('set:'));
      if (!box) throw new Error('the native panel lists no checkbox');
      const key = box.id.slice(4);
      const initial = execFileSync(cglab, ['shot', lab, '--list-parameters'], { encoding: 'utf8' })
        .split('\n').find((l) => l.startsWith(key + '='))?.split('\t')[0].slice(key.length + 1);
      const toggled = `set ${key}=${initial === 'true' ? 'false' : 'true'}`;
      const canvas = await page.evaluate(() => { const r = document.getElementById('canvas').getBoundingClientRect(); return { x: r.x, y: r.y }; });
      const before = (await events(page)).length;
      await page.mouse.click(canvas.x + box.x, canvas.y + box.y, { delay: 120 });
      await frames(page, 3);
      const got = (await events(page)).slice(before);
      report(`panel click ${lab} (${key} at ${box.x},${box.y})`, got.some((e) => e.startsWith(toggled)), `expected "${toggled}", got ${JSON.stringify(got)}`);
      await page.close();
    } catch (e) {
      report(`keys and panel ${lab}`, false, e.message);
    }
  }
}

async function main() {
  const wanted = (process.env.CGLAB_WEB_MODES || modes.map((m) => m.name).join(',')).split(',').filter(Boolean);
  for (const w of wanted) if (!modes.some((m) => m.name === w)) throw new Error(`CGLAB_WEB_MODES: no mode "${w}" (${modes.map((m) => m.name).join(', ')})`);
  const tested = [];
  for (const m of modes.filter((m) => wanted.includes(m.name))) {
    mode = { ...m, passed: 0, failed: 0 };
    tested.push(mode);
    const { server, url } = await startServer(m.isolating);
    console.log(`== ${m.name}: ${url} served by ${m.isolating ? 'scripts/serve-web.py (COOP/COEP)' : 'python3 -m http.server (no special headers)'}` +
                `${m.bypassServiceWorker ? ', service workers bypassed' : ''}`);
    // A fresh browser per mode: no service worker or cache carried from one mode to the next.
    const browser = await puppeteer.launch({
      executablePath: chromium,
      headless: true,
      args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--force-color-profile=srgb'],
    });
    try {
      await runSuite(browser, url);
    } finally {
      await browser.close();
      server.kill();
    }
  }
  mode = null;
  for (const m of tested) console.log(`${m.name}: ${m.passed} passed, ${m.failed} failed`);
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main().catch((e) => { console.error(e); console.log(`${passed} passed, ${failed + 1} failed`); process.exit(1); });
