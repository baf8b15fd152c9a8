// The designer's way to open a researcher's take: the studio's own FileLoader (the core's readTake in the
// worker, music decoded and aligned as in the studio, an AMC with its ASF), into a small state of its own,
// then the core's beat tracker on the music and its keypose extraction on those beats. The files are kept as
// they are: the study folder ships them, and participants' browsers read them with the same core.
import { t } from '../i18n/i18n.js';
import { CoreMessage } from '../core/messages.js';
import { FileLoader } from '../load-files.js';

const MOTION = /\.(c3d|trc|bvh|amc|json|csv)$/i;
const AUDIO = /\.(wav|mp3|ogg|oga|flac|m4a|aac|opus|webm)$/i;

/**
 * @param {import('../core/core-client.js').CoreClient} core
 * @param {File[]} files one take: its motion file, optionally its music (and dance-with-melody's config.json, an ASF)
 * @returns {Promise<{take?: {name, fps, frameCount, keyposeFrames: number[], positions: Float32Array, musicStartS: number, files: {motion: File,
 *   music?: File, companion?: File}}, messages: {level: string, text: string}[]}>}
 */
export async function openStudyTake(core, files) {
  const messages = [];
  let beats = null;
  const state = {
    takes: [], music: null,
    report: (level, text) => messages.push({ level, text }),
    setBusy() {}, setBeats() {},
    addTake(take) { this.takes.push(take); },
    setTakes(takes) { this.takes = takes; },
    setMusic(music) { this.music = music; },
  };
  const analyseMusic = async (mono, sampleRate) => {
    const samples = mono.slice();
    ({ beats } = await core.call(CoreMessage.TRACK_BEATS, { samples, sampleRate }, { transfer: [samples.buffer] }));
  };
  await new FileLoader({ state, core, player: { setMusic() {} }, analyseMusic }).open(files);
  const take = state.takes[0];
  if (!take) return { messages };
  if (state.takes.length > 1) messages.push({ level: 'warning', text: t('study:designer.oneTake', { file: take.fileName }) });

  const beatTimes = beats?.times ?? new Float64Array(0);
  if (!beats) messages.push({ level: 'warning', text: t('study:designer.noMusic', { file: take.fileName }) });
  const { keyposes } = await core.call(CoreMessage.EXTRACT_KEYPOSES, { positions: take.positions, fps: take.fps, beatTimes });
  const motion = files.find((f) => f.name === take.fileName);
  const music = state.music ? files.find((f) => f.name === state.music.name) : undefined;
  const companion = /\.amc$/i.test(motion.name) ? files.find((f) => /\.asf$/i.test(f.name)) : undefined;
  return {
    messages,
    take: {
      name: take.name && take.name !== motion.name.replace(/\.[^.]+$/, '') ? take.name : motion.name.replace(/\.[^.]+$/, ''),
      fps: take.fps, frameCount: take.frameCount, keyposeFrames: keyposes.map((k) => k.frame), positions: take.positions,
      musicStartS: state.music?.startS ?? 0, files: { motion, ...(music ? { music } : {}), ...(companion ? { companion } : {}) },
    },
  };
}

export const acceptsTakeFiles = (name) => MOTION.test(name) || AUDIO.test(name) || /\.asf$/i.test(name);
