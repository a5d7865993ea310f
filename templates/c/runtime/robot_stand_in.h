/* Stand-ins for the robot's part of a generated C solver, for the runtime's unit test
 * (tests/c/runtime_test.c): a planar 2R arm, joints about z at the origin and at (L1, 0, 0), tool
 * point at (L1 + L2, 0, 0), task translation_xy2d (px, py), limits on joint 2 only.
 *
 * The runtime files in this folder are copied into every generated solver after its own part
 * (these macros and tables, its fk, Jacobian, residual and closed form); each includes this header,
 * so that the compiler checks it and the test calls it, and the generator copies only what follows
 * a file's marker line (ikgen.codegen.runtime.MARK). */
#ifndef ROBOT_STAND_IN_H
#define ROBOT_STAND_IN_H

#include <math.h>

#define DOF 2
#define ROWS 2
#define TARGETS 1
#define INPUTS 12      /* the closed form's inputs: pose entries, then a redundant arm's free values */
#ifndef FREE_COUNT
#define FREE_COUNT 0 /* a redundant arm's free joints (held by the polish): how many, ... */
#define FREE_MASK 0  /* ... their bits (1 << j), and free_joints[] their indices */
#endif
#define FK 12
#define MAX_SOLUTIONS 2
#define MAX_TURNS 2
#define PI 3.141592653589793
#define TWO_PI 6.283185307179586
#define LIMIT_SLACK 1e-9
#define TURN_GAPS 1 /* joints with values outside their limits at every turn */
#define TURNABLE 0   /* joints a wrapped value of which may be inside them only at another turn */
#define SAME 1e-7
#define SAME_RECOVERED 1e-5
#ifndef RECOVERS
#define RECOVERS 0
#endif
#ifndef APPROXIMATE
#define APPROXIMATE 0
#endif
#define ACCEPT_POSITION 1.5e-10
#define ACCEPT_ROTATION 1e-10
#ifndef ACCEPT_SINGULAR
#define ACCEPT_SINGULAR 1.0
#endif
#define POLISH_POSITION 1.5e-12
#define POLISH_ROTATION 1e-12
#define POLISH_STEPS 30
#define NEWTON_STEPS 100
#define ALL_STARTS 4
#define SEARCH_GLOBAL 8
#define TANGENCY 1e-9
#define END_TURNS 1
#define L1 1.0
#define L2 0.5
#define CHECK_WALK fk_sc

static const int revolute[DOF] = { 1, 1 };
static const int limited[DOF] = { 0, 1 };
static const double lower[DOF] = { -PI, -2.5 };
static const double upper[DOF] = { PI, 2.5 };
/* A value of the wrapped vector q outside its joint's limits (and their slack) at every 2 pi turn. */
static int outside_every_turn(const double *q)
{
    return q[1] < -2.5 - LIMIT_SLACK || q[1] > 2.5 + LIMIT_SLACK;
}
static const int value_entry[12 * TARGETS] = { 0, 1, 2, 4, 5, 6, 8, 9, 10, 3, 7, 11 };
static const int turn_joint[END_TURNS] = { 0 };
static const int turn_at_tool[END_TURNS] = { 0 };
static const double turn_axis[END_TURNS][3] = { { 0.0, 0.0, 1.0 } };
static const double turn_point[END_TURNS][3] = { { 0.0, 0.0, 0.0 } };

/* The tool frame's top 3x4, row-major, from the joints' sines and cosines. */
static void fk_sc(const double *q, const double *s, const double *c, double *f)
{
    const double s12 = s[0] * c[1] + c[0] * s[1], c12 = c[0] * c[1] - s[0] * s[1];
    const double x = L1 * c[0] + L2 * c12, y = L1 * s[0] + L2 * s12;
    const double entries[FK] = { c12, -s12, 0.0, x, s12, c12, 0.0, y, 0.0, 0.0, 1.0, 0.0 };
    (void)q;
    for (int k = 0; k < FK; ++k) f[k] = entries[k];
}

static void fk_flat(const double *q, double *f)
{
    const double s[DOF] = { sin(q[0]), sin(q[1]) }, c[DOF] = { cos(q[0]), cos(q[1]) };
    fk_sc(q, s, c, f);
}

/* Target minus current in the Jacobian's rows. */
static void task_error(const double *f, const double *in, double *e)
{
    e[0] = in[9] - f[3];
    e[1] = in[10] - f[7];
}

static void fk_jacobian(const double *q, const double *in, double *f, double J[ROWS][DOF])
{
    (void)in;
    fk_flat(q, f);
    J[0][0] = -f[7];
    J[0][1] = -(f[7] - L1 * sin(q[0]));
    J[1][0] = f[3];
    J[1][1] = f[3] - L1 * cos(q[0]);
}

/* max |position entry|, max |rotation entry| (NaN stays NaN). */
static void residual(const double *f, const double *in, double *position, double *rotation)
{
    const double a = fabs(f[3] - in[9]), b = fabs(f[7] - in[10]);
    *position = (a > b || a != a) ? a : b;
    *rotation = 0.0;
}

#endif /* ROBOT_STAND_IN_H */
