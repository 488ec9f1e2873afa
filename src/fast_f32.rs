//! `FastF32`: f32 whose sine, cosine and arctangent are short polynomials in
//! plain f32 (feature `micromath`, whose approximations are the fallback
//! beyond their ranges), an opt-in scalar for firmware whose libm is slow:
//! libm's f32 trigonometry works in f64 inside, which an FPU without double
//! precision emulates. The robustness of §9 needs relative accuracy
//! at small angles, and these keep it (a few ulps, below).
//!
//! *Method.* micromath's own sin, cos and atan2 (`micromath::F32Ext`,
//! accurate to about 1e-3 absolute) are not relative-accurate near their
//! zeros, where §9 needs relative accuracy (the small angles of tiny caps).
//! So
//! this scalar evaluates them as short Taylor polynomials in plain f32 —
//! no f64 anywhere, which is what makes libm's sinf slow on an FPU without
//! double precision — and keeps micromath only as the fallback outside
//! their ranges:
//! - sin and cos for |x| ≤ 9π/4 (the cone's azimuth goes to 2π) on
//!   d = |x| − kπ/2 (k = 0..4), |d| ≤ π/4, with each kπ/2 in two parts
//!   (Cody–Waite) so that d keeps its relative
//!   precision near the zeros: sin d = d(1 − d²/6(1 − d²/20(1 − d²/42(1 −
//!   d²/72)))), cos d = 1 − d²/2(1 − d²/12(1 − d²/30(1 − d²/56(1 − d²/90))));
//!   truncation below 2.5e-9 relative at |d| = π/4;
//! - atan2 (micromath's not used) from r = min/max(|x|, |y|) ≤ 1 and the
//!   octant, atan r by its
//!   Taylor polynomial to r²¹ below tan(π/8), else π/4 + atan((r − 1)/(r + 1))
//!   (truncation below 2e-10).
//!
//! sqrt, cbrt and hypot stay exact (libm: on a Cortex-M4F sqrt is one
//! instruction). Everything else is plain f32.
//!
//! *Error bound.* sin and cos within a few f32 ulps relative for |x| ≤ 9π/4
//! (beyond, micromath's 1.1e-3 absolute), atan2 within a few ulps; measured
//! in the tests. The crate's samplers use no angle beyond 2π. So the
//! projected area and the samples are accurate to a few times f32 rounding,
//! below the default libm path's but of its order (the lab charts both).
//! The default `f32` path is unchanged by this feature.
//!
//! *Special cases.* NaN in gives NaN (the samplers' clamps and error paths
//! still apply); atan2 follows IEEE 754 for zeros and infinities (±0, ±π,
//! ±π/4, ±3π/4); sin and cos of ±∞ are micromath's.

use crate::special::cbrt_f32;
use crate::Scalar;
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};
use micromath::F32Ext;

/// sin d for |d| ≤ π/4 (Taylor to d⁹, truncation below 2.5e-9 relative;
/// see the module documentation). The same series as the set-up's
/// `special::sin_cos_quadrant`, kept here with f32 literals: the generic
/// `special::horner` takes f64 coefficients, and on an FPU without f64 each
/// conversion to f32 is a library call (figures in the performance log).
#[inline]
fn sin_small(d: f32) -> f32 {
    let u = d * d;
    d * (1.0 - u / 6.0 * (1.0 - u / 20.0 * (1.0 - u / 42.0 * (1.0 - u / 72.0))))
}

/// cos d for |d| ≤ π/4 (Taylor to d¹⁰, truncation below 2e-10).
#[inline]
fn cos_small(d: f32) -> f32 {
    let u = d * d;
    1.0 - u / 2.0 * (1.0 - u / 12.0 * (1.0 - u / 30.0 * (1.0 - u / 56.0 * (1.0 - u / 90.0))))
}

/// atan t for |t| ≤ tan(π/8) (Taylor to t²¹; truncation below 2e-10
/// relative).
#[inline]
fn atan_small(t: f32) -> f32 {
    let u = t * t;
    let mut p = 1.0 / 21.0;
    for k in [19.0f32, 17.0, 15.0, 13.0, 11.0, 9.0, 7.0, 5.0, 3.0, 1.0] {
        p = 1.0 / k - u * p;
    }
    t * p
}

/// atan r for 0 ≤ r ≤ 1: [`atan_small`] below tan(π/8), else
/// π/4 + atan((r − 1)/(r + 1)).
#[inline]
fn atan_unit(r: f32) -> f32 {
    if r <= 0.414_213_57 {
        atan_small(r)
    } else {
        core::f32::consts::FRAC_PI_4 + atan_small((r - 1.0) / (r + 1.0))
    }
}

