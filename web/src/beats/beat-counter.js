// Keeps the dancers' counts of the shown beat grid current: whenever the grid, the selected take or the meter
// choice changes, the core counts the beats (countBeats) with the effective meter, and the state gets
// {beats, meter, bars, counts}. The user's meter choice is kept per piece of music (or per take without music).
import { StateEvent } from '../app-state.js';
import { t } from '../i18n/i18n.js';
import { musicKey } from './beat-edits-store.js';
import { effectiveMeter } from './meter-choice.js';
import { AUTO_METER, loadMeterChoice, saveMeterChoice } from './meter-choice-store.js';

export class BeatCounter {
  /** @param {import('../session/analysis-session.js').AnalysisSession} session */
  constructor(session) {
    const state = session.state;
    this.state = state;
    this.session = session;
    this.musicKey = null;
    this.choices = new Map();  // key → choice, as stored (or as chosen, when the browser refused to store it)
    state.on(StateEvent.MUSIC, () => { this.musicKey = state.music ? musicKey(state.music) : null; });
    state.on(StateEvent.BEATS, () => this.update());
    state.on(StateEvent.SELECTION, () => this.update());
  }

  /** Where the choice is kept: the music's key, or the take's own for a take without music. */
  key() {
    const take = this.state.selectedTake;
    if (take?.withoutMusic) return `take|${take.fileName ?? take.name}|${take.frameCount}`;
    return this.musicKey;
  }

  choice() {
    const key = this.key();
    if (!key) return AUTO_METER;
    if (!this.choices.has(key)) this.choices.set(key, loadMeterChoice(key));
    return this.choices.get(key);
  }

  /**
   * The user chose a bar length ('auto', 2, 3, 4) and/or moved count 1 (shift in beats).
   * @param {Partial<import('./meter-choice-store.js').MeterChoice>} changes
   */
  choose(changes) {
    const next = { ...this.choice(), ...changes };
    if ('beatsPerBar' in changes && !('shift' in changes)) next.shift = 0;
    const key = this.key();
    if (!key) return this.update();
    this.choices.set(key, next);
    if (!saveMeterChoice(key, next)) {
      this.state.report('warning', t('counts:meterNotStored'));
    }
    return this.update();
  }

  async update() {
    const { state } = this;
    const beats = state.beats;
    if (!beats || beats.times.length === 0) {
      state.setCounts(null);
      return;
    }
    const choice = this.choice();
    const meter = { ...effectiveMeter(state.meterFor(state.selectedTake), choice), estimated: state.meterFor(state.selectedTake) };
    try {
      const { bars, counts } = await this.session.countBeats(beats.times.length, meter);
      if (state.beats !== beats) return;  // the grid changed meanwhile; its own update follows
      state.setCounts({ beats, meter, choice, bars, counts });
    } catch (error) {
      state.report('error', t('counts:countFailed', { message: error instanceof Error ? error.message : String(error) }));
    }
  }
}
