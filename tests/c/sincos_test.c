/* Unit test of the runtime's sin_cos against libm: the largest error over a dense sweep of
 * [-4 pi, 4 pi], the quadrant boundaries and the libm fallback. Prints "max error E"; exit 1 on fail. */
#include <math.h>
#include <stdio.h>

#include "../../templates/c/sincos.c"

int main(void)
{
    double worst = 0.0;
    const double pi = 3.141592653589793;
    for (long i = -4000000; i <= 4000000; ++i) {
        const double x = i * (4.0 * pi / 4000000.0);
        double s, c;
        sin_cos(x, &s, &c);
        if (fabs(s - sin(x)) > worst || s != s) worst = s != s ? 1.0 : fabs(s - sin(x));
        if (fabs(c - cos(x)) > worst || c != c) worst = c != c ? 1.0 : fabs(c - cos(x));
    }
    for (int k = -16; k <= 16; ++k)
        for (int d = -3; d <= 3; ++d) {
            const double x = nextafter(k * pi / 4.0, d < 0 ? -1e9 : 1e9) + d * 1e-17;
            double s, c;
            sin_cos(x, &s, &c);
            worst = fmax(worst, fmax(fabs(s - sin(x)), fabs(c - cos(x))));
        }
    {
        double s, c;
        sin_cos(1e7 + 0.25, &s, &c);
        worst = fmax(worst, fmax(fabs(s - sin(1e7 + 0.25)), fabs(c - cos(1e7 + 0.25))));
        sin_cos(NAN, &s, &c);
        if (s == s || c == c) worst = 1.0; /* NaN in, NaN out */
    }
    printf("max error %.3g\n", worst);
    return worst <= 4e-16 ? 0 : 1;
}
