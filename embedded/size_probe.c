/* Size probe: the smallest firmware that evaluates patches, to measure
 * what the patch level adds to an image (docs/embedding.md: linked with
 * --gc-sections, against the same program built with PROBE_BASE, which
 * makes no call). The rule and valence come from volatile memory, so every
 * baked-in table stays reachable. With PROBE_FLOAT it calls the float
 * entry point; in a real=float build that image must contain no double
 * arithmetic (tools/check-core-symbols.sh --no-double). */
#include "ccsmooth.h"
#include "target_io.h"

#ifdef PROBE_FLOAT
typedef float preal;
#else
typedef double preal;
#endif

volatile int probe_rule, probe_valence = 5;
volatile preal probe_uv[2] = {0.25f, 0.5f};
volatile preal probe_net[3 * (2 * 32 + 8)];
volatile preal probe_out[18];

int main(void)
{
    int n = probe_valence;
    if (n < 3 || n > 32) return 1;
    ccs_scheme sc = {(ccs_rule)probe_rule, CCS_DELTA_DEFAULT};
    preal g[3 * (2 * 32 + 8)], o[18];
    for (int k = 0; k < 3 * (2 * n + 8); ++k) g[k] = probe_net[k];
#ifdef PROBE_BASE
    (void)sc;
    for (int k = 0; k < 18; ++k) o[k] = g[k] + probe_uv[k & 1];
    ccs_status st = ccs_status_ok;
#elif defined(PROBE_FLOAT)
    ccs_status st = ccs_patch_evaluatef(&sc, n, g, probe_uv[0], probe_uv[1], o);
#else
    ccs_status st = ccs_patch_evaluate(&sc, n, g, probe_uv[0], probe_uv[1], o);
#endif
    for (int k = 0; k < 18; ++k) probe_out[k] = o[k];
    return st == ccs_status_ok ? 0 : 1;
}
