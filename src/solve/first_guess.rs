//! First guesses for the bounded search (§6): polynomial models of a
//! partial area's inverse, from the area's slopes at its ends, its odd
//! symmetry about y = 0 and its cubic closure at a lune's tip. Each model is
//! built once per cap (the `*_model` functions) and evaluated per sample
//! (the `*_guess` functions).

use crate::scalar::{is_at_most_f64, is_f32_class};
use crate::special::{cbrt_guess_f32, cube_root_f64};
use crate::Scalar;

/// The first guess for an area that closes cubically at its end and is odd
/// about its start (a lune, whose region is symmetric about y = 0,
/// §6, §16): v ∈ [0, 1] with 1 − (1 − v)³ (1 + a v + b v²) = g, the model that is
/// exact at both ends, closes like (1 − v)³, starts with slope 3 − a (the
/// caller matches that to the area's k = A'(0) · extent / A_max with
/// a = 3 − k, clamped to [−1, 3]) and with zero curvature (b = 3a − 3, the
/// odd symmetry): [`lune_end_guess`] with p₁ = a, p₂ = b and no higher
/// terms (two Newton steps from the pure closure's root; a third changed
/// the maps' evaluations per sample by less than 0.01).
#[inline]
pub(crate) fn cubic_end_guess<T: Scalar>(g: T, a: T) -> T {
    let b = T::from_f64(3.0) * (a - T::ONE);
    lune_end_guess(g, [a, b, T::ZERO, T::ZERO, T::ZERO])
}

/// The per-cap model of [`lune_end_guess`] for an area g(v) (normalised,
/// v ∈ [0, 1]) that is odd about its start and closes cubically at its end,
/// 1 − g ≈ C (1 − v)³ (a lune in the parallel map, §6):
/// 1 − g = (1 − v)³ P(v), P(v) = 1 + p₁ v + … + p₅ v⁵, whose coefficients
/// match the area's Taylor data at both ends. Expanding (1 − v)³ P(v), the
/// coefficient of vⁿ is pₙ − 3pₙ₋₁ + 3pₙ₋₂ − pₙ₋₃, so
///
/// - slope k = g′(0): p₁ = 3 − k (clamped to [−1, 3], as for
///   [`cubic_end_guess`]);
/// - no v² term (odd): p₂ = 3p₁ − 3;
/// - g‴(0) = g₃: p₃ = 3p₂ − 3p₁ + 1 − g₃/6;
/// - no v⁴ term (odd): p₄ = 3p₃ − 3p₂ + p₁;
/// - the closure's coefficient C = P(1): p₅ = C − (1 + p₁ + p₂ + p₃ + p₄).
///
/// Non-finite g₃ or C (a degenerate cap) give the two-coefficient model of
/// [`cubic_end_guess`], a non-finite k its p₁ = 0. Formed once at set-up.
#[inline]
pub(crate) fn lune_end_model<T: Scalar>(k: T, g3: T, closure: T) -> [T; 5] {
    let three = T::from_f64(3.0);
    let slope_only = cubic_end_model(k);
    if !(g3.is_finite() && closure.is_finite()) {
        return slope_only;
    }
    let [p1, p2, ..] = slope_only;
    let p3 = three * (p2 - p1) + T::ONE - g3 * T::from_f64(1.0 / 6.0);
    let p4 = three * (p3 - p2) + p1;
    let p5 = closure - (T::ONE + p1 + p2 + p3 + p4);
    [p1, p2, p3, p4, p5]
}

/// The model of [`cubic_end_guess`] in the form of [`lune_end_model`],
/// from the slope k alone: p₁ = 3 − k (clamped to [−1, 3]; 0 for a
/// non-finite k), p₂ = 3p₁ − 3, no higher terms (also `lune_end_model`'s
/// first two coefficients, and its fallback for non-finite end data).
#[inline]
pub(crate) fn cubic_end_model<T: Scalar>(k: T) -> [T; 5] {
    let three = T::from_f64(3.0);
    let p1 = if k.is_finite() {
        (three - k).clamp_to(-T::ONE, three)
    } else {
        T::ZERO
    };
    [p1, three * p1 - three, T::ZERO, T::ZERO, T::ZERO]
}

