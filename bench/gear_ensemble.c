/* gear_ensemble.c - C transcription of gearmodel.model.ensemble (8 mesh frequencies advanced in
 * lock-step, structure-of-arrays, forcing tabulated once per steps-per-period N), plus a
 * per-step-forcing variant whose sines/cosines come from glibc's vector math library
 * (libmvec). Used by bench/run.py as the SIMD reference of the ensemble sweep.
 *
 * Builds (bench/run.py does this; both from this one file, reports in bench/_build/):
 *   tabulated, IEEE:  gcc -O3 -march=native -mprefer-vector-width=512 -fopenmp-simd
 *                         -ffp-contract=off -o gear_ensemble gear_ensemble.c -lm
 *       no fast-math and no FMA contraction, exactly like gearmodel.model.ensemble (numba, no
 *       fastmath flags), so the two agree bitwise. `#pragma omp simd` marks the lane loops
 *       (-fopenmp-simd: the pragma only, no OpenMP runtime); a lane loop has the
 *       compile-time trip count LANES and restrict-qualified buffers, so gcc needs no
 *       run-time alias or trip-count checks. -mprefer-vector-width=512: one zmm register
 *       holds the 8 lanes (gcc 12's -march=native tuning already picks 512 bits on this
 *       machine; some -mtune settings prefer 256).
 *   libmvec:          gcc -O3 -march=native -mprefer-vector-width=512 -fopenmp-simd
 *                         -fno-math-errno -fno-builtin-sin -fno-builtin-cos -DGEAR_MVEC
 *                         -o gear_ensemble_mvec gear_ensemble.c -lmvec -lm
 *       sin and cos are declared `simd` and `const` below (glibc's math.h declares the
 *       simd variants only under -ffast-math), so in the `omp simd` lane loop gcc calls
 *       _ZGVeN8v_sin / _ZGVeN8v_cos (8 doubles per zmm). -fno-builtin-sin/-cos: otherwise
 *       gcc fuses sin(a) and cos(a) into one sincos (a complex cexpi), which has no vector
 *       variant, and the loop stays scalar (also with -ffast-math). No -ffast-math: the
 *       divergence check needs isfinite/NaN semantics (-ffinite-math-only folds them
 *       away). FMA contraction is GNU C's default (fast), like numba's gear_rhs
 *       (fastmath={"contract"}); libmvec's sin/cos are within 4 ulp, not correctly rounded.
 *
 * Modes (numbers whitespace-separated on stdin, printed with %.17g):
 *
 *   gear_ensemble layout
 *       "NAME index" for every slot of p used here (checked against gearmodel/model/layout.py).
 *
 *   gear_ensemble section
 *       stdin: engine grouping n_omega omega[n_omega] n_transient n_points h_max bound
 *              repeats print p[NP] (p = GearParams.pack(1.0)) x0[10]
 *       engine 0 = tabulated forcing (gearmodel.model.ensemble), 1 = per-step forcing with the
 *       direct path's phase theta = w (i h) (gearmodel.bifurcation engine="direct"),
 *       vectorised over lanes (needs friction "none"; libmvec in the GEAR_MVEC build).
 *       grouping 0 = blocks of equal N, 8 lanes, costly blocks first, a block not filled
 *       repeats its last frequency (gearmodel.model.ensemble._Plan); 1 = consecutive frequencies
 *       in the order of decreasing N, 8 per block whatever their N (engine 1 only: each
 *       lane keeps its own step h and period count, a lane that is done idles).
 *       Prints "plan n_blocks computed_lane_steps real_steps", then `repeats` times
 *       "time <process-cpu ns> <wall ns>" for the whole sweep, then (print = 1) "pt j k
 *       x[10]" for every omega j and sample k and "status j s", or (print = 0) a checksum.
 *
 * The sweep runs on one thread (the benchmark compares per-core throughput).
 */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifdef GEAR_MVEC
/* what glibc's <bits/math-vector.h> declares under __FAST_MATH__: vector variants exist
 * (libmvec: _ZGV{b,c,d,e}N{2,4,4,8}v_sin ...), so gcc may call them from omp simd loops */
__attribute__((__simd__("notinbranch"), __const__)) double sin(double);
__attribute__((__simd__("notinbranch"), __const__)) double cos(double);
#endif

