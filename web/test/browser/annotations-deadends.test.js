// Issue 14 in Chromium against a real `clipflip serve`: annotations that used to dead-end.
// A sofa's arms and base marked one surface build (the default paint order gives way);
// parts are renamed, and hovering a name highlights the part everywhere; a part's default
// paint-order pairs are listed and flipped or dropped; a depth lock stays with its copy;
// a change that cannot be built keeps the last good scaffold, names what is at fault in
// the user's words, reverts in one click, and undo survives a reload; "Drawn from" is
// always there.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { projectFolder, startServer, launchBrowser, screenshotPath } from './harness.js';

const dir = projectFolder({ 'sofa.svg': 'fixtures/annotations/sofa.svg' });
let server;
let context;
let page;

const onDisk = () => JSON.parse(readFileSync(join(dir, 'sofa.annotations.json'), 'utf8'));
const response = (path, method) => page.waitForResponse((r) => r.url().includes(path) && r.request().method() === method);
const part = (id) => page.locator(`#reference path.part[data-id="${id}"]`);

async function open(url) {
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]');
  await page.waitForFunction(() => window.clipflip.layout !== null, null, { timeout: 20_000 });
}

/** Clicks `button` and waits for the annotation PUT (status returned) and, when it is saved, the build. */
async function change(action, { build = true } = {}) {
  const put = response('/api/annotations', 'PUT');
  const built = build ? response('/api/build', 'POST') : null;
  await action();
  const status = (await put).status();
  const b = built && status === 200 ? (await built).status() : null;
  return { put: status, build: b };
}

async function select(...ids) {
  await page.locator('#reference').click({ position: { x: 2, y: 2 } });
  for (const [k, id] of ids.entries()) await part(id).click({ modifiers: k ? ['Shift'] : [] });
}

const front = (id) => page.evaluate((id) => {
  const i = window.clipflip.layout.instances.find((x) => x.id === id);
  return i.z + i.d / 2;
}, id);

