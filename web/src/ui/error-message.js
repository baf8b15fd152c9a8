// What went wrong, said in the user's language: an error from the core carries one of the closed error codes
// (web/src/core/error-codes.js) and an English detail from C++ that says what and where; the page shows the
// code's sentence with the detail kept as data. Errors the page raises itself carry their own message key.
import { message } from './message-text.js';
import { t } from '../i18n/i18n.js';
import { ErrorCode } from '../core/error-codes.js';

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
 * The message of an error, for a status line: a LocalizedError's own, a core error's sentence by its code (the
 * core's detail as a value), else the error's text as it is.
 * @param {any} error
 */
export function errorMessage(error) {
  if (error instanceof LocalizedError) return message(error.key, error.values);
  if (error?.code === ErrorCode.ABORTED) return message('errors:aborted');
  if (KNOWN_CODES.has(error?.code)) return message(`errors:${error.code}`, { detail: error.message });
  return message('errors:unexpected', { detail: String(error?.message ?? error) });
}
