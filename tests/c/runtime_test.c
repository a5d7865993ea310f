/* Unit test of the C solvers' runtime (templates/c/runtime/), compiled once per way a solver combines
 * its files: -DVARIANT=1 an exact closed form, 2 a numeric solver, 3 a snapped model that recovers,
 * 4 a redundant arm's free joint (joint 2 of the stand-in, only its own test).
 * The robot is the stand-in planar 2R arm (robot_stand_in.h). Prints each failed check; exit 1 on one. */
#include <stdio.h>

#if VARIANT == 3
#define RECOVERS 1
#define ACCEPT_SINGULAR 5.0
#endif
#if VARIANT == 4
#define FREE_COUNT 1
#define FREE_MASK 2
#endif
#include "robot_stand_in.h"
#if VARIANT == 4
static const int free_joints[FREE_COUNT] = { 1 };
#endif

#include "sincos.c"
#include "read_pose.c"
#include "rotation.c"
/* The solver's own read_pose (the stand-in: one target, its rotation read). */
static int read_pose(const double *pose, double *in) { return read_entries(pose, in) && nearest_rotation(in); }
#include "sink.c"
#include "linear.c"
#include "polish.c"
#include "limits.c"
#include "accept.c"
#if VARIANT == 1 || VARIANT == 4
#include "emit_exact.c"
#else
#include "accept_now.c"
#endif
#if VARIANT == 2
#include "emit_numeric.c"
#endif
#if VARIANT == 2 || VARIANT == 4
#include "newton.c"
#endif
#if VARIANT == 2
#include "numeric.c"
#endif
#if VARIANT != 2
#include "family_limits.c"
#endif
#if VARIANT == 4
#include "free_joint.c"
#include "free_search.c"
#include "free_one.c"
#endif
#if VARIANT == 1 || VARIANT == 3
#include "axis_rotation.c"
#include "turned.c"
#endif
#if VARIANT == 3
#include "weak_directions.c"
#include "recovery.c"
#include "family_scan.c"
#include "pairs.c"
#endif
#if VARIANT == 1 || VARIANT == 3
#include "nearby.c"
#endif

#include "probe.c"

static int failures = 0;

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (!(cond)) {                                                     \
            printf("%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
            failures += 1;                                                 \
        }                                                                  \
    } while (0)

/* The stand-in's closed form: elbow up and down by the law of cosines. */
static void closed_form(ik_sink *sink, const double *in)
{
    const double px = in[9], py = in[10];
    const double c2 = (px * px + py * py - L1 * L1 - L2 * L2) / (2.0 * L1 * L2);
    if (!(c2 >= -1.0 && c2 <= 1.0)) return;
    for (int sign = -1; sign <= 1; sign += 2) {
        const double q2 = sign * acos(c2);
        const double q[DOF] = { atan2(py, px) - atan2(L2 * sin(q2), L1 + L2 * cos(q2)), q2 };
        emit_candidate(sink, q, fabs(c2) == 1.0, 0, sign > 0 ? 0 : 1);
    }
}

/* The 16 entries of the stand-in's pose at q. */
static void pose_at(const double *q, double *pose)
{
    double f[FK];
    fk_flat(q, f);
    for (int k = 0; k < 12; ++k) pose[k] = f[k];
    pose[12] = pose[13] = pose[14] = 0.0;
    pose[15] = 1.0;
}

/* Every solution of the pose at q, through the variant's whole pipeline; returns the count. */
static int solve_pose_of(const double *q, int flags, double *out, int capacity, ik_sink *sink, double *in)
{
    double pose[16];
    pose_at(q, pose);
    if (!read_entries(pose, in) || !nearest_rotation(in)) return -1;
    sink_init(sink, in, flags, out, capacity);
#if VARIANT == 2
    numeric_search(sink, q, 4);
#else
    closed_form(sink, in);
#endif
#if VARIANT == 1
    settle(sink);
#endif
#if VARIANT == 3
    if (sink->distinct % 2) complete_pairs(sink);
#endif
    expand_found(sink);
    return sink->count;
}

