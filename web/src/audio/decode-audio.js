// Decodes a music file with Web Audio (the browser's own decoders) and mixes it down to mono for analysis.
import { LocalizedError } from '../ui/error-message.js';

/**
 * @param {ArrayBuffer} bytes the file's contents
 * @param {string} fileName for the error message
 * @returns {Promise<{buffer: AudioBuffer, mono: Float32Array, sampleRate: number}>}
 */
export async function decodeAudio(bytes, fileName) {
  // An OfflineAudioContext decodes without needing a user gesture or an output device.
  const context = new OfflineAudioContext(1, 1, 44100);
  let buffer;
  try {
    buffer = await context.decodeAudioData(bytes);
  } catch (error) {
    throw new LocalizedError('studio:audio.notDecodable', { file: fileName, detail: (error instanceof Error && error.message) || 'decode failed' }, { cause: error });
  }
  if (buffer.length === 0) throw new LocalizedError('studio:audio.noSamples', { file: fileName });
  return { buffer, mono: mixToMono(buffer), sampleRate: buffer.sampleRate };
}

/** @param {AudioBuffer} buffer */
export function mixToMono(buffer) {
  const mono = new Float32Array(buffer.length);
  for (let c = 0; c < buffer.numberOfChannels; c++) {
    const channel = buffer.getChannelData(c);
    for (let i = 0; i < channel.length; i++) mono[i] += channel[i] / buffer.numberOfChannels;
  }
  return mono;
}

/**
 * An AudioBuffer from mono samples (the demo's music, synthesised by the core).
 * @param {Float32Array} samples
 * @param {number} sampleRate
 */
export function bufferFromSamples(samples, sampleRate) {
  const buffer = new AudioBuffer({ length: samples.length, numberOfChannels: 1, sampleRate });
  buffer.getChannelData(0).set(samples);
  return buffer;
}
