"""Compiled kernels of the Text S5 model, part 4: the step of a stiff integrator, the Rosenbrock-W method ROS34PW2.

The step and its Jacobian upkeep only: step-size control (with the predictive limit below), sampling
and the tip-over event are the driver's (``kernel_integrate.integrate``).  Import through ``kernels``
(which places numba's cache by a hash of every kernel source file).

ROS34PW2 (Rang & Angermann, "New Rosenbrock W-methods of order 3 for partial differential algebraic
equations of index 1", BIT Numer. Math. 45 (2005) 761-787): 4 stages, order 3 with an embedded
order-2 solution, L-stable and stiffly accurate, and a *W-method*: it keeps order 3 with any matrix in
place of the Jacobian.  The coefficients (α, Γ, b, b̂ and the third-order dense output) are the ones
PETSc registers as ``TSROSWRA34PW2`` (src/ts/impls/rosw/rosw.c); ``ros34pw2()`` holds them and the
order tests in tests/physics/dynamics/test_dynamics_stiff.py check them.

Why a W-method here: without wing added mass, the light wing's pitch about its hinge is damped by
quadratic water drag through a tiny inertia, so explicit RK45 is held to steps far below what
accuracy needs.  Being a W-method, the finite-difference Jacobian of ``kernel_loads.rhs`` (20 extra
right-hand sides) is kept over many steps: refreshed every ``JAC_EVERY`` accepted steps, after a step
that gave no finite result, and after a rejected step when it is ``REJECT_REFRESH_AGE`` or more accepted
steps old (most rejections here follow a step grown too far, not a stale Jacobian: refreshing at every
rejection cost the paper model's screening about a fifth more CPU over 16 sampled sets); the 20x20
iteration matrix is refactorised (LU, partial pivoting) each step, which costs far less than one
right-hand side.

The explicit time dependence (the drive) enters through ∂f/∂t: autonomising with t as a state, the
approximate Jacobian gets a t column (``rhs_and_rate``'s exact ∂f/∂t, fresh at every step: one more
triangular solve with the factor of D) and a zero t row, which puts every stage at t + α_i h exactly.
A zero t column would also be a W-method of order 3, but a poor one here: the hinge's fast mode
(eigenvalues near -7000 /s) is driven through the stroke, and with the drive's rate left out the error
estimate of the hinge rate held the step to ~0.2 ms at rtol 1e-2; with it a run takes about a third
of the right-hand sides, at better accuracy (tests/physics/dynamics/test_dynamics_stiff.py).  The driver's step-size control
adds Gustafsson's predictive limit (Hairer & Wanner II, eq. IV.8.21) for this method, which cuts the
rejected steps.

The step is in the transformed variables of Hairer & Wanner (Solving ODEs II, sec. IV.7, eq. 7.25):
u_i = Σ_j Γ_ij k_j, so each stage is one solve with (I/(hγ) - J) and no Jacobian-vector product.
"""
from __future__ import annotations

import numpy as np

from .._numba import njit
from .kernel_loads import rhs

JAC_EVERY = 20  # accepted steps between Jacobian refreshes
REJECT_REFRESH_AGE = 10  # a rejected step refreshes a Jacobian at least this many accepted steps old
ERROR_ORDER = 2   # order of the embedded solution whose difference is the error estimate
FAC_MAX = 5.0     # the largest step growth


