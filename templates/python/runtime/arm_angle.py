"""The arm angle of an SRS arm (after Shimizu et al.): every solution at an arm angle ψ, the arm
angle of a configuration, and the intervals of ψ inside the joint limits in closed form.

Problem: a 7R arm whose axes 1, 2, 3 meet at the shoulder S and axes 5, 6, 7 at the wrist W, each
triple of Euler type (consecutive axes perpendicular), with the elbow joint 4 between. At a pose its
self-motion turns the elbow about the line SW; ψ measures that turn.

Search: along a branch the joints move continuously with ψ inside its feasible arcs, so the
solutions nearest a seed are found arc by arc: the seed's own arm angle (clamped into the arc) and
_ARM_SAMPLES values across it, then golden-section steps between the best one's neighbours; the
closed form at the seed's own value of the free joint joins them (a singular shoulder or wrist).

Derivation (T(q) = E1(q1)⋯E7(q7)·M, axes h_i at q = 0; W0, E0 the wrist and elbow points at q = 0):

* W = p − R·d, d the wrist seen from the tool; where W is at S the arm angle is undefined (the free
  joint's search serves it). E1..E3 turn about S and E5..E7 about W, so only q4
  sets |W − S|: with u = o4 − S, v = W0 − o4, |u + rot(h4, q4)·v|² = |W − S|² is
  α cos q4 + β sin q4 = γ, two roots (the elbow branches).
* The shoulder turns w = E4(q4)·W0 − S onto x = W − S: R03 = rot(x̂, ψ)·R°, R° taking (ŵ, ê) to
  (x̂, ê_ref), ê the elbow E0 − S across ŵ and ê_ref the base axis h1 across x̂: at ψ = 0 the elbow
  lies in the half-plane of SW and h1. With K = [x̂]×, R03(ψ) = A sin ψ + B cos ψ + C,
  A = K·R°, B = −K²·R°, C = (I + K²)·R°.
* Euler angles of R = rot(a, θ1)·rot(b, θ2)·rot(c, θ3), a ⟂ b ⟂ c: aᵀRc = cos(θ2 − φ) with
  φ = atan2(a·(b×c), a·c), so θ2 = φ + σ acos(aᵀRc), σ = ±1 (the branch); subproblem 1 on Rc and
  on Rᵀa gives θ1 = atan2(σ bᵀRc, σ (b×a)ᵀRc) and θ3 = −atan2(−σ aᵀRb, −σ aᵀR(b×c)). The shoulder
  from R03, the wrist from R57 = rot(h4, q4)ᵀ·R03ᵀ·R·R_Mᵀ, which is linear in sin ψ and cos ψ too.
* Each joint on a branch is thus of cosine type (θ = φ + σ acos(m(ψ))) or tangent type
  (θ = ε atan2(n(ψ), d(ψ))), m, n, d of the form α sin ψ + β cos ψ + γ. It is at a limit L where
  m = cos(L − φ), or n cos εL − d sin εL = 0: each at most two roots. With the roots where acos's
  argument is ±1 and where n or d vanish (a tangent type's jump), they cut the circle into arcs on
  each of which the branch is inside the limits or not, as the arc's middle is.
"""

import math

from accept import _acceptable
from axis_rotation import _rot
from free_search import _free_search, _mid_range
from free_values import _free_values, _near_turn
from limits import _expand, _same, _turns
from recovery import _recover
from result import IKResult
from robot_stand_in import _ARM_ANGLE, DOF, FREE_JOINTS, LIMITS, _read_pose, _residual_of
from seed import _distance

# ---- runtime ----

ARM_ANGLE_BRANCHES = ("elbow", "shoulder", "wrist")  # a branch's code: elbow + 2 shoulder + 4 wrist
_ARM_SAMPLES = 8  # samples of each feasible arc for seed=, besides the seed's own arm angle
# radians: two elbow roots closer than this are one (the distance |W − S| is stationary there, so
# the merged root misses the pose by about reach·(1e-7)², far below the acceptance)
_ELBOW_MERGE = 1e-7
_NEAR_SHOULDER = 1e-9  # |W − S| below this times the reach: the arm angle is undefined


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _apply(A, v):
    return tuple(_dot(row, v) for row in A)


