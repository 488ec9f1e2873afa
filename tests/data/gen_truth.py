#!/usr/bin/env python3
"""Independent high-precision truth for the projcap tests.

This script does not use the crate. It evaluates the closed forms of docs/math.md
(§3, §4, §5, §20) in mpmath at high precision, where their cancellations are
harmless, and checks them against direct numerical integration of the §3
membership test. It writes:

  area_truth.csv    alpha,beta,area            (F for each grid cap)
  sample_truth.csv  map,alpha,beta,s,t,x,y,z,big,ds_da,ds_db,dt_da,dt_db
                    (map: parallel, radial, or cutdisk for caps whose
                    centre is above the horizon, §20)
                    (the exact image of (s, t) under each map, the index of
                    its largest component, and the derivatives of the exact
                    inverse map with respect to the two other components, so a
                    test can turn a returned direction's error into errors in
                    s and t)

Every alpha and beta is an f32 value (written exactly), so the same table is
the truth for both precisions: the exact F of the given, already rounded,
inputs.

Usage: python3 tests/data/gen_truth.py   (needs mpmath and numpy; a few minutes)
"""

import csv
import os

import mpmath as mp
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def f32(v):
    return float(np.float32(v))


def grid():
    """(alpha, beta) pairs, all exactly representable in f32."""
    caps = set()
    half_pi = f32(np.pi / 2)  # rounds up: the crate clamps cos at 0
    alphas = [1e-4, 1e-3, 0.00465, 0.02, 0.1, 0.3, 0.7, 1.0, 1.3, 1.5, 1.5707, half_pi]
    fracs = [-0.9, -0.7, -0.5, -0.2, -1e-3, 0.0, 1e-3, 0.3, 0.7, 0.99, 0.9999, 1.0, 1.0001, 1.5, 3.0]
    for a in alphas:
        a = f32(a)
        for fr in fracs:
            b = f32(a * fr)
            if abs(b) <= half_pi:
                caps.add((a, b))
        # thin lunes: delta/alpha log-spaced, beta = -(alpha - delta) (rounded
        # to f32; the truth is for the rounded beta), down to 1e-7 and to the
        # smallest f32 step above -alpha
        for e in list(np.logspace(-4, -0.5, 8)) + [1e-7, 1e-6, 1e-5]:
            b = f32(-(a - f32(a * e)))
            if b > -a:
                caps.add((a, b))
        caps.add((a, float(np.nextafter(np.float32(-a), np.float32(0), dtype=np.float32))))
        # a few ulps around the case boundaries beta = alpha and beta = 0
        a32 = np.float32(a)
        for k in (1, 4):
            caps.add((a, float(np.nextafter(a32, np.float32(0), dtype=np.float32) if k == 1 else a32 * np.float32(1 - 4e-7))))
            caps.add((a, float(np.float32(1e-30) * k)))
            caps.add((a, float(-np.float32(1e-30) * k)))
        caps.add((a, half_pi))
    # sun-sized caps at and just below the horizon
    sun = f32(0.00465)
    for b in (0.004, 0.002, 0.0005, 0.0, -0.0005, -0.002, -0.004, -0.0046, -0.00464):
        caps.add((sun, f32(b)))
    # §11 inputs, rounded to f32
    for a, b in [(0.3, 0.5), (0.3, 0.1), (0.3, -0.1), (1.0, 0.0), (0.8, 0.0001), (1.2, -0.9),
                 (1.5, 1.5), (0.02, -0.015)]:
        caps.add((f32(a), f32(b)))
    return sorted(caps)


