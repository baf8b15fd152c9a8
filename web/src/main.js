// Composition root: creates the state, the core client, the views and the controls, and wires them together.
import { keepKeyposesCurrent } from './analyse-keyposes.js';
import { AppState } from './app-state.js';
import { PlaybackClock } from './audio/playback-clock.js';
import { Player } from './audio/player.js';
import { CoreClient } from './core/core-client.js';
import { CoreMessage } from './core/messages.js';
import { loadDemo } from './demo.js';
import { FileLoader } from './load-files.js';
import { mountFileOpen } from './ui/file-open.js';
import { mountBusyIndicator, mountStatusArea } from './ui/status-area.js';
import { mountMusicInfo, mountTakeList } from './ui/take-list.js';
import { mountTransport } from './ui/transport.js';
import { StageView } from './view/stage-view.js';
import { TimelineView } from './view/timeline-view.js';

const $ = (id) => document.getElementById(id);

const state = new AppState();
const core = new CoreClient(() => new Worker(new URL('./core/core-worker.js', import.meta.url), { type: 'module' }));
core.onRestart = (reason) => state.report('error', `${reason}. The analysis worker was restarted; your takes and settings are kept.`);
const player = new Player(state, new PlaybackClock());

const stage = new StageView($('stage'), state);
const timeline = new TimelineView($('timeline'), state, { onSeek: (t) => player.seek(t) });
mountTakeList($('take-list'), state);
mountMusicInfo($('music-info'), $('beat-info'), state);
mountStatusArea($('status'), state);
mountBusyIndicator($('busy'), $('busy-label'), state);
mountTransport({ playButton: $('play-button'), timeDisplay: $('time-display'), speedSelect: $('speed-select') }, state, player);

async function analyseMusic(samples, sampleRate, name) {
  state.setBusy({ label: `Tracking the beats of ${name}…` });
  try {
    const copy = samples.slice();  // the state keeps its samples; the copy moves to the worker
    const { beats, onset } = await core.call(CoreMessage.TRACK_BEATS, { samples: copy, sampleRate }, { transfer: [copy.buffer] });
    state.setBeats(beats);
    timeline.setCurve({ values: onset.values, rate: onset.rate, label: 'onset strength' });
  } catch (error) {
    state.report('error', `${name}: beats could not be tracked: ${error.message}`);
  } finally {
    state.setBusy(null);
  }
}

keepKeyposesCurrent(state, core);

const loader = new FileLoader({ state, core, player, analyseMusic });
mountFileOpen({ input: $('file-input'), dropHint: $('drop-hint') }, (files) => loader.open(files));
$('demo-button').addEventListener('click', () => loadDemo({ state, core, player, analyseMusic }));

// For the end-to-end tests and the curious: the app's state and views, read-only by convention.
window.keyposeStudio = { state, player, stage, timeline, core };

loadDemo({ state, core, player, analyseMusic }).then(() => {
  document.body.dataset.ready = 'true';
});
