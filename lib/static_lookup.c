/* Lookup of the static tables generated at build time (gen_tables.c). */
#include "ccs_internal.h"

extern const ccs_table ccs__static_tables[CCS_RULE_COUNT][CCS_MAX_STATIC_VALENCE + 1];

const ccs_table *ccs__static_lookup(int rule, int n)
{
    if (rule < 0 || rule >= CCS_RULE_COUNT || n < 3 || n > CCS_MAX_STATIC_VALENCE) return NULL;
    const ccs_table *t = &ccs__static_tables[rule][n];
    return t->magic == CCS_TABLE_MAGIC ? t : NULL;
}

const ccs_table *ccs_static_table(const ccs_scheme *scheme, int valence)
{
    if (valence == 4) return NULL;
    /* The default delta*(n) is the static table's own: no search needed
     * (ccs__rule_params would run one on every call). */
    if (!scheme || (scheme->rule == ccs_rule_paper && scheme->delta == CCS_DELTA_DEFAULT))
        return ccs__static_lookup(ccs_rule_paper, valence);
    ccs_rule_params p;
    if (ccs__rule_params(scheme, valence, &p) != ccs_status_ok) return NULL;
    const ccs_table *t = ccs__static_lookup(p.rule, valence);
    if (!t) return NULL;
    if (p.rule == ccs_rule_paper && p.delta != t->delta) return NULL;
    return t;
}

int ccs_max_static_valence(void) { return CCS_MAX_STATIC_VALENCE; }
