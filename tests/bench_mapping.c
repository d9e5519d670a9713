/* bench_mapping.c — µs per section for the conformal mapping (n = 14).
 *
 * Series 60 section 18 (hulls/series60.hull, clipped at the calm
 * waterline): a cold multi-parameter mapping, a warm-started one of the
 * same shape, and a warm-started sequence of shapes heeling slowly (as in
 * the time domain: each step starts from the previous step's mapping), with
 * and without input validation; the Lewis route for comparison.  Prints
 * figures, asserts nothing.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "hull.h"
#include "mapping.h"
#include "section.h"

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Whole section rotated by phi (starboard down) about (0, zg), clipped at
 * z = 0: the wetted run through the deepest point. */
static size_t wet(const tds_section *s, double phi, double zg, tds_pt *out)
{
  size_t n = s->n, deep = 0;
  tds_pt *q = malloc(n * sizeof *q);
  if (!q)
    return 0;
  for (size_t i = 0; i < n; i++) {
    double y = s->p[i].y, z = s->p[i].z - zg;
    q[i].y = y * cos(phi) - z * sin(phi);
    q[i].z = zg + y * sin(phi) + z * cos(phi);
    if (q[i].z > q[deep].z)
      deep = i;
  }
  size_t i0 = deep, i1 = deep, m = 0;
  while (i0 > 0 && q[i0 - 1].z > 0)
    i0--;
  while (i1 + 1 < n && q[i1 + 1].z > 0)
    i1++;
  if (i0 > 0) {
    tds_pt a = q[i0 - 1], b = q[i0];
    double t = a.z / (a.z - b.z);
    out[m++] = (tds_pt){a.y + t * (b.y - a.y), 0};
  }
  for (size_t i = i0; i <= i1; i++)
    out[m++] = q[i];
  if (i1 + 1 < n) {
    tds_pt a = q[i1], b = q[i1 + 1];
    double t = a.z / (a.z - b.z);
    out[m++] = (tds_pt){a.y + t * (b.y - a.y), 0};
  }
  free(q);
  return m;
}