#include "gear_layout.h"   /* the layout of p (gearmodel/model/layout.py) */

#define OK 0
#define NONFINITE 1
#define OUT_OF_BOUND 2

#define LANES 8
#define L8 LANES

/* -DGEAR_NUMBA_LIKE: the lane loops as numba's LLVM sees them in gearmodel.model.ensemble
 * (nl = X.shape[0] // 10): a trip count known only at run time, and buffers that may
 * alias, so the vectoriser adds run-time checks and a scalar remainder loop. A
 * diagnostic build only (with -mprefer-vector-width=256, the width numba picks here). */
#ifdef GEAR_NUMBA_LIKE
long gear_lanes = LANES;          /* not static: opaque to the optimiser */
#define NL gear_lanes
#define restrict
#else
#define NL L8
#endif
#define ALIGN __attribute__((aligned(64)))

static const double PI = 3.14159265358979323846;
static const double TWO_PI = 2.0 * 3.14159265358979323846;

/* ---- constants of the model (gearmodel.model.ensemble.constants) ------------------------- */
typedef struct {
    double gpy, gpx, ggy, ggx, gh1, gh2, gh3;
    double epy, epx, egy, egx, fpy, fpx, fgy, fgx, f0, sm, df;
} consts;

static consts make_consts(const double *p)
{
    consts c;
    c.gpy = p[G_PY] + p[D_PY];
    c.gpx = p[G_PX] + p[D_PX];
    c.ggy = p[G_GY] + p[D_GY];
    c.ggx = p[G_GX] + p[D_GX];
    c.gh1 = p[G_H1] + p[D_CH1];
    c.gh2 = p[G_H2] + p[D_CH2];
    c.gh3 = p[G_H3] + p[D_CH3];
    c.epy = p[E_PY];
    c.epx = p[E_PX];
    c.egy = p[E_GY];
    c.egx = p[E_GX];
    c.fpy = p[F_PY];
    c.fpx = p[F_PX];
    c.fgy = p[F_GY];
    c.fgx = p[F_GX];
    c.f0 = p[F_0];
    c.sm = p[MESH_SIGN] == 0.0 ? -1.0 : 1.0;
    c.df = p[D_F];
    return c;
}

/* ---- scalar pieces of gearmodel.model.gear (table building) ------------------------------ */
static double mesh_stiffness(double theta, const double *p)
{
    double eps = p[EPS] + p[D_EPS];
    if (p[KW_MODE] == 0.0)
        return p[ETA_H] * (1.0 - (eps + p[K_W]) * cos(theta));
    return p[ETA_H] * (1.0 - eps * cos(theta + p[K_W]));
}

static double friction_coefficient(double t, double theta, const double *p)
{
    double law = p[FRICTION];
    if (law == 0.0)
        return 0.0;
    double span = p[ALPHA_D] - p[ALPHA_A];
    double ang;
    if (p[T_PASS] > 0.0)
        ang = span * t / p[T_PASS];
    else
        ang = span * theta / TWO_PI;
    double cyc = ang / span;
    double frac = cyc - floor(cyc);
    if (frac > 1.0 - 1e-9)
        frac = 0.0;
    double s = (p[ALPHA_C] - p[ALPHA_A]) - frac * span;
    double mu0 = p[MU0];
    if (law == 1.0) {
        if (s > 0.0)
            return mu0;
        if (s < 0.0)
            return -mu0;
        return 0.0;
    }
    double xs = p[R_P] * s;
    double kx = p[KAPPA] * xs;
    return (2.0 * mu0 / PI) * (atan(kx) + xs * p[SIGMA_C] / (1.0 + kx * kx));
}

/* ---- the plan: blocks of frequencies ------------------------------------------------ */
typedef struct {
    long nb;        /* blocks */
    long *idx;      /* nb * LANES frequency indices (padded blocks repeat the last) */
    long *bn;       /* N of each block (grouping 0), max N of the block (grouping 1) */
} plan;

static int cmp_desc_n(const void *a, const void *b, void *ns)
{
    const long *N = ns;
    long ia = *(const long *)a, ib = *(const long *)b;
    if (N[ia] != N[ib])
        return N[ia] > N[ib] ? -1 : 1;
    return ia < ib ? -1 : ia > ib;
}

