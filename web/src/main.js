// Composition root: creates the analysis session (the state and the only caller of the core worker), the views
// and the controls, and wires them together.
import { StateEvent } from './app-state.js';
import { Metronome } from './audio/metronome.js';
import { PlaybackClock } from './audio/playback-clock.js';
import { Player } from './audio/player.js';
import { BeatCounter } from './beats/beat-counter.js';
import { BeatEditKeeper } from './beats/keep-beat-edits.js';
import { TapAlong } from './beats/tap-along.js';
import { loadDemo, translateDemoNames } from './demo.js';
import { download, safeFileName } from './export/download.js';
import { mountExhibit } from './exhibit/exhibit-mode.js';
import { exhibitFromUrl, loadExhibitSettings } from './exhibit/exhibit-settings.js';
import { keyposeSheet } from './export/keypose-sheet.js';
import { keyposesCsv, keyposesJson } from './export/keypose-table.js';
import { FileLoader } from './load-files.js';
import { onLanguageChanged, translateElements } from './i18n/i18n.js';
import { mountLanguageSwitch } from './i18n/language-switch.js';
import { mountLearn } from './learn/learn-mode.js';
import { mountLowDimView } from './lowdim/lowdim-view.js';
import { AnalysisSession } from './session/analysis-session.js';
import { mountStyleView } from './style/style-view.js';
import { persistKeyposeOptions } from './settings-store.js';
import { mountBeatControls } from './ui/beat-controls.js';
import { mountCameraControls } from './ui/camera-controls.js';
import { mountFileOpen } from './ui/file-open.js';
import { mountKeyposeControls } from './ui/keypose-controls.js';
import { mountMeterControls } from './ui/meter-controls.js';
import { mountBusyIndicator, mountStatusArea } from './ui/status-area.js';
import { mountMusicInfo, mountTakeList } from './ui/take-list.js';
import { mountSweepPanel } from './ui/sweep-panel.js';
import { mountTransport } from './ui/transport.js';
import { mountViewTabs } from './ui/view-tabs.js';
import { errorMessage } from './ui/error-message.js';
import { message, messageText } from './ui/message-text.js';
import { KeyposeStrip } from './view/keypose-strip.js';
import { performerColor } from './view/performer-colors.js';
import { PoseThumbnails } from './view/pose-thumbnails.js';
import { StageView } from './view/stage-view.js';
import { TimelineView } from './view/timeline-view.js';
import { VideoOpener } from './video/open-video.js';
import { mountVideoPanel } from './video/video-panel.js';

/**
 * An element of index.html by id, of the type its caller takes (the page's markup has each one).
 * @template {HTMLElement} [E=HTMLElement]
 * @param {string} id
 * @returns {E}
 */
const $ = (id) => /** @type {E} */ (document.getElementById(id));

/**
 * The page's handle for the end-to-end tests and the curious (set below; read-only by convention).
 * @typedef {{[part: string]: any}} KeyposeStudioHandle each part is the object it names (any: the tests read them freely)
 */
const page = /** @type {typeof window & {keyposeStudio: KeyposeStudioHandle}} */ (window);

translateElements(document);
mountLanguageSwitch($('language-select'));

const exhibitSettings = loadExhibitSettings();
const exhibit = exhibitFromUrl(new URLSearchParams(location.search), exhibitSettings);
const session = new AnalysisSession();
const { state } = session;
const clock = new PlaybackClock();
const player = new Player(state, clock);
if (!exhibit.on) persistKeyposeOptions(state);  // an exhibit keeps no visitor's settings: it starts from the owner's
const beatKeeper = new BeatEditKeeper(state);
const beatCounter = new BeatCounter(session);
const metronome = new Metronome(state, clock);

const stage = new StageView($('stage'), state);
mountCameraControls(/** @type {HTMLElement} the stage's section */ ($('stage').parentElement), stage);
const timeline = new TimelineView($('timeline'), state, { onSeek: (/** @type {number} */ t) => player.seek(t), onEditBeats: (grid) => beatKeeper.edited(grid) });
const thumbnails = new PoseThumbnails();
const strip = new KeyposeStrip($('keypose-strip'), state, thumbnails, { onSeek: (/** @type {number} */ t) => player.seek(t) });
mountTakeList($('take-list'), state, { onEditMapping: (/** @type {import('./app-state.js').Take} */ take) => loader.editMapping(take) });
mountMusicInfo($('music-info'), $('beat-info'), state);
mountStatusArea($('status'), state);
mountBusyIndicator($('busy'), $('busy-label'), state, { onStop: () => session.abort() });
mountTransport({ playButton: $('play-button'), timeDisplay: $('time-display'), speedSelect: $('speed-select') }, state, player);
mountBeatControls($('beat-controls'), state, { metronome, tapAlong: new TapAlong(state, beatKeeper), keeper: beatKeeper });
mountMeterControls($('meter-controls'), state, { counter: beatCounter });
mountSweepPanel($('sweep-panel'), session);

