//! The chord of the projected region at one height (§4): its ends on the
//! unit circle and on the ellipse, and the height gap of a chord's ellipse
//! end near the tangency.

use super::{Cap, Trig};
use crate::Scalar;

/// cos φ₀ − cos φ from the sines and cosines of both (§4, §9: the
/// height of a chord's ellipse end near the tangency), formed from whichever
/// pair carries the angles' difference: the cosines where φ₀ > π/4 (angles
/// near π/2 differ in their cosines), else
/// (sin φ − sin φ₀)(sin φ + sin φ₀)/(cos φ₀ + cos φ) (near 0, in their
/// sines). Only the difference of a root's value and a kept one is formed.
#[inline]
pub(crate) fn cos_gap<T: Scalar>(s0: T, c0: T, sp: T, cp: T) -> T {
    let (num, den) = cos_gap_quotient(s0, c0, sp, cp);
    num / den
}

/// [`cos_gap`] as a numerator and a positive denominator, for callers that
/// fold the division into one of their own (the thin lune's node density,
/// §12): (cos φ₀ − cos φ, 1) where φ₀ > π/4, else
/// ((sin φ − sin φ₀)(sin φ + sin φ₀), cos φ₀ + cos φ), and (0, 1) where
/// that sum is not positive.
#[inline]
pub(crate) fn cos_gap_quotient<T: Scalar>(s0: T, c0: T, sp: T, cp: T) -> (T, T) {
    if c0 < s0 {
        return (c0 - cp, T::ONE);
    }
    let den = c0 + cp;
    if den > T::ZERO {
        ((sp - s0) * (sp + s0), den)
    } else {
        (T::ZERO, T::ONE)
    }
}

/// The chord of the projected region at one height (§4), in the
/// variable φ with y = sin α sin φ.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Chord<T> {
    /// ρ = sqrt(1 − y²) = hypot(cos φ, cos α sin φ).
    pub rho: T,
    /// Lower elevation of the visible arc on the circle y = const:
    /// max(β − γ, 0); x_max = ρ cos(psi_lo).
    pub psi_lo: T,
    /// Upper elevation β + γ; x_min = ρ cos(psi_hi).
    pub psi_hi: T,
    /// cos φ.
    pub cos_phi: T,
}

impl<T: Scalar> Cap<T> {
    /// The length w = x_max − x_min of a chord of this cap (§4). Where both
    /// ends are on the ellipse (β ≥ γ, ψ_lo > 0) it is the product
    /// 2 sin α sin β cos φ of the kept sines; elsewhere (ψ_lo = 0)
    /// 2ρ sin²(ψ_hi/2), the product form 2ρ sin((ψ_hi + ψ_lo)/2)
    /// sin((ψ_hi − ψ_lo)/2) of 2ρ(cos ψ_lo − cos ψ_hi)/2, which keeps full
    /// relative precision when the chord is thin. (The angle form on the ellipse
    /// would take ψ_hi − ψ_lo = 2γ from two angles near β: for a small cap
    /// near the zenith it kept only a few digits.)
    #[inline]
    #[must_use]
    pub(crate) fn chord_width(&self, c: &Chord<T>) -> T {
        if c.psi_lo > T::ZERO {
            return T::TWO * self.trig.sin_a * self.trig.sin_b * c.cos_phi;
        }
        // Here ψ_lo = 0 (it is max(β − γ, 0)): the product form's two
        // half-angle sines are one.
        let h = (c.psi_hi * T::HALF).sin();
        (T::TWO * c.rho * h * h).max(T::ZERO)
    }

    /// The chord of the projected region at y = sin α sin φ (§4).
    ///
    /// ρ = hypot(cos φ, cos α sin φ); the half-angle γ of the cap's arc on the
    /// circle y = const enters only through α − γ, from
    /// tan(α − γ) = 2 sin α cos α sin²(φ/2) / (cos²α + sin²α cos φ) with
    /// 2 sin²(φ/2) = sin²φ / (1 + cos φ): exact differences, no cancellation.
    /// Then β + γ = (α + β) − (α − γ) and β − γ = (α − γ) − (α − β).
    #[inline]
    pub(crate) fn chord(&self, phi: T) -> Chord<T> {
        let (sp, cp) = phi.sin_cos();
        let Trig { sin_a, cos_a, .. } = self.trig;
        let (sum, diff) = self.trig.sum_diff();
        let rho = cp.hypot_fast(cos_a * sp);
        let two_sin2_half = sp * sp / (T::ONE + cp);
        let a_minus_g = (sin_a * cos_a * two_sin2_half).atan2(cos_a * cos_a + sin_a * sin_a * cp);
        Chord {
            rho,
            psi_lo: (a_minus_g - diff).max(T::ZERO),
            psi_hi: sum - a_minus_g,
            cos_phi: cp,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::cos_gap;

    /// cos φ₀ − cos φ in f32 against the product form
    /// 2 sin((φ + φ₀)/2) sin((φ − φ₀)/2) in f64, near the tangency at small
    /// and at large angles: each branch is the accurate one on its side of
    /// π/4, and the other loses most digits there.
    #[test]
    fn cos_gap_keeps_its_digits_on_both_sides_of_a_quarter_turn() {
        for phi0 in [1e-3f64, 0.1, 0.7, 0.9, 1.3, 1.5, 1.569] {
            for rel in [1e-5f64, 1e-4, 1e-3] {
                let phi = phi0 * (1.0 + rel);
                let (p0, p) = (phi0 as f32, phi as f32);
                let (p0d, pd) = (p0 as f64, p as f64);
                let truth = 2.0 * ((pd + p0d) / 2.0).sin() * ((pd - p0d) / 2.0).sin();
                let (s0, c0) = (p0.sin(), p0.cos());
                let (sp, cp) = (p.sin(), p.cos());
                let got = cos_gap(s0, c0, sp, cp) as f64;
                // The inputs' own rounding (an ulp of each sine and cosine)
                // moves the gap by about ε over the gap's scale.
                let tol = 8.0 * f32::EPSILON as f64 * (s0.max(c0) as f64);
                assert!(
                    (got - truth).abs() <= tol,
                    "φ₀ {phi0}, rel {rel}: {got:e} against {truth:e}"
                );
            }
        }
    }
}
