// The typed boundary between the page, the core worker and the wasm module: one declaration per binding
// (its arguments and its result) and per worker message. `npm run lint` type-checks the worker, the client
// and every module that posts a message against it (tsconfig.json), so a field that one side renames fails
// the lint. docs/architecture.md describes the same functions (tests/wasm/architecture-doc.test.mjs).

// ---- Shapes shared by several results ----

/** A failure: the code is one of error-codes.js, the message says what and where. */
export interface CoreFailure {
  ok: false;
  // labels: the file's, when a take was refused; guess: for unlabelled markers, body marker → label by their
  // places with each one's confidence as the mapping shows a guess (below the unsure line), too unsure to open
  // the take by
  error: { code: string; message: string; labels?: string[]; guess?: MarkerGuess };
}
/** A binding's answer: its result with ok: true, or a failure. */
export type Outcome<T> = ({ ok: true } & T) | CoreFailure;

/** Body positions #frames·33·3 (metres, Z up, body-model order) with what was found and filled. */
export interface BodyMotion {
  positions: Float32Array;
  frameCount: number;
  fps: number;
  found: Uint8Array;        // 33: the marker was in the file
  synthesized: Uint8Array;  // 33: the marker was made from others
  filledShare: number;
  warnings: string[];
}

export interface BeatGrid {
  times: Float64Array;       // seconds
  confidence: Float64Array;
  tempoBpm: number;
  source: string;
}

/** The keypose options (shared/defaults.json's keypose section); absent members are the method's defaults. */
export interface KeyposeOptions {
  globalPrime?: number;
  globalHeight?: number;
  globalDistanceS?: number;
  globalIntervalS?: number;
  localPrime?: number;
  localHeight?: number;
  localDistanceS?: number;
  localIntervalS?: number;
  weights?: 'uniform' | 'mass';
  /** Consecutive keyposes within this RMS marker motion (m) are one still pose. */
  stillM?: number;
  /** 'energy' (the method) or 'optimal' (the K near-beat poses that rebuild the motion best). */
  method?: 'energy' | 'optimal';
  /** K for the optimal method; 0: by budgetMm, both 0: as many as the energy method finds. */
  count?: number;
  budgetMm?: number;
}

export interface SynthesizeDemoOptions {
  performers?: number;
  cycles?: number;
  keyposesPerCycle?: number;
  fps?: number;
  seed?: number;
  music?: boolean;
}

export interface TempoOptions {
  minBpm?: number;
  maxBpm?: number;
  priorBpm?: number;
  priorOctaves?: number;
}

export interface SweepOptions extends KeyposeOptions {
  primes?: number[];
  heights?: number[];
  heightsAtBasePrime?: number[];
  toleranceS?: number;
}

// ---- Binding results (what each function of the module returns on success) ----

export interface SynthesizeDemoResult {
  performers: (BodyMotion & { name: string; format: string; labels: string[] })[];
  music: { samples: Float32Array; sampleRate: number };
  beats: BeatGrid;
  truthJson: string;  // synth/truth_json: where every keypose of every performer is
}

export interface ReadTakeResult {
  take: BodyMotion & {
    name: string;
    format: string;
    fpsAssumed: boolean;  // the file gives no rate: fps is the reader's default
    labels: string[];
    unit: string;
    upAxis: string;
    sourceMarkerCount: number;
    mapping: BodyMapping;
  };
}

/** How a take's joints or markers were put on the body model (body/map_humanoid_joints, marker_set_aliases). */
export interface BodyMapping {
  rig: string;                 // the convention recognised ("Mixamo", "Plug-in Gait", …)
  parts: string[];             // body-model parts, one per entry of sources/confidence
  sources: string[];           // the joint or marker each part was taken from ('' when none)
  confidence: Float64Array;    // 0..1 per part
  missing: string[];
  analysesUnavailable: string[];
  heightM: number;
  scale: number;
  scaleBasis: string;
  turnedUpright: boolean;
}

/** The user's fix of a mapping: a body part → a joint or marker label, and a scale (metres per file unit). */
export interface MappingOverride {
  parts?: Record<string, string>;
  scale?: number;
}

/** The meter found from the beats' accents (core/rhythm/estimate_meter.h). */
export interface Meter {
  beatsPerBar: number;
  downbeatPhase: number;  // index of the first downbeat in the grid, 0 .. beatsPerBar − 1
  confidence: number;     // 0..1
  /** The best downbeat phase of each bar length that could be judged, clearest first. */
  candidates: { beatsPerBar: number; downbeatPhase: number; contrast: number }[];
}

export interface BeatsFromMotionResult {
  beats: BeatGrid;
  curve: { values: Float32Array; rate: number };  // the global energy the beats were found on
  meter: Meter;  // from how still the dancer is on each beat
}