def _transpose(A):
    return tuple(zip(*A))


def _times(A, B):
    columns = _transpose(B)
    return tuple(tuple(_dot(row, col) for col in columns) for row in A)


def _unit(v):
    size = math.sqrt(_dot(v, v))
    return None if not size > 0.0 else (v[0] / size, v[1] / size, v[2] / size)


def _across(v, axis, fallbacks):
    """The unit direction of v across the unit `axis` (v less its component along it); where v is
    (nearly) along it, the first fallback direction that is not."""
    for u in (v, *fallbacks):
        k = _dot(u, axis)
        e = _unit((u[0] - k * axis[0], u[1] - k * axis[1], u[2] - k * axis[2]))
        if e is not None and math.sqrt(_dot(u, u)) * 1e-9 < math.sqrt(_dot(u, u) - k * k):
            return e
    return None


def _frame(a, b):
    """The rotation whose columns are a, b, a × b."""
    c = _cross(a, b)
    return ((a[0], b[0], c[0]), (a[1], b[1], c[1]), (a[2], b[2], c[2]))


def _trig_roots(alpha, beta, gamma):
    """The ψ in [−π, π] with α sin ψ + β cos ψ + γ = 0 (none, one at a tangency, or two)."""
    r = math.hypot(alpha, beta)
    if not r > 1e-300 or not abs(gamma) <= r:
        return ()
    centre, half = math.atan2(alpha, beta), math.acos(max(-1.0, min(1.0, -gamma / r)))
    return tuple(math.remainder(centre + sign * half, 2.0 * math.pi) for sign in (1.0, -1.0))


def _elbow_roots(alpha, beta, gamma):
    """The roots of α sin + β cos + γ = 0 as _trig_roots, but where the two are closer than
    _ELBOW_MERGE (a stretched or folded elbow, within rounding: |γ| may pass r by an ulp), one root."""
    r = math.hypot(alpha, beta)
    if not r > 1e-300 or not abs(gamma) <= r * (1.0 + 1e-12):
        return ()
    centre, half = math.atan2(alpha, beta), math.acos(max(-1.0, min(1.0, -gamma / r)))
    if half < _ELBOW_MERGE or math.pi - half < _ELBOW_MERGE:
        return (math.remainder(centre + (0.0 if half < _ELBOW_MERGE else math.pi), 2.0 * math.pi),)
    return tuple(math.remainder(centre + sign * half, 2.0 * math.pi) for sign in (1.0, -1.0))


def _elbows(arm, x):
    """The elbow joint's values that put the wrist at x − S's distance from S."""
    S, W0, o4, h4 = arm["shoulder"], arm["wrist"], arm["elbow_point"], arm["axes"][3]
    u = tuple(o - s for o, s in zip(o4, S))
    v = tuple(w - o for w, o in zip(W0, o4))
    along = _dot(u, h4) * _dot(h4, v)
    alpha, beta = 2.0 * (_dot(u, v) - along), 2.0 * _dot(u, _cross(h4, v))
    gamma = _dot(u, u) + _dot(v, v) + 2.0 * along - _dot(x, x)
    # α cos q4 + β sin q4 + γ = 0, i.e. the roots in ψ of β sin + α cos + γ
    return _elbow_roots(beta, alpha, gamma)


def _wrist_point(values, arm):
    """W = p − R·d: the wrist centre of the target (pose entries r11..r33, px, py, pz)."""
    R = (values[0:3], values[3:6], values[6:9])
    d = arm["wrist_from_tool"]
    return tuple(values[9 + i] - _dot(R[i], d) for i in range(3))


