// A dance video in, takes out: opens the video, decodes its music, estimates the chosen dancers' poses (or takes
// them from the cache), hands each dancer's landmarks to the core as a joint take, and keeps stills of the
// keyposes. The panel (video-panel.js) is its face; analysis is the core's.
import { StateEvent } from '../app-state.js';
import { t } from '../i18n/i18n.js';
import { errorMessage } from '../ui/error-message.js';
import { message } from '../ui/message-text.js';
import { downloadText, safeFileName } from '../export/download.js';
import { webglRenderer } from './pose-estimator.js';
import { createVideoEstimator, DEFAULT_ESTIMATOR, DEFAULT_MODEL, DEFAULT_RATE, ESTIMATORS, estimatorFor, modelsOf } from './video-estimator.js';
import { estimateVideoPoses } from './estimate-video-poses.js';
import { landmarksToJoints } from './landmarks-to-joints.js';
import { cacheKey, cachedRun, keepRun } from './pose-cache.js';
import { hasAudioTrack } from './video-audio.js';
import { captureStills } from './video-stills.js';
import { openVideoElement } from './sample-video-frames.js';

/**
 * @typedef {import('./video-types').VideoRun} VideoRun
 * @typedef {import('./video-types').VideoFacts} VideoFacts
 * @typedef {import('./video-types').VideoTake} VideoTake
 * @typedef {import('./video-types').VideoProgress} VideoProgress
 * @typedef {import('./video-types').FramePoint} FramePoint
 */

/** Settings from the page's address (for tests, demos and comparisons):
 * ?videoRate=5&videoSeconds=4&videoEstimator=webgl&videoModel=lite. */
export function videoOptionsFromUrl(search = location.search) {
  const p = new URLSearchParams(search);
  const number = (/** @type {string} */ name, /** @type {number} */ fallback) => (Number(p.get(name)) > 0 ? Number(p.get(name)) : fallback);
  const asked = p.get('videoEstimator') ?? '';  // '' is no estimator's name, as a missing one is
  const askedModel = p.get('videoModel') ?? '';
  const explicit = ESTIMATORS.includes(asked);
  const estimator = explicit ? asked : DEFAULT_ESTIMATOR;
  const model = modelsOf(estimator).includes(askedModel) ? askedModel : DEFAULT_MODEL;
  return { rate: number('videoRate', DEFAULT_RATE), maxSeconds: number('videoSeconds', Infinity), estimator, model, explicitEstimator: explicit };
}

export class VideoOpener {
  /**
   * @param {{state: import('../app-state.js').AppState, loader: import('../load-files.js').FileLoader,
   *   onStills?: () => void}} context
   */
  constructor({ state, loader, onStills }) {
    this.state = state;
    this.loader = loader;
    this.onStills = onStills;
    this.options = videoOptionsFromUrl();
    /** @type {{file: File, url: string, width: number, height: number, duration: number, withAudio?: boolean} | null} */
    this.current = null;
    /** @type {FramePoint[]} in 0..1 of the frame: the dancers the user clicked */
    this.picks = [];
    /** @type {AbortController | null} */
    this.abort = null;
    /** @type {Set<(opener: VideoOpener, progress: VideoProgress | null) => void>} */
    this.listeners = new Set();
    /** @type {{secondsPerFrame: number, estimator: string, model: string, renderer: string | null, frames: number} | null} of the last run */
    this.measured = null;
    this.capturing = false;
    this.captureAgain = false;
    state.on(StateEvent.KEYPOSES, () => this.keepStills());
  }

  /** @param {(opener: VideoOpener, progress: VideoProgress | null) => void} listener */
  onChange(listener) { this.listeners.add(listener); }
  /** @param {VideoProgress | null} progress */
  changed(progress = null) { for (const l of this.listeners) l(this, progress); }
  get running() { return !!this.abort; }

