/* cpu.h — which instruction set the hot code runs on.
 *
 * The files listed as VARIANT_SRC in the Makefile (the wetted sections,
 * the hydrostatics and their band clipping, the conformal mapping, the 2D
 * radiation solve) are compiled twice: for
 * the baseline instruction set, and once more with -DTDS_VARIANT_AVX2
 * (plus -mavx2 -mno-fma on x86-64) into their *_avx2 objects, where every
 * global name of the file takes the suffix _avx2 (a block of #defines in
 * the file's header, so that a variant calling another module's variant
 * functions gets their _avx2 names too).  The hot entry points of the
 * baseline object (tds_wetted_sections, tds_hydro_compute_ws,
 * tds_hydro_force_wave_ws, tds_map_multi_warm, tds_rad2d_solve) call the
 * variant's when tds_cpu_avx2() says so.  Without FMA, and with no
 * reassociation (ISO C: no contraction, no fast-math), both objects do
 * the same IEEE operations in the same order, the wider vectors only doing
 * more of them at once, so the two give the same results bit for bit
 * (tests wetted-isa-100, hydro-isa-100, mapping-isa-100, rad2d-isa-100).
 */
#ifndef TDS_CPU_H
#define TDS_CPU_H

/* 1 when the AVX2 variants run: built for x86-64, the CPU (and OS) has
 * AVX2, and neither TDSTRIP_NO_AVX2 (any value but empty or "0") was in
 * the environment at start-up nor tds_cpu_set_avx2(0) was called since. */
int tds_cpu_avx2(void);

/* 0: the baseline code only; 1: AVX2 where the CPU has it (the default).
 * For comparisons (tests, benchmarks); not to be called while other
 * threads are computing. */
void tds_cpu_set_avx2(int on);

#endif
