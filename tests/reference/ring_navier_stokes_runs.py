#!/usr/bin/env python3
"""Driver: runs all cases and prints tables. Usage: python3 run_all.py > results.txt"""
import time, json, numpy as np
from scipy.integrate import solve_ivp
from ring_navier_stokes import Euler, Lagr, Thin, TOUT, NU, W, C2, R0

GRID = [0.6918, 0.5434, 0.4543, 0.3954, 0.3544, 0.3253]
res = {}

def run(key, S):
    t0 = time.time(); out = []
    for T in TOUT:
        S.advance_to(T); out.append(S.diag())
    extra = getattr(S, 'floor_added', None)
    res[key] = out
    print(f"# {key}: {time.time()-t0:.1f}s" + (f"  floor mass added={extra:.2e}" if extra is not None else ""), flush=True)

cases = {'full': dict(), 'noRS': dict(radial_stress=False), 'nodrift': dict(drift=False)}
for cname, kw in cases.items():
    for N in (400, 800, 1600):
        run(f"E{N}-{cname}", Euler(N, **kw))
    for Nz in (40, 80, 320):
        run(f"L{Nz}-{cname}", Lagr(Nz, **kw))
for N in (400, 800, 3200):
    run(f"T{N}", Thin(N))

# local shearing-sheet homologous Gaussian model (exact for an untruncated Gaussian, no curvature)
Om = R0 ** -1.5
def ode(rs, drift):
    def f(t, y):
        s, g, b = y
        dg = -g * g + 2 * Om * b + C2 / s ** 2 - (4.0 / 3.0) * NU * g / s ** 2 * rs
        db = -g * b - 0.5 * Om * g - NU * (b - 1.5 * Om) / s ** 2
        return [g * s, dg, db]
    s0 = W / np.sqrt(2)
    y0 = [s0, 3 * NU / s0 ** 2 if drift else 0.0, -C2 / (2 * Om * s0 ** 2)]
    sol = solve_ivp(f, [0, 2], y0, t_eval=TOUT, rtol=1e-10, atol=1e-13)
    return [dict(t=t, peak=s0 / s, gamma=g, beta=b) for t, s, g, b in zip(sol.t, *sol.y)]
for key, rs, dr in [('ODE-full', 1, True), ('ODE-noRS', 0, True), ('ODE-nodrift', 1, False)]:
    res[key] = ode(rs, dr)
# thin-disk version of the same local model: sigma^2 = s0^2 + 6 nu t
res['ODE-thin'] = [dict(t=t, peak=1 / np.sqrt(1 + 12 * NU * t / W ** 2)) for t in TOUT]

def table(keys, fields, fmt):
    print("t     " + "  ".join(f"{k:>14s}" for k in keys))
    for it, T in enumerate(TOUT):
        print(f"{T:4.1f}  " + "  ".join(
            ("/".join(fm.format(res[k][it].get(f, np.nan)) for f, fm in zip(fields, fmt))).rjust(14)
            for k in keys))

print("\n== peak Sigma (all solvers) ==")
keys = ['E400-full', 'E800-full', 'E1600-full', 'L320-full', 'E400-noRS', 'E800-noRS', 'L320-noRS',
        'E400-nodrift', 'E800-nodrift', 'L320-nodrift', 'T400', 'T800', 'T3200',
        'ODE-full', 'ODE-noRS', 'ODE-nodrift', 'ODE-thin']
print("t     grid  " + " ".join(f"{k:>12s}" for k in keys))
for it, T in enumerate(TOUT):
    g = f"{GRID[it]:.4f}" if it < len(GRID) else "   -  "
    print(f"{T:4.1f}  {g} " + " ".join(f"{res[k][it]['peak']:12.4f}" for k in keys))

for cname in cases:
    for pre in ('E400', 'E800', 'E1600', 'L40', 'L80', 'L320'):
        k = f"{pre}-{cname}"
        print(f"\n== {k} ==")
        print("  t    peakS   r_peak   M(r<0.8)  M(r>0.9)   Mtot    max|dvphi|(S>1e-4 / S>0.01)  vr(0.776)  dvphi(0.776)  S(0.776)")
        for d in res[k]:
            print(f" {d['t']:4.1f}  {d['peak']:.4f}  {d['rpeak']:.5f}  {d['Min']:.5f}  {d['Mout']:.5f}  "
                  f"{d['Mtot']:.5f}  {d['dvphi']:.5f} / {d['dvphi_core']:.5f}        {d['vr776']:+.5f}   {d['dvphi776']:+.5f}    {d['sig776']:.3e}")
for k in ('T400', 'T800', 'T3200'):
    print(f"\n== {k} (thin disk) ==")
    print("  t    peakS   r_peak   M(r<0.8)  M(r>0.9)   Mtot    S(0.776)")
    for d in res[k]:
        print(f" {d['t']:4.1f}  {d['peak']:.4f}  {d['rpeak']:.5f}  {d['Min']:.5f}  {d['Mout']:.5f}  "
              f"{d['Mtot']:.5f}  {d['sig776']:.3e}")
for k in ('ODE-full', 'ODE-noRS', 'ODE-nodrift'):
    print(f"\n== {k} (local homologous Gaussian: v_r=gamma x, dv_phi=beta x) ==")
    for d in res[k]:
        print(f" {d['t']:4.1f}  peak={d['peak']:.4f} gamma={d['gamma']:+.4f} beta={d['beta']:+.4f}  "
              f"thin-disk gamma=3nu/s^2={3*NU/(W**2/2/d['peak']**2):.4f}")
json.dump({k: [{a: float(b) for a, b in d.items()} for d in v] for k, v in res.items()},
          open('/tmp/ringref/results.json', 'w'), indent=1)
