/* cpu.c — the instruction-set choice of cpu.h, made once at start-up. */
#include "cpu.h"

#include <stdlib.h>

static int have_avx2;   /* the CPU's answer, read once before main */
static int allowed = 1; /* TDSTRIP_NO_AVX2 unset, or tds_cpu_set_avx2(1) */

static int cpu_has_avx2(void)
{
#if defined(__x86_64__) && defined(__GNUC__)
  return __builtin_cpu_supports("avx2") != 0;
#else
  return 0;
#endif
}

__attribute__((constructor)) static void cpu_init(void)
{
  const char *e = getenv("TDSTRIP_NO_AVX2");
  allowed = !(e && *e && !(e[0] == '0' && e[1] == 0));
  have_avx2 = cpu_has_avx2();
}

int tds_cpu_avx2(void) { return allowed && have_avx2; }

void tds_cpu_set_avx2(int on) { allowed = on != 0; }
