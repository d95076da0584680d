// The part of three.js the viewer page (quadbake/viewer/) uses: the core classes, GLTFLoader
// and OrbitControls. `make viewer` bundles it with esbuild (bundle_three.mjs, which says why as
// an IIFE) into quadbake/viewer/three.min.js; a test checks the shipped bundle equals what this
// file and the pinned npm packages give.
export {
  AnimationMixer, Box3, CircleGeometry, Color, DirectionalLight, GridHelper, Group,
  HemisphereLight, LoopRepeat, Mesh, MeshBasicMaterial, MeshStandardMaterial,
  PerspectiveCamera, PlaneGeometry, Scene, Vector3, WebGLRenderer,
} from "three";
export { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
export { OrbitControls } from "three/addons/controls/OrbitControls.js";
