// The canvas core without a DOM: snapping to the scaffold and to shapes, point editing,
// the point tool, copy/paste/duplicate, view changes out of the undo history, the export
// in the clipart's units, the zoom, and the drawing steps.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Editor } from '../../app/src/core/editor.js';
import { parseScaffold, parsePathData, placeScaffold, meetTransform, buildSnapIndex } from '../../app/src/core/snap.js';
import { editPoints, movePoint, arcToPath, isSmooth } from '../../app/src/core/points.js';
import { outline } from '../../app/src/core/shapes.js';
import { planSteps } from '../../app/src/core/steps.js';
import { fitView, zoomAbout, panBy, zoomOf } from '../../app/src/core/viewport.js';

function drag(ed, from, to, mods = {}, steps = 5) {
  ed.pointerDown(from, mods);
  for (let i = 1; i <= steps; i++) {
    const t = i / steps;
    ed.pointerMove([from[0] + (to[0] - from[0]) * t, from[1] + (to[1] - from[1]) * t], mods);
  }
  ed.pointerUp(to, mods);
}
const newEditor = () => new Editor({ width: 512, height: 512 });
const near = (a, b, eps = 1e-6) => Math.abs(a - b) <= eps;

// What the renderer writes (crates/render, svg.rs): defs with the inset clip, the
// underpaint and its strips (not part edges), one group per visible instance.
const SCAFFOLD = `<svg xmlns="http://www.w3.org/2000/svg" width="512" height="256" viewBox="0 -10 40 20">
<title>ClipFlip scaffold, top view</title>
<defs><clipPath id="clipflip-inset"><path d="M0 0L99 0L99 99Z"/></clipPath></defs>
<path id="clipflip-underpaint" fill="#874a37" d="M-5 -5L50 -5L50 5Z"/>
<g id="clipflip-underpaints" clip-path="url(#clipflip-inset)">
<path data-instance="seat" fill="#874a37" d="M1 1L2 1L2 2Z"/>
</g>
<g id="seat"><path fill="#d99e82" d="M0 -10L40 -10L40 10L0 10Z"/></g>
<g id="leg/0"><path fill="#a4523a" d="M2 2h4v4h-4z M30 2L34 2L34 6L30 6Z"/></g>
<path fill="none" stroke="#000" d="M0 -10L40 -10"/>
</svg>`;

test('the scaffold SVG: instances and their outlines, without the underpaint', () => {
  const g = parseScaffold(SCAFFOLD);
  assert.deepEqual(g.viewBox, { x: 0, y: -10, w: 40, h: 20 });
  assert.deepEqual(g.instances, ['seat', 'leg/0']);
  const seat = g.polylines.filter((p) => p.instance === 'seat');
  assert.equal(seat.length, 1, 'the underpaint strip tagged seat is not an outline');
  assert.deepEqual(seat[0].points, [[0, -10], [40, -10], [40, 10], [0, 10]]);
  assert.equal(seat[0].closed, true);
  const legs = g.polylines.filter((p) => p.instance === 'leg/0');
  assert.equal(legs.length, 2);
  assert.deepEqual(legs[0].points, [[2, 2], [6, 2], [6, 6], [2, 6]], 'relative h/v commands');
  // The top-level outline stroke is kept (its edges are the model's visible edges).
  assert.ok(g.polylines.some((p) => p.instance === null && !p.closed));
  assert.ok(!g.polylines.some((p) => p.points.some(([x]) => x === 99 || x === -5)), 'defs and underpaint left out');
});

test('path data: curves flattened through their ends, arcs to their end', () => {
  const [p] = parsePathData('M0 0C0 10 10 10 10 0Q15 -5 20 0A5 5 0 0 1 30 0');
  assert.deepEqual(p.points[0], [0, 0]);
  assert.ok(p.points.some((q) => near(q[0], 10) && near(q[1], 0)));
  assert.deepEqual(p.points.at(-1), [30, 0]);
  assert.equal(parsePathData('M1e1 2.5e0l-1-1').at(0).points[1][0], 9);
});

test('the scaffold is placed like the <image> that shows it (xMidYMid meet)', () => {
  // A 40×20 image in a 512×512 box: scale 12.8, centred vertically.
  const t = meetTransform({ x: 0, y: -10, w: 40, h: 20 }, { x: 0, y: 0, w: 512, h: 512 });
  assert.ok(near(t.k, 12.8));
  const lines = placeScaffold(parseScaffold(SCAFFOLD), { x: 0, y: 0, w: 512, h: 512 });
  const seat = lines.find((p) => p.instance === 'seat');
  assert.deepEqual(seat.points[0], [0, 128]);
  assert.deepEqual(seat.points[2], [512, 384]);
});

