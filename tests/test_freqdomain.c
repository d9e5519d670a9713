/* test_freqdomain.c — strip theory on real hulls: Table 5.1, Timman–Newman,
 * long-wave limits, Haskind–Newman, Lewis vs multi-parameter, convergence. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "excitation.h"
#include "freqdomain.h"
#include "hull.h"
#include "mapping.h"
#include "radiation2d.h"
#include "strip.h"

#ifndef TDS_SRCDIR
#define TDS_SRCDIR "."
#endif

static tds_hull *load(const char *name, size_t nsec)
{
  tds_hull_opts o;
  tds_hull_opts_default(&o);
  o.sections = nsec;
  tds_hull *h = NULL;
  tds_error err;
  char path[512];
  snprintf(path, sizeof path, "%s/hulls/%s", TDS_SRCDIR, name);
  if (tds_hull_load(path, &o, &h, &err) != TDS_OK) {
    check_true("freq-load", 0, "load %s: %s", path, err.msg);
    return NULL;
  }
  return h;
}

static tds_freq_ws *ws(const tds_hull *h, int method, int transom, int diffraction)
{
  tds_freq_opts o;
  tds_freq_opts_default(&o);
  o.method = method;
  o.transom = transom;
  o.diffraction = diffraction;
  tds_freq_ws *w = NULL;
  tds_error err;
  if (tds_freq_ws_new(h, &o, &w, &err) != TDS_OK)
    check_true("freq-ws", 0, "workspace: %s", err.msg);
  return w;
}

/* Table 5.1 (tests/data/thesis_table5_1.csv): t, kN, m. */
static void test_table51(const tds_hull *h)
{
  static const struct {
    const char *name;
    int j, k;
    char kind; /* A, B, C, M */
    double val;
    double tol; /* relative, see below */
  } t51[] = {
      {"m", 2, 2, 'M', 1.6564e-01, 0.002},   {"I22", 4, 4, 'M', 8.5001e-02, 0.002},
      {"A33", 2, 2, 'A', 1.4308e-01, 0.10},  {"A55", 4, 4, 'A', 5.1314e-02, 0.15},
      {"B33", 2, 2, 'B', 2.4269e-01, 0.15},  {"B55", 4, 4, 'B', 1.8727e-01, 0.15},
      {"C33", 2, 2, 'C', 1.0413e+01, 0.02},  {"C55", 4, 4, 'C', 5.4837e+00, 0.03},
      {"A35", 2, 4, 'A', -3.9861e-03, 0.6},  {"A53", 4, 2, 'A', 3.8454e-03, 0.6},
      {"B35", 2, 4, 'B', 2.4093e-01, 0.15},  {"B53", 4, 2, 'B', -7.2330e-02, 0.25},
      {"C35", 2, 4, 'C', 6.4735e-01, 0.15},  {"C53", 4, 2, 'C', 6.4735e-01, 0.15},
  };
  tds_freq_ws *w = ws(h, TDS_MAP_MULTI, 1, TDS_EXC_STF);
  if (!w)
    return;
  tds_freq_result r;
  tds_error err;
  const double U = 0.2 * sqrt(9.81 * tds_hull_lpp(h));
  check_status("freq-t51-100", tds_freq_coefficients(w, 5.2, U, TDS_PI, &r, &err), TDS_OK, err.msg, NULL);
  printf("# Table 5.1 (Fn 0.2, omega0 5.2, head seas, omega_e %.4f): ours / thesis\n", r.omega_e);
  for (size_t q = 0; q < sizeof t51 / sizeof t51[0]; q++) {
    int e = 6 * t51[q].j + t51[q].k;
    double v = t51[q].kind == 'A' ? r.A[e] : t51[q].kind == 'B' ? r.B[e] : t51[q].kind == 'C' ? r.C[e] : r.M[e];
    v /= 1000; /* kg -> t, N -> kN */
    printf("#   %-4s %12.5e %12.5e  ratio %.4f\n", t51[q].name, v, t51[q].val, v / t51[q].val);
    char id[48];
    snprintf(id, sizeof id, "freq-t51-1%02zu", q + 10);
    /* Tolerances: our hull is Todd's offsets, the thesis's an HFG file
     * (§4.2) that differs slightly, and its mapping/multipole settings are
     * unknown; mass and C from the same particulars agree to 0.2-3 %, the
     * diagonal hydrodynamic terms within 10-15 %; A35/A53 are small
     * differences of large terms (∫x a33 nearly cancels) and are compared
     * for sign and magnitude only (60 %). */
    check_rel(id, v, t51[q].val, t51[q].tol, t51[q].name);
  }
  tds_freq_ws_free(w);
}

