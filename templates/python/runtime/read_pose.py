"""Reading a pose: the one rule of both backends for what a 4x4 pose may be.

Entries are real numbers (float, int, a numpy real scalar or array, a Fraction or Decimal; never a
string or a complex number), finite, with last row [0, 0, 0, 1]. Where the task reads the rotation,
its block must be orthonormal within 1e-6 and a rotation (determinant +1); it is then replaced by the
nearest rotation (two Newton steps of the polar decomposition), so that a pose off by rounding loses
no solution.
"""

import math

# ---- runtime ----

_REAL_KINDS = ("i", "u", "f")  # numpy dtype kinds of real numbers (a boolean is not one)


def _real(value, what, expected="a 4x4 matrix of real numbers"):
    """A real number as a float (int, float, a numpy real scalar, a Fraction or Decimal); else ValueError.

    Strings, booleans, complex numbers and other objects are refused, never parsed or cut to their
    real part.
    """
    if type(value) is not float:
        kind = getattr(getattr(value, "dtype", None), "kind", None)
        real = kind in _REAL_KINDS or (kind is None and hasattr(type(value), "__float__"))
        if not real or isinstance(value, bool):
            raise ValueError(f"{what}: expected {expected}, got {type(value).__name__}")
        try:
            value = float(value)
        except OverflowError:
            raise ValueError(f"{what}: entries must be finite numbers") from None
    return value


def _matrix(pose, what):
    """The 4x4 entries of `pose` as rows of floats: nested sequences, or a numpy array of a real
    dtype (np.matrix too; a masked array only without masked entries). The one rule of both backends."""
    if type(pose) is list and len(pose) == 4:  # the usual case: four lists of four floats
        rows = [row[:] for row in pose if type(row) is list and len(row) == 4]
        if len(rows) == 4 and all(type(v) is float for row in rows for v in row):
            return rows
    if hasattr(pose, "dtype"):
        if getattr(pose.dtype, "kind", None) not in _REAL_KINDS:
            raise ValueError(f"{what}: expected a 4x4 matrix of real numbers, got dtype {pose.dtype}")
        if getattr(pose, "mask", None) is not None and pose.mask is not False and pose.mask.any():
            raise ValueError(f"{what}: masked entries are not numbers")
        if getattr(pose, "shape", None) != (4, 4):
            raise ValueError(f"{what}: expected a 4x4 matrix, got shape {getattr(pose, 'shape', None)}")
        pose = pose.tolist()
    if isinstance(pose, (str, bytes)):
        raise ValueError(f"{what}: expected a 4x4 matrix of real numbers")
    try:
        if len(pose) != 4 or any(isinstance(row, (str, bytes)) or len(row) != 4 for row in pose):
            raise IndexError
        return [[_real(v, what) for v in row] for row in pose]
    except (TypeError, IndexError, KeyError):
        raise ValueError(f"{what}: expected a 4x4 matrix of numbers") from None


def _read_rows(pose, what):
    """The rows of a pose with finite entries and last row [0, 0, 0, 1]; else ValueError."""
    rows = _matrix(pose, what)
    a, b, c, d = rows
    if not math.isfinite(sum(a) + sum(b) + sum(c) + sum(d)) and not all(
        math.isfinite(v) for row in rows for v in row
    ):
        raise ValueError(f"{what}: entries must be finite numbers")
    if max(abs(d[0]), abs(d[1]), abs(d[2]), abs(d[3] - 1.0)) > 1e-9:
        raise ValueError(f"{what}: the last row must be [0, 0, 0, 1]")
    return rows


def _rotation_checked(rows, what):
    """The rotation block of `rows` checked (orthonormal within 1e-6, determinant +1) and replaced, in
    place, by the nearest rotation: R <- R (3I - R^T R) / 2 twice takes an error of 1e-6 below 1e-18."""
    (r11, r12, r13, _), (r21, r22, r23, _), (r31, r32, r33, _) = rows[0], rows[1], rows[2]
    worst = max(  # the largest deviation of R^T R from I
        abs(r11 * r11 + r21 * r21 + r31 * r31 - 1.0),
        abs(r12 * r12 + r22 * r22 + r32 * r32 - 1.0),
        abs(r13 * r13 + r23 * r23 + r33 * r33 - 1.0),
        abs(r11 * r12 + r21 * r22 + r31 * r32),
        abs(r11 * r13 + r21 * r23 + r31 * r33),
        abs(r12 * r13 + r22 * r23 + r32 * r33),
    )
    if worst > 1e-6:
        raise ValueError(f"{what}: the rotation block is not orthonormal")
    if r11 * (r22 * r33 - r23 * r32) - r12 * (r21 * r33 - r23 * r31) + r13 * (r21 * r32 - r22 * r31) < 0.0:
        raise ValueError(f"{what}: the rotation block is a reflection (determinant -1)")
    if worst <= 1e-14:
        return  # a rotation to rounding already: the steps would not move it
    R = [row[:3] for row in rows[:3]]
    for _ in range(2):
        G = [[R[0][i] * R[0][j] + R[1][i] * R[1][j] + R[2][i] * R[2][j] for j in range(3)] for i in range(3)]
        R = [
            [0.5 * sum(R[i][k] * ((3.0 if k == j else 0.0) - G[k][j]) for k in range(3)) for j in range(3)]
            for i in range(3)
        ]
    for k in range(3):
        rows[k][:3] = R[k]


def _entries(rows):
    """The 12 entries r11..r33, px, py, pz of a pose's rows."""
    (r11, r12, r13, px), (r21, r22, r23, py), (r31, r32, r33, pz) = rows[0], rows[1], rows[2]
    return r11, r12, r13, r21, r22, r23, r31, r32, r33, px, py, pz


def _joint_values(q, count, what="q"):
    """A joint vector as a list of `count` finite floats (a sequence or a numpy array of real
    numbers, the rule of ``_real``); else ValueError naming `what`."""
    if q is None or isinstance(q, (str, bytes, set, frozenset, dict)) or not hasattr(q, "__len__"):
        raise ValueError(f"{what}: expected {count} joint values")
    if len(q) != count:
        raise ValueError(f"{what}: expected {count} joint values, got {len(q)}")
    values = [_real(v, what, f"{count} real numbers") for v in q]
    if not all(math.isfinite(v) for v in values):
        raise ValueError(f"{what}: joint values must be finite numbers")
    return values
