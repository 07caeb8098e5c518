import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Editor, SKETCH_LAYER } from '../../app/src/core/editor.js';
import { bounds, hitTest, outline, toSvgElement } from '../../app/src/core/shapes.js';
import { smoothStroke, simplify } from '../../app/src/core/geometry.js';

function drag(ed, from, to, mods = {}, steps = 5) {
  ed.pointerDown(from, mods);
  for (let i = 1; i <= steps; i++) {
    const t = i / steps;
    ed.pointerMove([from[0] + (to[0] - from[0]) * t, from[1] + (to[1] - from[1]) * t], mods);
  }
  ed.pointerUp(to, mods);
}

const newEditor = () => new Editor({ width: 512, height: 512 });
const only = (ed) => {
  const s = ed.shapes();
  assert.equal(s.length, 1);
  return s[0];
};

test('each drag tool makes its shape, selected, with the current style', () => {
  const cases = {
    line: (s) => assert.deepEqual([s.x1, s.y1, s.x2, s.y2], [10, 20, 110, 70]),
    arc: (s) => assert.deepEqual([s.x1, s.y1, s.x2, s.y2, s.flip], [10, 20, 110, 70, false]),
    rect: (s) => assert.deepEqual([s.x, s.y, s.w, s.h], [10, 20, 100, 50]),
    ellipse: (s) => assert.deepEqual([s.x, s.y, s.w, s.h], [10, 20, 100, 50]),
    roundrect: (s) => {
      assert.deepEqual([s.x, s.y, s.w, s.h], [10, 20, 100, 50]);
      assert.ok(s.r > 0);
    },
  };
  for (const [kind, check] of Object.entries(cases)) {
    const ed = newEditor();
    ed.setStyle({ fill: '#c1694f', stroke: '#a4523a', strokeWidth: 3 });
    ed.setTool(kind);
    drag(ed, [10, 20], [110, 70]);
    const s = only(ed);
    assert.equal(s.kind, kind);
    check(s);
    assert.deepEqual(ed.selection, [s.id]);
    assert.equal(s.layer, 'layer:1');
    assert.deepEqual(s.style, { fill: '#c1694f', stroke: '#a4523a', strokeWidth: 3 });
    assert.equal(ed.tool.name, kind, 'the tool stays on');
    assert.equal(ed.tool.state, 'idle');
  }
});

test('a drag that goes right to left still gives a box with positive size', () => {
  const ed = newEditor();
  ed.setTool('rect');
  drag(ed, [110, 70], [10, 20]);
  const s = only(ed);
  assert.deepEqual([s.x, s.y, s.w, s.h], [10, 20, 100, 50]);
});

test('shift makes squares and snaps lines to 45 degrees', () => {
  const ed = newEditor();
  ed.setTool('ellipse');
  drag(ed, [0, 0], [100, 40], { shift: true });
  const s = only(ed);
  assert.equal(s.w, s.h);
  const ed2 = newEditor();
  ed2.setTool('line');
  drag(ed2, [0, 0], [100, 90], { shift: true });
  const l = only(ed2);
  assert.ok(Math.abs(l.x2 - l.y2) < 1e-9, 'snapped to the diagonal');
});

test('a click without a drag makes nothing; Escape during a drag cancels it', () => {
  const ed = newEditor();
  ed.setTool('rect');
  ed.pointerDown([5, 5]);
  ed.pointerUp([5, 5]);
  assert.equal(ed.shapes().length, 0);
  ed.pointerDown([5, 5]);
  ed.pointerMove([50, 50]);
  ed.pointerMove([60, 60]);
  assert.equal(ed.tool.state, 'dragging');
  assert.equal(ed.shapes().length, 1);
  assert.ok(ed.keyDown('Escape'));
  assert.equal(ed.tool.state, 'idle');
  assert.equal(ed.shapes().length, 0);
  assert.ok(!ed.history.canRedo(), 'a cancelled gesture is not redoable');
  ed.pointerUp([60, 60]);
  assert.equal(ed.shapes().length, 0);
});

