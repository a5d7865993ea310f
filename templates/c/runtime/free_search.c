/* A redundant arm's solutions nearest a seed, searched over its free joints (the same steps as
 * templates/python/runtime/free_search.py, whose docstring gives the problem and the search): every
 * evaluation is the closed form at one set of free values, and no allocation. FREE_COUNT is 1 or 2
 * (n = m + 1 or m + 2), free_joints[] their indices. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

#define FREE_SAMPLES 24 /* samples of the free joint's range */
#define GRID_SAMPLES 10 /* ... and of each free joint's with two (a grid of 100) */
#define SAMPLES (FREE_COUNT == 1 ? FREE_SAMPLES : GRID_SAMPLES)
#define FINER (FREE_COUNT == 1 ? 4 : 2) /* where no sample has a solution: this many times finer once */
#define RESTARTS 32 /* where no sample has a solution: the numeric solver's starts, for one that does */
#define NEAR_RESTARTS 128 /* the starts that land the seed of search_near (a pose next to a straight elbow needs ~100) */
/* radians or metres: a refined solution this near one found is that one (the refinement's bracket, 1e-7 in
 * the free values, moves the other joints by a few times that) */
#define REPEAT 1e-6
/* the damping of the landing's Newton steps: with n > m joints the step's part along the self-motion
 * is left to the damping, which a larger one makes well-defined (the same landing in C and Python) */
#define ONTO_DAMPING 1e-6
/* ... and the seed's own free value with six next to it, in sample spacings (see the Python runtime) */
static const double NEAR_SEED[7] = { 0.0, -0.125, 0.125, -0.25, 0.25, -0.5, 0.5 };
#define SLIDES 3 /* the slides along the self-motion of search_near (another branch nearer: once more) */
#define SLIDE_STEPS 40 /* ... the steps of one */
#define SLIDE_GAIN 1e-14 /* a step promising a fall of the distance below this share of it ends a slide */
#define SLIDE_STRIDE 0.5 /* radians or metres: the largest joint move of a step */
#define SLIDE_HALVINGS 4 /* a step that does not come nearer the seed is halved this many times */
#define SLIDE_TANGENT 1e-9 /* a free joint's share of the self-motion's tangent (|t|²) below this: none */
#define SECANT_LOW 0.05 /* the fall of the residual per step, relative, that a secant step trusts */
#define SECANT_HIGH 20.0
#define POLISH_MOVE 0.1 /* radians or metres: a polished point farther from the slid one is not its own */
#define AT_LIMIT 1e-6 /* radians or metres: a joint this near a limit is against it (the slide stops there) */
/* the branch's end landed on (onto_the_limit) this much farther from the seed than the slid point,
 * relative: the two are one point (a valley's floor rises by ~d''·AT_LIMIT², far below it) */
#define END_ROUNDING 1e-9
#define SAME_BRANCH 1e-6 /* radians or metres: the closed form's solution this near the slid point is its own */
#define FAR_SEED 1e3    /* radians: a seed farther than this from a joint's value is not turned towards */

static int solve_at(const double *pose, const double *free, int flags, double *solutions, int max_solutions,
                    int *status, int *singular, int *free_mask, int *representative);
typedef struct free_search free_search;
/* best moved to the solution nearest the seed next to it: free_one.c's along one free joint, free_pair.c's
 * over two */
static void refine_nearest(free_search *s, double *best, const double *lo, const double *hi);

/* Σ w_j (a_j − b_j)², a continuous revolute joint's difference taken modulo 2π (w NULL: all 1). */
static double seed_distance(const double *a, const double *b, const double *w)
{
    double total = 0.0;
    for (int j = 0; j < DOF; ++j) {
        double d = a[j] - b[j];
        if (revolute[j] && !limited[j]) d = remainder(d, TWO_PI);
        total += w ? w[j] * d * d : d * d;
    }
    return total;
}

/* q with each revolute joint turned by whole turns nearest the seed, inside its limits (a joint whose
 * limits span more than a turn, or a continuous one): the same joint positions. nearbyint rounds half
 * to even, as Python's round. A seed more than FAR_SEED from the joint's value turns nothing (so
 * many turns would round the angle). */
static void near_turn(double *q, const double *seed)
{
    for (int j = 0; j < DOF; ++j) {
        if (!revolute[j] || !(fabs(seed[j] - q[j]) <= FAR_SEED)) continue;
        double v = q[j] + nearbyint((seed[j] - q[j]) / TWO_PI) * TWO_PI;
        if (limited[j]) {
            if (v > upper[j] + 1e-9) v -= ceil((v - upper[j] - 1e-9) / TWO_PI) * TWO_PI; /* back below the upper limit */
            if (v < lower[j] - 1e-9) v += ceil((lower[j] - 1e-9 - v) / TWO_PI) * TWO_PI;
            if (!(v >= lower[j] - 1e-9 && v <= upper[j] + 1e-9)) v = q[j];
        }
        q[j] = v;
    }
}

