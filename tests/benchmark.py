"""`make bench`: what a bake costs, measured in one run on this machine; writes BENCHMARKS.md (a
table) and BENCHMARKS.json at the top of the checkout.

The machine is shared and noisy: every figure is the median of several runs, and figures are
only to be compared within one run of this script. Not a test: nothing here asserts. BENCH_REPEATS (default 7) sets the runs per figure.
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
PYTHON = sys.executable
QUADBAKE = str(Path(PYTHON).parent / "quadbake")
GAITS = ROOT / "gaits"


# Commands run as an installed quadbake runs: with Python's bytecode cache (a shell that sets
# PYTHONDONTWRITEBYTECODE would compile every module on every start).
ENVIRONMENT = {key: value for key, value in os.environ.items()
               if key != "PYTHONDONTWRITEBYTECODE"}


def run(command: list[str]) -> tuple[float, int]:
    """Wall seconds and peak resident set (bytes) of one process."""
    started = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               env=ENVIRONMENT)
    _, status, usage = os.wait4(process.pid, 0)
    seconds = time.perf_counter() - started
    stderr = process.stderr.read().decode()
    process.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"benchmark command failed: {' '.join(command)}\n{stderr}")
    return seconds, usage.ru_maxrss * 1024


def median_run(command: list[str], repeats: int) -> tuple[float, int]:
    run(command)  # warm: bytecode cache and file system
    results = [run(command) for _ in range(repeats)]
    return statistics.median(r[0] for r in results), max(r[1] for r in results)


def in_process_stages(repeats: int) -> dict:
    """Median seconds of each stage of a 10 s, 60 fps trot inside one process."""
    sys.path.insert(0, str(ROOT))
    from quadbake import bake, export, resources, skeleton, spec
    stages: dict[str, list[float]] = {}

    def timed(name, function):
        started = time.perf_counter()
        value = function()
        stages.setdefault(name, []).append(time.perf_counter() - started)
        return value

    with tempfile.TemporaryDirectory() as folder:
        for _ in range(repeats):
            gait = timed("spec and skeleton load", lambda: spec.load(resources.find_gait("trot")))
            rig = skeleton.load(resources.find_skeleton("horse"))
            settings = bake.Settings(fps=60, seconds=10.0)
            track, times, _ = timed("sampling set-up (track, key times)",
                                    lambda: bake.sampling(gait, settings))
            pose = timed("model, leg IK, hoof FK (pose)",
                         lambda: bake.pose_in_chunks(track, rig, times))
            clip = timed("clip assembly", lambda: bake._clip(track, rig, times, pose, settings))
            for suffix in ("glb", "gltf", "usdc", "bvh"):
                timed(f"write .{suffix}", lambda: export.write(
                    Path(folder) / f"trot.{suffix}", rig, [clip]))
            result = bake.bake(gait, rig, settings)
            timed("report (metrics, only with --report)", lambda: result.report)
    return {name: statistics.median(values) for name, values in stages.items()}


def key_reduction(out: Path) -> dict:
    """File sizes and keys of a 10 s, 60 fps trot: every key, --tolerance 1 (mm), and gltfpack's
    animation output (-noq: float keys, so its error can be measured the same way)."""
    sys.path.insert(0, str(ROOT))
    from quadbake import bake, resources, skeleton, spec
    from quadbake.export import gltf
    from quadbake.kinematics import forward_kinematics
    full, reduced = out / "trot_full.glb", out / "trot_reduced.glb"
    base = [QUADBAKE, "--gait", "trot", "--fps", "60", "--seconds", "10"]
    seconds_full, _ = median_run(base + ["-o", str(full)], 3)
    seconds_reduced, _ = median_run(base + ["--tolerance", "1", "-o", str(reduced)], 3)
    rig = skeleton.load(resources.find_skeleton("horse"))
    clip = bake.bake(spec.load(resources.find_gait("trot")), rig,
                     bake.Settings(fps=60, seconds=10.0)).clip
    document = json.loads(_glb_json(reduced))
    extras = document["animations"][0]["extras"]["key_reduction"]
    result = {"every_key": {"bytes": full.stat().st_size, "keys": extras["keys_before"],
                            "seconds": seconds_full},
              "tolerance_1mm": {"bytes": reduced.stat().st_size, "keys": extras["keys_after"],
                                "max_error_mm": extras["max_error_mm"],
                                "seconds": seconds_reduced,
                                "fewer_keys": extras["keys_before"] / extras["keys_after"]}}
    packer = ROOT / "tests" / "tools" / "node_modules" / "gltfpack" / "cli.js"
    if packer.is_file():
        packed = out / "trot_gltfpack.glb"
        subprocess.run(["node", str(packer), "-noq", "-i", str(full), "-o", str(packed)],
                       check=True, capture_output=True, env=ENVIRONMENT)
        packed_rig, (packed_clip,) = gltf.read(packed)
        order = [packed_rig.index(name) for name in rig.joint_names]
        step = int(round(clip.fps / packed_clip.fps))
        frames = min(packed_clip.frame_count, (clip.frame_count - 1) // step + 1)
        got = forward_kinematics(packed_rig.parents, packed_clip.local_translations[:frames],
                                 packed_clip.local_rotations[:frames])[0][:, order]
        want = forward_kinematics(rig.parents, clip.local_translations[::step][:frames],
                                  clip.local_rotations[::step][:frames])[0]
        packed_document = json.loads(_glb_json(packed))
        keys = sum(packed_document["accessors"][sampler["input"]]["count"]
                   for sampler in packed_document["animations"][0]["samplers"])
        result["gltfpack_noq"] = {"bytes": packed.stat().st_size, "keys": keys,
                                  "resampled_fps": packed_clip.fps,
                                  "max_error_mm_at_its_keys": float(
                                      np.linalg.norm(got - want, axis=-1).max() * 1000.0)}
    return result


def _glb_json(path: Path) -> bytes:
    data = path.read_bytes()
    length = int.from_bytes(data[12:16], "little")
    return data[20:20 + length]


def main() -> None:
    repeats = int(os.environ.get("BENCH_REPEATS", "7"))
    results: dict = {"machine": {"python": platform.python_version(), "cores": os.cpu_count(),
                                 "platform": platform.platform()}}
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder)
        floor, _ = median_run([PYTHON, "-c", "import numpy, pygltflib, click, yaml"], repeats)
        usd_floor, _ = median_run([PYTHON, "-c", "import numpy, pygltflib, click, yaml; "
                                   "from pxr import Usd, UsdSkel"], repeats)
        results["floor_s"] = floor
        results["usd_floor_s"] = usd_floor
        end_to_end = {}
        for suffix in ("glb", "usdc", "bvh"):
            seconds, memory = median_run([QUADBAKE, "--gait", "trot", "--fps", "60", "--seconds",
                                          "10", "-o", str(out / f"trot.{suffix}")], repeats)
            reference = usd_floor if suffix == "usdc" else floor
            end_to_end[suffix] = {"seconds": seconds, "ratio_to_floor": seconds / reference,
                                  "floor": "usd" if suffix == "usdc" else "basic",
                                  "peak_rss_mb": memory / 2**20,
                                  "size_bytes": (out / f"trot.{suffix}").stat().st_size}
        results["end_to_end_10s_60fps"] = end_to_end

        batch = {}
        for jobs in (1, 2):
            seconds, _ = median_run([QUADBAKE, "--gait", str(GAITS), "-o", f"{out}/batch{jobs}/",
                                     "--format", "glb,usdc,bvh", "--fps", "60", "--seconds",
                                     "10", "--jobs", str(jobs)], max(3, repeats // 2))
            batch[f"jobs_{jobs}"] = seconds
        same = all((out / "batch1" / name).read_bytes() == (out / "batch2" / name).read_bytes()
                   for name in os.listdir(out / "batch1"))
        batch["speedup"] = batch["jobs_1"] / batch["jobs_2"]
        batch["files"] = len(os.listdir(out / "batch1"))
        batch["identical"] = same
        results["batch_every_preset"] = batch

        scaling = {}
        for seconds_long in (1, 10, 100, 1000, 3600):
            row = {}
            for suffix in ("glb", "bvh"):
                count = repeats if seconds_long <= 100 else 1
                seconds, memory = median_run([QUADBAKE, "--gait", "trot", "--fps", "60",
                                              "--seconds", str(seconds_long), "-o",
                                              str(out / f"long.{suffix}")], count)
                row[suffix] = {"seconds": seconds, "peak_rss_mb": memory / 2**20,
                               "beyond_floor_s": seconds - floor}
            scaling[str(seconds_long)] = row
        for suffix in ("glb", "bvh"):
            # Work per second of clip, beyond what a 1 s clip costs (start-up and every fixed
            # cost): constant if time grows linearly with the clip.
            one = scaling["1"][suffix]["seconds"]
            for length in ("10", "100", "1000", "3600"):
                row = scaling[length][suffix]
                row["per_clip_second_ms"] = (row["seconds"] - one) / (int(length) - 1) * 1000
            ten = scaling["10"][suffix]["seconds"] - one
            hour = scaling["3600"][suffix]["seconds"] - one
            scaling[f"{suffix}_3600_over_360x10"] = hour / (360 * ten) if ten > 0 else None
            scaling[f"{suffix}_3600_over_36x100"] = hour / (36 * (
                scaling["100"][suffix]["seconds"] - one))
        results["scaling_60fps"] = scaling
        results["key_reduction_10s_trot_60fps"] = key_reduction(out)
    # Last: this process grows with what it imports, and every process it starts afterwards would
    # count that in its peak resident set.
    results["stages_s"] = in_process_stages(repeats)
    (ROOT / "BENCHMARKS.json").write_text(json.dumps(results, indent=2) + "\n")
    (ROOT / "BENCHMARKS.md").write_text(markdown(results))
    print(markdown(results))


def markdown(results: dict) -> str:
    lines = ["# quadbake benchmarks", "",
             f"Written by `make bench` (tests/benchmark.py) on {results['machine']['cores']} "
             f"cores, Python {results['machine']['python']}. Medians of several runs taken in "
             "one run of the script; compare only figures from the same run.", "",
             "## Start-up and a 10 s, 60 fps trot, end to end", "",
             "| what | seconds | ratio to its floor | peak RSS (MB) | file (bytes) |",
             "|---|---|---|---|---|",
             f"| floor: `import numpy, pygltflib, click, yaml` | {results['floor_s']:.3f} | 1 | | |",
             f"| USD floor: the same and `from pxr import Usd, UsdSkel` | "
             f"{results['usd_floor_s']:.3f} | 1 | | |"]
    for suffix, row in results["end_to_end_10s_60fps"].items():
        lines.append(f"| `quadbake --gait trot --fps 60 --seconds 10 -o trot.{suffix}` | "
                     f"{row['seconds']:.3f} | {row['ratio_to_floor']:.2f} ({row['floor']}) | "
                     f"{row['peak_rss_mb']:.0f} | {row['size_bytes']} |")
    lines += ["", "## Stages inside the process (10 s, 60 fps trot)", "",
              "| stage | milliseconds |", "|---|---|"]
    lines += [f"| {name} | {seconds * 1000:.1f} |" for name, seconds in results["stages_s"].items()]
    batch = results["batch_every_preset"]
    lines += ["", "## Batch: every preset x glb, usdc, bvh, 10 s at 60 fps, one call", "",
              "| jobs | seconds |", "|---|---|",
              f"| 1 | {batch['jobs_1']:.2f} |", f"| 2 | {batch['jobs_2']:.2f} |", "",
              f"Speed-up {batch['speedup']:.2f}x; {batch['files']} files, byte-identical "
              f"between the two: {batch['identical']}.", "",
              "## Scaling: trot at 60 fps", "",
              "| clip (s) | glb (s) | glb peak RSS (MB) | glb ms per clip s | bvh (s) | "
              "bvh peak RSS (MB) | bvh ms per clip s |",
              "|---|---|---|---|---|---|---|"]
    for length, row in results["scaling_60fps"].items():
        if not length.isdigit():
            continue
        lines.append(" | ".join([f"| {length}"] + [
            f"{row[suffix]['seconds']:.2f} | {row[suffix]['peak_rss_mb']:.0f} | "
            + (f"{row[suffix]['per_clip_second_ms']:.2f}" if "per_clip_second_ms" in row[suffix]
               else "") for suffix in ("glb", "bvh")]) + " |")
    scaling = results["scaling_60fps"]
    lines += ["", "Work beyond a 1 s clip's cost (start-up and every fixed cost), 3600 s over "
              f"360 x 10 s: glb {_ratio(scaling['glb_3600_over_360x10'])}, bvh "
              f"{_ratio(scaling['bvh_3600_over_360x10'])}; 3600 s over 36 x 100 s (a steadier "
              f"base): glb {_ratio(scaling['glb_3600_over_36x100'])}, bvh "
              f"{_ratio(scaling['bvh_3600_over_36x100'])}.", ""]
    reduction = results["key_reduction_10s_trot_60fps"]
    lines += ["## Key reduction: 10 s trot at 60 fps, glb", "",
              "| file | bytes | keys | max world error (mm) | seconds |", "|---|---|---|---|---|",
              f"| every key | {reduction['every_key']['bytes']} | {reduction['every_key']['keys']}"
              f" | 0 | {reduction['every_key']['seconds']:.2f} |",
              f"| `--tolerance 1` | {reduction['tolerance_1mm']['bytes']} | "
              f"{reduction['tolerance_1mm']['keys']} | "
              f"{reduction['tolerance_1mm']['max_error_mm']:.3f} | "
              f"{reduction['tolerance_1mm']['seconds']:.2f} |"]
    if "gltfpack_noq" in reduction:
        packed = reduction["gltfpack_noq"]
        lines.append(f"| gltfpack -noq (resamples at {packed['resampled_fps']} fps) | "
                     f"{packed['bytes']} | {packed['keys']} | "
                     f"{packed['max_error_mm_at_its_keys']:.3f} (at its own keys) | |")
    lines += ["", f"`--tolerance 1`: {reduction['tolerance_1mm']['fewer_keys']:.2f}x fewer keys.",
              ""]
    return "\n".join(lines)


def _ratio(value) -> str:
    return "n/a" if value is None else f"{value:.2f}"


if __name__ == "__main__":
    main()
