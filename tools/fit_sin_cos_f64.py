#!/usr/bin/env python3
"""The f64 polynomial pair of src/special/sin_cos_quadrant.rs.

sin d = d (1 + u P(u)) and cos d = 1 + u (-1/2 + u Q(u)), u = d², on
d in [0, pi/4], P and Q of degree 5: Chebyshev fits (mpmath's chebyfit at
40 digits, near the least maximum error) of the remainders
P(u) = (sin(sqrt u)/sqrt u - 1)/u and Q(u) = (cos(sqrt u) - 1 + u/2)/u²,
with the leading terms fixed so that tiny d keep their relative precision.
Prints the coefficients, then the error of the pair evaluated in f64
(Python floats are IEEE doubles: Horner's rule and the crate's fold at
pi/4, operation for operation) against mpmath's sin and cos on 400 001
angles of [0, pi/2], beside the Taylor pair to d^17 and d^18 that it
replaces, in units of the result's ulp.

    python3 tools/fit_sin_cos_f64.py      # needs mpmath
"""
import math

import mpmath as mp

mp.mp.dps = 40


def fit(f, degree):
    top = (mp.pi / 4) ** 2
    coeffs, err = mp.chebyfit(f, [0, top], degree + 1, error=True)
    # chebyfit lists the highest power first.
    return [float(c) for c in reversed(coeffs)], err


def p_rest(u):
    if u == 0:
        return mp.mpf(-1) / 6
    r = mp.sqrt(u)
    return (mp.sin(r) / r - 1) / u


def q_rest(u):
    if u == 0:
        return mp.mpf(1) / 24
    return (mp.cos(mp.sqrt(u)) - 1 + u / 2) / (u * u)


def horner(c, x):
    acc = c[-1]
    for v in reversed(c[:-1]):
        acc = v + x * acc
    return acc


PIO2 = math.pi / 2
PIO2_REST = 6.123233995736766e-17


def pair(x, sin_c, cos_c):
    fold = x > PIO2 * 0.5
    d = (PIO2 - x) + PIO2_REST if fold else x
    u = d * d
    s, c = d * horner(sin_c, u), horner(cos_c, u)
    return (c, s) if fold else (s, c)


def ulps(got, want):
    want = mp.mpf(want)
    return float(abs(mp.mpf(got) - want) / mp.mpf(math.ulp(float(want))))


def main():
    p, ep = fit(p_rest, 5)
    q, eq = fit(q_rest, 5)
    sin_c = [1.0] + p
    cos_c = [1.0, -0.5] + q
    print("sin:", ", ".join(repr(v) for v in sin_c), f"(fit of P {float(ep):.2e})")
    print("cos:", ", ".join(repr(v) for v in cos_c), f"(fit of Q {float(eq):.2e})")
    taylor_sin = [(-1) ** k / math.factorial(2 * k + 1) for k in range(9)]
    taylor_cos = [(-1) ** k / math.factorial(2 * k) for k in range(10)]
    n = 400000
    worst = {"minimax": [0.0, 0.0], "taylor": [0.0, 0.0]}
    for i in range(n + 1):
        x = PIO2 * i / n
        ts, tc = mp.sin(x), mp.cos(x)
        for name, (sc, cc) in (("minimax", (sin_c, cos_c)), ("taylor", (taylor_sin, taylor_cos))):
            s, c = pair(x, sc, cc)
            w = worst[name]
            if x > 0:
                w[0] = max(w[0], ulps(s, ts))
            w[1] = max(w[1], ulps(c, tc))
    for name, (ws, wc) in worst.items():
        print(f"{name}: sin within {ws:.3f} ulp, cos within {wc:.3f} ulp")


if __name__ == "__main__":
    main()
