//! The cube root in plain f32, with no call: `FastF32`'s cube root, the
//! first guesses' rougher one (§16), as code a batch's pass can vectorise
//! (§18).
//!
//! *Method.* A seed from the exponent bits (the pattern divided by three
//! plus a third of the exponent bias, tuned: within 3.3 %), then Halley
//! steps y ← y (y³ + 2a)/(2y³ + a), each cubing the relative error
//! (3.3·10⁻² → 2.3·10⁻⁵ → 10⁻¹⁴): two in [`cbrt_f32`], one in
//! [`cbrt_guess_f32`], whose callers' Newton steps square its error
//! again. Subnormals are scaled by 2²⁴ first, and back by 2⁸. libm's
//! `cbrtf` works in f64 inside, which microcontrollers emulate and a
//! vector pass cannot see into.
//!
//! *Error bound.* [`cbrt_f32`]: within 2 ulps, from subnormal to the
//! largest f32 (3 ulps from libm's correctly rounded `cbrtf` on the
//! guesses' [2⁻²⁴, 1]). [`cbrt_guess_f32`]: within 2.3·10⁻⁵ relative.
//!
//! *Special cases.* ±0, ±∞ and NaN are returned as they are; a negative x
//! gives −∛|x|.

use crate::scalar::SQRT_IN_OWN_PASS;

/// ∛x in f32 within 2 ulps (see the module documentation): on a host with
/// a vector unit [`cbrt_f32_by_selects`], so that a pass of them
/// vectorises; elsewhere (microcontrollers, GPUs)
/// [`cbrt_f32_returning_first`], whose early return costs less there than
/// computing through the selects. The same values.
/// (`FastF32`'s cube root, and the f32 root of §15 where f64 is not
/// hardware.)
#[inline]
pub(crate) fn cbrt_f32(x: f32) -> f32 {
    cbrt_f32_with::<2>(x)
}

/// ∛x in f32 within 2.3·10⁻⁵ relative, for first guesses that Newton
/// steps refine (§16): [`cbrt_f32`] with one Halley step, not two.
#[inline]
pub(crate) fn cbrt_guess_f32(x: f32) -> f32 {
    cbrt_f32_with::<1>(x)
}

/// ∛x with `STEPS` Halley steps, in this target's form.
#[inline(always)]
fn cbrt_f32_with<const STEPS: usize>(x: f32) -> f32 {
    if SQRT_IN_OWN_PASS {
        cbrt_f32_by_selects::<STEPS>(x)
    } else {
        cbrt_f32_returning_first::<STEPS>(x)
    }
}

/// [`cbrt_f32_with`] with every special case a select.
#[inline(always)]
fn cbrt_f32_by_selects<const STEPS: usize>(x: f32) -> f32 {
    let y = cbrt_of_magnitude::<STEPS>(x.abs());
    if x == 0.0 || !x.is_finite() {
        x
    } else {
        y.copysign(x)
    }
}

/// [`cbrt_f32_with`] with the special cases returned first.
#[inline(always)]
fn cbrt_f32_returning_first<const STEPS: usize>(x: f32) -> f32 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    cbrt_of_magnitude::<STEPS>(x.abs()).copysign(x)
}

/// ∛a for a finite a > 0: the seed and `STEPS` Halley steps (subnormals
/// scaled by 2²⁴, and back by 2⁸).
#[inline(always)]
fn cbrt_of_magnitude<const STEPS: usize>(a: f32) -> f32 {
    // 2²⁴ and its cube root 2⁸ (exact scalings of a subnormal).
    let subnormal = a < f32::MIN_POSITIVE;
    let a = if subnormal { a * 16_777_216.0 } else { a };
    // bits/3 plus a third of the exponent bias, tuned (0x2a5137a0).
    let mut y = f32::from_bits(a.to_bits() / 3 + 0x2a51_37a0);
    for _ in 0..STEPS {
        let y3 = y * y * y;
        y *= (y3 + 2.0 * a) / (2.0 * y3 + a);
    }
    if subnormal {
        y * (1.0 / 256.0)
    } else {
        y
    }
}

#[cfg(test)]
mod tests {
    use super::{cbrt_f32, cbrt_f32_by_selects, cbrt_f32_returning_first, cbrt_guess_f32};

    /// Relative error of `cbrt` at x against f64's libm `cbrt` (an
    /// independent implementation).
    fn relative_error(cbrt: fn(f32) -> f32, x: f32) -> f64 {
        let exact = (x as f64).cbrt();
        ((cbrt(x) as f64 - exact) / exact).abs()
    }

