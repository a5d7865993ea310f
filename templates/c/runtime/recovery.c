/* Recovery on a snapped model: candidates next to folds and families are never dropped. The closed
 * form is derived on the snapped model (axes rounded to exactly parallel or intersecting); next to
 * a fold a candidate may stall or slide to the other solution of a near double root, and a family of
 * the snapped model may be isolated solutions of the true one. emit() follows each candidate onto
 * the true model: target correction, starts either side of a fold, starts along a failed family. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* The unit joint direction v that J (at q) moves least; a redundant arm's free joints do not move
 * (their columns made stiff, then their components dropped). */
static void weak_direction(const double *q, const double *in, double J[ROWS][DOF], double *v)
{
    double f[FK], V[1][DOF], stiff[ROWS][DOF], size = 0.0;
    fk_jacobian(q, in, f, J);
    for (int row = 0; row < ROWS; ++row)
        for (int k = 0; k < DOF; ++k) stiff[row][k] = FREE_MASK >> k & 1 ? 1e8 * J[row][k] : J[row][k];
    weak_directions(stiff, 1, V);
    for (int k = 0; k < DOF; ++k) {
        v[k] = FREE_MASK >> k & 1 ? 0.0 : V[0][k];
        size += v[k] * v[k];
    }
    for (int k = 0; k < DOF && size > 0.0; ++k) v[k] /= sqrt(size);
}

/* The error's component on u at s + t v. */
static double error_along(const double *s, const double *v, double t, const double *u, const double *in)
{
    double q[DOF], f[FK], e[ROWS], total = 0.0;
    for (int k = 0; k < DOF; ++k) q[k] = s[k] + t * v[k];
    fk_flat(q, f);
    task_error(f, in, e);
    for (int k = 0; k < ROWS; ++k) total += u[k] * e[k];
    return total;
}

/* Two starts either side of a fold at s (a least-squares stall or a near double root). Along the
 * weakest direction v the error's component on u = Jv/|Jv| is e(t) ~ a + c t + b t^2/2 (a at s, c and
 * b by central differences): its roots t = (-c +- sqrt(c^2 - 2ab))/b, or with no real root the
 * points sqrt|c^2 - 2ab|/|b| either side of the vertex -c/b. Returns how many (|t| < 1). */
static int fold_seeds(const double *s, const double *in, double seeds[2][DOF])
{
    double J[ROWS][DOF], v[DOF], u[ROWS], norm = 0.0, a, b, c, plus, minus;
    const double h = 1e-3;
    int n = 0;
    weak_direction(s, in, J, v);
    for (int k = 0; k < ROWS; ++k) {
        u[k] = 0.0;
        for (int j = 0; j < DOF; ++j) u[k] += J[k][j] * v[j];
        norm += u[k] * u[k];
    }
    norm = norm > 0.0 ? sqrt(norm) : 1e-300;
    for (int k = 0; k < ROWS; ++k) u[k] /= norm;
    a = error_along(s, v, 0.0, u, in);
    plus = error_along(s, v, h, u, in);
    minus = error_along(s, v, -h, u, in);
    b = (plus + minus - 2.0 * a) / (h * h);
    c = (plus - minus) / (2.0 * h);
    if (b == 0.0 || b != b) return 0;
    {
        const double centre = -c / b, half = sqrt(fabs(c * c - 2.0 * a * b)) / fabs(b);
        const double ts[2] = { centre + half, centre - half };
        for (int i = 0; i < 2; ++i)
            if (fabs(ts[i]) < 1.0) {
                for (int k = 0; k < DOF; ++k) seeds[n][k] = s[k] + ts[i] * v[k];
                ++n;
            }
    }
    return n;
}

/* Starts an eighth of a turn apart along the weakest direction of s: a family of the snapped model
 * that the true model does not have keeps its isolated solutions somewhere along it. */
static void weak_seeds(const double *s, const double *in, double seeds[7][DOF])
{
    static const double turns[7] = { -3.0, -2.0, -1.0, 1.0, 2.0, 3.0, 4.0 };
    double J[ROWS][DOF], v[DOF], top = 0.0;
    weak_direction(s, in, J, v);
    for (int k = 0; k < DOF; ++k) top = fabs(v[k]) > top ? fabs(v[k]) : top;
    for (int i = 0; i < 7; ++i)
        for (int k = 0; k < DOF; ++k) seeds[i][k] = s[k] + turns[i] * (0.25 * PI / (top > 0.0 ? top : 1.0)) * v[k];
}

/* max |a_k - b_k| over the joints, a revolute joint's difference taken modulo 2 pi. */
static double gap(const double *a, const double *b)
{
    double top = 0.0;
    for (int k = 0; k < DOF; ++k) {
        const double d = revolute[k] ? fabs(remainder(a[k] - b[k], TWO_PI)) : fabs(a[k] - b[k]);
        top = d > top || d != d ? d : top;
    }
    return top;
}

static void closed_form(ik_sink *sink, const double *in);

