#!/usr/bin/env python3
"""The f32-class polynomial pair of src/special/sin_cos_quadrant.rs.

sin d = d (1 + u (s1 + u (s2 + u s3))) and cos d = 1 + u (c1 + u (c2 +
u (c3 + u c4))), u = d², on d in [0, pi/4]: Lawson's iteration (iteratively
reweighted least squares, converging to the least maximum) on the relative
error, the leading 1 fixed so that tiny d keep their relative precision.
Prints the coefficients rounded to f32 and the error of the pair evaluated
in f32 (numpy float32, Horner's rule, with the fold at pi/4 of the crate)
against float64 sin and cos on 400 001 f32 angles of [0, pi/2].

    python3 tools/fit_sin_cos_f32.py      # needs numpy
"""
import numpy as np


def lawson(target, basis, weight, iters=200):
    w = np.ones(len(target)) / len(target)
    for _ in range(iters):
        root = np.sqrt(w)
        c, *_ = np.linalg.lstsq(basis * (root * weight)[:, None], target * root * weight, rcond=None)
        r = np.abs(weight * (target - basis @ c))
        w = w * r
        w /= w.sum()
    return c, r.max()


def main():
    d = np.linspace(1e-6, np.pi / 4, 20001)
    u = d * d
    s, es = lawson(np.sin(d) / d - 1, np.stack([u, u**2, u**3], 1), d / np.sin(d))
    c, ec = lawson(np.cos(d) - 1, np.stack([u, u**2, u**3, u**4], 1), 1 / np.cos(d))
    s32 = [np.float32(v) for v in s]
    c32 = [np.float32(v) for v in c]
    print("sin: 1,", ", ".join(repr(float(v)) for v in s32), f"(fit {es:.2e})")
    print("cos: 1,", ", ".join(repr(float(v)) for v in c32), f"(fit {ec:.2e})")
    x = np.linspace(0, np.pi / 2, 400001).astype(np.float32)
    pio2 = np.float32(np.pi / 2)
    lo = np.float32(np.pi / 2 - np.float64(pio2))
    fold = x > np.float32(np.pi / 4)
    dd = np.where(fold, (pio2 - x) + lo, x).astype(np.float32)
    uu = dd * dd
    one = np.float32(1)
    sn = dd * (one + uu * (s32[0] + uu * (s32[1] + uu * s32[2])))
    cs = one + uu * (c32[0] + uu * (c32[1] + uu * (c32[2] + uu * c32[3])))
    sn, cs = np.where(fold, cs, sn), np.where(fold, sn, cs)
    xs = x.astype(np.float64)
    eps = float(np.finfo(np.float32).eps)
    rs = np.abs(sn - np.sin(xs)) / (eps * np.abs(np.sin(xs)))
    rc = np.abs(cs - np.cos(xs)) / (eps * np.abs(np.cos(xs)))
    print(f"in f32: sin within {rs[1:].max():.3f} eps, cos within {rc[:-1].max():.3f} eps")


if __name__ == "__main__":
    main()
