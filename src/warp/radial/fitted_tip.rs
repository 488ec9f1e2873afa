//! A lune's sector inverted by a polynomial fitted at set-up, for many
//! samples of one cap (§13): the tip chart's x = Θ_l − Θ over the whole
//! lune as a function of q = (rest/A_max)^(1/3), interpolated with its
//! slopes through twelve evaluations of the sector. A sample makes no
//! evaluation.

use super::*;
use crate::scalar::F64_IN_HARDWARE;
use crate::special::CHEBYSHEV_POINTS_12;

/// Evaluations of the sector at set-up: the fit's nodes.
const NODES: usize = 12;

/// The fit's coefficients: a value and a slope at each node (degree 23).
const TERMS: usize = 2 * NODES;

/// The nodes of the first of the two halves a sample evaluates apart.
const HALF: usize = 6;

/// The order of the Chebyshev points in the Newton form: Leja's (each
/// point the farthest, by the product of distances, from those before),
/// so that the form's terms stay small over all of [0, 1]. In increasing
/// order they grow to 10³ times the sum near q = 1 for a cap near α = π/2,
/// where the f32 coefficients then cost 2e-4 in t.
const LEJA_ORDER: [usize; NODES] = [11, 0, 6, 3, 8, 4, 9, 1, 7, 10, 2, 5];

/// A lune beyond θ = π/4 set up for many samples (§13): the tip chart over
/// the whole lune and the Hermite interpolant of x(q) in Newton form.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct FittedTip<T> {
    pub(super) frame: TipFrame<T>,
    /// Θ_l: x runs from the tip (0) to the ray θ = 0.
    pub(super) width: T,
    /// The nodes q₀ < … < q₁₁, each a double node of the Newton form.
    nodes: [T; NODES],
    /// The Newton form's coefficients: the confluent divided differences
    /// of x on the nodes z₂ᵢ = z₂ᵢ₊₁ = qᵢ.
    coef: [T; TERMS],
}

impl<T: Scalar> RadialMap<T> {
    /// The fitted inverse of a lune's sector (§13), from the same cap's
    /// geometry in f64 ([`Cap::widened`]): near the tip the area beyond a
    /// ray is a small difference of the sector's total and its value, which
    /// f32 cannot resolve (it moves the nodes there by up to half their
    /// value). `None`, and the caller keeps the searched plan, where f64 is
    /// not hardware, where the tip's frame is undefined, or where two nodes
    /// coincide or a coefficient is not finite.
    pub(super) fn fit_tip(&self) -> Option<FittedTip<T>> {
        if !F64_IN_HARDWARE {
            return None;
        }
        let frame = self.tip_frame()?;
        let width = frame.tip_angle();
        // The ray geometry of the widened cap with no plan: enough for the
        // sector's evaluations, without the set-up's arctangents and models.
        let wide = RadialMap::<f64>::with_plan(self.cap.widened()?, Plan::Hidden);
        let (nodes, coef) = wide.hermite_inverse()?;
        Some(FittedTip {
            frame,
            width,
            nodes: nodes.map(T::from_f64),
            coef: coef.map(T::from_f64),
        })
    }
}

/// Horner's rule on (part of) a Newton form with double nodes, from its
/// top term down, in f64: each (cₖ, cₖ₊₁) pair with its node.
#[inline(always)]
fn newton_horner<'a, T: Scalar + 'a>(
    pairs: impl DoubleEndedIterator<Item = (&'a [T], &'a T)>,
    q: f64,
) -> f64 {
    pairs.rev().fold(0.0, |x, (pair, z)| {
        let d = q - z.to_f64();
        match pair {
            [lo, hi] => lo.to_f64() + d * (hi.to_f64() + d * x),
            _ => x,
        }
    })
}

/// The cube root of f ∈ [0, 1] to f64's rounding where f is in f32's
/// normal range: f32's root, then two Newton steps in f64 (less than half
/// the cost of f64's own `cbrt`; the nodes need every digit, since the
/// interpolant amplifies their errors about 10⁵ times). Below that range
/// (never a node's f) the start, and so the root, has fewer digits; an f
/// below f32's range reads as 0.
fn cube_root(f: f64) -> f64 {
    let mut y = f64::from((f as f32).cbrt());
    if !(y > 0.0) {
        return 0.0;
    }
    for _ in 0..2 {
        y -= (y * y * y - f) / (3.0 * y * y);
    }
    y
}