/* Timman–Newman on the Series 60 (transom at the AP: only without transom terms). */
static void test_timman_newman(const tds_hull *h)
{
  tds_error err;
  for (int tr = 0; tr < 2; tr++) {
    tds_freq_ws *w = ws(h, TDS_MAP_MULTI, tr, 0);
    if (!w)
      return;
    tds_freq_result rp, rm;
    /* beam seas so that ω_e is the same for ±U */
    tds_freq_coefficients(w, 6.3, 1.0934, TDS_PI / 2, &rp, &err);
    tds_freq_coefficients(w, 6.3, -1.0934, TDS_PI / 2, &rm, &err);
    double d = 0, sA = 0, sB = 0;
    for (int j = 0; j < 6; j++)
      for (int k = 0; k < 6; k++) {
        sA = fmax(sA, fabs(rp.A[6 * j + k]));
        sB = fmax(sB, fabs(rp.B[6 * j + k]));
      }
    for (int j = 0; j < 6; j++)
      for (int k = 0; k < 6; k++)
        d = fmax(d, fmax(fabs(rp.A[6 * j + k] - rm.A[6 * k + j]) / sA, fabs(rp.B[6 * j + k] - rm.B[6 * k + j]) / sB));
    if (tr == 0)
      /* exact for symmetric sectional matrices; the multipole fit's
       * reciprocity error (radiation2d asym, ~1e-5 of the largest term per
       * section) is what remains: 2e-4 */
      check_abs("freq-tn-100", d, 0, 2e-4, "Series 60, no transom terms: A_jk(U) = A_kj(-U), B_jk(U) = B_kj(-U)");
    else
      check_true("freq-tn-110", d > 1e-3, "Series 60 (finite section at the AP): transom terms break Timman-Newman (%.3g)", d);
    /* zero speed symmetric */
    tds_freq_coefficients(w, 6.3, 0, TDS_PI, &rp, &err);
    double s = 0;
    for (int j = 0; j < 6; j++)
      for (int k = 0; k < 6; k++)
        s = fmax(s, fmax(fabs(rp.A[6 * j + k] - rp.A[6 * k + j]) / sA, fabs(rp.B[6 * j + k] - rp.B[6 * k + j]) / sB));
    check_abs(tr ? "freq-sym-110" : "freq-sym-100", s, 0, 2e-4, /* fit reciprocity, as above */ "zero speed: 3D A, B symmetric");
    tds_freq_ws_free(w);
  }
}

/* Pointed stern: the Wigley hull (section area 0 at both ends) keeps Timman–Newman with transom terms. */
static void test_pointed(void)
{
  tds_hull *h = load("wigley.hull", 21);
  if (!h)
    return;
  tds_freq_ws *w = ws(h, TDS_MAP_MULTI, 1, 0);
  tds_error err;
  tds_freq_result rp, rm;
  tds_freq_coefficients(w, 6.3 * sqrt(3.048 / tds_hull_lpp(h)), 1.0 * sqrt(tds_hull_lpp(h) / 3.048), TDS_PI / 2, &rp, &err);
  tds_freq_coefficients(w, 6.3 * sqrt(3.048 / tds_hull_lpp(h)), -1.0 * sqrt(tds_hull_lpp(h) / 3.048), TDS_PI / 2, &rm, &err);
  double d = 0, sA = 0, sB = 0;
  for (int e = 0; e < 36; e++) {
    sA = fmax(sA, fabs(rp.A[e]));
    sB = fmax(sB, fabs(rp.B[e]));
  }
  for (int j = 0; j < 6; j++)
    for (int k = 0; k < 6; k++)
      d = fmax(d, fmax(fabs(rp.A[6 * j + k] - rm.A[6 * k + j]) / sA, fabs(rp.B[6 * j + k] - rm.B[6 * k + j]) / sB));
  check_abs("freq-tn-120", d, 0, 2e-4, /* fit reciprocity, as above */ "pointed ends (Wigley): Timman-Newman holds with transom terms on");
  tds_freq_ws_free(w);
  tds_hull_free(h);
}