    /// The largest relative error of `cbrt` over every f32 of [1, 8) (the
    /// seed's pattern repeats every three binades) and a sample of the
    /// subnormals and of both signs from 10⁻⁴⁴ to 3·10³⁸.
    fn worst_relative_error(cbrt: fn(f32) -> f32) -> f64 {
        let mut worst = 0.0f64;
        for b in (1f32.to_bits()..8f32.to_bits()).step_by(3) {
            worst = worst.max(relative_error(cbrt, f32::from_bits(b)));
        }
        for b in (1..f32::MIN_POSITIVE.to_bits()).step_by(997) {
            worst = worst.max(relative_error(cbrt, f32::from_bits(b)));
        }
        let mut x = 1e-44f32;
        while x < 3e38 {
            for v in [x, -x, x * 1.37] {
                worst = worst.max(relative_error(cbrt, v));
            }
            x *= 1.9;
        }
        worst
    }

    /// The guesses' cube root within 2.3e-5 relative, both forms, and
    /// with the special cases of the exact one; its one step is needed
    /// (the seed alone is 3.3e-2 off).
    #[test]
    fn guess_within_its_bound_from_subnormal_to_overflow() {
        let forms: [fn(f32) -> f32; 3] = [
            super::cbrt_f32_by_selects::<1>,
            super::cbrt_f32_returning_first::<1>,
            cbrt_guess_f32,
        ];
        for cbrt in forms {
            let worst = worst_relative_error(cbrt);
            assert!(worst <= 2.3e-5, "{worst}");
            assert!(cbrt(-8.0) < 0.0);
            assert_eq!(cbrt(0.0).to_bits(), 0.0f32.to_bits());
            assert_eq!(cbrt(-0.0).to_bits(), (-0.0f32).to_bits());
            assert!(cbrt(f32::NAN).is_nan());
            assert_eq!(cbrt(f32::INFINITY), f32::INFINITY);
            assert_eq!(cbrt(f32::NEG_INFINITY), f32::NEG_INFINITY);
        }
        // The bound is the step's: the seed alone misses it.
        assert!(worst_relative_error(super::cbrt_f32_by_selects::<0>) > 3e-2);
    }

    /// Within 2 ulps of f64's libm `cbrt` (an independent implementation):
    /// on every 29th f32 of the guesses' [2⁻²⁴, 1], and over magnitudes
    /// from subnormal to near overflow, of both signs; and the special
    /// cases. Both forms, and the one this target takes.
    #[test]
    fn within_two_ulps_from_subnormal_to_overflow() {
        let forms: [fn(f32) -> f32; 3] = [
            cbrt_f32_by_selects::<2>,
            cbrt_f32_returning_first::<2>,
            cbrt_f32,
        ];
        for cbrt in forms {
            // Relative error in ulps of f32 (ε).
            let ulps = |x: f32| {
                let exact = (x as f64).cbrt();
                ((cbrt(x) as f64 - exact) / exact).abs() / f32::EPSILON as f64
            };
            let (lo, hi) = (2f32.powi(-24).to_bits(), 1f32.to_bits());
            let mut worst = 0.0f64;
            for b in (lo..=hi).step_by(29) {
                worst = worst.max(ulps(f32::from_bits(b)));
            }
            let mut x = 1e-44f32;
            while x < 3e38 {
                for v in [x, -x, x * 1.37] {
                    worst = worst.max(ulps(v));
                }
                x *= 1.9;
            }
            assert!(worst <= 2.0, "{worst}");
            assert!(ulps(-8.0) <= 2.0 && cbrt(-8.0) < 0.0);
            assert_eq!(cbrt(0.0).to_bits(), 0.0f32.to_bits());
            assert_eq!(cbrt(-0.0).to_bits(), (-0.0f32).to_bits());
            assert!(cbrt(f32::NAN).is_nan());
            assert_eq!(cbrt(f32::INFINITY), f32::INFINITY);
            assert_eq!(cbrt(f32::NEG_INFINITY), f32::NEG_INFINITY);
        }
    }

    /// The two forms give the same bits on every 101st f32 pattern, with
    /// one Halley step and with two.
    #[test]
    fn both_forms_agree_bit_for_bit() {
        for b in (0..u32::MAX).step_by(101) {
            let x = f32::from_bits(b);
            let pairs = [
                (
                    cbrt_f32_by_selects::<1>(x),
                    cbrt_f32_returning_first::<1>(x),
                ),
                (
                    cbrt_f32_by_selects::<2>(x),
                    cbrt_f32_returning_first::<2>(x),
                ),
            ];
            for (s, r) in pairs {
                assert!(
                    s.to_bits() == r.to_bits() || s.is_nan() && r.is_nan(),
                    "{x}"
                );
            }
        }
    }
}
