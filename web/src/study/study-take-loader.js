// The designer's way to open a researcher's take: the studio's own FileLoader over the page's analysis session
// (the core's readTake in its worker, music decoded and aligned as in the studio, an AMC with its ASF), then the
// core's beat tracker on the music and its keypose extraction on those beats. The session's state holds the take
// only while it is read: the designer keeps its takes itself. The files are kept as they are: the study folder
// ships them, and participants' browsers read them with the same core.
import { StateEvent } from '../app-state.js';
import { t } from '../i18n/i18n.js';
import { FileLoader } from '../load-files.js';
import { messageText } from '../ui/message-text.js';

const MOTION = /\.(c3d|trc|bvh|amc|json|csv)$/i;
const AUDIO = /\.(wav|mp3|ogg|oga|flac|m4a|aac|opus|webm)$/i;

/**
 * @param {import('../session/analysis-session.js').AnalysisSession} session
 * @param {File[]} files one take: its motion file, optionally its music (and dance-with-melody's config.json, an ASF)
 * @returns {Promise<{take?: {name: string, fps: number, frameCount: number, keyposeFrames: number[], positions: Float32Array,
 *   musicStartS: number, files: {motion: File, music?: File, companion?: File}}, messages: {level: string, text: string}[]}>}
 */
export async function openStudyTake(session, files) {
  const { state } = session;
  /** @type {{level: string, text: string}[]} */
  const messages = [];
  const seen = new Set(state.messages.map((m) => m.id));
  const collect = () => {
    for (const m of state.messages) {
      if (seen.has(m.id)) continue;
      seen.add(m.id);
      messages.push({ level: m.level, text: messageText(m.text) });
    }
  };
  const stopCollecting = state.on(StateEvent.MESSAGES, collect);
  /** @type {import('../core/boundary').BeatGrid | null} */
  let beats = null;
  const analyseMusic = async (/** @type {Float32Array} */ mono, /** @type {number} */ sampleRate) => {
    ({ beats } = await session.trackBeats(mono, sampleRate));
  };
  state.setTakes([]);
  state.setMusic(null);
  try {
    await new FileLoader({ session, player: { setMusic() {} }, analyseMusic }).open(files);
    const take = state.takes[0];
    if (!take) return { messages };
    if (state.takes.length > 1) messages.push({ level: 'warning', text: t('study:designer.oneTake', { file: take.fileName }) });

    // re-typed: tsc narrows `beats` to null, not seeing that analyseMusic sets it during open()
    const beatTimes = /** @type {import('../core/boundary').BeatGrid | null} */ (beats)?.times ?? new Float64Array(0);
    if (!beats) messages.push({ level: 'warning', text: t('study:designer.noMusic', { file: take.fileName }) });
    const { keyposes } = await session.keyposesOf(take, beatTimes);
    const motion = files.find((f) => f.name === take.fileName);
    if (!motion) return { messages };
    const musicOfTake = state.music;
    const music = musicOfTake ? files.find((f) => f.name === musicOfTake.name) : undefined;
    const companion = /\.amc$/i.test(motion.name) ? files.find((f) => /\.asf$/i.test(f.name)) : undefined;
    return {
      messages,
      take: {
        name: take.name && take.name !== motion.name.replace(/\.[^.]+$/, '') ? take.name : motion.name.replace(/\.[^.]+$/, ''),
        fps: take.fps, frameCount: take.frameCount, keyposeFrames: keyposes.map((k) => k.frame), positions: take.positions,
        musicStartS: state.music?.startS ?? 0, files: { motion, ...(music ? { music } : {}), ...(companion ? { companion } : {}) },
      },
    };
  } finally {
    collect();
    stopCollecting();
    state.setTakes([]);
    state.setMusic(null);
  }
}

export const acceptsTakeFiles = (/** @type {string} */ name) => MOTION.test(name) || AUDIO.test(name) || /\.asf$/i.test(name);
