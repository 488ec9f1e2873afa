//! The radial map (MATH.md §5): t-isocurves are rays from the ellipse centre
//! (x_e, 0); s moves along each ray with linear density, r² = (1 − s) r_min²
//! + s r_max².
//!
//! Closed form wherever §5 says it is: the whole map for a fully visible cap
//! (the scaled polar map of the unit disk) and the ellipse part of an
//! ellipse + lune. Inside the ellipse a point is written in ellipse-polar
//! coordinates (χ, r'): x = x_e + a_x r' cos χ, y = a_y r' sin χ, where χ is
//! related to the ray angle θ by tan χ = |sin β| tan θ and A_rE(θ) = ½ a_x a_y χ.
//! Only the circle sector A_rC and the lune sector A_rC − A_rE are inverted
//! numerically (§6): the circle sector of an ellipse + lune in the polar
//! angle ψ of the ray's point on the unit circle, where A_rC = ½(ψ − x_e sin ψ)
//! is Kepler's equation (one evaluation per sample); the lune sector in the
//! ray angle θ up to π/4 and beyond it in the tip chart's angle Θ,
//! tan Θ = κ tan θ with κ = (1 − x_e)/sin α (the ray's angle with x scaled
//! to the lune's extent, measured from the tip), except for a thin lune in
//! f32-class precision, whose sector is a Legendre series in χ (§9, kept
//! where it is accurate to rounding: no ray per evaluation).

use crate::cap_geometry::{Cap, LuneMethod, Visibility};
use crate::frame::Vec3;
use crate::root_finding::{
    cubic_end_guess, lune_end_guess, lune_end_model, odd_quintic_guess, odd_quintic_model,
    rotate_small, solve_monotone_to_floor, RootOptions, TipKnots,
};
use crate::sampler::{Sample, Sampler};
use crate::scalar::is_f32_class;
use crate::special::{asin_minus_x, integrate_4, x_minus_sin, PrimitiveSeries};
use crate::Scalar;

/// Area-preserving map of the unit square onto the projected cap with radial
/// t-isocurves through the ellipse centre (§5).
///
/// The constructor chooses a [`RadialPlan`] once per cap; `sample`, `pdf`
/// and `invert` match on it. See also [`crate::ParallelMap`], the other
/// area-preserving map, and [`crate::ConeSampler`], the baseline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RadialMap<T> {
    cap: Cap<T>,
    /// 1 − x_e² = sin²α + cos²α sin²β: every ray's r_C needs it.
    one_minus_xe2: T,
    /// sqrt(1 − x_e²).
    sqrt_one_minus_xe2: T,
    plan: Plan<T>,
    options: RootOptions,
}

/// Which case and chart of §5 a [`RadialMap`] samples, chosen once by its
/// constructor ([`RadialMap::plan`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum RadialPlan {
    /// Nothing is visible: `sample` returns `None`.
    Hidden,
    /// A full cap: the scaled polar map of the ellipse, closed form (§5).
    Full,
    /// Ellipse + lune: the ellipse part in closed form, the lune part by
    /// Kepler's equation in the circle point's angle ψ (§5, §14).
    EllipseAndLune,
    /// A lune ending within θ ≤ π/4, searched in the ray angle θ (§5, §6).
    LuneTheta,
    /// A lune beyond θ = π/4: the θ chart up to π/4, the tip chart beyond
    /// (§13).
    LuneThetaAndTip,
    /// A thin lune in f32-class precision: its sector as a Legendre series
    /// in the ellipse-polar angle χ (§12).
    LuneChiSeries,
}

/// The set-up's plan with exactly the data each case needs (§5).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Plan<T> {
    /// β ≤ −α, or F underflows.
    Hidden,
    /// β ≥ α.
    Full,
    /// 0 ≤ β < α.
    EllipseAndLune(EllipseLunePlan<T>),
    /// −α < β < 0.
    Lune(LunePlan<T>),
}

/// The last ray of the lune part, through the tangency point: its angle
/// φ_l, tan φ_l = P/(cos α sin²β), and π/2 − φ_l as its own arctangent (not
/// as a difference) (§3, §5).
#[derive(Clone, Copy, Debug, PartialEq)]
struct TangencyRay<T> {
    theta_max: T,
    theta_max_complement: T,
}

/// Ellipse + lune (§5, §14).
#[derive(Clone, Copy, Debug, PartialEq)]
struct EllipseLunePlan<T> {
    tangency: TangencyRay<T>,
    /// ψ_l, the polar angle (about the origin) of the tangency point, where
    /// the lune part ends in `solve_circle_angle`'s variable.
    psi_max: T,
    /// The area of the lune sector θ ∈ [0, φ_l], K = A_rC(φ_l).
    k: T,
}

/// Lune only (§5).
#[derive(Clone, Copy, Debug, PartialEq)]
struct LunePlan<T> {
    tangency: TangencyRay<T>,
    chart: LuneChart<T>,
}

/// The variable a lune's sector is searched in (§5, §12, §13).
#[derive(Clone, Copy, Debug, PartialEq)]
enum LuneChart<T> {
    /// φ_l ≤ π/4: the ray angle θ, the first guess of [`cubic_end_guess`]
    /// with a = 3 − k.
    Theta { shape: T },
    /// φ_l > π/4: θ up to π/4, the tip chart beyond.
    ThetaAndTip(ThetaAndTip<T>),
    /// Thin, f32-class precision: the ellipse-polar angle χ.
    Chi(ChiSeries<T>),
}

/// A lune beyond θ = π/4 (§5, §13).
#[derive(Clone, Copy, Debug, PartialEq)]
struct ThetaAndTip<T> {
    /// dA_r/dθ at θ = 0, the first guess's slope in the θ chart.
    density_at_0: T,
    /// The lune sector up to θ = π/4, where the search changes chart.
    area_quarter: T,
    /// The θ chart's first-guess model ([`odd_quintic_model`]) from the
    /// normalised slopes at its ends, A'(0) hi / A(hi) and A'(hi) hi / A(hi),
    /// hi = π/4, and the normalised A‴(0) hi³ / A(hi) (closed form).
    theta_model: [T; 4],
    /// The chart beyond π/4; `None` only if no area is left there.
    tip: Option<TipChart<T>>,
}

/// The tip chart's angle Θ: the ray's polar angle with x scaled by 1/κ,
/// κ = (1 − x_e)/sin α, tan Θ = κ tan θ, turned from the tip (§13). The
/// lune's x-extent is about 1 − x_e and its y-extent sin α, so in Θ a lune
/// of any size and thickness is spread out.
#[derive(Clone, Copy, Debug, PartialEq)]
struct TipFrame<T> {
    kappa: T,
    /// sin Θ_l and cos Θ_l at the tip (θ = φ_l):
    /// tan Θ_l = κ tan φ_l = κ P/(cos α sin²β), from the two products.
    sin_cos: (T, T),
}

/// The tip chart and its first guess (§13).
#[derive(Clone, Copy, Debug, PartialEq)]
struct TipChart<T> {
    frame: TipFrame<T>,
    /// The chart's width in x = Θ_l − Θ: Θ_l − Θ_q, tan Θ_q = κ (θ = π/4).
    width: T,
    /// The first guess of x from q = f^(1/3) of the remaining-area fraction
    /// f = (A_max − A_r)/(A_max − A_r(π/4)), through knots placed where the
    /// area is.
    knots: TipKnots<T>,
}

/// A thin lune's sector A_r as a function of χ (MATH.md §5, §9): the
/// degree-11 Legendre series of dA_r/dχ on [0, φ_u] and its primitive, the
/// map x = χ · scale − 1 onto [−1, 1], and the first guess's model
/// ([`lune_end_model`]) from the series' end data.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ChiSeries<T> {
    series: PrimitiveSeries<T>,
    scale: T,
    model: [T; 5],
}

/// A ray from the ellipse centre: sin θ, cos θ and the distances to the unit
/// circle and to the ellipse along it.
#[derive(Clone, Copy, Debug)]
struct Ray<T> {
    sin: T,
    cos: T,
    /// r_C(θ) = (1 − x_e²) / (sqrt(1 − x_e² sin²θ) + x_e cos θ) (§5, the form
    /// without cancellation for cos θ ≥ 0).
    r_c: T,
    /// sqrt(1 − x_e² sin²θ) = r_C + x_e cos θ.
    root: T,
}

/// The first guess of an area with slope d₀ at 0 and value `top` at `hi`:
/// the quadratic A ≈ d₀ x + c x², c = (top − d₀ hi)/hi², inverted as
/// x = 2A/(d₀ + sqrt(d₀² + 4cA)) (no cancellation), clamped to [0, hi]; the
/// linear guess where that has no root.
#[inline]
fn quadratic_guess<T: Scalar>(d0: T, top: T, hi: T, target: T) -> T {
    if !(hi > T::ZERO && top > T::ZERO) {
        return T::ZERO;
    }
    let c = (top - d0 * hi) / (hi * hi);
    let disc = d0 * d0 + T::from_f64(4.0) * c * target;
    let den = d0 + disc.sqrt_pos();
    if disc >= T::ZERO && den > T::ZERO {
        (T::TWO * target / den).clamp_to(T::ZERO, hi)
    } else {
        (target / top).clamp01() * hi
    }
}

