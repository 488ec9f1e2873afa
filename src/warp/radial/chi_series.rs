//! A thin f32 lune's sector as a Legendre series in the ellipse-polar
//! angle χ (§12): fitted once per cap, it makes an evaluation a
//! polynomial.

use super::*;
use crate::scalar::SQRT_IN_OWN_PASS;

/// A thin lune's sector A_r as a function of χ (§5, §9): the
/// degree-11 Legendre series of dA_r/dχ on [0, φ_u] and its primitive, the
/// map x = χ · scale − 1 onto [−1, 1], and the first guess's model
/// ([`lune_end_model`]) from the series' end data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct ChiSeries<T> {
    pub(super) series: PrimitiveSeries<T>,
    pub(super) scale: T,
    pub(super) model: [T; 5],
}

impl<T: Scalar> ChiSeries<T> {
    /// The lune sector up to χ, its density and the density's slope from
    /// the series in x = χ · scale − 1 (the evaluation `solve_chi` searches
    /// on; the chain rule gives the factors of scale).
    #[inline]
    pub(super) fn area_density_curvature(&self, chi: T) -> (T, T, Option<T>) {
        let (prim, val, slope) = self.series.eval_curved(chi * self.scale - T::ONE);
        (
            (prim / self.scale).max(T::ZERO),
            val.max(T::ZERO),
            Some(slope * self.scale),
        )
    }
}

impl<T: Scalar> RadialMap<T> {
    /// Lune only: dA_r/dχ at the ray whose ellipse point has the polar angle
    /// χ (given by sin χ and cos χ), with tan θ = tan χ / |sin β|: the ray is
    /// (cos θ, sin θ) = (|sin β| cos χ, sin χ)/n, n = hypot(|sin β| cos χ,
    /// sin χ), dθ/dχ = |sin β|/n², and dA_r/dθ = ½ g (r_C + r_E) with the
    /// cancellation-free gap g = z_E²/(r_C + r_E + 2 x_e cos θ) of
    /// `lune_gap` (§5, §9). At a given χ the ellipse end is known without
    /// `ellipse_ray`: r_E = sin α · n (the point sin α (|sin β| cos χ,
    /// sin χ) from the centre) and z_E its height from sin χ, cos χ; the
    /// ray and r_C as in `ray_scaled`.
    ///
    /// For the fit's nodes only (no branch on the data, so that the node
    /// loop is vector arithmetic): there cos χ > 0.0145 and
    /// |sin β| ≥ 0.62 sin α, so n > 0.009 sin α, and `fit_chi_series`
    /// requires sin α ≥ 10⁻¹²: no square below underflows.
    #[inline(always)]
    pub(super) fn chi_density(&self, sc: T, cc: T) -> T {
        let sb = self.cap.sin_cos_beta().0.abs();
        let (ray, n) = self.ray_scaled_in_range(sc, sb * cc);
        self.chi_density_on_ray(sc, cc, ray, n)
    }

    /// [`RadialMap::chi_density`] given the square roots
    /// [`RadialMap::ray_scaled_in_range`] takes (`roots`: those of
    /// [`RadialMap::ray_scaled_radicands`] at (sin χ, |sin β| cos χ)), for
    /// a node loop that takes them in a pass of their own.
    #[inline(always)]
    fn chi_density_from_roots(&self, sc: T, cc: T, [n, big_r]: [T; 2]) -> T {
        let sb = self.cap.sin_cos_beta().0.abs();
        let (ray, n) = self.ray_scaled_from_roots(sc, sb * cc, n, big_r);
        self.chi_density_on_ray(sc, cc, ray, n)
    }

    /// [`RadialMap::chi_density`] from the node's ray and n.
    #[inline(always)]
    fn chi_density_on_ray(&self, sc: T, cc: T, ray: Ray<T>, n: T) -> T {
        let sa = self.cap.sin_cos_alpha().0;
        let sb = self.cap.sin_cos_beta().0.abs();
        let xe = self.cap.ellipse().centre_x;
        let sum = ray.r_c + sa * n;
        let z_e = self.cap.lune_boundary_height(sc, cc);
        let gap = z_e * z_e / (sum + T::TWO * xe * ray.cos);
        T::HALF * gap * sum * (sb / (n * n))
    }

    /// The ray through the ellipse point of polar angle χ (given by sin χ
    /// and cos χ): (cos θ, sin θ) = (|sin β| cos χ, sin χ)/n with
    /// n = hypot(|sin β| cos χ, sin χ), and n; `None` where n = 0 (§5).
    #[inline]
    pub(super) fn ray_at_chi(&self, sc: T, cc: T) -> Option<(Ray<T>, T)> {
        let sb = self.cap.sin_cos_beta().0.abs();
        self.ray_scaled(sc, sb * cc)
    }