def ros34pw2():
    """ROS34PW2 in transformed variables, and the Jacobian refresh interval: (A, C, M, E, P, alpha, gamma, jac_every).

    A (4, 4): stage arguments Y_i = y + Σ_j A_ij u_j; C (4, 4): the right-hand side of stage i is
    f(Y_i) + Σ_j C_ij u_j / h; M (4,): y_new = y + Σ M_i u_i; E (4,): the error Σ E_i u_i (order 3
    minus embedded order 2); P (4, 3): dense output y(t + θh) = y + Σ_i u_i Σ_j P_ij θ^(j+1);
    alpha (4,): stage times t + alpha_i h; gamma: the diagonal of Γ.
    """
    g = 4.3586652150845900e-01
    alpha = np.array([[0.0, 0.0, 0.0, 0.0],
                      [8.7173304301691801e-01, 0.0, 0.0, 0.0],
                      [8.4457060015369423e-01, -1.1299064236484185e-01, 0.0, 0.0],
                      [0.0, 0.0, 1.0, 0.0]])
    Gam = np.array([[g, 0.0, 0.0, 0.0],
                    [-8.7173304301691801e-01, g, 0.0, 0.0],
                    [-9.0338057013044082e-01, 5.4180672388095326e-02, g, 0.0],
                    [2.4212380706095346e-01, -1.2232505839045147e+00, 5.4526025533510214e-01, g]])
    b = np.array([2.4212380706095346e-01, -1.2232505839045147e+00, 1.5452602553351020e+00, 4.3586652150845900e-01])
    bhat = np.array([3.7810903145819369e-01, -9.6042292212423178e-02, 5.0000000000000000e-01,
                     2.1793326075422950e-01])
    # dense output of PETSc's TSROSWRA34PW2: B_i(θ) = Σ_j binterp[i, j] θ^(j+1), B_i(1) = b_i
    binterp = np.array([[1.0564298455794094, -1.3864882699759573, 0.5721822314575016],
                        [2.296429974281067, -8.262611700275677, 4.742931142090097],
                        [-1.307599564525376, 7.250979895056055, -4.398120075195578],
                        [-1.045260255335102, 2.398120075195581, -0.9169932983520199]])
    Gi = np.linalg.inv(Gam)
    A = alpha @ Gi
    C = np.diag(np.diag(Gi)) - Gi
    M = b @ Gi
    E = (b - bhat) @ Gi
    P = Gi.T @ binterp
    return (np.ascontiguousarray(A), np.ascontiguousarray(C), np.ascontiguousarray(M), np.ascontiguousarray(E),
            np.ascontiguousarray(P), np.ascontiguousarray(alpha.sum(axis=1)), g, JAC_EVERY)


@njit(cache=True)
def _lu(Mat, piv):
    """In-place LU with partial pivoting of a square matrix; False if it is singular."""
    n = Mat.shape[0]
    for k in range(n):
        p = k
        big = abs(Mat[k, k])
        for i in range(k + 1, n):
            if abs(Mat[i, k]) > big:
                big = abs(Mat[i, k])
                p = i
        if not big > 0.0:
            return False
        piv[k] = p
        if p != k:
            for j in range(n):
                tmp = Mat[k, j]
                Mat[k, j] = Mat[p, j]
                Mat[p, j] = tmp
        inv = 1.0 / Mat[k, k]
        for i in range(k + 1, n):
            m = Mat[i, k] * inv
            Mat[i, k] = m
            if m != 0.0:
                for j in range(k + 1, n):
                    Mat[i, j] -= m * Mat[k, j]
    return True


@njit(cache=True)
def _lu_solve(LU, piv, b):
    """Solve with the factors of ``_lu`` in place of ``b``."""
    n = LU.shape[0]
    for k in range(n):
        p = piv[k]
        if p != k:
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
    for i in range(n):
        s = b[i]
        for j in range(i):
            s -= LU[i, j] * b[j]
        b[i] = s
    for i in range(n - 1, -1, -1):
        s = b[i]
        for j in range(i + 1, n):
            s -= LU[i, j] * b[j]
        b[i] = s / LU[i, i]


@njit(cache=True)
def _jacobian(t, y, f, c, rs, chords, M6, thresh, J):
    """Forward-difference Jacobian of ``rhs`` into J; the rows dq/dt = q̇ are exact (0 | I)."""
    n = y.size
    half = n // 2
    yp = y.copy()
    for j in range(n):
        dj = 1.4901161193847656e-08 * max(abs(y[j]), thresh[j])
        yp[j] = y[j] + dj
        dj = yp[j] - y[j]
        fp = rhs(t, yp, c, rs, chords, M6)
        yp[j] = y[j]
        for i in range(half, n):
            J[i, j] = (fp[i] - f[i]) / dj
    for i in range(half):
        for j in range(n):
            J[i, j] = 0.0
        J[i, half + i] = 1.0


