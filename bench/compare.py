"""Every shipped spec's solutions before and after a change, on the same seeded poses.

    python bench/compare.py                 # generated/ of HEAD against the working tree
    python bench/compare.py --before 2d6204b --n 300

For each specs/NAME.yaml, the generated Python module of revision --before (``git show``) and the one
in generated/ solve the poses of N seeded configurations within the limits (the task frames at q,
``kinematics.task_frames``); the script prints, per spec, how many poses differ in status, in the
number of solutions, or in a solution by more than --tol, and exits 1 when any does. Numeric
solvers are compared too (same seed, same restarts: the same answers).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import types
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from ikgen import kinematics  # noqa: E402
from ikgen.spec import load_spec  # noqa: E402


def _module(source: str, name: str) -> types.ModuleType:
    module = types.ModuleType(name)
    exec(compile(source, name, "exec"), module.__dict__)
    return module


def _poses(robot, n: int, seed: int) -> list:
    rng = np.random.default_rng(seed)
    poses = []
    for _ in range(n):
        q = kinematics.random_configuration(robot, rng)
        frames = kinematics.task_frames(robot, q)
        poses.append(frames[0].tolist() if len(frames) == 1 else [f.tolist() for f in frames])
    return poses


def _differs(a, b, tol: float) -> bool:
    if (a.status, len(a.solutions)) != (b.status, len(b.solutions)):
        return True
    return any(
        np.abs(np.array(x) - np.array(y)).max() > tol for x, y in zip(a.solutions, b.solutions, strict=True)
    )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--before", default="HEAD", help="the git revision to compare with (default HEAD)")
    parser.add_argument("--n", type=int, default=200, help="poses per spec")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--tol", type=float, default=1e-12, help="largest joint difference counted as equal")
    args = parser.parse_args()
    failed = 0
    for spec in sorted((ROOT / "specs").glob("*.yaml")):
        name = spec.stem
        robot = load_spec(spec)
        path = f"generated/{name}_ik.py"
        try:
            old = subprocess.run(
                ["git", "show", f"{args.before}:{path}"], cwd=ROOT, capture_output=True, text=True, check=True
            ).stdout
        except subprocess.CalledProcessError:
            print(f"{name:24s} new in this tree: skipped")
            continue
        before, after = _module(old, f"before_{name}"), _module((ROOT / path).read_text(), f"after_{name}")
        poses = _poses(robot, args.n, args.seed)
        differ = sum(_differs(before.solve_all(T), after.solve_all(T), args.tol) for T in poses)
        failed += differ > 0
        print(f"{name:24s} {differ:4d} of {len(poses)} poses differ")
    print("identical" if not failed else f"{failed} specs differ")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
