// Checks a value against the subset of JSON Schema that shared/study-schema.json uses (type, const, enum,
// minimum/maximum, pattern, maxLength, items/minItems/maxItems/uniqueItems, properties/required/additionalProperties,
// default, $ref to its own $defs, anyOf of branches of different types) and fills in the defaults. Every error names the field and says what is wrong and what was found,
// in the page's language (the field names and the values found are the file's own).
import { t } from '../i18n/i18n.js';

/** @typedef {import('./study-types').SchemaNode} SchemaNode */
/** @typedef {import('./study-types').ConfigError} ConfigError */


/** @param {unknown} value */
const describe = (value) => {
  if (value === undefined) return t('study:schema.nothing');
  const text = JSON.stringify(value);
  return text.length > 60 ? `${text.slice(0, 57)}...` : text;
};

/** @type {Record<string, (v: any) => boolean>} */
const typeOk = {
  object: (v) => v !== null && typeof v === 'object' && !Array.isArray(v),
  array: Array.isArray,
  string: (v) => typeof v === 'string',
  integer: Number.isInteger,
  number: (v) => typeof v === 'number' && Number.isFinite(v),
  boolean: (v) => typeof v === 'boolean',
};

// What a value must be: its type, with the range a number must lie in.
/** @param {SchemaNode} schema */
function expected(schema) {
  const kind = schema.type === 'integer' ? 'integer' : 'number';
  const bounds = { min: schema.minimum, max: schema.maximum };
  if ((schema.type === 'integer' || schema.type === 'number') && (schema.minimum !== undefined || schema.maximum !== undefined)) {
    const which = schema.minimum === undefined ? 'AtMost' : schema.maximum === undefined ? 'AtLeast' : 'Between';
    return t(`study:schema.${kind}${which}`, bounds);
  }
  return t(`study:schema.types.${schema.type}`);
}

/**
 * @param {any} value a parsed JSON value
 * @param {SchemaNode} schema
 * @param {string} [path]
 * @param {SchemaNode} [root]
 * @returns {{value: any, errors: ConfigError[]}} value: a copy with defaults filled in
 */
export function validateAgainstSchema(value, schema, path = '', root = schema) {
  if (schema.$ref) return validateAgainstSchema(value, resolveRef(schema.$ref, root), path, root);
  if (schema.anyOf) return validateAnyOf(value, schema.anyOf, path, root);
  /** @type {ConfigError[]} */
  const errors = [];
  /** @param {string} message */
  const fail = (message) => errors.push({ path: path || '(the study)', message });
  const label = path || t('study:schema.theStudy');
  /** @param {string} key @param {Record<string, unknown>} values */
  const say = (key, values) => fail(t(`study:schema.${key}`, { field: label, ...values }));

  if (schema.const !== undefined && value !== schema.const) {
    say('mustBe', { expected: describe(schema.const), got: describe(value) });
    return { value, errors };
  }
  if (schema.enum && !schema.enum.includes(value)) {
    say('oneOf', { choices: schema.enum.map(describe).join(', '), got: describe(value) });
    return { value, errors };
  }
  if (schema.type && !typeOk[schema.type](value)) {
    say('mustBe', { expected: expected(schema), got: describe(value) });
    return { value, errors };
  }
  if (typeof value === 'number' && ((schema.minimum !== undefined && value < schema.minimum)
    || (schema.maximum !== undefined && value > schema.maximum))) {
    say('mustBe', { expected: expected(schema), got: describe(value) });
  }
  if (typeof value === 'string') {
    if (schema.maxLength !== undefined && value.length > schema.maxLength) {
      say('maxLength', { max: schema.maxLength, got: value.length });
    }
    if (schema.pattern && !new RegExp(schema.pattern, 'u').test(value)) {
      say('pattern', { pattern: schema.pattern, got: describe(value) });
    }
  }
  if (Array.isArray(value)) {
    if (schema.minItems !== undefined && value.length < schema.minItems) {
      say(schema.minItems === 1 ? 'minItemsOne' : 'minItems', { min: schema.minItems });
    }
    if (schema.maxItems !== undefined && value.length > schema.maxItems) {
      say('maxItems', { max: schema.maxItems, got: value.length });
    }
    if (schema.uniqueItems && new Set(value.map((/** @type {unknown} */ v) => JSON.stringify(v))).size !== value.length) {
      say('uniqueItems', { got: describe(value) });
    }
    if (schema.items) {
      value = value.map((/** @type {unknown} */ item, /** @type {number} */ i) => {
        const r = validateAgainstSchema(item, schema.items, `${path}[${i}]`, root);
        errors.push(...r.errors);
        return r.value;
      });
    }
  }
  if (typeOk.object(value) && (schema.properties || schema.required)) {
    /** @type {Record<string, unknown>} */
    const out = {};
    for (const key of schema.required ?? []) {
      if (value[key] === undefined) errors.push({ path: join(path, key), message: t('study:schema.missing', { field: join(path, key) }) });
    }
    for (const [key, item] of Object.entries(value)) {
      const sub = schema.properties?.[key];
      if (!sub) {
        if (schema.additionalProperties === false) {
          const known = Object.keys(schema.properties ?? {}).filter((k) => !k.startsWith('$')).join(', ');
          errors.push({ path: join(path, key), message: t('study:schema.unknownField', { field: join(path, key), known }) });
        }
        continue;
      }
      const r = validateAgainstSchema(item, sub, join(path, key), root);
      errors.push(...r.errors);
      out[key] = r.value;
    }
    for (const [key, sub] of Object.entries(/** @type {Record<string, SchemaNode>} */ (schema.properties ?? {}))) {
      if (out[key] === undefined && sub.default !== undefined) {
        out[key] = validateAgainstSchema(structuredClone(sub.default), sub, join(path, key), root).value;
      }
    }
    value = out;
  }
  return { value, errors };
}

/** @param {string} ref @param {SchemaNode} root @returns {SchemaNode} */
function resolveRef(ref, root) {
  const match = /^#\/\$defs\/([\w-]+)$/.exec(ref);
  const target = match && root.$defs?.[match[1]];
  if (!target) throw new Error(`the schema refers to ${ref}, which it does not define`);
  return target;
}

// The branches differ in type (a text, or an object of texts per language): the value is checked against the
// branch of its type, so the message is that branch's; a value of no branch's type is told what it may be.
/**
 * @param {unknown} value
 * @param {SchemaNode[]} branches
 * @param {string} path
 * @param {SchemaNode} root
 * @returns {{value: any, errors: ConfigError[]}}
 */
function validateAnyOf(value, branches, path, root) {
  const branch = branches.find((b) => typeOk[b.type](value));
  if (branch) return validateAgainstSchema(value, branch, path, root);
  const label = path || t('study:schema.theStudy');
  const kinds = branches.map((b) => (b.type === 'object' && b.properties
    ? t('study:schema.textsPerLanguage', { languages: Object.keys(b.properties).map((k) => `"${k}"`).join(', ') })
    : expected(b)));
  return { value, errors: [{ path: path || '(the study)', message: t('study:schema.mustBe', { field: label, expected: kinds.join(t('study:schema.or')), got: describe(value) }) }] };
}

/** @param {string} path @param {string} key */
function join(path, key) {
  return path ? `${path}.${key}` : key;
}