  /** @param {File} file */
  async open(file) {
    const url = URL.createObjectURL(file);
    let video;
    try {
      video = await openVideoElement(url, file.name);
    } catch (error) {
      URL.revokeObjectURL(url);
      // An audio-only WebM is music.
      if (/** @type {{key?: string}} */ (error).key === 'video:noPicture' && await hasAudioTrack(file)) return this.loader.openMusic(file);
      this.state.report('error', errorMessage(error));
      return;
    }
    this.stop();
    this.current = { file, url, width: video.videoWidth, height: video.videoHeight, duration: video.duration };
    video.removeAttribute('src');
    this.picks = [];
    this.state.report('info', message('video:opened', { file: file.name, size: `${video.videoWidth}×${video.videoHeight}`, seconds: video.duration.toFixed(1) }));
    this.changed();
    if (await hasAudioTrack(file)) {
      this.current.withAudio = true;
      await this.loader.openMusic(file);
    } else {
      this.state.report('warning', message('video:noSound', { file: file.name }));
    }
    // The same video with the same settings was estimated before: no need to ask.
    if (await cachedRun(cacheKey(file, this.settings(null)))) await this.findPoses();
    this.changed();
  }

  /** @param {FramePoint | null} pick */
  settings(pick) {
    const { rate, maxSeconds, explicitEstimator } = this.options;
    const estimator = estimatorFor({ estimator: this.options.estimator, explicit: explicitEstimator, picked: !!pick });
    const model = modelsOf(estimator).includes(this.options.model) ? this.options.model : DEFAULT_MODEL;
    return { rate, maxSeconds, pick, estimator, model };
  }

  /** @param {FramePoint} point */
  pick(point) {
    if (this.running || !this.current) return;
    this.picks = [...this.picks, point].slice(-2);
    this.changed();
  }

  clearPicks() {
    this.picks = [];
    this.changed();
  }

  /** @param {number} rate */
  setRate(rate) {
    this.options = { ...this.options, rate };
    this.changed();
  }

  stop() {
    this.abort?.abort();
  }

  /** Estimates (or reads from the cache) each picked dancer's poses, or the one person's, and adds their takes. */
  async findPoses() {
    if (!this.current || this.running) return;
    const { file, url } = this.current;
    const who = this.picks.length ? this.picks : [null];
    this.abort = new AbortController();
    const signal = this.abort.signal;
    let estimator = null;
    let video = null;
    try {
      for (const [i, pick] of who.entries()) {
        const key = cacheKey(file, this.settings(pick));
        // The cache holds what keepRun put there.
        let run = /** @type {VideoRun | null} */ (await cachedRun(key));
        if (run) {
          this.state.report('info', message('video:fromCache', { file: file.name, rate: run.rate }));
        } else {
          if (!estimator) {
            this.changed({ done: 0, total: 1, label: message('video:loadingEstimator') });
            estimator = await createVideoEstimator(this.settings(pick));
            video = await openVideoElement(url, file.name);
          }
          const dancer = who.length > 1 ? i + 1 : null;
          // The video is opened with the estimator, above.
          run = await estimateVideoPoses({ video: /** @type {HTMLVideoElement} */ (video), ...this.settings(pick), estimator, signal,
            onProgress: (done, total) => this.changed({ done, total, label: dancer
              ? message('video:estimatingDancer', { dancer, done, total }) : message('video:estimating', { done, total }) }) });
          const used = this.settings(pick);
          this.measured = { secondsPerFrame: run.secondsPerFrame, estimator: used.estimator, model: used.model,
            renderer: used.estimator === 'webgl' ? webglRenderer() : null, frames: run.times.length };
          if (!run.stopped) await keepRun(key, run);
        }
        await this.addTake(run, { file, url, key, dancer: who.length > 1 ? i + 1 : null });
        if (signal.aborted) break;
      }
    } catch (error) {
      this.state.report('error', message('video:estimateFailed', { file: file.name, error: errorMessage(error) }));
    } finally {
      estimator?.close();
      if (video) video.removeAttribute('src');
      this.abort = null;
      this.changed();
    }
  }