// Exports of the selected performer's keyposes (counted as the timeline counts them), and the sheet of the
// performer compared with, side by side.
const selectedExport = () => {
  const take = state.selectedTake;
  const analysis = state.selectedKeyposes;
  return take && analysis ? { take, analysis, beats: state.beats, counts: state.counts, base: safeFileName(take.name) } : null;
};
const comparedForSheet = () => {
  const take = state.takes.find((t) => t.id === state.compareTakeId && t.id !== state.selectedTakeId);
  const analysis = take && state.keyposes.get(take.id);
  return analysis ? { take, analysis, beats: state.beatsFor(take), counts: state.countsFor(take), color: performerColor(state.takes.indexOf(take)) } : null;
};
mountKeyposeControls($('keypose-controls'), state, {
  onExportSheet: async (/** @type {{align?: string}} */ { align } = {}) => {
    const e = selectedExport();
    if (!e) return;
    try {
      const color = performerColor(state.takes.indexOf(e.take));
      const compare = comparedForSheet();
      const { blob, layout } = await keyposeSheet({ ...e, color, thumbnails, compare, align });
      page.keyposeStudio.lastSheet = layout;  // for the tests: how many performers wide it was drawn
      download(blob, compare ? `${e.base}-and-${safeFileName(compare.take.name)}-keyposes.png` : `${e.base}-keyposes.png`);
    } catch (error) {
      state.report('error', message('keyposes:export.sheetFailed', { error: errorMessage(error) }));
    }
  },
  onExportCsv: () => {
    const e = selectedExport();
    if (e) download(new Blob([keyposesCsv(e.take, e.analysis, e.beats, e.counts)], { type: 'text/csv' }), `${e.base}-keyposes.csv`);
  },
  onExportJson: () => {
    const e = selectedExport();
    if (e) download(new Blob([keyposesJson(e.take, e.analysis, e.beats, state.keyposeOptions, e.counts)], { type: 'application/json' }), `${e.base}-keyposes.json`);
  },
});

// The timeline's lane: the music's onset strength, or for a take opened without music its own motion energy.
/** @type {import('./app-state.js').Curve | null} */
let musicCurve = null;
const showCurve = () => {
  const take = state.selectedTake;
  timeline.setCurve(take?.withoutMusic ? take.motionCurve ?? null : musicCurve);
};
state.on(StateEvent.MUSIC, () => { if (!state.music) musicCurve = null; showCurve(); });
state.on(StateEvent.SELECTION, showCurve);

/**
 * @param {Float32Array} samples
 * @param {number} sampleRate
 * @param {import('./app-state.js').MessageContent} name the file's, or the demo's (a message, in the page's language)
 */
async function analyseMusic(samples, sampleRate, name) {
  state.setBusy({ label: message('studio:trackingBeats', { name }) });
  try {
    const { beats, onset, meter } = await session.trackBeats(samples, sampleRate);
    state.musicMeter = meter;  // before the grid, so that its counts use it
    beatKeeper.tracked(beats);
    musicCurve = { values: onset.values, rate: onset.rate, start: onset.start, label: 'studio:timeline.onset' };
    showCurve();
  } catch (error) {
    state.report('error', message('studio:beatsFailed', { name, error: errorMessage(error) }));
  } finally {
    state.setBusy(null);
  }
}

onLanguageChanged(() => translateDemoNames(state));

/** @type {VideoOpener | null} made next, with the loader it needs */
let videoOpener = null;
const loader = new FileLoader({ session, player, analyseMusic, openVideo: (file) => /** @type {VideoOpener} */ (videoOpener).open(file) });
videoOpener = new VideoOpener({ state, loader, onStills: () => strip.render() });
mountVideoPanel($('video-panel'), state, videoOpener);
mountFileOpen({ input: $('file-input'), dropHint: $('drop-hint') }, (files) => loader.open(files));
$('demo-button').addEventListener('click', () => loadDemo({ session, player, analyseMusic }));

// For the end-to-end tests and the curious: the app's state and views, read-only by convention.
// messageText: a status message ({key, values}) as the text shown, in the page's language.
page.keyposeStudio = { session, state, player, stage, timeline, strip, metronome, video: videoOpener, counter: beatCounter, messageText };
page.keyposeStudio.style = mountStyleView($('style-view'), { session, player });
const lowdim = mountLowDimView($('lowdim-view'), { session });  page.keyposeStudio.lowdim = lowdim;
const viewTabs = mountViewTabs(/** @type {NodeListOf<HTMLElement>} buttons */ (document.querySelectorAll('.view-tabs [data-view]')), {
  studio: { elements: [/** @type {HTMLElement} */ ($('stage').parentElement)] },
  lowdim: { elements: [$('lowdim-view')], setVisible: (/** @type {boolean} */ visible) => page.keyposeStudio.lowdim?.setVisible(visible) },
  style: { elements: [$('style-view')], setVisible: (/** @type {boolean} */ visible) => page.keyposeStudio.style?.setVisible(visible) },
});

page.keyposeStudio.learn = mountLearn($('learn-button'), { state, player, lowdim, style: page.keyposeStudio.style, showView: viewTabs.show });

if (exhibit.on) {
  page.keyposeStudio.exhibit = mountExhibit({ session, player, stage, viewTabs, settings: exhibitSettings, idleSeconds: exhibit.idleSeconds,
    openFiles: (/** @type {File[]} */ files) => { state.setTakes([]); loader.clearDemo(); return loader.open(files); }, openDemo: () => loadDemo({ session, player, analyseMusic }) });
}

(page.keyposeStudio.exhibit?.openStart() ?? loadDemo({ session, player, analyseMusic })).then(() => {
  document.body.dataset.ready = 'true';
});
