"""The result of solve_all: the solutions and what kind of set they form."""

# ---- runtime ----


class IKResult:
    """All solutions of one pose, with what kind of set they form."""

    __slots__ = ("solutions", "status", "singular", "free_joints", "representative", "branch_of", "ranges_of")

    def __init__(self, solutions, status, singular, free_joints, representative, branch_of=None):
        self.solutions = solutions
        self.status = status
        self.singular = singular
        self.free_joints = free_joints
        self.representative = representative
        self.branch_of = branch_of  # q -> its branch (a closed form's), or None
        self.ranges_of = None  # () -> a redundant arm's free_ranges at this pose (set by its solve_all)

    @property
    def branches(self):
        """Per solution, in order, the closed form's option at each of BRANCHES (a tuple), or None
        where no candidate lies there; None for a numeric solver's solutions (none: [])."""
        if self.branch_of is None:
            return [] if not self.solutions else None
        return [self.branch_of(q) for q in self.solutions]

    @property
    def free_ranges(self):
        """A redundant arm's: the intervals [(a, b), ...] of the free joint's values where the pose has
        a solution inside the limits (per free joint with two; the module's free_ranges(T), computed
        when read); None for other arms."""
        return None if self.ranges_of is None else self.ranges_of()

    def __repr__(self):
        return (
            f"IKResult(status={self.status!r}, solutions={len(self.solutions)}, singular={self.singular}, "
            f"free_joints={self.free_joints})"
        )
