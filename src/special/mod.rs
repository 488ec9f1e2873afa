//! Hazard-prone elementary functions, one a file, each documented in the
//! manner of libm: *Method*, *Error bound*, *Special cases* (§9).

/// A [`Table`] of constants written once, with their f32 roundings formed
/// at compile time beside the f64 values.
macro_rules! table {
    ($($v:expr),* $(,)?) => {
        $crate::special::Table {
            f64: [$($v),*],
            f32: [$({
                let v: f64 = $v;
                v as f32
            }),*],
        }
    };
}

mod asin_minus_x;
mod cube_root;
mod gauss_legendre;
mod legendre_series;
mod segment_area;
mod sin_cos_quadrant;
mod tangent_gap;
mod x_minus_sin;
mod x_plus_sin_inverse;
mod x_plus_sin_root;

pub use asin_minus_x::asin_minus_x;
pub(crate) use asin_minus_x::asin_minus_x_to_half;
pub(crate) use cube_root::cbrt_f32;
pub(crate) use cube_root::cbrt_guess_f32;
pub(crate) use gauss_legendre::node_sin_cos_12;
pub use gauss_legendre::{integrate_12, integrate_4};
pub use legendre_series::PrimitiveSeries;
pub use segment_area::segment_area;
pub(crate) use sin_cos_quadrant::{sin_cos_half_turn_f32, sin_cos_quadrant, sin_cos_quarter_turns};
pub(crate) use tangent_gap::tangent_gap_rest_to_half;
pub use tangent_gap::{tangent_gap_rest, tangent_gap_rest_of_angle};
pub use x_minus_sin::x_minus_sin;
pub(crate) use x_minus_sin::{x_minus_sin_f32_series, x_minus_sin_series};
pub use x_plus_sin_inverse::x_plus_sin_inverse;
pub(crate) use x_plus_sin_root::first_guess as x_plus_sin_root_guess;
pub(crate) use x_plus_sin_root::{cube_root_f64, x_plus_sin_root_sin_cos_lanes};
pub(crate) use x_plus_sin_root::{
    first_guess_is_polynomial, first_guess_near_right_angle, first_guess_polynomial,
};
pub use x_plus_sin_root::{x_plus_sin_root, HalfAngleRoot};

use crate::scalar::{is_f32_class, F64_IN_HARDWARE};
use crate::Scalar;

/// Constants (fits, series, quadrature nodes) read in T: from their f32
/// roundings where T is f32-class on a target without f64 hardware, so that
/// no f64 value is loaded or converted at run time where f64 is slow (GPUs,
/// FPUs without double precision: §17), and from the f64 values otherwise.
/// Rounding an f64 constant to f32 gives the same value either way, so
/// this changes no result.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Table<const N: usize> {
    pub(crate) f64: [f64; N],
    pub(crate) f32: [f32; N],
}

impl<const N: usize> Table<N> {
    /// Whether T reads the f32 roundings.
    #[inline(always)]
    fn use_f32<T: Scalar>() -> bool {
        !F64_IN_HARDWARE && is_f32_class::<T>()
    }

    /// Every entry in T.
    #[inline(always)]
    pub(crate) fn map<T: Scalar>(&self) -> [T; N] {
        self.map_in(Self::use_f32::<T>())
    }

    /// Entry i in T (0 past the end).
    #[inline(always)]
    pub(crate) fn at<T: Scalar>(&self, i: usize) -> T {
        self.at_in(Self::use_f32::<T>(), i)
    }

    /// Σᵢ cᵢ vᵢ.
    #[inline(always)]
    pub(crate) fn dot<T: Scalar>(&self, v: &[T; N]) -> T {
        self.dot_in(Self::use_f32::<T>(), v)
    }

    /// Σₖ cₖ xᵏ over all N coefficients by Horner's rule.
    #[inline(always)]
    pub(crate) fn horner<T: Scalar>(&self, x: T) -> T {
        self.horner_first(N, x)
    }

    /// Σₖ cₖ xᵏ over the first n coefficients by Horner's rule.
    #[inline(always)]
    pub(crate) fn horner_first<T: Scalar>(&self, n: usize, x: T) -> T {
        self.horner_first_in(Self::use_f32::<T>(), n, x)
    }

