/* The shooting system: the nine reduced ODEs of a generated model, with the four sensitivity
 * directions dy/dz of the unknowns z = (p1, p2, p3, t_f), integrated backward by dop853.c.
 *
 * "model.h" is the generated code of one derivation (C_MODEL of the generated module, written
 * next to this file by the build): rhs(y, par, dy) and its forward-mode tangent
 * rhs_tangent(y, par, S, dy, dS), dS = (df/dy) S, for MODEL_NSTATE = 9 states and NDIR columns.
 * The system is autonomous (q4 is the time).
 */
#include <math.h>
#include <string.h>

#define NDIR 4
#define MODEL_TANGENT
#include "model.h"

#define NSTATE MODEL_NSTATE
#define NSENS NDIR
#define SYSTEM(name) shooting_##name

static void system_rhs(double t, const double *y, const double *par, const double *S, double *f,
                       double *fS)
{
    (void)t;
    if (S) rhs_tangent(y, par, S, f, fS); else rhs(y, par, f);
}

/* The guard: stop when |y[index]| crosses value, or y[index] changes sign (|p3| -> 0). */
static int system_stop(const double *y_old, const double *y_new, int index, double value)
{
    const double g_old = fabs(y_old[index]) - value;
    const double g_new = fabs(y_new[index]) - value;
    return (g_old <= 0.0 && g_new >= 0.0) || (g_old >= 0.0 && g_new <= 0.0)
           || y_old[index] * y_new[index] < 0.0;
}

#include "dop853.c"
