/* The freestanding test of librho3_trafo: what a controller firmware does, without libc.
 *
 * Built and run by tests/firmware/run.sh (docs/ffi.md, "Firmware"). It uses only
 * rho3_trafo.h, the generated machine data (gen/md_all.h, from `rho3 md export-c`) and the
 * generated cases (gen/cases.h, from the Pascal reference's golden files), and needs from its
 * platform only fw_platform.h. It checks:
 *  1. TRAFO_INIT35 of every fixtures/md file through its exported initialiser, one per KIN;
 *     hosted, also that the slot equals the one rho3_md_load_toml makes, byte for byte;
 *  2. the golden cases: VTRANP35, RTRANP35 and rho3_rtran_all against the Pascal reference
 *     (the rules of tests/golden.rs since issue 14: same code, every value bit for bit,
 *     untouched output on failure);
 *  3. round trips from random joints: old values near (the result no farther from them than
 *     the true joints) and far (the same pose), rho3_rtran_all's first solution equal to
 *     RTRANP35's bit for bit, every solution giving the pose;
 *  4. every failure code a firmware can reach (2, 3, 4, 6, 7, 8, 9, 10, 11, 14), with the
 *     output untouched;
 *  5. the stack high-water mark of every call, by painting the stack below the caller and
 *     scanning it after the call (freestanding only).
 * It prints a checksum of every result (run.sh compares the freestanding and the hosted one)
 * and ends with "firmware: N passed, M failed"; the exit status is 1 on any failure. */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "fw_platform.h"
#include "rho3_trafo.h"

#include "fw_cases.h"
#include "cases.h"
#include "md_all.h"

/* Round trips: largest position (mm) and angle (deg) difference of two poses of one call. */
#define POSE_TOL_MM 1e-6
#define POSE_TOL_DEG 1e-6
/* Slack of the nearest-solution property (deg): Newton stops within TOL_POS. */
#define NEAR_SLACK_DEG 1e-7
/* rho3_rtran_all's first solution against RTRANP35's (deg), as tests/c/harness.c. */
#define FIRST_TOL_DEG 1e-7
/* Random joints per machine-data file, each with a near and a far start. */
#define ROUND_TRIPS 200
/* Failures printed in full; the rest are counted. */
#define MAX_PRINT 20

/* ---- output without libc ------------------------------------------------------------- */

static size_t fw_strlen(const char *s)
{
    size_t n = 0;
    while (s[n])
        n++;
    return n;
}

static void put(const char *s)
{
    fw_write(s, fw_strlen(s));
}

static void put_i(long long v)
{
    char b[24];
    int i = 23;
    unsigned long long u = v < 0 ? 0ULL - (unsigned long long)v : (unsigned long long)v;
    b[i] = 0;
    do {
        b[--i] = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    if (v < 0)
        b[--i] = '-';
    put(b + i);
}

static void put_x(uint64_t v)
{
    char b[17];
    for (int i = 15; i >= 0; i--, v >>= 4)
        b[i] = "0123456789abcdef"[v & 15];
    b[16] = 0;
    put(b);
}

/* x as d.dde+N (for reports only; not exactly rounded). */
static void put_e(double x)
{
    if (x != x) {
        put("nan");
        return;
    }
    if (x < 0) {
        put("-");
        x = -x;
    }
    if (x > 1e300) {
        put("inf");
        return;
    }
    int e = 0;
    if (x != 0) {
        while (x >= 10) {
            x /= 10;
            e++;
        }
        while (x < 1) {
            x *= 10;
            e--;
        }
    }
    long m = (long)(x * 100 + 0.5);
    if (m >= 1000) {
        m /= 10;
        e++;
    }
    put_i(m / 100);
    put(".");
    put_i((m / 10) % 10);
    put_i(m % 10);
    put("e");
    put_i(e);
}

/* ---- bookkeeping ----------------------------------------------------------------------- */

static long passed, failed;
static uint64_t checksum = 1469598103934665603ULL; /* FNV-1a 64 */
static bool code_seen[32];

static void hash(const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) {
        checksum ^= b[i];
        checksum *= 1099511628211ULL;
    }
}

static void fail_head(const char *id, const char *what)
{
    failed++;
    if (failed <= MAX_PRINT) {
        put("FAILED: ");
        put(id);
        put(": ");
        put(what);
    }
}

