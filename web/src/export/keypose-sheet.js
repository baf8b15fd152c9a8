// A printable sheet of a performer's keyposes (PNG): a title, then the poses in dance order in a grid, each with
// its number, the dancers' count ("bar 5 · 1"), time and beat — what a teacher hands out. With a second
// performer to compare, the two stand side by side on A4 pages, each keypose counted in its own take's beats, the
// rows aligned by bar and count or by time (align-keyposes.js).
// Captions are measured and shrunk (then cut with an ellipsis) to their cell, so that they never overlap.
import { beatNumber, countLabel, countOf } from '../beats/count-label.js';
import { alignKeyposes, SheetAlignment } from './align-keyposes.js';
import { t } from '../i18n/i18n.js';
import { LocalizedError } from '../ui/error-message.js';
import { messageText } from '../ui/message-text.js';

/**
 * @typedef {import('../app-state.js').Take} Take
 * @typedef {import('../app-state.js').KeyposeAnalysis} KeyposeAnalysis
 * @typedef {import('../app-state.js').Counts} Counts
 * @typedef {import('../core/boundary').BeatGrid} BeatGrid
 * @typedef {import('../core/boundary').Keypose} Keypose
 * @typedef {import('../view/pose-thumbnails.js').PoseThumbnails} PoseThumbnails
 * @typedef {{fileName: string, note: import('../ui/message-text.js').Message | string | null,
 *   stills?: Map<number, HTMLCanvasElement>}} TakeVideo what the sheet reads of a video take's facts
 *   (web/src/video/open-video.js)
 * @typedef {{take: Take, analysis: KeyposeAnalysis, beats: BeatGrid | null, counts: Counts | null, color: string}} SheetSide
 * @typedef {{width: number, height: number}} CellSize
 */

const CELL = { width: 220, height: 290, caption: 46 };
const COLUMNS = 6;
const MARGIN = 40;
const TITLE = 96;
const FONT = 'system-ui, sans-serif';

/**
 * Draws `text` at (x, y) in at most `width` px: the largest size from `size` down to `minSize` that fits, else cut.
 * @param {CanvasRenderingContext2D} g
 * @param {string} text
 * @param {number} x
 * @param {number} y
 * @param {number} width
 * @param {{size: number, minSize?: number, weight?: string}} look
 */
export function fitText(g, text, x, y, width, { size, minSize = 10, weight = '' }) {
  let s = size;
  const font = (/** @type {number} */ px) => `${weight ? `${weight} ` : ''}${px}px ${FONT}`;
  g.font = font(s);
  while (s > minSize && g.measureText(text).width > width) g.font = font(--s);
  let shown = text;
  while (shown.length > 1 && g.measureText(shown).width > width) shown = `${shown.slice(0, -2)}…`;
  g.fillText(shown, x, y);
  return { size: s, width: g.measureText(shown).width, cut: shown !== text };
}

/**
 * @param {CanvasRenderingContext2D} g
 * @param {{take: Take, frame: number, color: string, thumbnails: PoseThumbnails}} pose
 * @param {number} x
 * @param {number} y
 * @param {CellSize} [size]
 */
function drawPose(g, { take, frame, color, thumbnails }, x, y, size = CELL) {
  const [width, height] = [Math.round(size.width - 12), Math.round(size.height - 12)];
  const picture = thumbnails.draw(take.positions, Math.min(frame, take.frameCount - 1), { color, width, height, background: '#f3f4f6' });
  g.drawImage(picture, x + 6, y + 6, width, height);
  g.strokeStyle = '#d0d4da';
  g.strokeRect(x + 6, y + 6, width, height);
}

/**
 * The two caption lines under a pose: number and count, then time · beat · source.
 * @param {CanvasRenderingContext2D} g
 * @param {{index: number, keypose: Keypose, fps: number, beats: BeatGrid | null, counts: Counts | null}} caption
 * @param {number} x
 * @param {number} y
 * @param {number} width
 */
function drawCaption(g, { index, keypose, fps, beats, counts }, x, y, width) {
  g.fillStyle = '#111111';
  const count = countLabel(counts, beats, keypose.beat);
  fitText(g, count ? `${index}  ${count}` : `${index}`, x + 8, y + 18, width - 16, { size: 17, weight: '600' });
  g.fillStyle = '#444444';
  const source = t(`keyposes:sourceShort.${keypose.source}`, { defaultValue: keypose.source });
  const detail = `${(keypose.frame / fps).toFixed(2)} s · ${t('counts:sheetBeat', { beat: beatNumber(keypose) })} · ${source}`;
  fitText(g, detail, x + 8, y + 38, width - 16, { size: 15 });
}

/**
 * @param {number} width
 * @param {number} height
 */
function newCanvas(width, height) {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const g = /** @type {CanvasRenderingContext2D} a new canvas has a 2d context */ (canvas.getContext('2d'));
  g.fillStyle = '#ffffff';
  g.fillRect(0, 0, width, height);
  return { canvas, g };
}

/**
 * @template L
 * @param {HTMLCanvasElement} canvas
 * @param {L} layout
 * @returns {Promise<{blob: Blob, layout: L}>}
 */
function toPng(canvas, layout) {
  return new Promise((resolve, reject) => canvas.toBlob((blob) => (blob ? resolve({ blob, layout }) : reject(new LocalizedError('keyposes:sheet.notDrawn'))), 'image/png'));
}

/**
 * @param {{take: Take, analysis: KeyposeAnalysis, beats: BeatGrid | null, counts?: Counts | null, color: string,
 *   thumbnails: PoseThumbnails, compare?: SheetSide | null, align?: string}} sheet align: SheetAlignment
 * @returns {Promise<{blob: Blob, layout: {performers: number, columns: number, rows: number, width: number, height: number}}>}
 */
