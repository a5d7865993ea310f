/* Acceptance: a candidate is wrapped, judged on the fk of the vector itself (sin and cos of its joint
 * values, never the closed form's own intermediate values), polished when it is above the polish
 * level, kept unless it repeats a solution found already, and expanded into the limits. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* The task residual of the joint vector q itself: fk from sin(q) and cos(q), never from the closed
 * form's own intermediate values, so only the configuration actually returned is judged. */
static void residual_of(const double *q, const double *in, double *position, double *rotation)
{
    double s[DOF], c[DOF], f[FK];
    sin_cos_many(q, s, c, DOF);
    CHECK_WALK(q, s, c, f);
    residual(f, in, position, rotation);
}

/* Written so that NaN and overflow fail: every comparison with NaN is false. */
static int acceptable(double position, double rotation, int flagged)
{
    return (position <= ACCEPT_POSITION && rotation <= ACCEPT_ROTATION)
           || (ACCEPT_SINGULAR > 1.0 && flagged && badness(position, rotation) <= ACCEPT_SINGULAR);
}

/* v accepted on its own fk, unless it is q (already accepted) to the last bit. */
static int accepted_as(const double *v, const double *q, const double *in, int flagged)
{
    double position, rotation;
    int k = 0;
    while (k < DOF && v[k] == q[k]) ++k;
    if (k == DOF) return 1;
    residual_of(v, in, &position, &rotation);
    return acceptable(position, rotation, flagged);
}

/* q wrapped, polished on the exact fk if it is not exact, wrapped again; the residual is that of the
 * vector itself. Returns 1 when it was polished. */
static int finish(double *q, const double *in, double *position, double *rotation)
{
    for (int k = 0; k < DOF; ++k) q[k] = revolute[k] ? wrap(q[k]) : q[k];
    residual_of(q, in, position, rotation);
    if (*position <= POLISH_POSITION && *rotation <= POLISH_ROTATION) return 0;
    polish(q, in, position, rotation, POLISH_STEPS, FREE_MASK);
    if (!(*position <= POLISH_POSITION && *rotation <= POLISH_ROTATION) && badness(*position, *rotation) <= 1e3)
        polish(q, in, position, rotation, POLISH_STEPS, FREE_MASK); /* next to the pose but stalled: once more, afresh */
    for (int k = 0; k < DOF; ++k) q[k] = revolute[k] ? wrap(q[k]) : q[k];
    residual_of(q, in, position, rotation);
    return 1;
}

/* Two accepted vectors next to a (near) double root are one solution when the point halfway between
 * them meets the pose too: they lie in one valley of the residual, not on two sides of a ridge (two
 * true solutions of a fold). Only looser than SAME apart, at most 1e-2. */
static int one_valley(const double *a, const double *b, const double *in, double tol)
{
    double middle[DOF], position, rotation;
    if (tol <= SAME || !same_within(a, b, 0, 1e-2)) return 0;
    for (int k = 0; k < DOF; ++k) middle[k] = 0.5 * (a[k] + (revolute[k] ? a[k] + remainder(b[k] - a[k], TWO_PI) : b[k]));
    residual_of(middle, in, &position, &rotation);
    return acceptable(position, rotation, 1);
}

/* q, which meets the pose, kept unless it is one found already (within tol); *is_new when it was kept. */
static void keep(ik_sink *s, const double *q, int singular, int free_mask, int polished, double tol, int *is_new)
{
    *is_new = 0;
    /* Distinct branches of an exact closed form are distinct solutions, except where it flags them
     * (they meet at a singular pose); a polished candidate, or any of a snapped model's or of an
     * eigenvalue solver's, may repeat one. */
    if (RECOVERS || APPROXIMATE || polished || singular || free_mask)
        for (int k = 0; k < s->distinct; ++k)
            if (same_within(q, s->q[k], 0, tol) || one_valley(q, s->q[k], s->in, tol)) return;
    if (s->distinct < MAX_FOUND) {
        for (int k = 0; k < DOF; ++k) s->q[s->distinct][k] = q[k];
        s->q_singular[s->distinct] = singular;
        s->q_free[s->distinct] = free_mask;
        s->distinct += 1;
        *is_new = 1;
    }
}

/* Stores v (when there is room) as one more solution; the flags and the count that the status reads
 * are kept whether or not it fits, so they describe the pose, not the caller's buffer. */
static void store(ik_sink *s, const double *v, int singular, int free_mask)
{
    s->found += 1;
    s->singular |= singular;
    s->free_mask |= free_mask;
    if (s->count >= s->capacity) return;
    for (int j = 0; j < DOF; ++j) s->out[DOF * s->count + j] = v[j];
    if (free_mask && s->representative < 0) s->representative = s->count;
    s->count += 1;
}

/* Every distinct solution found, expanded into the limits (every turn with ALL_TURNS), each value
 * moved by a turn or a clamp judged again on its own fk. */
static void expand_found(ik_sink *s)
{
    double values[DOF][MAX_TURNS], v[DOF];
    int counts[DOF], index[DOF];
    for (int i = 0; i < s->distinct; ++i) {
        const double *q = s->q[i];
        const int singular = s->q_singular[i], free_mask = s->q_free[i], flagged = singular || free_mask;
        int empty = 0;
        /* the usual case: one vector, the one found (wrapped), inside the limits or ignoring them */
        if (!(s->flags & 1) && ((s->flags & 2) || inside_limits(q))) {
            store(s, q, singular, free_mask);
            continue;
        }
        for (int j = 0; j < DOF && !empty; ++j) {
            counts[j] = joint_values(j, q[j], s->flags, values[j]);
            empty = counts[j] == 0;
            index[j] = 0;
        }
        while (!empty) {
            int dup = 0;
            for (int j = 0; j < DOF; ++j) v[j] = values[j][index[j]];
            /* the solutions are distinct: only other turns (ALL_TURNS) can meet a stored one */
            for (int k = 0; k < s->count && !dup && (s->flags & 1); ++k) {
                dup = same(v, s->out + DOF * k, 1);
                if (dup) { /* the same solution reached by another turn: its flags count too */
                    s->singular |= singular;
                    s->free_mask |= free_mask;
                    if (free_mask && s->representative < 0) s->representative = k;
                }
            }
            if (!dup && accepted_as(v, q, s->in, flagged)) store(s, v, singular, free_mask);
            {
                int j = DOF - 1;
                while (j >= 0 && ++index[j] == counts[j]) index[j--] = 0;
                if (j < 0) break;
            }
        }
    }
}
