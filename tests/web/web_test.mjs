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
// Controls events; the legacy-GL shim's own checks (?selftest=gl); splats hidden behind an obstacle
// as natively; F12 and Ctrl+S as downloads; Open… through the browser's file picker and Save As…
// as a download, with the window's messages; a reopened lab keeping its state. In the
// threads-headers and single modes `?bench=` runs each workload beside the native `cglab bench`
// (the same run, one after the other) and records page/native for every row with the machine's
// load (bench-MODE.json in CGLAB_WEB_OUT). Prints one line per test, a summary per mode and
// "N passed, N failed"; exit status 1 on a failure.
//   node tests/web/web_test.mjs   (tests/web/run.sh installs puppeteer-core and calls this)
// Environment: CGLAB_BINARY (native cglab, default build/bin/cglab), CGLAB_WEB_DIR (build-web),
// CHROMIUM (default /usr/bin/chromium), CGLAB_WEB_OUT (where PNGs of each comparison go),
// CGLAB_WEB_MODES (comma-separated subset of the modes above; default all three),
// CGLAB_WEB_BENCH=0 (no benchmarks), CGLAB_WEB_BENCH_MODES=threads-headers,single (the modes that
// run them; default both), CGLAB_WEB_BENCH_QUICK=1 (both sides with --quick),
// CGLAB_WEB_ONLY=features,bench,suite (the parts to run, comma-separated; default all three).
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
  { name: 'threads-headers', isolating: true, bench: true, expect: { mode: 'threads', isolation: 'server' } },
  { name: 'threads-service-worker', isolating: false, expect: { mode: 'threads', isolation: 'service-worker' } },
  { name: 'single', isolating: false, bench: true, bypassServiceWorker: true, expect: { mode: 'single', isolation: 'none' } },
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
  const parts = (process.env.CGLAB_WEB_ONLY || 'features,bench,suite').split(',');
  if (parts.includes('features')) {
    await selfTest(browser, url);
    await splatsBehindObstacle(browser, url);
    await pictureDownloads(browser, url);
    await openThroughPicker(browser, url);
    await saveAsDownload(browser, url);
  }
  const benchModes = (process.env.CGLAB_WEB_BENCH_MODES || 'threads-headers,single').split(',');
  if (parts.includes('bench') && mode.bench && benchModes.includes(mode.name) && process.env.CGLAB_WEB_BENCH !== '0')
    await benchSuite(browser, url);
  if (!parts.includes('suite')) return;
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
      // Back to the launcher and the lab again (its number): the page keeps the lab as it was left.
      const number = registered.indexOf(lab) + 1;
      if (number >= 1 && number <= 9) {
        const left = await parameters(page);
        await page.keyboard.press('Escape');
        await page.waitForFunction(() => document.body.dataset.lab === '', { timeout: 20000 });
        await frames(page, 2);
        await page.keyboard.type(String(number));
        await page.waitForFunction((l) => document.body.dataset.lab === l, { timeout: 20000 }, lab);
        await frames(page, 2);
        const back = await parameters(page);
        const togglTo = toggled.slice('set '.length);
        report(`reopened ${lab} keeps its state`, back === left && back.split('\n').includes(togglTo),
               back === left ? `${back.split('\n').filter(Boolean).length} parameters as left, ${togglTo} among them` : `left:\n${left}\nback:\n${back}`);
      }
      await page.close();
    } catch (e) {
      report(`keys and panel ${lab}`, false, e.message);
    }
  }
}

// --- the legacy-GL shim's checks -------------------------------------------------------------------
async function selfTest(browser, url) {
  const name = 'legacy-GL self-test (display lists record state calls, GL_FLAT, depth read-back, attribute stacks)';
  try {
    const page = await newPage(browser);
    await page.goto(url + '?selftest=gl');
    await page.waitForFunction(() => document.body && document.body.dataset.done, { timeout: 120000 });
    const lines = await page.evaluate(() => Module.output.slice());
    await page.close();
    const checks = lines.filter((l) => /^(PASS|FAIL) /.test(l));
    const failures = checks.filter((l) => l.startsWith('FAIL'));
    report(name, checks.length >= 20 && failures.length === 0,
           `${checks.length - failures.length} of ${checks.length} checks pass${failures.length ? ': ' + failures.join('; ') : ''}`);
  } catch (e) {
    report(name, false, e.message);
  }
}

