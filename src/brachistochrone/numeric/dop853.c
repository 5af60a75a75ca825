/* DOP853 integration with variational equations and dense output, in C, for any system.
 *
 * The explicit Runge-Kutta pair of Dormand and Prince of order 8(5,3) with the step-size control
 * of scipy.integrate.DOP853: same Butcher tableau (below, the digits of scipy's, checked equal
 * by tests/test_native.py), same initial step, same error norm, safety 0.9, factors 0.2 to 10,
 * so the step sequence and the end state agree with solve_ivp(method="DOP853") to round-off.
 * See brachistochrone/numeric/native.py for the Python side (build, cache, ctypes).
 *
 * This file is not compiled alone: a translation unit of one system (shooting.c, rolling.c,
 * sensitivity.c) includes it after defining
 *     NSTATE        the dimension of the state y,
 *     NSENS         the number of sensitivity directions (columns of S; 0 for none),
 *     SYSTEM(name)  the prefix of the exported names (integrate -> shooting_integrate, ...),
 *     static void system_rhs(double t, const double *y, const double *par, const double *S,
 *                            double *f, double *fS);
 *         f = y'(t, y) and, when S is given, fS = S' for an (NSTATE, NSENS) row-major S;
 *     static int system_stop(const double *y_old, const double *y_new, int index, double value);
 *         nonzero to stop after the step from y_old to y_new (the shooting's guard on |p3|,
 *         the rolling's arrival and stall), given the index and value passed to integrate.
 * Each unit thus has its own copy of the integrator around its own system, with the state
 * dimension known to the compiler.
 */
#include <math.h>
#include <string.h>

#if NSENS > 0
#define SENS_SIZE (NSTATE * NSENS)
#else
#define SENS_SIZE 1 /* no sensitivities: arrays of one element, never used */
#endif

/* The dimensions of the system, for the Python side. */
const int SYSTEM(nstate) = NSTATE;
const int SYSTEM(nsens) = NSENS;

/* The DOP853 tableau (scipy.integrate._ivp.dop853_coefficients). */
static const double A[12][12] = {
    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.05260015195876773, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.0197250569845379, 0.0591751709536137, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.02958758547680685, 0.0, 0.08876275643042054, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.2413651341592667, 0.0, -0.8845494793282861, 0.924834003261792, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.037037037037037035, 0.0, 0.0, 0.17082860872947386, 0.12546768756682242, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.037109375, 0.0, 0.0, 0.17025221101954405, 0.06021653898045596, -0.017578125, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.03709200011850479, 0.0, 0.0, 0.17038392571223998, 0.10726203044637328, -0.015319437748624402, 0.008273789163814023, 0.0, 0.0, 0.0, 0.0, 0.0},
    {0.6241109587160757, 0.0, 0.0, -3.3608926294469414, -0.868219346841726, 27.59209969944671, 20.154067550477894, -43.48988418106996, 0.0, 0.0, 0.0, 0.0},
    {0.47766253643826434, 0.0, 0.0, -2.4881146199716677, -0.590290826836843, 21.230051448181193, 15.279233632882423, -33.28821096898486, -0.020331201708508627, 0.0, 0.0, 0.0},
    {-0.9371424300859873, 0.0, 0.0, 5.186372428844064, 1.0914373489967295, -8.149787010746927, -18.52006565999696, 22.739487099350505, 2.4936055526796523, -3.0467644718982196, 0.0, 0.0},
    {2.273310147516538, 0.0, 0.0, -10.53449546673725, -2.0008720582248625, -17.9589318631188, 27.94888452941996, -2.8589982771350235, -8.87285693353063, 12.360567175794303, 0.6433927460157636, 0.0}};