static void fail_tail(void)
{
    if (failed <= MAX_PRINT)
        put("\n");
}

static void check_code(const char *id, const char *what, long want, long got)
{
    if (want == got) {
        passed++;
        return;
    }
    fail_head(id, what);
    if (failed <= MAX_PRINT) {
        put(": expected ");
        put_i(want);
        put(", actual ");
        put_i(got);
    }
    fail_tail();
}

static void check_true(const char *id, const char *what, bool ok)
{
    if (ok) {
        passed++;
        return;
    }
    fail_head(id, what);
    fail_tail();
}

static void check_num(const char *id, const char *what, int col, double want, double got,
                      double dev, double tol)
{
    if (dev <= tol) {
        passed++;
        return;
    }
    fail_head(id, what);
    if (failed <= MAX_PRINT) {
        put(" column ");
        put_i(col + 1);
        put(": expected ");
        put_e(want);
        put(", actual ");
        put_e(got);
        put(", deviation ");
        put_e(dev);
    }
    fail_tail();
}

static bool same_bits(double a, double b)
{
    uint64_t x, y;
    __builtin_memcpy(&x, &a, 8);
    __builtin_memcpy(&y, &b, 8);
    return x == y;
}

/* *d = *s for REALFELDs (C arrays cannot be assigned). */
static void cp(double *d, const double *s)
{
    __builtin_memcpy(d, s, sizeof(REALFELD));
}

static double fabs_(double x)
{
    return x < 0 ? -x : x;
}

/* The Pascal reference's value, bit for bit (issue 14: both sides use the same libm
 * arithmetic); a mismatch prints both and their difference. */
static void check_bits(const char *id, const char *what, int col, double want, double got)
{
    if (same_bits(want, got)) {
        passed++;
        return;
    }
    check_num(id, what, col, want, got, fabs_(want - got), -1.0);
}

/* |a - b| modulo 360 (degrees). */
static double ang_dev(double a, double b)
{
    double d = a - b;
    d -= 360.0 * (double)(long long)(d / 360.0);
    d = fabs_(d);
    return d > 180.0 ? 360.0 - d : d;
}

/* ---- the stack ------------------------------------------------------------------------- */

enum { EP_INIT, EP_VTRAN, EP_RTRAN, EP_ALL, EP_ARCTAN, EP_TEXT, EP_COUNT };
static const char *const ep_name[EP_COUNT] = {"TRAFO_INIT35", "VTRANP35", "RTRANP35",
                                               "rho3_rtran_all", "ARC_TAN",
                                               "rho3_trans_err_text"};
static size_t ep_stack[EP_COUNT];
static const char *ep_stack_id[EP_COUNT];
static long ep_calls[EP_COUNT];
static bool stack_overflow;

#define FW_PAINT 0x5aa5c33c3cc3a55aULL
/* Bytes below the caller's stack pointer left unpainted: the x86-64 red zone and a margin. */
#define FW_UNPAINTED 256

/* Runs `call` as entry point `ep` of case `id`. Freestanding: first paints the stack from
 * its bottom to FW_UNPAINTED bytes below the stack pointer (a loop here, not a function,
 * which would itself use the painted part), then finds the lowest word the call changed. */
#define CALL(ep, id, call)                                                                   \
    do {                                                                                     \
        ep_calls[ep]++;                                                                      \
        if (fw_stack_lo == NULL) {                                                           \
            call;                                                                            \
            break;                                                                           \
        }                                                                                    \
        uintptr_t sp_;                                                                       \
        FW_SP(sp_);                                                                          \
        uintptr_t end_ = (sp_ - FW_UNPAINTED) & ~(uintptr_t)7;                               \
        for (volatile uint64_t *p_ = (volatile uint64_t *)fw_stack_lo; (uintptr_t)p_ < end_; \
             p_++)                                                                           \
            *p_ = FW_PAINT;                                                                  \
        call;                                                                                \
        const volatile uint64_t *q_ = (const volatile uint64_t *)fw_stack_lo;                \
        if (*q_ != FW_PAINT)                                                                 \
            stack_overflow = true;                                                           \
        while ((uintptr_t)q_ < end_ && *q_ == FW_PAINT)                                      \
            q_++;                                                                            \
        size_t used_ = sp_ - (uintptr_t)q_;                                                  \
        if (used_ > ep_stack[ep]) {                                                          \
            ep_stack[ep] = used_;                                                            \
            ep_stack_id[ep] = id;                                                            \
        }                                                                                    \
    } while (0)

