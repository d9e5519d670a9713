/* excitation.h — encounter frequency and sectional wave exciting forces.
 *
 * Thesis §3.4.2 (3.55)-(3.56), §3.6.2 (3.175)-(3.179), §5.2-5.3
 * (5.10)-(5.12), (5.16); Salvesen, Tuck & Faltinsen (1970) §5.  The
 * incident wave is that of wave.h: elevation (up) η = η0 cos(ω_e t -
 * K0 (x1 cos μ - x2 sin μ)), a crest at G at t = 0; μ = 0 following,
 * 90° beam (waves from starboard), 180° head seas; x1 from G (steady frame).
 *
 * Sectional forces are per unit wave amplitude and per unit ρ, complex
 * amplitudes of e^{iω_e t}, in the section's modes p = 0 sway, 1 heave,
 * 2 roll about (yG, zG) (z down from calm water), including the wave phase
 * e^{-iK0 x1 cos μ} of the section:
 *   f_p = g e^{-iK0 x1 cos μ} ∫ e^{K0(i y sin μ - z)} ñ_p dl              (3.176)
 *   h_p = -ω0 e^{-iK0 x1 cos μ} ∫ (i n3 + n2 sin μ) e^{K0(i y sin μ - z)} Φ_p dl
 * with the thesis's contour normal n2 dl = dz, n3 dl = -dy (contour from
 * port round the keel to starboard), ñ_4 = (y - yG) n3 - (z - zG) n2, and
 * Φ_p the 2D radiation potential per unit displacement amplitude (body
 * condition ∂Φ_p/∂n = iω ñ_p).  See strip.c for why h_p's sign differs
 * from the OCR text of (3.179)/(5.16).
 *
 * Encounter frequency (3.56): ω_e = ω0 - K0 U cos μ.  ω_e < 0 happens in
 * following seas when the ship overtakes the waves (U cos μ > g/ω0); the
 * engine keeps the sign (see strip.h and freqdomain.h for how it is used)
 * and refuses |ω_e| below a threshold (freqdomain.h).  Given ω_e instead
 * of ω0, tds_exc_omega0 solves (3.56) for ω0; in following seas two (or
 * no) positive roots exist: the smaller one, ω0 < g/(2U cos μ), is taken
 * (the branch that joins ω0 = ω_e at U = 0) and "no root" is an error.
 */
#ifndef TDSTRIP_EXCITATION_H
#define TDSTRIP_EXCITATION_H

#include <complex.h>
#include <stddef.h>

#include "tds.h"
#include "wave.h"

/* Diffraction formulation (strip.h, freqdomain.h). */
enum {
  TDS_EXC_STF = 1,   /* STF/Haskind: 2D potentials at ω_e, speed terms U/(iω_e) */
  TDS_EXC_SODING = 2 /* PDStrip (Söding): the sectional diffraction force of the 2D
                        problem at the wave frequency ω0 (exact at zero speed),
                        scaled by ω_e/ω0 (time derivative iω_e of the relative
                        flow instead of iω0); the speed terms U/(iω_e) on the
                        scaled force are then U/(iω0) on the unscaled one, as in
                        PDStrip's code (Söding & Bertram) */
};

/* ω_e from ω0 (3.56). */
double tds_exc_omega_e(double omega0, double U, double mu, double g);
/* ω0 from ω_e (inverse of (3.56), smaller root in following seas).
 * TDS_EINVAL if no positive ω0 gives this ω_e. */
int tds_exc_omega0(double omega_e, double U, double mu, double g, double *omega0,
                   tds_error *err);

/* Froude–Krylov f_p on a polygonal contour (n points (y, z), z down, ends
 * on the waterline, either direction), integrated exactly segment by
 * segment (the integrand is the exponential of a linear function on each
 * segment).  x1 is the section's steady-frame position (from G). */
void tds_exc_fk_contour(const tds_wave *w, double x1, const tds_pt *p, size_t n, double yG,
                        double zG, double complex f[3]);

/* A contour described at quadrature nodes of the mapped variable θ (r = 1,
 * θ from -π/2 at port to π/2 at starboard): points, d/dθ and weights, and
 * optionally the 2D potentials phi[3*k + p] at the nodes. */
typedef struct {
  size_t n;
  const double *y, *z, *dy, *dz; /* m and m/rad */
  const double *wt;              /* quadrature weights in θ */
  const double complex *phi;     /* 3*n or NULL */
  unsigned modes;                /* diffraction: the modes p to form, bits 1 sway, 2 heave,
                                  * 4 roll (0: all); the others are returned as 0 and
                                  * their phi entries not read */
} tds_exc_nodes;

/* Froude–Krylov in the mapped variable (5.10)-(5.12). */
void tds_exc_fk_mapped(const tds_wave *w, double x1, const tds_exc_nodes *c, double yG,
                       double zG, double complex f[3]);

/* Sectional diffraction h_p (Haskind form above) from the potentials at the
 * nodes; omega0 is the ω0 factor of ∂Φ0/∂n (the wave's own frequency).
 * For TDS_EXC_SODING the caller passes potentials solved at ω0. */
void tds_exc_diffraction(const tds_wave *w, double x1, const tds_exc_nodes *c,
                         double complex h[3]);

#endif
