// Tap-along: the user taps (key B or the Tap button) with the music; after a pause in tapping (or when playback
// stops) the taps replace the beat grid over the span they cover.
import { StateEvent } from '../app-state.js';
import { applyTaps } from './beat-grid-edits.js';

const IDLE_S = 2.5;

export class TapAlong {
  constructor(state, keeper) {
    this.state = state;
    this.keeper = keeper;
    this.taps = [];
    this.timer = null;
    state.on(StateEvent.PLAYING, () => { if (!state.playing) this.finish(); });
  }

  tap() {
    if (!this.state.playing) {
      this.state.report('info', 'Tap along while the music plays (press B or the Tap button on each beat).');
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
      this.state.report('warning', `Only ${taps.length} tap${taps.length === 1 ? '' : 's'}: tap at least four beats to correct the grid.`);
      return;
    }
    this.keeper.edited(grid);
    this.state.report('info', `${taps.length} tapped beats replaced the grid from ${taps[0].toFixed(1)} s to ${taps.at(-1).toFixed(1)} s.`);
  }
}
