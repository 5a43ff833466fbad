// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// The live viewer in a real browser (docs/watch_it.md): starts enliven_viewer paused on one
// built-in NPC, opens the page in headless Chromium, steps frames through the viewer's API
// and compares screenshots region by region:
//   eyes open vs mid-blink: the eye region changes, the rest of the face does not;
//   a target to the NPC's left: the head turns toward it on screen;
//   joy vs neutral: the mouth region changes;
// and no console error on the page. With --stills DIR it writes the face under each of the
// eight expressions docs/watch_it.md shows. Exit 77 (ctest skip) only when Chromium cannot
// be started.
//
//   node browser_test.mjs --viewer <enliven_viewer> --scenario face_closeup.json
//     --modules <build>/tools [--chromium /usr/bin/chromium] [--out DIR] [--stills DIR]
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';

const args = Object.fromEntries(process.argv.slice(2).reduce((pairs, a, i, all) => {
  if (a.startsWith('--')) pairs.push([a.slice(2), all[i + 1]]);
  return pairs;
}, []));
for (const key of ['viewer', 'scenario', 'modules']) {
  if (!args[key]) { console.error(`browser_test: --${key} is required`); process.exit(2); }
}
const require = createRequire(path.join(path.resolve(args.modules), 'node_modules', 'x.js'));
const { chromium } = require('playwright-core');
const { PNG } = require('pngjs');
const out = args.out || null;
if (out) fs.mkdirSync(out, { recursive: true });

let failures = 0;
let passes = 0;
function check(ok, what) {
  console.log(`${ok ? 'PASS' : 'FAIL'} ${what}`);
  if (ok) ++passes; else ++failures;
}

// The viewer, paused: frames advance only when this script steps them.
const viewer = spawn(args.viewer, [args.scenario, '--paused', '--port', '0',
  '--modules-dir', path.join(args.modules, 'node_modules')], { stdio: ['ignore', 'pipe', 'inherit'] });
// However this script ends (a failure, the watchdog, ctest's timeout), the viewer goes too.
process.on('exit', () => { viewer.kill(); });
process.on('SIGTERM', () => process.exit(1));
const url = await new Promise((resolve, reject) => {
  let text = '';
  const timer = setTimeout(() => reject(new Error('the viewer printed no URL in 30 s')), 30000);
  viewer.stdout.on('data', (d) => {
    text += d;
    const m = text.match(/open (http:\/\/\S+)/);
    if (m) { clearTimeout(timer); resolve(m[1]); }
  });
  viewer.on('exit', (code) => reject(new Error(`the viewer exited with ${code}`)));
});
console.log(`viewer at ${url}`);

async function api(route, body) {
  const response = await fetch(url + route.slice(1), body === undefined ? undefined : {
    method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) });
  const json = await response.json();
  if (!response.ok) throw new Error(`${route}: ${json.error}`);
  return json;
}

let browser;
try {
  const executablePath = args.chromium || 'chromium';
  // SwiftShader renders WebGL on the CPU: no GPU or display needed. --no-sandbox: CI runs
  // as root, where Chromium's sandbox refuses to start.
  browser = await chromium.launch({
    executablePath, headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
  });
} catch (e) {
  console.log(`browser_test: SKIP: Chromium cannot be started (${e.message.split('\n')[0]})`);
  viewer.kill();
  process.exit(77);
}

const id = 'npc';
const width = 640, height = 480;
const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
const consoleErrors = [];
page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
page.on('pageerror', (e) => consoleErrors.push(String(e)));

async function shot(name) {
  await page.evaluate(() => window.enliven.sync());
  const buffer = await page.screenshot({ type: 'png' });
  if (out) fs.writeFileSync(path.join(out, `${name}.png`), buffer);
  return PNG.sync.read(buffer);
}
async function step(frames) { return api('/api/step', { frames }); }

// Mean absolute difference per channel (0..255) of two screenshots inside `inside(x, y)`.
function meanDiff(a, b, inside) {
  let sum = 0, n = 0;
  for (let y = 0; y < height; ++y) {
    for (let x = 0; x < width; ++x) {
      if (!inside(x, y)) continue;
      const i = (y * width + x) * 4;
      sum += Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]);
      n += 3;
    }
  }
  return n ? sum / n : 0;
}
const box = (cx, cy, hw, hh) => (x, y) => Math.abs(x - cx) <= hw && Math.abs(y - cy) <= hh;