/* q's branch of the closed form, solved again on the true model by target correction:
 *     T_(k+1) = T_k + (T - f(q_k)),  q_(k+1) = the candidate at T_(k+1) nearest q_k,  T_0 = T
 * (f the true fk). The snapped model reaches T_k at q_k exactly, so each step takes its error at q_k
 * off the target, and the branch stays q's where a polish may slide to the other solution of a near
 * double root. Returns 1 with q corrected, 0 when the branch ends or the steps do not converge. */
static int corrected(const double *in, double *q)
{
    double target[INPUTS], f[FK], position, rotation;
    ik_sink near;
    for (int k = 0; k < INPUTS; ++k) target[k] = in[k]; /* a redundant arm's free values ride along */
    for (int step = 0; step < CORRECTIONS; ++step) {
        fk_flat(q, f);
        residual(f, in, &position, &rotation);
        if (acceptable(position, rotation, 0)) return 1;
        for (int k = 0; k < 12 * TARGETS; ++k) target[k] += in[k] - f[value_entry[k]];
        sink_init(&near, target, 0, 0, 0);
        near.nearest_to = q;
        closed_form(&near, target);
        if (!(near.nearest_gap < HUGE_VAL)) return 0;
        for (int k = 0; k < DOF; ++k) q[k] = revolute[k] ? wrap(near.nearest[k]) : near.nearest[k];
    }
    residual_of(q, in, &position, &rotation);
    return acceptable(position, rotation, 1);
}

#define SCAN 24        /* turns of an end joint per revolution when a failed family is scanned */
#define SCAN_STEPS 300 /* polishing steps at most from each start of the scan */
#define HELD_STEPS 8   /* polishing steps with the turned joint held, per point of the scan */
static void family_scan(ik_sink *s, const double *at, int *recovered);

static void accept_seed(ik_sink *s, const double *seed, int singular, int free_mask, int *accepted)
{
    double q[DOF];
    int is_new;
    for (int k = 0; k < DOF; ++k) q[k] = seed[k];
    *accepted |= accept(s, q, singular, free_mask, SAME_RECOVERED, &is_new);
}

/* One candidate of the closed form, never dropped while the true model has a solution near it. The
 * closed form is derived on the snapped model: next to a fold its candidate may stall (a double root
 * the polish cannot split, a branch the snapped discriminant lost), and a free family of the snapped
 * model may be isolated solutions of the true one. Such a candidate is recovered from starts either
 * side of the fold, or along the family. */
static void emit(ik_sink *s, const double *candidate, int singular, int free_mask)
{
    double q[DOF], at[DOF], position, rotation, seeds[7][DOF];
    int is_new, ok, recovered = 0, n;
    if (s->nearest_to) { /* a target-correction or scan step: keep the candidate nearest its vector */
        const double d = gap(candidate, s->nearest_to);
        if (s->family_only && !free_mask) return;
        if (d < s->nearest_gap)
            for (int k = 0; k < DOF; ++k) s->nearest[k] = candidate[k];
        s->nearest_gap = d < s->nearest_gap ? d : s->nearest_gap;
        return;
    }
#if APPROXIMATE
    count_emitted(s, candidate);
#endif
    for (int k = 0; k < DOF; ++k) q[k] = revolute[k] ? wrap(candidate[k]) : candidate[k];
    residual_of(q, s->in, &position, &rotation);
    if (!(relative(position, rotation) <= POLISH_CAP)) return; /* no solution near this branch */
    for (int k = 0; k < DOF; ++k) at[k] = q[k];
    ok = accept(s, at, singular, free_mask, s->same, &is_new);
    if (!ok || gap(at, q) > MOVED) {
        /* the polish failed, or went far enough to have reached a neighbouring solution: follow q's
         * own branch onto the true model */
        double c[DOF];
        int fresh;
        for (int k = 0; k < DOF; ++k) c[k] = q[k];
        if (corrected(s->in, c) && accept(s, c, singular, free_mask, s->same, &fresh) && !ok) {
            for (int k = 0; k < DOF; ++k) at[k] = c[k];
            ok = 1;
        }
    }
    if (ok && (free_mask || (is_new && !singular))) return; /* the common case */
    if (!ok) finish(at, s->in, &position, &rotation);
    if (free_mask) { /* the family failed: its true solutions are isolated, and singular */
        weak_seeds(at, s->in, seeds);
        for (int i = 0; i < 7; ++i) accept_seed(s, seeds[i], 1, 0, &recovered);
        if (!recovered) family_scan(s, at, &recovered);
        return;
    }
    n = fold_seeds(at, s->in, seeds);
    if (singular) n += fold_seeds(q, s->in, seeds + n);
    for (int i = 0; i < n; ++i) accept_seed(s, seeds[i], singular, free_mask, &recovered);
    if (!ok && !recovered) {
        weak_seeds(at, s->in, seeds);
        for (int i = 0; i < 7; ++i) accept_seed(s, seeds[i], 1, free_mask, &recovered);
    }
}
