"""The rotation by an angle about a unit axis, for the runtime code that turns poses (turned.py) and
an SRS arm's shoulder and wrist (arm_angle.py).

Rodrigues: rot(h, θ) = I + sin θ [h]× + (1 − cos θ) [h]×², that is c I + s [h]× + (1 − c) h hᵀ.
"""

import math

# ---- runtime ----


def _rot(h, angle):
    """rot(h, θ) as three rows, h a unit vector."""
    s, c = math.sin(angle), math.cos(angle)
    x, y, z = h
    t = 1.0 - c
    return (
        (c + t * x * x, t * x * y - s * z, t * x * z + s * y),
        (t * x * y + s * z, c + t * y * y, t * y * z - s * x),
        (t * x * z - s * y, t * y * z + s * x, c + t * z * z),
    )
