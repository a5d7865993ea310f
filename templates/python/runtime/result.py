"""The result of solve_all: the solutions and what kind of set they form."""

# ---- runtime ----


class IKResult:
    """All solutions of one pose, with what kind of set they form."""

    __slots__ = ("solutions", "status", "singular", "free_joints", "representative")

    def __init__(self, solutions, status, singular, free_joints, representative):
        self.solutions = solutions
        self.status = status
        self.singular = singular
        self.free_joints = free_joints
        self.representative = representative

    def __repr__(self):
        return (
            f"IKResult(status={self.status!r}, solutions={len(self.solutions)}, singular={self.singular}, "
            f"free_joints={self.free_joints})"
        )
