/* Joint limits and turns: each solution's values inside the limits, every 2 pi turn on request. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* Every joint of q inside its limits. */
static int inside_limits(const double *q)
{
    for (int j = 0; j < DOF; ++j)
        if (limited[j] && !(q[j] >= lower[j] && q[j] <= upper[j])) return 0;
    return 1;
}

/* The angle in [-pi, pi]: a subtraction for the values closed forms produce (|v| < 3 pi). */
static double wrap(double v)
{
    if (v > PI) return v < 3.0 * PI ? v - TWO_PI : remainder(v, TWO_PI);
    if (v < -PI) return v > -3.0 * PI ? v + TWO_PI : remainder(v, TWO_PI);
    return v;
}

/* The values of joint j inside its limits: 2*pi turns of a revolute joint (nearest zero first). */
static int joint_values(int j, double value, int flags, double *out)
{
    if (!revolute[j]) {
        if ((flags & 2) || !limited[j]) {
            out[0] = value;
            return 1;
        }
        if (value < lower[j] - LIMIT_SLACK || value > upper[j] + LIMIT_SLACK) return 0;
        out[0] = fmin(fmax(value, lower[j]), upper[j]);
        return 1;
    }
    {
        /* the principal turn, in [-pi, pi] (remainder() only when needed: it is not cheap) */
        const double principal = wrap(value);
        int n = 0;
        if ((flags & 2) || !limited[j]) {
            out[0] = principal;
            return 1;
        }
        if (!(flags & 1) && principal >= lower[j] && principal <= upper[j]) {
            out[0] = principal; /* inside the limits, and no other turn is nearer zero */
            return 1;
        }
        {
            const double low = ceil((lower[j] - LIMIT_SLACK - principal) / TWO_PI);
            const double high = floor((upper[j] + LIMIT_SLACK - principal) / TWO_PI);
            double first, last;
            if (low > high) return 0;
            /* the turn nearest zero, then (ALL_TURNS) the nearest ones around it, at most MAX_TURNS */
            first = last = fmin(fmax(0.0, low), high); /* principal is in [-pi, pi]: turn 0 is nearest zero */
            while ((flags & 1) && last - first + 1 < MAX_TURNS && (first > low || last < high)) {
                const double down = fabs(principal + (first - 1) * TWO_PI), up = fabs(principal + (last + 1) * TWO_PI);
                if (last >= high || (first > low && down <= up))
                    first -= 1;
                else
                    last += 1;
            }
            for (double k = first; k <= last; k += 1.0) out[n++] = fmin(fmax(principal + k * TWO_PI, lower[j]), upper[j]);
        }
        return n;
    }
}

static int same_within(const double *a, const double *b, int all_turns, double tol)
{
    for (int j = 0; j < DOF; ++j) {
        double d = fabs(a[j] - b[j]);
        if (d > PI && revolute[j] && !all_turns) d = fabs(wrap(a[j] - b[j]));
        if (d > tol) return 0;
    }
    return 1;
}

static int same(const double *a, const double *b, int all_turns)
{
    return same_within(a, b, all_turns, SAME);
}
