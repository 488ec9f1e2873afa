//! The unit circle's gap to its tangent x = 1, beyond its leading cubic.
//!
//! g(v) = 2v − asin v − v·sqrt(1 − v²) = 2 ∫₀^v (1 − sqrt(1 − u²)) du is twice
//! the area between the unit circle and the line x = 1 from height 0 to v;
//! g(v) = v³/3 + v⁵/20 + v⁷/56 + …, all terms positive. The thin lunes'
//! partial area (§12, the tangent form) is a sum of a few such gaps, of the
//! circle and of the ellipse, in which the cubic terms cancel exactly: what
//! it needs is the rest r(v) = g(v) − v³/3, formed here without cancellation.
//!
//! *Method.* Two polynomials, fitted by Chebyshev interpolation at 50 digits
//! (`tools/fit_tangent_gap.py`): for v ≤ ½, r(v)/v⁵ in u = v² on [0, ¼]
//! (degree 5 for f32, 13 for f64); for v = sin θ given by its angle
//! θ ∈ [0, π/2], r(sin θ)/θ⁵ in t = θ² on [0, π²/4], an entire function
//! there (2 sin θ − θ − sin θ cos θ − sin³θ/3; degree 6 for f32, 11 for
//! f64). Above ½ without the angle, θ = atan2(v, x) from the caller's
//! x = sqrt(1 − v²).
//!
//! *Error bound.* The fits are within 7.6e-9 (degree 5), 4.2e-9 (degree 6),
//! 9e-19 and 3e-19 (degrees 13 and 11) of the function, relative; the
//! evaluation adds a few ulps (each polynomial's terms have one sign, or
//! alternate with quickly falling size).
//!
//! *Special cases.* v ≤ 0 (θ ≤ 0) and NaN give 0; v > ½ with x ≤ 0 is the
//! angle π/2 (x is clamped at 0). Wider types than f64 are outside the fits'
//! precision and are not given to these functions (the caller keeps its
//! other forms there).

use super::Table;
use crate::scalar::is_f32_class;
use crate::Scalar;
/// ON_SINE_5, degree 5: relative error 7.6e-9.
const ON_SINE_5: Table<6> = table![
    0.049_999_999_661_718_1,
    0.017_857_240_025_147_242,
    0.008_676_082_914_519_647,
    0.005_045_785_853_438_530_5,
    0.002_612_803_652_857_889_6,
    0.003_865_634_195_432_177,
];
/// ON_ANGLE_6, degree 6: relative error 4.2e-9.
const ON_ANGLE_6: Table<7> = table![
    0.049_999_999_955_155_75,
    -0.023_809_522_027_410_69,
    0.003_819_432_855_197_909_7,
    -0.000_344_187_626_951_512,
    2.064_543_951_924_112_8e-05,
    -8.818_123_559_069_614e-07,
    2.393_212_406_384_754_6e-08,
];
/// ON_SINE_13, degree 13: relative error 9.2e-19.
const ON_SINE_13: Table<14> = table![
    0.05,
    0.017_857_142_857_142_92,
    0.008_680_555_555_539_371,
    0.004_971_590_910_739_659,
    0.003_155_047_989_516_405_7,
    0.002_148_440_266_805_662_4,
    0.001_540_183_603_769_190_8,
    0.001_149_204_258_526_897_4,
    0.000_875_749_801_101_049_5,
    0.000_746_008_649_639_011_5,
    0.000_332_352_691_724_702,
    0.001_162_931_066_589_779_6,
    -0.000_967_719_750_695_188_4,
    0.001_659_082_851_589_976,
];
/// ON_ANGLE_11, degree 11: relative error 3.3e-19.
const ON_ANGLE_11: Table<12> = table![
    0.05,
    -0.023_809_523_809_523_808,
    0.003_819_444_444_444_437,
    -0.000_344_215_969_215_911_1,
    2.067_858_838_669_436e-05,
    -9.018_759_013_507_764e-07,
    3.007_175_649_588_083_5e-08,
    -7.940_549_132_488_875e-10,
    1.704_065_366_564_017_7e-11,
    -3.031_013_082_729_641_3e-13,
    4.495_195_299_466_423e-15,
    -4.951_004_757_594_437e-17,
];

/// r(v) = g(v) − v³/3 for v ∈ [0, 1], with x = sqrt(1 − v²) as the caller
/// knows it (see the module documentation). See also
/// [`tangent_gap_rest_of_angle`], the same of sin θ given θ.
#[inline]
#[must_use]
pub fn tangent_gap_rest<T: Scalar>(v: T, x: T) -> T {
    if !(v > T::ZERO) {
        return T::ZERO;
    }
    /* v ≤ ½ */
    if v <= T::HALF {
        return tangent_gap_rest_to_half(v);
    }
    /* ½ < v ≤ 1: by the angle */
    tangent_gap_rest_of_angle(v.atan2(x.max(T::ZERO)))
}

