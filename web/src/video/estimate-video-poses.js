// Runs the pose estimator over a video's sample frames, one at a time (yielding to the page between frames so
// that it stays responsive), following the chosen person's region when one was picked. Stoppable.
import { LANDMARK_COUNT } from './landmarks-to-joints.js';
import { drawFrame, sampleTimes, seek } from './sample-video-frames.js';
import { firstBox, nextBox } from './track-person-box.js';

const yieldToPage = () => new Promise((resolve) => setTimeout(resolve, 0));

/**
 * @param {{video: HTMLVideoElement, estimator: import('./video-types').PoseEstimator, rate: number, maxSeconds?: number,
 *   pick?: import('./video-types').FramePoint|null,
 *   signal?: AbortSignal, onProgress?: (done: number, total: number) => void}} args
 * @returns {Promise<import('./video-types').VideoRun>}
 *   landmarks: #frames·33·4 world landmarks (x, y, z, visibility), NaN where no pose was found
 */
export async function estimateVideoPoses({ video, estimator, rate, maxSeconds = Infinity, pick = null, signal, onProgress }) {
  const times = sampleTimes(video.duration, rate, maxSeconds);
  const landmarks = new Float32Array(times.length * LANDMARK_COUNT * 4).fill(NaN);
  const boxes = new Float32Array(times.length * 4).fill(NaN);  // the region looked at in each frame (picked runs)
  const canvas = document.createElement('canvas');
  const aspect = video.videoWidth / video.videoHeight;
  let box = pick ? firstBox(pick, aspect) : undefined;
  const started = performance.now();
  let done = 0;
  for (; done < times.length && !signal?.aborted; done++) {
    await seek(video, times[done]);
    if (box) boxes.set([box.x, box.y, box.width, box.height], done * 4);
    const { world, image } = await estimator.estimate(drawFrame(video, canvas, box), times[done] * 1000);
    if (world) {
      world.forEach((p, j) => landmarks.set([p.x, p.y, p.z, p.visibility ?? 1], (done * LANDMARK_COUNT + j) * 4));
    }
    if (box) box = nextBox(image, box, aspect);
    onProgress?.(done + 1, times.length);
    await yieldToPage();
  }
  const secondsPerFrame = done ? (performance.now() - started) / 1000 / done : NaN;
  // A stopped run keeps the frames it has: they are a take of their own length.
  return { rate, times: times.slice(0, done), landmarks: landmarks.slice(0, done * LANDMARK_COUNT * 4),
    boxes: pick ? boxes.slice(0, done * 4) : null, stopped: done < times.length, secondsPerFrame };
}