export interface TrackBeatsResult {
  beats: BeatGrid;
  onset: { values: Float32Array; rate: number; start: number };  // value i at start + i / rate s (the beats' time base)
  meter: Meter;
}

/** Each beat's bar (0 for a pickup before the first downbeat) and count (1 .. beatsPerBar). */
export interface CountBeatsResult {
  bars: Int32Array;
  counts: Int32Array;
}

export interface Keypose {
  frame: number;
  time: number;
  beat: number;
  source: string;  // 'global' | 'local' | 'optimal'
}

export interface ExtractKeyposesResult {
  energy: { global: Float32Array; local: Float32Array; fps: number };  // in threshold units
  candidates: { global: Int32Array; local: Int32Array };               // frames
  keyposes: Keypose[];
  method: 'energy' | 'optimal';  // which method made the keyposes
  optimalRmsMm: number;          // the optimal method's rebuild error (mm per marker; 0 for energy)
}

export interface AccuracyScores {
  precision: number;
  recall: number;
  fMeasure: number;
  extracted: number;
  matched: number;
  reference: number;
}

export interface SweepThresholdsResult {
  rows: { prime: number; height: number; global: AccuracyScores; combined: AccuracyScores }[];
}

export interface LowDimTakeArgs {
  positions: Float32Array;
  fps: number;
  keyposeFrames: Int32Array;  // ascending
  cycle?: { start: number; end: number };
  // without a cycle: from the first keypose to this many-th (the core's keypose_excerpt), whether or not the take
  // repeats; absent, a take that does not repeat gets the core's excerpt anyway (LowDimOptions::excerpt_without_cycle)
  excerptKeyposes?: number;
  name?: string;
}

export interface LowDimArgs {
  takes: LowDimTakeArgs[];
  dims: Int32Array;
  approach: number;  // 1 (joint) or 2 (per axis)
}

export interface SpacePoints {
  points: Float32Array;  // #poses·3
  take: Int32Array;
  order: Int32Array;
}

/** One take's cycle as lowDim and lowDimModel summarise it. */
export interface LowDimTakeSummary {
  name: string;
  // source: where the cycle came from; 'excerpt' when the take does not repeat (the core's one rule) or was asked
  // for one; period and score are find_cycle's (0 unless found)
  cycle: { start: number; end: number; period: number; score: number; source: CycleSource };
  fps: number;
  keyposeFrames: Int32Array;
  uniformFrames: Int32Array;
}

export type CycleSource = 'found' | 'marked' | 'excerpt';

/** One take's cycle and its rebuilds, one per dims entry. */
export interface LowDimCycle {
  original: Float32Array;
  keypose: Float32Array[];  // one per dims entry
  uniform: Float32Array[];
  endEffectorError: { keypose: Float64Array; uniform: Float64Array };
  markerError: { keypose: Float64Array; uniform: Float64Array };
  eigenCurve: Float32Array;
  eigenCurveUniform: Float32Array;
}

/** What lowDim and lowDimModel both return besides the takes. */
export interface LowDimModelParts {
  dims: Int32Array;  // as used: each clipped to maxDims
  maxDims: number;
  variance: { keypose: Float64Array; uniform: Float64Array };
  eigenKeyposes: SpacePoints;
  eigenUniformPoses: SpacePoints;
  eigenAxes: string[];
  prototype: {
    approach: number;
    mean: Float32Array;
    components: Float32Array;  // #components·dim, row-major
    componentCount: number;
    dim: number;
    eigenvalues: Float64Array;
  };
}

/** lowDim: every take rebuilt (the study). */
export interface LowDimResult extends LowDimModelParts {
  takes: (LowDimTakeSummary & LowDimCycle)[];
}

/** lowDimModel (bind_low_dim_model.cpp): args as lowDim's plus the take to rebuild. */
export interface LowDimModelArgs extends LowDimArgs {
  show?: number;  // index into takes (default 0)
}

/** A kept model's rebuild of one take (lowDimRebuild, and lowDimModel's shown). */
export interface LowDimRebuildResult extends LowDimCycle {
  take: number;
  dims: Int32Array;  // as used
}

/** lowDimModel: the model kept in the module under handle, only the shown take rebuilt. */
export interface LowDimModelResult extends LowDimModelParts {
  handle: number;
  takes: LowDimTakeSummary[];
  shown: LowDimRebuildResult;
}

export interface LowDimRebuildArgs {
  handle: number;
  take: number;
  dims?: Int32Array;  // default: the model's
}

/** The contract at the top of wasm/bindings/bind_recognize_style.cpp. */
export interface RecognizeStyleArgs {
  takes: { positions: Float32Array; fps: number; keyposeFrames: Int32Array; person?: string }[];
  period?: number;
  trainCycle?: number;
  alien?: boolean;
  validationCycle?: number;
  epsilon?: number | { task?: number; person?: number };
  leaveOut?: { person?: string; task?: string };
  frames?: number;
  ranks?: number[];
}