def _arm_frames(values, arm):
    """Per elbow branch at the target: (q4, A, B, C) of R03(ψ) = A sin ψ + B cos ψ + C; one entry
    per root of the elbow's equation (none out of reach)."""
    S, h = arm["shoulder"], arm["axes"]
    x = tuple(w - s for w, s in zip(_wrist_point(values, arm), S))
    x_hat = _unit(x)
    if x_hat is None or not math.sqrt(_dot(x, x)) > _NEAR_SHOULDER * arm["reach"]:
        return []
    e_ref = _across(h[0], x_hat, h[1:3])
    out = []
    for q4 in _elbows(arm, x):
        E4 = _rot(h[3], q4)
        o4, W0 = arm["elbow_point"], arm["wrist"]
        w = tuple(o4[i] + _dot(E4[i], tuple(a - b for a, b in zip(W0, o4))) - S[i] for i in range(3))
        w_hat = _unit(w)
        e = _across(tuple(a - b for a, b in zip(arm["elbow"], S)), w_hat, h[0:3])
        R0 = _times(_frame(x_hat, e_ref), _transpose(_frame(w_hat, e)))
        K = ((0.0, -x_hat[2], x_hat[1]), (x_hat[2], 0.0, -x_hat[0]), (-x_hat[1], x_hat[0], 0.0))
        KR = _times(K, R0)
        KKR = _times(K, KR)
        A = KR
        B = tuple(tuple(-v for v in row) for row in KKR)
        C = tuple(tuple(r + k for r, k in zip(row_r, row_k)) for row_r, row_k in zip(R0, KKR))
        out.append((q4, A, B, C))
    return out


def _linear(A, B, C, left, right):
    """(α, β, γ) of leftᵀ·(A sin ψ + B cos ψ + C)·right."""
    return tuple(_dot(left, _apply(M, right)) for M in (A, B, C))


def _euler_forms(A, B, C, a, b, c, sigma):
    """The three angles of R(ψ) = A sin ψ + B cos ψ + C = rot(a, θ1)·rot(b, θ2)·rot(c, θ3) on the
    branch σ: ("cosine", φ, σ, m, n⁺, d⁺) for θ2 and ("tangent", ε, n, d) for θ1 and θ3, each
    expression as its (α, β, γ). Where a and c line up (θ2 = φ or φ + π) only θ1 ± θ3 is fixed:
    R = rot(a, θ1 ± θ3)·rot(b, θ2), so θ1 + θ3 = atan2(n⁺, d⁺), n⁺ = (a×e)ᵀR w, d⁺ = eᵀR w with
    e = b × a and w = rot(b, −φ)·e (θ1 − θ3 the same of −w)."""
    bxa, bxc = _cross(b, a), _cross(b, c)
    phi = math.atan2(_dot(a, bxc), _dot(a, c))
    m = _linear(A, B, C, a, c)
    w = _apply(_rot(b, -phi), bxa)
    n_sum, d_sum = _linear(A, B, C, _cross(a, bxa), w), _linear(A, B, C, bxa, w)
    n1 = tuple(sigma * v for v in _linear(A, B, C, b, c))
    d1 = tuple(sigma * v for v in _linear(A, B, C, bxa, c))
    n3 = tuple(-sigma * v for v in _linear(A, B, C, a, b))
    d3 = tuple(-sigma * v for v in _linear(A, B, C, a, bxc))
    return ("tangent", 1.0, n1, d1), ("cosine", phi, sigma, m, n_sum, d_sum), ("tangent", -1.0, n3, d3)


def _branch_forms(values, arm, frame, shoulder, wrist):
    """The seven joints of one branch as functions of ψ: ("constant", q4), ("cosine", φ, σ, m) or
    ("tangent", ε, n, d)."""
    q4, A, B, C = frame
    h = arm["axes"]
    R = (values[0:3], values[3:6], values[6:9])
    Rm = arm["tool_rotation"]
    # R57 = R4ᵀ·R03ᵀ·R·R_Mᵀ = Aw sin ψ + Bw cos ψ + Cw
    tail = _times(R, _transpose(Rm))
    R4t = _transpose(_rot(h[3], q4))
    Aw, Bw, Cw = (_times(R4t, _times(_transpose(M), tail)) for M in (A, B, C))
    first = _euler_forms(A, B, C, h[0], h[1], h[2], 1.0 if shoulder == 0 else -1.0)
    last = _euler_forms(Aw, Bw, Cw, h[4], h[5], h[6], 1.0 if wrist == 0 else -1.0)
    return [*first, ("constant", q4), *last]


