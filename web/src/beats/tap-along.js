// Tap-along: the user taps (key B or the Tap button) with the music; after a pause in tapping (or when playback
// stops) the taps replace the beat grid over the span they cover.
import { StateEvent } from '../app-state.js';
import { message } from '../ui/message-text.js';
import { applyTaps } from './beat-grid-edits.js';

const IDLE_S = 2.5;

export class TapAlong {
  /**
   * @param {import('../app-state.js').AppState} state
   * @param {{edited: (grid: import('../core/boundary').BeatGrid) => void}} keeper
   */
  constructor(state, keeper) {
    this.state = state;
    this.keeper = keeper;
    /** @type {number[]} seconds */
    this.taps = [];
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this.timer = undefined;
    state.on(StateEvent.PLAYING, () => { if (!state.playing) this.finish(); });
  }

  tap() {
    if (!this.state.playing) {
      this.state.report('info', message('studio:beats.tapWhilePlaying'));
      return;
    }
    this.taps.push(this.state.time);
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.finish(), IDLE_S * 1000);
  }

  finish() {
    clearTimeout(this.timer);
    const taps = this.taps;
    this.taps = [];
    if (taps.length === 0) return;
    const grid = applyTaps(this.state.beats, taps);
    if (!grid) {
      this.state.report('warning', message('studio:beats.tooFewTaps', { count: taps.length }));
      return;
    }
    this.keeper.edited(grid);
    this.state.report('info', message('studio:beats.tapped', { count: taps.length, from: taps[0].toFixed(1), to: taps[taps.length - 1].toFixed(1) }));
  }
}