class Cap:
    """Closed-form geometry of §3 in mpmath."""

    def __init__(self, alpha, beta):
        a = mp.mpf(alpha)
        b = mp.mpf(beta)
        self.a, self.b = a, b
        self.sa, self.ca = mp.sin(a), mp.cos(a)
        if self.ca < 0:  # alpha = f32(pi/2) rounds above pi/2: clamp as the crate documents
            self.ca = mp.mpf(0)
            self.sa = mp.mpf(1)
        self.sb, self.cb = mp.sin(b), mp.cos(b)
        if self.cb < 0:  # |beta| = f32(pi/2) rounds above pi/2: the same clamp
            self.cb = mp.mpf(0)
            self.sb = mp.sign(b)
        self.xe = self.ca * self.cb
        self.ax = self.sa * abs(self.sb)
        self.ay = self.sa
        if b <= -a:
            self.case = "hidden"
        elif b < 0:
            self.case = "lune"
        elif b < a:
            self.case = "ellipse_lune"
        else:
            self.case = "full"
        if self.case in ("lune", "ellipse_lune"):
            self.xl = self.ca / self.cb
            self.yl = mp.sqrt(mp.sin(a - b) * mp.sin(a + b)) / self.cb
            self.u = self.ca / self.sa * mp.tan(abs(b))
            self.L = (seg(self.xl) - self.ax * self.ay * seg(self.u)) / 2
            self.phil = mp.atan2(self.yl, self.xl - self.xe)
        else:
            self.L = mp.mpf(0)
        self.F = self.area()

    def area(self):
        axay = self.ax * self.ay
        if self.case == "hidden":
            return mp.mpf(0)
        if self.case == "full":
            return mp.pi * axay
        if self.case == "ellipse_lune":
            return axay * (mp.pi - seg(self.u)) + seg(self.xl)
        return seg(self.xl) - axay * seg(self.u)

    def inside(self, x, y):
        r2 = x * x + y * y
        if r2 > 1:
            return False
        return x * self.cb + mp.sqrt(1 - r2) * self.sb >= self.ca

    # ---- parallel map (§4), ellipse/circle form of the chord ----
    def ymax(self):
        return self.yl if self.case == "lune" else self.ay

    def chord(self, y):
        wE = abs(self.sb) * mp.sqrt(max(self.sa ** 2 - y * y, 0))
        xmin = self.xe - wE if self.sb >= 0 else self.xe + wE
        if self.case in ("lune", "ellipse_lune") and y <= self.yl:
            xmax = mp.sqrt(1 - y * y)
        else:
            xmax = self.xe + wE
        return xmin, xmax

    def A_par(self, y):
        I = lambda v: (v * mp.sqrt(max(1 - v * v, 0)) + mp.asin(min(v, 1))) / 2
        AE = self.ax * self.ay * I(y / self.ay) if self.ay > 0 else mp.mpf(0)
        AC = I(y) - self.xe * y
        if self.case == "full":
            return 2 * AE
        if self.case == "ellipse_lune":
            return AC + AE if y <= self.yl else 2 * AE + self.L
        return AC - AE

    # ---- radial map (§5) ----
    def rE(self, th):
        return self.ax / mp.sqrt(1 - self.cb ** 2 * mp.sin(th) ** 2)

    def rC(self, th):
        return mp.sqrt(1 - self.xe ** 2 * mp.sin(th) ** 2) - self.xe * mp.cos(th)

    def A_rE(self, th):
        return self.ax * self.ay * mp.atan2(abs(self.sb) * mp.sin(th), mp.cos(th)) / 2

    def A_rC(self, th):
        xe, s, c = self.xe, mp.sin(th), mp.cos(th)
        return (th - mp.asin(xe * s) + xe * xe * s * c - xe * s * mp.sqrt(1 - xe * xe * s * s)) / 2

    def A_rad(self, th):
        if self.case == "full":
            return self.A_rE(th)
        if self.case == "ellipse_lune":
            return self.A_rC(th) if th <= self.phil else self.A_rE(th) + self.L
        return self.A_rC(th) - self.A_rE(th)

    def thmax(self):
        return self.phil if self.case == "lune" else mp.pi

    def rlim(self, th):
        if self.case == "full":
            return mp.mpf(0), self.rE(th)
        if self.case == "ellipse_lune":
            return mp.mpf(0), (self.rC(th) if th <= self.phil else self.rE(th))
        return self.rE(th), self.rC(th)


    # ---- cut-disk map (§20): chords x = const, t the area left of them ----
    def xt(self):
        """Where the ellipse part ends: the tangency chord, or the ellipse's
        right end for a full cap."""
        return self.xl if self.case == "ellipse_lune" else self.xe + self.ax

    def A_cd(self, x):
        axay = self.ax * self.ay
        if self.ax == 0:
            # beta = 0: the ellipse is a segment, the region the circle's.
            return seg(self.xl) - seg(min(max(x, self.xl), mp.mpf(1)))
        if x <= self.xt():
            xi = min(max((self.xe - x) / self.ax, mp.mpf(-1)), mp.mpf(1))
            return axay * seg(xi)
        xi_t = (self.xe - self.xl) / self.ax
        return axay * seg(xi_t) + seg(self.xl) - seg(min(x, mp.mpf(1)))

    def h_cd(self, x):
        """Half the chord at x: the ellipse's, or the unit circle's beyond
        the tangency chord."""
        if x <= self.xt() and self.ax > 0:
            xi = (self.xe - x) / self.ax
            return self.ay * mp.sqrt(max(1 - xi * xi, 0))
        return mp.sqrt(max(1 - x * x, 0))

    def x_range_cd(self):
        return self.xe - self.ax, (mp.mpf(1) if self.case == "ellipse_lune" else self.xe + self.ax)


