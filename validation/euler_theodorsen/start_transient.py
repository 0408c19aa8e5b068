#!/usr/bin/python3
"""What the start of the motion leaves in the fitted harmonics: linear (Theodorsen) theory.

The Euler runs start the motion at t = 0 from a steady flow, so the lift holds, besides the
periodic response that Theodorsen and Possio give, the transient of the starting vortex. In 2-D
it decays only algebraically (the Wagner function approaches 1 as 1/s), so a fit window that
begins a quarter of the base period after the start sees a part of it at the lowest k. This
script computes that part for the rows' motions and windows with incompressible thin-aerofoil
theory (README.md, "Session 11"):

  Wagner function (lift growth after a unit step of the 3/4-chord downwash), from the real part
  F = Re C of Theodorsen's function by the sine transform of a causal response,
      phi(s) = 1 + (2/pi) int_0^inf (F(k) - 1) / k  sin(k s) dk,    s = U t / b,
  circulatory lift from rest by Duhamel's integral of the 3/4-chord downwash w(s),
      CL_c(s) = 2 pi [w(0) phi(s) + int_0^s phi(s - sigma) w'(sigma) dsigma],
  pitch about mid-chord (a = 0): w = alpha + (1/2) d alpha / ds, alpha = A sum_j sin(k_j s);
  plunge (h down):               w = d(h/b) / ds, h = A sum_j w_j [cos(k_j s) - 1].
The non-circulatory lift has no memory, so it carries no transient. Each history is fitted as
dela's harmonic_fit does (models/euler/harmonic_fit.hpp: one base period from the window start,
trapezoidal rule), and the fit is compared with the periodic Theodorsen lift of that harmonic:
the printed bias is the change of |CL| (relative) and of its phase (degrees) the start leaves.
Check: phi(0) = 1/2 and phi -> 1, and the bias vanishes as the window moves late (printed).
Compressibility (M 0.3) changes the early indicial lift but not the 1/s tail's origin (the
wake's vorticity far downstream), so this is an estimate of the item, not a correction.

  /usr/bin/python3 start_transient.py [FIT_START ...] > start_transient.csv
      (default 52.35987756 261.7993878: the windows of sessions 7-10 and of session 11 on)
"""
import math
import sys

import numpy as np
from scipy import integrate, special

OMEGA, MACH, B = 0.03, 0.3, 0.5     # the rows' base frequency, U = M (sound speed 1), half chord
HARMONICS = (1, 2, 4, 6, 10)
WEIGHTS = {"pitch": (1, 1, 1, 1, 1), "plunge": tuple(1.0 / n for n in HARMONICS)}


def theodorsen_c(k):
    # theodorsen.theodorsen_c is the same function with quadrature Bessel functions (no scipy);
    # the Wagner transform calls C(k) thousands of times, so scipy's Hankel functions are used
    # here (the two agree to 3e-8 at k = 0.05 ... 1: the quadrature of theodorsen.py).
    if k < 1e-8:
        return 1.0 + 0.0j
    if k > 1e5:          # C -> 1/2 - i/(8k); the Hankel functions overflow beyond this
        return 0.5 - 0.125j / k
    h0, h1 = special.hankel2(0, k), special.hankel2(1, k)
    return h1 / (h1 + 1j * h0)


def wagner(s):
    if s <= 0.0:
        return 0.5
    f = lambda k: (theodorsen_c(k).real - 1.0) / k  # noqa: E731  finite at 0 (-> -pi/2)
    near = integrate.quad(lambda k: f(k) * math.sin(k * s), 1e-12, 1.0, limit=400)[0]
    tail = integrate.quad(f, 1.0, np.inf, weight="sin", wvar=s, limlst=200)[0]
    return 1.0 + 2.0 / math.pi * (near + tail)


def histories(s_end, ds=0.01):
    """s grid and the circulatory CL from rest of the two motions (amplitude 1)."""
    s = np.arange(0.0, s_end + ds, ds)
    coarse = np.concatenate([np.linspace(0.0, 10.0, 401), np.arange(10.5, s_end + 1.0, 0.5)])
    phi = np.interp(s, coarse, [wagner(x) for x in coarse])
    ks = [n * OMEGA * B / MACH for n in HARMONICS]
    out = {}
    for motion in ("pitch", "plunge"):
        if motion == "pitch":
            w0 = sum(0.5 * k for k in ks)
            dw = sum(k * np.cos(k * s) - 0.5 * k * k * np.sin(k * s) for k in ks)
        else:
            w0 = 0.0
            dw = sum(-wj * k * k * np.cos(k * s) for k, wj in zip(ks, WEIGHTS["plunge"]))
        conv = np.convolve(dw, phi)[: len(s)] * ds - 0.5 * ds * (dw[0] * phi + dw * phi[0])
        out[motion] = 2.0 * math.pi * (w0 * phi + conv)
    return s, out


def periodic(motion, k):
    """Theodorsen's circulatory and whole lift per unit amplitude (the fit's convention)."""
    c = theodorsen_c(k)
    if motion == "pitch":
        circ = 2 * math.pi * c * (1 + 0.5j * k)
        return circ, circ + math.pi * 1j * k
    circ = 2 * math.pi * c * 1j * k          # per unit h / b; the fit refers the phase to h
    return circ, circ - math.pi * k * k


def fit(s, y, s0, k):
    period = 2 * math.pi / (OMEGA * B / MACH)
    m = (s >= s0) & (s <= s0 + period)
    x = s[m]
    return 2.0 / period * np.trapz(y[m] * (np.sin(k * x) + 1j * np.cos(k * x)), x)


def main(argv):
    starts = [float(a) for a in argv] or [52.35987756, 261.7993878]
    period_s = 2 * math.pi / OMEGA * MACH / B
    s, hist = histories(max(starts) * MACH / B + period_s + 1.0)
    print(f"# Wagner phi(0) = {wagner(0):.4f}, phi(10) = {wagner(10):.4f}, phi(150) = {wagner(150):.4f} (-> 1)")
    print("motion,k,fit_start,gain_bias_rel,phase_bias_deg")
    for t0 in starts:
        for motion in ("pitch", "plunge"):
            for n, wj in zip(HARMONICS, WEIGHTS[motion]):
                k = n * OMEGA * B / MACH
                circ, whole = periodic(motion, k)
                # the plunge's h ~ w_j cos: Z of the periodic part is i w_j H; the fit divides by i w_j
                z = fit(s, hist[motion], t0 * MACH / B, k) / (wj * (1j if motion == "plunge" else 1.0))
                r = (whole + (z - circ)) / whole
                print(f"{motion},{k:g},{t0:.6g},{abs(r) - 1:.3e},{math.degrees(np.angle(r)):+.4f}")


if __name__ == "__main__":
    main(sys.argv[1:])