/* Long waves: heave RAO -> 1 (phase 180°: heave is down), pitch ξ5/(K0) -> 1 in head seas. */
static void test_long_waves(const tds_hull *h)
{
  tds_freq_ws *w = ws(h, TDS_MAP_MULTI, 1, TDS_EXC_STF);
  if (!w)
    return;
  tds_freq_result r;
  tds_error err;
  const double U = 0.2 * sqrt(9.81 * tds_hull_lpp(h));
  double om[2] = {1.2, 0.8}, e3[2], e5[2];
  for (int i = 0; i < 2; i++) {
    check_status("freq-long-100", tds_freq_coefficients(w, om[i], U, TDS_PI, &r, &err), TDS_OK, err.msg, NULL);
    check_status("freq-long-101", tds_freq_solve(w, &r, &err), TDS_OK, err.msg, NULL);
    e3[i] = fabs(r.amp[2] - 1);
    e5[i] = fabs(r.amp[4] / r.k - 1);
    printf("# long waves omega %.2f (lambda/L %.1f): heave %.4f phase %.1f deg, pitch/(K0) %.4f phase %.1f deg\n", om[i],
           2 * TDS_PI / r.k / tds_hull_lpp(h), r.amp[2], r.phase[2] / TDS_DEG, r.amp[4] / r.k, r.phase[4] / TDS_DEG);
  }
  /* λ/L = 14 and 31: the hydrostatic limit is approached as (K0 L)²; 2 % and 1 % */
  check_abs("freq-long-110", e3[1], 0, 0.02, "heave RAO -> 1 as omega -> 0 (lambda = 31 L)");
  check_abs("freq-long-111", e5[1], 0, 0.03, "pitch xi5/(K0 eta0) -> 1 as omega -> 0 (lambda = 31 L)");
  check_true("freq-long-112", e3[1] < e3[0] && e5[1] < e5[0], "errors shrink as the wave lengthens");
  check_abs("freq-long-113", fabs(r.phase[2]) / TDS_DEG, 180, 5, "heave phase -> 180 deg (x3 down: rises with the crest)");
  check_abs("freq-long-114", r.phase[4] / TDS_DEG, 90, 5, "pitch phase -> +90 deg (bow up on the rising slope)");
  tds_freq_ws_free(w);
}

/* Haskind–Newman on a single 2D section: zero speed, beam seas, |f3 + h3|² = g² b33 / (ρ ω) per ρ. */
static void test_haskind(void)
{
  tds_mapping m;
  tds_error err;
  check_status("freq-hask-100", tds_map_lewis(0.435, 0.174, 0.0735, &m, &err), TDS_OK, err.msg, NULL);
  tds_rad2d_ws *rw = tds_rad2d_ws_new(0, 0);
  tds_rad2d_params p;
  tds_rad2d_params_default(&p);
  tds_rad2d_result r;
  const double om = 7.3;
  check_status("freq-hask-110", tds_rad2d_solve(rw, &m, om, &p, &r, &err), TDS_OK, err.msg, NULL);
  static double complex phi[3 * 4096];
  for (size_t q = 0; q < r.n; q++)
    for (int k = 0; k < 3; k++)
      phi[3 * q + k] = I * om * r.phi[k][q];
  tds_exc_nodes nd = {r.n, r.y, r.z, r.dy, r.dz, r.weight, phi, 0};
  tds_wave wv;
  double complex f[3], hd[3];
  tds_wave_init(&wv, 1, om, TDS_PI / 2, 0, p.g, &err);
  tds_exc_fk_mapped(&wv, 0, &nd, 0, 0, f);
  tds_exc_diffraction(&wv, 0, &nd, hd);
  double lhs = cabs(f[1] + hd[1]) * cabs(f[1] + hd[1]);
  double rhs = p.g * p.g * r.B[4] / (p.rho * om);
  /* exact for the exact potential; the multipole fit is good to ~1e-4 */
  check_rel("freq-hask-120", lhs, rhs, 2e-3, "2D Haskind-Newman |f3 + h3|^2 = g^2 b33/(rho omega) (beam seas)");
  /* the OCR sign of (3.179) (+ i n3 term reversed) fails it */
  double complex hw[3];
  tds_wave_init(&wv, 1, om, -TDS_PI / 2, 0, p.g, &err);
  tds_exc_diffraction(&wv, 0, &nd, hw);
  double complex wrong = f[1] - hw[1]; /* reverses the sign of the i n3 part for a symmetric section */
  check_true("freq-hask-130", fabs(cabs(wrong) * cabs(wrong) / rhs - 1) > 0.05,
             "the thesis's printed sign gives %.3g instead of 1", cabs(wrong) * cabs(wrong) / rhs);
  /* against radiation2d's own sectional excitation (independent code) */
  double complex fk2[3], fd2[3];
  tds_rad2d_excitation(&r, om * om / p.g, TDS_PI / 2, fk2, fd2, &err);
  check_abs("freq-hask-140", cabs(fd2[1] / p.rho - hd[1]) / cabs(hd[1]), 0, 1e-12, "diffraction = radiation2d's (heave)");
  check_abs("freq-hask-141", cabs(fk2[1] / p.rho - f[1]) / cabs(f[1]), 0, 1e-12, "mapped FK = radiation2d's (heave)");
  tds_rad2d_ws_free(rw);
}

