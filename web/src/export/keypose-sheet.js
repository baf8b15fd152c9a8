// A printable sheet of a performer's keyposes (PNG): a title, then the poses in dance order in a grid, each with
// its number, time and beat — what a teacher hands out.
import { t } from '../i18n/i18n.js';
import { LocalizedError } from '../ui/error-message.js';
import { messageText } from '../ui/message-text.js';

// The captions follow the page's language (the sheet is for people); the CSV and JSON exports stay English.
const CELL = { width: 220, height: 290, caption: 34 };
const COLUMNS = 6;
const MARGIN = 40;
const TITLE = 96;

export async function keyposeSheet({ take, analysis, beats, color, thumbnails }) {
  const keyposes = analysis.keyposes;
  // A video take's cells are twice as wide: its video still beside the skeleton.
  const stills = take.video?.stills;
  const cellWidth = stills ? 2 * CELL.width : CELL.width;
  const columns = stills ? COLUMNS / 2 : COLUMNS;
  const rowsCount = Math.max(1, Math.ceil(keyposes.length / columns));
  const canvas = document.createElement('canvas');
  canvas.width = MARGIN * 2 + COLUMNS * CELL.width;
  canvas.height = MARGIN * 2 + TITLE + rowsCount * (CELL.height + CELL.caption);
  const g = canvas.getContext('2d');
  g.fillStyle = '#ffffff';
  g.fillRect(0, 0, canvas.width, canvas.height);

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
    const x = stills ? x0 + CELL.width : x0;
    const picture = thumbnails.draw(take.positions, Math.min(k.frame, take.frameCount - 1),
      { color, width: CELL.width - 12, height: CELL.height - 12, background: '#f3f4f6' });
    g.drawImage(picture, x + 6, y + 6);
    g.strokeStyle = '#d0d4da';
    g.strokeRect(x + 6, y + 6, CELL.width - 12, CELL.height - 12);
    g.fillStyle = '#111111';
    g.font = '600 17px system-ui, sans-serif';
    g.fillText(`${i + 1}`, x0 + 8, y + CELL.height + 18);
    g.font = '15px system-ui, sans-serif';
    g.fillStyle = '#444444';
    g.fillText(t('keyposes:sheet.caption', { time: (k.frame / analysis.energy.fps).toFixed(2), beat: k.beat + 1, source: t(`keyposes:sourceShort.${k.source}`, { defaultValue: k.source }) }),
      x0 + 44, y + CELL.height + 18);
  });
  return new Promise((resolve, reject) => canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new LocalizedError('keyposes:sheet.notDrawn'))), 'image/png'));
}
