import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as S from '../../app/src/core/suggestions.js';
import { setRole, setCopies, setView } from '../../app/src/core/annotations.js';
import { Editor } from '../../app/src/core/editor.js';

// As `POST /api/build` sends them (the values are made up; the model is retrained often).
const VIEW = { key: 'view', value: 'right', confidence: 0.87, source: 'learned', applied: true };
const SHADING = { part: 'path3', key: 'role', value: 'shading', confidence: 0.934, source: 'learned', applied: true };
const COPIES = { part: 'path5', key: 'copies', value: 2, confidence: 0.71, source: 'learned', applied: false };
const ALL = [VIEW, SHADING, COPIES];

test('a suggestion in words a designer reads, with its confidence', () => {
  assert.equal(S.describe(SHADING), 'shading (highlight or shadow)');
  assert.equal(S.describe(SHADING, { shade: 'highlight' }), 'shading (highlight)');
  assert.equal(S.describe(SHADING, { shade: 'shadow' }), 'shading (shadow)');
  assert.equal(S.describe(COPIES), '2 copies');
  assert.equal(S.describe({ ...COPIES, value: 1 }), '1 copy');
  assert.equal(S.describe(VIEW), 'drawn from the right');
  assert.equal(S.describe({ ...VIEW, value: 'top' }), 'drawn from the top');
  assert.equal(S.percent(0.934), '93%');
  assert.equal(S.percent(0.87), '87%');
  assert.equal(S.percent(1.2), '100%');
  assert.equal(S.percent(NaN), '0%');
  for (const s of ALL) assert.ok(S.explain(s).length > 10);
});

test('highlight or shadow: the fill against the fill painted under it', () => {
  assert.equal(S.shadeKind('#ffffff', '#c1694f'), 'highlight');
  assert.equal(S.shadeKind('#662113', '#c1694f'), 'shadow');
  assert.equal(S.shadeKind('#fff', '#000'), 'highlight');
  assert.equal(S.shadeKind('#abc', '#abc'), null);
  assert.equal(S.shadeKind(null, '#000'), null);
  assert.equal(S.shadeKind('url(#g)', '#000'), null);
  const parts = [{ id: 'body', fill: '#c1694f' }, { id: 'window', fill: '#88c9f9' }, { id: 'glint', fill: '#ffffff' }, { id: 'far', fill: '#000' }];
  const boxes = new Map([
    ['body', { x0: 0, y0: 0, x1: 100, y1: 50 }],
    ['window', { x0: 10, y0: 10, x1: 40, y1: 30 }],
    ['glint', { x0: 20, y0: 15, x1: 24, y1: 19 }],
    ['far', { x0: 200, y0: 200, x1: 210, y1: 210 }],
  ]);
  assert.equal(S.fillUnder(parts, 'glint', boxes), '#88c9f9', 'the top-most part under it');
  assert.equal(S.fillUnder(parts, 'window', boxes), '#c1694f');
  assert.equal(S.fillUnder(parts, 'body', boxes), null, 'nothing is painted before the first part');
  assert.equal(S.fillUnder(parts, 'far', boxes), null, 'nothing under it');
  assert.equal(S.fillUnder(parts, 'nope', boxes), null);
});

test('accepting writes the suggested value explicitly', () => {
  const a = { version: 1, parts: { path3: { thickness: 2 } } };
  const role = S.decide(a, SHADING, 'accept');
  assert.deepEqual(role.annotations, { version: 2, parts: { path3: { thickness: 2, role: 'shading' } } });
  assert.match(role.name, /^accept shading/);
  assert.deepEqual(S.decide(a, COPIES, 'accept').annotations.parts.path5, { copies: 2 });
  assert.equal(S.decide(a, VIEW, 'accept').annotations.view, 'right');
  // A suggested front view is written too: `front` is then the user's, not the model's.
  assert.equal(S.decide(a, { ...VIEW, value: 'front' }, 'accept').annotations.view, 'front');
  assert.deepEqual(a, { version: 1, parts: { path3: { thickness: 2 } } }, 'the input is not changed');
});

