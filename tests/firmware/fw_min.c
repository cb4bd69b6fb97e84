/* The minimal firmware images whose size run.sh reports and budgets: machine data through
 * TRAFO_INIT35, then VTRANP35 and RTRANP35 (and with -DFW_WITH_ALL also rho3_rtran_all), on
 * inputs the compiler cannot see, so that nothing is optimised away. Exit 0 on success. */
#include "fw_platform.h"
#include "rho3_trafo.h"

/* The PIAP 120 kg arm (fixtures/md/piap120.toml), in the firmware's own data. */
static const TTRAN tran = {
    .RTYP = 35,
    .RESERV1_BYTE = 1,
    .RESERV2_BYTE = 6,
    .ACHS_LANG = {.VEC = {0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0, 0.0}},
};

volatile double fw_in[6] = {10, 20, -30, 40, 50, 60};

int fw_main(void)
{
    REALFELD mk = {0}, rk = {0};
    for (int i = 0; i < 6; i++)
        mk[i] = fw_in[i];
    if (TRAFO_INIT35(&tran, 1) != RHO3_TRANS_OK)
        return 1;
    VTRANP35(&mk, &rk, 1);
    if (TRANS_ERR != RHO3_TRANS_OK)
        return 2;
    RTRANP35(&rk, &mk, 1);
    if (TRANS_ERR != RHO3_TRANS_OK)
        return 3;
#ifdef FW_WITH_ALL
    REALFELD sols[RHO3_MAX_SOLUTIONS] = {{0}};
    uint8_t cfg[RHO3_MAX_SOLUTIONS];
    if (rho3_rtran_all(1, (const REALFELD *)&rk, sols, cfg, RHO3_MAX_SOLUTIONS) < 1)
        return 4;
#endif
    return 0;
}
