#!/usr/bin/env python3
"""
Independent reference solutions for the viscous Murray (1996) ring, GM=1.

Three solvers, all written from scratch (numpy/scipy only):

 (E) Eulerian finite volume, method of lines:
     conserved U = (Sigma, Sigma v_r, Sigma r v_phi) on a uniform cell-centred grid,
     MUSCL (MC-limited, primitive Sigma, v_r, l=r v_phi) + Rusanov (local Lax-Friedrichs)
     advective flux, central 2nd-order viscous fluxes (harmonic-mean face viscosity),
     well-balanced cell-centred gravity/centrifugal source, SSP-RK3.
     Exactly conservative in Sigma and Sigma r v_phi (up to the density floor).

 (L) 1-D Lagrangian (mass-coordinate) staggered scheme: interface radii/velocities,
     zone masses (fixed) and zone specific angular momentum; torques at interfaces,
     radial stress sigma_rr=-P+tau_rr, sigma_pp=-P+tau_pp at zone centres; free
     (vacuum) boundaries at the ring edges; SSP-RK3. No advection error at all.

 (T) thin-disk (Lynden-Bell & Pringle) diffusion equation
     dS/dt = (3/r) d/dr[ r^1/2 d(nu S r^1/2)/dr ],  Crank-Nicolson finite volume.
"""
import numpy as np
from scipy.linalg import solve_banded
from scipy.special import erf

C = 0.002
C2 = C * C
NU = 2.5e-4
R0 = 0.85
W = 0.025
FLOOR = 1e-10
RIN, ROUT = 0.4, 1.4
TOUT = [0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 2.0]
RPROBE = 0.776


def init_profile(r, drift=True):
    x = r - R0
    inside = np.abs(x) <= 2 * W * (1 + 1e-9)   # tolerance: Lagrangian edge nodes sit exactly at |x|=2W
    sig = np.where(inside, np.exp(-(x / W) ** 2), FLOOR)
    dlns = np.where(inside, -2.0 * r * x / W ** 2, 0.0)
    vphi = np.sqrt(1.0 / r + C2 * dlns)
    vr = np.where(inside, -3.0 * NU * (dlns + 0.5) / r, 0.0)
    if not drift:
        vr = np.zeros_like(r)
    return sig, vr, vphi