/* ---- the calls, each hashed and its code recorded -------------------------------------- */

static int16_t slot_err(int8_t kin)
{
    return (kin >= 1 && kin <= MAX_KIN) ? TRAFO_GLOBAL[kin - 1].TRANS_ERR : TRANS_ERR;
}

static int16_t vtran(const char *id, REALFELD *mk, REALFELD *rk, int8_t kin)
{
    CALL(EP_VTRAN, id, VTRANP35(mk, rk, kin));
    int16_t e = TRANS_ERR;
    check_code(id, "VTRANP35: slot TRANS_ERR", e, slot_err(kin));
    if (rk)
        hash(rk, sizeof *rk);
    hash(&e, sizeof e);
    code_seen[e & 31] = true;
    return e;
}

static int16_t rtran(const char *id, REALFELD *rk, REALFELD *mk, int8_t kin)
{
    CALL(EP_RTRAN, id, RTRANP35(rk, mk, kin));
    int16_t e = TRANS_ERR;
    check_code(id, "RTRANP35: slot TRANS_ERR", e, slot_err(kin));
    if (mk)
        hash(mk, sizeof *mk);
    hash(&e, sizeof e);
    if (e == 0)
        hash(&TRAFO_GLOBAL[kin - 1].VAR.V34.IK_ITER, 2);
    code_seen[e & 31] = true;
    return e;
}

static int16_t rtran_all(const char *id, int8_t kin, const REALFELD *rk, REALFELD *out,
                         uint8_t *cfg, int16_t cap)
{
    int16_t r = 0;
    CALL(EP_ALL, id, r = rho3_rtran_all(kin, rk, out, cfg, cap));
    check_code(id, "rho3_rtran_all: TRANS_ERR", r < 0 ? -r : 0, TRANS_ERR);
    hash(&r, sizeof r);
    for (int k = 0; k < r && k < cap; k++) {
        hash(out[k], sizeof out[k]);
        hash(&cfg[k], 1);
    }
    code_seen[(r < 0 ? -r : 0) & 31] = true;
    return r;
}

static int16_t init(const char *id, const TTRAN *t, int8_t kin)
{
    int16_t r = 0;
    CALL(EP_INIT, id, r = TRAFO_INIT35(t, kin));
    hash(&r, sizeof r);
    code_seen[r & 31] = true;
    return r;
}

/* ---- 1. machine data ------------------------------------------------------------------- */

static void zero_slots(void)
{
    __builtin_memset(&TRAFO_GLOBAL, 0, sizeof TRAFO_GLOBAL);
}

static void machine_data(void)
{
    zero_slots();
    for (int m = 0; m < FW_MD_COUNT; m++) {
        int8_t kin = (int8_t)(m + 1);
        int16_t r = 0;
        CALL(EP_INIT, fw_md_name[m], r = fw_md_init[m](kin));
        check_code(fw_md_name[m], "rho3_md_init_*", 0, r);
        check_code(fw_md_name[m], "RTYP after init", 35, TRAFO_GLOBAL[kin - 1].RTYP);
#ifdef FW_HOSTED
        /* The exported initialiser gives the slot rho3_md_load_toml gives, byte for byte
         * (all but SEMA_TRAFO, the firmware's). */
        check_code(fw_md_path[m], "rho3_md_load_toml", 0, rho3_md_load_toml(10, fw_md_path[m]));
        const unsigned char *a = (const unsigned char *)&TRAFO_GLOBAL[kin - 1];
        const unsigned char *b = (const unsigned char *)&TRAFO_GLOBAL[9];
        size_t diff = 0;
        for (size_t i = 1; i < sizeof(TTRAFO_GLOBAL); i++)
            diff += a[i] != b[i];
        check_code(fw_md_name[m], "bytes differing from the rho3_md_load_toml slot", 0,
                   (long)diff);
        __builtin_memset(&TRAFO_GLOBAL[9], 0, sizeof(TTRAFO_GLOBAL));
#endif
    }
}

/* ---- 2. golden cases ------------------------------------------------------------------- */

static void load(REALFELD *a, const double *v, int n)
{
    __builtin_memset(a, 0, sizeof *a);
    for (int i = 0; i < n; i++)
        (*a)[i] = v[i];
}

