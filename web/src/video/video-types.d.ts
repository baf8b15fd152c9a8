// Shapes shared by the video modules (strict checkJs, issue 26): a landmark as the estimators give it, a region
// of the frame, and the estimator a run calls.

/** One BlazePose landmark: world (metres, hip-centred, Y down) or image (0..1 of the picture) units. */
export interface Landmark {
  x: number;
  y: number;
  z: number;
  visibility?: number;
}

/** A region of the frame, in 0..1 of its width and height. */
export interface Box {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** A point in the frame, in 0..1 of its width and height. */
export interface FramePoint {
  x: number;
  y: number;
}

/** The image the estimators take (a frame drawn into a canvas, or the video itself). */
export type EstimatorImage = HTMLCanvasElement | HTMLVideoElement | HTMLImageElement;

/** An estimator for one run: 33 world and image landmarks for a frame, or null when no pose was found. */
export interface PoseEstimator {
  estimate(image: EstimatorImage, timeMs: number): Promise<{ world: Landmark[] | null; image: Landmark[] | null }>;
  close(): void;
}

/** A run of the estimator over a video (estimate-video-poses.js), as the cache keeps it too. */
export interface VideoRun {
  rate: number;
  times: Float64Array;
  /** #frames·33·4 world landmarks (x, y, z, visibility), NaN where no pose was found */
  landmarks: Float32Array;
  /** #frames·4: the region looked at in each frame, for a run following a picked dancer */
  boxes: Float32Array | null;
  stopped: boolean;
  secondsPerFrame: number;
}

/** What a take made from a video keeps of it (open-video.js puts it on the take as `video`). */
export interface VideoFacts {
  key: string;
  url: string;
  fileName: string;
  rate: number;
  confidence: Float32Array;
  confidentShare: number;
  note: import('../ui/message-text.js').Message;
  boxes: Float32Array | null;
  /** keypose frame → its still */
  stills: Map<number, HTMLCanvasElement>;
  joints: string;
}

/** A take as the app keeps it, with the video's facts when it was made from one. */
export type VideoTake = import('../app-state.js').Take & { video?: VideoFacts };

/** A run's progress as the panel shows it. */
export interface VideoProgress {
  done: number;
  total: number;
  label: import('../ui/message-text.js').Message;
}