impl RadialMap<f64> {
    /// The Hermite interpolant of x(q) in Newton form (§13): twelve
    /// evaluations at the Chebyshev points of x ∈ [0, Θ_l], each giving the
    /// node qᵢ = ((A_max − A)/A_max)^(1/3) and the slope
    /// dx/dq = 3q² A_max / A'(Θ), then the confluent divided differences.
    fn hermite_inverse(&self) -> Option<([f64; NODES], [f64; TERMS])> {
        let frame = self.tip_frame()?;
        let width = frame.tip_angle();
        // The sector's own value at the tip, not F/2: the nodes near the tip
        // are small differences from it, and F/2 of a cap whose sines are
        // rounded f32 values agrees with the sector only to about 1e-8.
        let total = self.tip_eval(&frame, 0.0).0 .0;
        // Each node written twice (z₂ᵢ = z₂ᵢ₊₁ = qᵢ), with its value x and
        // its slope beside it.
        let mut nodes = [0.0; NODES];
        let mut coef = [0.0; TERMS];
        let mut z = [0.0; TERMS];
        let mut dz = [0.0; TERMS];
        for (&i, (q, ((x_pair, z_pair), dz_pair))) in LEJA_ORDER.iter().zip(
            nodes.iter_mut().zip(
                coef.chunks_exact_mut(2)
                    .zip(z.chunks_exact_mut(2))
                    .zip(dz.chunks_exact_mut(2)),
            ),
        ) {
            let x = width * CHEBYSHEV_POINTS_12.at::<f64>(i);
            let ((a, d, _), _) = self.tip_eval(&frame, x);
            *q = cube_root(((total - a) / total).clamp01());
            x_pair.fill(x);
            z_pair.fill(*q);
            dz_pair.fill(3.0 * *q * *q * total / d);
        }
        // Confluent divided differences in place, a level at a time, each
        // entry from its old value and its left neighbour's (carried): at a
        // double node (level 1, zᵢ = zᵢ₋₁) the difference is its slope.
        // Entry i ends as the coefficient cᵢ.
        for level in 1..TERMS {
            let mut left = coef.get(level - 1).copied().unwrap_or(0.0);
            for ((c, (&hi, &slope)), &lo) in coef
                .iter_mut()
                .skip(level)
                .zip(z.iter().zip(&dz).skip(level))
                .zip(&z)
            {
                let old = *c;
                *c = if hi == lo {
                    slope
                } else {
                    (old - left) / (hi - lo)
                };
                left = old;
            }
        }
        // Two equal nodes (a degenerate lune, with no width or no area:
        // every node reads 0) or a slope that is not finite leave a
        // coefficient that is not finite.
        coef.iter().all(|c| c.is_finite()).then_some((nodes, coef))
    }
}