test('arc: F flips it to the other corner while dragging', () => {
  const ed = newEditor();
  ed.setTool('arc');
  ed.pointerDown([0, 0]);
  ed.pointerMove([50, 50]);
  ed.keyDown('f');
  ed.pointerUp([100, 100]);
  const s = only(ed);
  assert.equal(s.flip, true);
  // The quarter ellipse around (0, 100): it passes through (100·cos45°... ) = (70.7, 29.3).
  const o = outline(s).points;
  const mid = o[12];
  assert.ok(Math.abs(mid[0] - 70.71) < 0.1 && Math.abs(mid[1] - 29.29) < 0.1, `mid ${mid}`);
  assert.match(toSvgElement(s).attrs.d, /^M0 0A100 100 0 0 [01] 100 100$/);
});

test('freehand: a stroke becomes a few smooth Béziers through its points', () => {
  const ed = newEditor();
  ed.setTool('path');
  ed.pointerDown([0, 100]);
  const pts = [];
  for (let i = 1; i <= 100; i++) {
    const x = i * 3;
    const y = 100 + 40 * Math.sin(i / 15);
    pts.push([x, y]);
    ed.pointerMove([x, y]);
  }
  ed.pointerUp(pts[pts.length - 1]);
  const s = only(ed);
  assert.equal(s.kind, 'path');
  assert.equal(s.closed, false);
  assert.ok(s.curves.length >= 3 && s.curves.length < 40, `${s.curves.length} curves`);
  // Every input point lies close to the curve.
  for (const p of pts) assert.ok(hitTest({ ...s, style: { strokeWidth: 0 } }, p, 2), `point ${p} far from the curve`);
  assert.match(toSvgElement(s).attrs.d, /^M0 100C/);
});

test('freehand: a stroke that ends at its start is closed', () => {
  const ed = newEditor();
  ed.setTool('path');
  ed.pointerDown([100, 50]);
  for (let i = 1; i <= 60; i++) {
    const a = (i / 60) * 2 * Math.PI;
    ed.pointerMove([50 + 50 * Math.cos(a) + 0, 50 + 50 * Math.sin(a)]);
  }
  ed.pointerUp([100, 50]);
  const s = only(ed);
  assert.equal(s.closed, true);
  assert.match(toSvgElement(s).attrs.d, /Z$/);
});

test('smoothing keeps end points and the curve is C1 at the joins', () => {
  const raw = [];
  for (let i = 0; i <= 50; i++) raw.push([i * 2, (i % 10 < 5 ? i % 5 : 5 - (i % 5)) * 8]);
  const { start, curves } = smoothStroke(raw, 0.5);
  assert.deepEqual(start, raw[0]);
  assert.deepEqual(curves.at(-1).slice(4), raw.at(-1));
  for (let i = 0; i + 1 < curves.length; i++) {
    const [, , c2x, c2y, x, y] = curves[i];
    const [c1x, c1y] = curves[i + 1];
    // Incoming and outgoing tangents are collinear.
    const cross = (x - c2x) * (c1y - y) - (y - c2y) * (c1x - x);
    assert.ok(Math.abs(cross) < 1e-6, `kink at join ${i}`);
  }
  assert.equal(simplify([[0, 0], [1, 0.01], [2, 0]], 0.1).length, 2);
});

test('select: click selects, drag moves, Delete deletes; each is one undo step', () => {
  const ed = newEditor();
  ed.setStyle({ fill: '#ff0000' });
  ed.setTool('rect');
  drag(ed, [10, 10], [60, 60]);
  ed.setTool('select');
  ed.select([]);
  ed.pointerDown([30, 30]);
  ed.pointerUp([30, 30]);
  assert.equal(ed.selection.length, 1);
  drag(ed, [30, 30], [130, 80]);
  let s = only(ed);
  assert.deepEqual([s.x, s.y], [110, 60]);
  ed.keyDown('Delete');
  assert.equal(ed.shapes().length, 0);
  ed.keyDown('z', { ctrl: true });
  s = only(ed);
  assert.deepEqual([s.x, s.y], [110, 60]);
  ed.keyDown('z', { ctrl: true });
  s = only(ed);
  assert.deepEqual([s.x, s.y], [10, 10]);
  ed.keyDown('z', { ctrl: true });
  assert.equal(ed.shapes().length, 0);
  ed.keyDown('z', { ctrl: true, shift: true });
  ed.keyDown('z', { ctrl: true, shift: true });
  s = only(ed);
  assert.deepEqual([s.x, s.y], [110, 60]);
});

