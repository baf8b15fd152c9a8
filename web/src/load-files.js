// Opening files: sorts dropped/picked files into music and motion, reads each (I/O here, parsing in the core),
// and puts the results into the state. A bad file gives its message and leaves everything else as it was.
import { decodeAudio, mixToMono } from './audio/decode-audio.js';
import { bodyModel } from './body-model.js';
import { ErrorCode } from './core/error-codes.js';
import { t } from './i18n/i18n.js';
import { loadMapping, mappingDocument, rigSignature, saveMapping } from './io/mapping-store.js';
import { readSkinnedAnimation, SKINNED } from './io/read-skinned-animation.js';
import { takeFromCore } from './take-from-core.js';
import { errorMessage } from './ui/error-message.js';
import { fpsText } from './ui/fps-text.js';
import { chooseFromList, mappingIsUnsure, openMappingDialog } from './ui/mapping-dialog.js';
import { message } from './ui/message-text.js';
import { rigName } from './ui/rig-name.js';

const AUDIO = /\.(wav|mp3|ogg|oga|flac|m4a|aac|opus)$/i;
const VIDEO = /\.(webm|mp4|m4v|mov|mkv|ogv)$/i;  // the video module's (web/src/video); an audio-only WebM ends as music
const MOTION = /\.(c3d|trc|bvh|amc|json|csv|fbx|glb|gltf)$/i;
/**
 * @typedef {import('./app-state.js').Take} Take
 * @typedef {import('./app-state.js').MessageContent} MessageContent
 * @typedef {import('./io/mapping-store.js').MappingDocument} MappingDocument
 * @typedef {File & {signature?: string}} MotionFile a motion file, with its rig's signature once read
 * @typedef {{withMusic?: boolean, mapping?: MappingDocument, replace?: Take | null, [extra: string]: unknown}} MotionOptions
 *   mapping: read with this fix; replace: the take the result replaces; the rest is merged into the take
 */

// The formats by the core's names: codes as they are, described ones in the page's language.
/** @type {Record<string, MessageContent>} */
const FORMAT_NAMES = { c3d: 'C3D', trc: 'TRC', bvh: 'BVH', amc: 'ASF/AMC', 'skeleton-json': message('studio:format.skeletonJson'),
  'keypose-joints': message('studio:format.jointJson'), 'magnetic-csv': message('studio:format.magneticCsv') };

/**
 * One line per opened file: format, rig, markers, height, rate (a message; `format` a string or a message).
 * @param {string} fileName
 * @param {Pick<Take, 'found' | 'fps' | 'fpsAssumed' | 'mapping'>} take
 * @param {MessageContent} format
 */
export function openedSummary(fileName, take, format) {
  /** @type {Partial<import('./core/boundary').BodyMapping>} */
  const m = take.mapping ?? {};
  const found = take.found.reduce((a, b) => a + b, 0);
  const parts = [format];
  // The rig's name comes from the core: a rig's or set's name stays as it is, the generic ones are translated.
  if (m.rig) parts.push(/markers$/.test(m.rig) ? rigName(m.rig) : message('studio:opened.rig', { rig: rigName(m.rig) }));
  parts.push(message('studio:opened.markers', { found }));
  if (m.heightM && m.heightM > 0) parts.push(message(m.scale && m.scale !== 1 ? 'studio:opened.heightScaled' : 'studio:opened.height', { height: m.heightM.toFixed(2) }));
  if (m.turnedUpright) parts.push(message('studio:opened.upright'));
  // A partial marker set says it in the same line: what is missing and which analyses cannot run.
  if (m.analysesUnavailable?.length) parts.push(message('studio:opened.partial', { missing: m.missing, unavailable: m.analysesUnavailable }));
  parts.push(fpsText(take.fps, take.fpsAssumed));
  return message('studio:opened.summary', { file: fileName, parts });
}
const ASF = /\.asf$/i;
// dance-with-melody keeps, beside each dance, a config.json saying where in its music the dance starts.
const MUSIC_ALIGNMENT = /^config\.json$/i;
const ALIGNMENT_MUSIC_FPS = 25;  // that dataset's music frame rate

/**
 * Seconds into the music where the motion starts, from a dance-with-melody config.json; null if it is not one.
 * @param {string} text
 * @returns {number | null}
 */
