"""Subproblems: the small closed-form pieces every family is composed of.

Each module states its problem, equation and derivation, and emits plan steps through a
``PlanBuilder``. Vectors are 3×1 sympy matrices whose entries may depend on the pose and on joints
solved earlier; axes are constant unit vectors with the robot's numbers folded in.

Tolerances are relative: ``scale`` is the typical magnitude of the quantities compared (a length for
points, 1 for unit vectors), so the same test works for a watch-sized and a crane-sized robot.
"""

# Relative tolerance under which a magnitude counts as zero (a degenerate, "free joint" case).
DEGENERATE_TOL = 1e-9
# Relative tolerance under which a discriminant counts as zero (two branches meet: singular).
TANGENT_TOL = 1e-9
