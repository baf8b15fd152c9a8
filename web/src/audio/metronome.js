// A click on every beat of the current grid while playing, to check the beats by ear. Clicks are scheduled a
// little ahead on the audio clock (not fired from timers), so they stay on time when the page is busy.
import { StateEvent } from '../app-state.js';

const LOOKAHEAD_S = 0.12;
const TICK_MS = 25;

export class Metronome {
  /**
   * @param {import('../app-state.js').AppState} state
   * @param {import('./playback-clock.js').PlaybackClock} clock
   */
  constructor(state, clock) {
    this.state = state;
    this.clock = clock;
    this.enabled = false;
    /** @type {ReturnType<typeof setInterval> | undefined} */
    this.timer = undefined;
    this.scheduledUpTo = 0;  // media time up to which clicks are scheduled
    this.clicks = 0;         // clicks scheduled so far (for tests and the curious)
    state.on(StateEvent.PLAYING, () => this.update());
    state.on(StateEvent.BEATS, () => { this.scheduledUpTo = this.clock.now(); });
  }

  /** @param {boolean} enabled */
  setEnabled(enabled) {
    this.enabled = enabled;
    this.update();
  }

  update() {
    const run = this.enabled && this.state.playing;
    if (run && !this.timer) {
      this.scheduledUpTo = this.clock.now();
      this.timer = setInterval(() => this.schedule(), TICK_MS);
    } else if (!run && this.timer) {
      clearInterval(this.timer);
      this.timer = undefined;
    }
  }

  schedule() {
    const beats = this.state.beats?.times;
    if (!beats) return;
    const now = this.clock.now();
    // A seek (either way) restarts scheduling from the new position.
    if (now < this.scheduledUpTo - 0.2 || now > this.scheduledUpTo + 1) this.scheduledUpTo = now;
    const context = this.clock.ensureContext();
    const speed = this.clock.speed;
    const horizon = now + LOOKAHEAD_S * speed;
    for (const t of beats) {
      if (t <= this.scheduledUpTo || t < now) continue;
      if (t > horizon) break;
      this.click(context, context.currentTime + (t - now) / speed);
    }
    this.scheduledUpTo = Math.max(this.scheduledUpTo, horizon);
  }

  /** @param {AudioContext} context @param {number} when */
  click(context, when) {
    const tone = context.createOscillator();
    const envelope = context.createGain();
    tone.frequency.value = 1600;
    envelope.gain.setValueAtTime(0.0001, when);
    envelope.gain.exponentialRampToValueAtTime(0.5, when + 0.002);
    envelope.gain.exponentialRampToValueAtTime(0.0001, when + 0.04);
    tone.connect(envelope).connect(context.destination);
    tone.start(when);
    tone.stop(when + 0.05);
    this.clicks++;
  }
}
