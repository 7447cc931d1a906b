/* Lookup of the static tables generated at build time (gen_tables.c): the
 * rules of the Meson option static_rules (CCS_STATIC_RULE_MASK), valences
 * 3..max_valence, stored in ccs_real (option real). */
#include "ccs_internal.h"

#include <stdint.h>
#include <string.h>

#if CCS_STATIC_ROWS > 0
/* Rows: the baked rules in rule order; column n - 3 (n = 4 empty). */
extern const ccs_table ccs__static_tables[CCS_STATIC_ROWS][CCS_MAX_STATIC_VALENCE - 2];
#endif

const ccs_table *ccs__static_lookup(int rule, int n)
{
    if (rule < 0 || rule >= CCS_RULE_COUNT || n < 3 || n > CCS_MAX_STATIC_VALENCE) return NULL;
    if (!((CCS_STATIC_RULE_MASK >> rule) & 1)) return NULL;
#if CCS_STATIC_ROWS > 0
    int row = 0;
    for (int r = 0; r < rule; ++r) row += (CCS_STATIC_RULE_MASK >> r) & 1;
    const ccs_table *t = &ccs__static_tables[row][n - 3];
    return t->magic == CCS_STATIC_MAGIC ? t : NULL;
#else
    return NULL;
#endif
}

/* The scheme is resolved here without floating-point arithmetic, on the
 * bits of delta: in a real=float firmware the patch level must not pull in
 * double helpers (nor ccs__rule_params' delta* search and the tuned
 * rule's closed forms, which only the table computation needs). For
 * non-negative doubles the order of the bit patterns is the order of the
 * values; -0 counts as 0. */
static uint64_t delta_bits(double d)
{
    uint64_t b;
    memcpy(&b, &d, sizeof b);
    return b == 0x8000000000000000ull ? 0u : b;
}
#define BITS_ONE 0x3ff0000000000000ull
#define BITS_DEFAULT 0xbff0000000000000ull /* -1.0 = CCS_DELTA_DEFAULT */

/* The rule whose tables serve (scheme), or -1 when the scheme is invalid;
 * *paper_delta: the paper's explicit delta (bits), else BITS_DEFAULT. */
static int scheme_rule(const ccs_scheme *scheme, uint64_t *paper_delta)
{
    *paper_delta = BITS_DEFAULT;
    if (!scheme) return ccs_rule_paper;
    switch (scheme->rule) {
    case ccs_rule_catmull_clark: return ccs_rule_catmull_clark;
    case ccs_rule_tuned: return ccs_rule_tuned;
    case ccs_rule_paper: {
        uint64_t b = delta_bits(scheme->delta);
        if (b == BITS_DEFAULT) return ccs_rule_paper;
        if (b > BITS_ONE) return -1; /* negative, above 1 or NaN */
        /* delta = 1 is exactly plain Catmull–Clark: its tables. */
        if (b == BITS_ONE) return ccs_rule_catmull_clark;
        *paper_delta = b;
        return ccs_rule_paper;
    }
    default: return -1;
    }
}

ccs_status ccs__scheme_check(const ccs_scheme *scheme, int n)
{
    uint64_t d;
    if (n < 3) return ccs_status_invalid_valence;
    if (n > CCS_VALENCE_HARD_CAP) return ccs_status_valence_too_high;
    return scheme_rule(scheme, &d) < 0 ? ccs_status_invalid_scheme : ccs_status_ok;
}

const ccs_table *ccs__static_find(const ccs_scheme *scheme, int valence)
{
    uint64_t d;
    if (valence == 4) return NULL;
    int rule = scheme_rule(scheme, &d);
    if (rule < 0) return NULL;
    const ccs_table *t = ccs__static_lookup(rule, valence);
    /* The paper's tables are at delta*(n): an explicit delta must be that
     * very number. */
    if (t && d != BITS_DEFAULT && d != delta_bits(t->delta)) return NULL;
    return t;
}

const ccs_table *ccs_static_table(const ccs_scheme *scheme, int valence)
{
#if CCS_REAL_FLOAT
    /* The public tables are double; a float build's are not handed out. */
    (void)scheme; (void)valence;
    return NULL;
#else
    return ccs__static_find(scheme, valence);
#endif
}

int ccs_has_static_table(const ccs_scheme *scheme, int valence)
{
    return ccs__static_find(scheme, valence) != NULL;
}

double ccs_default_delta(int valence)
{
    /* The generator's delta*(n), where the paper's table is baked in: a
     * lookup instead of a search, and the very delta of the table. */
    const ccs_table *t = ccs__static_lookup(ccs_rule_paper, valence);
    return t ? t->delta : ccs__default_delta_search(valence);
}

int ccs_max_static_valence(void) { return CCS_MAX_STATIC_VALENCE; }

int ccs_real_bytes(void) { return (int)sizeof(ccs_real); }
