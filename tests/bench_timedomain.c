/* bench_timedomain.c — cost of a body-exact time step (printed, not asserted).
 *
 * Series 60 (21 sections), Fn 0.2, head seas, ω0 = 4 rad/s, η0 = L/100,
 * Δt = T_e/100: µs per step and per section, real-time factor for the
 * model and for a 100 m ship (Froude scaling: time x √(100/3.048)), and the
 * cost of each room at one attitude (wetted hull, mapping warm, 2D solve,
 * hydrostatics); the exact-restoring step also with its sections on 2
 * threads (option threads).  Wall clock: the figures move with the load of
 * the machine (callgrind instruction counts are the repeatable measure).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "hull.h"
#include "hydrostatics.h"
#include "mapping.h"
#include "radiation2d.h"
#include "timedomain.h"
#include "wetted.h"
#include "excitation.h"
#include "sechydro.h"

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* CPU time of this process: the rooms run on one thread, and on a shared
 * machine this moves less than the wall clock. */
static double cpu(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* The rooms along a run's own attitudes: see main. */
static int rooms(tds_hull *h, tds_td_opts o, double w0, double we, double U, double g,
                 const char *label)
{
  tds_error e;
  /* The rooms along the default run's own attitudes (exact restoring,
   * lagged, 300 steps recorded): the wetted sections, the hydrostatics,
   * each section's mapping warm-started from its previous step (as
   * tds_td: tolerance 1e-3 rad, no validation, lean diagnostics, the start
   * extrapolated from the last two steps), its 2D solve at ω_e (all
   * three modes, and heave alone as a heave-pitch run asks), and its
   * Froude–Krylov integral; CPU time of this process, best of 3. */
  const int nrec = 300;
  double(*X)[6] = malloc((size_t)nrec * sizeof *X);
  {
    tds_td_opts od = o;
    od.restoring = TDS_TD_EXACT, od.coupling = TDS_TD_LAGGED, od.free_surface = TDS_TD_CALM;
    od.threads = 1, od.update_every = 1;
    tds_td *td;
    if (!X || tds_td_new(h, &od, NULL, NULL, &td, &e)) {
      printf("bench_timedomain: %s\n", X ? e.msg : "out of memory");
      return 1;
    }
    for (int i = 0; i < nrec; i++) {
      tds_td_step(td, NULL, &e);
      for (int j = 0; j < 6; j++)
        X[i][j] = tds_td_state(td)->x[j];
    }
    tds_td_free(td);
  }
  tds_wetted_ws *ww; /* as the time domain's: end rings as end sections */
  if (tds_sechydro_wetted_ws(h, &ww, &e)) {
    printf("bench_timedomain: %s\n", e.msg);
    return 1;
  }
  tds_hydro_ws *hw = tds_hydro_ws_new(h);
  tds_hydro hs;
  const tds_section *hydro, *secs;
  const tds_wetted_info *winfo;
  double t_wet = INFINITY, t_hyd = INFINITY;
  for (int rep = 0; rep < 3; rep++) {
    double t0 = cpu();
    for (int i = 0; i < nrec; i++)
      tds_wetted_sections(ww, X[i], NULL, 0, NULL, &hydro, NULL, &e);
    double t1 = cpu();
    for (int i = 0; i < nrec; i++)
      tds_hydro_compute_ws(hw, X[i], &hs);
    double t2 = cpu();
    t_wet = fmin(t_wet, (t1 - t0) / nrec * 1e6), t_hyd = fmin(t_hyd, (t2 - t1) / nrec * 1e6);
  }
  tds_map_opts mo;
  tds_map_opts_default(&mo);
  mo.validate = 0;
  mo.tol = 1e-3;
  mo.lean = 1;
  mo.extrapolate = 1;
  tds_map_ws *mw = tds_map_ws_new(512, mo.n);
  tds_rad2d_ws *rw = tds_rad2d_ws_new(0, 0);
  tds_rad2d_ws_sweep(rw, 0);
  tds_rad2d_params rp, rh;
  tds_rad2d_params_default(&rp);
  rp.no_resid = 1; /* as the time domain solves (sechydro.c) */
  rh = rp;
  rh.modes = TDS_RAD2D_HEAVE;
  size_t ns = tds_hull_nsections(h);
  tds_mapping *maps = calloc(ns, sizeof *maps);
  tds_map_warm **st = calloc(ns, sizeof *st);
  int *ok = calloc(ns, sizeof *ok);
  for (size_t i = 0; i < ns; i++)
    st[i] = tds_map_warm_new(512);
  size_t nwet = 0;
  long its = 0;
  double t_map = 0, t_rad = 0, t_radh = 0, t_fk = 0;
  tds_rad2d_result rr;
  tds_wave wv;
  tds_wave_init(&wv, 1.0, w0, o.heading, U, g, &e);
  double complex fk[3];
  for (int r = 0; r < nrec; r++) {
    tds_wetted_sections(ww, X[r], NULL, 0, &secs, &hydro, &winfo, &e);
    double ta = cpu();
    for (size_t i = 0; i < ns; i++) {
      int was = ok[i];
      ok[i] = hydro[i].n >= 3 && !(hydro[i].flags & TDS_SEC_DRY) &&
              tds_map_multi_warm(hydro[i].p, hydro[i].n, &mo, was ? &maps[i] : NULL, st[i], mw,
                                 &maps[i], &e) == TDS_OK;
      if (r > 0 && ok[i])
        nwet++, its += maps[i].iterations;
    }
    double tb = cpu();
    for (size_t i = 0; i < ns; i++)
      if (ok[i])
        tds_rad2d_solve(rw, &maps[i], we, &rp, &rr, &e);
    double tc = cpu();
    for (size_t i = 0; i < ns; i++)
      if (ok[i])
        tds_rad2d_solve(rw, &maps[i], we, &rh, &rr, &e);
    double td = cpu();
    for (size_t i = 0; i < ns; i++)
      if (ok[i])
        tds_exc_fk_contour(&wv, winfo[i].x1, secs[i].p, secs[i].n, 0, 0, fk);
    double te = cpu();
    if (r > 0) /* step 0: cold starts */
      t_map += tb - ta, t_rad += tc - tb, t_radh += td - tc, t_fk += te - td;
  }
  double q = 1e6 / (double)nwet;
  t_map *= q, t_rad *= q, t_radh *= q, t_fk *= q;
  double roll = 0;
  for (int i = 0; i < nrec; i++)
    roll = fmax(roll, fabs(X[i][3]) / TDS_DEG);
  printf("rooms along the %s run (%d steps, roll up to %.1f deg): wetted sections %.1f us (all %zu), hydrostatics %.1f us; "
         "per section: warm mapping %.1f us (%.2f iterations), 2D solve %.1f us all modes, "
         "%.1f us heave alone, Froude-Krylov %.1f us\n",
         label, nrec, roll, t_wet, ns, t_hyd, t_map, (double)its / (double)nwet, t_rad, t_radh, t_fk);
  printf("%s run, per section, warm mapping + 2D solve: %.1f us all modes, %.1f us heave alone "
         "(goal 40 us)\n",
         label, t_map + t_rad, t_map + t_radh);
  free(X);
  for (size_t i = 0; i < ns; i++)
    tds_map_warm_free(st[i]);
  free(st);
  free(maps), free(ok);
  tds_hydro_ws_free(hw);
  tds_map_ws_free(mw);
  tds_rad2d_ws_free(rw);
  tds_wetted_ws_free(ww);
  return 0;
}

int main(void)
{
  tds_hull *h;
  tds_error e;
  if (tds_hull_load("hulls/series60.hull", NULL, &h, &e)) {
    printf("bench_timedomain: %s\n", e.msg);
    return 1;
  }
  const double L = 3.048, g = 9.81, U = 0.2 * sqrt(g * L), w0 = 4.0;
  tds_td_opts o;
  tds_td_opts_default(&o);
  o.amplitude = L / 100, o.omega = w0, o.heading = TDS_PI, o.speed = U;
  o.modes = (1u << 2) | (1u << 4);
  double we = w0 + w0 * w0 / g * U, Te = 2 * TDS_PI / we;
  o.dt = Te / 100, o.ramp = 2 * Te;
  const char *names[7] = {"linear restoring, lagged", "exact restoring, lagged",
                          "linear restoring, iterated", "exact, incident surface",
                          "exact restoring, lagged, 2 threads",
                          "exact restoring, lagged, hydrodynamics every 2nd step",
                          "exact restoring, lagged, 2 threads, hydrodynamics every 2nd step"};
  double us1 = 0;
  for (int k = 0; k < 7; k++) {
    o.restoring = (k == 1 || k >= 3) ? TDS_TD_EXACT : TDS_TD_LINEAR;
    o.coupling = k == 2 ? TDS_TD_ITERATED : TDS_TD_LAGGED;
    o.free_surface = k == 3 ? TDS_TD_INCIDENT : TDS_TD_CALM;
    o.threads = (k == 4 || k == 6) ? 2 : 1;
    o.update_every = k >= 5 ? 2 : 1;
    tds_td *td;
    if (tds_td_new(h, &o, NULL, NULL, &td, &e)) {
      printf("bench_timedomain: %s\n", e.msg);
      return 1;
    }
    int n = 300;
    for (int i = 0; i < 20; i++) /* past the cold starts */
      tds_td_step(td, NULL, &e);
    double t0 = now(), c0 = cpu();
    for (int i = 0; i < n; i++)
      if (tds_td_step(td, NULL, &e)) {
        printf("bench_timedomain: %s\n", e.msg);
        return 1;
      }
    double wall = (now() - t0) / n * 1e6, cpuus = (cpu() - c0) / n * 1e6;
    /* One thread: the CPU time of the step is the cost on one core (on a
     * shared machine the wall clock adds the time the process waited for
     * its core).  Two threads: the wall clock (their CPU times add up). */
    int threaded = o.threads > 1;
    double us = threaded ? wall : cpuus;
    size_t wet = tds_td_coefficients(td)->wet;
    printf("time step (%s): %.0f us per step (%s; %s %.0f), %.1f us per wet section (%zu), "
           "real-time factor %.2f (model), %.1f (100 m ship)",
           names[k], us, threaded ? "wall" : "CPU", threaded ? "CPU" : "wall",
           threaded ? cpuus : wall, us / (double)wet, wet, o.dt / (us * 1e-6),
           o.dt * sqrt(100 / L) / (us * 1e-6));
    if (k == 1)
      us1 = wall;
    if (k >= 4)
      printf(", wall-clock speed-up %.2f over the default", us1 / wall);
    printf("%s\n", k < 2 ? (us > 1000 ? " (goal 1000 us: missed)" : " (goal 1000 us: met)") : "");
    tds_td_free(td);
  }
  if (rooms(h, o, w0, we, U, g, "head-sea") != 0)
    return 1;
  /* the same in oblique seas (135 degrees, sway, heave, roll, pitch, yaw):
   * the sections heel, so every 2D problem is asymmetric (one 40 x 25
   * least-squares problem instead of two half-size parity blocks) */
  o.heading = 0.75 * TDS_PI, o.modes = 0x3e;
  if (rooms(h, o, w0, w0 - w0 * w0 / g * U * cos(o.heading), U, g, "oblique-sea") != 0)
    return 1;
  tds_hull_free(h);
  return 0;
}
