/*
 * C harness of the rho3 T35 C ABI (include/rho3_trafo.h, librho3_trafo.a).
 *
 *   harness [--md DIR] [--points DIR] [--golden DIR] [--no-golden] [--quiet]
 *
 * Run from the repository root (defaults: fixtures/md, fixtures/points, fixtures/golden).
 *  1. Direct checks of the boundary: bad KIN, NULL pointers, non-finite inputs, slots not
 *     initialised, aliasing, TRF_CNT, TRAFO_INIT35 from a TTRAN built in C, machine-data
 *     errors, ARC_TAN, the error texts, SEMA_TRAFO.
 *  2. Golden cases: every MD.toml of the md directory is loaded into KIN 1 with
 *     rho3_md_load_toml; every row of POINTS/MD_vtran.csv and POINTS/MD_rtran.csv goes
 *     through VTRANP35 / RTRANP35 and is compared with GOLDEN/MD_{vtran,rtran}.csv as the Rust
 *     golden test does: numbers within 1e-9 (RK O, A, T modulo 360), the same TRANS_ERR, and
 *     on failure the output array left exactly as it was. A KIN outside int8_t is not passed
 *     (truncated) to the library: the harness maps it to TRANS_ERR 8 itself.
 * The layout of every record is checked at compile time (layout_asserts.h, from the Free
 * Pascal layout dump). Exit status 0 only if every check and every case passed.
 */
#define _POSIX_C_SOURCE 200809L

#include "rho3_trafo.h"
#include "layout_asserts.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TOL 1e-9
#define MAX_LINE 65536
#define MAX_TOK 128
#ifndef MAX_PRINT
#define MAX_PRINT 20 /* mismatch lines printed per file (-DMAX_PRINT=N for more) */
#endif

static int g_checks_ok, g_checks_bad;
static long g_cases_ok, g_cases_bad;
static int g_quiet;

static void check(int ok, const char *fmt, ...)
{
    va_list ap;
    if (ok) {
        g_checks_ok++;
        return;
    }
    g_checks_bad++;
    fputs("FAIL check: ", stdout);
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    fputc('\n', stdout);
}

/* Bit-for-bit equality of two REALFELDs (NaN payloads and -0 included). */
static int same_bits(const double *a, const double *b)
{
    return memcmp(a, b, sizeof(REALFELD)) == 0;
}

static void fill(REALFELD *f, const double *v, int n)
{
    int i;
    memset(f, 0, sizeof(REALFELD));
    for (i = 0; i < n; i++) (*f)[i] = v[i];
}

/* ------------------------------------------------------------------------------------------ */
/* Direct checks                                                                               */
/* ------------------------------------------------------------------------------------------ */

static const double MK0[7] = {10.0, 20.0, -30.0, 40.0, 50.0, 60.0, 0.0};

static TTRAN piap120_tran(void)
{
    /* The values of fixtures/md/piap120.toml, filled in C field by field. */
    TTRAN t;
    memset(&t, 0, sizeof t);
    t.RTYP = RHO3_RTYP_T35;
    t.RESERV1_BYTE = 1; /* PM_1 */
    t.RESERV2_BYTE = 6; /* AXANZ */
    t.ACHS_LANG.L.L1 = 0.0;
    t.ACHS_LANG.L.L2 = 1150.0;
    t.ACHS_LANG.L.L3 = 350.0;
    t.ACHS_LANG.L.L4 = 41.0;
    t.ACHS_LANG.L.L5 = 1200.0;
    t.ACHS_LANG.L.L6 = 120.0;
    t.ACHS_LANG.L.L7 = 0.0;
    return t;
}

static void check_texts(void)
{
    int c;
    check(strcmp(rho3_trans_err_text(RHO3_TRANS_OK), "ok") == 0, "text of 0");
    for (c = 1; c <= 15; c++) {
        const char *s = rho3_trans_err_text((int16_t)c);
        check(s != NULL && strlen(s) > 3 && strcmp(s, "unknown TRANS_ERR code") != 0,
              "text of %d", c);
    }
    check(strcmp(rho3_trans_err_text(16), "unknown TRANS_ERR code") == 0, "text of 16");
    check(strcmp(rho3_trans_err_text(-1), "unknown TRANS_ERR code") == 0, "text of -1");
    check(strstr(rho3_trans_err_text(RHO3_TRANS_ERR_OUT_OF_REACH), "reach") != NULL,
          "text of 2 names the reach");
}

static void check_arc_tan(void)
{
    check(ARC_TAN(1.0, 1.0) == atan(1.0), "ARC_TAN(1,1)");
    check(ARC_TAN(0.0, -1.0) == -3.1415927, "ARC_TAN(0,-1) = -PI_");
    check(ARC_TAN(1.0, 1e-7) == 1.5707963, "ARC_TAN(1,1e-7) = PI_HALBE");
    check(ARC_TAN(-1.0, 0.0) == -1.5707963, "ARC_TAN(-1,0) = -PI_HALBE");
    check(ARC_TAN(0.0, 0.0) == 0.0, "ARC_TAN(0,0) = 0");
    check(fabs(ARC_TAN(1.0, -1.0) - (atan(-1.0) + 3.1415927)) < 1e-15, "ARC_TAN(1,-1)");
}

