/* Unit test of the runtime's sin_cos_many against libm: the largest error over a dense sweep of
 * [-4 pi, 4 pi], the quadrant boundaries and the libm fallback. Prints "max error E"; exit 1 on fail. */
#include <math.h>
#include <stdio.h>

#include "../../templates/c/runtime/sincos.c"

int main(void)
{
    double worst = 0.0;
    const double pi = 3.141592653589793;
    for (long i = -4000000; i <= 4000000; i += 64) { /* 64 at a time: the vectorised loop */
        double x[64], s[64], c[64];
        for (int k = 0; k < 64; ++k) x[k] = (i + k) * (4.0 * pi / 4000000.0);
        sin_cos_many(x, s, c, 64);
        for (int k = 0; k < 64; ++k) {
            if (fabs(s[k] - sin(x[k])) > worst || s[k] != s[k]) worst = s[k] != s[k] ? 1.0 : fabs(s[k] - sin(x[k]));
            if (fabs(c[k] - cos(x[k])) > worst || c[k] != c[k]) worst = c[k] != c[k] ? 1.0 : fabs(c[k] - cos(x[k]));
        }
    }
    for (int k = -16; k <= 16; ++k)
        for (int d = -3; d <= 3; ++d) {
            const double x = nextafter(k * pi / 4.0, d < 0 ? -1e9 : 1e9) + d * 1e-17;
            double s, c;
            sin_cos_many(&x, &s, &c, 1);
            worst = fmax(worst, fmax(fabs(s - sin(x)), fabs(c - cos(x))));
        }
    {
        double s, c;
        const double far = 1e7 + 0.25, nan = NAN;
        sin_cos_many(&far, &s, &c, 1);
        worst = fmax(worst, fmax(fabs(s - sin(1e7 + 0.25)), fabs(c - cos(1e7 + 0.25))));
        sin_cos_many(&nan, &s, &c, 1);
        if (s == s || c == c) worst = 1.0; /* NaN in, NaN out */
    }
    printf("max error %.3g\n", worst);
    return worst <= 4e-16 ? 0 : 1;
}
