// A printable sheet of a performer's keyposes (PNG): a title, then the poses in dance order in a grid, each with
// its number, the dancers' count ("bar 5 · 1"), time and beat — what a teacher hands out. With a second
// performer to compare, the two stand side by side, one row per beat on which either has a keypose.
// Captions are measured and shrunk (then cut with an ellipsis) to their cell, so that they never overlap.
import { beatNumber, countLabel } from '../beats/count-label.js';
import { t } from '../i18n/i18n.js';
import { LocalizedError } from '../ui/error-message.js';
import { messageText } from '../ui/message-text.js';

const CELL = { width: 220, height: 290, caption: 46 };
const COLUMNS = 6;
const MARGIN = 40;
const TITLE = 96;
const LABEL = 160;  // the comparison sheet's column of counts
const FONT = 'system-ui, sans-serif';

/** Draws `text` at (x, y) in at most `width` px: the largest size from `size` down to `minSize` that fits, else cut. */
export function fitText(g, text, x, y, width, { size, minSize = 10, weight = '' }) {
  let s = size;
  const font = (px) => `${weight ? `${weight} ` : ''}${px}px ${FONT}`;
  g.font = font(s);
  while (s > minSize && g.measureText(text).width > width) g.font = font(--s);
  let shown = text;
  while (shown.length > 1 && g.measureText(shown).width > width) shown = `${shown.slice(0, -2)}…`;
  g.fillText(shown, x, y);
  return { size: s, width: g.measureText(shown).width, cut: shown !== text };
}

function drawPose(g, { take, frame, color, thumbnails }, x, y) {
  const picture = thumbnails.draw(take.positions, Math.min(frame, take.frameCount - 1),
    { color, width: CELL.width - 12, height: CELL.height - 12, background: '#f3f4f6' });
  g.drawImage(picture, x + 6, y + 6);
  g.strokeStyle = '#d0d4da';
  g.strokeRect(x + 6, y + 6, CELL.width - 12, CELL.height - 12);
}

/** The two caption lines under a pose: number and count, then time · beat · source. */
function drawCaption(g, { index, keypose, fps, beats, counts }, x, y, width) {
  g.fillStyle = '#111111';
  const count = countLabel(counts, beats, keypose.beat);
  fitText(g, count ? `${index}  ${count}` : `${index}`, x + 8, y + 18, width - 16, { size: 17, weight: '600' });
  g.fillStyle = '#444444';
  const source = t(`keyposes:sourceShort.${keypose.source}`, { defaultValue: keypose.source });
  const detail = `${(keypose.frame / fps).toFixed(2)} s · ${t('counts:sheetBeat', { beat: beatNumber(keypose) })} · ${source}`;
  fitText(g, detail, x + 8, y + 38, width - 16, { size: 15 });
}

function newCanvas(width, height) {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const g = canvas.getContext('2d');
  g.fillStyle = '#ffffff';
  g.fillRect(0, 0, width, height);
  return { canvas, g };
}

function toPng(canvas, layout) {
  return new Promise((resolve, reject) => canvas.toBlob((blob) => (blob ? resolve({ blob, layout }) : reject(new LocalizedError('keyposes:sheet.notDrawn'))), 'image/png'));
}

/**
 * @returns {Promise<{blob: Blob, layout: {performers: number, columns: number, rows: number, width: number, height: number}}>}
 */