/* frequency order: decreasing N, then increasing index (the order of _Plan) */
static long *order_by_n(long n, const long *Ns)
{
    long *o = malloc(n * sizeof *o);
    for (long j = 0; j < n; j++)
        o[j] = j;
    qsort_r(o, n, sizeof *o, cmp_desc_n, (void *)Ns);
    return o;
}

static plan make_plan(long n, const long *Ns, int grouping)
{
    plan pl;
    long *o = order_by_n(n, Ns);
    pl.idx = malloc((n + 1) * LANES * sizeof(long));
    pl.bn = malloc((n + 1) * sizeof(long));
    pl.nb = 0;
    long a = 0;
    while (a < n) {
        long e = a;
        if (grouping == 0)            /* equal N, at most LANES */
            while (e < n && e - a < LANES && Ns[o[e]] == Ns[o[a]])
                e++;
        else
            while (e < n && e - a < LANES)
                e++;
        long *blk = pl.idx + pl.nb * LANES;
        for (long l = 0; l < LANES; l++)
            blk[l] = o[a + l < e ? a + l : e - 1];
        pl.bn[pl.nb] = Ns[o[a]];      /* the first is the largest */
        pl.nb++;
        a = e;
    }
    free(o);
    return pl;
}

/* ---- engine 0: tabulated forcing, as gearmodel.model.ensemble ----------------------------- */
typedef struct {
    long N;
    double *mesh;   /* 2N x 3: eta, mu, sin theta at theta = pi q / N */
    double *e1;     /* 2 N z1 x 2: sin, cos (theta / z1) */
    double *e2;
} tables;

static void make_tables(tables *tb, long N, long z1, long z2, const double *p)
{
    tb->N = N;
    tb->mesh = malloc(2 * N * 3 * sizeof(double));
    tb->e1 = malloc(2 * N * z1 * 2 * sizeof(double));
    tb->e2 = malloc(2 * N * z2 * 2 * sizeof(double));
    for (long q = 0; q < 2 * N; q++) {
        double th = PI * (double)q / (double)N;
        tb->mesh[3 * q] = mesh_stiffness(th, p);
        tb->mesh[3 * q + 1] = friction_coefficient(0.0, th, p);
        tb->mesh[3 * q + 2] = sin(th);
    }
    for (long r = 0; r < 2 * N * z1; r++) {
        double a = PI * (double)r / (double)(N * z1);
        tb->e1[2 * r] = sin(a);
        tb->e1[2 * r + 1] = cos(a);
    }
    for (long r = 0; r < 2 * N * z2; r++) {
        double a = PI * (double)r / (double)(N * z2);
        tb->e2[2 * r] = sin(a);
        tb->e2[2 * r + 1] = cos(a);
    }
}

/* rows of the per-lane constant buffer A */
#define A1S 0
#define A1C 1
#define A2R 2
#define AER 3
#define HR 4

static inline double dz(double u)
{
    double c = u < 1.0 ? u : 1.0;
    c = c > -1.0 ? c : -1.0;
    return u - c;
}

/* dX/dt of all lanes at the forcing values (eta, mu, sth, s1, c1, s2, c2); the
 * expressions and their order are those of gearmodel.model.ensemble._rhs */