let timedOut = false;
const watchdog = setTimeout(() => { timedOut = true; console.log('FAIL the test took more than 120 s'); process.exit(1); }, 120000);
try {
  await page.goto(`${url}?test=1&focus=${id}`);
  await page.waitForFunction(() => window.enlivenReady === true, null, { timeout: 60000 });
  // Still: no spontaneous blinks, saccades, idle noise or breathing, so that only what the
  // test asks for moves between two screenshots. 2 s to settle.
  await api('/api/control', { id, still: true });
  await step(120);
  await page.evaluate(() => window.enliven.sync());

  // Regions from where the eyes are on screen, in units of the distance between them.
  const p = await page.evaluate((who) => window.enliven.probe(who), id);
  check(p.leftEye && p.rightEye && p.head && p.nose, 'the page finds the head and both eyes of the NPC');
  const iod = Math.hypot(p.leftEye[0] - p.rightEye[0], p.leftEye[1] - p.rightEye[1]);
  const mid = [(p.leftEye[0] + p.rightEye[0]) / 2, (p.leftEye[1] + p.rightEye[1]) / 2];
  check(iod > 40, `the face fills the view (eyes ${iod.toFixed(0)} px apart)`);
  const eyeBox = (e) => box(e[0], e[1], 0.4 * iod, 0.3 * iod);
  const inEyes = (x, y) => eyeBox(p.leftEye)(x, y) || eyeBox(p.rightEye)(x, y);
  // The rest of the face: around the eyes, with a margin past the eye boxes.
  const face = box(mid[0], mid[1] + 0.4 * iod, 1.3 * iod, 1.4 * iod);
  const nearEyes = (x, y) => box(p.leftEye[0], p.leftEye[1], 0.6 * iod, 0.5 * iod)(x, y) ||
                             box(p.rightEye[0], p.rightEye[1], 0.6 * iod, 0.5 * iod)(x, y);
  const restOfFace = (x, y) => face(x, y) && !nearEyes(x, y);
  const mouth = box(mid[0], mid[1] + 1.05 * iod, 0.6 * iod, 0.35 * iod);

  // Eyes open vs mid-blink.
  const open = await shot('eyes_open');
  await api('/api/control', { id, blink: true });
  let closure = 0;
  for (let f = 0; f < 30 && closure < 0.8; ++f) closure = Math.min(...(await step(1)).characters[0].blink);
  check(closure >= 0.8, `a requested blink closes the lids (closure ${closure.toFixed(2)})`);
  const blink = await shot('mid_blink');
  const eyeDiff = meanDiff(open, blink, inEyes), restDiff = meanDiff(open, blink, restOfFace);
  console.log(`blink: eye region differs by ${eyeDiff.toFixed(3)}, the rest of the face by ${restDiff.toFixed(3)} (mean |delta| of 255)`);
  check(eyeDiff > 4, 'open vs mid-blink: the eye region differs (> 4 of 255)');
  check(restDiff < 0.5 && restDiff * 10 < eyeDiff, 'open vs mid-blink: the rest of the face does not (< 0.5 and < a tenth of the eyes)');

  // Joy vs neutral, around the mouth.
  await step(60);  // the blink is over
  const neutral = await shot('neutral');
  await api('/api/control', { id, emotions: { joy: 1 } });
  await step(180);
  const joy = await shot('joy');
  const mouthDiff = meanDiff(neutral, joy, mouth);
  console.log(`joy: mouth region differs by ${mouthDiff.toFixed(3)}`);
  check(mouthDiff > 3, 'joy vs neutral: the mouth region differs (> 3 of 255)');
  await api('/api/control', { id, emotions: { joy: 0 } });
  await step(240);

  // A target 1 m in front and 1 m to the NPC's left, at eye height: the head turns left.
  const before = await page.evaluate((who) => window.enliven.probe(who), id);
  const eyesWorld = await page.evaluate((who) => window.enliven.worldPoints(who), id);
  const target = [eyesWorld.head[0] + eyesWorld.left[0] + eyesWorld.forward[0], eyesWorld.head[1],
                  eyesWorld.head[2] + eyesWorld.left[2] + eyesWorld.forward[2]];
  const beforeShot = await shot('target_ahead');
  await api('/api/control', { id, target });
  const turned = await step(120);
  const afterShot = await shot('target_left');
  const after = await page.evaluate((who) => window.enliven.probe(who), id);
  // The NPC's left as a screen direction, from the page's own projection.
  const leftOnScreen = eyesWorld.leftScreen;
  const noseMove = [after.nose[0] - before.nose[0] - (after.head[0] - before.head[0]),
                    after.nose[1] - before.nose[1] - (after.head[1] - before.head[1])];
  const towards = (noseMove[0] * leftOnScreen[0] + noseMove[1] * leftOnScreen[1]) / Math.hypot(...leftOnScreen);
  console.log(`target left: head yaw ${turned.characters[0].head_yaw_deg.toFixed(1)} deg; the face's front moved ${towards.toFixed(1)} px toward the NPC's left relative to the head; the face differs by ${meanDiff(beforeShot, afterShot, face).toFixed(3)}`);
  check(towards > 5, 'after the target moves to the NPC\'s left, the head turns toward it on screen (> 5 px)');
  check(meanDiff(beforeShot, afterShot, face) > 1, 'and the face looks different');
  await api('/api/control', { id, target: null });

  // The eight stills of docs/watch_it.md (issue 13 item 4).
  if (args.stills) {
    fs.mkdirSync(args.stills, { recursive: true });
    const crop = (png) => {
      const s = Math.round(1.5 * iod);
      const x0 = Math.max(0, Math.round(mid[0] - s)), y0 = Math.max(0, Math.round(mid[1] - 0.9 * s));
      const w = Math.min(2 * s, width - x0), h = Math.min(Math.round(2.2 * s), height - y0);
      const c = new PNG({ width: w, height: h });
      PNG.bitblt(png, c, x0, y0, w, h, 0, 0);
      return c;
    };
    const crops = [];
    const keep = (name, png) => {
      const c = crop(png);
      crops.push(c);
      fs.writeFileSync(path.join(args.stills, `${name}.png`), PNG.sync.write(c));
    };
    const looks = [['joy', { emotions: { joy: 1 } }], ['anger', { emotions: { anger: 1 } }],
                   ['sadness', { emotions: { sadness: 1 } }], ['fear', { emotions: { fear: 1 } }],
                   ['surprise', { emotions: { surprise: 1 } }], ['disgust', { emotions: { disgust: 1 } }],
                   ['pain', { pain: 1 }], ['exhaustion', { fatigue: 1 }]];
    // Emotions rise in 0.2 s and pain in 0.1 s; fatigue builds over about a minute
    // (ENL_AFFECT_DESC_DEFAULT): 3 minutes bring it to 95 %.
    const settle = { exhaustion: 3 * 60 * 60 };
    const none = { emotions: { joy: 0, anger: 0, sadness: 0, fear: 0, surprise: 0, disgust: 0 }, pain: 0, fatigue: 0 };
    await step(240);
    const base = await shot('still_neutral');
    keep('neutral', base);
    const shots = {};
    for (const [name, body] of looks) {
      await api('/api/control', { id, ...none });
      await step(240);
      await api('/api/control', { id, ...body });
      await step(settle[name] || 240);
      const png = await shot(`still_${name}`);
      keep(name, png);
      shots[name] = png;
      const d = meanDiff(base, png, face);
      console.log(`still ${name}: differs from neutral by ${d.toFixed(2)} over the face, ${meanDiff(base, png, mouth).toFixed(2)} at the mouth`);
      // Each face must show, not hint: on the first built-in face joy measured 1.0 here,
      // disgust 1.4 and exhaustion 0.4, and none of the three read.
      check(d > 1.5, `the ${name} still differs from neutral over the face (> 1.5 of 255)`);
    }
    // ...and no two read alike.
    const names = Object.keys(shots);
    let closest = [Infinity, '', ''];
    for (let i = 0; i < names.length; ++i)
      for (let j = i + 1; j < names.length; ++j) {
        const d = meanDiff(shots[names[i]], shots[names[j]], face);
        if (d < closest[0]) closest = [d, names[i], names[j]];
      }
    console.log(`stills: the closest two are ${closest[1]} and ${closest[2]}, ${closest[0].toFixed(2)} apart over the face`);
    check(closest[0] > 1, 'every two of the eight stills differ over the face (> 1 of 255)');
    // All nine on one sheet, 3 x 3 in the order above (neutral first), for the docs.
    const cw = Math.min(...crops.map((c) => c.width)), ch = Math.min(...crops.map((c) => c.height));
    const sheet = new PNG({ width: 3 * cw, height: 3 * ch });
    crops.forEach((c, i) => PNG.bitblt(c, sheet, 0, 0, cw, ch, (i % 3) * cw, Math.floor(i / 3) * ch));
    fs.writeFileSync(path.join(args.stills, 'sheet.png'), PNG.sync.write(sheet));
  }

  check(consoleErrors.length === 0, `no console errors on the page${consoleErrors.length ? ': ' + consoleErrors.join(' | ') : ''}`);
} catch (e) {
  check(false, `the test ran to its end (${e.message})`);
} finally {
  clearTimeout(watchdog);
  if (!timedOut) {
    await browser.close();
    viewer.kill();
  }
}
console.log(`${passes} passed, ${failures} failed`);
process.exit(failures ? 1 : 0);
