// Opening files: sorts dropped/picked files into music and motion, reads each (I/O here, parsing in the core),
// and puts the results into the state. A bad file gives its message and leaves everything else as it was.
import { decodeAudio, mixToMono } from './audio/decode-audio.js';
import { CoreMessage } from './core/messages.js';
import { takeFromCore } from './take-from-core.js';

const AUDIO = /\.(wav|mp3|ogg|oga|flac|m4a|aac|opus)$/i;
const VIDEO = /\.(webm|mp4|m4v|mov|mkv|ogv)$/i;  // the video module's (web/src/video); an audio-only WebM ends as music
const MOTION = /\.(c3d|trc|bvh|amc|json|csv)$/i;
const ASF = /\.asf$/i;
// dance-with-melody keeps, beside each dance, a config.json saying where in its music the dance starts.
const MUSIC_ALIGNMENT = /^config\.json$/i;
const ALIGNMENT_MUSIC_FPS = 25;  // that dataset's music frame rate

/** Seconds into the music where the motion starts, from a dance-with-melody config.json; null if it is not one. */
export function musicStartFromConfig(text) {
  try {
    const config = JSON.parse(text);
    const start = config?.start_position;
    return Number.isFinite(start) && start >= 0 ? start / ALIGNMENT_MUSIC_FPS : null;
  } catch {
    return null;
  }
}

/** The music from `startS` on, so that its time 0 is the motion's frame 0. */
export function alignedMusic(buffer, startS) {
  const first = Math.min(buffer.length - 1, Math.round(startS * buffer.sampleRate));
  const aligned = new AudioBuffer({ length: buffer.length - first, numberOfChannels: buffer.numberOfChannels, sampleRate: buffer.sampleRate });
  for (let c = 0; c < buffer.numberOfChannels; c++) aligned.copyToChannel(buffer.getChannelData(c).subarray(first), c);
  return aligned;
}

/** The ASF that goes with an AMC among the given files: CMU naming (05_02.amc → 05.asf), else the only ASF. */
export function asfFor(amcName, asfFiles) {
  const subject = amcName.replace(/\.amc$/i, '').split('_')[0].toLowerCase();
  return asfFiles.find((f) => f.name.replace(ASF, '').toLowerCase() === subject) ?? (asfFiles.length === 1 ? asfFiles[0] : null);
}

export class FileLoader {
  /**
   * @param {{state: import('./app-state.js').AppState, core: import('./core/core-client.js').CoreClient, player: any,
   *   analyseMusic: (samples: Float32Array, sampleRate: number, name: string, startS?: number) => Promise<void>,
   *   openVideo?: (file: File) => Promise<void>}} context
   */
  constructor({ state, core, player, analyseMusic, openVideo }) {
    this.state = state;
    this.openVideo = openVideo;
    this.core = core;
    this.player = player;
    this.analyseMusic = analyseMusic;
  }

  async open(files) {
    const asfFiles = files.filter((f) => ASF.test(f.name));
    const audio = files.filter((f) => AUDIO.test(f.name));
    const alignment = files.find((f) => MUSIC_ALIGNMENT.test(f.name));
    const musicStartS = alignment ? musicStartFromConfig(await alignment.text()) : null;
    const motion = files.filter((f) => MOTION.test(f.name) && !(f === alignment && musicStartS !== null));
    for (const f of files) {
      if (!AUDIO.test(f.name) && !MOTION.test(f.name) && !ASF.test(f.name) && !VIDEO.test(f.name)) {
        this.state.report('error', `${f.name}: not a file Keypose Studio reads (motion: C3D, TRC, BVH, ASF+AMC, JSON; music: WAV, MP3, OGG, FLAC; video: WebM, MP4)`);
      }
    }
    if (asfFiles.length && !motion.some((f) => /\.amc$/i.test(f.name))) {
      this.state.report('warning', `${asfFiles.map((f) => f.name).join(', ')}: an ASF holds only the skeleton; open it together with its AMC motion`);
    }
    for (const f of motion) await this.openMotion(f, asfFiles);
    if (audio.length) await this.openMusic(audio[0], musicStartS);
    if (audio.length > 1) this.state.report('warning', `one music file at a time: using ${audio[0].name}`);
    for (const f of files.filter((f) => VIDEO.test(f.name))) await this.openVideo?.(f);
  }

  /** `extra` is merged into the take (a video take's video facts). */
  async openMotion(file, asfFiles, extra = {}) {
    let companion;
    if (/\.amc$/i.test(file.name)) {
      const asf = asfFor(file.name, asfFiles);
      if (!asf) {
        this.state.report('error', `${file.name}: an AMC file needs its skeleton; open the ASF (e.g. ${file.name.split('_')[0]}.asf) together with it`);
        return;
      }
      companion = { fileName: asf.name, bytes: new Uint8Array(await asf.arrayBuffer()) };
    }
    this.state.setBusy({ label: `Reading ${file.name}…` });
    try {
      const bytes = new Uint8Array(await file.arrayBuffer());
      const transfer = [bytes.buffer, ...(companion ? [companion.bytes.buffer] : [])];
      const result = await this.core.call(CoreMessage.READ_TAKE, { bytes, fileName: file.name, companion }, { transfer });
      const take = { ...takeFromCore(result.take, { fileName: file.name, fallbackName: file.name.replace(/\.[^.]+$/, '') }), ...extra };
      // The user's own files replace the built-in demo.
      if (this.state.takes.some((t) => t.source === 'demo')) this.clearDemo();
      this.state.addTake(take);
      for (const w of take.warnings) this.state.report('warning', `${file.name}: ${w}`);
      this.state.report('info', `${file.name}: ${take.frameCount} frames at ${take.fps} fps, ${take.found.reduce((a, b) => a + b, 0)} of 33 body markers`);
    } catch (error) {
      this.state.report('error', `${file.name}: ${error.message}`);
    } finally {
      this.state.setBusy(null);
    }
  }

  clearDemo() {
    this.state.setTakes(this.state.takes.filter((t) => t.source !== 'demo'));
    if (this.state.music?.source === 'demo') {
      this.state.setMusic(null);
      this.state.setBeats(null);
      this.player.setMusic(null);
    }
  }

  async openMusic(file, startS = null) {
    this.state.setBusy({ label: `Decoding ${file.name}…` });
    try {
      const decoded = await decodeAudio(await file.arrayBuffer(), file.name);
      const buffer = startS ? alignedMusic(decoded.buffer, startS) : decoded.buffer;
      const mono = startS ? mixToMono(buffer) : decoded.mono;
      const sampleRate = decoded.sampleRate;
      if (startS) this.state.report('info', `${file.name}: the dance starts ${startS.toFixed(2)} s into the music (config.json); the music is aligned to it.`);
      if (this.state.music?.source === 'demo') this.clearDemo();
      this.player.setMusic(buffer);
      this.state.setMusic({ name: file.name, source: 'file', samples: mono, sampleRate, durationS: buffer.duration, startS: startS ?? 0 });
      await this.analyseMusic(mono, sampleRate, file.name);
    } catch (error) {
      this.state.report('error', error.message);
    } finally {
      this.state.setBusy(null);
    }
  }
}
