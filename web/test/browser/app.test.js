// The app in Chromium against a real `clipflip serve`: annotate, draw with every tool,
// undo/redo, export, reload, restart the server; screenshots for the README.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { projectFolder, startServer, launchBrowser, screenshotPath } from './harness.js';

const dir = projectFolder();
let server;
let context;
let page;

/** Document point → page pixels on the canvas. */
async function toScreen(x, y) {
  return page.evaluate(([x, y]) => {
    const m = document.getElementById('canvas').getScreenCTM();
    return [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f];
  }, [x, y]);
}

async function drag(from, to, steps = 8) {
  const a = await toScreen(...from);
  const b = await toScreen(...to);
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(a[0] + ((b[0] - a[0]) * i) / steps, a[1] + ((b[1] - a[1]) * i) / steps);
  }
  await page.mouse.up();
}

const shapes = () => page.evaluate(() => window.clipflip.editor.shapes().map((s) => ({ kind: s.kind, id: s.id })));
const annotationsOnDisk = () => JSON.parse(readFileSync(join(dir, 'chair.annotations.json'), 'utf8'));
const waitForPut = (path) => page.waitForResponse((r) => r.url().includes(path) && r.request().method() === 'PUT');
// Saved, built and shown: the app's state after a change is read only once its build has
// landed (a PUT's answer comes before the build it starts).
const idle = () => page.waitForFunction(() => window.clipflip.annotationQueue.idle() && window.clipflip.buildQueue.idle(), null, { timeout: 30_000 });

async function open(url) {
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]');
}

async function waitSaved() {
  await page.waitForFunction(() => !window.clipflip.dirty && window.clipflip.saveQueue.idle(), null, { timeout: 10_000 });
}