/// The first guess of ψ with ψ − e sin ψ = m, e = x_e ∈ [0, 1] given with
/// 1 − e (MATH.md §5, §6; see `RadialMap::solve_circle_angle`): Cardano's
/// root of the cubic
/// (1 − e) ψ + e ψ³/6 = m, then one Newton step on
/// (1 − e) ψ + e (ψ³/6 − ψ⁵/120 + ψ⁷/5040).
#[inline]
fn kepler_guess<T: Scalar>(m: T, one_minus_e: T, e: T) -> T {
    let psi = if e < T::from_f64(1e-3) {
        m / one_minus_e.max(T::HALF)
    } else {
        let p = T::from_f64(6.0) * one_minus_e / e;
        let q = T::from_f64(6.0) * m / e;
        let s = (q * q * T::from_f64(0.25) + p * p * p / T::from_f64(27.0)).sqrt_pos();
        let w = (q * T::HALF + s).cbrt();
        let third = p / T::from_f64(3.0);
        let den = w * w + third + third * third / (w * w);
        if den > T::ZERO && den.is_finite() {
            q / den
        } else {
            T::ZERO
        }
    };
    let x2 = psi * psi;
    let odd = x2
        * (T::from_f64(1.0 / 6.0)
            - x2 * (T::from_f64(1.0 / 120.0) - x2 * T::from_f64(1.0 / 5040.0)));
    let f = psi * (one_minus_e + e * odd) - m;
    let df = one_minus_e
        + e * x2 * (T::HALF - x2 * (T::from_f64(1.0 / 24.0) - x2 * T::from_f64(1.0 / 720.0)));
    if df > T::ZERO {
        (psi - f / df).max(T::ZERO)
    } else {
        psi
    }
}

/// Where a ray meets the ellipse: the ellipse-polar angle χ of the point,
/// tan χ = |sin β| tan θ, its sine and cosine, and the distance r_E (§5).
#[derive(Clone, Copy, Debug)]
struct EllipseRay<T> {
    /// tan χ = |sin β| tan θ numerator and denominator: χ = atan2(num, den),
    /// formed only where an area needs the angle.
    num: T,
    den: T,
    sin_chi: T,
    cos_chi: T,
    r_e: T,
    /// cos²θ + sin²β sin²θ = (a_x / r_E)².
    h2: T,
}

impl<T: Scalar> RadialMap<T> {
    /// Set-up for one cap: 1 − x_e² and the plan, for a partially visible
    /// cap with the lune part's constants (`set_up_lune_part`).
    ///
    /// The fully visible case is a few products, inlined into the caller so
    /// that the map is built where it is used: copying a freshly written
    /// struct of this size costs more than building it (store forwarding).
    #[inline(always)]
    #[must_use]
    pub fn new(cap: Cap<T>) -> Self {
        let (sa, ca) = cap.sin_cos_alpha();
        let (sb, _) = cap.sin_cos_beta();
        let one_minus_xe2 = sa * sa + ca * ca * sb * sb;
        let mut map = Self {
            cap,
            one_minus_xe2,
            sqrt_one_minus_xe2: one_minus_xe2.sqrt(),
            plan: Plan::Hidden,
            options: RootOptions::default(),
        };
        map.plan = match cap.visibility() {
            Visibility::Hidden => Plan::Hidden,
            Visibility::Full => Plan::Full,
            _ => map.set_up_lune_part(),
        };
        map
    }

    /// Which case and chart of §5 the constructor chose for this cap.
    #[inline]
    #[must_use]
    pub fn plan(&self) -> RadialPlan {
        match self.plan {
            Plan::Hidden => RadialPlan::Hidden,
            Plan::Full => RadialPlan::Full,
            Plan::EllipseAndLune(_) => RadialPlan::EllipseAndLune,
            Plan::Lune(l) => match l.chart {
                LuneChart::Theta { .. } => RadialPlan::LuneTheta,
                LuneChart::ThetaAndTip(_) => RadialPlan::LuneThetaAndTip,
                LuneChart::Chi(_) => RadialPlan::LuneChiSeries,
            },
        }
    }

    /// The partially visible cap's plan: φ_l and its complement; for an
    /// ellipse + lune ψ_l and the area K of the lune sector; for a lune its
    /// chart, with the slopes at the chart ends and the first-guess models
    /// of `solve_lune`.
    #[inline(never)]
    fn set_up_lune_part(&self) -> Plan<T> {
        let cap = &self.cap;
        let (_, ca) = cap.sin_cos_alpha();
        let (sb, _) = cap.sin_cos_beta();
        // tan φ_l = P / (cos α sin²β), P = cos β y_l: the complement is
        // atan2(cos α sin²β, P).
        let p = cap.tangency_p();
        let q = ca * sb * sb;
        let tangency = TangencyRay {
            theta_max: p.atan2(q),
            theta_max_complement: q.atan2(p),
        };
        let e = cap.ellipse();
        let one_minus_xe = cap.one_minus_xe();
        if cap.visibility() == Visibility::EllipseAndLune {
            // The lune part is solved in the polar angle ψ of the ray's
            // point on the unit circle (`solve_circle_angle`), up to the
            // tangency point's, ψ_l = atan2(P, cos α) (x_l = cos α/cos β,
            // y_l = P/cos β, hypot(P, cos α) = cos β); K = A(ψ_l).
            let psi_l = p.atan2(ca);
            let h = p.hypot(ca);
            let (sp, cp) = if h > T::ZERO {
                (p / h, ca / h)
            } else {
                psi_l.sin_cos()
            };
            return Plan::EllipseAndLune(EllipseLunePlan {
                tangency,
                psi_max: psi_l,
                k: self.circle_angle_eval(psi_l, sp, cp).0,
            });
        }
        let lune = |chart| Plan::Lune(LunePlan { tangency, chart });
        if let Some(series) = self.fit_chi_series() {
            return lune(LuneChart::Chi(series));
        }
        // Lune only: A_r'(0) = ½ (r_C − r_E)(r_C + r_E) at θ = 0:
        // r_C = 1 − x_e, r_E = a_x, r_C − r_E = 1 − cos(α + β) =
        // sin²(α + β)/(1 + cos(α + β)).
        let cos_sum = e.centre_x + e.semi_x;
        let gap = cap.sin_sum() * cap.sin_sum() / (T::ONE + cos_sum);
        let density_at_0 = T::HALF * gap * (one_minus_xe + e.semi_x);
        let quarter = T::FRAC_PI_2 * T::HALF;
        let half_f = cap.projected_solid_angle() * T::HALF;
        let theta_max = tangency.theta_max;
        if theta_max <= quarter {
            // a = 3 − k, k = A'(0) φ_l / A_max.
            let shape = if half_f > T::ZERO {
                let k = density_at_0 * theta_max / half_f;
                (T::from_f64(3.0) - k).clamp_to(-T::ONE, T::from_f64(3.0))
            } else {
                T::ZERO
            };
            return lune(LuneChart::Theta { shape });
        }
        let (a, d_quarter, _) = self.lune_part_eval(self.ray(quarter));
        let mut theta_model = [T::ZERO; 4];
        if a > T::ZERO {
            // A_r‴(0) = ½ (r_C² − r_E²)'' at θ = 0 (§5, §6), with
            // (r_C²)'' = 2 x_e (1 − x_e)² and (r_E²)'' = 2 a_x² cos²β:
            // x_e (1 − x_e)² − a_x² cos²β = x_e w₀ (1 − x_e + a_x)
            // − a_x² cos β P²/(cos α + cos β), w₀ = 1 − x_e − a_x.
            let (_, cb) = cap.sin_cos_beta();
            let ax = e.semi_x;
            let p2 = p * p;
            let d3 = e.centre_x * gap * (one_minus_xe + ax) - ax * ax * cb * p2 / (ca + cb);
            let inv = quarter / a;
            theta_model = odd_quintic_model(
                density_at_0 * inv,
                d_quarter * inv,
                d3 * inv * quarter * quarter,
            );
        }
        let span = half_f - a;
        let tip = (span > T::ZERO).then(|| self.set_up_tip_chart(half_f, span, d_quarter));
        lune(LuneChart::ThetaAndTip(ThetaAndTip {
            density_at_0,
            area_quarter: a,
            theta_model,
            tip,
        }))
    }

