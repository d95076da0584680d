// three.js as a consumer, in Node: loads each glTF file with three's GLTFLoader (parsing the
// file's bytes: no DOM, no textures), plays each animation with an AnimationMixer and prints
// the world position of every node that has a name at each time asked, as one JSON line:
//
//   node three_probe.mjs JOBS_JSON      JOBS_JSON: [{"file", "times": {animation: [s, ...]}}]
//
// -> [{"file", "animations": [name, ...], "positions": {animation: [{node: [x, y, z]}, ...]}}]
// Each animation plays once and holds its last pose (LoopOnce, clamped), so its end time is
// its last key, not its first pose again.
import { readFileSync } from "node:fs";
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";

const jobs = JSON.parse(process.argv[2]);
const results = [];
for (const job of jobs) {
  const bytes = readFileSync(job.file);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  const gltf = await new GLTFLoader().parseAsync(buffer, "");
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const named = [];
  gltf.scene.traverse((object) => { if (object.name) named.push(object); });
  const positions = {};
  for (const clip of gltf.animations) {
    mixer.stopAllAction();
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    positions[clip.name] = (job.times[clip.name] || []).map((time) => {
      action.reset();  // a clamped action that reached its end stays paused until reset
      mixer.setTime(time);
      gltf.scene.updateMatrixWorld(true);
      const at = {};
      for (const object of named) {
        at[object.name] = object.getWorldPosition(new THREE.Vector3()).toArray();
      }
      return at;
    });
  }
  results.push({ file: job.file, animations: gltf.animations.map((clip) => clip.name),
                 positions });
}
console.log(JSON.stringify(results));
