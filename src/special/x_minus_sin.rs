//! `x − sin x` without cancellation: the circular segment of §3 for
//! small half-angles, and the series §9 asks for.
//!
//! *Method.* For |x| ≤ 1 the Taylor series
//! x − sin x = x³/3! − x⁵/5! + x⁷/7! − …, summed by Horner's rule in x² up to
//! the x¹⁹ term: the first omitted term is below 2⁻⁵⁷ of the sum at |x| = 1
//! (enough for f64; wider types are not served beyond that).
//! For |x| > 1 the direct difference loses at most a factor
//! 1/(1 − sin 1) ≈ 6.3 of relative precision, so it is used as it is.
//!
//! *Error bound.* A few ulps of the result for every finite x (the series is
//! alternating with decreasing terms; the direct branch inherits `sin`'s
//! 1-ulp error amplified by at most 6.3).
//!
//! *Special cases.* x = ±0 gives ±0; NaN gives NaN; ±∞ gives NaN (callers
//! only pass angles in [0, 2π]).

use super::Table;
use crate::Scalar;

/// The ratios of consecutive series terms, x²/((2k+2)(2k+3)) for
/// k = 1..=8, as the integers (2k+2)(2k+3).
const TERM_RATIOS: Table<8> = table![20.0, 42.0, 72.0, 110.0, 156.0, 210.0, 272.0, 342.0];

/// `x − sin x`, accurate to a few ulps also for small x (see the module
/// documentation for the method and bounds).
#[inline]
pub fn x_minus_sin<T: Scalar>(x: T) -> T {
    if x.abs() <= T::ONE {
        x_minus_sin_series(x)
    } else {
        x - x.sin()
    }
}

/// `x − sin x` for |x| ≤ 1: [`x_minus_sin`]'s series without its branch
/// (its value there, bit for bit), for a batch's lanes that take it beside
/// another form and keep one by a select (§15's f64 step near π/2).
#[inline(always)]
pub(crate) fn x_minus_sin_series<T: Scalar>(x: T) -> T {
    series(x, TERM_RATIOS.f64.len())
}

/// `x − sin x` for |x| < 1 to f32's precision: the series of
/// [`x_minus_sin`] up to the x¹¹ term (the first omitted term below 6e-10
/// of the sum at |x| = 1, under f32's 2⁻²⁴), for callers in f32-class
/// precision that need no more (§15's step where f64 is emulated).
#[inline]
pub(crate) fn x_minus_sin_f32_series<T: Scalar>(x: T) -> T {
    series(x, 4)
}

/// The series x³/3! (1 − x²/20 (1 − x²/42 (1 − …))) with the first
/// `terms` of its ratios, by Horner's rule: each coefficient is the
/// reciprocal of a small integer, formed in T (folded to a constant in
/// f32 and f64, exact in wider types).
#[inline(always)]
fn series<T: Scalar>(x: T, terms: usize) -> T {
    let x2 = x * x;
    let mut acc = T::ONE;
    for d in TERM_RATIOS.map::<T>().into_iter().take(terms).rev() {
        acc = T::ONE - x2 * (T::ONE / d) * acc;
    }
    x * x2 * (T::ONE / T::from_f64(6.0)) * acc
}

#[cfg(test)]
mod tests {
    use super::x_minus_sin;

    /// x − sin x on both sides of the switch at 1, against mpmath at 40
    /// digits rounded to f64 (the inputs are the f64 values written):
    /// within 2 ulps in f64 and in f32.
    #[test]
    fn matches_mpmath_on_both_branches() {
        // mpmath's values rounded once to f64.
        let truth: [(f64, f64); 9] = [
            (1e-3, 1.666_666_583_333_335_5e-10),
            (0.1, 1.665_833_531_718_477e-4),
            (0.5, 2.057_446_139_579_699_8e-2),
            (0.999_999, 0.158_528_555_494_830_08),
            (1.0, 0.158_529_015_192_103_5),
            (1.5, 0.502_505_013_395_945_6),
            (2.0, 1.090_702_573_174_318_3),
            (3.0, 2.858_879_991_940_132_6),
            (6.0, 6.279_415_498_198_926),
        ];
        for (x, t) in truth {
            let got = x_minus_sin(x);
            assert!(
                ((got - t) / t).abs() <= 2.0 * f64::EPSILON,
                "f64 {x}: {got} against {t}"
            );
            let x32 = x as f32;
            if x32 as f64 == x {
                let got = x_minus_sin(x32) as f64;
                assert!(
                    ((got - t) / t).abs() <= 2.0 * f32::EPSILON as f64,
                    "f32 {x}: {got} against {t}"
                );
            }
        }
    }

    /// x = 1 takes the series: in f32 within one ulp of mpmath's
    /// 0.158 529 015 192 103 5, where the direct difference 1 − sin 1 would
    /// be 2.1 ulps off (2.0e-7 relative).
    #[test]
    fn the_switch_point_takes_the_series() {
        let truth = 0.158_529_015_192_103_5f64;
        let got = x_minus_sin(1.0f32) as f64;
        assert!(
            ((got - truth) / truth).abs() <= f32::EPSILON as f64,
            "{got}"
        );
    }

    /// The f32 series against the whole one (itself against mpmath above):
    /// within 2 f32 ulp on |x| < 1.
    #[test]
    fn the_f32_series_is_within_two_f32_ulp() {
        let mut worst = 0.0f64;
        for k in 1..2000 {
            let x = k as f64 / 2000.0;
            let want = x_minus_sin(x);
            let got = super::x_minus_sin_f32_series(x as f32) as f64;
            let exact_x = x_minus_sin((x as f32) as f64);
            worst = worst.max(((got - exact_x) / exact_x).abs() / f32::EPSILON as f64);
            assert!(want > 0.0);
        }
        assert!(worst <= 2.0, "{worst} ulp");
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
