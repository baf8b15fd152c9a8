// stimuli.bin: a study folder's stimuli precomputed by the designer (the core's lowDim on the chosen takes, the
// same call participants' browsers would make), so participants load these arrays instead of the take files.
// Layout (docs/study.md, section 1): "KPSTIM01" (8 ASCII bytes), the header's byte length (uint32, little-endian),
// the header (UTF-8 JSON, space-padded to a multiple of 4 bytes), then the Float32 (little-endian) payload; the
// header gives each array as [offset, length] in floats from the start of the payload.
import { stimulusSet } from './stimulus-set.js';

const MAGIC = 'KPSTIM01';
const VERSION = 1;
const PREAMBLE = MAGIC.length + 4;

/**
 * @param {{dimensions: number[], approach: number, takes: import('./study-types').PrecomputedTake[]}} stimuli
 *   takes: the shown performers (index into stimuli.takes of study.json), keypose/uniform one per dimensions entry
 * @returns {Uint8Array} the bytes of stimuli.bin
 */
export function writeStimuli({ dimensions, approach, takes }) {
  /** @type {Float32Array[]} */
  const arrays = [];
  /** @param {Float32Array} array */
  const place = (array) => {
    const at = [arrays.reduce((n, a) => n + a.length, 0), array.length];
    arrays.push(array);
    return at;
  };
  const header = {
    version: VERSION, dimensions, approach,
    takes: takes.map((t) => ({ index: t.index, name: t.name, fps: t.fps, original: place(t.original), keypose: t.keypose.map(place), uniform: t.uniform.map(place) })),
  };
  let json = new TextEncoder().encode(JSON.stringify(header));
  const padded = Math.ceil(json.length / 4) * 4;
  json = Uint8Array.from({ length: padded }, (_, i) => (i < json.length ? json[i] : 0x20));
  const floats = arrays.reduce((n, a) => n + a.length, 0);
  const out = new Uint8Array(PREAMBLE + padded + floats * 4);
  out.set(new TextEncoder().encode(MAGIC), 0);
  const view = new DataView(out.buffer);
  view.setUint32(MAGIC.length, padded, true);
  out.set(json, PREAMBLE);
  let at = PREAMBLE + padded;
  for (const array of arrays) {
    for (let i = 0; i < array.length; i++, at += 4) view.setFloat32(at, array[i], true);
  }
  return out;
}

/**
 * @param {Uint8Array} bytes stimuli.bin
 * @param {string} where its name, for messages
 * @returns {{dimensions: number[], approach: number, takes: import('./study-types').PrecomputedTake[]}}
 */
export function readStimuli(bytes, where = 'stimuli.bin') {
  /** @param {string} what @returns {never} */
  const fail = (what) => { throw new Error(`${where}: ${what}`); };
  if (bytes.length < PREAMBLE || new TextDecoder().decode(bytes.subarray(0, MAGIC.length)) !== MAGIC) fail(`not a stimuli file (it does not start with ${MAGIC})`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const headerBytes = view.getUint32(MAGIC.length, true);
  if (PREAMBLE + headerBytes > bytes.length) fail(`the header says ${headerBytes} bytes, but the file has ${bytes.length - PREAMBLE} after its start`);
  /** @type {any} */
  let header;  // the file's JSON, checked field by field below
  try {
    header = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes.subarray(PREAMBLE, PREAMBLE + headerBytes)));
  } catch (error) {
    fail(`its header is not valid JSON (${/** @type {Error} */ (error).message})`);  // decode and JSON.parse throw Errors
  }
  if (header?.version !== VERSION) fail(`version ${header?.version} is not one this page reads (${VERSION})`);
  if (!Array.isArray(header.takes) || !Array.isArray(header.dimensions)) fail('its header lacks the takes or the dimensions');
  const payload = PREAMBLE + headerBytes;
  const floats = (bytes.length - payload) / 4;
  /** @param {[number, number]} at @param {string} name */
  const array = ([offset, length], name) => {
    if (!(Number.isInteger(offset) && Number.isInteger(length) && offset >= 0 && length >= 0 && offset + length <= floats)) {
      fail(`${name} reaches float ${offset + length}, but the payload has ${floats}`);
    }
    const out = new Float32Array(length);
    for (let i = 0; i < length; i++) out[i] = view.getFloat32(payload + (offset + i) * 4, true);
    return out;
  };
  return {
    dimensions: header.dimensions, approach: header.approach,
    takes: header.takes.map((/** @type {any} */ t) => ({
      index: t.index, name: t.name, fps: t.fps, original: array(t.original, `${t.name}: original`),
      keypose: t.keypose.map((/** @type {[number, number]} */ a, /** @type {number} */ d) => array(a, `${t.name}: keypose[${d}]`)), uniform: t.uniform.map((/** @type {[number, number]} */ a, /** @type {number} */ d) => array(a, `${t.name}: uniform[${d}]`)),
    })),
  };
}

/**
 * The study's stimuli from its stimuli.bin, checked against study.json (a file made for other conditions is refused).
 * @param {Uint8Array} bytes
 * @param {{stimuli: {precomputed?: string, takes?: {name: string, file: string}[], performers?: number[]},
 *   dimensions: number[], approach: number}} config the parsed study (source "file", stimuli.precomputed set)
 */
export function precomputedStimulusSet(bytes, config) {
  const where = config.stimuli.precomputed;
  const read = readStimuli(bytes, where);
  if (JSON.stringify(read.dimensions) !== JSON.stringify(config.dimensions) || read.approach !== config.approach) {
    throw new Error(`${where} was made for dimensions ${read.dimensions.join(', ')} and approach ${read.approach}, but study.json asks for ${config.dimensions.join(', ')} and approach ${config.approach}: download the study folder again`);
  }
  // a "file" study has takes (parseStudyConfig checks it); without them this throws as it always did
  const performers = /** @type {{name: string, file: string}[]} */ (config.stimuli.takes).map((t, index) => ({ index, name: t.name, file: t.file }));
  const shown = config.stimuli.performers ?? performers.map((p) => p.index);
  const byTake = new Map(read.takes.map((t) => [t.index, t]));
  for (const index of shown) {
    if (!byTake.has(index)) throw new Error(`${where} has no stimuli for performer ${index} (${performers[index]?.name}), which study.json shows: download the study folder again`);
  }
  return stimulusSet({ performers, dimensions: config.dimensions, byTake });
}
