/* Reading a pose: finite entries and last row [0, 0, 0, 1] (the rotation block: rotation.c). */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* Reads the 12 entries r11..r33, px, py, pz of one pose; 0 when it is not finite or its last row is
 * not [0, 0, 0, 1]. */
static int read_entries(const double *pose, double *in)
{
    for (int k = 0; k < 16; ++k)
        if (!isfinite(pose[k])) return 0;
    if (fabs(pose[12]) > 1e-9 || fabs(pose[13]) > 1e-9 || fabs(pose[14]) > 1e-9 || fabs(pose[15] - 1.0) > 1e-9)
        return 0;
    for (int i = 0; i < 3; ++i) {
        in[3 * i] = pose[4 * i];
        in[3 * i + 1] = pose[4 * i + 1];
        in[3 * i + 2] = pose[4 * i + 2];
        in[9 + i] = pose[4 * i + 3];
    }
    return 1;
}
