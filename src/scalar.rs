//! The scalar trait: the one place where precision is chosen.
//!
//! Every type of the crate is generic over [`Scalar`], implemented for `f32`
//! and `f64`. The trait carries the constants and the elementary functions the
//! maps of §3–§7 need; nothing in the crate computes in a precision
//! other than the one chosen by the caller (constants are rounded once from
//! their `f64` literals, with [`Scalar::from_f64`]).
//!
//! By default the elementary functions come from the `libm` crate, so that the
//! same input gives the same output on every platform with the same
//! arithmetic, in `no_std` too. Three methods differ by target (§17): f32
//! roots of `2φ + sin 2φ = c` are fits evaluated in f64 where f64 is
//! hardware (`F64_IN_HARDWARE`), a guess and a Halley step in f32
//! elsewhere; a thin lune's partial areas are its tangent form where f64
//! is hardware and its series elsewhere (§12); so samples on a Cortex-M or
//! RISC-V microcontroller may differ from a host's by an ulp in f32
//! (measured by the firmware self-test: at most 1.2e-7 on a direction
//! component over 2 688 samples, 84 % bit-identical; README, "One output on
//! every target") and within the search's tolerance on thin lunes; and the
//! f32 lengths and unit vectors of the scene constructors are formed in f64
//! where it is hardware, by `hypot` elsewhere (§8). With the `std` feature the functions are routed to the
//! standard library (which may use the platform's libm: faster on some
//! targets, not bit-reproducible across platforms).

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A floating-point precision usable by every sampler: `f32` or `f64`.
///
/// The functions follow IEEE/libm semantics (NaN in, NaN out); the samplers
/// themselves never let a NaN escape (§9).
pub trait Scalar:
    Copy
    + Debug
    + Display
    + Default
    + PartialEq
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + Send
    + Sync
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 2.
    const TWO: Self;
    /// 1/2.
    const HALF: Self;
    /// π, rounded to this precision.
    const PI: Self;
    /// π/2, rounded to this precision (the largest accepted aperture, §1).
    const FRAC_PI_2: Self;
    /// 2π, rounded to this precision.
    const TAU: Self;
    /// Machine epsilon (the gap between 1 and the next number).
    const EPSILON: Self;
    /// Smallest positive normal number.
    const MIN_POSITIVE: Self;
    /// Largest finite number.
    const MAX: Self;
    /// The compile-time bound on root-finder iterations at this precision
    /// (§6): enough for bisection alone to shrink a bracket to a few
    /// ulps, so the fallback is only ever taken on inputs that defeat both
    /// Newton and bisection.
    const MAX_ROOT_ITERATIONS: u32;
    /// Name of the precision, `"f32"` or `"f64"`.
    const NAME: &'static str;
    /// Whether [`Scalar::sin_cos`] is already a short polynomial, cheaper
    /// than the crate's own first-quadrant series (as `FastF32`'s is): the
    /// set-up's quadrature nodes (§9) then take it. `false` by
    /// default (libm's functions, with their argument reduction: on hosts
    /// the nodes' series runs as vector arithmetic, and where libm's f32
    /// functions emulate f64 it is several times cheaper).
    const CHEAP_SIN_COS: bool = false;

    /// Rounds an `f64` to this precision (used for constants only).
    fn from_f64(v: f64) -> Self;
    /// Widens (or keeps) this value as an `f64`, exactly.
    fn to_f64(self) -> f64;
    /// Square root; NaN for negative input.
    fn sqrt(self) -> Self;
    /// Cube root (of any sign).
    fn cbrt(self) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// Sine and cosine together.
    fn sin_cos(self) -> (Self, Self);
    /// Four-quadrant arctangent of `self / x`, in [−π, π].
    fn atan2(self, x: Self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// `sqrt(self² + y²)` without undue overflow or underflow.
    fn hypot(self, y: Self) -> Self;
    /// Magnitude of `self` with the sign of `sign`.
    fn copysign(self, sign: Self) -> Self;
    /// `true` unless NaN or ±∞.
    fn is_finite(self) -> bool;
    /// `true` for NaN.
    fn is_nan(self) -> bool;
    /// `true` when the sign bit is set (−0 included).
    fn is_sign_negative(self) -> bool;

    /// The smaller of two numbers; if one is NaN, the other. On a tie
    /// (+0 and −0 included), `self`.
    #[inline]
    fn min(self, other: Self) -> Self {
        if other < self || self.is_nan() {
            other
        } else {
            self
        }
    }

    /// The larger of two numbers; if one is NaN, the other. On a tie
    /// (+0 and −0 included), `self`.
    #[inline]
    fn max(self, other: Self) -> Self {
        if other > self || self.is_nan() {
            other
        } else {
            self
        }
    }

    /// Clamps to [0, 1]; NaN and −0 become +0 (the documented clamp of
    /// sample coordinates, §9).
    #[inline]
    fn clamp01(self) -> Self {
        if self > Self::ZERO {
            if self < Self::ONE {
                self
            } else {
                Self::ONE
            }
        } else {
            Self::ZERO
        }
    }

    /// Clamps to [lo, hi]; NaN, and any value not above `lo` (−0 for
    /// lo = +0), becomes `lo`.
    #[inline]
    fn clamp_to(self, lo: Self, hi: Self) -> Self {
        if self > lo {
            if self < hi {
                self
            } else {
                hi
            }
        } else {
            lo
        }
    }

    /// `sqrt(max(self, 0))`: the square root of a quantity that is
    /// non-negative in exact arithmetic.
    #[inline]
    fn sqrt_pos(self) -> Self {
        self.max(Self::ZERO).sqrt()
    }

    /// `sqrt(self² + y²)` by one square root where the sum of squares is a
    /// finite number far enough above underflow that a square lost to it
    /// would be below rounding (sum ≥ MIN_POSITIVE/ε); [`Scalar::hypot`]
    /// otherwise. Exact to the same ulp or two as `hypot`, at the cost of a
    /// `sqrt`.
    #[inline]
    fn hypot_fast(self, y: Self) -> Self {
        let r2 = self * self + y * y;
        if r2 >= Self::MIN_POSITIVE / Self::EPSILON && r2 <= Self::MAX {
            r2.sqrt()
        } else {
            self.hypot(y)
        }
    }

    /// `self * self`.
    #[inline]
    fn sq(self) -> Self {
        self * self
    }
}