def _value(form, s, c):
    """A joint's value at sin ψ = s, cos ψ = c; None where a cosine type's argument is past ±1."""
    if form[0] == "constant":
        return form[1]
    if form[0] == "cosine":
        phi, sigma, (alpha, beta, gamma) = form[1:4]
        m = alpha * s + beta * c + gamma
        if not abs(m) <= 1.0 + 1e-12:
            return None
        v = phi + sigma * math.acos(max(-1.0, min(1.0, m)))
        return v if abs(v) <= math.pi else math.remainder(v, 2.0 * math.pi)
    _, epsilon, n, d = form
    return epsilon * math.atan2(n[0] * s + n[1] * c + n[2], d[0] * s + d[1] * c + d[2])


def _branch_at(forms, psi):
    """The joint vector of a branch at ψ (None where it does not exist). Where a triple's first and
    last axes line up (|sin(θ2 − φ)| < 1e-9: atan2 of two vanishing expressions would split their
    angle anyhow), θ1 ± θ3 from the triple's sum form, split evenly."""
    s, c = math.sin(psi), math.cos(psi)
    q = [_value(form, s, c) for form in forms]
    if None in q:
        return None
    for first in (0, 4):
        n, d = forms[first][2:4]
        n, d = n[0] * s + n[1] * c + n[2], d[0] * s + d[1] * c + d[2]
        if n * n + d * d < 1e-18:
            m, n_sum, d_sum = forms[first + 1][3:6]
            sign = 1.0 if m[0] * s + m[1] * c + m[2] > 0.0 else -1.0  # θ1 + θ3 (m = 1) or θ1 − θ3 (m = −1)
            turn = sign * (n_sum[0] * s + n_sum[1] * c + n_sum[2])
            total = math.atan2(turn, sign * (d_sum[0] * s + d_sum[1] * c + d_sum[2]))
            q[first], q[first + 2] = 0.5 * total, sign * 0.5 * total
    return q


def _breakpoints(forms):
    """Every ψ where a joint of the branch can meet a limit, jump, or stop existing."""
    roots = []
    for joint, form in enumerate(forms):
        limits = LIMITS[joint]
        ends = () if limits is None or limits[1] - limits[0] >= 2.0 * math.pi else limits
        if form[0] == "cosine":
            phi, _, (alpha, beta, gamma) = form[1:4]
            for level in (1.0, -1.0, *(math.cos(end - phi) for end in ends)):
                roots += _trig_roots(alpha, beta, gamma - level)
        elif form[0] == "tangent":
            _, epsilon, n, d = form
            roots += _trig_roots(*n) + _trig_roots(*d)
            for end in ends:
                ce, se = math.cos(epsilon * end), math.sin(epsilon * end)
                roots += _trig_roots(*(a * ce - b * se for a, b in zip(n, d)))
    return sorted(set(roots))


def _inside(q):
    return all(_turns(v, j, False, False) for j, v in enumerate(q))


def _feasible_arcs(forms):
    """The intervals [(a, b), ...] of ψ in [−π, π] where the branch exists inside the limits."""
    cuts = [-math.pi, *(r for r in _breakpoints(forms) if -math.pi < r < math.pi), math.pi]
    out = []
    for a, b in zip(cuts, cuts[1:]):
        if b - a < 1e-12:
            continue
        q = _branch_at(forms, 0.5 * (a + b))
        if q is None or not _inside(q):
            continue
        if out and out[-1][1] == a:
            out[-1] = (out[-1][0], b)
        else:
            out.append((a, b))
    return out