/// kπ/2 for k = 1..4 as (f32(kπ/2), kπ/2 − f32(kπ/2)) (Cody–Waite: a − kπ/2
/// is then (a − hi) − lo, the first difference exact by Sterbenz's lemma
/// for |a − kπ/2| ≤ π/4, so that d keeps its relative precision near the
/// zeros).
const MULTIPLES_OF_FRAC_PI_2: [(f32, f32); 4] = [
    (core::f32::consts::FRAC_PI_2, -4.371_139e-8),
    (core::f32::consts::PI, -8.742_278e-8),
    (4.712_389, -1.192_488_1e-8),
    (core::f32::consts::TAU, -1.748_455_5e-7),
];

/// (sin x, cos x) for |x| ≤ 9π/4 from the polynomials on d = |x| − kπ/2,
/// |d| ≤ π/4 (k = 0..4, the quadrant from k); micromath beyond.
#[inline]
fn sin_cos_f32(x: f32) -> (f32, f32) {
    let a = libm::fabsf(x);
    let sign = if x < 0.0 { -1.0 } else { 1.0 };
    if a <= core::f32::consts::FRAC_PI_4 {
        return (sin_small(x), cos_small(x));
    }
    // k = round(a / (π/2)), 1 ≤ k ≤ 4 below 9π/4.
    let k = (a * core::f32::consts::FRAC_2_PI + 0.5) as usize;
    let Some(&(hi, lo)) = k.checked_sub(1).and_then(|i| MULTIPLES_OF_FRAC_PI_2.get(i)) else {
        return F32Ext::sin_cos(x);
    };
    let d = (a - hi) - lo;
    let (sd, cd) = (sin_small(d), cos_small(d));
    let (s, c) = match k % 4 {
        1 => (cd, -sd),
        2 => (-sd, -cd),
        3 => (-cd, sd),
        _ => (sd, cd),
    };
    (sign * s, c)
}

/// hypot(x, y) in plain f32: hi · sqrt(1 + (lo/hi)²) with hi = max(|x|, |y|),
/// lo = min (no overflow or underflow of the squares; within 2 ulps).
/// libm's hypotf works in f64 inside. Special cases: an infinite argument
/// gives +∞ (also with NaN), else NaN gives NaN; hypot(0, 0) = 0.
fn hypot_f32(x: f32, y: f32) -> f32 {
    let (a, b) = (x.abs(), y.abs());
    if a.is_infinite() || b.is_infinite() {
        return f32::INFINITY;
    }
    if a.is_nan() || b.is_nan() {
        return f32::NAN;
    }
    let (hi, lo) = if a >= b { (a, b) } else { (b, a) };
    if hi == 0.0 {
        return 0.0;
    }
    let r = lo / hi;
    hi * libm::sqrtf(1.0 + r * r)
}

/// atan2(y, x) from atan of the ratio of the smaller to the larger of |y|
/// and |x| (≤ 1, [`atan_unit`]) and the octant, with IEEE 754's special
/// cases: two zeros give ±0 or ±π, two infinities ±π/4 or ±3π/4, a NaN NaN.
#[inline]
fn atan2_f32(y: f32, x: f32) -> f32 {
    use core::f32::consts::{FRAC_PI_2, PI};
    let (ay, ax) = (libm::fabsf(y), libm::fabsf(x));
    let (lo, hi) = if ay <= ax { (ay, ax) } else { (ax, ay) };
    let r = if hi == 0.0 {
        0.0
    } else if lo.is_infinite() {
        1.0
    } else {
        lo / hi
    };
    if r.is_nan() {
        return y + x;
    }
    let t = atan_unit(r);
    // The angle of (|x|, |y|) in [0, π/2], then the quadrant.
    let first = if ay <= ax { t } else { FRAC_PI_2 - t };
    // x is not NaN here: −0 takes the left half-plane too (IEEE 754).
    let angle = if x.is_sign_negative() {
        PI - first
    } else {
        first
    };
    libm::copysignf(angle, y)
}

/// An f32 whose sin, cos and atan2 are short f32 polynomials (micromath
/// beyond their ranges; see the module documentation).
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
pub struct FastF32(pub f32);

impl core::fmt::Display for FastF32 {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        core::fmt::Display::fmt(&self.0, f)
    }
}

impl From<f32> for FastF32 {
    fn from(v: f32) -> Self {
        FastF32(v)
    }
}