static void check_kin_out_of_range(void)
{
    static const int8_t bad[] = {0, 11, -1, 127, -128};
    size_t i;
    TTRAN t = piap120_tran();
    for (i = 0; i < sizeof bad; i++) {
        REALFELD mk, rk, mk0, rk0;
        fill(&mk, MK0, 6);
        fill(&rk, MK0, 6);
        rk[0] = 7.0;
        memcpy(mk0, mk, sizeof mk);
        memcpy(rk0, rk, sizeof rk);
        TRANS_ERR = -99;
        VTRANP35(&mk, &rk, bad[i]);
        check(TRANS_ERR == RHO3_TRANS_ERR_KIN_OUT_OF_RANGE, "VTRAN kin %d: %d", bad[i], TRANS_ERR);
        check(same_bits(rk, rk0) && same_bits(mk, mk0), "VTRAN kin %d wrote", bad[i]);
        TRANS_ERR = -99;
        RTRANP35(&rk, &mk, bad[i]);
        check(TRANS_ERR == RHO3_TRANS_ERR_KIN_OUT_OF_RANGE, "RTRAN kin %d: %d", bad[i], TRANS_ERR);
        check(same_bits(rk, rk0) && same_bits(mk, mk0), "RTRAN kin %d wrote", bad[i]);
        check(TRAFO_INIT35(&t, bad[i]) == RHO3_TRANS_ERR_KIN_OUT_OF_RANGE, "INIT kin %d", bad[i]);
        check(rho3_md_load_toml(bad[i], "fixtures/md/piap120.toml") ==
                  RHO3_TRANS_ERR_KIN_OUT_OF_RANGE, "load kin %d", bad[i]);
        VTRANP35(NULL, NULL, bad[i]);
        check(TRANS_ERR == RHO3_TRANS_ERR_KIN_OUT_OF_RANGE, "kin before NULL (kin %d)", bad[i]);
    }
}

static void check_null_pointers(void)
{
    REALFELD a, a0;
    fill(&a, MK0, 6);
    memcpy(a0, a, sizeof a);
    VTRANP35(NULL, &a, 1);
    check(TRANS_ERR == RHO3_TRANS_ERR_NULL_POINTER && TRAFO_GLOBAL[0].TRANS_ERR == 11,
          "VTRAN mk NULL: %d/%d", TRANS_ERR, TRAFO_GLOBAL[0].TRANS_ERR);
    VTRANP35(&a, NULL, 1);
    check(TRANS_ERR == RHO3_TRANS_ERR_NULL_POINTER, "VTRAN rk NULL: %d", TRANS_ERR);
    RTRANP35(NULL, &a, 1);
    check(TRANS_ERR == RHO3_TRANS_ERR_NULL_POINTER && TRAFO_GLOBAL[0].TRANS_ERR == 11,
          "RTRAN rk NULL: %d", TRANS_ERR);
    RTRANP35(&a, NULL, 1);
    check(TRANS_ERR == RHO3_TRANS_ERR_NULL_POINTER, "RTRAN mk NULL: %d", TRANS_ERR);
    check(same_bits(a, a0), "NULL calls wrote");
    check(TRAFO_INIT35(NULL, 1) == RHO3_TRANS_ERR_NULL_POINTER, "INIT NULL");
    check(rho3_md_load_toml(1, NULL) == RHO3_TRANS_ERR_NULL_POINTER, "load NULL");
    check(TRAFO_GLOBAL[0].RTYP == 35, "a failed init keeps the slot");
}

static void check_not_initialised(void)
{
    REALFELD mk, rk, rk0;
    fill(&mk, MK0, 6);
    memset(rk, 0, sizeof rk);
    memcpy(rk0, rk, sizeof rk);
    check(TRAFO_GLOBAL[9].RTYP == 0, "KIN 10 starts zeroed");
    VTRANP35(&mk, &rk, 10);
    check(TRANS_ERR == RHO3_TRANS_ERR_NOT_INITIALISED && TRAFO_GLOBAL[9].TRANS_ERR == 9,
          "VTRAN on KIN 10: %d", TRANS_ERR);
    RTRANP35(&rk, &mk, 10);
    check(TRANS_ERR == RHO3_TRANS_ERR_NOT_INITIALISED, "RTRAN on KIN 10: %d", TRANS_ERR);
    check(same_bits(rk, rk0), "uninitialised VTRAN wrote");
}

static void check_non_finite(void)
{
    const double bad[3] = {NAN, INFINITY, -INFINITY};
    int i, j;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 6; j++) {
            REALFELD mk, rk, rk0, mk0;
            fill(&mk, MK0, 6);
            mk[j] = bad[i];
            memset(rk, 0, sizeof rk);
            memcpy(rk0, rk, sizeof rk);
            VTRANP35(&mk, &rk, 1);
            check(TRANS_ERR == RHO3_TRANS_ERR_NON_FINITE && TRAFO_GLOBAL[0].TRANS_ERR == 7,
                  "VTRAN mk[%d]=%g: %d", j, bad[i], TRANS_ERR);
            check(same_bits(rk, rk0), "VTRAN non-finite wrote");
            /* RTRAN: a non-finite target, and a non-finite old axis value. */
            fill(&rk, MK0, 6);
            rk[0] = 1500.0;
            rk[2] = 1000.0;
            rk[j] = bad[i];
            fill(&mk0, MK0, 6);
            memcpy(mk, mk0, sizeof mk);
            RTRANP35(&rk, &mk, 1);
            check(TRANS_ERR == RHO3_TRANS_ERR_NON_FINITE, "RTRAN rk[%d]=%g: %d", j, bad[i],
                  TRANS_ERR);
            check(same_bits(mk, mk0), "RTRAN non-finite wrote");
            fill(&rk, MK0, 6);
            VTRANP35(&mk0, &rk, 1);
            mk[j] = bad[i];
            memcpy(mk0, mk, sizeof mk);
            RTRANP35(&rk, &mk, 1);
            check(TRANS_ERR == RHO3_TRANS_ERR_NON_FINITE, "RTRAN old mk[%d]=%g: %d", j, bad[i],
                  TRANS_ERR);
            check(same_bits(mk, mk0), "RTRAN non-finite old wrote");
        }
        {
            /* The old O, A, T that VTRAN reads from RK. */
            REALFELD mk, rk, rk0;
            fill(&mk, MK0, 6);
            memset(rk, 0, sizeof rk);
            rk[4] = bad[i];
            memcpy(rk0, rk, sizeof rk);
            VTRANP35(&mk, &rk, 1);
            check(TRANS_ERR == RHO3_TRANS_ERR_NON_FINITE, "VTRAN old A=%g: %d", bad[i],
                  TRANS_ERR);
            check(same_bits(rk, rk0), "VTRAN non-finite old wrote");
        }
    }
}