export function musicStartFromConfig(text) {
  try {
    const config = JSON.parse(text);
    const start = config?.start_position;
    return Number.isFinite(start) && start >= 0 ? start / ALIGNMENT_MUSIC_FPS : null;
  } catch {
    return null;
  }
}

/**
 * The music from `startS` on, so that its time 0 is the motion's frame 0.
 * @param {AudioBuffer} buffer
 * @param {number} startS
 */
export function alignedMusic(buffer, startS) {
  const first = Math.min(buffer.length - 1, Math.round(startS * buffer.sampleRate));
  const aligned = new AudioBuffer({ length: buffer.length - first, numberOfChannels: buffer.numberOfChannels, sampleRate: buffer.sampleRate });
  for (let c = 0; c < buffer.numberOfChannels; c++) aligned.copyToChannel(buffer.getChannelData(c).subarray(first), c);
  return aligned;
}

/**
 * The ASF that goes with an AMC among the given files: CMU naming (05_02.amc → 05.asf), else the only ASF.
 * @template {{name: string}} F
 * @param {string} amcName
 * @param {F[]} asfFiles
 * @returns {F | null}
 */
export function asfFor(amcName, asfFiles) {
  const subject = amcName.replace(/\.amc$/i, '').split('_')[0].toLowerCase();
  return asfFiles.find((f) => f.name.replace(ASF, '').toLowerCase() === subject) ?? (asfFiles.length === 1 ? asfFiles[0] : null);
}

export class FileLoader {
  /**
   * @param {{session: import('./session/analysis-session.js').AnalysisSession, player: {setMusic: (buffer: AudioBuffer | null) => void},
   *   analyseMusic: (samples: Float32Array, sampleRate: number, name: string, startS?: number) => Promise<void>,
   *   openVideo?: (file: File) => Promise<void>}} context
   */
  constructor({ session, player, analyseMusic, openVideo }) {
    this.session = session;
    this.state = session.state;
    this.openVideo = openVideo;
    this.player = player;
    this.analyseMusic = analyseMusic;
  }

  /** @param {MotionFile[]} files */
  async open(files) {
    const asfFiles = files.filter((f) => ASF.test(f.name));
    const audio = files.filter((f) => AUDIO.test(f.name));
    const alignment = files.find((f) => MUSIC_ALIGNMENT.test(f.name));
    const musicStartS = alignment ? musicStartFromConfig(await alignment.text()) : null;
    const motion = files.filter((f) => MOTION.test(f.name) && !(f === alignment && musicStartS !== null));
    for (const f of files) {
      if (!AUDIO.test(f.name) && !MOTION.test(f.name) && !ASF.test(f.name) && !VIDEO.test(f.name)) {
        this.state.report('error', message('studio:notReadable', { file: f.name }));
      }
    }
    if (asfFiles.length && !motion.some((f) => /\.amc$/i.test(f.name))) {
      this.state.report('warning', message('studio:asfAlone', { files: asfFiles.map((f) => f.name) }));
    }
    // Music belongs to the takes opened with it; a take opened without music gets beats from its own motion.
    for (const f of motion) await this.openMotion(f, asfFiles, { withMusic: audio.length > 0 });
    if (audio.length) await this.openMusic(audio[0], musicStartS, { alone: motion.length === 0 });
    if (audio.length > 1) this.state.report('warning', message('studio:oneMusic', { file: audio[0].name }));
    for (const f of files.filter((f) => VIDEO.test(f.name))) await this.openVideo?.(f);
  }

