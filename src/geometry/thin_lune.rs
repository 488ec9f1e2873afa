//! Thin lunes (§9, §12): the projected region's chord length, integrated
//! without forming a difference of large areas, as a Legendre series in φ
//! (y = sin α sin φ) fitted once per cap, or by the 12-point rule. Both
//! maps read a thin lune's partial areas from here: the parallel map as its
//! partial area, the radial map for the part of a sector below the ray's
//! ellipse point.

use super::{cos_gap, cos_gap_quotient, Cap, Trig};
use crate::scalar::SQRT_IN_OWN_PASS;
use crate::special::{integrate_12, PrimitiveSeries};
use crate::Scalar;

/// The partial area of a thin lune as a polynomial in φ (§9): the
/// 12-point rule's node values of the integrand, interpolated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct LuneSeries<T> {
    pub(super) series: PrimitiveSeries<T>,
    /// 2/φ_u: x = φ · 2/φ_u − 1 ∈ [−1, 1].
    pub(super) scale: T,
}

impl<T: Scalar> Cap<T> {
    /// The half-lune area ∫₀^φ_u w(y(φ)) sin α cos φ dφ by the 12-point
    /// Gauss–Legendre rule, and the Legendre series of the integrand on
    /// [0, φ_u] from the same 12 node values, kept where its error estimate
    /// is below the precision's rounding level (0.01 · tail ≤ 2ε, see
    /// [`PrimitiveSeries`]); otherwise the maps integrate each partial area
    /// with the 12-point rule (§9).
    pub(super) fn fit_lune_series(&self) -> (T, Option<LuneSeries<T>>) {
        let pu = self.phi_u;
        if !(pu > T::ZERO) {
            return (T::ZERO, None);
        }
        let half = pu * T::HALF;
        let ca = self.trig.cos_a;
        // cos φ > 0.0145 at every node: ρ² cannot underflow.
        let rho2 = |sp: T, cp: T| cp * cp + ca * sp * (ca * sp);
        let series = if SQRT_IN_OWN_PASS {
            PrimitiveSeries::from_angle_nodes_rooted(
                half,
                |sp, cp| [rho2(sp, cp)],
                |sp, cp, [rho]| self.parallel_density_at_node(sp, cp, rho),
            )
        } else {
            PrimitiveSeries::from_angle_nodes(half, |sp, cp| {
                self.parallel_density_at_node(sp, cp, rho2(sp, cp).sqrt())
            })
        };
        // ∫₋₁¹ = 2a₀ = Σ wᵢ fᵢ, the rule itself.
        let half_area = series.integral() * half;
        let kept = if series.tail() <= T::from_f64(200.0) * T::EPSILON {
            Some(LuneSeries {
                series,
                scale: T::TWO / pu,
            })
        } else {
            None
        };
        (half_area, kept)
    }

    /// Area of the upper half of a lune-only region below y = sin α sin φ,
    /// ∫₀^φ w(y(φ')) sin α cos φ' dφ', by 12-point Gauss–Legendre (the thin
    /// lunes of §9: the integrand is the cancellation-free chord length and is
    /// analytic in φ, so no difference of large areas is ever formed).
    #[inline]
    pub(crate) fn lune_area_below(&self, phi: T) -> T {
        self.lune_area_and_density(phi).0
    }

    /// The thin lune's partial area below y = sin α sin φ and its
    /// derivative: from the Legendre series where it was kept, else by the
    /// 12-point rule and the chord length (§9).
    #[inline]
    pub(crate) fn lune_area_and_density(&self, phi: T) -> (T, T) {
        let (a, d, _) = self.lune_area_density_curvature(phi);
        (a, d)
    }

    /// [`Cap::lune_area_and_density`] with d²A/dφ² where the series gives
    /// it (for Halley's step, §6).
    #[inline]
    pub(crate) fn lune_area_density_curvature(&self, phi: T) -> (T, T, Option<T>) {
        match self.lune_series {
            Some(LuneSeries { series, scale }) => {
                let (prim, val, slope) = series.eval_curved(phi * scale - T::ONE);
                (
                    (prim / scale).max(T::ZERO),
                    val.max(T::ZERO),
                    Some(slope * scale),
                )
            }
            None => (
                integrate_12(T::ZERO, phi, |p| self.parallel_density(p)),
                self.parallel_density(phi),
                None,
            ),
        }
    }

    /// Lune only: the height z_ell = sin α cos β cos φ − cos α |sin β| of the
    /// cap's boundary point at y = sin α sin φ (the chord's ellipse end; the
    /// boundary circle of §3, the chord of §4, the thin lunes of §9),
    /// without cancellation: near φ = 0 as sin(α + β) − sin α cos β (1 − cos φ)
    /// with 1 − cos φ = sin²φ/(1 + cos φ) (the kept sin(α + β) carries the
    /// lune's thickness; the difference loses at most one bit), and nearer the
    /// tip as sin α cos β (cos φ − cos φ_u) by [`cos_gap`].
    #[inline]
    pub(crate) fn lune_boundary_height(&self, sp: T, cp: T) -> T {
        let scb = self.trig.sin_a * self.trig.cos_b;
        let drop = scb * sp * sp / (T::ONE + cp);
        let sin_sum = self.trig.sin_sum;
        let z = if drop * T::TWO <= sin_sum {
            sin_sum - drop
        } else {
            -scb * cos_gap(self.sin_phi_u, self.cos_phi_u, sp, cp)
        };
        z.max(T::ZERO)
    }

