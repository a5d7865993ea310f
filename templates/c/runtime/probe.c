/* A closed form's candidates with their branch codes: to emit(), or to a probe that asks only which
 * branch is nearest a joint vector (NAME_ik_branch; the Python runtime's branches.py has the problem). */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* The branch code of the candidate nearest probe_q so far: the largest joint difference, each
 * revolute one taken modulo 2π, measures "nearest". */
static void probe_branch(ik_sink *s, const double *candidate, int code)
{
    double largest = 0.0;
    for (int k = 0; k < DOF; ++k) {
        const double d = candidate[k] - s->probe_q[k];
        const double size = fabs(revolute[k] ? remainder(d, TWO_PI) : d);
        largest = size > largest ? size : largest;
    }
    if (largest < s->probe_gap) { /* false for a NaN candidate */
        s->probe_gap = largest;
        s->probe_code = code;
    }
}

/* One candidate of the closed form, code its branch: judged (emit), or only compared (a probe). */
static void emit_candidate(ik_sink *s, const double *candidate, int singular, int free_mask, int code)
{
    if (s->probe_q)
        probe_branch(s, candidate, code);
    else
        emit(s, candidate, singular, free_mask);
}
