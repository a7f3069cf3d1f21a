#!/usr/bin/env python3
"""The python-flint peer of `asym derive thin-layer`: the same recursion, written independently.

The thin compressible layer h = 1 + x^2 + eta p, integrated Reynolds equation h^3 p' = C - 6h.
With t = 1/(1+x^2) and g = t h = 1 + eta t p, it reads g^3 p' = t^3 C - 6 t^2 g; order k:

    p_k' = C_k t^3 - 6 t^2 g_k - sum_{j=1..k} G_j p_{k-j}',   g_0 = 1, g_k = t p_{k-1},

with G = g^3 by J.C.P. Miller's recurrence k G_k = sum_{j=1..k} (4j - k) g_j G_{k-j}, C_k fixed
by int p_k' dx = 0, and p_k the decaying antiderivative. Every term is E(t) + x O(t) with E, O
polynomials in t over Q (fmpq_poly), using x^2 = (1 - t)/t and dt/dx = -2 x t^2.

Prints one JSON object: the lift L_k/pi, the flux constants C_k and the torques Gamma_k/pi,
k = 0..K, as exact rationals "p/q", and (with --pressure) every p_k as its two polynomials.

    python3 scripts/flint_thin_layer.py K [--pressure]
"""
import json
import sys

import flint
from flint import fmpq, fmpq_poly

T = fmpq_poly([0, 1])
ONE = fmpq_poly([1])


def over_t(p):
    """p / t for a polynomial with no constant term (every x-part of the class has one)."""
    assert p[0] == 0, "not divisible by t"
    return p.right_shift(1)


class Cls:
    """E(t) + x O(t)."""

    __slots__ = ("e", "o")

    def __init__(self, e, o):
        self.e, self.o = e, o

    def __add__(self, g):
        return Cls(self.e + g.e, self.o + g.o)

    def __sub__(self, g):
        return Cls(self.e - g.e, self.o - g.o)

    def scale(self, c):
        return Cls(self.e * c, self.o * c)

    def times_t(self, m):
        tm = T**m
        return Cls(self.e * tm, self.o * tm)

    # (E1 + x O1)(E2 + x O2) = E1 E2 + ((1 - t)/t) O1 O2 + x (E1 O2 + O1 E2)
    def __mul__(self, g):
        return Cls(self.e * g.e + over_t((ONE - T) * self.o * g.o), self.e * g.o + self.o * g.e)

    # d/dx E = -2x t^2 E',  d/dx (x O) = O - 2 t (1 - t) O'
    def derivative(self):
        return Cls(self.o - 2 * T * (ONE - T) * self.o.derivative(), -2 * T * T * self.e.derivative())


def integral_over_pi(e):
    """(1/pi) int E(t) dx, with int t^m dx = pi (2m-3)!!/(2m-2)!! (m >= 1)."""
    total = fmpq(0)
    w = fmpq(1)  # weight of t^1: 1
    for m, c in enumerate(e.coeffs()):
        if m == 0:
            assert c == 0, "does not decay"
            continue
        if m >= 2:
            w = w * fmpq(2 * m - 3, 2 * m - 2)
        total += c * w
    return total


def decaying_antiderivative(f):
    """F with F' = f, F -> 0 at both ends (f of zero integral)."""
    # Odd part x O(t): int x t^m dx = -t^(m-1) / (2(m-1)), which needs m >= 2.
    oc = f.o.coeffs()
    assert len(oc) < 2 or oc[1] == 0, "x t has no decaying antiderivative"
    ev = fmpq_poly([0] + [-oc[m] / (2 * (m - 1)) for m in range(2, len(oc))])
    # Even part E(t): x F(t) with e_m = (1 - 2m) f_m + 2(m - 1) f_{m-1}.
    ec = f.e.coeffs()
    deg = len(ec) - 1
    fc = [fmpq(0)] * (deg + 1)
    for m in range(deg, 1, -1):
        fc[m - 1] = (ec[m] - (1 - 2 * m) * fc[m]) / (2 * (m - 1))
    if deg >= 1:
        assert (1 - 2 * 1) * fc[1] == ec[1], "nonzero integral"
    return Cls(ev, fmpq_poly(fc[:deg]) if deg >= 1 else fmpq_poly([]))


def derive(orders):
    t3 = Cls(T**3, fmpq_poly([]))
    t3_weight = integral_over_pi(T**3)
    zero = Cls(fmpq_poly([]), fmpq_poly([]))
    g = [Cls(ONE, fmpq_poly([]))]
    cube = [Cls(ONE, fmpq_poly([]))]
    dp, p, flux, lift, torque = [], [], [], [], []
    for k in range(orders + 1):
        if k == 0:
            conv = zero
        else:
            g.append(p[k - 1].times_t(1))
            gk = zero
            for j in range(1, k + 1):
                gk = gk + (g[j] * cube[k - j]).scale(fmpq(4 * j - k, k))
            cube.append(gk)
            conv = zero
            for j in range(1, k + 1):
                conv = conv + cube[j] * dp[k - j]
        known = g[k].times_t(2).scale(-6) - conv
        c = -integral_over_pi(known.e) / t3_weight
        dpk = known + t3.scale(c)
        pk = decaying_antiderivative(dpk)
        flux.append(c)
        lift.append(integral_over_pi(pk.e))
        # Gamma = int x p = int x^2 O = int ((1 - t)/t) O
        torque.append(integral_over_pi(over_t((ONE - T) * pk.o)))
        dp.append(dpk)
        p.append(pk)
    return p, flux, lift, torque


def main():
    orders = int(sys.argv[1])
    p, flux, lift, torque = derive(orders)
    out = {
        "orders": orders,
        "flint": flint.__version__,
        "lift_over_pi": [str(v) for v in lift],
        "flux_constant": [str(v) for v in flux],
        "torque_over_pi": [str(v) for v in torque],
    }
    if "--pressure" in sys.argv:
        out["pressure"] = [{"even": str(q.e), "odd": str(q.o)} for q in p]
    print(json.dumps(out))


if __name__ == "__main__":
    main()
