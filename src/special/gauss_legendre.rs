//! Fixed-node Gauss–Legendre quadrature (12 and 4 points).
//!
//! *Method.* The 12-point Gauss–Legendre rule on [a, b]: exact for
//! polynomials of degree ≤ 23; for an integrand analytic in the Bernstein
//! ellipse of parameter ϱ around [a, b] the error decays like ϱ⁻²⁴. It is
//! used only on integrands made analytic by a change of variable (the thin
//! lunes of §9), with a fixed cost of 12 evaluations and no loop
//! whose length depends on the data.
//!
//! *Error bound.* For the integrands of this crate, measured against
//! high-precision integration: see the tests of the cap geometry.
//!
//! *Special cases.* a = b gives 0; a NaN bound or a NaN integrand value gives
//! NaN (callers pass finite brackets).

use super::{sin_cos_quadrant, Table};
use crate::Scalar;

/// Positive nodes of the 12-point rule on [−1, 1]; the rule is symmetric.
pub(crate) const NODES_12: Table<6> = table![
    0.125_233_408_511_468_9,
    0.367_831_498_998_180_2,
    0.587_317_954_286_617_5,
    0.769_902_674_194_304_7,
    0.904_117_256_370_474_8,
    0.981_560_634_246_719_2,
];

/// 1 − xᵢ and 1 + xᵢ of the nodes above, formed in f64 (the node angles
/// h (1 ∓ xᵢ) of `node_sin_cos_12`).
const ONE_MINUS_NODES_12: Table<6> = table![
    1.0 - NODES_12.f64[0],
    1.0 - NODES_12.f64[1],
    1.0 - NODES_12.f64[2],
    1.0 - NODES_12.f64[3],
    1.0 - NODES_12.f64[4],
    1.0 - NODES_12.f64[5],
];
const ONE_PLUS_NODES_12: Table<6> = table![
    1.0 + NODES_12.f64[0],
    1.0 + NODES_12.f64[1],
    1.0 + NODES_12.f64[2],
    1.0 + NODES_12.f64[3],
    1.0 + NODES_12.f64[4],
    1.0 + NODES_12.f64[5],
];

/// sin and cos at the 12 nodes of the rule on [0, 2h] (h ≤ π/4): the
/// angles h (1 − xᵢ) of the negative nodes, then h (1 + xᵢ) of the positive
/// ones (each in the order of increasing xᵢ), each one product of h and a
/// constant, by [`sin_cos_quadrant`] in one loop without a branch on the
/// data (the form the compiler turns into vector arithmetic). The largest
/// angle is below 0.991 · π/2, so every cosine is above 0.0145.
#[inline]
pub(crate) fn node_sin_cos_12<T: Scalar>(h: T) -> ([T; 12], [T; 12]) {
    let [l0, l1, l2, l3, l4, l5] = ONE_MINUS_NODES_12.map::<T>().map(|c| h * c);
    let [u0, u1, u2, u3, u4, u5] = ONE_PLUS_NODES_12.map::<T>().map(|c| h * c);
    let angles = [l0, l1, l2, l3, l4, l5, u0, u1, u2, u3, u4, u5];
    let mut s = [T::ZERO; 12];
    let mut c = [T::ZERO; 12];
    for ((a, s), c) in angles.iter().zip(s.iter_mut()).zip(c.iter_mut()) {
        (*s, *c) = sin_cos_quadrant(*a);
    }
    (s, c)
}

/// Weights of the nodes above (each used twice).
pub(crate) const WEIGHTS_12: Table<6> = table![
    0.249_147_045_813_402_7,
    0.233_492_536_538_354_6,
    0.203_167_426_723_065_73,
    0.160_078_328_543_346_42,
    0.106_939_325_995_319_07,
    0.047_175_336_386_511_41,
];

/// ∫ₐᵇ f(x) dx by a symmetric rule given by its positive nodes and their
/// weights on [−1, 1].
#[inline]
fn integrate_symmetric<T: Scalar, F: FnMut(T) -> T, const N: usize>(
    nodes: &Table<N>,
    weights: &Table<N>,
    a: T,
    b: T,
    mut f: F,
) -> T {
    let half = (b - a) * T::HALF;
    let mid = a + half;
    let mut sum = T::ZERO;
    for i in 0..N {
        let dx = half * nodes.at::<T>(i);
        sum += weights.at::<T>(i) * (f(mid - dx) + f(mid + dx));
    }
    sum * half
}

/// ∫ₐᵇ f(x) dx by the 12-point Gauss–Legendre rule.
#[inline]
pub fn integrate_12<T: Scalar, F: FnMut(T) -> T>(a: T, b: T, f: F) -> T {
    integrate_symmetric(&NODES_12, &WEIGHTS_12, a, b, f)
}

/// Nodes of the 4-point rule on [−1, 1] (positive half).
const NODES_4: Table<2> = table![0.339_981_043_584_856_3, 0.861_136_311_594_052_6];
/// Weights of the 4-point rule.
const WEIGHTS_4: Table<2> = table![0.652_145_154_862_546_1, 0.347_854_845_137_453_8];

/// ∫ₐᵇ f(x) dx by the 4-point Gauss–Legendre rule (exact for degree ≤ 7),
/// for short intervals over which f is smooth.
#[inline]
pub fn integrate_4<T: Scalar, F: FnMut(T) -> T>(a: T, b: T, f: F) -> T {
    integrate_symmetric(&NODES_4, &WEIGHTS_4, a, b, f)
}

#[cfg(test)]
mod tests {
    use super::integrate_12;

    #[test]
    fn exact_for_degree_23_and_weights_sum_to_two() {
        let v = integrate_12(-1.0f64, 1.0, |_| 1.0);
        assert!((v - 2.0).abs() < 1e-15);
        // ∫₀¹ x²³ dx = 1/24.
        let v = integrate_12(0.0f64, 1.0, |x| x.powi(23));
        assert!((v - 1.0 / 24.0).abs() < 1e-15);
        // ∫₀^π sin = 2.
        let v = integrate_12(0.0f64, core::f64::consts::PI, |x| x.sin());
        assert!((v - 2.0).abs() < 1e-13);
        let v = super::integrate_4(0.0f64, 1.0, |x| x.powi(7));
        assert!((v - 1.0 / 8.0).abs() < 1e-15);
    }
}
