//! `x − sin x` without cancellation: the circular segment of §3 for
//! small half-angles, and the series §9 asks for.
//!
//! *Method.* For |x| < 1 the Taylor series
//! x − sin x = x³/3! − x⁵/5! + x⁷/7! − …, summed by Horner's rule in x² up to
//! the x¹⁹ term: the first omitted term is below 2⁻⁵⁷ of the sum at |x| = 1
//! (enough for f64; wider types are not served beyond that).
//! For |x| ≥ 1 the direct difference loses at most a factor
//! 1/(1 − sin 1) ≈ 6.3 of relative precision, so it is used as it is.
//!
//! *Error bound.* A few ulps of the result for every finite x (the series is
//! alternating with decreasing terms; the direct branch inherits `sin`'s
//! 1-ulp error amplified by at most 6.3).
//!
//! *Special cases.* x = ±0 gives ±0; NaN gives NaN; ±∞ gives NaN (callers
//! only pass angles in [0, 2π]).

use crate::Scalar;

/// The ratios of consecutive series terms, x²/((2k+2)(2k+3)) for
/// k = 1..=8, as the integers (2k+2)(2k+3).
const TERM_RATIOS: [f64; 8] = [20.0, 42.0, 72.0, 110.0, 156.0, 210.0, 272.0, 342.0];

/// `x − sin x`, accurate to a few ulps also for small x (see the module
/// documentation for the method and bounds).
#[inline]
pub fn x_minus_sin<T: Scalar>(x: T) -> T {
    if x.abs() < T::ONE {
        let x2 = x * x;
        // x³/3! (1 − x²/20 (1 − x²/42 (1 − …))): each coefficient is the
        // reciprocal of a small integer, formed in T (folded to a constant in
        // f32 and f64, exact in wider types).
        let mut acc = T::ONE;
        for &d in TERM_RATIOS.iter().rev() {
            acc = T::ONE - x2 * (T::ONE / T::from_f64(d)) * acc;
        }
        x * x2 * (T::ONE / T::from_f64(6.0)) * acc
    } else {
        x - x.sin()
    }
}

#[cfg(test)]
mod tests {
    use super::x_minus_sin;

    #[test]
    fn matches_direct_difference_where_that_is_accurate() {
        for &x in &[1.0f64, 1.5, 2.0, 3.0, 6.0] {
            assert_eq!(x_minus_sin(x), x - x.sin());
        }
        // Just below the switch, the series agrees with the direct form to the
        // precision the direct form has there.
        let x = 0.999_999_f64;
        assert!((x_minus_sin(x) - (x - x.sin())).abs() < 1e-15);
    }

    #[test]
    fn small_arguments_follow_the_leading_term() {
        let x = 1e-5f64;
        let r = x_minus_sin(x) / (x * x * x / 6.0);
        assert!((r - 1.0).abs() < 1e-9);
        let x = 1e-3f32;
        let r = x_minus_sin(x) / (x * x * x / 6.0);
        assert!((r - 1.0).abs() < 1e-6);
        assert_eq!(x_minus_sin(0.0f32), 0.0);
    }
}
