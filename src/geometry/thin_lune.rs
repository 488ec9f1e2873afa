//! Thin lunes (§9, §12): the projected region's partial area without
//! forming a difference of large areas, by the tangent form (a sum of the
//! circle's and the ellipse's gaps to their tangents, well conditioned
//! wherever α is not near π/2), else by the chord length integrated as a
//! Legendre series in φ (y = sin α sin φ) fitted once per cap, or by the
//! 12-point rule. Both maps read a thin lune's partial areas from here: the
//! parallel map as its partial area, the radial map for the part of a
//! sector below the ray's ellipse point.

use super::{cos_gap, cos_gap_quotient, Cap, Ellipse, Tangency, Trig};
use crate::scalar::{is_at_most_f64, is_f32_class, F64_IN_HARDWARE, SQRT_IN_OWN_PASS};
use crate::special::{
    integrate_12, sin_cos_quadrant, tangent_gap_rest, tangent_gap_rest_of_angle, PrimitiveSeries,
};
use crate::Scalar;

/// The partial area of a thin lune as a polynomial in φ (§9): the
/// 12-point rule's node values of the integrand, interpolated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct LuneSeries<T> {
    pub(super) series: PrimitiveSeries<T>,
    /// 2/φ_u: x = φ · 2/φ_u − 1 ∈ [−1, 1].
    pub(super) scale: T,
}

/// How a lune's partial areas are evaluated where the closed difference of
/// §3 is not (§12): the cap's choice, with the data it needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum LuneForm<T> {
    /// The closed difference (not a thin lune), or, for a thin lune whose
    /// series was not kept, the 12-point rule on [0, φ] for each.
    Rule,
    /// The tangent form, with its per-cap constants w₀ = 1 − cos(α + β) and
    /// K = sin α − |sin β| ([`tangent_area`]).
    Tangent { w0: T, k: T },
    /// The Legendre series of the chord length.
    Series(LuneSeries<T>),
}