static void golden_rows(const fw_case *c, size_t count, bool is_vtran, int m)
{
    for (size_t k = 0; k < count; k++, c++) {
        if (c->md != m)
            continue;
        REALFELD in, io;
        load(&in, c->in, c->n);
        load(&io, c->io, c->n);
        int16_t e = is_vtran ? vtran(c->id, &in, &io, c->kin) : rtran(c->id, &in, &io, c->kin);
        check_code(c->id, is_vtran ? "VTRANP35 TRANS_ERR" : "RTRANP35 TRANS_ERR", c->code, e);
        for (int i = 0; i < c->n; i++) {
            if (e != 0 || i >= 6) {
                /* Failure: the output untouched; success: external axes copied exactly. */
                double want = e != 0 ? c->io[i] : c->want[i];
                check_true(c->id, e != 0 ? "output changed on failure" : "external axis",
                           same_bits(want, io[i]));
            } else {
                check_bits(c->id, "not bit-identical to the Pascal reference", i, c->want[i],
                           io[i]);
            }
        }
    }
}

static void golden_all(int m)
{
    REALFELD sols[RHO3_MAX_SOLUTIONS];
    uint8_t cfg[RHO3_MAX_SOLUTIONS];
    for (size_t k = 0; k < FW_ALL_CASES; k++) {
        const fw_all_case *c = &fw_all_cases[k];
        if (c->md != m)
            continue;
        REALFELD rk;
        load(&rk, c->rk, c->n);
        load(&sols[0], c->old, c->n);
        int16_t r = rtran_all(c->id, c->kin, (const REALFELD *)&rk, sols, cfg,
                              RHO3_MAX_SOLUTIONS);
        check_code(c->id, "rho3_rtran_all code", c->code, r < 0 ? -r : 0);
        check_code(c->id, "rho3_rtran_all count", c->count, r < 0 ? 0 : r);
        if (r <= 0) {
            for (int i = 0; i < c->n; i++)
                check_true(c->id, "mk_out[0] changed on failure", same_bits(c->old[i], sols[0][i]));
            continue;
        }
        for (int s = 0; s < r && s < c->count; s++) {
            const fw_all_sol *g = &fw_all_sols[c->first + s];
            check_code(c->id, "configuration byte", g->cfg, cfg[s]);
            for (int i = 0; i < c->n; i++) {
                if (i >= 6)
                    check_true(c->id, "external axis", same_bits(g->mk[i], sols[s][i]));
                else
                    check_bits(c->id, "solution not bit-identical to the Pascal reference", i,
                               g->mk[i], sols[s][i]);
            }
        }
    }
}

static void golden(void)
{
    for (int m = 0; m < FW_MD_COUNT; m++) {
        /* As the Pascal driver: the machine data in KIN 1, every other slot zero. */
        zero_slots();
        check_code(fw_md_name[m], "init into KIN 1", 0, fw_md_init[m](1));
        long before = failed;
        golden_rows(fw_vtran_cases, FW_VTRAN_CASES, true, m);
        golden_rows(fw_rtran_cases, FW_RTRAN_CASES, false, m);
        golden_all(m);
        put("golden ");
        put(fw_md_name[m]);
        put(": ");
        put_i(failed - before);
        put(" failures\n");
    }
}

/* ---- 3. round trips -------------------------------------------------------------------- */

static uint64_t rng_state = 0x7435000000000019ULL;

static double uniform(double lo, double hi)
{
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return lo + (hi - lo) * ((double)(z >> 11) / 9007199254740992.0);
}

/* Working ranges of axes 1..6 (deg), as crates/rho3-t35/tests/common/fixtures.rs. */
static const double RANGE[6][2] = {{-170, 170}, {-60, 60}, {-80, 70},
                                   {-170, 170}, {-120, 120}, {-170, 170}};

static double max_axis_dev(const double *a, const double *b)
{
    double d = 0;
    for (int i = 0; i < 6; i++)
        d = fabs_(a[i] - b[i]) > d ? fabs_(a[i] - b[i]) : d;
    return d;
}

