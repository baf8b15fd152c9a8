// The study's stimuli, made by the analysis core in its worker: the takes (the demo's performers, or the take
// files of a study folder, read by the core's readTake like the studio reads them), each one's keyposes, and
// for every performer × dimensions the original cycle with its keypose-based and uniform-based reconstructions;
// or, for a folder whose designer precomputed them with the same core, those arrays read from its stimuli.bin.
import { t } from '../i18n/i18n.js';
import { precomputedStimulusSet } from './precomputed-stimuli.js';
import { stimulusSet } from './stimulus-set.js';

/**
 * Reads the bytes of a file of the study folder (same origin as the page: the page's CSP allows no other).
 * @param {URL} url
 */
async function fetchBytes(url) {
  const response = await fetch(url, { credentials: 'same-origin' });
  if (!response.ok) throw new Error(t('study:errors.fileNotLoaded', { file: url.pathname, status: `${response.status} ${response.statusText}`.trim() }));
  return new Uint8Array(await response.arrayBuffer());
}

/** @param {string} path */
const baseName = (path) => /** @type {string} */ (path.split('/').pop());

// Each take's stimulus is the core's one rule for a motion excerpt (core/lowdim/compare_prototypes.h,
// excerpt_without_cycle): its repeating cycle, or, for a take that does not repeat (a researcher's own dance, most
// often), its first keyposes. The designer, every participant's browser, the Eigen motion view and the exhibit
// all ask the core, so the stimuli they rebuild agree.

/** @typedef {import('../session/analysis-session.js').AnalysisSession} AnalysisSession */
/**
 * What of a parsed study the stimuli depend on.
 * @typedef {{stimuli: {source?: string, demoOptions?: import('../core/boundary').SynthesizeDemoOptions,
 *   performers?: number[], takes?: {name: string, file: string, companion?: string, keyposeFrames?: number[]}[],
 *   precomputed?: string},
 *   dimensions: number[], approach: number}} StimuliConfig
 */
/** @typedef {{index: number, name: string, file: string|null}} StimulusPerformer */
/**
 * The chosen takes as the core's rebuildTakes wants them.
 * @typedef {{positions: Float32Array, fps: number, keyposeFrames: Int32Array, name: string}} RebuildTake
 */
/** @typedef {{performers: StimulusPerformer[], list: number[], takes: RebuildTake[]}} ChosenTakes */

/**
 * The demo's performers with keyposes found on its beats.
 * @param {AnalysisSession} session
 * @param {StimuliConfig} config
 * @param {number[]|undefined} chosen
 * @param {(label: string) => void} onProgress
 * @returns {Promise<ChosenTakes>}
 */
async function demoTakes(session, config, chosen, onProgress) {
  const demo = await session.synthesizeDemo(config.stimuli.demoOptions ?? {});
  const performers = demo.performers.map((p, index) => ({ index, name: p.name || t('study:performer', { n: index + 1 }), file: null }));
  const list = chosen ?? performers.map((p) => p.index);
  for (const index of list) {
    if (index >= performers.length) throw new Error(t('study:errors.noSuchPerformer', { index, n: performers.length, last: performers.length - 1 }));
  }
  const takes = [];
  for (const [n, index] of list.entries()) {
    onProgress(t('study:welcome.findingKeyposes', { n: n + 1, total: list.length }));
    const p = demo.performers[index];
    const { keyposes } = await session.keyposesOf(p, demo.beats.times);
    takes.push({ positions: p.positions, fps: p.fps, keyposeFrames: Int32Array.from(keyposes, (k) => k.frame), name: performers[index].name });
  }
  return { performers, list, takes };
}

/**
 * The study folder's takes: each file read by the core, with the keyposes the designer found for it.
 * @param {AnalysisSession} session
 * @param {StimuliConfig} config
 * @param {number[]|undefined} chosen
 * @param {(label: string) => void} onProgress
 * @param {string} baseUrl
 * @returns {Promise<ChosenTakes>}
 */
async function fileTakes(session, config, chosen, onProgress, baseUrl) {
  const entries = /** @type {NonNullable<StimuliConfig['stimuli']['takes']>} */ (config.stimuli.takes);  // a file study has takes (study-config.js)
  const performers = entries.map((t, index) => ({ index, name: t.name, file: t.file }));
  const list = chosen ?? performers.map((p) => p.index);
  const takes = [];
  for (const [n, index] of list.entries()) {
    const entry = entries[index];
    onProgress(t('study:welcome.loadingDancers', { n: n + 1, total: list.length }));
    const bytes = await fetchBytes(new URL(entry.file, baseUrl));
    const companion = entry.companion ? { fileName: baseName(entry.companion), bytes: await fetchBytes(new URL(entry.companion, baseUrl)) } : undefined;
    const { take } = await session.readTake({ bytes, fileName: baseName(entry.file), companion });
    let frames = entry.keyposeFrames;
    if (!frames) {
      const { keyposes } = await session.keyposesOf(take, new Float64Array(0));
      frames = keyposes.map((k) => k.frame);
    }
    const last = Math.max(...frames);
    if (last >= take.frameCount) throw new Error(t('study:errors.keyposeBeyondTake', { file: entry.file, last, frames: take.frameCount }));
    takes.push({ positions: take.positions, fps: take.fps, keyposeFrames: Int32Array.from(frames), name: entry.name });
  }
  return { performers, list, takes };
}

/**
 * @param {AnalysisSession} session
 * @param {StimuliConfig} config a parsed study
 * @param {(label: string) => void} [onProgress]
 * @param {{baseUrl?: string}} [where] the address of study.json (take files are relative to it)
 * @returns {Promise<{performers: {index: number, name: string, file: string|null}[], performerCount: number,
 *   bytes: number, sequence: (take: number, dims: number) => {original: Float32Array, keypose: Float32Array,
 *   uniform: Float32Array, frozen: Float32Array, fps: number}}>}
 */
export async function makeStudyStimuli(session, config, onProgress = () => {}, { baseUrl = location.href } = {}) {
  onProgress(t('study:welcome.preparing'));
  if (config.stimuli.source === 'file' && config.stimuli.precomputed) {
    return precomputedStimulusSet(await fetchBytes(new URL(config.stimuli.precomputed, baseUrl)), config);
  }
  const { performers, list, lowDim } = await prepareInThisBrowser(session, config, onProgress, baseUrl);
  return stimulusSet({ performers, dimensions: config.dimensions, byTake: new Map(list.map((index, i) => [index, lowDim.takes[i]])) });
}

/**
 * The takes read and keyposed here, then the core's lowDim on them.
 * @param {AnalysisSession} session
 * @param {StimuliConfig} config
 * @param {(label: string) => void} onProgress
 * @param {string} baseUrl
 */
async function prepareInThisBrowser(session, config, onProgress, baseUrl) {
  const chosen = config.stimuli.performers;
  const { performers, list, takes } = config.stimuli.source === 'file'
    ? await fileTakes(session, config, chosen, onProgress, baseUrl)
    : await demoTakes(session, config, chosen, onProgress);
  onProgress(t('study:welcome.makingMotions'));
  const dims = Int32Array.from(config.dimensions);
  const lowDim = await session.rebuildTakes({ takes, dims, approach: config.approach });
  // The core clips dimensions to what its prototypes have; a study must show what it says it shows.
  config.dimensions.forEach((d, i) => {
    if (lowDim.dims && lowDim.dims[i] !== d) {
      throw new Error(t('study:errors.tooManyDims', { wrong: d, max: lowDim.maxDims }));
    }
  });
  return { performers, list, lowDim };
}
