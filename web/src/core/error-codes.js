// The closed list of error codes of wasm/core/result.h (a node test checks that both agree).
export const ErrorCode = Object.freeze({
  INVALID_ARGUMENT: 'invalid_argument',
  UNSUPPORTED_FORMAT: 'unsupported_format',
  MALFORMED_FILE: 'malformed_file',
  EMPTY_INPUT: 'empty_input',
  TOO_LARGE: 'too_large',
  NOT_ENOUGH_DATA: 'not_enough_data',
  IO_ERROR: 'io_error',
  // Raised by the JS side only:
  WORKER_CRASHED: 'worker_crashed',
  ABORTED: 'aborted',
});

/**
 * An Error carrying the core's {code, message} (and, when a take was refused, the file's labels and for
 * unlabelled markers the core's guess of their body markers).
 */
export class CoreError extends Error {
  /**
   * @param {string} code one of ErrorCode
   * @param {string} message the core's what and where
   * @param {string[]} [labels] the refused file's labels
   * @param {import('./boundary').MarkerGuess} [guess] unlabelled markers' body markers by their places
   */
  constructor(code, message, labels = undefined, guess = undefined) {
    super(message);
    this.name = 'CoreError';
    this.code = code;
    this.labels = labels;
    this.guess = guess;
  }
}
