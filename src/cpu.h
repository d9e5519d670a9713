/* cpu.h — which instruction set the hot kernels run on.
 *
 * The files listed as VARIANT_SRC in the Makefile (the 2D radiation
 * solve) are compiled twice: for the baseline instruction set, and, on
 * x86-64, once more with -DTDS_VARIANT_AVX2 -mavx2 -mno-fma into their
 * *_avx2 objects, where the hot entry points take the suffix _avx2 (the
 * baseline ones _base, TDS_VARIANT below) and the rest of the file is left
 * out.  Without FMA both do the same IEEE operations in the same order,
 * the wider vectors doing more of them at once, so the two give the same
 * results bit for bit (test rad2d-isa-100); the public entry point calls
 * the AVX2 one when tds_cpu_avx2() says so.
 */
#ifndef TDS_CPU_H
#define TDS_CPU_H

#ifdef TDS_VARIANT_AVX2
#define TDS_VARIANT(name) name##_avx2
#else
#define TDS_VARIANT(name) name##_base
#endif

/* 1 when the AVX2 variants run: built for x86-64, the CPU (and OS) has
 * AVX2, and neither TDSTRIP_NO_AVX2 (any non-empty value but "0") was in
 * the environment at start-up nor tds_cpu_set_avx2(0) was called. */
int tds_cpu_avx2(void);

/* 0: the baseline kernels only; 1: AVX2 where the CPU has it (default).
 * For comparisons (tests, benchmarks); not to be called while other
 * threads are solving. */
void tds_cpu_set_avx2(int on);

#endif
