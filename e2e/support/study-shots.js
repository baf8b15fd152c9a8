// Where the study specs put their screenshots: e2e/screenshots (ignored by git), or docs/ for the researcher's
// guide (docs/study.md) when KEYPOSE_DOC_SCREENSHOTS=1 — the guide's pictures are retaken by running the specs.
import path from 'node:path';
import { screenshotDir } from './fixtures.js';

const docsDir = path.join(path.dirname(new URL(import.meta.url).pathname), '..', '..', 'docs');

export const studyShot = (name) => path.join(process.env.KEYPOSE_DOC_SCREENSHOTS === '1' ? docsDir : screenshotDir, name);