test('the app end to end', { timeout: 180_000 }, async (t) => {
  server = await startServer(dir);
  context = await launchBrowser();
  page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await open(server.url);
  const pipeline = await page.evaluate(() => window.clipflip.project.pipeline);

  await t.test('opens with the clipart and its parts', async () => {
    const n = await page.locator('#reference path.part').count();
    assert.ok(n >= 19, `${n} parts`);
    assert.equal(await page.locator('#file-select').inputValue(), 'chair.svg');
    // The clipart's palette comes first in the swatches.
    const first = await page.locator('#fill-swatches button').first().getAttribute('data-color');
    assert.equal(first, '#c1694f');
    if (pipeline) await page.waitForFunction(() => window.clipflip.layout !== null);
    await page.screenshot({ path: screenshotPath('app.png') });
  });

  await t.test('marks a part as shading', async () => {
    const part = page.locator('#reference path.part[data-id="path6/1"]');
    await part.hover();
    assert.match(await part.getAttribute('class'), /hover/);
    await part.click();
    assert.equal(await page.locator('#inspector-title').textContent(), 'path6/1');
    const put = waitForPut('/api/annotations');
    await page.locator('#inspector button[data-role="shading"]').click();
    assert.equal((await put).status(), 200);
    assert.equal(annotationsOnDisk().parts['path6/1'].role, 'shading');
    assert.match(await part.getAttribute('class'), /shading/);
  });

  await t.test('sets copies', async () => {
    await page.locator('#reference path.part[data-id="path0/0"]').click();
    const put = waitForPut('/api/annotations');
    await page.locator('#copies').fill('2');
    await page.locator('#copies').press('Tab');
    assert.equal((await put).status(), 200);
    assert.equal(annotationsOnDisk().parts['path0/0'].copies, 2);
    await idle();
    const ids = await page.evaluate(() => window.clipflip.project.structure.instances.map((i) => i.id));
    assert.ok(ids.includes('path0/0@1'), ids.join(' '));
  });

  await t.test('shows a structure error next to the parts at fault, and undo clears it', async () => {
    const lock = async (id, value) => {
      await idle();
      await page.locator(`#reference path.part[data-id="${id}"]`).click();
      // The inspector shows the part clicked before its field is typed into (the one it
      // showed for the last selection is still there until it redraws).
      await page.waitForFunction((i) => document.getElementById('inspector-title')?.textContent === i, id);
      const put = waitForPut('/api/annotations');
      await page.locator('#inspector input[data-lock="depth"]').fill(String(value));
      await page.locator('#inspector input[data-lock="depth"]').press('Tab');
      assert.equal((await put).status(), 200);
    };
    await lock('path2/0', 1);
    await lock('path2/1', 5);
    await page.locator('#reference path.part[data-id="path2/0"]').click({ modifiers: ['Shift'] });
    const put = waitForPut('/api/annotations');
    await page.locator('#same-depth').click();
    assert.equal((await put).status(), 422);
    await page.waitForSelector('.fault-label');
    const labels = await page.locator('.fault-label').evaluateAll((ls) => ls.map((l) => l.dataset.part).sort());
    assert.deepEqual(labels, ['path2/0', 'path2/1']);
    assert.match(await page.locator('#errors').textContent(), /locked to 1 but .* locked to 5/);
    assert.deepEqual(annotationsOnDisk().same_depth, undefined, 'the invalid annotations were not saved');
    await page.screenshot({ path: screenshotPath('structure-error.png') });
    const undo = waitForPut('/api/annotations');
    await page.keyboard.press('Control+z');
    assert.equal((await undo).status(), 200);
    await page.waitForFunction(() => !document.querySelector('.fault-label'));
    assert.equal(await page.locator('#errors').textContent(), '');
    // Undo the two locks too: back to shading + copies.
    for (let i = 0; i < 2; i++) {
      const p = waitForPut('/api/annotations');
      await page.keyboard.press('Control+z');
      await p;
    }
    assert.equal(annotationsOnDisk().parts['path2/0'], undefined);
    await page.locator('#reference').click({ position: { x: 3, y: 3 } });
  });

  await t.test('switching to the top view changes the scaffold', { skip: !pipeline && 'this build has no scaffold renderer' }, async () => {
    await page.locator('#views button[data-view="front"]').click();
    await page.waitForFunction(() => document.getElementById('scaffold').complete !== false);
    const front = await page.locator('#canvas-box').screenshot();
    await page.locator('#views button[data-view="top"]').click();
    await page.waitForTimeout(500);
    const top = await page.locator('#canvas-box').screenshot();
    assert.notDeepEqual(front, top);
    const href = await page.locator('#scaffold').getAttribute('href');
    assert.match(href, /view=top/);
    await page.screenshot({ path: screenshotPath('top-view.png') });
  });

  await t.test('step-by-step mode walks the steps of the view', { skip: !pipeline && 'this build has no scaffold renderer' }, async () => {
    await page.locator('#steps').check();
    await page.waitForFunction(() => /^1 \/ \d+$/.test(document.getElementById('step-label').textContent));
    const label = await page.locator('#step-label').textContent();
    const n = Number(label.split('/')[1]);
    // The chair's parts seen from the top, hidden ones skipped (how many the guide's
    // layout hides varies; the chair has 13 parts).
    assert.ok(n >= 5 && n <= 19, `${n} steps`);
    // Steps skip what the view hides: each names the server's step that highlights it.
    const server = await page.evaluate(() => window.clipflip.stepServer);
    assert.equal(server.length, n);
    assert.match(await page.locator('#scaffold').getAttribute('href'), new RegExp(`step=${server[0]}\\b`));
    await page.locator('#step-next').click();
    assert.equal(await page.locator('#step-label').textContent(), `2 / ${n}`);
    assert.match(await page.locator('#scaffold').getAttribute('href'), new RegExp(`step=${server[1]}\\b`));
    // The step's scaffold has the red highlight.
    const svg = await page.evaluate(async () => (await fetch(document.getElementById('scaffold').getAttribute('href'))).text());
    assert.match(svg, /#e61e1e/i, 'the step is highlighted in red');
    await page.locator('#step-next').click();
    await page.locator('#step-next').click();
    await page.waitForFunction((k) => document.getElementById('scaffold').getAttribute('href').includes(`step=${k}`), server[3]);
    await page.waitForTimeout(600);
    await page.screenshot({ path: screenshotPath('steps.png') });
    await page.locator('#steps').uncheck();
  });

  await t.test('dragging a band in the side view locks its depth and re-solves', { skip: !pipeline && 'this build has no scaffold renderer' }, async () => {
    // The first band (of a part without copies) with a point no band in front of it
    // covers: which one depends on the builtin guide's layout, so it is looked up.
    const { id, x, y } = await page.evaluate(() => {
      for (const el of document.querySelectorAll('#sideview g[data-instance] rect.inst')) {
        const id = el.closest('g').dataset.instance;
        if (id.includes('@')) continue;
        const r = el.getBoundingClientRect();
        for (let j = 1; j < 20; j++) for (let i = 1; i < 20; i++) {
          const x = r.left + (r.width * i) / 20, y = r.top + (r.height * j) / 20;
          if (document.elementFromPoint(x, y) === el) return { id, x, y };
        }
      }
      return { id: null, x: null, y: null };
    });
    assert.ok(id !== null, 'some band can be grabbed');
    const before = await page.evaluate((id) => window.clipflip.layout.instances.find((i) => i.id === id).z, id);
    const solved = page.waitForResponse((r) => r.url().includes('/api/build'));
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) await page.mouse.move(x - 4 * i, y);
    await page.mouse.up();
    await solved;
    await page.waitForFunction(() => window.clipflip.annotationQueue.idle() && window.clipflip.buildQueue.idle());
    const locked = annotationsOnDisk().parts[id].depth;
    assert.ok(locked > before, `dragged to the front (left): ${before} → ${locked}`);
    const after = await page.evaluate((id) => window.clipflip.layout.instances.find((i) => i.id === id).z, id);
    assert.ok(Math.abs(after - locked) < 1e-6, `the solve honours the lock: ${after} vs ${locked}`);
    // One undo step for the whole drag.
    const put = waitForPut('/api/annotations');
    await page.keyboard.press('Control+z');
    await put;
    assert.equal(annotationsOnDisk().parts[id], undefined);
  });

  const kinds = ['line', 'arc', 'path', 'rect', 'ellipse', 'roundrect'];
  await t.test('draws one shape with every tool', async () => {
    await page.locator('#fill-swatches button[data-color="#d99e82"]').click();
    let y = 40;
    for (const kind of kinds) {
      await page.locator(`#tools button[data-tool="${kind}"]`).click();
      if (kind === 'path') {
        const pts = [];
        for (let i = 0; i <= 30; i++) pts.push([60 + i * 8, y + 20 * Math.sin(i / 4)]);
        const s0 = await toScreen(...pts[0]);
        await page.mouse.move(s0[0], s0[1]);
        await page.mouse.down();
        for (const p of pts.slice(1)) {
          const q = await toScreen(...p);
          await page.mouse.move(q[0], q[1]);
        }
        await page.mouse.up();
      } else {
        await drag([60, y], [300, y + 50]);
      }
      y += 75;
    }
    const drawn = await shapes();
    assert.deepEqual(drawn.map((s) => s.kind), kinds);
    assert.equal(await page.locator('#drawing [data-id]').count(), kinds.length);
    // Escape during a drag cancels it.
    await page.locator('#tools button[data-tool="rect"]').click();
    const a = await toScreen(350, 40);
    await page.mouse.move(a[0], a[1]);
    await page.mouse.down();
    await page.mouse.move(a[0] + 30, a[1] + 30);
    await page.mouse.move(a[0] + 60, a[1] + 60);
    await page.keyboard.press('Escape');
    await page.mouse.up();
    assert.equal((await shapes()).length, kinds.length);
  });

  await t.test('selects, moves, resizes and deletes', async () => {
    await page.locator('#tools button[data-tool="select"]').click();
    // Exact distances below: no snapping to the scaffold under them (canvas.test.js tests it).
    await page.locator('#snap').uncheck();
    const before = await page.evaluate(() => window.clipflip.editor.shapes().find((s) => s.kind === 'rect'));
    // Press on the rectangle's edge, drag it 40 units right.
    await drag([before.x, before.y + before.h / 2], [before.x + 40, before.y + before.h / 2]);
    const moved = await page.evaluate((id) => window.clipflip.editor.store.get(id), before.id);
    assert.ok(Math.abs(moved.x - (before.x + 40)) < 1.5, `moved to ${moved.x}`);
    // The south-east handle doubles its height.
    await drag([moved.x + moved.w, moved.y + moved.h], [moved.x + moved.w, moved.y + 2 * moved.h]);
    const resized = await page.evaluate((id) => window.clipflip.editor.store.get(id), before.id);
    assert.ok(Math.abs(resized.h - 2 * moved.h) < 1.5, `height ${resized.h}`);
    await page.keyboard.press('Delete');
    assert.equal((await shapes()).length, kinds.length - 1);
    await page.keyboard.press('Control+z');
    assert.equal((await shapes()).length, kinds.length);
    await page.locator('#snap').check();
  });

  await t.test('undo and redo', async () => {
    const n = (await shapes()).length;
    await page.keyboard.press('Control+z'); // the resize
    await page.keyboard.press('Control+z'); // the move
    await page.keyboard.press('Control+z'); // the rounded rectangle
    assert.equal((await shapes()).length, n - 1);
    await page.locator('#undo').click();
    assert.equal((await shapes()).length, n - 2);
    await page.keyboard.press('Control+Shift+z');
    await page.locator('#redo').click();
    await page.keyboard.press('Control+Shift+Z');
    await page.keyboard.press('Control+Shift+Z');
    assert.equal((await shapes()).length, n);
    const rect = await page.evaluate(() => window.clipflip.editor.shapes().find((s) => s.kind === 'rect'));
    assert.ok(rect.h > 60, 'the resize came back');
    // The delete undone in the previous step is still there to redo.
    assert.equal(await page.locator('#redo').isDisabled(), false);
    assert.equal(await page.locator('#undo').isDisabled(), false);
  });

  await t.test('layers: a hidden sketch layer, a new layer, bring forward', async () => {
    await page.locator('.layers li.sketch .name').click();
    await page.locator('#tools button[data-tool="line"]').click();
    await drag([400, 400], [480, 480]);
    const sketch = (await page.evaluate(() => window.clipflip.editor.shapes().filter((s) => s.layer === 'layer:sketch'))).length;
    assert.equal(sketch, 1);
    await page.locator('.layers li.sketch .eye').click();
    // The canvas redraws on the next frame: wait for it rather than read at once.
    await page.waitForFunction(
      () => document.querySelector('#drawing g[data-layer="layer:sketch"]')?.getAttribute('display') === 'none',
      null,
      { timeout: 5000 },
    );
    assert.equal(await page.locator('#drawing g[data-layer="layer:sketch"]').getAttribute('display'), 'none');
    await page.locator('#add-layer').click();
    assert.equal(await page.locator('.layers li').count(), 3);
    await page.locator('#tools button[data-tool="select"]').click();
    const ellipse = await page.evaluate(() => window.clipflip.editor.shapes().find((s) => s.kind === 'ellipse'));
    await page.evaluate((id) => window.clipflip.editor.select([id]), ellipse.id);
    await page.locator('#backward').click();
    const order = await page.evaluate(() => window.clipflip.editor.shapes().filter((s) => s.layer === 'layer:1').map((s) => s.kind));
    assert.deepEqual(order, ['line', 'arc', 'path', 'ellipse', 'rect', 'roundrect']);
  });

  let exported;
  await t.test('exports the drawing as SVG', async () => {
    const download = page.waitForEvent('download');
    await page.locator('#export').click();
    const d = await download;
    assert.equal(d.suggestedFilename(), 'chair-drawing.svg');
    exported = readFileSync(await d.path(), 'utf8');
    assert.match(exported, /^<\?xml/);
    // In the clipart's own units: the chair's viewBox, not the 512-unit canvas.
    assert.match(exported, /viewBox="0 0 36 36"/);
    assert.equal((exported.match(/<line /g) || []).length, 1, 'the sketch line is left out');
    assert.equal((exported.match(/<ellipse [^>]*fill="#d99e82"/g) || []).length, 1);
    assert.equal((exported.match(/<rect /g) || []).length, 2);
    assert.equal((exported.match(/<path /g) || []).length, 2);
    const ok = await page.evaluate((s) => !new DOMParser().parseFromString(s, 'image/svg+xml').querySelector('parsererror'), exported);
    assert.ok(ok, 'well-formed SVG');
  });

  await page.screenshot({ path: screenshotPath('drawing.png') });

  await t.test('a reload finds the drawing, the layers and the annotations intact', async () => {
    await waitSaved();
    const before = await page.evaluate(() => window.clipflip.editor.toDocument());
    assert.ok(existsSync(join(dir, 'chair.drawing.json')));
    await page.reload();
    await page.waitForSelector('body[data-ready="true"]');
    const after = await page.evaluate(() => window.clipflip.editor.toDocument());
    assert.deepEqual(after, before);
    assert.equal(await page.locator('#drawing g[data-layer="layer:sketch"]').getAttribute('display'), 'none');
    assert.match(await page.locator('#reference path.part[data-id="path6/1"]').getAttribute('class'), /shading/);
  });

  await t.test('changes just before leaving the page are not lost', async () => {
    await page.locator('#tools button[data-tool="ellipse"]').click();
    await drag([380, 300], [420, 340]);
    const n = (await shapes()).length;
    await page.reload(); // within the autosave delay: the pagehide save carries it
    await page.waitForSelector('body[data-ready="true"]');
    assert.equal((await shapes()).length, n);
  });

  await t.test('a server restart loses nothing', async () => {
    await waitSaved();
    const before = await page.evaluate(() => window.clipflip.editor.toDocument());
    await server.stop();
    server = await startServer(dir);
    await open(server.url);
    const after = await page.evaluate(() => window.clipflip.editor.toDocument());
    assert.deepEqual(after, before);
    assert.equal(annotationsOnDisk().parts['path0/0'].copies, 2);
  });

  await t.test('no errors in the page', () => {
    // The 422 of the structure error above is expected; nothing else may fail.
    assert.deepEqual(errors.filter((e) => !/status of 422/.test(e)), []);
  });
});

