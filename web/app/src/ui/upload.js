// @ts-check
/**
 * Uploading a clipart into the project folder. The server never writes over a file; a
 * name already in the folder would be saved as `name-1.svg`, which the user may not
 * want (it was the same file, or a new version of it). So the upload asks the server
 * first (`exists=ask`) and, on a 409, asks the user: save under the free name, open the
 * file already there, or cancel.
 */
import { call, ApiError } from './api.js';
import { h } from './dom.js';

/**
 * Asks what to do about a name taken in the folder.
 * @param {string} existing @param {string} suggested
 * @returns {Promise<'rename' | 'open' | 'cancel'>}
 */
export function askTaken(existing, suggested) {
  return new Promise((resolve) => {
    const dialog = /** @type {HTMLDialogElement} */ (h('dialog', { id: 'upload-dialog', class: 'dialog', 'aria-labelledby': 'upload-dialog-title' }));
    const done = (/** @type {'rename' | 'open' | 'cancel'} */ v) => {
      dialog.close();
      dialog.remove();
      resolve(v);
    };
    dialog.append(
      h('h3', { id: 'upload-dialog-title', text: `${existing} is already in the folder` }),
      h('p', { text: `The file there is kept as it is. Save the upload as a new file, ${suggested}, or open the one already there?` }),
      h('div', { class: 'row dialog-buttons' }, [
        h('button', { 'data-choice': 'rename', class: 'on', text: `Save as ${suggested}`, onclick: () => done('rename') }),
        h('button', { 'data-choice': 'open', text: `Open ${existing}`, onclick: () => done('open') }),
        h('button', { 'data-choice': 'cancel', text: 'Cancel', onclick: () => done('cancel') }),
      ]),
    );
    dialog.addEventListener('cancel', (e) => {
      e.preventDefault();
      done('cancel');
    });
    document.body.append(dialog);
    dialog.showModal();
  });
}

/**
 * Uploads `file` and opens it (the page reloads on the new clipart).
 * @param {import('./main.js').App} app @param {File} file
 */
export async function uploadFile(app, file) {
  await app.flush();
  const body = await file.arrayBuffer();
  const send = (/** @type {'ask' | 'rename'} */ exists) =>
    call(`/api/upload?name=${encodeURIComponent(file.name)}&exists=${exists}`, { method: 'POST', headers: { 'content-type': 'image/svg+xml' }, body });
  try {
    try {
      await send('ask');
    } catch (e) {
      if (!(e instanceof ApiError) || e.status !== 409) throw e;
      const choice = await askTaken(e.body?.existing ?? file.name, e.body?.suggested ?? file.name);
      if (choice === 'cancel') {
        app.status(`Upload of ${file.name} cancelled`);
        return;
      }
      if (choice === 'open') {
        await call(`/api/open?file=${encodeURIComponent(e.body?.existing ?? file.name)}`, { method: 'POST' });
      } else {
        await send('rename');
      }
    }
    location.reload();
  } catch (e) {
    app.status(`Cannot upload ${file.name}: ${/** @type {Error} */ (e).message}`, true);
  }
}
