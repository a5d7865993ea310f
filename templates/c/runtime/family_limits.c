/* An infinite family partly inside the joint limits: a member inside them where the closed form's
 * representatives are not. The family through a representative is traced both ways: the tangent is
 * the free joint's unit vector e projected onto the null space of the task Jacobian J,
 * t = e - J+ J e; each step moves the joints by TRACE_STRIDE along it (the largest move; a quarter
 * of it, in turn, where the family's curve takes it too far to be polished back) and is polished back
 * onto the pose. The first member inside the limits is kept; a step that jumps over a joint's whole
 * window is bisected into it (see family_limits.py). */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

#define TRACE_STEPS 80
#define TRACE_STRIDE 0.1 /* radians or metres, the largest joint move of one step */
#define WINDOW_HALVINGS 30

/* v moved by whole turns nearest the middle of joint j's limits (a limited revolute joint). */
static double turned_towards_limits(int j, double v)
{
    const double middle = 0.5 * (lower[j] + upper[j]);
    return (limited[j] && revolute[j]) ? middle + remainder(v - middle, TWO_PI) : v;
}

/* A step from x to trial (polished, turned) that jumped over a joint's whole window (below it at x,
 * above at trial, or the other way) bisected into it, each point polished back onto the pose: 1 with
 * the member inside the limits in x, else 0 (x unchanged). */
static int window_between(double *x, const double *trial, const double *tangent, double t, const double *in)
{
    double point[DOF], position, rotation;
    for (int j = 0; j < DOF; ++j) {
        double low = 0.0, high = 1.0;
        const int rising = x[j] < lower[j];
        if (!limited[j] || !((x[j] < lower[j] && trial[j] > upper[j]) || (x[j] > upper[j] && trial[j] < lower[j])))
            continue;
        for (int halving = 0; halving < WINDOW_HALVINGS; ++halving) {
            const double middle = 0.5 * (low + high);
            for (int k = 0; k < DOF; ++k) point[k] = x[k] + middle * t * tangent[k];
            residual_of(point, in, &position, &rotation);
            polish(point, in, &position, &rotation, POLISH_STEPS, FREE_MASK);
            if (!acceptable(position, rotation, 1)) return 0;
            for (int k = 0; k < DOF; ++k) point[k] = turned_towards_limits(k, point[k]);
            if (inside_limits(point)) {
                for (int k = 0; k < DOF; ++k) x[k] = point[k];
                return 1;
            }
            if (point[j] >= lower[j] && point[j] <= upper[j]) return 0; /* another joint is outside */
            if ((point[j] < lower[j]) == rising) low = middle;
            else high = middle;
        }
    }
    return 0;
}

/* A member of the family through q (free joint `joint`) inside the joint limits into x: 1, or 0. */
static int member_inside(const double *q, int joint, const double *in, double *x)
{
    double f[FK], J[ROWS][DOF], column[ROWS], tangent[DOF], previous[DOF], trial[DOF], position, rotation;
    for (int sign = 1; sign >= -1; sign -= 2) {
        int started = 0;
        for (int k = 0; k < DOF; ++k) x[k] = turned_towards_limits(k, q[k]);
        for (int step = 0; step < TRACE_STEPS; ++step) {
            double facing = sign, size = 0.0, t;
            int shorter;
            if (inside_limits(x)) return 1;
            fk_jacobian(x, in, f, J);
            hold_columns(J, FREE_MASK); /* a redundant arm's free joint stays at its value along the family */
            for (int row = 0; row < ROWS; ++row) column[row] = J[row][joint]; /* J e */
            least_squares_step(J, column, 1e-12, tangent);
            for (int k = 0; k < DOF; ++k) {
                tangent[k] = (k == joint ? 1.0 : 0.0) - tangent[k];
                size = fmax(size, fabs(tangent[k]));
            }
            if (started) {
                facing = 0.0;
                for (int k = 0; k < DOF; ++k) facing += tangent[k] * previous[k];
            }
            if (!(size > 1e-9)) break; /* the free joint no longer moves along the family: it ends here */
            t = copysign(TRACE_STRIDE / size, facing);
            for (shorter = 0; shorter < 4; ++shorter, t *= 0.25) {
                for (int k = 0; k < DOF; ++k) trial[k] = x[k] + t * tangent[k];
                residual_of(trial, in, &position, &rotation);
                polish(trial, in, &position, &rotation, POLISH_STEPS, FREE_MASK);
                if (acceptable(position, rotation, 1)) break;
            }
            if (shorter == 4) break;
            for (int k = 0; k < DOF; ++k) {
                previous[k] = copysign(1.0, facing) * tangent[k];
                trial[k] = turned_towards_limits(k, trial[k]);
            }
            if (window_between(x, trial, tangent, t, in)) return 1; /* x holds the member */
            for (int k = 0; k < DOF; ++k) x[k] = trial[k];
            started = 1;
        }
    }
    return 0;
}

/* After expand_found: nothing inside the limits, but a family outside them; its member inside them,
 * when the trace finds one, expanded as the one distinct solution. */
static void family_into_limits(ik_sink *s)
{
    double x[DOF];
    if (s->found > 0 || (s->flags & 2)) return;
    for (int i = 0; i < s->distinct; ++i) {
        int joint = 0;
        if (!s->q_free[i]) continue;
        while (!(s->q_free[i] >> joint & 1)) ++joint;
        if (member_inside(s->q[i], joint, s->in, x)) {
            for (int k = 0; k < DOF; ++k) s->q[0][k] = x[k];
            s->q_singular[0] = s->q_singular[i];
            s->q_free[0] = s->q_free[i];
            s->distinct = 1;
            expand_found(s);
            return;
        }
    }
}
