// Drives the state's time from the playback clock, one animation frame at a time.
export class Player {
  constructor(state, clock) {
    this.state = state;
    this.clock = clock;
    this.tick = this.tick.bind(this);
  }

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

  seek(seconds) {
    const t = Math.min(Math.max(0, seconds), this.state.duration);
    this.clock.seek(t);
    this.state.setTime(t);
  }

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
