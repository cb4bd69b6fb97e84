/* The record types of the generated cases (gen/cases.h, written by gen_cases.awk from the
 * Pascal reference's golden files), shared by tests/firmware/fw_test.c and bench/c/wcet.c.
 * Freestanding: needs only <stdint.h>. */
#ifndef FW_CASES_H
#define FW_CASES_H

#include <stdint.h>

#define FW_NAN __builtin_nan("")
#define FW_INF __builtin_inf()

/* A golden VTRAN or RTRAN row: input, incoming output (old values), expected output. */
typedef struct {
    const char *id;
    uint8_t md;
    int8_t kin;
    int16_t code;
    uint8_t n;
    double in[8], io[8], want[8];
} fw_case;

/* A golden rho3_rtran_all pose; its solutions are fw_all_sols[first .. first + count). */
typedef struct {
    const char *id;
    uint8_t md;
    int8_t kin;
    int16_t code;
    uint8_t n;
    uint8_t count;
    uint16_t first;
    double rk[8], old[8];
} fw_all_case;

/* One solution of a golden rho3_rtran_all pose: its configuration byte and axes. */
typedef struct {
    uint8_t cfg;
    double mk[8];
} fw_all_sol;

#endif
