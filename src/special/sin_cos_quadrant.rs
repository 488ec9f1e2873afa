//! sin x and cos x on the first quadrant, without branches on the data: the
//! nodes of the set-up's 12-point fits (§9), whose angles all lie in
//! [0, φ_u] ⊂ [0, π/2], evaluated side by side, and the root finders'
//! evaluations (§6, §17) in f32 and f64: native arithmetic where libm's
//! `sinf`/`cosf` work in f64 (emulated on FPUs without it), and in f64
//! fewer instructions than libm's `sin_cos` (no range reduction or branch),
//! which a batch's lanes take as vectors.
//!
//! *Method.* For x ≤ π/4 polynomials in d = x; above, d = π/2 − x (π/2
//! split into its value in T and the rest, so that the difference, exact by
//! Sterbenz's lemma for x ≥ π/4, loses nothing) and the two results
//! swapped. On |d| ≤ π/4, in d² by Horner's rule: in f32-class precision
//! the minimax polynomials of degrees 7 and 8 (`tools/fit_sin_cos_f32.py`:
//! least maximum relative error, the leading 1 kept, coefficients exact in
//! f32; fit errors 3.8·10⁻⁹ and 6.4·10⁻¹¹, under 2⁻²⁵), in f64 those of
//! degrees 13 and 14 (`tools/fit_sin_cos_f64.py`: Chebyshev fits of the
//! rests beyond d and 1 − d²/2, errors 1.3·10⁻¹⁷ and 5·10⁻¹⁹, under 2⁻⁵⁶;
//! two terms shorter a chain than the Taylor series to d¹⁷ and d¹⁸). The
//! choice is a select, not a branch, so that a batch of nodes is one
//! straight-line computation. Wider types (the lab's double-double) and
//! those whose own `sin_cos` is the cheaper polynomial
//! (`Scalar::CHEAP_SIN_COS`, `FastF32`) take `Scalar::sin_cos`.
//!
//! *Error bound.* Measured on 400 001 points of [0, π/2]: in f32 a
//! relative error below 0.86 ε (sin) and 1.19 ε (cos) against the f64
//! values (exact at this precision); in f64 within 1.05 ε of libm's
//! `sin_cos` (itself within 1 ulp). The tests hold both to 1.5 ε.
//!
//! *Special cases.* x = +0 gives (+0, 1). The contract is x ∈ [0, π/2]
//! (the crate's own angles; the function is not public): outside it
//! the result is the polynomials' value, meaningless and, for |x| beyond
//! about 10¹⁹ in f32, not finite; NaN gives NaN.

use super::Table;
use crate::scalar::{is_at_most_f64, is_f32_class};
use crate::Scalar;

/// π/2 − `FRAC_PI_2` (f64), to the precision of f64.
const PIO2_F64_REST: f64 = 6.123_233_995_736_766e-17;

/// f64: sin d / d in d², 1 + d² P(d²) with P the degree-5 Chebyshev fit of
/// (sin d / d − 1)/d² on [0, π/4] (`tools/fit_sin_cos_f64.py`: fit error
/// 2.0·10⁻¹⁷, so 1.3·10⁻¹⁷ relative in sin d).
const SIN: Table<7> = table![
    1.0,
    -0.166_666_666_666_666_66,
    0.008_333_333_333_330_948,
    -0.000_198_412_698_367_585_74,
    2.755_731_610_255_244e-6,
    -2.505_113_184_500_362_4e-8,
    1.591_812_929_486_660_8e-10,
];
/// f64: cos d in d², 1 − d²/2 + d⁴ Q(d²) with Q the degree-5 Chebyshev fit
/// of (cos d − 1 + d²/2)/d⁴ on [0, π/4] (`tools/fit_sin_cos_f64.py`: fit
/// error 1.3·10⁻¹⁸, so 5·10⁻¹⁹ in cos d).
const COS: Table<8> = table![
    1.0,
    -0.5,
    0.041_666_666_666_666_664,
    -0.001_388_888_888_888_739_8,
    2.480_158_729_876_569e-5,
    -2.755_731_727_172_979_3e-7,
    2.087_614_626_840_32e-9,
    -1.138_263_242_552_171_7e-11,
];

