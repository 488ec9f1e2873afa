//! The radial map (§5): t-isocurves are rays from the ellipse centre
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

use crate::geometry::{Cap, LuneMethod, Visibility};
use crate::geometry::{Frame, Vec3};
use crate::scalar::{is_f32_class, SQRT_IN_OWN_PASS};
use crate::solve::{
    cubic_end_guess, cubic_end_model, guess_cbrt, lune_end_guess, lune_end_model,
    odd_quintic_guess, odd_quintic_model, rotate_small, solve_monotone_to_floor, Evaluation, Root,
    RootOptions, Search,
};
use crate::special::{
    asin_minus_x, integrate_4, sin_cos_half_turn_f32, sin_cos_quadrant, sin_cos_quarter_turns,
    x_minus_sin, PrimitiveSeries,
};
use crate::warp::{in_batches, sample_one_by_one, Sample, Sampler, BATCH};
use crate::Scalar;

mod chi_series;
mod fitted_tip;
mod kepler;
mod lune_sector;
mod rays;
mod theta_chart;
mod tip_chart;

use chi_series::ChiSeries;
use fitted_tip::FittedTip;
use rays::{EllipseRay, Ray};
use tip_chart::{TipChart, TipFrame, WholeTipChart};

/// A batch's point in the lune part of an ellipse + lune
/// (`ellipse_lune_batch`): its place in the batch, its s and t', its
/// Kepler search (`Ok`) or root (`Err`), and the search's last
/// (ψ, sin ψ, cos ψ).
#[derive(Clone, Copy)]
struct CircleLane<T> {
    index: usize,
    s: T,
    tp: T,
    state: Result<Search<T>, Root<T>>,
    last: (T, T, T),
}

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
    /// A lune beyond θ = π/4 set up for one sample
    /// ([`RadialMap::for_single_sample`]): the tip chart over the whole
    /// lune, no evaluation at set-up (§13).
    LuneWholeTipChart,
    /// A lune beyond θ = π/4 in f32-class precision set up for many
    /// samples ([`RadialMap::for_many_samples`]): the tip chart over the
    /// whole lune, inverted by a polynomial fitted at set-up, no
    /// evaluation a sample (§13).
    LuneFittedTip,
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
/// φ_l, tan φ_l = P/(cos α sin²β) (§3, §5). (Its complement, which the
/// inverse needs, is formed there: [`RadialMap::tangency_complement`].)
#[derive(Clone, Copy, Debug, PartialEq)]
struct TangencyRay<T> {
    theta_max: T,
}