    /// A thin lune's sector as a Legendre series in χ ∈ [0, φ_u] (§5,
    /// §9, §12) from dA_r/dχ (`chi_density`) at the 12-point rule's nodes,
    /// kept where its error estimate is below the precision's rounding level
    /// (tail ≤ 200ε, as for the parallel map's series in [`Cap`]).
    ///
    /// In χ a thin lune's sector is smooth on the whole lune: the ray angle
    /// θ crowds towards π/2 where |sin β| ≪ sin α (tan θ = tan χ/|sin β|),
    /// but there dθ/dχ = |sin β|/n² has poles at tan χ = ±i |sin β| near
    /// the interval, and the series is not kept. Tried only where it can be
    /// kept: f32-class precision (an f64 tail cannot reach 200ε: the
    /// integrand's poles near the interval bound it near 10⁻¹¹) and
    /// |sin β| ≥ 0.62 sin α, the edge below which the f32 tail test fails
    /// (the performance log has the survey behind it).
    ///
    /// With it, the first guess's model ([`lune_end_model`]): the lune's
    /// area is odd in χ and closes like (φ_u − χ)³; in x = χ · scale − 1
    /// (φ_u = 2/scale), with f the series' integrand and
    /// W = ∫₋₁¹ f dx = A_max · scale, normalised: k = A'(0) φ_u / A_max =
    /// 2 f(−1)/W, g₃ = A‴(0) φ_u³ / A_max = 8 f″(−1)/W and the closure
    /// C = f″(1)/6 · 8/W (from A_max − A ≈ (A‴(φ_u)/6)(φ_u − χ)³ =
    /// (f″(1) scale²/6)(φ_u − χ)³).
    pub(super) fn fit_chi_series(&self) -> Option<ChiSeries<T>> {
        let pu = self.cap.phi_u();
        let sa = self.cap.sin_cos_alpha().0;
        let sb = self.cap.sin_cos_beta().0.abs();
        if !(is_f32_class::<T>()
            && pu > T::ZERO
            && sb >= T::from_f64(0.62) * sa
            && sa >= T::from_f64(1e-12))
        {
            return None;
        }
        let half = pu * T::HALF;
        let series = if SQRT_IN_OWN_PASS {
            PrimitiveSeries::from_angle_nodes_rooted(
                half,
                |sc, cc| self.ray_scaled_radicands(sc, sb * cc),
                |sc, cc, roots| self.chi_density_from_roots(sc, cc, roots),
            )
        } else {
            PrimitiveSeries::from_angle_nodes(half, |sc, cc| self.chi_density(sc, cc))
        };
        if !(series.tail() <= T::from_f64(200.0) * T::EPSILON) {
            return None;
        }
        let (_, d0) = series.eval(-T::ONE);
        let (c_lo, c_hi) = series.end_curvatures();
        let whole = series.integral();
        let model = if whole > T::ZERO {
            let inv = T::ONE / whole;
            lune_end_model(
                T::TWO * d0 * inv,
                T::from_f64(8.0) * c_lo * inv,
                T::from_f64(4.0 / 3.0) * c_hi * inv,
            )
        } else {
            lune_end_model(T::ZERO, T::ZERO, T::ONE)
        };
        Some(ChiSeries {
            series,
            scale: T::TWO / pu,
            model,
        })
    }

    /// Lune with a series in χ (`fit_chi_series`): the ray whose lune sector
    /// is `target`, by the safeguarded search of §6 on the series (no ray
    /// and no transcendental function per evaluation), from the first guess
    /// of [`lune_end_guess`]; then one sin/cos for the root's ray.
    pub(super) fn solve_chi(&self, target: T, cs: &ChiSeries<T>) -> (Ray<T>, u32, bool) {
        let pu = self.cap.phi_u();
        let total = self.cap.projected_solid_angle() * T::HALF;
        let frac = if total > T::ZERO {
            (target / total).clamp01()
        } else {
            T::ZERO
        };
        // The lune's end (t = 0 or 1, target = total): χ = φ_u, the tip,
        // where the area's slope vanishes and a search would only bisect
        // towards it (§6).
        if !(total - target > T::ZERO) {
            let (sp, cp) = self.cap.sin_cos_phi_u();
            let ray = self
                .ray_at_chi(sp, cp)
                .map_or_else(|| self.ray_sc(T::ZERO, T::ONE), |(ray, _)| ray);
            return (ray, 0, true);
        }
        let guess = pu * lune_end_guess(frac, cs.model);
        let root = solve_monotone_to_floor(
            self.options,
            |chi| cs.area_density_curvature(chi),
            target,
            T::ZERO,
            pu,
            guess,
            self.options.floor(total),
        );
        // χ ∈ [0, φ_u] ⊂ [0, π/2]: one polynomial pair (§17).
        let (sc, cc) = sin_cos_quadrant(root.x);
        let ray = self
            .ray_at_chi(sc, cc)
            .map_or_else(|| self.ray_sc(T::ZERO, T::ONE), |(ray, _)| ray);
        (ray, root.iterations, root.converged)
    }
}
#[cfg(test)]
mod tests {
    use crate::{Cap, RadialMap, Sampler, Vec3};

