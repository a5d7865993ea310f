/* A redundant arm's solutions nearest a seed, searched over its free joint (the same steps as
 * templates/python/runtime/free_search.py, whose docstring gives the problem and the search): every
 * evaluation is the closed form at one free value, and no allocation. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

#define FREE_SAMPLES 24 /* samples of the free joint's range */
/* ... and the seed's own free value with six next to it, in sample spacings (see the Python runtime) */
static const double NEAR_SEED[7] = { 0.0, -0.125, 0.125, -0.25, 0.25, -0.5, 0.5 };
#define FIRST_STEP 1e-4 /* radians: the first step of the refinement along the branch (doubling downhill) */
#define GOLDEN_TOL 1e-7 /* radians or metres: the golden-section steps stop at a bracket this wide */
#define GOLDEN_STEPS 60 /* ... or after this many */
#define FAR_SEED 1e3    /* radians: a seed farther than this from a joint's value is not turned towards */

static int solve_at(const double *pose, const double *free, int flags, double *solutions, int max_solutions,
                    int *status, int *singular, int *free_mask, int *representative);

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

typedef struct {
    const double *pose, *seed, *weights; /* weights: of the distance to the seed (NULL: all 1) */
    int flags;
    double *out; /* the solutions kept, a max-heap by distance to the seed while searching */
    int capacity, kept, total;
    int error; /* a closed form's call that could not read the pose: BAD_POSE */
} free_search;

static void heap_swap(double *a, double *b)
{
    for (int j = 0; j < DOF; ++j) {
        const double t = a[j];
        a[j] = b[j];
        b[j] = t;
    }
}

/* Row i moved down the max-heap of the first n rows (the farthest from the seed at the root). */
static void heap_down(free_search *s, int i, int n)
{
    for (;;) {
        int top = i;
        const int left = 2 * i + 1, right = left + 1;
        if (left < n && seed_distance(s->out + DOF * left, s->seed, s->weights) > seed_distance(s->out + DOF * top, s->seed, s->weights)) top = left;
        if (right < n && seed_distance(s->out + DOF * right, s->seed, s->weights) > seed_distance(s->out + DOF * top, s->seed, s->weights)) top = right;
        if (top == i) return;
        heap_swap(s->out + DOF * i, s->out + DOF * top);
        i = top;
    }
}

/* One more solution found: kept while there is room, else in place of the farthest when nearer. */
static void heap_push(free_search *s, const double *q)
{
    s->total += 1;
    if (s->kept < s->capacity) {
        int i = s->kept++;
        for (int j = 0; j < DOF; ++j) s->out[DOF * i + j] = q[j];
        while (i > 0 && seed_distance(s->out + DOF * ((i - 1) / 2), s->seed, s->weights) < seed_distance(s->out + DOF * i, s->seed, s->weights)) {
            heap_swap(s->out + DOF * ((i - 1) / 2), s->out + DOF * i);
            i = (i - 1) / 2;
        }
    } else if (s->capacity > 0 && seed_distance(q, s->seed, s->weights) < seed_distance(s->out, s->seed, s->weights)) {
        for (int j = 0; j < DOF; ++j) s->out[j] = q[j];
        heap_down(s, 0, s->kept);
    }
}

/* The least distance to the seed over every solution with the free joint at v (HUGE_VAL for none or
 * outside [lo, hi], a continuous joint's v taken modulo 2π), that solution in nearest; each one turned
 * nearest the seed, and kept when `keep`. */
static double nearest_at(free_search *s, double v, double lo, double hi, int keep, double *nearest)
{
    double found[MAX_SOLUTIONS * DOF], best = HUGE_VAL;
    int n;
    if (revolute[FREE_JOINT] && !limited[FREE_JOINT])
        v = remainder(v, TWO_PI); /* a continuous free joint: its range is a circle, the search goes on across ±π */
    else if (!(v >= lo && v <= hi))
        return HUGE_VAL;
    n = solve_at(s->pose, &v, s->flags, found, MAX_SOLUTIONS, 0, 0, 0, 0);
    if (n < 0) s->error = n;
    for (int i = 0; i < n && i < MAX_SOLUTIONS; ++i) {
        double *q = found + DOF * i;
        near_turn(q, s->seed);
        if (keep) heap_push(s, q);
        const double d = seed_distance(q, s->seed, s->weights);
        if (i == 0 || d < best) { /* the first where every distance overflows, as Python's min */
            best = d;
            for (int j = 0; j < DOF; ++j) nearest[j] = q[j];
        }
    }
    return best;
}

/* best moved to the solution nearest the seed next to it: the least distance over every branch,
 * followed from best's free value by doubling steps while it falls, then golden-section steps in the
 * bracket found (one evaluation a step). Every evaluation that comes nearer replaces best. */
