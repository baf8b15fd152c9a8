// The built-in demo: a dance synthesised by the core itself (performers, music, beat grid, ground truth).
import { bufferFromSamples } from './audio/decode-audio.js';
import { CoreMessage } from './core/messages.js';
import { takeFromCore } from './take-from-core.js';

/**
 * @param {{state: import('./app-state.js').AppState, core: import('./core/core-client.js').CoreClient, player: any,
 *   analyseMusic: (samples: Float32Array, sampleRate: number, name: string) => Promise<void>}} context
 * @param {import('./core/boundary').SynthesizeDemoOptions} [options]
 */
export async function loadDemo({ state, core, player, analyseMusic }, options = {}) {
  state.setBusy({ label: 'Synthesising the demo dance…' });
  try {
    const demo = await core.call(CoreMessage.SYNTHESIZE_DEMO, { options });
    player.pause();
    const truth = JSON.parse(demo.truthJson);
    const takes = demo.performers.map((p, i) => ({
      ...takeFromCore(p, { source: 'demo', fallbackName: `Performer ${i + 1}` }),
      // What precision and recall are measured against (the synthesiser knows where every keypose is).
      referenceKeyposes: { times: truth.performers[i].keyposes.times_s, label: 'demo\'s ground truth' },
    }));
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
    await analyseMusic(demo.music.samples, demo.music.sampleRate, 'the demo music');
  } catch (error) {
    state.report('error', `The demo could not be made: ${error.message}`);
  } finally {
    state.setBusy(null);
  }
}
