/* The runtime root finder of A cos^2 + B cos sin + C sin^2 + D cos + E sin + F = 0 (TANGENCY: the
 * robot's part). */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* ---- Root finder (generic runtime code): a cos^2 + b cos sin + c sin^2 + d cos + e sin + f = 0. ---- */


/* c[0] x^n + ... + c[n] and its derivative, by Horner's rule. */
static double poly_value(const double *c, int n, double x, double *slope)
{
    double value = 0.0, d = 0.0;
    for (int i = 0; i <= n; ++i) {
        d = d * x + value;
        value = value * x + c[i];
    }
    *slope = d;
    return value;
}

/* The real roots of c[0] x^n + ... + c[n] (c[0] != 0, 1 <= n <= 4), ascending; returns their number,
 * and the real roots of the derivative in critical[] (*ncritical of them). Between consecutive real
 * roots of the derivative the polynomial is monotone: each interval with a sign change holds one
 * root, found by Newton steps kept inside the bracket by bisection. (A double root has no sign
 * change: the caller tests the derivative's roots for tangency.) */
static int poly_real_roots(const double *c, int n, double *roots, double *critical, int *ncritical)
{
    double derivative[4] = { 0.0 }, inner[4] = { 0.0 }, points[6] = { 0.0 }, slope = 0.0;
    int count = 0, npoints = 0, ninner = 0;
    *ncritical = 0;
    if (n == 1) {
        roots[0] = -c[1] / c[0];
        return 1;
    }
    for (int i = 0; i < n; ++i) derivative[i] = c[i] * (double)(n - i);
    *ncritical = poly_real_roots(derivative, n - 1, critical, inner, &ninner);
    {
        double bound = 0.0;
        for (int i = 1; i <= n; ++i) bound = fmax(bound, fabs(c[i] / c[0]));
        bound += 1.0; /* Cauchy: every root lies inside */
        points[npoints++] = -bound;
        for (int i = 0; i < *ncritical; ++i)
            if (-bound < critical[i] && critical[i] < bound) points[npoints++] = critical[i];
        points[npoints++] = bound;
    }
    for (int k = 0; k + 1 < npoints; ++k) {
        double lo = points[k], hi = points[k + 1];
        const double f_lo = poly_value(c, n, lo, &slope), f_hi = poly_value(c, n, hi, &slope);
        double x = 0.5 * (lo + hi);
        if (f_lo == 0.0 || (f_lo > 0.0) == (f_hi > 0.0)) continue;
        for (int it = 0; it < 100; ++it) {
            const double f = poly_value(c, n, x, &slope);
            double next;
            if (f == 0.0) break;
            if ((f > 0.0) == (f_lo > 0.0))
                lo = x;
            else
                hi = x;
            next = slope != 0.0 ? x - f / slope : lo - 1.0;
            if (!(lo < next && next < hi)) next = 0.5 * (lo + hi);
            if (fabs(next - x) <= 1e-16 * fmax(1.0, fabs(x))) {
                x = next;
                break;
            }
            x = next;
        }
        roots[count++] = x;
    }
    return count;
}

static double trig_quadric(const double *k, double theta)
{
    const double co = cos(theta), si = sin(theta);
    return k[0] * co * co + k[1] * co * si + k[2] * si * si + k[3] * co + k[4] * si + k[5];
}

/* The angles in [-pi, pi] with A cos^2 + B cos sin + C sin^2 + D cos + E sin + F = 0, ascending,
 * NaN where there are fewer than four. With t = tan(theta/2), (1 + t^2)^2 times the equation is a
 * quartic in t; theta = pi is a root where its leading coefficient vanishes. A tangency (double root)
 * is a critical point where the equation vanishes to the coefficients' rounding, judged in theta and
 * listed first, so that the halves of a double root split by rounding merge into it. Each root is
 * finished by Newton steps on the equation in theta, kept only when they lower |f|; the four with the
 * smallest |f| are returned. */
