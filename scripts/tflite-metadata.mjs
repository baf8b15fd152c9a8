// Adds the input normalisation MediaPipe's Tasks graphs read from a TFLite model's metadata: the legacy
// @mediapipe/pose models carry none (its graphs set the range themselves), and the Tasks' image preprocessing
// refuses a float input without it ("requires specifying NormalizationOptions metadata"). The model's bytes are
// kept as they are: a new root table and the metadata entry are put in front of the old flatbuffer, whose
// objects the new root points at (flatbuffer offsets are relative and point forward, and the prefix is a
// multiple of 16 bytes, so the old tensors keep their alignment).
//
// Schemas: tensorflow/lite/schema/schema.fbs (Model, Buffer, Metadata) and tflite-support's
// metadata_schema.fbs (ModelMetadata "M001" → SubGraphMetadata → TensorMetadata → ProcessUnit →
// NormalizationOptions).
import * as flatbuffers from 'flatbuffers';

const METADATA_NAME = 'TFLITE_METADATA';
const NORMALIZATION_OPTIONS = 1;  // ProcessUnitOptions union: NormalizationOptions is its first member

/** The ModelMetadata flatbuffer: one subgraph whose one input is normalised as (x − mean) / std. */
export function normalizationMetadata({ name, mean, std }) {
  const b = new flatbuffers.Builder(256);
  const floats = (values) => {
    b.startVector(4, values.length, 4);
    for (let i = values.length - 1; i >= 0; i--) b.addFloat32(values[i]);
    return b.endVector();
  };
  const tables = (offsets) => {
    b.startVector(4, offsets.length, 4);
    for (let i = offsets.length - 1; i >= 0; i--) b.addOffset(offsets[i]);
    return b.endVector();
  };
  const meanVector = floats(mean);
  const stdVector = floats(std);
  b.startObject(2);  // NormalizationOptions {mean, std}
  b.addFieldOffset(0, meanVector, 0);
  b.addFieldOffset(1, stdVector, 0);
  const normalization = b.endObject();
  b.startObject(2);  // ProcessUnit {options_type, options}
  b.addFieldInt8(0, NORMALIZATION_OPTIONS, 0);
  b.addFieldOffset(1, normalization, 0);
  const unit = b.endObject();
  const units = tables([unit]);
  const tensorName = b.createString('image');
  b.startObject(5);  // TensorMetadata {name, description, dimension_names, content, process_units}
  b.addFieldOffset(0, tensorName, 0);
  b.addFieldOffset(4, units, 0);
  const tensor = b.endObject();
  const inputs = tables([tensor]);
  b.startObject(3);  // SubGraphMetadata {name, description, input_tensor_metadata}
  b.addFieldOffset(2, inputs, 0);
  const subgraph = b.endObject();
  const subgraphs = tables([subgraph]);
  const modelName = b.createString(name);
  const parserVersion = b.createString('1.0.0');
  b.startObject(8);  // ModelMetadata {name, …, subgraph_metadata (3), …, min_parser_version (7)}
  b.addFieldOffset(0, modelName, 0);
  b.addFieldOffset(3, subgraphs, 0);
  b.addFieldOffset(7, parserVersion, 0);
  b.finish(b.endObject(), 'M001');
  return b.asUint8Array();
}

// Reading the old flatbuffer: a table's field i, as an absolute position (0 when absent).
function fieldPosition(view, table, i) {
  const vtable = table - view.getInt32(table, true);
  const vtableSize = view.getUint16(vtable, true);
  const at = 4 + 2 * i < vtableSize ? view.getUint16(vtable + 4 + 2 * i, true) : 0;
  return at ? table + at : 0;
}
const follow = (view, at) => at + view.getUint32(at, true);
function vectorOfTables(view, at) {
  if (!at) return [];
  const vector = follow(view, at);
  return Array.from({ length: view.getUint32(vector, true) }, (_, k) => follow(view, vector + 4 + 4 * k));
}

// TFLite's Model table: the fields copied into the new root, by slot.
const MODEL_FIELDS = 8;
const BUFFERS = 4;
const METADATA = 6;

/**
 * @param {Uint8Array} model a .tflite flatbuffer ("TFL3")
 * @param {{name: string, mean: number[], std: number[]}} normalization of the model's one input image tensor
 * @returns {Uint8Array} the same model with a TFLITE_METADATA entry
 */