export async function keyposeSheet({ take, analysis, beats, counts = null, color, thumbnails, compare = null }) {
  if (compare) return comparisonSheet({ take, analysis, beats, counts, color, thumbnails, compare });
  const keyposes = analysis.keyposes;
  // A video take's cells are twice as wide: its video still beside the skeleton.
  const stills = take.video?.stills;
  const cellWidth = stills ? 2 * CELL.width : CELL.width;
  const columns = stills ? COLUMNS / 2 : COLUMNS;
  const rowsCount = Math.max(1, Math.ceil(keyposes.length / columns));
  const { canvas, g } = newCanvas(MARGIN * 2 + COLUMNS * CELL.width, MARGIN * 2 + TITLE + rowsCount * (CELL.height + CELL.caption));

  g.fillStyle = '#111111';
  g.font = '600 30px system-ui, sans-serif';
  g.fillText(t('keyposes:sheet.title', { name: take.name, count: keyposes.length }), MARGIN, MARGIN + 30);
  g.font = '18px system-ui, sans-serif';
  g.fillStyle = '#555555';
  const tempo = beats?.tempoBpm
    ? t('keyposes:sheet.tempo', { tempo: beats.tempoBpm.toFixed(1), source: t(`studio:beatSource.${beats.source}`, { defaultValue: beats.source }) }) : '';
  g.fillText(t('keyposes:sheet.facts', { seconds: take.durationS.toFixed(1), fps: take.fps, tempo }), MARGIN, MARGIN + 62);
  if (take.video) {
    g.font = '14px system-ui, sans-serif';
    g.fillText(t('keyposes:sheet.video', { file: take.video.fileName, note: messageText(take.video.note) }), MARGIN, MARGIN + 86, canvas.width - 2 * MARGIN);
  }

  keyposes.forEach((k, i) => {
    const x0 = MARGIN + (i % columns) * cellWidth;
    const y = MARGIN + TITLE + Math.floor(i / columns) * (CELL.height + CELL.caption);
    const still = stills?.get(k.frame);
    if (still) {
      const scale = Math.min((CELL.width - 12) / still.width, (CELL.height - 12) / still.height);
      const [w, h] = [still.width * scale, still.height * scale];
      g.drawImage(still, x0 + 6 + (CELL.width - 12 - w) / 2, y + 6 + (CELL.height - 12 - h) / 2, w, h);
    }
    drawPose(g, { take, frame: k.frame, color, thumbnails }, stills ? x0 + CELL.width : x0, y);
    drawCaption(g, { index: i + 1, keypose: k, fps: analysis.energy.fps, beats, counts }, x0, y + CELL.height, cellWidth);
  });
  return toPng(canvas, { performers: 1, columns, rows: rowsCount, width: canvas.width, height: canvas.height });
}

/** Two performers side by side, aligned by beat: a row per beat on which either has a keypose. */
function comparisonSheet({ take, analysis, beats, counts, color, thumbnails, compare }) {
  // compare: {take, analysis, color, beats}; its captions are counted only when it shares the grid.
  const sides = [{ take, analysis, color, beats }, compare];
  const byBeat = sides.map((s) => new Map(s.analysis.keyposes.map((k, i) => [k.beat, { k, index: i + 1 }])));
  const rowBeats = [...new Set(sides.flatMap((s) => s.analysis.keyposes.map((k) => k.beat)))].sort((a, b) => a - b);
  const width = MARGIN * 2 + LABEL + 2 * CELL.width;
  const { canvas, g } = newCanvas(width, MARGIN * 2 + TITLE + Math.max(1, rowBeats.length) * (CELL.height + CELL.caption));

  g.fillStyle = '#111111';
  fitText(g, t('counts:sheetPerformers', { first: take.name, second: compare.take.name }), MARGIN, MARGIN + 30, width - 2 * MARGIN, { size: 26, weight: '600' });
  sides.forEach((s, column) => {
    g.fillStyle = s.color;
    fitText(g, s.take.name, MARGIN + LABEL + column * CELL.width + 8, MARGIN + TITLE - 12, CELL.width - 16, { size: 18, weight: '600' });
  });

  rowBeats.forEach((beat, row) => {
    const y = MARGIN + TITLE + row * (CELL.height + CELL.caption);
    g.fillStyle = '#111111';
    fitText(g, countLabel(counts, beats, beat) || t('counts:sheetBeat', { beat: beat + 1 }), MARGIN, y + CELL.height / 2, LABEL - 12, { size: 20, weight: '600' });
    g.fillStyle = '#555555';
    fitText(g, t('counts:sheetBeat', { beat: beat + 1 }), MARGIN, y + CELL.height / 2 + 24, LABEL - 12, { size: 15 });
    sides.forEach((s, column) => {
      const x = MARGIN + LABEL + column * CELL.width;
      const entry = byBeat[column].get(beat);
      if (!entry) {
        g.fillStyle = '#8a8f98';
        fitText(g, t('counts:sheetNoKeypose'), x + 8, y + CELL.height / 2, CELL.width - 16, { size: 13 });
        return;
      }
      drawPose(g, { take: s.take, frame: entry.k.frame, color: s.color, thumbnails }, x, y);
      drawCaption(g, { index: entry.index, keypose: entry.k, fps: s.analysis.energy.fps, beats: s.beats, counts }, x, y + CELL.height, CELL.width);
    });
  });
  return toPng(canvas, { performers: 2, columns: 2, rows: rowBeats.length, width: canvas.width, height: canvas.height });
}