/* Each free joint's range: its limits, or one turn. */
static void free_ranges(double *lo, double *hi)
{
    for (int k = 0; k < FREE_COUNT; ++k) {
        const int joint = free_joints[k];
        lo[k] = limited[joint] ? lower[joint] : -0.5 * TWO_PI;
        hi[k] = limited[joint] ? upper[joint] : 0.5 * TWO_PI;
    }
}

/* value inside free joint k's range [lo, hi]: a continuous joint's wrapped to [-π, π] (the same
 * position), a limited one's clamped. */
static double inside_range(int k, double value, const double *lo, const double *hi)
{
    const int joint = free_joints[k];
    return revolute[joint] && !limited[joint] ? remainder(value, TWO_PI) : fmin(fmax(value, lo[k]), hi[k]);
}

/* The free values of q into v, each inside its range (inside_range). */
static void free_values_of(const double *q, const double *lo, const double *hi, double *v)
{
    for (int k = 0; k < FREE_COUNT; ++k) v[k] = inside_range(k, q[free_joints[k]], lo, hi);
}

/* The weights scaled to a largest of 1 into scaled (the same order, and no product overflows); NULL
 * for none. */
static const double *scaled_weights(const double *weights, double *scaled)
{
    double largest = 0.0;
    if (!weights) return 0;
    for (int j = 0; j < DOF; ++j) largest = weights[j] > largest ? weights[j] : largest;
    for (int j = 0; j < DOF; ++j) scaled[j] = weights[j] / largest;
    return scaled;
}

struct free_search {
    const double *pose, *seed, *weights; /* weights: of the distance to the seed (NULL: all 1) */
    int flags;
    double *out; /* the solutions kept, a max-heap by distance to the seed while searching */
    int capacity, kept, total;
    int error; /* a closed form's call that could not read the pose: BAD_POSE */
};

static void heap_swap(double *a, double *b)
{
    for (int j = 0; j < DOF; ++j) {
        const double t = a[j];
        a[j] = b[j];
        b[j] = t;
    }
}

/* a after b in the order of the solutions: farther from the seed, or as far and after it joint by
 * joint (a total order: the two backends list ties alike). */
static int after_seed(const double *a, const double *b, const double *seed, const double *weights)
{
    const double da = seed_distance(a, seed, weights), db = seed_distance(b, seed, weights);
    if (da != db) return da > db;
    for (int j = 0; j < DOF; ++j)
        if (a[j] != b[j]) return a[j] > b[j];
    return 0;
}

static int after(const free_search *s, const double *a, const double *b)
{
    return after_seed(a, b, s->seed, s->weights);
}

/* The seed's branch, rows[count][DOF] (of branch_found found), merged into the range's solutions[n][DOF]
 * (in order, room for max_solutions; *found of them found): each row that is not within REPEAT of one
 * there, in the order of the solutions, the farthest cut past max_solutions (as solve_free.py's
 * _merged). Returns how many rows solutions then holds; *found counts the rows added too. */
static int merge_found(double *solutions, int n, int max_solutions, const double *rows, int count, int branch_found,
                       const double *seed, const double *raw_weights, int *found)
{
    double scaled[DOF];
    const double *weights = scaled_weights(raw_weights, scaled);
    const int listed = n; /* the range's own: a row of the branch's that repeats one is that one */
    for (int r = 0; r < count; ++r) {
        const double *row = rows + DOF * r;
        int repeat = 0;
        for (int i = 0; i < listed && !repeat; ++i) {
            int j = 0;
            while (j < DOF && fabs(solutions[DOF * i + j] - row[j]) <= REPEAT) ++j;
            repeat = j == DOF;
        }
        int at = n;
        while (at > 0 && after_seed(solutions + DOF * (at - 1), row, seed, weights)) --at;
        if (repeat || at >= max_solutions) continue;
        for (int i = n < max_solutions ? n : max_solutions - 1; i > at; --i) /* the last row falls off when full */
            for (int j = 0; j < DOF; ++j) solutions[DOF * i + j] = solutions[DOF * (i - 1) + j];
        for (int j = 0; j < DOF; ++j) solutions[DOF * at + j] = row[j];
        n += n < max_solutions;
    }
    *found = (*found > branch_found ? *found : branch_found) + (n - listed);
    return n;
}