def area_left_by_membership(cap, c):
    """Area of {region ∩ x ≤ c} as ∫ 2 Y(x) dx, Y(x) the half chord at x
    found by bisection on the §3 membership test (not from the cut-disk
    map's closed forms)."""
    lo, _ = cap.x_range_cd()

    def half(x):
        top = mp.sqrt(max(1 - x * x, 0))
        if not cap.inside(x, mp.mpf(0)):
            return mp.mpf(0)
        a_in, b_out = mp.mpf(0), top
        for _ in range(110):
            m = (a_in + b_out) / 2
            if cap.inside(x, m):
                a_in = m
            else:
                b_out = m
        return a_in

    pts = [lo, c] if not (cap.case == "ellipse_lune" and lo < cap.xl < c) else [lo, cap.xl, c]
    with mp.workdps(30):
        return 2 * mp.quad(half, pts)


def seg(c):
    return mp.acos(c) - c * mp.sqrt(1 - c * c)


def bisect(f, target, lo, hi):
    """Solve increasing f(x) = target on [lo, hi] to working precision."""
    for _ in range(mp.mp.prec + 8):
        mid = (lo + hi) / 2
        if f(mid) < target:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def area_by_integration(cap):
    """F = 2 ∫ (x_max − x_min) dy from the §3 membership test alone: the chord
    ends are found by bisection on membership, not from the closed forms."""
    if cap.case == "hidden":
        return mp.mpf(0)

    def chord_len(y):
        # On the line y = const the visible x form an interval around the most
        # inside point: x = rho cos(beta) (the point of the circle x² + z² = rho²
        # nearest the cap centre), or the horizon point x = rho when beta < 0.
        rho = mp.sqrt(1 - y * y)
        x_in = rho * cap.cb * (1 - mp.mpf(10) ** -22) if cap.sb >= 0 else rho * (1 - mp.mpf(10) ** -22)
        if not cap.inside(x_in, y):
            return mp.mpf(0)

        def edge(a_in, b_out):
            for _ in range(110):
                m = (a_in + b_out) / 2
                if m * m + y * y < 1 and cap.inside(m, y):
                    a_in = m
                else:
                    b_out = m
            return a_in

        lo_in = hi_in = x_in
        return edge(hi_in, rho) - edge(lo_in, -rho)

    ym = cap.ymax()
    pts = [0, ym] if cap.case != "ellipse_lune" else [0, cap.yl, ym]
    with mp.workdps(30):
        return 2 * mp.quad(chord_len, pts)


