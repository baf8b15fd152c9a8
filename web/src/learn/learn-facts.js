// The numbers the Learn path cites, read from what the app already has: the state (beats, keyposes with the
// beat each was matched to) and the views' snapshots (eigen motion, style). Nothing is analysed here; the
// only arithmetic is the gap between a keypose's time and its beat's time, both as the core returned them.

/** @typedef {import('../app-state.js').AppState} AppState */

/**
 * The selected take's beat grid: how many beats, the tempo, and the first beat after `time` (seconds).
 * @param {AppState} state
 */
export function beatFacts(state) {
  const beats = state.beats;
  if (!beats || beats.times.length === 0) return null;
  const next = Array.from(beats.times).find((t) => t > state.time + 1e-3) ?? null;
  // Where the beats came from: a take without music has beats found in its own motion (or tapped).
  const fromMotion = Boolean(state.selectedTake?.withoutMusic);
  return { count: beats.times.length, bpm: beats.tempoBpm, next, fromMotion };
}

/**
 * The selected take's keyposes with, for each, the gap to the beat the core matched it to; `current` is the
 * index of the last keypose at or before the playhead (-1 before the first).
 * @param {AppState} state
 */
export function keyposeFacts(state) {
  const analysis = state.selectedKeyposes;
  const beats = state.beats;
  if (!analysis || analysis.keyposes.length === 0) return null;
  const keyposes = analysis.keyposes.map((k) => {
    const time = k.frame / analysis.energy.fps;
    const beatTime = beats?.times[k.beat];
    return { time, beat: k.beat, beatGap: beatTime === undefined ? null : Math.abs(time - beatTime) };
  });
  const gaps = keyposes.flatMap((k) => (k.beatGap === null ? [] : [k.beatGap]));
  const meanGap = gaps.length ? gaps.reduce((a, b) => a + b, 0) / gaps.length : null;
  const current = keyposes.findLastIndex((k) => k.time <= state.time + 1e-3);
  return { keyposes, count: keyposes.length, meanGap, current };
}

/**
 * The eigen motion view as shown: its state ('computing', 'ready', 'error', 'empty'), the dimension count
 * on its slider, and for that count the share of variance kept and the hands-and-feet error (metres, summed
 * over the cycle) of the keypose-based and of the uniform-based rebuild.
 * @param {{snapshot: () => ReturnType<ReturnType<typeof import('../lowdim/lowdim-view.js').mountLowDimView>['snapshot']>}} lowdim
 * @param {HTMLElement} container the view's element
 * @param {HTMLInputElement} slider its dimensions slider
 */
export function eigenFacts(lowdim, container, slider) {
  const view = container.dataset.state ?? 'empty';
  const snap = view === 'ready' ? lowdim.snapshot() : null;
  if (!snap) return { view };
  const focus = Math.min(snap.dims.length - 1, Math.max(0, Number(slider.value) - 1));
  const dims = snap.dims[focus];
  return {
    view, dims,
    kept: snap.variance.keypose[dims - 1] ?? null,
    error: snap.endEffectorError.keypose[focus] / 1000,
    uniformError: snap.endEffectorError.uniform[focus] / 1000,
    // a dance that does not repeat: the core's excerpt of its first keyposes stands for it
    excerptKeyposes: snap.cycle.source === 'excerpt' ? snap.keyposes : 0,
  };
}

/**
 * The style view as shown: how many performers are loaded, its state, and how often it named the right person.
 * @param {AppState} state
 * @param {{snapshot: () => ReturnType<ReturnType<typeof import('../style/style-view.js').mountStyleView>['snapshot']>}} style
 * @param {HTMLElement} container the view's element
 */
export function styleFacts(state, style, container) {
  const view = container.dataset.state ?? 'idle';
  const snap = view === 'ready' ? style.snapshot() : null;
  const person = snap?.accuracy.person ?? null;
  return {
    performers: state.takes.length, view,
    probes: snap?.probes ?? null,
    right: person === null || !snap ? null : Math.round(person * snap.probes),
    share: person,
  };
}