def _arm_branches(values, arm):
    """[(code, forms)] of every branch at the target: code = elbow + 2 shoulder + 4 wrist."""
    out = []
    for elbow, frame in enumerate(_arm_frames(values, arm)):
        for shoulder in (0, 1):
            for wrist in (0, 1):
                forms = _branch_forms(values, arm, frame, shoulder, wrist)
                out.append((elbow + 2 * shoulder + 4 * wrist, forms))
    return out


def _arm_angle_of(q, arm):
    """ψ of the joint vector q: the turn about SW from the half-plane of SW and h1 to the elbow."""
    S, h = arm["shoulder"], arm["axes"]
    R03 = _times(_times(_rot(h[0], q[0]), _rot(h[1], q[1])), _rot(h[2], q[2]))
    o4, W0 = arm["elbow_point"], arm["wrist"]
    E4 = _rot(h[3], q[3])
    w = tuple(o4[i] + _dot(E4[i], tuple(a - b for a, b in zip(W0, o4))) - S[i] for i in range(3))
    x_hat, w_hat = _unit(_apply(R03, w)), _unit(w)
    if x_hat is None:
        return 0.0
    e_ref = _across(h[0], x_hat, h[1:3])
    e = _apply(R03, _across(tuple(a - b for a, b in zip(arm["elbow"], S)), w_hat, h[0:3]))
    return math.atan2(_dot(x_hat, _cross(e_ref, e)), _dot(e_ref, e))


def _nearest_on_arcs(forms, arcs, seed, psi_seed, weights):
    """The joint vector of a branch nearest `seed` over its arcs (None where it has none)."""
    best = (math.inf, None, None)

    def distance_at(psi):
        q = _branch_at(forms, psi)
        if q is None:
            return math.inf, None
        q = _near_turn(q, seed)
        return _distance(q, seed, weights), q

    for a, b in arcs:
        step = (b - a) / _ARM_SAMPLES
        trials = [min(max(psi_seed, a), b)] + [a + step * (k + 0.5) for k in range(_ARM_SAMPLES)]
        for psi in trials:
            d, q = distance_at(psi)
            if q is not None and (best[1] is None or d < best[0]):  # the first where distances overflow
                best = (d, q, (max(a, psi - step), min(b, psi + step)))
    if best[1] is None:
        return None
    lo, hi = best[2]
    ratio = 0.6180339887498949  # (√5 − 1) / 2: golden-section steps in the bracket
    x1, x2 = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
    (f1, q1), (f2, q2) = distance_at(x1), distance_at(x2)
    for _ in range(60):
        if not hi - lo > 1e-7:  # radians, as the search over the free joint
            break
        if f1 <= f2:
            hi, x2, f2, q2 = x2, x1, f1, q1
            x1 = hi - ratio * (hi - lo)
            f1, q1 = distance_at(x1)
        else:
            lo, x1, f1, q1 = x1, x2, f2, q2
            x2 = lo + ratio * (hi - lo)
            f2, q2 = distance_at(x2)
    for d, q in ((f1, q1), (f2, q2)):
        if d < best[0]:
            best = (d, q, None)
    return best[1]


def _judged(values, qs, all_turns, ignore_limits, seed=None):
    """The joint vectors qs judged on their own fk (polished where needed) and expanded into the
    limits; each turn nearest `seed` when one is given."""
    padded = values + (0.0,) * len(FREE_JOINTS)  # the closed form's inputs: the free values unread
    found, solutions, unique = [], [], []
    for q in qs:  # branches that meet (an elbow or a triple at its end) give one vector twice
        if not any(_same(q, other, False) for other in unique):
            unique.append(q)
    for q in unique:
        _recover(found, q, False, (False,) * DOF, padded)
    for q, _, _ in found:
        for candidate in _expand(q, all_turns, ignore_limits):
            if candidate != q and not _acceptable(*_residual_of(candidate, padded), False):
                continue  # a turn or a clamp into the limits moved it off the pose
            solutions.append(candidate if seed is None or all_turns else _near_turn(candidate, seed))
    return solutions