/// f32-class precision: sin d / d in d², the minimax fit of degree 6 on
/// [0, π/4] (relative error 3.8·10⁻⁹; `tools/fit_sin_cos_f32.py`).
const SIN_F32: Table<4> = table![
    1.0,
    -0.166_666_552_424_430_85,
    0.008_332_161_232_829_094,
    -0.000_195_152_955_711_819_23,
];
/// f32-class precision: cos d in d², the minimax fit of degree 8 on
/// [0, π/4] (relative error 6.4·10⁻¹¹; `tools/fit_sin_cos_f32.py`).
const COS_F32: Table<5> = table![
    1.0,
    -0.5,
    0.041_666_619_479_656_22,
    -0.001_388_668_199_069_798,
    2.438_357_114_442_624e-5,
];

/// (sin x, cos x) for x ∈ [0, π/2] (see the module documentation).
#[inline(always)]
pub(crate) fn sin_cos_quadrant<T: Scalar>(x: T) -> (T, T) {
    if T::CHEAP_SIN_COS || !is_at_most_f64::<T>() {
        return x.sin_cos();
    }
    let quarter = T::FRAC_PI_2 * T::HALF;
    // π/2 − (π/2 in T): the f64 constant's own rest, 6.123…·10⁻¹⁷, added.
    let pio2_lo =
        T::from_f64((core::f64::consts::FRAC_PI_2 - T::FRAC_PI_2.to_f64()) + PIO2_F64_REST);
    let fold = x > quarter;
    let d = if fold {
        (T::FRAC_PI_2 - x) + pio2_lo
    } else {
        x
    };
    let d2 = d * d;
    let (s, c) = if is_f32_class::<T>() {
        (d * SIN_F32.horner(d2), COS_F32.horner(d2))
    } else {
        (d * SIN.horner(d2), COS.horner(d2))
    };
    if fold {
        (c, s)
    } else {
        (s, c)
    }
}

/// (sin x, cos x) for x ∈ [0, π]: [`sin_cos_quadrant`] of x, or past
/// π/2 of d = x − π/2 with the pair turned (sin x = cos d,
/// cos x = −sin d), d formed exactly (x − π/2 in T is exact for
/// x ∈ [π/4, π], then π/2's rest); a select, not a branch, so that a
/// batch's lanes run as one vector (§18). `Scalar::sin_cos` outside the
/// f32 class. *Error bound:* that of [`sin_cos_quadrant`].
#[inline(always)]
pub(crate) fn sin_cos_half_turn_f32<T: Scalar>(x: T) -> (T, T) {
    if !is_f32_class::<T>() || T::CHEAP_SIN_COS {
        return x.sin_cos();
    }
    let pio2_lo =
        T::from_f64((core::f64::consts::FRAC_PI_2 - T::FRAC_PI_2.to_f64()) + PIO2_F64_REST);
    let past = x > T::FRAC_PI_2;
    let d = if past {
        (x - T::FRAC_PI_2) - pio2_lo
    } else {
        x
    };
    let (s, c) = sin_cos_quadrant(d);
    if past {
        (c, -s)
    } else {
        (s, c)
    }
}

/// (sin x, cos x) for x = g·π/2, g ∈ [0, 1] given with its complement
/// 1 − g (both exact, so that x near π/2 keeps its relative digits in the
/// cosine): g quarter turns. The half angle of the radial map's closed form
/// (§5), χ/2 = π g / 2.
///
/// *Method.* The series of the module documentation in d = g·π/2 for
/// g ≤ 1/2, else in d = (1 − g)·π/2 with the results swapped (a select,
/// not a branch); d ≤ π/4 either way. *Error bound:* that of
/// [`sin_cos_quadrant`] plus the half-ulp rounding of d. *Special cases:*
/// g = 0 gives (0, 1); g = 1 with 1 − g = 0 gives (1, 0).
#[inline(always)]
pub(crate) fn sin_cos_quarter_turns<T: Scalar>(g: T, one_minus_g: T) -> (T, T) {
    let fold = g > T::HALF;
    let d = T::FRAC_PI_2 * if fold { one_minus_g } else { g };
    let (s, c) = if T::CHEAP_SIN_COS || !is_at_most_f64::<T>() {
        d.sin_cos()
    } else {
        series(d)
    };
    if fold {
        (c, s)
    } else {
        (s, c)
    }
}