/// Ellipse + lune (§5, §14).
#[derive(Clone, Copy, Debug, PartialEq)]
struct EllipseLunePlan<T> {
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
    /// φ_l > π/4, set up for one sample: the tip chart over the whole lune.
    WholeTip(WholeTipChart<T>),
    /// φ_l > π/4, f32-class, set up for many samples: the tip chart over
    /// the whole lune with its fitted inverse.
    Fitted(FittedTip<T>),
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
        Self::with_set_up::<false, false>(cap)
    }

    /// The map of the cap of (α, β): `RadialMap::new(Cap::from_angles(alpha,
    /// beta)?)`, bit for bit, returned as itself (no `Result` around it)
    /// and, for a fully visible cap, with the cap's fields formed from the
    /// sines with the map's (§19, as [`crate::AutoMap::from_angles_or_hidden`]).
    /// For input [`Cap::from_angles`] refuses, the map of a hidden cap:
    /// [`Sampler::sample`] gives `None`.
    ///
    /// See also [`RadialMap::new`], for a cap built otherwise.
    #[inline(always)]
    #[must_use]
    pub fn from_angles_or_hidden(alpha: T, beta: T) -> Self {
        Cap::map_of_angles(alpha, beta, Self::new)
    }

    /// The map of a sphere light seen from a shading point, with the cap's
    /// local frame: `RadialMap::new` of [`Cap::from_sphere`]'s cap, and its frame,
    /// bit for bit, returned as themselves (§8, §19, as
    /// [`crate::AutoMap::from_sphere_or_hidden`]). For input
    /// [`Cap::from_sphere`] refuses, the map of a hidden cap and the world's
    /// axes.
    #[inline(always)]
    #[must_use]
    pub fn from_sphere_or_hidden(
        point: Vec3<T>,
        normal: Vec3<T>,
        centre: Vec3<T>,
        radius: T,
    ) -> (Self, Frame<T>) {
        Cap::map_of_sphere(point, normal, centre, radius, Self::new)
    }

    /// The map of a distant light seen from a surface, with the cap's local
    /// frame: `RadialMap::new` of [`Cap::from_distant`]'s cap, and its frame, bit
    /// for bit, returned as themselves (§8, §19, as
    /// [`crate::AutoMap::from_distant_or_hidden`]). For input
    /// [`Cap::from_distant`] refuses, the map of a hidden cap and the
    /// world's axes.
    #[inline(always)]
    #[must_use]
    pub fn from_distant_or_hidden(
        normal: Vec3<T>,
        direction: Vec3<T>,
        angular_radius: T,
    ) -> (Self, Frame<T>) {
        Cap::map_of_distant(normal, direction, angular_radius, Self::new)
    }

    /// Set-up for one or a few samples of this cap (a path tracer's case;
    /// cheaper than [`RadialMap::new`] below about eight samples): the plan
    /// of `new` without the tables that only pay over many samples. A lune
    /// beyond θ = π/4 is searched in the tip chart over the whole lune from a
    /// guess built from the lune's end data in closed form, with no
    /// evaluation at set-up ([`RadialPlan::LuneWholeTipChart`], §13), where
    /// `new` spends five evaluations (the tip chart's knots) or a χ series
    /// fit on it. Every other plan is `new`'s, and so are its samples, bit
    /// for bit. On those lunes the samples are the same map's within the
    /// search's tolerance (§6), at about 0.3 more evaluations a sample.
    ///
    /// See also [`RadialMap::new`], for many samples of one cap.
    #[inline(always)]
    #[must_use]
    pub fn for_single_sample(cap: Cap<T>) -> Self {
        Self::with_set_up::<true, false>(cap)
    }

    /// Set-up for many samples of this cap (an n × n set of 64 or more; it
    /// pays from about two dozen): the plan of `new`, except that a lune beyond
    /// θ = π/4 in f32-class precision is inverted by a polynomial fitted at
    /// set-up from twelve evaluations of its sector, so that a sample makes
    /// no evaluation ([`RadialPlan::LuneFittedTip`], §13), where `new`
    /// spends five evaluations at set-up and about one a sample. On those
    /// lunes the samples are the same map's within the fit's error (§13);
    /// every other plan is `new`'s, and so are its samples, bit for bit
    /// (f64 and wider types keep `new`'s plan throughout: the fit is not
    /// accurate to their rounding).
    ///
    /// See also [`RadialMap::new`] and [`RadialMap::for_single_sample`].
    #[inline(always)]
    #[must_use]
    pub fn for_many_samples(cap: Cap<T>) -> Self {
        Self::with_set_up::<false, true>(cap)
    }

    /// `new` (`SINGLE` and `MANY` false), `for_single_sample` (`SINGLE`) or
    /// `for_many_samples` (`MANY`): constants, so that a program that calls
    /// one links one set-up.
    #[inline(always)]
    fn with_set_up<const SINGLE: bool, const MANY: bool>(cap: Cap<T>) -> Self {
        // The plan is written in place: a partial cap's is set by
        // `set_up_lune_part` into the map (returning it by value would copy
        // the largest variant for every cap).
        let mut map = Self::with_plan(
            cap,
            match cap.visibility() {
                Visibility::Full => Plan::Full,
                _ => Plan::Hidden,
            },
        );
        if cap.is_partially_visible() {
            map.set_up_lune_part::<SINGLE, MANY>();
        }
        map
    }

    /// The map of `cap` with `plan`: 1 − x_e² = sin²α + cos²α sin²β and its
    /// square root, which every ray needs (§5), and the exact root options.
    #[inline(always)]
    fn with_plan(cap: Cap<T>, plan: Plan<T>) -> Self {
        let (sa, ca) = cap.sin_cos_alpha();
        let (sb, _) = cap.sin_cos_beta();
        let one_minus_xe2 = sa * sa + ca * ca * sb * sb;
        Self {
            cap,
            one_minus_xe2,
            sqrt_one_minus_xe2: one_minus_xe2.sqrt(),
            plan,
            options: RootOptions::default(),
        }
    }

    /// Which case and chart of §5 the constructor chose for this cap.
    #[inline]
    #[must_use]
    pub fn plan(&self) -> RadialPlan {
        match &self.plan {
            Plan::Hidden => RadialPlan::Hidden,
            Plan::Full => RadialPlan::Full,
            Plan::EllipseAndLune(_) => RadialPlan::EllipseAndLune,
            Plan::Lune(l) => match l.chart {
                LuneChart::Theta { .. } => RadialPlan::LuneTheta,
                LuneChart::ThetaAndTip(_) => RadialPlan::LuneThetaAndTip,
                LuneChart::Chi(_) => RadialPlan::LuneChiSeries,
                LuneChart::WholeTip(_) => RadialPlan::LuneWholeTipChart,
                LuneChart::Fitted(_) => RadialPlan::LuneFittedTip,
            },
        }
    }

    /// φ_l, the tangency ray's angle: tan φ_l = P / (cos α sin²β),
    /// P = cos β y_l (§3, §5). A lune's set-up keeps it (its charts end
    /// there); an ellipse + lune's samples, in ψ (§14), do not read it.
    fn tangency_angle(&self) -> T {
        let (_, ca) = self.cap.sin_cos_alpha();
        let (sb, _) = self.cap.sin_cos_beta();
        self.cap.tangency_p().atan2(ca * sb * sb)
    }

    /// π/2 − φ_l, the tangency ray's complement, as its own arctangent
    /// atan2(cos α sin²β, P) (not as a difference, which loses it where φ_l
    /// is near π/2: a small cap on the horizon) (§3, §5). Formed where the
    /// inverse needs it, not at set-up, which samples do not.
    fn tangency_complement(&self) -> T {
        let (_, ca) = self.cap.sin_cos_alpha();
        let (sb, _) = self.cap.sin_cos_beta();
        (ca * sb * sb).atan2(self.cap.tangency_p())
    }

    /// The partially visible cap's plan: for an ellipse + lune ψ_l and
    /// the area K of the lune sector; for a lune φ_l and its chart, with
    /// the slopes at the chart ends and the first-guess models
    /// of `solve_lune` (for one sample, `SINGLE`, no chart that needs
    /// evaluations at set-up; for many, `MANY`, the fitted inverse where
    /// it holds).
    #[inline(never)]
    fn set_up_lune_part<const SINGLE: bool, const MANY: bool>(&mut self) {
        let cap = &self.cap;
        let (_, ca) = cap.sin_cos_alpha();
        let (sb, _) = cap.sin_cos_beta();
        let p = cap.tangency_p();
        let e = cap.ellipse();
        let one_minus_xe = cap.one_minus_xe();
        if cap.visibility() == Visibility::EllipseAndLune {
            // The lune part is solved in the polar angle ψ of the ray's
            // point on the unit circle (`solve_circle_angle`), up to the
            // tangency point's, ψ_l = atan2(P, cos α), the cap's φ_x
            // (x_l = cos α/cos β, y_l = P/cos β, hypot(P, cos α) = cos β,
            // so that its sine and cosine need no hypot); K = A(ψ_l).
            let psi_l = cap.phi_x();
            let (_, h) = cap.sin_cos_beta();
            let (sp, cp) = if h > T::ZERO {
                (p / h, ca / h)
            } else {
                psi_l.sin_cos()
            };
            self.plan = Plan::EllipseAndLune(EllipseLunePlan {
                psi_max: psi_l,
                k: self.circle_angle_eval(psi_l, sp, cp).0,
            });
            return;
        }
        let tangency = TangencyRay {
            theta_max: self.tangency_angle(),
        };
        let quarter = T::FRAC_PI_2 * T::HALF;
        let half_f = cap.projected_solid_angle() * T::HALF;
        // Many samples pay for a fitted inverse; it is accurate to f32's
        // rounding, not to f64's (§13).
        // Near the horizon the tip is a boundary layer in the chart, which
        // no polynomial of the fit's degree follows: CDF errors reach 0.2
        // below |sin β| = sin α/10 and 1.4e-6 just above it, 4.5e-7 at most
        // from 0.15 on (f32, α to 1.5; the performance log, session 16).
        let (sa, _) = cap.sin_cos_alpha();
        if MANY
            && is_f32_class::<T>()
            && tangency.theta_max > quarter
            && sb.abs() >= T::from_f64(0.15) * sa
        {
            if let Some(fit) = self.fit_tip() {
                self.plan = Plan::Lune(LunePlan {
                    tangency,
                    chart: LuneChart::Fitted(fit),
                });
                return;
            }
        }
        // A single sample does not pay for the series' node evaluations.
        let series = if SINGLE { None } else { self.fit_chi_series() };
        if let Some(series) = series {
            self.plan = Plan::Lune(LunePlan {
                tangency,
                chart: LuneChart::Chi(series),
            });
            return;
        }
        // Lune only: A_r'(0) = ½ (r_C − r_E)(r_C + r_E) at θ = 0:
        // r_C = 1 − x_e, r_E = a_x, r_C − r_E = 1 − cos(α + β) =
        // sin²(α + β)/(1 + cos(α + β)).
        let cos_sum = e.centre_x + e.semi_x;
        let gap = cap.sin_sum() * cap.sin_sum() / (T::ONE + cos_sum);
        let density_at_0 = T::HALF * gap * (one_minus_xe + e.semi_x);
        let theta_max = tangency.theta_max;
        if theta_max <= quarter {
            // a = 3 − k, k = A'(0) φ_l / A_max.
            let shape = if half_f > T::ZERO {
                let k = density_at_0 * theta_max / half_f;
                (T::from_f64(3.0) - k).clamp_to(-T::ONE, T::from_f64(3.0))
            } else {
                T::ZERO
            };
            self.plan = Plan::Lune(LunePlan {
                tangency,
                chart: LuneChart::Theta { shape },
            });
            return;
        }
        // A_r‴(0) = ½ (r_C² − r_E²)'' at θ = 0 (§5, §6), with
        // (r_C²)'' = 2 x_e (1 − x_e)² and (r_E²)'' = 2 a_x² cos²β:
        // x_e (1 − x_e)² − a_x² cos²β = x_e w₀ (1 − x_e + a_x)
        // − a_x² cos β P²/(cos α + cos β), w₀ = 1 − x_e − a_x.
        let third = || {
            let (_, cb) = cap.sin_cos_beta();
            let ax = e.semi_x;
            e.centre_x * gap * (one_minus_xe + ax) - ax * ax * cb * (p * p) / (ca + cb)
        };
        if SINGLE {
            let chart = self.set_up_whole_tip_chart(half_f, density_at_0, third());
            self.plan = Plan::Lune(LunePlan {
                tangency,
                chart: LuneChart::WholeTip(chart),
            });
            return;
        }
        let (a, d_quarter, _) = self.lune_part_eval(self.ray(quarter));
        let mut theta_model = [T::ZERO; 4];
        if a > T::ZERO {
            let d3 = third();
            let inv = quarter / a;
            theta_model = odd_quintic_model(
                density_at_0 * inv,
                d_quarter * inv,
                d3 * inv * quarter * quarter,
            );
        }
        let span = half_f - a;
        let tip = (span > T::ZERO).then(|| self.set_up_tip_chart(half_f, span, d_quarter));
        self.plan = Plan::Lune(LunePlan {
            tangency,
            chart: LuneChart::ThetaAndTip(ThetaAndTip {
                density_at_0,
                area_quarter: a,
                theta_model,
                tip,
            }),
        });
    }

    /// The same map with other root-finder settings (an opt-in speed for
    /// accuracy trade; the default is exact, §6).
    #[must_use]
    pub fn with_root_options(mut self, options: RootOptions) -> Self {
        self.options = options;
        self
    }

    /// The cap this map samples.
    #[inline]
    #[must_use]
    pub fn cap(&self) -> &Cap<T> {
        &self.cap
    }

    /// Density with respect to projected solid angle: 1/F inside the visible
    /// cap, 0 elsewhere (§2).
    #[must_use]
    pub fn projected_pdf(&self, direction: Vec3<T>) -> T {
        self.cap.projected_map_projected_pdf(direction)
    }

    /// Partial area A_r(θ) of the upper half of the region between the ray
    /// at angle 0 and the ray at θ (the table of §5).
    #[must_use]
    pub fn partial_area(&self, theta: T) -> T {
        let e = self.cap.ellipse();
        let axay = e.semi_x * e.semi_y;
        match &self.plan {
            Plan::Hidden => T::ZERO,
            Plan::Full => T::HALF * axay * self.chi(self.ray(theta)),
            Plan::EllipseAndLune(plan) => {
                if theta <= self.tangency_angle() {
                    self.circle_sector(self.ray(theta))
                } else {
                    let chi = self.chi(self.ray(theta));
                    plan.k + T::HALF * axay * (chi - self.cap.phi_u()).max(T::ZERO)
                }
            }
            Plan::Lune(plan) => self.lune_part_area(self.ray(theta.min(plan.tangency.theta_max))),
        }
    }

    /// The fully visible cap's closed form (§5): the scaled polar map of the
    /// unit disk, χ = π|t'|, r' = sqrt(s), from the half angle χ/2 = π|t'|/2
    /// (one polynomial pair, no branch): sin χ = 2 sin(χ/2) cos(χ/2),
    /// cos χ = (cos − sin)(cos + sin) of χ/2 and 1 − cos χ = 2 sin²(χ/2),
    /// none with cancellation. z² = z_d² + sin²α (1 − s), where z_d is the
    /// height above the horizon of the point of the boundary disk (the plane
    /// of the cap's boundary circle) under the sample, the sum of two
    /// non-negative terms: z_d = sin(β − α) + sin α cos β (1 − r' cos χ),
    /// with 1 − r' cos χ = (1 − r') + r' (1 − cos χ) and
    /// 1 − r' = (1 − s)/(1 + r').
    #[inline(always)]
    fn full_point(&self, s: T, t: T, tp: T) -> Vec3<T> {
        let (x, y, z2) = self.full_point_before_roots(s, t, tp, s.sqrt());
        Vec3::new(x, y, z2.sqrt_pos())
    }

    /// [`RadialMap::full_point`] given r' = sqrt(s), up to z's square root:
    /// (x, y, z²). The batch takes the two roots in passes of their own
    /// (libm's `sqrtf` is an instruction the vectoriser cannot widen), so
    /// that the rest of the closed form runs as vector arithmetic.
    #[inline(always)]
    fn full_point_before_roots(&self, s: T, t: T, tp: T, rp: T) -> (T, T, T) {
        let g = tp.abs();
        // 1 − |t'| = 2 min(t, 1 − t), exact: cos(χ/2) keeps its digits near π.
        let one_minus_g = T::TWO * t.min(T::ONE - t);
        let (sh, ch) = sin_cos_quarter_turns(g, one_minus_g);
        let sin_chi = T::TWO * sh * ch;
        let cos_chi = (ch - sh) * (ch + sh);
        let one_minus_cos_chi = T::TWO * sh * sh;
        let e = self.cap.ellipse();
        let (sa, _) = self.cap.sin_cos_alpha();
        let (_, cb) = self.cap.sin_cos_beta();
        let one_minus_s = T::ONE - s;
        let one_minus_rc = one_minus_s / (T::ONE + rp) + rp * one_minus_cos_chi;
        let zd = (-self.cap.sin_diff()).max(T::ZERO) + sa * cb * one_minus_rc;
        (
            e.centre_x + e.semi_x * rp * cos_chi,
            (e.semi_y * rp * sin_chi).copysign(tp),
            zd * zd + sa * sa * one_minus_s,
        )
    }

    /// [`Sampler::sample_batch`] of a fully visible cap, [`BATCH`] points
    /// at a time in three passes: the square roots of s, the closed form
    /// of [`RadialMap::full_point`] up to z², then z's roots. The same
    /// operations as `full_point`'s, so the same bits.
    fn full_batch(&self, us: &[[T; 2]; BATCH], out: &mut [Option<Sample<T>>]) {
        let st = us.map(|u| (u[0].clamp01(), u[1].clamp01()));
        let roots = st.map(|(s, _)| s.sqrt());
        let mut xyz = [(T::ZERO, T::ZERO, T::ZERO); BATCH];
        for ((p, &(s, t)), &rp) in xyz.iter_mut().zip(st.iter()).zip(roots.iter()) {
            *p = self.full_point_before_roots(s, t, T::TWO * t - T::ONE, rp);
        }
        for (o, &(x, y, z2)) in out.iter_mut().zip(xyz.iter()) {
            *o = Some(Sample {
                direction: Vec3::new(x, y, z2.sqrt_pos()),
                iterations: 0,
                converged: true,
            });
        }
    }

    /// A point of the ellipse part of an ellipse + lune (§5) in
    /// ellipse-polar coordinates (χ, r'), χ = π − ζ ∈ [φ_u, π], r' = sqrt(s),
    /// given ζ and its sine and cosine; `sign` gives y its side.
    /// z² = z_d² + sin²α (1 − s), where z_d is the height of the point of the
    /// boundary disk (the plane of the cap's boundary circle) under the
    /// sample, formed from non-negative terms: for cos χ ≤ 0,
    /// z_d = cos α sin β − sin α cos β r' cos χ; for cos χ > 0,
    /// z_d = sin α cos β [(cos φ_u − cos χ) + cos χ (1 − r')], with
    /// cos φ_u − cos χ = 2 sin((χ + φ_u)/2) sin((χ − φ_u)/2): both half
    /// angles in [0, π/2] there, one polynomial pair each in f32
    /// ([`sin_cos_quadrant`]), and χ − φ_u = (π − φ_u) − ζ.
    fn ellipse_point(&self, zeta: T, sin_zeta: T, cos_zeta: T, s: T, sign: T) -> Vec3<T> {
        let (x, y, z2) = self.ellipse_point_parts(zeta, sin_zeta, cos_zeta, s, sign, s.sqrt());
        Vec3::new(x, y, z2.sqrt_pos())
    }

    /// [`RadialMap::ellipse_point`] given r' = sqrt(s), but for its last
    /// square root: x, y and z² (a batch takes the square roots in passes
    /// of their own, §18).
    #[inline(always)]
    fn ellipse_point_parts(
        &self,
        zeta: T,
        sin_zeta: T,
        cos_zeta: T,
        s: T,
        sign: T,
        rp: T,
    ) -> (T, T, T) {
        let (sin_chi, cos_chi) = (sin_zeta, -cos_zeta);
        let e = self.cap.ellipse();
        let (sa, ca) = self.cap.sin_cos_alpha();
        let (sb, cb) = self.cap.sin_cos_beta();
        let one_minus_rp = (T::ONE - s) / (T::ONE + rp);
        let zd = if cos_chi <= T::ZERO {
            ca * sb - sa * cb * rp * cos_chi
        } else {
            let pu = self.cap.phi_u();
            let chi_minus_pu = ((T::PI - pu) - zeta).max(T::ZERO);
            let (sin_mid, _) = sin_cos_quadrant(pu + chi_minus_pu * T::HALF);
            let (sin_half_gap, _) = sin_cos_quadrant(chi_minus_pu * T::HALF);
            let gap = T::TWO * sin_mid * sin_half_gap;
            sa * cb * (gap.max(T::ZERO) + cos_chi * one_minus_rp)
        };
        (
            e.centre_x + e.semi_x * rp * cos_chi,
            (e.semi_y * rp * sin_chi).copysign(sign),
            zd * zd + sa * sa * (T::ONE - s),
        )
    }

    /// A sample of a partially visible cap (§5, §6): the ellipse part of an
    /// ellipse + lune in closed form, its circle sector by Kepler's equation,
    /// a lune by its chart's root finder. Called by `sample` with s, t
    /// clamped and t' = 2t − 1.
    fn sample_partial(&self, s: T, t: T, tp: T) -> Option<Sample<T>> {
        let g = tp.abs();
        let half_f = self.cap.projected_solid_angle() * T::HALF;
        let done = |direction, iterations, converged| {
            Some(Sample {
                direction,
                iterations,
                converged,
            })
        };
        match &self.plan {
            Plan::Hidden => None,
            Plan::Full => done(self.full_point(s, t, tp), 0, true),
            Plan::EllipseAndLune(plan) => {
                let target = g * half_f;
                if self.in_circle_part(plan, target) {
                    let (sc, it, ok) = self.solve_circle_angle(plan, target);
                    done(self.circle_part_point(sc, s, tp), it, ok)
                } else {
                    done(self.ellipse_part_point(s, t, tp), 0, true)
                }
            }
            Plan::Lune(plan) => {
                // 1 − |t'| = 2 min(t, 1 − t), exact: the fitted inverse's
                // tip keeps its digits.
                let rest = T::TWO * t.min(T::ONE - t);
                let (ray, it, ok) = self.solve_lune(plan, g * half_f, rest);
                let er = self.ellipse_ray(ray);
                let r_e = er.r_e;
                let span = self.lune_gap(ray, er) * (ray.r_c + r_e); // r_C² − r_E²
                let r = (r_e * r_e + s * span).sqrt_pos();
                let rc_minus_r = (T::ONE - s) * span / (ray.r_c + r);
                done(self.ray_point(ray, r, rc_minus_r, tp), it, ok)
            }
        }
    }

    /// Whether an ellipse + lune's point of sector area `target` is in its
    /// lune part (θ ≤ φ_l, area up to K), searched by Kepler's equation
    /// (§14); the rest is the ellipse part's closed form. A degenerate
    /// ellipse leaves only the lune part.
    #[inline(always)]
    fn in_circle_part(&self, plan: &EllipseLunePlan<T>, target: T) -> bool {
        let e = self.cap.ellipse();
        (target <= plan.k) | !(e.semi_x * e.semi_y > T::ZERO)
    }

    /// The lune part's point of an ellipse + lune on the ray to the circle
    /// point (cos ψ, sin ψ) of [`RadialMap::solve_circle_angle`] (§5), at
    /// r = sqrt(s) r_C: with d = cos ψ − x_e = r_C cos θ, the point is
    /// (x_e + sqrt(s) d, ±sqrt(s) sin ψ, z), and
    /// z² = (r_C − r)(r_C + r + 2 x_e cos θ)
    ///    = (1 − s)(d² + sin²ψ) + 2 x_e d (1 − s)/(1 + sqrt(s)),
    /// which needs neither r_C's square root nor a division by it; the
    /// last factor is 1 − sqrt(s) without cancellation, from s alone.
    #[inline(always)]
    fn circle_part_point(&self, (sp, cp): (T, T), s: T, tp: T) -> Vec3<T> {
        let xe = self.cap.ellipse().centre_x;
        let rs = s.sqrt();
        let one_minus_s = T::ONE - s;
        let one_minus_rs = one_minus_s / (T::ONE + rs);
        let d = self.circle_point_offset(sp, cp);
        let z2 = one_minus_s * (d * d + sp * sp) + T::TWO * xe * d * one_minus_rs;
        Vec3::new(xe + rs * d, (rs * sp).copysign(tp), z2.sqrt_pos())
    }

    /// The ellipse part's point of an ellipse + lune (§5), closed form: the
    /// area past the ray, measured from the end (χ = π) with
    /// 1 − |t'| = 2 min(t, 1 − t), exact: F/2 − target = (1 − |t'|) F/2 =
    /// ½ a_x a_y (π − χ). Subtracting from K instead would lose the digits
    /// of a small ellipse.
    #[inline(always)]
    fn ellipse_part_point(&self, s: T, t: T, tp: T) -> Vec3<T> {
        let zeta = self.ellipse_part_angle(t);
        let (sz, cz) = sin_cos_half_turn_f32(zeta);
        self.ellipse_point(zeta, sz, cz, s, tp)
    }

    /// The ellipse part's ζ = π − χ ∈ [0, π − φ_u] at t (§5, see
    /// [`RadialMap::ellipse_part_point`]).
    #[inline(always)]
    fn ellipse_part_angle(&self, t: T) -> T {
        let e = self.cap.ellipse();
        let axay = e.semi_x * e.semi_y;
        let pu = self.cap.phi_u();
        let one_minus_g = T::TWO * t.min(T::ONE - t);
        (one_minus_g * self.cap.projected_solid_angle() / axay).clamp_to(T::ZERO, T::PI - pu)
    }

    /// [`Sampler::sample_batch`] of an ellipse + lune, [`BATCH`] points at
    /// a time, in passes: the points sorted into the two parts without a
    /// branch; the ellipse part's points in closed form; the lune part's
    /// Kepler searches (§14) in lockstep, one evaluation of every
    /// unfinished search a round; then their points. A search is a chain
    /// of dependent operations; side by side, the chains of several
    /// samples overlap (§18). The same operations as `sample`'s, so the
    /// same bits.
    fn ellipse_lune_batch(
        &self,
        plan: &EllipseLunePlan<T>,
        us: &[[T; 2]; BATCH],
        out: &mut [Option<Sample<T>>],
    ) {
        let half_f = self.cap.projected_solid_angle() * T::HALF;
        let unsolved = Err(Root {
            x: T::ZERO,
            iterations: 0,
            converged: false,
        });
        let mut lanes = [CircleLane {
            index: 0,
            s: T::ZERO,
            tp: T::ZERO,
            state: unsolved,
            last: (T::ZERO, T::ZERO, T::ONE),
        }; BATCH];
        let mut targets = [T::ZERO; BATCH];
        let mut ellipse = [(0, T::ZERO, T::ZERO, T::ZERO); BATCH];
        let (mut n_circle, mut n_ellipse) = (0, 0);
        // Each point is written to both lists and counted in one: no
        // branch on which part it is in.
        for (index, u) in us.iter().enumerate() {
            let (s, t) = (u[0].clamp01(), u[1].clamp01());
            let tp = T::TWO * t - T::ONE;
            let target = tp.abs() * half_f;
            if let (Some(lane), Some(g)) = (lanes.get_mut(n_circle), targets.get_mut(n_circle)) {
                (lane.index, lane.s, lane.tp, *g) = (index, s, tp, target);
            }
            if let Some(e) = ellipse.get_mut(n_ellipse) {
                *e = (index, s, t, tp);
            }
            let circle = usize::from(self.in_circle_part(plan, target));
            n_circle += circle;
            n_ellipse += 1 - circle;
        }
        let lanes = lanes.get_mut(..n_circle).unwrap_or(&mut []);
        // The ellipse part's closed forms (`ellipse_part_point`'s
        // operations) in passes: the angles with their polynomial sines
        // and cosines, and the square roots alone.
        let ellipse = ellipse.get(..n_ellipse).unwrap_or(&[]);
        let mut angles = [(T::ZERO, T::ZERO, T::ONE); BATCH];
        for (angle, &(_, _, t, _)) in angles.iter_mut().zip(ellipse) {
            let zeta = self.ellipse_part_angle(t);
            let (sz, cz) = sin_cos_half_turn_f32(zeta);
            *angle = (zeta, sz, cz);
        }
        let mut rp = [T::ZERO; BATCH];
        for (rp, &(_, s, ..)) in rp.iter_mut().zip(ellipse) {
            *rp = s.sqrt();
        }
        let mut points = [(T::ZERO, T::ZERO, T::ZERO); BATCH];
        for (((point, &(zeta, sz, cz)), &rp), &(_, s, _, tp)) in
            points.iter_mut().zip(&angles).zip(&rp).zip(ellipse)
        {
            *point = self.ellipse_point_parts(zeta, sz, cz, s, tp, rp);
        }
        for (&(x, y, z2), &(index, ..)) in points.iter().zip(ellipse) {
            if let Some(o) = out.get_mut(index) {
                *o = Some(Sample {
                    direction: Vec3::new(x, y, z2.sqrt_pos()),
                    iterations: 0,
                    converged: true,
                });
            }
        }
        if SQRT_IN_OWN_PASS {
            // `circle_angle_search`'s guesses in passes that vectorise
            // (§18): the radicands, their square roots alone, then the cube
            // roots, Cardano's roots and Newton steps. Four slots at a time
            // (an f32 vector), only as many fours as the lune part's lanes
            // fill: the slots past them hold no search.
            let cubic = self.circle_angle_cubic();
            let mut guesses = [T::ZERO; BATCH];
            let fours = n_circle.div_ceil(4);
            for (targets, guesses) in targets
                .chunks_exact(4)
                .zip(guesses.chunks_exact_mut(4))
                .take(fours)
            {
                // Always four (`as_chunks` would say so, but needs Rust
                // 1.88, past the crate's rust-version).
                let Ok(targets) = <&[T; 4]>::try_from(targets) else {
                    continue;
                };
                let m = targets.map(|target| T::TWO * target.max(T::ZERO));
                let mut roots = m.map(|m| cubic.radicand(m));
                for root in roots.iter_mut() {
                    *root = root.sqrt_pos();
                }
                for ((guess, &m), &root) in guesses.iter_mut().zip(&m).zip(&roots) {
                    *guess = cubic.guess(m, root).clamp_to(T::ZERO, plan.psi_max);
                }
            }
            for ((lane, &target), &guess) in lanes.iter_mut().zip(&targets).zip(&guesses) {
                lane.state = self.circle_angle_search_from(plan, target, guess);
            }
        } else {
            // One pass where there is no vector unit (its stores cost more).
            for (lane, &target) in lanes.iter_mut().zip(targets.iter()) {
                lane.state = self.circle_angle_search(plan, target);
            }
        }
        // One evaluation of each unfinished search a round, for as many
        // rounds as a search may make evaluations; then the fallback of
        // those left (§6).
        for _ in 0..self.options.budget::<T>() {
            let mut searching = false;
            for lane in lanes.iter_mut() {
                if let Ok(search) = &mut lane.state {
                    let (value, at) = self.circle_angle_at(search.x());
                    lane.last = at;
                    match search.advance(value) {
                        Some(root) => lane.state = Err(root),
                        None => searching = true,
                    }
                }
            }
            if !searching {
                break;
            }
        }
        for lane in lanes.iter() {
            let root = match lane.state {
                Ok(search) => search.give_up(),
                Err(root) => root,
            };
            let (sc, iterations, converged) = self.circle_angle_root(lane.last, root);
            if let Some(o) = out.get_mut(lane.index) {
                *o = Some(Sample {
                    direction: self.circle_part_point(sc, lane.s, lane.tp),
                    iterations,
                    converged,
                });
            }
        }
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
    ///
    /// Inlined with the fully visible cap's closed form; a partially visible
    /// cap's plans are one call away (`sample_partial`), so that a caller's
    /// loop over full caps holds no more than their few products.
    #[inline]
    fn sample(&self, u: [T; 2]) -> Option<Sample<T>> {
        let s = u[0].clamp01();
        let t = u[1].clamp01();
        let tp = T::TWO * t - T::ONE;
        match &self.plan {
            Plan::Hidden => None,
            Plan::Full => Some(Sample {
                direction: self.full_point(s, t, tp),
                iterations: 0,
                converged: true,
            }),
            _ => self.sample_partial(s, t, tp),
        }
    }

    /// A fully visible cap's and an ellipse + lune's points in batches of
    /// 16 (`full_batch`, `ellipse_lune_batch`); the last n mod 16, and every
    /// other case, by `sample`. Bit for bit `sample`'s (§18).
    fn sample_batch(&self, us: &[[T; 2]], out: &mut [Option<Sample<T>>]) -> usize {
        // Every other case, one by one.
        if !matches!(self.plan, Plan::Full | Plan::EllipseAndLune(_)) {
            return sample_one_by_one(self, us, out);
        }
        in_batches(self, us, out, |u, o| match &self.plan {
            Plan::EllipseAndLune(plan) => self.ellipse_lune_batch(plan, u, o),
            _ => self.full_batch(u, o),
        })
    }

    /// cos θ / F inside the visible cap, 0 elsewhere (§2).
    fn pdf(&self, direction: Vec3<T>) -> T {
        self.cap.projected_map_pdf(direction)
    }

    /// F, the projected solid angle (§2): the same for every sample.
    #[inline]
    fn weight(&self, _direction: Vec3<T>) -> T {
        self.cap.projected_solid_angle()
    }

    /// θ = atan2(y, x − x_e), t = ½ + sign(y) A_r(|θ|)/F,
    /// s = (r² − r_min²)/(r_max² − r_min²) (§5); inside the ellipse s = r'²
    /// and χ directly; in the lune 1 − s from the direction's z.
    fn invert(&self, direction: Vec3<T>) -> Option<[T; 2]> {
        if matches!(self.plan, Plan::Hidden) || !direction.is_finite() {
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
        let r = dx.hypot(ay);
        // Past the tangency ray (θ > φ_l) by the sign of
        // sin(θ − φ_l) = ay cos φ_l − (x − x_e) sin φ_l (both angles in
        // [0, π]), not from θ: for a small cap on the horizon θ and φ_l
        // round to the one f32 value next to π/2. The last ray's sine and
        // cosine come from its complement (§5).
        let (past, (sin_l, cos_l)) = match &self.plan {
            Plan::EllipseAndLune(_) | Plan::Lune(_) => {
                let (cos_l, sin_l) = self.tangency_complement().sin_cos();
                (ay * cos_l - dx * sin_l > T::ZERO, (sin_l, cos_l))
            }
            Plan::Hidden | Plan::Full => (false, (T::ZERO, T::ONE)),
        };
        // The ray through the direction, from its sine and cosine, clamped
        // to the lune part's last ray.
        let lune_ray = || {
            if past || !(r > T::ZERO) {
                self.ray_sc(sin_l, cos_l)
            } else {
                self.ray_sc(ay / r, dx / r)
            }
        };
        let ellipse_polar = || {
            let u = dx / e.semi_x;
            let v = ay / e.semi_y;
            (v.atan2(u), u * u + v * v)
        };
        let (area, s) = match &self.plan {
            Plan::Hidden | Plan::Full => {
                let (chi, s) = ellipse_polar();
                (T::HALF * axay * chi, s)
            }
            Plan::EllipseAndLune(plan) if past && axay > T::ZERO => {
                let (chi, s) = ellipse_polar();
                (
                    plan.k + T::HALF * axay * (chi - self.cap.phi_u()).max(T::ZERO),
                    s,
                )
            }
            Plan::EllipseAndLune(_) => {
                let ray = lune_ray();
                let q = r / ray.r_c;
                (self.circle_sector(ray), q * q)
            }
            Plan::Lune(_) => {
                let ray = lune_ray();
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
    use super::kepler::kepler_guess;
    use super::*;

    /// The plan's parts the tests look into.
    impl<T: Scalar> RadialMap<T> {
        fn theta_max(&self) -> T {
            match &self.plan {
                Plan::EllipseAndLune(_) => self.tangency_angle(),
                Plan::Lune(p) => p.tangency.theta_max,
                _ => T::ZERO,
            }
        }
        fn chi_series(&self) -> Option<ChiSeries<T>> {
            match &self.plan {
                Plan::Lune(LunePlan {
                    chart: LuneChart::Chi(cs),
                    ..
                }) => Some(*cs),
                _ => None,
            }
        }
        fn theta_and_tip(&self) -> Option<ThetaAndTip<T>> {
            match &self.plan {
                Plan::Lune(LunePlan {
                    chart: LuneChart::ThetaAndTip(tt),
                    ..
                }) => Some(*tt),
                _ => None,
            }
        }
    }

    /// The one-sample set-up's whole-lune model (§13) against the lune's
    /// own end data, measured on the sector in f64 (`tip_eval`, an
    /// evaluation the model never sees): its slope at Θ = 0 (the density
    /// there), its third derivative (Richardson on A(h) − A'(0) h at
    /// h = 0.02 and 0.01 of Θ_l) and its closure at the tip (Richardson on
    /// (A_max − A)/x³ at x = 2e-3 and 1e-3 of Θ_l), each normalised as the
    /// model is. Where the model keeps all three (|sin β| ≥ sin α/10): the
    /// slope within 1e-9, g₃ within 1e-5 and the closure within 2 %
    /// (measured: 5.0e-16, 4.4e-7, 1.1e-2; the closure's is the differences'
    /// truncation, below 0.8 % at x = 1e-4 of Θ_l where rounding allows).
    #[test]
    fn whole_tip_model_has_the_lunes_end_data() {
        let mut worst = [0.0f64; 3];
        for a in [1e-3, 0.05, 0.3, 0.8, 1.3, 1.55] {
            for rel in [-0.95, -0.8, -0.5, -0.3, -0.15] {
                let m = RadialMap::for_single_sample(Cap::from_angles(a, a * rel).unwrap());
                let Plan::Lune(LunePlan {
                    chart: LuneChart::WholeTip(w),
                    ..
                }) = m.plan
                else {
                    continue;
                };
                let total = m.cap.projected_solid_angle() * 0.5;
                let width = w.width;
                let area = |theta: f64| m.tip_eval(&w.frame, width - theta).0 .0;
                let [p1, p2, p3, ..] = w.model;
                let model_k = 3.0 - p1;
                let model_g3 = 6.0 * (3.0 * (p2 - p1) + 1.0 - p3);
                let model_c = 1.0 + w.model.iter().sum::<f64>();
                let d0 = m.tip_eval(&w.frame, width).0 .1;
                let k = d0 * width / total;
                let third = |h: f64| 6.0 * (area(h) - d0 * h) / (h * h * h);
                let (h1, h2) = (0.02 * width, 0.01 * width);
                let g3 = (4.0 * third(h2) - third(h1)) / 3.0 * width.powi(3) / total;
                let rest = |x: f64| (total - m.tip_eval(&w.frame, x).0 .0) / (x * x * x);
                let (x1, x2) = (2e-3 * width, 1e-3 * width);
                let c = (2.0 * rest(x2) - rest(x1)) * width.powi(3) / total;
                let e = [
                    (model_k - k).abs() / k.abs(),
                    (model_g3 - g3).abs() / g3.abs(),
                    (model_c - c).abs() / c.abs(),
                ];
                for (w, e) in worst.iter_mut().zip(e) {
                    *w = w.max(e);
                }
                assert!(
                    e[0] <= 1e-9 && e[1] <= 1e-5 && e[2] <= 0.02,
                    "α={a} β={}: k {model_k} {k}, g3 {model_g3} {g3}, C {model_c} {c}",
                    a * rel
                );
            }
        }
        extern crate std;
        std::println!(
            "whole-lune model against the lune: {:.2e} {:.2e} {:.2e}",
            worst[0],
            worst[1],
            worst[2]
        );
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
                // The points on the ray from the circle point, against
                // the same points from θ's ray (`ray_point` at
                // r = sqrt(s) r_C), on both sides of the axis.
                for s in [0.0, 0.01, 0.3, 0.7, 0.99, 1.0] {
                    for tp in [0.5, -0.5] {
                        let got = m.circle_part_point((sp, cp), s, tp);
                        let r = s.sqrt() * ray.r_c;
                        let want = m.ray_point(ray, r, ray.r_c - r, tp);
                        let err = (got.x - want.x)
                            .abs()
                            .max((got.y - want.y).abs())
                            .max((got.z - want.z).abs());
                        assert!(err < 1e-12, "{a} {b} {th} {s}: {got:?} {want:?}");
                    }
                }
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
    fn check_tip_knots<T: Scalar>(tol: f64, end_tol: f64) -> f64 {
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
                // The slope at the chart's start (x = w, q = 1): dx/dq =
                // 3 span/(dA/dΘ) at Θ_q = atan κ, dA/dΘ by central
                // differences of the f64 map's area in Θ (not through
                // dA/dθ), limited to 3 · the last interval's secant.
                let m64 = RadialMap::new(Cap::<f64>::from_angles(a, a * rel).unwrap());
                let k64 = m64.theta_and_tip().unwrap().tip.unwrap().frame.kappa;
                let area = |t: f64| m64.partial_area(t.sin().atan2(k64 * t.cos()));
                let theta_q = k64.atan();
                // (Θ_q ≈ κ is small on small caps.)
                let step = 1e-4 * theta_q.min(chart.width.to_f64());
                let slope = (area(theta_q + step) - area(theta_q - step)) / (2.0 * step);
                let secant = (chart.width.to_f64() - prev.0) / (1.0 - prev.1);
                let want = (3.0 * span / slope).min(3.0 * secant);
                let got = chart.knots.end_slope().to_f64();
                assert!(
                    (got - want).abs() <= end_tol * want,
                    "{a} {rel}: end slope {got} {want}"
                );
            }
        }
        worst_share
    }

    /// A lune with φ_l ≤ π/4 (the θ chart): the first guess's shape is
    /// a = 3 − k clamped to [−1, 3], k = A'(0) φ_l / A_max, with A'(0) from
    /// the f64 area's difference quotient A(h)/h (A is odd in θ: the error
    /// is O(h²)), for caps from wide to thin lunes; returns the range of a.
    fn check_theta_shapes<T: Scalar>(tol: f64) -> (f64, f64) {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for a in [1e-6, 1e-3, 0.05, 0.3, 0.7, 1.0, 1.3, 1.5, 1.57] {
            for rel in [-0.01, -0.1, -0.3, -0.6, -0.9, -0.99, -0.9999] {
                let cap = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(a * rel)).unwrap();
                let m = RadialMap::new(cap);
                let Plan::Lune(LunePlan {
                    chart: LuneChart::Theta { shape },
                    ..
                }) = m.plan
                else {
                    continue;
                };
                let m64 = RadialMap::new(Cap::<f64>::from_angles(a, a * rel).unwrap());
                let top = m64.theta_max();
                let h = 1e-4 * top;
                let half_f = 0.5 * m64.cap.projected_solid_angle();
                let k = m64.partial_area(h) / h * top / half_f;
                let want = (3.0 - k).clamp(-1.0, 3.0);
                let got = shape.to_f64();
                assert!((got - want).abs() <= tol, "{a} {rel}: shape {got} {want}");
                lo = lo.min(want);
                hi = hi.max(want);
            }
        }
        (lo, hi)
    }

    #[test]
    fn theta_chart_shapes_match_the_starting_slope() {
        let (lo, hi) = check_theta_shapes::<f64>(1e-6);
        // Measured: a ∈ [1.11, 1.33]; the clamp does not act on these.
        assert!(lo > 1.0 && hi < 1.5, "{lo} {hi}");
        check_theta_shapes::<f32>(1e-4);
    }

    #[test]
    fn tip_knots_are_ordered_consistent_and_spread() {
        for (name, share) in [
            ("f64", check_tip_knots::<f64>(1e-9, 1e-6)),
            ("f32", check_tip_knots::<f32>(2e-3, 1e-5)),
        ] {
            assert!(
                share <= 0.5,
                "{name}: an interval holds {share} of the area"
            );
        }
    }

    /// An ellipse + lune's two parts split half its area: the lune part's
    /// sector K (Kepler's area at the tangency point, from the point's
    /// sine and cosine) and the ellipse part's sector ½ a_x a_y (π − φ_u)
    /// (the ellipse-polar angle of the tangency point is φ_u, §3) sum to
    /// F/2, F from the cap's own closed form (another formula). In f64
    /// within 1e-14 F (measured 2.2e-16); in f32 against the same sum
    /// in f64 from the same angles, within 4e-7 F (measured 1.2e-7; 56
    /// caps).
    #[test]
    fn ellipse_lune_parts_split_half_the_area() {
        fn parts<T: Scalar>(a: f64, b: f64) -> Option<(f64, f64, f64)> {
            let m = RadialMap::new(Cap::from_angles(T::from_f64(a), T::from_f64(b)).ok()?);
            let Plan::EllipseAndLune(plan) = m.plan else {
                return None;
            };
            let e = m.cap.ellipse();
            let ellipse_part = (e.semi_x * e.semi_y).to_f64()
                * (core::f64::consts::PI - m.cap.phi_u().to_f64())
                / 2.0;
            let f = m.cap.projected_solid_angle().to_f64();
            Some((plan.k.to_f64(), ellipse_part, f))
        }
        let (mut worst64, mut worst32) = (0.0f64, 0.0f64);
        let mut cases = 0;
        for a in [1e-4, 0.01, 0.1, 0.3, 0.5, 0.9, 1.2, 1.5] {
            for q in [1e-3, 0.1, 0.3, 0.5, 0.7, 0.9, 0.999] {
                let b = a * q;
                // The f32 run's truth: the f64 sum from the f32 angles.
                let (a32, b32) = (a as f32 as f64, b as f32 as f64);
                let (Some((k, ell, f)), Some((k32, _, _)), Some((_, ell_t, f_t))) = (
                    parts::<f64>(a, b),
                    parts::<f32>(a, b),
                    parts::<f64>(a32, b32),
                ) else {
                    continue;
                };
                worst64 = worst64.max((k + ell - f / 2.0).abs() / f);
                worst32 = worst32.max((k32 - (f_t / 2.0 - ell_t)).abs() / f_t);
                cases += 1;
            }
        }
        assert!(cases >= 50, "{cases} caps");
        assert!(worst64 <= 1e-14, "f64: {worst64}");
        assert!(worst32 <= 4e-7, "f32: {worst32}");
    }

    /// The Kepler first guess against bisection of ψ − e sin ψ = m, over
    /// eccentricities from 0 to 1 − 10⁻⁹ and ψ ∈ (0, π/2].
    #[test]
    fn kepler_guess_is_close() {
        // Relative to ψ, and in proportion to e, the equation's departure
        // from the linear ψ(1 − e) = m: measured 1.0e-10 at e = 1e-6,
        // 1.3e-5 at 0.3 and 1.26e-3 as e → 1; the bound is 1.5e-3·e.
        for &e in &[
            0.0f64,
            1e-6,
            5e-4,
            9.99e-4,
            1e-3,
            2e-3,
            0.3,
            0.7,
            0.9,
            0.99,
            0.9999,
            1.0 - 1e-9,
        ] {
            let mut worst = 0.0f64;
            for k in 1..=400 {
                let psi = core::f64::consts::FRAC_PI_2 * k as f64 / 400.0;
                let m = psi - e * psi.sin();
                let g = kepler_guess(m, 1.0 - e, e);
                worst = worst.max((g - psi).abs() / psi);
            }
            assert!(worst <= 1.5e-3 * e, "e = {e}: {worst}");
        }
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