// ----- suggested annotations -------------------------------------------------------------
//
// The learned guide's suggestions, on the side-drawn car of the benchmark cases (wheels that
// stand for two, a headlight that could pass for a glint). The bundled model is retrained
// from time to time, so the first test takes whatever suggestions the build returns (and
// skips what it cannot do with them); the second adds part suggestions to the build's
// answer, so that accepting, rejecting and undoing a role and copies is always covered.

/** Whether the annotations set a suggestion's key. */
function said(a, s) {
  return s.key === 'view' ? a.view !== undefined : a.parts?.[s.part]?.[s.key] !== undefined;
}
const opposite = { role: 'geometry', copies: 1, view: 'front' };
const rowOf = (p, s) => p.locator(`#suggestions li.sugg[data-key="${s.part ?? ''}#${s.key}"]`);

test('suggested annotations: accept, reject, undo', { timeout: 180_000 }, async (t) => {
  const sdir = projectFolder({ 'car.svg': 'fixtures/cases/car_right/clipart.svg' });
  const srv = await startServer(sdir);
  const ctx = await launchBrowser();
  const p = ctx.pages()[0] ?? (await ctx.newPage());
  const errors = [];
  p.on('pageerror', (e) => errors.push(String(e)));
  p.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  const saved = async () => (await (await p.request.get(new URL('/api/annotations', srv.url).href)).json()).annotations;
  const settled = () => p.waitForFunction(() => window.clipflip.annotationQueue.idle() && window.clipflip.buildQueue.idle() && window.clipflip.layout !== null, null, { timeout: 20_000 });
  /** Clicks and waits for the annotations to be saved and the layout re-solved. */
  const click = async (locator) => {
    const put = p.waitForResponse((r) => r.url().includes('/api/annotations') && r.request().method() === 'PUT');
    const build = p.waitForResponse((r) => r.url().includes('/api/build'));
    await locator.click();
    assert.equal((await put).status(), 200);
    await build;
    await settled();
  };
  const undo = async () => {
    const put = p.waitForResponse((r) => r.url().includes('/api/annotations') && r.request().method() === 'PUT');
    const build = p.waitForResponse((r) => r.url().includes('/api/build'));
    await p.keyboard.press('Control+z');
    assert.equal((await put).status(), 200);
    await build;
    await settled();
  };
  try {
    await p.goto(srv.url);
    await p.waitForSelector('body[data-ready="true"]');
    const pipeline = await p.evaluate(() => window.clipflip.project.pipeline);
    if (!pipeline) {
      t.skip('this build has no scaffold renderer, so no build and no suggestions');
      return;
    }
    await settled();

    await t.test('the suggestions of the bundled model', async (st) => {
      const build = await p.evaluate(() => window.clipflip.layout);
      assert.ok(Array.isArray(build.suggestions), 'the build answers with suggestions');
      assert.ok(build.structure && Array.isArray(build.structure.parts), 'and with the structure as built');
      const suggestions = build.suggestions;
      if (!suggestions.length) {
        st.skip('the bundled model made no suggestion for car_right (is it a stub?)');
        return;
      }
      assert.equal(await p.locator('#suggestions li.sugg').count(), suggestions.length);
      for (const s of suggestions) {
        const row = rowOf(p, s);
        assert.match(await row.locator('.sugg-conf').textContent(), /^\d{1,3}%$/);
        assert.equal(await row.locator('.sugg-part').textContent(), s.part ?? 'view');
        if (s.key === 'view') assert.match(await row.locator('.sugg-what').textContent(), new RegExp(`drawn from the ${s.value}`));
        if (s.key === 'copies') assert.match(await row.locator('.sugg-what').textContent(), new RegExp(`${s.value} copies`));
        if (s.key === 'role') assert.match(await row.locator('.sugg-what').textContent(), new RegExp(s.value));
        assert.equal(await row.evaluate((r) => r.classList.contains('conflicted')), s.applied === false);
      }
      const view = suggestions.find((s) => s.key === 'view');
      if (view) {
        const shown = await p.locator('#view-select option:checked').textContent();
        assert.match(shown, new RegExp(`^${view.value} \\(suggested, \\d+%`), shown);
      }
      // Accept the first: its value is written explicitly; undo takes it back.
      const before = await saved();
      const first = suggestions[0];
      await click(rowOf(p, first).locator('button[data-choice="accept"]'));
      const accepted = await saved();
      assert.deepEqual(first.key === 'view' ? accepted.view : accepted.parts[first.part][first.key], first.value);
      assert.equal(await rowOf(p, first).count(), 0, 'an accepted suggestion leaves the list');
      await undo();
      assert.deepEqual(await saved(), before);
      await p.waitForSelector(`#suggestions li.sugg[data-key="${first.part ?? ''}#${first.key}"]`);
      // Reject one that has an opposite (a suggested front view has none).
      const rejectable = suggestions.find((s) => !(s.key === 'view' && s.value === 'front'));
      if (!rejectable) {
        assert.equal(await rowOf(p, first).locator('button[data-choice="reject"]').isDisabled(), true, 'a suggested front view cannot be rejected');
        st.diagnostic('no suggestion to reject: the only one is a front view (the second test rejects injected ones)');
        return;
      }
      await click(rowOf(p, rejectable).locator('button[data-choice="reject"]'));
      const rejected = await saved();
      assert.deepEqual(rejectable.key === 'view' ? rejected.view : rejected.parts[rejectable.part][rejectable.key], opposite[rejectable.key]);
      await undo();
      assert.deepEqual(await saved(), before);
    });

    await t.test('part suggestions: the panel, the marks, accept, reject and undo', async () => {
      // Part suggestions the learned guide makes for a side-drawn car (made up here, so the
      // test does not depend on the model), added to the server's own where the annotations
      // leave the key unset, as the server does. One of them did not fit the build.
      const extra = [
        { part: 'light', key: 'role', value: 'shading', confidence: 0.58, source: 'learned', applied: true },
        { part: 'wheel_f', key: 'copies', value: 2, confidence: 0.81, source: 'learned', applied: true },
        { part: 'hub_f', key: 'copies', value: 2, confidence: 0.66, source: 'learned', applied: true },
        { part: 'wheel_r', key: 'copies', value: 2, confidence: 0.55, source: 'learned', applied: false },
      ];
      const keyOf = (s) => `${s.part ?? ''}#${s.key}`;
      await p.route('**/api/build', async (route) => {
        const res = await route.fetch();
        const body = await res.json();
        const a = await saved();
        const mine = new Set(extra.map(keyOf));
        body.suggestions = [...(body.suggestions ?? []).filter((s) => !mine.has(keyOf(s))), ...extra.filter((s) => !said(a, s))];
        await route.fulfill({ response: res, json: body });
      });
      try {
        await p.reload();
        await p.waitForSelector('body[data-ready="true"]');
        await settled();
        await p.waitForSelector('#suggestions li.sugg[data-key="light#role"]');
        const start = await saved();
        // The rows: swatch, part, words, confidence, and the conflicted one greyed.
        const light = rowOf(p, extra[0]);
        assert.equal(await light.locator('.sugg-what').textContent(), 'shading (highlight)', 'a light part over the red body');
        assert.equal(await light.locator('.sugg-conf').textContent(), '58%');
        assert.equal(await light.locator('.swatch-dot').evaluate((e) => getComputedStyle(e).backgroundColor), 'rgb(255, 245, 157)');
        assert.equal(await rowOf(p, extra[1]).locator('.sugg-what').textContent(), '2 copies');
        const conflicted = rowOf(p, extra[3]);
        assert.match(await conflicted.getAttribute('class'), /conflicted/);
        assert.match(await conflicted.locator('.sugg-note').textContent(), /conflicted/);
        // The reference area: hatched shading, ×2 badges, and hovering a row lights its part.
        assert.match(await p.locator('#reference path.part[data-id="light"]').getAttribute('class'), /suggested-shading/);
        assert.equal(await p.locator('.copies-badge[data-part="wheel_f"]').textContent(), '×2');
        assert.match(await p.locator('.copies-badge[data-part="wheel_r"]').getAttribute('class'), /conflicted/);
        await rowOf(p, extra[1]).hover();
        await p.waitForFunction(() => document.querySelector('#reference path.part[data-id="wheel_f"]').classList.contains('hover'));
        // Hovering a part lights its row.
        await p.locator('#reference path.part[data-id="light"]').hover();
        await p.waitForFunction(() => document.querySelector('#suggestions li[data-key="light#role"]').classList.contains('hover'));
        await p.screenshot({ path: screenshotPath('suggestions.png') });
        await p.mouse.move(5, 5);

        // Accept the wheel's copies, reject the headlight as shading: each saved explicitly.
        await click(rowOf(p, extra[1]).locator('button[data-choice="accept"]'));
        assert.equal((await saved()).parts.wheel_f.copies, 2);
        assert.equal(await rowOf(p, extra[1]).count(), 0);
        assert.equal(await p.locator('.copies-badge[data-part="wheel_f"]').count(), 0);
        const ids = await p.evaluate(() => window.clipflip.layout.instances.map((i) => i.id));
        assert.ok(ids.includes('wheel_f@1'), `the accepted copy is built: ${ids.join(' ')}`);
        await click(rowOf(p, extra[0]).locator('button[data-choice="reject"]'));
        const after = await saved();
        assert.deepEqual(after.parts.light, { role: 'geometry' });
        assert.deepEqual(after.parts.wheel_f, { copies: 2 });
        assert.doesNotMatch(await p.locator('#reference path.part[data-id="light"]').getAttribute('class'), /suggested-shading/);
        // The inspector shows a suggested role as such and writes the default explicitly.
        await p.locator('#reference path.part[data-id="hub_f"]').click();
        assert.equal(await p.locator('#copies').inputValue(), '2');
        await p.locator('#reference').click({ position: { x: 3, y: 3 } });

        // Undo: the rejection, then the acceptance; the rows come back.
        await undo();
        assert.deepEqual((await saved()).parts, { wheel_f: { copies: 2 } });
        await p.waitForSelector('#suggestions li.sugg[data-key="light#role"]');
        await undo();
        assert.deepEqual(await saved(), start);
        await p.waitForSelector('#suggestions li.sugg[data-key="wheel_f#copies"]');
        await p.waitForSelector('.copies-badge[data-part="wheel_f"]');
        // Redo brings the acceptance back.
        const put = p.waitForResponse((r) => r.url().includes('/api/annotations') && r.request().method() === 'PUT');
        await p.keyboard.press('Control+Shift+z');
        assert.equal((await put).status(), 200);
        await settled();
        assert.equal((await saved()).parts.wheel_f.copies, 2);
      } finally {
        await p.unroute('**/api/build');
      }
    });

    await t.test('no errors in the page', () => {
      assert.deepEqual(errors, []);
    });
  } finally {
    await ctx.close();
    await srv.stop();
  }
});

test.after(async () => {
  await context?.close();
  await server?.stop();
});
