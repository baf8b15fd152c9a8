// The music of a video: its audio track, decoded by Web Audio straight from the file's bytes (Chromium decodes
// the Opus/Vorbis of WebM and the AAC of MP4 this way). Its time 0 is the video's time 0, the frames' clock.
import { decodeAudio } from '../audio/decode-audio.js';

/** True when the file has an audio track with samples in it. */
/** @param {File} file */
export async function hasAudioTrack(file) {
  try {
    await decodeAudio(await file.arrayBuffer(), file.name);
    return true;
  } catch {
    return false;
  }
}