/* Lewis vs multi: heave coefficients agree (mid-body), roll differs (ends). */
static void test_lewis_multi(const tds_hull *h)
{
  tds_freq_ws *wl = ws(h, TDS_MAP_LEWIS, 1, TDS_EXC_STF), *wm = ws(h, TDS_MAP_MULTI, 1, TDS_EXC_STF);
  if (!wl || !wm)
    return;
  tds_freq_result rl, rm;
  tds_error err;
  const double U = 0.2 * sqrt(9.81 * tds_hull_lpp(h));
  tds_freq_coefficients(wl, 4.0, U, TDS_PI * 0.75, &rl, &err);
  tds_freq_coefficients(wm, 4.0, U, TDS_PI * 0.75, &rm, &err);
  double d33 = fabs(rl.A[14] / rm.A[14] - 1), b33 = fabs(rl.B[14] / rm.B[14] - 1);
  double d44 = fabs(rl.A[21] / rm.A[21] - 1);
  printf("# Lewis/multi at omega 4, Fn 0.2, 135 deg: A33 %.4f B33 %.4f A55 %.4f A44 %.4f B44 %.4f\n", rl.A[14] / rm.A[14],
         rl.B[14] / rm.B[14], rl.A[28] / rm.A[28], rl.A[21] / rm.A[21], rl.B[21] / rm.B[21]);
  /* thesis §4.6.1: heave coefficients dominated by the mid-body where both maps agree */
  check_abs("freq-lm-100", d33, 0, 0.05, "Lewis and multi agree on A33 (mid-body dominated)");
  check_abs("freq-lm-101", b33, 0, 0.10, "Lewis and multi agree on B33");
  /* §4.6.2: roll dominated by the ends where the maps differ */
  check_true("freq-lm-110", d44 > d33, "roll A44 differs more than heave A33 (%.3g vs %.3g)", d44, d33);
  tds_freq_ws_free(wl);
  tds_freq_ws_free(wm);
}

/* Convergence with the number of sections. */
static void test_convergence(void)
{
  const size_t ns[3] = {21, 41, 81};
  double v[3][3];
  for (int t = 0; t < 3; t++) {
    tds_hull *h = load("series60.hull", ns[t]);
    if (!h)
      return;
    tds_freq_ws *w = ws(h, TDS_MAP_MULTI, 1, TDS_EXC_STF);
    tds_freq_result r;
    tds_error err;
    tds_freq_coefficients(w, 5.2, 0.2 * sqrt(9.81 * tds_hull_lpp(h)), TDS_PI, &r, &err);
    tds_freq_solve(w, &r, &err);
    v[t][0] = r.A[14];
    v[t][1] = r.B[28];
    v[t][2] = r.amp[2];
    printf("# %zu sections: A33 %.6g B55 %.6g heave RAO %.6g\n", ns[t], v[t][0], v[t][1], v[t][2]);
    tds_freq_ws_free(w);
    tds_hull_free(h);
  }
  for (int q = 0; q < 3; q++) {
    double d1 = fabs(v[1][q] - v[0][q]), d2 = fabs(v[2][q] - v[1][q]);
    char id[32];
    snprintf(id, sizeof id, "freq-conv-10%d", q);
    /* the change 41 -> 81 is smaller than 21 -> 41, and below 1 % */
    check_true(id, d2 <= d1 * 1.05 + 1e-12 * fabs(v[2][q]) && d2 < 0.01 * fabs(v[2][q]),
               "converges with sections (21->41 %.3g, 41->81 %.3g)", d1 / fabs(v[2][q]), d2 / fabs(v[2][q]));
  }
}

