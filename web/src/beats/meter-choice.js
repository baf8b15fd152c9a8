// The meter that counts the beats: the core's estimate (boundary.d.ts Meter) with the user's choice applied.
// A chosen bar length takes the downbeat the core found best for that length; the shift moves count 1 by whole
// beats.

/**
 * @param {import('../core/boundary').Meter | null} estimated
 * @param {{beatsPerBar: 'auto' | number, shift: number}} choice
 * @returns {{beatsPerBar: number, downbeatPhase: number, confidence: number, chosen: boolean}}
 */
export function effectiveMeter(estimated, choice) {
  const chosen = choice.beatsPerBar !== 'auto';
  const beatsPerBar = chosen ? Number(choice.beatsPerBar) : estimated?.beatsPerBar ?? 4;
  const candidate = estimated?.candidates?.find((c) => c.beatsPerBar === beatsPerBar);
  const phase = chosen ? candidate?.downbeatPhase ?? 0 : estimated?.downbeatPhase ?? 0;
  const downbeatPhase = (((phase + choice.shift) % beatsPerBar) + beatsPerBar) % beatsPerBar;
  return { beatsPerBar, downbeatPhase, confidence: estimated?.confidence ?? 0, chosen: chosen || choice.shift !== 0 };
}
