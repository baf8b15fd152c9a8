// Shapes shared by the study modules, for strict checkJs. The study file and the trial rows are JSON whose fields
// shared/study-schema.json and trial-row.js's TRIAL_COLUMNS give; they are read field by field across many modules,
// so they are typed as records of any value (a field typo is caught by the schema and the tests, not by tsc).

/** A study file after the schema check (defaults filled in). */
export type StudyConfig = Record<string, any>;

/** One error of a study file: the field's path ("stimuli.performers[2]") and what is wrong, in the page's language. */
export type ConfigError = { path: string; message: string };

/** One exported row per trial (jsPsych's fields, the session's and the study's; TRIAL_COLUMNS). */
export type TrialRow = Record<string, any>;

/** A JSON Schema node of the subset schema-validator.js understands. */
export type SchemaNode = Record<string, any>;

/** A file of a take as the designer holds it (a File, or anything with a name that readFile can read). */
export type NamedFile = { name: string };

/** A take of a study folder: its files (motion, and its music and companion when it has them) and keyposes. */
export type FolderTake = {
  name: string;
  files: { motion: NamedFile; music?: NamedFile | null; companion?: NamedFile | null };
  keyposeFrames: number[];
  musicStartS: number;
};

/** The browser's store of a study's rows and sessions (response-store.js). */
export type ResponseStore = Awaited<ReturnType<typeof import('./response-store.js').openResponseStore>>;

/** What the delivery queue reports after every change (delivery-queue.js). */
export type DeliveryStatus = {
  pendingRows: TrialRow[]; sending: boolean; failures: number; lastError: string | null; retryAt: number | null;
};

/** A row read back from a collected file, with where it could not be read. */
export type CollectedProblem = { file?: string; line?: number; what: string; detail?: string };

/** A condition's, a sequence's or the total's counts (summarize-results.js). */
export type ResultGroup = {
  id: string; label: string; n: number; keypose: number; percent: number | null; pValue: number | null;
  medianRtMs: number | null; meanRtMs: number | null; approach?: number | string; dimensions?: number | string; design?: string;
};

/** What summarizeResults gives (its @returns says object; this is the shape the views read). */
export type ResultsSummary = {
  sequences: ResultGroup[]; conditions: ResultGroup[]; total: ResultGroup; participants: number;
  excluded: { participant_id: string; session_id: string; reason: string }[];
};

/** One planned trial of a participant (plan-trials.js): what is shown, on which side, in which order. */
export type PlannedTrial = {
  kind: string; sequence_id: string; take: number; dimensions: number; repetition: number;
  keypose_side: 'left' | 'right' | null; left_method: string; right_method: string;
  trial_number?: number; trial_id?: string;
};

/** One take's precomputed stimuli (stimuli.bin): the original motion and one keypose/uniform per dimensions entry. */
export type PrecomputedTake = {
  index: number; name: string; fps: number; original: Float32Array; keypose: Float32Array[]; uniform: Float32Array[];
};

/** jatos.js, which the JATOS server serves: it ships no types, so its API is untyped here. */
export type Jatos = any;

/** Who a participant is, as a recruitment platform (or JATOS) says (platform-ids.js). */
export type Identity = {
  platform: string; participant_id: string; platform_study_id?: string | null; session_id?: string | null; preview?: boolean;
};
