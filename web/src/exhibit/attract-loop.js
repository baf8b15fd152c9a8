// The attract loop: while nobody touches the exhibit, the dance plays from the start, round and round (one
// performer after another), and each keypose is announced as the playhead passes it (the strip and the stage
// caption light up). A tap on its layer ends it; the tap only wakes the exhibit, it presses nothing under it.
import { StateEvent } from '../app-state.js';
import { localize, t, onLanguageChanged } from '../i18n/i18n.js';

// How long a keypose stays announced after the playhead passed it.
const HIGHLIGHT_S = 0.6;

/** The click a touch sends after the layer is gone would land on what lies under it: the waking tap presses nothing. */
function swallowNextClick() {
  /** @param {Event} e */
  const swallow = (e) => {
    e.preventDefault();
    e.stopPropagation();
    done();
  };
  const done = () => {
    clearTimeout(timer);
    window.removeEventListener('click', swallow, true);
  };
  const timer = setTimeout(done, 700);
  window.addEventListener('click', swallow, true);
}

export class AttractLoop {
  /**
   * @param {HTMLElement} parent where its layer goes (the body)
   * @param {{state: import('../app-state.js').AppState, player: import('../audio/player.js').Player, onWake: () => void}} context onWake: called after a tap ended the loop
   */
  constructor(parent, { state, player, onWake }) {
    this.state = state;
    this.player = player;
    this.onWake = onWake;
    this.running = false;
    this.layer = document.createElement('div');
    this.layer.className = 'exhibit-attract';
    this.layer.hidden = true;
    const card = document.createElement('div');
    card.className = 'exhibit-attract-card';
    const title = localize(document.createElement('p'), { text: 'exhibit:attract.touch' });
    title.className = 'exhibit-attract-title';
    this.caption = document.createElement('p');
    this.caption.className = 'exhibit-attract-keypose';
    card.append(title, this.caption);
    this.layer.append(card);
    parent.append(this.layer);
    this.layer.addEventListener('pointerdown', (e) => {
      e.preventDefault();
      swallowNextClick();
      this.stop();
      this.onWake();
    });

    state.on(StateEvent.TIME, () => this.announce());
    onLanguageChanged(() => this.announce());
    // The end of the dance (the player pauses there) or takes arriving: go round again.
    state.on(StateEvent.PLAYING, () => this.keepPlaying());
    state.on(StateEvent.TAKES, () => this.keepPlaying());
  }

  start() {
    this.running = true;
    document.body.dataset.attract = 'on';
    this.layer.hidden = false;
    this.player.seek(0);
    this.keepPlaying();
  }

  stop() {
    this.running = false;
    document.body.dataset.attract = 'off';
    this.layer.hidden = true;
    if (this.state.playing) this.player.pause();
  }

  keepPlaying() {
    if (!this.running || this.state.playing || !(this.state.duration > 0)) return;
    if (this.state.time >= this.state.duration - 1e-3) {
      const takes = this.state.takes;
      // No selected take: indexOf gives -1, so the first take.
      const selected = /** @type {import('../app-state.js').Take} */ (this.state.selectedTake);
      const next = takes[(takes.indexOf(selected) + 1) % takes.length];
      if (next) this.state.select(next.id);
      this.player.seek(0);
    }
    setTimeout(() => { if (this.running && !this.state.playing) this.player.play(); }, 0);
  }

  /** The keypose the playhead passed last, while it is fresh ("Keypose 3 of 8"), else nothing. */
  announce() {
    const analysis = this.state.selectedKeyposes;
    if (!this.running || !analysis) {
      this.caption.textContent = '';
      delete document.body.dataset.attractKeypose;
      return;
    }
    const times = analysis.keyposes.map((k) => k.frame / analysis.energy.fps);
    const i = times.findLastIndex((s) => s <= this.state.time + 1e-3);
    const fresh = i >= 0 && this.state.time - times[i] <= HIGHLIGHT_S;
    this.caption.textContent = fresh ? t('exhibit:attract.keypose', { number: i + 1, total: times.length }) : '';
    if (fresh) document.body.dataset.attractKeypose = String(i + 1);
    else delete document.body.dataset.attractKeypose;
  }
}
