/* Driver of the general 6R runtime (templates/c/runtime/general_6r.c) for tests/test_general_6r.py.
 * stdin: "eig n" and n*n numbers (row-major, n <= 24): prints the eigenvalues as "re im" lines; or "roots m"
 * and the m table numbers, then the 126 pose terms: prints the 72 outputs. */
#include <stdio.h>
#include <string.h>

#include "robot_stand_in.h"

#include "general_6r.c"

int main(void)
{
    char mode[8];
    int n;
    if (scanf("%7s %d", mode, &n) != 2) return 2;
    if (strcmp(mode, "eig") == 0) {
        static double a[G6R_C][G6R_C], re[G6R_C], im[G6R_C];
        if (n < 1 || n > G6R_C) return 2;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                if (scanf("%lf", &a[i][j]) != 1) return 2;
        g6r_balance(a, n);
        g6r_hessenberg(a, n);
        const int count = g6r_eigenvalues(a, n, re, im);
        for (int k = 0; k < count; ++k) printf("%.17g %.17g\n", re[k], im[k]);
        return 0;
    }
    static double table[G6R_WEIGHTS + G6R_N * 2 * G6R_ROWS], in[9 * G6R_ROWS], out[3 * G6R_C];
    if (n > (int)(sizeof table / sizeof table[0])) return 2;
    for (int k = 0; k < n; ++k)
        if (scanf("%lf", &table[k]) != 1) return 2;
    for (int k = 0; k < 9 * G6R_ROWS; ++k)
        if (scanf("%lf", &in[k]) != 1) return 2;
    int roots = 0, doubt = 0;
    general_6r_roots(table, in, out, &roots, &doubt);
    for (int k = 0; k < 3 * G6R_C; ++k) printf("%.17g\n", out[k]);
    printf("%d\n", doubt); /* last: whether the eliminant was degenerate at this pose */
    return 0;
}