static void test_errors(const tds_hull *h)
{
  tds_freq_ws *w = ws(h, TDS_MAP_MULTI, 1, TDS_EXC_STF);
  tds_freq_result r;
  tds_error err;
  /* following seas at the wave speed: ω_e ≈ 0 refused */
  double U = 9.81 / 2.0; /* ω0 = 2: ω_e = 2 - 4 U / g = 0 */
  check_status("freq-err-100", tds_freq_coefficients(w, 2.0, U, 0, &r, &err), TDS_EINVAL, err.msg, "omega_e_min");
  check_status("freq-err-101", tds_freq_coefficients(w, -1, 1, 0, &r, &err), TDS_EINVAL, err.msg, "omega");
  check_status("freq-err-102", tds_freq_solve(w, &r, &err), TDS_EINVAL, err.msg, "coefficients");
  /* following seas beyond the wave speed: ω_e < 0, solved, phase convention mirrored */
  check_status("freq-err-110", tds_freq_coefficients(w, 12.0, 1.0934, 0, &r, &err), TDS_OK, err.msg, NULL);
  check_true("freq-err-111", r.omega_e < 0, "omega_e = %g < 0", r.omega_e);
  check_status("freq-err-112", tds_freq_solve(w, &r, &err), TDS_OK, err.msg, NULL);
  tds_freq_opts o;
  tds_freq_opts_default(&o);
  o.method = 7;
  tds_freq_ws *bad = NULL;
  check_status("freq-err-120", tds_freq_ws_new(h, &o, &bad, &err), TDS_EINVAL, err.msg, "method");
  tds_freq_ws_free(w);
}

/* Viscous roll damping reduces the beam-sea roll peak; user damping adds linearly. */
static void test_roll(const tds_hull *h)
{
  tds_freq_opts o;
  tds_freq_opts_default(&o);
  tds_freq_ws *w0 = NULL, *w1 = NULL;
  tds_error err;
  tds_freq_ws_new(h, &o, &w0, &err);
  o.roll_viscous = 1;
  tds_freq_ws_new(h, &o, &w1, &err);
  double peak0 = 0, peak1 = 0;
  tds_freq_result r;
  int iters = 0;
  for (double om = 3.0; om <= 9.0; om += 0.25) {
    tds_freq_coefficients(w0, om, 0, TDS_PI / 2, &r, &err);
    tds_freq_solve(w0, &r, &err);
    peak0 = fmax(peak0, r.amp[3]);
    tds_freq_coefficients(w1, om, 0, TDS_PI / 2, &r, &err);
    check_status("freq-roll-100", tds_freq_solve(w1, &r, &err), TDS_OK, err.msg, NULL);
    peak1 = fmax(peak1, r.amp[3]);
    iters = r.iterations > iters ? r.iterations : iters;
  }
  printf("# beam seas roll peak: potential %.3f deg/m, with viscous %.3f deg/m (%d iterations max)\n", peak0 / TDS_DEG,
         peak1 / TDS_DEG, iters);
  check_true("freq-roll-110", peak1 < 0.9 * peak0, "viscous damping lowers the roll peak (%.3g -> %.3g)", peak0, peak1);
  check_true("freq-roll-111", iters > 1, "amplitude iteration ran (%d)", iters);
  tds_freq_ws_free(w0);
  tds_freq_ws_free(w1);
}

int main(void)
{
  tds_hull *h = load("series60.hull", 21);
  if (h) {
    test_table51(h);
    test_timman_newman(h);
    test_long_waves(h);
    test_lewis_multi(h);
    test_errors(h);
    test_roll(h);
    tds_hull_free(h);
  }
  test_pointed();
  test_haskind();
  test_convergence();
  return check_summary();
}