    /// The tip chart of a lune beyond θ = π/4 (§13): κ, the tip's angle,
    /// the chart's width, and the first guess's knots, given the lune
    /// part's area `total`, the area `span` beyond π/4 and dA_r/dθ there.
    fn set_up_tip_chart(&self, total: T, span: T, d_quarter: T) -> TipChart<T> {
        let cap = &self.cap;
        let (sa, ca) = cap.sin_cos_alpha();
        let sb = cap.sin_cos_beta().0.abs();
        let kappa = cap.one_minus_xe() / sa;
        // The chart starts at θ = π/4, tan Θ_q = κ, where
        // dθ/dΘ = κ/n² = (1 + κ²)/(2κ).
        // Θ_l − Θ_q as one arctangent: tan(Θ_l − Θ_q) =
        // (sin Θ_l − κ cos Θ_l)/(cos Θ_l + κ sin Θ_l).
        let num = kappa * cap.tangency_p();
        let den = ca * sb * sb;
        let h = num.hypot_fast(den);
        let mut frame = TipFrame {
            kappa,
            sin_cos: (T::ONE, T::ZERO),
        };
        let mut width = T::ZERO;
        if h > T::ZERO {
            let (sl, cl) = (num / h, den / h);
            frame.sin_cos = (sl, cl);
            width = (sl - kappa * cl).atan2(cl + kappa * sl).max(T::ZERO);
        }
        // dx/dq = 3q² span / A_r'(Θ) (d rest/dx = dA_r/dΘ).
        let slope = |q: T, d: T| T::from_f64(3.0) * q * q * span / d;
        let d_end = d_quarter * (T::ONE + kappa * kappa) / (T::TWO * kappa);
        let knots = TipKnots::place(width, slope(T::ONE, d_end), |x| {
            let (a, d, _) = self.tip_eval(&frame, x).0;
            let q = ((total - a) / span).clamp01().cbrt();
            (q, slope(q, d))
        });
        TipChart {
            frame,
            width,
            knots,
        }
    }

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
    fn chi_density(&self, sc: T, cc: T) -> T {
        let sa = self.cap.sin_cos_alpha().0;
        let sb = self.cap.sin_cos_beta().0.abs();
        let xe = self.cap.ellipse().centre_x;
        let (ray, n) = self.ray_scaled_in_range(sc, sb * cc);
        let sum = ray.r_c + sa * n;
        let z_e = self.cap.lune_boundary_height(sc, cc);
        let gap = z_e * z_e / (sum + T::TWO * xe * ray.cos);
        T::HALF * gap * sum * (sb / (n * n))
    }

    /// Lune only: `lune_part_eval` at the ray of the tip chart's x = Θ_l − Θ
    /// (tan Θ = κ tan θ), with dA/dΘ and d²A/dΘ², and the ray (§5, §6).
    ///
    /// Θ is turned from the tip, cos Θ = cos Θ_l cos x + sin Θ_l sin x and
    /// sin Θ = sin Θ_l cos x − cos Θ_l sin x, so that near the tip, where
    /// Θ_l may be within rounding of π/2, the ray keeps its distance from
    /// π/2 (as a sum). The ray is (cos θ, sin θ) = (κ cos Θ, sin Θ)/n,
    /// n = hypot(κ cos Θ, sin Θ); θ' = dθ/dΘ = κ/n² and
    /// θ'' = −2κ sin Θ cos Θ (1 − κ²)/n⁴ (d(n²)/dΘ = 2 sin Θ cos Θ (1 − κ²)),
    /// so dA/dΘ = A_θ θ' and d²A/dΘ² = A_θθ θ'² + A_θ θ''.
    #[inline]
    fn tip_eval(&self, frame: &TipFrame<T>, x: T) -> ((T, T, Option<T>), Ray<T>) {
        let Some((ray, n, sc, cc)) = self.tip_ray(frame, x) else {
            let ray = self.ray_sc(T::ZERO, T::ONE);
            return (self.lune_part_eval(ray), ray);
        };
        let k = frame.kappa;
        let inv_n2 = T::ONE / (n * n);
        let t1 = k * inv_n2;
        let t2 = -(T::TWO * k * sc * cc * (T::ONE - k) * (T::ONE + k)) * inv_n2 * inv_n2;
        let (a, d, dd) = self.lune_part_eval(ray);
        ((a, d * t1, dd.map(|v| v * t1 * t1 + d * t2)), ray)
    }

    /// The ray of the tip chart's x (see `tip_eval`), with n, sin Θ and
    /// cos Θ; `None` where n = 0.
    #[inline]
    fn tip_ray(&self, frame: &TipFrame<T>, x: T) -> Option<(Ray<T>, T, T, T)> {
        let (sx, cx) = x.sin_cos();
        let (sl, cl) = frame.sin_cos;
        let cc = cl * cx + sl * sx;
        let sc = (sl * cx - cl * sx).max(T::ZERO);
        self.ray_scaled(sc, frame.kappa * cc)
            .map(|(ray, n)| (ray, n, sc, cc))
    }

    /// The ray through the ellipse point of polar angle χ (given by sin χ
    /// and cos χ): (cos θ, sin θ) = (|sin β| cos χ, sin χ)/n with
    /// n = hypot(|sin β| cos χ, sin χ), and n; `None` where n = 0 (§5).
    #[inline]
    fn ray_at_chi(&self, sc: T, cc: T) -> Option<(Ray<T>, T)> {
        let sb = self.cap.sin_cos_beta().0.abs();
        self.ray_scaled(sc, sb * cc)
    }