/// The first guess v ∈ [0, 1] with g(v) = g for the model of
/// [`lune_end_model`]: two Newton steps on (1 − v)³ P(v) = 1 − g from the
/// pure closure's v = 1 − (1 − g)^(1/3), each clamped to [0, 1] and skipped
/// where the model is not decreasing. No transcendental function but one
/// cube root. Two steps, not three: a third would sit on every sample's
/// critical path (every later operation waits on it) to save an evaluation
/// only rarely (the performance log's "measured and not kept").
///
/// The two halves, [`lune_end_start`] and [`lune_end_refine`], are the
/// passes of a batch (§18).
#[inline]
pub(crate) fn lune_end_guess<T: Scalar>(g: T, model: [T; 5]) -> T {
    lune_end_refine(g, lune_end_start(g), model)
}

/// The pure closure's v = 1 − (1 − g)^(1/3), [`lune_end_guess`]'s start,
/// by [`guess_cbrt`] (where that is libm's, which the compiler cannot see
/// into, a batch takes it in a pass of its own, so that the steps' pass is
/// vectorised).
#[inline(always)]
pub(crate) fn lune_end_start<T: Scalar>(g: T) -> T {
    T::ONE - guess_cbrt(T::ONE - g.clamp01())
}

/// The first guesses' cube root of x ≥ 0: in f32-class precision
/// [`cbrt_guess_f32`] (within 2.3·10⁻⁵ relative, one Halley step: each
/// caller's Newton steps square its error below f32's rounding, §16;
/// arithmetic that a batch's pass vectorises, and that a microcontroller
/// does not emulate in f64, as libm's `cbrtf` is); in f64
/// [`cube_root_f64`] (within 4 ulp, straight-line code but for libm's
/// `cbrt` at 0 and at tiny or huge x); wider types `Scalar::cbrt`.
#[inline(always)]
pub(crate) fn guess_cbrt<T: Scalar>(x: T) -> T {
    if is_f32_class::<T>() {
        return T::from_f64(cbrt_guess_f32(x.to_f64() as f32) as f64);
    }
    if is_at_most_f64::<T>() {
        return cube_root_f64(x);
    }
    x.cbrt()
}

/// [`lune_end_guess`]'s two Newton steps from `v` (its
/// [`lune_end_start`]); with no call in them, a batch's lanes run as one
/// vector (the compiler forms each step and keeps it where the model
/// decreases).
#[inline(always)]
pub(crate) fn lune_end_refine<T: Scalar>(g: T, mut v: T, [p1, p2, p3, p4, p5]: [T; 5]) -> T {
    let target = T::ONE - g.clamp01();
    let three = T::from_f64(3.0);
    let four = T::from_f64(4.0);
    let five = T::from_f64(5.0);
    for _ in 0..2 {
        let w = T::ONE - v;
        let p = T::ONE + v * (p1 + v * (p2 + v * (p3 + v * (p4 + v * p5))));
        let dp = p1 + v * (T::TWO * p2 + v * (three * p3 + v * (four * p4 + v * five * p5)));
        let f = w * w * w * p - target;
        let df = w * w * (w * dp - three * p);
        if df < T::ZERO {
            v = (v - f / df).clamp_to(T::ZERO, T::ONE);
        }
    }
    v
}

/// The per-cap model of [`odd_quartic_guess`] for an area that is odd about
/// its start (symmetric region, §6) with normalised slopes k₀ at
/// v = 0 and k₁ at v = 1 (slope · extent / total): [k₀, c₃, c₄] of
/// m(v) = k₀ v + c₃ v³ + c₄ v⁴, c₃ = 4 − 3k₀ − k₁, c₄ = k₁ + 2k₀ − 3 (zero
/// curvature at 0, m(1) = 1, m'(1) = k₁). Formed once at set-up. A
/// coefficient that is not finite (slopes of an area so small that its
/// normalisation overflows) gives no model, zeros: the guess is then its
/// start, and no NaN is kept in a plan (a NaN would make the map unequal
/// to itself).
#[inline]
pub(crate) fn odd_quartic_model<T: Scalar>(k0: T, k1: T) -> [T; 3] {
    finite_or_none([
        k0,
        T::from_f64(4.0) - T::from_f64(3.0) * k0 - k1,
        k1 + T::TWO * k0 - T::from_f64(3.0),
    ])
}

