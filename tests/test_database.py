"""The IK database (ikgen.database): a seeded table is reproducible and round-trips through a file;
a stored pose's nearest entry is its own configuration; the pose metric is |Δp|²/L² + θ² for small
moves; seeded from the table, one numeric start solves targets that a start at mid-range misses."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation
from support import ROOT

import ikgen
from ikgen import database
from ikgen import kinematics as kin
from ikgen.database import IKDatabase
from ikgen.spec import load_spec

PANDA = load_spec(ROOT / "specs" / "franka_panda.yaml")


def test_a_table_is_reproducible_and_round_trips(tmp_path):
    a, b = IKDatabase.build(PANDA, 500, seed=3), IKDatabase.build(PANDA, 500, seed=3)
    assert np.array_equal(a.configurations, b.configurations) and np.array_equal(a.poses, b.poses)
    assert not np.array_equal(a.configurations, IKDatabase.build(PANDA, 500, seed=4).configurations)
    path = a.save(tmp_path / "panda.npz")
    c = IKDatabase.load(path)
    assert np.array_equal(a.poses, c.poses) and np.array_equal(a.configurations, c.configurations)
    assert (c.scale, c.name) == (a.scale, "franka_panda") and list(tmp_path.iterdir()) == [path]
    for k in (0, 17, 499):  # every stored pose's nearest entry is itself
        q, d = c.nearest(c.poses[k])
        assert np.array_equal(q[0], c.configurations[k]) and d[0] == 0.0
    for row, pose in zip(c.configurations[:5], c.poses[:5], strict=True):
        assert np.allclose(kin.fk(PANDA, row), pose, atol=1e-12)


@settings(max_examples=20, deadline=None, derandomize=True)
@given(st.integers(0, 499), st.floats(0.0, 0.01), st.floats(0.0, 0.01))
def test_the_pose_metric_weighs_a_length_scale_against_a_radian(k, shift, turn):
    table = IKDatabase.build(PANDA, 500, seed=3)
    T = table.poses[k].copy()
    T[:3, 3] += shift * np.array([0.6, 0.0, 0.8])
    T[:3, :3] = Rotation.from_rotvec(turn * np.array([0.0, 0.6, 0.8])).as_matrix() @ T[:3, :3]
    distance = float(np.linalg.norm(table._features(T) - table._features(table.poses[k])))
    want = np.hypot(shift / table.scale, turn)
    assert abs(distance - want) <= 1e-3 * want + 1e-15


def test_seeds_from_the_table_solve_what_mid_range_misses():
    """One numeric start (the compiled Newton) from the stored configuration of the nearest pose
    solves every target of a seeded sample; from mid-range it misses some."""
    solver = ikgen.compile(PANDA, method="numeric", check=False)
    table = IKDatabase.build(PANDA, 20_000, seed=1)
    rng = np.random.default_rng(0)
    lo, hi = np.array(PANDA.limits_or_default()).T
    middle = list((lo + hi) / 2)
    solved = from_middle = 0
    for _ in range(60):
        T = kin.fk(PANDA, kin.random_configuration(PANDA, rng))
        result = database.solve(solver, T, table, tries=1)
        if len(result.solutions):
            solved += 1
            assert max(kin.pose_error(PANDA, result.solutions[0], T)) <= 1e-9
        from_middle += bool(len(solver.solve_all(T, seed=middle, restarts=1).solutions))
    assert solved == 60 and from_middle < 60