test('snapping prefers vertices and midpoints, then edges; nothing out of reach', () => {
  const lines = placeScaffold(parseScaffold(SCAFFOLD), { x: 0, y: 0, w: 512, h: 512 });
  const index = buildSnapIndex(lines, [], 8);
  assert.deepEqual(index.snap([3, 131], 8), { point: [0, 128], kind: 'vertex', source: 'scaffold', instance: 'seat', shape: undefined });
  assert.equal(index.snap([258, 126], 8).kind, 'midpoint');
  assert.deepEqual(index.snap([258, 126], 8).point, [256, 128]);
  const e = index.snap([100, 131], 8);
  assert.equal(e.kind, 'edge');
  assert.deepEqual(e.point, [100, 128]);
  assert.equal(index.snap([100, 200], 8), null);
});

test('drawing snaps to the scaffold and to earlier shapes, marks the snap, and Ctrl or the toggle turns it off', () => {
  const ed = newEditor();
  ed.setScaffoldLines(placeScaffold(parseScaffold(SCAFFOLD), { x: 0, y: 0, w: 512, h: 512 }));
  ed.setTool('rect');
  ed.pointerDown([4, 125]);
  assert.deepEqual(ed.snapHit?.point, [0, 128], 'the marker shows the snap under the pointer');
  for (const p of [[100, 200], [300, 300], [509, 381]]) ed.pointerMove(p);
  ed.pointerUp([509, 381]);
  const r = ed.shapes()[0];
  assert.deepEqual([r.x, r.y, r.w, r.h], [0, 128, 512, 256], 'both corners on scaffold vertices');
  assert.equal(ed.snapHit, null, 'no marker after the gesture');
  // A line from the rectangle's corner: snapped to the shape (a vertex), not to the scaffold's edge.
  ed.setTool('line');
  ed.setScaffoldLines([]);
  drag(ed, [511, 130], [600, 300]);
  const l = ed.shapes()[1];
  assert.deepEqual([l.x1, l.y1], [512, 128]);
  // The shape being drawn does not snap to itself: its end is free.
  assert.deepEqual([l.x2, l.y2], [600, 300]);
  // Ctrl held: no snapping.
  drag(ed, [511, 130], [650, 330], { ctrl: true });
  assert.deepEqual([ed.shapes()[2].x1, ed.shapes()[2].y1], [511, 130]);
  ed.setSnapping(false);
  drag(ed, [511, 130], [650, 330]);
  assert.deepEqual([ed.shapes()[3].x1, ed.shapes()[3].y1], [511, 130]);
});

test('snap distance is in screen pixels: zoomed in, the same document distance is out of reach', () => {
  const ed = newEditor();
  ed.setScaffoldLines([{ points: [[0, 0], [100, 0]], closed: false, instance: 'a' }]);
  ed.setTool('line');
  ed.pixelSize = 0.1; // zoomed in 10×: 8 px are 0.8 units
  drag(ed, [20, 3], [20, 60]);
  assert.deepEqual([ed.shapes()[0].x1, ed.shapes()[0].y1], [20, 3]);
  ed.pixelSize = 1;
  drag(ed, [50, 3], [50, 60]);
  assert.deepEqual([ed.shapes()[1].x1, ed.shapes()[1].y1], [50, 0]);
});