/* The robustness matrix (docs/robustness.md): finite but absurd values get code 14 and
 * leave the output as it was; subnormals and values at the bounds are valid inputs. */
static void check_domain(void)
{
    static const double absurd[] = {1e300, -1e300, 1e18, -1e308, 1.7976931348623157e308,
                                    1000000.0000000001};
    size_t i;
    int j;
    REALFELD pose, mk, mk0, rk, rk0;
    fill(&mk, MK0, 6);
    memset(pose, 0, sizeof pose);
    VTRANP35(&mk, &pose, 1);
    check(TRANS_ERR == 0, "VTRAN of MK0: %d", TRANS_ERR);
    for (i = 0; i < sizeof absurd / sizeof absurd[0]; i++) {
        for (j = 0; j < 6; j++) {
            /* VTRAN: an axis beyond 1e6 degrees */
            fill(&mk, MK0, 6);
            mk[j] = absurd[i];
            memset(rk, 0, sizeof rk);
            memcpy(rk0, rk, sizeof rk);
            VTRANP35(&mk, &rk, 1);
            check(TRANS_ERR == RHO3_TRANS_ERR_OUT_OF_DOMAIN && TRAFO_GLOBAL[0].TRANS_ERR == 14,
                  "VTRAN mk[%d]=%g: %d", j, absurd[i], TRANS_ERR);
            check(same_bits(rk, rk0), "VTRAN out of domain wrote");
            /* RTRAN: an old axis beyond the domain (1e18 degrees: no double unwraps onto it) */
            fill(&mk0, MK0, 6);
            mk0[j] = absurd[i];
            memcpy(mk, mk0, sizeof mk);
            RTRANP35(&pose, &mk, 1);
            check(TRANS_ERR == RHO3_TRANS_ERR_OUT_OF_DOMAIN, "RTRAN old mk[%d]=%g: %d", j,
                  absurd[i], TRANS_ERR);
            check(same_bits(mk, mk0), "RTRAN out of domain wrote");
            /* RTRAN: a target coordinate beyond 1e5 mm or 1e6 degrees */
            memcpy(rk, pose, sizeof rk);
            rk[j] = absurd[i] * (j < 3 ? 0.1 : 1.0);
            fill(&mk0, MK0, 6);
            memcpy(mk, mk0, sizeof mk);
            RTRANP35(&rk, &mk, 1);
            check(TRANS_ERR == RHO3_TRANS_ERR_OUT_OF_DOMAIN, "RTRAN rk[%d]=%g: %d", j,
                  rk[j], TRANS_ERR);
            check(same_bits(mk, mk0), "RTRAN target out of domain wrote");
        }
    }
    /* Inside: subnormals, and multi-turn old values up to the bound. */
    fill(&mk, MK0, 6);
    mk[2] = 4.9406564584124654e-324;
    memset(rk, 0, sizeof rk);
    rk[3] = -2.2250738585072014e-308;
    VTRANP35(&mk, &rk, 1);
    check(TRANS_ERR == 0, "VTRAN with subnormal inputs: %d", TRANS_ERR);
    fill(&mk, MK0, 6);
    for (j = 0; j < 6; j++) mk[j] += 360.0 * 2700.0;
    RTRANP35(&pose, &mk, 1);
    check(TRANS_ERR == 0 && fabs(mk[0] - (MK0[0] + 972000.0)) < 1e-6,
          "RTRAN with old values 2700 turns away: %d, %.12g", TRANS_ERR, mk[0]);
    {
        /* TRAFO_INIT35: machine data beyond the domain gives 14, the slot is kept */
        TTRAN t = piap120_tran();
        t.ACHS_LANG.L.L2 = 1e300;
        check(TRAFO_INIT35(&t, 1) == RHO3_TRANS_ERR_OUT_OF_DOMAIN, "INIT L2=1e300");
        t = piap120_tran();
        t.RK_OFFSET[0] = 2e5;
        check(TRAFO_INIT35(&t, 1) == RHO3_TRANS_ERR_OUT_OF_DOMAIN, "INIT base x=2e5");
        check(TRAFO_GLOBAL[0].RTYP == 35 && TRAFO_GLOBAL[0].ARM.L.L2 == 1150.0,
              "a refused init keeps the slot");
    }
}

/* Truncated and garbage TOML through rho3_md_load_toml: code 12 or 10, slot untouched. */
static void check_broken_toml(void)
{
    static const char *const texts[] = {
        "[robot]\nname = \"PIAP\"\nrtyp = 35\naxes = 6\npm_1 = 1\n[arm]\nl1 = 0.0\nl2 = 11", /* cut */
        "\x01\x02garbage\xff\xfe\n[[[",
        "[robot]\nname = \"x\"\nrtyp = 35\naxes = 6\npm_1 = 1\n[arm]\nl1 = 0\nl2 = 1e300\n"
        "l3 = 0\nl4 = 0\nl5 = 1\nl6 = 0\nl7 = 0\n[coupling]\nf1 = 0\nf2 = 0\nf3 = 0\nf4 = 0\n"
        "[base]\nxyz_mm = [0,0,0]\noat_deg = [0,0,0]\n[tool]\nxyz_mm = [0,0,0]\n"
        "oat_deg = [0,0,0]\n",
        "",
    };
    size_t i;
    char path[] = "target/c-harness/broken.toml";
    check(rho3_md_load_toml(5, "fixtures/md/piap150.toml") == 0, "load piap150 into KIN 5");
    for (i = 0; i < sizeof texts / sizeof texts[0]; i++) {
        FILE *f = fopen(path, "wb");
        int16_t c;
        check(f != NULL, "cannot write %s", path);
        if (!f) return;
        fputs(texts[i], f);
        fclose(f);
        c = rho3_md_load_toml(5, path);
        check(c == RHO3_TRANS_ERR_MACHINE_DATA_FILE || c == RHO3_TRANS_ERR_INVALID_MACHINE_DATA,
              "broken TOML %u gives %d", (unsigned)i, c);
        check(TRAFO_GLOBAL[4].RTYP == 35 && TRAFO_GLOBAL[4].ARM.L.L2 == 1250.0,
              "broken TOML %u: slot left as it was", (unsigned)i);
    }
    remove(path);
}

