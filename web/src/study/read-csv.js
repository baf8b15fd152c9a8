// An RFC 4180 CSV reader for the files the study's owner loads back (data-writers.js writes them): quoted fields
// with doubled quotes, commas and line ends inside quotes; CRLF or LF line ends; a last line with or without one.

/** @param {string} text @returns {string[][]} the records, each a list of fields */
export function readCsvRecords(text) {
  /** @type {string[][]} */
  const records = [];
  /** @type {string[]} */
  let record = [];
  let field = '';
  let quoted = false;
  const endRecord = () => {
    record.push(field);
    records.push(record);
    record = [];
    field = '';
  };
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') {
        field += '"';
        i++;
      } else if (c === '"') quoted = false;
      else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') {
      record.push(field);
      field = '';
    } else if (c === '\n' || (c === '\r' && text[i + 1] === '\n')) {
      if (c === '\r') i++;
      endRecord();
    } else field += c;
  }
  if (field !== '' || record.length) endRecord();
  return records;
}