test('point editing: line ends, arc handles (the arc becomes a curve of the same shape), curve anchors carry their handles', () => {
  const line = { id: 'l', type: 'shape', kind: 'line', x1: 0, y1: 0, x2: 10, y2: 0 };
  assert.deepEqual(editPoints(line).map((p) => p.key), ['p1', 'p2']);
  const moved = movePoint(line, 'p2', [20, 5]);
  assert.deepEqual([moved.x1, moved.y1, moved.x2, moved.y2], [0, 0, 20, 5]);

  const arc = { id: 'a', type: 'shape', kind: 'arc', x1: 0, y1: 0, x2: 10, y2: 10, flip: false };
  const asPath = arcToPath(arc);
  const a = outline(arc).points, b = outline(asPath).points;
  // The cubic is the quarter ellipse to within 0.03 % of its radius.
  for (const q of b) {
    const d = Math.min(...a.map((p) => Math.hypot(p[0] - q[0], p[1] - q[1])));
    assert.ok(d < 0.5 * (10 / 24), `${q} off the arc by ${d}`);
  }
  const bent = movePoint(arc, 'h1', [0, 8]);
  assert.equal(bent.kind, 'path');
  assert.deepEqual(bent.curves[0].slice(0, 2), [0, 8]);
  assert.deepEqual(bent.start, [0, 0]);

  const curve = { id: 'c', type: 'shape', kind: 'path', start: [0, 0], curves: [[0, 5, 5, 10, 10, 10], [15, 10, 20, 5, 20, 0]], closed: false };
  assert.deepEqual(editPoints(curve).filter((p) => p.kind === 'anchor').map((p) => p.key), ['a0', 'a1', 'a2']);
  const m = movePoint(curve, 'a1', [10, 20]);
  assert.deepEqual(m.curves[0], [0, 5, 5, 20, 10, 20], 'the anchor and its incoming handle');
  assert.deepEqual(m.curves[1].slice(0, 2), [15, 20], 'its outgoing handle');
  // The joint at a1 is smooth (handles at (5,10) and (15,10)): dragging one turns the other.
  assert.ok(isSmooth([10, 10], [5, 10], [15, 10]));
  const h = movePoint(curve, 'c0.2', [10, 5]);
  assert.ok(near(h.curves[1][0], 10) && near(h.curves[1][1], 15), `opposite handle ${h.curves[1].slice(0, 2)}`);
  // Alt breaks the joint: the other handle stays.
  const broken = movePoint(curve, 'c0.2', [10, 5], { breakJoint: true });
  assert.deepEqual(broken.curves[1].slice(0, 2), [15, 10]);
  // A closed curve's first anchor is also its last.
  const closed = { ...curve, curves: [[0, 5, 5, 10, 10, 10], [15, 10, 5, -5, 0, 0]], closed: true };
  assert.equal(editPoints(closed).filter((p) => p.kind === 'anchor').length, 2);
  const c2 = movePoint(closed, 'a0', [1, 1]);
  assert.deepEqual(c2.start, [1, 1]);
  assert.deepEqual(c2.curves[1].slice(4), [1, 1]);
});

test('the point tool: click selects a curve, dragging an anchor moves it (snapped) as one undo step, Escape puts it back', () => {
  const ed = newEditor();
  ed.setTool('line');
  drag(ed, [100, 100], [200, 100]);
  ed.setTool('rect');
  drag(ed, [300, 300], [400, 400]);
  const [line, rect] = ed.shapes();
  ed.setTool('points');
  ed.pointerDown([150, 100]);
  ed.pointerUp([150, 100]);
  assert.deepEqual(ed.selection, [line.id]);
  // Drag the line's end next to the rectangle's corner: it lands on the corner.
  drag(ed, [200, 100], [297, 303]);
  let l = ed.store.get(line.id);
  assert.deepEqual([l.x2, l.y2], [300, 300]);
  assert.deepEqual([l.x1, l.y1], [100, 100]);
  ed.undo();
  l = ed.store.get(line.id);
  assert.deepEqual([l.x2, l.y2], [200, 100]);
  // Escape during a drag.
  ed.pointerDown([200, 100]);
  ed.pointerMove([230, 140]);
  ed.pointerMove([250, 160]);
  assert.ok(ed.keyDown('Escape'));
  ed.pointerUp([250, 160]);
  l = ed.store.get(line.id);
  assert.deepEqual([l.x2, l.y2], [200, 100]);
  // A box is not point-edited: clicking it selects nothing.
  ed.pointerDown([300, 350]);
  ed.pointerUp([300, 350]);
  assert.deepEqual(ed.selection, []);
  assert.ok(ed.store.get(rect.id));
  // Delete removes the shape being edited, as one undo step.
  ed.select([line.id]);
  assert.ok(ed.keyDown('Delete'));
  assert.equal(ed.store.get(line.id), undefined);
  ed.undo();
  assert.ok(ed.store.get(line.id));
});

