// One mini-study answer as a stored row: the study page's trial columns (web/src/study/trial-row.js), so the
// owner's results, the binomial test and the CSV export read exhibit answers as they read a study's trials.

export const EXHIBIT_STUDY_ID = 'exhibit';

/**
 * @param {{sessionId: string, answerNumber: number, take: {name: string, index: number}, dims: number,
 *   approach: number, keyposeSide: 'left'|'right', responseSide: 'left'|'right', rtMs: number}} answer
 */
export function exhibitAnswerRow({ sessionId, answerNumber, take, dims, approach, keyposeSide, responseSide, rtMs }) {
  /** @param {'left'|'right'} side */
  const method = (side) => (side === keyposeSide ? 'keypose' : 'uniform');
  return {
    study_id: EXHIBIT_STUDY_ID, participant_id: sessionId, session_id: sessionId, session_key: sessionId, platform: 'exhibit',
    trial_type: 'exhibit-ab', trial_id: answerNumber, trial_index: answerNumber, trial_number: answerNumber + 1, rt: Math.round(rtMs),
    trial_kind: 'test', is_practice: false, is_attention_check: false, sequence_id: `${take.index}-k${dims}`,
    stimulus_take: take.name, stimulus_take_index: take.index, approach, dimensions: dims, left_dimensions: dims, right_dimensions: dims,
    left_method: method('left'), right_method: method('right'), keypose_side: keyposeSide, response_side: responseSide,
    response_source: 'touch', chosen_method: method(responseSide), chose_keypose: responseSide === keyposeSide, kiosk: true,
    saved_at: new Date().toISOString(),
  };
}