@njit(cache=True)
def dense(y, U, P, x):
    """y + Σ_i U_i Σ_j P_ij x^(j+1)."""
    out = y.copy()
    ns = U.shape[0]
    for st in range(ns):
        w = 0.0
        xp = x
        for j in range(P.shape[1]):
            w += P[st, j] * xp
            xp *= x
        for i in range(y.size):
            out[i] += w * U[st, i]
    return out


@njit(cache=True)
def step(t, y, f, ft, hh, U, J, W, piv, ut, Ys, r, c, rs, chords, M6, RA, RC, RM, RE, ralpha, rgamma):
    """One ROS34PW2 step of size ``hh`` from (t, y), f = f(t, y), ft = ∂f/∂t there, with the approximate
    Jacobian J: (ok, y_new, error estimate, right-hand sides used).  ok is False when the iteration matrix
    I/(hγ) - J is singular.  The stage increments are left in U (4, n) for :func:`dense`; the error
    estimate is the work array ``r``."""
    n = y.size
    ns = RM.size
    nfev = 0
    d = 1.0 / (hh * rgamma)
    for i in range(n):
        for j in range(n):
            W[i, j] = -J[i, j]
        W[i, i] += d
    if not _lu(W, piv):
        return False, y, r, nfev
    for s in range(ns):
        # the time row of the autonomised system (t' = 1, a zero Jacobian row): its stage
        # increment ut[s] carries ∂f/∂t into the stage solve
        acc_t = 1.0
        for j in range(s):
            acc_t += RC[s, j] * ut[j] / hh
        ut[s] = hh * rgamma * acc_t
        if s == 0:
            for i in range(n):
                r[i] = f[i] + ft[i] * ut[s]
        else:
            for i in range(n):
                acc = y[i]
                for j in range(s):
                    acc += RA[s, j] * U[j, i]
                Ys[i] = acc
            fs = rhs(t + ralpha[s] * hh, Ys, c, rs, chords, M6)
            nfev += 1
            for i in range(n):
                acc = fs[i] + ft[i] * ut[s]
                for j in range(s):
                    acc += RC[s, j] * U[j, i] / hh
                r[i] = acc
        _lu_solve(W, piv, r)
        for i in range(n):
            U[s, i] = r[i]
    y_new = y.copy()
    for i in range(n):
        acc = 0.0
        ea = 0.0
        for s in range(ns):
            acc += RM[s] * U[s, i]
            ea += RE[s] * U[s, i]
        y_new[i] += acc
        r[i] = ea
    return True, y_new, r, nfev


# Jacobian upkeep: ``jac`` = [fresh (J evaluated at the current (t, y)), age (accepted steps since)];
# each function returns the right-hand sides it used.


@njit(cache=True)
def jacobian_start(t, y, f, atol, rtol, thresh, J, jac, c, rs, chords, M6):
    """The first Jacobian, at the start, and the difference thresholds of ``_jacobian``."""
    for i in range(y.size):
        thresh[i] = max(atol[i] / rtol, 1e-8)
    _jacobian(t, y, f, c, rs, chords, M6, thresh, J)
    jac[0] = 1
    jac[1] = 0
    return y.size


@njit(cache=True)
def jacobian_after_reject(finite, t, y, f, thresh, J, jac, c, rs, chords, M6):
    """After a rejected step: refresh a stale Jacobian when the step gave no finite result, or when it is
    ``REJECT_REFRESH_AGE`` or more accepted steps old."""
    if jac[0] == 0 and (not finite or jac[1] >= REJECT_REFRESH_AGE):
        _jacobian(t, y, f, c, rs, chords, M6, thresh, J)
        jac[0] = 1
        jac[1] = 0
        return y.size
    return 0


@njit(cache=True)
def jacobian_after_advance(more, t, y, f, thresh, J, jac, jac_every, c, rs, chords, M6):
    """After the driver has moved to the accepted step's end: refresh every ``jac_every`` accepted steps
    (``more``: the run goes on)."""
    jac[1] += 1
    jac[0] = 0
    if jac[1] >= jac_every and more:
        _jacobian(t, y, f, c, rs, chords, M6, thresh, J)
        jac[0] = 1
        jac[1] = 0
        return y.size
    return 0
