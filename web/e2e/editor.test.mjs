// End-to-end test of the editor: the real `polyaffine serve` binary, Debian's Chromium driven
// by playwright-core. Loads the page, picks two handles, drags one with the gizmo, checks the
// mesh moved and stays planar (< 1e-6 % on the default planar gridshell), moves the
// interpolation slider and the shape-space pad, recentres, uploads a broken file and sees the
// error, and saves screenshots to e2e/out/.
//
//   POLYAFFINE_BIN=../target/debug/polyaffine node --test e2e/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import path from 'node:path';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const bin = process.env.POLYAFFINE_BIN || path.join(here, '../../target/debug/polyaffine');
const browserPath = process.env.CHROMIUM || '/usr/bin/chromium';
const out = path.join(here, 'out');
mkdirSync(out, { recursive: true });

function startServer() {
  return new Promise((resolve, reject) => {
    const proc = spawn(bin, ['serve', '--port', '0'], { stdio: ['ignore', 'inherit', 'pipe'] });
    let text = '';
    // The URL is a human line: on stderr, like every command's.
    proc.stderr.on('data', (d) => {
      text += d;
      const m = text.match(/http:\/\/127\.0\.0\.1:\d+\//);
      if (m) resolve({ proc, url: m[0] });
    });
    proc.on('exit', (code) => reject(new Error(`server exited with ${code}: ${text}`)));
    setTimeout(() => reject(new Error('server did not print its URL')), 30000);
  });
}

test('editor: handle drag, planarity, interpolation, shape space, broken upload', { timeout: 180000 }, async () => {
  const { proc, url } = await startServer();
  const browser = await chromium.launch({
    executablePath: browserPath,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(String(e)));
    await page.goto(url);
    await page.waitForFunction(() => window.editor && window.editor.ready && window.editor.positions);
    const rest = await page.evaluate(() => Array.from(window.editor.positions));
    assert.equal(rest.length, 3 * 17 * 17);

    // Handles: a corner vertex (held), then a new group at the centre vertex (dragged).
    const CORNER = 0, CENTRE = 8 * 17 + 8;
    // Click a vertex (a hair inside the mesh, towards the centre vertex, so that a corner
    // click lands on its face); the page picks the nearest vertex of the face hit.
    const pick = async (v) => {
      const [p, c] = await page.evaluate((v) => [window.editor.vertexScreen(v), window.editor.vertexScreen(8 * 17 + 8)], v);
      await page.mouse.click(p.x + 0.03 * (c.x - p.x), p.y + 0.03 * (c.y - p.y));
    };
    await pick(CORNER);
    await page.waitForFunction(() => window.editor.groups.length === 1 && window.editor.groups[0].length === 1);
    await page.click('#new-group');
    await pick(CENTRE);
    await page.waitForFunction(() => window.editor.groups.length === 2 && window.editor.groups[1].length === 1);
    const groups = await page.evaluate(() => window.editor.groups);
    assert.deepEqual(groups, [[CORNER], [CENTRE]], 'picking selects the clicked vertices');

    // Drag the gizmo's centre (free move in the view plane).
    const before = await page.evaluate(() => window.editor.updates);
    const g = await page.evaluate(() => window.editor.gizmoScreen());
    await page.mouse.move(g.x, g.y);
    await page.mouse.down();
    for (let k = 1; k <= 15; k++) await page.mouse.move(g.x + 3 * k, g.y - 5 * k);
    await page.mouse.up();
    await page.waitForFunction((n) => {
      const e = window.editor;
      return e.updates > n && e.stats.source === 'deform' && e.stats.converged;
    }, before, { timeout: 30000 });
    const dragged = await page.evaluate(() => Array.from(window.editor.positions));
    const moved = Math.hypot(...[0, 1, 2].map((c) => dragged[3 * CENTRE + c] - rest[3 * CENTRE + c]));
    assert.ok(moved > 0.05, `the centre handle moved (${moved})`);
    for (let c = 0; c < 3; c++) assert.equal(dragged[3 * CORNER + c], rest[3 * CORNER + c], 'the held corner stays');
    const shown = Number(await page.textContent('#pl-max'));
    assert.ok(Number.isFinite(shown) && shown < 1e-6, `page shows max planarity ${shown} %`);
    await page.screenshot({ path: path.join(out, 'drag.png') });

    // Interpolation slider: t = 0.5 lies between rest and the edit.
    await page.locator('#interp').fill('0.5');
    await page.waitForFunction(() => window.editor.stats.source === 'interpolate');
    const half = await page.evaluate(() => Array.from(window.editor.positions));
    const z = (p) => p[3 * CENTRE + 2];
    assert.ok(Math.abs(z(half) - (z(rest) + z(dragged)) / 2) < 0.25 * Math.abs(z(dragged) - z(rest)) + 1e-6,
      `t = 0.5 is near halfway (${z(rest)}, ${z(half)}, ${z(dragged)})`);
    await page.screenshot({ path: path.join(out, 'interpolate.png') });

    // Shape space: compute modes, move the pad, recentre.
    await page.click('#modes-compute');
    await page.waitForFunction(() => window.editor.modes.length > 0, null, { timeout: 60000 });
    const pad = await page.locator('#pad').boundingBox();
    await page.mouse.move(pad.x + pad.width / 2, pad.y + pad.height / 2);
    await page.mouse.down();
    await page.mouse.move(pad.x + pad.width * 0.8, pad.y + pad.height * 0.3, { steps: 8 });
    await page.mouse.up();
    await page.waitForFunction(() => window.editor.stats.source === 'shape_space');
    const spaced = await page.evaluate(() => Array.from(window.editor.positions));
    assert.ok(spaced.some((x, i) => Math.abs(x - half[i]) > 1e-3), 'the pad moves the mesh');
    const shapeMax = await page.evaluate(() => window.editor.stats.planarity.max);
    assert.ok(shapeMax < 1e-6, `shape-space point planar (${shapeMax} %)`);
    const modesBefore = await page.evaluate(() => window.editor.modesReceived);
    await page.click('#recentre');
    await page.waitForFunction((n) => window.editor.modesReceived > n, modesBefore, { timeout: 60000 });
    await page.screenshot({ path: path.join(out, 'shape-space.png') });

    // A broken upload: the error shows in the page; the session goes on.
    await page.setInputFiles('#file-input', {
      name: 'broken.obj', mimeType: 'text/plain', buffer: Buffer.from('v 0 0 0\nv 1 0 0\nf 1 2 7\n'),
    });
    await page.waitForSelector('#error:not([hidden])');
    const message = await page.textContent('#error-text');
    assert.match(message, /broken\.obj/);
    assert.match(message, /line 3/);
    await page.screenshot({ path: path.join(out, 'broken-upload.png') });
    const n = await page.evaluate(() => window.editor.updates);
    await page.locator('#interp').fill('1');
    await page.waitForFunction((n) => window.editor.updates > n && window.editor.stats.source === 'interpolate', n);
    assert.deepEqual(pageErrors, [], 'no script errors');
  } finally {
    await browser.close();
    proc.kill('SIGINT');
  }
});