static const double B[12] = {0.054293734116568765, 0.0, 0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003, -5.801203960010585, 0.3111643669578199, -0.1521609496625161, 0.20136540080403034, 0.04471061572777259};
static const double C[12] = {0.0, 0.05260015195876773, 0.0789002279381516, 0.1183503419072274, 0.2816496580927726, 0.3333333333333333, 0.25, 0.3076923076923077, 0.6512820512820513, 0.6, 0.8571428571428571, 1.0};
static const double C_EXTRA[3] = {0.1, 0.2, 0.7777777777777778};
static const double E3[13] = {-0.18980075407240762, 0.0, 0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003, -5.801203960010585, -0.4226823213237919, -0.1521609496625161, 0.20136540080403034, 0.02265179219836082, 0.0};
static const double E5[13] = {0.01312004499419488, 0.0, 0.0, 0.0, 0.0, -1.2251564463762044, -0.4957589496572502, 1.6643771824549864, -0.35032884874997366, 0.3341791187130175, 0.08192320648511571, -0.022355307863886294, 0.0};
static const double A_EXTRA[3][16] = {
    {0.056167502283047954, 0.0, 0.0, 0.0, 0.0, 0.0, 0.25350021021662483, -0.2462390374708025, -0.12419142326381637, 0.15329179827876568, 0.00820105229563469, 0.007567897660545699, -0.008298, 0.0, 0.0, 0.0},
    {0.03183464816350214, 0.0, 0.0, 0.0, 0.0, 0.028300909672366776, 0.053541988307438566, -0.05492374857139099, 0.0, 0.0, -0.00010834732869724932, 0.0003825710908356584, -0.00034046500868740456, 0.1413124436746325, 0.0, 0.0},
    {-0.42889630158379194, 0.0, 0.0, 0.0, 0.0, -4.697621415361164, 7.683421196062599, 4.06898981839711, 0.3567271874552811, 0.0, 0.0, 0.0, -0.0013990241651590145, 2.9475147891527724, -9.15095847217987, 0.0}};
static const double D[4][16] = {
    {-8.428938276109013, 0.0, 0.0, 0.0, 0.0, 0.5667149535193777, -3.0689499459498917, 2.38466765651207, 2.117034582445028, -0.871391583777973, 2.2404374302607883, 0.6315787787694688, -0.08899033645133331, 18.148505520854727, -9.194632392478356, -4.436036387594894},
    {10.427508642579134, 0.0, 0.0, 0.0, 0.0, 242.28349177525817, 165.20045171727028, -374.5467547226902, -22.113666853125306, 7.733432668472264, -30.674084731089398, -9.332130526430229, 15.697238121770845, -31.139403219565178, -9.35292435884448, 35.81684148639408},
    {19.985053242002433, 0.0, 0.0, 0.0, 0.0, -387.0373087493518, -189.17813819516758, 527.8081592054236, -11.57390253995963, 6.8812326946963, -1.0006050966910838, 0.7777137798053443, -2.778205752353508, -60.19669523126412, 84.32040550667716, 11.99229113618279},
    {-25.69393346270375, 0.0, 0.0, 0.0, 0.0, -154.18974869023643, -231.5293791760455, 357.6391179106141, 93.40532418362432, -37.45832313645163, 104.0996495089623, 29.8402934266605, -43.53345659001114, 96.32455395918828, -39.17726167561544, -149.72683625798564}};
#define NSTAGES 12
#define NEXTENDED 16
#define NPOWER 7
#define RECORD (2 + NSTATE + NPOWER * NSTATE)

static double rms(const double *x, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) s += x[i] * x[i];
    return sqrt(s) / sqrt((double)n);
}

/* f(t, y) and, when S is given, the sensitivities' rates; 0 if any value is not finite. */
static int evaluate(double t, const double *y, const double *par, const double *S, double *f,
                    double *fS)
{
    system_rhs(t, y, par, S, f, fS);
    for (int i = 0; i < NSTATE; i++) if (!isfinite(f[i])) return 0;
    if (S) for (int i = 0; i < NSTATE * NSENS; i++) if (!isfinite(fS[i])) return 0;
    return 1;
}

/* Integrate y' = f(t, y) (and the sensitivities if S_init) from t0 to t_end, or until
 * system_stop(y_old, y_new, stop_index, stop_value) says so after a step (status 1).
 * stats = (t reached, rhs evaluations, accepted steps, rejected steps).
 * If dense is given, each accepted step appends a record (t_old, t, y_old, F[NPOWER][NSTATE])
 * of scipy's Dop853DenseOutput, at most capacity records. */
