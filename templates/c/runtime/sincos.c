/* sin and cos of joint values, for the acceptance test's fk of each returned joint vector (the values
 * are wrapped, |x| <= pi, or a polished vector near that): several times faster than libm calls.
 *
 * Reduction: x = k pi/2 + r, k = round(x 2/pi), |r| <= pi/4, with pi/2 split in three parts (the first
 * of 33 bits, so k times it is exact for |k| < 2^20) so that r keeps its digits. k is rounded by adding
 * and subtracting 1.5 * 2^52 (exact in round-to-nearest, and a vector operation where floor is a libm
 * call). On |r| <= pi/4 the Taylor series to r^15 (sin) and r^16 (cos) leave at most 5e-17, about a
 * third of an ulp of 1. The quadrant k mod 4, kept as m = k - 4 round(k/4) in {-2, ..., 2}, then
 * permutes and negates by selects: no branch, so sin_cos_many's loop is vectorised by the compiler.
 * The kernel is for |x| <= 1e5 (a revolute joint's value); a slide's value of any size and NaN go to
 * libm. */
#include <math.h> /* not copied: the solver includes it */

/* ---- runtime ---- */

#define SIN_COS_ROUND 6755399441055744.0 /* 1.5 * 2^52 */

/* s[i], c[i] = sin(x[i]), cos(x[i]) for i < n: the kernel over every value (one vector loop), then libm
 * for the few outside its range (NaN too). */
static void sin_cos_many(const double *restrict x, double *restrict s, double *restrict c, int n)
{
    for (int i = 0; i < n; ++i) {
        const double k = (x[i] * 0.6366197723675814 + SIN_COS_ROUND) - SIN_COS_ROUND;
        const double r = ((x[i] - k * 1.5707963267341256) - k * 6.077100506506192e-11) - k * 3.5215598651832e-27;
        const double r2 = r * r;
        const double sr = r * (1.0 + r2 * (-1.0 / 6.0 + r2 * (1.0 / 120.0 + r2 * (-1.0 / 5040.0 + r2 * (1.0 / 362880.0
                          + r2 * (-1.0 / 39916800.0 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0))))))));
        const double cr = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24.0 + r2 * (-1.0 / 720.0 + r2 * (1.0 / 40320.0
                          + r2 * (-1.0 / 3628800.0 + r2 * (1.0 / 479001600.0 + r2 * (-1.0 / 87178291200.0
                          + r2 * (1.0 / 20922789888000.0))))))));
        /* quadrant m = k mod 4: (sin, cos) = (sr, cr), (cr, -sr), (-sr, -cr), (-cr, sr); m = -1 is 3, -2 is 2 */
        const double m = k - 4.0 * ((k * 0.25 + SIN_COS_ROUND) - SIN_COS_ROUND);
        const int odd = fabs(m) == 1.0, half = fabs(m) == 2.0;
        const double swap_s = odd ? cr : sr, swap_c = odd ? sr : cr;
        s[i] = (half || m == -1.0) ? -swap_s : swap_s;
        c[i] = (half || m == 1.0) ? -swap_c : swap_c;
    }
    for (int i = 0; i < n; ++i)
        if (!(fabs(x[i]) <= 1e5)) {
            s[i] = sin(x[i]);
            c[i] = cos(x[i]);
        }
}
