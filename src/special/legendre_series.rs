//! The integrand sampled at the 12 Gauss–Legendre nodes, as a Legendre
//! series, and its primitive: partial integrals at the cost of a polynomial.
//!
//! *Method.* On [−1, 1], the values fᵢ at the 12 nodes xᵢ of the
//! Gauss–Legendre rule determine the interpolating polynomial of degree 11,
//! f(x) ≈ Σₖ aₖ Pₖ(x) with aₖ = (2k + 1)/2 · Σᵢ wᵢ fᵢ Pₖ(xᵢ) (the rule is
//! exact for Pⱼ Pₖ, so this is the discrete Legendre transform). Its primitive
//! from −1 is Σⱼ bⱼ Pⱼ(x) with b₀ = a₀ − a₁/3 and
//! bⱼ = aⱼ₋₁/(2j − 1) − aⱼ₊₁/(2j + 3), from ∫₋₁ˣ Pₖ = (Pₖ₊₁ − Pₖ₋₁)/(2k + 1)
//! and ∫₋₁ˣ P₀ = P₀ + P₁. Both series are evaluated together by the
//! three-term recurrence (k + 1) Pₖ₊₁ = (2k + 1) x Pₖ − k Pₖ₋₁, which is
//! stable on [−1, 1]. The primitive at x = 1 is 2a₀, the 12-point rule's own
//! value: the series and [`integrate_12`](super::integrate_12) agree on the
//! whole interval.
//!
//! *Error bound.* For an integrand analytic near [−1, 1] the interpolation
//! error falls like the coefficients; [`PrimitiveSeries::tail`],
//! (|a₁₀| + |a₁₁|)/|a₀|, bounds it from above: for the thin lunes of
//! MATH.md §9 the partial integrals were measured within 0.01 · tail of the
//! total (adaptive quadrature at 2e-14), so callers accept the series where
//! 0.01 · tail is below their rounding level.
//!
//! *Special cases.* x is clamped to [−1, 1]; NaN values give NaN
//! coefficients, which [`PrimitiveSeries::tail`] reports as NaN (callers
//! then reject the series).

use super::gauss_legendre::{NODES_12, WEIGHTS_12};
use crate::Scalar;

/// A degree-11 Legendre series and its primitive (see the module
/// documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrimitiveSeries<T> {
    /// bⱼ, j = 0..12: the primitive from −1 (the integrand is its
    /// derivative; a₀ = b₀ + b₁ is kept in the sum below).
    b: [T; 13],
    /// The tail estimate (|a₁₀| + |a₁₁|)/|a₀|, from the fit.
    tail: T,
}

impl<T: Scalar> Default for PrimitiveSeries<T> {
    fn default() -> Self {
        Self {
            b: [T::ZERO; 13],
            tail: T::ZERO,
        }
    }
}

impl<T: Scalar> PrimitiveSeries<T> {
    /// The series of f on [−1, 1] from its values at the negative and
    /// positive nodes: `at_neg[i]` = f(−xᵢ), `at_pos[i]` = f(xᵢ), xᵢ the
    /// positive nodes of the 12-point rule in increasing order.
    pub fn from_node_values(at_neg: &[T; 6], at_pos: &[T; 6]) -> Self {
        let mut a = [T::ZERO; 12];
        for ((&x, &w), (&fn_, &fp)) in NODES_12
            .iter()
            .zip(WEIGHTS_12.iter())
            .zip(at_neg.iter().zip(at_pos.iter()))
        {
            let x = T::from_f64(x);
            let w = T::from_f64(w);
            let even = w * (fp + fn_);
            let odd = w * (fp - fn_);
            let (mut p_prev, mut p) = (T::ZERO, T::ONE);
            for (k, ak) in a.iter_mut().enumerate() {
                *ak += if k % 2 == 0 { even * p } else { odd * p };
                let k = k as f64;
                let next = T::from_f64((2.0 * k + 1.0) / (k + 1.0)) * x * p
                    - T::from_f64(k / (k + 1.0)) * p_prev;
                p_prev = p;
                p = next;
            }
        }
        for (k, ak) in a.iter_mut().enumerate() {
            *ak *= T::from_f64(k as f64 + 0.5);
        }
        let at = |k: usize| a.get(k).copied().unwrap_or(T::ZERO);
        let mut b = [T::ZERO; 13];
        for (j, bj) in b.iter_mut().enumerate() {
            let jf = j as f64;
            let from_below = if j == 0 {
                at(0)
            } else {
                at(j - 1) / T::from_f64(2.0 * jf - 1.0)
            };
            *bj = from_below - at(j + 1) / T::from_f64(2.0 * jf + 3.0);
        }
        let [a0, .., a10, a11] = a;
        Self {
            b,
            tail: (a10.abs() + a11.abs()) / a0.abs(),
        }
    }

    /// (|a₁₀| + |a₁₁|)/|a₀|: the estimate of the relative interpolation
    /// error (NaN or ∞ when a₀ is 0 or a value was not finite).
    pub fn tail(&self) -> T {
        self.tail
    }

    /// ∫₋₁¹ f = 2a₀ (the 12-point rule's value).
    #[inline]
    pub fn integral(&self) -> T {
        // Σ bⱼ Pⱼ(1) = Σ bⱼ (= 2a₀ up to rounding).
        self.b.iter().fold(T::ZERO, |s, &b| s + b)
    }

