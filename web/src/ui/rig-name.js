// The rig's name as the core gives it (English: "Mixamo", "Plug-in Gait markers", "segment marker clusters"), as a
// message in the page's language: the core's generic names are words of the app, translated; a set or rig name
// (Mixamo, Plug-in Gait, Vicon) is a name and stays as it is.
import { message } from './message-text.js';

/** @type {Record<string, string>} the core's generic rig names → their message keys */
const GENERIC = {
  'hand-assigned markers': 'handAssigned',
  'segment marker clusters': 'segmentClusters',
  'OptiTrack Skeleton clusters': 'optitrackClusters',
  'unlabelled marker clusters (a guess)': 'unlabelledClusters',
  'markers labelled by their places (a guess)': 'labelledByPlace',
};

/**
 * @param {string} rig the core's BodyMapping.rig
 * @returns {import('./message-text.js').Message | string}
 */
export function rigName(rig) {
  if (GENERIC[rig]) return message(`rigs:rigName.${GENERIC[rig]}`);
  const set = /^(.+) markers$/.exec(rig ?? '');
  return set ? message('rigs:rigName.markerSet', { set: set[1] }) : rig;
}