/* Whether machine axes `mk` give the pose `rk` (VTRANP35 with rk's O, A, T as old ones). */
static bool gives_pose(const char *id, int8_t kin, const double *mk, const double *rk)
{
    REALFELD m, r;
    cp(m, mk);
    cp(r, rk);
    if (vtran(id, &m, &r, kin) != 0)
        return false;
    for (int i = 0; i < 6; i++) {
        double d = i < 3 ? fabs_(r[i] - rk[i]) : ang_dev(r[i], rk[i]);
        if (!(d <= (i < 3 ? POSE_TOL_MM : POSE_TOL_DEG)))
            return false;
    }
    return true;
}

static long first_bitwise, first_total;

static void round_trips(void)
{
    zero_slots();
    for (int m = 0; m < FW_MD_COUNT; m++)
        check_code(fw_md_name[m], "init", 0, fw_md_init[m]((int8_t)(m + 1)));
    for (int m = 0; m < FW_MD_COUNT; m++) {
        int8_t kin = (int8_t)(m + 1);
        const char *id = fw_md_name[m];
        long before = failed, counts = 0;
        for (int t = 0; t < ROUND_TRIPS; t++) {
            REALFELD q = {0}, rk = {0}, near = {0}, far = {0};
            for (int i = 0; i < 6; i++)
                q[i] = uniform(RANGE[i][0], RANGE[i][1]);
            if (fabs_(q[4]) < 3.0)
                q[4] = q[4] < 0 ? -3.0 : 3.0; /* away from the wrist singularity */
            if (vtran(id, &q, &rk, kin) != 0) {
                check_true(id, "VTRANP35 of working-range joints", false);
                continue;
            }
            for (int i = 0; i < 6; i++) {
                near[i] = q[i] + uniform(-0.5, 0.5);
                far[i] = uniform(RANGE[i][0], RANGE[i][1]);
            }
            /* Near start: the nearest solution is no farther from the old axes than q. */
            REALFELD got;
            cp(got, near);
            check_code(id, "RTRANP35 near start", 0, rtran(id, &rk, &got, kin));
            check_true(id, "near start: the result gives the pose", gives_pose(id, kin, got, rk));
            check_true(id, "near start: no farther than the true joints",
                       max_axis_dev(got, near) <= max_axis_dev(q, near) + NEAR_SLACK_DEG);
            /* Far start: a true solution, and rho3_rtran_all's first is RTRANP35's. */
            REALFELD got_far;
            cp(got_far, far);
            check_code(id, "RTRANP35 far start", 0, rtran(id, &rk, &got_far, kin));
            check_true(id, "far start: the result gives the pose",
                       gives_pose(id, kin, got_far, rk));
            REALFELD sols[RHO3_MAX_SOLUTIONS];
            uint8_t cfg[RHO3_MAX_SOLUTIONS];
            cp(sols[0], far);
            int16_t n = rtran_all(id, kin, (const REALFELD *)&rk, sols, cfg, RHO3_MAX_SOLUTIONS);
            check_true(id, "rho3_rtran_all: 1..12 solutions", n >= 1 && n <= 12);
            counts += n > 0 ? n : 0;
            if (n < 1)
                continue;
            /* The same solution; not always bit for bit: RTRANP35 may keep its fast path's
             * Newton result (certified nearest) where rho3_rtran_all polishes the root. */
            for (int i = 0; i < 6; i++)
                check_num(id, "rho3_rtran_all's first solution is RTRANP35's", i, got_far[i],
                          sols[0][i], fabs_(sols[0][i] - got_far[i]), FIRST_TOL_DEG);
            bool first_same = true;
            for (int i = 0; i < MAX_ACHS; i++)
                first_same = first_same && same_bits(sols[0][i], got_far[i]);
            first_bitwise += first_same;
            first_total++;
            for (int s = 0; s < n; s++) {
                check_true(id, "every solution gives the pose", gives_pose(id, kin, sols[s], rk));
                for (int o = 0; o < s; o++)
                    check_true(id, "configuration bytes differ", cfg[o] != cfg[s]);
            }
        }
        put("round trips ");
        put(id);
        put(": ");
        put_i(ROUND_TRIPS);
        put(" poses, ");
        put_i(counts);
        put(" solutions, ");
        put_i(failed - before);
        put(" failures\n");
    }
}

/* ---- 4. failure codes ------------------------------------------------------------------ */

