/* The family scan: starts for the isolated solutions a true model has where its snapped model has a
 * family, found by turning an end joint along the family. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* The member of the snapped family at turn d of end turn i nearest `near_q`, into out: the closed form
 * at the E(-d)-moved poses, joint k turned back by d. 1, or 0 when there is none. */
static int family_member(const double *in, int i, double d, const double *near_q, double *out)
{
    double target[INPUTS], ref[DOF];
    ik_sink near;
    const int j = turn_joint[i];
    turned_about(in, turn_axis[i], turn_point[i], turn_at_tool[i], -d, target);
    for (int k = 0; k < DOF; ++k) ref[k] = near_q[k];
    ref[j] -= d;
    sink_init(&near, target, 0, 0, 0);
    near.nearest_to = ref;
    near.family_only = 1;
    closed_form(&near, target);
    if (!(near.nearest_gap < HUGE_VAL)) return 0;
    for (int k = 0; k < DOF; ++k) out[k] = near.nearest[k] + (k == j ? d : 0.0);
    return 1;
}

/* q polished on the true model with joint j held (in place); returns its badness. */
static double held_fit(double *q, const double *in, int j)
{
    double position, rotation;
    residual_of(q, in, &position, &rotation);
    polish(q, in, &position, &rotation, HELD_STEPS, FREE_MASK | 1u << j);
    return badness(position, rotation);
}

/* 1 when value g of a cyclic profile of n (have[] marks the defined ones) is locally least. */
static int is_minimum(const double *bad, const int *have, int n, int g)
{
    const int l = (g + n - 1) % n, r = (g + 1) % n;
    return have[g] && (!have[l] || bad[g] <= bad[l]) && (!have[r] || bad[g] <= bad[r]);
}

/* A start of the scan: polished with SCAN_STEPS steps, then accepted. */
static void scan_seed(ik_sink *s, const double *q, int *recovered)
{
    double seed[DOF], position, rotation;
    for (int k = 0; k < DOF; ++k) seed[k] = q[k];
    residual_of(seed, s->in, &position, &rotation);
    polish(seed, s->in, &position, &rotation, SCAN_STEPS, FREE_MASK);
    accept_seed(s, seed, 1, 0, recovered);
}

/* Starts for the isolated solutions the true model has where the snapped one has a family through
 * `at`. Turning end joint k by d maps the solutions of E(-d)-moved poses onto those of T (q + d e_k),
 * so the closed form at each turn d = 2 pi g / SCAN gives a member of the family (tracked by the
 * nearest). Two profiles along it point at the true solutions: the members' own residual, and the
 * least residual at each turn (the member polished with joint k held), which vanishes there. The local
 * minima of each and their neighbours are the starts, and the held profile is sampled four times finer
 * around its minima: a valley may hold the two solutions of a fold. */
static void family_scan(ik_sink *s, const double *at, int *recovered)
{
    double track[2][SCAN][DOF], bad[2][SCAN], fine[7][DOF], fine_bad[7];
    int have[SCAN], fine_have[7];
    const double step = TWO_PI / SCAN;
    for (int i = 0; i < END_TURNS; ++i) {
        const int j = turn_joint[i];
        const double *previous = at;
        int moves = 0, first = -1;
        for (int g = 0; g < SCAN; ++g) {
            double position, rotation;
            have[g] = family_member(s->in, i, g * step, previous, track[0][g]);
            if (!have[g]) continue;
            previous = track[0][g];
            residual_of(track[0][g], s->in, &position, &rotation);
            bad[0][g] = badness(position, rotation);
            if (first < 0) first = g;
            moves |= gap(track[0][g], track[0][first]) > 1e-6;
        }
        if (!moves) continue; /* turning this joint does not move along the family */
        for (int g = 0; g < SCAN; ++g) {
            if (!have[g]) continue;
            for (int k = 0; k < DOF; ++k) track[1][g][k] = track[0][g][k];
            bad[1][g] = held_fit(track[1][g], s->in, j);
        }
        for (int p = 0; p < 2; ++p)
            for (int g = 0; g < SCAN; ++g) {
                const int around[3] = { g, (g + SCAN - 1) % SCAN, (g + 1) % SCAN };
                if (!is_minimum(bad[p], have, SCAN, g)) continue;
                for (int a = 0; a < 3; ++a)
                    if (have[around[a]]) scan_seed(s, track[p][around[a]], recovered);
            }
        for (int g = 0; g < SCAN; ++g) {
            if (!is_minimum(bad[1], have, SCAN, g)) continue;
            for (int k = -3; k <= 3; ++k) {
                double *f = fine[k + 3];
                if (k == 0) {
                    for (int c = 0; c < DOF; ++c) f[c] = track[0][g][c];
                    fine_have[3] = 1;
                } else {
                    fine_have[k + 3] = family_member(s->in, i, (g + k / 4.0) * step, track[0][g], f);
                }
                if (fine_have[k + 3]) fine_bad[k + 3] = held_fit(f, s->in, j);
            }
            for (int m = 1; m < 6; ++m)
                if (m != 3 && is_minimum(fine_bad, fine_have, 7, m)) scan_seed(s, fine[m], recovered);
        }
    }
}
