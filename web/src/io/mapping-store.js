// The user's mapping fixes, remembered per rig: a rig is known by its joint names (the signature), so the
// next file of the same rig opens with the fix applied. Stored in localStorage; exported and imported as the
// small JSON that `keypose ... --mapping FILE` reads (core/body/read_mapping_json.h).
import { LocalizedError } from '../ui/error-message.js';

const PREFIX = 'keypose.mapping.';

/**
 * @typedef {{format: string, signature: string, parts: Record<string, string>, scale?: number}} MappingDocument
 */

/**
 * A short key for a rig: FNV-1a of its sorted joint names, with their count.
 * @param {string[]} labels
 */
export function rigSignature(labels) {
  let hash = 0x811c9dc5;
  for (const ch of [...labels].sort().join('\n')) {
    hash ^= ch.codePointAt(0) ?? 0;
    hash = Math.imul(hash, 0x01000193) >>> 0;
  }
  return `${labels.length}-${hash.toString(16).padStart(8, '0')}`;
}

/**
 * {format, signature, parts: {part: label}, scale?} as the CLI reads it.
 * @param {string} signature
 * @param {Record<string, string>} parts
 * @param {number} [scale]
 * @returns {MappingDocument}
 */
export function mappingDocument(signature, parts, scale = 0) {
  return { format: 'keypose-mapping', signature, parts, ...(scale > 0 ? { scale } : {}) };
}

/** @param {string} signature @returns {MappingDocument | null} */
export function loadMapping(signature) {
  try {
    const text = localStorage.getItem(PREFIX + signature);
    return text ? JSON.parse(text) : null;
  } catch {
    return null;
  }
}

/** @param {MappingDocument} doc */
export function saveMapping(doc) {
  try {
    localStorage.setItem(PREFIX + doc.signature, JSON.stringify(doc));
    return true;
  } catch {
    return false;
  }
}

/**
 * A mapping JSON from a file the user gives; throws with what is wrong.
 * @param {string} text
 * @returns {MappingDocument}
 */
export function parseMappingDocument(text) {
  let doc;
  try {
    doc = JSON.parse(text);
  } catch {
    throw new LocalizedError('studio:mapping.notJson');
  }
  if (!doc || typeof doc !== 'object' || typeof doc.parts !== 'object' || doc.parts === null) throw new LocalizedError('studio:mapping.noParts');
  for (const [part, label] of Object.entries(doc.parts)) if (typeof label !== 'string') throw new LocalizedError('studio:mapping.notJointName', { part });
  return doc;
}
