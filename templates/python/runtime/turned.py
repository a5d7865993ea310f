"""Target poses moved rigidly by a turn about a line: the family scan of a snapped model turns an end
joint's line (recovery.py), a doubting root finder's solver moves the target a little (nearby.py)."""

from axis_rotation import _rot

# ---- runtime ----


def _turned_pose(values, side, axis, point, angle):
    """The target poses moved by the rotation E by `angle` about the line (axis, point):
    E·T ("base": the line in the base frame) or T·E ("tool": in the task frame of a single target)."""
    R = _rot(axis, angle)
    shift = [p - sum(R[i][k] * point[k] for k in range(3)) for i, p in enumerate(point)]  # E·x = R·x + shift
    out = []
    for b in range(0, len(values) - len(values) % 12, 12):
        A = [values[b + 3 * i : b + 3 * i + 3] for i in range(3)]
        p = values[b + 9 : b + 12]
        if side == "base":
            A = [[sum(R[i][k] * A[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
            p = [sum(R[i][k] * p[k] for k in range(3)) + shift[i] for i in range(3)]
        else:
            p = [sum(A[i][k] * shift[k] for k in range(3)) + p[i] for i in range(3)]
            A = [[sum(A[i][k] * R[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
        out += [v for row in A for v in row] + list(p)
    return out + list(values[len(out) :])  # a redundant arm's free values ride along