/* Row i moved down the max-heap of the first n rows (the farthest from the seed at the root). */
static void heap_down(free_search *s, int i, int n)
{
    for (;;) {
        int top = i;
        const int left = 2 * i + 1, right = left + 1;
        if (left < n && after(s, s->out + DOF * left, s->out + DOF * top)) top = left;
        if (right < n && after(s, s->out + DOF * right, s->out + DOF * top)) top = right;
        if (top == i) return;
        heap_swap(s->out + DOF * i, s->out + DOF * top);
        i = top;
    }
}

/* A search's state at its start: nothing kept in out[capacity][DOF], ALL_TURNS dropped from flags
 * (each solution is turned nearest the seed). */
static void search_start(free_search *s, const double *pose, const double *seed, const double *weights, int flags,
                         double *out, int capacity)
{
    s->pose = pose;
    s->seed = seed;
    s->weights = weights;
    s->flags = flags & ~1;
    s->out = out;
    s->capacity = capacity;
    s->kept = s->total = s->error = 0;
}

/* The heap's rows sorted, nearest the seed first, each once: a row within REPEAT of the one before it
 * is dropped (a free joint whose range spans more than a turn gives its solutions at v and v + 2π
 * alike); returns how many were dropped. */
static int heap_sort(free_search *s)
{
    int kept = s->kept > 0;
    for (int end = s->kept - 1; end > 0; --end) {
        heap_swap(s->out, s->out + DOF * end);
        heap_down(s, 0, end);
    }
    for (int i = 1; i < s->kept; ++i) {
        const double *row = s->out + DOF * i, *before = s->out + DOF * (kept - 1);
        int j = 0;
        while (j < DOF && fabs(row[j] - before[j]) <= REPEAT) ++j;
        if (j == DOF) continue;
        for (j = 0; j < DOF; ++j) s->out[DOF * kept + j] = row[j];
        ++kept;
    }
    const int dropped = s->kept - kept;
    s->kept = kept;
    return dropped;
}

/* One more solution found: kept while there is room, else in place of the farthest when nearer. */
static void heap_push(free_search *s, const double *q)
{
    s->total += 1;
    if (s->kept < s->capacity) {
        int i = s->kept++;
        for (int j = 0; j < DOF; ++j) s->out[DOF * i + j] = q[j];
        while (i > 0 && after(s, s->out + DOF * i, s->out + DOF * ((i - 1) / 2))) {
            heap_swap(s->out + DOF * ((i - 1) / 2), s->out + DOF * i);
            i = (i - 1) / 2;
        }
    } else if (s->capacity > 0 && after(s, s->out, q)) {
        for (int j = 0; j < DOF; ++j) s->out[j] = q[j];
        heap_down(s, 0, s->kept);
    }
}

/* The least distance over every solution with the free joints at v[FREE_COUNT] (HUGE_VAL for none or
 * outside a free joint's range, a continuous one's value taken modulo 2π), that solution in nearest;
 * each one turned nearest the seed, and kept when `keep`. The distance is to `to` unweighted (the
 * same branch as a solution next to it), or to the seed (to NULL). */
static double nearest_at(free_search *s, const double *v_in, const double *lo, const double *hi, int keep,
                         const double *to, double *nearest)
{
    double found[MAX_SOLUTIONS * DOF], v[FREE_COUNT], best = HUGE_VAL;
    int n;
    for (int k = 0; k < FREE_COUNT; ++k) {
        const int joint = free_joints[k];
        v[k] = v_in[k];
        if (revolute[joint] && !limited[joint])
            v[k] = remainder(v[k], TWO_PI); /* a continuous free joint: its range is a circle, the search goes on across ±π */
        else if (!(v[k] >= lo[k] && v[k] <= hi[k]))
            return HUGE_VAL;
    }
    n = solve_at(s->pose, v, s->flags, found, MAX_SOLUTIONS, 0, 0, 0, 0);
    if (n < 0) s->error = n;
    for (int i = 0; i < n && i < MAX_SOLUTIONS; ++i) {
        double *q = found + DOF * i;
        near_turn(q, s->seed);
        if (keep) heap_push(s, q);
        const double d = to ? seed_distance(q, to, 0) : seed_distance(q, s->seed, s->weights);
        if (i == 0 || d < best) { /* the first where every distance overflows, as Python's min */
            best = d;
            for (int j = 0; j < DOF; ++j) nearest[j] = q[j];
        }
    }
    return best;
}

/* Newton with the landing's damping from q (in place), finished with the numeric solver's light damping
 * where it stalls next to the pose (within STALLED_NEAR, relative): next to a straight elbow the damping
 * holds back the step along the nearly null direction, and the run ends at a residual of 1e-7 a few
 * milliradians from the solution. 1 where it lands. */
