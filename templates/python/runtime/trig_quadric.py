"""The runtime root finder of A cos²θ + B cos θ sin θ + C sin²θ + D cos θ + E sin θ + F = 0.

With t = tan(θ/2) the equation times (1 + t²)² is a quartic in t, whose real roots are bracketed
between the real roots of its derivative (recursively) and finished by Newton steps inside the
bracket; θ = π is a root where the quartic's leading coefficient vanishes. A critical point where
|f| is below _TANGENCY times the coefficients' size counts as a (double) root.
"""

import math

from robot_stand_in import _TANGENCY, _TWO_PI

# ---- runtime ----


def _poly_value(c, x):
    """c[0] x^n + ... + c[n] and its derivative, by Horner's rule."""
    value, slope = 0.0, 0.0
    for a in c:
        slope = slope * x + value
        value = value * x + a
    return value, slope


def _poly_real_roots(c):
    """(the real roots, the real roots of the derivative) of c[0] x^n + ... + c[n] (c[0] != 0,
    n <= 4), ascending.

    Between consecutive real roots of the derivative the polynomial is monotone: each interval with a
    sign change holds one root, found by Newton steps kept inside the bracket by bisection. (A double
    root has no sign change: the caller tests the derivative's roots for tangency.)
    """
    n = len(c) - 1
    if n == 1:
        return [-c[1] / c[0]], []
    critical = _poly_real_roots([a * (n - i) for i, a in enumerate(c[:-1])])[0]
    bound = 1.0 + max(abs(a / c[0]) for a in c[1:])  # Cauchy: every root lies inside
    points = [-bound] + [x for x in critical if -bound < x < bound] + [bound]
    roots = []
    for lo, hi in zip(points, points[1:]):
        f_lo, f_hi = _poly_value(c, lo)[0], _poly_value(c, hi)[0]
        if f_lo == 0.0 or (f_lo > 0.0) == (f_hi > 0.0):
            continue
        x = 0.5 * (lo + hi)
        for _ in range(100):
            f, df = _poly_value(c, x)
            if f == 0.0:
                break
            if (f > 0.0) == (f_lo > 0.0):
                lo = x
            else:
                hi = x
            step = x - f / df if df != 0.0 else lo - 1.0
            x_next = step if lo < step < hi else 0.5 * (lo + hi)
            if abs(x_next - x) <= 1e-16 * max(1.0, abs(x)):
                x = x_next
                break
            x = x_next
        roots.append(x)
    return sorted(roots), critical


def _trig_quadric_roots(A, B, C, D, E, F):
    """The angles in [-pi, pi] with A cos^2 + B cos sin + C sin^2 + D cos + E sin + F = 0, ascending,
    padded with NaN to four (generic runtime code, the same for every robot).

    With t = tan(theta/2), (1 + t^2)^2 times the equation is a quartic in t; theta = pi is a root where
    its leading coefficient vanishes. Each root is finished by Newton steps on the equation in theta.
    """
    quartic = [A - D + F, 2.0 * (E - B), 4.0 * C - 2.0 * A + 2.0 * F, 2.0 * (B + E), A + D + F]
    scale = max(abs(a) for a in quartic)
    if not (scale > 0.0 and math.isfinite(scale)):
        return math.nan, math.nan, math.nan, math.nan
    c = [a / scale for a in quartic]
    size = abs(A) + abs(B) + abs(C) + abs(D) + abs(E) + abs(F)

    def f(theta):
        co, si = math.cos(theta), math.sin(theta)
        return A * co * co + B * co * si + C * si * si + D * co + E * si + F

    angles = []
    if abs(c[0]) <= 1e-12:
        angles.append(math.pi)
        while len(c) > 1 and abs(c[0]) <= 1e-12:
            c = c[1:]
    if len(c) > 1:
        roots, critical = _poly_real_roots(c)
        found = [2.0 * math.atan(t) for t in roots]
        # A tangency (double root) has no sign change: a critical point where f vanishes to the
        # coefficients' rounding, judged in theta (in t the quartic's own rounding grows as (1 + t^2)^2),
        # is a root when no root was found next to it; where f vanishes exactly there, the two roots
        # next to it are the halves of a double root split by rounding, and it replaces them.
        for t in critical:
            theta = 2.0 * math.atan(t)
            value = abs(f(theta))
            near = [r for r in found if abs(math.remainder(r - theta, _TWO_PI)) <= 1e-5]
            if value <= _TANGENCY * size and not near:
                angles.append(theta)
            elif value <= 1e-14 * size and near:
                angles.append(theta)
                found = [r for r in found if r not in near]
        angles += found
    finished = []
    for theta in angles:
        for _ in range(2):  # Newton on f itself, a step kept only when it lowers |f|
            co, si = math.cos(theta), math.sin(theta)
            value = f(theta)
            df = 2.0 * (C - A) * si * co + B * (co * co - si * si) - D * si + E * co
            if df == 0.0 or abs(value) <= 1e-16 * size:
                break
            trial = theta - value / df
            if abs(f(trial)) >= abs(value):
                break
            theta = trial
        theta = math.remainder(theta, _TWO_PI)
        if all(abs(math.remainder(theta - other, _TWO_PI)) > 1e-7 for other in finished):
            finished.append(theta)  # a double root (or one found twice) counts once
    best = []  # by |f|; a candidate next to a far better one is that root's shadow, not a root
    for theta in sorted(finished, key=lambda theta: abs(f(theta))):
        if all(
            abs(math.remainder(theta - other, _TWO_PI)) > 1e-5
            or abs(f(theta)) <= 1e3 * abs(f(other)) + 1e-15 * size
            for other in best
        ):
            best.append(theta)
    best = sorted(best[:4])  # the best four, in order
    return tuple(best + [math.nan] * (4 - len(best)))