def with_derivatives(st, d):
    """The exact direction d, the index of its largest component, and the
    derivatives of the exact inverse map (s, t) with respect to the two other
    components, the largest being recomputed from them on the unit sphere.
    Tests judge a direction by its two smaller components (they carry full
    relative precision; the largest does not need to)."""
    big = max(range(3), key=lambda i: abs(d[i]))
    others = [i for i in range(3) if i != big]
    sgn = 1 if d[big] >= 0 else -1

    def st_of(pa, pb):
        v = list(d)
        v[others[0]], v[others[1]] = pa, pb
        v[big] = sgn * mp.sqrt(1 - pa * pa - pb * pb)
        return st(v[0], v[1])

    h = mp.mpf(10) ** -28
    pa, pb = d[others[0]], d[others[1]]
    s1, t1 = st_of(pa + h, pb)
    s0, t0 = st_of(pa - h, pb)
    ds_da, dt_da = (s1 - s0) / (2 * h), (t1 - t0) / (2 * h)
    s1, t1 = st_of(pa, pb + h)
    s0, t0 = st_of(pa, pb - h)
    ds_db, dt_db = (s1 - s0) / (2 * h), (t1 - t0) / (2 * h)
    return (d[0], d[1], d[2], big, ds_da, ds_db, dt_da, dt_db)


def sample_rows(a, b):
    """The exact images of the (s, t) grid under both maps for one cap, at
    the working precision: rows of sample_truth.csv."""
    out = []
    cap = Cap(a, b)
    if cap.case == "hidden" or cap.F == 0:
        return out
    # skip caps whose lune is so thin that the working digits would not resolve it
    if cap.F < mp.mpf(10) ** -40:
        return out
    svals = [mp.mpf("0.05"), mp.mpf("0.5"), mp.mpf("0.95")]
    tvals = [mp.mpf("0.03"), mp.mpf("0.3"), mp.mpf("0.5"), mp.mpf("0.62"), mp.mpf("0.9"), mp.mpf("0.995")]
    for s in svals:
        for t in tvals:
            tp = 2 * t - 1
            sign = 1 if tp >= 0 else -1
            target = abs(tp) * cap.F / 2
            # parallel
            y = bisect(cap.A_par, target, mp.mpf(0), cap.ymax())
            xmin, xmax = cap.chord(y)
            x = (1 - s) * xmin + s * xmax
            z = mp.sqrt(max(1 - x * x - y * y, 0))

            def st_par(xx, yy):
                lo, hi = cap.chord(abs(yy))
                a_ = cap.A_par(abs(yy)) / cap.F
                return (xx - lo) / (hi - lo), (mp.mpf(1) / 2 + a_ if yy >= 0 else mp.mpf(1) / 2 - a_)

            out.append(("parallel", a, b, s, t) + with_derivatives(st_par, [x, sign * y, z]))
            # radial
            th = bisect(cap.A_rad, target, mp.mpf(0), cap.thmax())
            r0, r1 = cap.rlim(th)
            r = mp.sqrt((1 - s) * r0 ** 2 + s * r1 ** 2)
            x = cap.xe + r * mp.cos(th)
            yr = r * mp.sin(th)
            z = mp.sqrt(max(1 - x * x - yr * yr, 0))

            def st_rad(xx, yy):
                thh = mp.atan2(abs(yy), xx - cap.xe)
                q0, q1 = cap.rlim(thh)
                rr2 = (xx - cap.xe) ** 2 + yy ** 2
                a_ = cap.A_rad(thh) / cap.F
                return (rr2 - q0 ** 2) / (q1 ** 2 - q0 ** 2), (mp.mpf(1) / 2 + a_ if yy >= 0 else mp.mpf(1) / 2 - a_)

            out.append(("radial", a, b, s, t) + with_derivatives(st_rad, [x, sign * yr, z]))
            # cut-disk (caps whose centre is above the horizon)
            if cap.case in ("full", "ellipse_lune"):
                lo, hi = cap.x_range_cd()
                x = bisect(cap.A_cd, t * cap.F, lo, hi)
                y = (2 * s - 1) * cap.h_cd(x)
                z = mp.sqrt(max(1 - x * x - y * y, 0))

                def st_cd(xx, yy):
                    return yy / (2 * cap.h_cd(xx)) + mp.mpf(1) / 2, cap.A_cd(xx) / cap.F

                out.append(("cutdisk", a, b, s, t) + with_derivatives(st_cd, [x, y, z]))
    return out