static void failure_codes(void)
{
    zero_slots();
    check_code("codes", "init KIN 1", 0, fw_md_init[0](1));
    REALFELD mk = {10, 20, -30, 40, 50, 60}, rk = {0}, keep;
    check_code("codes", "VTRANP35", 0, vtran("codes", &mk, &rk, 1));
    REALFELD sols[RHO3_MAX_SOLUTIONS];
    uint8_t cfg[RHO3_MAX_SOLUTIONS];

    /* 8: kin outside 1..10, for every entry point, before anything else. */
    static const int8_t bad_kin[] = {0, 11, -1, 127, -128};
    for (size_t i = 0; i < sizeof bad_kin; i++) {
        int8_t k = bad_kin[i];
        cp(keep, rk);
        check_code("kin", "VTRANP35", RHO3_TRANS_ERR_KIN_OUT_OF_RANGE, vtran("kin", &mk, &keep, k));
        check_code("kin", "VTRANP35 with NULL", 8, vtran("kin", NULL, NULL, k));
        check_code("kin", "RTRANP35", 8, rtran("kin", &rk, &keep, k));
        check_code("kin", "rho3_rtran_all", -8, rtran_all("kin", k, NULL, NULL, NULL, 0));
        check_code("kin", "TRAFO_INIT35", 8, init("kin", &RHO3_MD_PIAP120, k));
    }
    /* 11: NULL pointers (and cap < 1), slot TRANS_ERR set too, nothing written. */
    check_code("null", "VTRANP35 mk", 11, vtran("null", NULL, &rk, 1));
    check_code("null", "VTRANP35 rk", 11, vtran("null", &mk, NULL, 1));
    check_code("null", "RTRANP35 mk", 11, rtran("null", &rk, NULL, 1));
    check_code("null", "RTRANP35 rk", 11, rtran("null", NULL, &mk, 1));
    check_code("null", "TRAFO_INIT35", 11, init("null", NULL, 1));
    check_code("null", "slot after TRAFO_INIT35(NULL)", 11, TRAFO_GLOBAL[0].TRANS_ERR);
    cp(sols[0], mk);
    check_code("null", "rho3_rtran_all rk", -11,
               rtran_all("null", 1, NULL, sols, cfg, RHO3_MAX_SOLUTIONS));
    check_code("null", "rho3_rtran_all cfg", -11,
               rtran_all("null", 1, (const REALFELD *)&rk, sols, NULL, RHO3_MAX_SOLUTIONS));
    check_code("null", "rho3_rtran_all cap 0", -11,
               rtran_all("null", 1, (const REALFELD *)&rk, sols, cfg, 0));
    /* 9: a slot never initialised. */
    cp(keep, rk);
    check_code("uninit", "VTRANP35", 9, vtran("uninit", &mk, &keep, 10));
    check_code("uninit", "RTRANP35", 9, rtran("uninit", &rk, &keep, 10));
    check_code("uninit", "rho3_rtran_all", -9,
               rtran_all("uninit", 10, (const REALFELD *)&rk, sols, cfg, RHO3_MAX_SOLUTIONS));
    /* 7 and 14: a NaN, an angle beyond 1e6 degrees; output untouched. */
    REALFELD bad, out;
    cp(bad, mk);
    cp(out, rk);
    bad[2] = FW_NAN;
    check_code("nan", "VTRANP35", 7, vtran("nan", &bad, &out, 1));
    check_true("nan", "rk untouched", same_bits(out[0], rk[0]) && same_bits(out[5], rk[5]));
    bad[2] = 2e6;
    check_code("domain", "VTRANP35", 14, vtran("domain", &bad, &out, 1));
    REALFELD rbad, mout;
    cp(rbad, rk);
    cp(mout, mk);
    rbad[1] = FW_INF;
    check_code("nan", "RTRANP35", 7, rtran("nan", &rbad, &mout, 1));
    rbad[1] = 2e5;
    check_code("domain", "RTRANP35", 14, rtran("domain", &rbad, &mout, 1));
    check_true("domain", "mk untouched", same_bits(mout[0], mk[0]) && same_bits(mout[5], mk[5]));
    /* 2: beyond reach. */
    cp(rbad, rk);
    rbad[0] = 9000;
    check_code("reach", "RTRANP35", 2, rtran("reach", &rbad, &mout, 1));
    cp(sols[0], mk);
    check_code("reach", "rho3_rtran_all", -2,
               rtran_all("reach", 1, (const REALFELD *)&rbad, sols, cfg, RHO3_MAX_SOLUTIONS));
    /* 10: machine data TRAFO_INIT35 refuses; the slot stays as it was. */
    TTRAN t = RHO3_MD_PIAP120;
    t.ACHS_LANG.VEC[1] = -1150.0;
    TTRAFO_GLOBAL before = TRAFO_GLOBAL[0];
    check_code("md", "TRAFO_INIT35 L2 < 0", 10, init("md", &t, 1));
    t = RHO3_MD_PIAP120;
    t.RTYP = 34;
    check_code("md", "TRAFO_INIT35 RTYP 34", 10, init("md", &t, 1));
    t = RHO3_MD_PIAP120;
    t.FLANSCH_KORR[2] = 2e5;
    check_code("md", "TRAFO_INIT35 tool beyond the domain", 14, init("md", &t, 1));
    check_true("md", "slot untouched by failed inits",
               __builtin_memcmp(&before, &TRAFO_GLOBAL[0], sizeof before) == 0);
    /* 6: the iteration bound, by the slot's own fields: MAX_ITER 1 and a tolerance that no
     * residual meets, so every Newton start (the fast path's and each polished root's) runs
     * out. (A tolerance just below rounding is not enough: on this arm a root refined to
     * double precision can start with a residual of exactly 0.) */
    TRAFO_GLOBAL[0].VAR.V34.MAX_ITER = 1;
    TRAFO_GLOBAL[0].VAR.V34.TOL_POS = -1.0;
    REALFELD old = {10.5, 19.5, -29.5, 40.5, 49.5, 60.5};
    cp(mout, old);
    check_code("iter", "RTRANP35 with MAX_ITER 1", 6, rtran("iter", &rk, &mout, 1));
    check_true("iter", "mk untouched", same_bits(mout[0], old[0]) && same_bits(mout[5], old[5]));
    check_code("iter", "re-init", 0, fw_md_init[0](1));
    /* ARC_TAN's quirks and the texts. */
    double a = 0;
    CALL(EP_ARCTAN, "arctan", a = ARC_TAN(0.0, -1.0));
    check_true("arctan", "ARC_TAN(0, -1) = -PI_", same_bits(a, -3.1415927));
    CALL(EP_ARCTAN, "arctan", a = ARC_TAN(1.0, 1e-7));
    check_true("arctan", "ARC_TAN(1, 1e-7) = PI_HALBE (|N| <= EPS_ARC counts as 0)",
               same_bits(a, 1.5707963));
    for (int16_t c = -1; c <= 16; c++) {
        const char *s = NULL;
        CALL(EP_TEXT, "text", s = rho3_trans_err_text(c));
        check_true("text", "rho3_trans_err_text is a non-empty string", s != NULL && s[0] != 0);
    }
}