/// (sin d, cos d) for |d| ≤ π/4 to the precision of T: the minimax pair
/// in f32-class precision, the Chebyshev pair of degrees 13 and 14 in f64
/// (see the module documentation).
#[inline(always)]
fn series<T: Scalar>(d: T) -> (T, T) {
    let d2 = d * d;
    if is_f32_class::<T>() {
        (d * SIN_F32.horner(d2), COS_F32.horner(d2))
    } else {
        (d * SIN.horner(d2), COS.horner(d2))
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::sin_cos_quadrant;

    /// |got − want| / (ε |want|), the relative error in units of ε.
    fn rel(got: f64, want: f64, eps: f64) -> f64 {
        (got - want).abs() / (eps * want.abs().max(f64::MIN_POSITIVE))
    }

    #[test]
    fn f32_within_one_and_a_half_eps_on_the_quadrant() {
        // Truth: f64 libm at the same f32 angle, exact to f32's precision.
        let n = 200_000;
        let mut worst = 0.0f64;
        for i in 0..=n {
            let x = (core::f64::consts::FRAC_PI_2 as f32) * (i as f32 / n as f32);
            let (s, c) = sin_cos_quadrant(x);
            let (ws, wc) = (x as f64).sin_cos();
            let eps = f32::EPSILON as f64;
            worst = worst
                .max(rel(s as f64, ws, eps))
                .max(rel(c as f64, wc, eps));
        }
        assert!(worst <= 1.5, "worst {worst} ε");
        assert_eq!(sin_cos_quadrant(0.0f32), (0.0, 1.0));
    }

    /// The half turn [0, π] in f32: against libm's f64 sin_cos at the same
    /// f32 angle (exact to f32's precision), relative to the larger of the
    /// pair (past π/2 the cosine is −sin d, and near π/2 it is the small
    /// one of the pair: its error is judged against 1 there, as the
    /// callers use it), on a grid that straddles π/2 and reaches π.
    #[test]
    fn half_turn_f32_within_one_and_a_quarter_eps() {
        let n = 200_000;
        let mut worst = 0.0f64;
        let pi = core::f64::consts::PI as f32;
        let mut xs: std::vec::Vec<f32> = (0..=n).map(|i| pi * (i as f32 / n as f32)).collect();
        let pio2 = core::f64::consts::FRAC_PI_2 as f32;
        xs.extend([
            pio2,
            f32::from_bits(pio2.to_bits() + 1),
            f32::from_bits(pio2.to_bits() - 1),
            pi,
        ]);
        for x in xs {
            let (s, c) = super::sin_cos_half_turn_f32(x);
            let (ws, wc) = (x as f64).sin_cos();
            let eps = f32::EPSILON as f64;
            let scale = ws.abs().max(wc.abs());
            worst = worst
                .max((s as f64 - ws).abs() / (eps * scale))
                .max((c as f64 - wc).abs() / (eps * scale));
        }
        std::println!("half turn: worst {worst} ε");
        // Measured 0.95 ε.
        assert!(worst <= 1.25, "worst {worst} ε");
        assert_eq!(super::sin_cos_half_turn_f32(0.0f32), (0.0, 1.0));
    }

    /// Which pair the half turn takes: up to π/2 in f32 the quadrant's
    /// polynomial pair itself, outside the f32 class `Scalar::sin_cos` (f64
    /// libm), bit for bit, against each directly.
    #[test]
    fn half_turn_is_the_quadrant_pair_in_f32_and_libm_in_f64() {
        for i in 0..=1000 {
            let x = core::f64::consts::FRAC_PI_2 * (i as f64 / 1000.0);
            let (s, c) = super::sin_cos_half_turn_f32(x as f32);
            let (qs, qc) = sin_cos_quadrant(x as f32);
            assert_eq!(
                (s.to_bits(), c.to_bits()),
                (qs.to_bits(), qc.to_bits()),
                "{x}"
            );
            let y = 2.0 * x;
            let (s, c) = super::sin_cos_half_turn_f32(y);
            let (ls, lc) = <f64 as crate::Scalar>::sin_cos(y);
            assert_eq!(
                (s.to_bits(), c.to_bits()),
                (ls.to_bits(), lc.to_bits()),
                "{y}"
            );
        }
    }

    /// g quarter turns from g and 1 − g: against libm's f64 sin_cos of
    /// g·π/2 (an independent evaluation; for f32 exact at its precision),
    /// both precisions, on a grid of g that includes the ends and values
    /// within a few ulps of 0 and 1 (where the complement carries the
    /// digits).
    #[test]
    fn quarter_turns_within_two_eps() {
        fn check<T: crate::Scalar>(eps: f64) -> f64 {
            let n = 100_000;
            let mut worst = 0.0f64;
            let mut gs: std::vec::Vec<f64> = (0..=n).map(|i| i as f64 / n as f64).collect();
            gs.extend([1e-30, 3e-8, 1.0 - 6e-8, 1.0 - 1.2e-7, 0.5]);
            for g in gs {
                let (gt, ct) = (T::from_f64(g), T::from_f64(1.0 - g));
                let (s, c) = super::sin_cos_quarter_turns(gt, ct);
                // Truth at the rounded inputs: the angle of the one the
                // function folds on.
                let (ws, wc) = if g > 0.5 {
                    let (a, b) = (core::f64::consts::FRAC_PI_2 * ct.to_f64()).sin_cos();
                    (b, a)
                } else {
                    (core::f64::consts::FRAC_PI_2 * gt.to_f64()).sin_cos()
                };
                worst = worst
                    .max(rel(s.to_f64(), ws, eps))
                    .max(rel(c.to_f64(), wc, eps));
            }
            assert_eq!(
                super::sin_cos_quarter_turns(T::ZERO, T::ONE),
                (T::ZERO, T::ONE)
            );
            assert_eq!(
                super::sin_cos_quarter_turns(T::ONE, T::ZERO),
                (T::ONE, T::ZERO)
            );
            worst
        }
        let w32 = check::<f32>(f32::EPSILON as f64);
        let w64 = check::<f64>(f64::EPSILON);
        assert!(
            w32 <= 2.0 && w64 <= 2.0,
            "worst {w32} ε (f32), {w64} ε (f64)"
        );
    }

    #[test]
    fn f64_within_one_and_a_half_eps_of_libm_on_the_quadrant() {
        // Truth: libm's sin_cos, an independent evaluation within 1 ulp.
        let n = 200_000;
        let mut worst = 0.0f64;
        for i in 0..=n {
            let x = core::f64::consts::FRAC_PI_2 * (i as f64 / n as f64);
            let (s, c) = sin_cos_quadrant(x);
            let (ws, wc) = x.sin_cos();
            worst = worst
                .max(rel(s, ws, f64::EPSILON))
                .max(rel(c, wc, f64::EPSILON));
        }
        assert!(worst <= 1.5, "worst {worst} ε");
        assert_eq!(sin_cos_quadrant(0.0f64), (0.0, 1.0));
        // π/2 itself: the cosine is the rest of π/2 in f64, not 0.
        let (s, c) = sin_cos_quadrant(core::f64::consts::FRAC_PI_2);
        assert_eq!(s, 1.0);
        assert!(rel(c, 6.123_233_995_736_766e-17, f64::EPSILON) <= 1.5);
    }
}