export interface StyleRecognition {
  labels: string[];
  trained: Float64Array | null;
  results: {
    segment: number;
    truth: string | null;
    truthInModel: boolean;
    predicted: string | null;  // null: a new category
    newCategory: boolean;
    correct: boolean | null;   // null without a truth
    scores: Float64Array;
    variation: Float64Array;
    accepted: string[];
    nearestNeighbour: string;
  }[];
  confusion: { labels: string[]; counts: Int32Array };
  probes: number;
  correct: number;
  accuracy: number | null;
  nearestNeighbourAccuracy: number | null;
}

export interface RecognizeStyleResult {
  segments: {
    take: number;
    startFrame: number;
    endFrame: number;
    task: string;
    person: string | null;
    cycle: number;
    role: 'train' | 'validation' | 'probe';
  }[];
  model: { people: string[]; tasks: string[]; ranks: Int32Array; framesPerSegment: number };
  epsilon: { task: number; person: number };  // the threshold shares used
  task: StyleRecognition;
  person: StyleRecognition;
  recognitionMs: number;
}

export interface WriteTrcResult {
  text: string;
}

export interface BeatScoresResult {
  fMeasure: number;
  precision: number;
  recall: number;
  cmlc: number;
  cmlt: number;
  amlc: number;
  amlt: number;
  referenceCount: number;
  estimatedCount: number;
}

/** synthesizeTask's args (wasm/bindings/bind_synthesize_task.cpp): the person × task cells of a corpus. */
export interface SynthesizeTaskArgs {
  /** At most one per (person, task); positions #frames·99 metres, the segment startFrame..endFrame (both included). */
  cells: { positions: Float32Array; fps: number; person: string; task: string; startFrame?: number; endFrame?: number }[];
  person?: string;
  task?: string;
  leaveOneOut?: boolean;
  frames?: number;
  personRank?: number;
  ridge?: number;
}

export interface TaskCellErrorsMm { synthesis: number; taskMean: number; taskMeanPlusOffset: number }

/** One cell analysed: a recorded one hidden and synthesised from the others; postures frames·99, body frame. */
export interface SynthesizeTaskCellResult {
  person: string;
  task: string;
  recorded: boolean;
  hidden: boolean;
  frames: number;
  predictedFrames: number;
  synthesis: Float32Array;
  taskMean: Float32Array;
  taskMeanPlusOffset: Float32Array;
  recording: Float32Array | null;
  errorMm: TaskCellErrorsMm | null;
  model: { people: string[]; tasks: string[]; observed: Uint8Array; filledCells: number; personRank: number;
           taskRank: number; iterations: number };
  milliseconds: number;
}

export interface SynthesizeTaskLeaveOneOutResult {
  cells: { person: string; task: string; synthesisMm: number; taskMeanMm: number; taskMeanPlusOffsetMm: number;
           frames: number; predictedFrames: number }[];
  summary: { cells: number; synthesisMm: number; taskMeanMm: number; taskMeanPlusOffsetMm: number;
             synthesisBeatsBoth: number; millisecondsPerCell: number };
}

/** What coreDefaults() reports: the core's options structs as they start (shared/defaults.json). */
export interface CoreDefaults {
  keypose: Required<KeyposeOptions>;
  beats: Required<TempoOptions>;
  sweep: { primes: Float64Array; heights: Float64Array; heightsAtBasePrime: Float64Array; toleranceS: number };
}

/** searchPoses' options (core/archive/search_poses.h; absent: the defaults). */
export interface SearchPosesOptions {
  k?: number;                                  // 1..10000, default 10
  mirror?: boolean;                            // also match the query's mirror image
  body?: 'whole' | 'upper' | 'lower';
  descriptor?: 'positions' | 'relational';     // what is compared (default positions, measured better)
}

/** The k nearest descriptors, in increasing distance (body heights); index into the descriptors. */
export interface SearchPosesResult {
  results: { index: number; distance: number; mirrored: boolean }[];
}

