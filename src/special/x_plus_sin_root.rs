//! The root φ ∈ [0, π/2] of 2φ + sin 2φ = c, with sin φ and cos φ, in one
//! evaluation.
//!
//! This is the inverse of the half-ellipse slice of the parallel map
//! (MATH.md §4): with y = a_y sin φ the slice below height y has area
//! ½ a_x a_y (2φ + sin 2φ)/2, the same equation for every ellipse (§6).
//!
//! *Method.* The first guess φ₀: up to c = 3π/4 (three quarters of the
//! samples of a full cap) the odd polynomial φ₀ = c/4 + c³ Q(c²), Q of
//! degree 5, fitted for least relative error with the leading term c/4
//! fixed (relative error ≤ 6.1e-7, absolute ≤ 4.2e-7: no cube root, and
//! full relative precision for tiny c); beyond, where the root closes on
//! π/2 like the cube root of d = π − c, half of [`x_plus_sin_inverse`],
//! which takes the remainder d from the caller (so that it is exact where
//! c is close to π: the caller forms it from the remaining area, not as a
//! difference). One sin/cos pair at φ₀ gives the residual
//! f = 2φ₀ + 2 sin φ₀ cos φ₀ − c, f' = 4 cos²φ₀ and f'' = −8 sin φ₀ cos φ₀,
//! and one Halley step δ = 2 f f' / (2 f'² − f f'') (cubic convergence: from
//! the guess's 1.8e-6 the error falls to ~1e-17, below f64 rounding).
//! sin φ and cos φ at φ = φ₀ − δ are the rotation of the pair at φ₀ by −δ,
//! sin δ = δ and cos δ = 1 − δ²/2 to within δ³/6 ≤ 2e-18: no second sin/cos.
//!
//! Near φ = π/2, f' → 0 and the residual is all rounding noise
//! (|f| ~ ε π): a step longer than the guess's error bound (2e-6, with a
//! margin) can only be noise, and is not taken. The result stays within that
//! bound of the root, where the slice's density 4 cos²φ is small enough that
//! the area fraction is off by less than 1.3e-6 · cos²φ.
//!
//! *Error bound.* |φ − φ*| ≤ 1e-15 (f64) where the residual is resolved,
//! else ≤ 2e-6; the area fraction within a few ulps of c (f32 and f64, tested
//! against an f64 bisection of the same equation and against mpmath through
//! the maps).
//!
//! *Special cases.* c ≤ 0 or NaN gives φ = 0; d ≤ 0 (c ≥ π) gives φ = π/2.

use super::x_plus_sin_inverse::x_plus_sin_inverse_from_remainder;
use crate::Scalar;

/// φ with its sine and cosine (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfAngleRoot<T> {
    /// φ ∈ [0, π/2].
    pub phi: T,
    /// sin φ.
    pub sin: T,
    /// cos φ ≥ 0.
    pub cos: T,
}

impl<T: Scalar> HalfAngleRoot<T> {
    /// φ = 0.
    fn at_zero() -> Self {
        Self {
            phi: T::ZERO,
            sin: T::ZERO,
            cos: T::ONE,
        }
    }

    /// φ = π/2 (the rounded constant, with the exact sine and cosine).
    fn at_right_angle() -> Self {
        Self {
            phi: T::FRAC_PI_2,
            sin: T::ONE,
            cos: T::ZERO,
        }
    }
}

/// Longest Halley step taken: the guess's error bound in φ (1.75e-6) with a
/// margin.
const MAX_STEP: f64 = 2.0e-6;

/// Q of the first guess φ₀ = c/4 + c³ Q(c²) on c ∈ [0, 3π/4] (reweighted
/// least squares on the root computed to 30 digits; relative error of φ₀
/// ≤ 6.1e-7 on a 3000-point check).
const Q_LOW: [f64; 6] = [
    0.005_206_741_909_045_314,
    0.000_265_591_112_429_527_7,
    1.115_480_570_847_909e-5,
    3.812_879_384_779_679e-6,
    -4.945_882_129_728_672e-7,
    6.227_830_496_026_28e-8,
];

/// Where the polynomial guess ends: c = 3π/4.
const C_SPLIT: f64 = 0.75 * core::f64::consts::PI;

/// The first guess φ₀ (see the module documentation), for c ∈ (0, π) with
/// d = π − c: |φ₀ − φ| ≤ 1.75e-6, and relative ≤ 6.1e-7 below c = 3π/4.
#[inline]
pub(crate) fn first_guess<T: Scalar>(c: T, d: T) -> T {
    if c <= T::from_f64(C_SPLIT) {
        let c2 = c * c;
        let mut q = T::ZERO;
        for &k in Q_LOW.iter().rev() {
            q = q * c2 + T::from_f64(k);
        }
        c * T::from_f64(0.25) + c * c2 * q
    } else {
        x_plus_sin_inverse_from_remainder(d) * T::HALF
    }
}

