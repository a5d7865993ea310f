"""Choosing a decomposition: which families solve which joints, from the geometry alone.

The rules, tried in order for the robot's task:

* position tasks (translation3d with 3 joints, translation_xy2d with 2 planar joints): one
  position family places the tool point;
* transform6d with 6 joints whose last three are a spherical wrist: the *wrist-centre split*.
  The wrist centre c (where axes 4, 5, 6 meet) does not move with q4…q6, so
  c = p − R·R_toolᵀ·(t₀ − c₀) is known from the pose; a position family places it with q1…q3, then
  the wrist solves R_w = R₀₃ᵀ·R·R_toolᵀ; with axes 2 ∥ 3 ∥ 4 (UR type), the *three-parallel*
  solution; with axes 1 ∥ 2 ∥ 3 and axes 5 and 6 meeting, the *three parallel base axes* (joint 4
  by projection on them, their turn by the angle of axes 5 and 6, a planar 2R); each also on the
  chain read from the tool to the base;
* position plus an angle about a world axis a (translation_axis_angle4d, and the planar
  translation_xy_orientation3d about z), every revolute axis ∥ a: the *heading split*. The angle
  fixes the chain's rotation rot(a, θ), hence the point on the last revolute axis; the other joints
  place it (a position family: SCARAs) and the last revolute joint takes up the angle. With
  passive joints that cancel the arm's turn (a palletiser's parallelogram): the *level arm*; with
  one revolute joint among slides in any order (an x–y table with a turn, PRP, RPP): the *turn
  among slides* (the angle gives the turn, the slides are linear);
* lookat3d on two revolute joints whose axes meet (a pan-tilt head): the distance to the target,
  then subproblem 2;
* translation_direction5d on five joints whose last two axes meet on the tool's line: the wrist
  centre c = p − L·u, a position family for joints 1–3, subproblem 2 for the wrist; on a yaw, three
  parallel pitches and a roll carrying the tool point (the direction across the roll): the
  *roll-across split* (the yaw, the pitch sum, a planar 2R, the roll);
* direction3d on two revolute joints (a pointing head, a gimbal): subproblem 2;
* ray4d on four joints, two that move the wrist centre in a plane and a two-axis wrist whose centre
  is on the tool's line: the *ray wrist split* (the centre where the target's line crosses that
  plane, a position family, subproblem 2);
* a task on a local point of the tool frame: the same robot with its tool point there.

Anything else gets a ``NoDecomposition`` that says what was looked for and what was found.
"""

from __future__ import annotations

from ..analysis import degeneracy
from ..model import Robot
from ..tasks import TOOL
from .base import Decomposition, Family, NoDecomposition, tool_at
from .direction_wrist import DIRECTION_WRIST
from .free_joint import free_end_joint
from .general_6r import GENERAL_6R, general_6r_decomposition  # noqa: F401 (GENERAL_6R: the fallback's family)
from .heading import HEADING
from .level_arm import LEVEL_ARM
from .look_at import LOOK_AT
from .merged import merged_decomposition
from .orientation import ORIENTATION
from .parallel_base import PARALLEL_BASE
from .pointing import POINTING
from .position_task import PLANAR_POSITION, SPATIAL_POSITION
from .ray_wrist import RAY_WRIST
from .reversal import first_fit
from .roll_across import ROLL_ACROSS
from .three_parallel import THREE_PARALLEL
from .turn_and_slides import TURN_AND_SLIDES
from .wrist_centre import WRIST_CENTRE

# task -> (the families that may solve it, in order; whether each is also tried on the chain read
# from the tool to the base). A new family is one module (match, derive, describe) and one entry here.
RULES: dict[str, tuple[tuple[Family, ...], bool]] = {
    "transform6d": ((WRIST_CENTRE, THREE_PARALLEL, PARALLEL_BASE), True),
    "translation_local_global6d": ((WRIST_CENTRE, THREE_PARALLEL, PARALLEL_BASE), True),
    "lookat3d": ((LOOK_AT,), False),
    "translation_direction5d": ((DIRECTION_WRIST, ROLL_ACROSS), False),
    "direction3d": ((POINTING,), False),
    "ray4d": ((RAY_WRIST,), False),
    "translation3d": ((SPATIAL_POSITION,), False),
    "translation_xy2d": ((PLANAR_POSITION,), False),
    "translation_xy_orientation3d": ((HEADING, TURN_AND_SLIDES), False),
    "translation_axis_angle4d": ((HEADING, TURN_AND_SLIDES), False),
    "rotation3d": ((ORIENTATION,), False),
}


