// One exported row per trial: jsPsych's own fields (trial_type, trial_index, time_elapsed, rt) and the study's,
// in a fixed column order so that every export of a study has the same header.

export const TRIAL_COLUMNS = Object.freeze([
  'study_id', 'participant_id', 'session_id', 'platform', 'platform_study_id', 'condition', 'seed', 'participant_seed',
  'trial_type', 'trial_index', 'trial_number', 'time_elapsed', 'rt',
  'trial_kind', 'is_practice', 'is_attention_check', 'sequence_id', 'stimulus_take', 'stimulus_take_index', 'approach',
  'repetition', 'left_method', 'right_method', 'left_dimensions', 'right_dimensions', 'keypose_side',
  'response_side', 'response_source', 'chosen_method', 'chose_keypose', 'attention_passed', 'plays_watched', 'replays',
  'looked_at', 'kiosk', 'app_version', 'user_agent', 'saved_at',
  // Added with study folders and collection targets (after the older columns, so old analyses still read).
  'stimulus_file', 'dimensions', 'row_id', 'delivered_at',
  // The language the participant saw the study in ("en", "ja"); every other column is the same in every language.
  'language',
  // The study's design: "reference" (the original in the middle) or "no-reference" (the two reconstructions alone).
  'design',
]);

// jsPsych's node id says nothing a researcher needs; html-button-response's `stimulus` is the page's own HTML.
const DROPPED = new Set(['internal_node_id', 'stimulus']);

/**
 * @param {Record<string, unknown>} data what jsPsych recorded for the trial (its own fields, the plugin's and the trial's `data`)
 * @param {object} session the participant's session fields (study_id, participant_id, ...)
 * @returns {import('./study-types').TrialRow}
 */
export function trialRow(data, session) {
  /** @type {import('./study-types').TrialRow} */
  const row = { ...session };
  for (const [key, value] of Object.entries(data)) if (!DROPPED.has(key)) row[key] = value;
  row.saved_at = new Date().toISOString();
  return row;
}
