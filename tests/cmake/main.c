/* The hosted program of docs/ffi.md's CMake snippet (tests/cmake/run.sh builds it with the
 * snippet exactly as documented): machine data from TOML, a VTRANP35/RTRANP35 round trip.
 * Exit 0 only when the round trip returns the axes. */
#include <math.h>
#include <stdio.h>

#include "rho3_trafo.h"

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: my_controller MD.toml\n");
        return 2;
    }
    int16_t e = rho3_md_load_toml(1, argv[1]);
    if (e != 0) {
        fprintf(stderr, "rho3_md_load_toml(%s): TRANS_ERR %d\n", argv[1], e);
        return 1;
    }
    REALFELD mk = {10.0, -20.0, 30.0, 40.0, 50.0, 60.0}, rk = {0}, back;
    VTRANP35(&mk, &rk, 1);
    if (TRANS_ERR != 0) {
        fprintf(stderr, "VTRANP35: TRANS_ERR %d\n", TRANS_ERR);
        return 1;
    }
    for (int i = 0; i < 20; i++)
        back[i] = mk[i] + (i < 6 ? 1.0 : 0.0); /* old values near, not equal */
    RTRANP35(&rk, &back, 1);
    if (TRANS_ERR != 0) {
        fprintf(stderr, "RTRANP35: TRANS_ERR %d\n", TRANS_ERR);
        return 1;
    }
    double dev = 0.0;
    for (int i = 0; i < 6; i++)
        dev = fmax(dev, fabs(back[i] - mk[i]));
    printf("cmake: TCP %.3f %.3f %.3f mm, round trip %.1e deg\n", rk[0], rk[1], rk[2], dev);
    return dev < 1e-6 ? 0 : 1;
}