static inline __attribute__((always_inline)) void
rhs_lanes(const double *restrict X, double *restrict K, const double *restrict A, double eta,
          double mu, double sth, double s1, double c1, double s2, double c2,
          const consts *restrict c)
{
    const double g_h3 = c->gh3, sm = c->sm;
    const double gpy = c->gpy, gpx = c->gpx, ggy = c->ggy, ggx = c->ggx;
    const double gh1 = c->gh1, gh2 = c->gh2;
    const double epy = c->epy, epx = c->epx, egy = c->egy, egx = c->egx;
    const double fpy = c->fpy, fpx = c->fpx, fgy = c->fgy, fgx = c->fgx, f0 = c->f0,
                 df = c->df;
#pragma omp simd
    for (int l = 0; l < NL; l++) { /* VEC rhs, tabulated forcing */
        double x1 = X[l], x2 = X[L8 + l], x3 = X[2 * L8 + l], x4 = X[3 * L8 + l];
        double x5 = X[4 * L8 + l], x6 = X[5 * L8 + l], x7 = X[6 * L8 + l];
        double x8 = X[7 * L8 + l], x9 = X[8 * L8 + l], x10 = X[9 * L8 + l];
        double fh = eta * dz(x9);
        double ff = mu * (fh + 2.0 * g_h3 * x10);
        double d2 = (-2.0 * gpy * x2 - epy * dz(x1) - 2.0 * gh1 * x10 + sm * fh - fpy
                     - A[A1S * L8 + l] * s1);
        double d4 = -2.0 * gpx * x4 - epx * dz(x3) + ff - fpx - A[A1C * L8 + l] * c1;
        double d6 = (-2.0 * ggy * x6 - egy * dz(x5) + 2.0 * gh2 * x10 + fh + fgy
                     + A[A2R * L8 + l] * s2);
        double d8 = -2.0 * ggx * x8 - egx * dz(x7) - ff + fgx + A[A2R * L8 + l] * c2;
        K[l] = x2;
        K[L8 + l] = d2;
        K[2 * L8 + l] = x4;
        K[3 * L8 + l] = d4;
        K[4 * L8 + l] = x6;
        K[5 * L8 + l] = d6;
        K[6 * L8 + l] = x8;
        K[7 * L8 + l] = d8;
        K[8 * L8 + l] = x10;
        K[9 * L8 + l] = (d2 - d6 - 2.0 * g_h3 * x10 - fh + f0 + A[AER * L8 + l] * sth + df
                         + ff);
    }
}

static inline long wrap(long q, long n) { return q >= n ? q - n : q; }

typedef struct {
    double k1[10 * L8] ALIGN, k2[10 * L8] ALIGN, k3[10 * L8] ALIGN, k4[10 * L8] ALIGN;
    double xt[10 * L8] ALIGN, scr[2 * L8] ALIGN;
} work;

/* trial state xt = X + (f h) k (the stage updates of _step) */
static inline __attribute__((always_inline)) void
stage(double *restrict xt, const double *restrict X, const double *restrict A, double f,
      const double *restrict k)
{
    for (int j = 0; j < 10; j++) {
#pragma omp simd
        for (int l = 0; l < NL; l++) /* VEC stage update */
            xt[j * L8 + l] = X[j * L8 + l] + (f * A[HR * L8 + l]) * k[j * L8 + l];
    }
}

/* X += (h / 6) (k1 + 2 k2 + 2 k3 + k4), in this order */
static inline __attribute__((always_inline)) void
final_update(double *restrict X, const double *restrict A, const work *restrict w)
{
    for (int j = 0; j < 10; j++) {
#pragma omp simd
        for (int l = 0; l < NL; l++) { /* VEC final update */
            int m = j * L8 + l;
            double h = A[HR * L8 + l];
            X[m] = X[m] + (h / 6.0) * (w->k1[m] + 2.0 * w->k2[m] + 2.0 * w->k3[m] + w->k4[m]);
        }
    }
}

static inline __attribute__((always_inline)) void
step_tab(double *restrict X, long i, const double *restrict A, const tables *tb, long z1,
         long z2, const consts *c, work *restrict w)
{
    long N = tb->N;
    long q0 = (2 * i) % (2 * N), r0 = (2 * i) % (2 * N * z1), s0 = (2 * i) % (2 * N * z2);
    long qa = wrap(q0 + 1, 2 * N), ra = wrap(r0 + 1, 2 * N * z1), sa = wrap(s0 + 1, 2 * N * z2);
    long qb = wrap(q0 + 2, 2 * N), rb = wrap(r0 + 2, 2 * N * z1), sb = wrap(s0 + 2, 2 * N * z2);
    const double *m = tb->mesh, *e1 = tb->e1, *e2 = tb->e2;
    rhs_lanes(X, w->k1, A, m[3 * q0], m[3 * q0 + 1], m[3 * q0 + 2], e1[2 * r0],
              e1[2 * r0 + 1], e2[2 * s0], e2[2 * s0 + 1], c);
    stage(w->xt, X, A, 0.5, w->k1);
    rhs_lanes(w->xt, w->k2, A, m[3 * qa], m[3 * qa + 1], m[3 * qa + 2], e1[2 * ra],
              e1[2 * ra + 1], e2[2 * sa], e2[2 * sa + 1], c);
    stage(w->xt, X, A, 0.5, w->k2);
    rhs_lanes(w->xt, w->k3, A, m[3 * qa], m[3 * qa + 1], m[3 * qa + 2], e1[2 * ra],
              e1[2 * ra + 1], e2[2 * sa], e2[2 * sa + 1], c);
    stage(w->xt, X, A, 1.0, w->k3);
    rhs_lanes(w->xt, w->k4, A, m[3 * qb], m[3 * qb + 1], m[3 * qb + 2], e1[2 * rb],
              e1[2 * rb + 1], e2[2 * sb], e2[2 * sb + 1], c);
    final_update(X, A, w);
}