macro_rules! impl_scalar {
    ($t:ty, $name:literal, $iters:expr,
     $sqrt:path, $cbrt:path, $sin:path, $cos:path, $sincos:path, $atan2:path, $fabs:path,
     $hypot:path, $copysign:path) => {
        impl Scalar for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const HALF: Self = 0.5;
            const PI: Self = core::f64::consts::PI as $t;
            const FRAC_PI_2: Self = core::f64::consts::FRAC_PI_2 as $t;
            const TAU: Self = core::f64::consts::TAU as $t;
            const EPSILON: Self = <$t>::EPSILON;
            const MIN_POSITIVE: Self = <$t>::MIN_POSITIVE;
            const MAX: Self = <$t>::MAX;
            const MAX_ROOT_ITERATIONS: u32 = $iters;
            const NAME: &'static str = $name;

            #[inline]
            fn from_f64(v: f64) -> Self {
                v as $t
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline]
            fn sqrt(self) -> Self {
                $sqrt(self)
            }
            #[inline]
            fn cbrt(self) -> Self {
                $cbrt(self)
            }
            #[inline]
            fn sin(self) -> Self {
                $sin(self)
            }
            #[inline]
            fn cos(self) -> Self {
                $cos(self)
            }
            #[inline]
            fn sin_cos(self) -> (Self, Self) {
                $sincos(self)
            }
            #[inline]
            fn atan2(self, x: Self) -> Self {
                $atan2(self, x)
            }
            #[inline]
            fn abs(self) -> Self {
                $fabs(self)
            }
            #[inline]
            fn hypot(self, y: Self) -> Self {
                $hypot(self, y)
            }
            #[inline]
            fn copysign(self, sign: Self) -> Self {
                $copysign(self, sign)
            }
            #[inline]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline]
            fn is_nan(self) -> bool {
                <$t>::is_nan(self)
            }
            #[inline]
            fn is_sign_negative(self) -> bool {
                <$t>::is_sign_negative(self)
            }
        }
    };
}

#[cfg(not(feature = "std"))]
mod backend {
    pub use libm::{atan2, atan2f, cos, cosf, fabs, fabsf, hypot, hypotf};

    /// The sign bit of `y` on the magnitude of `x` (IEEE copysign, NaN
    /// included), by bits: inlined, where libm's is a call.
    #[inline]
    pub fn copysignf(x: f32, y: f32) -> f32 {
        f32::from_bits((x.to_bits() & 0x7fff_ffff) | (y.to_bits() & 0x8000_0000))
    }

    /// [`copysignf`] for f64.
    #[inline]
    pub fn copysign(x: f64, y: f64) -> f64 {
        const SIGN: u64 = 0x8000_0000_0000_0000;
        f64::from_bits((x.to_bits() & !SIGN) | (y.to_bits() & SIGN))
    }
    pub use libm::{cbrt, cbrtf, sin, sincos, sincosf, sinf, sqrt, sqrtf};
}

