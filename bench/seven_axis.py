"""The seven-axis arms (issue 14) beside ssik's prebuilt 7R solvers: the solution nearest a seed.

A planner tracking a path asks for the solution nearest the configuration it is at. For each
seven-axis spec that ssik ships a solver for, draw N seeded configurations q inside both solvers'
limits, a seed s = q + a uniform offset of up to ``--offset`` rad a joint, and each model's own
pose of q (ssik solves its own model: its URDF frames and limits; the same workload, not the same
matrices). Then, best of ``--repeats`` with the garbage collector paused (``speed.best_time``):

* ikgen C: ``solve_all(T, seed=s)``, the search over the free joint in C;
* ikgen Python: the same in the generated module;
* ssik: ``solve(T, q_seed=s)`` (its native backend, as shipped).

Per solver: µs a target, the share of targets given a solution, the share whose nearest solution
is at least as near the seed as q itself is (‖Δq‖, each joint's difference wrapped; 1e-6 slack: q
lies on the self-motion, so the nearest solution is never farther), the median of that distance, and
the worst residual |FK(solution) − T| over every solution returned. Run
``python bench/seven_axis.py -h``.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

sys.path.insert(0, str(Path(__file__).resolve().parent))
import speed  # noqa: E402 - the sibling benchmark, for its timing helper

import ikgen  # noqa: E402
from ikgen import kinematics  # noqa: E402
from ikgen.generate import build  # noqa: E402
from ikgen.spec import load_spec  # noqa: E402

SPEC_DIR = Path(__file__).resolve().parent.parent / "specs"
SSIK = {  # ikgen spec -> ssik's prebuilt module of the same arm
    "franka_panda": "ssik.prebuilt.franka.panda_ik",
    "franka_fr3": "ssik.prebuilt.franka.fr3_ik",
    "kuka_iiwa7": "ssik.prebuilt.kuka.iiwa7_ik",
    "kuka_iiwa14": "ssik.prebuilt.kuka.iiwa14_ik",
    "ufactory_xarm7": "ssik.prebuilt.ufactory.xarm7_ik",
    "kinova_gen3": "ssik.prebuilt.kinova.gen3_ik",
}


def gap(a, b) -> float:
    """‖a − b‖ (the seed search's metric), each joint's difference wrapped to (−π, π]."""
    return float(np.linalg.norm(np.remainder(np.asarray(a) - np.asarray(b) + np.pi, 2 * np.pi) - np.pi))


def judged(Q, seeds, found, fk, poses) -> dict:
    """The scores of one solver's solutions (module docstring)."""
    nearest = [
        min((gap(s, seed) for s in sols), default=np.inf) for sols, seed in zip(found, seeds, strict=True)
    ]
    own = [gap(q, seed) for q, seed in zip(Q, seeds, strict=True)]
    worst = max(
        (float(np.abs(fk(s) - T).max()) for sols, T in zip(found, poses, strict=True) for s in sols),
        default=0.0,
    )
    return {
        "solved": np.mean([len(s) > 0 for s in found]),
        "nearest": np.mean([d <= o + 1e-6 for d, o in zip(nearest, own, strict=True)]),
        "median": float(np.median([d for d in nearest if np.isfinite(d)] or [np.nan])),
        "residual": worst,
    }


def bench(name: str, n: int, seed: int, offset: float, repeats: int) -> list[dict]:
    robot = load_spec(SPEC_DIR / f"{name}.yaml")
    theirs = importlib.import_module(SSIK[name])
    lo, hi = np.array(robot.limits_or_default()).T
    limits = np.array([lim if lim is not None else (-np.inf, np.inf) for lim in theirs._JOINT_LIMITS])
    lo, hi = np.maximum(lo, limits[:, 0]), np.minimum(hi, limits[:, 1])
    rng = np.random.default_rng(seed)
    Q = rng.uniform(lo, hi, (n, 7))
    seeds = np.clip(Q + rng.uniform(-offset, offset, Q.shape), lo, hi)
    ours = [kinematics.fk(robot, q).tolist() for q in Q]
    their_poses = [theirs.fk(q) for q in Q]
    solvers = {"ikgen C": ikgen.compile(robot, check=False), "ikgen Python": build(robot, check=False).module}
    rows = []
    for label, solver in solvers.items():

        def run(limit, solver=solver):
            k = n if limit is None else min(limit, n)
            return [
                solver.solve_all(T, seed=list(s)).solutions for T, s in zip(ours[:k], seeds[:k], strict=True)
            ]

        seconds, found = speed.best_time(run, repeats)
        scores = judged(Q, seeds, found, lambda q: np.array(kinematics.fk(robot, q)), ours)
        rows.append({"arm": name, "solver": label, "us": seconds / n * 1e6, **scores})

    def run_ssik(limit):
        k = n if limit is None else min(limit, n)
        return [
            [s.q for s in theirs.solve(T, q_seed=s)] for T, s in zip(their_poses[:k], seeds[:k], strict=True)
        ]

    seconds, found = speed.best_time(run_ssik, repeats)
    rows.append(
        {
            "arm": name,
            "solver": "ssik",
            "us": seconds / n * 1e6,
            **judged(Q, seeds, found, theirs.fk, their_poses),
        }
    )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", action="append", help="a seven-axis spec (default: every one ssik has)")
    parser.add_argument("--n", type=int, default=300)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--offset", type=float, default=0.1, help="rad: the seed's offset from q, at most")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    names = [Path(s).stem for s in args.spec] if args.spec else list(SSIK)
    table = Table(
        title=f"Seven-axis arms: the solution nearest a seed {args.offset:g} rad off, {args.n} targets"
    )
    for col in (
        "arm",
        "solver",
        "µs a target",
        "solved",
        "as near as q",
        "median ‖Δq‖ nearest (rad)",
        "worst |ΔT|",
    ):
        table.add_column(col, justify="right" if col not in ("arm", "solver") else "left")
    for name in names:
        for r in bench(name, args.n, args.seed, args.offset, args.repeats):
            table.add_row(
                r["arm"],
                r["solver"],
                f"{r['us']:.0f}",
                f"{r['solved']:.1%}",
                f"{r['nearest']:.1%}",
                f"{r['median']:.3g}",
                f"{r['residual']:.1e}",
            )
    Console(width=200).print(table)


if __name__ == "__main__":
    main()