macro_rules! binop {
    ($tr:ident, $f:ident, $tra:ident, $fa:ident, $op:tt) => {
        impl $tr for FastF32 {
            type Output = FastF32;
            #[inline]
            fn $f(self, o: FastF32) -> FastF32 {
                FastF32(self.0 $op o.0)
            }
        }
        impl $tra for FastF32 {
            #[inline]
            fn $fa(&mut self, o: FastF32) {
                self.0 = self.0 $op o.0;
            }
        }
    };
}
binop!(Add, add, AddAssign, add_assign, +);
binop!(Sub, sub, SubAssign, sub_assign, -);
binop!(Mul, mul, MulAssign, mul_assign, *);

impl Div for FastF32 {
    type Output = FastF32;
    #[inline]
    fn div(self, o: FastF32) -> FastF32 {
        FastF32(self.0 / o.0)
    }
}

impl Neg for FastF32 {
    type Output = FastF32;
    #[inline]
    fn neg(self) -> FastF32 {
        FastF32(-self.0)
    }
}

impl Scalar for FastF32 {
    const ZERO: Self = FastF32(0.0);
    const ONE: Self = FastF32(1.0);
    const TWO: Self = FastF32(2.0);
    const HALF: Self = FastF32(0.5);
    const PI: Self = FastF32(core::f32::consts::PI);
    const FRAC_PI_2: Self = FastF32(core::f32::consts::FRAC_PI_2);
    const TAU: Self = FastF32(core::f32::consts::TAU);
    const EPSILON: Self = FastF32(f32::EPSILON);
    const MIN_POSITIVE: Self = FastF32(f32::MIN_POSITIVE);
    const MAX: Self = FastF32(f32::MAX);
    const MAX_ROOT_ITERATIONS: u32 = 48;
    const NAME: &'static str = "f32-micromath";
    const CHEAP_SIN_COS: bool = true;

    #[inline]
    fn from_f64(v: f64) -> Self {
        FastF32(v as f32)
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self.0 as f64
    }
    #[inline]
    fn sqrt(self) -> Self {
        FastF32(libm::sqrtf(self.0))
    }
    #[inline]
    fn cbrt(self) -> Self {
        FastF32(cbrt_f32(self.0))
    }
    #[inline]
    fn sin(self) -> Self {
        FastF32(sin_cos_f32(self.0).0)
    }
    #[inline]
    fn cos(self) -> Self {
        FastF32(sin_cos_f32(self.0).1)
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = sin_cos_f32(self.0);
        (FastF32(s), FastF32(c))
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        FastF32(atan2_f32(self.0, x.0))
    }
    #[inline]
    fn abs(self) -> Self {
        FastF32(libm::fabsf(self.0))
    }
    #[inline]
    fn hypot(self, y: Self) -> Self {
        FastF32(hypot_f32(self.0, y.0))
    }
    #[inline]
    fn copysign(self, sign: Self) -> Self {
        FastF32(libm::copysignf(self.0, sign.0))
    }
    #[inline]
    fn is_finite(self) -> bool {
        self.0.is_finite()
    }
    #[inline]
    fn is_nan(self) -> bool {
        self.0.is_nan()
    }
    #[inline]
    fn is_sign_negative(self) -> bool {
        self.0.is_sign_negative()
    }
}

#[cfg(test)]
mod tests {
    use super::FastF32;
    extern crate std;
    use crate::{Cap, ParallelMap, RadialMap, Sampler, Scalar};

    /// Relative error against f64's libm, in units of f32's ε.
    fn ulps(got: f32, exact: f64) -> f64 {
        if exact == 0.0 {
            return (got as f64).abs() / f32::EPSILON as f64;
        }
        ((got as f64 - exact) / exact).abs() / f32::EPSILON as f64
    }

