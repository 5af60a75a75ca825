/* The sensitivity system: the shooting's backward integration with the derivatives of the flow
 * with respect to the unknowns and the parameters, for the implicit-function theorem on the
 * shooting residual (brachistochrone/solving/sensitivity.py).
 *
 * The NDIR = 7 + MODEL_NPAR columns of S are dy/d(p1, p2, p3, t_f) (as the shooting's), three
 * directions of the final state that the caller seeds (the final position's: the paper's a in
 * the first, a described system's q1, q2, q3 in all three) and dy/d(par), one column per
 * parameter of the model (13 columns for the paper's M, m0, k, v_r, R, g). The first seven obey
 * S' = (df/dy) S; a parameter is a constant of the flow, so its column obeys
 * S' = (df/dy) S + df/dpar: the generated rhs_tangent_par with the constant seeds P (the unit
 * vectors of the parameters in their columns, zero in the others). Each column is computed
 * apart from the others (the same operations whatever NDIR), and the steps are the shooting's
 * (the sensitivities take no part in the error control), so S is the derivative of the
 * discrete flow map of the very shot whose end the residual measures.
 */
#include <math.h>
#include <string.h>

#define FIRST_PARAMETER 7 /* columns 0-3: the unknowns z, 4-6: the final position's, 7-: par */
/* One column per parameter of the model (MODEL_NPAR, defined by model.h; a macro is expanded
 * where it is used, after the include): 13 columns for the paper's six (M, m0, k, v_r, R, g). */
#define NDIR (FIRST_PARAMETER + MODEL_NPAR)
#define MODEL_PARAMETER_TANGENT
#include "model.h"

#define NSTATE MODEL_NSTATE
#define NSENS NDIR
#define SYSTEM(name) sensitivity_##name

/* The seeds of the parameters: P[i][FIRST_PARAMETER + i] = 1, (MODEL_NPAR, NDIR) row-major,
 * set on first use (the same values for every call). */
static double P_SEEDS[MODEL_NPAR * NDIR];
static int p_seeds_set = 0;

static const double *p_seeds(void)
{
    if (!p_seeds_set) {
        for (int i = 0; i < MODEL_NPAR; i++) P_SEEDS[i * NDIR + FIRST_PARAMETER + i] = 1.0;
        p_seeds_set = 1;
    }
    return P_SEEDS;
}

static void system_rhs(double t, const double *y, const double *par, const double *S, double *f,
                       double *fS)
{
    (void)t;
    if (!S) {
        rhs(y, par, f);
        return;
    }
    rhs_tangent_par(y, par, S, p_seeds(), f, fS);
}

/* The shooting's guard: stop when |y[index]| crosses value, or y[index] changes sign. */
static int system_stop(const double *y_old, const double *y_new, int index, double value)
{
    const double g_old = fabs(y_old[index]) - value;
    const double g_new = fabs(y_new[index]) - value;
    return (g_old <= 0.0 && g_new >= 0.0) || (g_old >= 0.0 && g_new <= 0.0)
           || y_old[index] * y_new[index] < 0.0;
}

#include "dop853.c"