#[cfg(feature = "std")]
mod std_backend;
#[cfg(feature = "std")]
use std_backend as backend;

/// Whether the target has f64 arithmetic in hardware (64-bit CPUs and
/// wasm): there an f64 constant or a conversion costs what an f32 one does.
/// Elsewhere (32-bit Arm and RISC-V microcontrollers, GPUs) f64 is emulated
/// or slow, and f32 code keeps to f32 (`special::Table`, the ellipse
/// slice's fits, §17).
pub(crate) const F64_IN_HARDWARE: bool = cfg!(any(
    target_arch = "x86_64",
    target_arch = "x86",
    target_arch = "aarch64",
    target_arch = "wasm32",
    target_arch = "wasm64",
    target_arch = "riscv64",
    target_arch = "powerpc64",
    target_arch = "loongarch64",
    target_arch = "s390x"
));

/// Whether a node loop takes its square roots in a pass of their own
/// (`PrimitiveSeries::from_angle_nodes`): on hosts with a baseline vector
/// unit, where libm's square root is an instruction the compiler cannot
/// see into and would keep the loop's other arithmetic scalar; elsewhere
/// (microcontrollers, GPUs) one pass, which saves the stores.
pub(crate) const SQRT_IN_OWN_PASS: bool = cfg!(any(
    target_arch = "x86_64",
    target_arch = "x86",
    target_arch = "aarch64"
));

/// Whether T has about f32's precision (ε > 1e-10: `f32` and `FastF32`),
/// the class whose fits, polynomials and series thresholds the crate tunes
/// for f32 rounding.
#[inline]
pub(crate) fn is_f32_class<T: Scalar>() -> bool {
    T::EPSILON > T::from_f64(1e-10)
}

/// Whether T has at most f64's precision (ε > 1e-20): wider types (the lab's
/// double-double truth) take the paths that assume no rounding level.
#[inline]
pub(crate) fn is_at_most_f64<T: Scalar>() -> bool {
    T::EPSILON > T::from_f64(1e-20)
}

impl_scalar!(
    f32,
    "f32",
    48,
    backend::sqrtf,
    backend::cbrtf,
    backend::sinf,
    backend::cosf,
    backend::sincosf,
    backend::atan2f,
    backend::fabsf,
    backend::hypotf,
    backend::copysignf
);
impl_scalar!(
    f64,
    "f64",
    96,
    backend::sqrt,
    backend::cbrt,
    backend::sin,
    backend::cos,
    backend::sincos,
    backend::atan2,
    backend::fabs,
    backend::hypot,
    backend::copysign
);

#[cfg(test)]
mod tests {
    extern crate std;
    use super::Scalar;

    #[test]
    fn clamp01_maps_nan_and_out_of_range() {
        assert_eq!(f32::NAN.clamp01(), 0.0);
        assert_eq!((-1.0f64).clamp01(), 0.0);
        assert_eq!(2.0f64.clamp01(), 1.0);
        assert_eq!(f64::INFINITY.clamp01(), 1.0);
        assert_eq!(0.25f32.clamp01(), 0.25);
    }

    #[test]
    fn copysign_is_ieee() {
        for (x, y) in [
            (1.5f64, -0.0),
            (-2.0, 3.0),
            (0.0, -1.0),
            (-0.0, 0.0),
            (f64::INFINITY, -1.0),
        ] {
            assert_eq!(Scalar::copysign(x, y).to_bits(), x.copysign(y).to_bits());
            let (a, b) = (x as f32, y as f32);
            assert_eq!(Scalar::copysign(a, b).to_bits(), a.copysign(b).to_bits());
        }
        assert!(Scalar::copysign(f32::NAN, -1.0).is_sign_negative());
    }

    #[test]
    fn min_max_ignore_nan() {
        assert_eq!(Scalar::max(f64::NAN, 1.0), 1.0);
        assert_eq!(Scalar::min(1.0f32, f32::NAN), 1.0);
    }

    /// The signed zeros of the documented ties and clamps, by their bits.
    #[test]
    fn ties_keep_self_and_clamps_give_positive_zero() {
        fn check<T: Scalar>() {
            let (p, n) = (T::ZERO, -T::ZERO);
            let bits = |x: T| (x.is_sign_negative(), x == T::ZERO);
            assert_eq!(bits(p.min(n)), (false, true), "min(+0, −0)");
            assert_eq!(bits(n.min(p)), (true, true), "min(−0, +0)");
            assert_eq!(bits(p.max(n)), (false, true), "max(+0, −0)");
            assert_eq!(bits(n.max(p)), (true, true), "max(−0, +0)");
            assert_eq!(bits(n.clamp01()), (false, true), "clamp01(−0)");
            assert_eq!(
                bits(n.clamp_to(p, T::ONE)),
                (false, true),
                "clamp_to(−0, +0, 1)"
            );
            let half = T::HALF;
            assert!(half.clamp_to(T::ZERO, T::ONE) == half && T::TWO.clamp_to(p, T::ONE) == T::ONE);
        }
        check::<f32>();
        check::<f64>();
    }

