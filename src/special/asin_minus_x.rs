//! asin y − y for 0 ≤ y ≤ 1 (given also x = sqrt(1 − y²)), without
//! cancellation and, for y ≤ ½, without an arctangent.
//!
//! This is ω − sin ω for the polar angle ω = asin y of a point of the unit
//! circle at height y: the part of a disk slice or sector that is not a
//! triangle (§4, §5, §9), and where the angle itself is not needed,
//! the only transcendental part of the circle's partial areas.
//!
//! *Method.* For y ≤ ½, (asin y − y)/y³ = 1/6 + 3y²/40 + … is analytic in
//! u = y² on [0, ¼] and is evaluated as a polynomial in u fitted by
//! Chebyshev interpolation at 50 digits (degree 5 for f32, 12 for f64; wider
//! types take the next path everywhere). Above ½, ω = atan2(y, x) from the caller's x (which keeps
//! its precision where y ≈ 1 better than sqrt((1 − y)(1 + y))) and
//! [`x_minus_sin`](super::x_minus_sin)(ω), whose series covers ω < 1 and
//! whose difference ω − sin ω loses at most 3 bits beyond.
//!
//! *Error bound.* Relative to asin y − y, the polynomials are within 2.2e-8
//! (degree 5) and 8e-17 (degree 12) of the function (measured on 2001
//! points at 50 digits), below each precision's rounding; the evaluation
//! adds a few ulps.
//!
//! *Special cases.* y ≤ 0 and NaN give 0; y > ½ with x ≤ 0 gives π/2 − y
//! (x is clamped at 0).

use super::{x_minus_sin, Table};
use crate::scalar::{is_at_most_f64, is_f32_class};
use crate::Scalar;

/// (asin y − y)/y³ on u = y² ∈ [0, ¼], degree 5 (f32).
const COEFFS_5: Table<6> = table![
    0.166_666_663_374_309_07,
    0.075_000_945_434_974_23,
    0.044_599_401_528_512_18,
    0.031_100_662_735_494_57,
    0.017_149_238_357_677_25,
    0.033_690_847_202_830_12,
];

/// The same, degree 12 (f64 and wider).
const COEFFS_12: Table<13> = table![
    0.166_666_666_666_666_68,
    0.074_999_999_999_984_33,
    0.044_642_857_146_355_43,
    0.030_381_944_138_531_247,
    0.022_372_172_942_149_89,
    0.017_352_392_720_869_973,
    0.013_971_212_973_552_933,
    0.011_479_177_415_184_906,
    0.010_322_814_350_185_78,
    0.005_457_506_718_640_358,
    0.017_400_879_442_694_02,
    -0.014_851_887_071_247_203,
    0.028_757_851_367_421_565,
];

/// asin y − y for y ∈ [0, 1], with x = sqrt(1 − y²) ≥ 0 as the caller knows
/// it (see the module documentation).
#[inline]
pub fn asin_minus_x<T: Scalar>(y: T, x: T) -> T {
    if !(y > T::ZERO) {
        return T::ZERO;
    }
    // Wider types than f64 (the lab's double-double truth) take the
    // arctangent path: the polynomials are fitted to f64's rounding.
    if y <= T::HALF && is_at_most_f64::<T>() {
        return asin_minus_x_to_half(y);
    }
    x_minus_sin(y.atan2(x.max(T::ZERO)))
}

/// [`asin_minus_x`] where 0 < y ≤ ½ (f32 and f64 only): the polynomial
/// alone, with no branch, so that a batch's lanes run as one vector (§18).
/// Its bits are `asin_minus_x`'s there.
#[inline]
pub(crate) fn asin_minus_x_to_half<T: Scalar>(y: T) -> T {
    let u = y * y;
    let poly = if is_f32_class::<T>() {
        COEFFS_5.horner(u)
    } else {
        COEFFS_12.horner(u)
    };
    y * u * poly
}

#[cfg(test)]
mod tests {
    use super::asin_minus_x;

    /// Reference: the Taylor series of asin, summed to convergence in f64
    /// (independent of the fitted polynomials), for y ≤ ½.
    fn series(y: f64) -> f64 {
        let (mut term, mut sum, mut n) = (y, 0.0, 0u32);
        loop {
            // term = (2n)! / (4ⁿ (n!)²) y^(2n+1); asin y = Σ term/(2n+1).
            n += 1;
            term *= y * y * (2 * n - 1) as f64 / (2 * n) as f64;
            let add = term / (2 * n + 1) as f64;
            sum += add;
            if add < 1e-18 * sum || n > 400 {
                return sum;
            }
        }
    }

    #[test]
    fn against_the_series_in_both_precisions() {
        for k in 1..=500 {
            let y = 0.5 * k as f64 / 500.0;
            let truth = series(y);
            let r64 = asin_minus_x(y, (1.0 - y * y).sqrt());
            assert!((r64 - truth).abs() <= 1e-15 * truth, "{y}: {r64} {truth}");
            let y32 = y as f32;
            let r32 = asin_minus_x(y32, (1.0 - y32 * y32).sqrt()) as f64;
            // f32 input rounding moves the value by 3 ulps of y at most.
            let t32 = series((y as f32) as f64);
            assert!((r32 - t32).abs() <= 4e-7 * t32, "{y}: {r32} {t32}");
        }
    }

    #[test]
    fn above_one_half_and_ends() {
        for &y in &[0.5000001f64, 0.7, 0.9, 0.999, 1.0] {
            let truth = y.asin() - y;
            let x = ((1.0 - y) * (1.0 + y)).sqrt();
            // The reference asin y − y loses up to 5 bits to its own subtraction.
            assert!((asin_minus_x(y, x) - truth).abs() <= 2e-14 * truth);
        }
        assert_eq!(asin_minus_x(f64::NAN, 1.0), 0.0);
        assert_eq!(asin_minus_x(-0.5f32, 1.0), 0.0);
        let top = core::f64::consts::FRAC_PI_2 - 1.0;
        assert!((asin_minus_x(1.0f64, -1e-3) - top).abs() < 1e-15);
    }
}