int SYSTEM(integrate)(const double *par, double t0, double t_end, const double *y_init,
                      const double *S_init, double rtol, double atol, int stop_index,
                      double stop_value, long max_steps, double *y_out, double *S_out,
                      double *stats, double *dense, long capacity)
{
    static const double SAFETY = 0.9, MIN_FACTOR = 0.2, MAX_FACTOR = 10.0;
    const double exponent = -1.0 / 8.0;  /* -1 / (error estimator order 7 + 1) */
    const int sens = S_init != NULL;
    double y[NSTATE], f[NSTATE], y_new[NSTATE], ys[NSTATE], scale[NSTATE], tmp[NSTATE];
    double K[NEXTENDED][NSTATE];
    double S[SENS_SIZE], S_new[SENS_SIZE], Ss[SENS_SIZE];
    double KS[NSTAGES + 1][SENS_SIZE];
    long nfev = 0, nstep = 0, nreject = 0;
    int status = 0;
    double t = t0;

    memcpy(y, y_init, sizeof y);
    if (sens) memcpy(S, S_init, sizeof S);
    nfev++;
    if (!evaluate(t, y, par, sens ? S : NULL, K[0], KS[0])) { status = 2; goto done; }
    memcpy(f, K[0], sizeof f);

    const double direction = t_end > t0 ? 1.0 : -1.0;
    const double interval = fabs(t_end - t0);
    double h_abs = 0.0;
    if (interval > 0.0) {  /* scipy.integrate._ivp.common.select_initial_step */
        for (int i = 0; i < NSTATE; i++) scale[i] = atol + fabs(y[i]) * rtol;
        for (int i = 0; i < NSTATE; i++) tmp[i] = y[i] / scale[i];
        const double d0 = rms(tmp, NSTATE);
        for (int i = 0; i < NSTATE; i++) tmp[i] = f[i] / scale[i];
        const double d1 = rms(tmp, NSTATE);
        double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
        if (h0 > interval) h0 = interval;
        for (int i = 0; i < NSTATE; i++) ys[i] = y[i] + h0 * direction * f[i];
        nfev++;
        if (!evaluate(t0 + h0 * direction, ys, par, NULL, K[1], NULL)) { status = 2; goto done; }
        for (int i = 0; i < NSTATE; i++) tmp[i] = (K[1][i] - f[i]) / scale[i];
        const double d2 = rms(tmp, NSTATE) / h0;
        const double dmax = d1 > d2 ? d1 : d2;
        const double h1 = (d1 <= 1e-15 && d2 <= 1e-15) ? fmax(1e-6, h0 * 1e-3)
                                                        : pow(0.01 / dmax, 1.0 / 8.0);
        h_abs = fmin(fmin(100.0 * h0, h1), interval);
    }

    while (direction * (t - t_end) < 0.0) {
        const double min_step = 10.0 * fabs(nextafter(t, direction * INFINITY) - t);
        double h = 0.0, t_new = t;
        int rejected = 0;
        if (h_abs < min_step) h_abs = min_step;
        for (;;) {
            if (h_abs < min_step) { status = 3; goto done; }
            h = h_abs * direction;
            t_new = t + h;
            if (direction * (t_new - t_end) > 0.0) t_new = t_end;
            h = t_new - t;
            h_abs = fabs(h);

            memcpy(K[0], f, sizeof f);
            for (int s = 1; s < NSTAGES; s++) {
                for (int i = 0; i < NSTATE; i++) {
                    double dy = 0.0;
                    for (int j = 0; j < s; j++) dy += K[j][i] * A[s][j];
                    ys[i] = y[i] + dy * h;
                }
                if (sens) for (int i = 0; i < NSTATE * NSENS; i++) {
                    double dy = 0.0;
                    for (int j = 0; j < s; j++) dy += KS[j][i] * A[s][j];
                    Ss[i] = S[i] + dy * h;
                }
                nfev++;
                if (!evaluate(t + C[s] * h, ys, par, sens ? Ss : NULL, K[s], KS[s])) {
                    status = 2;
                    goto done;
                }
            }
            for (int i = 0; i < NSTATE; i++) {
                double dy = 0.0;
                for (int j = 0; j < NSTAGES; j++) dy += K[j][i] * B[j];
                y_new[i] = y[i] + h * dy;
            }
            if (sens) for (int i = 0; i < NSTATE * NSENS; i++) {
                double dy = 0.0;
                for (int j = 0; j < NSTAGES; j++) dy += KS[j][i] * B[j];
                S_new[i] = S[i] + h * dy;
            }
            nfev++;
            if (!evaluate(t + h, y_new, par, sens ? S_new : NULL, K[NSTAGES], KS[NSTAGES])) {
                status = 2;
                goto done;
            }

            double e5 = 0.0, e3 = 0.0;
            for (int i = 0; i < NSTATE; i++) {
                const double sc = atol + fmax(fabs(y[i]), fabs(y_new[i])) * rtol;
                double a5 = 0.0, a3 = 0.0;
                for (int j = 0; j <= NSTAGES; j++) {
                    a5 += K[j][i] * E5[j];
                    a3 += K[j][i] * E3[j];
                }
                a5 /= sc;
                a3 /= sc;
                e5 += a5 * a5;
                e3 += a3 * a3;
            }
            e5 = sqrt(e5); e5 *= e5;
            e3 = sqrt(e3); e3 *= e3;
            double error_norm = 0.0;
            if (e5 != 0.0 || e3 != 0.0)
                error_norm = fabs(h) * e5 / sqrt((e5 + 0.01 * e3) * NSTATE);

            if (error_norm < 1.0) {
                double factor = error_norm == 0.0
                    ? MAX_FACTOR : fmin(MAX_FACTOR, SAFETY * pow(error_norm, exponent));
                if (rejected && factor > 1.0) factor = 1.0;
                h_abs *= factor;
                break;
            }
            h_abs *= fmax(MIN_FACTOR, SAFETY * pow(error_norm, exponent));
            rejected = 1;
            nreject++;
        }
        nstep++;
        if (dense) {  /* three extra stages and the interpolation coefficients */
            if (nstep > capacity) { status = 5; goto done; }
            for (int s = NSTAGES + 1; s < NEXTENDED; s++) {
                const int e = s - NSTAGES - 1;
                for (int i = 0; i < NSTATE; i++) {
                    double dy = 0.0;
                    for (int j = 0; j < s; j++) dy += K[j][i] * A_EXTRA[e][j];
                    ys[i] = y[i] + dy * h;
                }
                nfev++;
                if (!evaluate(t + C_EXTRA[e] * h, ys, par, NULL, K[s], NULL)) {
                    status = 2;
                    goto done;
                }
            }
            double *rec = dense + (nstep - 1) * RECORD;
            double *F = rec + 2 + NSTATE;
            rec[0] = t;
            rec[1] = t_new;
            memcpy(rec + 2, y, sizeof y);
            for (int i = 0; i < NSTATE; i++) {
                const double delta = y_new[i] - y[i];
                F[i] = delta;
                F[NSTATE + i] = h * K[0][i] - delta;
                F[2 * NSTATE + i] = 2.0 * delta - h * (K[NSTAGES][i] + K[0][i]);
                for (int r = 0; r < 4; r++) {
                    double sum = 0.0;
                    for (int j = 0; j < NEXTENDED; j++) sum += K[j][i] * D[r][j];
                    F[(3 + r) * NSTATE + i] = h * sum;
                }
            }
        }
        const int stop = system_stop(y, y_new, stop_index, stop_value);
        t = t_new;
        memcpy(y, y_new, sizeof y);
        memcpy(f, K[NSTAGES], sizeof f);
        if (sens) memcpy(S, S_new, sizeof S);
        if (sens) memcpy(KS[0], KS[NSTAGES], sizeof KS[0]);
        if (stop) { status = 1; goto done; }
        if (nstep >= max_steps && direction * (t - t_end) < 0.0) { status = 4; goto done; }
    }
done:
    memcpy(y_out, y, sizeof y);
    if (sens) memcpy(S_out, S, sizeof S);
    stats[0] = t;
    stats[1] = (double)nfev;
    stats[2] = (double)nstep;
    stats[3] = (double)nreject;
    return status;
}

