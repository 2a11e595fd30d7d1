// Headless-Chromium tests of the browser build. For each lab the page's
// `&shot=1` screenshot is compared with the native `cglab shot` of the same lab, size, frames and
// inputs (mean absolute difference over R, G, B and the share of pixels whose channels all lie
// within 24 levels); then keys and panel clicks are sent to the interactive page and must arrive as
// Controls events. Prints one line per test and "N passed, N failed"; exit status 1 on a failure.
//   node tests/web/web_test.mjs   (tests/web/run.sh installs puppeteer-core and calls this)
// Environment: CGLAB_BINARY (native cglab, default build/bin/cglab), CGLAB_WEB_DIR (build-web),
// CHROMIUM (default /usr/bin/chromium), CGLAB_WEB_OUT (where PNGs of each comparison go).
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
function report(name, ok, detail) {
  if (ok) passed++; else failed++;
  console.log(`${ok ? 'PASS' : 'FAIL'} ${name}${detail ? ': ' + detail : ''}`);
}

function startServer() {
  return new Promise((resolve, reject) => {
    const port = 18000 + Math.floor(Math.random() * 2000);
    const server = spawn('python3', [path.join(root, 'scripts', 'serve-web.py'), '--port', String(port), '--dir', webDir], { stdio: ['ignore', 'pipe', 'inherit'] });
    server.stdout.on('data', (d) => { if (String(d).includes('serving')) resolve({ server, url: `http://127.0.0.1:${port}/` }); });
    server.on('exit', (code) => reject(new Error(`serve-web.py exited with ${code}`)));
  });
}

function nativeShot(s, file) {
  const args = ['shot', s.lab, '--size', `${size.width}x${size.height}`, '--frames', String(s.frames || 5), '-o', file];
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
  await page.waitForFunction(() => document.body.dataset.done, { timeout });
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

async function openInteractive(browser, url, lab) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1300, height: 800, deviceScaleFactor: 1 });
  await page.goto(url + `?lab=${lab}&size=1280x720`);
  await loaded(page);
  await page.waitForFunction((l) => document.body.dataset.lab === l, { timeout: 30000 }, lab);
  await page.focus('#canvas');
  return page;
}

async function events(page) { return page.evaluate(() => Module.events.slice()); }
async function frames(page, n) { for (let i = 0; i < n; ++i) await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r()))); }

async function main() {
  const { server, url } = await startServer();
  const browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--force-color-profile=srgb'],
  });
  try {
    for (const s of shots) {
      const name = `shot ${s.lab}${s.set ? ' set=' + s.set.join(',') : ''}${s.input ? ' input="' + s.input + '"' : ''}${s.frames ? ' frames=' + s.frames : ''}`;
      const stem = path.join(outDir, name.replace(/[^a-z0-9]+/gi, '-'));
      try {
        nativeShot(s, stem + '-native.png');
        const page = await browser.newPage();
        await page.setViewport({ ...size, deviceScaleFactor: 1 });
        const started = Date.now();
        await page.goto(url + pageQuery(s));
        await loaded(page);
        const seconds = (Date.now() - started) / 1000;
        const threads = await page.evaluate(() => document.body.dataset.threads);
        const web = await page.screenshot({ clip: { x: 0, y: 0, ...size }, type: 'png' });
        fs.writeFileSync(stem + '-web.png', web);
        const result = await compare(page, web, fs.readFileSync(stem + '-native.png'));
        await page.close();
        if (result.error) { report(name, false, result.error); continue; }
        const limit = s.lab === 'particles' ? 14 : 8;
        const ok = result.mean <= limit && result.within24 >= 0.9;
        report(name, ok, `mean difference ${result.mean.toFixed(2)} (<= ${limit}), ${(100 * result.within24).toFixed(1)} % within 24 (>= 90 %), page ${seconds.toFixed(1)} s, threads ${threads}`);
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
        const page = await browser.newPage();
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
  } finally {
    await browser.close();
    server.kill();
  }
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main().catch((e) => { console.error(e); console.log(`${passed} passed, ${failed + 1} failed`); process.exit(1); });
