/* The rotation by an angle about a unit axis, for the runtime code that turns poses (turned.c) and
 * an SRS arm's shoulder and wrist (arm_angle.c). Rodrigues: rot(h, θ) = c I + s [h]× + (1 − c) h hᵀ. */
#include <math.h> /* not copied: the solver includes it */

/* ---- runtime ---- */

/* R = rot(h, angle), h a unit vector. */
static void rot3(const double *h, double angle, double R[3][3])
{
    const double s = sin(angle), c = cos(angle), t = 1.0 - c, x = h[0], y = h[1], z = h[2];
    R[0][0] = c + t * x * x;
    R[0][1] = t * x * y - s * z;
    R[0][2] = t * x * z + s * y;
    R[1][0] = t * x * y + s * z;
    R[1][1] = c + t * y * y;
    R[1][2] = t * y * z - s * x;
    R[2][0] = t * x * z - s * y;
    R[2][1] = t * y * z + s * x;
    R[2][2] = c + t * z * z;
}
