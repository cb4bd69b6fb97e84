// The C header compiled as C++ (g++ -Wall -Wextra -Werror -pedantic) and linked against the
// staticlib: the extern "C" block, the Pascal record types and one call of each entry point.
#include "rho3_trafo.h"

#include <cmath>
#include <cstdio>
#include <cstring>

static_assert(sizeof(TTRAN) == 248, "TTRAN is 248 bytes (FPC)");
static_assert(sizeof(TTRAFO_GLOBAL) == 1120, "TTRAFO_GLOBAL is 1120 bytes (FPC)");
static_assert(sizeof(FTRAFO_GLOBAL) == 11200, "FTRAFO_GLOBAL is 11200 bytes (FPC)");
static_assert(sizeof(REALFELD) == MAX_ACHS * sizeof(double), "REALFELD");
static_assert(offsetof(TTRAFO_GLOBAL, VAR) == 808, "VAR at 808 (FPC)");

int main()
{
    int bad = 0;
    TTRAN t;
    std::memset(&t, 0, sizeof t);
    t.RTYP = RHO3_RTYP_T35;
    t.RESERV1_BYTE = 1;
    t.RESERV2_BYTE = 6;
    const double l[7] = {0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0};
    for (int i = 0; i < 7; i++) t.ACHS_LANG.VEC[i] = l[i];
    if (TRAFO_INIT35(&t, 1) != RHO3_TRANS_OK) bad++;
    if (rho3_md_load_toml(2, "fixtures/md/piap120.toml") != RHO3_TRANS_OK) bad++;

    REALFELD mk = {10.0, 20.0, -30.0, 40.0, 50.0, 60.0};
    REALFELD rk1 = {}, rk2 = {};
    VTRANP35(&mk, &rk1, 1);
    VTRANP35(&mk, &rk2, 2);
    if (TRANS_ERR != RHO3_TRANS_OK || std::memcmp(rk1, rk2, sizeof rk1) != 0) bad++;
    REALFELD back = {11.0, 19.0, -29.0, 41.0, 49.0, 61.0};
    RTRANP35(&rk1, &back, 1);
    for (int i = 0; i < 6; i++)
        if (!(std::fabs(back[i] - mk[i]) < 1e-9)) bad++;
    if (std::fabs(ARC_TAN(1.0, 1.0) - std::atan(1.0)) > 0.0) bad++;
    std::printf("C++: TCP %.6f %.6f %.6f, IK_ITER %d, TRF_CNT %d, %s\n", rk1[0], rk1[1], rk1[2],
                TRAFO_GLOBAL[0].VAR.V34.IK_ITER, TRF_CNT, rho3_trans_err_text(TRANS_ERR));
    std::printf("C++ header check: %d passed, %d failed\n", bad ? 0 : 1, bad ? 1 : 0);
    return bad ? 1 : 0;
}
