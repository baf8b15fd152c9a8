// Exhibit mode (?exhibit=1, or the owner's setting): the studio for museum visitors. A touch-first layout
// (exhibit.css) with the simplified panel, fullscreen on a tap, the attract loop while nobody touches the screen,
// an idle reset to the owner's start, the mini study, the owner's panel behind the PIN, no file dialog unless the
// owner allows it, and offline use through the study's service worker (which caches the studio page too).
import './exhibit.css';
import { anonymousId } from '../study/platform-ids.js';
import { askForPin } from '../study/pin-gate.js';
import { requestFullscreen, startIdleTimer } from '../study/kiosk-mode.js';
import { registerStudyServiceWorker } from '../study/register-service-worker.js';
import { openResponseStore } from '../study/response-store.js';
import { language, localize, rememberLanguageChoices } from '../i18n/i18n.js';
import { AttractLoop } from './attract-loop.js';
import { mountExhibitPanel } from './exhibit-panel.js';
import { ExhibitRebuilds } from './exhibit-rebuilds.js';
import { openOwnerPanel } from './exhibit-owner.js';
import { loadOwnerTakes } from './exhibit-takes-store.js';
import { MiniStudy } from './mini-study.js';
import { applyOwnerStart, currentStart } from './owner-start.js';

const newVisitor = () => ({ id: anonymousId('visitor'), answers: 0 });

/**
 * Files are neither picked nor dropped (the label is hidden by exhibit.css); the owner may allow both.
 * @param {() => boolean} allowed
 */
function guardFiles(allowed) {
  /** @param {DragEvent} e */
  const refuse = (e) => {
    if (allowed() || !e.dataTransfer?.types.includes('Files')) return;
    e.preventDefault();
    e.stopImmediatePropagation();
  };
  for (const type of /** @type {const} */ (['dragenter', 'dragover', 'drop'])) window.addEventListener(type, refuse, true);
}

/**
 * @param {{session: import('../session/analysis-session.js').AnalysisSession, player: import('../audio/player.js').Player,
 *   stage: import('../view/stage-view.js').StageView, viewTabs: {show: (name: string) => void},
 *   settings: import('./exhibit-settings.js').ExhibitSettings, idleSeconds: number,
 *   openFiles: (files: File[]) => Promise<void>, openDemo: () => Promise<void>}} context
 *   settings: the owner's (exhibit-settings.js); idleSeconds: this visit's (the URL may shorten it); openFiles: in
 *   place of the takes on screen
 */
export function mountExhibit({ session, player, stage, viewTabs, settings, idleSeconds, openFiles, openDemo }) {
  const { state } = session;
  let owner = settings;
  const openedIn = language();  // the owner's (stored or the browser's); a visitor's switch is not kept
  rememberLanguageChoices(false);
  const body = document.body;
  body.classList.add('exhibit');
  const showFileAccess = () => body.classList.toggle('exhibit-files', owner.allowFiles);
  showFileAccess();
  guardFiles(() => owner.allowFiles);
  registerStudyServiceWorker();
  const store = openResponseStore();
  store.catch(() => {});  // no IndexedDB: answers are not kept, the visitor still gets feedback

  const panelElement = localize(document.createElement('aside'), { ariaLabel: 'exhibit:panel.label' });
  panelElement.id = 'exhibit-panel';
  panelElement.className = 'exhibit-panel';
  /** @type {HTMLElement} */ (document.querySelector('.workspace')).append(panelElement);  // in index.html

  let visitor = newVisitor();
  const rebuilds = new ExhibitRebuilds(session);
  const study = new MiniStudy(body, { state, rebuilds, store, visitor: () => visitor });
  const dimsInput = () => /** @type {HTMLInputElement | null} */ (document.querySelector('#lowdim-view input[name="lowdim-dims"]'));
  /** @param {number} dims */
  const showDimsInEigenView = (dims) => {
    const input = dimsInput();
    if (!input) return;
    input.value = String(dims);
    input.dispatchEvent(new Event('input'));
  };
  const panel = mountExhibitPanel(panelElement, {
    state,
    player,
    onDims: (dims) => {
      showDimsInEigenView(dims);
      viewTabs.show('lowdim');
    },
    onNatural: () => study.open(panel.dims()),
    onOwner: async () => {
      if (!(await askForPin(body, owner.pin))) return;
      openOwnerPanel(body, {
        settings: owner, store, currentStart: () => currentStart({ state, panel }),
        onSaved: (next) => { owner = next; showFileAccess(); },
        onStudio: () => body.classList.add('exhibit-owner-tools'),
        onTakes: (files) => (files.length ? openFiles(files) : openDemo()),
      });
    },
  });
  // The owner's start sets the eigen view's dimensions with the panel's slider.
  const dims = { dims: panel.dims, setDims: (/** @type {number} */ d) => { panel.setDims(d); showDimsInEigenView(d); } };

  const context = { state, player, stage, viewTabs, panel: dims };
  const reset = () => {
    study.close();
    /** @type {HTMLElement | null} the keypad's cancel button */ (document.querySelector('.pin-gate [data-key="cancel"]'))?.click();
    for (const open of document.querySelectorAll('.exhibit-owner')) open.remove();
    body.classList.remove('exhibit-owner-tools');
    applyOwnerStart(context, owner.start, openedIn);
    visitor = newVisitor();
  };

  /** @type {ReturnType<typeof startIdleTimer> | null} */
  let idle = null;
  const watchForIdle = () => {
    idle?.stop();
    idle = startIdleTimer(idleSeconds, () => {
      reset();
      attract.start();
    });
  };
  const attract = new AttractLoop(body, { state, player, onWake: watchForIdle });
  // Fullscreen on the first tap (a browser allows it only in answer to one); the layout works without it.
  document.addEventListener('pointerup', requestFullscreen, true);

  reset();
  body.dataset.attract = 'off';
  watchForIdle();
  /** Opens the exhibit's dance: the owner's stored takes, else (or when they cannot be read) the demo. */
  const openStart = async () => {
    const files = await loadOwnerTakes().catch(() => []);
    if (files.length) await openFiles(files);
    if (!state.takes.length) await openDemo();
  };
  return { attract, reset, panel, study, idleSeconds, openStart, settings: () => owner, visitor: () => visitor };
}