    /// A thin lune's sector as a Legendre series in χ ∈ [0, φ_u] (MATH.md
    /// §5, §9) from dA_r/dχ (`chi_density`) at the 12-point rule's nodes,
    /// kept where its error estimate is below the precision's rounding level
    /// (tail ≤ 200ε, as for the parallel map's series in [`Cap`]).
    ///
    /// In χ a thin lune's sector is smooth on the whole lune: the ray angle
    /// θ crowds towards π/2 where |sin β| ≪ sin α (tan θ = tan χ/|sin β|),
    /// but there dθ/dχ = |sin β|/n² has poles at tan χ = ±i |sin β| near
    /// the interval, and the series is not kept. Tried only where it can be
    /// kept: f32-class precision (the f64 tails measured 10⁻¹¹ at best, far
    /// above 200ε) and |sin β| ≥ 0.62 sin α (in f32 the series was kept on
    /// none of 200 caps α ∈ (0, 1.55] at β = −0.61α, on 118 at −0.62α and
    /// on all at −0.65α and beyond; measured tails 10⁻⁴ at −0.5α, 2·10⁻⁶
    /// at −0.7α for every α).
    ///
    /// With it, the first guess's model ([`lune_end_model`]): the lune's
    /// area is odd in χ and closes like (φ_u − χ)³; in x = χ · scale − 1
    /// (φ_u = 2/scale), with f the series' integrand and
    /// W = ∫₋₁¹ f dx = A_max · scale, normalised: k = A'(0) φ_u / A_max =
    /// 2 f(−1)/W, g₃ = A‴(0) φ_u³ / A_max = 8 f″(−1)/W and the closure
    /// C = f″(1)/6 · 8/W (from A_max − A ≈ (A‴(φ_u)/6)(φ_u − χ)³ =
    /// (f″(1) scale²/6)(φ_u − χ)³).
    fn fit_chi_series(&self) -> Option<ChiSeries<T>> {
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
        let series = PrimitiveSeries::from_angle_nodes(half, |sc, cc| self.chi_density(sc, cc));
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
    fn solve_chi(&self, target: T, cs: &ChiSeries<T>) -> (Ray<T>, u32, bool) {
        let pu = self.cap.phi_u();
        let total = self.cap.projected_solid_angle() * T::HALF;
        let frac = if total > T::ZERO {
            (target / total).clamp01()
        } else {
            T::ZERO
        };
        let guess = pu * lune_end_guess(frac, cs.model);
        let root = solve_monotone_to_floor(
            self.options,
            |chi| {
                let (prim, val, slope) = cs.series.eval_curved(chi * cs.scale - T::ONE);
                (
                    (prim / cs.scale).max(T::ZERO),
                    val.max(T::ZERO),
                    Some(slope * cs.scale),
                )
            },
            target,
            T::ZERO,
            pu,
            guess,
            self.options.floor(total),
        );
        let (sc, cc) = root.x.sin_cos();
        let ray = self
            .ray_at_chi(sc, cc)
            .map_or_else(|| self.ray_sc(T::ZERO, T::ONE), |(ray, _)| ray);
        (ray, root.iterations, root.converged)
    }

    /// The same map with other root-finder settings (an opt-in speed for
    /// accuracy trade; the default is exact, §6).
    pub fn with_root_options(mut self, options: RootOptions) -> Self {
        self.options = options;
        self
    }

    /// The cap this map samples.
    #[inline]
    pub fn cap(&self) -> &Cap<T> {
        &self.cap
    }

    /// Density with respect to projected solid angle: 1/F inside the visible
    /// cap, 0 elsewhere (§2).
    pub fn projected_pdf(&self, direction: Vec3<T>) -> T {
        self.cap.projected_map_projected_pdf(direction)
    }

    #[inline]
    fn ray(&self, theta: T) -> Ray<T> {
        let (s, c) = theta.sin_cos();
        self.ray_sc(s, c)
    }

    /// The ray of direction (c, s)/n, n = hypot(c, s) > 0 (c ≥ 0), and n:
    /// with R = hypot(c, s sqrt(1 − x_e²)) = n · sqrt(1 − x_e² sin²θ),
    /// r_C = (1 − x_e²) n/(R + x_e c) and the root R/n, so that the two
    /// square roots are independent and one division by n remains (the
    /// critical path of [`RadialMap::ray_sc`] after a normalisation; the
    /// ray's r_C of MATH.md §5). `None` where n = 0.
    #[inline]
    fn ray_scaled(&self, s: T, c: T) -> Option<(Ray<T>, T)> {
        let n2 = c * c + s * s;
        let r2 = c * c + s * s * self.one_minus_xe2;
        let safe = T::MIN_POSITIVE / T::EPSILON;
        if !(r2 >= safe && n2 <= T::MAX) {
            let n = c.hypot(s);
            return (n > T::ZERO).then(|| (self.ray_sc(s / n, c / n), n));
        }
        Some(self.ray_scaled_in_range(s, c))
    }

    /// [`RadialMap::ray_scaled`] where n² = c² + s² and
    /// c² + s² (1 − x_e²) are known to be normal numbers (no branch: the
    /// form of the set-up's node loop, `chi_density`).
    #[inline(always)]
    fn ray_scaled_in_range(&self, s: T, c: T) -> (Ray<T>, T) {
        let n = (c * c + s * s).sqrt();
        let big_r = (c * c + s * s * self.one_minus_xe2).sqrt();
        let inv = T::ONE / n;
        let xe = self.cap.ellipse().centre_x;
        let ray = Ray {
            sin: s * inv,
            cos: c * inv,
            r_c: self.one_minus_xe2 * n / (big_r + xe * c),
            root: big_r * inv,
        };
        (ray, n)
    }

    /// The ray of direction (cos θ, sin θ) given by its sine and cosine.
    #[inline]
    fn ray_sc(&self, s: T, c: T) -> Ray<T> {
        let xe = self.cap.ellipse().centre_x;
        let root = c.hypot_fast(s * self.sqrt_one_minus_xe2);
        Ray {
            sin: s,
            cos: c,
            r_c: self.one_minus_xe2 / (root + xe * c),
            root,
        }
    }

    /// The ray's meeting with the ellipse: with h = hypot(cos θ, |sin β| sin θ),
    /// sin χ = |sin β| sin θ / h, cos χ = cos θ / h and r_E = a_x / h (or, where
    /// a_x = sin α |sin β| is near underflow, sin α / hypot(cos θ / |sin β|,
    /// sin θ), so that r_E(π/2) = sin α survives).
    #[inline]
    fn ellipse_ray(&self, ray: Ray<T>) -> EllipseRay<T> {
        let sb = self.cap.sin_cos_beta().0.abs();
        let sa = self.cap.sin_cos_alpha().0;
        let num = sb * ray.sin;
        let h = ray.cos.hypot_fast(num);
        if !(h > T::ZERO) {
            return EllipseRay {
                num,
                den: ray.cos,
                sin_chi: T::ZERO,
                cos_chi: T::ONE,
                r_e: T::ZERO,
                h2: T::ZERO,
            };
        }
        let ax = sa * sb;
        let r_e = if ax >= T::MIN_POSITIVE / T::EPSILON {
            ax / h
        } else {
            self.r_e(ray)
        };
        EllipseRay {
            num,
            den: ray.cos,
            sin_chi: num / h,
            cos_chi: ray.cos / h,
            r_e,
            h2: h * h,
        }
    }

    /// A_rC(θ) = ½(ψ − x_e sin ψ) = ½[(ψ − sin ψ) + (1 − x_e) sin ψ], ψ the
    /// polar angle of the ray's hit point on the unit circle (the sector of
    /// the disk minus the triangle with the origin; equal to the form of §5,
    /// and free of cancellation for x_e ≈ 1).
    #[inline]
    fn circle_sector(&self, ray: Ray<T>) -> T {
        let xe = self.cap.ellipse().centre_x;
        let sin_psi = ray.r_c * ray.sin;
        let psi_minus_sin = asin_minus_x(sin_psi, xe + ray.r_c * ray.cos);
        T::HALF * (psi_minus_sin + self.cap.one_minus_xe() * sin_psi)
    }

    /// χ(θ) = atan2(|sin β| sin θ, cos θ), so A_rE(θ) = ½ a_x a_y χ (§5).
    #[inline]
    fn chi(&self, ray: Ray<T>) -> T {
        (self.cap.sin_cos_beta().0.abs() * ray.sin).atan2(ray.cos)
    }

    /// r_E(θ) = a_x / sqrt(cos²θ + sin²β sin²θ), written
    /// sin α / hypot(cos θ / |sin β|, sin θ) so that a tiny |sin β| (whose
    /// a_x = sin α |sin β| may underflow) still gives r_E(π/2) = sin α.
    #[inline]
    fn r_e(&self, ray: Ray<T>) -> T {
        let sb = self.cap.sin_cos_beta().0.abs();
        if sb > T::ZERO {
            self.cap.sin_cos_alpha().0 / (ray.cos / sb).hypot(ray.sin)
        } else {
            T::ZERO
        }
    }

    /// Lune only: r_C − r_E = z_E² / (r_C + r_E + 2 x_e cos θ), where z_E is
    /// the height of the cap boundary point on the ray,
    /// z_E = sin α cos β (cos χ − cos φ_u), χ its ellipse-polar angle
    /// ([`Cap::lune_boundary_height`] at χ: the thickness from the kept
    /// sin(α + β) near χ = 0, the better-conditioned pair of cos χ − cos φ_u
    /// near the tip; from |p(r_C)|² − |p(r_E)|² = z_E²).
    #[inline]
    fn lune_gap(&self, ray: Ray<T>, er: EllipseRay<T>) -> T {
        let z_e = self.cap.lune_boundary_height(er.sin_chi, er.cos_chi);
        let xe = self.cap.ellipse().centre_x;
        z_e * z_e / (ray.r_c + er.r_e + T::TWO * xe * ray.cos)
    }

    /// Lune only: A_r along the lune part (θ ≤ φ_l), dA_r/dθ and
    /// d²A_r/dθ² (for Halley's step, §6), each without cancellation: the lune
    /// sector, ½(r_C² − r_E²) = ½ g (r_C + r_E) with the gap g = r_C − r_E =
    /// z_E²/D, D = r_C + r_E + 2 x_e cos θ (see `lune_gap`), and
    /// ½[g' (r_C + r_E) + g (r_C' + r_E')], where g' follows from g D = z_E²:
    /// g' = (2 z_E z_E' − g D')/D, D' = r_C' + r_E' − 2 x_e sin θ,
    /// r_C' = x_e sin θ r_C / sqrt(1 − x_e² sin²θ),
    /// r_E' = r_E cos²β sin θ cos θ / h², z_E' = −sin α cos β sin χ · |sin β|/h²
    /// (z_E = sin α cos β cos χ − cos α |sin β| and dχ/dθ = |sin β|/h²). The
    /// difference r_C r_C' − r_E r_E' is never formed: a thin lune's (§9)
    /// curvature keeps its relative precision.
    #[inline]
    fn lune_part_eval(&self, ray: Ray<T>) -> (T, T, Option<T>) {
        let xe = self.cap.ellipse().centre_x;
        let d_rc = if ray.root > T::ZERO {
            xe * ray.sin * ray.r_c / ray.root
        } else {
            T::ZERO
        };
        let er = self.ellipse_ray(ray);
        let z_e = self.cap.lune_boundary_height(er.sin_chi, er.cos_chi);
        let sum = ray.r_c + er.r_e;
        let den = sum + T::TWO * xe * ray.cos;
        let gap = if den > T::ZERO {
            z_e * z_e / den
        } else {
            T::ZERO
        };
        let density = T::HALF * gap * sum;
        let area = self.lune_sector(ray, er, gap);
        if !(er.h2 > T::ZERO && den > T::ZERO) {
            return (area, density, None);
        }
        let (sa, _) = self.cap.sin_cos_alpha();
        let (sb, cb) = self.cap.sin_cos_beta();
        let inv_h2 = T::ONE / er.h2;
        let d_re = er.r_e * cb * cb * ray.sin * ray.cos * inv_h2;
        let d_z = -(sa * cb) * er.sin_chi * sb.abs() * inv_h2;
        let d_den = d_rc + d_re - T::TWO * xe * ray.sin;
        let d_gap = (T::TWO * z_e * d_z - gap * d_den) / den;
        let curvature = T::HALF * (d_gap * sum + gap * (d_rc + d_re));
        (area, density, Some(curvature))
    }

    /// Lune only: the lune sector A_r(θ), θ ≤ φ_l (see `lune_part_eval`).
    #[inline]
    fn lune_part_area(&self, ray: Ray<T>) -> T {
        self.lune_part_eval(ray).0
    }

    /// Ellipse + lune: A_rC as a function of the polar angle ψ (about the
    /// origin) of the ray's point on the unit circle, with its first two
    /// derivatives, from sin ψ and cos ψ. The sector from the ellipse centre
    /// is the disk's sector ψ/2 less the triangle ½ x_e sin ψ (§5), so
    /// A = ½(ψ − x_e sin ψ) = ½[(ψ − sin ψ) + (1 − x_e) sin ψ],
    /// dA/dψ = ½(1 − x_e cos ψ) = ½[(1 − x_e) + x_e (1 − cos ψ)] and
    /// d²A/dψ² = ½ x_e sin ψ: sums of non-negative terms, with ψ − sin ψ by
    /// its series below 1 ([`x_minus_sin`]) and 1 − cos ψ = sin²ψ/(1 + cos ψ).
    #[inline]
    fn circle_angle_eval(&self, psi: T, sp: T, cp: T) -> (T, T, Option<T>) {
        let xe = self.cap.ellipse().centre_x;
        let omx = self.cap.one_minus_xe();
        let psi_minus_sin = if psi < T::ONE {
            x_minus_sin(psi)
        } else {
            psi - sp
        };
        let vers = sp * sp / (T::ONE + cp);
        (
            T::HALF * (psi_minus_sin + omx * sp),
            T::HALF * (omx + xe * vers),
            Some(T::HALF * xe * sp),
        )
    }

    /// The ray from the ellipse centre to the point (cos ψ, sin ψ) of the
    /// unit circle (§5): r_C = |(cos ψ − x_e, sin ψ)|, with
    /// cos ψ − x_e = (1 − x_e) − sin²ψ/(1 + cos ψ) (≥ 0 on the lune part,
    /// θ ≤ φ_l ≤ π/2; clamped), and sqrt(1 − x_e² sin²θ) = r_C + x_e cos θ.
    #[inline]
    fn ray_to_circle_point(&self, sp: T, cp: T) -> Ray<T> {
        let xe = self.cap.ellipse().centre_x;
        let dx = (self.cap.one_minus_xe() - sp * sp / (T::ONE + cp)).max(T::ZERO);
        let r_c = dx.hypot_fast(sp);
        if !(r_c > T::ZERO) {
            return Ray {
                sin: T::ZERO,
                cos: T::ONE,
                r_c: T::ZERO,
                root: T::ONE,
            };
        }
        let cos = dx / r_c;
        Ray {
            sin: sp / r_c,
            cos,
            r_c,
            root: r_c + xe * cos,
        }
    }

    /// Ellipse + lune: the ray of the lune part (θ ≤ φ_l) whose sector A_rC
    /// is `target`, found in the circle point's polar angle ψ ∈ [0, ψ_l]:
    /// ψ − x_e sin ψ = 2 · target is Kepler's equation (eccentricity x_e),
    /// whose area function is smooth and cheap (one sin/cos, no ray per
    /// evaluation; see `circle_angle_eval`). First guess (§6): the cubic
    /// (1 − x_e) ψ + x_e ψ³/6 = m of the series, solved by Cardano's formula
    /// in the cancellation-free form ψ = q/(w² + p/3 + p²/(9w²)),
    /// w³ = q/2 + sqrt(q²/4 + p³/27), p = 6(1 − x_e)/x_e, q = 6m/x_e
    /// (m/(1 − x_e) where x_e < 10⁻³, almost linear), then one Newton step on
    /// the series to ψ⁷. Halley steps follow, stopped at the area's rounding
    /// floor; the root's sine and cosine are the last evaluation's, rotated.
    fn solve_circle_angle(&self, plan: &EllipseLunePlan<T>, target: T) -> (Ray<T>, u32, bool) {
        let xe = self.cap.ellipse().centre_x;
        let omx = self.cap.one_minus_xe();
        let m = T::TWO * target.max(T::ZERO);
        let guess = kepler_guess(m, omx, xe).clamp_to(T::ZERO, plan.psi_max);
        let mut last = (T::ZERO, T::ZERO, T::ONE);
        let root = solve_monotone_to_floor(
            self.options,
            |psi| {
                let (sp, cp) = psi.sin_cos();
                last = (psi, sp, cp);
                self.circle_angle_eval(psi, sp, cp)
            },
            target,
            T::ZERO,
            plan.psi_max,
            guess,
            self.options.floor(plan.k),
        );
        let (sp, cp) = rotate_small(last, root.x).unwrap_or_else(|| root.x.sin_cos());
        (
            self.ray_to_circle_point(sp, cp),
            root.iterations,
            root.converged,
        )
    }

    /// The ray θ ∈ [0, φ_l] of a lune at which its sector is `target` (§6),
    /// as follows.
    ///
    /// The unknown is θ up to π/4 and beyond it x = Θ_l − Θ, the tip
    /// chart's angle from the tip (`tip_eval`): a small cap's lune spans
    /// ~α² in x and ~α in y, so in θ nearly all of its area lies within ~α
    /// of π/2 (finer than the spacing of f32 numbers near π/2 for the
    /// tiniest), while in Θ, with x scaled by 1/κ, it spreads over the
    /// chart; turned from the tip, the ray keeps its distance from π/2 near
    /// it and its sine and cosine their relative precision. Steps are
    /// Halley's where the curvature is known
    /// (see `lune_part_eval`), and the search stops at the area's rounding
    /// floor. First guesses (§6): a lune that ends within the θ-chart closes
    /// like (φ_l − θ)³, and [`cubic_end_guess`] inverts that; otherwise the
    /// θ-chart's area is odd in θ and [`odd_quintic_guess`] matches its
    /// slopes at both ends and its third derivative at 0 (from
    /// A ≈ d₀ θ + c θ² through the chart's end). In the
    /// tip chart x is interpolated in the cube root of the remaining area,
    /// through four set-up knots with their slopes ([`TipKnots`]).
    fn solve_lune(&self, plan: &LunePlan<T>, target: T) -> (Ray<T>, u32, bool) {
        let quarter = T::FRAC_PI_2 * T::HALF;
        let total = self.cap.projected_solid_angle() * T::HALF;
        let theta_max = plan.tangency.theta_max;
        let (hi, guess) = match plan.chart {
            LuneChart::Chi(cs) => return self.solve_chi(target, &cs),
            LuneChart::Theta { shape } => {
                let frac = if total > T::ZERO {
                    (target / total).clamp01()
                } else {
                    T::ZERO
                };
                (theta_max, theta_max * cubic_end_guess(frac, shape))
            }
            LuneChart::ThetaAndTip(tt) => match tt.tip {
                Some(tip) if !(target <= tt.area_quarter) => {
                    return self.solve_tip(&tip, total, tt.area_quarter, target)
                }
                _ => {
                    let top = tt.area_quarter;
                    let frac = if top > T::ZERO {
                        (target / top).clamp01()
                    } else {
                        T::ZERO
                    };
                    // The odd quartic through the chart's end with both
                    // slopes, from A ≈ d₀ θ + c θ² through (π/4, top).
                    let start = quadratic_guess(tt.density_at_0, top, quarter, target);
                    let guess = odd_quintic_guess(frac, tt.theta_model, start / quarter) * quarter;
                    (quarter, guess)
                }
            },
        };
        let mut last = None;
        let root = solve_monotone_to_floor(
            self.options,
            |th| {
                let ray = self.ray(th);
                last = Some((th, ray));
                self.lune_part_eval(ray)
            },
            target,
            T::ZERO,
            hi,
            guess,
            self.options.floor(total),
        );
        let ray = match last {
            Some((th, ray)) if th == root.x => ray,
            _ => self.ray(root.x),
        };
        (ray, root.iterations, root.converged)
    }

    /// A lune's ray beyond θ = π/4, searched in the tip chart's
    /// x = Θ_l − Θ (§13) from the knots' first guess: `total` is the lune
    /// part's area and `quarter_area` its part up to π/4.
    fn solve_tip(
        &self,
        tip: &TipChart<T>,
        total: T,
        quarter_area: T,
        target: T,
    ) -> (Ray<T>, u32, bool) {
        let span = total - quarter_area;
        // Area beyond the ray, from the tip x = 0.
        let rest = (total - target).max(T::ZERO);
        // Closes like x³: x is smooth in q = f^(1/3).
        let q = if span > T::ZERO {
            (rest / span).clamp01().cbrt()
        } else {
            T::ZERO
        };
        let guess = tip.knots.guess(q);
        let mut last = None;
        // In x the area decreases: the search is on −A (dA/dx = −dA/dΘ).
        let root = solve_monotone_to_floor(
            self.options,
            |x| {
                let ((a, d, dd), ray) = self.tip_eval(&tip.frame, x);
                last = Some((x, ray));
                (-a, d, dd.map(|v| -v))
            },
            -target,
            T::ZERO,
            tip.width,
            guess,
            self.options.floor(total),
        );
        let ray = match last {
            Some((x, ray)) if x == root.x => ray,
            _ => self
                .tip_ray(&tip.frame, root.x)
                .map_or_else(|| self.ray_sc(T::ZERO, T::ONE), |r| r.0),
        };
        (ray, root.iterations, root.converged)
    }

    /// Lune only: A_r(θ) = A_rC(θ) − A_rE(θ) where that difference is well
    /// conditioned. For thin lunes (§9) the sector is cut into pieces that
    /// are computed without forming the difference: the ray meets the ellipse
    /// at height y_E = r_E sin θ and the circle at y_C = r_C sin θ; every lune
    /// point below y_E lies before the ray and every point above y_C after it,
    /// so
    ///
    /// A_r(θ) = A_par(y_E) + ∫_{y_E}^{y_C} (x_max(y) − x_ray(y)) dy,
    ///
    /// with A_par the parallel map's partial area (integrated chord, see
    /// [`Cap`]) and, writing h = y_C − y_E = (r_C − r_E) sin θ,
    /// x_max(y) − x_ray(y) = (y_C − y)[(y_C + y)/(ρ(y) + ρ_C) + cot θ]:
    /// the integral is ½ (r_C − r_E)² sin θ cos θ plus
    /// h² ∫₀¹ v (2 y_C − h v)/(ρ(y_C − h v) + ρ_C) dv (4-point Gauss–Legendre;
    /// the integrand is a low-degree smooth function on a short interval).
    fn lune_sector(&self, ray: Ray<T>, er: EllipseRay<T>, gap: T) -> T {
        if self.cap.lune_method() == LuneMethod::Closed {
            let e = self.cap.ellipse();
            let chi = er.num.atan2(er.den);
            return (self.circle_sector(ray) - T::HALF * e.semi_x * e.semi_y * chi).max(T::ZERO);
        }
        let (sa, _) = self.cap.sin_cos_alpha();
        let r_e = er.r_e;
        let y_e = (r_e * ray.sin).min(sa);
        let h = gap * ray.sin;
        let y_c = y_e + h;
        let rho_c = ((T::ONE - y_c) * (T::ONE + y_c)).sqrt_pos();
        // φ_e = asin(y_e / sin α): by the polynomial of `asin_minus_x` where
        // y_e ≤ ½ sin α (no arctangent), else as atan2(y_e, sqrt(sin²α − y_e²)).
        let ratio = if sa > T::ZERO { y_e / sa } else { T::ZERO };
        let phi_e = if ratio <= T::HALF {
            ratio + asin_minus_x(ratio, ((T::ONE - ratio) * (T::ONE + ratio)).sqrt_pos())
        } else {
            y_e.atan2(((sa - y_e) * (sa + y_e)).sqrt_pos())
        };
        let base = self.cap.lune_area_below(phi_e);
        let wedge = integrate_4(T::ZERO, T::ONE, |v| {
            let y = y_c - h * v;
            let rho = ((T::ONE - y) * (T::ONE + y)).sqrt_pos();
            v * (T::TWO * y_c - h * v) / (rho + rho_c)
        });
        base + h * h * wedge + T::HALF * gap * gap * ray.sin * ray.cos
    }

    /// Partial area A_r(θ) of the upper half of the region between the ray
    /// at angle 0 and the ray at θ (the table of MATH.md §5).
    pub fn partial_area(&self, theta: T) -> T {
        let e = self.cap.ellipse();
        let axay = e.semi_x * e.semi_y;
        match self.plan {
            Plan::Hidden => T::ZERO,
            Plan::Full => T::HALF * axay * self.chi(self.ray(theta)),
            Plan::EllipseAndLune(plan) => {
                if theta <= plan.tangency.theta_max {
                    self.circle_sector(self.ray(theta))
                } else {
                    let chi = self.chi(self.ray(theta));
                    plan.k + T::HALF * axay * (chi - self.cap.phi_u()).max(T::ZERO)
                }
            }
            Plan::Lune(plan) => self.lune_part_area(self.ray(theta.min(plan.tangency.theta_max))),
        }
    }

    /// A point inside the ellipse at ellipse-polar (χ, r' = sqrt(s)) for a cap
    /// with β ≥ 0, with z² = z_d² + sin²α (1 − s) where z_d = cos α sin β −
    /// sin α cos β r' cos χ is the height of the point of the boundary disk
    /// (the plane of the cap's boundary circle) above it; z_d is formed from
    /// non-negative terms: for a full cap z_d = sin(β − α) + sin α cos β
    /// (1 − r' cos χ), else for cos χ > 0 z_d = sin α cos β [(cos φ_u − cos χ)
    /// + cos χ (1 − r')].
    fn ellipse_point(
        &self,
        sin_chi: T,
        cos_chi: T,
        one_minus_cos_chi: T,
        s: T,
        sign: T,
    ) -> Vec3<T> {
        let e = self.cap.ellipse();
        let (sa, ca) = self.cap.sin_cos_alpha();
        let (sb, cb) = self.cap.sin_cos_beta();
        let rp = s.sqrt();
        let one_minus_rp = (T::ONE - s) / (T::ONE + rp);
        let zd = if self.cap.visibility() == Visibility::Full {
            let one_minus_rc = one_minus_rp + rp * one_minus_cos_chi;
            (-self.cap.sin_diff()).max(T::ZERO) + sa * cb * one_minus_rc
        } else if cos_chi <= T::ZERO {
            ca * sb - sa * cb * rp * cos_chi
        } else {
            let pu = self.cap.phi_u();
            let chi = sin_chi.atan2(cos_chi);
            let gap = T::TWO * ((chi + pu) * T::HALF).sin() * ((chi - pu) * T::HALF).sin();
            sa * cb * (gap.max(T::ZERO) + cos_chi * one_minus_rp)
        };
        let z = (zd * zd + sa * sa * (T::ONE - s)).sqrt_pos();
        Vec3::new(
            e.centre_x + e.semi_x * rp * cos_chi,
            (e.semi_y * rp * sin_chi).copysign(sign),
            z,
        )
    }

    /// A point on the ray at distance r = sqrt(r_min² + s (r_max² − r_min²))
    /// from the ellipse centre, where r_max = r_C, given r_C − r (computed by
    /// the caller without cancellation): z² = (r_C − r)(r_C + r + 2 x_e cos θ),
    /// from |p(r_C)| = 1.
    fn ray_point(&self, ray: Ray<T>, r: T, rc_minus_r: T, sign: T) -> Vec3<T> {
        let xe = self.cap.ellipse().centre_x;
        let z = (rc_minus_r.max(T::ZERO) * (ray.r_c + r + T::TWO * xe * ray.cos)).sqrt_pos();
        Vec3::new(xe + r * ray.cos, (r * ray.sin).copysign(sign), z)
    }
}

impl<T: Scalar> Sampler<T> for RadialMap<T> {
    /// t' = 2t − 1; θ = sign(t') A_r⁻¹(|t'| F/2); r² = (1 − s) r_min² + s r_max²
    /// (§5). Full cap: θ' = π t', r' = sqrt(s), closed form.
    fn sample(&self, u: [T; 2]) -> Option<Sample<T>> {
        let s = u[0].clamp01();
        let t = u[1].clamp01();
        let tp = T::TWO * t - T::ONE;
        let g = tp.abs();
        let half_f = self.cap.projected_solid_angle() * T::HALF;
        let e = self.cap.ellipse();
        let axay = e.semi_x * e.semi_y;
        let done = |direction, iterations, converged| {
            Some(Sample {
                direction,
                iterations,
                converged,
            })
        };
        match self.plan {
            Plan::Hidden => None,
            Plan::Full => {
                // χ = π g, with sin χ taken from the complement near π.
                let one_minus_g = T::TWO * t.min(T::ONE - t);
                let (sin_chi, cos_chi, omc) = if g <= T::HALF {
                    let (sc, cc) = (T::PI * g).sin_cos();
                    (sc, cc, sc * sc / (T::ONE + cc))
                } else {
                    let (sc, cc) = (T::PI * one_minus_g).sin_cos();
                    (sc, -cc, T::ONE + cc)
                };
                done(self.ellipse_point(sin_chi, cos_chi, omc, s, tp), 0, true)
            }
            Plan::EllipseAndLune(plan) => {
                let target = g * half_f;
                if target <= plan.k || !(axay > T::ZERO) {
                    let (ray, it, ok) = self.solve_circle_angle(&plan, target);
                    let rs = s.sqrt();
                    let r = rs * ray.r_c;
                    let rc_minus_r = ray.r_c * (T::ONE - s) / (T::ONE + rs);
                    done(self.ray_point(ray, r, rc_minus_r, tp), it, ok)
                } else {
                    // Area past the ray, measured from the end (χ = π) with
                    // 1 − |t'| = 2 min(t, 1 − t), exact: F/2 − target =
                    // (1 − |t'|) F/2 = ½ a_x a_y (π − χ). Subtracting from
                    // K instead would lose the digits of a small ellipse.
                    let pu = self.cap.phi_u();
                    let one_minus_g = T::TWO * t.min(T::ONE - t);
                    let zeta = (one_minus_g * self.cap.projected_solid_angle() / axay)
                        .clamp_to(T::ZERO, T::PI - pu);
                    // χ = π − ζ.
                    let (sz, cz) = zeta.sin_cos();
                    let (sc, cc) = (sz, -cz);
                    let omc = if cc >= T::ZERO {
                        sc * sc / (T::ONE + cc)
                    } else {
                        T::ONE + cz
                    };
                    done(self.ellipse_point(sc, cc, omc, s, tp), 0, true)
                }
            }
            Plan::Lune(plan) => {
                let target = g * half_f;
                let (ray, it, ok) = self.solve_lune(&plan, target);
                let er = self.ellipse_ray(ray);
                let r_e = er.r_e;
                let span = self.lune_gap(ray, er) * (ray.r_c + r_e); // r_C² − r_E²
                let r = (r_e * r_e + s * span).sqrt_pos();
                let rc_minus_r = (T::ONE - s) * span / (ray.r_c + r);
                done(self.ray_point(ray, r, rc_minus_r, tp), it, ok)
            }
        }
    }

