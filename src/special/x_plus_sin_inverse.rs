//! A first guess for the solution of x + sin x = c, x ∈ [0, π].
//!
//! This is the partial area of the parallel map for an ellipse (§4):
//! with y = a_y sin φ the half-ellipse slice is ½ a_x a_y (φ + sin φ cos φ),
//! so a target fraction g of the half ellipse is x + sin x = π g with x = 2φ
//! — the same equation for every ellipse, without a closed-form inverse (§6).
//!
//! *Method.* With e = π − x the equation reads e − sin e = π − c, which near
//! the end behaves like e³/6 (the v^(3/2) end of §6). In q = (6(π − c))^(1/3)
//! the solution e(q) is smooth on the whole range q ∈ [0, (6π)^(1/3)], and
//! e/q is fitted by a degree-7 polynomial in q² (least squares on 20 000
//! exact points; coefficients below).
//!
//! *Error bound.* |x − x*| ≤ 3.5e-6 for every c ∈ [0, π] (measured on the
//! fitting grid and at 10⁵ further points): one Newton step then reaches
//! about 1e-11 and two reach full f64 precision.
//!
//! *Special cases.* c ≤ 0 gives 0; c ≥ π gives π; NaN gives 0.

use super::Table;
use crate::Scalar;

/// e/q = Σ Cₖ q²ᵏ.
const COEFFS: Table<8> = table![
    0.999_999_797_619_785_3,
    0.016_670_472_411_252_094,
    0.000_703_150_971_463_72,
    5.181_120_556_265_729e-5,
    -3.819_164_730_657_687e-6,
    1.877_862_409_444_034e-6,
    -2.248_303_040_847_192_8e-7,
    1.478_781_942_725_917_6e-8,
];

/// Approximate x ∈ [0, π] with x + sin x = c (see the module documentation).
#[inline]
pub fn x_plus_sin_inverse<T: Scalar>(c: T) -> T {
    if !(c > T::ZERO) {
        return T::ZERO;
    }
    x_plus_sin_inverse_from_remainder(T::PI - c)
}

/// The same, given the remainder d = π − c ∈ [0, π] instead of c (exact
/// where c is close to π when the caller forms d from what remains, §9).
/// d ≤ 0 gives π; d ≥ π or NaN gives 0.
#[inline]
pub(crate) fn x_plus_sin_inverse_from_remainder<T: Scalar>(d: T) -> T {
    if !(d < T::PI) {
        return T::ZERO;
    }
    if !(d > T::ZERO) {
        return T::PI;
    }
    let q = (T::from_f64(6.0) * d).cbrt();
    (T::PI - remainder_root_guess(q)).clamp_to(T::ZERO, T::PI)
}

/// e ≈ q Σ Cₖ q²ᵏ with e − sin e = d, given q = (6d)^(1/3): the root's
/// distance to π, for d ∈ (0, π) (relative error ≤ 2.4e-7 for d ≤ π/4,
/// measured at 40 digits on e ∈ [1e-12, 1.76]). No special cases: the
/// caller passes such d only.
#[inline]
pub(crate) fn remainder_root_guess<T: Scalar>(q: T) -> T {
    q * COEFFS.horner(q * q)
}

#[cfg(test)]
mod tests {
    use super::{x_plus_sin_inverse, x_plus_sin_inverse_from_remainder};

    /// The documented ends: d ≤ 0 gives π, d ≥ π or NaN gives 0 (exactly,
    /// not the series' 3.6e-6 near them); c ≤ 0 or NaN gives 0.
    #[test]
    fn ends_are_exact() {
        for d in [core::f64::consts::PI, 4.0, f64::NAN] {
            assert_eq!(x_plus_sin_inverse_from_remainder(d), 0.0, "d = {d}");
        }
        for d in [0.0, -1.0] {
            assert_eq!(x_plus_sin_inverse_from_remainder(d), core::f64::consts::PI);
        }
        assert_eq!(
            x_plus_sin_inverse_from_remainder(core::f32::consts::PI),
            0.0f32
        );
        for c in [0.0, -1.0, f64::NAN] {
            assert_eq!(x_plus_sin_inverse(c), 0.0, "c = {c}");
        }
    }

    #[test]
    fn within_the_stated_bound() {
        let mut worst = 0.0f64;
        for k in 0..=100_000 {
            let x = core::f64::consts::PI * k as f64 / 100_000.0;
            let c = x + x.sin();
            worst = worst.max((x_plus_sin_inverse(c) - x).abs());
        }
        assert!(worst < 3.6e-6, "{worst}");
        assert_eq!(x_plus_sin_inverse(f64::NAN), 0.0);
        assert_eq!(x_plus_sin_inverse(4.0f32), core::f32::consts::PI);
    }
}
