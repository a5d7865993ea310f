"""Reachability maps on Dask: poses per second against the number of workers, and against the grid.

For one spec (default the UR5) the map of ``ikgen reach`` is computed

* at one resolution on a local Dask cluster of 1, 2, … workers (one process each, one thread),
  and in this process without Dask, the cluster's start-up timed apart from the map;
* at several resolutions on the largest cluster, where the voxels grow as 1/h³.

Each time is the best of ``--repeats`` runs with the garbage collector paused; every map is
checked to be the same, bit for bit, as the one computed here. Run ``python bench/reach.py -h``.
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import logging
import os
import time
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

from ikgen.generate import build
from ikgen.reachability import plan_map, prepare, reach_map
from ikgen.spec import load_spec

SPEC_DIR = Path(__file__).resolve().parent.parent / "specs"


def best_of(repeats: int, run):
    """(best seconds, last result) of ``repeats`` runs with the collector paused."""
    times, result = [], None
    for _ in range(repeats):
        gc.collect()
        gc.disable()
        try:
            start = time.perf_counter()
            result = run()
            times.append(time.perf_counter() - start)
        finally:
            gc.enable()
    return min(times), result


@contextlib.contextmanager
def local_client(workers: int):
    """A client of a local cluster of ``workers`` processes (one thread each), all of them up."""
    from dask.distributed import Client, LocalCluster

    options = {"threads_per_worker": 1, "processes": True, "dashboard_address": None}
    with (
        LocalCluster(n_workers=workers, silence_logs=logging.CRITICAL, **options) as cluster,
        Client(cluster) as client,
    ):
        client.wait_for_workers(workers)
        yield client


def same(a, b) -> bool:
    return all(
        np.array_equal(getattr(a, f), getattr(b, f)) for f in ("reachable", "solutions", "manipulability")
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", default=str(SPEC_DIR / "ur5.yaml"))
    parser.add_argument("--resolution", type=float, default=0.08)
    parser.add_argument("--resolutions", type=float, nargs="+", default=[0.16, 0.12, 0.08, 0.06])
    parser.add_argument("--orientations", type=int, default=16)
    parser.add_argument("--workers", type=int, nargs="+", default=None, help="default: 1 … the cores")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    logging.getLogger("distributed").setLevel(logging.CRITICAL)
    robot = load_spec(args.spec)
    files = build(robot, "c", check=False).files
    workers = args.workers or list(range(1, (os.cpu_count() or 1) + 1))
    console = Console(width=200)

    def job_at(resolution: float):
        job = plan_map(robot, files, "c", resolution, args.orientations, 0, True)
        prepare(job)
        return job

    job = job_at(args.resolution)
    poses = int(np.prod(job.shape)) * len(job.orientations)
    seconds, here = best_of(args.repeats, lambda: reach_map(job))
    table = Table(
        title=f"{robot.name}: {'×'.join(map(str, job.shape))} voxels × {len(job.orientations)} "
        f"orientations = {poses:,} poses (h = {args.resolution:g} m), best of {args.repeats}"
    )
    for col in ("where", "start-up (s)", "map (s)", "poses/s", "vs one worker", "same map"):
        table.add_column(col, justify="right")
    table.add_row("this process, no Dask", "–", f"{seconds:.2f}", f"{poses / seconds:,.0f}", "", "–")
    one = None
    for n in workers:
        started = time.perf_counter()
        with local_client(n) as client:
            startup = time.perf_counter() - started
            seconds, result = best_of(args.repeats, lambda client=client: reach_map(job, client))
        one = one or seconds
        table.add_row(
            f"{n} worker(s)",
            f"{startup:.2f}",
            f"{seconds:.2f}",
            f"{poses / seconds:,.0f}",
            f"{one / seconds:.2f}×",
            str(same(result, here)),
        )
    console.print(table)

    grid = Table(title=f"{robot.name}: the cost against the grid, {workers[-1]} worker(s)")
    for col in ("h (m)", "voxels", "poses", "map (s)", "poses/s", "µs a pose"):
        grid.add_column(col, justify="right")
    with local_client(workers[-1]) as client:
        for h in args.resolutions:
            job = job_at(h)
            n_poses = int(np.prod(job.shape)) * len(job.orientations)
            seconds, _ = best_of(args.repeats, lambda client=client, job=job: reach_map(job, client))
            grid.add_row(
                f"{h:g}",
                f"{int(np.prod(job.shape)):,}",
                f"{n_poses:,}",
                f"{seconds:.2f}",
                f"{n_poses / seconds:,.0f}",
                f"{1e6 * seconds / n_poses:.2f}",
            )
    console.print(grid)


if __name__ == "__main__":
    main()
