// Which files of a picked folder make which take, and what each take is called. A dataset keeps each take in a
// folder of its own whose files have the same names in every folder (dance-with-melody: DANCE_W_14/skeletons.json,
// audio.mp3, config.json), so the take is named by its folder; files picked one by one are named by the motion file.
import { distinctName } from '../distinct-name.js';

const MOTION = /\.(c3d|trc|bvh|amc|csv|json)$/i;
const TAKE_PART = /\.(c3d|trc|bvh|amc|asf|csv|json|wav|mp3|ogg|oga|flac|m4a|aac|opus|webm)$/i;
// dance-with-melody's config.json says where the dance starts in the song: a take's companion, not its motion.
const NOT_MOTION = /^config\.json$/i;

/** @param {{name: string, webkitRelativePath?: string}} file */
const folderOf = (file) => {
  const path = file.webkitRelativePath ?? '';
  return path.includes('/') ? path.slice(0, path.lastIndexOf('/')) : '';
};

/**
 * The picked files as takes: one per folder that holds a motion file, without the folder's other files (a
 * dataset's README); files picked one by one are one take, all given to the loader, which names what it cannot read.
 * @template {{name: string, webkitRelativePath?: string}} F
 * @param {F[]} files
 * @returns {{folder: string, files: F[]}[]} folder: the folder's path in the pick ('' for loose files)
 */
export function takeGroups(files) {
  /** @type {Map<string, F[]>} */
  const groups = new Map();
  for (const file of files) {
    const folder = folderOf(file);
    if (folder && !TAKE_PART.test(file.name)) continue;
    if (!groups.has(folder)) groups.set(folder, []);
    /** @type {F[]} */ (groups.get(folder)).push(file);  // set just above
  }
  return [...groups.entries()]
    .filter(([folder, group]) => !folder || group.some((f) => MOTION.test(f.name) && !NOT_MOTION.test(f.name)))
    .sort(([a], [b]) => a.localeCompare(b, 'en', { numeric: true }))
    .map(([folder, group]) => ({ folder, files: group }));
}

/**
 * A take's name: its folder's (the last part of `folder`) when it came from one, else `given` (the core's or the
 * file's); told apart from the names in use ("skeletons", "skeletons (2)").
 * @param {string} given
 * @param {string} folder
 * @param {Parameters<typeof distinctName>[1]} taken
 */
export function takeName(given, folder, taken) {
  const fromFolder = folder ? folder.split('/').pop() : '';
  return distinctName(fromFolder || given, taken);
}
