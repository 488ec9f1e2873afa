//! Area of a circular segment of the unit disk, from its half-angle.
//!
//! seg(c) = acos c − c·sqrt(1 − c²) is the area of the unit disk beyond the
//! line x = c (§3). Taking the half-angle φ = acos c as the argument
//! (callers compute it from an `atan2` of cancellation-free products, never
//! from `acos` of a number near 1):
//!
//! seg = φ − sin φ cos φ = (2φ − sin 2φ) / 2.
//!
//! *Method.* `x_minus_sin(2φ) / 2`, whose series branch keeps full relative
//! precision for small φ, where seg ≈ (2/3) φ³ (§9).
//!
//! *Error bound.* A few ulps relative, inherited from [`x_minus_sin`].
//!
//! *Special cases.* φ = 0 gives 0; φ = π/2 gives π/2 (half the disk);
//! φ = π gives π (the whole disk); NaN gives NaN.

use super::x_minus_sin;
use crate::Scalar;

/// Area of the unit disk beyond the chord at angle `phi` from the centre
/// (φ = acos of the chord's distance), §3.
#[inline]
pub fn segment_area<T: Scalar>(phi: T) -> T {
    x_minus_sin(phi + phi) * T::HALF
}

#[cfg(test)]
mod tests {
    use super::segment_area;

    #[test]
    fn against_acos_form_where_that_is_well_conditioned() {
        for &c in &[0.0f64, 0.2, 0.5, -0.3, 0.7] {
            let phi = c.acos();
            let direct = c.acos() - c * (1.0 - c * c).sqrt();
            assert!((segment_area(phi) - direct).abs() < 1e-15);
        }
        assert!(
            (segment_area(core::f64::consts::FRAC_PI_2) - core::f64::consts::FRAC_PI_2).abs()
                < 1e-15
        );
    }
}
