"""The direct Reynolds film behind the common flat-array film signature.

``direct.reynolds_film`` keeps its parameters and warm-start fields in tuples of arrays; a bearing kernel
that holds several films of any model passes every film's data as flat float64 slices. This module packs
both tuples into flat arrays once and rebuilds the same arrays as views inside the compiled call, so the
solver runs unchanged on memory the bearing owns (warm starts persist between calls).

    prm_flat: [header (N_HDR) | fp | cos θ | sin θ | ζ | axial grooves | circ. grooves | holes | map | roughness]
    ws_flat:  [P | G | MOLD | H | Ht | HB | AE | AN | CE | TA | TB | ID | RR | SW | PREF | GREF (m×n each) |
               F (2×m×n) | aux | red-black scratch | mask (int8)]
"""

from __future__ import annotations

import numpy as np
from numba import njit

from turbobearing.film.direct import (
    A_ALPHA_IN, A_ALPHA_OUT, A_CALLS, A_HITS, A_MEMO, A_NEAR, A_NEAR_SWEEPS, A_REFINE, A_SCALED, A_SWEEPS, F_TOL_FAR, N_AUX,
    pack_reynolds, reynolds_film,
)
from turbobearing.film.reynolds import rb_scratch_size

H_N, H_M, H_NAG, H_NCG, H_NSH, H_MH, H_NH, H_NFP, H_NROUGH = range(9)
N_HDR = 9
_N_FIELDS = 16  # m×n float fields before F


def pack_reynolds_flat(geometry, grid, **kw):
    """(prm_flat, ws_flat) for ``reynolds_film_flat``; keywords as ``direct.pack_reynolds``."""
    prm, ws = pack_reynolds(geometry, grid, **kw)
    fp, cos_t, sin_t, zeta, ag, cg, sh, hmap, rough = prm
    hdr = np.array([cos_t.size, zeta.size, ag.shape[0], cg.shape[0], sh.shape[0], hmap.shape[0], hmap.shape[1] if hmap.ndim == 2 else 0,
                    fp.size, rough.size], dtype=float)
    prm_flat = np.concatenate([hdr, fp, cos_t, sin_t, zeta, ag.ravel(), cg.ravel(), sh.ravel(), hmap.ravel(), rough])
    n, m = cos_t.size, zeta.size
    mask_words = -(-m * n // 8)  # int8 mask stored in whole float64 words
    ws_flat = np.zeros(_N_FIELDS * m * n + 2 * m * n + N_AUX + rb_scratch_size(n, m) + mask_words)
    ws_flat[m * n:2 * m * n] = 1.0  # fill ratio: a full film to start from
    return prm_flat, ws_flat


@njit(cache=True, nogil=True)
def _views(prm, ws):
    n = int(prm[H_N])
    m = int(prm[H_M])
    nag = int(prm[H_NAG])
    ncg = int(prm[H_NCG])
    nsh = int(prm[H_NSH])
    mh = int(prm[H_MH])
    nh = int(prm[H_NH])
    k = N_HDR
    fp = prm[k:k + int(prm[H_NFP])]
    k += int(prm[H_NFP])
    cos_t = prm[k:k + n]
    k += n
    sin_t = prm[k:k + n]
    k += n
    zeta = prm[k:k + m]
    k += m
    ag = prm[k:k + 7 * nag].reshape((nag, 7))
    k += 7 * nag
    cg = prm[k:k + 2 * ncg].reshape((ncg, 2))
    k += 2 * ncg
    sh = prm[k:k + 4 * nsh].reshape((nsh, 4))
    k += 4 * nsh
    hmap = prm[k:k + mh * nh].reshape((mh, nh))
    k += mh * nh
    rough = prm[k:k + int(prm[H_NROUGH])]
    mn = m * n
    f = [ws[i * mn:(i + 1) * mn].reshape((m, n)) for i in range(_N_FIELDS)]
    k = _N_FIELDS * mn
    F = ws[k:k + 2 * mn].reshape((2, m, n))
    k += 2 * mn
    aux = ws[k:k + N_AUX]
    k += N_AUX
    nrb = rb_scratch_size(n, m)
    rb = ws[k:k + nrb]
    k += nrb
    mask = ws[k:].view(np.int8)[:mn].reshape((m, n))
    prm_t = (fp, cos_t, sin_t, zeta, ag, cg, sh, hmap, rough)
    ws_t = (f[0], f[1], f[2], f[3], f[4], f[5], mask, f[6], f[7], f[8], f[9], f[10], f[11], f[12], F, aux, f[13], rb,
            f[14], f[15])
    return prm_t, ws_t


@njit(cache=True, nogil=True)
def reynolds_film_flat(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm, ws, out):
    """``direct.reynolds_film`` on flat arrays from ``pack_reynolds_flat`` (common film signature)."""
    prm_t, ws_t = _views(prm, ws)
    reynolds_film(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm_t, ws_t, out)


@njit(cache=True, nogil=True)
def set_member_angles_flat(prm, ws, alpha_in, alpha_out):
    """Rotation angles of the inner and outer member (where their grooves and holes are)."""
    n = int(prm[H_N])
    m = int(prm[H_M])
    k = (_N_FIELDS + 2) * m * n
    ws[k + A_ALPHA_IN] = alpha_in
    ws[k + A_ALPHA_OUT] = alpha_out


def _aux_offset(prm):
    n = int(prm[H_N])
    m = int(prm[H_M])
    return (_N_FIELDS + 2) * m * n


_COUNTERS = (A_CALLS, A_SWEEPS, A_HITS, A_NEAR, A_NEAR_SWEEPS, A_REFINE, A_SCALED)


def solver_counters(prm, ws):
    """(calls, sweeps, memo hits, near calls solved, their sweeps, reference refinements, near calls scaled)
    the kernel has counted in this workspace (cumulative; ``reset_counters``; near calls: ``direct``'s
    "Two tolerances")."""
    k = _aux_offset(prm)
    return tuple(int(ws[k + a]) for a in _COUNTERS)


def reset_counters(prm, ws):
    k = _aux_offset(prm)
    for a in _COUNTERS:
        ws[k + a] = 0.0


def far_tolerance_index():
    """Index in a flat parameter vector of ``tol_far`` (``direct.pack_reynolds``)."""
    return N_HDR + F_TOL_FAR


def memo_flag_offset(prm):
    """Index in the flat workspace of the memo flag (0.0 forces the next call to solve)."""
    return _aux_offset(prm) + A_MEMO