static void test_reading(void)
{
    double pose[16], in[12];
    const double q[DOF] = { 0.3, -0.7 };
    pose_at(q, pose);
    CHECK(read_entries(pose, in) && nearest_rotation(in));
    CHECK(in[9] == pose[3] && in[10] == pose[7] && in[0] == pose[0]);
    pose[1] += 3e-7; /* off by more than rounding, within 1e-6: replaced by the nearest rotation */
    CHECK(read_entries(pose, in) && nearest_rotation(in));
    CHECK(fabs(in[0] * in[0] + in[3] * in[3] + in[6] * in[6] - 1.0) < 1e-15);
    CHECK(fabs(in[0] * in[1] + in[3] * in[4] + in[6] * in[7]) < 1e-15);
    pose[1] += 1e-3;
    CHECK(read_entries(pose, in) && !nearest_rotation(in)); /* not orthonormal */
    pose_at(q, pose);
    pose[10] = -1.0; /* a reflection */
    CHECK(read_entries(pose, in) && !nearest_rotation(in));
    pose_at(q, pose);
    pose[3] = NAN;
    CHECK(!read_entries(pose, in));
    pose_at(q, pose);
    pose[14] = 1e-6;
    CHECK(!read_entries(pose, in));
}

static void test_linear_algebra(void)
{
    double A[DOF][DOF] = { { 4.0, 1.0 }, { 1.0, 3.0 } }, x[DOF];
    const double b[DOF] = { 1.0, 2.0 };
    double J[ROWS][DOF] = { { 1.0, 2.0 }, { 3.0, 4.0 } }, dq[DOF];
    const double e[ROWS] = { 5.0, 6.0 };
    solve_damped(A, b, 0.0, x);
    CHECK(fabs(4.0 * x[0] + x[1] - 1.0) < 1e-15 && fabs(x[0] + 3.0 * x[1] - 2.0) < 1e-15);
    least_squares_step(J, e, 0.0, dq); /* J square and regular: J dq = e */
    CHECK(fabs(dq[0] + 2.0 * dq[1] - 5.0) < 1e-12 && fabs(3.0 * dq[0] + 4.0 * dq[1] - 6.0) < 1e-12);
}

static void test_limits(void)
{
    double values[MAX_TURNS];
    CHECK(fabs(wrap(3.0 * PI - 0.1) - (PI - 0.1)) < 1e-15 && wrap(0.5) == 0.5);
    CHECK(joint_values(1, 2.4, 0, values) == 1 && values[0] == 2.4);
    CHECK(joint_values(1, 2.6, 0, values) == 0);       /* outside (-2.5, 2.5) */
    CHECK(joint_values(1, 2.6, 2, values) == 1);       /* IGNORE_LIMITS */
    CHECK(joint_values(0, 3.0, 1, values) == 1);       /* a continuous joint: one turn in [-pi, pi] */
    {
        const double a[DOF] = { PI - 1e-9, 0.0 }, b[DOF] = { -PI + 1e-9, 0.0 }, c[DOF] = { 0.0, 1e-6 };
        CHECK(same(a, b, 0) && !same(a, b, 1) && !same(b, c, 0));
    }
}

static void test_polish(void)
{
    const double q[DOF] = { 0.4, 1.1 };
    double pose[16], in[12], start[DOF] = { 0.4 + 1e-4, 1.1 - 2e-4 }, position, rotation;
    pose_at(q, pose);
    read_entries(pose, in);
    residual_of(start, in, &position, &rotation);
    CHECK(position > POLISH_POSITION);
    polish(start, in, &position, &rotation, POLISH_STEPS, FREE_MASK);
    CHECK(position <= POLISH_POSITION && fabs(start[0] - 0.4) < 1e-9 && fabs(start[1] - 1.1) < 1e-9);
    {
        double far[DOF] = { 2.0, -2.0 };
        residual_of(far, in, &position, &rotation);
        polish(far, in, &position, &rotation, POLISH_STEPS, FREE_MASK); /* beyond POLISH_CAP: not moved */
        CHECK(far[0] == 2.0 && far[1] == -2.0);
    }
    {
        double nan_q[DOF] = { NAN, 0.0 };
        residual_of(nan_q, in, &position, &rotation);
        CHECK(!acceptable(position, rotation, 1)); /* NaN passes no comparison */
    }
}

