"""Fits of `special::tangent_gap_rest` (src/special/tangent_gap.rs).

g(v) = 2v - asin v - v sqrt(1 - v^2) is twice the area between the unit
circle and its tangent x = 1 from height 0 to v; its series is
v^3/3 + v^5/20 + v^7/56 + ..., and the rest r(v) = g(v) - v^3/3 is what the
thin lunes' partial area needs (docs/math.md, section 12). Two forms:

- in u = v^2 on [0, 1/4]: r(v) / v^5 = V(u) (analytic there: the nearest
  singularity of g is at v = 1, i.e. u = 1);
- in t = theta^2 on [0, (pi/2)^2], for v = sin theta:
  r(sin theta) / theta^5 = A(t), an entire function of t
  (2 sin theta - theta - sin theta cos theta - sin^3 theta / 3).

Each is the Chebyshev interpolant of the function at 50 digits
(mpmath.chebyfit), of the degree that puts its relative error below the
precision's rounding: f32 V degree 5 (7.6e-9), A degree 6 (4.2e-9); f64
V degree 13 (9e-19), A degree 11 (3e-19). The script checks each on 2 000
points and prints the Rust tables (lowest degree first).

Run: python3 tools/fit_tangent_gap.py   (mpmath)
"""
import mpmath as mp

mp.mp.dps = 50


def rest_v(u):
    u = mp.mpf(u)
    if u == 0:
        return mp.mpf(1) / 20
    v = mp.sqrt(u)
    return (2 * v - mp.asin(v) - v * mp.sqrt(1 - v * v) - v**3 / 3) / v**5


def rest_angle(t):
    t = mp.mpf(t)
    if t == 0:
        return mp.mpf(1) / 20
    a = mp.sqrt(t)
    s, c = mp.sin(a), mp.cos(a)
    return (2 * s - a - s * c - s**3 / 3) / a**5


def literal(x):
    text = repr(float(x))
    mant, _, exp = text.partition("e")
    sign = "-" if mant.startswith("-") else ""
    mant = mant.lstrip("-")
    whole, _, frac = mant.partition(".")
    frac = "_".join(frac[i:i + 3] for i in range(0, len(frac), 3))
    return f"{sign}{whole}.{frac}" + (f"e{exp}" if exp else "")


def fit(name, f, hi, degree):
    poly, _ = mp.chebyfit(f, [0, hi], degree + 1, error=True)
    coeffs = list(reversed(poly))
    worst = max(
        abs(mp.polyval(poly, x) - f(x)) / abs(f(x)) for x in mp.linspace(0, hi, 2000)
    )
    print(f"/// {name}, degree {degree}: relative error {mp.nstr(worst, 2)}.")
    print(f"const {name}: Table<{degree + 1}> = table![")
    for c in coeffs:
        print(f"    {literal(c)},")
    print("];")


fit("ON_SINE_5", rest_v, mp.mpf(1) / 4, 5)
fit("ON_ANGLE_6", rest_angle, (mp.pi / 2) ** 2, 6)
fit("ON_SINE_13", rest_v, mp.mpf(1) / 4, 13)
fit("ON_ANGLE_11", rest_angle, (mp.pi / 2) ** 2, 11)
