/* wave.c — the incident regular wave (see wave.h for the convention). */
#include "wave.h"

#include <math.h>

int tds_wave_init(tds_wave *w, double amplitude, double omega, double heading, double speed,
                  double g, tds_error *err)
{
  if (!isfinite(amplitude) || !isfinite(omega) || !isfinite(heading) || !isfinite(speed) ||
      !isfinite(g))
    return tds_error_set(err, TDS_EINVAL, "wave: amplitude, omega, heading, speed and g must be finite");
  if (amplitude < 0)
    return tds_error_set(err, TDS_EINVAL, "wave: amplitude must be >= 0, got %g m", amplitude);
  if (!(omega > 0))
    return tds_error_set(err, TDS_EINVAL, "wave: omega must be > 0, got %g rad/s", omega);
  if (!(g > 0))
    return tds_error_set(err, TDS_EINVAL, "wave: g must be > 0, got %g m/s^2", g);
  w->amplitude = amplitude;
  w->omega = omega;
  w->heading = heading;
  w->speed = speed;
  w->g = g;
  w->k = omega * omega / g;
  w->omega_e = omega - w->k * speed * cos(heading); /* (3.56) */
  return TDS_OK;
}

double tds_wave_elevation(const tds_wave *w, double x1, double x2, double t)
{
  return w->amplitude * cos(w->omega_e * t - w->k * (x1 * cos(w->heading) - x2 * sin(w->heading)));
}

void tds_wave_cos_range(double a, double b, double ca, double cb, double wid, double *cmin,
                        double *cmax)
{
  *cmin = -1, *cmax = 1;
  if (!(b - a < 6.0))
    return;
  const double two_pi = 2 * TDS_PI, lo = a - wid, hi = b + wid;
  *cmax = ca > cb ? ca : cb, *cmin = ca < cb ? ca : cb;
  if (ceil(lo / two_pi) * two_pi <= hi) /* a crest of cos inside */
    *cmax = 1;
  if (ceil((lo - TDS_PI) / two_pi) * two_pi + TDS_PI <= hi) /* a trough */
    *cmin = -1;
}