#define STALLED_NEAR 1e-6
#define STALLED_SEARCH 1e-3 /* a seed whose landing stalls this near the pose (relative) is searched over the range */
static int land(double *q, const double *in)
{
    double p, r;
    if (newton(q, in, ONTO_DAMPING)) return 1;
    residual_of(q, in, &p, &r);
    return relative(p, r) <= STALLED_NEAR && newton(q, in, 1e-12);
}

/* A configuration inside the limits that reaches the pose, into q: the numeric solver's damped Newton
 * (newton.c, ``land``) from the seed, then from up to restarts - 1 of its pseudo-random starts; 1 where one
 * converges. Next to a fold or a joint limit the seed's branch can live in a sliver of free values
 * narrower than any sampling, and a target reachable only there is found from the restarts. */
static int seed_onto(const double *pose, const double *seed, int restarts, double *q)
{
    double in[INPUTS] = { 0.0 }; /* the free values unread */
    unsigned long long state = 0x9E3779B97F4A7C15ULL;
    if (!read_pose(pose, in)) return 0;
    for (int k = 0; k < restarts; ++k) {
        start_point(seed, &state, k, q);
        if (land(q, in)) return 1;
    }
    return 0;
}

/* The self-motion's tangents at q: t_k = e_k − J⁺J e_k for each free joint k (its unit vector less
 * the part the task Jacobian J sees). 0 where a free joint drives no self-motion there (its own
 * entry |t_k|² at most SLIDE_TANGENT: rounding's), else 1. */
static int self_motion_tangents(const double *q, const double *in, double t[FREE_COUNT][DOF])
{
    double f[FK], J[ROWS][DOF], column[ROWS];
    fk_jacobian(q, in, f, J);
    for (int k = 0; k < FREE_COUNT; ++k) {
        for (int row = 0; row < ROWS; ++row) column[row] = J[row][free_joints[k]]; /* J e_k */
        least_squares_step(J, column, 1e-12, t[k]);
        for (int j = 0; j < DOF; ++j) t[k][j] = (j == free_joints[k] ? 1.0 : 0.0) - t[k][j];
        if (!(t[k][free_joints[k]] > SLIDE_TANGENT)) return 0;
    }
    return 1;
}

/* The step of a slide towards the seed (r = s − q, weights w, NULL: all 1) into move: with one free
 * joint, along the unit tangent n (Σ w n² = 1) by alpha = g / h, g = nᵀW r the residual along it and
 * h its fall per unit step since the step before (a secant step; Gauss-Newton's h = 1 on the first,
 * and where h is outside SECANT_LOW..SECANT_HIGH), along[DOF + 2] = (n, g, alpha) kept for the next
 * (*previous set); with two, Gauss-Newton's over their span, (TᵀWT) a = TᵀW r. 0 where the distance
 * does not depend on the self-motion, else 1. */
static int slide_step(double t[FREE_COUNT][DOF], const double *r, const double *w, int previous, double *along, double *move)
{
    double A[FREE_COUNT][FREE_COUNT], b[FREE_COUNT];
    for (int k = 0; k < FREE_COUNT; ++k) {
        b[k] = 0.0;
        for (int j = 0; j < DOF; ++j) b[k] += (w ? w[j] : 1.0) * t[k][j] * r[j];
        for (int l = 0; l < FREE_COUNT; ++l) {
            A[k][l] = 0.0;
            for (int j = 0; j < DOF; ++j) A[k][l] += (w ? w[j] : 1.0) * t[k][j] * t[l][j];
        }
    }
#if FREE_COUNT == 1
    if (!(A[0][0] > 1e-300)) return 0;
    const double norm = sqrt(A[0][0]), g_before = along[DOF], taken = along[DOF + 1];
    double n[DOF], g = b[0] / norm, facing = 0.0;
    for (int j = 0; j < DOF; ++j) n[j] = t[0][j] / norm;
    double alpha = g;
    if (previous) {
        for (int j = 0; j < DOF; ++j) facing += (w ? w[j] : 1.0) * n[j] * along[j];
        if (facing < 0.0) { /* the same way along the curve as the step before */
            for (int j = 0; j < DOF; ++j) n[j] = -n[j];
            g = -g;
            alpha = g;
        }
        const double h = (g_before - g) / taken; /* 1 where the curve is straight */
        if (h >= SECANT_LOW && h <= SECANT_HIGH) alpha = g / h;
    }
    for (int j = 0; j < DOF; ++j) {
        move[j] = alpha * n[j];
        along[j] = n[j];
    }
    along[DOF] = g;
    along[DOF + 1] = alpha;
#else
    const double det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
    (void)previous, (void)along;
    if (!(det > 1e-300)) return 0;
    const double a0 = (b[0] * A[1][1] - A[0][1] * b[1]) / det, a1 = (A[0][0] * b[1] - A[1][0] * b[0]) / det;
    for (int j = 0; j < DOF; ++j) move[j] = a0 * t[0][j] + a1 * t[1][j];
#endif
    return 1;
}