/// `model` where every coefficient is finite, else zeros (no model: the
/// odd models' guesses return their start).
#[inline]
fn finite_or_none<T: Scalar, const N: usize>(model: [T; N]) -> [T; N] {
    if model.iter().all(|c| c.is_finite()) {
        model
    } else {
        [T::ZERO; N]
    }
}

/// The first guess v ∈ [0, 1] with m(v) = g for the model of
/// [`odd_quartic_model`]: [`odd_quintic_guess`] with c₅ = 0.
#[inline]
pub(crate) fn odd_quartic_guess<T: Scalar>(g: T, [k0, c3, c4]: [T; 3], start: T) -> T {
    odd_quintic_guess(g, [k0, c3, c4, T::ZERO], start)
}

/// The per-cap model of [`odd_quintic_guess`] (§6):
/// [`odd_quartic_model`] with the area's third derivative too, m(v) = k₀ v + c₃ v³ + c₄ v⁴ + c₅ v⁵ with
/// c₃ = g₃/6 (g₃ = m‴(0), the normalised third derivative), m(1) = 1 and
/// m'(1) = k₁: c₅ = k₁ + 3k₀ + c₃ − 4, c₄ = 1 − k₀ − c₃ − c₅. Non-finite g₃
/// gives the quartic (c₅ = 0); another coefficient not finite, no model
/// (zeros, as [`odd_quartic_model`]). Formed once at set-up.
#[inline]
pub(crate) fn odd_quintic_model<T: Scalar>(k0: T, k1: T, g3: T) -> [T; 4] {
    if !g3.is_finite() {
        let [k0, c3, c4] = odd_quartic_model(k0, k1);
        return [k0, c3, c4, T::ZERO];
    }
    let c3 = g3 * T::from_f64(1.0 / 6.0);
    let c5 = k1 + T::from_f64(3.0) * k0 + c3 - T::from_f64(4.0);
    finite_or_none([k0, c3, T::ONE - k0 - c3 - c5, c5])
}