# tasks whose special families are backed by the general 6R eliminant (any six revolute joints)
GENERAL = ("transform6d", "translation_local_global6d")


REDUNDANT = " (redundant: a numeric solver serves this robot)"  # how a refusal of a redundant arm ends


def choose_decomposition(robot: Robot, tol: float, general: bool = True) -> Decomposition:
    """The decomposition of ``robot``'s task, after the degenerate chains are taken care of.

    The generic rank r of the task Jacobian comes first (``analysis.degeneracy``). Joints that act
    only through a sum with an earlier one (coaxial revolute joints, parallel slides) are merged:
    the chain without them is solved, and each dropped joint is held at its free value (status
    'infinite', the dropped joint free). A chain with r below min(n, m) and nothing to merge has no
    closed form here (the families presume a generic arm and would derive a wrong one): the message
    says so with the counting rule. Joints the task does not see at all (a roll about the direction
    the task fixes) are left to the families first, which know some of them (a youBot's roll), and
    dropped the same way when none does.
    """
    deg = degeneracy(robot, tol)
    structural = [mg for mg in deg.merges if mg.keep is not None]
    idle = [mg for mg in deg.merges if mg.keep is None]
    if structural:
        return merged_decomposition(robot, structural, deg, tol, choose_decomposition)
    if deg.degenerate and not idle:
        raise NoDecomposition(f"degenerate chain: {deg.describe()}")
    if idle:
        try:
            return _choose(robot, tol, general)
        except NoDecomposition as exc:
            try:
                return merged_decomposition(robot, idle, deg, tol, choose_decomposition)
            except NoDecomposition:
                if deg.degenerate:
                    raise NoDecomposition(f"degenerate chain: {deg.describe()}; {exc}") from None
                raise exc from None
    return _choose(robot, tol, general)


def _choose(robot: Robot, tol: float, general: bool = True) -> Decomposition:
    """The first rule of the task's row that fits (``RULES``), after the checks every closed form
    needs: n = m, a serial chain, one constraint on the tool frame (a passive joint's chain is a
    palletiser's), a tool point at the frame's origin."""
    task, n = robot.task.kind, robot.dof
    m = robot.task_dimension
    if m < n <= m + 2:  # an end joint held as a free parameter (for n = m + 2 one more: an arm on a track)
        try:
            return free_end_joint(robot, tol, choose_decomposition, general)
        except NoDecomposition as exc:
            raise NoDecomposition(f"{exc}{REDUNDANT}") from None
    if n != m:
        raise NoDecomposition(
            f"{n} joints for a {m}-dimensional task ({task}): closed forms need n = m"
            + (f" (up to two joints held free){REDUNDANT}" if n > m else "")
        )
    if not robot.serial:
        raise NoDecomposition("the chain branches: closed forms need a serial chain")
    if robot.couplings:
        return LEVEL_ARM.decomposition(robot, tol)
    if len(robot.task.constraints) > 1:
        raise NoDecomposition(f"the stacked task {task} has no closed form here")
    c = robot.task.constraints[0]
    if c.link != TOOL:
        raise NoDecomposition(f"{task} on link {c.link + 1}: the closed forms constrain the tool frame")
    if any(c.local_point):  # a point of the tool frame: the same robot with its tool point there
        return choose_decomposition(tool_at(robot, c.local_point), tol, general)
    if task not in RULES:
        raise NoDecomposition(f"no analytic family for task {task}")
    rules, reversible = RULES[task]
    if task not in GENERAL or not general:
        return first_fit(robot, tol, list(rules), reversible)
    try:
        return first_fit(robot, tol, list(rules), reversible)
    except NoDecomposition as special:  # no special family: the general eliminant, if it fits
        try:
            return general_6r_decomposition(robot, tol)
        except NoDecomposition as eliminant:
            raise NoDecomposition(f"{special}; {eliminant}") from None
