// What a visitor gets back after answering the mini study: how often they chose the keypose-based rebuild in
// this visit, and how often every visitor so far did (all stored exhibit answers, theirs included).

/**
 * @param {{session_id: string, chose_keypose: boolean}[]} rows the stored exhibit answers
 * @param {string} sessionId this visitor's session
 * @returns {{chosen: number, answered: number, percent: number|null, total: number}} percent: whole per cent of
 *   all answers that chose the keypose version (null before the first answer)
 */
export function visitorFeedback(rows, sessionId) {
  const mine = rows.filter((r) => r.session_id === sessionId);
  const keypose = rows.filter((r) => r.chose_keypose === true).length;
  return {
    chosen: mine.filter((r) => r.chose_keypose === true).length,
    answered: mine.length,
    percent: rows.length ? Math.round((100 * keypose) / rows.length) : null,
    total: rows.length,
  };
}
