// A take's name told apart from the names already in use: two files both called skeletons.json open as
// "skeletons" and "skeletons (2)", as file managers name copies; the user can still rename either.

/**
 * @param {string} name
 * @param {Iterable<string>} taken the names in use
 */
export function distinctName(name, taken) {
  const used = new Set(taken);
  if (!used.has(name)) return name;
  for (let n = 2; ; ++n) if (!used.has(`${name} (${n})`)) return `${name} (${n})`;
}
