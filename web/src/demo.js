// The built-in demo: a dance synthesised by the core itself (performers, music, beat grid, ground truth).
import { bufferFromSamples } from './audio/decode-audio.js';
import { StateEvent } from './app-state.js';
import { takeFromCore } from './take-from-core.js';
import { errorMessage } from './ui/error-message.js';
import { message, messageText } from './ui/message-text.js';

/**
 * @param {{session: import('./session/analysis-session.js').AnalysisSession, player: import('./audio/player.js').Player,
 *   analyseMusic: (samples: Float32Array, sampleRate: number, name: import('./app-state.js').MessageContent) => Promise<void>}} context
 * @param {import('./core/boundary').SynthesizeDemoOptions} [options]
 */
export async function loadDemo({ session, player, analyseMusic }, options = {}) {
  const { state } = session;
  state.setBusy({ label: message('studio:demoBusy') });
  try {
    const demo = await session.synthesizeDemo(options);
    player.pause();
    const truth = JSON.parse(demo.truthJson);
    const takes = demo.performers.map((p, i) => {
      // The performers are named by our code, so in the page's language (and again after a switch).
      const nameMessage = message('studio:performerName', { number: i + 1 });
      return {
        ...takeFromCore(p, { source: 'demo' }),
        name: messageText(nameMessage),
        nameMessage,
        demoPerformer: i,  // its record in the demo's truth (the name follows the language)
        // What precision and recall are measured against (the synthesiser knows where every keypose is).
        referenceKeyposes: { times: truth.performers[i].keyposes.times_s, label: 'keyposes:accuracy.demoTruth' },
      };
    });
    state.setTakes(takes);
    player.setMusic(bufferFromSamples(demo.music.samples, demo.music.sampleRate));
    state.setMusic({
      name: 'Demo music (synthesised)', source: 'demo', samples: demo.music.samples,
      sampleRate: demo.music.sampleRate, durationS: demo.music.samples.length / demo.music.sampleRate,
    });
    // The demo's known beat grid stays with its ground truth; what is shown is what the tracker hears, as for
    // any music a user opens.
    state.demoTruth = { beats: demo.beats, ...truth };
    player.seek(0);
    await analyseMusic(demo.music.samples, demo.music.sampleRate, message('studio:theDemoMusic'));
  } catch (error) {
    state.report('error', message('studio:demoFailed', { error: errorMessage(error) }));
  } finally {
    state.setBusy(null);
  }
}

/**
 * After a language switch: the demo performers the user has not renamed take their names in the new language.
 * @param {import('./app-state.js').AppState} state
 */
export function translateDemoNames(state) {
  const named = state.takes.filter((take) => take.nameMessage);
  for (const take of named) take.name = messageText(take.nameMessage ?? take.name);
  if (named.length) state.emit(StateEvent.TAKE_NAMES);
}