    /// cos θ / F inside the visible cap, 0 elsewhere (§2).
    fn pdf(&self, direction: Vec3<T>) -> T {
        self.cap.projected_map_pdf(direction)
    }

    /// θ = atan2(y, x − x_e), t = ½ + sign(y) A_r(|θ|)/F,
    /// s = (r² − r_min²)/(r_max² − r_min²) (§5); inside the ellipse s = r'²
    /// and χ directly; in the lune 1 − s from the direction's z.
    fn invert(&self, direction: Vec3<T>) -> Option<[T; 2]> {
        if self.plan == Plan::Hidden || !direction.is_finite() {
            return None;
        }
        let e = self.cap.ellipse();
        let axay = e.semi_x * e.semi_y;
        let ay = direction.y.abs();
        // x − x_e = (1 − x_e) − (1 − x) with 1 − x = (y² + z²)/(1 + x): the
        // direction's accurate small components carry it when x ≈ 1.
        let dx = if direction.x > T::HALF {
            let z = direction.z;
            self.cap.one_minus_xe() - (ay * ay + z * z) / (T::ONE + direction.x)
        } else {
            direction.x - e.centre_x
        };
        let theta = ay.atan2(dx);
        let r = dx.hypot(ay);
        // The ray through the direction, from its sine and cosine (not from
        // θ), clamped to the lune part's last ray.
        let lune_ray = |tangency: TangencyRay<T>| {
            if theta > tangency.theta_max || !(r > T::ZERO) {
                let (s, c) = tangency.theta_max_complement.sin_cos();
                self.ray_sc(c, s)
            } else {
                self.ray_sc(ay / r, dx / r)
            }
        };
        let ellipse_polar = || {
            let u = dx / e.semi_x;
            let v = ay / e.semi_y;
            (v.atan2(u), u * u + v * v)
        };
        let (area, s) = match self.plan {
            Plan::Hidden | Plan::Full => {
                let (chi, s) = ellipse_polar();
                (T::HALF * axay * chi, s)
            }
            Plan::EllipseAndLune(plan) if theta > plan.tangency.theta_max && axay > T::ZERO => {
                let (chi, s) = ellipse_polar();
                (
                    plan.k + T::HALF * axay * (chi - self.cap.phi_u()).max(T::ZERO),
                    s,
                )
            }
            Plan::EllipseAndLune(plan) => {
                let ray = lune_ray(plan.tangency);
                let q = r / ray.r_c;
                (self.circle_sector(ray), q * q)
            }
            Plan::Lune(plan) => {
                let ray = lune_ray(plan.tangency);
                let er = self.ellipse_ray(ray);
                let r_e = er.r_e;
                let gap = self.lune_gap(ray, er);
                let span = gap * (ray.r_c + r_e);
                let z = direction.z.max(T::ZERO);
                let xe = e.centre_x;
                let denom = (ray.r_c + r + T::TWO * xe * ray.cos) * span;
                let s = if denom > T::ZERO {
                    T::ONE - (ray.r_c + r) * z * z / denom
                } else {
                    T::HALF
                };
                (self.lune_sector(ray, er, gap), s)
            }
        };
        let f = self.cap.projected_solid_angle();
        let a = area / f;
        let t = if direction.y.is_sign_negative() {
            T::HALF - a
        } else {
            T::HALF + a
        };
        Some([s.clamp01(), t.clamp01()])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The plan's parts the tests look into.
    impl<T: Scalar> RadialMap<T> {
        fn theta_max(&self) -> T {
            match self.plan {
                Plan::EllipseAndLune(p) => p.tangency.theta_max,
                Plan::Lune(p) => p.tangency.theta_max,
                _ => T::ZERO,
            }
        }
        fn chi_series(&self) -> Option<ChiSeries<T>> {
            match self.plan {
                Plan::Lune(LunePlan {
                    chart: LuneChart::Chi(cs),
                    ..
                }) => Some(cs),
                _ => None,
            }
        }
        fn theta_and_tip(&self) -> Option<ThetaAndTip<T>> {
            match self.plan {
                Plan::Lune(LunePlan {
                    chart: LuneChart::ThetaAndTip(tt),
                    ..
                }) => Some(tt),
                _ => None,
            }
        }
    }

    /// Ellipse + lune: the sector as a function of the circle point's polar
    /// angle ψ against the ray-angle form of §5 (`circle_sector`, an
    /// independent expression: asin of the hit point's height), and its
    /// derivatives against central differences.
    #[test]
    fn circle_angle_area_matches_the_ray_sector() {
        for &(a, b) in &[
            (0.3f64, 0.1),
            (1.2, 0.4),
            (0.01, 0.005),
            (1.5, 0.01),
            (0.5, 0.499),
        ] {
            let m = RadialMap::new(Cap::from_angles(a, b).unwrap());
            let xe = m.cap.ellipse().centre_x;
            for k in 1..20 {
                let th = m.theta_max() * k as f64 / 20.0;
                let ray = m.ray(th);
                let psi = (ray.r_c * ray.sin).atan2(xe + ray.r_c * ray.cos);
                let (sp, cp) = psi.sin_cos();
                let (area, d, dd) = m.circle_angle_eval(psi, sp, cp);
                let truth = m.circle_sector(ray);
                assert!(
                    (area - truth).abs() <= 1e-13 * truth,
                    "{a} {b} {th}: {area} {truth}"
                );
                // The ray back from the circle point.
                let back = m.ray_to_circle_point(sp, cp);
                assert!(
                    (back.sin - ray.sin).abs() < 1e-12
                        && (back.r_c - ray.r_c).abs() < 1e-12 * ray.r_c
                );
                let h = 1e-6 * psi;
                let at = |x: f64| {
                    let (s, c) = x.sin_cos();
                    m.circle_angle_eval(x, s, c)
                };
                let fd = (at(psi + h).0 - at(psi - h).0) / (2.0 * h);
                // A longer step for the curvature: d is nearly constant on
                // tiny caps, and its rounding would swamp a short one.
                let h2 = 1e-3 * psi;
                let fdd = (at(psi + h2).1 - at(psi - h2).1) / (2.0 * h2);
                assert!((fd - d).abs() <= 1e-7 * d, "{a} {b} {psi}: {fd} {d}");
                assert!(
                    (fdd - dd.unwrap()).abs() <= 1e-6 * fdd.abs().max(d),
                    "{a} {b} {psi}"
                );
            }
        }
    }

    /// The tip chart's knots of a lune: in increasing distance x = Θ_l − Θ
    /// from the tip inside the chart (Θ_q < Θ < Θ_l), each with the q of its
    /// own Θ (the remaining-area fraction recomputed through `partial_area`
    /// at the ray's θ = atan2(sin Θ, κ cos Θ): the insertion kept each
    /// knot's values together), and spread over the area: after four cuts
    /// no interval between neighbours holds more than half of it, for caps
    /// from α = 10⁻⁸ to 1.3 (in θ a small cap's area sat within ~α of the
    /// tip, and all four cuts went to the tip's interval).
    fn check_tip_knots<T: Scalar>(tol: f64) -> f64 {
        let mut worst_share = 0.0f64;
        for a in [1e-8, 1e-4, 1e-2, 0.1, 0.3, 0.5, 0.9, 1.3] {
            for rel in [-0.015, -0.06, -0.15, -0.5, -0.9] {
                let cap = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(a * rel)).unwrap();
                let m = RadialMap::new(cap);
                let quarter = T::FRAC_PI_2 * T::HALF;
                // (A lune with a series in χ has no tip chart.)
                if !(m.theta_max() > quarter) || m.chi_series().is_some() {
                    continue;
                }
                let tt = m.theta_and_tip().unwrap();
                let chart = tt.tip.unwrap();
                let (sl, cl) = chart.frame.sin_cos;
                let tip = sl.to_f64().atan2(cl.to_f64());
                let kappa = chart.frame.kappa.to_f64();
                let start = tip - chart.width.to_f64();
                let total = (cap.projected_solid_angle() * T::HALF).to_f64();
                let span = total - tt.area_quarter.to_f64();
                let mut prev = (0.0f64, 0.0f64);
                for (x, q) in chart.knots.knots().map(|(x, q)| (x.to_f64(), q.to_f64())) {
                    let big_theta = tip - x;
                    assert!(x > prev.0 && big_theta > start, "{a} {rel}: {x}");
                    assert!(q >= prev.1 && q <= 1.0, "{a} {rel}: {q}");
                    let theta = T::from_f64(big_theta.sin().atan2(kappa * big_theta.cos()));
                    let rest = (total - m.partial_area(theta).to_f64()) / span;
                    let q_again = rest.clamp(0.0, 1.0).cbrt();
                    // θ near π/2 resolves the lune (π/2 − θ ~ α) only to ~ε/α.
                    let tol = tol.max(8.0 * T::EPSILON.to_f64() / a);
                    assert!(
                        (q - q_again).abs() <= tol,
                        "{a} {rel} {big_theta}: {q} {q_again}"
                    );
                    worst_share = worst_share.max(q * q * q - prev.1 * prev.1 * prev.1);
                    prev = (x, q);
                }
                worst_share = worst_share.max(1.0 - prev.1 * prev.1 * prev.1);
            }
        }
        worst_share
    }

