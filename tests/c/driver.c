/* Test driver for a generated C solver: reads poses from stdin, prints every solution.
 *
 * Built by tests/test_c_backend.py with -DIK_HEADER='"<name>_ik.h"' -DIK_SOLVE_EX=<name>_ik_solve_ex
 * -DIK_FK=<name>_fk -DIK_DOF=<NAME>_IK_DOF -DIK_MAX=<NAME>_IK_MAX_SOLUTIONS
 * -DIK_TARGETS=<NAME>_IK_TARGETS, and with sanitizers.
 * Input: one target a line, "flags p0 ... p15" (16 numbers per target pose). Output a line per
 * target, "count status singular mask", then one line per solution with DOF numbers, then the fk of
 * each solution (16 numbers per target frame).
 */
#include <stdio.h>
#include IK_HEADER

int main(void)
{
    double pose[16 * IK_TARGETS], solutions[IK_MAX * IK_DOF], back[16 * IK_TARGETS];
    int flags;
    while (scanf("%d", &flags) == 1) {
        int status = -1, singular = -1, mask = -1, representative = -2;
        for (int k = 0; k < 16 * IK_TARGETS; ++k)
            if (scanf("%lf", &pose[k]) != 1) return 2;
        {
            const int n = IK_SOLVE_EX(pose, flags, solutions, IK_MAX, &status, &singular, &mask, &representative);
            printf("%d %d %d %d\n", n, status, singular, mask);
            for (int s = 0; s < n; ++s) {
                for (int j = 0; j < IK_DOF; ++j) printf("%.17g ", solutions[s * IK_DOF + j]);
                printf("\n");
                IK_FK(solutions + s * IK_DOF, back);
                for (int k = 0; k < 16 * IK_TARGETS; ++k) printf("%.17g ", back[k]);
                printf("\n");
            }
        }
    }
    return 0;
}
