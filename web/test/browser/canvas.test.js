// The canvas and the side view as a designer uses them (issue 14, points 6–9): zoom and
// pan, copy/paste/duplicate, snapping to the scaffold with its marker and toggle, point
// editing, the stroke-width box, layer changes out of the undo history, the export's
// units; the side view's size, zoom, overlapping bands and one-sided thickness drags;
// step mode's order, keys and saved state; an upload under a name already taken.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync, writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { tmpdir } from 'node:os';
import { projectFolder, startServer, launchBrowser, screenshotPath, ROOT } from './harness.js';

const dir = projectFolder();
let server;
let context;
let page;

/** Document point → page pixels, on the canvas or the side view. */
async function toScreen(x, y, id = 'canvas') {
  return page.evaluate(([x, y, id]) => {
    const m = document.getElementById(id).getScreenCTM();
    return [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f];
  }, [x, y, id]);
}

async function drag(from, to, { steps = 8, id = 'canvas' } = {}) {
  const a = await toScreen(...from, id);
  const b = await toScreen(...to, id);
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) await page.mouse.move(a[0] + ((b[0] - a[0]) * i) / steps, a[1] + ((b[1] - a[1]) * i) / steps);
  await page.mouse.up();
}

const shapes = () => page.evaluate(() => window.clipflip.editor.shapes());
const settled = () => page.waitForFunction(() => window.clipflip.annotationQueue.idle() && window.clipflip.buildQueue.idle() && window.clipflip.layout !== null, null, { timeout: 30_000 });
const annotationsOnDisk = () => JSON.parse(readFileSync(join(dir, 'chair.annotations.json'), 'utf8'));
const near = (a, b, eps) => Math.abs(a - b) <= eps;

async function open(url) {
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]');
}

/** Waits until the scaffold of the current view is the one snapped to. */
async function scaffoldReady(view) {
  await page.waitForFunction((v) => {
    const app = window.clipflip;
    return app.canvas.shownUrl?.includes(`view=${v}`) && app.canvas.shownGeometry && app.editor.scaffoldLines.length > 0;
  }, view, { timeout: 20_000 });
}

