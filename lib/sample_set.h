/* A prepared sample set's layout (lib/sample_set.c builds and evaluates
 * it; the OpenCL library, opencl/cl_set.c, reads it to upload a set). */
#ifndef CCS_SAMPLE_SET_H
#define CCS_SAMPLE_SET_H

#include "surface.h"

#define CCS_SET_MAGIC 0x43435353u /* "CCSS" */
#define CCS_SET_VERSION 1u

/* Buckets of an EV patch: the vertex, 3 stored levels x 16 cells, 16 deep
 * cells. */
#define SET_EV_BUCKETS 65

/* Kinds of a prepared sample. */
enum { SK_REGULAR, SK_CORNER, SK_FAN, SK_NET, SK_DEEP };

/* One prepared sample (32 bytes). (s,t): a regular patch's cell
 * coordinates (a,b); a fan patch's patch-frame (s,t); an EV patch's local
 * coordinates in cell (cu,cv) of level m; unused at the vertex itself. */
typedef struct ccs_set_entry {
    double s, t;
    unsigned long long index;  /* in the caller's samples (not size_t: 32 bytes on every target) */
    int patch;            /* patch record */
    unsigned short m;     /* EV level (SK_NET, SK_DEEP) */
    unsigned char cell;   /* cu | cv << 2 | kind << 4 */
    unsigned char depth;  /* the ptex face's depth d */
} ccs_set_entry;
/* 32 bytes on every target (docs/embedding.md). */
typedef char ccs__set_entry_is_32_bytes[sizeof(ccs_set_entry) == 32 ? 1 : -1];

struct ccs_sample_set {
    unsigned magic, version;
    size_t bytes;                     /* the whole block ccs_sample_set_bytes() gave */
    size_t count, group_count;
    int ptex_count, patch_count;
    unsigned long long fingerprint;   /* the surface's layout_id */
    size_t off_entries;               /* ccs_set_entry[count], grouped */
    size_t off_groups;                /* size_t[group_count + 1]: first entry of each group */
};

#endif
