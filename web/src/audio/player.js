// Drives the state's time from the playback clock, one animation frame at a time.
export class Player {
  /**
   * @param {import('../app-state.js').AppState} state
   * @param {import('./playback-clock.js').PlaybackClock} clock
   */
  constructor(state, clock) {
    this.state = state;
    this.clock = clock;
    this.tick = this.tick.bind(this);
  }

  /** @param {AudioBuffer | null} buffer */
  setMusic(buffer) {
    this.clock.setMusic(buffer);
  }

  async play() {
    if (this.state.time >= this.state.duration - 1e-3) this.state.setTime(0);
    this.state.setPlaying(true);
    await this.clock.play(this.state.time);
    requestAnimationFrame(this.tick);
  }

  pause() {
    this.clock.pause();
    this.state.setPlaying(false);
    this.state.setTime(this.clock.now());
  }

  toggle() {
    return this.state.playing ? this.pause() : this.play();
  }

  /** @param {number} seconds */
  seek(seconds) {
    const t = Math.min(Math.max(0, seconds), this.state.duration);
    this.clock.seek(t);
    this.state.setTime(t);
  }

  /** @param {number} speed */
  setSpeed(speed) {
    this.clock.setSpeed(speed);
    this.state.setSpeed(speed);
  }

  tick() {
    if (!this.state.playing) return;
    const t = this.clock.now();
    if (t >= this.state.duration) {
      this.pause();
      this.state.setTime(this.state.duration);
      return;
    }
    this.state.setTime(t);
    requestAnimationFrame(this.tick);
  }
}
