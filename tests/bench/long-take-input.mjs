// Long real inputs for the pipeline benchmark, made from the data folder's files without touching them: a real
// 120 fps C3D played back and forth (so the motion stays continuous) to the wanted length, and a real song
// repeated under it. Only the frame count changes in the C3D; the WAV keeps its format chunk.
import fs from 'node:fs';

/** A C3D (Intel, float or integer, no analog) with its point data repeated back and forth to `frames` frames. */
export function longC3d(bytes, frames) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const points = view.getInt16(2, true);
  const analog = view.getInt16(4, true);
  const last = view.getInt16(8, true);
  const float = view.getFloat32(12, true) < 0;
  const dataStart = (view.getInt16(16, true) - 1) * 512;
  if (analog !== 0) throw new Error('longC3d: files with analog data are not tiled');
  if (frames > 32767) throw new Error('longC3d: more than 32767 frames needs the overflow convention');
  const record = points * (float ? 16 : 8);
  const source = bytes.subarray(dataStart, dataStart + last * record);
  const out = new Uint8Array(dataStart + frames * record);
  out.set(bytes.subarray(0, dataStart));
  for (let f = 0; f < frames; f++) {
    const lap = Math.floor(f / last);
    const i = lap % 2 === 0 ? f % last : last - 1 - (f % last);
    out.set(source.subarray(i * record, (i + 1) * record), dataStart + f * record);
  }
  const outView = new DataView(out.buffer);
  outView.setInt16(8, frames, true);
  // POINT:FRAMES: name length 6, the name, the 2-byte offset, type 2 (int16), no dimensions, then the value.
  const name = new TextEncoder().encode('FRAMES');
  for (let i = 512; i < dataStart - 12; i++) {
    if (out[i] === 6 && name.every((c, k) => out[i + 2 + k] === c) && out[i + 10] === 2 && out[i + 11] === 0) {
      outView.setInt16(i + 12, frames, true);
      return out;
    }
  }
  throw new Error('longC3d: POINT:FRAMES not found');
}

/** A PCM WAV whose sample data is repeated to at least `seconds` seconds. */
export function longWav(bytes, seconds) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let offset = 12;
  let fmt = null;
  let data = null;
  while (offset + 8 <= bytes.length) {
    const id = String.fromCharCode(...bytes.subarray(offset, offset + 4));
    const size = view.getUint32(offset + 4, true);
    if (id === 'fmt ') fmt = bytes.subarray(offset, offset + 8 + size);
    if (id === 'data') data = bytes.subarray(offset + 8, offset + 8 + size);
    offset += 8 + size + (size % 2);
  }
  if (!fmt || !data) throw new Error('longWav: no fmt or data chunk');
  const byteRate = new DataView(fmt.buffer, fmt.byteOffset).getUint32(16, true);
  const copies = Math.ceil((seconds * byteRate) / data.length);
  const out = new Uint8Array(12 + fmt.length + 8 + copies * data.length);
  const outView = new DataView(out.buffer);
  out.set(new TextEncoder().encode('RIFF'), 0);
  outView.setUint32(4, out.length - 8, true);
  out.set(new TextEncoder().encode('WAVE'), 8);
  out.set(fmt, 12);
  out.set(new TextEncoder().encode('data'), 12 + fmt.length);
  outView.setUint32(16 + fmt.length, copies * data.length, true);
  for (let c = 0; c < copies; c++) out.set(data, 20 + fmt.length + c * data.length);
  return out;
}

export const readBytes = (file) => new Uint8Array(fs.readFileSync(file));