test('the canvas and the side view', { timeout: 240_000 }, async (t) => {
  server = await startServer(dir);
  context = await launchBrowser();
  page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await open(server.url);
  const pipeline = await page.evaluate(() => window.clipflip.project.pipeline);
  if (pipeline) await settled();

  await t.test('zoom about the pointer with the wheel, pan with Space+drag, Fit', async () => {
    const vb0 = await page.locator('#canvas').getAttribute('viewBox');
    const before = await toScreen(256, 256);
    await page.mouse.move(before[0], before[1]);
    await page.mouse.wheel(0, -300);
    await page.waitForFunction((v) => document.getElementById('canvas').getAttribute('viewBox') !== v, vb0);
    const zoom = Number((await page.locator('#zoom-label').textContent()).replace('%', ''));
    assert.ok(zoom > 150, `zoomed in to ${zoom}%`);
    // The point under the pointer stayed under it.
    const after = await toScreen(256, 256);
    assert.ok(near(after[0], before[0], 1.5) && near(after[1], before[1], 1.5), `${before} → ${after}`);
    // Space held: a drag pans, and draws nothing.
    await page.locator('#tools button[data-tool="rect"]').click();
    await page.locator('#canvas').focus();
    await page.keyboard.down('Space');
    const n = (await shapes()).length;
    await page.mouse.move(before[0], before[1]);
    await page.mouse.down();
    await page.mouse.move(before[0] + 40, before[1] + 25, { steps: 4 });
    await page.mouse.up();
    await page.keyboard.up('Space');
    assert.equal((await shapes()).length, n, 'no shape drawn while panning');
    const panned = await toScreen(256, 256);
    assert.ok(near(panned[0], before[0] + 40, 1.5) && near(panned[1], before[1] + 25, 1.5), `panned to ${panned}`);
    await page.locator('#zoom-fit').click();
    assert.equal(await page.locator('#canvas').getAttribute('viewBox'), vb0);
    assert.equal(await page.locator('#zoom-label').textContent(), '100%');
    // A trackpad pinch arrives as a wheel with Ctrl: it zooms too (and not the page).
    await page.mouse.move(before[0], before[1]);
    await page.keyboard.down('Control');
    await page.mouse.wheel(0, -40);
    await page.keyboard.up('Control');
    await page.waitForFunction(() => document.getElementById('zoom-label').textContent !== '100%');
    assert.ok(Number((await page.locator('#zoom-label').textContent()).replace('%', '')) > 100);
    await page.keyboard.press('Shift+Digit1');
    assert.equal(await page.locator('#canvas').getAttribute('viewBox'), vb0, 'Shift+1 fits');
    // Two fingers on a touch screen: a pinch zooms by their spread, and draws nothing.
    await page.locator('#tools button[data-tool="rect"]').click();
    const box = await page.locator('#canvas').boundingBox();
    const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
    const cdp = await context.newCDPSession(page);
    await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 2 });
    const touch = (type, pts) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: pts.map(([x, y], i) => ({ x, y, id: i + 1 })) });
    await touch('touchStart', [[cx - 40, cy]]);
    await touch('touchStart', [[cx - 40, cy], [cx + 40, cy]]);
    for (let i = 1; i <= 5; i++) await touch('touchMove', [[cx - 40 - 12 * i, cy], [cx + 40 + 12 * i, cy]]);
    await touch('touchEnd', []);
    await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: false });
    await page.waitForFunction(() => document.getElementById('zoom-label').textContent === '250%');
    assert.equal((await shapes()).length, n, 'the pinch drew nothing');
    await page.locator('#zoom-fit').click();
    await page.locator('#tools button[data-tool="select"]').click();
  });

  await t.test('the stroke-width box fits in the panel', async () => {
    const box = await page.locator('#stroke-width').boundingBox();
    const panel = await page.locator('aside.panel').boundingBox();
    assert.ok(box.x >= panel.x && box.x + box.width <= panel.x + panel.width, `box ${box.x}+${box.width} in panel ${panel.x}+${panel.width}`);
  });

  await t.test('snapping to the scaffold: the marker, the snapped corners, the toggle', { skip: !pipeline && 'this build has no scaffold renderer' }, async () => {
    await page.locator('#views button[data-view="top"]').click();
    await scaffoldReady('top');
    // A vertex of the seat's outline in the top view, in document units: the one with the
    // most room round it (no other vertex or edge midpoint of the scaffold near), so that
    // the pointer beside it can only snap to it, whatever the guide's layout.
    const v = await page.evaluate(() => {
      const all = window.clipflip.editor.scaffoldLines;
      const others = all.flatMap((l) => l.points.flatMap((p, i) => {
        const n = l.points.length;
        if (i === n - 1 && !l.closed) return [p];
        const q = l.points[(i + 1) % n];
        return [p, [(p[0] + q[0]) / 2, (p[1] + q[1]) / 2]];
      }));
      const room = (v) => Math.min(...others.filter((o) => o[0] !== v[0] || o[1] !== v[1]).map((o) => Math.hypot(o[0] - v[0], o[1] - v[1])));
      // Room on the canvas (512 units) for a rectangle drawn from it to the lower right.
      const seat = all.filter((l) => l.instance === 'path5' && l.closed).flatMap((l) => l.points).filter((p) => p[0] < 380 && p[1] < 340);
      seat.sort((a, b) => room(b) - room(a));
      return seat.length && room(seat[0]) > 6 ? seat[0] : null;
    });
    assert.ok(v, 'the seat is in the top view, with a vertex clear of the others');
    await page.locator('#tools button[data-tool="rect"]').click();
    const near1 = await toScreen(v[0] + 1.5, v[1] + 1);
    await page.mouse.move(near1[0], near1[1]);
    await page.waitForSelector('#canvas .snap-marker');
    assert.equal(await page.locator('#canvas .snap-marker').getAttribute('data-kind'), 'vertex');
    // The far corner where nothing of the scaffold is near (the line below snaps to it).
    const far = await page.evaluate((v) => {
      const pts = window.clipflip.editor.scaffoldLines.flatMap((l) => l.points);
      const room = (p) => Math.min(...pts.map((o) => Math.hypot(o[0] - p[0], o[1] - p[1])));
      for (const [dx, dy] of [[100, 60], [120, 80], [80, 50], [60, 90], [110, 30], [40, 40]]) {
        if (room([v[0] + dx, v[1] + dy]) > 12) return [v[0] + dx, v[1] + dy];
      }
      return [v[0] + 100, v[1] + 60];
    }, v);
    await drag([v[0] + 1.5, v[1] + 1], far);
    const r = (await shapes()).at(-1);
    assert.equal(r.kind, 'rect');
    assert.ok(near(r.x, v[0], 1e-9) && near(r.y, v[1], 1e-9), `corner ${r.x},${r.y} on the vertex ${v}`);
    await page.screenshot({ path: screenshotPath('snapping.png') });
    // The toggle off: the same gesture is not pulled.
    await page.locator('#snap').uncheck();
    await drag([v[0] + 1.5, v[1] + 1], far);
    const free = (await shapes()).at(-1);
    assert.ok(!near(free.x, v[0], 0.2), 'not snapped with the toggle off');
    assert.equal(await page.locator('#canvas .snap-marker').count(), 0);
    await page.locator('#snap').check();
    // Snapping to the user's own shapes: a line from the first rectangle's far corner.
    await page.locator('#tools button[data-tool="line"]').click();
    await drag([r.x + r.w - 1.5, r.y + r.h + 1], [r.x + r.w - 50, r.y + r.h + 50]);
    const l = (await shapes()).at(-1);
    assert.ok(near(l.x1, r.x + r.w, 1e-9) && near(l.y1, r.y + r.h, 1e-9), `the line starts on the rectangle’s corner: ${JSON.stringify(l)} ${JSON.stringify(r)}`);
  });

  await t.test('copy, paste and duplicate with the keyboard', async () => {
    await page.locator('#tools button[data-tool="select"]').click();
    const before = await shapes();
    const first = before[0];
    await page.evaluate((id) => window.clipflip.editor.select([id]), first.id);
    await page.locator('#canvas').focus();
    await page.keyboard.press('Control+c');
    await page.keyboard.press('Control+v');
    await page.keyboard.press('Control+d');
    const after = await shapes();
    assert.equal(after.length, before.length + 2);
    const pasted = after.at(-2), dup = after.at(-1);
    assert.equal(pasted.kind, first.kind);
    assert.ok(pasted.x > first.x && dup.x > pasted.x, 'each copy lands beside the last');
    assert.deepEqual(await page.evaluate(() => window.clipflip.editor.selection), [dup.id]);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    assert.equal((await shapes()).length, before.length);
    // The clipboard outlives the page (another clipart opens in a new page): paste after a reload.
    await page.waitForFunction(() => !window.clipflip.dirty && window.clipflip.saveQueue.idle());
    await page.reload();
    await page.waitForSelector('body[data-ready="true"]');
    if (pipeline) await settled();
    await page.locator('#canvas').focus();
    await page.keyboard.press('Control+v');
    const pastedAgain = (await shapes()).at(-1);
    assert.equal((await shapes()).length, before.length + 1);
    assert.equal(pastedAgain.kind, first.kind);
    await page.keyboard.press('Control+z');
  });

  await t.test('point editing: the anchors and handles of a line and a curve', async () => {
    await page.locator('#tools button[data-tool="line"]').click();
    await page.locator('#snap').uncheck();
    await drag([40, 440], [140, 470]);
    await page.locator('#tools button[data-tool="path"]').click();
    const pts = [];
    for (let i = 0; i <= 20; i++) pts.push([200 + i * 10, 440 + 25 * Math.sin(i / 3)]);
    const s0 = await toScreen(...pts[0]);
    await page.mouse.move(s0[0], s0[1]);
    await page.mouse.down();
    for (const p of pts.slice(1)) {
      const q = await toScreen(...p);
      await page.mouse.move(q[0], q[1]);
    }
    await page.mouse.up();
    const [line, curve] = (await shapes()).slice(-2);
    assert.equal(curve.kind, 'path');
    await page.locator('#canvas').focus();
    await page.keyboard.press('n');
    assert.equal(await page.evaluate(() => window.clipflip.editor.tool.name), 'points');
    // Click the line: its two anchors show; drag its end.
    const mid = await toScreen(90, 455);
    await page.mouse.click(mid[0], mid[1]);
    await page.waitForSelector(`#canvas .edit-points[data-shape="${line.id}"] rect[data-key="p2"]`);
    await drag([140, 470], [160, 500]);
    const l = await page.evaluate((id) => window.clipflip.editor.store.get(id), line.id);
    assert.ok(near(l.x2, 160, 0.5) && near(l.y2, 500, 0.5) && l.x1 === line.x1, `line end ${l.x2},${l.y2}`);
    // The curve: handles on arms; dragging an inner anchor carries its handles.
    const on = await toScreen(...pts[10]);
    await page.mouse.click(on[0], on[1]);
    await page.waitForSelector(`#canvas .edit-points[data-shape="${curve.id}"] circle.handle`);
    const c = await page.evaluate((id) => window.clipflip.editor.store.get(id), curve.id);
    const anchor = [c.curves[0][4], c.curves[0][5]];
    const h2 = [c.curves[0][2], c.curves[0][3]];
    await drag(anchor, [anchor[0], anchor[1] - 30]);
    const c2 = await page.evaluate((id) => window.clipflip.editor.store.get(id), curve.id);
    assert.ok(near(c2.curves[0][5], anchor[1] - 30, 0.5), 'the anchor moved');
    assert.ok(near(c2.curves[0][3], h2[1] - 30, 0.5), 'its handle came along');
    assert.deepEqual(c2.start, c.start, 'the other anchors stayed');
    await page.screenshot({ path: screenshotPath('points.png') });
    // Double-click a line with the select tool: the point tool, on that line.
    await page.locator('#tools button[data-tool="select"]').click();
    const lm = await toScreen(100, 470);
    await page.mouse.dblclick(lm[0], lm[1]);
    assert.equal(await page.evaluate(() => window.clipflip.editor.tool.name), 'points');
    assert.deepEqual(await page.evaluate(() => window.clipflip.editor.selection), [line.id]);
    // One undo step per drag.
    await page.keyboard.press('Control+z');
    const back = await page.evaluate((id) => window.clipflip.editor.store.get(id), curve.id);
    assert.deepEqual(back.curves, c.curves);
    // An arc: its ends are anchors, and pulling a handle bends it into a curve.
    await page.locator('#tools button[data-tool="arc"]').click();
    await drag([40, 300], [120, 360]);
    const arc = (await shapes()).at(-1);
    assert.equal(arc.kind, 'arc');
    await page.locator('#tools button[data-tool="points"]').click();
    const onArc = await toScreen(40 + 80 * (1 - Math.SQRT1_2), 300 + 60 * Math.SQRT1_2);
    await page.mouse.click(onArc[0], onArc[1]);
    await page.waitForSelector(`#canvas .edit-points[data-shape="${arc.id}"] circle[data-key="h1"]`);
    const h1 = await page.locator(`#canvas .edit-points[data-shape="${arc.id}"] circle[data-key="h1"]`);
    const hx = Number(await h1.getAttribute('cx')), hy = Number(await h1.getAttribute('cy'));
    await drag([hx, hy], [hx - 20, hy + 10]);
    const bent = await page.evaluate((id) => window.clipflip.editor.store.get(id), arc.id);
    assert.equal(bent.kind, 'path', 'the arc became a curve');
    assert.deepEqual(bent.start, [arc.x1, arc.y1], 'its ends stayed');
    assert.deepEqual(bent.curves[0].slice(4), [arc.x2, arc.y2]);
    await page.keyboard.press('Control+z');
    assert.equal((await page.evaluate((id) => window.clipflip.editor.store.get(id), arc.id)).kind, 'arc');
    await page.locator('#snap').check();
    await page.locator('#tools button[data-tool="select"]').click();
  });

  await t.test('showing and hiding a layer is not an undo step', async () => {
    await page.locator('#tools button[data-tool="ellipse"]').click();
    await drag([300, 20], [340, 60]);
    await page.locator('#tools button[data-tool="select"]').click();
    const n = (await shapes()).length;
    await page.locator('.layers li:not(.sketch) .eye').first().click();
    await page.waitForFunction(() => document.querySelector('#drawing g[data-layer="layer:1"]')?.getAttribute('display') === 'none');
    await page.keyboard.press('Control+z');
    assert.equal((await shapes()).length, n - 1, 'undo took back the last drawing change');
    assert.equal(await page.evaluate(() => window.clipflip.editor.store.get('layer:1').visible), false, 'the layer stays hidden');
    await page.keyboard.press('Control+Shift+z');
    await page.locator('.layers li:not(.sketch) .eye').first().click();
    assert.equal((await shapes()).length, n);
  });

  await t.test('the export is in the clipart’s units', async () => {
    const download = page.waitForEvent('download');
    await page.locator('#export').click();
    const svg = readFileSync(await (await download).path(), 'utf8');
    assert.match(svg, /width="36" height="36" viewBox="0 0 36 36"/);
    // The snapped rectangle: its corner on the seat's vertex in clipart units (the top view is framed to the model, so only the size is checked).
    const r = (await shapes()).find((s) => s.kind === 'rect');
    const m = svg.match(/<rect x="([\d.-]+)" y="([\d.-]+)" width="([\d.-]+)"/);
    assert.ok(m, svg);
    assert.ok(near(Number(m[3]), (r.w * 36) / 512, 0.002), `width ${m[3]} vs ${(r.w * 36) / 512}`);
  });

  await t.test('the side view: a third of the area, resizable, zoomable, fit', { skip: !pipeline && 'this build has no scaffold renderer' }, async () => {
    const side = await page.locator('.side-box').boundingBox();
    const area = await page.locator('section.reference').boundingBox();
    assert.ok(side.width >= area.width / 3, `side view ${side.width} px of ${area.width}`);
    // Drag the grip to the left: wider; the width is saved with the drawing.
    const grip = await page.locator('#side-grip').boundingBox();
    await page.mouse.move(grip.x + grip.width / 2, grip.y + 40);
    await page.mouse.down();
    await page.mouse.move(grip.x - 60, grip.y + 40, { steps: 5 });
    await page.mouse.up();
    const wider = await page.locator('.side-box').boundingBox();
    assert.ok(wider.width > side.width + 40, `${side.width} → ${wider.width}`);
    assert.ok(Math.abs(await page.evaluate(() => window.clipflip.settings.sideWidth) - wider.width) < 2);
    // Wheel zoom, then Fit.
    const vb0 = await page.locator('#sideview').getAttribute('viewBox');
    await page.mouse.move(wider.x + wider.width / 2, wider.y + wider.height / 2);
    await page.mouse.wheel(0, -400);
    await page.waitForFunction((v) => document.getElementById('sideview').getAttribute('viewBox') !== v, vb0);
    const w0 = Number(vb0.split(' ')[2]);
    const vb1 = (await page.locator('#sideview').getAttribute('viewBox')).split(' ').map(Number);
    const w1 = vb1[2];
    assert.ok(w1 < w0 / 1.5, `zoomed ${w0} → ${w1}`);
    // A drag on the empty background pans (the top corner of the view holds no band).
    const sv = await page.locator('#sideview').boundingBox();
    const empty = await page.evaluate(() => {
      const r = document.getElementById('sideview').getBoundingClientRect();
      for (let y = r.top + 4; y < r.bottom; y += 6) for (let x = r.left + 4; x < r.right; x += 6) {
        const el = document.elementFromPoint(x, y);
        if (el && el.id === 'sideview') return [x, y];
      }
      return null;
    });
    assert.ok(empty && sv, 'some background to drag');
    await page.mouse.move(empty[0], empty[1]);
    await page.mouse.down();
    await page.mouse.move(empty[0] + 30, empty[1], { steps: 4 });
    await page.mouse.up();
    const vb2 = (await page.locator('#sideview').getAttribute('viewBox')).split(' ').map(Number);
    assert.ok(vb2[0] < vb1[0] && Math.abs(vb2[2] - vb1[2]) < 1e-9, `panned ${vb1} → ${vb2}`);
    await page.locator('#side-fit').click();
    await page.waitForFunction((v) => document.getElementById('sideview').getAttribute('viewBox') === v, vb0);
  });

  await t.test('the side view: a click again picks the band behind; the list names them', { skip: !pipeline && 'this build has no scaffold renderer' }, async () => {
    // The two back posts are the same shape at the same depth: their bands coincide.
    const { z, d } = await page.evaluate(() => window.clipflip.layout.instances.find((i) => i.id === 'path3/1'));
    const other = await page.evaluate(() => window.clipflip.layout.instances.find((i) => i.id === 'path3/2'));
    assert.ok(near(other.z, z, 1e-9) && near(other.d, d, 1e-9), 'the posts coincide in the side view');
    // A point inside both posts' bands and no other, away from every band's faces (whose
    // edges a click would take): looked up, as the layout is the guide's.
    const pt = await page.evaluate(() => {
      const side = window.clipflip.side;
      const bands = side.bands();
      const b = bands.find((o) => o.inst.id === 'path3/1');
      // The farthest from any band's faces at its height.
      let best = null, room = 0;
      for (let j = 1; j < 40; j++) for (let i = 1; i < 40; i++) {
        const p = [b.x0 + ((b.x1 - b.x0) * i) / 40, b.y0 + ((b.y1 - b.y0) * j) / 40];
        const ids = side.bandsAt(p).map((o) => o.inst.id).sort();
        if (ids.join() !== 'path3/1,path3/2' || side.edgeAt(p)) continue;
        const r = Math.min(...bands.filter((o) => p[1] >= o.y0 && p[1] <= o.y1).flatMap((o) => [Math.abs(o.x0 - p[0]), Math.abs(o.x1 - p[0])]));
        if (r > room) [best, room] = [p, r];
      }
      return best;
    });
    assert.ok(pt, 'a point on the posts alone');
    const at = await toScreen(pt[0], pt[1], 'sideview');
    await page.mouse.click(at[0], at[1]);
    const first = await page.evaluate(() => window.clipflip.side.picked);
    assert.ok(['path3/1', 'path3/2'].includes(first), first);
    await page.waitForSelector('#side-stack button[data-instance]');
    assert.deepEqual((await page.locator('#side-stack button').allTextContents()).sort(), ['path3/1', 'path3/2']);
    await page.mouse.click(at[0], at[1]);
    const second = await page.evaluate(() => window.clipflip.side.picked);
    const why = await page.evaluate((p) => JSON.stringify({ stack: window.clipflip.side.stack, edge: !!window.clipflip.side.edgeAt(p), under: window.clipflip.side.bandsAt(p).map((b) => b.inst.id) }), pt);
    assert.notEqual(second, first, `the second click picks the other post ${why} ${at}`);
    assert.equal(await page.locator('#inspector-title').textContent(), second);
    await page.mouse.click(at[0], at[1]);
    assert.equal(await page.evaluate(() => window.clipflip.side.picked), first, 'and round again');
    // The list picks too.
    await page.locator(`#side-stack button[data-instance="${second}"]`).click();
    assert.equal(await page.evaluate(() => window.clipflip.side.picked), second);
  });

  await t.test('the side view: dragging the front face keeps the back face where it is', { skip: !pipeline && 'this build has no scaffold renderer' }, async () => {
    await settled();
    const inst = await page.evaluate(() => window.clipflip.layout.instances.find((i) => i.id === 'path1'));
    const back = inst.z - inst.d / 2;
    const front = inst.z + inst.d / 2;
    // Screen x is −w: the front face is the band's left edge. A click on the band picks it
    // (its edges then come first where another band's face lies on the same line), then
    // its front face is dragged 2 units to the front. Where the band is alone is looked
    // up, as the layout is the guide's.
    const inside = await page.evaluate(() => {
      const side = window.clipflip.side;
      const b = side.bands().find((o) => o.inst.id === 'path1');
      for (let k = 1; k < 40; k++) {
        const p = [(b.x0 + b.x1) / 2, b.y0 + ((b.y1 - b.y0) * k) / 40];
        if (side.bandsAt(p).length === 1 && !side.edgeAt(p)) return p;
      }
      return [(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2];
    });
    const y = inside[1];
    const click = await toScreen(inside[0], y, 'sideview');
    await page.mouse.click(click[0], click[1]);
    if ((await page.evaluate(() => window.clipflip.side.picked)) !== 'path1') {
      // Other bands lie over it there: the list of the click's bands picks it.
      await page.locator('#side-stack button[data-instance="path1"]').click();
    }
    assert.equal(await page.evaluate(() => window.clipflip.side.picked), 'path1');
    const build = page.waitForResponse((r) => r.url().includes('/api/build'));
    await drag([-front, y], [-(front + 2), y], { id: 'sideview', steps: 6 });
    await build;
    await settled();
    const a = annotationsOnDisk().parts.path1;
    assert.ok(a, `a lock on path1: ${JSON.stringify(annotationsOnDisk())} at ${y}, front ${front}`);
    // (Locks are written with 4 decimals.)
    assert.ok(near(a.depth - a.thickness / 2, back, 2e-4), `back face ${a.depth - a.thickness / 2} vs ${back}`);
    assert.ok(near(a.depth + a.thickness / 2, front + 2, 0.3), `front face ${a.depth + a.thickness / 2} vs ${front + 2}`);
    const solved = await page.evaluate(() => window.clipflip.layout.instances.find((i) => i.id === 'path1'));
    assert.ok(near(solved.z - solved.d / 2, back, 2e-4), 'the solve keeps the back face');
    // One undo step.
    const put = page.waitForResponse((r) => r.url().includes('/api/annotations') && r.request().method() === 'PUT');
    await page.keyboard.press('Control+z');
    await put;
    await settled();
    assert.equal(annotationsOnDisk().parts?.path1, undefined);
  });

  await t.test('step mode: hidden parts skipped, strips with their part, arrow keys, saved on and off', { skip: !pipeline && 'this build has no scaffold renderer' }, async () => {
    await page.locator('#views button[data-view="top"]').click();
    await page.evaluate(() => window.clipflip.editor.select([]));
    await page.locator('#steps').check();
    await page.waitForFunction(() => /^1 \/ \d+$/.test(document.getElementById('step-label').textContent));
    const serverSteps = (await (await page.request.get(new URL('/api/steps?view=top', server.url).href)).json()).steps;
    const steps = await page.evaluate(() => window.clipflip.steps);
    assert.ok(steps.length < serverSteps.length, `${steps.length} steps of ${serverSteps.length}`);
    const flat = steps.flat();
    // The front legs are under the seat seen from the top: no step for them.
    assert.ok(!flat.includes('path2/3') && !flat.includes('path3/0'), flat.join(' '));
    // The shadow strip under the rail is drawn with its spindle.
    const withStrip = steps.find((s) => s.includes('path6/0'));
    assert.ok(withStrip && withStrip[0] === 'path2/0', JSON.stringify(withStrip));
    // Arrow keys step (nothing selected to nudge).
    await page.locator('#canvas').focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    assert.equal(await page.locator('#step-label').textContent(), `3 / ${steps.length}`);
    await page.keyboard.press('ArrowLeft');
    assert.equal(await page.locator('#step-label').textContent(), `2 / ${steps.length}`);
    // A step with a strip outlines the strip over the scaffold.
    const k = steps.indexOf(withStrip);
    await page.evaluate((k) => { window.clipflip.settings.step = k; window.clipflip.showScaffold(); }, k);
    await page.waitForSelector('#canvas .step-strip[data-instance="path6/0"]');
    await page.screenshot({ path: screenshotPath('steps-merged.png') });
    await page.keyboard.press('ArrowLeft');
    // Saved: after a reload step mode is still on, at the same step.
    await page.waitForFunction(() => !window.clipflip.dirty && window.clipflip.saveQueue.idle());
    await page.reload();
    await page.waitForSelector('body[data-ready="true"]');
    assert.equal(await page.locator('#steps').isChecked(), true);
    await page.waitForFunction((k) => document.getElementById('step-label').textContent.startsWith(`${k} /`), k);
    await page.locator('#steps').uncheck();
    await page.waitForFunction(() => !window.clipflip.dirty && window.clipflip.saveQueue.idle());
    await page.reload();
    await page.waitForSelector('body[data-ready="true"]');
    assert.equal(await page.locator('#steps').isChecked(), false);
  });

  await t.test('upload: a name already in the folder asks before writing name-1.svg', async () => {
    const file = join(tmpdir(), `clipflip-upload-${process.pid}`, 'chair.svg');
    mkdirSync(join(file, '..'), { recursive: true });
    writeFileSync(file, readFileSync(join(ROOT, 'fixtures/corpus/twemoji/1fa91.svg')));
    const svgs = () => readdirSync(dir).filter((f) => f.endsWith('.svg')).sort();
    // Cancel: nothing written, the same clipart open.
    await page.locator('#upload').setInputFiles(file);
    await page.waitForSelector('#upload-dialog[open]');
    assert.match(await page.locator('#upload-dialog').textContent(), /chair\.svg is already in the folder.*chair-1\.svg/s);
    await page.screenshot({ path: screenshotPath('upload-dialog.png') });
    await page.locator('#upload-dialog button[data-choice="cancel"]').click();
    assert.deepEqual(svgs(), ['chair.svg']);
    // Save as the new name: written, opened.
    await page.locator('#upload').setInputFiles(file);
    await page.waitForSelector('#upload-dialog[open]');
    const loaded = page.waitForEvent('load');
    await page.locator('#upload-dialog button[data-choice="rename"]').click();
    await loaded;
    await page.waitForSelector('body[data-ready="true"]');
    assert.deepEqual(svgs(), ['chair-1.svg', 'chair.svg']);
    assert.equal(await page.locator('#file-select').inputValue(), 'chair-1.svg');
    // A free name goes through without a question.
    const other = join(file, '..', 'lamp.svg');
    writeFileSync(other, readFileSync(join(ROOT, 'fixtures/corpus/twemoji/1f4a1.svg')));
    const loaded2 = page.waitForEvent('load');
    await page.locator('#upload').setInputFiles(other);
    await loaded2;
    await page.waitForSelector('body[data-ready="true"]');
    assert.equal(await page.locator('#file-select').inputValue(), 'lamp.svg');
  });

  await t.test('no errors in the page', () => {
    assert.deepEqual(errors.filter((e) => !/status of 409/.test(e)), []);
  });
});

test.after(async () => {
  await context?.close();
  await server?.stop();
});
