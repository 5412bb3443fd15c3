"""The linear systems of the Rosenbrock–W integrator, W u = r with W = d I − J (d = 1/(hγ)), compiled.

The first nq rows of J are exactly [0 I 0] (q̇ = v, see ``system.jacobian``), so those equations give
u_v = d u_q − r_q without a solve. Substituting it leaves N − nq unknowns (u_q and the rest s: drive
and bearing states):

    [(d I − J_vv) − J_vq / d] u_q − (J_vs / d) u_s = r_v / d + r_q − J_vv r_q / d      (v rows, ÷ d)
    (−J_sq − d J_sv) u_q + (d I − J_ss) u_s = r_s − J_sv r_q                          (s rows)

For the turbocharger (16 rotor coordinates, 50 states) that is a 34×34 instead of a 50×50 factorisation,
a third of the work. The v rows are divided by d so that both blocks scale like d and partial pivoting
compares like with like.
"""

from __future__ import annotations

from numba import njit


@njit(cache=True)
def lu_factor(a, piv, m):
    """In-place LU with partial pivoting (Doolittle) of the leading m×m block; False if singular."""
    for k in range(m):
        p = k
        big = abs(a[k, k])
        for i in range(k + 1, m):
            if abs(a[i, k]) > big:
                big = abs(a[i, k])
                p = i
        piv[k] = p
        if big == 0.0:
            return False
        if p != k:
            for j in range(m):
                tmp = a[k, j]
                a[k, j] = a[p, j]
                a[p, j] = tmp
        inv = 1.0 / a[k, k]
        for i in range(k + 1, m):
            a[i, k] *= inv
            lik = a[i, k]
            if lik != 0.0:
                for j in range(k + 1, m):
                    a[i, j] -= lik * a[k, j]
    return True


@njit(cache=True)
def lu_solve(lu, piv, b, m):
    """Solve in place (b[:m]) with factors from lu_factor."""
    for k in range(m):
        p = piv[k]
        if p != k:
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
    for i in range(m):
        s = b[i]
        for j in range(i):
            s -= lu[i, j] * b[j]
        b[i] = s
    for i in range(m - 1, -1, -1):
        s = b[i]
        for j in range(i + 1, m):
            s -= lu[i, j] * b[j]
        b[i] = s / lu[i, i]


@njit(cache=True)
def w_factor(jac, d, nq, lu, piv):
    """Build and factor the reduced W (leading (N − nq)² block of lu); False if singular."""
    N = jac.shape[0]
    m = N - nq
    di = 1.0 / d
    for a in range(nq):
        r = nq + a
        for b in range(nq):
            lu[a, b] = -jac[r, nq + b] - jac[r, b] * di
        lu[a, a] += d
        for b in range(nq, m):
            lu[a, b] = -jac[r, nq + b] * di
    for a in range(nq, m):
        r = nq + a
        for b in range(nq):
            lu[a, b] = -jac[r, b] - d * jac[r, nq + b]
        for b in range(nq, m):
            lu[a, b] = -jac[r, nq + b]
        lu[a, a] += d
    return lu_factor(lu, piv, m)


@njit(cache=True)
def w_solve(jac, d, nq, lu, piv, r, work):
    """Solve W u = r in place (r becomes u) with the factors of w_factor; work: N − nq scratch."""
    N = jac.shape[0]
    m = N - nq
    di = 1.0 / d
    for a in range(nq):
        row = nq + a
        s = r[row] * di + r[a]
        for b in range(nq):
            s -= jac[row, nq + b] * r[b] * di
        work[a] = s
    for a in range(nq, m):
        row = nq + a
        s = r[row]
        for b in range(nq):
            s -= jac[row, nq + b] * r[b]
        work[a] = s
    lu_solve(lu, piv, work, m)
    for a in range(nq):
        r[nq + a] = d * work[a] - r[a]
        r[a] = work[a]
    for a in range(nq, m):
        r[nq + a] = work[a]