test('annotations never dead-end', { timeout: 240_000 }, async (t) => {
  server = await startServer(dir);
  context = await launchBrowser();
  page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await open(server.url);

  await t.test('"Drawn from" is always there, with the guide\'s suggestion', async () => {
    assert.ok(await page.locator('#drawn-from').isVisible());
    await select('base');
    assert.ok(await page.locator('#drawn-from #view-select').isVisible(), 'visible with a part selected');
    const suggested = await page.locator('#view-select option[data-suggested]').count();
    assert.equal(suggested, 1, 'the learned guide suggests the view from the clipart');
    assert.match(await page.locator('#drawn-from').textContent(), /suggested/);
  });

  await t.test('arms and base of one depth and thickness build, the pairs tied', async () => {
    await select('arm_l', 'arm_r', 'base');
    assert.equal((await change(() => page.locator('#same-depth').click())).put, 200);
    const r = await change(() => page.locator('#same-thickness').click());
    assert.deepEqual(r, { put: 200, build: 200 }, 'the user said it: no conflict with a default');
    assert.equal(await page.locator('#errors').textContent(), '');
    assert.ok(Math.abs((await front('arm_l')) - (await front('base'))) < 1e-6);
    // The arm's default pair with the base is shown as relaxed.
    await select('arm_l');
    const pair = page.locator('.paint-order li.pair[data-front="arm_l"][data-back="base"]');
    assert.equal(await pair.getAttribute('data-state'), 'tie');
    assert.match(await pair.textContent(), /one surface/);
    const warnings = await page.evaluate(() => window.clipflip.layout.warnings.join('\n'));
    assert.match(warnings, /arm_l and base share their front face/);
  });

  await t.test('a part is renamed; chips and titles use the name with its colour', async () => {
    await select('arm_l');
    const r = await change(async () => {
      await page.locator('#part-label').fill('Left arm');
      await page.locator('#part-label').press('Enter');
    });
    assert.equal(r.put, 200);
    assert.equal(onDisk().parts.arm_l.label, 'Left arm');
    assert.equal(onDisk().version, 2);
    assert.equal(await page.locator('#inspector-title').textContent(), 'Left arm');
    const chip = page.locator('.chip[data-key="same_depth[0]"]');
    assert.match(await chip.textContent(), /Left arm/);
    assert.equal(await chip.locator('.swatch-dot').count(), 3, 'one colour per part');
  });

  await t.test('hovering a name highlights the part in the reference and the side view', async () => {
    await page.locator('.chip[data-key="same_depth[0]"] .part-name[data-hover-part="base"]').hover();
    assert.ok(await part('base').evaluate((el) => el.classList.contains('hover')));
    assert.ok(await page.locator('#sideview g[data-instance="base"]').evaluate((el) => el.classList.contains('hover')));
    assert.ok(!(await part('arm_l').evaluate((el) => el.classList.contains('hover'))));
    // And the other way: a part of the reference lights its names up.
    await part('arm_r').hover();
    assert.ok(await page.locator('.chip[data-key="same_depth[0]"] .part-name[data-hover-part="arm_r"]').evaluate((el) => el.classList.contains('hover')));
  });

  await t.test('a default paint-order pair is flipped, dropped and restored', async () => {
    await select('base');
    const row = () => page.locator('.paint-order li.pair[data-front="base"][data-back="back"]');
    assert.equal(await row().getAttribute('data-state'), 'default');
    assert.deepEqual(await change(() => row().locator('button.drop').click()), { put: 200, build: 200 });
    assert.deepEqual(onDisk().unordered, [['base', 'back']]);
    assert.equal(await row().getAttribute('data-state'), 'unordered');
    assert.equal((await change(() => row().locator('button.flip').click())).put, 200);
    assert.deepEqual(onDisk().in_front, [['back', 'base']]);
    assert.equal(onDisk().unordered, undefined);
    assert.ok((await front('back')) > (await front('base')), 'flipped: the back in front');
    assert.equal((await change(() => row().locator('button.restore').click())).put, 200);
    assert.equal(onDisk().in_front, undefined);
    assert.equal(await row().getAttribute('data-state'), 'default');
  });

  await t.test('a depth lock stays with its copy when copies come', async () => {
    await select('leg');
    assert.equal(await page.locator('#inspector-title').textContent(), 'leg');
    await change(async () => {
      await page.locator('#inspector input[data-lock="depth"]').fill('-4');
      await page.locator('#inspector input[data-lock="depth"]').press('Tab');
    });
    const r = await change(async () => {
      await page.locator('#copies').fill('2');
      await page.locator('#copies').press('Tab');
    });
    assert.deepEqual(r, { put: 200, build: 200 });
    assert.deepEqual(onDisk().parts.leg, { copies: 2 });
    assert.deepEqual(onDisk().parts['leg@0'], { depth: -4 });
    const z = await page.evaluate(() => window.clipflip.layout.instances.filter((i) => i.part === 'leg').map((i) => i.z));
    assert.ok(Math.abs(z[0] + 4) < 1e-9, `${z[0]}`);
    assert.ok(Math.abs(z[1] + 4) > 1e-3, 'the second leg is free');
  });

  await t.test('a change that cannot be built keeps the last good scaffold and a way back', async () => {
    const good = onDisk();
    const goodLayout = await page.evaluate(() => JSON.stringify(window.clipflip.layout.instances));
    // The arm in front of the base, though both are one surface: the user's own conflict.
    await select('arm_l', 'base');
    const r = await change(() => page.locator('#in-front').click());
    assert.deepEqual(r, { put: 200, build: 422 });
    await page.waitForSelector('#errors .conflict');
    const text = await page.locator('#errors').textContent();
    assert.match(text, /Left arm in front of base \(in_front\[0\]\)/);
    assert.match(text, /Same depth of Left arm, arm_r and base/);
    assert.doesNotMatch(text, /parts\.|@0|\(lock\)/, 'no solver jargon');
    // The parts and the controls at fault are marked.
    for (const id of ['arm_l', 'base']) assert.ok(await part(id).evaluate((el) => el.classList.contains('fault')), id);
    for (const key of ['in_front[0]', 'same_depth[0]', 'same_thickness[0]']) {
      assert.ok(await page.locator(`.chip[data-key="${key}"]`).evaluate((el) => el.classList.contains('fault')), key);
    }
    // The scaffold and the side view still show the last good build, never "solving…".
    assert.equal(await page.evaluate(() => JSON.stringify(window.clipflip.layout.instances)), goodLayout);
    assert.ok(await page.locator('#side-note').isHidden());
    assert.ok((await page.locator('#sideview g[data-instance]').count()) > 0);
    // The failing annotations are saved, and the last good ones kept beside them.
    assert.deepEqual(onDisk().in_front, [['arm_l', 'base']]);
    assert.deepEqual(JSON.parse(readFileSync(join(dir, 'sofa.last-good.json'), 'utf8')), good);
    await page.screenshot({ path: screenshotPath('build-error.png') });

    // A reload: the error, the last good scaffold and the undo history are all back.
    await page.waitForTimeout(400); // the history is saved a moment after the change
    await page.reload();
    await page.waitForSelector('body[data-ready="true"]');
    await page.waitForSelector('#errors .conflict', { timeout: 20_000 });
    assert.equal(await page.evaluate(() => JSON.stringify(window.clipflip.layout.instances)), goodLayout);
    assert.ok(await page.locator('#side-note').isHidden());
    assert.ok(await page.locator('#undo').isEnabled(), 'undo survives a reload');

    // One click back.
    const back = await change(() => page.locator('#revert').click());
    assert.deepEqual(back, { put: 200, build: 200 });
    await page.waitForFunction(() => !document.querySelector('#errors .conflict'));
    assert.deepEqual(onDisk(), good);
    assert.ok(!existsSync(join(dir, 'sofa.last-good.json')), 'the way back is no longer needed');
    // And undo brings the failing change back, if that was wanted after all.
    const again = await change(() => page.keyboard.press('Control+z'));
    assert.deepEqual(again, { put: 200, build: 422 });
    assert.deepEqual(onDisk().in_front, [['arm_l', 'base']]);
  });

  await t.test('a change the server refused comes back after a reload, with undo', async () => {
    // Back to annotations that build.
    assert.deepEqual(await change(() => page.locator('#revert').click()), { put: 200, build: 200 });
    const lockThickness = async (id, v) => {
      await select(id);
      return change(async () => {
        await page.locator('#inspector input[data-lock="thickness"]').fill(String(v));
        await page.locator('#inspector input[data-lock="thickness"]').press('Tab');
      });
    };
    assert.equal((await lockThickness('arm_r', 3)).put, 200);
    assert.equal((await lockThickness('base', 5)).put, 422, 'two locks in one same-thickness group');
    await page.waitForSelector('#errors .error-head');
    const before = await page.locator('#errors').textContent();
    await page.waitForTimeout(400);
    await page.reload();
    await page.waitForSelector('body[data-ready="true"]');
    await page.waitForFunction(() => document.querySelector('#errors')?.textContent.includes('locked to'), null, { timeout: 20_000 });
    assert.equal(await page.locator('#errors').textContent(), before);
    const undo = await change(() => page.keyboard.press('Control+z'));
    assert.equal(undo.put, 200);
    await page.waitForFunction(() => document.querySelector('#errors').textContent === '');
    assert.equal(onDisk().parts.base?.thickness, undefined);
  });

  await t.test('no page errors', async () => {
    assert.deepEqual(errors, []);
  });

  await context.close();
  await server.stop();
});