/* ---- main ------------------------------------------------------------------------------ */

int fw_main(void)
{
    put(fw_stack_lo ? "freestanding" : "hosted");
    put(": ");
    put_i(FW_MD_COUNT);
    put(" machine-data files, ");
    put_i((long long)(FW_VTRAN_CASES + FW_RTRAN_CASES));
    put(" golden rows, ");
    put_i((long long)FW_ALL_CASES);
    put(" rho3_rtran_all poses\n");
    machine_data();
    golden();
    round_trips();
    failure_codes();

    static const int reachable[] = {2, 3, 4, 6, 7, 8, 9, 10, 11, 14};
    for (size_t i = 0; i < sizeof reachable / sizeof reachable[0]; i++)
        check_code("codes", "code reached (1 = yes)", 1, code_seen[reachable[i]]);

    if (fw_stack_lo) {
        check_true("stack", "the stack did not overflow its bottom", !stack_overflow);
        for (int e = 0; e < EP_COUNT; e++) {
            put("stack ");
            put(ep_name[e]);
            put(": ");
            put_i((long long)ep_stack[e]);
            put(" bytes, max over ");
            put_i(ep_calls[e]);
            put(" calls (case ");
            put(ep_stack_id[e] ? ep_stack_id[e] : "-");
            put(")\n");
        }
    }
    put("rho3_rtran_all's first solution bit for bit RTRANP35's: ");
    put_i(first_bitwise);
    put(" of ");
    put_i(first_total);
    put("\nchecksum ");
    put_x(checksum);
    put("\nfirmware: ");
    put_i(passed);
    put(" passed, ");
    put_i(failed);
    put(" failed\n");
    return failed == 0 ? 0 : 1;
}
