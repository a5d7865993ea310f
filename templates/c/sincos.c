/* sin and cos of x together, for the acceptance test's fk of each returned joint vector (the values
 * are wrapped, |x| <= pi, or a polished vector near that): a few times faster than two libm calls.
 *
 * Reduction: x = k pi/2 + r, k = round(x 2/pi), |r| <= pi/4, with pi/2 split in three parts (the first
 * of 33 bits, so k times it is exact for |k| < 2^20) so that r keeps its digits. On |r| <= pi/4 the
 * Taylor series to r^15 (sin) and r^16 (cos) leave at most 5e-17, about a third of an ulp of 1. The
 * quadrant k mod 4 then permutes and negates, without a branch, so that a loop over the joints
 * vectorises. sin_cos_near is for |x| <= 1e5 (a revolute joint's value); sin_cos also takes a slide's
 * value of any size (libm beyond 1e5). */
static void sin_cos_near(double x, double *s, double *c)
{
    const double k = floor(x * 0.6366197723675814 + 0.5);
    const double r = ((x - k * 1.5707963267341256) - k * 6.077100506506192e-11) - k * 3.5215598651832e-27;
    const double r2 = r * r;
    const double sr = r * (1.0 + r2 * (-1.0 / 6.0 + r2 * (1.0 / 120.0 + r2 * (-1.0 / 5040.0 + r2 * (1.0 / 362880.0
                      + r2 * (-1.0 / 39916800.0 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0))))))));
    const double cr = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24.0 + r2 * (-1.0 / 720.0 + r2 * (1.0 / 40320.0
                      + r2 * (-1.0 / 3628800.0 + r2 * (1.0 / 479001600.0 + r2 * (-1.0 / 87178291200.0
                      + r2 * (1.0 / 20922789888000.0))))))));
    /* quadrant n = k mod 4: (sin, cos) = (sr, cr), (cr, -sr), (-sr, -cr), (-cr, sr) */
    const long n = (long)k & 3;
    const double swap_s = (n & 1) ? cr : sr, swap_c = (n & 1) ? sr : cr;
    *s = (n & 2) ? -swap_s : swap_s;
    *c = ((n + 1) & 2) ? -swap_c : swap_c;
}

static void sin_cos(double x, double *s, double *c)
{
    if (fabs(x) <= 1e5) {
        sin_cos_near(x, s, c);
    } else { /* NaN too */
        *s = sin(x);
        *c = cos(x);
    }
}
