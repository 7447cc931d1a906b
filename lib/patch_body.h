/* One patch from its 2n+8 control points (docs/scheme.md §2 order) and a table's
 * data (docs/scheme.md §3, §4, §9; Stam 1998 for the eigen-basis method), written
 * once for the core's double compilation (patch_eval.c) and its float one
 * (patch_evalf.c, real=float builds). Included after eval_kernels.h, in
 * whatever ccsk_real that file was compiled for. */
#ifndef CCS_PATCH_BODY_H
#define CCS_PATCH_BODY_H

/* docs/scheme.md §2 order of a valence-4 net -> index in the 4x4 grid (row-major in
 * v, grid (-1..2)^2). */
static const unsigned char ccsk_regular_grid[16] = {5, 6, 9, 4, 1, 10, 8, 0, 2, 3, 7, 11, 15, 14, 13, 12};

CCSK_FN int ccsk_uv_ok(ccsk_real u, ccsk_real v)
{
    return u >= CCSK_K(0.0) && u <= CCSK_K(1.0) && v >= CCSK_K(0.0) && v <= CCSK_K(1.0);
}

/* Evaluates valence n (4: td unused) with table data td (lambda | proj |
 * phi45 | w1, K = 2n+8, L = lambda_max) at (u,v) in [0,1]^2: out[18]
 * (or NULL) P, Su, Sv, Suu, Suv, Svv; nrm[3] (or NULL) the unit normal.
 * c: scratch of 3K reals. */
CCSK_FN ccs_status ccsk_patch_eval(int n, const ccsk_real *td, ccsk_real L, const ccsk_real *ctrl, ccsk_real u,
                                   ccsk_real v, ccsk_real *out, ccsk_real *nrm, ccsk_real *c)
{
    ccsk_real res[18];
    if (n == 4) {
        ccsk_real pts[48];
        for (int k = 0; k < 16; ++k) memcpy(pts + 3 * ccsk_regular_grid[k], ctrl + 3 * k, sizeof(ccsk_real) * 3);
        ccsk_bspline16(pts, u, v, CCS_WANT_P | CCS_WANT_D1 | CCS_WANT_D2, res);
        if (nrm) { ccsk_cross3(res + 3, res + 6, nrm); ccsk_normalize3(nrm); }
        if (out) memcpy(out, res, sizeof res);
        return ccs_status_ok;
    }
    int K = CCS_NET_SIZE(n);
    if (u == CCSK_K(0.0) && v == CCSK_K(0.0)) {
        /* The limit point and the limit normal c_1 x c_2 (docs/scheme.md §9). */
        ccsk_coefficients(K, td + K, ctrl, c);
        memset(res, 0, sizeof res);
        memcpy(res, c, sizeof(ccsk_real) * 3);
        if (nrm) { ccsk_cross3(c + 3, c + 6, nrm); ccsk_normalize3(nrm); }
        if (out) memcpy(out, res, sizeof res);
        return ccs_status_ok_corner;
    }
    int cu, cv;
    ccsk_real s, tt, dir[3];
    int m = ccsk_locate(u, v, &cu, &cv, &s, &tt);
    if (m == 1) {
        const ccsk_real *w1 = td + K + (size_t)K * K + 45u * K;
        ccsk_real net[3 * CCS_NET45];
        const signed char *idx = ccs__cell_points[cv][cu];
        memset(net, 0, sizeof net);
        for (int k = 0; k < 16; ++k) {
            const ccsk_real *row = w1 + (size_t)idx[k] * K;
            ccsk_real *p = net + 3 * idx[k];
            for (int q = 0; q < K; ++q) {
                p[0] += row[q] * ctrl[3 * q];
                p[1] += row[q] * ctrl[3 * q + 1];
                p[2] += row[q] * ctrl[3 * q + 2];
            }
        }
        ccsk_ev_net45(net, 1, cu, cv, s, tt, CCS_WANT_P | CCS_WANT_D1 | CCS_WANT_D2, res, dir);
    } else {
        ccsk_coefficients(K, td + K, ctrl, c);
        ccsk_ev_deep(K, L, td, td + K + (size_t)K * K, c, m, cu, cv, s, tt, CCS_WANT_P | CCS_WANT_D1 | CCS_WANT_D2,
                     res, dir);
    }
    if (nrm) { memcpy(nrm, dir, sizeof dir); ccsk_normalize3(nrm); }
    if (out) memcpy(out, res, sizeof res);
    return ccs_status_ok;
}

#endif
