/* wave.h — the incident regular wave: its parameters and its surface.
 *
 * Thesis §3.4.2, (3.55)-(3.56).  The incident potential in the steady frame
 * o(x1, x2, x3) (moving with the mean speed U, origin at the mean position of
 * G, x3 DOWN, calm water at x3 = h_G) is
 *
 *   φ0 = Re[ (i g η0/ω0) exp(-K0 (x3 - h_G + i x1 cos μ - i x2 sin μ)) e^{i ω_e t} ],
 *   K0 = ω0²/g,   ω_e = ω0 - K0 U cos μ                                (3.56)
 *
 * The linearised dynamic condition in the steady frame, from (3.15) with
 * p = 0 on x3 = h_G, puts the surface at x3 - h_G = (1/g)(∂φ/∂t - U ∂φ/∂x1).
 * With (3.55), ∂/∂t - U ∂/∂x1 brings the factor i(ω_e + K0 U cos μ) = i ω0,
 * so x3 - h_G = -η0 Re[e^{i(ω_e t - K0 (x1 cos μ - x2 sin μ))}].  The
 * elevation ABOVE the calm water (positive up, opposite to x3) is therefore
 *
 *   η(x1, x2, t) = η0 cos(ω_e t - K0 (x1 cos μ - x2 sin μ)),
 *
 * a crest at G's mean position at t = 0.  In the earth frame (x̄1 = x1 + U t)
 * the phase is ω0 t - K0 (x̄1 cos μ - x̄2 sin μ): the wave travels towards
 * (cos μ, -sin μ), so μ = 0 is following seas (waves running forward with
 * the ship), μ = 180° head seas, μ = 90° beam seas arriving from starboard
 * and running to port.  In a section's coordinates (y = x2, z = x3 - h_G
 * down from calm water) the surface is z = -η(x1, y, t).
 *
 * x1 is the STEADY-frame coordinate measured from the mean position of G
 * (not from midship): a point "x m forward of midship" at rest has
 * x1 = x - lcg.
 */
#ifndef TDSTRIP_WAVE_H
#define TDSTRIP_WAVE_H

#include "tds.h"

typedef struct {
  double amplitude; /* η0, m (>= 0) */
  double omega;     /* ω0, wave frequency, rad/s (> 0) */
  double heading;   /* μ, rad: 0 following, π head seas */
  double speed;     /* U, mean forward speed, m/s */
  double g;         /* gravity used for K0, m/s^2 */
  double k;         /* K0 = ω0²/g, rad/m */
  double omega_e;   /* ω_e = ω0 - K0 U cos μ (3.56), rad/s; may be <= 0 */
} tds_wave;

/* Fill w; rejects non-finite values, amplitude < 0, omega <= 0, g <= 0. */
int tds_wave_init(tds_wave *w, double amplitude, double omega, double heading, double speed,
                  double g, tds_error *err);
/* η(x1, x2, t): elevation above calm water, m, positive UP. */
double tds_wave_elevation(const tds_wave *w, double x1, double x2, double t);

/* The range [*cmin, *cmax] of cos over the phases [a, b] (a <= b) as
 * evaluated there, for bounds on the surface: its ends' values ca = cos a,
 * cb = cos b, or 1 (-1) where the interval widened by wid (the rounding of
 * the phases and of these tests) holds a crest (trough); [-1, 1] from 6 rad
 * (2 pi with room). */
void tds_wave_cos_range(double a, double b, double ca, double cb, double wid, double *cmin,
                        double *cmax);

#endif