# ----------------------------------------------------------------------------------
# (E) Eulerian MOL solver
# ----------------------------------------------------------------------------------
class Euler:
    NG = 2

    def __init__(self, N, radial_stress=True, drift=True, cfl=0.4, visc_fac=0.2):
        self.N = N
        self.dr = (ROUT - RIN) / N
        g = self.NG
        self.r = RIN + (np.arange(-g, N + g) + 0.5) * self.dr      # with ghosts
        self.rf = RIN + np.arange(-1, N + 2) * self.dr              # faces between ghost/active
        # faces used: between cell index k and k+1 for k = g-1 .. g+N-1  -> N+1 faces
        self.fr = RIN + np.arange(0, N + 1) * self.dr
        self.rc = self.r[g:g + N]
        self.radial_stress = radial_stress
        self.cfl = cfl
        self.visc_fac = visc_fac
        sig, vr, vphi = init_profile(self.rc, drift)
        self.U = np.array([sig, sig * vr, sig * self.rc * vphi])
        self.t = 0.0
        self.floor_added = 0.0

    # --- helpers
    def prim_ghost(self, U):
        g, N = self.NG, self.N
        sig = np.empty(N + 2 * g)
        v = np.empty(N + 2 * g)
        l = np.empty(N + 2 * g)
        sig[g:g + N] = U[0]
        v[g:g + N] = U[1] / U[0]
        l[g:g + N] = U[2] / U[0]
        r = self.r
        # zero-gradient Sigma, v_r; v_phi ~ r^-1/2  (=> l ~ r^1/2)
        for k in range(g):
            i_in, i_g = g, g - 1 - k
            sig[i_g] = sig[i_in]
            v[i_g] = min(v[i_in], 0.0)          # outflow only
            l[i_g] = l[i_in] * np.sqrt(r[i_g] / r[i_in])
            i_in, i_g = g + N - 1, g + N + k
            sig[i_g] = sig[i_in]
            v[i_g] = max(v[i_in], 0.0)
            l[i_g] = l[i_in] * np.sqrt(r[i_g] / r[i_in])
        return sig, v, l

    @staticmethod
    def mc_slope(q):
        dl = q[1:-1] - q[:-2]
        dr = q[2:] - q[1:-1]
        s = np.where(dl * dr > 0,
                     np.sign(dl) * np.minimum(np.minimum(2 * np.abs(dl), 2 * np.abs(dr)),
                                              0.5 * np.abs(dl + dr)), 0.0)
        return s  # for cells 1..n-2

    def rhs(self, U):
        g, N, dr = self.NG, self.N, self.dr
        sig, v, l = self.prim_ghost(U)
        r = self.r
        # ---- MUSCL reconstruction (cells 1..N+2g-2 have slopes)
        ss = self.mc_slope(sig)
        sv = self.mc_slope(v)
        sl = self.mc_slope(l)
        # cell j (ghost-indexed) slope = s[j-1]
        # faces f = 0..N : between cells j=g-1+f and j+1
        jL = np.arange(g - 1, g + N)
        jR = jL + 1
        sL = sig[jL] + 0.5 * ss[jL - 1]
        sR = sig[jR] - 0.5 * ss[jR - 1]
        # positivity guard on reconstructed density
        sL = np.where(sL > 0, sL, sig[jL])
        sR = np.where(sR > 0, sR, sig[jR])
        vL = v[jL] + 0.5 * sv[jL - 1]
        vR = v[jR] - 0.5 * sv[jR - 1]
        lL = l[jL] + 0.5 * sl[jL - 1]
        lR = l[jR] - 0.5 * sl[jR - 1]
        a = np.maximum(np.abs(vL), np.abs(vR)) + C
        FL = np.array([sL * vL, sL * vL * vL + C2 * sL, sL * vL * lL])
        FR = np.array([sR * vR, sR * vR * vR + C2 * sR, sR * vR * lR])
        UL = np.array([sL, sL * vL, sL * lL])
        UR = np.array([sR, sR * vR, sR * lR])
        F = 0.5 * (FL + FR) - 0.5 * a * (UR - UL)
        # ---- viscous fluxes at faces (cell-centre primitives)
        rf = self.fr
        rL, rR = r[jL], r[jR]
        muf = NU * 2.0 * sig[jL] * sig[jR] / (sig[jL] + sig[jR])
        OmL, OmR = l[jL] / rL ** 2, l[jR] / rR ** 2
        trp = muf * rf * (OmR - OmL) / dr
        F[2] -= rf * trp                       # angular-momentum flux -r tau_rphi
        if self.radial_stress:
            dvdr = (v[jR] - v[jL]) / dr
            divf = (rR * v[jR] - rL * v[jL]) / (rf * dr)
            trr = 2.0 * muf * (dvdr - divf / 3.0)
            F[1] -= trr
        # ---- divergence
        dU = -(rf[1:] * F[:, 1:] - rf[:-1] * F[:, :-1]) / (self.rc * dr)
        # ---- sources (cell centred)
        sc, vc, lc, rc = sig[g:g + N], v[g:g + N], l[g:g + N], self.rc
        src = sc * (lc * lc / rc ** 3 - 1.0 / rc ** 2) + C2 * sc / rc
        if self.radial_stress:
            divc = (r[g + 1:g + N + 1] * v[g + 1:g + N + 1]
                    - r[g - 1:g + N - 1] * v[g - 1:g + N - 1]) / (2 * dr * rc)
            tpp = 2.0 * NU * sc * (vc / rc - divc / 3.0)
            src -= tpp / rc
        dU[1] += src
        return dU

    def dt_max(self):
        v = np.abs(self.U[1] / self.U[0])
        dt_cfl = self.cfl * self.dr / (v.max() + C)
        dt_vis = self.visc_fac * self.dr ** 2 / NU
        return min(dt_cfl, dt_vis)

    def apply_floor(self, U):
        bad = U[0] < FLOOR
        if np.any(bad):
            v = U[1, bad] / U[0, bad]
            l = U[2, bad] / U[0, bad]
            self.floor_added += np.sum((FLOOR - U[0, bad]) * self.rc[bad]) * self.dr * 2 * np.pi
            U[0, bad] = FLOOR
            U[1, bad] = FLOOR * v
            U[2, bad] = FLOOR * l
        return U

    def step(self, dt):
        U0 = self.U
        U1 = self.apply_floor(U0 + dt * self.rhs(U0))
        U2 = self.apply_floor(0.75 * U0 + 0.25 * (U1 + dt * self.rhs(U1)))
        self.U = self.apply_floor(U0 / 3.0 + 2.0 / 3.0 * (U2 + dt * self.rhs(U2)))
        self.t += dt

    def advance_to(self, T):
        while self.t < T - 1e-13:
            dt = min(self.dt_max(), T - self.t)
            self.step(dt)

    def diag(self):
        sig = self.U[0]
        v = self.U[1] / sig
        vphi = self.U[2] / sig / self.rc
        rc, dr = self.rc, self.dr
        i = np.argmax(sig)
        dm = 2 * np.pi * sig * rc * dr
        ring = sig > 1e-4
        d = dict(t=self.t, peak=sig[i], rpeak=rc[i],
                 Mtot=dm.sum(), Min=dm[self.fr[1:] <= 0.8 + 1e-12].sum(),
                 Mout=dm[self.fr[:-1] >= 0.9 - 1e-12].sum(),
                 dvphi=np.max(np.abs(vphi - rc ** -0.5)[ring]),
                 vr776=np.interp(RPROBE, rc, v), sig776=np.interp(RPROBE, rc, sig),
                 dvphi_core=np.max(np.abs(vphi - rc ** -0.5)[sig >= 0.01]),
                 dvphi776=np.interp(RPROBE, rc, vphi - rc ** -0.5))
        return d


