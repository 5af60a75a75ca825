/* The rolling system: a described body rolled without slipping on the centrodes of an
 * extremal of a generated model, driven by gravity, its thrusts and its forces only.
 *
 * The mechanics are those of brachistochrone/realization/body_rolling.py (the 1-DOF equation
 * in the kinetic speed u, T = u^2 / 2), the curves those of realization/extremal_rolling.py
 * (eqs. 42-43); this is the same arithmetic, operation for operation, and
 * tests/test_native_rolling.py checks it against them. The state is X = (y, u, w):
 *   y  the extremal's reduced state at the contact, labelled by the extremal's own time
 *      sigma = q4 (so y(sigma) is integrated alongside and no interpolant of the extremal is
 *      needed), y_dot = f(y) sigma_dot;
 *   u  the kinetic speed, u = sqrt(G) sigma_dot, T = u^2 / 2;
 *   w  the work of the non-potential forces and of the explicit change of the body in time.
 * The centrodes' jets (b, b', b'', r, r', r'') are arithmetic on y, y' = f(y) and
 * y'' = (df/dy) f, the generated forward-mode tangent with one direction (NDIR = 1).
 * The body is not written here: its metric a(q, t), d_t a, the active and non-potential forces
 * and the potential are the generated body_terms of the description (C_BODY, included after
 * the model in model.h; brachistochrone.symbolic.rolling_code). par is the model's parameters
 * (MODEL_NPAR) followed by the body's (BODY_NPAR).
 */
#include <math.h>
#include <string.h>

#define NDIR 1
#define MODEL_TANGENT
#include "model.h"

#define NSTATE (MODEL_NSTATE + 2)
#define NSENS 0
#define SYSTEM(name) rolling_##name
#define U MODEL_NSTATE          /* index of the kinetic speed u */
#define WORK (MODEL_NSTATE + 1) /* index of the work w */
#define NJET 12                 /* b, b', b'', r, r', r'': six (x, y) pairs */

/* The indices of the generated body_terms' outputs (numeric.rolling_body.TERMS). */
enum { A11, AT11, AD11, A12, AT12, AD12, A13, AT13, AD13, A22, AT22, AD22, A23, AT23, AD23,
       A33, AT33, AD33, F1, N1, C1, F2, N2, C2, F3, N3, C3, PI, PI_T };

/* v^T M w for the symmetric 3x3 matrix M whose upper triangle starts at B[k0] with stride 3. */
static double form(const double *B, int k0, const double *v, const double *w)
{
    const double m11 = B[k0], m12 = B[k0 + 3], m13 = B[k0 + 6];
    const double m22 = B[k0 + 9], m23 = B[k0 + 12], m33 = B[k0 + 15];
    return v[0] * (m11 * w[0] + m12 * w[1] + m13 * w[2]) +
           v[1] * (m12 * w[0] + m22 * w[1] + m23 * w[2]) +
           v[2] * (m13 * w[0] + m23 * w[1] + m33 * w[2]);
}

static double cross(const double *a, const double *b) { return a[0] * b[1] - a[1] * b[0]; }

static double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1]; }

/* Rot(-q3) v, with c = cos q3, s = sin q3. */
static void body_frame(double c, double s, const double *v, double *out)
{
    out[0] = c * v[0] + s * v[1];
    out[1] = -s * v[0] + c * v[1];
}

/* y' = f(y) and the jets J = (b, b', b'', r, r', r'') of the centrodes at the extremal state y:
 * n = (-p2, p1) / p3 = P - C, b = (q1, q2) + n, r = Rot(-q3) n, and their sigma-derivatives. */
static void jets(const double *y, const double *par, double *y1, double *J)
{
    double y2[MODEL_NSTATE], again[MODEL_NSTATE];
    rhs(y, par, y1);
    rhs_tangent(y, par, y1, again, y2);
    const double q3 = y[2], p1 = y[4], p2 = y[5], p3 = y[6];
    const double d3 = y1[2], dp1 = y1[4], dp2 = y1[5], dp3 = y1[6];
    const double dd3 = y2[2], ddp1 = y2[4], ddp2 = y2[5], ddp3 = y2[6];
    const double n[2] = {-p2 / p3, p1 / p3};
    const double n1[2] = {(-dp2 - n[0] * dp3) / p3, (dp1 - n[1] * dp3) / p3};
    const double n2[2] = {(-ddp2 - 2 * n1[0] * dp3 - n[0] * ddp3) / p3,
                          (ddp1 - 2 * n1[1] * dp3 - n[1] * ddp3) / p3};
    J[0] = y[0] + n[0];
    J[1] = y[1] + n[1];
    J[2] = y1[0] + n1[0];
    J[3] = y1[1] + n1[1];
    J[4] = y2[0] + n2[0];
    J[5] = y2[1] + n2[1];
    const double c = cos(q3), s = sin(q3);
    const double v1[2] = {n1[0] + d3 * n[1], n1[1] - d3 * n[0]};
    const double v2[2] = {n2[0] + 2 * d3 * n1[1] + dd3 * n[1] - d3 * d3 * n[0],
                          n2[1] - 2 * d3 * n1[0] - dd3 * n[0] - d3 * d3 * n[1]};
    body_frame(c, s, n, J + 6);
    body_frame(c, s, v1, J + 8);
    body_frame(c, s, v2, J + 10);
}

