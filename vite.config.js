// Vite builds web/ into dist/ (bundles three.js, hashes files, copies the wasm) and previews it with the CSP.
// Three pages: the studio (index.html), the perception study (study.html), which participants see alone, and the
// batch pose page (pose-take.html) that scripts/estimate-videos.mjs drives.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { contentSecurityPolicy as studyContentSecurityPolicy } from './web/src/study/study-csp.js';
import { POSE_MODELS, poseLandmarkerTask } from './scripts/pose-landmarker-task.mjs';

const here = (p) => fileURLToPath(new URL(p, import.meta.url));

// No inline script, no eval, nothing from another origin (web/src/study/study-csp.js, which also builds an exported
// study folder's policy from its collection target).
export const contentSecurityPolicy = studyContentSecurityPolicy();

// The study's service worker must keep its name (its URL is its identity) and know the hashed files it
// caches for offline use: it is emitted unhashed with the bundle's file list written into it, and the same list
// goes to study-app-files.json for the designer's folder export.
function studyServiceWorker() {
  return {
    name: 'study-service-worker',
    apply: 'build',
    generateBundle(_options, bundle) {
      // The batch pose page (pose-take.html) is the command line's, not the participant's.
      const files = Object.keys(bundle).filter((name) => !name.endsWith('.map') && name !== 'pose-take.html').sort();
      const source = readFileSync(here('web/study-sw.js'), 'utf8')
        .replace('self.__STUDY_PRECACHE__', JSON.stringify(['./study.html', ...files.filter((f) => f !== 'study.html')]))
        .replace('self.__STUDY_OPTIONAL__', JSON.stringify(['./index.html']))
        .replace('self.__STUDY_BUILD__', JSON.stringify(String(Date.now())));
      this.emitFile({ type: 'asset', fileName: 'study-sw.js', source });
      // What an exported study folder copies of the app (study-folder.js): everything but the studio's page.
      const appFiles = ['study.html', 'study-sw.js', ...files.filter((f) => f !== 'study.html' && f !== 'index.html')];
      this.emitFile({ type: 'asset', fileName: 'study-app-files.json', source: `${JSON.stringify(appFiles)}\n` });
    },
  };
}

// jsPsych's stylesheet embeds its Open Sans as data: fonts, which this CSP refuses (no font-src: default-src
// 'self'); the study page uses the system font, so those @font-face rules are left out of the bundle.
function jsPsychWithoutDataFonts() {
  return {
    name: 'jspsych-without-data-fonts',
    transform(code, id) {
      if (!/[\\/]jspsych[\\/]css[\\/]jspsych\.css$/.test(id.split('?')[0])) return null;
      return { code: code.replace(/@font-face\s*{[^}]*}/g, ''), map: null };
    },
  };
}

// MediaPipe Pose (issue 18) loads its script, wasm, graph and model by file name at run time (locateFile): they
// are copied unhashed from the package into dist/mediapipe/pose/, so nothing is fetched from outside the origin.
// Emitted after the study's service worker has taken its file list, so the study does not precache 40 MB of model.
export const MEDIAPIPE_POSE_FILES = ['pose.js', 'pose_solution_packed_assets_loader.js', 'pose_solution_packed_assets.data',
  'pose_solution_simd_wasm_bin.js', 'pose_solution_simd_wasm_bin.wasm', 'pose_solution_simd_wasm_bin.data',
  'pose_solution_wasm_bin.js', 'pose_solution_wasm_bin.wasm', 'pose_web.binarypb', 'pose_landmark_lite.tflite',
  'pose_landmark_full.tflite'];
function mediapipePoseAssets() {
  return {
    name: 'mediapipe-pose-assets',
    apply: 'build',
    generateBundle() {
      for (const name of MEDIAPIPE_POSE_FILES) {
        this.emitFile({ type: 'asset', fileName: `mediapipe/pose/${name}`, source: readFileSync(here(`node_modules/@mediapipe/pose/${name}`)) });
      }
    },
  };
}

// MediaPipe's PoseLandmarker (@mediapipe/tasks-vision, the CPU path: XNNPACK in wasm SIMD) loads its wasm by file
// name and its model as a .task bundle: the wasm is copied from the package and the bundles are made here from
// @mediapipe/pose's own BlazePose models (scripts/pose-landmarker-task.mjs), into dist/mediapipe/tasks/.
export const MEDIAPIPE_TASKS_FILES = ['vision_wasm_internal.js', 'vision_wasm_internal.wasm'];
function mediapipeTasksAssets() {
  return {
    name: 'mediapipe-tasks-assets',
    apply: 'build',
    generateBundle() {
      for (const name of MEDIAPIPE_TASKS_FILES) {
        this.emitFile({ type: 'asset', fileName: `mediapipe/tasks/${name}`, source: readFileSync(here(`node_modules/@mediapipe/tasks-vision/wasm/${name}`)) });
      }
      for (const model of POSE_MODELS) {
        this.emitFile({ type: 'asset', fileName: `mediapipe/tasks/pose_landmarker_${model}.task`, source: poseLandmarkerTask(here('node_modules/@mediapipe/pose'), model) });
      }
    },
  };
}

export default defineConfig({
  root: here('web'),
  base: './',
  publicDir: false,
  resolve: {
    alias: {
      '@wasm': here('build/wasm'),
      '@shared': here('shared'),
    },
  },
  plugins: [jsPsychWithoutDataFonts(), studyServiceWorker(), mediapipePoseAssets(), mediapipeTasksAssets()],
  build: {
    outDir: here('dist'),
    emptyOutDir: true,
    target: 'es2022',
    assetsInlineLimit: 0,
    chunkSizeWarningLimit: 1200,
    rollupOptions: {
      input: { index: here('web/index.html'), study: here('web/study.html'), poseTake: here('web/pose-take.html') },
    },
  },
  worker: { format: 'es' },
  preview: {
    host: '127.0.0.1',
    port: 8080,
    strictPort: true,
    headers: { 'Content-Security-Policy': contentSecurityPolicy },
  },
  server: { fs: { allow: [here('.')] } },
});