static void test_pipeline(void)
{
    static const double configurations[4][DOF] = { { 0.3, -0.7 }, { -2.9, 2.2 }, { 1.0, 0.4 }, { 0.0, 1e-3 } };
    for (int i = 0; i < 4; ++i) {
        double out[4 * DOF], in[12], position, rotation;
        ik_sink sink;
        const int n = solve_pose_of(configurations[i], 0, out, 4, &sink, in);
        int recovered = 0;
        CHECK(n == (VARIANT == 2 ? 1 : 2) || (i == 3 && n >= 1));
        for (int k = 0; k < n; ++k) {
            residual_of(out + DOF * k, in, &position, &rotation);
            CHECK(acceptable(position, rotation, 0));
            recovered |= same(out + DOF * k, configurations[i], 0);
        }
        CHECK(recovered);
        CHECK(sink.found == n && sink.free_mask == 0);
    }
    { /* an unreachable pose: none */
        double pose[16], in[12], out[4 * DOF];
        const double q[DOF] = { 0.0, 0.0 };
        ik_sink sink;
        pose_at(q, pose);
        pose[3] = 3.0;
        CHECK(read_entries(pose, in));
        sink_init(&sink, in, 0, out, 4);
#if VARIANT == 2
        numeric_search(&sink, 0, 4);
#else
        closed_form(&sink, in);
#endif
#if VARIANT == 1
        settle(&sink);
#endif
        expand_found(&sink);
        CHECK(sink.count == 0 && sink.found == 0);
    }
}

#if VARIANT == 1 || VARIANT == 3
/* The poses next to a target: T E is a rigid transform, turned by the size about a fixed line (its
 * point stays); solving next to a pose adds no solution it has not. */
static void test_nearby(void)
{
    const double q[DOF] = { 0.4, -1.1 };
    double pose[16], in[12], moved[12];
    pose_at(q, pose);
    CHECK(read_entries(pose, in));
    for (int k = 0; k < NEARBY; ++k) {
        const double size = nearby_sizes[k];
        double D[3][3], shift = 0.0, orthogonal = 0.0; /* D = A^T A', the turn in the tool frame */
        turned_about(in, nearby_axis, nearby_point, 1, size, moved);
        for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < 3; ++b) {
                double dot = 0.0;
                D[a][b] = 0.0;
                for (int c = 0; c < 3; ++c) dot += moved[3 * a + c] * moved[3 * b + c], D[a][b] += in[3 * c + a] * moved[3 * c + b];
                orthogonal = fmax(orthogonal, fabs(dot - (a == b)));
            }
            shift += (moved[9 + a] - in[9 + a]) * (moved[9 + a] - in[9 + a]);
        }
        CHECK(orthogonal < 1e-15);
        /* its skew part is sin(size) times the axis */
        CHECK(fabs(0.5 * (D[2][1] - D[1][2]) - sin(size) * nearby_axis[0]) < 1e-15);
        CHECK(fabs(0.5 * (D[0][2] - D[2][0]) - sin(size) * nearby_axis[1]) < 1e-15);
        CHECK(fabs(0.5 * (D[1][0] - D[0][1]) - sin(size) * nearby_axis[2]) < 1e-15);
        { /* the point of the line stays: p moves by |c - R c| = 2 |sin(size / 2)| |c off the axis| */
            const double *h = nearby_axis, *c = nearby_point, along = h[0] * c[0] + h[1] * c[1] + h[2] * c[2];
            double off = 0.0;
            for (int a = 0; a < 3; ++a) off += (c[a] - along * h[a]) * (c[a] - along * h[a]);
            CHECK(fabs(sqrt(shift) - 2.0 * fabs(sin(0.5 * size)) * sqrt(off)) < 1e-15);
        }
    }
    {
        double out[4 * DOF];
        ik_sink sink;
        sink_init(&sink, in, 0, out, 4);
        closed_form(&sink, in);
#if !RECOVERS
        settle(&sink);
#endif
        solve_nearby(&sink);
        expand_found(&sink);
        CHECK(sink.found == 2 && same(out, q, 0) + same(out + DOF, q, 0) == 1);
    }
}
#endif