    /// The f32-only cube root and hypot against f64's libm: within 2 ulps
    /// over magnitudes from subnormal to near overflow, and their special
    /// cases.
    #[test]
    fn cbrt_and_hypot_are_accurate() {
        let mut worst = (0.0f64, 0.0f64);
        let mut x = 1e-44f32;
        while x < 3e38 {
            for v in [x, -x, x * 1.37] {
                let e = ulps(super::cbrt_f32(v), (v as f64).cbrt());
                worst.0 = worst.0.max(e);
                for w in [v * 0.3, v * 1e-3, v * 7.0, 0.0] {
                    let exact = (v as f64).hypot(w as f64);
                    // (A subnormal result has fewer bits than ε counts.)
                    if exact >= f32::MIN_POSITIVE as f64 && exact <= f32::MAX as f64 {
                        let h = super::hypot_f32(v, w);
                        worst.1 = worst.1.max(ulps(h, exact));
                    }
                }
            }
            x *= 1.9;
        }
        assert!(worst.0 <= 2.0 && worst.1 <= 2.0, "{worst:?}");
        assert!(ulps(super::cbrt_f32(-8.0), -2.0) <= 2.0);
        assert!(super::cbrt_f32(f32::NAN).is_nan());
        assert_eq!(super::cbrt_f32(f32::NEG_INFINITY), f32::NEG_INFINITY);
        assert_eq!(super::hypot_f32(f32::INFINITY, f32::NAN), f32::INFINITY);
        assert!(super::hypot_f32(1.0, f32::NAN).is_nan());
        assert_eq!(super::hypot_f32(0.0, -0.0), 0.0);
        assert!(ulps(super::hypot_f32(2e38, 2e38), 2e38f32 as f64 * 2f64.sqrt()) <= 2.0);
    }

    /// sin and cos within a few ulps, relative, on |x| ≤ 9π/4: a uniform
    /// grid and the neighbourhoods of the zeros (kπ/2, |k| ≤ 4) down to 1e-7.
    #[test]
    fn sin_cos_are_relative_accurate() {
        let mut xs: std::vec::Vec<f32> = (0..=4000)
            .map(|k| (k as f32 / 4000.0 - 0.5) * 4.48 * core::f32::consts::PI)
            .collect();
        for centre in [0.0f64, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0, 4.0, -4.0] {
            for e in 2..=70 {
                let d = 10f64.powf(-(e as f64) / 10.0);
                for sgn in [1.0, -1.0] {
                    xs.push((centre * core::f64::consts::FRAC_PI_2 + sgn * d) as f32);
                }
            }
        }
        let (mut ws, mut wc) = (0.0f64, 0.0f64);
        for &x in &xs {
            let (s, c) = FastF32(x).sin_cos();
            let xd = x as f64;
            ws = ws.max(ulps(s.0, xd.sin()));
            wc = wc.max(ulps(c.0, xd.cos()));
            assert_eq!(s, FastF32(x).sin());
            assert_eq!(c, FastF32(x).cos());
        }
        std::println!("FastF32 sin {ws:.2} ulp, cos {wc:.2} ulp");
        assert!(ws <= 4.0 && wc <= 4.0, "sin {ws} cos {wc} ulps");
    }