static void check_round_trip_and_aliasing(void)
{
    REALFELD mk, mk0, rk, back, one, expect;
    int i;
    fill(&mk, MK0, 6);
    memcpy(mk0, mk, sizeof mk);
    memset(rk, 0, sizeof rk);
    VTRANP35(&mk, &rk, 1);
    check(TRANS_ERR == 0, "VTRAN: %d", TRANS_ERR);
    check(same_bits(mk, mk0), "VTRAN changed MK");
    fill(&back, MK0, 6);
    back[0] += 2.0;
    back[4] -= 1.0;
    RTRANP35(&rk, &back, 1);
    check(TRANS_ERR == 0, "RTRAN: %d", TRANS_ERR);
    for (i = 0; i < 6; i++)
        check(fabs(back[i] - MK0[i]) < TOL, "round trip axis %d: %.17g", i + 1, back[i]);
    check(TRAFO_GLOBAL[0].VAR.V34.IK_ITER >= 1 &&
              TRAFO_GLOBAL[0].VAR.V34.IK_ITER <= TRAFO_GLOBAL[0].VAR.V34.MAX_ITER,
          "IK_ITER %d", TRAFO_GLOBAL[0].VAR.V34.IK_ITER);
    check(fabs(TRAFO_GLOBAL[0].SINCOS_EXPORT.SC.WIN1 - MK0[0] * 3.14159265358979323846 / 180) <
              1e-12, "SINCOS_EXPORT.WIN1");

    /* mk == rk: VTRAN reads MK (and the old O, A, T = MK[3..5]) before it writes. */
    fill(&one, MK0, 6);
    memset(expect, 0, sizeof expect);
    expect[3] = MK0[3];
    expect[4] = MK0[4];
    expect[5] = MK0[5];
    VTRANP35(&mk, &expect, 1);
    VTRANP35(&one, &one, 1);
    check(TRANS_ERR == 0 && same_bits(one, expect), "VTRAN with mk == rk");
    /* RTRAN with rk == mk: the target is read first; old values are the target's numbers. */
    memcpy(one, rk, sizeof rk);
    memcpy(back, rk, sizeof rk);
    {
        REALFELD target;
        memcpy(target, rk, sizeof rk);
        RTRANP35(&target, &back, 1);
        i = TRANS_ERR;
        RTRANP35(&one, &one, 1);
        check(TRANS_ERR == i, "RTRAN with rk == mk: %d vs %d", TRANS_ERR, i);
        check(i != 0 || same_bits(one, back), "RTRAN with rk == mk: result");
    }
}

/* rho3_rtran_all: every solution nearest first, each a true solution, the first one what
 * RTRANP35 returns; bad arguments give negative codes and write nothing. */
static void check_rtran_all(void)
{
    REALFELD mk, rk, sol[RHO3_MAX_SOLUTIONS], back, probe;
    uint8_t cfg[RHO3_MAX_SOLUTIONS], cfg0[RHO3_MAX_SOLUTIONS];
    int i, k, n;
    fill(&mk, MK0, 6);
    memset(rk, 0, sizeof rk);
    VTRANP35(&mk, &rk, 1);
    memset(sol, 0, sizeof sol);
    fill(&sol[0], MK0, 6);
    sol[0][0] += 25.0; /* old axes well away from the answer */
    sol[0][2] -= 40.0;
    memcpy(back, sol[0], sizeof back);
    n = rho3_rtran_all(1, (const REALFELD *)&rk, sol, cfg, RHO3_MAX_SOLUTIONS);
    check(n >= 2 && n <= 12 && n % 2 == 0 && TRANS_ERR == 0, "rtran_all: %d solutions, %d", n,
          TRANS_ERR);
    RTRANP35(&rk, &back, 1);
    check(TRANS_ERR == 0, "RTRAN from far old values: %d", TRANS_ERR);
    for (i = 0; i < 6; i++)
        check(fabs(back[i] - sol[0][i]) < 1e-7, "rtran_all first = RTRAN, axis %d", i + 1);
    for (k = 0; k < n && k < RHO3_MAX_SOLUTIONS; k++) {
        memset(probe, 0, sizeof probe);
        probe[3] = rk[3];
        probe[4] = rk[4];
        probe[5] = rk[5];
        VTRANP35(&sol[k], &probe, 1);
        for (i = 0; i < 3; i++)
            check(fabs(probe[i] - rk[i]) < 1e-8, "solution %d passes VTRAN: %c", k, "XYZ"[i]);
        for (i = 0; i < k; i++)
            check(cfg[i] != cfg[k], "solutions %d and %d share configuration %u", i, k, cfg[k]);
    }
    /* Capacity 1: the count is still the total, only the nearest is written. */
    memcpy(cfg0, cfg, sizeof cfg);
    memset(probe, 0, sizeof probe);
    memcpy(probe, sol[0], sizeof probe);
    {
        REALFELD one[1];
        uint8_t c1 = 255;
        memcpy(one[0], back, sizeof back);
        one[0][0] += 25.0;
        one[0][2] -= 40.0;
        check(rho3_rtran_all(1, (const REALFELD *)&rk, one, &c1, 1) == n && c1 == cfg0[0],
              "rtran_all with cap 1 counts all, writes the nearest");
    }
    memcpy(probe, sol[0], sizeof probe);
    check(rho3_rtran_all(1, NULL, sol, cfg, 4) == -RHO3_TRANS_ERR_NULL_POINTER &&
              TRANS_ERR == RHO3_TRANS_ERR_NULL_POINTER, "rtran_all NULL rk");
    check(rho3_rtran_all(1, (const REALFELD *)&rk, sol, cfg, 0) == -RHO3_TRANS_ERR_NULL_POINTER, "cap 0");
    check(rho3_rtran_all(11, (const REALFELD *)&rk, sol, cfg, 4) == -RHO3_TRANS_ERR_KIN_OUT_OF_RANGE, "kin 11");
    check(rho3_rtran_all(5, (const REALFELD *)&rk, sol, cfg, 4) == -RHO3_TRANS_ERR_NOT_INITIALISED, "kin 5");
    rk[0] = 9000.0;
    check(rho3_rtran_all(1, (const REALFELD *)&rk, sol, cfg, 4) == -RHO3_TRANS_ERR_OUT_OF_REACH, "unreachable");
    check(same_bits(probe, sol[0]), "failures leave mk_out alone");
}

