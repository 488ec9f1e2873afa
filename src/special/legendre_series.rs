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
//! §9 the partial integrals were measured within 0.01 · tail of the
//! total (adaptive quadrature at 2e-14), so callers accept the series where
//! 0.01 · tail is below their rounding level.
//!
//! *Special cases.* x is clamped to [−1, 1]; NaN values give NaN
//! coefficients, which [`PrimitiveSeries::tail`] reports as NaN (callers
//! then reject the series).

use super::Table;
use crate::Scalar;

/// (k + ½) wᵢ Pₖ(xᵢ) for k = 0..11 at the 6 positive nodes xᵢ of the 12-point
/// rule with their weights wᵢ (the crate's `NODES_12` and `WEIGHTS_12`,
/// evaluated in 40-digit arithmetic and rounded once): the discrete Legendre
/// transform aₖ = Σᵢ of these times fᵢ + f₋ᵢ (k even) or fᵢ − f₋ᵢ (k odd),
/// as a table instead of a recurrence run at every set-up. Checked against
/// the recurrence in the tests.
const TRANSFORM: [Table<6>; 12] = [
    table![
        0.12457352290670134,
        0.1167462682691773,
        0.10158371336153287,
        0.08003916427167321,
        0.05346966299765953,
        0.023587668193255706,
    ],
    table![
        0.04680230065166328,
        0.1288288645796855,
        0.17898581616100084,
        0.18486709983911534,
        0.1450285350254935,
        0.06945817965651971,
    ],
    table![
        -0.29678077817478754,
        -0.17339738474149508,
        0.008844675081166865,
        0.15572627566251804,
        0.1941328454625474,
        0.11147436671005088,
    ],
    table![
        -0.15952627179834408,
        -0.3492228359004435,
        -0.26630156225322177,
        -0.007818200019431187,
        0.18394405305265749,
        0.14726459296691902,
    ],
    table![
        0.35570350831598746,
        -0.054937638829706814,
        -0.36384861108283345,
        -0.22377379162467792,
        0.11211139191173693,
        0.17474514130949276,
    ],
    table![
        0.2985484312028955,
        0.39456584681068096,
        -0.1353495014160114,
        -0.36919629498002293,
        -0.008247895470202929,
        0.19221786265919977,
    ],
    table![
        -0.34715378214889275,
        0.38058509091808257,
        0.26573067079623,
        -0.34650729031301053,
        -0.15110587102212758,
        0.19845118176971444,
    ],
    table![
        -0.4421139648302074,
        -0.16119975028982314,
        0.49263298871919053,
        -0.14013662609566802,
        -0.28311122883287293,
        0.19274091629972961,
    ],
    table![
        0.2795682318114095,
        -0.5614776561368405,
        0.3107737133375182,
        0.16721473157372838,
        -0.3710272263176733,
        0.17494820573185432,
    ],
    table![
        0.5717002828877977,
        -0.2545070430409226,
        -0.1693419595535896,
        0.42956593949985916,
        -0.3894144208746051,
        0.1455128013282161,
    ],
    table![
        -0.16046254536054033,
        0.42763805622507994,
        -0.5543681498504455,
        0.5086168908165712,
        -0.3268652502223019,
        0.10544099839163491,
    ],
    table![
        -0.6711612378327245,
        0.6089769016633284,
        -0.49442267934928236,
        0.3460416235843224,
        -0.18937270565563302,
        0.056268555635290936,
    ],
];

/// 1/(2j − 1) for j = 0..12 (j = 0 unused): the primitive's coefficients
/// bⱼ = aⱼ₋₁/(2j − 1) − aⱼ₊₁/(2j + 3), as constants.
const INV_2J_MINUS_1: Table<13> = table![
    0.0,
    1.0,
    1.0 / 3.0,
    1.0 / 5.0,
    1.0 / 7.0,
    1.0 / 9.0,
    1.0 / 11.0,
    1.0 / 13.0,
    1.0 / 15.0,
    1.0 / 17.0,
    1.0 / 19.0,
    1.0 / 21.0,
    1.0 / 23.0,
];

/// 1/(2j + 3) for j = 0..12.
const INV_2J_PLUS_3: Table<13> = table![
    1.0 / 3.0,
    1.0 / 5.0,
    1.0 / 7.0,
    1.0 / 9.0,
    1.0 / 11.0,
    1.0 / 13.0,
    1.0 / 15.0,
    1.0 / 17.0,
    1.0 / 19.0,
    1.0 / 21.0,
    1.0 / 23.0,
    1.0 / 25.0,
    1.0 / 27.0,
];