    /// (∫₋₁ˣ f, f(x)) from the series, x clamped to [−1, 1] (see
    /// [`PrimitiveSeries::eval_curved`]).
    #[inline]
    pub fn eval(&self, x: T) -> (T, T) {
        let (prim, val, _) = self.eval_curved(x);
        (prim, val)
    }

    /// (∫₋₁ˣ f, f(x), f′(x)) from the series, x clamped to [−1, 1]: one pass
    /// of the recurrence, unrolled (the coefficients (2n + 1)/(n + 1) and
    /// n/(n + 1) are constants), with the derivatives of the Pₙ from
    /// P′ₙ₊₁ = P′ₙ₋₁ + (2n + 1) Pₙ and P″ₙ₊₁ = P″ₙ₋₁ + (2n + 1) P′ₙ, for
    /// f = Σ bⱼ P′ⱼ and f′ = Σ bⱼ P″ⱼ.
    #[inline]
    pub fn eval_curved(&self, x: T) -> (T, T, T) {
        let x = x.clamp_to(-T::ONE, T::ONE);
        let [b0, b1, b2, b3, b4, b5, b6, b7, b8, b9, b10, b11, b12] = self.b;
        let mut prim = b0 + b1 * x;
        let mut val = b1;
        let mut slope = T::ZERO;
        let (mut p_prev, mut p) = (T::ONE, x);
        let (mut d_prev, mut d) = (T::ZERO, T::ONE);
        let (mut dd_prev, mut dd) = (T::ZERO, T::ZERO);
        for (k, bk) in [b2, b3, b4, b5, b6, b7, b8, b9, b10, b11, b12]
            .into_iter()
            .enumerate()
        {
            // P_{n+1}, P′_{n+1} and P″_{n+1} from n = k + 1.
            let n = (k + 1) as f64;
            let next = T::from_f64((2.0 * n + 1.0) / (n + 1.0)) * x * p
                - T::from_f64(n / (n + 1.0)) * p_prev;
            let d_next = d_prev + T::from_f64(2.0 * n + 1.0) * p;
            let dd_next = dd_prev + T::from_f64(2.0 * n + 1.0) * d;
            p_prev = p;
            p = next;
            d_prev = d;
            d = d_next;
            dd_prev = dd;
            dd = dd_next;
            prim += bk * p;
            val += bk * d;
            slope += bk * dd;
        }
        (prim, val, slope)
    }
}

#[cfg(test)]
mod tests {
    use super::PrimitiveSeries;
    use crate::special::gauss_legendre::NODES_12;

    fn series(f: impl Fn(f64) -> f64) -> PrimitiveSeries<f64> {
        let neg = core::array::from_fn(|i| f(-NODES_12[i]));
        let pos = core::array::from_fn(|i| f(NODES_12[i]));
        PrimitiveSeries::from_node_values(&neg, &pos)
    }

    #[test]
    fn exact_for_polynomials_of_degree_11() {
        // f = x¹¹ − 3x⁴ + 1: primitive x¹²/12 − 3x⁵/5 + x, from −1.
        let f = |x: f64| x.powi(11) - 3.0 * x.powi(4) + 1.0;
        let prim = |x: f64| x.powi(12) / 12.0 - 0.6 * x.powi(5) + x;
        let s = series(f);
        for k in 0..=40 {
            let x = -1.0 + k as f64 / 20.0;
            let (p, v) = s.eval(x);
            assert!((p - (prim(x) - prim(-1.0))).abs() < 1e-14, "{x} {p}");
            assert!((v - f(x)).abs() < 1e-13, "{x} {v}");
        }
        assert!(s.tail() > 1e-3, "{}", s.tail());
    }

    #[test]
    fn analytic_integrand_and_its_tail() {
        // ∫₋₁ˣ eˣ = eˣ − e⁻¹; the tail estimate bounds the error.
        let s = series(f64::exp);
        let tail = s.tail();
        assert!(tail < 1e-8, "{tail}");
        for k in 0..=40 {
            let x = -1.0 + k as f64 / 20.0;
            let (p, _) = s.eval(x);
            let err = (p - (x.exp() - (-1f64).exp())).abs();
            assert!(err < 1e-15 + 0.01 * tail, "{x} {err}");
        }
        let s32 = {
            let neg = core::array::from_fn(|i| (-NODES_12[i] as f32).exp());
            let pos = core::array::from_fn(|i| (NODES_12[i] as f32).exp());
            PrimitiveSeries::<f32>::from_node_values(&neg, &pos)
        };
        // f′ = eˣ too.
        for k in 0..=20 {
            let x = -1.0 + k as f64 / 10.0;
            let (_, v, d) = s.eval_curved(x);
            // Interpolation errors of the degree-11 fit (numpy's Legendre
            // fit of the same nodes: 3.5e-12 for f, 2.7e-10 for f′ at ±1).
            assert!(
                (v - x.exp()).abs() < 5e-12 && (d - x.exp()).abs() < 4e-10,
                "{x}"
            );
        }
        let (p, _) = s32.eval(0.3);
        assert!((p as f64 - (0.3f64.exp() - (-1f64).exp())).abs() < 1e-6);
    }
}
