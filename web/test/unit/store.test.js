import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Store, squashDiffs, reverseDiff, emptyDiff } from '../../app/src/core/store.js';
import { History } from '../../app/src/core/history.js';

const rec = (id, v) => ({ id, type: 'shape', v });

test('put, update and remove report diffs with the records before and after', () => {
  const s = new Store();
  const seen = [];
  s.listen((d, src) => seen.push([d, src]));
  s.put([rec('a', 1)]);
  s.put([rec('a', 2)]);
  s.put([rec('a', 2)]); // unchanged: no diff
  s.remove(['a']);
  assert.equal(seen.length, 3);
  assert.deepEqual(seen[0][0].added.a, rec('a', 1));
  assert.deepEqual(seen[1][0].updated.a, [rec('a', 1), rec('a', 2)]);
  assert.deepEqual(seen[2][0].removed.a, rec('a', 2));
  assert.equal(seen[0][1], 'user');
});

test('records are frozen copies', () => {
  const s = new Store();
  const r = rec('a', 1);
  s.put([r]);
  r.v = 99;
  assert.equal(s.get('a').v, 1);
  assert.throws(() => {
    s.get('a').v = 5;
  });
});

test('a transaction reaches listeners as one squashed diff', () => {
  const s = new Store();
  const seen = [];
  s.listen((d) => seen.push(d));
  s.transact(() => {
    s.put([rec('a', 1)]);
    s.put([rec('a', 2)]);
    s.put([rec('b', 1)]);
    s.remove(['b']);
  });
  assert.equal(seen.length, 1);
  assert.deepEqual(Object.keys(seen[0].added), ['a']);
  assert.equal(seen[0].added.a.v, 2);
  assert.deepEqual(seen[0].removed, {});
});

test('squash: removed then added back unchanged is no change; reverse undoes', () => {
  const a = rec('a', 1);
  const d1 = { ...emptyDiff(), removed: { a } };
  const d2 = { ...emptyDiff(), added: { a } };
  assert.deepEqual(squashDiffs(d1, d2), emptyDiff());
  const up = { ...emptyDiff(), updated: { a: [a, rec('a', 2)] } };
  assert.deepEqual(reverseDiff(up).updated.a, [rec('a', 2), a]);
  const gone = squashDiffs(up, { ...emptyDiff(), removed: { a: rec('a', 2) } });
  assert.deepEqual(gone.removed.a, a, 'updated then removed keeps the first record');
});

test('history: one undo reverts everything since the last mark; redo replays it', () => {
  const s = new Store();
  const h = new History(s);
  h.mark('create');
  s.put([rec('a', 1)]);
  s.put([rec('a', 2)]);
  h.mark('move');
  s.put([rec('a', 3)]);
  s.put([rec('a', 4)]);
  assert.equal(h.undo(), 'move');
  assert.equal(s.get('a').v, 2);
  assert.equal(h.undo(), 'create');
  assert.equal(s.get('a'), undefined);
  assert.equal(h.undo(), null);
  assert.equal(h.redo(), 'create');
  assert.equal(s.get('a').v, 2);
  assert.equal(h.redo(), 'move');
  assert.equal(s.get('a').v, 4);
  assert.equal(h.redo(), null);
});

test('history: a new change clears redo; bail reverts the open entry and forgets it', () => {
  const s = new Store();
  const h = new History(s);
  h.mark('one');
  s.put([rec('a', 1)]);
  h.mark('two');
  s.put([rec('a', 2)]);
  h.undo();
  assert.ok(h.canRedo());
  s.put([rec('b', 1)]);
  assert.ok(!h.canRedo());
  h.mark('drag');
  s.put([rec('b', 2)]);
  s.put([rec('b', 3)]);
  h.bail();
  assert.equal(s.get('b').v, 1);
  assert.ok(!h.canRedo());
  h.undo(); // the b creation (squashed into the entry after the undo)
  assert.equal(s.get('b'), undefined);
});

test('history ignores undo, redo and load changes', () => {
  const s = new Store();
  const h = new History(s);
  s.put([rec('x', 1)], 'load');
  assert.ok(!h.canUndo());
});
