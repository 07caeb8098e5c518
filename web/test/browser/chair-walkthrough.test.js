// A new user's session on the bundled chair, end to end (issue 14): `clipflip serve` with
// no argument, the chair annotated with the app's own controls (groups of the same depth
// and thickness, locks, shading) to a plausible chair seen from 45° above, never a dead
// end (every change saved, solved, its scaffold shown); the depth of the front legs
// dragged in the side view while the solve and the scaffold are timed; then the top view
// traced with snapping. Screenshots for the README:
//   CLIPFLIP_SCREENSHOT_DIR=docs/screenshots bash web/run-browser-tests.sh
// With CLIPFLIP_BIN pointing at a release build the latency is held to the target
// (< 50 ms per update, median) unless the machine is busy with other work (load average
// above 1.5 per core before or after the drag: the figure then measures the other
// processes; CLIPFLIP_LATENCY_STRICT=1 holds it all the same), and written to
// web/test-results/latency-release.json.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { tmpdir, loadavg, cpus } from 'node:os';
import { join } from 'node:path';
import { launchBrowser, screenshotPath, ROOT } from './harness.js';

/** `clipflip serve` with no argument in a fresh working directory: the bundled example. */
function serveExample() {
  const cwd = mkdtempSync(join(tmpdir(), 'clipflip-walkthrough-'));
  const bin = process.env.CLIPFLIP_BIN;
  if (!bin) throw new Error('CLIPFLIP_BIN is not set: run web/run-browser-tests.sh');
  const proc = spawn(bin, ['serve', '--port', '0'], { cwd, stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  proc.stderr.on('data', (d) => (stderr += d));
  return new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error(`server did not start: ${stderr}`)), 20_000);
    proc.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/^(http:\/\/\S+)\n/m);
      if (!m) return;
      clearTimeout(timer);
      resolve({
        url: m[1],
        dir: join(cwd, 'clipflip-example'),
        stop: () => new Promise((r) => {
          if (proc.exitCode !== null) return r(proc.exitCode);
          proc.once('exit', r);
          proc.kill('SIGTERM');
        }),
      });
    });
    proc.once('exit', (code) => reject(new Error(`server exited with ${code}: ${stderr}`)));
  });
}