/* _check: vectorised screen (largest |x| and sum 0*x per lane), exact codes only for
 * lanes that fail it */
static inline __attribute__((always_inline)) void
check_lanes(const double *restrict X, int *restrict st, double bound, double *restrict scr)
{
#pragma omp simd
    for (int l = 0; l < L8; l++) {
        scr[l] = 0.0;
        scr[L8 + l] = 0.0;
    }
    for (int j = 0; j < 10; j++) {
#pragma omp simd
        for (int l = 0; l < NL; l++) { /* VEC divergence screen */
            double a = fabs(X[j * L8 + l]);
            scr[l] = a > scr[l] ? a : scr[l];
            scr[L8 + l] += 0.0 * X[j * L8 + l];
        }
    }
    for (int l = 0; l < L8; l++) {
        if ((scr[L8 + l] == 0.0 && scr[l] <= bound) || st[l] != OK)
            continue;
        for (int j = 0; j < 10; j++) {
            double v = X[j * L8 + l];
            if (!isfinite(v)) {
                st[l] = NONFINITE;
                break;
            }
            if (fabs(v) > bound) {
                st[l] = OUT_OF_BOUND;
                break;
            }
        }
    }
}

typedef struct {
    long n, n_transient, n_points, z1, z2;
    const double *W2, *H, *omega, *x0, *p;
    const long *Ns;
    double bound;
    int literal;
    consts c;
    double *out;    /* n x n_points x 10 */
    int *status;
} problem;

static void block_setup(const problem *pr, const long *blk, double *A, double *X)
{
    const double *p = pr->p;
    for (int l = 0; l < L8; l++) {
        long j = blk[l];
        double w2 = pr->W2[j];
        A[HR * L8 + l] = pr->H[j];
        double a1c = p[RHO_P] * w2 / (p[Z1] * p[Z1]);
        A[A1C * L8 + l] = a1c;
        A[A1S * L8 + l] = pr->literal ? p[RHO_P] * w2 / p[Z1] : a1c;
        A[A2R * L8 + l] = p[RHO_G] * w2 / (p[Z2] * p[Z2]);
        A[AER * L8 + l] = p[E_V] * w2;
        for (int k = 0; k < 10; k++)
            X[k * L8 + l] = pr->x0[k];
    }
}

static void store_lane(const problem *pr, const double *X, const long *blk, int l, long k,
                       const int *st)
{
    long j = blk[l];
    if (l > 0 && blk[l - 1] == j)
        return;
    for (int q = 0; q < 10; q++)
        pr->out[(j * pr->n_points + k) * 10 + q] = st[l] == OK ? X[q * L8 + l] : NAN;
}

static void write_status(const problem *pr, const long *blk, const int *st)
{
    for (int l = 0; l < L8; l++)
        if (l == 0 || blk[l - 1] != blk[l])
            pr->status[blk[l]] = st[l];
}

static void sweep_tab(const problem *pr, const plan *pl, tables *tabs, const long *tab_of)
{
    double X[10 * L8] ALIGN, A[5 * L8] ALIGN;
    int st[L8];
    work w;
    for (long b = 0; b < pl->nb; b++) {
        const long *blk = pl->idx + b * LANES;
        const tables *tb = &tabs[tab_of[b]];
        long N = tb->N;
        block_setup(pr, blk, A, X);
        for (int l = 0; l < L8; l++)
            st[l] = OK;
        long total = (pr->n_transient + pr->n_points - 1) * N;
        long k = 0;
        if (pr->n_transient == 0) {
            for (int l = 0; l < L8; l++)
                store_lane(pr, X, blk, l, 0, st);
            k = 1;
        }
        for (long i = 0; i < total; i++) {
            step_tab(X, i, A, tb, pr->z1, pr->z2, &pr->c, &w);
            check_lanes(X, st, pr->bound, w.scr);
            if ((i + 1) % N == 0 && (i + 1) / N >= pr->n_transient) {
                for (int l = 0; l < L8; l++)
                    store_lane(pr, X, blk, l, k, st);
                k++;
            }
        }
        write_status(pr, blk, st);
    }
}

