// The GUI of quadbake studio's panel (quadbake/studio/): lil-gui, as three's examples ship it
// (three/examples/jsm/libs/lil-gui.module.min.js, so pinned with three). `make viewer` bundles
// it with esbuild (bundle_three.mjs) into quadbake/viewer/lil-gui.min.js, an IIFE setting the
// global QUADBAKE_GUI; a test checks the shipped bundle equals what this file gives.
export { GUI } from "three/addons/libs/lil-gui.module.min.js";
