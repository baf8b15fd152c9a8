// What went wrong, said in the user's language: an error from the core carries one of the closed error codes
// (web/src/core/error-codes.js) and an English detail from C++ that says what and where; the page shows a plain
// sentence — the refusal's common cause when it has one (core-refusals.js), else the code's — with the core's
// detail kept behind "details" (message-text.js), never as the headline. Errors the page raises itself carry
// their own message key.
import { message } from './message-text.js';
import { t } from '../i18n/i18n.js';
import { ErrorCode } from '../core/error-codes.js';
import { refusalCause } from './core-refusals.js';

const KNOWN_CODES = new Set(Object.values(ErrorCode));

/** An error raised by the page with a message for the user ({key, values}); its `message` is the English text. */
export class LocalizedError extends Error {
  /**
   * @param {string} key
   * @param {Record<string, unknown>} [values]
   * @param {ErrorOptions} [options]
   */
  constructor(key, values = {}, options = undefined) {
    super(t(key, { ...values, lng: 'en' }), options);
    this.name = 'LocalizedError';
    this.key = key;
    this.values = values;
  }
}

/**
 * The message of an error, for a status line: a LocalizedError's own, a core error's plain sentence (the
 * core's detail kept behind "details"), else "something went wrong" with the error's text as the detail.
 * @param {any} error
 * @returns {import('./message-text.js').Message}
 */
export function errorMessage(error) {
  if (error instanceof LocalizedError) return message(error.key, error.values);
  if (error?.code === ErrorCode.ABORTED) return message('errors:aborted');
  const detail = String(error?.message ?? error ?? '');
  if (KNOWN_CODES.has(error?.code)) {
    const cause = refusalCause(detail);
    return cause ? message(cause.key, cause.values, detail) : message(`errors:${error.code}`, {}, detail);
  }
  return message('errors:unexpected', {}, detail);
}
