"""The degree of the general 6R eliminant on the shipped arms (issue 13: is a lower-degree one there?).

For each general-6R spec, at N seeded reachable poses, the generated Python module's own matrix
quadratic M(x) = M0 + x·M1 + x²·M2 (12 × 12, x the outer joint's half-angle tangent) is captured and
its 24 generalised eigenvalues computed with LAPACK (scipy) from the linearisation
[[0, I], [−M0, −M1]] − x·[[I, 0], [0, M2]]. Printed per arm and pose: the finite eigenvalues that
are not the half-angle's spurious x = ±i (the eliminant's degree: the number of complex solutions
of the outer joint) and how many of them are real. A partial structure that lowered the degree
(two meeting or parallel axes) would show fewer than 16. Run ``python bench/general6r_degree.py -h``.
"""

from __future__ import annotations

import argparse
import importlib.util
from pathlib import Path

import numpy as np
import scipy.linalg

from ikgen import kinematics
from ikgen.spec import load_spec

ROOT = Path(__file__).resolve().parent.parent
ARMS = [
    "fanuc_crx10ia",
    "ufactory_xarm6",
    "kinova_gen3_lite",
    "kinova_j2n6s300",
    "yaskawa_hc10",
    "abb_crb15000_5_95",
]


def _module(name: str):
    spec = importlib.util.spec_from_file_location(f"{name}_ik", ROOT / "generated" / f"{name}_ik.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def degrees(name: str, n: int, seed: int) -> list[tuple[int, int]]:
    """(degree, real roots) at n poses of the arm's generating configurations."""
    module, robot = _module(name), load_spec(ROOT / "specs" / f"{name}.yaml")
    captured, solve_roots = [], module._general_6r_roots

    def capture(table, args, notes=None):
        captured.append((table, args))
        return solve_roots(table, args, notes)

    module._general_6r_roots = capture
    rng, out = np.random.default_rng(seed), []
    for _ in range(n):
        captured.clear()
        module.solve(kinematics.fk(robot, kinematics.random_configuration(robot, rng)).tolist())
        table, args = captured[0]
        M0, M1, M2 = (np.array(m) for m in module._g6r_pencil(table, module._g6r_equations(table, args)))
        zero, one = np.zeros_like(M0), np.eye(len(M0))
        A, B = np.block([[zero, one], [-M0, -M1]]), np.block([[one, zero], [zero, M2]])
        x = scipy.linalg.eig(A, B, right=False)
        x = x[np.isfinite(x) & (np.abs(x) < 1e8)]
        x = x[np.abs(x * x + 1.0) > 1e-6]  # the half-angle substitution's spurious roots x = ±i
        out.append((len(x), int(np.sum(np.abs(x.imag) <= 1e-8 * (1.0 + np.abs(x))))))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", action="append", help="a general-6R spec name (default: the shipped ones)")
    parser.add_argument("--n", type=int, default=6, help="poses per arm")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    for name in args.spec or ARMS:
        found = degrees(name, args.n, args.seed)
        print(f"{name:20s} degree {sorted({d for d, _ in found})}, real roots {[r for _, r in found]}")


if __name__ == "__main__":
    main()