/** The wasm module's functions (wasm/bindings/), as docs/architecture.md lists them. */
export interface CoreModule {
  version(): string;
  errorCodes(): string[];
  coreDefaults(): CoreDefaults;
  synthesizeDemo(options: SynthesizeDemoOptions): Outcome<SynthesizeDemoResult>;
  readTake(bytes: Uint8Array, fileName: string, companion: Uint8Array | undefined,
           options: { companionName?: string; mapping?: MappingOverride | null }): Outcome<ReadTakeResult>;
  beatsFromMotion(positions: Float32Array, fps: number): Outcome<BeatsFromMotionResult>;
  trackBeats(samples: Float32Array, sampleRate: number, options: TempoOptions): Outcome<TrackBeatsResult>;
  countBeats(beatCount: number, options: { beatsPerBar?: number; downbeatPhase?: number }): Outcome<CountBeatsResult>;
  extractKeyposes(positions: Float32Array, fps: number, beatTimes: Float64Array,
                  options: KeyposeOptions): Outcome<ExtractKeyposesResult>;
  sweepThresholds(positions: Float32Array, fps: number, beatTimes: Float64Array, referenceTimes: Float64Array,
                  options: SweepOptions): Outcome<SweepThresholdsResult>;
  lowDim(args: LowDimArgs): Outcome<LowDimResult>;
  lowDimModel(args: LowDimModelArgs): Outcome<LowDimModelResult>;
  lowDimRebuild(args: LowDimRebuildArgs): Outcome<LowDimRebuildResult>;
  lowDimRelease(handle: number): Outcome<Record<string, never>>;
  recognizeStyle(args: RecognizeStyleArgs): Outcome<RecognizeStyleResult>;
  // descriptors: count × 96 values (Float32Array body heights, or the archive's Int16Array blob values);
  // the core keeps the last array it was given, so the same unchanged array is searched without a copy.
  searchPoses(descriptors: Float32Array | Int16Array, count: number, query: Float32Array | Int16Array,
              options: SearchPosesOptions): Outcome<SearchPosesResult>;
  synthesizeTask(args: SynthesizeTaskArgs): Outcome<SynthesizeTaskCellResult | SynthesizeTaskLeaveOneOutResult>;
  writeTrc(positions: Float32Array, fps: number): Outcome<WriteTrcResult>;
  scoreBeats(referenceTimes: Float64Array, estimatedTimes: Float64Array): Outcome<BeatScoresResult>;
  scoreTempo(estimatedBpm: number, referenceBpm: number): Outcome<{ acc1: boolean; acc2: boolean }>;
}

// ---- Worker messages: the args the page posts and the result it gets back, per message type ----

export interface CoreCalls {
  synthesizeDemo: { args: { options?: SynthesizeDemoOptions }; result: SynthesizeDemoResult };
  readTake: {
    // companion: the ASF skeleton an AMC file needs (its name is for the page's messages)
    args: { bytes: Uint8Array; fileName: string; companion?: { fileName: string; bytes: Uint8Array };
            mapping?: MappingOverride | null };
    result: ReadTakeResult;
  };
  beatsFromMotion: { args: { positions: Float32Array; fps: number }; result: BeatsFromMotionResult };
  trackBeats: { args: { samples: Float32Array; sampleRate: number; options?: TempoOptions }; result: TrackBeatsResult };
  countBeats: { args: { beatCount: number; beatsPerBar: number; downbeatPhase: number }; result: CountBeatsResult };
  extractKeyposes: {
    args: { positions: Float32Array; fps: number; beatTimes: Float64Array; options?: KeyposeOptions };
    result: ExtractKeyposesResult;
  };
  sweepThresholds: {
    args: { positions: Float32Array; fps: number; beatTimes: Float64Array; referenceTimes: Float64Array;
            options?: SweepOptions };
    result: SweepThresholdsResult;
  };
  recognizeStyle: { args: RecognizeStyleArgs; result: RecognizeStyleResult };
  // descriptors: sent once (transferred); later searches leave it out and the worker searches the last ones.
  searchPoses: {
    args: { descriptors?: Float32Array | Int16Array; count: number; query: Float32Array | Int16Array;
            options?: SearchPosesOptions };
    result: SearchPosesResult;
  };
  writeTrc: { args: { positions: Float32Array; fps: number }; result: WriteTrcResult };
  lowDim: { args: LowDimArgs; result: LowDimResult };
  lowDimModel: { args: LowDimModelArgs; result: LowDimModelResult };
  lowDimRebuild: { args: LowDimRebuildArgs; result: LowDimRebuildResult };
  lowDimRelease: { args: { handle: number }; result: Record<string, never> };
}

export type CoreMessageType = keyof CoreCalls;

/** page → worker */
export interface CoreRequest<T extends CoreMessageType = CoreMessageType> {
  id: number;
  type: T;
  args: CoreCalls[T]['args'];
}

/** worker → page: the result carries ok: true as the binding returned it. */
export type CoreReply<T extends CoreMessageType = CoreMessageType> =
  | { id: number; ok: true; result: { ok: true } & CoreCalls[T]['result'] }
  | ({ id: number } & CoreFailure);

/** A first guess of unlabelled markers' body markers, to start assigning them by hand. */
export interface MarkerGuess {
  parts: Record<string, string>;
  confidence: Record<string, number>;
}