/* q (on the pose, inside the limits) slid along its self-motion to the point nearest the seed:
 * minimising d(q) = Σ w_j (s_j − q_j)² by slide_step's steps (the same as seed_onto.py's, whose
 * docstring gives them), each landed back on the pose by Newton inside the limits (no joint moved
 * more than SLIDE_STRIDE); a step that does not come nearer is halved up to SLIDE_HALVINGS times,
 * and the slide ends where a step promises a fall below SLIDE_GAIN of d. */
static void slide_nearest(const double *in, const double *seed, const double *w, double *q)
{
    double d = seed_distance(q, seed, w), along[DOF + 2] = { 0.0 };
    int previous = 0;
    for (int step = 0; step < SLIDE_STEPS; ++step) {
        double t[FREE_COUNT][DOF], r[DOF], move[DOF], gain = 0.0, size = 0.0;
        int moved = 0;
        for (int j = 0; j < DOF; ++j) {
            r[j] = seed[j] - q[j];
            if (revolute[j] && !limited[j]) r[j] = remainder(r[j], TWO_PI);
        }
        if (!self_motion_tangents(q, in, t) || !slide_step(t, r, w, previous, along, move)) return;
        for (int j = 0; j < DOF; ++j) {
            gain += (w ? w[j] : 1.0) * move[j] * r[j]; /* the fall it promises, about */
            size = fmax(size, fabs(move[j]));
        }
        if (!(gain > SLIDE_GAIN * d)) return; /* at the nearest point (or a step that is not finite) */
        for (int halving = 0; halving <= SLIDE_HALVINGS && !moved; ++halving) {
            const double fraction = ldexp(size > SLIDE_STRIDE ? SLIDE_STRIDE / size : 1.0, -halving);
            double trial[DOF];
            for (int j = 0; j < DOF; ++j) trial[j] = q[j] + fraction * move[j];
            const double d_trial = newton(trial, in, ONTO_DAMPING) ? seed_distance(trial, seed, w) : HUGE_VAL;
            if (d_trial < d) {
                for (int j = 0; j < DOF; ++j) q[j] = trial[j];
                d = d_trial;
                along[DOF + 1] *= fraction; /* the step taken */
                previous = 1;
                moved = 1;
            }
        }
        if (!moved) return;
    }
}

/* q polished with the free joints held, each joint's value inside its limits (joint_values, as every
 * solution's) and turned nearest the seed: 1 where its own fk accepts it. Where that polish leaves the
 * limits (a slide ended against a joint's limit, whose exact solution at the free values lies a
 * rounding beyond it), q polished with the joints at their limits held instead, and else q itself,
 * which landed inside them. */
static int polished_on_pose(double *q, const double *in, const double *seed, int flags)
{
    double position, rotation, x[DOF];
    unsigned at_limits = 0;
    for (int j = 0; j < DOF; ++j)
        if (limited[j] && (q[j] <= lower[j] || q[j] >= upper[j])) at_limits |= 1u << j;
    for (int attempt = 0; attempt < 3; ++attempt) {
        int inside = 1;
        for (int j = 0; j < DOF; ++j) x[j] = q[j];
        residual_of(x, in, &position, &rotation);
        if (attempt < 2) polish(x, in, &position, &rotation, POLISH_STEPS, attempt ? at_limits : FREE_MASK);
        for (int j = 0; j < DOF && inside; ++j)
            inside = joint_values(j, x[j], flags & ~1, x + j); /* one value: ALL_TURNS dropped */
        if (!inside) continue;
        near_turn(x, seed);
        /* (a polish past a limit that a turn brought back inside left the point: a turn away) */
        for (int j = 0; j < DOF && inside; ++j) inside = fabs(x[j] - q[j]) <= POLISH_MOVE;
        residual_of(x, in, &position, &rotation);
        if (!inside || !acceptable(position, rotation, 0)) continue;
        for (int j = 0; j < DOF; ++j) q[j] = x[j];
        return 1;
    }
    return 0;
}

/* best kept; where a solution kept is it (within REPEAT), the nearer of the two to the seed (a
 * refinement ends nearer than the sample it started from). */