    #[test]
    fn tip_knots_are_ordered_consistent_and_spread() {
        for (name, share) in [
            ("f64", check_tip_knots::<f64>(1e-9)),
            ("f32", check_tip_knots::<f32>(2e-3)),
        ] {
            assert!(
                share <= 0.5,
                "{name}: an interval holds {share} of the area"
            );
        }
    }

    /// The Kepler first guess against bisection of ψ − e sin ψ = m, over
    /// eccentricities from 0 to 1 − 10⁻⁹ and ψ ∈ (0, π/2].
    #[test]
    fn kepler_guess_is_close() {
        let mut worst = 0.0f64;
        for &e in &[0.0f64, 5e-4, 0.3, 0.7, 0.9, 0.99, 0.9999, 1.0 - 1e-9] {
            for k in 1..=400 {
                let psi = core::f64::consts::FRAC_PI_2 * k as f64 / 400.0;
                let m = psi - e * psi.sin();
                let g = kepler_guess(m, 1.0 - e, e);
                worst = worst.max((g - psi).abs() / psi);
            }
        }
        assert!(worst < 2e-3, "{worst}");
    }

    /// dA/dθ and d²A/dθ² of the lune part against central differences of
    /// the area and of the density (an independent check of the closed forms).
    #[test]
    fn lune_part_derivatives_match_finite_differences() {
        for &(a, b) in &[
            (0.7f64, -0.4786),
            (0.5, -0.2),
            (1.0, -0.3),
            // Thin lunes (§9: quadrature and series), whose curvature is
            // formed without the difference r_C r_C' − r_E r_E'.
            (0.3, -0.2999),
            (0.05, -0.04995),
            (1.2, -1.1999),
        ] {
            let m = RadialMap::new(Cap::from_angles(a, b).unwrap());
            assert!(m.lune_part_eval(m.ray(0.5 * m.theta_max())).2.is_some());
            let hi = m.theta_max();
            for k in 1..10 {
                let th = hi * k as f64 / 10.0;
                let h = 1e-5 * hi;
                let (_, d, dd) = m.lune_part_eval(m.ray(th));
                let (ap, dp, _) = m.lune_part_eval(m.ray(th + h));
                let (am, dm, _) = m.lune_part_eval(m.ray(th - h));
                let fd = (ap - am) / (2.0 * h);
                assert!(
                    (fd - d).abs() <= 1e-7 * d.abs() + 1e-14,
                    "{a} {b} {th}: {fd} {d}"
                );
                if let Some(dd) = dd {
                    let fdd = (dp - dm) / (2.0 * h);
                    assert!(
                        (fdd - dd).abs() <= 1e-5 * fdd.abs().max(d) + 1e-12,
                        "{a} {b} {th}: {fdd} {dd}"
                    );
                }
            }
        }
    }

