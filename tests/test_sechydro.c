/* test_sechydro.c — one section's hydrodynamics (sechydro.c): the modes
 * mask.  The mask may only drop work, never change what is asked for:
 *   - upright symmetric section, heave asked: heave's a, b, f, h equal the
 *     full evaluation bit for bit, sway and roll's columns of a, b are 0;
 *   - a turned hydrodynamic contour (alpha != 0, the incident-wave
 *     surface's chord) mixes sway and heave back into the global frame, so
 *     the mask is ignored: every entry equals the full evaluation. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "excitation.h"
#include "mapping.h"
#include "sechydro.h"

int main(void)
{
  tds_mapping m;
  memset(&m, 0, sizeof m);
  m.method = m.requested = TDS_MAP_MULTI;
  m.a = 0.2, m.nc = 4, m.c[1] = 0.25, m.c[3] = -0.04; /* a Lewis form: symmetric */
  tds_pt wet[41];
  for (int i = 0; i <= 40; i++) { /* its contour, port waterline round the keel */
    double th = -TDS_PI / 2 + TDS_PI * i / 40, y, z;
    tds_map_eval(&m, 1.0, th, &y, &z, NULL, NULL);
    wet[i] = (tds_pt){y, z};
  }
  wet[0].z = wet[40].z = 0;
  tds_rad2d_ws *rws = tds_rad2d_ws_new(0, 0);
  double complex phi[3 * TDS_RAD2D_NAN_DEFAULT];
  tds_wave wv;
  tds_error e;
  tds_wave_init(&wv, 1.0, 4.0, TDS_PI, 1.0, 9.81, &e);
  const double we = 4.0 + 16.0 / 9.81;
  tds_sechydro_opts all = {TDS_EXC_STF, 0, 1025, 9.81, 0}, heave = all;
  heave.modes = TDS_RAD2D_HEAVE;
  tds_rad2d_ws_sweep(rws, 0);
  for (int turned = 0; turned < 2; turned++) {
    tds_sechydro_in in = {0.3, wet, 41, turned ? 0.08 : 0.0, 0, 0, 0, -0.05};
    double a0[9], b0[9], a1[9], b1[9];
    double complex f0[3], h0[3], f1[3], h1[3];
    int s0 = tds_sechydro_eval(rws, phi, &m, &in, &wv, we, &all, a0, b0, f0, h0, &e);
    int s1 = tds_sechydro_eval(rws, phi, &m, &in, &wv, we, &heave, a1, b1, f1, h1, &e);
    if (s0 || s1) {
      printf("FAIL sechydro-000: %s\n", e.msg);
      break;
    }
    if (!turned) {
      int same = a1[4] == a0[4] && b1[4] == b0[4] && f1[1] == f0[1] && h1[1] == h0[1] &&
                 a0[4] > 0 && b0[4] > 0;
      /* columns of the modes not solved are 0; heave's column holds the
       * heave-sway and heave-roll couplings, 0 by symmetry up to rounding */
      int zero = 1;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j += 2)
          zero = zero && a1[3 * i + j] == 0 && b1[3 * i + j] == 0;
      zero = zero && fabs(a1[1]) + fabs(a1[7]) <= 1e-12 * a1[4] &&
             fabs(b1[1]) + fabs(b1[7]) <= 1e-12 * b1[4];
      check_true("sechydro-mask-100", same,
                 "upright symmetric section, heave asked: a33 %.6g, b33 %.6g, f3, h3 as the full "
                 "evaluation, bit for bit", a1[4], b1[4]);
      check_true("sechydro-mask-110", zero && a0[0] > 0 && a0[8] > 0,
                 "the sway and roll entries not asked for are 0 (full: a22 %.4g, a44 %.4g)", a0[0],
                 a0[8]);
    } else {
      check_true("sechydro-mask-120",
                 memcmp(a0, a1, sizeof a0) == 0 && memcmp(b0, b1, sizeof b0) == 0 &&
                     memcmp(h0, h1, sizeof h0) == 0 && a1[0] != 0,
                 "turned contour (alpha 0.08 rad): the mask is ignored, all entries as the full "
                 "evaluation");
    }
  }
  tds_rad2d_ws_free(rws);
  return check_summary();
}