export function withInputNormalization(model, normalization) {
  const old = new DataView(model.buffer, model.byteOffset, model.byteLength);
  if (String.fromCharCode(...model.subarray(4, 8)) !== 'TFL3') throw new Error('not a TFLite model (no TFL3 identifier)');
  const root = old.getUint32(0, true);
  const oldBuffers = vectorOfTables(old, fieldPosition(old, root, BUFFERS));
  const oldMetadata = vectorOfTables(old, fieldPosition(old, root, METADATA));
  for (const m of oldMetadata) {
    const nameAt = fieldPosition(old, m, 0);
    const s = follow(old, nameAt);
    if (new TextDecoder().decode(model.subarray(s + 4, s + 4 + old.getUint32(s, true))) === METADATA_NAME) {
      throw new Error('the model already has TFLITE_METADATA');
    }
  }
  // Buffers of models over 2 GB are placed by an absolute file offset, which the prefix would move.
  if (oldBuffers.some((b) => fieldPosition(old, b, 1))) throw new Error('the model places buffers by file offset (over 2 GB?): not supported');
  const metadata = normalizationMetadata(normalization);

  // The prefix, laid out forward (positions in the new file); every object 4-aligned, the metadata bytes 16-aligned.
  const align = (n, a) => Math.ceil(n / a) * a;
  let at = 8;  // root offset, "TFL3"
  const modelVtable = at; at += 4 + 2 * MODEL_FIELDS;
  at = align(at, 4);
  const modelTable = at; at += 4 + 4 * MODEL_FIELDS;  // soffset, then one 4-byte slot per field
  const buffersVector = at; at += 4 + 4 * (oldBuffers.length + 1);
  const metadataVector = at; at += 4 + 4 * (oldMetadata.length + 1);
  const bufferVtable = at; at += 6;  // {vtable size, table size, data}
  at = align(at, 4);
  const bufferTable = at; at += 8;
  const metaVtable = at; at += 8;   // {vtable size, table size, name, buffer}
  const metaTable = at; at += 12;
  const nameString = at; at += align(4 + METADATA_NAME.length + 1, 4);
  at = align(at + 4, 16) - 4;
  const dataVector = at; at += 4 + metadata.length;
  const prefix = align(at, 16);

  const out = new Uint8Array(prefix + model.length);
  const view = new DataView(out.buffer);
  out.set(model, prefix);
  const shifted = (position) => prefix + position;
  const offsetTo = (from, target) => view.setUint32(from, target - from, true);
  view.setUint32(0, modelTable, true);
  out.set(new TextEncoder().encode('TFL3'), 4);

  // The new Model: each old field kept (scalars copied, offsets re-pointed into the old bytes), buffers and
  // metadata replaced by the longer vectors.
  view.setUint16(modelVtable, 4 + 2 * MODEL_FIELDS, true);
  view.setUint16(modelVtable + 2, 4 + 4 * MODEL_FIELDS, true);
  view.setInt32(modelTable, modelTable - modelVtable, true);
  for (let i = 0; i < MODEL_FIELDS; i++) {
    const slot = modelTable + 4 + 4 * i;
    const oldAt = fieldPosition(old, root, i);
    if (i === BUFFERS) offsetTo(slot, buffersVector);
    else if (i === METADATA) offsetTo(slot, metadataVector);
    else if (!oldAt) { view.setUint16(modelVtable + 4 + 2 * i, 0, true); continue; }
    else if (i === 0) view.setUint32(slot, old.getUint32(oldAt, true), true);  // version: a uint
    else offsetTo(slot, shifted(follow(old, oldAt)));
    view.setUint16(modelVtable + 4 + 2 * i, slot - modelTable, true);
  }
  const writeVector = (vector, targets) => {
    view.setUint32(vector, targets.length, true);
    targets.forEach((target, k) => offsetTo(vector + 4 + 4 * k, target));
  };
  writeVector(buffersVector, [...oldBuffers.map(shifted), bufferTable]);
  writeVector(metadataVector, [...oldMetadata.map(shifted), metaTable]);

  view.setUint16(bufferVtable, 6, true);  // Buffer {data}
  view.setUint16(bufferVtable + 2, 8, true);
  view.setUint16(bufferVtable + 4, 4, true);
  view.setInt32(bufferTable, bufferTable - bufferVtable, true);
  offsetTo(bufferTable + 4, dataVector);

  view.setUint16(metaVtable, 8, true);  // Metadata {name, buffer}
  view.setUint16(metaVtable + 2, 12, true);
  view.setUint16(metaVtable + 4, 4, true);
  view.setUint16(metaVtable + 6, 8, true);
  view.setInt32(metaTable, metaTable - metaVtable, true);
  offsetTo(metaTable + 4, nameString);
  view.setUint32(metaTable + 8, oldBuffers.length, true);  // the index of the new buffer

  view.setUint32(nameString, METADATA_NAME.length, true);
  out.set(new TextEncoder().encode(METADATA_NAME), nameString + 4);
  view.setUint32(dataVector, metadata.length, true);
  out.set(metadata, dataVector + 4);
  return out;
}