    /// atan2 within a few ulps in every quadrant, at ratios from 1e-7 to
    /// 1e7, with its signed zeros and special cases.
    #[test]
    fn atan2_is_relative_accurate() {
        let mut worst = 0.0f64;
        for e in -70..=70 {
            let r = 10f64.powf(e as f64 / 10.0);
            for (sy, sx) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                let (y, x) = ((sy * r) as f32, sx as f32 * 0.75);
                let got = FastF32(y).atan2(FastF32(x)).0;
                worst = worst.max(ulps(got, (y as f64).atan2(x as f64)));
            }
        }
        // Densely around r = tan(π/8), where the reduction switches: there
        // the series' argument is largest on both branches (r itself below,
        // |(r − 1)/(r + 1)| above), and its last terms weigh most.
        for k in 0..2000 {
            let r = 0.40 + 0.03 * k as f64 / 2000.0;
            for (y, x) in [(r as f32, 1.0f32), (1.0, r as f32)] {
                let got = FastF32(y).atan2(FastF32(x)).0;
                worst = worst.max(ulps(got, (y as f64).atan2(x as f64)));
            }
        }
        std::println!("FastF32 atan2 {worst:.2} ulp");
        assert!(worst <= 2.5, "atan2 {worst} ulps");
        let at = |y: f32, x: f32| FastF32(y).atan2(FastF32(x)).0;
        assert_eq!(at(0.0, 1.0).to_bits(), 0.0f32.to_bits());
        assert_eq!(at(-0.0, 1.0).to_bits(), (-0.0f32).to_bits());
        assert_eq!(at(0.0, -1.0), core::f32::consts::PI);
        assert_eq!(at(-0.0, -1.0), -core::f32::consts::PI);
        assert_eq!(at(1.0, 0.0), core::f32::consts::FRAC_PI_2);
        assert_eq!(at(-1.0, -0.0), -core::f32::consts::FRAC_PI_2);
        assert!(at(f32::NAN, 1.0).is_nan() && at(1.0, f32::NAN).is_nan());
        assert!(FastF32(f32::NAN).sin().0.is_nan());
        assert_eq!(at(0.0, 0.0).to_bits(), 0.0f32.to_bits());
        assert_eq!(at(0.0, -0.0), core::f32::consts::PI);
        assert_eq!(
            at(f32::INFINITY, f32::INFINITY),
            core::f32::consts::FRAC_PI_4
        );
        assert_eq!(
            at(-f32::INFINITY, f32::NEG_INFINITY),
            -3.0 * core::f32::consts::FRAC_PI_4
        );
        assert_eq!(at(1.0, f32::INFINITY), 0.0);
    }

    /// The arithmetic, conversions and predicates are f32's own, and
    /// beyond 9π/4 sin and cos are micromath's (1.1e-3 absolute).
    #[test]
    fn arithmetic_and_predicates_are_f32s() {
        let (a, b) = (FastF32(1.75), FastF32(-0.3));
        assert_eq!((a + b).0, 1.75f32 + -0.3);
        assert_eq!((a - b).0, 1.75f32 - -0.3);
        assert_eq!((a * b).0, 1.75f32 * -0.3);
        assert_eq!((a / b).0, 1.75f32 / -0.3);
        assert_eq!((-a).0, -1.75);
        let mut c = a;
        c += b;
        assert_eq!(c.0, 1.75f32 + -0.3);
        c -= a;
        assert_eq!(c.0, (1.75f32 + -0.3) - 1.75);
        c *= b;
        assert_eq!(c.0, ((1.75f32 + -0.3) - 1.75) * -0.3);
        assert_eq!(FastF32::from(2.5f32), FastF32(2.5));
        assert_eq!(std::format!("{}", FastF32(2.5)), "2.5");
        assert_eq!(FastF32::from_f64(0.1).0, 0.1f32);
        assert_eq!(FastF32(0.1).to_f64(), 0.1f32 as f64);
        assert_eq!(b.abs().0, 0.3);
        assert_eq!(a.copysign(b).0, -1.75);
        assert_eq!(FastF32(9.0).sqrt().0, 3.0);
        assert!((FastF32(-27.0).cbrt().0 + 3.0).abs() <= 2.0 * 3.0 * f32::EPSILON);
        assert!(a.is_finite() && !FastF32(f32::INFINITY).is_finite());
        assert!(FastF32(f32::NAN).is_nan() && !a.is_nan());
        assert!(FastF32(-0.0).is_sign_negative() && !FastF32(0.0).is_sign_negative());
        for x in [7.5f32, -7.5, 10.0, -31.0] {
            let (s, c) = FastF32(x).sin_cos();
            assert!((s.0 as f64 - (x as f64).sin()).abs() <= 1.1e-3, "sin {x}");
            assert!((c.0 as f64 - (x as f64).cos()).abs() <= 1.1e-3, "cos {x}");
        }
    }

    /// The projected area of tiny, grazing and thin caps within 1e-6 of the
    /// f64 one (micromath's own trigonometry, relative-inaccurate near zero,
    /// fails this), and samples inside the cap.
    #[test]
    fn caps_are_accurate_with_fast_trigonometry() {
        let mut worst = 0.0f64;
        for a in [1e-3f32, 0.01, 0.05, 0.2, 0.5, 1.0, 1.5] {
            for rel in [
                -0.999f32, -0.9, -0.5, -0.01, 1e-4, 0.01, 0.5, 0.999, 1.5, 3.0,
            ] {
                let b = (a * rel).min(1.57);
                let fast = Cap::<FastF32>::from_angles(FastF32(a), FastF32(b)).unwrap();
                let exact = Cap::<f64>::from_angles(a as f64, b as f64).unwrap();
                let f = exact.projected_solid_angle();
                worst = worst.max((fast.projected_solid_angle().0 as f64 - f).abs() / f);
                let exact32 = Cap::<f32>::from_angles(a, b).unwrap();
                for u in crate::stratified::jittered(4, || FastF32(0.5)) {
                    for d in [
                        ParallelMap::new(fast).sample(u).unwrap().direction,
                        RadialMap::new(fast).sample(u).unwrap().direction,
                    ] {
                        let d32 = crate::Vec3::new(d.x.0, d.y.0, d.z.0);
                        assert!(exact32.contains_visible(d32), "{a} {b}: {d32:?}");
                    }
                }
            }
        }
        std::println!("FastF32 worst F error {worst:e}");
        assert!(worst <= 1e-6, "{worst}");
    }
}
