// Small files the tests make themselves (nothing from ../shared/data is copied into the repo).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

/** A 16-bit mono WAV of clicks at `bpm` (a percussive tick every beat). */
export function clickTrackWav({ seconds = 8, bpm = 120, sampleRate = 22050 } = {}) {
  const n = Math.round(seconds * sampleRate);
  const data = Buffer.alloc(44 + 2 * n);
  data.write('RIFF', 0); data.writeUInt32LE(36 + 2 * n, 4); data.write('WAVE', 8);
  data.write('fmt ', 12); data.writeUInt32LE(16, 16); data.writeUInt16LE(1, 20); data.writeUInt16LE(1, 22);
  data.writeUInt32LE(sampleRate, 24); data.writeUInt32LE(2 * sampleRate, 28); data.writeUInt16LE(2, 32);
  data.writeUInt16LE(16, 34); data.write('data', 36); data.writeUInt32LE(2 * n, 40);
  const period = 60 / bpm;
  for (let i = 0; i < n; i++) {
    const t = i / sampleRate;
    const sinceBeat = t % period;
    const v = sinceBeat < 0.03 ? Math.sin(2 * Math.PI * 1000 * t) * Math.exp(-sinceBeat * 120) * 0.8 : 0;
    data.writeInt16LE(Math.round(v * 32767), 44 + 2 * i);
  }
  return data;
}

/** The real data folder, or null. */
export function dataFile(relative) {
  const dir = process.env.KEYPOSE_DATA || path.join(repo, '../shared/data');
  const file = path.join(dir, relative);
  return fs.existsSync(file) ? file : null;
}

export function requireData(test, relative) {
  const file = dataFile(relative);
  if (!file && process.env.KEYPOSE_REQUIRE_DATA === '1') throw new Error(`missing test data: ${relative}`);
  test.skip(!file, `test data absent: ${relative} (set KEYPOSE_DATA)`);
  return file;
}

export const screenshotDir = path.join(repo, 'e2e/screenshots');

/** A dance-with-melody take's folder as the dataset has it: its skeletons, its music and its config.json. */
export function danceWithMelodyFiles(test, take) {
  return ['skeletons.json', 'audio.mp3', 'config.json'].map((file) => requireData(test, `dance-with-melody/${take}/${file}`));
}
