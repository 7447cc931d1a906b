/* Local refinement on a sector-grid model of an extraordinary vertex's
 * neighbourhood, used to build the local subdivision maps of docs/scheme.md §4 for
 * any rule. Based on docs/scheme.md §1 (rules) and §2 (sector coordinates).
 *
 * The neighbourhood is V plus, per sector s (between ray s and ray s+1),
 * the grid points (i,j), 1 <= i <= R, 0 <= j <= R, in that sector's
 * coordinates ((i,0) lies on ray s). Points with negative indices or i = 0
 * are renamed into the neighbouring sector (docs/scheme.md §2). Every new point uses
 * the regular stencils except the vertex point of V and the 1-ring
 * modification, which come from rules.c. Points outside the known 2n+8 net
 * hold NaN, so any map that would read outside it is detected. */
#include "ccs_internal.h"

#include <math.h>
#include <string.h>

typedef struct snet {
    int n, R;
    double *p;
} snet;

static size_t snet_size(int n, int R) { return 1u + (size_t)n * R * (R + 1); }

/* Renames (s,i,j) to its canonical form; returns the index or -1 when
 * outside the net's radius. */
static int snet_index(const snet *net, int s, int i, int j)
{
    for (;;) {
        if (i == 0 && j == 0) return 0;
        if (j < 0) { int t = i; s -= 1; i = -j; j = t; continue; }
        if (i < 0) { int t = j; s += 1; j = -i; i = t; continue; }
        if (i == 0) { s += 1; i = j; j = 0; continue; }
        break;
    }
    if (i > net->R || j > net->R) return -1;
    s %= net->n;
    if (s < 0) s += net->n;
    return 1 + (s * net->R + (i - 1)) * (net->R + 1) + j;
}

static double snet_get(const snet *net, int s, int i, int j)
{
    int k = snet_index(net, s, i, j);
    return k < 0 ? NAN : net->p[k];
}

/* One subdivision step in -> out (out->R set by the caller). */
static void snet_step(const ccs_rule_params *rp, int modify, const snet *in,
                      snet *out, double *ring_tmp)
{
    int n = in->n;
#define G(a, b) snet_get(in, s, (a), (b))
    for (int s = 0; s < n; ++s)
        for (int i = 1; i <= out->R; ++i)
            for (int j = 0; j <= out->R; ++j) {
                double x;
                int a = i >> 1, b = j >> 1;
                if (!(i & 1) && !(j & 1))
                    x = 9.0 / 16.0 * G(a, b)
                      + 3.0 / 32.0 * (G(a - 1, b) + G(a + 1, b) + G(a, b - 1) + G(a, b + 1))
                      + 1.0 / 64.0 * (G(a - 1, b - 1) + G(a + 1, b - 1) + G(a - 1, b + 1) + G(a + 1, b + 1));
                else if ((i & 1) && !(j & 1))
                    x = 3.0 / 8.0 * (G(a, b) + G(a + 1, b))
                      + 1.0 / 16.0 * (G(a, b - 1) + G(a + 1, b - 1) + G(a, b + 1) + G(a + 1, b + 1));
                else if (!(i & 1) && (j & 1))
                    x = 3.0 / 8.0 * (G(a, b) + G(a, b + 1))
                      + 1.0 / 16.0 * (G(a - 1, b) + G(a - 1, b + 1) + G(a + 1, b) + G(a + 1, b + 1));
                else
                    x = 0.25 * (G(a, b) + G(a + 1, b) + G(a, b + 1) + G(a + 1, b + 1));
                out->p[snet_index(out, s, i, j)] = x;
            }
#undef G
    double se = 0.0, sf = 0.0;
    for (int s = 0; s < n; ++s) {
        se += snet_get(in, s, 1, 0);
        sf += snet_get(in, s, 1, 1);
    }
    out->p[0] = ccs__rule_vertex(rp, modify, in->p[0], se, sf);
    if (!modify)
        return;
    double *f = ring_tmp, *e_old = f + n, *e = e_old + n, *tmp = e + n;
    for (int s = 0; s < n; ++s) {
        f[s] = out->p[snet_index(out, s, 1, 1)];
        e_old[s] = snet_get(in, s, 1, 0);
    }
    if (ccs__rule_ring(rp, in->p[0], e_old, f, e, tmp))
        for (int s = 0; s < n; ++s) {
            out->p[snet_index(out, s, 1, 1)] = f[s];
            out->p[snet_index(out, s, 1, 0)] = e[s];
        }
}