/// [`tangent_gap_rest`] where 0 < v ≤ ½: the polynomial alone, with no
/// branch, so that a batch's lanes run as one vector (§18). Its bits are
/// `tangent_gap_rest`'s there.
#[inline]
pub(crate) fn tangent_gap_rest_to_half<T: Scalar>(v: T) -> T {
    let u = v * v;
    let poly = if is_f32_class::<T>() {
        ON_SINE_5.horner(u)
    } else {
        ON_SINE_13.horner(u)
    };
    v * (u * u) * poly
}

/// r(sin θ) = 2 sin θ − θ − sin θ cos θ − sin³θ/3 for θ ∈ [0, π/2]
/// (see the module documentation): the rest of the gap at the height of
/// the angle θ. See also [`tangent_gap_rest`], the same given sin θ.
#[inline]
#[must_use]
pub fn tangent_gap_rest_of_angle<T: Scalar>(theta: T) -> T {
    if !(theta > T::ZERO) {
        return T::ZERO;
    }
    let t = theta * theta;
    let poly = if is_f32_class::<T>() {
        ON_ANGLE_6.horner(t)
    } else {
        ON_ANGLE_11.horner(t)
    };
    theta * (t * t) * poly
}

#[cfg(test)]
mod tests {
    use super::{tangent_gap_rest, tangent_gap_rest_of_angle};

    /// r(v) by its power series (the testkit's, independent of the fits).
    fn series(v: f64) -> f64 {
        projcap_testkit::oracle::tangent_gap_rest_series(v)
    }

    #[test]
    fn against_the_series_in_both_precisions() {
        let mut worst = [0.0f64; 2];
        for k in 1..=600 {
            let v = 0.9 * k as f64 / 600.0;
            let truth = series(v);
            let got = tangent_gap_rest(v, (1.0 - v * v).sqrt());
            worst[0] = worst[0].max((got - truth).abs() / truth);
            let v32 = v as f32;
            let t32 = series(v32 as f64);
            let got32 = tangent_gap_rest(v32, (1.0 - v32 * v32).sqrt()) as f64;
            worst[1] = worst[1].max((got32 - t32).abs() / t32);
        }
        // Above ½ the angle's rounding (atan2 of rounded v, x) enters, five
        // times over (r ~ θ⁵): a few ulps more.
        assert!(worst[0] <= 4e-15, "f64 worst {:e}", worst[0]);
        assert!(worst[1] <= 2e-6, "f32 worst {:e}", worst[1]);
    }

    /// The angle form against the closed form 2 sin θ − θ − sin θ cos θ −
    /// sin³θ/3 in f64 where that loses few digits (θ ≥ 1: its terms are
    /// within a factor 40 of r), and against the series of r(sin θ) below.
    #[test]
    fn angle_form_against_the_closed_form_and_the_series() {
        for k in 0..=400 {
            let theta = core::f64::consts::FRAC_PI_2 * k as f64 / 400.0;
            let (s, c) = theta.sin_cos();
            let got = tangent_gap_rest_of_angle(theta);
            let got32 = tangent_gap_rest_of_angle(theta as f32) as f64;
            let truth = if theta >= 1.0 {
                2.0 * s - theta - s * c - s * s * s / 3.0
            } else {
                series(s)
            };
            let tol = if theta >= 1.0 { 1e-13 } else { 4e-15 };
            assert!(
                (got - truth).abs() <= tol * truth.abs() + 1e-300,
                "θ={theta}: {got} {truth}"
            );
            let t32 = {
                let t = theta as f32 as f64;
                if t >= 1.0 {
                    2.0 * t.sin() - t - t.sin() * t.cos() - t.sin().powi(3) / 3.0
                } else {
                    series(t.sin())
                }
            };
            assert!(
                (got32 - t32).abs() <= 1e-6 * t32.abs() + 1e-300,
                "θ={theta}: {got32} {t32}"
            );
        }
        assert_eq!(tangent_gap_rest_of_angle(0.0f64), 0.0);
        assert_eq!(tangent_gap_rest(0.0f32, 1.0), 0.0);
        assert_eq!(tangent_gap_rest(f64::NAN, 1.0), 0.0);
        // v = 1: the quarter circle's gap, 2 − π/2, less 1/3.
        let top = 2.0 - core::f64::consts::FRAC_PI_2 - 1.0 / 3.0;
        assert!((tangent_gap_rest(1.0f64, 0.0) - top).abs() <= 1e-15);
    }
}
