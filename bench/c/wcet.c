/* The worst-case cost driver of bench/wcet.sh: every call of the adversarial set alone under
 * callgrind, each between CALLGRIND_ZERO_STATS and CALLGRIND_DUMP_STATS_AT("EP CATEGORY ID
 * ITER"), so that every dump holds exactly one call's instructions. Linked against the no_std
 * (firmware) build of librho3_trafo.a, with libc only for this driver.
 *
 * The set (docs/performance.md, "Worst-case cost"): every golden case of tests/firmware
 * (gen/cases.h: the Pascal reference's singular sets w5z/w5n, strz/strn, fldz/fldn, ax1z/ax1n,
 * a90z/a90n, far starts, the domain edges, and every rho3_rtran_all pose, those with the most
 * solutions among them), and per machine-data file random working-range poses with old values
 * near (CP-like), far (anywhere: the fallback) and turned by 180 degrees on axes 4 and 6. */
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <valgrind/callgrind.h>

#include "rho3_trafo.h"

#include "fw_cases.h"
#include "cases.h"
#include "md_all.h"

#define RANDOM_POSES 300

static char label[160];

#define MEASURE(ep, cat, id, call, iter_expr)                                                  \
    do {                                                                                     \
        CALLGRIND_ZERO_STATS;                                                                \
        call;                                                                                \
        CALLGRIND_DUMP_STATS;                                                                \
        snprintf(label, sizeof label, "%s %s %s %d", ep, cat, id, (int)(iter_expr));          \
        puts(label);                                                                         \
    } while (0)

static uint64_t rng = 0x7435000000000020ULL;
static double uniform(double lo, double hi)
{
    uint64_t z = (rng += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return lo + (hi - lo) * ((double)(z >> 11) / 9007199254740992.0);
}
static const double RANGE[6][2] = {{-170, 170}, {-60, 60}, {-80, 70},
                                   {-170, 170}, {-120, 120}, {-170, 170}};

static void load(REALFELD a, const double *v, int n)
{
    memset(a, 0, sizeof(REALFELD));
    for (int i = 0; i < n; i++)
        a[i] = v[i];
}

int main(void)
{
    REALFELD a, b, sols[RHO3_MAX_SOLUTIONS];
    uint8_t cfg[RHO3_MAX_SOLUTIONS];
    /* One dump per call, in this order; the label line on stdout names it. */
    for (int m = 0; m < FW_MD_COUNT; m++) {
        memset(&TRAFO_GLOBAL, 0, sizeof TRAFO_GLOBAL);
        MEASURE("TRAFO_INIT35", "init", fw_md_name[m], fw_md_init[m](1), 0);
        for (size_t k = 0; k < FW_VTRAN_CASES; k++) {
            const fw_case *c = &fw_vtran_cases[k];
            if (c->md != m || c->code != 0)
                continue;
            load(a, c->in, c->n);
            load(b, c->io, c->n);
            MEASURE("VTRANP35", "golden", c->id, VTRANP35(&a, &b, c->kin), 0);
        }
        for (size_t k = 0; k < FW_RTRAN_CASES; k++) {
            const fw_case *c = &fw_rtran_cases[k];
            if (c->md != m)
                continue;
            load(a, c->in, c->n);
            load(b, c->io, c->n);
            MEASURE("RTRANP35", c->code ? "golden-fail" : "golden", c->id,
                    RTRANP35(&a, &b, c->kin),
                    TRANS_ERR ? -TRANS_ERR : TRAFO_GLOBAL[0].VAR.V34.IK_ITER);
        }
        for (size_t k = 0; k < FW_ALL_CASES; k++) {
            const fw_all_case *c = &fw_all_cases[k];
            if (c->md != m)
                continue;
            int16_t r = 0;
            load(a, c->rk, c->n);
            load(sols[0], c->old, c->n);
            MEASURE("rho3_rtran_all", "golden", c->id,
                    r = rho3_rtran_all(c->kin, (const REALFELD *)&a, sols, cfg, RHO3_MAX_SOLUTIONS),
                    r);
        }
        for (int t = 0; t < RANDOM_POSES; t++) {
            REALFELD q = {0}, rk = {0}, old;
            char id[32];
            snprintf(id, sizeof id, "%s-%d", fw_md_name[m], t);
            for (int i = 0; i < 6; i++)
                q[i] = uniform(RANGE[i][0], RANGE[i][1]);
            if (q[4] > -3 && q[4] < 3)
                q[4] = q[4] < 0 ? -3 : 3;
            MEASURE("VTRANP35", "random", id, VTRANP35(&q, &rk, 1), 0);
            static const char *const cat[3] = {"near", "far", "flip46"};
            for (int s = 0; s < 3; s++) {
                memcpy(old, q, sizeof old);
                for (int i = 0; i < 6; i++) {
                    if (s == 0)
                        old[i] += uniform(-0.573, 0.573);
                    else if (s == 1)
                        old[i] = uniform(RANGE[i][0], RANGE[i][1]);
                }
                if (s == 2) {
                    old[3] += 180;
                    old[5] += 180;
                }
                memcpy(b, old, sizeof b);
                MEASURE("RTRANP35", cat[s], id, RTRANP35(&rk, &b, 1),
                        TRANS_ERR ? -TRANS_ERR : TRAFO_GLOBAL[0].VAR.V34.IK_ITER);
            }
            int16_t r = 0;
            memcpy(sols[0], old, sizeof old);
            MEASURE("rho3_rtran_all", "random", id,
                    r = rho3_rtran_all(1, (const REALFELD *)&rk, sols, cfg, RHO3_MAX_SOLUTIONS), r);
        }
    }
    return 0;
}
