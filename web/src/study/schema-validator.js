// Checks a value against the subset of JSON Schema that shared/study-schema.json uses (type, const, enum,
// minimum/maximum, pattern, maxLength, items/minItems/maxItems/uniqueItems, properties/required/additionalProperties,
// default, $ref to its own $defs, anyOf of branches of different types) and fills in the defaults. Every error names the field and says what is wrong and what was found.

const describe = (value) => {
  if (value === undefined) return 'nothing';
  const text = JSON.stringify(value);
  return text.length > 60 ? `${text.slice(0, 57)}...` : text;
};

const typeOk = {
  object: (v) => v !== null && typeof v === 'object' && !Array.isArray(v),
  array: Array.isArray,
  string: (v) => typeof v === 'string',
  integer: Number.isInteger,
  number: (v) => typeof v === 'number' && Number.isFinite(v),
  boolean: (v) => typeof v === 'boolean',
};

const typeName = { object: 'an object', array: 'a list', string: 'text', integer: 'a whole number', number: 'a number', boolean: 'true or false' };

function range(schema) {
  const hasMin = schema.minimum !== undefined;
  const hasMax = schema.maximum !== undefined;
  if (hasMin && hasMax) return ` from ${schema.minimum} to ${schema.maximum}`;
  if (hasMin) return ` of at least ${schema.minimum}`;
  if (hasMax) return ` of at most ${schema.maximum}`;
  return '';
}

/**
 * @returns {{value: any, errors: {path: string, message: string}[]}} value: a copy with defaults filled in
 */
export function validateAgainstSchema(value, schema, path = '', root = schema) {
  if (schema.$ref) return validateAgainstSchema(value, resolveRef(schema.$ref, root), path, root);
  if (schema.anyOf) return validateAnyOf(value, schema.anyOf, path, root);
  const errors = [];
  const fail = (message) => errors.push({ path: path || '(the study)', message });
  const label = path || 'the study';

  if (schema.const !== undefined && value !== schema.const) {
    fail(`${label} must be ${describe(schema.const)}, got ${describe(value)}`);
    return { value, errors };
  }
  if (schema.enum && !schema.enum.includes(value)) {
    fail(`${label} must be one of ${schema.enum.map(describe).join(', ')}, got ${describe(value)}`);
    return { value, errors };
  }
  if (schema.type && !typeOk[schema.type](value)) {
    fail(`${label} must be ${typeName[schema.type]}${schema.type === 'integer' ? range(schema) : ''}, got ${describe(value)}`);
    return { value, errors };
  }
  if (typeof value === 'number' && ((schema.minimum !== undefined && value < schema.minimum)
    || (schema.maximum !== undefined && value > schema.maximum))) {
    fail(`${label} must be a ${schema.type === 'integer' ? 'whole number' : 'number'}${range(schema)}, got ${describe(value)}`);
  }
  if (typeof value === 'string') {
    if (schema.maxLength !== undefined && value.length > schema.maxLength) {
      fail(`${label} must be at most ${schema.maxLength} characters long, got ${value.length}`);
    }
    if (schema.pattern && !new RegExp(schema.pattern, 'u').test(value)) {
      fail(`${label} does not have the expected form (${schema.pattern}): ${describe(value)}`);
    }
  }
  if (Array.isArray(value)) {
    if (schema.minItems !== undefined && value.length < schema.minItems) {
      fail(`${label} must have at least ${schema.minItems} entr${schema.minItems === 1 ? 'y' : 'ies'}`);
    }
    if (schema.maxItems !== undefined && value.length > schema.maxItems) {
      fail(`${label} must have at most ${schema.maxItems} entries, got ${value.length}`);
    }
    if (schema.uniqueItems && new Set(value.map((v) => JSON.stringify(v))).size !== value.length) {
      fail(`${label} lists the same entry twice: ${describe(value)}`);
    }
    if (schema.items) {
      value = value.map((item, i) => {
        const r = validateAgainstSchema(item, schema.items, `${path}[${i}]`, root);
        errors.push(...r.errors);
        return r.value;
      });
    }
  }
  if (typeOk.object(value) && (schema.properties || schema.required)) {
    const out = {};
    for (const key of schema.required ?? []) {
      if (value[key] === undefined) errors.push({ path: join(path, key), message: `${join(path, key)} is missing` });
    }
    for (const [key, item] of Object.entries(value)) {
      const sub = schema.properties?.[key];
      if (!sub) {
        if (schema.additionalProperties === false) {
          const known = Object.keys(schema.properties ?? {}).filter((k) => !k.startsWith('$')).join(', ');
          errors.push({ path: join(path, key), message: `${join(path, key)} is not a known field (known: ${known})` });
        }
        continue;
      }
      const r = validateAgainstSchema(item, sub, join(path, key), root);
      errors.push(...r.errors);
      out[key] = r.value;
    }
    for (const [key, sub] of Object.entries(schema.properties ?? {})) {
      if (out[key] === undefined && sub.default !== undefined) {
        out[key] = validateAgainstSchema(structuredClone(sub.default), sub, join(path, key), root).value;
      }
    }
    value = out;
  }
  return { value, errors };
}

function resolveRef(ref, root) {
  const match = /^#\/\$defs\/([\w-]+)$/.exec(ref);
  const target = match && root.$defs?.[match[1]];
  if (!target) throw new Error(`the schema refers to ${ref}, which it does not define`);
  return target;
}

// The branches differ in type (a text, or an object of texts per language): the value is checked against the
// branch of its type, so the message is that branch's; a value of no branch's type is told what it may be.
function validateAnyOf(value, branches, path, root) {
  const branch = branches.find((b) => typeOk[b.type](value));
  if (branch) return validateAgainstSchema(value, branch, path, root);
  const label = path || 'the study';
  const kinds = branches.map((b) => (b.type === 'object' && b.properties
    ? `an object with one text per language (${Object.keys(b.properties).map((k) => `"${k}"`).join(', ')})`
    : typeName[b.type]));
  return { value, errors: [{ path: path || '(the study)', message: `${label} must be ${kinds.join(' or ')}, got ${describe(value)}` }] };
}

function join(path, key) {
  return path ? `${path}.${key}` : key;
}
