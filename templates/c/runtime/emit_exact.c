/* An exact model's candidates: its closed form is exact and complete, so each candidate waits and
 * all of them are judged together (one vector loop for their sines and cosines). */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

static void settle(ik_sink *s);

/* An exact model: its closed form is exact and complete. The candidate, wrapped, waits for settle(). */
static void emit(ik_sink *s, const double *candidate, int singular, int free_mask)
{
    double *q = s->pending_q + DOF * s->pending;
#if APPROXIMATE
    count_emitted(s, candidate);
#endif
    for (int k = 0; k < DOF; ++k) q[k] = revolute[k] ? wrap(candidate[k]) : candidate[k];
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
