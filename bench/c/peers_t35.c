/*
 * The bench/peers.sh harness of the T35 C ABI (include/rho3_trafo.h): built once against the
 * Rust staticlib (librho3_trafo.a) and once against each build of the Pascal reference as a
 * shared library (bench/pascal/t35_peers_lib.pas, -DPEERS_PASCAL: the same entry points,
 * TRANS_ERR read through an exported function, since a Free Pascal library exports no
 * variables).
 *
 * VTRAN: the true joints with the old O, A, T of the set, compared with the target pose.
 * RTRAN: the target pose with the old axes of the set; the result's pose is computed after
 * the timing by the same implementation's VTRANP35 and compared with the target.
 */
#include "peers.h"
#include "rho3_trafo.h"

#ifdef PEERS_PASCAL
extern int16_t PEERS_TRANS_ERR(void);
#define CODE() PEERS_TRANS_ERR()
#else
#define CODE() TRANS_ERR
#endif

static void run_vtran(const peers_args *a, int timed, peers_sample *out)
{
    size_t i;
    for (i = a->from; i < a->to; i++) {
        const peers_pose *p = &a->set.poses[i];
        REALFELD mk = {0}, rk = {0};
        double t0, t1;
        int16_t code;
        memcpy(mk, p->mk, sizeof p->mk);
        memcpy(rk + 3, p->old_oat, sizeof p->old_oat);
        t0 = peers_now();
        VTRANP35(&mk, &rk, 1);
        t1 = peers_now();
        code = CODE();
        if (!timed) continue;
        out[i - a->from].ns = peers_elapsed(t0, t1, a->overhead);
        out[i - a->from].code = code;
        if (code == 0) {
            peers_pose_err(p->rk, rk, &out[i - a->from].err_mm, &out[i - a->from].err_rot);
        } else {
            out[i - a->from].err_mm = out[i - a->from].err_rot = NAN;
        }
    }
}

static void run_rtran(const peers_args *a, int timed, peers_sample *out)
{
    size_t i;
    for (i = a->from; i < a->to; i++) {
        const peers_pose *p = &a->set.poses[i];
        REALFELD rk = {0}, mk = {0}, back = {0};
        double t0, t1;
        int16_t code;
        memcpy(rk, p->rk, sizeof p->rk);
        memcpy(mk, p->old_mk, sizeof p->old_mk);
        t0 = peers_now();
        RTRANP35(&rk, &mk, 1);
        t1 = peers_now();
        code = CODE();
        if (!timed) continue;
        out[i - a->from].ns = peers_elapsed(t0, t1, a->overhead);
        out[i - a->from].code = code;
        out[i - a->from].err_mm = out[i - a->from].err_rot = NAN;
        if (code == 0) {
            memcpy(back + 3, p->rk + 3, 3 * sizeof(double));
            VTRANP35(&mk, &back, 1);
            if (CODE() == 0)
                peers_pose_err(p->rk, back, &out[i - a->from].err_mm, &out[i - a->from].err_rot);
        }
    }
}

int main(int argc, char **argv)
{
    peers_args a;
    peers_sample *s;
    TTRAN tran;
    int16_t rc;
    peers_args_parse(argc, argv, &a);
    memcpy(&tran, a.set.tran, sizeof tran);
    TRAFO_INIT35(&tran, 1);
    rc = CODE();
    if (rc != 0) {
        fprintf(stderr, "peers %s: TRAFO_INIT35 gave %d\n", a.impl, rc);
        return 2;
    }
    s = (peers_sample *)calloc(a.to - a.from, sizeof *s);
    if (!s) peers_die("out of memory");
    run_vtran(&a, 0, s);
    run_vtran(&a, 1, s);
    peers_write(a.dir, a.impl, "vtran", s, a.to - a.from);
    run_rtran(&a, 0, s);
    run_rtran(&a, 1, s);
    peers_write(a.dir, a.impl, "rtran", s, a.to - a.from);
    free(s);
    free(a.set.poses);
    return 0;
}