/* Position of net entry k (docs/scheme.md §2 order) in sector coordinates. */
static int net_entry(const snet *net, int k)
{
    int n = net->n;
    static const int I[7][3] = { /* sector offset (mod n), i, j */
        {-1, 1, 2}, {0, 2, 0}, {0, 2, 1}, {0, 2, 2}, {0, 1, 2}, {1, 2, 0}, {1, 2, 1}};
    if (k == 0) return 0;
    if (k <= n) return snet_index(net, k - 1, 1, 0);
    if (k <= 2 * n) return snet_index(net, k - n - 1, 1, 1);
    const int *q = I[k - 2 * n - 1];
    return snet_index(net, q[0], q[1], q[2]);
}

static const signed char net45_pos[45][2] = {
#define R7(j) {-1, j}, {0, j}, {1, j}, {2, j}, {3, j}, {4, j}, {5, j}
    {1, -1}, {2, -1}, {3, -1}, {4, -1}, {5, -1},
    {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0},
    R7(1), R7(2), R7(3), R7(4), R7(5)
#undef R7
};

int ccs__net45_index(int i, int j)
{
    if (i < -1 || i > 5 || j < -1 || j > 5) return -1;
    if (j == -1) return i >= 1 ? i - 1 : -1;
    if (j == 0) return i >= 1 ? 4 + i : -1;
    return 10 + (j - 1) * 7 + (i + 1);
}

size_t ccs__local_maps_scratch(int n)
{
    return snet_size(n, 2) + snet_size(n, 3) + snet_size(n, 5) + 4u * n;
}

int ccs__local_maps(const ccs_rule_params *p, double *A, double *Abar,
                    double *W1, double *Psi, double *scratch)
{
    int n = p->n, K = CCS_NET_SIZE(n);
    snet n0 = {n, 2, scratch};
    snet n1 = {n, 3, n0.p + snet_size(n, 2)};
    snet n2 = {n, 5, n1.p + snet_size(n, 3)};
    double *ring_tmp = n2.p + snet_size(n, 5);
    int bad = 0;
    for (int pass = 0; pass < 2; ++pass) {
        double *step1 = pass ? Abar : A, *two = pass ? Psi : W1;
        for (int k = 0; k < K; ++k) {
            for (size_t q = 0; q < snet_size(n, 2); ++q) n0.p[q] = NAN;
            for (int e = 0; e < K; ++e) n0.p[net_entry(&n0, e)] = e == k ? 1.0 : 0.0;
            snet_step(p, pass, &n0, &n1, ring_tmp);
            for (int r = 0; r < K; ++r) {
                double x = n1.p[net_entry(&n1, r)];
                bad |= !isfinite(x);
                step1[r * K + k] = x;
            }
            snet_step(p, 1, &n1, &n2, ring_tmp);
            for (int r = 0; r < CCS_NET45; ++r) {
                double x = n2.p[snet_index(&n2, 0, net45_pos[r][0], net45_pos[r][1])];
                bad |= !isfinite(x);
                two[r * K + k] = x;
            }
        }
    }
    return bad ? -1 : 0;
}

const signed char ccs__cell_points[4][4][16] = {
    {{-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1},
     {-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1},
     {0,1,2,3,5,6,7,8,12,13,14,15,19,20,21,22},
     {1,2,3,4,6,7,8,9,13,14,15,16,20,21,22,23}},
    {{-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1},
     {-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1,-1},
     {5,6,7,8,12,13,14,15,19,20,21,22,26,27,28,29},
     {6,7,8,9,13,14,15,16,20,21,22,23,27,28,29,30}},
    {{10,11,12,13,17,18,19,20,24,25,26,27,31,32,33,34},
     {11,12,13,14,18,19,20,21,25,26,27,28,32,33,34,35},
     {12,13,14,15,19,20,21,22,26,27,28,29,33,34,35,36},
     {13,14,15,16,20,21,22,23,27,28,29,30,34,35,36,37}},
    {{17,18,19,20,24,25,26,27,31,32,33,34,38,39,40,41},
     {18,19,20,21,25,26,27,28,32,33,34,35,39,40,41,42},
     {19,20,21,22,26,27,28,29,33,34,35,36,40,41,42,43},
     {20,21,22,23,27,28,29,30,34,35,36,37,41,42,43,44}}
};