export async function keyposeSheet({ take, analysis, beats, counts = null, color, thumbnails, compare = null, align = SheetAlignment.COUNT }) {
  if (compare) return comparisonSheet({ take, analysis, beats, counts, color, thumbnails, compare, align });
  const keyposes = analysis.keyposes;
  // A video take's cells are twice as wide: its video still beside the skeleton.
  const video = /** @type {TakeVideo | undefined} Take keeps it as an extra field */ (take.video);
  const stills = video?.stills;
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
  if (video) {
    g.font = '14px system-ui, sans-serif';
    g.fillText(t('keyposes:sheet.video', { file: video.fileName, note: messageText(video.note) }), MARGIN, MARGIN + 86, canvas.width - 2 * MARGIN);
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

// The comparison sheet is printed: pages of A4 proportions (1240 × 1754 px, 150 dpi), each of two columns of four
// rows of pairs, so that a page holds 16 keyposes.
const PAGE = { width: 1240, height: 1754, margin: 48, header: 92, footer: 36, columns: 2, rows: 4 };
const PAIR = { label: 30, gap: 24 };

/**
 * Two performers side by side, each keypose with its own take's count: rows aligned by bar and count (each take's
 * own) or by time, as the user chose; a row has a keypose on one side or both.
 * @param {SheetSide & {thumbnails: PoseThumbnails, compare: SheetSide, align: string}} sheet
 */
function comparisonSheet({ take, analysis, beats, counts, color, thumbnails, compare, align }) {
  // compare: {take, analysis, color, beats, counts}: its own grid and counts (beats from its motion, or the music's).
  /** @type {SheetSide[]} */
  const sides = [{ take, analysis, color, beats, counts }, compare];
  /** @param {SheetSide} s */
  const forAlignment = (s) => ({
    keyposes: s.analysis.keyposes, fps: s.analysis.energy.fps, countOf: (/** @type {number} */ beat) => countOf(s.counts, s.beats, beat),
  });
  const { rows, align: used } = alignKeyposes([forAlignment(sides[0]), forAlignment(sides[1])], align);
  const perPage = PAGE.columns * PAGE.rows;
  const pages = Math.max(1, Math.ceil(rows.length / perPage));
  const { canvas, g } = newCanvas(PAGE.width, pages * PAGE.height);
  const inner = PAGE.width - 2 * PAGE.margin;
  const pairWidth = (inner - (PAGE.columns - 1) * PAIR.gap) / PAGE.columns;
  const cellWidth = pairWidth / 2;
  const pairHeight = (PAGE.height - 2 * PAGE.margin - PAGE.header - PAGE.footer) / PAGE.rows;
  const cell = { width: cellWidth, height: pairHeight - PAIR.label - CELL.caption - 8 };
  const title = t(used === 'count' ? 'counts:sheetPerformersByCount' : 'counts:sheetPerformersByTime', { first: take.name, second: compare.take.name });

  for (let page = 0; page < pages; page++) {
    const top = page * PAGE.height;
    if (page > 0) {  // where the paper is cut
      g.strokeStyle = '#c8ccd2';
      g.setLineDash([6, 6]);
      g.beginPath();
      g.moveTo(0, top + 0.5);
      g.lineTo(PAGE.width, top + 0.5);
      g.stroke();
      g.setLineDash([]);
    }
    g.fillStyle = '#111111';
    fitText(g, title, PAGE.margin, top + PAGE.margin + 28, inner, { size: 26, weight: '600' });
    for (let column = 0; column < PAGE.columns; column++) {
      sides.forEach((s, side) => {
        g.fillStyle = s.color;
        fitText(g, s.take.name, PAGE.margin + column * (pairWidth + PAIR.gap) + side * cellWidth + 8, top + PAGE.margin + PAGE.header - 14, cellWidth - 16, { size: 17, weight: '600' });
      });
    }
    g.fillStyle = '#777777';
    fitText(g, t('counts:sheetPage', { page: page + 1, pages }), PAGE.margin, top + PAGE.height - PAGE.margin + 4, inner, { size: 14 });
  }

  rows.forEach((row, r) => {
    const page = Math.floor(r / perPage);
    const slot = r % perPage;
    const x = PAGE.margin + (slot % PAGE.columns) * (pairWidth + PAIR.gap);
    const y = page * PAGE.height + PAGE.margin + PAGE.header + Math.floor(slot / PAGE.columns) * pairHeight;
    g.fillStyle = '#111111';
    const label = row.bar !== undefined ? t('counts:barCount', { bar: row.bar, count: row.count }) : t('counts:sheetAt', { seconds: row.time.toFixed(2) });
    fitText(g, label, x + 4, y + 21, pairWidth - 8, { size: 18, weight: '600' });
    row.cells.forEach((entry, side) => {
      if (!entry) return;  // this performer has no keypose here: the cell stays blank
      const s = sides[side];
      const cx = x + side * cellWidth;
      drawPose(g, { take: s.take, frame: entry.k.frame, color: s.color, thumbnails }, cx, y + PAIR.label, cell);
      const keypose = /** @type {Keypose} the sides hold the core's keyposes */ (entry.k);
      drawCaption(g, { index: entry.index, keypose, fps: s.analysis.energy.fps, beats: s.beats, counts: s.counts }, cx, y + PAIR.label + cell.height, cellWidth);
    });
  });
  const shown = rows.reduce((n, row) => n + row.cells.filter(Boolean).length, 0);
  return toPng(canvas, { performers: 2, columns: 2, rows: rows.length, pages, perPage, align: used, shown, width: canvas.width, height: canvas.height });
}