/* rho3_rtran_all_free: the tool straight down with the flange on axis 1 (issue 16) is a
 * continuum in axis 1: code 0, every solution flagged with axes 1 and 6 free, the same axes as
 * rho3_rtran_all, the first one RTRANP35's answer; a NULL free_out is -11. */
static void check_rtran_all_free(void)
{
    REALFELD rk, sol[RHO3_MAX_SOLUTIONS], sol2[RHO3_MAX_SOLUTIONS], back;
    uint8_t cfg[RHO3_MAX_SOLUTIONS], cfg2[RHO3_MAX_SOLUTIONS], fr[RHO3_MAX_SOLUTIONS];
    int i, k, n, n2;
    memset(rk, 0, sizeof rk);
    rk[2] = 1800.0;
    rk[5] = 180.0;
    memset(sol, 0, sizeof sol);
    sol[0][4] = 90.0;
    memcpy(sol2, sol, sizeof sol);
    memcpy(back, sol[0], sizeof back);
    memset(fr, 255, sizeof fr);
    n = rho3_rtran_all_free(1, (const REALFELD *)&rk, sol, cfg, fr, RHO3_MAX_SOLUTIONS);
    check(n >= 2 && TRANS_ERR == 0, "rtran_all_free on the axis-1 set: %d, %d", n, TRANS_ERR);
    n2 = rho3_rtran_all(1, (const REALFELD *)&rk, sol2, cfg2, RHO3_MAX_SOLUTIONS);
    check(n2 == n, "rtran_all_free and rtran_all count alike: %d vs %d", n, n2);
    for (k = 0; k < n && k < RHO3_MAX_SOLUTIONS; k++) {
        check(fr[k] == (RHO3_FREE_AXIS1 | RHO3_FREE_AXIS1 << 5), "solution %d: free axes %u", k,
              fr[k]);
        check(cfg[k] == cfg2[k] && same_bits(sol[k], sol2[k]), "solution %d as rtran_all", k);
    }
    RTRANP35(&rk, &back, 1);
    check(TRANS_ERR == 0, "RTRANP35 on the axis-1 set: %d", TRANS_ERR);
    for (i = 0; i < 6; i++)
        check(fabs(back[i] - sol[0][i]) < 1e-7, "rtran_all_free first = RTRAN, axis %d", i + 1);
    check(rho3_rtran_all_free(1, (const REALFELD *)&rk, sol, cfg, NULL, 4) ==
              -RHO3_TRANS_ERR_NULL_POINTER, "rtran_all_free NULL free_out");
}

static void check_trf_cnt(void)
{
    REALFELD mk, rk;
    fill(&mk, MK0, 6);
    memset(rk, 0, sizeof rk);
    TRF_CNT = 32766;
    VTRANP35(&mk, &rk, 1);
    check(TRF_CNT == 32767, "TRF_CNT %d", TRF_CNT);
    VTRANP35(NULL, &rk, 0); /* failing calls count too */
    check(TRF_CNT == -32768, "TRF_CNT wraps: %d", TRF_CNT);
    RTRANP35(&rk, &mk, 1);
    check(TRF_CNT == -32768, "RTRAN does not count: %d", TRF_CNT);
    TRF_CNT = 0;
}