  /**
   * `extra` is merged into the take (a video take's video facts).
   * @param {MotionFile} file
   * @param {File[]} asfFiles
   * @param {MotionOptions} [options]
   * @returns {Promise<void>}
   */
  async openMotion(file, asfFiles, { withMusic = false, mapping = undefined, replace = null, ...extra } = {}) {
    let companion;
    if (/\.amc$/i.test(file.name)) {
      const asf = asfFor(file.name, asfFiles);
      if (!asf) {
        this.state.report('error', message('studio:amcNeedsAsf', { file: file.name, asf: `${file.name.split('_')[0]}.asf` }));
        return;
      }
      companion = { fileName: asf.name, bytes: new Uint8Array(await asf.arrayBuffer()) };
    }
    this.state.setBusy({ label: message('studio:reading', { file: file.name }) });
    /** @type {{labels: string[], stored: MappingDocument | null, guess?: import('./core/boundary').MarkerGuess} | null} */
    let refused = null;  // markers the core could not place by name: assigned by hand
    try {
      let bytes = new Uint8Array(await file.arrayBuffer());
      let coreName = file.name;
      let format = null;
      if (SKINNED.test(file.name)) {
        const animation = await readSkinnedAnimation(bytes, file.name, {
          chooseAnimation: (names, index) => chooseFromList(message('studio:mapping.whichAnimation', { file: file.name }), names, index),
        });
        bytes = new TextEncoder().encode(animation.json);
        coreName = `${file.name}.json`;
        format = message('studio:format.skinned', { format: /** @type {string} split gives one part at least */ (file.name.split('.').pop()).toUpperCase(), clip: animation.clipName });
      }
      const signature = file.signature;
      const remembered = mapping ?? (signature ? loadMapping(signature) : null);
      const result = await this.session.readTake({ bytes, fileName: coreName, companion, mapping: remembered ?? undefined });
      // The app's take: the core's facts plus what the page keeps beside them (mapping, file, music, video).
      const take = /** @type {Take} */ ({ ...takeFromCore(result.take, { fileName: file.name, fallbackName: file.name.replace(/\.[^.]+$/, '') }), ...extra });
      take.mapping = result.take.mapping;
      take.file = file;
      take.withoutMusic = !withMusic;
      take.signature = rigSignature(take.labels);
      file.signature = take.signature;
      // A remembered fix for this rig: read again with it (the signature is known only once read).
      if (!remembered && mapping === undefined) {
        const stored = loadMapping(take.signature);
        if (stored) {
          this.state.setBusy(null);
          await this.openMotion(file, asfFiles, { withMusic, mapping: stored, replace, ...extra });
          this.state.report('info', message('studio:mapping.applied', { file: file.name, count: Object.keys(stored.parts).length }));
          return;
        }
      }
      if (take.withoutMusic) await this.beatsFromMotion(take);
      // The user's own files replace the built-in demo.
      if (this.state.takes.some((t) => t.source === 'demo')) this.clearDemo();
      if (replace) {
        take.name = replace.name;
        this.state.setTakes(this.state.takes.map((t) => (t.id === replace.id ? take : t)));
        this.state.select(take.id);
      } else {
        this.state.addTake(take);
      }
      const m = take.mapping;
      this.state.report(m?.analysesUnavailable?.length ? 'warning' : 'info', openedSummary(file.name, take, format ?? FORMAT_NAMES[take.format] ?? take.format));
      if (mappingIsUnsure(m) && !replace && !mapping) await this.editMapping(take);
    } catch (error) {
      // A CoreError (error-codes.js) when the core refused the file; anything else has none of these fields.
      const refusal = /** @type {{code?: string, labels?: string[], guess?: import('./core/boundary').MarkerGuess}} */ (error);
      const labels = refusal.labels ?? [];
      const assignable = refusal.code === ErrorCode.NOT_ENOUGH_DATA && labels.length > 0 && mapping === undefined;
      const stored = assignable ? loadMapping(rigSignature(labels)) : null;
      if (!stored) this.state.report('error', message('studio:fileError', { file: file.name, error: errorMessage(error) }));
      if (assignable) refused = { labels, stored, guess: refusal.guess };
    } finally {
      this.state.setBusy(null);
    }
    if (refused?.stored) {
      await this.openMotion(file, asfFiles, { withMusic, mapping: refused.stored, replace, ...extra });
      this.state.report('info', t('rigs:assignedApplied', { file: file.name, count: Object.keys(refused.stored.parts).length }));
    } else if (refused) {
      await this.assignMarkers(file, refused.labels, { withMusic, asfFiles, guess: refused.guess });
    }
  }