static void system_rhs(double t, const double *X, const double *par, const double *S, double *f,
                       double *fS)
{
    (void)S;
    (void)fS;
    double y1[MODEL_NSTATE], J[NJET], B[BODY_NTERMS];
    jets(X, par, y1, J);
    const double *b = J, *b1 = J + 2, *b2 = J + 4, *r = J + 6, *r1 = J + 8, *r2 = J + 10;
    /* the pose from the curves; phi enters only through its cosine and sine and the body */
    const double phi = atan2(cross(r1, b1), dot(r1, b1));
    const double c = cos(phi), s = sin(phi);
    const double d[2] = {-(c * r[0] - s * r[1]), -(s * r[0] + c * r[1])}; /* C - b */
    const double q[3] = {b[0] + d[0], b[1] + d[1], phi};
    const double dphi = cross(b1, b2) / dot(b1, b1) - cross(r1, r2) / dot(r1, r1);
    /* Q' = phi' V: the pose's rate per unit of rotation */
    const double V[3] = {-d[1], d[0], 1.0};
    const double u = X[U];
    const double sign = (double)((dphi > 0.0) - (dphi < 0.0));
    /* the metric at q (the velocity does not enter it): K = V^T a V */
    const double zero[3] = {0.0, 0.0, 0.0};
    body_terms(t, q, zero, par + MODEL_NPAR, B);
    const double K = form(B, A11, V, V);
    const double root = sqrt(K);
    const double omega = sign * u / root;
    const double sigma_dot = u / (fabs(dphi) * root);
    const double p[3] = {omega * V[0], omega * V[1], omega};
    /* the forces at (q, p, t) */
    body_terms(t, q, p, par + MODEL_NPAR, B);
    const double VF = V[0] * B[F1] + V[1] * B[F2] + V[2] * B[F3];
    const double Vat = form(B, AT11, V, V);
    const double power = p[0] * B[N1] + p[1] * B[N2] + p[2] * B[N3];
    for (int i = 0; i < MODEL_NSTATE; i++) f[i] = y1[i] * sigma_dot;
    f[U] = sign * VF / root - 0.5 * u * Vat / K;
    f[WORK] = power - 0.5 * omega * omega * Vat + B[PI_T];
}

/* Stop after the step in which sigma = X[index] rises to value (arrived at the end of the
 * curves) or u falls to 0 (stalled): the terminal events of scipy's solve_ivp with directions
 * +1 and -1, located afterwards on the step's interpolant. */
static int system_stop(const double *X_old, const double *X_new, int index, double value)
{
    const int arrived = X_old[index] - value <= 0.0 && X_new[index] - value >= 0.0;
    const int stalled = X_old[U] >= 0.0 && X_new[U] <= 0.0;
    return arrived || stalled;
}

#include "dop853.c"

/* The jets (NJET, n) of the centrodes at n extremal states Y (MODEL_NSTATE, n), row-major. */
void rolling_jets(long n, const double *Y, const double *par, double *out)
{
    for (long j = 0; j < n; j++) {
        double y[MODEL_NSTATE], y1[MODEL_NSTATE], J[NJET];
        for (int i = 0; i < MODEL_NSTATE; i++) y[i] = Y[i * n + j];
        jets(y, par, y1, J);
        for (int i = 0; i < NJET; i++) out[i * n + j] = J[i];
    }
}

/* The rates X_dot (NSTATE, n) of the rolling system at n times t and states X (NSTATE, n). */
void rolling_rates(long n, const double *t, const double *X, const double *par, double *out)
{
    for (long j = 0; j < n; j++) {
        double x[NSTATE], f[NSTATE];
        for (int i = 0; i < NSTATE; i++) x[i] = X[i * n + j];
        system_rhs(t[j], x, par, NULL, f, NULL);
        for (int i = 0; i < NSTATE; i++) out[i * n + j] = f[i];
    }
}