static void check_init_from_c(void)
{
    TTRAN t = piap120_tran();
    TTRAN bad = t;
    REALFELD mk, rk2, rk3;
    double l56 = sqrt(41.0 * 41.0 + 1200.0 * 1200.0);
    TRAFO_GLOBAL[1].SEMA_TRAFO = true;
    check(TRAFO_INIT35(&t, 2) == RHO3_TRANS_OK && TRANS_ERR == 0, "INIT from C: %d", TRANS_ERR);
    check(TRAFO_GLOBAL[1].SEMA_TRAFO == true, "SEMA_TRAFO untouched");
    check(TRAFO_GLOBAL[1].RTYP == 35 && TRAFO_GLOBAL[1].AXANZ == 6, "RTYP/AXANZ");
    check(TRAFO_GLOBAL[1].ARM.L.L5 == 1200.0 && TRAFO_GLOBAL[1].ARM.VEC[1] == 1150.0, "ARM");
    check(fabs(TRAFO_GLOBAL[1].VAR.V34.L56 - l56) < 1e-12, "L56 %.17g", TRAFO_GLOBAL[1].VAR.V34.L56);
    check(TRAFO_GLOBAL[1].VAR.V34.PM_1 == 1, "PM_1");
    check(TRAFO_GLOBAL[1].RKSYS.ORI.MAT[0][0] == 1.0 && TRAFO_GLOBAL[1].RKSYS.ORI.E.E22 == 1.0 &&
              TRAFO_GLOBAL[1].I_RKSYS.POS.V.V3 == 0.0, "RKSYS identity");
    check(TRAFO_GLOBAL[1].G_MATRIX.ORI.MAT[2][2] == 1.0, "G_MATRIX identity");
    check(rho3_md_load_toml(3, "fixtures/md/piap120.toml") == RHO3_TRANS_OK, "load piap120");
    fill(&mk, MK0, 6);
    memset(rk2, 0, sizeof rk2);
    memset(rk3, 0, sizeof rk3);
    VTRANP35(&mk, &rk2, 2);
    VTRANP35(&mk, &rk3, 3);
    check(same_bits(rk2, rk3), "TTRAN from C == piap120.toml");
    TRAFO_GLOBAL[1].SEMA_TRAFO = false;

    bad.RESERV1_BYTE = 2; /* PM_1 must be +-1 */
    check(TRAFO_INIT35(&bad, 2) == RHO3_TRANS_ERR_INVALID_MACHINE_DATA, "INIT PM_1 2");
    check(TRANS_ERR == 10 && TRAFO_GLOBAL[1].TRANS_ERR == 0 && TRAFO_GLOBAL[1].RTYP == 35,
          "a failed INIT leaves the slot as it was");
    bad = t;
    bad.ACHS_LANG.L.L2 = NAN;
    check(TRAFO_INIT35(&bad, 2) == RHO3_TRANS_ERR_INVALID_MACHINE_DATA, "INIT L2 NaN");
    bad = t;
    bad.RTYP = 34;
    check(TRAFO_INIT35(&bad, 2) == RHO3_TRANS_ERR_INVALID_MACHINE_DATA, "INIT RTYP 34");
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The sorted names of DIR's *.toml files; returns the count (at most max). */
static int toml_files(const char *dir, char **names, int max)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    int n = 0;
    if (!d) return 0;
    while ((e = readdir(d)) != NULL && n < max) {
        size_t len = strlen(e->d_name);
        if (len > 5 && strcmp(e->d_name + len - 5, ".toml") == 0) {
            names[n] = malloc(len + 1);
            if (!names[n]) break;
            memcpy(names[n], e->d_name, len + 1);
            n++;
        }
    }
    closedir(d);
    qsort(names, (size_t)n, sizeof *names, cmp_str);
    return n;
}

static void check_md_errors(const char *md_dir)
{
    char path[4096], *names[256];
    int n, i;
    check(rho3_md_load_toml(4, "/nonexistent/rho3/none.toml") == RHO3_TRANS_ERR_MACHINE_DATA_FILE,
          "missing file gives 12");
    check(TRANS_ERR == 12 && TRAFO_GLOBAL[3].TRANS_ERR == 0 && TRAFO_GLOBAL[3].RTYP == 0,
          "missing file: slot untouched");
    snprintf(path, sizeof path, "%s/invalid", md_dir);
    n = toml_files(path, names, 256);
    check(rho3_md_load_toml(4, "fixtures/md/piap120.toml") == 0, "load piap120 into KIN 4");
    for (i = 0; i < n; i++) {
        int16_t c;
        snprintf(path, sizeof path, "%s/invalid/%s", md_dir, names[i]);
        c = rho3_md_load_toml(4, path);
        check(c == RHO3_TRANS_ERR_INVALID_MACHINE_DATA || c == RHO3_TRANS_ERR_MACHINE_DATA_FILE,
              "%s gives %d", names[i], c);
        check(TRANS_ERR == c && TRAFO_GLOBAL[3].TRANS_ERR == 0 && TRAFO_GLOBAL[3].RTYP == 35,
              "%s: slot left as it was", names[i]);
        free(names[i]);
    }
    if (!g_quiet) printf("machine data: %d invalid files rejected with 10 or 12\n", n);
}

/* ------------------------------------------------------------------------------------------ */
/* Golden cases                                                                                */
/* ------------------------------------------------------------------------------------------ */

/* Splits a CSV line in place; returns the number of fields (or -1 when there are too many). */
static int split(char *line, char **tok)
{
    int n = 0;
    char *p = line, *end;
    size_t len = strlen(line);
    while (len && (line[len - 1] == '\n' || line[len - 1] == '\r')) line[--len] = '\0';
    for (;;) {
        char *c = strchr(p, ',');
        if (n == MAX_TOK) return -1;
        if (c) *c = '\0';
        while (*p == ' ' || *p == '\t') p++;
        end = p + strlen(p);
        while (end > p && (end[-1] == ' ' || end[-1] == '\t')) *--end = '\0';
        tok[n++] = p;
        if (!c) break;
        p = c + 1;
    }
    return n;
}

static int parse_num(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return *s != '\0' && *end == '\0';
}

static int parse_long(const char *s, long *v)
{
    char *end;
    errno = 0;
    *v = strtol(s, &end, 10);
    return *s != '\0' && *end == '\0' && errno == 0;
}

/* The next data line of f (skipping blank lines, '#' comments and the "id,..." header). */
static int next_row(FILE *f, char *buf, char **tok, int *ntok, long *lineno)
{
    while (fgets(buf, MAX_LINE, f)) {
        (*lineno)++;
        if (strlen(buf) == MAX_LINE - 1 && buf[MAX_LINE - 2] != '\n') return -1;
        if (buf[0] == '#' || buf[0] == '\n' || buf[0] == '\r' || buf[0] == '\0') continue;
        *ntok = split(buf, tok);
        if (*ntok < 0) return -1;
        if (strcmp(tok[0], "id") == 0) continue;
        return 1;
    }
    return 0;
}

