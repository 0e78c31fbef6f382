/* gear_rk4.c - a C transcription of gearmodel.model.gear.gear_rhs and of the RK4 loop
 * gearmodel.dynamics._rk4._advance, used by bench/run.py as the speed reference.
 *
 * Build:  gcc -O3 -march=native -o gear_rk4 gear_rk4.c -lm   (bench/run.py does this)
 *         add -DGEAR_INLINE to force gear_rhs inline into the RK4 step (by default gcc
 *         keeps it out of line: it is large and called from four stages)
 *
 * Modes (all numbers are read whitespace-separated from stdin, printed with %.17g):
 *
 *   gear_rk4 layout
 *       prints "NAME index" for every slot of the parameter vector p used below, so the
 *       benchmark can check them against gearmodel/model/layout.py.
 *
 *   gear_rk4 rhs            stdin: m, then m times { p[NP] t x[10] }
 *       prints dx/dt (10 numbers) for every evaluation, one line each.
 *
 *   gear_rk4 run            stdin: n_check n_time repeats t0 h bound p[NP] x0[10]
 *       1. advances x0 by n_check steps and prints "check <status> x[0..9]";
 *       2. then `repeats` times: advances a fresh copy of x0 by n_time steps, timing it,
 *          and prints "time <process-cpu ns/step> <wall ns/step> <status>";
 *       3. prints "final x[0..9]" of the last timed run (keeps the work observable).
 *
 * The loop mirrors _advance exactly: before step i the (empty) noise block is "loaded",
 * the step starts at t = t0 + i*h (never accumulated), the four stages use the same
 * work-array layout, and the state is checked (non-finite -> 1, |x_j| > bound -> 2)
 * after every step.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "gear_layout.h"   /* the layout of p (gearmodel/model/layout.py) */

#define N 10
#define OK 0
#define NONFINITE 1
#define OUT_OF_BOUND 2

static const double TWO_PI = 2.0 * 3.14159265358979323846;
static const double PI = 3.14159265358979323846;

/* f(u) = u - clip(u, -1, 1), with numba's min/max: max(a, v) = v > a ? v : a */
static inline double dead_zone(double u)
{
    double m = u > -1.0 ? u : -1.0;   /* max(-1.0, u) */
    m = m < 1.0 ? m : 1.0;            /* min(1.0, m)  */
    return u - m;
}

/* mu(t): 0 (none), Coulomb (eq. 6) or smoothed Coulomb (eq. 7) */
static inline double friction_coefficient(double t, double theta, const double *p)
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
    /* as gearmodel: phases within 1e-9 of a cycle's end snap to the start (right limit) */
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

/* eta(t), 'amplitude' (kw_mode 0) or 'phase' (kw_mode 1) */
static inline double mesh_stiffness(double theta, const double *p)
{
    double eps = p[EPS] + p[D_EPS];
    if (p[KW_MODE] == 0.0)
        return p[ETA_H] * (1.0 - (eps + p[K_W]) * cos(theta));
    return p[ETA_H] * (1.0 - eps * cos(theta + p[K_W]));
}

#ifdef GEAR_INLINE
#define RHS_INLINE static inline __attribute__((always_inline))
#else
#define RHS_INLINE static inline
#endif

