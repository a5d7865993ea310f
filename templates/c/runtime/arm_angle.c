/* The arm angle of an SRS arm: every solution at an arm angle, the arm angle of a configuration,
 * the intervals of the arm angle inside the joint limits in closed form, and the search over them
 * for the solutions nearest a seed. The same steps as templates/python/runtime/arm_angle.py, whose
 * docstring gives the problem and the derivation; no allocation. The solver defines ARM_SHOULDER,
 * ARM_WRIST, ARM_ELBOW_POINT, ARM_ELBOW (3 each), ARM_AXES[7][3], ARM_TOOL_ROTATION[3][3] and
 * ARM_WRIST_FROM_TOOL[3]. */
#include "robot_stand_in.h" /* the robot's part of a solver: not copied */

/* ---- runtime ---- */

#define ARM_SAMPLES 8 /* samples of each feasible arc for seed=, besides the seed's own arm angle */
#define ARM_BRANCHES 8 /* elbow + 2 shoulder + 4 wrist */
#define ARM_ROOTS 64   /* breakpoints of one branch: at most 8 a joint, and the two ends */
#define ARM_ARCS 32    /* feasible arcs of one branch, at most */
#define ELBOW_MERGE 1e-7 /* radians: two elbow roots closer than this are one (see the Python runtime) */
#define NEAR_SHOULDER 1e-9 /* |W - S| below this times the reach: the arm angle is undefined */

enum { ARM_CONSTANT, ARM_COSINE, ARM_TANGENT };

