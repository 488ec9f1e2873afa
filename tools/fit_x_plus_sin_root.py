"""Fits of the f32 method of `special::x_plus_sin_root` (src/special/x_plus_sin_root.rs).

The root phi in [0, pi/2] of 2 phi + sin 2 phi = c, with sin phi and cos phi,
as polynomials evaluated in f64 (their error far below an f32 ulp):

- c <= C_SPLIT = 0.6 pi, in u = c^2:
  phi / c = P(u), sin phi / c = S(u), cos phi = C(u);
- c > C_SPLIT, with d = pi - c, q = (6 d)^(1/3) (e = pi - 2 phi closes like q)
  and w = q^2: e / q = E(w), cos phi / q = R(w), sin phi = U(w).

Each polynomial has degree 6, fitted for least maximum relative error
(Lawson's iteratively reweighted least squares) on 4000 Chebyshev points of
its range, the root computed with mpmath at 40 digits; the script then checks
every fit on 20 000 other points and prints the Rust tables.

Run: python3 tools/fit_x_plus_sin_root.py   (numpy, mpmath)
"""
import mpmath as mp
import numpy as np

mp.mp.dps = 40
SPLIT = 0.6
DEG = 6


def root_x(c):
    """x in [0, pi] with x + sin x = c (40 digits)."""
    c = mp.mpf(c)
    start = c / 2 if c < 2 else mp.pi - (6 * (mp.pi - c)) ** (mp.mpf(1) / 3)
    return mp.findroot(lambda x: x + mp.sin(x) - c, start)


def fit(xs, ys, deg, iters=40):
    a = np.vander(xs, deg + 1, increasing=True)
    w = np.ones_like(xs)
    for _ in range(iters):
        sw = np.sqrt(w) / np.abs(ys)
        coef, *_ = np.linalg.lstsq(a * sw[:, None], ys * sw, rcond=None)
        err = np.abs(a @ coef - ys) / np.abs(ys)
        w = w * (err / err.max() + 1e-3)
        w /= w.sum()
    return coef


def cheb(lo, hi, n, shift=0.5):
    k = np.arange(n) + shift
    return lo + (hi - lo) * (0.5 - 0.5 * np.cos(np.pi * k / n))


def branch_a(cs):
    phi = [root_x(c) / 2 for c in cs]
    u = cs**2
    return u, {
        "P": np.array([float(p / c) for p, c in zip(phi, cs)]),
        "S": np.array([float(mp.sin(p) / c) for p, c in zip(phi, cs)]),
        "C": np.array([float(mp.cos(p)) for p in phi]),
    }


def branch_b(ds):
    e = [mp.pi - root_x(mp.pi - mp.mpf(d)) for d in ds]
    q = [(6 * mp.mpf(d)) ** (mp.mpf(1) / 3) for d in ds]
    w = np.array([float(x * x) for x in q])
    return w, {
        "E": np.array([float(a / b) for a, b in zip(e, q)]),
        "R": np.array([float(mp.sin(a / 2) / b) for a, b in zip(e, q)]),
        "U": np.array([float(mp.cos(a / 2)) for a in e]),
    }


def main():
    split = SPLIT * np.pi
    fits = {}
    u, ys = branch_a(cheb(0.0, split, 4000))
    for name, y in ys.items():
        fits[name] = fit(u, y, DEG)
    w, ys = branch_b(cheb(0.0, np.pi - split, 4000))
    for name, y in ys.items():
        fits[name] = fit(w, y, DEG)
    # Check on other points (including the range ends).
    u, ys = branch_a(np.linspace(split / 20000, split, 20000))
    worst = {n: np.max(np.abs(np.polyval(fits[n][::-1], u) - y) / np.abs(y)) for n, y in ys.items()}
    w, ys = branch_b(np.linspace((np.pi - split) / 20000, np.pi - split, 20000))
    worst.update({n: np.max(np.abs(np.polyval(fits[n][::-1], w) - y) / np.abs(y)) for n, y in ys.items()})
    for name in "PSCERU":
        print(f"// {name}: max relative error {worst[name]:.2e}")
        print(f"const {name}: [f64; {DEG + 1}] = [")
        for k in fits[name]:
            print(f"    {float(k)!r},")
        print("];")


if __name__ == "__main__":
    main()
