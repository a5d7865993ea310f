"""Subproblems: the small closed-form pieces every family is composed of.

Each module states its problem, equation and derivation, and emits plan steps through a
``PlanBuilder``. Vectors are 3×1 sympy matrices whose entries may depend on the pose and on joints
solved earlier; axes are constant unit vectors with the robot's numbers folded in.

Tolerances are relative: ``scale`` is the typical magnitude of the quantities compared (a length for
points, 1 for unit vectors), so the same test works for a watch-sized and a crane-sized robot.
"""

# Relative tolerance under which a magnitude counts as zero (a degenerate, "free joint" case), and
# under which a discriminant written as a sum of squares counts as zero (its square).
DEGENERATE_TOL = 1e-12
# Relative tolerance under which a discriminant counts as zero (two branches meet: singular). A
# discriminant that small is set to exactly zero: the noise in it (a few ε) would otherwise cost
# half the digits of the root (√ε ≈ 1e-8), and hide a free joint that the next step must detect.
TANGENT_TOL = 1e-14
