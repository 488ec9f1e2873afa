//! The point at fraction s of the chord at height y = sin α sin φ (§4),
//! given sin φ and cos φ: x from the chord's ends, z from the boundary disk
//! or from z² = (ρ − x)(ρ + x), each factor free of cancellation.

use super::*;

impl<T: Scalar> ParallelMap<T> {
    /// The chord's start x_min = ρ cos(β + γ) = x_e − sin α sin β cos φ
    /// (§4, the ellipse end): a product of the kept sines and cosines, so
    /// that x keeps its relative precision where it is small (caps near the
    /// zenith). The inverse's s where x is not near ρ.
    #[inline]
    pub(super) fn chord_start(&self, c: &Chord<T>) -> T {
        let (sa, ca) = self.cap.sin_cos_alpha();
        let (sb, cb) = self.cap.sin_cos_beta();
        ca * cb - sa * sb * c.cos_phi
    }

    /// cos φ_u − cos φ, formed from whichever of the two pairs carries the
    /// angles' difference: cos φ_u − cos φ itself where φ_u > π/4 (both
    /// angles near π/2 differ in their cosines), else
    /// (sin φ − sin φ_u)(sin φ + sin φ_u)/(cos φ_u + cos φ) (near 0, in their
    /// sines). Only the difference of the root's and the kept value is formed.
    #[inline]
    pub(super) fn cos_gap(&self, sp: T, cp: T) -> T {
        let (spu, cpu) = self.cap.sin_cos_phi_u();
        cos_gap(spu, cpu, sp, cp)
    }

    /// A point of a chord whose both ends are on the ellipse (a full cap, or
    /// an ellipse + lune above the tangency, φ ≥ φ_u) at height
    /// y = sin α sin φ (given by sin φ and cos φ) and fraction s of the
    /// chord, through the boundary disk (the plane of the cap's boundary
    /// circle, §3): with disk coordinates ξ = (1 − 2s) cos φ, η = sin φ,
    /// x = x_e − sin α sin β ξ and
    /// z² = z_d² + sin²α (1 − ξ² − η²) = z_d² + 4 sin²α s (1 − s) cos²φ, where
    /// the disk point's height z_d = cos α sin β + sin α cos β ξ is formed
    /// from non-negative terms: for a full cap sin(β − α) + sin α cos β (1 + ξ)
    /// with 1 + ξ = 2 sin²(φ/2) + 2 (1 − s) cos φ; above the tangency of an
    /// ellipse + lune (cos α sin β = sin α cos β cos φ_u)
    /// sin α cos β [(cos φ_u − cos φ) + 2 (1 − s) cos φ]. No chord angles.
    pub(super) fn ellipse_chord_point(&self, sp: T, cp: T, s: T, sign: T) -> Vec3<T> {
        let (x, y, z2) = self.ellipse_chord_point_parts(sp, cp, s, sign);
        Vec3::new(x, y, z2.sqrt_pos())
    }

    /// [`Self::ellipse_chord_point`] but for its last square root: x, y and
    /// z² (a batch takes the square roots in a pass of their own, §18).
    #[inline(always)]
    pub(super) fn ellipse_chord_point_parts(&self, sp: T, cp: T, s: T, sign: T) -> (T, T, T) {
        let (sa, _) = self.cap.sin_cos_alpha();
        let (sb, cb) = self.cap.sin_cos_beta();
        let xi = (T::ONE - T::TWO * s) * cp;
        let two_rest = T::TWO * (T::ONE - s) * cp;
        let zd = if matches!(self.plan, Plan::Full) {
            let one_plus_xi = sp * sp / (T::ONE + cp) + two_rest;
            (-self.cap.sin_diff()).max(T::ZERO) + sa * cb * one_plus_xi
        } else {
            sa * cb * (self.cos_gap(sp, cp).max(T::ZERO) + two_rest)
        };
        let z2 = zd * zd + T::from_f64(4.0) * sa * sa * s * (T::ONE - s) * cp * cp;
        let e = self.cap.ellipse();
        (e.centre_x - sa * sb * xi, (sa * sp).copysign(sign), z2)
    }

    /// A point of a chord from the ellipse to the unit circle (an ellipse +
    /// lune below the tangency, or a lune) at height y = sin α sin φ and
    /// fraction s: x = x_ell + s (ρ − x_ell), x_ell = x_e − sin α sin β cos φ,
    /// ρ = hypot(cos φ, cos α sin φ), z² = (ρ − x)(ρ + x) with
    /// ρ − x = (1 − s)(ρ − x_ell) and ρ + x = (ρ + x_ell) + s (ρ − x_ell).
    /// The ellipse end is on the cap's boundary, so
    /// (ρ − x_ell)(ρ + x_ell) = z_ell², its height, z_ell = cos α sin β +
    /// sin α cos β cos φ: a sum for β ≥ 0, and for a lune
    /// [`Cap::lune_boundary_height`]. Of ρ ± x_ell the sum of like-signed
    /// terms is formed directly and the other as z_ell² over it: z keeps its
    /// relative precision near the horizon (§4, §9), with one square root
    /// and no chord angles.
    pub(super) fn partial_point(&self, sp: T, cp: T, s: T, sign: T) -> Vec3<T> {
        self.partial_point_inline(sp, cp, s, sign)
    }

    /// [`Self::partial_point`], inlined where it is called (a batch's
    /// loop over its points).
    #[inline(always)]
    pub(super) fn partial_point_inline(&self, sp: T, cp: T, s: T, sign: T) -> Vec3<T> {
        let (_, ca) = self.cap.sin_cos_alpha();
        let rho = cp.hypot_fast(ca * sp);
        let (x, y, z2) = self.partial_point_parts(sp, cp, s, sign, rho);
        Vec3::new(x, y, z2.sqrt_pos())
    }

    /// [`Self::partial_point`] given ρ, but for its last square root: x, y
    /// and z² (§4). Split off so that the firmware build inlines the
    /// chord's point as it did before the lune batch's lanes (the
    /// performance log has the ticks).
    #[inline(always)]
    fn partial_point_parts(&self, sp: T, cp: T, s: T, sign: T, rho: T) -> (T, T, T) {
        let (sa, ca) = self.cap.sin_cos_alpha();
        let (sb, cb) = self.cap.sin_cos_beta();
        let x_ell = self.cap.ellipse().centre_x - sa * sb * cp;
        let z_ell = if sb >= T::ZERO {
            ca * sb + sa * cb * cp
        } else {
            self.cap.lune_boundary_height(sp, cp)
        };
        let z2 = z_ell * z_ell;
        let (gap, sum) = if x_ell >= T::ZERO {
            let sum = rho + x_ell;
            (if sum > T::ZERO { z2 / sum } else { T::ZERO }, sum)
        } else {
            let gap = rho - x_ell;
            (gap, if gap > T::ZERO { z2 / gap } else { T::ZERO })
        };
        let x = x_ell + s * gap;
        let rho_minus_x = (T::ONE - s) * gap;
        let rho_plus_x = sum + s * gap;
        (
            x.min(rho),
            (sa * sp).copysign(sign),
            rho_minus_x * rho_plus_x,
        )
    }
}