  /**
   * `file`, `url`: the video the run is of (another may have been opened meanwhile).
   * @param {VideoRun} run
   * @param {{file: File, url: string, key: string, dancer: number | null}} of
   */
  async addTake(run, { file, url, key, dancer }) {
    // Estimating the same video and dancer again replaces its take rather than adding a twin.
    for (const t of this.state.takes.filter((t) => /** @type {VideoTake} */ (t).video?.key === key)) this.state.removeTake(t.id);
    const frames = run.times.length;
    const base = file.name.replace(/\.[^.]+$/, '');
    const name = dancer ? t('video:dancerTake', { base, dancer }) : base;
    const { json, confidence, confidentFrames } = landmarksToJoints(run.landmarks, { fps: run.rate, subject: name });
    if (run.stopped) this.state.report('warning', message('video:stopped', { file: file.name, frames, seconds: (frames / run.rate).toFixed(1) }));
    if (confidentFrames === 0) {
      this.state.report('error', message(dancer ? 'video:nobodyWhereClicked' : 'video:nobody', { file: file.name, frames }));
      return;
    }
    const share = confidentFrames / frames;
    const note = message('video:takeNote', { confident: confidentFrames, frames, share: Math.round(share * 100) });
    const joints = JSON.stringify(json);
    const jsonFile = new File([joints], `${name}.json`, { type: 'application/json' });
    // openMotion merges what it does not know into the take (its JSDoc does not say so yet): the video's facts.
    await this.loader.openMotion(jsonFile, [], /** @type {Parameters<import('../load-files.js').FileLoader['openMotion']>[2]} */ ({
      withMusic: Boolean(this.current?.withAudio),
      video: /** @type {VideoFacts} */ ({ key, url, fileName: file.name, rate: run.rate, confidence, confidentShare: share, note, boxes: run.boxes, stills: new Map(), joints }),
    }));
    this.state.report('info', message('video:takeMade', { name, note }));
  }

  /** Saves the selected video take's poses as joint JSON: the file the CLI and the app open like any other take,
   * named as scripts/estimate-videos.mjs names it (dance.mp4 → dance.joints.json), so that saved beside the video
   * it is what `keypose index build` indexes, and the script does not estimate that video again. */
  saveJoints() {
    const take = /** @type {VideoTake | null} */ (this.state.selectedTake);
    if (take?.video) downloadText(take.video.joints, `${safeFileName(take.name)}.joints.json`, 'application/json');
  }

  /** Captures the stills of the video takes' keyposes that are not captured yet, then lets the strip redraw. */
  async keepStills() {
    if (this.capturing) { this.captureAgain = true; return; }
    this.capturing = true;
    this.captureAgain = false;
    try {
      for (const take of /** @type {VideoTake[]} */ (this.state.takes)) {
        const analysis = this.state.keyposes.get(take.id);
        if (!take.video || !analysis) continue;
        const { boxes, stills } = take.video;
        const wanted = analysis.keyposes.map((k) => k.frame).filter((f) => !stills.has(f)).map((f) => ({
          key: f, time: f / take.fps, box: boxes && Number.isFinite(boxes[f * 4]) ? { x: boxes[f * 4], y: boxes[f * 4 + 1], width: boxes[f * 4 + 2], height: boxes[f * 4 + 3] } : undefined,
        }));
        if (!wanted.length) continue;
        for (const [f, still] of await captureStills(take.video.url, wanted)) stills.set(f, still);
        this.onStills?.();
      }
    } catch (error) {
      this.state.report('warning', message('video:stillsFailed', { error: errorMessage(error) }));
    } finally {
      this.capturing = false;
    }
    if (this.captureAgain) this.keepStills();
  }
}
