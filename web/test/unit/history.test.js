import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Store } from '../../app/src/core/store.js';
import { History, persistHistory, restoreHistory, historyKey } from '../../app/src/core/history.js';

/** localStorage as a Map, with an optional quota in characters. */
function memoryStorage(quota = Infinity) {
  const m = new Map();
  return {
    m,
    getItem: (k) => (m.has(k) ? m.get(k) : null),
    setItem: (k, v) => {
      if (v.length > quota) throw new Error('QuotaExceededError');
      m.set(k, v);
    },
    removeItem: (k) => m.delete(k),
  };
}

/** A store with an annotations record and two steps of history. */
function edited() {
  const store = new Store();
  store.put([{ id: 'annotations', type: 'annotations', data: { version: 2 } }], 'load');
  const h = new History(store);
  h.mark('lock');
  store.put([{ id: 'annotations', type: 'annotations', data: { version: 2, parts: { leg: { depth: 8 } } } }]);
  h.mark('copies');
  store.put([{ id: 'annotations', type: 'annotations', data: { version: 2, parts: { leg: { copies: 2 }, 'leg@0': { depth: 8 } } } }]);
  h.mark('shape');
  store.put([{ id: 'shape:1', type: 'shape', kind: 'rect' }]);
  return { store, h };
}

/** The same document as loaded again from the server after a reload. */
function reloaded(store) {
  const s = new Store();
  s.put(store.all(), 'load');
  return { store: s, h: new History(s) };
}

test('undo and redo survive a reload', () => {
  const { store, h } = edited();
  h.undo(); // the shape goes, and can be redone
  const storage = memoryStorage();
  const key = historyKey('/work/project', 'chair.svg');
  const p = persistHistory(h, storage, key);
  assert.equal(p.save(), true);
  p.dispose();
  const after = reloaded(store);
  assert.equal(restoreHistory(after.h, storage, key), true);
  assert.equal(after.h.canUndo(), true);
  assert.equal(after.h.canRedo(), true);
  assert.equal(after.h.redo(), 'shape');
  assert.ok(after.store.get('shape:1'));
  after.h.undo();
  assert.equal(after.h.undo(), 'copies');
  assert.deepEqual(after.store.get('annotations').data, { version: 2, parts: { leg: { depth: 8 } } });
  assert.equal(after.h.undo(), 'lock');
  assert.deepEqual(after.store.get('annotations').data, { version: 2 });
  assert.equal(after.h.canUndo(), false);
});

test('a history of another state is refused, not undone into nonsense', () => {
  const { store, h } = edited();
  const storage = memoryStorage();
  const key = historyKey('/p', 'chair.svg');
  persistHistory(h, storage, key).save();
  // The annotations changed outside the app since: the saved steps lead elsewhere.
  const other = reloaded(store);
  other.store.put([{ id: 'annotations', type: 'annotations', data: { version: 2, view: 'top' } }], 'load');
  assert.equal(restoreHistory(other.h, storage, key), false);
  assert.equal(other.h.canUndo(), false);
  // Another clipart's key has nothing; garbage is refused.
  assert.equal(restoreHistory(reloaded(store).h, storage, historyKey('/p', 'car.svg')), false);
  storage.setItem(key, '{"format": 1, "undos": "x"}');
  assert.equal(restoreHistory(reloaded(store).h, storage, key), false);
  storage.setItem(key, 'not json');
  assert.equal(restoreHistory(reloaded(store).h, storage, key), false);
});

test('the saved history is bounded: the oldest steps go first', () => {
  const store = new Store();
  const h = new History(store);
  for (let i = 0; i < 200; i++) {
    h.mark(`step ${i}`);
    store.put([{ id: `shape:${i}`, type: 'shape', pad: 'x'.repeat(200) }]);
  }
  const doc = h.toJSON(10_000);
  assert.ok(JSON.stringify(doc).length <= 10_000);
  assert.ok(doc.undos.length > 10 && doc.undos.length < 199, `${doc.undos.length}`);
  assert.equal(doc.undos[doc.undos.length - 1].name, 'step 198', 'the newest steps are kept');
  // A storage with a quota gets a smaller history rather than an error.
  const storage = memoryStorage(20_000);
  const p = persistHistory(h, storage, 'k');
  assert.equal(p.save(), true);
  assert.ok(storage.getItem('k').length <= 20_000);
  // What was kept restores and undoes.
  const again = reloaded(store);
  assert.equal(restoreHistory(again.h, storage, 'k'), true);
  assert.equal(again.h.undo(), 'step 199');
  assert.equal(again.store.get('shape:199'), undefined);
});

test('changes are saved a moment after they happen', async () => {
  const { h, store } = edited();
  const storage = memoryStorage();
  const p = persistHistory(h, storage, 'k', { delay: 5 });
  store.put([{ id: 'shape:2', type: 'shape', kind: 'line' }]);
  assert.equal(p.pending(), true);
  await new Promise((r) => setTimeout(r, 30));
  assert.equal(p.pending(), false);
  assert.ok(storage.getItem('k').includes('shape:2'));
  p.dispose();
});

test('annotations the server refused come back with the history after a reload', () => {
  const { store, h } = edited();
  const storage = memoryStorage();
  persistHistory(h, storage, 'k').save();
  // The last annotation change was refused, so the reload brings the ones before it.
  const after = reloaded(store);
  const refused = store.get('annotations').data;
  after.store.put([{ id: 'annotations', type: 'annotations', data: { version: 2, parts: { leg: { depth: 8 } } } }], 'load');
  const sources = [];
  after.store.listen((_, source) => sources.push(source));
  assert.equal(restoreHistory(after.h, storage, 'k', { adopt: ['annotations'] }), true);
  assert.deepEqual(after.store.get('annotations').data, refused, 'the history\'s annotations are back');
  assert.deepEqual(sources, ['restore'], 'not a new undo step, and sent on by the app');
  assert.equal(after.h.undo(), 'shape');
  assert.equal(after.h.undo(), 'copies');
  assert.deepEqual(after.store.get('annotations').data, { version: 2, parts: { leg: { depth: 8 } } });
  // Without `adopt` the same history is refused.
  const strict = reloaded(store);
  strict.store.put([{ id: 'annotations', type: 'annotations', data: { version: 2 } }], 'load');
  assert.equal(restoreHistory(strict.h, storage, 'k'), false);
  // Annotations changed elsewhere (a state the history never passed through) are not
  // overwritten: the history is refused.
  const edited2 = reloaded(store);
  edited2.store.put([{ id: 'annotations', type: 'annotations', data: { version: 2, view: 'top' } }], 'load');
  assert.equal(restoreHistory(edited2.h, storage, 'k', { adopt: ['annotations'] }), false);
  assert.deepEqual(edited2.store.get('annotations').data, { version: 2, view: 'top' });
});
