/* An exact model's candidates: its closed form is exact and complete, so each candidate waits and
 * all of them are judged together (one vector loop for their sines and cosines). */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

static void settle(ik_sink *s);
#if TURNABLE && !APPROXIMATE

/* q's joints that need it turned into the limits, each at its turn nearest zero, as joint_values
 * gives it without ALL_TURNS; 0 where one is outside them at every turn. (A value within the slack
 * of a limit is clamped later, by expand_found.) */
static int turned_into_limits(double *q)
{
    double turned[MAX_TURNS];
    for (int i = 0; i < TURNABLE; ++i) {
        const int j = turnable_joints[i];
        if (!(q[j] >= lower[j] && q[j] <= upper[j])) {
            if (!joint_values(j, q[j], 0, turned)) return 0;
            q[j] = turned[0];
        }
    }
    return 1;
}
#endif

/* An exact model: its closed form is exact and complete. The candidate, wrapped (a plain one turned
 * into the limits), waits for settle(). */
static void emit(ik_sink *s, const double *candidate, int singular, int free_mask)
{
    double *q = s->pending_q + DOF * s->pending;
#if APPROXIMATE
    count_emitted(s, candidate);
#endif
    for (int k = 0; k < DOF; ++k) q[k] = revolute[k] ? wrap(candidate[k]) : candidate[k];
#if (TURN_GAPS || TURNABLE) && !APPROXIMATE
    /* A plain candidate outside the limits at every turn costs no fk; one inside them at another
     * turn is turned first, and judged as it is returned (every turn, or no limits: expand_found). */
    if (!singular && !free_mask && !(s->flags & 3)) {
#if TURN_GAPS
        if (outside_every_turn(q)) return;
#endif
#if TURNABLE
        if (!turned_into_limits(q)) return;
#endif
    }
#endif
    s->pending_singular[s->pending] = singular;
    s->pending_free[s->pending] = free_mask;
    if (++s->pending == PENDING) settle(s);
}

/* The waiting candidates judged on their own fk: sin and cos of all their joint values in one vector
 * loop, then each one's fk and residual; one above the polish level is polished first (finish). */
static void settle(ik_sink *s)
{
    double sines[PENDING * DOF], cosines[PENDING * DOF], f[FK], position, rotation;
    int is_new;
    sin_cos_many(s->pending_q, sines, cosines, s->pending * DOF);
    for (int i = 0; i < s->pending; ++i) {
        double *q = s->pending_q + DOF * i;
        const int singular = s->pending_singular[i], free_mask = s->pending_free[i];
        int polished = 0;
        CHECK_WALK(q, sines + DOF * i, cosines + DOF * i, f);
        residual(f, s->in, &position, &rotation);
        if (!(position <= POLISH_POSITION && rotation <= POLISH_ROTATION)) polished = finish(q, s->in, &position, &rotation);
        if (acceptable(position, rotation, singular || free_mask)) keep(s, q, singular, free_mask, polished, s->same, &is_new);
    }
    s->pending = 0;
}