/* The dense output at n times t (any order) from nrec step records (RECORD doubles each, as
 * integrate writes them) sorted ascending in t_old, into out (NSTATE, n) row-major. Step j
 * holds the times from min(t_old, t) of record j (included; -inf for j = 0) to that of record
 * j + 1 (excluded; +inf for the last); on it, with x = (s - t_old) / (t - t_old), the state is
 * y_old + x (F0 + (1 - x) (F1 + x (F2 + ...))), evaluated in the order of numeric/dense.py. */
void SYSTEM(dense)(const double *records, long nrec, const double *t, long n, double *out)
{
    for (long k = 0; k < n; k++) {
        long lo = 0, hi = nrec - 1; /* the last record whose start is at or before t[k] */
        while (lo < hi) {
            const long mid = (lo + hi + 1) / 2;
            const double *r = records + mid * RECORD;
            if (fmin(r[0], r[1]) <= t[k]) lo = mid; else hi = mid - 1;
        }
        const double *rec = records + lo * RECORD;
        const double *y_old = rec + 2, *F = rec + 2 + NSTATE;
        const double x = (t[k] - rec[0]) / (rec[1] - rec[0]);
        const double one_minus_x = 1.0 - x;
        for (int i = 0; i < NSTATE; i++) {
            double value = 0.0;
            for (int p = NPOWER - 1; p >= 0; p--) {
                value += F[p * NSTATE + i];
                value *= (NPOWER - 1 - p) % 2 == 0 ? x : one_minus_x;
            }
            out[i * n + k] = value + y_old[i];
        }
    }
}
