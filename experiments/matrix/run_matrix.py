"""The run matrix: scenes x variants with the same scene file, seed and thread count, one
wake-run process per run, results in one folder as <scene>_<variant>.h5 (+ .xmf, .log).

    /usr/bin/python3 experiments/matrix/run_matrix.py --scenes quick --out results/quick \\
        --threads 2 --time 2
    /usr/bin/python3 experiments/matrix/run_matrix.py --scenes paper --out results/paper --time 5

A run whose output file says status "completed" is skipped, so an interrupted matrix resumes
where it stopped; a failed run is reported with its log and does not stop the others.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import h5py

ROOT = Path(__file__).resolve().parents[2]
SCENES = ROOT / "experiments" / "scenes"
SCENE_SETS = {
    "quick": ["cylinder_static_quick", "bunny_quick", "cylinder_moving_quick"],
    "paper": ["cylinder_static_paper", "bunny_paper", "cylinder_moving_paper"],
}


@dataclass(frozen=True)
class RunSpec:
    scene: str
    variant: str

    @property
    def name(self) -> str:
        return f"{self.scene}_{self.variant}"


def default_wake_run() -> Path:
    build = Path(os.environ.get("WAKE_BUILD_DIR", ROOT / "build"))
    return build / "experiments" / "runner" / "wake-run"


def list_variants(wake_run: Path) -> list[str]:
    out = subprocess.run([str(wake_run), "--list-variants"], check=True, capture_output=True, text=True)
    return out.stdout.split()


def expand_scenes(names: list[str]) -> list[str]:
    scenes = []
    for n in names:
        scenes += SCENE_SETS.get(n, [n])
    for s in scenes:
        if not (SCENES / f"{s}.json").exists():
            raise SystemExit(f"run_matrix: no scene file {SCENES / (s + '.json')}")
    return scenes


def is_complete(h5: Path) -> bool:
    try:
        with h5py.File(h5, "r") as f:
            status = f.attrs.get("status", b"")
            return (status.decode() if isinstance(status, bytes) else str(status)) == "completed"
    except (OSError, KeyError):
        return False  # missing, half-written or unreadable: run it (again)


def command(spec: RunSpec, out: Path, wake_run: Path, threads: int, steps, sim_time) -> list[str]:
    cmd = [str(wake_run), str(SCENES / f"{spec.scene}.json"), "--variant", spec.variant,
           "--threads", str(threads), "--out", str(out / f"{spec.name}.h5"), "--quiet"]
    if steps:
        cmd += ["--steps", str(steps)]
    if sim_time:
        cmd += ["--time", str(sim_time)]
    return cmd


def run_one(spec: RunSpec, out: Path, wake_run: Path, threads: int, steps, sim_time) -> tuple[RunSpec, int]:
    """Runs one wake-run process; its stdout and stderr go to <name>.log. Returns the exit code."""
    with open(out / f"{spec.name}.log", "w") as log:
        rc = subprocess.run(command(spec, out, wake_run, threads, steps, sim_time), stdout=log,
                            stderr=subprocess.STDOUT).returncode
    return spec, rc


def plan(scenes, variants, out: Path):
    """(to_run, skipped) run specs; skipped ones already completed."""
    specs = [RunSpec(s, v) for s in scenes for v in variants]
    done = [s for s in specs if is_complete(out / f"{s.name}.h5")]
    return [s for s in specs if s not in done], done


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", nargs="+", default=["quick"], help="scene names or sets: quick, paper")
    ap.add_argument("--variants", nargs="+", default=None, help="default: every registered variant")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--steps", type=int, default=None)
    ap.add_argument("--time", type=float, default=None, help="simulated seconds per run")
    ap.add_argument("--wake-run", type=Path, default=default_wake_run())
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    variants = a.variants or list_variants(a.wake_run)
    to_run, done = plan(expand_scenes(a.scenes), variants, a.out)
    for s in done:
        print(f"run_matrix: {s.name}: completed earlier, skipped")
    failed = []
    for spec in to_run:
        print(f"run_matrix: {spec.name} ...", flush=True)
        _, rc = run_one(spec, a.out, a.wake_run, a.threads, a.steps, a.time)
        if rc != 0:
            failed.append(spec)
            log = (a.out / f"{spec.name}.log").read_text()
            print(f"run_matrix: {spec.name} FAILED (exit {rc}); log:\n{log}", file=sys.stderr)
    print(f"run_matrix: {len(to_run) - len(failed)} run, {len(done)} skipped, {len(failed)} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