/* gear_rhs: eqs. (10)-(19), readings from p */
RHS_INLINE void gear_rhs(double t, const double *restrict x, const double *restrict p,
                     double *restrict out)
{
    double w = p[OMEGA] + p[D_OMEGA];
    double theta = w * t + p[PHI];
    double w2 = w * w;
    double eta = mesh_stiffness(theta, p);
    double mu = friction_coefficient(t, theta, p);
    double z1 = p[Z1];
    double z2 = p[Z2];
    double g_h3 = p[G_H3] + p[D_CH3];
    double fh = eta * dead_zone(x[8]);
    double ff = mu * (fh + 2.0 * g_h3 * x[9]);
    double sm = p[MESH_SIGN] == 0.0 ? -1.0 : 1.0;
    double ecc_p = p[RHO_P] * w2 / (z1 * z1);
    double ecc_py = p[ECC_MODE] == 0.0 ? ecc_p : p[RHO_P] * w2 / z1;
    double ecc_g = p[RHO_G] * w2 / (z2 * z2);
    double a1 = theta / z1;
    double s1 = sin(a1), c1 = cos(a1), s2, c2;
    if (z2 == z1) {             /* as gear_rhs: equal tooth numbers share the angle */
        s2 = s1;
        c2 = c1;
    } else {
        double a2 = theta / z2;
        s2 = sin(a2);
        c2 = cos(a2);
    }
    double d2 = (-2.0 * (p[G_PY] + p[D_PY]) * x[1] - p[E_PY] * dead_zone(x[0])
                 - 2.0 * (p[G_H1] + p[D_CH1]) * x[9] + sm * fh - p[F_PY]
                 - ecc_py * s1);
    double d4 = (-2.0 * (p[G_PX] + p[D_PX]) * x[3] - p[E_PX] * dead_zone(x[2]) + ff
                 - p[F_PX] - ecc_p * c1);
    double d6 = (-2.0 * (p[G_GY] + p[D_GY]) * x[5] - p[E_GY] * dead_zone(x[4])
                 + 2.0 * (p[G_H2] + p[D_CH2]) * x[9] + fh + p[F_GY]
                 + ecc_g * s2);
    double d8 = (-2.0 * (p[G_GX] + p[D_GX]) * x[7] - p[E_GX] * dead_zone(x[6]) - ff
                 + p[F_GX] + ecc_g * c2);
    double d10 = (d2 - d6 - 2.0 * g_h3 * x[9] - fh + p[F_0] + p[E_V] * w2 * sin(theta)
                  + p[D_F] + ff);
    out[0] = x[1];
    out[1] = d2;
    out[2] = x[3];
    out[3] = d4;
    out[4] = x[5];
    out[5] = d6;
    out[6] = x[7];
    out[7] = d8;
    out[8] = x[9];
    out[9] = d10;
}

/* _rk4_step: w is a (5, N) work array, rows 0-3 the stages, row 4 the trial state */
static inline void rk4_step(double t, double h, double *restrict x, const double *restrict p,
                            double (*restrict w)[N])
{
    double *k1 = w[0], *k2 = w[1], *k3 = w[2], *k4 = w[3], *xt = w[4];
    gear_rhs(t, x, p, k1);
    double hh = 0.5 * h;
    for (int j = 0; j < N; j++)
        xt[j] = x[j] + hh * k1[j];
    gear_rhs(t + hh, xt, p, k2);
    for (int j = 0; j < N; j++)
        xt[j] = x[j] + hh * k2[j];
    gear_rhs(t + hh, xt, p, k3);
    for (int j = 0; j < N; j++)
        xt[j] = x[j] + h * k3[j];
    gear_rhs(t + h, xt, p, k4);
    double h6 = h / 6.0;
    for (int j = 0; j < N; j++)
        x[j] = x[j] + h6 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
}

static inline int check(const double *x, double bound)
{
    for (int j = 0; j < N; j++) {
        double v = x[j];
        if (!isfinite(v))
            return NONFINITE;
        if (fabs(v) > bound)
            return OUT_OF_BOUND;
    }
    return OK;
}

/* the (empty) noise block of the benchmark: zero rows, so p is left as it is */
static inline void load_noise(double *p, const double *noise, long rows, long width,
                              long row, int noise_offset)
{
    if (rows > 0)
        for (long j = 0; j < width; j++)
            p[noise_offset + j] = noise[row * width + j];
}

/* _advance: noinline so the timed loop is one function, as in numba */
__attribute__((noinline)) static int advance(double *restrict x, double *restrict p,
                                             double t0, double h, long i_start, long i_end,
                                             const double *noise, long noise_rows,
                                             long noise_width, int noise_offset,
                                             double bound, double (*restrict w)[N])
{
    for (long i = i_start; i < i_end; i++) {
        load_noise(p, noise, noise_rows, noise_width, i - i_start, noise_offset);
        rk4_step(t0 + (double)i * h, h, x, p, w);
        int st = check(x, bound);
        if (st != OK)
            return st;
    }
    return OK;
}