    /// The series' three outputs agree with one another (§9): the area's
    /// slope is the density and the curvature the density's slope, by
    /// central differences of the other output (f32 lunes where the series
    /// is kept; the differences in f64 from the f32 outputs, with a step
    /// that resolves them), at interior angles of [0, φ_u].
    #[test]
    fn chi_series_outputs_are_consistent() {
        let mut checked = 0;
        for (a, b) in [(0.3f32, -0.25f32), (0.05, -0.045), (1.0, -0.8)] {
            let map = RadialMap::new(Cap::<f32>::from_angles(a, b).unwrap());
            let super::Plan::Lune(super::LunePlan {
                chart: super::LuneChart::Chi(cs),
                ..
            }) = map.plan
            else {
                continue;
            };
            let pu = map.cap().phi_u();
            for k in 2..9 {
                let chi = pu * k as f32 / 10.0;
                let h = pu * 0.01;
                let (_, d0, c0) = cs.area_density_curvature(chi);
                let (am, dm, _) = cs.area_density_curvature(chi - h);
                let (ap, dp, _) = cs.area_density_curvature(chi + h);
                let c0 = c0.unwrap() as f64;
                let fd_slope = (ap as f64 - am as f64) / (2.0 * h as f64);
                let fd_curv = (dp as f64 - dm as f64) / (2.0 * h as f64);
                assert!(
                    (fd_slope / d0 as f64 - 1.0).abs() < 1e-3,
                    "density at {chi}"
                );
                assert!(
                    (fd_curv - c0).abs() < 2e-2 * (d0 as f64 / pu as f64),
                    "curvature at {chi}: {fd_curv} against {c0}"
                );
                checked += 1;
            }
        }
        assert!(checked >= 14, "only {checked} points had a series");
    }

    /// The node density with its square roots taken inside
    /// (`chi_density`, the one-pass loop of targets without a vector unit)
    /// is the one given them (`chi_density_from_roots`, the host's): bit for
    /// bit, at interior angles of three lunes, f32 and f64.
    #[test]
    fn chi_density_is_one_with_its_roots_given() {
        fn check<T: crate::Scalar>(a: f64, b: f64) {
            let map =
                RadialMap::new(Cap::<T>::from_angles(T::from_f64(a), T::from_f64(b)).unwrap());
            let sb = map.cap().sin_cos_beta().0.abs();
            let pu = map.cap().phi_u();
            for k in 1..12 {
                let chi = pu * T::from_f64(k as f64 / 12.0);
                let (sc, cc) = chi.sin_cos();
                let [n2, r2] = map.ray_scaled_radicands(sc, sb * cc);
                let one = map.chi_density(sc, cc);
                let given = map.chi_density_from_roots(sc, cc, [n2.sqrt(), r2.sqrt()]);
                assert_eq!(
                    one.to_f64().to_bits(),
                    given.to_f64().to_bits(),
                    "α={a} β={b} χ={chi}"
                );
                assert!(one > T::ZERO);
            }
        }
        for (a, b) in [(0.3, -0.25), (0.05, -0.045), (1.0, -0.8)] {
            check::<f32>(a, b);
            check::<f64>(a, b);
        }
    }

    /// Lunes whose χ series fails the tail test (f32, α near 1.1–1.3,
    /// |sin β| just above 0.62 sin α, tails of 1 000–1 800 ε; 1 787 of the
    /// 89 401 lunes of a scan with |sin β| ≥ 0.62 sin α): their f32 samples
    /// hold the CDF to 2e-6 (measured 2.9e-7; truth: the f64 map's inverse
    /// at the f32 direction, the lab's measure), away from t = 0 and 1.
    #[test]
    fn lunes_whose_series_is_rejected_stay_accurate() {
        let mut worst = 0.0f64;
        for (a, b) in [
            (1.2978653657457573f64, -0.641346032639048f64),
            (1.237390652219312, -0.634859183679195),
            (1.12476347837751, -0.5963615418076659),
        ] {
            let m32 = RadialMap::new(Cap::<f32>::from_angles(a as f32, b as f32).unwrap());
            let m64 =
                RadialMap::new(Cap::<f64>::from_angles(a as f32 as f64, b as f32 as f64).unwrap());
            for i in 0..16 {
                // Not t = 0 or 1: there every s is the tip, and s cannot be
                // read back.
                for j in 1..16 {
                    let u = [(i as f32 + 0.5) / 16.0, j as f32 / 16.0];
                    let d = m32.sample(u).unwrap().direction;
                    let [s, t] = m64
                        .invert(Vec3::new(d.x as f64, d.y as f64, d.z as f64))
                        .unwrap();
                    worst = worst
                        .max((s - u[0] as f64).abs())
                        .max((t - u[1] as f64).abs());
                }
            }
        }
        assert!(worst <= 2e-6, "worst CDF error {worst:e}");
    }
}