// --- splats behind an obstacle ----------------------------------------------------------------------
// A large obstacle between the camera and the stream: natively the CPU splat layer tests each
// fragment against GL's depth, so the stream behind the sphere is hidden. The sphere's pixels come
// from two native shots of one particle, with and without obstacles; where natively the particles
// add nothing to them (hidden, or none there), the page must match the native picture too.
async function splatsBehindObstacle(browser, url) {
  const set = ['obstacle1.center=0.3,0.8,3.5', 'obstacle1.radius=1.2'];
  const name = 'particles shot: splats behind an obstacle hidden as natively (CPU splat layer, depth read-back)';
  const stem = path.join(outDir, mode.name + '-splats-behind-obstacle');
  try {
    const frames = 60;
    nativeShot({ lab: 'particles', frames, set }, stem + '-native.png');
    nativeShot({ lab: 'particles', frames, set: [...set, 'count=1'] }, stem + '-native-obstacles.png');
    nativeShot({ lab: 'particles', frames, set: [...set, 'count=1', 'show_obstacles=false'] }, stem + '-native-background.png');
    const page = await newPage(browser);
    await page.setViewport({ ...size, deviceScaleFactor: 1 });
    await page.goto(url + pageQuery({ lab: 'particles', frames, set }));
    await loaded(page);
    const web = await page.screenshot({ clip: { x: 0, y: 0, ...size }, type: 'png' });
    fs.writeFileSync(stem + '-web.png', web);
    const result = await page.evaluate(async (images) => {
      const decode = async (base64) => {
        const bitmap = await createImageBitmap(await (await fetch('data:image/png;base64,' + base64)).blob());
        const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
        const context = canvas.getContext('2d');
        context.drawImage(bitmap, 0, 0);
        return context.getImageData(0, 0, bitmap.width, bitmap.height).data;
      };
      const [web, native, obstacles, background] = await Promise.all(images.map(decode));
      const differ = (a, b, i, limit) => Math.max(Math.abs(a[i] - b[i]), Math.abs(a[i + 1] - b[i + 1]), Math.abs(a[i + 2] - b[i + 2])) > limit;
      let obstacle = 0, hidden = 0, matching = 0, brighter = 0;
      for (let i = 0; i < web.length; i += 4) {
        if (!differ(obstacles, background, i, 24)) continue;  // not an obstacle's pixel
        ++obstacle;
        if (differ(native, obstacles, i, 8)) continue;  // natively a particle lies in front there
        ++hidden;
        if (!differ(web, native, i, 24)) ++matching;
        if (web[i] + web[i + 1] + web[i + 2] > native[i] + native[i + 1] + native[i + 2] + 48) ++brighter;
      }
      return { obstacle, hidden, matching, brighter };
    }, [web, fs.readFileSync(stem + '-native.png'), fs.readFileSync(stem + '-native-obstacles.png'),
        fs.readFileSync(stem + '-native-background.png')].map((b) => b.toString('base64')));
    await page.close();
    const share = result.hidden ? result.matching / result.hidden : 0;
    report(name, result.hidden > 5000 && share >= 0.97 && result.brighter <= 0.01 * result.hidden,
           `${result.obstacle} obstacle pixels, ${result.hidden} with no particle in front natively: ` +
           `${(100 * share).toFixed(1)} % within 24 in the page (>= 97 %), ${result.brighter} brighter by splats (<= 1 %)`);
  } catch (e) {
    report(name, false, e.message);
  }
}