static void keep_refined(free_search *s, const double *best)
{
    for (int i = 0; i < s->kept; ++i) {
        double *row = s->out + DOF * i;
        int j = 0;
        while (j < DOF && fabs(row[j] - best[j]) <= REPEAT) ++j;
        if (j < DOF) continue;
        if (seed_distance(best, s->seed, s->weights) < seed_distance(row, s->seed, s->weights)) {
            for (j = 0; j < DOF; ++j) row[j] = best[j];
            heap_down(s, i, s->kept); /* nearer: down the max-heap */
        }
        return;
    }
    heap_push(s, best);
}

#if FREE_COUNT == 1
/* Whether a joint of q is within AT_LIMIT of one of its limits. */
static int at_a_limit(const double *q)
{
    for (int j = 0; j < DOF; ++j)
        if (limited[j] && (fabs(q[j] - lower[j]) <= AT_LIMIT || fabs(q[j] - upper[j]) <= AT_LIMIT)) return 1;
    return 0;
}

/* The end of q's branch where the limit next to q cuts it, into q: q with the joint nearest a limit
 * set to that limit and polished with it held (the free joint moves instead, as many joints as task
 * dimensions: Newton converges in a few steps, where a search over the free joint takes dozens of
 * closed-form solves), then the closed form's solution at the free value reached that is this
 * point. 0 (q unchanged) where the polish or the closed form does not reach it, or it is farther from
 * the seed than q by more than END_ROUNDING of q's distance (the caller then refines over the free
 * joint): within that, q lies on the end already, or on a minimum next to it (seed_onto.py's). */
static int onto_the_limit(free_search *s, double *q, const double *in, const double *lo, const double *hi)
{
    double x[DOF], end[DOF], v[FREE_COUNT], position, rotation, gap = HUGE_VAL, limit = 0.0;
    int joint = -1;
    for (int j = 0; j < DOF; ++j)
        for (int side = 0; side < 2 && limited[j]; ++side)
            if (fabs(q[j] - (side ? upper[j] : lower[j])) < gap) {
                gap = fabs(q[j] - (side ? upper[j] : lower[j]));
                joint = j;
                limit = side ? upper[j] : lower[j];
            }
    if (joint < 0) return 0;
    for (int j = 0; j < DOF; ++j) x[j] = q[j];
    x[joint] = limit;
    residual_of(x, in, &position, &rotation);
    polish(x, in, &position, &rotation, POLISH_STEPS, 1u << joint);
    near_turn(x, s->seed);
    residual_of(x, in, &position, &rotation);
    if (!acceptable(position, rotation, 0)) return 0;
    free_values_of(x, lo, hi, v);
    if (nearest_at(s, v, lo, hi, 0, x, end) == HUGE_VAL) return 0;
    for (int j = 0; j < DOF; ++j)
        if (!(fabs(end[j] - x[j]) <= SAME_BRANCH)) return 0;
    const double farthest = seed_distance(q, s->seed, s->weights) * (1.0 + END_ROUNDING);
    if (!(seed_distance(end, s->seed, s->weights) <= farthest)) return 0;
    for (int j = 0; j < DOF; ++j) q[j] = end[j];
    return 1;
}
#endif

/* The solutions nearest the seed along its own branch (NAME_ik_solve_near's search with a seed, unless
 * SEARCH_GLOBAL; an SRS arm's too): the seed landed on the pose (land; where it stalls next to the pose, none:
 * the range is searched; where it runs off, the closed form's solution at the seed's own free values nearest
 * it, else seed_onto's NEAR_RESTARTS starts), slid along its self-motion
 * to the point nearest the seed (slide_nearest), and every solution at that point's free values, kept;
 * where the nearest of those is another branch's, that one slid in turn (SLIDES times at most); where a
 * limit cuts the branch next to the slid point, the branch's end (onto_the_limit); and
 * where the closed form has none on the slid point's branch (a family's representative elsewhere),
 * the point itself, polished with the free joints held (the same steps as seed_onto.py's). As
 * search_free: returns how many were written, nearest first, or BAD_POSE; *found 0 where nothing was
 * found (the caller then searches the free joints' range). */