const median = (xs) => {
  const s = xs.slice().sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

let server;
let context;

test('a new user annotates the bundled chair and traces its top view', { timeout: 300_000 }, async (t) => {
  server = await serveExample();
  context = await launchBrowser();
  const page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(server.url);
  await page.waitForSelector('body[data-ready="true"]');
  const pipeline = await page.evaluate(() => window.clipflip.project.pipeline);
  if (!pipeline) {
    t.skip('this build has no scaffold renderer');
    return;
  }
  assert.equal(await page.locator('#file-select').inputValue(), 'chair.svg', 'serve opens the bundled chair');
  const settled = () => page.waitForFunction(() => window.clipflip.annotationQueue.idle() && window.clipflip.buildQueue.idle() && window.clipflip.layout !== null, null, { timeout: 30_000 });
  await settled();
  const saved = () => JSON.parse(readFileSync(join(server.dir, 'chair.annotations.json'), 'utf8'));
  const part = (id) => page.locator(`#reference path.part[data-id="${id}"]`);

  /** Selects parts in the reference (click, Shift+click). */
  const select = async (ids) => {
    await page.locator('#reference').click({ position: { x: 3, y: 3 } });
    await part(ids[0]).click();
    for (const id of ids.slice(1)) await part(id).click({ modifiers: ['Shift'] });
    assert.equal(await page.locator('#inspector-title').textContent(), ids.length === 1 ? ids[0] : `${ids.length} parts`);
    // Redraws queued by the last build land on the next frames: let them, so that a value
    // typed next is not typed into an inspector about to be replaced.
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  };
  /** Does something that changes the annotations; no dead end: saved, solved, no fault shown. */
  const change = async (what, fn) => {
    const put = page.waitForResponse((r) => r.url().includes('/api/annotations') && r.request().method() === 'PUT');
    const build = page.waitForResponse((r) => r.url().includes('/api/build'));
    await fn();
    const r = await put;
    assert.equal(r.status(), 200, `${what}: ${await r.text()}`);
    assert.equal((await build).status(), 200, `${what}: solved`);
    await settled();
    assert.equal(await page.locator('.fault-label').count(), 0, `${what}: no part at fault`);
    assert.equal((await page.locator('#errors').textContent()).trim(), '', `${what}: no error`);
    assert.equal(await page.locator('#side-note').isHidden(), true, `${what}: the side view shows the layout`);
  };
  const lock = async (id, field, value) => {
    await select([id]);
    await change(`${id} ${field} ${value}`, async () => {
      await page.locator(`#inspector input[data-lock="${field}"]`).fill(String(value));
      await page.locator(`#inspector input[data-lock="${field}"]`).press('Tab');
    });
  };

  const back = ['path3/1', 'path3/2', 'path1', 'path2/0', 'path2/1', 'path2/2', 'path0/0', 'path0/1'];
  const frontLegs = ['path2/3', 'path3/0'];
  const legs = ['path0/0', 'path0/1', 'path2/3', 'path3/0'];
  const posts = ['path3/1', 'path3/2'];
  const strips = ['path4/0', 'path4/1', 'path6/0', 'path6/1', 'path6/2', 'path6/3', 'path6/4'];

  await t.test('annotate: groups, locks and shading with the inspector', async () => {
    // The back (posts, rail, spindles, back legs) is one plane; so are the front legs.
    await select(back);
    await change('same depth: the back', () => page.locator('#same-depth').click());
    await select(frontLegs);
    await change('same depth: the front legs', () => page.locator('#same-depth').click());
    // Four legs of one thickness; the two posts of another.
    await select(legs);
    await change('same thickness: legs', () => page.locator('#same-thickness').click());
    await select(posts);
    await change('same thickness: posts', () => page.locator('#same-thickness').click());
    // The back 9 units behind the middle, the front legs 9 in front; posts 4 thick, legs 3.5.
    await lock('path3/1', 'depth', -9);
    await lock('path3/1', 'thickness', 4);
    await lock('path2/3', 'depth', 9);
    await lock('path2/3', 'thickness', 3.5);
    // The dark ends of the rail and the shadow strips are shading, not solid parts.
    await select(strips);
    await change('shading', () => page.locator('#inspector button[data-role="shading"]').click());
    const a = saved();
    assert.deepEqual(a.same_depth, [back, frontLegs]);
    assert.equal(a.parts['path3/1'].depth, -9);
    assert.equal(a.parts['path6/0'].role, 'shading');
  });

  await t.test('the layout is a chair: the back behind, the front legs in front, the seat between them', async () => {
    const inst = await page.evaluate(() => Object.fromEntries(window.clipflip.layout.instances.map((i) => [i.id, i])));
    for (const id of back) assert.ok(Math.abs(inst[id].z + 9) < 1e-6, `${id} at the back: ${inst[id].z}`);
    for (const id of frontLegs) assert.ok(Math.abs(inst[id].z - 9) < 1e-6, `${id} at the front: ${inst[id].z}`);
    const seat = inst.path5;
    assert.ok(seat.z - seat.d / 2 <= -9 + 2 && seat.z + seat.d / 2 >= 9 - 2, `the seat spans the chair: ${seat.z} ± ${seat.d / 2}`);
    for (const id of strips) assert.equal(inst[id], undefined, `${id} is shading`);
    // From 45° above every part of the chair but the hidden strips is drawn.
    await page.locator('#views button[data-view="upper45"]').click();
    await page.waitForFunction(() => window.clipflip.canvas.shownGeometry && window.clipflip.canvas.shownUrl?.includes('view=upper45'), null, { timeout: 20_000 });
    const shown = await page.evaluate(() => window.clipflip.canvas.shownGeometry.instances);
    for (const id of [...posts, 'path1', 'path5', 'path2/3', 'path3/0']) assert.ok(shown.includes(id), `${id} seen from 45° above (${shown.join(' ')})`);
    await page.waitForTimeout(400);
    await page.screenshot({ path: screenshotPath('walkthrough-upper45.png') });
  });

  await t.test('a depth drag in the side view re-solves live; the latency of each update', async () => {
    // Resource timings of the page: each update is a build and the scaffold after it.
    const loadBefore = loadavg()[0] / Math.max(1, cpus().length);
    await page.evaluate(() => performance.clearResourceTimings());
    await page.evaluate(() => performance.setResourceTimingBufferSize(2000));
    const inst = await page.evaluate(() => window.clipflip.layout.instances.find((i) => i.id === 'path2/3'));
    const toScreen = (x, y) => page.evaluate(([x, y]) => {
      const m = document.getElementById('sideview').getScreenCTM();
      return [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f];
    }, [x, y]);
    const a = await toScreen(-inst.z, 33);
    await page.mouse.move(a[0], a[1]);
    await page.mouse.down();
    const n = 30;
    for (let i = 1; i <= n; i++) {
      // Two units towards the back over the drag, a move every 40 ms (a slow hand).
      const b = await toScreen(-inst.z + (2 * i) / n, 33);
      await page.mouse.move(b[0], b[1]);
      await page.waitForTimeout(40);
    }
    await page.mouse.up();
    await settled();
    await page.waitForTimeout(300);
    const z = saved().parts['path2/3'].depth;
    assert.ok(z < 9 - 1.5 && z > 9 - 2.5, `dragged to ${z}`);
    const layoutZ = await page.evaluate(() => window.clipflip.layout.instances.find((i) => i.id === 'path3/0').z);
    assert.ok(Math.abs(layoutZ - z) < 1e-6, 'the other front leg follows (same depth)');
    const timings = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => ({ name: e.name, start: e.startTime, end: e.responseEnd })));
    const builds = timings.filter((e) => e.name.includes('/api/build'));
    const renders = timings.filter((e) => e.name.includes('/api/render'));
    const puts = timings.filter((e) => e.name.includes('/api/annotations'));
    const updates = [];
    for (const b of builds) {
      const r = renders.find((x) => x.start >= b.end - 1);
      if (!r) continue;
      // The annotations sent just before this build (the change it solves).
      const p = puts.filter((x) => x.end <= b.start + 1).at(-1);
      updates.push({ solveScaffold: r.end - b.start, withSave: p ? r.end - p.start : null, build: b.end - b.start, gap: r.start - b.end, render: r.end - r.start });
    }
    assert.ok(updates.length >= 5, `${updates.length} updates during the drag`);
    const m = median(updates.map((u) => u.solveScaffold));
    const full = median(updates.filter((u) => u.withSave !== null).map((u) => u.withSave));
    const release = /[/\\]release[/\\]/.test(process.env.CLIPFLIP_BIN ?? '');
    const load = Math.max(loadBefore, loadavg()[0] / Math.max(1, cpus().length));
    const part = (k) => Math.round(median(updates.map((u) => u[k])) * 10) / 10;
    const report = {
      binary: process.env.CLIPFLIP_BIN, release, load_per_core: Math.round(load * 100) / 100, updates: updates.length,
      median_solve_scaffold_ms: Math.round(m * 10) / 10, median_save_solve_scaffold_ms: Math.round(full * 10) / 10,
      median_build_ms: part('build'), median_gap_ms: part('gap'), median_render_ms: part('render'),
    };
    t.diagnostic(JSON.stringify(report));
    const out = join(ROOT, 'web/test-results');
    mkdirSync(out, { recursive: true });
    writeFileSync(join(out, `latency${release ? '-release' : ''}.json`), `${JSON.stringify({ ...report, all: updates }, null, 1)}\n`);
    const strict = process.env.CLIPFLIP_LATENCY_STRICT === '1';
    if (release && (load <= 1.5 || strict)) assert.ok(m < 50, `median solve + scaffold ${m} ms per update (target < 50 ms; load ${load.toFixed(2)} per core)`);
    else if (release) t.diagnostic(`latency target not held: the machine is busy (load ${load.toFixed(2)} per core; CLIPFLIP_LATENCY_STRICT=1 holds it)`);
    // Back to the front legs at 9: one undo step for the whole drag.
    const put = page.waitForResponse((r) => r.url().includes('/api/annotations') && r.request().method() === 'PUT');
    await page.locator('#canvas').focus();
    await page.keyboard.press('Control+z');
    await put;
    await settled();
    assert.equal(saved().parts['path2/3'].depth, 9);
  });

  await t.test('trace the top view: rectangles snapped onto the scaffold’s corners', async () => {
    await page.locator('#views button[data-view="top"]').click();
    await page.waitForFunction(() => window.clipflip.canvas.shownGeometry && window.clipflip.canvas.shownUrl?.includes('view=top') && window.clipflip.editor.scaffoldLines.length > 0, null, { timeout: 20_000 });
    const docToScreen = (x, y) => page.evaluate(([x, y]) => {
      const m = document.getElementById('canvas').getScreenCTM();
      return [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f];
    }, [x, y]);
    /** The extreme corners of an instance's outline in the top view (document units). */
    const corners = (ids) => page.evaluate((ids) => {
      const pts = window.clipflip.editor.scaffoldLines.filter((l) => ids.includes(l.instance)).flatMap((l) => l.points);
      const by = (f) => pts.reduce((a, b) => (f(b) < f(a) ? b : a));
      return { tl: by((p) => p[0] + p[1]), br: by((p) => -(p[0] + p[1])) };
    }, ids);
    const isVertex = (p) => page.evaluate((p) => window.clipflip.editor.scaffoldLines.some((l) => l.points.some((q) => q[0] === p[0] && q[1] === p[1])), p);
    const trace = async (ids, fill) => {
      const { tl, br } = await corners(ids);
      // Escape: the last rectangle is done with, the colour is for the next one.
      await page.locator('#canvas').focus();
      await page.keyboard.press('Escape');
      await page.locator(`#fill-swatches button[data-color="${fill}"]`).click();
      await page.locator('#tools button[data-tool="rect"]').click();
      const a = await docToScreen(tl[0] + 4, tl[1] + 3);
      const b = await docToScreen(br[0] - 4, br[1] - 3);
      await page.mouse.move(a[0], a[1]);
      await page.waitForSelector('#canvas .snap-marker');
      await page.mouse.down();
      const hitA = await page.evaluate(() => window.clipflip.editor.snapHit);
      for (let i = 1; i <= 10; i++) await page.mouse.move(a[0] + ((b[0] - a[0]) * i) / 10, a[1] + ((b[1] - a[1]) * i) / 10);
      await page.waitForSelector('#canvas .snap-marker');
      const hitB = await page.evaluate(() => window.clipflip.editor.snapHit);
      if (ids.includes('path5')) await page.screenshot({ path: screenshotPath('walkthrough-top-trace.png') });
      await page.mouse.up();
      const r = await page.evaluate(() => window.clipflip.editor.shapes().at(-1));
      assert.equal(r.kind, 'rect');
      // Both corners on the scaffold's corners (a vertex, or the midpoint of a short edge there).
      for (const [hit, p] of [[hitA, [r.x, r.y]], [hitB, [r.x + r.w, r.y + r.h]]]) {
        assert.ok(hit && hit.source === 'scaffold' && ['vertex', 'midpoint'].includes(hit.kind), `${ids}: snapped to ${JSON.stringify(hit)}`);
        assert.deepEqual(p, hit.point, `${ids}: the corner is where it snapped`);
      }
      assert.ok(await isVertex(hitA.point) || hitA.kind === 'midpoint');
      assert.ok(Math.hypot(r.x - tl[0], r.y - tl[1]) < 5.5 && Math.hypot(r.x + r.w - br[0], r.y + r.h - br[1]) < 5.5, `${ids}: the corners traced`);
      return r;
    };
    const seat = await trace(['path5'], '#d99e82');
    const backRect = await trace(['path1', ...posts], '#c1694f');
    assert.ok(backRect.y < seat.y + seat.h / 2, 'the back is at the top of the top view');
    // The drawing in the clipart's units, with the clipart's palette.
    const download = page.waitForEvent('download');
    await page.locator('#export').click();
    const svg = readFileSync(await (await download).path(), 'utf8');
    assert.match(svg, /viewBox="0 0 36 36"/);
    assert.equal((svg.match(/<rect /g) || []).length, 2);
    assert.match(svg, /fill="#d99e82"/);
    assert.match(svg, /fill="#c1694f"/);
    await page.locator('#tools button[data-tool="select"]').click();
  });

  await t.test('no errors in the page', () => {
    assert.deepEqual(errors, []);
  });
});

test.after(async () => {
  await context?.close();
  await server?.stop();
});