// --- downloads, the file picker, a reopened lab -------------------------------------------------------
async function allowDownloads(browser) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'cglab-downloads-'));
  const session = await browser.target().createCDPSession();
  await session.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: dir });
  return dir;
}
async function downloaded(dir, timeout = 30000) {
  for (const start = Date.now(); Date.now() - start < timeout; await new Promise((r) => setTimeout(r, 200))) {
    const files = fs.readdirSync(dir).filter((f) => !f.endsWith('.crdownload'));
    if (files.length) return path.join(dir, files[0]);
  }
  throw new Error(`no download arrived in ${timeout / 1000} s`);
}
function pngSize(file) {
  const b = fs.readFileSync(file);
  if (b.readUInt32BE(0) !== 0x89504e47) throw new Error(`${path.basename(file)} is no PNG`);
  return { width: b.readUInt32BE(16), height: b.readUInt32BE(20) };
}
// Where the page's own panel drew a button (its font wraps rows of buttons elsewhere than the window's).
async function pagePanelItem(page, id) {
  const found = (await page.evaluate(() => Module.ccall('cglab_web_panel_items', 'string', [], []))).split('\n')
    .map((l) => l.split(' ')).find(([name]) => name === id);
  if (!found) throw new Error(`the page's panel shows no ${id}`);
  const [x, y] = found[1].split(',').map(Number);
  return { x, y };
}
async function parameters(page) { return page.evaluate(() => Module.ccall('cglab_web_parameters', 'string', [], [])); }

