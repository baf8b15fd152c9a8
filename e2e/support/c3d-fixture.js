// Writes a small Intel-float C3D (header, POINT parameters, frames) so that tests can make files with labels of
// their choosing — for instance a label that is an HTML payload. Follows the C3D specification's layout:
// 512-byte blocks, the header in block 1, parameters from block 2, point data after them.

function parameterSection(items) {
  const parts = [];
  const push = (bytes) => parts.push(Buffer.from(bytes));
  for (const item of items) {
    const name = Buffer.from(item.name, 'ascii');
    const description = Buffer.from(item.description ?? '', 'ascii');
    let body;
    if (item.group) {
      body = Buffer.concat([Buffer.from([description.length]), description]);
    } else {
      const { type, dims, data } = item;
      body = Buffer.concat([Buffer.from([type & 0xff, dims.length, ...dims]), data, Buffer.from([description.length]), description]);
    }
    const head = Buffer.alloc(2 + name.length + 2);
    head.writeInt8(name.length, 0);
    head.writeInt8(item.group ? -item.id : item.id, 1);
    name.copy(head, 2);
    head.writeUInt16LE(item.last ? 0 : 2 + body.length, 2 + name.length);
    push(head);
    push(body);
  }
  return Buffer.concat(parts);
}

const int16 = (v) => { const b = Buffer.alloc(2); b.writeInt16LE(v); return b; };
const float32 = (v) => { const b = Buffer.alloc(4); b.writeFloatLE(v); return b; };
const chars = (strings, width) => Buffer.concat(strings.map((s) => Buffer.from(s.padEnd(width, ' ').slice(0, width), 'latin1')));

/** positions(frame, marker) → [x, y, z] in mm. */
export function c3dFile({ labels, frames, rate = 100, positions }) {
  const width = Math.max(4, ...labels.map((l) => Buffer.byteLength(l, 'latin1')));
  const params = parameterSection([
    { group: true, id: 1, name: 'POINT', description: 'points' },
    { id: 1, name: 'USED', type: 2, dims: [], data: int16(labels.length) },
    { id: 1, name: 'FRAMES', type: 2, dims: [], data: int16(frames) },
    { id: 1, name: 'SCALE', type: 4, dims: [], data: float32(-1) },
    { id: 1, name: 'RATE', type: 4, dims: [], data: float32(rate) },
    { id: 1, name: 'DATA_START', type: 2, dims: [], data: int16(0) },  // patched below
    { id: 1, name: 'UNITS', type: -1, dims: [2], data: Buffer.from('mm') },
    { id: 1, name: 'LABELS', type: -1, dims: [width, labels.length], data: chars(labels, width), last: true },
  ]);
  const paramBlocks = Math.ceil((4 + params.length) / 512);
  const dataStart = 2 + paramBlocks;
  // Patch DATA_START's value: find the parameter by name in the section.
  const at = params.indexOf(Buffer.from('DATA_START')) + 'DATA_START'.length + 2 + 2;
  params.writeInt16LE(dataStart, at);

  const header = Buffer.alloc(512);
  header.writeUInt8(2, 0);
  header.writeUInt8(0x50, 1);
  header.writeInt16LE(labels.length, 2);
  header.writeInt16LE(0, 4);
  header.writeInt16LE(1, 6);
  header.writeInt16LE(frames, 8);
  header.writeInt16LE(10, 10);
  header.writeFloatLE(-1, 12);
  header.writeInt16LE(dataStart, 16);
  header.writeInt16LE(0, 18);
  header.writeFloatLE(rate, 20);

  const section = Buffer.alloc(paramBlocks * 512);
  section.writeUInt8(0, 0);
  section.writeUInt8(0x50, 1);
  section.writeUInt8(paramBlocks, 2);
  section.writeUInt8(84, 3);  // Intel
  params.copy(section, 4);

  const data = Buffer.alloc(Math.ceil((frames * labels.length * 16) / 512) * 512);
  for (let f = 0; f < frames; f++) {
    for (let m = 0; m < labels.length; m++) {
      const [x, y, z] = positions(f, m);
      const o = (f * labels.length + m) * 16;
      data.writeFloatLE(x, o);
      data.writeFloatLE(y, o + 4);
      data.writeFloatLE(z, o + 8);
      data.writeFloatLE(0, o + 12);  // residual 0: a valid sample
    }
  }
  return Buffer.concat([header, section, data]);
}