/* ---- engine 1: per-step forcing (the direct path's gear_rhs), lanes vectorised ------ */
/* dX/dt of all lanes at times T[l] (theta = w t + phi with phi = 0, as mesh_phase):
 * gear_rhs with friction "none" */
static inline __attribute__((always_inline)) void
rhs_direct(const double *restrict X, double *restrict K, const double *restrict A,
           const double *restrict W, const double *restrict T, const double *restrict p,
           const consts *restrict c)
{
    const double g_h3 = c->gh3, sm = c->sm;
    const double gpy = c->gpy, gpx = c->gpx, ggy = c->ggy, ggx = c->ggx;
    const double gh1 = c->gh1, gh2 = c->gh2;
    const double epy = c->epy, epx = c->epx, egy = c->egy, egx = c->egx;
    const double fpy = c->fpy, fpx = c->fpx, fgy = c->fgy, fgx = c->fgx, f0 = c->f0,
                 df = c->df;
    const double eta_h = p[ETA_H], epk = (p[EPS] + p[D_EPS]) + p[K_W];
    const double z1 = p[Z1], z2 = p[Z2], phi = p[PHI];
#pragma omp simd
    for (int l = 0; l < L8; l++) { /* VEC rhs, per-step forcing (sin/cos) */
        double theta = W[l] * T[l] + phi;
        double eta = eta_h * (1.0 - epk * cos(theta));
        double a1 = theta / z1, a2 = theta / z2;
        double x1 = X[l], x2 = X[L8 + l], x3 = X[2 * L8 + l], x4 = X[3 * L8 + l];
        double x5 = X[4 * L8 + l], x6 = X[5 * L8 + l], x7 = X[6 * L8 + l];
        double x8 = X[7 * L8 + l], x9 = X[8 * L8 + l], x10 = X[9 * L8 + l];
        double fh = eta * dz(x9);
        double ff = 0.0 * (fh + 2.0 * g_h3 * x10);     /* mu = 0 (friction none) */
        double d2 = (-2.0 * gpy * x2 - epy * dz(x1) - 2.0 * gh1 * x10 + sm * fh - fpy
                     - A[A1S * L8 + l] * sin(a1));
        double d4 = -2.0 * gpx * x4 - epx * dz(x3) + ff - fpx - A[A1C * L8 + l] * cos(a1);
        double d6 = (-2.0 * ggy * x6 - egy * dz(x5) + 2.0 * gh2 * x10 + fh + fgy
                     + A[A2R * L8 + l] * sin(a2));
        double d8 = -2.0 * ggx * x8 - egx * dz(x7) - ff + fgx + A[A2R * L8 + l] * cos(a2);
        K[l] = x2;
        K[L8 + l] = d2;
        K[2 * L8 + l] = x4;
        K[3 * L8 + l] = d4;
        K[4 * L8 + l] = x6;
        K[5 * L8 + l] = d6;
        K[6 * L8 + l] = x8;
        K[7 * L8 + l] = d8;
        K[8 * L8 + l] = x10;
        K[9 * L8 + l] = (d2 - d6 - 2.0 * g_h3 * x10 - fh + f0
                         + A[AER * L8 + l] * sin(theta) + df + ff);
    }
}

static inline __attribute__((always_inline)) void
step_direct(double *restrict X, long i, const double *restrict A, const double *restrict W,
            const double *restrict p, const consts *c, work *restrict w)
{
    double T0[L8] ALIGN, T1[L8] ALIGN, T2[L8] ALIGN;
#pragma omp simd
    for (int l = 0; l < L8; l++) {        /* _rk4_step: t = t0 + i h, t + h/2, t + h */
        double h = A[HR * L8 + l];
        double t = 0.0 + (double)i * h;
        T0[l] = t;
        T1[l] = t + 0.5 * h;
        T2[l] = t + h;
    }
    rhs_direct(X, w->k1, A, W, T0, p, c);
    stage(w->xt, X, A, 0.5, w->k1);
    rhs_direct(w->xt, w->k2, A, W, T1, p, c);
    stage(w->xt, X, A, 0.5, w->k2);
    rhs_direct(w->xt, w->k3, A, W, T1, p, c);
    stage(w->xt, X, A, 1.0, w->k3);
    rhs_direct(w->xt, w->k4, A, W, T2, p, c);
    final_update(X, A, w);
}

