//! Hazard-prone elementary functions, one a file, each documented in the
//! manner of libm: *Method*, *Error bound*, *Special cases* (§9).

mod asin_minus_x;
mod gauss_legendre;
mod legendre_series;
mod segment_area;
mod sin_cos_quadrant;
mod x_minus_sin;
mod x_plus_sin_inverse;
mod x_plus_sin_root;

pub use asin_minus_x::asin_minus_x;
pub(crate) use gauss_legendre::node_sin_cos_12;
pub use gauss_legendre::{integrate_12, integrate_4};
pub use legendre_series::PrimitiveSeries;
pub use segment_area::segment_area;
pub(crate) use sin_cos_quadrant::sin_cos_quadrant;
pub use x_minus_sin::x_minus_sin;
pub use x_plus_sin_inverse::x_plus_sin_inverse;
pub(crate) use x_plus_sin_root::first_guess as x_plus_sin_root_guess;
pub use x_plus_sin_root::{x_plus_sin_root, HalfAngleRoot};

use crate::Scalar;

/// Σₖ cₖ xᵏ by Horner's rule, the coefficients (fitted or tabulated in f64)
/// rounded to T: the one polynomial evaluation of the fits and series
/// guesses of this module.
#[inline(always)]
pub(crate) fn horner<T: Scalar>(coeffs: &[f64], x: T) -> T {
    let mut acc = T::ZERO;
    for &c in coeffs.iter().rev() {
        acc = acc * x + T::from_f64(c);
    }
    acc
}