test('rejecting writes the opposite explicitly; a suggested front view is left', () => {
  const a = { version: 1 };
  assert.deepEqual(S.decide(a, SHADING, 'reject').annotations, { version: 2, parts: { path3: { role: 'geometry' } } });
  assert.deepEqual(S.decide(a, COPIES, 'reject').annotations, { version: 2, parts: { path5: { copies: 1 } } });
  assert.deepEqual(S.decide(a, VIEW, 'reject').annotations, { version: 2, view: 'front' });
  assert.equal(S.decide(a, { ...VIEW, value: 'front' }, 'reject'), null);
  assert.equal(S.rejectable({ ...VIEW, value: 'front' }), false);
  assert.equal(S.rejectable(VIEW), true);
  // Rejecting copies drops the locks of the copies that are gone, as setting 1 does.
  const locked = setCopies({ version: 1, parts: { 'path5@1': { depth: 3 } } }, [], 1);
  assert.deepEqual(S.decide(locked, COPIES, 'reject').annotations.parts, { path5: { copies: 1 } });
});

test('explicit defaults are written only when asked', () => {
  assert.deepEqual(setRole({ version: 1 }, ['a'], 'geometry'), { version: 2 });
  assert.deepEqual(setRole({ version: 1 }, ['a'], 'geometry', { explicit: true }).parts, { a: { role: 'geometry' } });
  assert.deepEqual(setCopies({ version: 1 }, ['a'], 1), { version: 2 });
  assert.deepEqual(setCopies({ version: 1 }, ['a'], 1, { explicit: true }).parts, { a: { copies: 1 } });
  assert.equal(setView({ version: 1 }, 'front').view, undefined);
  assert.equal(setView({ version: 1 }, 'front', { explicit: true }).view, 'front');
  assert.equal(setView({ version: 1, view: 'top' }, null).view, undefined, 'no view: the guide chooses');
});

test('suggestions about keys the annotations set are no longer open', () => {
  assert.deepEqual(S.open(ALL, { version: 1 }), ALL);
  const a = { version: 1, view: 'front', parts: { path3: { role: 'geometry' }, path5: { thickness: 1 } } };
  assert.deepEqual(S.open(ALL, a), [COPIES]);
  assert.equal(S.said(a, SHADING), true);
  assert.equal(S.said(a, COPIES), false);
  assert.deepEqual(S.open(null, a), []);
  assert.equal(S.find(ALL, { version: 1 }, null, 'view'), VIEW);
  assert.equal(S.find(ALL, { version: 1 }, 'path3', 'role'), SHADING);
  assert.equal(S.find(ALL, a, 'path3', 'role'), null);
  assert.equal(S.keyOf(SHADING), 'path3#role');
  assert.equal(S.keyOf(VIEW), '#view');
  const marks = S.byPart(ALL, { version: 1 });
  assert.deepEqual(marks.get('path3'), { role: { value: 'shading', applied: true } });
  assert.deepEqual(marks.get('path5'), { copies: { value: 2, applied: false } });
  assert.equal(marks.size, 2);
});

test('accept and reject in the editor are one undo step each', () => {
  const ed = new Editor({ width: 512, height: 512 });
  ed.loadAnnotations({ version: 1, parts: { path1: { depth: 2 } } });
  const start = ed.annotations();
  assert.equal(ed.history.canUndo(), false);
  assert.equal(ed.decideSuggestion(SHADING, 'accept'), true);
  assert.equal(ed.annotations().parts.path3.role, 'shading');
  assert.equal(ed.decideSuggestion(COPIES, 'reject'), true);
  assert.equal(ed.annotations().parts.path5.copies, 1);
  assert.equal(ed.decideSuggestion({ ...VIEW, value: 'front' }, 'reject'), false, 'nothing to write');
  assert.equal(ed.decideSuggestion(VIEW, 'accept'), true);
  assert.deepEqual(S.open(ALL, ed.annotations()), []);
  assert.equal(ed.undo(), 'accept drawn from the right');
  assert.equal(ed.annotations().view, undefined);
  assert.equal(ed.undo(), 'reject 2 copies for path5');
  assert.equal(ed.annotations().parts.path5, undefined);
  assert.deepEqual(S.open(ALL, ed.annotations()).map(S.keyOf), ['#view', 'path5#copies']);
  ed.undo();
  assert.deepEqual(ed.annotations(), start);
  assert.equal(ed.history.canUndo(), false);
  ed.redo();
  ed.redo();
  assert.deepEqual(ed.annotations().parts, { path1: { depth: 2 }, path3: { role: 'shading' }, path5: { copies: 1 } });
});