test('copy, paste, duplicate, cut: new shapes beside the originals, each one undo step', () => {
  const ed = newEditor();
  ed.setTool('rect');
  drag(ed, [10, 10], [50, 50]);
  const [orig] = ed.shapes();
  ed.setTool('select');
  ed.select([orig.id]);
  assert.ok(ed.keyDown('c', { ctrl: true }));
  assert.ok(ed.keyDown('v', { ctrl: true }));
  assert.equal(ed.shapes().length, 2);
  const pasted = ed.shapes()[1];
  assert.notEqual(pasted.id, orig.id);
  assert.deepEqual([pasted.x, pasted.y, pasted.w, pasted.h], [20, 20, 40, 40]);
  assert.deepEqual(ed.selection, [pasted.id], 'the paste is selected');
  ed.keyDown('v', { ctrl: true });
  assert.deepEqual([ed.shapes()[2].x, ed.shapes()[2].y], [30, 30], 'a second paste lands further away');
  ed.undo();
  ed.undo();
  assert.equal(ed.shapes().length, 1);
  ed.select([orig.id]);
  assert.ok(ed.keyDown('d', { ctrl: true }));
  assert.equal(ed.shapes().length, 2);
  assert.deepEqual(ed.shapes()[1].style, orig.style);
  ed.select([orig.id]);
  ed.keyDown('x', { ctrl: true });
  assert.equal(ed.shapes().length, 1);
  ed.keyDown('v', { ctrl: true });
  assert.equal(ed.shapes().length, 2);
  ed.undo();
  ed.undo();
  assert.equal(ed.shapes().length, 2, 'undo of the paste, then of the cut');
  assert.ok(ed.store.get(orig.id));
});

test('showing, hiding and reordering layers are not undo steps, but are changes to save', () => {
  const ed = newEditor();
  const sources = [];
  ed.store.listen((_d, source) => sources.push(source));
  ed.setTool('rect');
  drag(ed, [10, 10], [50, 50]);
  const second = ed.addLayer();
  ed.setLayerVisible('layer:1', false);
  ed.moveLayer(second, -1);
  assert.deepEqual(sources.slice(-2), ['view', 'view']);
  assert.equal(ed.undo(), 'add-layer', 'undo skips the view changes');
  assert.equal(ed.store.get('layer:1').visible, false);
  assert.equal(ed.undo(), 'rect');
  assert.equal(ed.shapes().length, 0);
  // Undoing a rename of a layer hidden since does not show it again, nor move it.
  const third = ed.addLayer();
  ed.renameLayer(third, 'Trace');
  ed.setLayerVisible(third, false);
  ed.moveLayer(third, -1);
  const index = ed.store.get(third).index;
  assert.equal(ed.undo(), 'rename-layer');
  assert.equal(ed.store.get(third).name, 'Layer 2');
  assert.equal(ed.store.get(third).visible, false);
  assert.equal(ed.store.get(third).index, index);
  ed.redo();
  assert.equal(ed.store.get(third).name, 'Trace');
  assert.equal(ed.store.get(third).visible, false);
});

test('the export is in the clipart’s units: its viewBox and size, shapes and strokes scaled', () => {
  const ed = new Editor({ width: 512, height: 256 });
  ed.frame = { x: 2, y: 4, w: 40, h: 20, width: 40, height: 20 };
  ed.setStyle({ fill: '#c1694f', strokeWidth: 2.56 });
  ed.setTool('rect');
  drag(ed, [0, 0], [256, 128]);
  const svg = ed.exportSvg();
  assert.match(svg, /width="40" height="20" viewBox="2 4 40 20"/);
  assert.match(svg, /<rect x="2" y="4" width="20" height="10" [^>]*stroke-width="0.2"/);
  ed.frame = null;
  assert.match(ed.exportSvg(), /viewBox="0 0 512 256"/);
});

test('zoom about the pointer keeps that point still; pan moves the view; the zoom is bounded', () => {
  const fit = fitView(512, 512);
  const z = zoomAbout(fit, [100, 100], 2, fit);
  assert.ok(near(zoomOf(z, fit), 2));
  // The point keeps its place in the view: (p − x) / w is unchanged.
  assert.ok(near((100 - z.x) / z.w, (100 - fit.x) / fit.w));
  const p = panBy(z, 10, -5);
  assert.deepEqual([p.x - z.x, p.y - z.y], [-10, 5]);
  assert.ok(zoomOf(zoomAbout(fit, [0, 0], 1e6, fit), fit) <= 64);
});