static void sweep_direct(const problem *pr, const plan *pl)
{
    double X[10 * L8] ALIGN, A[5 * L8] ALIGN, W[L8] ALIGN;
    int st[L8], st_end[L8];
    long left[L8], total[L8], kk[L8], Nl[L8];
    work w;
    for (long b = 0; b < pl->nb; b++) {
        const long *blk = pl->idx + b * LANES;
        block_setup(pr, blk, A, X);
        long tmax = 0;
        for (int l = 0; l < L8; l++) {
            st[l] = st_end[l] = OK;
            W[l] = pr->omega[blk[l]] + pr->p[D_OMEGA];
            Nl[l] = pr->Ns[blk[l]];
            total[l] = (pr->n_transient + pr->n_points - 1) * Nl[l];
            left[l] = Nl[l];          /* steps to the next period end */
            kk[l] = 0;
            if (total[l] > tmax)
                tmax = total[l];
            if (pr->n_transient == 0) {
                store_lane(pr, X, blk, l, 0, st);
                kk[l] = 1;
            }
        }
        for (long i = 0; i < tmax; i++) {
            step_direct(X, i, A, W, pr->p, &pr->c, &w);
            check_lanes(X, st, pr->bound, w.scr);
            for (int l = 0; l < L8; l++) {
                if (i < total[l])     /* a lane past its last sample only idles */
                    st_end[l] = st[l];
                if (--left[l] != 0)
                    continue;
                left[l] = Nl[l];
                if (i < total[l] && (i + 1) / Nl[l] >= pr->n_transient) {
                    store_lane(pr, X, blk, l, kk[l], st);
                    kk[l]++;
                }
            }
        }
        write_status(pr, blk, st_end);
    }
}

/* ---- driver ------------------------------------------------------------------------ */
static double read_double(void)
{
    double v;
    if (scanf("%lf", &v) != 1) {
        fprintf(stderr, "gear_ensemble: bad or missing input number\n");
        exit(2);
    }
    return v;
}