impl<T: Scalar> Cap<T> {
    /// The half-lune area ∫₀^φ_u w(y(φ)) sin α cos φ dφ by the 12-point
    /// Gauss–Legendre rule, and the Legendre series of the integrand on
    /// [0, φ_u] from the same 12 node values, kept where its error estimate
    /// is below the precision's rounding level (0.01 · tail ≤ 2ε, see
    /// [`PrimitiveSeries`]); otherwise the maps integrate each partial area
    /// with the 12-point rule (§9).
    pub(super) fn fit_lune_series(&self, tangency: &Tangency<T>) -> (T, Option<LuneSeries<T>>) {
        let pu = tangency.phi_u;
        let (s0, c0) = (tangency.sin_phi_u, tangency.cos_phi_u);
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
                |sp, cp, [rho]| self.parallel_density_at_node(s0, c0, sp, cp, rho),
            )
        } else {
            PrimitiveSeries::from_angle_nodes(half, |sp, cp| {
                self.parallel_density_at_node(s0, c0, sp, cp, rho2(sp, cp).sqrt())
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

    /// F of a thin lune by the tangent form of §12 ([`tangent_area`] at the
    /// tip, doubled), with the form's per-cap constants, where its
    /// condition number there, Σ|terms| / A(φ_u), is at most 4 in f32-class
    /// precision and 64 in f64 (the closed form's bounds, §12); `None`
    /// elsewhere (α near π/2), for wider types than f64, whose fits these
    /// are not, and on targets without f64 hardware (microcontrollers, GPUs:
    /// there the series' evaluations, free of divisions, cost less than the
    /// form's three: on the Cortex-M4F the form cost the parallel map more
    /// instructions with `FastF32`, the performance log, session 17). An
    /// f32-class cap evaluates it in f64, from its own (f32) values: F then
    /// carries the rounding of the cap's sines alone, not the sum's.
    pub(super) fn tangent_lune_area(&self, tangency: &Tangency<T>) -> Option<(T, LuneForm<T>)> {
        if !(F64_IN_HARDWARE && is_at_most_f64::<T>()) {
            return None;
        }
        let limit = if is_f32_class::<T>() { 4.0 } else { 64.0 };
        let (pu, sp) = (tangency.phi_u, tangency.sin_phi_u);
        let inputs = self.tangent_inputs();
        let constants = tangent_constants(inputs);
        let (area, terms) = if is_f32_class::<T>() {
            let [w0, k] = tangent_constants(inputs.map(|x| x.to_f64()));
            let wide = [self.trig.sin_a.to_f64(), w0, k];
            let (a, terms) =
                tangent_area(wide, pu.to_f64(), sp.to_f64(), tangent_gap_rest_of_height);
            (T::from_f64(a), T::from_f64(terms))
        } else {
            let [w0, k] = constants;
            tangent_area([self.trig.sin_a, w0, k], pu, sp, tangent_gap_rest_of_height)
        };
        let [w0, k] = constants;
        // A lune's own sines only: a cap from inconsistent ones
        // (`from_sin_cos` keeps pairs within 4 ulps of unit length as they
        // are) can carry a sin(α + β) far above 1, from which the form's
        // terms overflow or its F exceeds π (two fuzzed inputs); those keep
        // the other methods.
        let lune = self.trig.sin_sum <= T::ONE && terms.is_finite();
        (lune && area > T::ZERO && terms <= T::from_f64(limit) * area)
            .then(|| (T::TWO * area, LuneForm::Tangent { w0, k }))
    }

    /// The cap's values the tangent form's constants are made of:
    /// [sin α, |sin β|, sin(α + β), sin(α − β), x_e, a_x], for
    /// [`tangent_constants`] in T or in f64.
    #[inline]
    fn tangent_inputs(&self) -> [T; 6] {
        let Trig {
            sin_a,
            sin_b,
            sin_sum,
            sin_diff,
            ..
        } = self.trig;
        let Ellipse {
            centre_x, semi_x, ..
        } = self.ellipse;
        [sin_a, sin_b.abs(), sin_sum, sin_diff, centre_x, semi_x]
    }

    /// The tangent form's partial area of a thin lune below y = sin α sin φ,
    /// with its first two derivatives in φ (§12), given sin φ and cos φ:
    /// [`tangent_area`], dA/dφ = w sin α cos φ from the chord w
    /// ([`Cap::lune_chord_at`]) and d²A/dφ² = sin α (w′ cos φ − w sin φ), with
    /// w′ = sin α sin φ (sin α cos²α sin²φ / (ρ (ρ + cos φ)) − K),
    /// K = sin α − |sin β|. Zeros for a cap without the form.
    #[inline]
    pub(crate) fn lune_tangent_area(&self, phi: T, sp: T, cp: T) -> (T, T, T) {
        let rho = cp.hypot_fast(self.trig.cos_a * sp);
        self.lune_tangent_parts(phi, sp, cp, rho, tangent_gap_rest_of_height)
    }

    /// [`Cap::lune_tangent_area`] given ρ = hypot(cos φ, cos α sin φ) and
    /// the gap's rest r(y) (`rest`: [`tangent_gap_rest`] or, where y ≤ ½ in
    /// every lane of a batch, its polynomial alone, §18).
    #[inline(always)]
    pub(crate) fn lune_tangent_parts(
        &self,
        phi: T,
        sp: T,
        cp: T,
        rho: T,
        rest: impl Fn(T) -> T,
    ) -> (T, T, T) {
        let &LuneForm::Tangent { w0, k } = self.lune_form() else {
            return (T::ZERO, T::ZERO, T::ZERO);
        };
        let Trig { sin_a, cos_a, .. } = self.trig;
        let (area, _) = tangent_area([sin_a, w0, k], phi, sp, rest);
        let chord = self.lune_chord_at(sp, cp, rho);
        let y = sin_a * sp;
        let dw = y * (sin_a * cos_a * cos_a * sp * sp / (rho * (rho + cp)) - k);
        (area, chord * sin_a * cp, sin_a * (dw * cp - chord * sp))
    }

    /// Area of the upper half of a lune-only region below y = sin α sin φ,
    /// ∫₀^φ w(y(φ')) sin α cos φ' dφ', by 12-point Gauss–Legendre (the thin
    /// lunes of §9: the integrand is the cancellation-free chord length and is
    /// analytic in φ, so no difference of large areas is ever formed).
    #[inline]
    pub(crate) fn lune_area_below(&self, phi: T) -> T {
        self.lune_area_and_density(phi).0
    }

    /// [`Cap::lune_area_below`] given also sin φ, which the tangent form
    /// reads (§12); the series and the rule need φ alone.
    #[inline]
    pub(crate) fn lune_area_below_sc(&self, phi: T, sp: T) -> T {
        match self.lune_form() {
            &LuneForm::Tangent { w0, k } if F64_IN_HARDWARE => {
                tangent_area(
                    [self.trig.sin_a, w0, k],
                    phi,
                    sp,
                    tangent_gap_rest_of_height,
                )
                .0
            }
            _ => self.lune_area_below(phi),
        }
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
        if let &LuneForm::Series(LuneSeries { series, scale }) = self.lune_form() {
            let (prim, val, slope) = series.eval_curved(phi * scale - T::ONE);
            return (
                (prim / scale).max(T::ZERO),
                val.max(T::ZERO),
                Some(slope * scale),
            );
        }
        // (Only where f64 is hardware: elsewhere the form is never chosen,
        // and the guard keeps its code out.)
        if F64_IN_HARDWARE && matches!(self.lune_form(), LuneForm::Tangent { .. }) {
            // φ ∈ [0, φ_u] ⊂ [0, π/2].
            let (sp, cp) = sin_cos_quadrant(phi);
            let (a, d, c) = self.lune_tangent_area(phi, sp, cp);
            return (a, d, Some(c));
        }
        (
            integrate_12(T::ZERO, phi, |p| self.parallel_density(p)),
            self.parallel_density(phi),
            None,
        )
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
            let (s0, c0) = self.sin_cos_phi_u();
            -scb * cos_gap(s0, c0, sp, cp)
        };
        z.max(T::ZERO)
    }

    /// [`Cap::parallel_density_at`] at a node of the set-up's rule, given
    /// (`s0`, `c0`) = (sin φ_u, cos φ_u), with one division in place of two: the boundary height is kept as a
    /// quotient z_ell = n/m ([`Cap::lune_boundary_height`]'s two forms, with
    /// the base form's drop over 1 + cos φ and the tip form's `cos_gap` over
    /// cos φ_u + cos φ), so w = n²/(m² (ρ + x_ell)). At every node
    /// cos φ > 0.0145, so m > 0 and ρ + x_ell ≥ cos φ > 0 (x_ell ≥ 0 on a
    /// lune): no guard is needed. The node loop runs on the divider, so its
    /// divisions set its time (§12).
    #[inline(always)]
    fn parallel_density_at_node(&self, s0: T, c0: T, sp: T, cp: T, rho: T) -> T {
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
        self.lune_chord_at(sp, cp, rho) * self.trig.sin_a * cp
    }

    /// The chord length w = z_ell² / (ρ + x_ell) at y = sin α sin φ, from
    /// sin φ, cos φ and ρ (§12, [`Cap::parallel_density`]).
    #[inline(always)]
    fn lune_chord_at(&self, sp: T, cp: T, rho: T) -> T {
        let Trig { sin_a, sin_b, .. } = self.trig;
        let x_ell = self.ellipse.centre_x - sin_a * sin_b * cp;
        let z_ell = self.lune_boundary_height(sp, cp);
        let sum = rho + x_ell;
        if sum > T::ZERO {
            z_ell * z_ell / sum
        } else {
            T::ZERO
        }
    }
}

/// The tangent form's per-cap constants (§12), in the precision W of the
/// evaluation, from `Cap::tangent_inputs`: w₀ = 1 − cos(α + β) =
/// sin²(α + β)/(1 + cos(α + β)) (cos(α + β) = x_e + a_x on a lune) and
/// K = sin α − |sin β| = P²/(sin α + |sin β|), P² = sin(α + β) sin(α − β).
#[inline]
fn tangent_constants<W: Scalar>([sin_a, sb, sin_sum, sin_diff, x_e, a_x]: [W; 6]) -> [W; 2] {
    let cos_sum = x_e + a_x;
    [
        sin_sum * sin_sum / (W::ONE + cos_sum),
        sin_sum * sin_diff / (sin_a + sb),
    ]
}

/// A(φ) = w₀ y − ½ sin²α K g(sin φ) + ½ (sin³α r(sin φ) − r(y)) (§12, the
/// tangent form), y = sin α sin φ, from `[sin α, w₀, K]` in the
/// precision W of the evaluation ([`tangent_constants`]): g the gap of
/// [`tangent_gap_rest`] and r its rest beyond v³/3 (g(sin φ) = sin³φ/3 +
/// r(sin φ); the cubic terms of the circle's and the ellipse's gaps cancel
/// exactly, so they are never formed), with the sum of the terms' magnitudes
/// (for the condition number).
#[inline]
fn tangent_area<W: Scalar>([sin_a, w0, k]: [W; 3], phi: W, sp: W, rest: impl Fn(W) -> W) -> (W, W) {
    let y = sin_a * sp;
    let rest_s = tangent_gap_rest_of_angle(phi);
    let rest_y = rest(y);
    let sa2 = sin_a * sin_a;
    let gap_s = sp * sp * sp * W::from_f64(1.0 / 3.0) + rest_s;
    let t1 = w0 * y;
    let t2 = W::HALF * sa2 * k * gap_s;
    let t3 = W::HALF * sa2 * sin_a * rest_s;
    let t4 = W::HALF * rest_y;
    (((t1 + t3) - (t2 + t4)).max(W::ZERO), t1 + t2 + t3 + t4)
}

/// r(y) by [`tangent_gap_rest`], with sqrt(1 − y²), which it reads only
/// where y > ½ (the form is kept away from y → 1, where α → π/2).
#[inline(always)]
fn tangent_gap_rest_of_height<W: Scalar>(y: W) -> W {
    tangent_gap_rest(y, ((W::ONE - y) * (W::ONE + y)).sqrt_pos())
}

#[cfg(test)]
mod tests {
    use crate::special::integrate_12;
    use crate::{Cap, LuneMethod};

    /// A lune's partial area below φ as the integral of its chord length,
    /// w(y(φ)) sin α cos φ by composite 12-point Gauss–Legendre on 64
    /// panels of the two-division density (`parallel_density`): the tests'
    /// truth for the forms that never integrate it.
    fn integrated_chord(cap: &Cap<f64>, phi: f64) -> f64 {
        (0..64)
            .map(|i| {
                let (lo, hi) = (phi * i as f64 / 64.0, phi * (i + 1) as f64 / 64.0);
                integrate_12(lo, hi, |p| cap.parallel_density(p))
            })
            .sum::<f64>()
    }

    /// The tangent form's partial areas (§12) against the integral of the
    /// chord length it never forms, w(y(φ)) sin α cos φ by composite
    /// 12-point Gauss–Legendre on 64 panels (the integrand is the
    /// cancellation-free chord of `parallel_density`): in f64 within 4e-14
    /// of F (the form is kept where its condition number is at most 64; it is
    /// 28 at α = 1.4, where the error reads 1.2e-14), in
    /// f32 against the same f64 truth within 1e-6 of F (condition ≤ 4), on
    /// lunes from α = 1e-3 to 1.4 and thinness 0.3 down to 1e-6.
    #[test]
    fn tangent_form_is_the_integrated_chord() {
        let mut checked = [0; 2];
        for a in [1e-3f64, 0.02, 0.3, 0.8, 1.2, 1.4] {
            for ratio in [0.3, 1e-2, 1e-4, 1e-6] {
                let b = -a * (1.0 - ratio);
                let c64 = Cap::<f64>::from_angles(a, b).unwrap();
                if c64.lune_method() != LuneMethod::Tangent {
                    continue;
                }
                let pu = c64.phi_u();
                let truth = |phi: f64| integrated_chord(&c64, phi);
                let f = c64.projected_solid_angle();
                assert!(
                    (truth(pu) * 2.0 - f).abs() <= 4e-14 * f,
                    "F at α={a} β={b}: {} {f}",
                    truth(pu) * 2.0
                );
                let c32 = Cap::<f32>::from_angles(a as f32, b as f32).unwrap();
                for k in 1..=8 {
                    let phi = pu * k as f64 / 8.0;
                    let want = truth(phi);
                    let got = c64.lune_area_below(phi);
                    assert!(
                        (got - want).abs() <= 4e-14 * f,
                        "f64 α={a} β={b} φ={phi}: {got} {want}"
                    );
                    checked[0] += 1;
                    if c32.lune_method() == LuneMethod::Tangent {
                        // The f32 cap's own angles: its truth is the f64 cap
                        // of the same (rounded) angles.
                        let t64 =
                            Cap::<f64>::from_angles(a as f32 as f64, b as f32 as f64).unwrap();
                        let phi32 = (c32.phi_u() as f64 * k as f64 / 8.0) as f32;
                        let want32 = t64.lune_area_below(phi32 as f64);
                        let got32 = c32.lune_area_below(phi32) as f64;
                        let f32_total = t64.projected_solid_angle();
                        assert!(
                            (got32 - want32).abs() <= 1e-6 * f32_total,
                            "f32 α={a} β={b} φ={phi32}: {got32} {want32}"
                        );
                        checked[1] += 1;
                    }
                }
            }
        }
        assert!(checked[0] >= 120 && checked[1] >= 60, "checked {checked:?}");
    }

    /// The Legendre series' partial areas (§9) against the integral of the
    /// chord length, w(y(φ)) sin α cos φ by composite 12-point
    /// Gauss–Legendre on 64 panels of the two-division density
    /// (`parallel_density`, not the node values the series was fitted to),
    /// on the thin lunes whose series is kept (on hosts, where the tangent
    /// form's condition number is too large: α near π/2). The f32 caps
    /// against the f64 cap of their own rounded angles. In f64 within
    /// 4e-14 of F (the series' kept tail, 200ε; it reads 4.9e-16); in f32
    /// within 2.5e-7 of F (it reads 1.8e-7; with the node values' tip form
    /// at every node, 3.6e-7).
    #[test]
    fn lune_series_is_the_integrated_chord() {
        let mut checked = [0; 2];
        let mut worst = [0.0f64; 2];
        for a in [0.9f64, 1.0, 1.2, 1.4, 1.45, 1.48, 1.5, 1.53, 1.55, 1.56] {
            for ratio in [0.3, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6] {
                let b = -a * (1.0 - ratio);
                let c64 = Cap::<f64>::from_angles(a, b).unwrap();
                let c32 = Cap::<f32>::from_angles(a as f32, b as f32).unwrap();
                let t64 = Cap::<f64>::from_angles(a as f32 as f64, b as f32 as f64).unwrap();
                let truth = integrated_chord;
                if matches!(c64.lune_form(), super::LuneForm::Series(_)) {
                    let (pu, f) = (c64.phi_u(), c64.projected_solid_angle());
                    for k in 1..=8 {
                        let phi = pu * k as f64 / 8.0;
                        let e = (c64.lune_area_below(phi) - truth(&c64, phi)).abs() / f;
                        worst[0] = worst[0].max(e);
                        checked[0] += 1;
                    }
                }
                if matches!(c32.lune_form(), super::LuneForm::Series(_)) {
                    let f = t64.projected_solid_angle();
                    for k in 1..=8 {
                        let phi = (c32.phi_u() as f64 * k as f64 / 8.0) as f32;
                        let e =
                            (c32.lune_area_below(phi) as f64 - truth(&t64, phi as f64)).abs() / f;
                        worst[1] = worst[1].max(e);
                        checked[1] += 1;
                    }
                }
            }
        }
        assert!(
            checked[0] >= 100 && checked[1] >= 400,
            "checked {checked:?}"
        );
        assert!(worst[0] <= 4e-14 && worst[1] <= 2.5e-7, "worst {worst:?}");
    }

    /// The series' three outputs agree with one another (§9): the area's
    /// derivative is the density and the curvature the density's
    /// derivative, by central differences of the other output, on thin
    /// lunes where the series is kept (f64, so that the differences resolve
    /// the curvature), at interior angles of [0, φ_u].
    #[test]
    fn lune_series_outputs_are_consistent() {
        // [tangent form, series]
        let mut checked = [0; 2];
        for (a, ratio) in [
            (0.05f64, 1e-3),
            (0.3, 1e-4),
            (1.0, 1e-3),
            (1.5, 1e-2),
            (1.5, 1e-5),
            (1.55, 1e-3),
            (1.56, 1e-4),
            (1.48, 1e-4),
            (1.49, 1e-6),
        ] {
            let cap = Cap::<f64>::from_angles(a, -a * (1.0 - ratio)).unwrap();
            let kind = if cap.lune_method() == LuneMethod::Tangent {
                0
            } else if matches!(cap.lune_form(), super::LuneForm::Series(_)) {
                1
            } else {
                continue;
            };
            let pu = cap.phi_u();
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
                    "density at {phi} (α={a}, kind {kind}): {} against {d0}",
                    (ap - am) / (2.0 * h)
                );
                let curv_scale = (d0 / pu).abs();
                assert!(
                    ((dp - dm) / (2.0 * h) - c0).abs() <= 1e-5 * curv_scale,
                    "curvature at {phi} (α={a}, kind {kind}): {} against {c0}",
                    (dp - dm) / (2.0 * h)
                );
                assert!(a0 >= 0.0);
                checked[kind] += 1;
            }
        }
        assert!(
            checked.iter().all(|&n| n >= 18),
            "points checked (tangent form, series): {checked:?}"
        );
    }
}
