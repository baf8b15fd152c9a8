// FBX and glTF/GLB through three.js's own loaders: the skeleton's world joint positions per frame of one
// animation, as the core's generic joint JSON ({"format": "keypose-joints", names, parents, frames}), so the
// same humanoid mapper as for BVH recognises the rig. Parsing runs on the page: the loaders build textures
// and images, which a worker has no DOM for.
import { AnimationMixer, Vector3 } from 'three';
import { FBXLoader } from 'three/examples/jsm/loaders/FBXLoader.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { t } from '../i18n/i18n.js';
import { LocalizedError } from '../ui/error-message.js';

export const SKINNED = /\.(fbx|glb|gltf)$/i;
const DEFAULT_FPS = 30;

/**
 * What is read of three.js's objects here (three.js is untyped in this project: core/vite-imports.d.ts).
 * @typedef {{name: string, duration: number, tracks: {times: ArrayLike<number>}[]}} Clip
 * @typedef {{isBone?: boolean, name: string, parent: unknown, getWorldPosition: (v: {x: number, y: number, z: number}) => void}} SceneObject
 * @typedef {{traverse: (visit: (o: SceneObject) => void) => void, updateMatrixWorld: (force: boolean) => void}} SceneRoot
 */

/**
 * @param {Uint8Array} bytes
 * @param {string} fileName
 * @returns {Promise<{root: SceneRoot, animations: Clip[]}>}
 */
async function parseScene(bytes, fileName) {
  if (/\.fbx$/i.test(fileName)) {
    const group = new FBXLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '');
    return { root: group, animations: group.animations ?? [] };
  }
  /** @type {{scene: SceneRoot, animations?: Clip[]}} */
  const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(bytes.buffer, '', resolve, reject));
  return { root: gltf.scene, animations: gltf.animations ?? [] };
}

/**
 * The clip's own key rate: the most common step between its keyframe times.
 * @param {Clip} clip
 */
function clipFps(clip) {
  /** @type {number[]} */
  const steps = [];
  for (const track of clip.tracks.slice(0, 8)) for (let i = 1; i < Math.min(track.times.length, 50); i++) steps.push(track.times[i] - track.times[i - 1]);
  steps.sort((a, b) => a - b);
  const step = steps[Math.floor(steps.length / 2)];
  return step > 0 ? Math.min(240, Math.max(10, Math.round(1 / step))) : DEFAULT_FPS;
}

/** @param {SceneRoot} root */
function bonesOf(root) {
  /** @type {SceneObject[]} */
  const bones = [];
  root.traverse((o) => { if (o.isBone) bones.push(o); });
  return bones;
}

/**
 * Reads an FBX/GLB/glTF file's animation as joint JSON text for the core.
 * chooseAnimation(names, defaultIndex) → index (or null to cancel), asked only when there are several.
 * Returns {json, clipName, clipNames, fps} or throws with a message that says what is missing.
 * @param {Uint8Array} bytes
 * @param {string} fileName
 * @param {{chooseAnimation?: (names: string[], defaultIndex: number) => Promise<number | null>}} [options]
 */
export async function readSkinnedAnimation(bytes, fileName, { chooseAnimation } = {}) {
  let scene;
  try {
    scene = await parseScene(bytes, fileName);
  } catch (error) {
    throw new LocalizedError('studio:skinned.notReadable', { format: (fileName.split('.').pop() ?? '').toUpperCase(), detail: String(error instanceof Error ? error.message : error) }, { cause: error });
  }
  const bones = bonesOf(scene.root);
  if (bones.length < 8) throw new LocalizedError('studio:skinned.noSkeleton', { count: bones.length });
  const clips = scene.animations.filter((c) => c.duration > 0);
  if (!clips.length) throw new LocalizedError('studio:skinned.noAnimation');
  let index = clips.reduce((best, c, i) => (c.duration > clips[best].duration ? i : best), 0);
  if (clips.length > 1 && chooseAnimation) {
    const chosen = await chooseAnimation(clips.map((c) => t('studio:skinned.clip', { name: c.name || t('studio:skinned.unnamedClip'), seconds: c.duration.toFixed(1) })), index);
    if (chosen === null || chosen === undefined) throw new LocalizedError('studio:skinned.noneChosen');
    index = chosen;
  }
  const clip = clips[index];
  const fps = clipFps(clip);
  const mixer = new AnimationMixer(scene.root);
  mixer.clipAction(clip).play();
  const frameCount = Math.max(2, Math.floor(clip.duration * fps) + 1);
  const position = new Vector3();
  /** @type {number[][]} */
  const frames = [];
  for (let f = 0; f < frameCount; f++) {
    mixer.setTime(Math.min(f / fps, clip.duration));
    scene.root.updateMatrixWorld(true);
    const frame = new Array(bones.length * 3);
    bones.forEach((bone, j) => {
      bone.getWorldPosition(position);
      frame[3 * j] = +position.x.toFixed(5);
      frame[3 * j + 1] = +position.y.toFixed(5);
      frame[3 * j + 2] = +position.z.toFixed(5);
    });
    frames.push(frame);
  }
  /** @type {Map<unknown, number>} a bone's index, looked up by its parent object */
  const index0 = new Map(bones.map((b, i) => [b, i]));
  const json = JSON.stringify({
    format: 'keypose-joints', fps, unit: 'm', up: 'y',
    subject: fileName.replace(/\.[^.]+$/, ''),
    names: bones.map((b, i) => b.name || `joint ${i}`),
    parents: bones.map((b) => index0.get(b.parent) ?? -1),
    frames,
  });
  return { json, clipName: clip.name, clipNames: clips.map((c) => c.name), fps };
}