static double now(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int mode_layout(void)
{
#define L(name) printf("%s %d\n", #name, name)
    L(OMEGA); L(Z1); L(Z2); L(G_PX); L(G_PY); L(G_GX); L(G_GY); L(G_H1); L(G_H2); L(G_H3);
    L(E_PX); L(E_PY); L(E_GX); L(E_GY); L(ETA_H); L(EPS); L(K_W); L(KW_MODE); L(E_V);
    L(F_PX); L(F_PY); L(F_GX); L(F_GY); L(F_0); L(RHO_P); L(RHO_G); L(ECC_MODE);
    L(MESH_SIGN); L(FRICTION); L(MU0); L(KAPPA); L(SIGMA_C); L(R_P); L(ALPHA_A);
    L(ALPHA_C); L(ALPHA_D); L(T_PASS); L(NOISE0); L(D_PX); L(D_PY); L(D_GX); L(D_GY);
    L(D_CH1); L(D_CH2); L(D_CH3); L(D_EPS); L(D_F); L(D_OMEGA); L(PHI); L(NP);
#undef L
    return 0;
}

static int mode_section(void)
{
    int engine = (int)read_double();
    int grouping = (int)read_double();
    long n = (long)read_double();
    double *omega = malloc(n * sizeof *omega);
    for (long j = 0; j < n; j++)
        omega[j] = read_double();
    problem pr;
    pr.n = n;
    pr.n_transient = (long)read_double();
    pr.n_points = (long)read_double();
    double h_max = read_double();
    pr.bound = read_double();
    long repeats = (long)read_double();
    int print = (int)read_double();
    double p[NP], x0[10];
    for (int j = 0; j < NP; j++)
        p[j] = read_double();
    for (int j = 0; j < 10; j++)
        x0[j] = read_double();
    if (engine == 1 && (p[FRICTION] != 0.0 || p[KW_MODE] != 0.0)) {
        fprintf(stderr, "gear_ensemble: engine 1 needs friction 'none', kw_mode 'amplitude'\n");
        return 2;
    }
#ifdef GEAR_MVEC
    if (engine == 0) {
        fprintf(stderr, "gear_ensemble: the libmvec build runs engine 1 only\n");
        return 2;
    }
#endif
    if (engine == 0 && grouping != 0) {
        fprintf(stderr, "gear_ensemble: engine 0 needs grouping 0 (blocks of equal N)\n");
        return 2;
    }
    /* _Plan: T = 2 pi / w, N = ceil(T / h_max - 1e-12), H = T / N, W2 = w w */
    long *Ns = malloc(n * sizeof *Ns);
    double *H = malloc(n * sizeof *H), *W2 = malloc(n * sizeof *W2);
    for (long j = 0; j < n; j++) {
        double T = 2.0 * PI / omega[j];
        Ns[j] = (long)ceil(T / h_max - 1e-12);
        H[j] = T / (double)Ns[j];
        W2[j] = omega[j] * omega[j];
    }
    plan pl = make_plan(n, Ns, grouping);
    long real = 0, computed = 0;
    for (long j = 0; j < n; j++)
        real += (pr.n_transient + pr.n_points - 1) * Ns[j];
    for (long b = 0; b < pl.nb; b++)
        computed += LANES * (pr.n_transient + pr.n_points - 1) * pl.bn[b];
    printf("plan %ld %ld %ld\n", pl.nb, computed, real);

    pr.z1 = lround(p[Z1]);
    pr.z2 = lround(p[Z2]);
    pr.W2 = W2;
    pr.H = H;
    pr.omega = omega;
    pr.Ns = Ns;
    pr.x0 = x0;
    pr.p = p;
    pr.literal = p[ECC_MODE] != 0.0;
    pr.c = make_consts(p);
    pr.out = malloc(n * pr.n_points * 10 * sizeof(double));
    pr.status = malloc(n * sizeof(int));
    for (long r = 0; r < (repeats > 0 ? repeats : 1); r++) {
        double c0 = now(CLOCK_PROCESS_CPUTIME_ID), w0 = now(CLOCK_MONOTONIC);
        if (engine == 0) {
            /* tables once per distinct N (inside the timing, as in gearmodel.model.ensemble) */
            tables *tabs = malloc(pl.nb * sizeof *tabs);
            long *tab_of = malloc(pl.nb * sizeof *tab_of), nt = 0;
            for (long b = 0; b < pl.nb; b++) {
                if (nt == 0 || tabs[nt - 1].N != pl.bn[b])
                    make_tables(&tabs[nt++], pl.bn[b], pr.z1, pr.z2, p);
                tab_of[b] = nt - 1;
            }
            sweep_tab(&pr, &pl, tabs, tab_of);
            for (long t = 0; t < nt; t++) {
                free(tabs[t].mesh);
                free(tabs[t].e1);
                free(tabs[t].e2);
            }
            free(tabs);
            free(tab_of);
        } else {
            sweep_direct(&pr, &pl);
        }
        double c1 = now(CLOCK_PROCESS_CPUTIME_ID), w1 = now(CLOCK_MONOTONIC);
        if (repeats > 0)
            printf("time %.1f %.1f\n", c1 - c0, w1 - w0);
    }
    if (print) {
        for (long j = 0; j < n; j++) {
            for (long k = 0; k < pr.n_points; k++) {
                printf("pt %ld %ld", j, k);
                for (int q = 0; q < 10; q++)
                    printf(" %.17g", pr.out[(j * pr.n_points + k) * 10 + q]);
                printf("\n");
            }
            printf("status %ld %d\n", j, pr.status[j]);
        }
    } else {
        double s = 0.0;
        int bad = 0;
        for (long j = 0; j < n * pr.n_points * 10; j++)
            s += pr.out[j];
        for (long j = 0; j < n; j++)
            bad += pr.status[j] != OK;
        printf("checksum %.17g %d\n", s, bad);
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: gear_ensemble layout|section  (numbers on stdin)\n");
        return 2;
    }
    if (!strcmp(argv[1], "layout"))
        return mode_layout();
    if (!strcmp(argv[1], "section"))
        return mode_section();
    fprintf(stderr, "gear_ensemble: unknown mode %s\n", argv[1]);
    return 2;
}
