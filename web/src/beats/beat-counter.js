// Keeps the dancers' counts of the shown beat grid current: whenever the grid, the selected take or the meter
// choice changes, the core counts the beats (countBeats) with the effective meter, and the state gets
// {beats, meter, bars, counts}. The user's meter choice is kept per piece of music (or per take without music).
import { StateEvent } from '../app-state.js';
import { t } from '../i18n/i18n.js';
import { errorMessage } from '../ui/error-message.js';
import { message } from '../ui/message-text.js';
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
    state.on(StateEvent.COMPARE, () => this.updateCompared());
  }

  /** Where the choice is kept: the music's key, or the take's own for a take without music. */
  key(take = this.state.selectedTake) {
    if (take?.withoutMusic) return `take|${take.fileName ?? take.name}|${take.frameCount}`;
    return this.musicKey;
  }

  choice(take = this.state.selectedTake) {
    const key = this.key(take);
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
    await this.count(this.state.selectedTake, this.state.beats, { compared: false });
    await this.updateCompared();
  }

  /** The compared take's own grid is counted too when it is not the selected take's (e.g. beats from its motion). */
  async updateCompared() {
    const { state } = this;
    const take = state.takes.find((t) => t.id === state.compareTakeId && t.id !== state.selectedTakeId);
    const beats = take ? state.beatsFor(take) : null;
    if (!beats || beats === state.beats) {
      if (state.compareCounts) state.setCounts(null, { compared: true });
      return;
    }
    if (state.compareCounts?.beats === beats) return;
    await this.count(take, beats, { compared: true });
  }

  /**
   * Counts one grid with its take's meter and puts it in the state (as the compared take's when `compared`).
   * @param {import('../app-state.js').Take | null | undefined} take
   * @param {import('../core/boundary').BeatGrid | null} beats
   * @param {{compared: boolean}} options
   */
  async count(take, beats, { compared }) {
    const { state } = this;
    const current = () => (compared ? state.beatsFor(state.takes.find((t) => t.id === state.compareTakeId)) : state.beats);
    if (!beats || beats.times.length === 0) {
      state.setCounts(null, { compared });
      return;
    }
    const choice = this.choice(take);
    const meter = { ...effectiveMeter(state.meterFor(take), choice), estimated: state.meterFor(take) };
    try {
      const { bars, counts } = await this.session.countBeats(beats.times.length, meter);
      if (current() !== beats) return;  // the grid changed meanwhile; its own update follows
      state.setCounts({ beats, meter, choice, bars, counts }, { compared });
    } catch (error) {
      state.report('error', message('counts:countFailed', { message: errorMessage(error) }));
    }
  }
}