# ----------------------------------------------------------------------------------
# (L) Lagrangian solver
# ----------------------------------------------------------------------------------
class Lagr:
    def __init__(self, Nz, radial_stress=True, drift=True, visc_fac=0.2):
        self.N = Nz
        R = np.linspace(R0 - 2 * W, R0 + 2 * W, Nz + 1)
        # exact zone mass (per radian) of the truncated Gaussian: int exp(-x^2/W^2) (R0+x) dx
        x = R - R0
        Iprim = R0 * 0.5 * np.sqrt(np.pi) * W * erf(x / W) - 0.5 * W ** 2 * np.exp(-(x / W) ** 2)
        self.m = np.diff(Iprim)
        self.R = R.copy()
        rc = 0.5 * (R[1:] + R[:-1])
        sigk, vr, vphi = init_profile(R, drift)
        self.u = vr.copy()
        # zone-centre specific angular momentum from the pressure-supported IC
        _, _, vphic = init_profile(rc, drift)
        self.h = rc * vphic
        self.radial_stress = radial_stress
        self.visc_fac = visc_fac
        self.t = 0.0

    def rhs(self, R, u, h):
        m = self.m
        area = 0.5 * (R[1:] ** 2 - R[:-1] ** 2)
        sig = m / area
        rc = 0.5 * (R[1:] + R[:-1])
        dRz = R[1:] - R[:-1]
        P = C2 * sig
        srr = -P.copy()
        spp = -P.copy()
        if self.radial_stress:
            dudr = (u[1:] - u[:-1]) / dRz
            div = (R[1:] * u[1:] - R[:-1] * u[:-1]) / area
            uc = 0.5 * (u[1:] + u[:-1])
            mu = NU * sig
            srr += 2 * mu * (dudr - div / 3.0)
            spp += 2 * mu * (uc / rc - div / 3.0)
        # zone force from gravity+centrifugal, split half to each interface
        gz = m * (h * h / rc ** 3 - 1.0 / rc ** 2)
        Nn = self.N + 1
        Fz = np.zeros(Nn)
        Fz[:-1] += 0.5 * gz
        Fz[1:] += 0.5 * gz
        # stress: [r sigma_rr] - int sigma_pp dr over the node control volume
        rs = rc * srr
        Fz[1:-1] += rs[1:] - rs[:-1] - 0.5 * (spp[1:] + spp[:-1]) * (rc[1:] - rc[:-1])
        Fz[0] += rs[0] - spp[0] * (rc[0] - R[0])
        Fz[-1] += -rs[-1] - spp[-1] * (R[-1] - rc[-1])
        mn = np.zeros(Nn)
        mn[:-1] += 0.5 * m
        mn[1:] += 0.5 * m
        du = Fz / mn
        # torques G = mu r^3 dOmega/dr at interior interfaces (free edges: G=0)
        Om = h / rc ** 2
        muf = NU * 0.5 * (sig[1:] + sig[:-1])
        G = np.zeros(Nn)
        G[1:-1] = muf * R[1:-1] ** 3 * (Om[1:] - Om[:-1]) / (rc[1:] - rc[:-1])
        dh = (G[1:] - G[:-1]) / m
        return u, du, dh

    def dt_max(self):
        dRz = np.diff(self.R)
        return self.visc_fac * dRz.min() ** 2 / NU

    def step(self, dt):
        R0_, u0, h0 = self.R, self.u, self.h
        a = self.rhs(R0_, u0, h0)
        R1, u1, h1 = R0_ + dt * a[0], u0 + dt * a[1], h0 + dt * a[2]
        a = self.rhs(R1, u1, h1)
        R2 = 0.75 * R0_ + 0.25 * (R1 + dt * a[0])
        u2 = 0.75 * u0 + 0.25 * (u1 + dt * a[1])
        h2 = 0.75 * h0 + 0.25 * (h1 + dt * a[2])
        a = self.rhs(R2, u2, h2)
        self.R = R0_ / 3 + 2 / 3 * (R2 + dt * a[0])
        self.u = u0 / 3 + 2 / 3 * (u2 + dt * a[1])
        self.h = h0 / 3 + 2 / 3 * (h2 + dt * a[2])
        self.t += dt

    def advance_to(self, T):
        while self.t < T - 1e-13:
            self.step(min(self.dt_max(), T - self.t))

    def diag(self):
        R, m, u, h = self.R, self.m, self.u, self.h
        area = 0.5 * (R[1:] ** 2 - R[:-1] ** 2)
        sig = m / area
        rc = 0.5 * (R[1:] + R[:-1])
        i = np.argmax(sig)
        Mcum = np.concatenate([[0.0], np.cumsum(m)])

        def mass_below(rr):
            if rr <= R[0]:
                return 0.0
            if rr >= R[-1]:
                return Mcum[-1]
            k = np.searchsorted(R, rr) - 1
            return Mcum[k] + m[k] * (rr ** 2 - R[k] ** 2) / (R[k + 1] ** 2 - R[k] ** 2)
        tp = 2 * np.pi
        vphi = h / rc
        dvp = vphi - rc ** -0.5
        if R[0] <= RPROBE <= R[-1]:
            vr776 = np.interp(RPROBE, R, u)
            dvp776 = np.interp(RPROBE, rc, dvp)
            s776 = np.interp(RPROBE, rc, sig) if RPROBE >= rc[0] else sig[0]
        else:
            vr776, s776, dvp776 = np.nan, 0.0, np.nan
        return dict(t=self.t, peak=sig[i], rpeak=rc[i], Mtot=tp * Mcum[-1],
                    Min=tp * mass_below(0.8), Mout=tp * (Mcum[-1] - mass_below(0.9)),
                    dvphi=np.max(np.abs(vphi - rc ** -0.5)), vr776=vr776, sig776=s776,
                    Rin=R[0], Rout=R[-1], dvphi_core=np.max(np.abs(dvp)[sig >= 0.01]),
                    dvphi776=dvp776)