/// Solves 2φ + sin 2φ = `c` for φ ∈ [0, π/2], given also the remainder
/// `d` = π − c (formed by the caller without cancellation); see the module
/// documentation.
#[inline]
pub fn x_plus_sin_root<T: Scalar>(c: T, d: T) -> HalfAngleRoot<T> {
    if !(c > T::ZERO) {
        return HalfAngleRoot::at_zero();
    }
    if !(d > T::ZERO) {
        return HalfAngleRoot::at_right_angle();
    }
    let phi0 = first_guess(c, d);
    let (sp, cp) = phi0.sin_cos();
    let spcp = sp * cp;
    let f = T::TWO * (phi0 + spcp) - c;
    let df = T::from_f64(4.0) * cp * cp;
    let ddf = T::from_f64(-8.0) * spcp;
    let mut delta = T::TWO * f * df / (T::TWO * df * df - f * ddf);
    if !(delta.abs() <= T::from_f64(MAX_STEP)) {
        delta = T::ZERO;
    }
    let phi = phi0 - delta;
    if !(phi < T::FRAC_PI_2) {
        return HalfAngleRoot::at_right_angle();
    }
    if !(phi > T::ZERO) {
        return HalfAngleRoot::at_zero();
    }
    let k = T::ONE - T::HALF * delta * delta;
    HalfAngleRoot {
        phi,
        sin: (sp * k - cp * delta).clamp01(),
        cos: (cp * k + sp * delta).clamp01(),
    }
}

#[cfg(test)]
mod tests {
    use super::x_plus_sin_root;
    use core::f64::consts::PI;

    /// Bisection of 2φ + sin 2φ = c in f64 (independent of the guess).
    fn bisect(c: f64) -> f64 {
        let (mut lo, mut hi) = (0.0f64, PI / 2.0);
        for _ in 0..200 {
            let m = 0.5 * (lo + hi);
            if 2.0 * m + (2.0 * m).sin() < c {
                lo = m;
            } else {
                hi = m;
            }
        }
        0.5 * (lo + hi)
    }

    #[test]
    fn matches_bisection_f64_and_f32() {
        let mut worst64 = 0.0f64;
        let mut worst32 = 0.0f64;
        for k in 1..20_000 {
            let g = k as f64 / 20_000.0;
            let c = PI * g;
            let truth = bisect(c);
            let r = x_plus_sin_root(c, PI * (1.0 - g));
            // Error in the area fraction: the equation's own measure.
            let area = |p: f64| (2.0 * p + (2.0 * p).sin()) / PI;
            worst64 = worst64.max((area(r.phi) - g).abs());
            assert!((r.sin - r.phi.sin()).abs() < 1e-15, "{g}");
            assert!((r.cos - r.phi.cos()).abs() < 1e-15, "{g}");
            // In φ, to the resolution the equation allows: rounding noise
            // of ~ε π in the residual over the slope 4 cos²φ.
            let slope = 4.0 * truth.cos().powi(2);
            assert!(
                (r.phi - truth).abs() * slope < 4e-15,
                "{g} {} {truth}",
                r.phi
            );
            let r32 = x_plus_sin_root((PI * g) as f32, (PI * (1.0 - g)) as f32);
            worst32 = worst32.max((area(r32.phi as f64) - g).abs());
            assert!((r32.sin as f64 - (r32.phi as f64).sin()).abs() < 2e-7);
        }
        assert!(worst64 < 4e-16, "{worst64}");
        assert!(worst32 < 3e-7, "{worst32}");
    }

    /// The first guess within the bound the Halley step's guard assumes
    /// (1.75e-6 absolute), and within 6.1e-7 relative on the polynomial's
    /// range (so that one step reaches f64 precision for tiny c too).
    #[test]
    fn first_guess_within_its_bounds() {
        let mut worst_abs = 0.0f64;
        let mut worst_rel = 0.0f64;
        for k in 1..20_000 {
            let g = k as f64 / 20_000.0;
            let truth = bisect(PI * g);
            let guess = super::first_guess(PI * g, PI * (1.0 - g));
            worst_abs = worst_abs.max((guess - truth).abs());
            if PI * g <= super::C_SPLIT {
                worst_rel = worst_rel.max((guess - truth).abs() / truth);
            }
        }
        for e in 1..=30 {
            let c = 10f64.powi(-e);
            let guess = super::first_guess(c, PI - c);
            worst_rel = worst_rel.max((guess - bisect(c)).abs() / bisect(c));
        }
        assert!(worst_abs < 1.75e-6, "{worst_abs}");
        assert!(worst_rel < 6.2e-7, "{worst_rel}");
    }

    #[test]
    fn ends_and_nan() {
        let r = x_plus_sin_root(f64::NAN, f64::NAN);
        assert_eq!((r.phi, r.sin, r.cos), (0.0, 0.0, 1.0));
        let r = x_plus_sin_root(PI, 0.0);
        assert_eq!((r.phi, r.sin, r.cos), (PI / 2.0, 1.0, 0.0));
        let r = x_plus_sin_root(1e-30f32, core::f32::consts::PI);
        assert!((r.phi / 2.5e-31 - 1.0).abs() < 1e-6, "{}", r.phi);
    }
}