def main():
    caps = grid()
    rows = []
    mp.mp.dps = 120
    for a, b in caps:
        cap = Cap(a, b)
        rows.append((a, b, cap.F))
    # Self-check of the closed form against integration of membership (a sample).
    for a, b in [(0.3, 0.5), (0.3, 0.1), (0.3, -0.1), (1.2, -0.9), (1.0, 0.0)]:
        cap = Cap(f32(a), f32(b))
        q = area_by_integration(cap)
        assert abs(q / cap.F - 1) < 1e-6, (a, b, q, cap.F)
    # The cut-disk map's partial area against membership integration.
    for a, b in [(0.3, 0.5), (0.3, 0.1), (1.0, 0.0001), (1.2, 0.4)]:
        cap = Cap(f32(a), f32(b))
        lo, hi = cap.x_range_cd()
        for frac in (0.3, 0.7, 0.95):
            c = lo + frac * (hi - lo)
            q = area_left_by_membership(cap, c)
            assert abs(q - cap.A_cd(c)) < 1e-9 * cap.F, (a, b, frac, q, cap.A_cd(c))
    with open(os.path.join(HERE, "area_truth.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["alpha", "beta", "area"])
        for a, b, F in rows:
            w.writerow([repr(a), repr(b), mp.nstr(F, 20, strip_zeros=False)])

    mp.mp.dps = 60
    sample_caps = [(a, b) for (a, b) in caps if a in (f32(0.00465), f32(0.1), f32(0.7), f32(1.3), f32(1.5707))]
    # Thin lunes ((alpha + beta)/alpha below 1e-3) cancel tens of digits in
    # the closed forms: their rows are computed at 100 digits and checked
    # against 140 (the exact direction to 1e-40 of its scale; the inverse
    # map's derivatives, finite differences the tests use only to turn a
    # direction error into an error in s and t, to 1e-9).
    def is_thin(a, b):
        return b < 0 and (a + b) / a < 1e-3

    out = []
    thin = 0
    for a, b in sample_caps:
        if not is_thin(a, b):
            out += sample_rows(a, b)
            continue
        with mp.workdps(100):
            thin_rows = sample_rows(a, b)
        with mp.workdps(140):
            check = sample_rows(a, b)
        assert len(thin_rows) == len(check), (a, b)
        for r0, r1 in zip(thin_rows, check):
            # row: map, alpha, beta, s, t, x, y, z, big, 4 derivatives
            for k, (v0, v1) in enumerate(zip(r0[3:], r1[3:])):
                if isinstance(v0, int):
                    assert v0 == v1, (a, b, r0[:5])
                    continue
                tol = mp.mpf(10) ** (-40 if k < 5 else -9)
                scale = max(abs(mp.mpf(v1)), mp.mpf(10) ** -20)
                assert abs(mp.mpf(v0) - mp.mpf(v1)) <= tol * scale, (a, b, r0[:5], k, v0, v1)
        out += thin_rows
        thin += 1
    print(thin, "thin lunes at 100 digits, converged against 140")
    with open(os.path.join(HERE, "sample_truth.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["map", "alpha", "beta", "s", "t", "x", "y", "z", "big", "ds_da", "ds_db", "dt_da", "dt_db"])
        for row in out:
            m, a, b = row[:3]
            w.writerow([m, repr(a), repr(b)] + [v if isinstance(v, int) else mp.nstr(mp.mpf(v), 25, strip_zeros=False) for v in row[3:]])
    print(len(rows), "caps,", len(out), "samples")


if __name__ == "__main__":
    main()