static int search_near(const double *pose, const double *seed, const double *weights, int flags, double *solutions,
                       int max_solutions, int *found)
{
    double in[INPUTS] = { 0.0 }, q[DOF], landed[DOF], nearest[DOF], turned[DOF], lo[FREE_COUNT], hi[FREE_COUNT];
    double scaled[DOF], v[FREE_COUNT] = { 0.0 };
    free_search s;
    *found = 0;
    if (!read_pose(pose, in)) return 0;
    free_ranges(lo, hi);
    search_start(&s, pose, seed, scaled_weights(weights, scaled), flags, solutions, max_solutions);
    for (int j = 0; j < DOF; ++j) q[j] = seed[j];
    if (!land(q, in)) {
        double p, r;
        residual_of(q, in, &p, &r);
        /* the seed stalls next to the pose (a singular pose next to it: an elbow next to straight; a
         * limit in the way), where a slide cannot tell its branch: the search over the range */
        if (relative(p, r) <= STALLED_SEARCH) return 0;
        /* the seed runs off: the closed form's solution at the seed's own free values nearest it
         * starts the slide (a pseudo-random start's landing may lie on any branch); else those */
        free_values_of(seed, lo, hi, v);
        nearest_at(&s, v, lo, hi, 1, 0, nearest);
        if (s.error) return s.error;
        if (s.total > 0)
            for (int j = 0; j < DOF; ++j) q[j] = nearest[j];
        else if (!seed_onto(pose, seed, NEAR_RESTARTS, q))
            return 0;
    }
    for (int j = 0; j < DOF; ++j) landed[j] = q[j];
    for (int round = 0; round < SLIDES; ++round) {
        double held[FREE_COUNT];
        int same = 1, repeat = round > 0;
        slide_nearest(in, seed, s.weights, q);
        free_values_of(q, lo, hi, held);
        for (int k = 0; k < FREE_COUNT; ++k) repeat &= held[k] == v[k];
        if (repeat) break; /* the slide did not move the free joints: those solutions again */
        for (int k = 0; k < FREE_COUNT; ++k) v[k] = held[k];
        const int before = s.total;
        nearest_at(&s, v, lo, hi, 1, 0, nearest);
        if (s.error) return s.error;
        for (int j = 0; j < DOF; ++j) turned[j] = q[j];
        near_turn(turned, seed);
        const int here = s.total > before; /* solutions at the slid point's free values */
        for (int j = 0; j < DOF && same && here; ++j) same = fabs(nearest[j] - turned[j]) <= SAME_BRANCH;
        if (here && same) {
#if FREE_COUNT == 1
            if (at_a_limit(nearest)) { /* a limit cuts the branch there, and the slide stops a little short of it */
                if (!onto_the_limit(&s, nearest, in, lo, hi)) refine_nearest(&s, nearest, lo, hi);
                if (s.error) return s.error;
                keep_refined(&s, nearest);
            }
#endif
            break;
        }
        if (!here || seed_distance(nearest, seed, s.weights) >= seed_distance(turned, seed, s.weights)) {
#if FREE_COUNT == 1
            /* the slide ended against a limit where the closed form's solution at its free value lies
             * past it (a rounding of the landing): the branch's end, landed on */
            const int end = at_a_limit(turned) && onto_the_limit(&s, turned, in, lo, hi);
            if (s.error) return s.error;
            if (end) {
                keep_refined(&s, turned);
                break;
            }
#endif
            /* none there, or none on its branch (a family's representative elsewhere): the point itself */
            if (polished_on_pose(turned, in, seed, flags)) keep_refined(&s, turned);
#if FREE_COUNT == 1
            if (here) { /* or the point lies off the branch along a nearly null direction (an elbow next
                         * to straight): the branch refined from the closed form's nearest there */
                refine_nearest(&s, nearest, lo, hi);
                if (s.error) return s.error;
                keep_refined(&s, nearest);
            }
#endif
            break;
        }
        for (int j = 0; j < DOF; ++j) q[j] = nearest[j]; /* another branch is nearer: slide it */
    }
    if (s.total == 0) { /* nothing at the slid point: the landed point's */
        free_values_of(landed, lo, hi, v);
        nearest_at(&s, v, lo, hi, 1, 0, nearest);
        if (s.error) return s.error;
    }
#if FREE_COUNT > 1
    if (s.kept) { /* over two, Gauss-Newton's slide ends short: the nearest refined over both */
        double best[DOF];
        int first = 0;
        for (int i = 1; i < s.kept; ++i)
            if (after(&s, s.out + DOF * first, s.out + DOF * i)) first = i;
        for (int j = 0; j < DOF; ++j) best[j] = s.out[DOF * first + j];
        refine_nearest(&s, best, lo, hi);
        keep_refined(&s, best);
    }
#endif
    *found = s.total - heap_sort(&s);
    return s.kept;
}

/* The solutions at free values v, kept; best and *best_d the nearest when it comes nearer (or first). */
static void sample(free_search *s, const double *v, const double *lo, const double *hi, double *best, double *best_d)
{
    double nearest[DOF];
    const int before = s->total;
    const double d = nearest_at(s, v, lo, hi, 1, 0, nearest);
    if (s->total > before && (before == 0 || d < *best_d)) {
        *best_d = d;
        for (int j = 0; j < DOF; ++j) best[j] = nearest[j];
    }
}

