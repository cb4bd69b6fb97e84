/*
 * The common part of the bench/peers.sh harnesses (C and C++): the pose file of
 * rho3-peers gen (crates/rho3-bench/src/poses.rs), the per-call clock, and the sample file
 * that rho3-peers report reads (crates/rho3-bench/src/samples.rs).
 *
 * Timing: every call is timed on its own with clock_gettime(CLOCK_MONOTONIC) (vDSO, no
 * system call) around the call and nothing else; inputs are copied before the first reading
 * and results checked after the second. The clock's own cost, the median of 20001 empty
 * timed pairs measured at start, is subtracted from every call (floored at 0), so that a
 * 200 ns call and a 400 us call are measured the same way. Each chunk is run once untimed
 * first (warm caches and branch predictors), then timed.
 *
 * Usage of every harness: HARNESS POSES.bin FROM TO OUTDIR IMPL
 *   appends the samples of poses FROM..TO-1 to OUTDIR/IMPL_vtran.bin and OUTDIR/IMPL_rtran.bin.
 */
#ifndef RHO3_PEERS_H
#define RHO3_PEERS_H

#if !defined(__cplusplus) && !defined(_POSIX_C_SOURCE)
#define _POSIX_C_SOURCE 200809L /* clock_gettime under -std=c99 */
#endif

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define PEERS_RECORD_F64 21
#define PEERS_TTRAN_BYTES 248

typedef struct {
    double mk[6];      /* true joints (deg) */
    double rk[6];      /* target X, Y, Z (mm), O, A, T (deg) */
    double old_mk[6];  /* old axes for RTRAN (deg) */
    double old_oat[3]; /* old O, A, T for VTRAN (deg) */
} peers_pose;

typedef struct {
    unsigned char tran[PEERS_TTRAN_BYTES];
    size_t n;
    peers_pose *poses;
} peers_set;

typedef struct {
    double ns, code, err_mm, err_rot;
} peers_sample;

static void peers_die(const char *what)
{
    fprintf(stderr, "peers: %s\n", what);
    exit(2);
}

/* Reads the whole pose file (little-endian host assumed: x86-64). */
static void peers_read(const char *path, peers_set *s)
{
    FILE *f = fopen(path, "rb");
    char magic[8];
    uint64_t n;
    size_t i;
    if (!f) peers_die("cannot open the pose file");
    if (fread(magic, 1, 8, f) != 8 || memcmp(magic, "RHO3PSE1", 8) != 0) peers_die("not a pose file");
    if (fread(&n, 8, 1, f) != 1) peers_die("truncated pose file");
    if (fread(s->tran, 1, PEERS_TTRAN_BYTES, f) != PEERS_TTRAN_BYTES) peers_die("truncated pose file");
    s->n = (size_t)n;
    s->poses = (peers_pose *)malloc(s->n * sizeof(peers_pose));
    if (!s->poses) peers_die("out of memory");
    for (i = 0; i < s->n; i++) {
        double r[PEERS_RECORD_F64];
        if (fread(r, 8, PEERS_RECORD_F64, f) != PEERS_RECORD_F64) peers_die("truncated pose file");
        memcpy(s->poses[i].mk, r, 6 * 8);
        memcpy(s->poses[i].rk, r + 6, 6 * 8);
        memcpy(s->poses[i].old_mk, r + 12, 6 * 8);
        memcpy(s->poses[i].old_oat, r + 18, 3 * 8);
    }
    fclose(f);
}

static inline double peers_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static int peers_cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The median cost of one empty timed pair (ns). */
static double peers_clock_overhead(void)
{
    enum { K = 20001 };
    static double d[K];
    int i;
    for (i = 0; i < K; i++) {
        double t0 = peers_now();
        double t1 = peers_now();
        d[i] = t1 - t0;
    }
    qsort(d, K, sizeof(double), peers_cmp);
    return d[K / 2];
}

/* Rz(O)*Ry(A)*Rx(T), degrees, row-major. */
static void peers_rot_oat(double o, double a, double t, double m[3][3])
{
    const double d = 3.14159265358979323846 / 180.0;
    double so = sin(o * d), co = cos(o * d), sa = sin(a * d), ca = cos(a * d);
    double st = sin(t * d), ct = cos(t * d);
    m[0][0] = co * ca; m[0][1] = co * sa * st - so * ct; m[0][2] = co * sa * ct + so * st;
    m[1][0] = so * ca; m[1][1] = so * sa * st + co * ct; m[1][2] = so * sa * ct - co * st;
    m[2][0] = -sa;     m[2][1] = ca * st;                m[2][2] = ca * ct;
}

/* Position (mm) and orientation (largest |dR| entry) error of pose b against pose a. */
static void peers_pose_err(const double *a, const double *b, double *err_mm, double *err_rot)
{
    double ra[3][3], rb[3][3], e = 0.0;
    int i, j;
    peers_rot_oat(a[3], a[4], a[5], ra);
    peers_rot_oat(b[3], b[4], b[5], rb);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            if (fabs(ra[i][j] - rb[i][j]) > e) e = fabs(ra[i][j] - rb[i][j]);
    *err_mm = sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
    *err_rot = e;
}

/* Appends samples to OUTDIR/IMPL_OP.bin. */
static void peers_write(const char *dir, const char *impl, const char *op, const peers_sample *s,
                        size_t n)
{
    char path[4096];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s_%s.bin", dir, impl, op);
    f = fopen(path, "ab");
    if (!f || fwrite(s, sizeof(peers_sample), n, f) != n || fclose(f) != 0)
        peers_die("cannot write the sample file");
}

typedef struct {
    peers_set set;
    size_t from, to;
    const char *dir, *impl;
    double overhead;
} peers_args;

static void peers_args_parse(int argc, char **argv, peers_args *a)
{
    if (argc != 6) peers_die("usage: HARNESS POSES.bin FROM TO OUTDIR IMPL");
    peers_read(argv[1], &a->set);
    a->from = (size_t)strtoull(argv[2], NULL, 10);
    a->to = (size_t)strtoull(argv[3], NULL, 10);
    if (a->to > a->set.n) a->to = a->set.n;
    if (a->from >= a->to) peers_die("empty range");
    a->dir = argv[4];
    a->impl = argv[5];
    a->overhead = peers_clock_overhead();
}

static inline double peers_elapsed(double t0, double t1, double overhead)
{
    double d = t1 - t0 - overhead;
    return d > 0.0 ? d : 0.0;
}

#endif