# ----------------------------------------------------------------------------------
# (T) thin-disk diffusion equation, Crank-Nicolson finite volume
# ----------------------------------------------------------------------------------
class Thin:
    def __init__(self, N, dt=None):
        self.N = N
        self.dr = (ROUT - RIN) / N
        self.rc = RIN + (np.arange(N) + 0.5) * self.dr
        self.fr = RIN + np.arange(N + 1) * self.dr
        self.sig, _, _ = init_profile(self.rc)
        self.t = 0.0
        self.dt = dt if dt is not None else 0.25 * self.dr ** 2 / NU
        # operator: d(r S)/dt * dr = G_{f+} - G_{f-}, G = 3 nu r_f^1/2 (S_{i+1} r_{i+1}^1/2 - S_i r_i^1/2)/dr
        N, dr, rc, fr = self.N, self.dr, self.rc, self.fr
        A = np.zeros((3, N))  # banded: A S  = d S/dt
        coef = 3 * NU * np.sqrt(fr[1:-1]) / dr   # interior faces 1..N-1
        sq = np.sqrt(rc)
        vol = rc * dr
        # face f between i=f-1 and f: G = coef*(S_f sq_f - S_{f-1} sq_{f-1})
        # cell i gets +G_{i+1} - G_i
        diag = np.zeros(N)
        up = np.zeros(N)   # coefficient of S_{i+1} in row i
        lo = np.zeros(N)   # coefficient of S_{i-1} in row i
        # +G_{i+1}: coef[i]*(S_{i+1}sq_{i+1} - S_i sq_i) for i=0..N-2
        diag[:-1] -= coef * sq[:-1]
        up[:-1] += coef * sq[1:]
        # -G_i : -coef[i-1]*(S_i sq_i - S_{i-1} sq_{i-1}) for i=1..N-1
        diag[1:] -= coef * sq[1:]
        lo[1:] += coef * sq[:-1]
        diag /= vol; up /= vol; lo /= vol
        self.d, self.u_, self.l_ = diag, up, lo

    def apply(self, S):
        out = self.d * S
        out[:-1] += self.u_[:-1] * S[1:]
        out[1:] += self.l_[1:] * S[:-1]
        return out

    def advance_to(self, T):
        N = self.N
        while self.t < T - 1e-13:
            dt = min(self.dt, T - self.t)
            ab = np.zeros((3, N))
            ab[0, 1:] = -0.5 * dt * self.u_[:-1]
            ab[1] = 1 - 0.5 * dt * self.d
            ab[2, :-1] = -0.5 * dt * self.l_[1:]
            rhs = self.sig + 0.5 * dt * self.apply(self.sig)
            self.sig = solve_banded((1, 1), ab, rhs)
            self.t += dt

    def diag(self):
        s, rc, dr = self.sig, self.rc, self.dr
        i = np.argmax(s)
        dm = 2 * np.pi * s * rc * dr
        return dict(t=self.t, peak=s[i], rpeak=rc[i], Mtot=dm.sum(),
                    Min=dm[self.fr[1:] <= 0.8 + 1e-12].sum(),
                    Mout=dm[self.fr[:-1] >= 0.9 - 1e-12].sum(),
                    dvphi=np.nan, vr776=np.nan, sig776=np.interp(RPROBE, rc, s))