/* sample() at the free values of q, each inside its range. */
static void sample_at(free_search *s, const double *q, const double *lo, const double *hi, double *best, double *best_d)
{
    double v[FREE_COUNT];
    free_values_of(q, lo, hi, v);
    sample(s, v, lo, hi, best, best_d);
}

/* Every solution found over the free joints' ranges, nearest the seed (NULL: mid-range) first: the
 * free values where the seed lands on the pose (seed_onto), the seed's own free values and those
 * next to them (NEAR_SEED along each), and SAMPLES values across each range (its limits, or one
 * turn; FINER times finer where none has a solution, then where RESTARTS numeric starts land), then
 * the nearest refined. Returns how many were written (the nearest max_solutions), or the closed form's
 * BAD_POSE; *found how many were found. ALL_TURNS is not taken (each sample's solutions are turned
 * nearest the seed). */
static int search_free(const double *pose, const double *seed_in, const double *weights, int flags, double *solutions,
                       int max_solutions, int *found)
{
    double lo[FREE_COUNT], hi[FREE_COUNT], spacing[FREE_COUNT], near[FREE_COUNT][7];
    double seed[DOF], best[DOF], landed[DOF], scaled[DOF], best_d = HUGE_VAL;
    int near_count[FREE_COUNT], counts[FREE_COUNT], total_near = 1;
    free_search s;
    for (int j = 0; j < DOF; ++j) seed[j] = seed_in ? seed_in[j] : limited[j] ? 0.5 * (lower[j] + upper[j]) : 0.0;
    free_ranges(lo, hi);
    for (int k = 0; k < FREE_COUNT; ++k) {
        const int joint = free_joints[k];
        spacing[k] = (hi[k] - lo[k]) / SAMPLES;
        near_count[k] = 0;
        for (int i = 0; i < 7; ++i) { /* the seed's value and those next to it, each once inside the range */
            const double v = inside_range(k, seed[joint] + NEAR_SEED[i] * spacing[k], lo, hi);
            int repeat = 0;
            for (int r = 0; r < near_count[k]; ++r) repeat |= near[k][r] == v;
            if (!repeat) near[k][near_count[k]++] = v;
        }
        total_near *= near_count[k];
    }
    search_start(&s, pose, seed, scaled_weights(weights, scaled), flags, solutions, max_solutions);
    const int has_landed = seed_onto(pose, seed, 1, landed);
    if (has_landed) sample_at(&s, landed, lo, hi, best, &best_d); /* before the samples, and once */
    for (int fineness = 1; fineness == 1 || (fineness <= FINER && s.total == 0); fineness += FINER - 1) { /* the samples, then finer where none */
        int grid = 1;
        for (int k = 0; k < FREE_COUNT; ++k) grid *= counts[k] = hi[k] > lo[k] ? fineness * SAMPLES : 1; /* one value: once */
        for (int index = fineness == 1 ? -total_near : 0; index < grid; ++index) {
            double v[FREE_COUNT];
            for (int k = FREE_COUNT - 1, rest = index < 0 ? index + total_near : index; k >= 0; --k) {
                const int count = index < 0 ? near_count[k] : counts[k], i = rest % count; /* the first slowest */
                rest /= count;
                v[k] = index < 0 ? near[k][i] : lo[k] + spacing[k] * (i + 0.5) / fineness;
            }
            if (fineness == 1) { /* each value once: where the seed landed (sampled first), the seed's own, the grid */
                double own[FREE_COUNT] = { 0.0 };
                int at_landed = has_landed, at_near = index >= 0;
                if (has_landed) free_values_of(landed, lo, hi, own);
                for (int k = 0; k < FREE_COUNT; ++k) {
                    int listed = 0;
                    for (int r = 0; r < near_count[k]; ++r) listed |= near[k][r] == v[k];
                    at_landed &= v[k] == own[k];
                    at_near &= listed;
                }
                if (at_landed || at_near) continue;
            }
            sample(&s, v, lo, hi, best, &best_d);
            if (s.error) return s.error;
        }
    }
    if (s.total == 0 && seed_onto(pose, seed, RESTARTS, landed)) /* a sliver no sample hits */
        sample_at(&s, landed, lo, hi, best, &best_d);
    *found = s.total;
    if (s.total == 0) return 0;
    refine_nearest(&s, best, lo, hi);
    keep_refined(&s, best);
    *found = s.total - heap_sort(&s);
    return s.kept;
}