static void refine_free(free_search *s, double *best, double lo, double hi)
{
    const double ratio = 0.6180339887498949; /* (√5 − 1) / 2 */
    const double v0 = best[FREE_JOINT], d0 = seed_distance(best, s->seed, s->weights);
    const int turning = revolute[FREE_JOINT] && !limited[FREE_JOINT]; /* a continuous free joint: a circle */
    double a = turning ? v0 - FIRST_STEP : fmax(lo, v0 - FIRST_STEP), b = turning ? v0 + FIRST_STEP : fmin(hi, v0 + FIRST_STEP);
    double kept = d0, at[DOF];
#define FREE_TRY(v, d) \
    do { \
        d = nearest_at(s, v, lo, hi, 0, at); \
        if (d < kept) { \
            kept = d; \
            for (int j = 0; j < DOF; ++j) best[j] = at[j]; \
        } \
    } while (0)
    for (int sign = 1; sign >= -1; sign -= 2) {
        double step = FIRST_STEP, previous = v0, v = v0 + sign * FIRST_STEP, d, d_after;
        FREE_TRY(v, d);
        if (!(d < d0)) continue;
        for (;;) { /* downhill: double the step while the distance keeps falling */
            step *= 2.0;
            const double after = v + sign * step;
            FREE_TRY(after, d_after);
            if (!(d_after < d)) {
                a = fmin(previous, after);
                b = fmax(previous, after);
                break;
            }
            previous = v;
            v = after;
            d = d_after;
        }
        break;
    }
    double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a), f1, f2;
    FREE_TRY(x1, f1);
    FREE_TRY(x2, f2);
    for (int k = 0; k < GOLDEN_STEPS && b - a > GOLDEN_TOL; ++k) {
        if (f1 <= f2) { /* the minimum is in [a, x2] */
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - ratio * (b - a);
            FREE_TRY(x1, f1);
        } else { /* in [x1, b] */
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + ratio * (b - a);
            FREE_TRY(x2, f2);
        }
    }
#undef FREE_TRY
}

/* Every solution found over the free joint's range, nearest the seed (NULL: mid-range) first: the
 * seed's own free value, six next to it (NEAR_SEED) and FREE_SAMPLES values across the range (its
 * limits, or one turn; four times finer where none has a solution), then the nearest refined. Returns how many were written
 * (the nearest max_solutions), or the closed form's BAD_POSE; *found how many were found. ALL_TURNS
 * is not taken (each sample's solutions are turned nearest the seed). */
static int search_free(const double *pose, const double *seed_in, const double *weights, int flags, double *solutions,
                       int max_solutions, int *found)
{
    const double lo = limited[FREE_JOINT] ? lower[FREE_JOINT] : -0.5 * TWO_PI;
    const double hi = limited[FREE_JOINT] ? upper[FREE_JOINT] : 0.5 * TWO_PI;
    const double spacing = (hi - lo) / FREE_SAMPLES;
    double seed[DOF], best[DOF], nearest[DOF], scaled[DOF], best_d = HUGE_VAL;
    free_search s;
    for (int j = 0; j < DOF; ++j) seed[j] = seed_in ? seed_in[j] : limited[j] ? 0.5 * (lower[j] + upper[j]) : 0.0;
    s.pose = pose;
    s.seed = seed;
    s.weights = 0;
    if (weights) { /* scaled to a largest of 1: the same order, and no product overflows */
        double largest = 0.0;
        for (int j = 0; j < DOF; ++j) largest = weights[j] > largest ? weights[j] : largest;
        for (int j = 0; j < DOF; ++j) scaled[j] = weights[j] / largest;
        s.weights = scaled;
    }
    s.flags = flags & ~1;
    s.out = solutions;
    s.capacity = max_solutions;
    s.kept = s.total = s.error = 0;
    double near[7];
    int near_count = 0;
    for (int i = 0; i < 7; ++i) { /* the seed's value and those next to it, each once inside the range */
        const double v = fmin(fmax(seed[FREE_JOINT] + NEAR_SEED[i] * spacing, lo), hi);
        int repeat = 0;
        for (int r = 0; r < near_count; ++r) repeat |= near[r] == v;
        if (!repeat) near[near_count++] = v;
    }
    for (int fineness = 1; fineness <= 4 && s.total == 0; fineness += 3) /* the samples, then four times finer */
        for (int k = fineness == 1 ? -near_count : 0; k < fineness * FREE_SAMPLES; ++k) {
            const double v = k < 0 ? near[k + near_count] : lo + spacing * (k + 0.5) / fineness;
            const int before = s.total;
            const double d = nearest_at(&s, v, lo, hi, 1, nearest);
            if (s.error) return s.error;
            if (s.total > before && (before == 0 || d < best_d)) {
                best_d = d;
                for (int j = 0; j < DOF; ++j) best[j] = nearest[j];
            }
        }
    *found = s.total;
    if (s.total == 0) return 0;
    refine_free(&s, best, lo, hi);
    {
        int repeat = 0;
        for (int i = 0; i < s.kept && !repeat; ++i) {
            int j = 0;
            while (j < DOF && s.out[DOF * i + j] == best[j]) ++j;
            repeat = j == DOF;
        }
        if (!repeat) heap_push(&s, best);
        *found = s.total;
    }
    for (int end = s.kept - 1; end > 0; --end) { /* the heap sorted: nearest first */
        heap_swap(s.out, s.out + DOF * end);
        heap_down(&s, 0, end);
    }
    return s.kept;
}