/* The trace into the limits along a family: the stand-in's solutions are finite (its Jacobian has
 * full rank), so one outside the limits has no family to trace, and one inside is its own member. */
static void test_family_limits(void)
{
#if VARIANT != 2
    double pose[16], in[12], x[DOF];
    const double inside[DOF] = { 0.3, 1.0 }, outside[DOF] = { 0.3, 2.8 };
    pose_at(outside, pose);
    CHECK(read_entries(pose, in) && nearest_rotation(in));
    CHECK(!member_inside(outside, 1, in, x));
    pose_at(inside, pose);
    CHECK(read_entries(pose, in) && nearest_rotation(in));
    CHECK(member_inside(inside, 1, in, x) && x[0] == inside[0] && x[1] == inside[1]);
    CHECK(inside_limits(inside) && !inside_limits(outside));
#endif
}

#if VARIANT == 4
/* A stand-in closed form at free value v for the search: two branches, q = (0.5 v + 0.3, v) and
 * (-0.5 v - 1.0, v), for |v| <= 2 (none beyond); the pose is not read. */
static int solve_at(const double *pose, const double *free, int flags, double *solutions, int max_solutions,
                    int *status, int *singular, int *free_mask, int *representative)
{
    const double v = free[0];
    (void)pose, (void)flags, (void)status, (void)singular, (void)free_mask, (void)representative;
    if (!(fabs(v) <= 2.0)) return 0;
    for (int b = 0; b < 2 && b < max_solutions; ++b) {
        solutions[DOF * b] = b == 0 ? 0.5 * v + 0.3 : -0.5 * v - 1.0;
        solutions[DOF * b + 1] = v;
    }
    return 2;
}

/* The search over the free joint: every sample's solutions, nearest the seed first, the nearest the
 * minimum of the distance along its branch (v* = (0.5 (s1 - 0.3) + s2) / 1.25 on the first); a
 * buffer of two keeps the two nearest; the search along the seed's branch. The pose (the stand-in arm's tool at (1.2, 0.3)) is read only
 * by seed_onto, whose Newton lands on the stand-in's fk: q2 = acos(0.28) there, one more sample. */