test('select: dragging a corner handle resizes about the opposite corner; Escape reverts', () => {
  const ed = newEditor();
  ed.setTool('ellipse');
  drag(ed, [100, 100], [200, 150]);
  ed.setTool('select');
  // The se handle is at (200, 150).
  drag(ed, [200, 150], [300, 250]);
  let s = only(ed);
  assert.deepEqual([s.x, s.y, s.w, s.h], [100, 100, 200, 150]);
  // Shift keeps the proportions.
  drag(ed, [300, 250], [350, 260], { shift: true });
  s = only(ed);
  assert.ok(Math.abs(s.w / s.h - 200 / 150) < 1e-9);
  ed.pointerDown([100, 100]); // nw handle
  ed.pointerMove([90, 90]);
  ed.pointerMove([50, 50]);
  ed.keyDown('Escape');
  s = only(ed);
  assert.deepEqual([s.x, s.y], [100, 100]);
});

test('select: a line, an arc and a curve resize and move too', () => {
  const ed = newEditor();
  ed.setTool('line');
  drag(ed, [0, 0], [100, 0]);
  ed.setTool('path');
  drag(ed, [0, 50], [100, 80]);
  ed.setTool('select');
  ed.selectAll();
  const before = ed.selectionBounds();
  assert.deepEqual([before.x0, before.x1], [0, 100]);
  drag(ed, [100, 80], [200, 130]); // the se handle
  const after = ed.selectionBounds();
  assert.ok(Math.abs(after.x1 - 200) < 1e-9 && Math.abs(after.y1 - 130) < 1e-9);
  const line = ed.shapes()[0];
  assert.deepEqual([line.x1, line.x2], [0, 200]);
});

test('select: box selection picks the shapes it touches; shift-click toggles', () => {
  const ed = newEditor();
  ed.setTool('rect');
  drag(ed, [10, 10], [40, 40]);
  drag(ed, [100, 100], [140, 140]);
  drag(ed, [300, 300], [340, 340]);
  ed.setTool('select');
  ed.select([]);
  drag(ed, [0, 0], [120, 120]);
  assert.equal(ed.selection.length, 2);
  const third = ed.shapes()[2].id;
  ed.pointerDown([300, 320], { shift: true });
  ed.pointerUp([300, 320], { shift: true });
  assert.equal(ed.selection.length, 3);
  assert.ok(ed.selection.includes(third));
  ed.keyDown('Escape');
  assert.equal(ed.selection.length, 0);
});

test('bring forward and send backward change the paint order, undoably', () => {
  const ed = newEditor();
  ed.setStyle({ fill: '#123456' });
  ed.setTool('rect');
  drag(ed, [0, 0], [50, 50]);
  drag(ed, [10, 10], [60, 60]);
  drag(ed, [20, 20], [70, 70]);
  const [a, b, c] = ed.shapes().map((s) => s.id);
  ed.select([a]);
  ed.bringForward();
  assert.deepEqual(ed.shapes().map((s) => s.id), [b, a, c]);
  ed.bringForward();
  assert.deepEqual(ed.shapes().map((s) => s.id), [b, c, a]);
  ed.bringForward();
  assert.deepEqual(ed.shapes().map((s) => s.id), [b, c, a], 'already on top');
  ed.select([c]);
  ed.sendBackward();
  assert.deepEqual(ed.shapes().map((s) => s.id), [c, b, a]);
  ed.undo();
  assert.deepEqual(ed.shapes().map((s) => s.id), [b, c, a]);
  // The top shape is the one hit.
  assert.equal(ed.hitTest([25, 25]), a);
});

test('layers: hidden layers are not hit nor exported; the sketch layer is never exported', () => {
  const ed = newEditor();
  ed.setActiveLayer(SKETCH_LAYER);
  ed.setTool('line');
  drag(ed, [0, 0], [100, 100]);
  const sketch = only(ed);
  assert.equal(sketch.layer, SKETCH_LAYER);
  const second = ed.addLayer();
  ed.setTool('rect');
  ed.setStyle({ fill: '#00ff00' });
  drag(ed, [200, 200], [300, 300]);
  assert.equal(ed.shapes().at(-1).layer, second);
  let svg = ed.exportSvg();
  assert.match(svg, /<rect [^>]*fill="#00ff00"/);
  assert.doesNotMatch(svg, /<line/);
  assert.ok(ed.hitTest([250, 250]));
  ed.setLayerVisible(second, false);
  assert.equal(ed.hitTest([250, 250]), null);
  svg = ed.exportSvg();
  assert.doesNotMatch(svg, /<rect/);
  // Hiding a layer is a way of looking, not an edit: undo takes back the rectangle and
  // leaves the layer hidden; redo brings the rectangle back.
  ed.undo();
  assert.equal(ed.store.get(second).visible, false);
  assert.equal(ed.shapes().filter((s) => s.layer === second).length, 0);
  ed.redo();
  ed.setLayerVisible(second, true);
  assert.ok(ed.hitTest([250, 250]));
  // Layer order: moving the new layer below Layer 1 changes the paint order.
  ed.moveLayer(second, -1);
  assert.equal(ed.layers()[1].id, second);
});