    /// [`Cap::parallel_density_at`] at a node of the set-up's rule with
    /// one division in place of two: the boundary height is kept as a
    /// quotient z_ell = n/m ([`Cap::lune_boundary_height`]'s two forms, with
    /// the base form's drop over 1 + cos φ and the tip form's `cos_gap` over
    /// cos φ_u + cos φ), so w = n²/(m² (ρ + x_ell)). At every node
    /// cos φ > 0.0145, so m > 0 and ρ + x_ell ≥ cos φ > 0 (x_ell ≥ 0 on a
    /// lune): no guard is needed. The node loop runs on the divider, so its
    /// divisions set its time (§12).
    #[inline(always)]
    fn parallel_density_at_node(&self, sp: T, cp: T, rho: T) -> T {
        let Trig {
            sin_a,
            sin_b,
            cos_b,
            sin_sum,
            ..
        } = self.trig;
        let scb = sin_a * cos_b;
        let x_ell = self.ellipse.centre_x - sin_a * sin_b * cp;
        let one_plus_cp = T::ONE + cp;
        let drop_num = scb * sp * sp;
        let (s0, c0) = (self.sin_phi_u, self.cos_phi_u);
        let (n, m) = if drop_num * T::TWO <= sin_sum * one_plus_cp {
            (sin_sum * one_plus_cp - drop_num, one_plus_cp)
        } else {
            let (gap, den) = cos_gap_quotient(s0, c0, sp, cp);
            (-scb * gap, den)
        };
        let n = n.max(T::ZERO);
        n * n / (m * m * (rho + x_ell)) * sin_a * cp
    }

    /// dA/dφ of a lune's partial area in the parallel map:
    /// w(y(φ)) · sin α cos φ (§4), with the chord w = ρ − x_ell =
    /// z_ell² / (ρ + x_ell), x_ell = x_e + sin α |sin β| cos φ > 0 and z_ell
    /// the height of the chord's ellipse end ([`Cap::lune_boundary_height`]):
    /// no cancellation for thin lunes (§9), one sin/cos.
    #[inline]
    pub(crate) fn parallel_density(&self, phi: T) -> T {
        let (sp, cp) = phi.sin_cos();
        let rho = cp.hypot_fast(self.trig.cos_a * sp);
        self.parallel_density_at(sp, cp, rho)
    }

    /// [`Cap::parallel_density`] from sin φ, cos φ and
    /// ρ = hypot(cos φ, cos α sin φ), without a branch on the data where
    /// ρ is given: the form of the set-up's node loop.
    #[inline(always)]
    fn parallel_density_at(&self, sp: T, cp: T, rho: T) -> T {
        let Trig { sin_a, sin_b, .. } = self.trig;
        let x_ell = self.ellipse.centre_x - sin_a * sin_b * cp;
        let z_ell = self.lune_boundary_height(sp, cp);
        let sum = rho + x_ell;
        let w = if sum > T::ZERO {
            z_ell * z_ell / sum
        } else {
            T::ZERO
        };
        w * sin_a * cp
    }
}

#[cfg(test)]
mod tests {
    use crate::Cap;

    /// The series' three outputs agree with one another (§9): the area's
    /// derivative is the density and the curvature the density's
    /// derivative, by central differences of the other output, on thin
    /// lunes where the series is kept (f64, so that the differences resolve
    /// the curvature), at interior angles of [0, φ_u].
    #[test]
    fn lune_series_outputs_are_consistent() {
        let mut checked = 0;
        for (a, ratio) in [(0.05f64, 1e-3), (0.3, 1e-4), (1.0, 1e-3), (1.5, 1e-2)] {
            let cap = Cap::<f64>::from_angles(a, -a * (1.0 - ratio)).unwrap();
            if cap.lune_series.is_none() {
                continue;
            }
            let pu = cap.phi_u;
            for k in 1..10 {
                let phi = pu * k as f64 / 10.0;
                let h = pu * 1e-4;
                let (a0, d0, c0) = cap.lune_area_density_curvature(phi);
                let (am, dm, _) = cap.lune_area_density_curvature(phi - h);
                let (ap, dp, _) = cap.lune_area_density_curvature(phi + h);
                let c0 = c0.unwrap();
                let scale = d0.abs().max(1e-300);
                assert!(
                    ((ap - am) / (2.0 * h) - d0).abs() <= 1e-6 * scale,
                    "density at {phi}"
                );
                let curv_scale = (d0 / pu).abs();
                assert!(
                    ((dp - dm) / (2.0 * h) - c0).abs() <= 1e-5 * curv_scale,
                    "curvature at {phi}: {} against {c0}",
                    (dp - dm) / (2.0 * h)
                );
                assert!(a0 >= 0.0);
                checked += 1;
            }
        }
        assert!(checked >= 18, "only {checked} points had a series");
    }
}