  /**
   * Markers without usable names: the dialog lists the 33 body markers, each to be given one of the file's,
   * starting from the core's guess by their places when it made one (each shown as unsure).
   * @param {MotionFile} file
   * @param {string[]} labels
   * @param {{withMusic: boolean, asfFiles: File[], guess?: import('./core/boundary').MarkerGuess}} options
   */
  assignMarkers(file, labels, { withMusic, asfFiles, guess }) {
    const signature = rigSignature(labels);
    const parts = bodyModel.markers.map((m) => m.name);
    const sources = parts.map((p) => guess?.parts[p] ?? '');
    const confidence = parts.map((p) => (guess?.parts[p] ? guess.confidence[p] ?? 0 : 0));
    const take = { name: file.name.replace(/\.[^.]+$/, ''), fileName: file.name, labels, mapping: { rig: '', parts, sources, confidence } };
    const exportDocument = (/** @type {Record<string, string>} */ chosen) => mappingDocument(signature, chosen);
    return openMappingDialog({
      take,
      assign: true,
      exportDocument,
      onApply: async (/** @type {Record<string, string>} */ chosen) => {
        const doc = exportDocument(chosen);
        if (!saveMapping(doc)) this.state.report('warning', message('studio:mapping.notStored'));
        await this.openMotion(file, asfFiles, { withMusic, mapping: doc });
      },
    });
  }

  /**
   * Beats for a take without music, from its own motion (labelled so), with the lane showing its energy.
   * @param {Take} take
   */
  async beatsFromMotion(take) {
    try {
      await this.session.beatsFromMotion(take);
    } catch (error) {
      take.ownBeats = null;
      this.state.report('warning', message('studio:noMotionBeats', { take: take.name, error: errorMessage(error) }));
    }
  }

  /**
   * The mapping dialog for a skeleton take: a fix re-reads the file with it and is remembered for the rig.
   * @param {Take} take
   */
  editMapping(take) {
    if (!take.mapping?.parts?.length || !take.file) return Promise.resolve();
    // A take read from a file has its rig's signature (openMotion sets both).
    const signatureOf = () => /** @type {string} */ (take.signature);
    /**
     * @param {Record<string, string>} parts
     * @param {number} [scale]
     */
    const exportDocument = (parts, scale = 0) => {
      const stored = loadMapping(signatureOf());
      return mappingDocument(signatureOf(), { ...(stored?.parts ?? {}), ...parts }, scale || stored?.scale || 0);
    };
    return openMappingDialog({
      take,
      exportDocument,
      onApply: async (/** @type {Record<string, string>} */ parts, /** @type {{scale?: number}} */ { scale = 0 } = {}) => {
        const doc = exportDocument(parts, scale);
        if (!saveMapping(doc)) this.state.report('warning', message('studio:mapping.notStored'));
        await this.openMotion(/** @type {MotionFile} checked above */ (take.file), [], { withMusic: !take.withoutMusic, mapping: doc, replace: take });
      },
    });
  }

  clearDemo() {
    this.state.setTakes(this.state.takes.filter((t) => t.source !== 'demo'));
    if (this.state.music?.source === 'demo') {
      this.state.setMusic(null);
      this.state.setBeats(null);
      this.player.setMusic(null);
    }
  }

  /**
   * @param {File} file
   * @param {number | null} [startS] where in the music the motion starts (a dance-with-melody config.json)
   * @param {{alone?: boolean}} [options] alone: opened without motion
   */
  async openMusic(file, startS = null, { alone = true } = {}) {
    this.state.setBusy({ label: message('studio:decoding', { file: file.name }) });
    try {
      const decoded = await decodeAudio(await file.arrayBuffer(), file.name);
      const buffer = startS ? alignedMusic(decoded.buffer, startS) : decoded.buffer;
      const mono = startS ? mixToMono(buffer) : decoded.mono;
      const sampleRate = decoded.sampleRate;
      if (startS) this.state.report('info', message('studio:musicAligned', { file: file.name, start: startS.toFixed(2) }));
      if (this.state.music?.source === 'demo') this.clearDemo();
      // Music opened on its own belongs to the takes that had none.
      if (alone) for (const t of this.state.takes) t.withoutMusic = false;
      this.player.setMusic(buffer);
      this.state.setMusic({ name: file.name, source: 'file', samples: mono, sampleRate, durationS: buffer.duration, startS: startS ?? 0 });
      await this.analyseMusic(mono, sampleRate, file.name);
    } catch (error) {
      this.state.report('error', errorMessage(error));
    } finally {
      this.state.setBusy(null);
    }
  }
}