    /// The tip chart's derivatives in Θ (chain rule through tan Θ = κ tan θ)
    /// against central differences of its own area in x = Θ_l − Θ, and its
    /// ray against θ = atan2(sin Θ, κ cos Θ) with Θ = Θ_l − x formed in f64
    /// from the set-up's tip angle.
    #[test]
    fn tip_chart_derivatives_and_rays_match() {
        for &(a, b) in &[
            (0.7f64, -0.1),
            (0.5, -0.2),
            (1.0, -0.3),
            (0.05, -0.01),
            (1e-4, -3e-5),
            (1e-7, -5e-8),
        ] {
            let m = RadialMap::new(Cap::from_angles(a, b).unwrap());
            let chart = m.theta_and_tip().and_then(|tt| tt.tip);
            let chart = chart.unwrap_or_else(|| panic!("no tip chart: {a} {b}"));
            let w = chart.width;
            let (sl, cl) = chart.frame.sin_cos;
            let theta_l = sl.atan2(cl);
            for k in 1..10 {
                let x = w * k as f64 / 10.0;
                let h = 1e-5 * w;
                let ((area, d, dd), ray) = m.tip_eval(&chart.frame, x);
                let ((ap, dp, _), _) = m.tip_eval(&chart.frame, x + h);
                let ((am, dm, _), _) = m.tip_eval(&chart.frame, x - h);
                // dA/dx = −dA/dΘ, d²A/dx² = d²A/dΘ².
                let fd = -(ap - am) / (2.0 * h);
                assert!(
                    (fd - d).abs() <= 1e-6 * d.abs() + 1e-12 * area,
                    "{a} {b} {x}: {fd} {d}"
                );
                let fdd = (dp - dm) / (-2.0 * h);
                let dd = dd.unwrap();
                assert!(
                    (fdd - dd).abs() <= 1e-4 * fdd.abs().max(d / w) + 1e-12 * area,
                    "{a} {b} {x}: {fdd} {dd}"
                );
                let big_theta = theta_l - x;
                let theta = big_theta.sin().atan2(chart.frame.kappa * big_theta.cos());
                assert!(
                    (ray.sin.atan2(ray.cos) - theta).abs() <= 1e-12,
                    "{a} {b} {x}"
                );
            }
        }
    }

