//! The cube root of a non-negative f32 in f64 arithmetic, with no branch
//! and no call: libm's `cbrtf` bit for bit, as code a batch's pass can
//! vectorise (§16's lune guess, §18).
//!
//! *Method.* The seed y₀ from the exponent bits (the f64 pattern divided by
//! three plus the bias that keeps the exponent's offset, a few per cent
//! off), then two Halley steps y ← y (y³ + 2x)/(2y³ + x), whose error
//! cubes each time (3·10⁻² → 3·10⁻⁵ → 3·10⁻¹⁴), rounded once to f32 by
//! the caller.
//!
//! *Error bound.* Equal to libm's `cbrtf` for every positive finite f32
//! (2 139 095 039 values, checked exhaustively in a scratch run; the test
//! below checks the guess's domain [2⁻²⁴, 1] exhaustively and the rest by a
//! stride).
//!
//! *Special cases.* x ≤ 0 and NaN give 0, +∞ gives +∞ (the callers pass
//! finite x ≥ 0).

/// ∛x for x the value of an f32 (see the module documentation), in f64.
#[inline(always)]
pub(crate) fn cbrt_of_f32(x: f64) -> f64 {
    // ((1023 − 1023/3) · 2⁵²) less the seed's mean offset.
    const SEED_BIAS: u64 = 0x2A9F_7893_782D_A1CE;
    let y = f64::from_bits(x.to_bits() / 3 + SEED_BIAS);
    let y = y * (y * y * y + 2.0 * x) / (2.0 * y * y * y + x);
    let y = y * (y * y * y + 2.0 * x) / (2.0 * y * y * y + x);
    if !(x > 0.0) {
        0.0
    } else if x == f64::INFINITY {
        x
    } else {
        y
    }
}

#[cfg(test)]
mod tests {
    use super::cbrt_of_f32;

    fn same(x: f32) -> bool {
        (cbrt_of_f32(x as f64) as f32).to_bits() == libm::cbrtf(x).to_bits()
    }

    /// Against libm's `cbrtf` (an independent implementation): bit for bit
    /// on every f32 of [2⁻²⁴, 1] (the lune guess's 1 − g), on every 61st
    /// bit pattern of the other positive finite f32, and at 0.
    #[test]
    fn libm_cbrtf_bit_for_bit() {
        let (lo, hi) = (2f32.powi(-24).to_bits(), 1f32.to_bits());
        let mut checked = 0u64;
        for b in lo..=hi {
            assert!(same(f32::from_bits(b)), "{}", f32::from_bits(b));
            checked += 1;
        }
        for b in (1..lo).chain(hi..f32::MAX.to_bits()).step_by(61) {
            assert!(same(f32::from_bits(b)), "{}", f32::from_bits(b));
            checked += 1;
        }
        assert!(same(f32::MAX) && same(f32::MIN_POSITIVE));
        assert_eq!(cbrt_of_f32(0.0), 0.0);
        assert_eq!(cbrt_of_f32(f64::NAN), 0.0);
        assert_eq!(cbrt_of_f32(f64::INFINITY), f64::INFINITY);
        assert!(checked > 230_000_000);
    }
}