test('drawing steps: hidden instances skipped, strips drawn with their part', () => {
  // The chair's spindle, its shadow strip, a leg hidden from the top, the seat.
  const parts = [
    { id: 'spindle', bbox: [16, 9, 18, 22] },
    { id: 'strip', bbox: [16, 10, 18, 11] },
    { id: 'leg', bbox: [5, 23, 9, 36] },
    { id: 'seat', bbox: [3, 20, 32, 26] },
    { id: 'back', bbox: [3, 0, 32, 22] },
    { id: 'knob', bbox: [10, 5, 12, 7] },
  ];
  const instances = [
    { id: 'back', part: 'back', z: -10, d: 2 },
    { id: 'spindle', part: 'spindle', z: 0, d: 2.4 },
    { id: 'strip', part: 'strip', z: 1.9, d: 0.9 },
    { id: 'leg', part: 'leg', z: 0, d: 4.8 },
    { id: 'seat', part: 'seat', z: 0, d: 26 },
    { id: 'knob', part: 'knob', z: -8.5, d: 1 },
  ];
  const server = [['back'], ['leg'], ['spindle'], ['seat'], ['strip'], ['knob']];
  const steps = planSteps(server, { visible: new Set(['back', 'spindle', 'strip', 'seat', 'knob']), instances, parts, size: 36 });
  // The knob on the back does not span it: a detail with a step of its own, not a strip.
  assert.deepEqual(steps.map((s) => s.ids), [['back'], ['spindle', 'strip'], ['seat'], ['knob']]);
  assert.deepEqual(steps.map((s) => s.server), [0, 2, 3, 5], 'each step names its host’s scaffold');
  // The back is far behind the spindle: not a strip of it although its box holds it.
  assert.ok(!steps[0].ids.includes('spindle'));
  // Without visibility every instance has a step (strips still merged).
  assert.equal(planSteps(server, { instances, parts, size: 36 }).length, 5);
});

test('a move snaps the selection’s point nearest to the grab onto the scaffold; Ctrl moves free', () => {
  const ed = newEditor();
  ed.setScaffoldLines([{ points: [[200, 200], [300, 200], [300, 300], [200, 300]], closed: true, instance: 'seat' }]);
  ed.setSnapping(false);
  ed.setTool('rect');
  drag(ed, [10, 10], [60, 40]);
  ed.setSnapping(true);
  const id = ed.shapes()[0].id;
  ed.setTool('select');
  // Grab its bottom edge near the bottom-left corner (10, 40) (the corners themselves are
  // resize handles) and move it so that corner comes within 4 units of (200, 200).
  drag(ed, [20, 40], [207, 198]);
  let r = ed.store.get(id);
  assert.deepEqual([r.x, r.y + r.h], [200, 200], 'the corner is on the scaffold’s corner');
  assert.deepEqual([r.w, r.h], [50, 30], 'moved, not resized');
  ed.undo();
  drag(ed, [20, 40], [207, 198], { ctrl: true });
  r = ed.store.get(id);
  assert.deepEqual([r.x, r.y + r.h], [197, 198]);
});

test('the scaffold index is kept while shapes change; snaps prefer points across both', () => {
  const ed = newEditor();
  ed.setScaffoldLines([{ points: [[0, 0], [100, 0]], closed: false, instance: 'a' }]);
  const [scaffold] = ed.snapIndexes();
  ed.setTool('line');
  drag(ed, [50, 40], [52, 4], { ctrl: true });
  assert.equal(ed.snapIndexes()[0], scaffold, 'not rebuilt for a new shape');
  // Near the line's end (52, 4) its vertex wins over the scaffold's midpoint (50, 0);
  // away from it, the scaffold's edge.
  assert.equal(ed.snapHitAt([52, 3]).kind, 'vertex');
  assert.equal(ed.snapHitAt([20, 3]).kind, 'edge');
});

test('a resize snaps the dragged handle onto the scaffold', () => {
  const ed = newEditor();
  ed.setScaffoldLines([{ points: [[200, 200], [300, 200], [300, 300], [200, 300]], closed: true, instance: 'seat' }]);
  ed.setSnapping(false);
  ed.setTool('rect');
  drag(ed, [100, 100], [150, 150]);
  ed.setSnapping(true);
  const id = ed.shapes()[0].id;
  ed.setTool('select');
  drag(ed, [150, 150], [196, 203]);
  const r = ed.store.get(id);
  assert.deepEqual([r.x, r.y, r.x + r.w, r.y + r.h], [100, 100, 200, 200]);
});