typedef struct {
    int kind;
    double a, b;          /* cosine: φ and σ; tangent: ε; constant: the value */
    double m[3], n[3], d[3]; /* (α, β, γ) of m (cosine), of n and d (tangent) */
    double n_sum[3], d_sum[3]; /* cosine: θ1 + θ3 = atan2(n⁺, d⁺) where the triple's ends line up */
} arm_form;

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double *a, const double *b, double *out)
{
    const double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

static int unit3(const double *v, double *out)
{
    const double size = sqrt(dot3(v, v));
    if (!(size > 0.0)) return 0;
    for (int i = 0; i < 3; ++i) out[i] = v[i] / size;
    return 1;
}

static void times3(double A[3][3], double B[3][3], double out[3][3])
{
    double t[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out[i][j] = t[i][j];
}

static void transpose3(double A[3][3], double out[3][3])
{
    double t[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t[i][j] = A[j][i];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out[i][j] = t[i][j];
}

/* The unit direction of v across the unit axis; where v is (nearly) along it, the first of the
 * `count` fallbacks that is not. 0 when none is. */
static int across3(const double *v, const double *axis, const double (*fallbacks)[3], int count, double *out)
{
    for (int k = -1; k < count; ++k) {
        const double *u = k < 0 ? v : fallbacks[k];
        const double along = dot3(u, axis), uu = dot3(u, u);
        double e[3] = { u[0] - along * axis[0], u[1] - along * axis[1], u[2] - along * axis[2] };
        if (unit3(e, out) && sqrt(uu) * 1e-9 < sqrt(uu - along * along)) return 1;
    }
    return 0;
}

/* The ψ in [−π, π] with α sin ψ + β cos ψ + γ = 0, into roots; how many (0 or 2). */
static int trig_roots(double alpha, double beta, double gamma, double *roots)
{
    const double r = hypot(alpha, beta);
    if (!(r > 1e-300) || !(fabs(gamma) <= r)) return 0;
    const double centre = atan2(alpha, beta), half = acos(fmax(-1.0, fmin(1.0, -gamma / r)));
    roots[0] = remainder(centre + half, TWO_PI);
    roots[1] = remainder(centre - half, TWO_PI);
    return 2;
}

/* The roots of α sin + β cos + γ = 0 as trig_roots, but one where the two are closer than ELBOW_MERGE
 * (a stretched or folded elbow, within rounding); how many. */
static int elbow_roots(double alpha, double beta, double gamma, double *roots)
{
    const double r = hypot(alpha, beta);
    if (!(r > 1e-300) || !(fabs(gamma) <= r * (1.0 + 1e-12))) return 0;
    const double centre = atan2(alpha, beta), half = acos(fmax(-1.0, fmin(1.0, -gamma / r)));
    if (half < ELBOW_MERGE || 0.5 * TWO_PI - half < ELBOW_MERGE) {
        roots[0] = remainder(centre + (half < ELBOW_MERGE ? 0.0 : 0.5 * TWO_PI), TWO_PI);
        return 1;
    }
    roots[0] = remainder(centre + half, TWO_PI);
    roots[1] = remainder(centre - half, TWO_PI);
    return 2;
}

/* w = E4(q4)·W0 − S: the wrist seen from the shoulder with joints 1-3 at zero. */
static void arm_wrist_from_shoulder(double q4, double *w)
{
    double E4[3][3], v[3];
    rot3(ARM_AXES[3], q4, E4);
    for (int i = 0; i < 3; ++i) v[i] = ARM_WRIST[i] - ARM_ELBOW_POINT[i];
    for (int i = 0; i < 3; ++i) w[i] = ARM_ELBOW_POINT[i] + dot3(E4[i], v) - ARM_SHOULDER[i];
}

/* The elbow's frame R° (columns ŵ, ê, ŵ × ê against x̂, ê_ref, x̂ × ê_ref): R° = F_x·F_wᵀ. */
static void arm_reference(const double *x_hat, double q4, double R0[3][3])
{
    double w[3], w_hat[3], e[3], e_ref[3], elbow[3], fx[3][3], fw[3][3], c[3];
    arm_wrist_from_shoulder(q4, w);
    unit3(w, w_hat);
    for (int i = 0; i < 3; ++i) elbow[i] = ARM_ELBOW[i] - ARM_SHOULDER[i];
    across3(elbow, w_hat, ARM_AXES, 3, e);
    across3(ARM_AXES[0], x_hat, ARM_AXES + 1, 2, e_ref);
    cross3(x_hat, e_ref, c);
    for (int i = 0; i < 3; ++i) {
        fx[i][0] = x_hat[i];
        fx[i][1] = e_ref[i];
        fx[i][2] = c[i];
    }
    cross3(w_hat, e, c);
    for (int i = 0; i < 3; ++i) {
        fw[i][0] = w_hat[i];
        fw[i][1] = e[i];
        fw[i][2] = c[i];
    }
    transpose3(fw, fw);
    times3(fx, fw, R0);
}

/* The target's x = W − S, W = p − R·d. */
static void arm_shoulder_to_wrist(const double *in, double *x)
{
    for (int i = 0; i < 3; ++i) x[i] = in[9 + i] - dot3(in + 3 * i, ARM_WRIST_FROM_TOOL) - ARM_SHOULDER[i];
}

/* (α, β, γ) of leftᵀ·(A sin ψ + B cos ψ + C)·right. */
static void arm_linear(double M[3][3][3], const double *left, const double *right, double *out)
{
    for (int k = 0; k < 3; ++k) {
        double t[3];
        for (int i = 0; i < 3; ++i) t[i] = dot3(M[k][i], right);
        out[k] = dot3(left, t);
    }
}

/* The three Euler angles of R(ψ) = M[0] sin ψ + M[1] cos ψ + M[2] about a, b, c on the branch σ. */
static void arm_euler_forms(double M[3][3][3], const double *a, const double *b, const double *c, double sigma,
                            arm_form *out)
{
    double bxa[3], bxc[3], axe[3], w[3], turn[3][3];
    cross3(b, a, bxa);
    cross3(b, c, bxc);
    cross3(a, bxa, axe);
    out[0].kind = out[2].kind = ARM_TANGENT;
    out[1].kind = ARM_COSINE;
    out[0].a = 1.0;
    out[2].a = -1.0;
    out[1].a = atan2(dot3(a, bxc), dot3(a, c));
    out[1].b = sigma;
    arm_linear(M, a, c, out[1].m);
    rot3(b, -out[1].a, turn); /* w = rot(b, −φ)·e, e = b × a: the sum form (the Python runtime's) */
    for (int i = 0; i < 3; ++i) w[i] = dot3(turn[i], bxa);
    arm_linear(M, axe, w, out[1].n_sum);
    arm_linear(M, bxa, w, out[1].d_sum);
    arm_linear(M, b, c, out[0].n);
    arm_linear(M, bxa, c, out[0].d);
    arm_linear(M, a, b, out[2].n);
    arm_linear(M, a, bxc, out[2].d);
    for (int k = 0; k < 3; ++k) {
        out[0].n[k] *= sigma;
        out[0].d[k] *= sigma;
        out[2].n[k] *= -sigma;
        out[2].d[k] *= -sigma;
    }
}

/* The branches at the target (pose entries in): forms[code][joint], code = elbow + 2 shoulder +
 * 4 wrist; *elbows how many elbow roots (0: out of reach, or the wrist at the shoulder). */
static void arm_branches(const double *in, arm_form forms[ARM_BRANCHES][7], int *elbows)
{
    double x[3], x_hat[3], u[3], v[3], h4v[3], q4s[2];
    *elbows = 0;
    arm_shoulder_to_wrist(in, x);
    if (!unit3(x, x_hat) || !(sqrt(dot3(x, x)) > NEAR_SHOULDER * ARM_REACH)) return;
    for (int i = 0; i < 3; ++i) {
        u[i] = ARM_ELBOW_POINT[i] - ARM_SHOULDER[i];
        v[i] = ARM_WRIST[i] - ARM_ELBOW_POINT[i];
    }
    cross3(ARM_AXES[3], v, h4v);
    const double along = dot3(u, ARM_AXES[3]) * dot3(ARM_AXES[3], v);
    const double alpha = 2.0 * (dot3(u, v) - along), beta = 2.0 * dot3(u, h4v);
    const double gamma = dot3(u, u) + dot3(v, v) + 2.0 * along - dot3(x, x);
    *elbows = elbow_roots(beta, alpha, gamma, q4s); /* α cos q4 + β sin q4 + γ = 0 */
    for (int elbow = 0; elbow < *elbows; ++elbow) {
        double R0[3][3], K[3][3] = { { 0.0, -x_hat[2], x_hat[1] }, { x_hat[2], 0.0, -x_hat[0] }, { -x_hat[1], x_hat[0], 0.0 } };
        double M[3][3][3], Mw[3][3][3], KR[3][3], KKR[3][3], tail[3][3], R4t[3][3], Rm_t[3][3], R[3][3];
        arm_reference(x_hat, q4s[elbow], R0);
        times3(K, R0, KR);
        times3(K, KR, KKR);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                M[0][i][j] = KR[i][j];
                M[1][i][j] = -KKR[i][j];
                M[2][i][j] = R0[i][j] + KKR[i][j];
                R[i][j] = in[3 * i + j];
            }
        /* R57 = R4ᵀ·R03ᵀ·R·R_Mᵀ */
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) Rm_t[i][j] = ARM_TOOL_ROTATION[j][i];
        times3(R, Rm_t, tail);
        rot3(ARM_AXES[3], q4s[elbow], R4t);
        transpose3(R4t, R4t);
        for (int k = 0; k < 3; ++k) {
            double Mt[3][3];
            transpose3(M[k], Mt);
            times3(Mt, tail, Mt);
            times3(R4t, Mt, Mw[k]);
        }
        for (int shoulder = 0; shoulder < 2; ++shoulder)
            for (int wrist = 0; wrist < 2; ++wrist) {
                arm_form *f = forms[elbow + 2 * shoulder + 4 * wrist];
                arm_euler_forms(M, ARM_AXES[0], ARM_AXES[1], ARM_AXES[2], shoulder ? -1.0 : 1.0, f);
                f[3].kind = ARM_CONSTANT;
                f[3].a = q4s[elbow];
                arm_euler_forms(Mw, ARM_AXES[4], ARM_AXES[5], ARM_AXES[6], wrist ? -1.0 : 1.0, f + 4);
            }
    }
}

/* One joint's value at sin ψ = s, cos ψ = c; 0 where a cosine type's argument is past ±1. */
static int arm_value(const arm_form *f, double s, double c, double *value)
{
    if (f->kind == ARM_CONSTANT) {
        *value = f->a;
    } else if (f->kind == ARM_COSINE) {
        const double m = f->m[0] * s + f->m[1] * c + f->m[2];
        if (!(fabs(m) <= 1.0 + 1e-12)) return 0;
        const double v = f->a + f->b * acos(fmax(-1.0, fmin(1.0, m)));
        *value = fabs(v) > 0.5 * TWO_PI ? remainder(v, TWO_PI) : v; /* remainder() only when needed: it is not cheap */
    } else {
        *value = f->a * atan2(f->n[0] * s + f->n[1] * c + f->n[2], f->d[0] * s + f->d[1] * c + f->d[2]);
    }
    return 1;
}

/* α sin ψ + β cos ψ + γ at sin ψ = s, cos ψ = c. */
static double arm_at(const double *f, double s, double c)
{
    return f[0] * s + f[1] * c + f[2];
}

/* The joint vector of a branch at ψ; 0 where it does not exist. Where a triple's first and last axes
 * line up, θ1 ± θ3 from its sum form, split evenly (the Python runtime's _branch_at). */
static int arm_branch_at(const arm_form *forms, double psi, double *q)
{
    const double s = sin(psi), c = cos(psi);
    for (int j = 0; j < 7; ++j)
        if (!arm_value(forms + j, s, c, q + j)) return 0;
    for (int first = 0; first <= 4; first += 4) {
        const double n = arm_at(forms[first].n, s, c), d = arm_at(forms[first].d, s, c);
        if (n * n + d * d < 1e-18) { /* |sin(θ2 − φ)| < 1e-9 */
            const arm_form *f = forms + first + 1;
            const double sign = arm_at(f->m, s, c) > 0.0 ? 1.0 : -1.0;
            const double total = atan2(sign * arm_at(f->n_sum, s, c), sign * arm_at(f->d_sum, s, c));
            q[first] = 0.5 * total;
            q[first + 2] = sign * 0.5 * total;
        }
    }
    return 1;
}

static void sort_doubles(double *x, int n)
{
    for (int i = 1; i < n; ++i) {
        const double v = x[i];
        int k = i - 1;
        while (k >= 0 && x[k] > v) {
            x[k + 1] = x[k];
            --k;
        }
        x[k + 1] = v;
    }
}

/* Every ψ where a joint of the branch can meet a limit, jump or stop existing, sorted, between
 * −π and π (both included); how many. */
static int arm_breakpoints(const arm_form *forms, double *cuts)
{
    int n = 0;
    cuts[n++] = -0.5 * TWO_PI;
    for (int j = 0; j < 7; ++j) {
        const arm_form *f = forms + j;
        const int ends = limited[j] && upper[j] - lower[j] < TWO_PI ? 2 : 0;
        double levels[4], roots[2];
        if (f->kind == ARM_COSINE) {
            levels[0] = 1.0;
            levels[1] = -1.0;
            for (int e = 0; e < ends; ++e) levels[2 + e] = cos((e ? upper[j] : lower[j]) - f->a);
            for (int l = 0; l < 2 + ends; ++l) {
                const int k = trig_roots(f->m[0], f->m[1], f->m[2] - levels[l], roots);
                for (int r = 0; r < k; ++r) cuts[n++] = roots[r];
            }
        } else if (f->kind == ARM_TANGENT) {
            int k = trig_roots(f->n[0], f->n[1], f->n[2], roots);
            for (int r = 0; r < k; ++r) cuts[n++] = roots[r];
            k = trig_roots(f->d[0], f->d[1], f->d[2], roots);
            for (int r = 0; r < k; ++r) cuts[n++] = roots[r];
            for (int e = 0; e < ends; ++e) {
                const double end = f->a * (e ? upper[j] : lower[j]), ce = cos(end), se = sin(end);
                k = trig_roots(f->n[0] * ce - f->d[0] * se, f->n[1] * ce - f->d[1] * se, f->n[2] * ce - f->d[2] * se, roots);
                for (int r = 0; r < k; ++r) cuts[n++] = roots[r];
            }
        }
    }
    int kept = 1;
    sort_doubles(cuts + 1, n - 1);
    for (int i = 1; i < n; ++i) /* strictly inside (−π, π), each once */
        if (cuts[i] > -0.5 * TWO_PI && cuts[i] < 0.5 * TWO_PI && cuts[i] != cuts[kept - 1]) cuts[kept++] = cuts[i];
    cuts[kept++] = 0.5 * TWO_PI;
    return kept;
}

/* Inside the limits at some turn of each joint. */
static int arm_inside(const double *q)
{
    double turns[MAX_TURNS];
    for (int j = 0; j < 7; ++j)
        if (joint_values(j, q[j], 0, turns) == 0) return 0;
    return 1;
}

/* The intervals arcs[k] = (a, b) of ψ in [−π, π] where the branch exists inside the limits; how many. */
static int arm_feasible_arcs(const arm_form *forms, double arcs[ARM_ARCS][2])
{
    double cuts[ARM_ROOTS], q[7];
    const int n = arm_breakpoints(forms, cuts);
    int count = 0;
    for (int i = 0; i + 1 < n; ++i) {
        const double a = cuts[i], b = cuts[i + 1];
        if (b - a < 1e-12 || !arm_branch_at(forms, 0.5 * (a + b), q) || !arm_inside(q)) continue;
        if (count > 0 && arcs[count - 1][1] == a)
            arcs[count - 1][1] = b;
        else if (count < ARM_ARCS) {
            arcs[count][0] = a;
            arcs[count][1] = b;
            ++count;
        }
    }
    return count;
}

/* ψ of the joint vector q (the same turn as templates/python/runtime/arm_angle.py's _arm_angle_of). */
static double arm_angle_of(const double *q)
{
    double R03[3][3], R[3][3], w[3], x[3], x_hat[3], w_hat[3], e_ref[3], e0[3], e[3], elbow[3], c[3];
    rot3(ARM_AXES[0], q[0], R03);
    rot3(ARM_AXES[1], q[1], R);
    times3(R03, R, R03);
    rot3(ARM_AXES[2], q[2], R);
    times3(R03, R, R03);
    arm_wrist_from_shoulder(q[3], w);
    for (int i = 0; i < 3; ++i) x[i] = dot3(R03[i], w);
    if (!unit3(x, x_hat) || !unit3(w, w_hat)) return 0.0;
    across3(ARM_AXES[0], x_hat, ARM_AXES + 1, 2, e_ref);
    for (int i = 0; i < 3; ++i) elbow[i] = ARM_ELBOW[i] - ARM_SHOULDER[i];
    across3(elbow, w_hat, ARM_AXES, 3, e0);
    for (int i = 0; i < 3; ++i) e[i] = dot3(R03[i], e0);
    cross3(e_ref, e, c);
    return atan2(dot3(x_hat, c), dot3(e_ref, e));
}

/* The codes of the branches at a target with `elbows` elbow roots, in the Python runtime's order
 * (elbow, then shoulder, then wrist: code = elbow + 2 shoulder + 4 wrist); how many. */
static int arm_codes(int elbows, int *codes)
{
    int n = 0;
    for (int elbow = 0; elbow < elbows; ++elbow)
        for (int shoulder = 0; shoulder < 2; ++shoulder)
            for (int wrist = 0; wrist < 2; ++wrist) codes[n++] = elbow + 2 * shoulder + 4 * wrist;
    return n;
}

/* The candidates qs (n of them, codes their branches) judged on their own fk and expanded into the
 * limits, written to solutions; how many. */
static int arm_judged(const double *in, const double *qs, const int *codes, int n, int flags, double *solutions,
                      int max_solutions, int *found)
{
    ik_sink sink;
    int unique[ARM_BRANCHES], kept = 0;
    sink_init(&sink, in, flags, solutions, max_solutions);
    for (int i = 0; i < n; ++i) { /* branches that meet (an elbow or a triple at its end) give one vector twice */
        int repeat = 0;
        for (int k = 0; k < kept && !repeat; ++k) repeat = same(qs + 7 * i, qs + 7 * unique[k], 0);
        if (!repeat) unique[kept++] = i;
    }
    for (int k = 0; k < kept; ++k) emit_candidate(&sink, qs + 7 * unique[k], 0, 0, codes[unique[k]]);
#if !RECOVERS
    settle(&sink);
#endif
    expand_found(&sink);
    *found = sink.found;
    return sink.count;
}

/* The pose entries of pose (and 0 for the free joint's input): 0 when the pose is not read. */
static int arm_inputs(const double *pose, double *in)
{
    if (!read_pose(pose, in)) return 0;
    for (int k = 12; k < INPUTS; ++k) in[k] = 0.0;
    return 1;
}

/* The distance to the seed of the branch's joint vector at ψ, into q (turned nearest the seed);
 * HUGE_VAL, and q[0] NaN, where the branch does not exist. */
static double arm_distance_at(const arm_form *forms, double psi, const double *seed, const double *weights, double *q)
{
    if (!arm_branch_at(forms, psi, q)) {
        q[0] = NAN;
        return HUGE_VAL;
    }
    near_turn(q, seed);
    return seed_distance(q, seed, weights);
}

/* The joint vector of a branch nearest the seed over its arcs (the Python runtime's steps); 0 for none. */
static int arm_nearest_on_arcs(const arm_form *forms, double arcs[ARM_ARCS][2], int count, const double *seed,
                               double psi_seed, const double *weights, double *best)
{
    double best_d = HUGE_VAL, lo = 0.0, hi = 0.0, q[7];
    int found = 0;
    for (int k = 0; k < count; ++k) {
        const double a = arcs[k][0], b = arcs[k][1], step = (b - a) / ARM_SAMPLES;
        for (int t = -1; t < ARM_SAMPLES; ++t) {
            const double psi = t < 0 ? fmin(fmax(psi_seed, a), b) : a + step * (t + 0.5);
            const double d = arm_distance_at(forms, psi, seed, weights, q);
            if (q[0] == q[0] && (!found || d < best_d)) { /* the first where distances overflow */
                found = 1;
                best_d = d;
                for (int j = 0; j < 7; ++j) best[j] = q[j];
                lo = fmax(a, psi - step);
                hi = fmin(b, psi + step);
            }
        }
    }
    if (!found) return 0;
    const double ratio = 0.6180339887498949; /* (√5 − 1) / 2: golden-section steps in the bracket */
    double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo), q1[7], q2[7];
    double f1 = arm_distance_at(forms, x1, seed, weights, q1), f2 = arm_distance_at(forms, x2, seed, weights, q2);
    for (int k = 0; k < 60 && hi - lo > 1e-7; ++k) { /* radians, as the search over the free joint */
        if (f1 <= f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            for (int j = 0; j < 7; ++j) q2[j] = q1[j];
            x1 = hi - ratio * (hi - lo);
            f1 = arm_distance_at(forms, x1, seed, weights, q1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            for (int j = 0; j < 7; ++j) q1[j] = q2[j];
            x2 = lo + ratio * (hi - lo);
            f2 = arm_distance_at(forms, x2, seed, weights, q2);
        }
    }
    if (f1 < best_d) {
        best_d = f1;
        for (int j = 0; j < 7; ++j) best[j] = q1[j];
    }
    if (f2 < best_d)
        for (int j = 0; j < 7; ++j) best[j] = q2[j];
    return 1;
}

/* The solutions nearest the seed (NULL: mid-range), one a branch, searched over the arm angle inside
 * each branch's feasible arcs (ALL_TURNS is not taken; IGNORE_LIMITS searches the whole circle);
 * where the arm angle is undefined (the wrist at the shoulder), search_free. As search_free:
 * returns how many were written, nearest first, or ARM_BAD_POSE; *found how many were found. */
static int search_arm_angle(const double *pose, const double *seed_in, const double *weights, int flags,
                            double *solutions, int max_solutions, int *found)
{
    double in[INPUTS], seed[DOF], scaled[DOF], x[3], nearest[ARM_BRANCHES * 7], arcs[ARM_ARCS][2];
    double all[(MAX_FOUND + MAX_SOLUTIONS) * 7];
    arm_form forms[ARM_BRANCHES][7];
    int elbows, codes[ARM_BRANCHES], all_codes[ARM_BRANCHES], n = 0;
    if (!arm_inputs(pose, in)) return ARM_BAD_POSE;
    arm_shoulder_to_wrist(in, x);
    if (!(sqrt(dot3(x, x)) > NEAR_SHOULDER * ARM_REACH))
        return search_free(pose, seed_in, weights, flags, solutions, max_solutions, found);
    for (int j = 0; j < DOF; ++j) seed[j] = seed_in ? seed_in[j] : limited[j] ? 0.5 * (lower[j] + upper[j]) : 0.0;
    const double *w = scaled_weights(weights, scaled); /* a largest of 1: the same order, no overflow */
    arm_branches(in, forms, &elbows);
    const double psi_seed = arm_angle_of(seed);
    for (int i = 0, branches = arm_codes(elbows, all_codes); i < branches; ++i) {
        const int code = all_codes[i];
        int count = 1;
        arcs[0][0] = -0.5 * TWO_PI; /* IGNORE_LIMITS: the whole circle */
        arcs[0][1] = 0.5 * TWO_PI;
        if (!(flags & 2)) count = arm_feasible_arcs(forms[code], arcs);
        if (arm_nearest_on_arcs(forms[code], arcs, count, seed, psi_seed, w, nearest + 7 * n)) codes[n++] = code;
    }
    /* judged into all, then the nearest first: each turn nearest the seed, as the Python runtime */
    int total = arm_judged(in, nearest, codes, n, flags & ~1, all, MAX_FOUND, found);
    /* and the closed form at the seed's own free value: where a shoulder or wrist is singular along
     * the arm angle only the sum of two of its angles is fixed at psi, and the seed's split lies there */
    const int own = solve_at(pose, seed + free_joints[0], flags & ~1, all + 7 * total, MAX_SOLUTIONS, 0, 0, 0, 0);
    if (own > 0) total += own;
    for (int i = 0; i < total; ++i) near_turn(all + 7 * i, seed);
    for (int i = 1; i < total; ++i) { /* by distance to the seed, stable */
        double row[7];
        const double d = seed_distance(all + 7 * i, seed, w);
        int k = i - 1;
        for (int j = 0; j < 7; ++j) row[j] = all[7 * i + j];
        while (k >= 0 && seed_distance(all + 7 * k, seed, w) > d) {
            for (int j = 0; j < 7; ++j) all[7 * (k + 1) + j] = all[7 * k + j];
            --k;
        }
        for (int j = 0; j < 7; ++j) all[7 * (k + 1) + j] = row[j];
    }
    int kept = 0;
    for (int i = 0; i < total; ++i) { /* the nearer of two that are one solution */
        int repeat = 0;
        for (int k = 0; k < kept && !repeat; ++k) repeat = same(all + 7 * i, all + 7 * k, 0);
        if (!repeat) {
            for (int j = 0; j < 7; ++j) all[7 * kept + j] = all[7 * i + j];
            ++kept;
        }
    }
    *found = kept;
    const int written = kept < max_solutions ? kept : max_solutions;
    for (int i = 0; i < 7 * written; ++i) solutions[i] = all[i];
    return written;
}

/* Every solution at the arm angle psi (each branch's vector judged on its own fk, flags as
 * solve_ex's): how many were written, or -1 where the pose is not read; *found how many were found. */
static int arm_solve_at(const double *pose, double psi, int flags, double *solutions, int max_solutions, int *found)
{
    double in[INPUTS], qs[ARM_BRANCHES * 7];
    arm_form forms[ARM_BRANCHES][7];
    int elbows, codes[ARM_BRANCHES], all_codes[ARM_BRANCHES], n = 0;
    *found = 0;
    if (!arm_inputs(pose, in) || !isfinite(psi)) return -1;
    arm_branches(in, forms, &elbows);
    for (int i = 0, branches = arm_codes(elbows, all_codes); i < branches; ++i)
        if (arm_branch_at(forms[all_codes[i]], psi, qs + 7 * n)) codes[n++] = all_codes[i];
    return arm_judged(in, qs, codes, n, flags, solutions, max_solutions, found);
}

/* The feasible arcs of each branch: intervals[(code * ARM_ARCS + k) * 2 + {0, 1}] for k < counts[code]
 * (0 for a branch the target does not have); 0, or -1 where the pose is not read. */
static int arm_ranges(const double *pose, double *intervals, int *counts)
{
    double in[INPUTS];
    arm_form forms[ARM_BRANCHES][7];
    int elbows, codes[ARM_BRANCHES];
    for (int code = 0; code < ARM_BRANCHES; ++code) counts[code] = 0;
    if (!arm_inputs(pose, in)) return -1;
    arm_branches(in, forms, &elbows);
    for (int i = 0, branches = arm_codes(elbows, codes); i < branches; ++i)
        counts[codes[i]] = arm_feasible_arcs(forms[codes[i]], (double(*)[2])(intervals + 2 * ARM_ARCS * codes[i]));
    return 0;
}
