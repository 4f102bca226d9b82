/*
 * envelope.h — the validity-envelope check the driver runs after each step.
 */
#ifndef F16D_ENVELOPE_H
#define F16D_ENVELOPE_H

#include "f16damage.h"

/* Checks the new state x_new (internal units) at time t_new by the sim's
 * policy: F16D_OK (possibly after a warning) or F16D_E_ENVELOPE with
 * *quantity the state key of the quantity that stopped it. */
f16d_status f16di_envelope_check(f16d_sim *sim, const double *x_new, double t_new,
                                 const char **quantity);

/* Bits (F16D_ENV_*) of the quantities of x (internal units) outside e. */
unsigned f16di_envelope_outside(const f16d_envelope *e, const double *x);

#endif