    /// The θ-chart model's third derivative, A_r‴(0) (a closed form at
    /// set-up), against a central second difference of the independent
    /// A_r'(θ) = ½ (r_C² − r_E²), with r_C = sqrt(1 − x_e² sin²θ) − x_e cos θ
    /// and r_E = a_x / sqrt(cos²θ + sin²β sin²θ) (the ray's distances to the
    /// circle and the ellipse).
    #[test]
    fn theta_model_has_the_lunes_third_derivative() {
        for &(a, b) in &[
            (0.7f64, -0.2),
            (0.3, -0.1),
            (0.1, -0.05),
            (1.2, -0.6),
            (0.5, -0.45),
        ] {
            let m = RadialMap::new(Cap::from_angles(a, b).unwrap());
            assert!(m.theta_max() > core::f64::consts::FRAC_PI_4, "{a} {b}");
            let (xe, ax, sb) = (a.cos() * b.cos(), a.sin() * b.sin().abs(), b.sin());
            let density = |t: f64| {
                let rc = (1.0 - xe * xe * t.sin().powi(2)).sqrt() - xe * t.cos();
                let re = ax / (t.cos().powi(2) + sb * sb * t.sin().powi(2)).sqrt();
                0.5 * (rc * rc - re * re)
            };
            let h = 1e-3;
            let truth = (density(h) - 2.0 * density(0.0) + density(-h)) / (h * h);
            let quarter = core::f64::consts::FRAC_PI_4;
            let tt = m.theta_and_tip().unwrap();
            let c3 = tt.theta_model[1];
            let model = 6.0 * c3 * tt.area_quarter / quarter.powi(3);
            assert!(
                (model - truth).abs() <= 1e-5 * truth.abs(),
                "{a} {b}: {model} {truth}"
            );
        }
    }

    /// The χ series of a thin f32 lune (`fit_chi_series`) is kept where
    /// |β| ≥ 0.65 α, and its sector matches the f64 map's, which is formed
    /// independently of any series (the circle and ellipse pieces of
    /// `lune_sector` in θ), at the ray of each χ, within 4 f32 ulps of the
    /// lune part's area (the search's own stopping floor, 4ε of the total;
    /// measured up to 2.8e-7, at the acceptance edge β = −0.65α).
    #[test]
    fn chi_series_matches_the_lune_sector() {
        let mut worst = 0.0f64;
        for a in [1e-3, 0.01, 0.1, 0.4, 0.9, 1.3, 1.55] {
            for rel in [-0.65, -0.8, -0.95, -0.999, -0.99999] {
                let b = a * rel;
                let m = RadialMap::new(Cap::<f32>::from_angles(a as f32, b as f32).unwrap());
                let cs = m.chi_series().unwrap();
                assert!(RadialMap::new(Cap::<f64>::from_angles(a, b).unwrap())
                    .chi_series()
                    .is_none());
                // The f64 map of the same (rounded) angles.
                let cap64 = Cap::<f64>::from_angles(a as f32 as f64, b as f32 as f64).unwrap();
                let m64 = RadialMap::new(cap64);
                let total = cap64.projected_solid_angle() / 2.0;
                let pu = cap64.phi_u();
                let sb = cap64.sin_cos_beta().0.abs();
                for k in 0..=16 {
                    let chi = pu * k as f64 / 16.0;
                    let theta = (chi.sin()).atan2(sb * chi.cos());
                    let truth = m64.partial_area(theta);
                    let x = (chi as f32) * cs.scale - 1.0;
                    let got = (cs.series.eval(x).0 / cs.scale) as f64;
                    let err = (got - truth).abs() / total;
                    worst = worst.max(err);
                    assert!(
                        err <= 4.0 * f32::EPSILON as f64,
                        "{a} {b} χ={chi}: {got} {truth} ({err:e})"
                    );
                }
            }
        }
        assert!(worst > 0.0);
    }
}