/// The first guess v ∈ [0, 1] with m(v) = g for the model of
/// [`odd_quintic_model`]: two Newton steps on the polynomial from `start`
/// (a third changed the evaluations per sample of the maps by less than
/// 0.01 on average, measured with the quartic); `start` itself where
/// k₀ ≤ 0 (no model).
#[inline]
pub(crate) fn odd_quintic_guess<T: Scalar>(g: T, [k0, c3, c4, c5]: [T; 4], start: T) -> T {
    if !(k0 > T::ZERO) {
        return start;
    }
    let g = g.clamp01();
    let mut v = start.clamp01();
    for _ in 0..2 {
        let v2 = v * v;
        let m = v * (k0 + v2 * (c3 + v * (c4 + c5 * v)));
        let dm = k0
            + v2 * (T::from_f64(3.0) * c3
                + v * (T::from_f64(4.0) * c4 + T::from_f64(5.0) * c5 * v));
        // A select, not a jump: a batch's lanes take this step as one
        // vector (§18).
        let step = (v - (m - g) / dm).clamp01();
        v = if dm > T::ZERO { step } else { v };
    }
    v
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::vec::Vec;

    /// A slope or third derivative that overflowed gives no model (zeros),
    /// whose guess is its start; finite data keep their model.
    #[test]
    fn models_not_finite_are_no_model() {
        for (k0, k1) in [(f64::INFINITY, 1.0), (0.0, f64::INFINITY), (f64::NAN, 1.0)] {
            assert_eq!(odd_quartic_model(k0, k1), [0.0; 3], "k₀ {k0}, k₁ {k1}");
            assert_eq!(odd_quintic_model(k0, k1, 1.0), [0.0; 4], "k₀ {k0}, k₁ {k1}");
            assert_eq!(
                odd_quintic_guess(0.3, odd_quintic_model(k0, k1, 1.0), 0.25),
                0.25
            );
        }
        // Finite data: m(1) = 1 and m'(1) = k₁ by their own sums.
        let [k0, c3, c4, c5] = odd_quintic_model(1.5f64, 0.5, 0.6);
        assert!((k0 + c3 + c4 + c5 - 1.0).abs() < 1e-15);
        assert!((k0 + 3.0 * c3 + 4.0 * c4 + 5.0 * c5 - 0.5).abs() < 1e-15);
    }

    /// The guesses' cube root: f64 `special::cube_root_f64`, f32 and
    /// `FastF32` `special::cbrt_guess_f32`, bit for bit; f64 within 2e-15
    /// of libm's correctly rounded `cbrt`, and 0 at 0.
    #[test]
    fn guess_cbrt_is_each_types_own() {
        assert_eq!(guess_cbrt(0.0f64), 0.0);
        for i in 0..=1000 {
            let x = i as f64 / 1000.0;
            assert_eq!(guess_cbrt(x).to_bits(), cube_root_f64(x).to_bits(), "{x}");
            assert!(
                (guess_cbrt(x) - libm::cbrt(x)).abs() <= 2e-15 * libm::cbrt(x),
                "{x}"
            );
            let x32 = x as f32;
            assert_eq!(
                guess_cbrt(x32).to_bits(),
                cbrt_guess_f32(x32).to_bits(),
                "{x}"
            );
            #[cfg(feature = "micromath")]
            {
                let f = crate::FastF32(x32);
                assert_eq!(
                    guess_cbrt(f).0.to_bits(),
                    cbrt_guess_f32(x32).to_bits(),
                    "{x}"
                );
            }
        }
    }

    /// Σ cᵢ vⁱ and its derivative, written out here (not the code's Horner
    /// forms).
    fn poly(c: &[f64], v: f64) -> (f64, f64) {
        let mut m = 0.0;
        let mut dm = 0.0;
        for (i, &ci) in c.iter().enumerate() {
            m += ci * v.powi(i as i32);
            if i > 0 {
                dm += i as f64 * ci * v.powi(i as i32 - 1);
            }
        }
        (m, dm)
    }

    /// The coefficients of (1 − v)³ P(v), P = 1 + p₁v + … + p₅v⁵, by
    /// convolution.
    fn closure_product(p: [f64; 5]) -> Vec<f64> {
        let a = [1.0, -3.0, 3.0, -1.0];
        let b = [1.0, p[0], p[1], p[2], p[3], p[4]];
        let mut q = std::vec![0.0; 9];
        for (i, x) in a.iter().enumerate() {
            for (j, y) in b.iter().enumerate() {
                q[i + j] += x * y;
            }
        }
        q
    }

    /// Each model against the conditions its documentation defines it by:
    /// the slopes at both ends, m(1) = 1, the odd symmetry's missing
    /// powers, the third derivative and the closure's coefficient.
    #[test]
    fn models_meet_their_defining_conditions() {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + b.abs());
        for k0 in [0.1, 0.7, 1.0, 1.9, 3.0] {
            for k1 in [0.05, 0.5, 1.0, 2.2] {
                let [c1, c3, c4] = odd_quartic_model(k0, k1);
                let (m1, dm1) = poly(&[0.0, c1, 0.0, c3, c4], 1.0);
                assert!(
                    c1 == k0 && close(m1, 1.0) && close(dm1, k1),
                    "quartic {k0} {k1}"
                );
                for g3 in [-4.0, 0.0, 2.5] {
                    let [c1, c3, c4, c5] = odd_quintic_model(k0, k1, g3);
                    let (m1, dm1) = poly(&[0.0, c1, 0.0, c3, c4, c5], 1.0);
                    assert!(c1 == k0 && close(6.0 * c3, g3), "quintic {k0} {k1} {g3}");
                    assert!(close(m1, 1.0) && close(dm1, k1), "quintic {k0} {k1} {g3}");
                }
                let [c1, c3, c4, c5] = odd_quintic_model(k0, k1, f64::NAN);
                assert_eq!([c1, c3, c4, c5], [k0, c3, c4, 0.0]);
                assert_eq!([c1, c3, c4], odd_quartic_model(k0, k1));
            }
        }
        for k in [0.2, 1.0, 2.5, 3.9] {
            for g3 in [-20.0, -1.0, 0.0, 3.0] {
                for closure in [0.3, 1.0, 2.0] {
                    let p = lune_end_model(k, g3, closure);
                    let q = closure_product(p);
                    // g = 1 − (1 − v)³ P: g'(0) = −q₁, g'''(0) = −6q₃.
                    assert!(
                        close(-q[1], k) && close(-6.0 * q[3], g3),
                        "{k} {g3} {closure}"
                    );
                    assert!(q[2].abs() <= 1e-12 && q[4].abs() <= 1e-11, "odd: {q:?}");
                    assert!(close(1.0 + p.iter().sum::<f64>(), closure), "P(1)");
                }
            }
        }
        // The clamp of p₁ to [−1, 3], and the degenerate models.
        assert_eq!(lune_end_model(10.0, 0.0, 1.0)[0], -1.0);
        assert_eq!(lune_end_model(-5.0, 0.0, 1.0)[0], 3.0);
        assert_eq!(lune_end_model(f64::INFINITY, 0.0, 1.0)[0], 0.0);
        assert_eq!(
            lune_end_model(1.0, f64::NAN, 1.0),
            [2.0, 3.0, 0.0, 0.0, 0.0]
        );
        assert_eq!(
            lune_end_model(1.0, 0.0, f64::INFINITY),
            [2.0, 3.0, 0.0, 0.0, 0.0]
        );
    }

    /// The documented degenerate cases of `odd_quintic_guess`: no model
    /// (k₀ ≤ 0) returns the start as it is, and a step from a point where
    /// the model is flat is skipped rather than divided by zero.
    #[test]
    fn odd_guess_keeps_its_start_without_a_model_or_a_slope() {
        for start in [0.25f64, 0.6] {
            assert_eq!(odd_quintic_guess(0.5, [0.0, 1.0, -1.0, 0.0], start), start);
            assert_eq!(odd_quintic_guess(0.5, [-1.0, 1.0, -1.0, 0.0], start), start);
        }
        // k₀ = 1, k₁ = 0: m(v) = v + v³ − v⁴ has m′(1) = 1 + 3 − 4 = 0.
        let model = odd_quartic_model(1.0f64, 0.0);
        assert_eq!(model, [1.0, 1.0, -1.0]);
        assert_eq!(odd_quartic_guess(0.5, model, 1.0), 1.0);
    }

    /// Each guess against its own model, evaluated here: the residual of
    /// the two Newton steps on monotone models of the shapes the maps
    /// build, in f64 and f32.
    #[test]
    fn guesses_invert_their_models() {
        let gs: Vec<f64> = (1..200).map(|i| i as f64 / 200.0).collect();
        let mut worst = [0.0f64; 3];
        // Lune ends: 1 − g = (1 − v)³ P(v), slopes from 3 (the pure
        // closure) down to half of it. (At smaller slopes the closure's
        // start is too far for two steps: the search takes it from there.)
        for k in [1.5, 2.0, 2.5, 3.0] {
            for g3 in [-2.0, 0.0, 2.0] {
                for closure in [0.6, 1.0, 1.6] {
                    let p = lune_end_model(k, g3, closure);
                    let q = closure_product(p);
                    let monotone = (0..=400).all(|i| poly(&q, i as f64 / 400.0).1 < 0.0);
                    if !monotone {
                        continue;
                    }
                    for &g in &gs {
                        let v = lune_end_guess(g, p);
                        worst[0] = worst[0].max((1.0 - poly(&q, v).0 - g).abs());
                        let v32 = lune_end_guess(g as f32, p.map(|c| c as f32)) as f64;
                        worst[2] = worst[2].max((1.0 - poly(&q, v32).0 - g).abs());
                    }
                }
            }
        }
        // The cubic end guess is the lune model with p₁ = a, p₂ = 3a − 3.
        // (P(1) = 4a − 2 > 0 needs a > ½.)
        for a in [0.75, 1.0, 1.5] {
            let q = closure_product([a, 3.0 * a - 3.0, 0.0, 0.0, 0.0]);
            assert!((0..=400).all(|i| poly(&q, i as f64 / 400.0).1 <= 0.0));
            for &g in &gs {
                let v = cubic_end_guess(g, a);
                worst[0] = worst[0].max((1.0 - poly(&q, v).0 - g).abs());
            }
        }
        // Odd quintics: m(v) = k₀v + c₃v³ + c₄v⁴ + c₅v⁵, from a start 0.03
        // past the root (found here by bisection): two Newton steps.
        let root = |c: &[f64], g: f64| {
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if poly(c, mid).0 < g {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            0.5 * (lo + hi)
        };
        for k0 in [0.5, 1.0, 1.5] {
            for k1 in [0.5, 1.0, 1.5] {
                for g3 in [-1.0, 0.0, 1.0] {
                    let [c1, c3, c4, c5] = odd_quintic_model(k0, k1, g3);
                    let c = [0.0, c1, 0.0, c3, c4, c5];
                    if !(0..=400).all(|i| poly(&c, i as f64 / 400.0).1 > 0.0) {
                        continue;
                    }
                    let q4 = odd_quartic_model(k0, k1);
                    let c4q = [0.0, q4[0], 0.0, q4[1], q4[2]];
                    let quartic_monotone = (0..=400).all(|i| poly(&c4q, i as f64 / 400.0).1 > 0.0);
                    for &g in &gs {
                        let start = root(&c, g) + 0.03;
                        let v = odd_quintic_guess(g, [c1, c3, c4, c5], start);
                        worst[1] = worst[1].max((poly(&c, v).0 - g).abs());
                        if quartic_monotone {
                            let start = root(&c4q, g) - 0.03;
                            let v = odd_quartic_guess(g, q4, start);
                            worst[1] = worst[1].max((poly(&c4q, v).0 - g).abs());
                        }
                    }
                }
            }
        }
        std::println!(
            "residuals: lune ends {:.2e}, odd {:.2e}, lune ends in f32 {:.2e}",
            worst[0],
            worst[1],
            worst[2]
        );
        // Measured 6.8e-4, 2.8e-4 and 4.7e-4.
        assert!(
            worst[0] <= 1e-3 && worst[1] <= 5e-4 && worst[2] <= 1e-3,
            "{worst:?}"
        );
    }

    /// The lune guess stays finite and in [0, 1] for any model and target,
    /// degenerate ones included, and inverts the model exactly at its ends.
    #[test]
    fn lune_end_guess_is_bounded_for_any_input() {
        let nan = f32::NAN;
        let models = [
            lune_end_model(2.0f32, -3.0, 1.1),
            lune_end_model(nan, nan, nan),
            lune_end_model(2.0, f32::INFINITY, 1.0),
            lune_end_model(f32::INFINITY, 1.0, nan),
            lune_end_model(1e30, -1e30, 1e30),
        ];
        for m in models {
            for g in [
                nan,
                -1.0,
                0.0,
                1e-30,
                0.3,
                0.999_999,
                1.0,
                2.0,
                f32::INFINITY,
            ] {
                let v = lune_end_guess(g, m);
                assert!((0.0..=1.0).contains(&v), "{m:?} {g}: {v}");
            }
        }
        let m = lune_end_model(2.0f64, -3.0, 1.1);
        assert_eq!(lune_end_guess(0.0, m), 0.0);
        assert_eq!(lune_end_guess(1.0, m), 1.0);
    }
}