/// P‴ⱼ(1) = (j − 2)(j − 1) j (j + 1)(j + 2)(j + 3)/48 for j = 0..12.
const THIRD_DERIVATIVE_AT_1: Table<13> = table![
    0.0,
    0.0,
    0.0,
    1.0 * 2.0 * 3.0 * 4.0 * 5.0 * 6.0 / 48.0,
    2.0 * 3.0 * 4.0 * 5.0 * 6.0 * 7.0 / 48.0,
    3.0 * 4.0 * 5.0 * 6.0 * 7.0 * 8.0 / 48.0,
    4.0 * 5.0 * 6.0 * 7.0 * 8.0 * 9.0 / 48.0,
    5.0 * 6.0 * 7.0 * 8.0 * 9.0 * 10.0 / 48.0,
    6.0 * 7.0 * 8.0 * 9.0 * 10.0 * 11.0 / 48.0,
    7.0 * 8.0 * 9.0 * 10.0 * 11.0 * 12.0 / 48.0,
    8.0 * 9.0 * 10.0 * 11.0 * 12.0 * 13.0 / 48.0,
    9.0 * 10.0 * 11.0 * 12.0 * 13.0 * 14.0 / 48.0,
    10.0 * 11.0 * 12.0 * 13.0 * 14.0 * 15.0 / 48.0,
];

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
        // fᵢ ± f₋ᵢ: the even Pₖ see the sums, the odd ones the differences.
        let mut even = [T::ZERO; 6];
        let mut odd = [T::ZERO; 6];
        for ((e, o), (&p, &n)) in even
            .iter_mut()
            .zip(odd.iter_mut())
            .zip(at_pos.iter().zip(at_neg.iter()))
        {
            *e = p + n;
            *o = p - n;
        }
        let mut a = [T::ZERO; 12];
        for ((ak, row), k) in a.iter_mut().zip(TRANSFORM.iter()).zip(0..) {
            let f = if k % 2 == 0 { &even } else { &odd };
            *ak = row.dot(f);
        }
        let at = |k: usize| a.get(k).copied().unwrap_or(T::ZERO);
        let mut b = [T::ZERO; 13];
        for (j, bj) in b.iter_mut().enumerate() {
            let from_below = if j == 0 {
                at(0)
            } else {
                at(j - 1) * INV_2J_MINUS_1.at(j)
            };
            *bj = from_below - at(j + 1) * INV_2J_PLUS_3.at(j);
        }
        let [a0, .., a10, a11] = a;
        Self {
            b,
            tail: (a10.abs() + a11.abs()) / a0.abs(),
        }
    }

    /// The series on [0, 2h] (h ≤ π/4, mapped onto [−1, 1]) of an integrand
    /// given as f(sin φ, cos φ): its values at the 12-point rule's nodes
    /// φ = h(1 ± xᵢ), whose sines and cosines come from
    /// [`node_sin_cos_12`](super::node_sin_cos_12), in one loop without a
    /// branch on the data, so that an `f` of plain arithmetic runs as vector
    /// arithmetic (the set-up of the thin lunes' series, §9). An `f` that
    /// takes square roots is given to [`PrimitiveSeries::from_angle_nodes_rooted`]
    /// instead on hosts with a vector unit (`SQRT_IN_OWN_PASS`).
    #[inline(always)]
    pub(crate) fn from_angle_nodes(h: T, f: impl Fn(T, T) -> T) -> Self {
        let (sines, cosines) = super::node_sin_cos_12(h);
        let mut v = [T::ZERO; 12];
        for ((v, &s), &c) in v.iter_mut().zip(&sines).zip(&cosines) {
            *v = f(s, c);
        }
        Self::from_values_12(v)
    }

    /// [`PrimitiveSeries::from_angle_nodes`] for an integrand with square
    /// roots, taken in a pass of their own: `radicands` gives the K numbers
    /// at each node whose roots `f` then receives, f(sin φ, cos φ, roots).
    /// libm's square root is an instruction the compiler cannot see into:
    /// inside the loop it kept every node's arithmetic scalar (the
    /// performance log, session 17). The values are those of the one loop.
    #[inline(always)]
    pub(crate) fn from_angle_nodes_rooted<const K: usize>(
        h: T,
        radicands: impl Fn(T, T) -> [T; K],
        f: impl Fn(T, T, [T; K]) -> T,
    ) -> Self {
        let (sines, cosines) = super::node_sin_cos_12(h);
        let mut roots = [[T::ZERO; K]; 12];
        for ((r, &s), &c) in roots.iter_mut().zip(&sines).zip(&cosines) {
            *r = radicands(s, c);
        }
        for r in roots.iter_mut().flatten() {
            *r = r.sqrt();
        }
        let mut v = [T::ZERO; 12];
        for (((v, &s), &c), &r) in v.iter_mut().zip(&sines).zip(&cosines).zip(&roots) {
            *v = f(s, c, r);
        }
        Self::from_values_12(v)
    }

    /// [`PrimitiveSeries::from_node_values`] from the 12 values in the
    /// node order of [`node_sin_cos_12`](super::node_sin_cos_12).
    #[inline(always)]
    fn from_values_12(v: [T; 12]) -> Self {
        let [n0, n1, n2, n3, n4, n5, p0, p1, p2, p3, p4, p5] = v;
        Self::from_node_values(&[n0, n1, n2, n3, n4, n5], &[p0, p1, p2, p3, p4, p5])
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

    /// (f″(−1), f″(1)), the integrand's second derivatives at both ends:
    /// f = Σ bⱼ P′ⱼ, so f″(±1) = Σ bⱼ P‴ⱼ(±1), with
    /// P‴ⱼ(1) = (j − 2)(j − 1) j (j + 1)(j + 2)(j + 3)/48 and
    /// P‴ⱼ(−1) = (−1)^(j+1) P‴ⱼ(1) (from Pⱼ⁽ᵏ⁾(1) = (j + k)!/(2ᵏ k! (j − k)!)).
    /// For a first guess's end data (§6); a few products.
    pub fn end_curvatures(&self) -> (T, T) {
        let mut at_lo = T::ZERO;
        let mut at_hi = T::ZERO;
        for ((j, &b), &d3) in self
            .b
            .iter()
            .enumerate()
            .zip(THIRD_DERIVATIVE_AT_1.map::<T>().iter())
            .skip(3)
        {
            let term = b * d3;
            at_hi += term;
            at_lo += if j % 2 == 1 { term } else { -term };
        }
        (at_lo, at_hi)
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
    #[inline(always)]
    pub fn eval_curved(&self, x: T) -> (T, T, T) {
        let x = x.clamp_to(-T::ONE, T::ONE);
        let [b0, b1, b2, b3, b4, b5, b6, b7, b8, b9, b10, b11, b12] = self.b;
        let mut prim = b0 + b1 * x;
        let mut val = b1;
        let mut slope = T::ZERO;
        let (mut p_prev, mut p) = (T::ONE, x);
        let (mut d_prev, mut d) = (T::ZERO, T::ONE);
        let (mut dd_prev, mut dd) = (T::ZERO, T::ZERO);
        // P_{n+1}, P′_{n+1} and P″_{n+1} from n, the coefficients written
        // as constant expressions so that every target folds them (a loop
        // counter converted to f64 was f64 arithmetic at run time where
        // the loop was not unrolled: GPUs, opt-level "s").
        macro_rules! step {
            ($($bk:ident: $n:literal),*) => {$(
                let next = T::from_f64((2.0 * $n + 1.0) / ($n + 1.0)) * x * p
                    - T::from_f64($n / ($n + 1.0)) * p_prev;
                let d_next = d_prev + T::from_f64(2.0 * $n + 1.0) * p;
                let dd_next = dd_prev + T::from_f64(2.0 * $n + 1.0) * d;
                p_prev = p;
                p = next;
                d_prev = d;
                d = d_next;
                dd_prev = dd;
                dd = dd_next;
                prim += $bk * p;
                val += $bk * d;
                slope += $bk * dd;
            )*};
        }
        step!(b2: 1.0, b3: 2.0, b4: 3.0, b5: 4.0, b6: 5.0, b7: 6.0, b8: 7.0, b9: 8.0,
            b10: 9.0, b11: 10.0, b12: 11.0);
        let _ = (p_prev, d_prev, dd_prev);
        (prim, val, slope)
    }
}

#[cfg(test)]
mod tests {
    use super::PrimitiveSeries;
    use crate::special::gauss_legendre::NODES_12;

    fn series(f: impl Fn(f64) -> f64) -> PrimitiveSeries<f64> {
        let neg = core::array::from_fn(|i| f(-NODES_12.f64[i]));
        let pos = core::array::from_fn(|i| f(NODES_12.f64[i]));
        PrimitiveSeries::from_node_values(&neg, &pos)
    }

    /// The two node loops give one series: the rooted loop's roots reach
    /// the node they were taken at (an integrand with two different roots
    /// a node, in f32 and f64, bit for bit).
    #[test]
    fn rooted_node_loop_is_the_one_loop() {
        fn check<T: crate::Scalar>(h: T) {
            let k = T::from_f64(0.37);
            let radicands = |s: T, c: T| [c * c + k * s * s, T::ONE + s];
            let f = |s: T, c: T, [r0, r1]: [T; 2]| s * r0 / (r1 + c) + c * c;
            let one = PrimitiveSeries::from_angle_nodes(h, |s, c| {
                let [a, b] = radicands(s, c);
                f(s, c, [a.sqrt(), b.sqrt()])
            });
            let rooted = PrimitiveSeries::from_angle_nodes_rooted(h, radicands, f);
            assert_eq!(one, rooted);
            assert!(one.integral() > T::ZERO);
        }
        for h in [0.01, 0.3, 0.7] {
            check::<f64>(h);
            check::<f32>(h as f32);
        }
    }

    /// The end curvatures against the second derivative of a function the
    /// 12-point series represents to rounding (a degree-9 polynomial, whose
    /// interpolant is itself), from its own coefficients.
    #[test]
    fn end_curvatures_match_the_functions_second_derivative() {
        let c = [0.3, -1.2, 0.7, 2.0, -0.4, 0.9, 0.25, -0.6, 0.15, 0.05];
        let f = |x: f64| c.iter().rev().fold(0.0, |acc, &ck| acc * x + ck);
        let f2 = |x: f64| {
            c.iter()
                .enumerate()
                .skip(2)
                .map(|(k, &ck)| ck * (k * (k - 1)) as f64 * x.powi(k as i32 - 2))
                .sum::<f64>()
        };
        let (lo, hi) = series(f).end_curvatures();
        assert!(
            (lo - f2(-1.0)).abs() < 1e-11 * f2(-1.0).abs().max(1.0),
            "{lo} {}",
            f2(-1.0)
        );
        assert!(
            (hi - f2(1.0)).abs() < 1e-11 * f2(1.0).abs().max(1.0),
            "{hi} {}",
            f2(1.0)
        );
    }

    /// The table against the three-term recurrence it replaces: the
    /// coefficients aₖ = (k + ½) Σᵢ wᵢ fᵢ Pₖ(xᵢ) over all 12 nodes, with Pₖ
    /// from (k + 1) Pₖ₊₁ = (2k + 1) x Pₖ − k Pₖ₋₁, give the same primitive.
    #[test]
    fn table_matches_the_recurrence() {
        use crate::special::gauss_legendre::WEIGHTS_12;
        let f = |x: f64| (1.3 * x).sin() + 0.2 / (1.5 - x);
        let s = series(f);
        let mut a = [0.0f64; 12];
        for (&xp, &w) in NODES_12.f64.iter().zip(WEIGHTS_12.f64.iter()) {
            for x in [xp, -xp] {
                let (mut p0, mut p1) = (0.0, 1.0);
                for (k, ak) in a.iter_mut().enumerate() {
                    *ak += (k as f64 + 0.5) * w * f(x) * p1;
                    let kf = k as f64;
                    let next = ((2.0 * kf + 1.0) * x * p1 - kf * p0) / (kf + 1.0);
                    p0 = p1;
                    p1 = next;
                }
            }
        }
        for k in 0..=20 {
            let x = -1.0 + k as f64 / 10.0;
            // Σ aₖ Pₖ(x) against the series' value.
            let (mut p0, mut p1, mut v) = (0.0, 1.0, 0.0);
            for (k, &ak) in a.iter().enumerate() {
                v += ak * p1;
                let kf = k as f64;
                let next = ((2.0 * kf + 1.0) * x * p1 - kf * p0) / (kf + 1.0);
                p0 = p1;
                p1 = next;
            }
            let (_, got) = s.eval(x);
            assert!((got - v).abs() < 1e-14, "{x}: {got} {v}");
        }
        let tail = (a[10].abs() + a[11].abs()) / a[0].abs();
        // a₁₀ and a₁₁ are small sums of O(1) terms: equal up to rounding.
        assert!(
            (s.tail() - tail).abs() <= 1e-14 / a[0].abs(),
            "{} {tail}",
            s.tail()
        );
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
            let neg = core::array::from_fn(|i| (-NODES_12.f64[i] as f32).exp());
            let pos = core::array::from_fn(|i| (NODES_12.f64[i] as f32).exp());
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
