"""No gap between singular and generic (issue 11, item 4).

A configuration ε away from a singular one, for ε = 10⁻ᵏ across k = 0…16 and ε = 0: its pose always
gets its solutions (finite, residual ≤ 1e-9) or its family (status 'infinite'), never 'none'; the
configuration that made the pose is among them; an exactly singular pose is flagged (singular or
infinite). Planar 2R folded and stretched, zyy_3r-type arms with L2 = L3 next to the shoulder and
the base axis, the spherical RRP arm next to its shoulder and its base axis, the zyy_xyx_6r arm with
its elbow folded (q3 = π − ε) and its wrist straight (q5 = ε).
"""

from __future__ import annotations

import functools
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT

import ikgen
from ikgen import kinematics as kin
from ikgen.generate import build
from ikgen.spec import load_spec, robot_from_dict

SETTINGS = settings(max_examples=12, deadline=None, derandomize=True)
SWEEP = [10.0**-k for k in range(17)] + [0.0]
RESIDUAL = 1e-9
sign = st.sampled_from([-1.0, 1.0])
angle = st.floats(-3.0, 3.0, allow_nan=False)


def planar(L1: float, L2: float):
    return robot_from_dict(
        {
            "name": "planar_gap",
            "task": "translation_xy2d",
            "hp": {"H": [[0, 0, 1], [0, 0, 1]], "P": [[0, 0, 0], [L1, 0, 0], [L2, 0, 0]]},
            "joints": [{"name": "a", "type": "revolute"}, {"name": "b", "type": "revolute"}],
        }
    )


def zyy(height: float, link: float):
    """zyy_3r with both links `link` long (L2 = L3): the tool point reaches the shoulder."""
    return robot_from_dict(
        {
            "name": "zyy_gap",
            "task": "translation3d",
            "dh": {
                "convention": "modified",
                "alpha": [0, -math.pi / 2, 0],
                "a": [0, 0, link],
                "d": [height, 0, 0],
            },
            "tool": {"xyz": [link, 0, 0], "rpy": [0, 0, 0]},
            "joints": [{"name": n, "type": "revolute"} for n in ("yaw", "shoulder", "elbow")],
        }
    )


PLANAR = [(1.0, 1.0), (0.37, 0.37), (1.0, 0.6), (0.3, 1.7), (2.5, 2.5 + 1e-9)]
ZYY = [(0.4, 0.5), (0.05, 1.3), (1.1, 0.21)]


@functools.cache
def robot(kind: str, index: int = 0):
    if kind == "planar":
        return planar(*PLANAR[index])
    if kind == "zyy":
        return zyy(*ZYY[index])
    if kind == "rrp":
        return load_spec(ROOT / "specs" / "spherical_2rp.yaml")
    return load_spec(ROOT / "specs" / "zyy_xyx_6r.yaml")


@functools.cache
def python_solver(kind: str, index: int = 0):
    return build(robot(kind, index), lang="python", check=False).module


def compared(kind: str, s, q, free) -> np.ndarray:
    """The differences between s and q (revolute, modulo 2π) on what the solution set fixes.

    An infinite family fixes only some joints: the 2R and 3R families leave their free joints, the
    6R's arm family (q1, q2 free at the shoulder) turns the wrist with them, so only q3 is fixed, and
    its wrist family (q4 free at q5 = 0) fixes q4 + q6 (h4 and h6 line up), not each.
    """
    d = np.array([math.remainder(a - b, 2 * math.pi) for a, b in zip(s, q, strict=True)])
    if kind != "6r" or not free:
        d[list(free)] = 0.0
        return d
    if {0, 1} & set(free):
        return d[[2]]
    return np.array([*d[[0, 1, 2, 4]], math.remainder(d[3] + d[5], 2 * math.pi)])


def check(kind: str, solver, q: np.ndarray, singular: bool) -> str:
    """Solve the pose of q; assert the solution set is there, accurate and contains q. Its status."""
    rob = solver.robot
    T = kin.fk(rob, q)
    result = solver.solve_all(T.tolist(), ignore_limits=True)
    assert result.status != "none", q
    residuals = [max(kin.pose_error(rob, s, T)) for s in result.solutions]
    assert max(residuals) <= RESIDUAL, (q, result.solutions, residuals)
    if singular:
        assert result.status == "infinite" or result.singular, q
    # Next to a singularity a configuration is determined only to first order in the pose: a solution
    # with residual r is within (r + r_T)/σ_min of q, σ_min the smallest singular value of the task
    # Jacobian at q and r_T ≈ a few ε·L the rounding of the target fk(q) (at a tangent, where the two
    # branches merge into one, to √ of that, which stays below 1e-6 here). With a margin of 10: at
    # σ_min ≥ 1e-8 and r ≈ ε·L that is 1e-6; just before a family opens (σ_min ≈ 1e-12) 1e-2; a free
    # family's representative (r up to 1e-12·L) leaves the other joints loose where σ_min is that small.
    sigma = max(kin.singular_values(rob, q).min(), 1e-300)
    floor = 4e-16 * rob.length_scale()
    gaps = [np.abs(compared(kind, s, q, result.free_joints)).max() for s in result.solutions]
    tols = [1e-6 + 10.0 * (r + floor) / sigma for r in residuals]
    assert any(g <= t for g, t in zip(gaps, tols, strict=True)), (
        q,
        gaps,
        tols,
        result.status,
        result.free_joints,
    )
    return result.status