test('annotation changes are undo steps like drawing changes', () => {
  const ed = newEditor();
  ed.loadAnnotations({ version: 1 });
  ed.setAnnotations({ version: 1, parts: { seat: { role: 'shading' } } });
  ed.setTool('rect');
  drag(ed, [0, 0], [10, 10]);
  ed.setAnnotations({ version: 1, parts: { seat: { role: 'shading', copies: 2 } } });
  assert.equal(ed.annotations().parts.seat.copies, 2);
  ed.undo();
  assert.equal(ed.annotations().parts.seat.copies, undefined);
  ed.undo();
  assert.equal(ed.shapes().length, 0);
  ed.undo();
  assert.deepEqual(ed.annotations(), { version: 1 });
  ed.redo();
  assert.equal(ed.annotations().parts.seat.role, 'shading');
});

test('the document round-trips, and a bad one is refused with the fault named', () => {
  const ed = newEditor();
  ed.setTool('roundrect');
  drag(ed, [0, 0], [100, 60]);
  ed.setTool('path');
  drag(ed, [0, 100], [100, 200]);
  const doc = JSON.parse(JSON.stringify(ed.toDocument()));
  const ed2 = newEditor();
  ed2.loadDocument(doc);
  assert.deepEqual(ed2.toDocument(), doc);
  assert.ok(!ed2.history.canUndo(), 'loading is not an undo step');
  assert.throws(() => ed2.loadDocument({ ...doc, version: 7 }), /version 7/);
  const bad = structuredClone(doc);
  bad.shapes[0].x = 'wide';
  assert.throws(() => ed2.loadDocument(bad), /shape .*: x must be a number/);
  assert.deepEqual(ed2.toDocument(), doc, 'a refused document changes nothing');
});

test('export: valid SVG with the shapes, their colours and the document size', () => {
  const ed = new Editor({ width: 360, height: 360 });
  ed.setStyle({ fill: '#c1694f', stroke: '#292f33', strokeWidth: 2 });
  for (const kind of ['line', 'arc', 'path', 'rect', 'ellipse', 'roundrect']) {
    ed.setTool(kind);
    drag(ed, [10, 10], [100, 80]);
  }
  const svg = ed.exportSvg({ title: 'chair <top>' });
  assert.match(svg, /viewBox="0 0 360 360"/);
  assert.match(svg, /<title>chair &lt;top&gt;<\/title>/);
  assert.equal((svg.match(/<line /g) || []).length, 1);
  assert.equal((svg.match(/<path /g) || []).length, 2);
  assert.equal((svg.match(/<rect /g) || []).length, 2);
  assert.equal((svg.match(/<ellipse /g) || []).length, 1);
  assert.match(svg, /<line [^>]*fill="none"/, 'a line is never filled');
  assert.match(svg, /<ellipse [^>]*fill="#c1694f" stroke="#292f33" stroke-width="2"/);
});

test('hit testing follows the geometry, not the bounding box', () => {
  const e = { kind: 'ellipse', x: 0, y: 0, w: 100, h: 100, style: { fill: '#000', stroke: '#000', strokeWidth: 1 } };
  assert.ok(hitTest(e, [50, 50], 1));
  assert.ok(!hitTest(e, [5, 5], 1), 'the corner of the box is outside the circle');
  const unfilled = { ...e, style: { fill: 'none', stroke: '#000', strokeWidth: 1 } };
  assert.ok(!hitTest(unfilled, [50, 50], 1));
  assert.ok(hitTest(unfilled, [100, 50], 1));
  assert.deepEqual(bounds(e), { x0: 0, y0: 0, x1: 100, y1: 100 });
});
