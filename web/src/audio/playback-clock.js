// Playback: with music, Web Audio's clock drives the animation (the picture follows the sound, never the other
// way round); without music, the frame timer does. One interface for both.

export class PlaybackClock {
  constructor() {
    this.context = null;
    this.buffer = null;      // AudioBuffer of the music, or null
    this.source = null;      // the playing AudioBufferSourceNode
    this.startedAt = 0;      // context time (or performance time) when playback started
    this.offset = 0;         // media time at startedAt
    this.speed = 1;
    this.playing = false;
    this.gain = null;
  }

  setMusic(buffer) {
    const wasPlaying = this.playing;
    const now = this.now();
    this.stop();
    this.buffer = buffer;
    this.offset = now;
    if (wasPlaying) this.play(now);
  }

  ensureContext() {
    if (!this.context) {
      this.context = new AudioContext({ latencyHint: 'interactive' });
      this.gain = this.context.createGain();
      this.gain.connect(this.context.destination);
    }
    return this.context;
  }

  /** Media time in seconds. */
  now() {
    if (!this.playing) return this.offset;
    const elapsed = this.buffer ? this.context.currentTime - this.startedAt : (performance.now() - this.startedAt) / 1000;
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
      source.connect(this.gain);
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

  seek(seconds) {
    if (this.playing) this.play(seconds);
    else this.offset = seconds;
  }

  setSpeed(speed) {
    const now = this.now();
    this.speed = speed;
    if (this.playing) this.play(now);
    else this.offset = now;
  }
}