    /// |got − want| in units of the spacing of T at `want` (subnormal
    /// spacings included).
    fn spacings<T: Scalar>(got: T, want: f64) -> f64 {
        let w = T::from_f64(want).abs();
        let mut step = T::MIN_POSITIVE * T::EPSILON;
        if w * T::EPSILON > step {
            step = w * T::EPSILON;
        }
        (got.to_f64() - want).abs() / step.to_f64()
    }

    /// `hypot_fast` against libm's `hypot` (in f64, of the same inputs) at
    /// every scale: where the squares are normal, subnormal, underflow to
    /// zero and overflow.
    #[test]
    fn hypot_fast_holds_at_every_scale() {
        fn check<T: Scalar>(lo: i32, hi: i32) {
            let mut worst: f64 = 0.0;
            for k in lo..=hi {
                let scale = libm::pow(10.0, k as f64);
                for (a, b) in [(3.0, 4.0), (1.0, 1e-3), (0.7, 0.7)] {
                    let (x, y) = (T::from_f64(a * scale), T::from_f64(b * scale));
                    let want = libm::hypot(x.to_f64(), y.to_f64());
                    let e = spacings(x.hypot_fast(y), want);
                    assert!(
                        e <= 2.0,
                        "{} hypot_fast({x:?}, {y:?}): {e} spacings",
                        T::NAME
                    );
                    worst = worst.max(e);
                }
            }
            std::println!("{} hypot_fast within {worst:.2} spacings", T::NAME);
        }
        check::<f32>(-44, 37);
        check::<f64>(-322, 307);
    }

    /// The backend's functions (libm's, or with the `std` feature the
    /// standard library's) against libm's, within 2 ulps: so that CI's
    /// tests with `std` judge that backend too (`std_backend.rs`).
    #[test]
    fn backend_functions_match_libm() {
        // The worst distance, in ulps of $t, of the backend's functions at
        // (x, y) from libm's of that precision.
        macro_rules! worst_against_libm {
            ($t:ty, $x:expr, $y:expr, $sin:path, $cos:path, $sqrt:path, $cbrt:path,
             $atan2:path, $hypot:path, $fabs:path) => {{
                let (x, y): ($t, $t) = ($x, $y);
                let (s, c) = Scalar::sin_cos(x);
                [
                    (Scalar::sin(x), $sin(x)),
                    (Scalar::cos(x), $cos(x)),
                    (s, $sin(x)),
                    (c, $cos(x)),
                    (Scalar::sqrt(y), $sqrt(y)),
                    (Scalar::cbrt(x), $cbrt(x)),
                    (Scalar::atan2(x, y), $atan2(x, y)),
                    (Scalar::hypot(x, y), $hypot(x, y)),
                    (Scalar::abs(x), $fabs(x)),
                ]
                .into_iter()
                .map(|(got, want)| {
                    let step = <$t>::EPSILON * want.abs().max(<$t>::MIN_POSITIVE);
                    ((got - want) / step).abs() as f64
                })
                .fold(0.0f64, f64::max)
            }};
        }
        let (mut worst, mut worst64) = (0.0f64, 0.0f64);
        for i in 1..2000 {
            let x = -7.0 + 14.0 * i as f64 / 2000.0;
            let y = 0.3 + (i % 17) as f64;
            use libm::{atan2, atan2f, cbrt, cbrtf, cos, cosf, fabs, fabsf};
            use libm::{hypot, hypotf, sin, sinf, sqrt, sqrtf};
            worst = worst.max(worst_against_libm!(
                f32, x as f32, y as f32, sinf, cosf, sqrtf, cbrtf, atan2f, hypotf, fabsf
            ));
            worst64 = worst64.max(worst_against_libm!(
                f64, x, y, sin, cos, sqrt, cbrt, atan2, hypot, fabs
            ));
        }
        assert!(worst <= 2.0 && worst64 <= 2.0, "{worst} {worst64}");
    }

    #[test]
    fn sq_squares() {
        assert_eq!(Scalar::sq(-1.5f32), 2.25);
        assert_eq!(Scalar::sq(3.0f64), 9.0);
    }
}
