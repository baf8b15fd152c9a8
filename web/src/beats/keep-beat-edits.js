// Keeps the user's beat corrections: when music is tracked, a grid the user corrected earlier for the same music
// replaces the tracked one (and says so); every correction is stored the moment it is made.
import { StateEvent } from '../app-state.js';
import { forgetEditedBeats, loadEditedBeats, musicKey, saveEditedBeats } from './beat-edits-store.js';
import { tempoOf } from './beat-grid-edits.js';
import { message } from '../ui/message-text.js';

export class BeatEditKeeper {
  /** @param {import('../app-state.js').AppState} state */
  constructor(state) {
    this.state = state;
    /** @type {string | null} the current music's key */
    this.key = null;
    state.on(StateEvent.MUSIC, () => { this.key = state.music ? musicKey(state.music) : null; });
  }

  /**
   * Called with the tracker's grid for the current music: the stored correction wins if there is one.
   * @param {import('../core/boundary').BeatGrid} grid
   */
  tracked(grid) {
    this.state.setTrackedBeats(grid);
    const stored = this.key ? loadEditedBeats(this.key) : null;
    if (!stored) {
      this.state.setBeats(grid);
      return;
    }
    const times = Float64Array.from(stored.times);
    this.state.setBeats({ times, confidence: new Float64Array(times.length).fill(1), tempoBpm: tempoOf(times), source: stored.source });
    const music = this.state.music?.source === 'demo' ? message('studio:theDemoMusic') : this.state.music?.name ?? '';
    this.state.report('info', message('studio:beats.restored', { music, count: times.length }));
  }

  /**
   * A correction from the timeline or from tapping.
   * @param {import('../core/boundary').BeatGrid} grid
   */
  edited(grid) {
    this.state.setBeats(grid);
    if (this.key && !saveEditedBeats(this.key, grid)) {
      this.state.report('warning', message('studio:beats.notStored'));
    }
  }

  reset() {
    if (this.key) forgetEditedBeats(this.key);
    if (this.state.trackedBeats) this.state.setBeats(this.state.trackedBeats);
  }
}