def _arm_angle_search(values, seed, all_turns, ignore_limits, solve_at, weights, onto):
    """IKResult of the solutions nearest `seed` (default mid-range), one a branch, searched over the
    arm angle inside each branch's feasible arcs (closed form: no window is missed); status
    'infinite', the free joint named as by _free_search. Where the arm angle is undefined (the
    wrist at the shoulder), _free_search over the free joint."""
    if all_turns:  # every turn of every solution: the samples over the free joint
        return _free_search(values, seed, all_turns, ignore_limits, solve_at, weights, onto)
    seed = _mid_range() if seed is None else list(_free_values(seed, DOF, "seed"))
    branches = _arm_branches(values, _ARM_ANGLE)
    if not branches:
        x = tuple(w - s for w, s in zip(_wrist_point(values, _ARM_ANGLE), _ARM_ANGLE["shoulder"]))
        if not math.sqrt(_dot(x, x)) > _NEAR_SHOULDER * _ARM_ANGLE["reach"]:
            return _free_search(values, seed, all_turns, ignore_limits, solve_at, weights, onto)
        return IKResult([], "none", False, [], None)
    psi_seed = _arm_angle_of(seed, _ARM_ANGLE)
    nearest = []
    for _, forms in branches:
        arcs = [(-math.pi, math.pi)] if ignore_limits else _feasible_arcs(forms)
        q = _nearest_on_arcs(forms, arcs, seed, psi_seed, weights)
        if q is not None:
            nearest.append(q)
    solutions = _judged(values, nearest, False, ignore_limits, seed)  # each turn nearest the seed
    # and the closed form at the seed's own free value: where a shoulder or wrist is singular along
    # the arm angle (two of its axes lined up) only the sum of their angles is fixed at ψ, and the
    # seed's split of it lies there
    (joint,) = FREE_JOINTS
    own = solve_at(values + (seed[joint],), False, ignore_limits).solutions
    solutions += [_near_turn(s, seed) for s in own]
    solutions.sort(key=lambda s: _distance(s, seed, weights))
    kept = []
    for s in solutions:  # the nearer of two that are one solution
        if not any(_same(s, other, False) for other in kept):
            kept.append(s)
    if not kept:
        return IKResult([], "none", False, [], None)
    return IKResult(kept, "infinite", False, list(FREE_JOINTS), kept[0])


_seed_search = _arm_angle_search  # an SRS arm's seed= searches over its arm angle


def arm_angle(q):
    """The arm angle ψ of the joint vector q: the turn about the line from the shoulder to the wrist
    from the half-plane of that line and axis 1 to the elbow, in [−π, π]."""
    return _arm_angle_of(_free_values(() if q is None else q, DOF, "q"), _ARM_ANGLE)


def solve_arm_angle(pose, psi, *, all_turns=False, ignore_limits=False):
    """Every solution of `pose` at the arm angle `psi` (up to 8: elbow, shoulder and wrist branches),
    each judged on its own fk and inside the limits, as a list of joint vectors."""
    values = _read_pose(pose)
    (psi,) = _free_values((psi,), 1, "psi")
    qs = [_branch_at(forms, psi) for _, forms in _arm_branches(values, _ARM_ANGLE)]
    return _judged(values, [q for q in qs if q is not None], all_turns, ignore_limits)


def arm_angle_ranges(pose):
    """{branch code: [(a, b), ...]}: the intervals of the arm angle in [−π, π] where that branch
    exists inside the joint limits, their ends in closed form (roots of α sin ψ + β cos ψ + γ = 0);
    code = elbow + 2 shoulder + 4 wrist (ARM_ANGLE_BRANCHES). An interval across ±π comes as two."""
    values = _read_pose(pose)
    ranges = {code: _feasible_arcs(forms) for code, forms in _arm_branches(values, _ARM_ANGLE)}
    return {code: arcs for code, arcs in ranges.items() if arcs}
