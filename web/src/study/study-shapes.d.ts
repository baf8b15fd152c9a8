// The shapes the study modules pass around, for strict checkJs: a parsed study (shared/study-schema.json, with
// the defaults parseStudyConfig fills in) and a stored trial row (trial-row.js's columns). Types only.

/** A study text: one string, or one per language ("en", "ja"); study-text.js picks the language. */
export type StudyText = string | { [language: string]: string };

export interface StudyTake {
  file: string;
  name: string;
  companion?: string;
  music?: string;
  musicStartS?: number;
  keyposeFrames?: number[];
}

export interface StudyConfig {
  $schema?: string;
  schemaVersion: number;
  id: string;
  title?: StudyText;
  design: 'reference' | 'no-reference';
  question?: StudyText;
  answerLabels?: { left?: StudyText; right?: StudyText };
  stimuli: {
    source: 'demo' | 'file';
    demoOptions?: import('../core/boundary').SynthesizeDemoOptions;
    performers?: number[];
    precomputed?: string;
    takes?: StudyTake[];
  };
  dimensions: number[];
  approach: number;
  sequences?: number;
  repetitions: number;
  playsPerTrial: number;
  watchBeforeAnswer: boolean;
  seed: number;
  practice: boolean;
  attentionCheck: boolean;
  askWhatLookedAt: boolean;
  completionUrl: string;
  studyUrl: string;
  postEndpoint: string;
  collection: { target: 'browser' | 'post' | 'jatos' | 'datapipe'; endpoint: string; experimentId: string };
  consentText?: StudyText;
  instructionsText?: StudyText;
  kiosk: { enabled: boolean; idleSeconds: number; pin: string; consentText?: StudyText };
  finishedText?: StudyText;
}

/** A stored trial row: trial-row.js's columns (read back from the store or from collected CSV/JSON files). */
export interface TrialRow {
  [column: string]: unknown;
  participant_id?: string;
  session_id?: string;
  row_id?: string;
  trial_kind?: string;
  attention_passed?: boolean;
  chose_keypose?: boolean;
  chosen_method?: string;
  response_side?: string;
  design?: string;
  sequence_id?: string;
  stimulus_take?: string | number;
  left_dimensions?: string | number;
  dimensions?: string | number;
  approach?: string | number;
  rt?: number;
}

/** One planned trial (plan-trials.js planTrials). */
export interface PlannedTrial {
  kind: string;
  trial_id: string;
  trial_number: number;
  sequence_id: string;
  take: number;
  dimensions: number;
  repetition: number;
  keypose_side: string | null;
  left_method: string;
  right_method: string;
}

/** A participant's stored session (study-session.js newSession), as the study page reads it. */
export interface StudySession {
  [field: string]: unknown;
  session_key: string;
  study_id: string;
  participant_id: string;
  session_id: string;
  platform: string;
  condition: string;
  plan: PlannedTrial[];
  completed: string[];
  status: string;
}

/** The study's stimuli (study-stimuli.js makeStudyStimuli, or precomputed-stimuli.js). */
export interface StudyStimuli {
  performers: { index: number; name: string; file: string | null }[];
  performerCount: number;
  bytes: number;
  sequence(take: number, dims: number): { original: Float32Array; keypose: Float32Array; uniform: Float32Array; frozen: Float32Array; fps: number };
}