static void test_free_search(void)
{
    const double seed[DOF] = { 0.9, 0.4 }, v = (0.5 * (seed[0] - 0.3) + seed[1]) / 1.25;
    const double pose[16] = { 1, 0, 0, 1.2, 0, 1, 0, 0.3, 0, 0, 1, 0, 0, 0, 0, 1 };
    double out[64 * DOF], two[2 * DOF], landed[DOF];
    int found = 0, found_two = 0;
    CHECK(seed_onto(pose, seed, 1, landed) && fabs(fabs(landed[1]) - acos(0.28)) < 1e-9); /* Newton to the acceptance level */
    const int n = search_free(pose, seed, 0, 0, out, 64, &found);
    CHECK(n == 2 + 2 * (FREE_SAMPLES - 4) + 2 * 7 + 1); /* landed, the samples inside |v| <= 2, the seed's 7, the refined */
    CHECK(fabs(out[1] - v) < 1e-6 && fabs(out[0] - (0.5 * v + 0.3)) < 1e-6);
    for (int i = 1; i < n; ++i) CHECK(seed_distance(out + DOF * (i - 1), seed, 0) <= seed_distance(out + DOF * i, seed, 0));
    CHECK(found == n && search_free(pose, seed, 0, 0, two, 2, &found_two) == 2 && found_two == n);
    CHECK(two[0] == out[0] && two[1] == out[1] && two[2] == out[2] && two[3] == out[3]);
    /* weights (4, 1): the minimum of 4 (0.5 v − 0.6)² + (v − 0.4)² is at v = 0.8 */
    const double weights[DOF] = { 4.0, 1.0 };
    CHECK(search_free(pose, seed, weights, 0, out, 64, &found) > 0 && fabs(out[1] - 0.8) < 1e-6);
    /* along the seed's branch (this arm has no self-motion: the slide stays where the seed lands):
     * both solutions at the landed free value, nearest first, and a buffer of one keeps the nearest */
    CHECK(search_near(pose, seed, 0, 0, out, 64, &found) == 2 && found == 2 && fabs(out[1] - landed[1]) < 1e-9);
    CHECK(seed_distance(out, seed, 0) <= seed_distance(out + DOF, seed, 0));
    CHECK(search_near(pose, seed, 0, 0, two, 1, &found_two) == 1 && found_two == 2 && two[0] == out[0]);
}
#endif

/* The free joint at the value asked: a turn of it is the same solution, a value outside the limits
 * leaves none. */
static void test_free_joint(void)
{
#if VARIANT == 4
    double out[3 * DOF] = { 0.3, 1.0, 0.3, 1.0 - TWO_PI, -0.2, 0.5 };
    ik_sink sink;
    sink_init(&sink, 0, 0, out, 3);
    sink.count = sink.found = 3;
    sink.representative = 1;
    free_as_asked(&sink, (const double[]){ 1.0 });
    CHECK(sink.count == 2 && sink.found == 2 && sink.representative == 0);
    CHECK(out[0] == 0.3 && out[1] == 1.0 && out[2] == -0.2 && out[3] == 1.0);
    sink.count = sink.found = 2;
    free_as_asked(&sink, (const double[]){ 2.8 }); /* outside joint 2's limits [-2.5, 2.5] */
    CHECK(sink.count == 0 && sink.found == 0 && sink.representative == -1);
    sink.flags = 2; /* IGNORE_LIMITS */
    sink.count = sink.found = 1;
    free_as_asked(&sink, (const double[]){ 2.8 });
    CHECK(sink.count == 1 && out[1] == 2.8);
#endif
}

/* A probe: the closed form reports only the branch code of the candidate nearest a vector (the
 * elbow's q2 > 0 option, code 0, here), turned by 2π or not; none is -1. */
static void test_probe(void)
{
    double in[INPUTS], pose[16];
    const double q[DOF] = { 0.3, 0.8 };
    double turned[DOF] = { 0.3 + TWO_PI, 0.8 };
    ik_sink sink;
    pose_at(q, pose);
    CHECK(read_entries(pose, in) && nearest_rotation(in));
    for (int k = 0; k < 2; ++k) {
        sink_init(&sink, in, 0, 0, 0);
        sink.probe_q = k ? turned : q;
        closed_form(&sink, in);
        CHECK(sink.probe_code == 0 && sink.probe_gap < 1e-12 && sink.count == 0 && sink.pending == 0);
    }
    in[9] = 9.0; /* out of reach */
    sink_init(&sink, in, 0, 0, 0);
    sink.probe_q = q;
    closed_form(&sink, in);
    CHECK(sink.probe_code == -1);
}

int main(void)
{
#if VARIANT == 4
    test_free_joint();
    test_free_search();
    printf("%d failed\n", failures);
    return failures ? 1 : 0;
#endif
    test_reading();
    test_linear_algebra();
    test_limits();
    test_polish();
    test_pipeline();
    test_family_limits();
    test_probe();
#if VARIANT == 1 || VARIANT == 3
    test_nearby();
#endif
    printf("%d failed\n", failures);
    return failures ? 1 : 0;
}
