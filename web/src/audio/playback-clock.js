// Playback: with music, Web Audio's clock drives the animation (the picture follows the sound, never the other
// way round); without music, the frame timer does. One interface for both.

export class PlaybackClock {
  constructor() {
    /** @type {AudioContext | null} */
    this.context = null;
    /** @type {AudioBuffer | null} the music */
    this.buffer = null;
    /** @type {AudioBufferSourceNode | null} the one playing */
    this.source = null;
    this.startedAt = 0;      // context time (or performance time) when playback started
    this.offset = 0;         // media time at startedAt
    this.speed = 1;
    this.playing = false;
    /** @type {GainNode | null} */
    this.gain = null;
  }

  /** @param {AudioBuffer | null} buffer */
  setMusic(buffer) {
    const wasPlaying = this.playing;
    const now = this.now();
    this.stop();
    this.buffer = buffer;
    this.offset = now;
    if (wasPlaying) this.play(now);
  }

  /** The audio context and the gain every sound goes through, made on first use. */
  ensureContext() {
    if (!this.context || !this.gain) {
      this.context = new AudioContext({ latencyHint: 'interactive' });
      this.gain = this.context.createGain();
      this.gain.connect(this.context.destination);
    }
    return this.context;
  }

  /** Media time in seconds. */
  now() {
    if (!this.playing) return this.offset;
    const elapsed = this.buffer && this.context ? this.context.currentTime - this.startedAt : (performance.now() - this.startedAt) / 1000;
    return this.offset + elapsed * this.speed;
  }

  /** True while the music really sounds (the audio clock runs). */
  get audible() {
    return this.playing && !!this.source && this.context?.state === 'running';
  }

  async play(from = this.now()) {
    this.stop();
    this.offset = from;
    this.playing = true;
    if (this.buffer) {
      const context = this.ensureContext();
      if (context.state !== 'running') await context.resume();
      if (!this.playing) return;  // paused while resuming
      const source = context.createBufferSource();
      source.buffer = this.buffer;
      source.playbackRate.value = this.speed;
      if (this.gain) source.connect(this.gain);
      // Past the end of the music the clock keeps running for motion that is longer than the music.
      if (from < this.buffer.duration) source.start(0, from);
      this.source = source;
      this.startedAt = context.currentTime;
    } else {
      this.startedAt = performance.now();
    }
  }

  pause() {
    const now = this.now();
    this.stop();
    this.offset = now;
  }

  stop() {
    if (this.source) {
      try { this.source.stop(); } catch { /* never started: nothing to stop */ }
      this.source.disconnect();
      this.source = null;
    }
    this.playing = false;
  }

  /** @param {number} seconds */
  seek(seconds) {
    if (this.playing) this.play(seconds);
    else this.offset = seconds;
  }

  /** @param {number} speed */
  setSpeed(speed) {
    const now = this.now();
    this.speed = speed;
    if (this.playing) this.play(now);
    else this.offset = now;
  }
}
