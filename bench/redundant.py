"""A redundant arm's closed form at one value of its free joints, beside a spherical-wrist 6R's.

For each redundant spec with free joints (default: every shipped one) and a spherical-wrist 6R
reference (``--reference``, default kuka_kr6_r900), draw N seeded configurations inside the limits,
make their poses, and time in C, best of ``--repeats`` with the garbage collector paused:

* the redundant arm: one ``<name>_ik_solve_free`` call a pose, at the configuration's own free
  values (every branch there: IKFast's ComputeIk with pfree), from a compiled loop;
* the 6R reference: one ``<name>_ik_solve_ex`` call a pose.

It prints µs a pose, the ratio to the 6R and the mean solution count. Run ``python bench/redundant.py -h``.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from ikgen import kinematics
from ikgen.generate import build, write_files
from ikgen.spec import load_spec

ROOT = Path(__file__).resolve().parent.parent
REDUNDANT = [
    "franka_panda",
    "franka_fr3",
    "kuka_iiwa14",
    "kuka_iiwa7",
    "ufactory_xarm7",
    "ur10e_on_track",
    "franka_panda_on_track",
]
PROGRAM = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include SOURCE
static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}
int main(int argc, char **argv)
{
    const int n = atoi(argv[1]), repeats = atoi(argv[2]), dof = DOF;
    double *poses = malloc(sizeof(double) * 16 * n), *free = malloc(sizeof(double) * n * FREE), out[64 * 8];
    for (int i = 0; i < n; ++i) {
        for (int k = 0; k < 16; ++k) if (scanf("%lf", &poses[16 * i + k]) != 1) return 1;
        for (int k = 0; k < FREE; ++k) if (scanf("%lf", &free[FREE * i + k]) != 1) return 1;
    }
    double best = 1e300;
    long found = 0;
    for (int r = 0; r < repeats; ++r) {
        double t0 = now();
        found = 0;
        for (int i = 0; i < n; ++i) found += CALL;
        best = best < now() - t0 ? best : now() - t0;
    }
    printf("%.6g %.6g\n", best / n * 1e6, (double)found / n);
    (void)dof;
    return 0;
}
"""


def time_c(name: str, n: int, repeats: int, seed: int) -> tuple[float, float]:
    """(µs a pose, mean solutions) of the C solver of spec `name`: solve_free at each configuration's
    free value (a redundant arm), else solve_ex."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    generated = build(robot, "c", check=False)
    free = generated.plan.free_joints
    rng = np.random.default_rng(seed)
    Q = np.array([kinematics.random_configuration(robot, rng) for _ in range(n)])
    poses = kinematics.fk_batch(robot, Q)
    prefix = generated.plan.name
    call = (
        f"{prefix}_ik_solve_free(poses + 16 * i, free + FREE * i, 0, out, 64, 0, 0, 0, 0)"
        if free
        else f"{prefix}_ik_solve_ex(poses + 16 * i, 0, out, 64, 0, 0, 0, 0)"
    )
    compiler = shutil.which("cc") or shutil.which("gcc")
    with tempfile.TemporaryDirectory() as tmp:
        write_files(generated.files, tmp)
        Path(tmp, "bench.c").write_text(PROGRAM)
        command = [compiler, "-std=gnu99", "-O3", "-fno-math-errno", f'-DSOURCE="{prefix}_ik.c"']
        command += [f"-DCALL={call}", f"-DFREE={max(1, len(free))}", "bench.c", "-lm", "-o", "bench"]
        subprocess.run(command, cwd=tmp, check=True)
        columns = Q[:, free] if free else np.zeros((n, 1))
        text = "\n".join(
            " ".join(repr(float(v)) for v in [*T.ravel(), *f]) for T, f in zip(poses, columns, strict=True)
        )
        run = [str(Path(tmp, "bench")), str(n), str(repeats)]
        done = subprocess.run(run, input=text, capture_output=True, text=True, check=True)
    us, mean = done.stdout.split()
    return float(us), float(mean)


def main() -> None:
    raw = argparse.RawDescriptionHelpFormatter
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=raw)
    parser.add_argument("--spec", nargs="*", default=REDUNDANT)
    parser.add_argument("--reference", default="kuka_kr6_r900")
    parser.add_argument("--n", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    ref_us, ref_mean = time_c(args.reference, args.n, args.repeats, args.seed)
    print(f"{'spec':<22} {'C µs/pose':>10} {'vs 6R':>7} {'mean sols':>10}")
    print(f"{args.reference:<22} {ref_us:>10.3f} {'1.00×':>7} {ref_mean:>10.2f}")
    for name in args.spec:
        us, mean = time_c(name, args.n, args.repeats, args.seed)
        print(f"{name:<22} {us:>10.3f} {us / ref_us:>6.2f}× {mean:>10.2f}")


if __name__ == "__main__":
    main()
