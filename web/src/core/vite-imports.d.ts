// What the app imports through Vite: the emscripten module factory (its functions are boundary.d.ts's
// CoreModule), asset URLs and style sheets.
declare module '@wasm/keypose_core.mjs' {
  const createCore: (options: { wasmBinary: ArrayBuffer }) => Promise<import('./boundary').CoreModule>;
  export default createCore;
}

declare module '*?url' {
  const url: string;
  export default url;
}

declare module '*.css';

// three.js ships JavaScript without declarations and @types/three is not a dependency: its classes are untyped
// (any) where the views use them. The views' own data around them is typed.
declare module 'three';
declare module 'three/addons/*';
declare module 'three/examples/*';
