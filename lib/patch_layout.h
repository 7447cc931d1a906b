/* The layout every backend reads, defined here only: the patch record,
 * the data of a patch, and what an evaluation computes. Macros and one
 * struct, no includes, so that the C core (through ccs_internal.h) and the
 * OpenCL program (embedded by opencl/cl_embed.c) include the same text.
 *
 * A patch record is four 32-bit ints:
 *   word  n | rot << 9 | flags << 11 | fan << 14 | sector << 15
 *         n: 4 for a regular patch, the valence of an extraordinary
 *         vertex (EV), or the faces k of a fan (boundary or corner vertex);
 *         rot: the cell corner (0..3) where that vertex is; flags: a fan's
 *         CCSK_FAN_OPEN | CCSK_FAN_CORNER | CCSK_FAN_DART, a regular
 *         patch's CCS_REC_GRID;
 *         sector: the patch's position in its vertex's ring or fan
 *   data  offset in reals of its data: a regular patch's 4x4 grid (48
 *         reals), or with CCS_REC_GRID the level's positions (offset 0);
 *         an EV patch's nets, I points and c (CCS_EV_DOUBLES(n)); a fan
 *         patch's fan record
 *   ring  an EV patch: its vertex's ring record; a fan patch: the fan
 *         record; a CCS_REC_GRID patch: its first entry in the grid ids
 *         (16 per patch, the positions of its 4x4 grid in order)
 *   coef  an EV patch: its c = Proj G (data + CCS_EV_COEF); else 0
 * The data array starts with the positions of the patch level's vertices
 * (3 reals each): interior regular patches, most of a surface, read their
 * grid through ids there and store nothing of their own, so a per-frame
 * update writes only those positions for them.
 * In OpenCL a record is an int4 (x, y, z, w). */
#ifndef CCS_PATCH_LAYOUT_H
#define CCS_PATCH_LAYOUT_H

#define CCS_REC_WORD(n, rot, flags, fan, sector) ((n) | (rot) << 9 | (flags) << 11 | (fan) << 14 | (sector) << 15)
#define CCS_REC_N(w) ((w) & 511)
#define CCS_REC_ROT(w) (((w) >> 9) & 3)
#define CCS_REC_FLAGS(w) (((w) >> 11) & 7)
#define CCS_REC_FAN(w) (((w) >> 14) & 1)
#define CCS_REC_SECTOR(w) ((w) >> 15)
#define CCS_REC_REGULAR(w) (CCS_REC_N(w) == 4 && !CCS_REC_FAN(w))
/* A regular patch read through grid ids (flags of a regular record). */
#define CCS_REC_GRID 1
#define CCS_REC_IS_GRID(w) (CCS_REC_REGULAR(w) && (CCS_REC_FLAGS(w) & CCS_REC_GRID))
/* 4 regular, n an EV patch, -k a fan patch (ccsk_patchv.valence). */
#define CCS_REC_VALENCE(w) (CCS_REC_FAN(w) ? -CCS_REC_N(w) : CCS_REC_N(w))
/* Offsets are int32: a surface holds at most this many reals. */
#define CCS_REC_MAX_DATA 2147483647

#ifndef __OPENCL_VERSION__
typedef struct ccs_patch {
    int word, data, ring, coef;
} ccs_patch;
#endif

/* Size of the local control net of a valence-n patch (docs/scheme.md §2). */
#define CCS_NET_SIZE(n) (2 * (n) + 8)
/* Points of the level m+1 grid that the 12 subpatches of level m use
 * (docs/scheme.md §3). */
#define CCS_NET45 45

/* EV patch data: the 45-point nets of levels 1, 2 and 3 (63/64 of the
 * patch), the 7 I points, and the coefficients c = Proj G (2n+8 points)
 * from which the deeper levels are expanded. */
#define CCS_EV_NET1 0
#define CCS_EV_NET2 (3 * CCS_NET45)
#define CCS_EV_I (6 * CCS_NET45)
#define CCS_EV_NET3 (6 * CCS_NET45 + 21)
#define CCS_EV_COEF (9 * CCS_NET45 + 21)
#define CCS_EV_DOUBLES(n) (CCS_EV_COEF + 3 * CCS_NET_SIZE(n))
/* Deepest level served by a stored net. */
#define CCS_EV_CACHED_LEVELS 3
/* Ring record: limit point, limit normal, V, E_0..E_{n-1}, F_0..F_{n-1}. */
#define CCS_RING_DOUBLES(n) (6 + 3 * (2 * (n) + 1))

/* What to compute: bit 0 P, bit 1 first derivatives, bit 2 second. */
#define CCS_WANT_P 1
#define CCS_WANT_D1 2
#define CCS_WANT_D2 4
#define CCS_WANT_N 8  /* unit normal (else nrm is Su x Sv unnormalised) */

#endif
