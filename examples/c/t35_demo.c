/*
 * t35_demo: a minimal firmware-style user of librho3_trafo (transformation T35 through the
 * C header include/rho3_trafo.h).
 *
 *   t35_demo [MACHINE_DATA.toml]        (default fixtures/md/piap120.toml; run from the repo)
 *
 * It does what a controller's trafo task does: load the machine data into one kinematics slot
 * at start-up, then per interpolation cycle call RTRANP35 (TCP -> axes) with the axes of the
 * previous cycle as old values, and VTRANP35 (axes -> TCP) for the actual position; every
 * call is judged by TRANS_ERR.
 */
#include "rho3_trafo.h"

#include <stdio.h>
#include <string.h>

#define KIN 1

/* const double * (not const REALFELD *): C before C23 does not convert REALFELD * to a
 * pointer to a const array implicitly. */
static void print6(const char *what, const double *v)
{
    printf("  %-4s %11.4f %11.4f %11.4f %10.4f %10.4f %10.4f\n", what, v[0], v[1], v[2], v[3], v[4],
           v[5]);
}

static double max_diff(const double *a, const double *b)
{
    double m = 0.0, d;
    int j;
    for (j = 0; j < 6; j++) {
        d = a[j] > b[j] ? a[j] - b[j] : b[j] - a[j];
        if (d > m) m = d;
    }
    return m;
}

int main(int argc, char **argv)
{
    const char *md = argc > 1 ? argv[1] : "fixtures/md/piap120.toml";
    static const double cycle_axes[3][6] = {
        {0.0, 0.0, 0.0, 0.0, 30.0, 0.0},
        {10.0, 20.0, -30.0, 40.0, 50.0, 60.0},
        {-45.0, 35.0, 10.0, -120.0, -20.0, 200.0},
    };
    const TTRAFO_GLOBAL *slot = &TRAFO_GLOBAL[KIN - 1];
    REALFELD mk, rk, axes;
    int16_t err;
    int i;

    /* Start-up: machine data into slot KIN. */
    err = rho3_md_load_toml(KIN, md);
    if (err != RHO3_TRANS_OK) {
        fprintf(stderr, "t35_demo: %s: TRANS_ERR %d (%s)\n", md, err, rho3_trans_err_text(err));
        return 1;
    }
    printf("%s -> KIN %d: RTYP %d, AXANZ %d, PM_1 %d, L56 %.4f mm, MAX_ITER %d\n", md, KIN,
           slot->RTYP, slot->AXANZ, slot->VAR.V34.PM_1, slot->VAR.V34.L56,
           slot->VAR.V34.MAX_ITER);

    memset(axes, 0, sizeof axes); /* the axes of the "previous cycle" */
    for (i = 0; i < 3; i++) {
        memset(mk, 0, sizeof mk);
        memcpy(mk, cycle_axes[i], sizeof cycle_axes[i]);
        memset(rk, 0, sizeof rk); /* old O, A, T = 0 */
        VTRANP35(&mk, &rk, KIN);  /* axes -> TCP */
        if (TRANS_ERR != RHO3_TRANS_OK) {
            printf("VTRANP35: TRANS_ERR %d (%s)\n", TRANS_ERR, rho3_trans_err_text(TRANS_ERR));
            return 1;
        }
        printf("cycle %d\n", i + 1);
        print6("MK", mk);
        print6("RK", rk);
        /* The old values of RTRAN: the axes of the previous cycle, slightly off. */
        memcpy(axes, mk, sizeof axes);
        axes[0] += 0.5;
        axes[4] -= 0.5;
        RTRANP35(&rk, &axes, KIN); /* TCP -> axes */
        if (TRANS_ERR != RHO3_TRANS_OK) {
            printf("RTRANP35: TRANS_ERR %d (%s)\n", TRANS_ERR, rho3_trans_err_text(TRANS_ERR));
            return 1;
        }
        print6("MK'", axes);
        printf("  RTRANP35: %d iterations, max |MK' - MK| = %.1e deg\n", slot->VAR.V34.IK_ITER,
               max_diff(axes, mk));
    }

    /* A point out of reach: RTRANP35 fails and leaves the axes untouched. */
    memset(rk, 0, sizeof rk);
    rk[0] = 9000.0;
    memcpy(mk, axes, sizeof mk);
    RTRANP35(&rk, &axes, KIN);
    printf("RTRANP35 at X = 9000 mm: TRANS_ERR %d (%s), axes unchanged: %s\n", TRANS_ERR,
           rho3_trans_err_text(TRANS_ERR), memcmp(mk, axes, sizeof mk) == 0 ? "yes" : "NO");
    printf("TRF_CNT = %d\n", TRF_CNT);
    return 0;
}