static double read_double(void)
{
    double v;
    if (scanf("%lf", &v) != 1) {
        fprintf(stderr, "gear_rk4: bad or missing input number\n");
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

static void print_vec(const char *tag, const double *x, int n)
{
    printf("%s", tag);
    for (int j = 0; j < n; j++)
        printf(" %.17g", x[j]);
    printf("\n");
}

static int mode_layout(void)
{
#define L(name) printf("%s %d\n", #name, name)
    L(OMEGA); L(Z1); L(Z2); L(G_PX); L(G_PY); L(G_GX); L(G_GY); L(G_H1); L(G_H2); L(G_H3);
    L(E_PX); L(E_PY); L(E_GX); L(E_GY); L(ETA_H); L(EPS); L(K_W); L(KW_MODE); L(E_V);
    L(F_PX); L(F_PY); L(F_GX); L(F_GY); L(F_0); L(RHO_P); L(RHO_G); L(ECC_MODE);
    L(MESH_SIGN); L(FRICTION); L(MU0); L(KAPPA); L(SIGMA_C); L(R_P); L(ALPHA_A);
    L(ALPHA_C); L(ALPHA_D); L(T_PASS); L(NOISE0); L(D_PX); L(D_PY); L(D_GX); L(D_GY);
    L(D_CH1); L(D_CH2); L(D_CH3); L(D_EPS); L(D_F); L(D_OMEGA); L(PHI); L(N_NOISE); L(NP);
#undef L
    return 0;
}

static int mode_rhs(void)
{
    long m = (long)read_double();
    double p[NP], x[N], out[N];
    for (long k = 0; k < m; k++) {
        for (int j = 0; j < NP; j++)
            p[j] = read_double();
        double t = read_double();
        for (int j = 0; j < N; j++)
            x[j] = read_double();
        gear_rhs(t, x, p, out);
        print_vec("rhs", out, N);
    }
    return 0;
}

static int mode_run(void)
{
    long n_check = (long)read_double();
    long n_time = (long)read_double();
    long repeats = (long)read_double();
    double t0 = read_double();
    double h = read_double();
    double bound = read_double();
    double p[NP], x0[N], x[N];
    double w[5][N];
    for (int j = 0; j < NP; j++)
        p[j] = read_double();
    for (int j = 0; j < N; j++)
        x0[j] = read_double();
    double noise[1] = {0.0};                  /* np.zeros((0, 1)) */

    if (n_check > 0) {
        memcpy(x, x0, sizeof x);
        int st = advance(x, p, t0, h, 0, n_check, noise, 0, 1, NOISE0, bound, w);
        printf("check %d", st);
        print_vec("", x, N);
    }
    for (long r = 0; r < repeats; r++) {
        memcpy(x, x0, sizeof x);
        double c0 = now(CLOCK_PROCESS_CPUTIME_ID), w0 = now(CLOCK_MONOTONIC);
        int st = advance(x, p, t0, h, 0, n_time, noise, 0, 1, NOISE0, bound, w);
        double c1 = now(CLOCK_PROCESS_CPUTIME_ID), w1 = now(CLOCK_MONOTONIC);
        printf("time %.6f %.6f %d\n", (c1 - c0) / (double)n_time, (w1 - w0) / (double)n_time,
               st);
    }
    if (repeats > 0)
        print_vec("final", x, N);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: gear_rk4 layout|rhs|run  (numbers on stdin)\n");
        return 2;
    }
    if (!strcmp(argv[1], "layout"))
        return mode_layout();
    if (!strcmp(argv[1], "rhs"))
        return mode_rhs();
    if (!strcmp(argv[1], "run"))
        return mode_run();
    fprintf(stderr, "gear_rk4: unknown mode %s\n", argv[1]);
    return 2;
}