async function pictureDownloads(browser, url) {
  const dir = await allowDownloads(browser);
  try {
    const page = await openInteractive(browser, url, 'raster');
    await frames(page, 5);
    // F12: the whole canvas, as the window's screenshot.
    await page.keyboard.press('F12');
    const shot = await downloaded(dir);
    const got = pngSize(shot);
    const at = await page.evaluate(() => { const r = document.getElementById('canvas').getBoundingClientRect(); return { x: r.x, y: r.y }; });
    const canvas = await page.screenshot({ clip: { ...at, width: 1280, height: 720 }, type: 'png' });
    const result = await compare(page, canvas, fs.readFileSync(shot));
    report('F12 downloads a PNG of the canvas', got.width === 1280 && got.height === 720 && !result.error && result.within24 >= 0.95,
           `${path.basename(shot)} ${got.width}x${got.height}, ${result.error || (100 * result.within24).toFixed(1) + ' % of its pixels within 24 of the canvas'}`);
    fs.rmSync(shot);
    // Ctrl+S: the view alone (left of the docked panel), read before the panel is drawn.
    await page.keyboard.down('Control');
    await page.keyboard.press('s');
    await page.keyboard.up('Control');
    const view = await downloaded(dir);
    const viewSize = pngSize(view);
    const message = await page.evaluate(() => document.body.dataset.message);
    report('Ctrl+S downloads the view as an image', viewSize.height === 720 && viewSize.width > 600 && viewSize.width < 1280,
           `${path.basename(view)} ${viewSize.width}x${viewSize.height}; the page says "${message}"`);
    await page.close();
  } catch (e) {
    report('F12 and Ctrl+S downloads', false, e.message);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

// Open scene… in the ray-tracing lab: the panel's button opens the browser's picker; a good file
// is opened (the action runs on it), a bad one gives the window's message for it.
async function openThroughPicker(browser, url) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'cglab-open-'));
  try {
    const good = path.join(dir, 'my-spheres.scene');
    fs.copyFileSync(path.join(root, 'scenes', 'spheres.scene'), good);
    const bad = path.join(dir, 'broken.scene');
    fs.writeFileSync(bad, 'sphere 0 0 0\n');
    let expected = '';
    try {
      execFileSync(cglab, ['shot', 'raytrace', '--size', '64x48', '-q', '-o', path.join(dir, 'x.png'), '--input', `open-scene:${bad}`],
                   { env: { ...process.env, EGL_PLATFORM: 'surfaceless' }, stdio: ['ignore', 'ignore', 'pipe'] });
    } catch (e) {
      expected = e.stderr.toString().trim().replace(/^cglab: /, '');
    }
    const page = await openInteractive(browser, url, 'raytrace');
    await frames(page, 3);
    const item = await pagePanelItem(page, 'file:open-scene');
    const canvas = await page.evaluate(() => { const r = document.getElementById('canvas').getBoundingClientRect(); return { x: r.x, y: r.y }; });
    const choose = async (file) => {
      const before = (await events(page)).length;
      // The pointer over the button for a frame or two first: a loaded machine's slow frames would
      // otherwise see the move, the press and the release at once.
      await page.mouse.move(canvas.x + item.x, canvas.y + item.y);
      await frames(page, 2);
      const [chooser] = await Promise.all([page.waitForFileChooser({ timeout: 30000 }),
                                           page.mouse.click(canvas.x + item.x, canvas.y + item.y, { delay: 120 })]);
      const accept = await page.evaluate(() => document.getElementById('open-file').accept);
      const messageBefore = await page.evaluate(() => document.body.dataset.message || '');
      await chooser.accept([file]);
      // The file is read, written into the page's file system and opened at the next frame.
      await page.waitForFunction((n, m) => Module.events.length > n + 1 || (document.body.dataset.message || '') !== m,
                                 { timeout: 30000 }, before, messageBefore);
      await frames(page, 2);
      return { accept, got: (await events(page)).slice(before), message: await page.evaluate(() => document.body.dataset.message) };
    };
    const first = await choose(good);
    const opened = first.got.find((e) => e.startsWith('action open-scene:'));
    report('Open scene… through the browser\'s file picker', !!opened && opened.endsWith('/my-spheres.scene') && first.accept === '.scene,.nff',
           `picker accepts "${first.accept}"; events ${JSON.stringify(first.got)}`);
    let ok = false, detail = '';
    try {
      const second = await choose(bad);
      const message = (second.message || '').replace(/\S*\/broken\.scene/, bad);
      ok = expected !== '' && message === expected;
      detail = `page "${second.message}", native "${expected}"`;
    } catch (e) {
      detail = e.message;
    }
    report('Open scene… of a bad file: the window\'s message', ok, detail);
    await page.close();
  } catch (e) {
    report('Open scene… through the browser\'s file picker', false, e.message);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

// Save config as… in the particles lab: downloaded, and the same file the window writes.
async function saveAsDownload(browser, url) {
  const dir = await allowDownloads(browser);
  const nativeDir = fs.mkdtempSync(path.join(os.tmpdir(), 'cglab-save-'));
  try {
    const [width, height] = [1280, 1600];
    const nativeFile = path.join(nativeDir, 'native.config');
    // The curve's animation off on both sides: the emitter and attractor then stay where they start.
    execFileSync(cglab, ['shot', 'particles', '--size', '64x48', '-q', '-o', path.join(nativeDir, 'x.png'), '--frames', '1',
                         '--set', 'curve.animate=false', '--input', `config.save:${nativeFile}`], { env: { ...process.env, EGL_PLATFORM: 'surfaceless' }, stdio: 'ignore' });
    const page = await newPage(browser);
    await page.setViewport({ width: 1300, height: height + 100, deviceScaleFactor: 1 });
    await page.goto(url + `?lab=particles&size=${width}x${height}&set=curve.animate=false`);
    await loaded(page);
    await page.waitForFunction(() => document.body.dataset.lab === 'particles', { timeout: 30000 });
    await frames(page, 3);
    const { x, y } = await pagePanelItem(page, 'file:config.save');
    const canvas = await page.evaluate(() => { const r = document.getElementById('canvas').getBoundingClientRect(); return { x: r.x, y: r.y }; });
    await page.mouse.click(canvas.x + x, canvas.y + y, { delay: 120 });
    const file = await downloaded(dir);
    const same = fs.readFileSync(file, 'utf8') === fs.readFileSync(nativeFile, 'utf8');
    report('Save config as… downloads the file the window writes', same && file.endsWith('.config'),
           `${path.basename(file)}: ${same ? 'the same bytes as' : 'differs from'} the native config.save`);
    await page.close();
  } catch (e) {
    report('Save config as… as a download', false, e.message);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
    fs.rmSync(nativeDir, { recursive: true, force: true });
  }
}

// --- ?bench= beside `cglab bench` ----------------------------------------------------------------------
const benchWorkloads = [
  { workload: 'particles' },
  { workload: 'raytrace', only: 'primary-10k-spheres' },
  { workload: 'raster' },
];
const benchQuick = process.env.CGLAB_WEB_BENCH_QUICK === '1';
const loadAverage = () => fs.readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ');

// The single-threaded page is compared with native on one thread (--threads 1: every row, the
// lab's frames too), the threaded page with native on all cores, as many as the page has.
function nativeBench(b) {
  const args = ['bench', b.workload, '--json', ...(b.only ? ['--only', b.only] : []), ...(benchQuick ? ['--quick'] : []),
                ...(mode.expect.mode === 'threads' ? [] : ['--threads', '1'])];
  const out = execFileSync(cglab, args, { encoding: 'utf8', maxBuffer: 1 << 26, env: { ...process.env, EGL_PLATFORM: 'surfaceless' } });
  return JSON.parse(out.slice(out.indexOf('{'))).results;
}

async function pageBench(browser, url, b) {
  const q = new URLSearchParams({ bench: b.workload, json: '1' });
  if (b.only) q.set('only', b.only);
  if (benchQuick) q.set('quick', '1');
  const page = await newPage(browser);
  await page.setViewport({ width: 1300, height: 800, deviceScaleFactor: 1 });
  await page.goto(url + '?' + q.toString());
  await loaded(page, 3600000);
  const lines = await page.evaluate(() => Module.output.slice());
  await page.close();
  const json = lines.find((l) => l.startsWith('{'));
  if (!json) throw new Error('the page printed no JSON: ' + lines.join(' | '));
  return JSON.parse(json).results;
}

async function benchSuite(browser, url) {
  const recorded = { mode: mode.name, quick: benchQuick, workloads: [] };
  for (const b of benchWorkloads) {
    const name = `bench ${b.workload}${b.only ? ' --only ' + b.only : ''}: the page prints cglab bench's rows`;
    try {
      const loadBefore = loadAverage();
      const nativeStarted = Date.now();
      const native = nativeBench(b);
      const nativeSeconds = (Date.now() - nativeStarted) / 1000;
      const pageStarted = Date.now();
      const web = await pageBench(browser, url, b);
      const pageSeconds = (Date.now() - pageStarted) / 1000;
      const loadAfter = loadAverage();
      const rows = [];
      const seen = new Map();  // a name and thread count printed twice (1 and "all" threads, all being 1) pairs in order
      for (const r of web) {
        const key = `${r.name}/${r.threads}`;
        const k = seen.get(key) || 0;
        seen.set(key, k + 1);
        const n = native.filter((x) => x.name === r.name && x.threads === r.threads)[k];
        if (!n) { rows.push({ ...r, native: null }); continue; }
        // Speed of the page relative to native: for times (ms) the inverse ratio.
        const speed = r.unit === 'bytes' ? null : r.unit === 'ms' ? n.value / r.value : r.value / n.value;
        rows.push({ name: r.name, threads: r.threads, unit: r.unit, page: r.value, native: n.value, speed });
      }
      const unmatched = rows.filter((r) => r.native === null).map((r) => r.name);
      const expectedThreads = mode.expect.mode === 'threads' ? null : 1;
      const wrongThreads = web.filter((r) => expectedThreads !== null && r.threads !== expectedThreads);
      report(name, web.length > 0 && unmatched.length === 0 && wrongThreads.length === 0,
             `${web.length} rows, native ${nativeSeconds.toFixed(0)} s then page ${pageSeconds.toFixed(0)} s, load ${loadBefore} → ${loadAfter}` +
             `${unmatched.length ? '; no native row for ' + unmatched.join(', ') : ''}`);
      for (const r of rows.filter((x) => x.native !== null))
        console.log(`    ${r.name} threads ${r.threads}: page ${r.page.toPrecision(4)} ${r.unit}, native ${r.native.toPrecision(4)} ${r.unit}` +
                    (r.speed === null ? '' : `, page/native speed ${r.speed.toFixed(2)}`));
      recorded.workloads.push({ workload: b.workload, only: b.only || null, loadBefore, loadAfter, rows });
    } catch (e) {
      report(name, false, e.message);
    }
  }
  fs.writeFileSync(path.join(outDir, `bench-${mode.name}.json`), JSON.stringify(recorded, null, 1) + '\n');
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
      protocolTimeout: 3600000,  // a page's benchmark holds its main thread for minutes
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