int main(void)
{
  tds_hull *h = NULL;
  tds_error err;
  tds_hull_opts ho;
  tds_hull_opts_default(&ho);
  if (tds_hull_load("hulls/series60.hull", &ho, &h, &err) != TDS_OK) {
    printf("bench_mapping: %s\n", err.msg);
    return 1;
  }
  tds_section *s = tds_section_new(64);
  tds_hull_section(h, 17, s, &err); /* section 18 */
  enum { NSTEP = 64, MAXP = 256 };
  static tds_pt seq[NSTEP][MAXP];
  size_t nseq[NSTEP];
  for (int k = 0; k < NSTEP; k++) /* heel 0 .. 2 deg and back: time-domain-like steps */
    nseq[k] = wet(s, 2.0 * TDS_DEG * sin(0.1 * k), 0.028, seq[k]);
  tds_map_ws *w = tds_map_ws_new(MAXP, 32);
  tds_map_opts o;
  tds_map_opts_default(&o);
  tds_mapping m, m2;
  const tds_pt *p = seq[0];
  size_t n = nseq[0];
  tds_map_multi(p, n, &o, NULL, w, &m, &err);
  printf("bench_mapping: Series 60 section 18, %zu offsets, n = %zu, %zu fitting points, "
         "rms %.2e m, %d iterations cold\n",
         n, m.nc, m.npts, m.rms, m.iterations);
  /* Each figure is the fastest of BLOCKS blocks of R calls: the machine is
   * shared, and the minimum is the least disturbed estimate. */
  enum { BLOCKS = 7, R = 100 };
  for (int val = 1; val >= 0; val--) {
    o.validate = val;
    double cold = INFINITY, same = INFINITY, step = INFINITY;
    int its = 0, calls = 0;
    for (int b = 0; b < BLOCKS; b++) {
      double t0 = now();
      for (int r = 0; r < R; r++)
        tds_map_multi(p, n, &o, NULL, w, &m, &err);
      cold = fmin(cold, (now() - t0) / R * 1e6);
      t0 = now();
      for (int r = 0; r < R; r++) { /* from the previous call's own result */
        tds_map_multi(p, n, &o, &m, w, &m2, &err);
        m = m2;
      }
      same = fmin(same, (now() - t0) / R * 1e6);
      tds_mapping prev = m, cur;
      t0 = now();
      for (int r = 0; r < R; r++) {
        int k = 1 + r % (NSTEP - 1);
        tds_map_multi(seq[k], nseq[k], &o, &prev, w, &cur, &err);
        its += cur.iterations, calls++;
        prev = cur;
      }
      step = fmin(step, (now() - t0) / R * 1e6);
    }
    printf("  validate=%d: cold %7.1f us   warm (same shape) %6.1f us   warm (heel steps) %6.1f "
           "us, %.1f iterations\n",
           val, cold, same, step, (double)its / calls);
  }
  /* one workspace shared by two sections mapped alternately (as a time loop
   * over all sections does): each warm start comes from its own previous
   * mapping, but the workspace last held the other one, so the angles are
   * rebuilt from the coefficients */
  {
    tds_section *s10 = tds_section_new(64);
    tds_hull_section(h, 9, s10, &err);
    static tds_pt seq10[NSTEP][MAXP];
    size_t n10[NSTEP];
    for (int k = 0; k < NSTEP; k++)
      n10[k] = wet(s10, 2.0 * TDS_DEG * sin(0.1 * k), 0.028, seq10[k]);
    o.validate = 1;
    tds_mapping a, b;
    tds_map_multi(seq[0], nseq[0], &o, NULL, w, &a, &err);
    tds_map_multi(seq10[0], n10[0], &o, NULL, w, &b, &err);
    double best = INFINITY;
    int its = 0, calls = 0;
    for (int blk = 0; blk < BLOCKS; blk++) {
      double t0 = now();
      for (int r = 0; r < R / 2; r++) {
        int k = 1 + r % (NSTEP - 1);
        tds_map_multi(seq[k], nseq[k], &o, &a, w, &a, &err);
        tds_map_multi(seq10[k], n10[k], &o, &b, w, &b, &err);
        its += a.iterations + b.iterations, calls += 2;
      }
      best = fmin(best, (now() - t0) / (2 * (R / 2)) * 1e6);
    }
    printf("  one workspace (1 slot), sections 18 and 10 alternating (heel steps): %.1f us, "
           "%.1f iterations\n",
           best, (double)its / calls);
    tds_map_ws *w2 = tds_map_ws_new_slots(MAXP, 32, 2);
    tds_map_multi(seq[0], nseq[0], &o, NULL, w2, &a, &err);
    tds_map_multi(seq10[0], n10[0], &o, NULL, w2, &b, &err);
    best = INFINITY, its = 0, calls = 0;
    for (int blk = 0; blk < BLOCKS; blk++) {
      double t0 = now();
      for (int r = 0; r < R / 2; r++) {
        int k = 1 + r % (NSTEP - 1);
        tds_map_multi(seq[k], nseq[k], &o, &a, w2, &a, &err);
        tds_map_multi(seq10[k], n10[k], &o, &b, w2, &b, &err);
        its += a.iterations + b.iterations, calls += 2;
      }
      best = fmin(best, (now() - t0) / (2 * (R / 2)) * 1e6);
    }
    printf("  one workspace with 2 slots, the same:                        %.1f us, %.1f "
           "iterations\n",
           best, (double)its / calls);
    tds_map_ws_free(w2);
    tds_section_free(s10);
  }
  /* the time domain's settings (timedomain.c: tolerance 1e-3, lean rms,
   * no validation, the last two steps' angles extrapolated, a warm state
   * per section) on the same heel steps */
  {
    tds_map_opts ot = o;
    ot.validate = 0, ot.tol = 1e-3, ot.lean = 1, ot.extrapolate = 1;
    tds_map_warm *ws = tds_map_warm_new(MAXP);
    tds_mapping a;
    tds_map_multi_warm(seq[0], nseq[0], &ot, NULL, ws, w, &a, &err);
    double best = INFINITY;
    int its = 0, calls = 0;
    for (int blk = 0; blk < BLOCKS; blk++) {
      double t0 = now();
      for (int r = 0; r < R; r++) {
        int k = 1 + r % (NSTEP - 1);
        tds_map_multi_warm(seq[k], nseq[k], &ot, &a, ws, w, &a, &err);
        its += a.iterations, calls++;
      }
      best = fmin(best, (now() - t0) / R * 1e6);
    }
    printf("  the time domain's settings (tol 1e-3, lean, extrapolated), heel steps: %.1f us, "
           "%.1f iterations\n",
           best, (double)its / calls);
    tds_map_warm_free(ws);
  }
  double lw = INFINITY;
  for (int b = 0; b < BLOCKS; b++) {
    double t0 = now();
    for (int r = 0; r < R; r++)
      tds_map_lewis_pts(p, n, &m, &err);
    lw = fmin(lw, (now() - t0) / R * 1e6);
  }
  printf("  Lewis from the contour (with validation and rms): %.1f us\n", lw);
  tds_map_ws_free(w);
  tds_section_free(s);
  tds_hull_free(h);
  return 0;
}