impl<T: Scalar> RadialMap<T> {
    /// The ray of a lune sample from the fit (§13), given the fraction of
    /// the lune part's area beyond it, `rest` = 1 − |t'| (exact from t):
    /// x(q) by the Newton form at q = rest^(1/3), clamped to [0, Θ_l].
    #[inline]
    pub(super) fn fitted_tip_ray(&self, fit: &FittedTip<T>, rest: T) -> Ray<T> {
        // Where f64 is not hardware no fit is built (`fit_tip`): the ray of
        // θ = 0 stands in, and the f64 code below is not linked.
        if !F64_IN_HARDWARE {
            return self.ray_sc(T::ZERO, T::ONE);
        }
        let q = rest.clamp01().cbrt().to_f64();
        // The Newton form in f64 (in f32 it would add up to 2.7e-6 to the
        // CDF error, §13) as two halves of twelve terms, each by Horner's
        // rule (the two terms of a double node share q − qᵢ), joined by
        // ω = Π (q − qᵢ)² over the first six nodes: two chains of half the
        // length, which run side by side.
        let pairs = || fit.coef.chunks_exact(2).zip(&fit.nodes);
        let low = newton_horner(pairs().take(HALF), q);
        let high = newton_horner(pairs().skip(HALF), q);
        let omega = fit.nodes.iter().take(HALF).fold(1.0, |w, z| {
            let d = q - z.to_f64();
            w * d * d
        });
        let x = low + omega * high;
        let x = T::from_f64(x).clamp_to(T::ZERO, fit.width);
        match self.tip_ray(&fit.frame, x) {
            Some((ray, ..)) => ray,
            None => self.ray_sc(T::ZERO, T::ONE),
        }
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use crate::Vec3;

    /// The worst |A_r(θ_fit)/A_r(φ_l) − t| of a fitted f32 map against the
    /// exact sector of an f64 map, at 201 points of the area beyond the
    /// ray; `None` where the map's plan is not the fit.
    fn worst_fit_error(map: &RadialMap<f32>, exact: &RadialMap<f64>) -> Option<f64> {
        let Plan::Lune(LunePlan {
            chart: LuneChart::Fitted(fit),
            ..
        }) = map.plan
        else {
            return None;
        };
        let half = exact.cap.projected_solid_angle() * 0.5;
        let worst = (0..=200)
            .map(|k| {
                let rest = k as f32 / 200.0;
                let ray = map.fitted_tip_ray(&fit, rest);
                let theta = f64::from(ray.sin).atan2(f64::from(ray.cos));
                (exact.partial_area(theta) / half - (1.0 - f64::from(rest))).abs()
            })
            .fold(0.0, f64::max);
        Some(worst)
    }

    /// The fitted inverse against the exact sector in f64 (§13): on f32
    /// lunes from the tiniest to α near π/2, thick to thin, the CDF error
    /// of `worst_fit_error` (A_r of the f64 map of the same angles, whose
    /// sector the suite holds to the mpmath table) stays within 8e-7,
    /// where one f32 ulp of t near 1 is 6e-8 (measured: 4.9e-7 at
    /// α = 10⁻³, β = −0.99 α, 31 of the 36 lunes fitted; the Newton form
    /// evaluated in f32 instead of f64 read 2.7e-6 at α = 1.55,
    /// β = −0.95 α).
    #[test]
    fn fitted_inverse_holds_the_sector_to_f32() {
        let mut worst = (0.0f64, 0.0, 0.0);
        let mut fitted = 0;
        for a in [1e-3f32, 0.05, 0.3, 0.8, 1.3, 1.55] {
            for rel in [-0.99f32, -0.95, -0.8, -0.5, -0.3, -0.15] {
                let map = RadialMap::for_many_samples(Cap::from_angles(a, a * rel).unwrap());
                let exact = RadialMap::new(
                    Cap::<f64>::from_angles(f64::from(a), f64::from(a * rel)).unwrap(),
                );
                if let Some(e) = worst_fit_error(&map, &exact) {
                    fitted += 1;
                    if e > worst.0 {
                        worst = (e, f64::from(a), f64::from(rel));
                    }
                }
            }
        }
        assert!(fitted >= 30, "{fitted} lunes fitted");
        assert!(
            worst.0 <= 8e-7,
            "worst {:e} at α={} β/α={}",
            worst.0,
            worst.1,
            worst.2
        );
    }

    /// Over the domain: 400 random f32 lunes, α uniform in [1e-4, π/2),
    /// β uniform in (−α, 0), those the fit takes, within 8e-7 (measured:
    /// 5.9e-7 on these; 3.7e-7 over 32 random samples each of 20 000 such
    /// lunes). With the nodes in increasing
    /// order instead of Leja's, the lune the fuzz target `f32_against_f64`
    /// found (α = 1.546, β = −1.353, below) read 2.3e-4 near t = ½.
    #[test]
    fn fitted_inverse_holds_over_the_domain() {
        let mut rng = crate::stratified::SplitMix64(16);
        let (mut worst, mut fitted) = (0.0f64, 0);
        let mut caps = std::vec![(1.546_229_8f32, -1.352_951f32)];
        while caps.len() < 400 {
            let a = 1e-4 + (core::f64::consts::FRAC_PI_2 - 1e-4) * rng.uniform();
            caps.push((a as f32, (-a * rng.uniform()) as f32));
        }
        for (a, b) in caps {
            let Ok(cap) = Cap::from_angles(a, b) else {
                continue;
            };
            let exact =
                RadialMap::new(Cap::<f64>::from_angles(f64::from(a), f64::from(b)).unwrap());
            if let Some(e) = worst_fit_error(&RadialMap::for_many_samples(cap), &exact) {
                fitted += 1;
                assert!(e <= 8e-7, "{e:e} at α={a} β={b}");
                worst = worst.max(e);
            }
        }
        assert!(fitted >= 250, "{fitted} lunes fitted");
        assert!(worst > 0.0);
    }

    /// The same for caps given by sines and cosines, as a renderer builds
    /// them (`Cap::from_sin_cos`, `Cap::from_distant`): the widened cap
    /// takes α from its sine and cosine and β from sin(α + β). Judged by the f64 cap of the same inputs (which differs
    /// from the f32 cap by the f32 sines' rounding, harmless off thin
    /// lunes): within 8e-7 (measured: 4.6e-7).
    #[test]
    fn fitted_inverse_holds_for_caps_from_sines() {
        let mut worst = 0.0f64;
        let mut fitted = 0;
        for a in [0.05f32, 0.3, 0.8, 1.3] {
            for rel in [-0.8f32, -0.5, -0.3] {
                let (sa, ca) = a.sin_cos();
                let (sb, cb) = (a * rel).sin_cos();
                let wide = |v: f32| f64::from(v);
                let exact = RadialMap::new(
                    Cap::<f64>::from_sin_cos(wide(sa), wide(ca), wide(sb), wide(cb)).unwrap(),
                );
                let from_sines = Cap::from_sin_cos(sa, ca, sb, cb).unwrap();
                let distant =
                    Cap::from_distant(Vec3::new(0.0, 0.0, 1.0), Vec3::new(cb, 0.0, sb), a)
                        .unwrap()
                        .0;
                for cap in [from_sines, distant] {
                    if let Some(e) = worst_fit_error(&RadialMap::for_many_samples(cap), &exact) {
                        fitted += 1;
                        worst = worst.max(e);
                    }
                }
            }
        }
        assert_eq!(fitted, 24);
        assert!(worst <= 8e-7, "worst {worst:e}");
    }

    /// `cube_root` against f64's `cbrt` within 2 ulps over f32's normal
    /// range of f (1e-37 to 1); 0 and an f below f32's range read as 0.
    #[test]
    fn cube_root_is_f64_exact() {
        assert_eq!(cube_root(0.0), 0.0);
        assert_eq!(cube_root(1e-50), 0.0);
        for k in 0..=2000 {
            let f = 10f64.powf(-37.0 * k as f64 / 2000.0);
            let (got, want) = (cube_root(f), f.cbrt());
            assert!(
                (got - want).abs() <= 2.0 * f64::EPSILON * want,
                "{f:e}: {got} {want}"
            );
        }
    }

    /// Where the fit is not used (§13): near the horizon (|sin β| below
    /// 0.15 sin α, where the tip is a boundary layer the polynomial cannot
    /// follow), in f64 (the fit is not accurate to its rounding) and for a
    /// lune that ends within θ ≤ π/4.
    #[test]
    fn fit_is_kept_only_where_it_holds() {
        let plan =
            |a: f32, b: f32| RadialMap::for_many_samples(Cap::from_angles(a, b).unwrap()).plan();
        assert_eq!(plan(0.3, -0.1), RadialPlan::LuneFittedTip);
        assert_ne!(plan(0.3, -0.02), RadialPlan::LuneFittedTip);
        let wide = RadialMap::for_many_samples(Cap::from_angles(0.3f64, -0.1).unwrap());
        assert_eq!(wide.plan(), RadialMap::new(wide.cap).plan());
        // Lunes that end within φ_l ≤ π/4 (the one-sample set-up searches
        // them in θ alone) keep `new`'s plan.
        let mut early = 0;
        for a in [0.01f32, 0.1, 0.5, 1.0, 1.5] {
            for rel in [-0.999f32, -0.99, -0.9, -0.7] {
                let cap = Cap::from_angles(a, a * rel).unwrap();
                if RadialMap::for_single_sample(cap).plan() == RadialPlan::LuneTheta {
                    early += 1;
                    assert_eq!(plan(a, a * rel), RadialMap::new(cap).plan());
                }
            }
        }
        assert!(early > 0);
    }
}
