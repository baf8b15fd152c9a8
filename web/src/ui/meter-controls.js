// The meter beside the beat tools: how many beats a bar has (auto: what the core found, or 2/4, 3/4, 4/4) and
// count 1 moved one beat earlier or later; a line says what counts the beats now. Kept per piece of music by
// the BeatCounter.
import { StateEvent } from '../app-state.js';
import { localize, onLanguageChanged, t } from '../i18n/i18n.js';

/** @param {HTMLElement} element @param {import('../app-state.js').AppState} state @param {{counter: import('../beats/beat-counter.js').BeatCounter}} deps */
export function mountMeterControls(element, state, { counter }) {
  const label = document.createElement('label');
  label.className = 'inline';
  const name = document.createElement('span');
  localize(name, { text: 'counts:meterLabel' });
  const select = document.createElement('select');
  select.id = 'meter-select';
  localize(select, { title: 'counts:meterTitle' });
  label.append(name, ' ', select);

  const shift = (/** @type {string} */ id, /** @type {string} */ text, /** @type {string} */ title, /** @type {number} */ by) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.id = id;
    localize(b, { text, title, ariaLabel: title });
    b.addEventListener('click', () => counter.choose({ shift: counter.choice().shift + by }));
    return b;
  };
  const earlier = shift('downbeat-earlier', 'counts:downbeatEarlier', 'counts:downbeatEarlierTitle', -1);
  const later = shift('downbeat-later', 'counts:downbeatLater', 'counts:downbeatLaterTitle', 1);

  const info = document.createElement('p');
  info.id = 'meter-info';
  info.className = 'muted hint';

  select.addEventListener('change', () => counter.choose({ beatsPerBar: select.value === 'auto' ? 'auto' : Number(select.value) }));

  const meterName = (/** @type {number} */ beatsPerBar) => t('counts:meterOption', { beats: beatsPerBar });
  const show = () => {
    const counted = state.counts;
    const estimated = state.meterFor(state.selectedTake);
    const auto = estimated ? t('counts:meterAuto', { meter: meterName(estimated.beatsPerBar) }) : t('counts:meterAutoUnknown');
    select.replaceChildren(new Option(auto, 'auto'), ...[2, 3, 4].map((m) => new Option(meterName(m), String(m))));
    select.value = String(counter.choice().beatsPerBar);
    for (const control of [select, earlier, later]) control.disabled = !counted;
    if (!counted) {
      info.textContent = t('counts:noBeats');
      delete element.dataset.beatsPerBar;
      return;
    }
    const { meter } = counted;
    element.dataset.beatsPerBar = String(meter.beatsPerBar);
    element.dataset.downbeatPhase = String(meter.downbeatPhase);
    const values = { meter: meterName(meter.beatsPerBar), beat: meter.downbeatPhase + 1 };
    info.textContent = meter.chosen
      ? t('counts:meterInfoChosen', values)
      : t('counts:meterInfo', { ...values, confidence: t('counts:confidence', { percent: Math.round((meter.confidence ?? 0) * 100) }) });
  };
  state.on(StateEvent.COUNTS, show);
  onLanguageChanged(show);
  show();

  const row = document.createElement('div');
  row.className = 'button-row';
  row.append(earlier, later);
  element.replaceChildren(label, row, info);
}