    // The bodies, with the table's choice (f32 roundings or f64 values)
    // passed in rather than read from the target, so that the host's tests
    // run both (the f32 one is otherwise compiled only for targets without
    // f64 hardware). A constant argument folds: the code is the same.

    #[inline(always)]
    fn map_in<T: Scalar>(&self, f32_table: bool) -> [T; N] {
        if f32_table {
            self.f32.map(|c| T::from_f64(c as f64))
        } else {
            self.f64.map(T::from_f64)
        }
    }

    #[inline(always)]
    fn at_in<T: Scalar>(&self, f32_table: bool, i: usize) -> T {
        if f32_table {
            T::from_f64(self.f32.get(i).copied().unwrap_or(0.0) as f64)
        } else {
            T::from_f64(self.f64.get(i).copied().unwrap_or(0.0))
        }
    }

    #[inline(always)]
    fn dot_in<T: Scalar>(&self, f32_table: bool, v: &[T; N]) -> T {
        if f32_table {
            self.f32
                .iter()
                .zip(v.iter())
                .fold(T::ZERO, |acc, (&c, &x)| acc + T::from_f64(c as f64) * x)
        } else {
            self.f64
                .iter()
                .zip(v.iter())
                .fold(T::ZERO, |acc, (&c, &x)| acc + T::from_f64(c) * x)
        }
    }

    #[inline(always)]
    fn horner_first_in<T: Scalar>(&self, f32_table: bool, n: usize, x: T) -> T {
        let mut acc = T::ZERO;
        if f32_table {
            for &c in self.f32.iter().take(n).rev() {
                acc = acc * x + T::from_f64(c as f64);
            }
        } else {
            for &c in self.f64.iter().take(n).rev() {
                acc = acc * x + T::from_f64(c);
            }
        }
        acc
    }
}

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

/// The 12 Chebyshev points of [0, 1] in increasing order,
/// (1 − cos((2i + 1)π/24))/2: the nodes of the radial map's fitted lune
/// inverse (§13).
pub(crate) const CHEBYSHEV_POINTS_12: Table<12> = table![
    0.004_277_569_313_094_809,
    0.038_060_233_744_356_63,
    0.103_323_329_854_382_42,
    0.195_619_285_495_639_67,
    0.308_658_283_817_455_1,
    0.434_736_903_889_974_16,
    0.565_263_096_110_025_8,
    0.691_341_716_182_544_8,
    0.804_380_714_504_360_3,
    0.896_676_670_145_617_5,
    0.961_939_766_255_643_4,
    0.995_722_430_686_905_2,
];

#[cfg(test)]
mod tests {
    use super::Table;

    /// Coefficients whose f32 roundings are ~1e-8 away from them, so that
    /// reading the wrong half of the table is seen.
    const T3: Table<3> = table!(0.1, 1.0 / 3.0, -2.0 / 7.0);

    fn coeffs(f32_table: bool) -> [f64; 3] {
        let c = [0.1, 1.0 / 3.0, -2.0 / 7.0];
        if f32_table {
            c.map(|v: f64| v as f32 as f64)
        } else {
            c
        }
    }

    /// Both halves of the table against direct sums (powers, not Horner's
    /// rule) of the same coefficients, in f64; the halves differ.
    #[test]
    fn both_halves_match_direct_sums() {
        let v = [1.25, -0.75, 2.5];
        for f32_table in [false, true] {
            let c = coeffs(f32_table);
            let dot: f64 = c.iter().zip(&v).map(|(a, b)| a * b).sum();
            assert!((T3.dot_in(f32_table, &v) - dot).abs() <= 1e-16 * 4.0);
            for x in [0.3f64, -1.7] {
                for n in 0..=4 {
                    let direct: f64 = (0..n.min(3)).map(|k| c[k] * x.powi(k as i32)).sum();
                    let got = T3.horner_first_in(f32_table, n, x);
                    assert!(
                        (got - direct).abs() <= 1e-15,
                        "n {n}, x {x}: {got} against {direct}"
                    );
                }
            }
            assert_eq!(T3.map_in::<f64>(f32_table), c);
            assert_eq!(T3.at_in::<f64>(f32_table, 1), c[1]);
            assert_eq!(T3.at_in::<f64>(f32_table, 3), 0.0);
        }
        let (a, b) = (T3.dot_in(false, &v), T3.dot_in(true, &v));
        assert!((a - b).abs() > 1e-9, "{a} and {b}");
    }
}
