"""Fast Newmark-beta: the same steps as :mod:`rotorlab.newmark`, rearranged and compiled with numba.

What makes it fast (each measured in ``benchmarks/newmark.py``):

1. **The linear part is factored once per run.** Written in the new acceleration,
   a Newmark step reads ``S a_{n+1} = f(t_{n+1}) + P F(u) - C v~ - K q~`` with
   ``S = M + gamma dt C + beta dt^2 K``. ``S`` does not change, so the run
   precomputes ``S^-1 [K | C]`` (one stacked ``n x 2n`` matrix-vector product per
   step), ``S^-1`` times the static load and the two unbalance columns, and
   ``W = S^-1 P``.
2. **Newton runs on the bearings only.** The contact forces depend only on the
   shaft-minus-ring displacements ``u = D q`` (2 per bearing, 4 for the paper's
   rotor; ``P = D^T`` spreads a force on the shaft and its reaction on the ring).
   With ``a_lin = S^-1 (f - C v~ - K q~)`` the step is the small nonlinear system

       u = u~ + beta dt^2 (D a_lin + D W F(u)),   Jacobian  I + beta dt^2 (D W) K_c(u),

   a 4 x 4 solve per iteration; the full acceleration follows as ``a_lin + W F``.
   This is the Schur complement of the full Newton system onto the contact DOFs,
   so it converges to the same root. Newton starts from forces extrapolated from
   the last three steps and stops on the residual: about two contact evaluations
   and one 4 x 4 solve per step.
3. **No trigonometry in the loop.** The ball angles advance by a rotation
   recurrence ``(c, s) <- (c cos h - s sin h, s cos h + c sin h)``, reset exactly
   from the time once per revolution; the unbalance phase ``Omega t`` comes from a
   one-revolution table (``Omega dt = 2 pi / steps_per_rev`` exactly).
4. **One kernel, written out.** The whole step loop is one function with no
   helper that takes an array. Numba reference-counts every array handed to a
   helper, even one it inlines; in this loop those atomic counts cost about
   30 % of the time (seen with ``perf``), so the loop body reads as the
   sequence of steps, each headed by a comment, and calls only
   :func:`rotorlab.bearing.contact_kernel_row`, which LLVM inlines without
   counts. The predicted state is addressed through the two halves ``xq, xv``
   of ``x = [q~; v~]``, so that no index can be negative and the loops vectorise.
5. **Compiled for the small sizes.** No allocation in the step loop; the
   ``n x 2n`` product takes seven rows at a time so that each load of the state
   serves seven rows; the kernel and the contact law may reassociate and
   contract (``fastmath`` without ``nnan``: the NaN checks stay valid). Kernels
   are cached on disk (``@njit(cache=True)``; ``NUMBA_CACHE_DIR`` is set by the
   Makefile).
6. **Bounded chunks.** Compiled code does not see Ctrl-C, so the run returns to
   Python every :data:`CHUNK_STEPS` steps (whole revolutions; 256 revolutions, about
   0.1 s, for the paper's rotor at 256 steps), carrying its state across the cut
   exactly: the result is bitwise that of one unbroken call. The kernel is called with
   every argument by name, so that two of its 38 cannot swap silently (3-9 us more per
   call than by position, measured on 2026-12-16). A cut costs about 11 us
   (0.013 % of a chunk) and Ctrl-C then acts within 0.05-0.07 s instead of at the
   end of the run (``benchmarks/newmark.py``).
7. **The Lyapunov exponent in the same loop.** The kernel can carry tangent vectors: each
   follows the linearisation of the very step the run takes (the condensed equation above with
   the contact tangent at Newton's root: one more ``n x 2n`` product and a 4 x 4 solve per
   vector and step, no Newton iteration), and is renormalised at the end of every revolution
   (:func:`lyapunov_growth`). That is the two-trajectory estimate of
   :func:`rotorlab.chaos.largest_lyapunov` for an infinitesimal separation, with no second
   nonlinear run and no Python work per revolution. The readable estimator, one
   :func:`rotorlab.simulate` call per revolution for each of two trajectories, stays as
   ``rotor_lyapunov(..., estimator="reference")``; the tests check that both give the same
   exponent, and ``benchmarks/book_build.py`` times them. The tangent step is ordered for the
   processor: the linear parts ``-S^-1 (K dq~ + C dv~)`` need no contact tangent, so they are
   computed before Newton (two vectors at a time, each load of ``A`` serving both), where the
   processor overlaps them with Newton's chain of dependent steps; after Newton, one LU
   factorisation of ``I + beta dt^2 (D W) K_c`` serves every vector. For two bearings (``m = 4``,
   the paper's rotor) the factorisation, the solves and ``dF`` are written in scalars, and the
   spread ``S^-1 P dF`` and the corrector are one pass over the DOFs per vector. That
   elimination exchanges no rows and is kept only when every multiplier is at most 1 in size,
   which is exactly when partial pivoting would exchange none; otherwise the generic loops, which
   serve any number of bearings, take the step. Together these cut the tangent run's CPU time by
   about a sixth (0.60 -> 0.50 us a step with two vectors, 28 DOFs; measured on 2026-12-20).

Examples
--------
>>> import numpy as np
>>> from rotorlab.newmark import oscillator_equations, RecordPlan
>>> eom = oscillator_equations(mass=1.0, damping=0.0, stiffness=1.0)
>>> plan = RecordPlan(n_steps=100, start=0, decimate=1, steps_per_rev=100, first_rev=0)
>>> out = newmark_fast(eom, np.array([1.0]), np.array([0.0]), 0.0, 2 * np.pi / 100, plan)
>>> round(float(out.q[0]), 6)
0.999998
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import _checks
from .bearing import contact_kernel_row
from ._checks import check_newmark_parameters
from ._errors import ConvergenceError
from .operating_point import DEFAULT_BETA, DEFAULT_GAMMA
from .newmark import NEWTON_MAX_ITER, NEWTON_RTOL, NewmarkOutput, RecordPlan, initial_acceleration


@njit(cache=True)
def _reset_balls(cos_b, sin_b, n_balls, cage0, cage_speed, t):
    """Exact ball angles ``cage0 + omega_cage t + 2 pi j / N_b`` (once per revolution)."""
    for k in range(n_balls.shape[0]):
        base = cage0[k] + cage_speed[k] * t
        for j in range(n_balls[k]):
            th = base + 2.0 * math.pi * j / n_balls[k]
            cos_b[k, j] = math.cos(th)
            sin_b[k, j] = math.sin(th)


def _make_newmark_kernel(tangents: bool):
    """The step loop, compiled twice from one source: without tangent vectors (``tangents`` False,
    the loop every run uses; the tangent blocks are compiled out, so they cost it nothing) and with
    them (:func:`lyapunov_growth`). ``tangents`` is a constant of the closure, which numba folds."""

    @njit(cache=True, fastmath={"reassoc", "contract"})
    def newmark_kernel(q, v, a, A, g, uc, us, W, Wuu, shaft, ring, n_balls, stiffness, clearance,
                       cage0, cage_speed, cos_tab, sin_tab, dt, beta, gamma, step0, n_end, steps_per_rev,
                       rec_dofs, start, decimate, first_rev, q_rec, v_rec, q_rev, v_rev, newton_rtol,
                       max_iter, F, F_old, F_old2, counters, T, Ta, growth, cos_b, sin_b):
        """Integrate steps ``step0 ... n_end - 1`` in place; returns ``(status, step, residual, newton_max,
        newton_total)``.

        ``status`` is 0 on success, 1 if Newton did not converge, 2 if the state is
        not finite, 3 if a tangent vector became zero or not finite.

        Tangent vectors (for the Lyapunov exponent; none in a plain run): each row of ``T``
        (shape ``(k, 2n)``, ``[dq; dv]``) with its acceleration ``Ta[t]`` is advanced by the
        linearisation of the same step about the computed one (the condensed equation with the
        contact tangent at Newton's root). At the end of every revolution each is renormalised
        to length 1 in ``(dq, dv / Omega)`` and the log of its length goes to
        ``growth[t, revolution]``. Array shapes: ``A (n, 2n)`` (``S^-1 [K | C]``), ``W (m, n)``
        (``W[k] = S^-1 P e_k``), ``Wuu (m, m)``, ``shaft, ring (n_b, 2)``, ``m = 2 n_b``.

        A run is cut into chunks of any number of steps; what one chunk hands to the next lives
        in the arrays ``q, v, a``, the contact forces of the last three steps ``F, F_old,
        F_old2`` (computed from the initial state when ``step0 == 0``), ``counters =
        [countdown, row]`` of the continuous record, and the ball angles ``cos_b, sin_b``
        (shape ``(n_b, max balls)``: set exactly from the time at the start of every
        revolution, rotated step by step within one), so any cut gives bitwise the same run.
        """
        n = q.shape[0]
        nb = n_balls.shape[0]
        m = 2 * nb
        bdt2 = beta * dt * dt
        h1 = dt * dt * (0.5 - beta)
        h2 = dt * (1.0 - gamma)
        gdt = gamma * dt
        # work arrays, allocated once
        x = np.empty(2 * n)          # [q~; v~]
        xq = x[:n]
        xv = x[n:]
        al = np.empty(n)
        ut = np.empty(m)
        alu = np.empty(m)
        u = np.empty(m)
        Kt = np.zeros((max(nb, 1), 3))
        R = np.empty(m)
        du = np.empty(m)
        J = np.empty((m, m))
        rot_c = np.empty(max(nb, 1))
        rot_s = np.empty(max(nb, 1))
        n_tan = T.shape[0]
        TX = np.empty((T.shape[0], 2 * n))
        TAL = np.empty((T.shape[0], n))
        trhs = np.empty(m)
        tdu = np.empty(m)
        tdF = np.empty(m)
        Jt = np.empty((m, m))
        piv = np.zeros(m, dtype=np.int64)
        tinv = np.empty(m)
        inv_speed = steps_per_rev * dt / (2.0 * math.pi)
        for k in range(nb):
            rot_c[k] = math.cos(cage_speed[k] * dt)
            rot_s[k] = math.sin(cage_speed[k] * dt)
        if step0 % steps_per_rev == 0:               # else the angles come from the last chunk
            _reset_balls(cos_b, sin_b, n_balls, cage0, cage_speed, step0 * dt)
        if step0 == 0:
            # contact forces of the initial state: the start of the Newton guesses
            for k in range(nb):
                for d in range(2):
                    u[2 * k + d] = q[shaft[k, d]] - q[ring[k, d]]
            for k in range(nb):
                fx, fy, kxx, kxy, kyy = contact_kernel_row(u[2 * k], u[2 * k + 1], cos_b, sin_b, k, n_balls[k],
                                                           stiffness[k], clearance[k])
                F[2 * k] = fx
                F[2 * k + 1] = fy
            for c in range(m):
                F_old[c] = F[c]
                F_old2[c] = F[c]
        clr = 0.0
        for k in range(nb):
            clr = max(clr, clearance[k])
        n_rec_dofs = rec_dofs.shape[0]
        newton_max = 0
        newton_total = 0
        phase = step0 % steps_per_rev   # step % steps_per_rev
        rev = step0 // steps_per_rev
        countdown = counters[0]     # steps until the next continuous sample
        row = counters[1]

        for step in range(step0, n_end):
            # ---- record the state after `step` steps
            if countdown == 0:
                for c in range(n_rec_dofs):
                    q_rec[row, c] = q[rec_dofs[c]]
                    v_rec[row, c] = v[rec_dofs[c]]
                row += 1
                countdown = decimate
            countdown -= 1
            if phase == 0 and rev >= first_rev:
                for c in range(n_rec_dofs):
                    q_rev[rev - first_rev, c] = q[rec_dofs[c]]
                    v_rev[rev - first_rev, c] = v[rec_dofs[c]]

            # ---- predictor x = [q~; v~]
            for i in range(n):
                xq[i] = q[i] + dt * v[i] + h1 * a[i]
                xv[i] = v[i] + h2 * a[i]
            # ---- time t_{n+1}: unbalance phase from the table, balls by rotation (exact once per rev)
            phase += 1
            if phase == steps_per_rev:
                phase = 0
                rev += 1
                _reset_balls(cos_b, sin_b, n_balls, cage0, cage_speed, (step + 1) * dt)
            else:
                for k in range(nb):
                    cr = rot_c[k]
                    sr = rot_s[k]
                    for j in range(n_balls[k]):
                        c0 = cos_b[k, j]
                        s0 = sin_b[k, j]
                        cos_b[k, j] = c0 * cr - s0 * sr
                        sin_b[k, j] = s0 * cr + c0 * sr
            cw = cos_tab[phase]
            sw = sin_tab[phase]
            # ---- linear part of the new acceleration: al = S^-1 (f - K q~ - C v~), seven rows at a time
            i = 0
            while i + 7 <= n:
                a0 = 0.0
                a1 = 0.0
                a2 = 0.0
                a3 = 0.0
                a4 = 0.0
                a5 = 0.0
                a6 = 0.0
                for j in range(2 * n):
                    xj = x[j]
                    a0 += A[i, j] * xj
                    a1 += A[i + 1, j] * xj
                    a2 += A[i + 2, j] * xj
                    a3 += A[i + 3, j] * xj
                    a4 += A[i + 4, j] * xj
                    a5 += A[i + 5, j] * xj
                    a6 += A[i + 6, j] * xj
                al[i] = a0
                al[i + 1] = a1
                al[i + 2] = a2
                al[i + 3] = a3
                al[i + 4] = a4
                al[i + 5] = a5
                al[i + 6] = a6
                i += 7
            while i < n:
                acc = 0.0
                for j in range(2 * n):
                    acc += A[i, j] * x[j]
                al[i] = acc
                i += 1
            for i in range(n):
                al[i] = g[i] + cw * uc[i] + sw * us[i] - al[i]

            # ---- tangent vectors, the part that needs no contact tangent: predictors and linear parts (here,
            #      before Newton, this arithmetic overlaps Newton's chain of dependent steps)
            if tangents and n_tan > 0:
                for t in range(n_tan):                          # predictors
                    for i in range(n):
                        TX[t, i] = T[t, i] + dt * T[t, n + i] + h1 * Ta[t, i]
                        TX[t, n + i] = T[t, n + i] + h2 * Ta[t, i]
                t = 0                                           # linear parts -S^-1 (K dq~ + C dv~): two vectors and
                while t < n_tan:                                # seven rows at a time, each load of A serving both
                    t2 = min(t + 1, n_tan - 1)
                    i = 0
                    while i + 7 <= n:
                        a0 = 0.0
                        a1 = 0.0
                        a2 = 0.0
                        a3 = 0.0
                        a4 = 0.0
                        a5 = 0.0
                        a6 = 0.0
                        b0 = 0.0
                        b1 = 0.0
                        b2 = 0.0
                        b3 = 0.0
                        b4 = 0.0
                        b5 = 0.0
                        b6 = 0.0
                        for j in range(2 * n):
                            xj = TX[t, j]
                            yj = TX[t2, j]
                            c0 = A[i, j]
                            c1 = A[i + 1, j]
                            c2 = A[i + 2, j]
                            c3 = A[i + 3, j]
                            c4 = A[i + 4, j]
                            c5 = A[i + 5, j]
                            c6 = A[i + 6, j]
                            a0 += c0 * xj
                            a1 += c1 * xj
                            a2 += c2 * xj
                            a3 += c3 * xj
                            a4 += c4 * xj
                            a5 += c5 * xj
                            a6 += c6 * xj
                            b0 += c0 * yj
                            b1 += c1 * yj
                            b2 += c2 * yj
                            b3 += c3 * yj
                            b4 += c4 * yj
                            b5 += c5 * yj
                            b6 += c6 * yj
                        TAL[t, i] = -a0
                        TAL[t, i + 1] = -a1
                        TAL[t, i + 2] = -a2
                        TAL[t, i + 3] = -a3
                        TAL[t, i + 4] = -a4
                        TAL[t, i + 5] = -a5
                        TAL[t, i + 6] = -a6
                        TAL[t2, i] = -b0
                        TAL[t2, i + 1] = -b1
                        TAL[t2, i + 2] = -b2
                        TAL[t2, i + 3] = -b3
                        TAL[t2, i + 4] = -b4
                        TAL[t2, i + 5] = -b5
                        TAL[t2, i + 6] = -b6
                        i += 7
                    while i < n:
                        acc = 0.0
                        acc2 = 0.0
                        for j in range(2 * n):
                            acc += A[i, j] * TX[t, j]
                            acc2 += A[i, j] * TX[t2, j]
                        TAL[t, i] = -acc
                        TAL[t2, i] = -acc2
                        i += 1
                    t += 2
            # ---- Newton on the bearings' relative displacements: u = u~ + beta dt^2 (D a_lin + Wuu F(u))
            if nb > 0:
                scale = clr
                for k in range(nb):
                    for d in range(2):
                        r_ = 2 * k + d
                        ut[r_] = xq[shaft[k, d]] - xq[ring[k, d]]
                        alu[r_] = al[shaft[k, d]] - al[ring[k, d]]
                        scale = max(scale, abs(ut[r_]))
                tol = newton_rtol * max(scale, 1e-9)
                # first guess: contact forces extrapolated (quadratically) from the last three steps
                for r_ in range(m):
                    acc = alu[r_]
                    for c in range(m):
                        acc += Wuu[r_, c] * (3.0 * F[c] - 3.0 * F_old[c] + F_old2[c])
                    u[r_] = ut[r_] + bdt2 * acc
                for c in range(m):
                    F_old2[c] = F_old[c]
                    F_old[c] = F[c]
                it = 0
                while True:
                    it += 1
                    for k in range(nb):
                        fx, fy, kxx, kxy, kyy = contact_kernel_row(u[2 * k], u[2 * k + 1], cos_b, sin_b, k,
                                                                   n_balls[k], stiffness[k], clearance[k])
                        F[2 * k] = fx
                        F[2 * k + 1] = fy
                        Kt[k, 0] = kxx
                        Kt[k, 1] = kxy
                        Kt[k, 2] = kyy
                    resid = 0.0
                    for r_ in range(m):
                        acc = alu[r_]
                        for c in range(m):
                            acc += Wuu[r_, c] * F[c]
                        R[r_] = ut[r_] + bdt2 * acc - u[r_]
                        resid = max(resid, abs(R[r_]))
                    if resid <= tol:
                        break
                    if not resid <= 1e300:            # NaN or inf
                        return 2, step + 1, resid, newton_max, newton_total
                    if it >= max_iter:
                        return 1, step + 1, resid, newton_max, newton_total
                    # Jacobian I + beta dt^2 Wuu Kt (dF/du = -Kt, in 2 x 2 blocks)
                    for r_ in range(m):
                        for k in range(nb):
                            w0 = Wuu[r_, 2 * k]
                            w1 = Wuu[r_, 2 * k + 1]
                            J[r_, 2 * k] = bdt2 * (w0 * Kt[k, 0] + w1 * Kt[k, 1])
                            J[r_, 2 * k + 1] = bdt2 * (w0 * Kt[k, 1] + w1 * Kt[k, 2])
                        J[r_, r_] += 1.0
                    # J du = R by Gaussian elimination (J is close to the identity: pivot only if needed)
                    for k in range(m):
                        if abs(J[k, k]) < 1e-3:
                            p = k
                            big = abs(J[k, k])
                            for i2 in range(k + 1, m):
                                if abs(J[i2, k]) > big:
                                    big = abs(J[i2, k])
                                    p = i2
                            for j in range(m):
                                tmp = J[k, j]
                                J[k, j] = J[p, j]
                                J[p, j] = tmp
                            tmp = R[k]
                            R[k] = R[p]
                            R[p] = tmp
                        inv = 1.0 / J[k, k]
                        for i2 in range(k + 1, m):
                            f = J[i2, k] * inv
                            for j in range(k + 1, m):
                                J[i2, j] -= f * J[k, j]
                            R[i2] -= f * R[k]
                    for k in range(m - 1, -1, -1):
                        acc = R[k]
                        for j in range(k + 1, m):
                            acc -= J[k, j] * du[j]
                        du[k] = acc / J[k, k]
                    for r_ in range(m):
                        u[r_] += du[r_]
                newton_max = max(newton_max, it)
                newton_total += it
                # full acceleration: a = a_lin + S^-1 P F
                for c in range(m):
                    fc = F[c]
                    for i in range(n):
                        al[i] += W[c, i] * fc

            # ---- tangent vectors, the contact part: the same step linearised, K_c at Newton's root (its last
            #      evaluation), then the corrector
            if tangents and n_tan > 0:
                if nb > 0:
                    # Jt = I + beta dt^2 Wuu K_c, LU-factored once with partial pivoting (L below the diagonal,
                    # its unit diagonal implied, U on and above it)
                    for r_ in range(m):
                        for k in range(nb):
                            w0 = Wuu[r_, 2 * k]
                            w1 = Wuu[r_, 2 * k + 1]
                            Jt[r_, 2 * k] = bdt2 * (w0 * Kt[k, 0] + w1 * Kt[k, 1])
                            Jt[r_, 2 * k + 1] = bdt2 * (w0 * Kt[k, 1] + w1 * Kt[k, 2])
                        Jt[r_, r_] += 1.0
                    scalar4 = False
                    if m == 4:
                        # two bearings, in scalars: elimination without row exchanges, kept when no multiplier
                        # exceeds 1 in size, which is exactly when partial pivoting exchanges no rows
                        # (tinv = 1 / diag U; else the loops below factor Jt with exchanges)
                        a00 = Jt[0, 0]
                        a01 = Jt[0, 1]
                        a02 = Jt[0, 2]
                        a03 = Jt[0, 3]
                        inv0 = 1.0 / a00
                        l10 = Jt[1, 0] * inv0
                        l20 = Jt[2, 0] * inv0
                        l30 = Jt[3, 0] * inv0
                        a11 = Jt[1, 1] - l10 * a01
                        a12 = Jt[1, 2] - l10 * a02
                        a13 = Jt[1, 3] - l10 * a03
                        a21 = Jt[2, 1] - l20 * a01
                        a22 = Jt[2, 2] - l20 * a02
                        a23 = Jt[2, 3] - l20 * a03
                        a31 = Jt[3, 1] - l30 * a01
                        a32 = Jt[3, 2] - l30 * a02
                        a33 = Jt[3, 3] - l30 * a03
                        inv1 = 1.0 / a11
                        l21 = a21 * inv1
                        l31 = a31 * inv1
                        a22 -= l21 * a12
                        a23 -= l21 * a13
                        a32 -= l31 * a12
                        a33 -= l31 * a13
                        inv2 = 1.0 / a22
                        l32 = a32 * inv2
                        a33 -= l32 * a23
                        if (abs(l10) <= 1.0 and abs(l20) <= 1.0 and abs(l30) <= 1.0 and abs(l21) <= 1.0
                                and abs(l31) <= 1.0 and abs(l32) <= 1.0):
                            scalar4 = True
                            Jt[1, 0] = l10
                            Jt[2, 0] = l20
                            Jt[3, 0] = l30
                            Jt[1, 1] = a11
                            Jt[1, 2] = a12
                            Jt[1, 3] = a13
                            Jt[2, 1] = l21
                            Jt[3, 1] = l31
                            Jt[2, 2] = a22
                            Jt[2, 3] = a23
                            Jt[3, 2] = l32
                            Jt[3, 3] = a33
                            tinv[0] = inv0
                            tinv[1] = inv1
                            tinv[2] = inv2
                            tinv[3] = 1.0 / a33
                    for k in range(0 if scalar4 else m):
                        p = k
                        big = abs(Jt[k, k])
                        for i2 in range(k + 1, m):
                            if abs(Jt[i2, k]) > big:
                                big = abs(Jt[i2, k])
                                p = i2
                        piv[k] = p
                        if p != k:
                            for j in range(m):
                                tmp = Jt[k, j]
                                Jt[k, j] = Jt[p, j]
                                Jt[p, j] = tmp
                        inv = 1.0 / Jt[k, k]
                        for i2 in range(k + 1, m):
                            Jt[i2, k] *= inv
                            for j in range(k + 1, m):
                                Jt[i2, j] -= Jt[i2, k] * Jt[k, j]
                for t in range(n_tan):                          # contact part and corrector, in place in the rows
                    if nb > 0:                                  # (I + beta dt^2 Wuu K_c) du = D dq~ + beta dt^2 D tal
                        for k in range(nb):
                            for d in range(2):
                                r_ = 2 * k + d
                                js = shaft[k, d]
                                jr = ring[k, d]
                                trhs[r_] = (TX[t, js] - TX[t, jr]) + bdt2 * (TAL[t, js] - TAL[t, jr])
                        if scalar4:                             # two bearings, in scalars: the solve, dF, and
                            y0 = trhs[0]                        # the spread and corrector in one pass
                            y1 = trhs[1] - Jt[1, 0] * y0
                            y2 = trhs[2] - Jt[2, 0] * y0 - Jt[2, 1] * y1
                            y3 = trhs[3] - Jt[3, 0] * y0 - Jt[3, 1] * y1 - Jt[3, 2] * y2
                            d3 = y3 * tinv[3]
                            d2 = (y2 - Jt[2, 3] * d3) * tinv[2]
                            d1 = (y1 - Jt[1, 2] * d2 - Jt[1, 3] * d3) * tinv[1]
                            d0 = (y0 - Jt[0, 1] * d1 - Jt[0, 2] * d2 - Jt[0, 3] * d3) * tinv[0]
                            f0 = -(Kt[0, 0] * d0 + Kt[0, 1] * d1)
                            f1 = -(Kt[0, 1] * d0 + Kt[0, 2] * d1)
                            f2 = -(Kt[1, 0] * d2 + Kt[1, 1] * d3)
                            f3 = -(Kt[1, 1] * d2 + Kt[1, 2] * d3)
                            for i in range(n):
                                ti = TAL[t, i] + W[0, i] * f0 + W[1, i] * f1 + W[2, i] * f2 + W[3, i] * f3
                                Ta[t, i] = ti
                                T[t, i] = TX[t, i] + bdt2 * ti
                                T[t, n + i] = TX[t, n + i] + gdt * ti
                            continue
                        for k in range(m):
                            p = piv[k]
                            if p != k:
                                tmp = trhs[k]
                                trhs[k] = trhs[p]
                                trhs[p] = tmp
                        for k in range(m):
                            for i2 in range(k + 1, m):
                                trhs[i2] -= Jt[i2, k] * trhs[k]
                        for k in range(m - 1, -1, -1):
                            acc = trhs[k]
                            for j in range(k + 1, m):
                                acc -= Jt[k, j] * tdu[j]
                            tdu[k] = acc / Jt[k, k]
                        for k in range(nb):                     # dF = -K_c du, spread by S^-1 P
                            tdF[2 * k] = -(Kt[k, 0] * tdu[2 * k] + Kt[k, 1] * tdu[2 * k + 1])
                            tdF[2 * k + 1] = -(Kt[k, 1] * tdu[2 * k] + Kt[k, 2] * tdu[2 * k + 1])
                        for c in range(m):
                            fc = tdF[c]
                            for i in range(n):
                                TAL[t, i] += W[c, i] * fc
                    for i in range(n):                          # corrector
                        ti = TAL[t, i]
                        Ta[t, i] = ti
                        T[t, i] = TX[t, i] + bdt2 * ti
                        T[t, n + i] = TX[t, n + i] + gdt * ti

            # ---- corrector
            total = 0.0
            for i in range(n):
                a[i] = al[i]
                q[i] = xq[i] + bdt2 * al[i]
                v[i] = xv[i] + gdt * al[i]
                total += q[i]
            if not abs(total) <= 1e300:
                return 2, step + 1, total, newton_max, newton_total
            # ---- end of a revolution: renormalise the tangent vectors, keep the log of their growth
            if tangents and n_tan > 0 and phase == 0:
                for t in range(n_tan):
                    d2 = 0.0
                    for i in range(n):
                        dv = T[t, n + i] * inv_speed
                        d2 += T[t, i] * T[t, i] + dv * dv
                    d = math.sqrt(d2)
                    if not (d > 0.0 and d <= 1e300):
                        return 3, step + 1, d, newton_max, newton_total
                    growth[t, rev - 1] = math.log(d)
                    sc = 1.0 / d
                    for i in range(n):
                        T[t, i] *= sc
                        T[t, n + i] *= sc
                        Ta[t, i] *= sc
        counters[0] = countdown
        counters[1] = row
        return 0, n_end, 0.0, newton_max, newton_total

    return newmark_kernel


#: The compiled step loop of every run (``_make_newmark_kernel(False)``); its tangent arguments are empty.
newmark_kernel = _make_newmark_kernel(False)
#: The same loop carrying tangent vectors, for the Lyapunov exponent (:func:`lyapunov_growth`).
newmark_tangent_kernel = _make_newmark_kernel(True)


def prepare(eom, dt: float, beta: float, gamma: float, steps_per_rev: int):
    """The precomputed matrices of :func:`newmark_kernel` for one run: a dict of arrays keyed by the
    kernel's parameter names (:func:`newmark_fast` passes it by keyword)."""
    n = eom.n_dof
    S = eom.M + gamma * dt * eom.C + beta * dt**2 * eom.K
    S_inv = np.linalg.inv(S)
    nb = len(eom.contacts)
    P = np.zeros((n, 2 * nb))           # force on the shaft, reaction on the ring
    for k, b in enumerate(eom.contacts):
        for d in range(2):
            P[b.shaft[d], 2 * k + d] += 1.0
            P[b.ring[d], 2 * k + d] -= 1.0
    W = S_inv @ P
    # unbalance phase Omega t_k for one revolution (the table wraps after steps_per_rev steps)
    if eom.speed != 0.0 and abs(eom.speed * dt * steps_per_rev - 2.0 * np.pi) > 1e-9:
        raise ValueError("dt must be one steps_per_rev-th of the rotation period 2 pi / speed "
                         f"(got speed * dt * steps_per_rev = {eom.speed * dt * steps_per_rev!r})")
    phase = 2.0 * np.pi * np.arange(steps_per_rev) / steps_per_rev if eom.speed != 0.0 \
        else np.zeros(steps_per_rev)
    return dict(
        A=np.ascontiguousarray(S_inv @ np.hstack([eom.K, eom.C])),
        g=S_inv @ eom.f_static, uc=S_inv @ eom.unbalance_cos, us=S_inv @ eom.unbalance_sin,
        W=np.ascontiguousarray(W.T), Wuu=np.ascontiguousarray(P.T @ W),
        shaft=np.array([b.shaft for b in eom.contacts], dtype=np.int64).reshape(nb, 2),
        ring=np.array([b.ring for b in eom.contacts], dtype=np.int64).reshape(nb, 2),
        n_balls=np.array([b.n_balls for b in eom.contacts], dtype=np.int64),
        stiffness=np.array([b.contact_stiffness for b in eom.contacts], dtype=float),
        clearance=np.array([b.clearance for b in eom.contacts], dtype=float),
        cage_speed=np.array([b.cage_speed for b in eom.contacts], dtype=float),
        cos_tab=np.cos(phase), sin_tab=np.sin(phase))


#: Steps the compiled kernel runs between two returns to Python (whole revolutions, at least one):
#: a Ctrl-C (KeyboardInterrupt) or a ``monitor`` acts between chunks. About 0.03 s of work for the
#: paper's rotor, whatever ``steps_per_rev`` is (a chunk may end inside a revolution); the cost
#: of the cut is measured in ``benchmarks/newmark.py`` (``chunk_overhead``).
CHUNK_STEPS = 1 << 16


def _ball_angles(eom):
    """The arrays of the balls' angles that the kernel carries from chunk to chunk."""
    counts = [b.n_balls for b in eom.contacts] or [1]
    shape = (max(len(eom.contacts), 1), max(max(counts), 1))
    return np.empty(shape), np.empty(shape)


def newmark_fast(eom, q0, v0, cage_angles, dt: float, plan: RecordPlan, beta: float = DEFAULT_BETA,
                 gamma: float = DEFAULT_GAMMA, *, chunk_steps: int = None, monitor=None) -> NewmarkOutput:
    """Same interface and result as :func:`rotorlab.newmark.newmark_reference`, compiled.

    The unbalance is taken as periodic with ``plan.steps_per_rev`` steps per
    period (``eom.speed * dt = 2 pi / steps_per_rev``), which :func:`rotorlab.simulate` ensures.

    The kernel runs in chunks of ``chunk_steps`` steps (default :data:`CHUNK_STEPS`; a chunk may
    end inside a revolution), returning to Python between them, so that Ctrl-C interrupts a long
    run within one chunk whatever ``steps_per_rev`` is; the result does not depend on the chunk
    length (bitwise). ``monitor(q, step)``, if given, is called after
    each chunk with the state after ``step`` steps, and may raise to stop the run.
    """
    beta, gamma = check_newmark_parameters(beta, gamma)
    nb = len(eom.contacts)
    p = prepare(eom, dt, beta, gamma, plan.steps_per_rev)
    q = np.array(q0, dtype=float)
    v = np.array(v0, dtype=float)
    cage0 = _checks.angles("cage_angles", cage_angles, nb)
    a = initial_acceleration(eom, q, v, cage0)
    dofs = np.arange(eom.n_dof) if plan.dofs is None else np.asarray(plan.dofs, dtype=np.int64)
    q_rec = np.empty((plan.n_record, len(dofs)))
    v_rec = np.empty_like(q_rec)
    q_rev = np.empty((plan.n_per_rev, len(dofs)))
    v_rev = np.empty_like(q_rev)
    spr = int(plan.steps_per_rev)
    chunk = CHUNK_STEPS if chunk_steps is None else _checks.integer("chunk_steps", chunk_steps, minimum=1)
    F, F_old, F_old2 = np.zeros(2 * nb), np.zeros(2 * nb), np.zeros(2 * nb)
    cos_b, sin_b = _ball_angles(eom)
    counters = np.array([plan.start, 0], dtype=np.int64)
    dofs = dofs.astype(np.int64)
    no_tangents, no_growth = np.zeros((0, 2 * eom.n_dof)), np.zeros((0, 0))
    n_max, n_total, step0 = 0, 0, 0
    while step0 < plan.n_steps:
        n_end = min(step0 + chunk, int(plan.n_steps))
        status, step, resid, c_max, c_total = newmark_kernel(     # by name: no two can swap silently
            q=q, v=v, a=a, **p, cage0=cage0, dt=float(dt), beta=float(beta), gamma=float(gamma), step0=step0,
            n_end=n_end, steps_per_rev=spr, rec_dofs=dofs, start=int(plan.start), decimate=int(plan.decimate),
            first_rev=int(plan.first_rev), q_rec=q_rec, v_rec=v_rec, q_rev=q_rev, v_rev=v_rev,
            newton_rtol=NEWTON_RTOL, max_iter=NEWTON_MAX_ITER, F=F, F_old=F_old, F_old2=F_old2,
            counters=counters, T=no_tangents, Ta=no_tangents[:, :0], growth=no_growth, cos_b=cos_b, sin_b=sin_b)
        n_max, n_total = max(n_max, c_max), n_total + c_total
        if status == 1:
            raise ConvergenceError(f"Newmark step {step} (t = {step * dt:.9g} s) did not converge in "
                                   f"{NEWTON_MAX_ITER} Newton iterations: residual {resid:.3g} m "
                                   "(bearing displacements, condensed equation of motion)")
        if status == 2:
            raise ConvergenceError(f"Newmark step {step} (t = {step * dt:.9g} s): the state is no longer "
                                   "finite (NaN or inf)")
        step0 = n_end
        if monitor is not None:
            monitor(q, step0)
    return NewmarkOutput(q, v, q_rec, v_rec, q_rev, v_rev, int(n_max), n_total / max(plan.n_steps, 1))


# ------------------------------------------------------------------ the largest Lyapunov exponent, compiled
def lyapunov_growth(eom, q0, v0, cage_angles, dt: float, steps_per_rev: int, directions, n_revolutions: int,
                    beta: float = DEFAULT_BETA, gamma: float = DEFAULT_GAMMA, *, chunk_steps: int = None):
    """Log growth per revolution of tangent vectors started along ``directions``, advanced with the
    reference run in :func:`newmark_tangent_kernel` (the linearised step, renormalised once per revolution).

    This is the two-trajectory estimate of :func:`rotorlab.chaos.largest_lyapunov` in the limit of
    an infinitesimal separation: each tangent vector follows the linearisation of the very step
    the reference takes (the condensed Newton equation with the contact tangent at its root), so
    no second nonlinear run and no Python work per revolution are needed.

    Parameters
    ----------
    eom : EquationsOfMotion
        At a speed ``> 0`` with ``eom.speed * dt * steps_per_rev = 2 pi``.
    q0, v0, cage_angles
        The reference state at the start of a revolution (``t = 0``: the unbalance at its phase).
    directions : ndarray
        Initial tangent vectors in ``(q, v / speed)``, one row of ``2 * eom.n_dof`` entries each.
    n_revolutions : int
        Revolutions run (the tangent vectors renormalised at the end of each).
    chunk_steps : int, optional
        Steps per kernel call (default :data:`CHUNK_STEPS` shared by the reference and the
        tangents: ``CHUNK_STEPS // (1 + len(directions))``), so that Ctrl-C acts between calls; the
        result does not depend on it (bitwise).

    Returns
    -------
    growth : ndarray
        ``ln`` of each tangent vector's length after each revolution, started at length 1: one row
        per direction, one column per revolution.
    final : tuple
        ``(q, v)`` of the reference after the last revolution.

    Raises
    ------
    ConvergenceError
        When Newton fails or a state stops being finite (the revolution and time).

    Examples
    --------
    >>> import numpy as np
    >>> from rotorlab.newmark import oscillator_equations
    >>> eom = oscillator_equations(mass=1.0, damping=0.2, stiffness=1.0, frequency=1.0)  # zeta 0.1
    >>> g, _ = lyapunov_growth(eom, np.array([1.0]), np.array([0.0]), 0.0, 2 * np.pi / 64, 64,
    ...                        np.array([[1.0, 0.0]]), 40)
    >>> bool(abs(g[0, 20:].mean() / (2 * np.pi) + 0.1) < 2e-3)          # the exponent -zeta omega_n
    True
    """
    beta, gamma = check_newmark_parameters(beta, gamma)
    spr = int(steps_per_rev)
    p = prepare(eom, dt, beta, gamma, spr)
    n, nb = eom.n_dof, len(eom.contacts)
    E = np.array(directions, dtype=float, ndmin=2)
    if E.ndim != 2 or E.shape[1] != 2 * n:
        raise ValueError(f"directions must have 2 n_dof = {2 * n} columns, one row per direction; "
                         f"got shape {E.shape}")
    norms = np.linalg.norm(E, axis=1)
    if not np.all(np.isfinite(norms)) or np.any(norms == 0.0):
        raise ValueError("directions must be finite and non-zero")
    n_revolutions = _checks.integer("n_revolutions", n_revolutions, minimum=1)
    speed = float(eom.speed)
    T = E / norms[:, None]
    T[:, n:] *= speed                                   # (dq, dv / speed) -> (dq, dv)
    growth = np.zeros((E.shape[0], n_revolutions))
    q = np.array(q0, dtype=float)
    v = np.array(v0, dtype=float)
    cage0 = _checks.angles("cage_angles", cage_angles, nb)
    a = initial_acceleration(eom, q, v, cage0)
    # each tangent's acceleration from the linearised equation of motion at the start (as the run's own)
    K_c = eom.contact_tangent(q, 0.0, cage0)
    Ta = np.linalg.solve(eom.M, -((eom.K + K_c) @ T[:, :n].T + eom.C @ T[:, n:].T)).T.copy()
    n_steps = n_revolutions * spr
    chunk = max(1, CHUNK_STEPS // (1 + E.shape[0])) if chunk_steps is None else \
        _checks.integer("chunk_steps", chunk_steps, minimum=1)
    cos_b, sin_b = _ball_angles(eom)
    F, F_old, F_old2 = np.zeros(2 * nb), np.zeros(2 * nb), np.zeros(2 * nb)
    counters = np.array([n_steps, 0], dtype=np.int64)  # no continuous record: its first sample is after the run
    no_rec = np.empty((0, 0))
    step0 = 0
    while step0 < n_steps:
        n_end = min(step0 + chunk, n_steps)
        status, step, value, _, _ = newmark_tangent_kernel(
            q=q, v=v, a=a, **p, cage0=cage0, dt=float(dt), beta=float(beta), gamma=float(gamma), step0=step0,
            n_end=n_end, steps_per_rev=spr, rec_dofs=np.zeros(0, dtype=np.int64), start=n_steps, decimate=1,
            first_rev=n_revolutions, q_rec=no_rec, v_rec=no_rec, q_rev=no_rec, v_rev=no_rec,
            newton_rtol=NEWTON_RTOL, max_iter=NEWTON_MAX_ITER, F=F, F_old=F_old, F_old2=F_old2,
            counters=counters, T=T, Ta=Ta, growth=growth, cos_b=cos_b, sin_b=sin_b)
        if status == 1:
            raise ConvergenceError(f"Lyapunov run, step {step} (t = {step * dt:.9g} s): Newton did not converge "
                                   f"in {NEWTON_MAX_ITER} iterations, residual {value:.3g} m")
        if status == 2:
            raise ConvergenceError(f"Lyapunov run, step {step} (t = {step * dt:.9g} s): the state is no longer "
                                   "finite (NaN or inf)")
        if status == 3:
            raise ConvergenceError(f"Lyapunov run, revolution {step // spr}: a tangent vector became "
                                   f"{'zero' if value == 0.0 else 'non-finite'}")
        step0 = n_end
    return growth, (q, v)
