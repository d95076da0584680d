// Bundles the part of three.js the viewer page uses (three_bundle.js) with esbuild, both pinned
// in package.json, and copies three's licence beside it:
//
//   node bundle_three.mjs FOLDER     -> FOLDER/three.min.js, FOLDER/three.LICENSE,
//                                       FOLDER/lil-gui.min.js (quadbake studio's panel)
//
// `make viewer` writes quadbake/viewer/ with it; a test writes a temporary folder and compares.
// An IIFE setting the global QUADBAKE_THREE, not an ES module: a single HTML file cannot import
// one script element's module from another, and a global needs no module loader.
import { build } from "esbuild";
import { copyFileSync, readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const folder = process.argv[2];
const three = JSON.parse(readFileSync(join(here, "node_modules", "three", "package.json")));
await build({
  // The first line names what it is: the viewer page reads the version from it.
  banner: { js: `// three ${three.version}: core, GLTFLoader, OrbitControls. MIT licence: three.LICENSE` },
  entryPoints: [join(here, "three_bundle.js")],
  bundle: true, format: "iife", globalName: "QUADBAKE_THREE", minify: true,
  legalComments: "none", target: "es2020", logLevel: "warning",
  outfile: join(folder, "three.min.js"),
});
// lil-gui, from three's examples (gui_bundle.js): its MIT licence names its author in the banner.
const gui = readFileSync(join(here, "node_modules", "three", "examples", "jsm", "libs",
                              "lil-gui.module.min.js"), "utf8");
const guiVersion = (gui.match(/@version ([0-9.]+)/) || [])[1];
await build({
  banner: { js: `// lil-gui ${guiVersion} (three ${three.version}, examples/jsm/libs). MIT licence, ` +
                "(c) George Michael Brower, https://lil-gui.georgealways.com" },
  entryPoints: [join(here, "gui_bundle.js")],
  bundle: true, format: "iife", globalName: "QUADBAKE_GUI", minify: true,
  legalComments: "none", target: "es2020", logLevel: "warning",
  outfile: join(folder, "lil-gui.min.js"),
});
copyFileSync(join(here, "node_modules", "three", "LICENSE"), join(folder, "three.LICENSE"));