/* 1 when e and a are the same double (any NaN equals any NaN: the files spell them NaN). The
 * golden values are compared bit for bit: the Pascal reference computes with the same
 * operations and libm's trigonometry (pascal_ref/t35_math.pas, issue 14), and strtod reads its
 * correctly rounded 17 digits back to exactly its double. */
static int same_double(double e, double a)
{
    if (isnan(e) || isnan(a)) return isnan(e) && isnan(a);
    return memcmp(&e, &a, sizeof e) == 0;
}

struct golden_stats {
    long cases, bad, iter_total, iter_equal, values, differ;
};

/* One golden file pair. vtran: 1 for VTRANP35 (input MK, output RK), 0 for RTRANP35. */
static int run_golden(const char *points, const char *golden, int vtran, const char *label)
{
    FILE *fp = fopen(points, "r"), *fg = fopen(golden, "r");
    static char bp[MAX_LINE], bg[MAX_LINE];
    char *tp[MAX_TOK], *tg[MAX_TOK];
    int np, ng, n = -1, printed = 0, j;
    long lp = 0, lg = 0;
    struct golden_stats st;
    const char *in_name = vtran ? "mk" : "rk", *out_name = vtran ? "rk" : "mk";
    memset(&st, 0, sizeof st);
    if (!fp || !fg) {
        printf("FAIL %s: cannot open %s\n", label, !fp ? points : golden);
        if (fp) fclose(fp);
        if (fg) fclose(fg);
        g_cases_bad++;
        return 0;
    }
    for (;;) {
        int rp = next_row(fp, bp, tp, &np, &lp), rg, ok = 1;
        long kin, exp_err, exp_iter;
        int act_err, act_iter = 0;
        double in[MAX_ACHS], io[MAX_ACHS], gout[MAX_ACHS];
        REALFELD a, b, a0, b0;
        if (rp < 0) {
            printf("FAIL %s: %s:%ld: line too long or too many fields\n", label, points, lp);
            st.bad++;
            break;
        }
        rg = next_row(fg, bg, tg, &ng, &lg);
        if (rg < 0) {
            printf("FAIL %s: %s:%ld: line too long or too many fields\n", label, golden, lg);
            st.bad++;
            break;
        }
        if (rp == 0 || rg == 0) {
            if (rp != rg) {
                printf("FAIL %s: %s has %s rows than %s\n", label, points,
                       rp ? "more" : "fewer", golden);
                st.bad++;
            }
            break;
        }
        if (n < 0) {
            n = (np - 2) / 2;
            if (np < 4 || (np - 2) % 2 != 0 || n > MAX_ACHS) {
                printf("FAIL %s: %s:%ld: %d fields is not id,kin,%s1..N,%s1..N\n", label, points,
                       lp, np, in_name, out_name);
                st.bad++;
                break;
            }
        }
        if (np != 2 + 2 * n || ng != 3 + n || strcmp(tp[0], tg[0]) != 0) {
            printf("FAIL %s: %s:%ld / %s:%ld: fields %d/%d or ids '%s'/'%s' do not match\n", label,
                   points, lp, golden, lg, np, ng, tp[0], tg[0]);
            st.bad++;
            break;
        }
        if (!parse_long(tp[1], &kin) || !parse_long(tg[1], &exp_err) ||
            !parse_long(tg[2], &exp_iter)) {
            printf("FAIL %s: %s: bad kin/trans_err/iter\n", label, tp[0]);
            st.bad++;
            break;
        }
        for (j = 0; j < n; j++) {
            if (!parse_num(tp[2 + j], &in[j]) || !parse_num(tp[2 + n + j], &io[j]) ||
                !parse_num(tg[3 + j], &gout[j])) {
                printf("FAIL %s: %s: column %d is not a number\n", label, tp[0], j + 1);
                ok = 0;
            }
        }
        if (!ok) {
            st.bad++;
            break;
        }
        fill(&a, in, n);
        fill(&b, io, n);
        memcpy(a0, a, sizeof a);
        memcpy(b0, b, sizeof b);
        if (kin < -128 || kin > 127) {
            act_err = RHO3_TRANS_ERR_KIN_OUT_OF_RANGE; /* not representable as int8_t */
        } else {
            TRANS_ERR = -99;
            if (vtran)
                VTRANP35(&a, &b, (int8_t)kin);
            else
                RTRANP35(&a, &b, (int8_t)kin);
            act_err = TRANS_ERR;
            if (kin >= 1 && kin <= MAX_KIN) {
                if (TRAFO_GLOBAL[kin - 1].TRANS_ERR != act_err) {
                    printf("FAIL %s %s: slot TRANS_ERR %d, global %d\n", label, tp[0],
                           TRAFO_GLOBAL[kin - 1].TRANS_ERR, act_err);
                    ok = 0;
                }
                if (!vtran && act_err == 0) act_iter = TRAFO_GLOBAL[kin - 1].VAR.V34.IK_ITER;
            }
        }
        st.cases++;
        if (!same_bits(a, a0)) {
            printf("FAIL %s %s: the input array %s was changed\n", label, tp[0], in_name);
            ok = 0;
        }
        if (act_err != exp_err) {
            if (printed++ < MAX_PRINT)
                printf("FAIL %s %s (kin %ld): trans_err expected %ld, actual %d (%s)\n", label,
                       tp[0], kin, exp_err, act_err, rho3_trans_err_text((int16_t)act_err));
            ok = 0;
        }
        if (act_err != 0 && !same_bits(b, b0)) {
            printf("FAIL %s %s: failed with %d but changed %s\n", label, tp[0], act_err,
                   out_name);
            ok = 0;
        }
        if (act_err == exp_err && !vtran) {
            st.iter_total++;
            if (act_iter == exp_iter) st.iter_equal++;
        }
        for (j = 0; j < n; j++) {
            /* Failure: the golden row is the incoming array; success: the result, bit for
             * bit (as tests/golden.rs). */
            int same = same_double(gout[j], exp_err != 0 ? b0[j] : b[j]);
            st.values++;
            if (!same) {
                st.differ++;
                if (printed++ < MAX_PRINT)
                    printf("FAIL %s %s (kin %ld, trans_err %d): %s%d expected %.17g, actual "
                           "%.17g\n", label, tp[0], kin, act_err, out_name, j + 1, gout[j], b[j]);
                ok = 0;
            }
        }
        if (!ok) st.bad++;
    }
    fclose(fp);
    fclose(fg);
    if (printed > MAX_PRINT) printf("  ... %d more mismatches in %s\n", printed - MAX_PRINT, label);
    printf("%s: %ld cases, %ld mismatches; %ld values, %ld not bit-identical\n", label,
           st.cases, st.bad, st.values, st.differ);
    if (!vtran) {
        printf("  %s: iteration counts equal in %ld of %ld rows\n", label, st.iter_equal,
               st.iter_total);
        if (st.iter_equal != st.iter_total) {
            printf("FAIL %s: %ld iteration counts differ\n", label, st.iter_total - st.iter_equal);
            st.bad++;
        }
    }
    g_cases_ok += st.cases - st.bad;
    g_cases_bad += st.bad;
    return (int)st.cases;
}