class Solver:
    """A solver with the robot it solves (the 2R and 3R geometries vary)."""

    def __init__(self, module, rob):
        self.module, self.robot = module, rob

    def solve_all(self, T, **kw):
        return self.module.solve_all(T, **kw)


def planar_sweep(solver, q1: float, s: float, equal: bool) -> None:
    statuses = []
    for eps in SWEEP:
        # folded: q2 = ±(π − ε), the tip ε·L from the shoulder (equal links: the free family at the
        # origin) or from the inner boundary; stretched: q2 = ±ε, the outer boundary
        folded = check("planar", solver, np.array([q1, s * (math.pi - eps)]), eps == 0.0)
        stretched = check("planar", solver, np.array([q1, s * eps]), eps == 0.0)
        statuses.append((folded, stretched))
    if equal:  # the family opens only at the very end, and the elbow is finite well before
        assert statuses[0] == statuses[9] == ("finite", "finite") and statuses[-1][0] == "infinite"


@SETTINGS
@given(st.sampled_from(range(len(PLANAR))), angle, sign)
def test_planar_2r_has_no_gap_next_to_its_singularities(index, q1, s):
    L1, L2 = PLANAR[index]
    solver = Solver(python_solver("planar", index), robot("planar", index))
    planar_sweep(solver, q1, s, equal=L1 == L2)


def tip_near_base_axis(rob, q1: float, q3: float, eps: float) -> np.ndarray:
    """(q1, q2, q3) with the tool point ε·A/2 from the base axis (the z axis), A the largest radial
    reach of the arm at this elbow: the radial reach in the arm plane is ρ(q2) = A·cos(q2 + φ)."""
    reach = [kin.fk(rob, [q1, t, q3])[:2, 3] @ [math.cos(q1), math.sin(q1)] for t in (0.0, math.pi / 2)]
    phi = math.atan2(-reach[1], reach[0])
    return np.array([q1, math.acos(eps / 2) - phi, q3])


@SETTINGS
@given(st.sampled_from(range(len(ZYY))), angle, angle, st.floats(0.3, 2.8), sign)
def test_zyy_3r_with_equal_links_has_no_gap_next_to_the_shoulder(index, q1, q2, q3, s):
    rob = robot("zyy", index)
    solver = Solver(python_solver("zyy", index), rob)
    for eps in SWEEP:
        # the tool point ε·L/2 from the shoulder, which is on the base axis: q1 and q2 free at ε = 0
        check("zyy", solver, np.array([q1, q2, s * (math.pi - eps)]), eps == 0.0)
        # the tool point ε·A/2 from the base axis, away from the shoulder: q1 free at ε = 0
        check("zyy", solver, tip_near_base_axis(rob, q1, s * q3, eps), eps == 0.0)


@SETTINGS
@given(angle, angle, st.floats(0.05, 1.2), sign)
def test_spherical_rrp_has_no_gap_at_the_shoulder_and_the_base_axis(q1, q2, slide, s):
    solver = Solver(python_solver("rrp"), robot("rrp"))
    for eps in SWEEP:
        # the slide ε out: the tool point ε from the shoulder (both angles free at ε = 0)
        check("rrp", solver, np.array([q1, q2, s * eps]), eps == 0.0)
        # pitched ε from vertical: the tool point ε·slide from the base axis (the yaw free at ε = 0)
        check("rrp", solver, np.array([q1, s * (math.pi / 2 - eps), slide]), eps == 0.0)


def six_r_sweep(solver, q: np.ndarray, s: float) -> None:
    for eps in SWEEP:
        elbow, wrist, both = q.copy(), q.copy(), q.copy()
        elbow[2] = both[2] = s * (math.pi - eps)  # the wrist centre ε·L/2 from the shoulder
        wrist[4] = both[4] = s * eps  # axes 4 and 6 ε apart
        for config in (elbow, wrist, both):
            check("6r", solver, config, eps == 0.0)


@SETTINGS
@given(st.tuples(*[angle] * 6), sign)
def test_spherical_wrist_arm_has_no_gap_at_a_folded_elbow_and_a_straight_wrist(q, s):
    solver = Solver(python_solver("6r"), robot("6r"))
    six_r_sweep(solver, np.array(q), s)


def test_the_c_backend_has_no_gap_either():
    rng = np.random.default_rng(4)
    planar_c = ikgen.compile(robot("planar", 0), check=False)
    zyy_c = ikgen.compile(robot("zyy", 0), check=False)
    six_c = ikgen.compile(robot("6r"), check=False)
    rrp_c = ikgen.compile(robot("rrp"), check=False)
    for _ in range(3):
        planar_sweep(Solver(planar_c, robot("planar", 0)), rng.uniform(-3, 3), rng.choice([-1, 1]), True)
        for eps in SWEEP:
            q = rng.uniform(-3, 3, 3)
            q[2] = math.pi - eps
            check("zyy", Solver(zyy_c, robot("zyy", 0)), q, eps == 0.0)
        six_r_sweep(Solver(six_c, robot("6r")), rng.uniform(-3, 3, 6), rng.choice([-1.0, 1.0]))
        for eps in SWEEP:
            q1, q2 = rng.uniform(-3, 3, 2)
            check("rrp", Solver(rrp_c, robot("rrp")), np.array([q1, q2, eps]), eps == 0.0)
            check("rrp", Solver(rrp_c, robot("rrp")), np.array([q1, math.pi / 2 - eps, 0.7]), eps == 0.0)
