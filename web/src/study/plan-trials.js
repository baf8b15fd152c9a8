// Randomisation and counterbalancing of one participant's trials, reproducible from the study seed and the
// participant id. Sides are balanced within each sequence (its repetitions split evenly between left and right);
// when a sequence is judged an odd number of times, the extra side alternates over the sequences and flips with
// the participant's condition (A/B), so sides balance over a participant's sequences and over participants.
import { hashToSeed, randomInt, seededRandom, shuffled } from './seeded-random.js';

/** @typedef {import('./study-types').PlannedTrial} PlannedTrial */

export const Method = Object.freeze({ KEYPOSE: 'keypose', UNIFORM: 'uniform', ORIGINAL: 'original', FROZEN: 'frozen' });
export const TrialKind = Object.freeze({ PRACTICE: 'practice', TEST: 'test', ATTENTION: 'attention' });

/**
 * The participant's own seed: the study seed and the participant id hashed together.
 * @param {number} studySeed
 * @param {string} participantId
 */
export function participantSeed(studySeed, participantId) {
  return hashToSeed(`${studySeed >>> 0}:${participantId}`);
}

/**
 * Every performer × dimensions pair of a study, in file order: the sequences it can show.
 * @param {import('./study-types').StudyConfig} config
 * @param {number} performerCount
 * @returns {{take: number, dimensions: number}[]}
 */
export function candidateSequences(config, performerCount) {
  const performers = config.stimuli.performers ?? [...Array(performerCount).keys()];
  return performers.flatMap((/** @type {number} */ take) => config.dimensions.map((/** @type {number} */ dimensions) => ({ take, dimensions })));
}

/** @param {string} method @param {string} keyposeSide */
function sides(method, keyposeSide) {
  const other = method === Method.ORIGINAL ? Method.FROZEN : Method.UNIFORM;
  return keyposeSide === 'left' ? { left_method: method, right_method: other } : { left_method: other, right_method: method };
}

/**
 * @param {import('./study-types').StudyConfig} config a parsed study (study-config.js)
 * @param {{performerCount: number, participantId: string}} who
 * @returns {{condition: 'A'|'B', seed: number, trials: PlannedTrial[]}} trials in the order shown; every one records
 *   its kind, sequence, take, dimensions, repetition and the method on each side
 */
export function planTrials(config, { performerCount, participantId }) {
  const seed = participantSeed(config.seed, participantId);
  const random = seededRandom(seed);
  const condition = randomInt(random, 2) === 0 ? 'A' : 'B';
  const flip = condition === 'B' ? 1 : 0;

  const all = candidateSequences(config, performerCount);
  const count = Math.min(config.sequences ?? all.length, all.length);
  // A seeded draw when fewer sequences are shown than exist; file order kept among the drawn.
  const drawn = shuffled(all.map((_, i) => i), random).slice(0, count).sort((a, b) => a - b).map((i) => all[i]);

  /** @type {PlannedTrial[]} */
  const test = [];
  drawn.forEach((sequence, s) => {
    const r = config.repetitions;
    const half = Math.floor(r / 2);
    const sideList = [...Array(half).fill('left'), ...Array(half).fill('right')];
    if (r % 2) sideList.push((s + flip) % 2 === 0 ? 'left' : 'right');
    shuffled(sideList, random).forEach((keyposeSide, repetition) => {
      test.push({
        kind: TrialKind.TEST, sequence_id: `${sequence.take}-k${sequence.dimensions}`, take: sequence.take,
        dimensions: sequence.dimensions, repetition: repetition + 1, keypose_side: keyposeSide, ...sides(Method.KEYPOSE, keyposeSide),
      });
    });
  });
  const trials = shuffled(test, random);

  if (config.attentionCheck && drawn.length) {
    const sequence = drawn[randomInt(random, drawn.length)];
    const correctSide = randomInt(random, 2) === 0 ? 'left' : 'right';
    // Never first, so the participant has seen a real trial before it.
    const at = 1 + randomInt(random, trials.length);
    trials.splice(at, 0, {
      kind: TrialKind.ATTENTION, sequence_id: `${sequence.take}-check`, take: sequence.take, dimensions: sequence.dimensions,
      repetition: 1, keypose_side: null, ...sides(Method.ORIGINAL, correctSide),
    });
  }
  if (config.practice && drawn.length) {
    const sequence = drawn[0];
    const keyposeSide = randomInt(random, 2) === 0 ? 'left' : 'right';
    trials.unshift({
      kind: TrialKind.PRACTICE, sequence_id: `${sequence.take}-practice`, take: sequence.take, dimensions: sequence.dimensions,
      repetition: 1, keypose_side: keyposeSide, ...sides(Method.KEYPOSE, keyposeSide),
    });
  }
  trials.forEach((t, i) => { t.trial_number = i + 1; t.trial_id = `t${i + 1}-${t.sequence_id}`; });
  return { condition, seed, trials };
}