static int file_exists(const char *p)
{
    FILE *f = fopen(p, "r");
    if (f) fclose(f);
    return f != NULL;
}

static long run_all_golden(const char *md_dir, const char *points_dir, const char *golden_dir)
{
    char *names[256], md[4096], pts[4096], gld[4096], label[512];
    int n = toml_files(md_dir, names, 256), i, k;
    long total = 0;
    for (i = 0; i < n; i++) {
        size_t len = strlen(names[i]) - 5;
        names[i][len] = '\0';
        snprintf(md, sizeof md, "%s/%s.toml", md_dir, names[i]);
        for (k = 0; k < 2; k++) {
            const char *kind = k == 0 ? "vtran" : "rtran";
            snprintf(pts, sizeof pts, "%s/%s_%s.csv", points_dir, names[i], kind);
            snprintf(gld, sizeof gld, "%s/%s_%s.csv", golden_dir, names[i], kind);
            if (!file_exists(pts)) continue;
            snprintf(label, sizeof label, "%s_%s", names[i], kind);
            /* As the golden driver: KIN 1 holds the machine data, the other slots are not
             * initialised (the direct checks used some; firmware may zero a slot). */
            memset(&TRAFO_GLOBAL[1], 0, sizeof(TTRAFO_GLOBAL) * (MAX_KIN - 1));
            if (rho3_md_load_toml(1, md) != RHO3_TRANS_OK) {
                printf("FAIL %s: rho3_md_load_toml(1, %s) = %d\n", label, md, TRANS_ERR);
                g_cases_bad++;
                continue;
            }
            total += run_golden(pts, gld, k == 0, label);
        }
        free(names[i]);
    }
    return total;
}

int main(int argc, char **argv)
{
    const char *md_dir = "fixtures/md", *points_dir = "fixtures/points";
    const char *golden_dir = "fixtures/golden";
    int i, golden = 1;
    long cases = 0;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--md") == 0 && i + 1 < argc)
            md_dir = argv[++i];
        else if (strcmp(argv[i], "--points") == 0 && i + 1 < argc)
            points_dir = argv[++i];
        else if (strcmp(argv[i], "--golden") == 0 && i + 1 < argc)
            golden_dir = argv[++i];
        else if (strcmp(argv[i], "--no-golden") == 0)
            golden = 0;
        else if (strcmp(argv[i], "--quiet") == 0)
            g_quiet = 1;
        else {
            fprintf(stderr, "usage: %s [--md DIR] [--points DIR] [--golden DIR] [--no-golden] "
                            "[--quiet]\n", argv[0]);
            return 2;
        }
    }
    printf("layout: %d compile-time assertions from the Free Pascal dump\n",
           RHO3_LAYOUT_ASSERT_COUNT);

    check_texts();
    check_arc_tan();
    check_kin_out_of_range();
    check(rho3_md_load_toml(1, "fixtures/md/piap120.toml") == RHO3_TRANS_OK,
          "load fixtures/md/piap120.toml (run from the repository root)");
    check_null_pointers();
    check_not_initialised();
    check_non_finite();
    check_round_trip_and_aliasing();
    check_rtran_all();
    check_rtran_all_free();
    check_domain();
    check_broken_toml();
    check_trf_cnt();
    check_init_from_c();
    check_md_errors(md_dir);
    printf("direct checks: %d passed, %d failed\n", g_checks_ok, g_checks_bad);

    if (golden) {
        cases = run_all_golden(md_dir, points_dir, golden_dir);
        if (cases == 0) {
            printf("FAIL golden: no case found (%s/MD_{vtran,rtran}.csv for %s/*.toml)\n",
                   points_dir, md_dir);
            g_cases_bad++;
        }
        printf("golden cases: %ld passed, %ld failed\n", g_cases_ok, g_cases_bad);
    }
    printf("C harness: %ld passed, %ld failed\n", (long)g_checks_ok + g_cases_ok,
           (long)g_checks_bad + g_cases_bad);
    return (g_checks_bad || g_cases_bad) ? 1 : 0;
}
