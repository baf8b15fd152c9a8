// Which shard a file belongs to, by the rule `keypose index build --shard I/N` uses (wasm/cli/cmd_index.cpp):
// FNV-1a 64-bit of the file's path relative to the input folder ('/' separators, UTF-8 bytes), modulo N. Every
// machine that sees the same folder agrees on the split without talking to the others; Slurm's array variables
// give I and N when --shard is not given, the array's first index counting as shard 0.

const OFFSET = 0xcbf29ce484222325n;
const PRIME = 0x100000001b3n;
const MASK = (1n << 64n) - 1n;

/** FNV-1a, 64 bit, of the UTF-8 bytes of `text`. */
export function fnv1a64(text) {
  let hash = OFFSET;
  for (const byte of new TextEncoder().encode(text)) hash = ((hash ^ BigInt(byte)) * PRIME) & MASK;
  return hash;
}

/** True when the file with this relative path (the shard key) is in shard `index` of `count`. */
export const inShard = (key, { index, count }) => fnv1a64(key) % BigInt(count) === BigInt(index);

/** "I/N" → {index, count}, or null when it is not 0 ≤ I < N. */
export function parseShard(text) {
  const match = /^(\d+)\/(\d+)$/.exec(String(text ?? ''));
  if (!match) return null;
  const [index, count] = [Number(match[1]), Number(match[2])];
  return count >= 1 && index < count ? { index, count } : null;
}

/** The shard of a Slurm job array's task ("I/N" text, or null outside an array). */
export function slurmShard(env = process.env) {
  const { SLURM_ARRAY_TASK_ID: id, SLURM_ARRAY_TASK_COUNT: count, SLURM_ARRAY_TASK_MIN: min = '0' } = env;
  if (id === undefined || count === undefined) return null;
  return `${Number(id) - Number(min)}/${count}`;
}