static void trig_quadric_roots(double A, double B, double C, double D, double E, double F, double *r0,
                               double *r1, double *r2, double *r3)
{
    const double k[6] = { A, B, C, D, E, F };
    double c[5] = { A - D + F, 2.0 * (E - B), 4.0 * C - 2.0 * A + 2.0 * F, 2.0 * (B + E), A + D + F };
    double angles[8], ts[4], critical[4], finished[8], scale = 0.0;
    const double size = fabs(A) + fabs(B) + fabs(C) + fabs(D) + fabs(E) + fabs(F);
    int n = 4, first = 0, count = 0, kept = 0;
    double *out[4];
    out[0] = r0;
    out[1] = r1;
    out[2] = r2;
    out[3] = r3;
    for (int i = 0; i < 4; ++i) *out[i] = NAN;
    for (int i = 0; i < 5; ++i) scale = fmax(scale, fabs(c[i]));
    if (!(scale > 0.0 && isfinite(scale))) return;
    for (int i = 0; i < 5; ++i) c[i] /= scale;
    if (fabs(c[0]) <= 1e-12) angles[count++] = PI;
    while (n > 0 && fabs(c[first]) <= 1e-12) {
        ++first;
        --n;
    }
    if (n >= 1) {
        int ncrit = 0, keep[4] = { 1, 1, 1, 1 };
        const int m = poly_real_roots(c + first, n, ts, critical, &ncrit);
        double found[4];
        for (int i = 0; i < m; ++i) found[i] = 2.0 * atan(ts[i]);
        /* A tangency (double root) has no sign change: a critical point where f vanishes to the
         * coefficients' rounding, judged in theta, is a root when no root was found next to it; where f
         * vanishes exactly there, the roots next to it are the halves of a double root split by
         * rounding, and it replaces them. */
        for (int i = 0; i < ncrit; ++i) {
            const double theta = 2.0 * atan(critical[i]), value = fabs(trig_quadric(k, theta));
            int near = 0;
            for (int j = 0; j < m; ++j) near |= keep[j] && fabs(remainder(found[j] - theta, TWO_PI)) <= 1e-5;
            if (value <= TANGENCY * size && !near) {
                angles[count++] = theta;
            } else if (value <= 1e-14 * size && near) {
                angles[count++] = theta;
                for (int j = 0; j < m; ++j)
                    if (fabs(remainder(found[j] - theta, TWO_PI)) <= 1e-5) keep[j] = 0;
            }
        }
        for (int i = 0; i < m; ++i)
            if (keep[i]) angles[count++] = found[i];
    }
    for (int i = 0; i < count; ++i) {
        double theta = angles[i];
        int unique = 1;
        for (int it = 0; it < 2; ++it) { /* Newton on f itself, a step kept only when it lowers |f| */
            const double co = cos(theta), si = sin(theta), value = trig_quadric(k, theta);
            const double df = 2.0 * (C - A) * si * co + B * (co * co - si * si) - D * si + E * co;
            double trial;
            if (df == 0.0 || fabs(value) <= 1e-16 * size) break;
            trial = theta - value / df;
            if (fabs(trig_quadric(k, trial)) >= fabs(value)) break;
            theta = trial;
        }
        theta = remainder(theta, TWO_PI);
        for (int j = 0; j < kept; ++j)
            if (fabs(remainder(theta - finished[j], TWO_PI)) <= 1e-7) unique = 0; /* counts once */
        if (unique) finished[kept++] = theta;
    }
    for (int i = 1; i < kept; ++i) /* by |f|, to keep the best four */
        for (int j = i; j > 0 && fabs(trig_quadric(k, finished[j - 1])) > fabs(trig_quadric(k, finished[j])); --j) {
            const double t = finished[j];
            finished[j] = finished[j - 1];
            finished[j - 1] = t;
        }
    { /* a candidate next to a far better one is that root's shadow, not a root */
        int best = 0;
        for (int i = 0; i < kept; ++i) {
            const double fi = fabs(trig_quadric(k, finished[i]));
            int shadow = 0;
            for (int j = 0; j < best && !shadow; ++j)
                shadow = fabs(remainder(finished[i] - finished[j], TWO_PI)) <= 1e-5
                         && fi > 1e3 * fabs(trig_quadric(k, finished[j])) + 1e-15 * size;
            if (!shadow) finished[best++] = finished[i];
        }
        kept = best;
    }
    if (kept > 4) kept = 4;
    for (int i = 1; i < kept; ++i) /* then ascending */
        for (int j = i; j > 0 && finished[j - 1] > finished[j]; --j) {
            const double t = finished[j];
            finished[j] = finished[j - 1];
            finished[j - 1] = t;
        }
    for (int i = 0; i < kept; ++i) *out[i] = finished[i];
}
