/* The sink: where one pose's solutions are collected, from the closed form (or the numeric search)
 * through acceptance to the caller's buffer. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* Distinct solutions found for one pose, before they are expanded into the limits: every closed-form
 * branch, plus what recovery adds next to a fold (two starts per candidate) or along a family. */
#define MAX_FOUND (MAX_SOLUTIONS + 16)
#ifndef POLISH_CAP
#define POLISH_CAP 1e-2 /* a candidate whose relative residual is above this is near no solution */
#endif
#define CORRECTIONS 8 /* target-correction steps at most per candidate */
#define MOVED 1e-3     /* a polish that moved a candidate farther than this may have left its branch */
#define PENDING MAX_SOLUTIONS /* candidates judged in one go: the closed form's branches */

typedef struct {
    const double *in;
    int flags;
    double *out;
    int capacity;
    int count; /* solutions written to out (at most capacity) */
    int found; /* solutions accepted, written or not: the status reads this, not the buffer */
    int singular;
    int free_mask;
    int representative;
    int distinct; /* found before expansion: q, and per solution its singular flag and free mask */
    double q[MAX_FOUND][DOF];
    int q_singular[MAX_FOUND];
    int q_free[MAX_FOUND];
    const double *nearest_to; /* set: the sink only keeps the candidate nearest this vector */
    int family_only;          /* ... among the candidates of a family (a free joint) */
    double nearest[DOF];
    double nearest_gap;
    int roots;   /* real roots an eigenvalue root finder gave: each one a solution, away from degeneracy */
    int doubt;   /* a root finder doubted this target (degenerate there): solve_nearby looks next to it */
    double same; /* two candidates this close are one solution (looser for the nearby poses' candidates) */
    int emitted; /* finite candidates the closed form gave, so far */
    const double *probe_q; /* set: the closed form only reports the branch code of the candidate nearest it */
    double probe_gap;
    int probe_code; /* ... there (-1: none yet) */
    int pending; /* an exact closed form's candidates, waiting to be judged together (settle) */
    double pending_q[PENDING * DOF];
    int pending_singular[PENDING];
    int pending_free[PENDING];
} ik_sink;

static void sink_init(ik_sink *s, const double *in, int flags, double *out, int capacity)
{
    s->in = in;
    s->flags = flags;
    s->out = out;
    s->capacity = capacity;
    s->count = 0;
    s->found = 0;
    s->singular = 0;
    s->free_mask = 0;
    s->representative = -1;
    s->distinct = 0;
    s->nearest_to = 0;
    s->family_only = 0;
    s->nearest_gap = HUGE_VAL;
    s->pending = 0;
    s->roots = 0;
    s->doubt = 0;
    s->same = SAME;
    s->emitted = 0;
    s->probe_q = 0;
    s->probe_gap = HUGE_VAL;
    s->probe_code = -1;
}

#if APPROXIMATE
/* One more candidate of the closed form counted when it is finite (an eigenvalue root finder gives
 * NaN for the roots it did not find): solve_nearby turns the other way where a pass counts none. */
static void count_emitted(ik_sink *s, const double *candidate)
{
    double sum = 0.0;
    for (int k = 0; k < DOF; ++k) sum += candidate[k];
    s->emitted += isfinite(sum) != 0;
}
#endif
