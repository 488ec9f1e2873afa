//! The parallel map (§4): t-isocurves are the horizontal lines
//! y = const, s moves along each line with constant density.
//!
//! Heights are parametrised as y = sin α sin φ, φ ∈ [0, φ_max] (φ_max = π/2,
//! or φ_u = acos u for a lune only): in φ the half-ellipse slice is
//! ½ a_x a_y (φ + sin φ cos φ) and the square-root end behaviour of the chord
//! at y = sin α disappears.
//!
//! Cost per sample (§6): where the partial area is an ellipse slice (every
//! full cap, and an ellipse + lune above the tangency) the equation is the
//! same for every cap and [`x_plus_sin_root`] solves it in closed form (f32
//! on hosts with f64 hardware: three fits) or with one evaluation (guess
//! and Halley step);
//! elsewhere Halley steps with the closed-form curvature start from
//! per-cap first guesses, and a thin lune's partial area is a polynomial
//! (its Legendre series, fitted at set-up). The point on the chord is built
//! from the root's sine and cosine alone (no chord angles), with z free of
//! cancellation near the horizon.

use crate::geometry::{cos_gap, Cap, Chord, LuneMethod, Visibility};
use crate::geometry::{Frame, Vec3};
use crate::scalar::{is_at_most_f64, is_f32_class, F64_IN_HARDWARE, SQRT_IN_OWN_PASS};
use crate::solve::{
    advance_first_in_lanes, lune_end_guess, lune_end_model, lune_end_refine, lune_end_start,
    odd_quartic_guess, odd_quartic_model, rotate_small, Evaluation, Root, RootOptions, Search,
};
use crate::special::{
    asin_minus_x, asin_minus_x_to_half, first_guess_is_polynomial, first_guess_near_right_angle,
    first_guess_polynomial, sin_cos_quadrant, tangent_gap_rest_to_half, x_plus_sin_root,
    x_plus_sin_root_guess, x_plus_sin_root_sin_cos_lanes,
};
use crate::warp::{in_batches, sample_one_by_one, Sample, Sampler, BATCH};
use crate::Scalar;

mod area;
mod points;

/// Area-preserving map of the unit square onto the projected cap with
/// horizontal t-isocurves (§4).
///
/// The constructor chooses a [`ParallelPlan`] once per cap; `sample`, `pdf`
/// and `invert` match on it. See also [`crate::RadialMap`], the other
/// area-preserving map, and [`crate::ConeSampler`], the baseline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParallelMap<T> {
    cap: Cap<T>,
    plan: Plan<T>,
    options: RootOptions,
}

/// Which case of §4 a [`ParallelMap`] samples, chosen once by its
/// constructor ([`ParallelMap::plan`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ParallelPlan {
    /// Nothing is visible: `sample` returns `None`.
    Hidden,
    /// A full cap: every chord is an ellipse slice, inverted in closed form
    /// (§4, §15).
    Full,
    /// Ellipse + lune: an ellipse slice above the tangency, a searched
    /// circle-minus-ellipse area below it (§4, §6).
    EllipseAndLune,
    /// A lune whose area difference is well conditioned (§3, §4).
    Lune,
    /// A thin lune: its integrated chord length, by Legendre series or the
    /// 12-point rule (§9, §12).
    ThinLune,
    /// A thin lune by the tangent form of §12: its partial area a sum of
    /// gaps that is well conditioned (no series, no quadrature).
    TangentLune,
}

/// The set-up's plan with exactly the data each case needs (§4).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Plan<T> {
    /// β ≤ −α, or F underflows.
    Hidden,
    /// β ≥ α: the ellipse slice's closed form.
    Full,
    /// 0 ≤ β < α.
    EllipseAndLune {
        /// A(φ_u), where the lune part of the partial area ends.
        area_at_phi_u: T,
        /// The first-guess model below the tangency, from the normalised
        /// slopes A'(0) φ_u / A(φ_u) and A'(φ_u) φ_u / A(φ_u) (see
        /// `lower_guess`).
        lower_model: [T; 3],
    },
    /// −α < β < 0.
    Lune {
        /// The first-guess model of [`lune_end_guess`] (see `lune_guess`).
        model: [T; 5],
        /// How the partial area is evaluated.
        area: LuneArea,
    },
}

/// A lune's partial area (§4, §9).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum LuneArea {
    /// Circle slice minus ellipse slice, closed form.
    Difference,
    /// The thin lune's partial area as the cap evaluates it
    /// ([`Cap::lune_area_density_curvature`]): its tangent form, or its
    /// integrated chord (§12).
    Thin,
}

impl<T: Scalar> ParallelMap<T> {
    /// Set-up for one cap: the plan, and for a partially visible cap its
    /// first-guess constants (`set_up_partial`).
    ///
    /// The fully visible case has nothing to compute and is inlined into
    /// the caller, so that the map is built where it is used (copying a
    /// freshly written struct of this size costs more than building it).
    #[inline(always)]
    #[must_use]
    pub fn new(cap: Cap<T>) -> Self {
        let mut map = Self {
            cap,
            plan: match cap.visibility() {
                Visibility::Full => Plan::Full,
                _ => Plan::Hidden,
            },
            options: RootOptions::default(),
        };
        if cap.is_partially_visible() {
            map.plan = Self::set_up_partial(&map.cap);
        }
        map
    }

    /// The map of the cap of (α, β): `ParallelMap::new(Cap::from_angles(alpha,
    /// beta)?)`, bit for bit, returned as itself (no `Result` around it)
    /// and, for a fully visible cap, with the cap's fields formed from the
    /// sines with the map's (§19, as [`crate::AutoMap::from_angles_or_hidden`]).
    /// For input [`Cap::from_angles`] refuses, the map of a hidden cap:
    /// [`Sampler::sample`] gives `None`.
    ///
    /// See also [`ParallelMap::new`], for a cap built otherwise.
    #[inline(always)]
    #[must_use]
    pub fn from_angles_or_hidden(alpha: T, beta: T) -> Self {
        Cap::map_of_angles(alpha, beta, Self::new)
    }

    /// The map of a sphere light seen from a shading point, with the cap's
    /// local frame: `ParallelMap::new` of [`Cap::from_sphere`]'s cap, and its frame,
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
    /// frame: `ParallelMap::new` of [`Cap::from_distant`]'s cap, and its frame, bit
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

    /// The partially visible cap's plan: A(φ_u) and the end slopes of an
    /// ellipse + lune, the slope of a lune at y = 0 (§4, closed forms).
    #[inline(never)]
    fn set_up_partial(cap: &Cap<T>) -> Plan<T> {
        let (sin_phi_u, cos_phi_u) = cap.sin_cos_phi_u();
        if cap.visibility() == Visibility::EllipseAndLune {
            // A(φ_u) from the ellipse side of the table (§4), closed form:
            // ½ a_x a_y (2φ_u + sin 2φ_u) + L.
            let e = cap.ellipse();
            let pu = cap.phi_u();
            let axay = e.semi_x * e.semi_y;
            let area_at_phi_u = axay * (pu + sin_phi_u * cos_phi_u) + cap.half_lune();
            // The slopes at both ends (§4): A'(0) = (1 − x_e) sin α + a_x a_y,
            // A'(φ_u) = (x_l − x_e) sin α cos φ_u + a_x a_y cos²φ_u with
            // x_l − x_e = cos α sin²β / cos β (the tangency is on the circle).
            let (sa, ca) = cap.sin_cos_alpha();
            let (sb, cb) = cap.sin_cos_beta();
            let a1 = area_at_phi_u;
            let mut lower_model = [T::ZERO; 3];
            if a1 > T::ZERO && cb > T::ZERO {
                let cpu = cos_phi_u;
                let d0 = cap.one_minus_xe() * sa + axay;
                let d1 = ca * sb * sb / cb * sa * cpu + axay * cpu * cpu;
                lower_model = odd_quartic_model(d0 * pu / a1, d1 * pu / a1);
            }
            return Plan::EllipseAndLune {
                area_at_phi_u,
                lower_model,
            };
        }
        let area = if cap.lune_method() == LuneMethod::Closed {
            LuneArea::Difference
        } else {
            LuneArea::Thin
        };
        let mut model = [T::ZERO; 5];
        if cap.half_lune() > T::ZERO {
            // The model of `lune_end_model` in v = φ/φ_u from the lune's
            // Taylor data (§4, §6, closed forms; each is divided by A_max
            // before it is multiplied by powers of φ_u, so that a tiny cap's
            // A_max ~ α³ cannot overflow them):
            // - the chord at y = 0 is w₀ = 1 − cos(α + β) =
            //   sin²(α + β)/(1 + cos(α + β)) (x_e + a_x = cos(α + β)), and
            //   A'(0) = w₀ sin α;
            // - A‴(0) = sin α (w″(0) sin²α − w₀), where w = sqrt(1 − y²) −
            //   x_e − a_x sqrt(1 − y²/a_y²) gives w″(0) = |sin β|/sin α − 1:
            //   A‴(0) = −sin α [sin α (sin α − |sin β|) + w₀], with
            //   sin α − |sin β| = P²/(sin α + |sin β|), P² = sin(α + β) sin(α − β);
            // - at the tip w ≈ ½ W (y_l − y)², W = w″(y_l) =
            //   |sin β|/(sin α cos³φ_u) − 1/x_l³, and y_l − y ≈ sin α cos φ_u
            //   (φ_u − φ), so A_max − A ≈ D (φ_u − φ)³ with
            //   D = W sin³α cos³φ_u / 6 = |sin β| (sin²α − sin²β)/6 = |sin β| P²/6
            //   (sin α cos φ_u = cos α |sin β|/cos β, x_l = cos α/cos β).
            let e = cap.ellipse();
            let (sa, _) = cap.sin_cos_alpha();
            let sb = cap.sin_cos_beta().0.abs();
            let cos_sum = e.centre_x + e.semi_x;
            let w0 = cap.sin_sum() * cap.sin_sum() / (T::ONE + cos_sum);
            let p = cap.tangency_p();
            let p2 = p * p;
            let pu = cap.phi_u();
            let pu3 = pu * pu * pu;
            let inv_half = T::ONE / cap.half_lune();
            let k = w0 * sa * inv_half * pu;
            let d3 = -sa * (sa * p2 / (sa + sb) + w0);
            let g3 = d3 * inv_half * pu3;
            let closure = sb * p2 * T::from_f64(1.0 / 6.0) * inv_half * pu3;
            model = lune_end_model(k, g3, closure);
        }
        Plan::Lune { model, area }
    }

    /// Which case of §4 the constructor chose for this cap.
    #[inline]
    #[must_use]
    pub fn plan(&self) -> ParallelPlan {
        match self.plan {
            Plan::Hidden => ParallelPlan::Hidden,
            Plan::Full => ParallelPlan::Full,
            Plan::EllipseAndLune { .. } => ParallelPlan::EllipseAndLune,
            Plan::Lune {
                area: LuneArea::Difference,
                ..
            } => ParallelPlan::Lune,
            Plan::Lune {
                area: LuneArea::Thin,
                ..
            } if self.tangent_lune() => ParallelPlan::TangentLune,
            Plan::Lune {
                area: LuneArea::Thin,
                ..
            } => ParallelPlan::ThinLune,
        }
    }

    /// Whether a thin lune's partial areas are the cap's tangent form (§12),
    /// which needs sin φ and cos φ. Only where f64 is hardware: elsewhere the
    /// cap never chooses the form.
    #[inline(always)]
    fn tangent_lune(&self) -> bool {
        F64_IN_HARDWARE && self.cap.lune_method() == LuneMethod::Tangent
    }

    /// The largest φ of the sampled region: φ_u for a lune, π/2 where the
    /// ellipse's top is visible, 0 for a hidden cap (§4).
    #[inline]
    fn phi_max(&self) -> T {
        match self.plan {
            Plan::Lune { .. } => self.cap.phi_u(),
            Plan::Hidden => T::ZERO,
            _ => T::FRAC_PI_2,
        }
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

    /// First guess on a lune: [`lune_end_guess`] on v = φ/φ_u, with the
    /// model formed at set-up from the lune's slope and third derivative at
    /// y = 0 and its cubic closure at the tip (`set_up_partial`).
    fn lune_guess(&self, model: [T; 5], g: T) -> T {
        lune_end_guess(g, model) * self.cap.phi_u()
    }

    /// First guess below the tangency of an ellipse + lune:
    /// [`odd_quartic_guess`] on v = φ/φ_u with the area's slopes at both ends
    /// (set-up, closed form) and its odd symmetry in φ, for
    /// f = target/A(φ_u), from the ellipse guess `start`.
    #[inline(always)]
    fn lower_guess(&self, lower_model: [T; 3], f: T, start: T) -> T {
        let pu = self.cap.phi_u();
        if !(pu > T::ZERO) {
            return start;
        }
        odd_quartic_guess(f, lower_model, start / pu) * pu
    }

    /// The height parameter φ at which the partial area is `target` (a
    /// fraction `g` of F/2), with sin φ and cos φ, the evaluations used and
    /// whether the tolerance was met (§6).
    ///
    /// Where the area is an ellipse slice (a full cap, and an ellipse + lune
    /// above the tangency), the equation is 2φ + sin 2φ = c for every cap and
    /// [`x_plus_sin_root`] solves it at a fixed cost (§15): a closed form,
    /// taken at any budget and counted as no evaluation.
    /// Elsewhere the safeguarded Newton (Halley) iteration of §6,
    /// stopped at the area's rounding floor, starts from: on the lower part
    /// of an ellipse + lune, `lower_guess` (the odd quartic with the area's
    /// end slopes, from the ellipse inverse of the whole region); on a lune,
    /// whose area closes like (φ_u − φ)³, the model of `lune_guess`.
    fn solve_phi(&self, target: T, g: T) -> Solved<T> {
        match self.start_phi(target, g) {
            Ok(search) => {
                let thin_lune = self.thin_lune();
                let mut last = Self::NO_EVALUATION;
                let root = search.run(|phi| self.search_evaluation(phi, thin_lune, &mut last));
                Self::solved(root, last)
            }
            Err(solved) => solved,
        }
    }

    /// [`Self::solve_phi`] up to its first evaluation: the search from its
    /// guess, or the solution where there is nothing to search for (a
    /// closed form, the lune's end, a bracket that holds only its root).
    /// A batch advances the searches of several points in lockstep (§18).
    #[inline(always)]
    fn start_phi(&self, target: T, g: T) -> Result<Search<T>, Solved<T>> {
        let e = self.cap.ellipse();
        let axay = e.semi_x * e.semi_y;
        let half_f = self.cap.projected_solid_angle() * T::HALF;
        let pu = self.cap.phi_u();
        let closed = |c: T, d: T| {
            let r = x_plus_sin_root(c, d);
            Solved {
                phi: r.phi,
                sin_cos: Some((r.sin, r.cos)),
                iterations: 0,
                converged: true,
            }
        };
        let remaining = half_f - target;
        let (lo, hi, guess) = match self.plan {
            // Nothing to search for: `sample` returns before (a full cap is
            // the ellipse slice's closed form).
            Plan::Hidden | Plan::Full => (T::ZERO, T::ZERO, T::ZERO),
            Plan::EllipseAndLune { area_at_phi_u, .. }
                if self.in_ellipse_slice(area_at_phi_u, target) =>
            {
                let c = T::TWO * (target - self.cap.half_lune()) / axay;
                let r = closed(c, T::TWO * remaining.max(T::ZERO) / axay);
                // The ellipse piece starts at φ_u (rounding can put the
                // root a hair below it).
                if r.phi >= pu {
                    return Err(r);
                }
                // (Every field written out: cargo-mutants cannot exclude
                // a deleted field of a `..r` literal by name.)
                return Err(Solved {
                    phi: pu,
                    sin_cos: None,
                    iterations: r.iterations,
                    converged: r.converged,
                });
            }
            Plan::EllipseAndLune {
                area_at_phi_u,
                lower_model,
            } => (
                T::ZERO,
                pu,
                self.below_tangency_guess(area_at_phi_u, lower_model, target, g),
            ),
            // The lune's end (t = 0 or 1, target = F/2): φ_u, where the
            // area's slope vanishes and a search would only bisect towards
            // it (§6).
            Plan::Lune { .. } if !(remaining > T::ZERO) => return Err(self.lune_end()),
            Plan::Lune { model, .. } => (T::ZERO, pu, self.lune_guess(model, g)),
        };
        Search::start(
            self.options,
            target,
            lo,
            hi,
            guess,
            self.options.floor(half_f),
        )
        .map_err(|root| Self::solved(root, Self::NO_EVALUATION))
    }

    /// Whether an ellipse + lune's point of partial area `target` is on an
    /// ellipse slice (above the tangency, φ ≥ φ_u), whose root is a closed
    /// form (§4, §15); a degenerate ellipse leaves only the search.
    #[inline(always)]
    fn in_ellipse_slice(&self, area_at_phi_u: T, target: T) -> bool {
        let e = self.cap.ellipse();
        target >= area_at_phi_u && e.semi_x * e.semi_y > T::ZERO
    }

    /// The first guess of a search below an ellipse + lune's tangency:
    /// `lower_guess` for f = target/A(φ_u), from the ellipse inverse of the
    /// whole region at g (§4, §16).
    #[inline(always)]
    fn below_tangency_guess(&self, area_at_phi_u: T, lower_model: [T; 3], target: T, g: T) -> T {
        let start = self.below_tangency_start(g);
        self.below_tangency_refined(area_at_phi_u, lower_model, target, start)
    }

    /// [`Self::below_tangency_guess`]'s start: the ellipse inverse of the
    /// whole region at g, up to φ_u.
    #[inline(always)]
    fn below_tangency_start(&self, g: T) -> T {
        x_plus_sin_root_guess(T::PI * g, T::PI * (T::ONE - g)).min(self.cap.phi_u())
    }

    /// [`Self::below_tangency_guess`] from its start: `lower_guess`'s steps
    /// (a batch takes them in a pass of their own, which vectorises).
    #[inline(always)]
    fn below_tangency_refined(
        &self,
        area_at_phi_u: T,
        lower_model: [T; 3],
        target: T,
        start: T,
    ) -> T {
        let f = if area_at_phi_u > T::ZERO {
            target / area_at_phi_u
        } else {
            T::ZERO
        };
        self.lower_guess(lower_model, f, start)
    }

    /// A lune's end (t = 0 or 1, target = F/2): φ_u, where the area's slope
    /// vanishes and a search would only bisect towards it (§6).
    #[inline(always)]
    fn lune_end(&self) -> Solved<T> {
        Solved {
            phi: self.cap.phi_u(),
            sin_cos: Some(self.cap.sin_cos_phi_u()),
            iterations: 0,
            converged: true,
        }
    }

    /// Whether the searched area is a thin lune's, which the cap evaluates
    /// (§12).
    #[inline(always)]
    fn thin_lune(&self) -> bool {
        matches!(
            self.plan,
            Plan::Lune {
                area: LuneArea::Thin,
                ..
            }
        )
    }

    /// One evaluation of the search at φ (§6): the cap's thin lune (§12),
    /// or the area of §4; both from one polynomial pair (§17)
    /// (φ ∈ [0, φ_u] ⊂ [0, π/2]), whose φ, sin φ and cos φ are kept in
    /// `last` for [`Self::solved`]. A thin lune's series takes no sine or
    /// cosine, and leaves `last` as it is.
    #[inline(always)]
    fn search_evaluation(&self, phi: T, thin_lune: bool, last: &mut (T, T, T)) -> Evaluation<T> {
        if thin_lune && !self.tangent_lune() {
            return self.cap.lune_area_density_curvature(phi);
        }
        let (sp, cp) = sin_cos_quadrant(phi);
        *last = (phi, sp, cp);
        if thin_lune {
            let (a, d, c) = self.cap.lune_tangent_area(phi, sp, cp);
            return (a, d, Some(c));
        }
        self.area_and_density_sc(phi, sp, cp)
    }

    /// The search's root with its sine and cosine where the last evaluation
    /// gives them: the root is within one (short) step of it, and a
    /// rotation by that step gives them without another evaluation
    /// (`rotate_small`, §6). Without an evaluation (`NO_EVALUATION`) only a
    /// root at 0 is rotated, exactly.
    #[inline(always)]
    fn solved(root: Root<T>, last: (T, T, T)) -> Solved<T> {
        Solved {
            phi: root.x,
            sin_cos: rotate_small(last, root.x),
            iterations: root.iterations,
            converged: root.converged,
        }
    }

    /// A sample of a partially visible cap (§4, §6): φ from the root finder
    /// on the partial area, then the point on its chord. Called by `sample`
    /// with s clamped and t' = 2t − 1.
    fn sample_partial(&self, s: T, tp: T) -> Option<Sample<T>> {
        let g = tp.abs();
        let target = g * (self.cap.projected_solid_angle() * T::HALF);
        let solved = self.solve_phi(target, g);
        let (sp, cp) = solved.sin_cos();
        let below_tangency = match self.plan {
            Plan::Lune { .. } => true,
            Plan::EllipseAndLune { .. } => solved.phi < self.cap.phi_u(),
            Plan::Hidden | Plan::Full => false,
        };
        let direction = if below_tangency {
            self.partial_point(sp, cp, s, tp)
        } else {
            self.ellipse_chord_point(sp, cp, s, tp)
        };
        Some(Sample {
            direction,
            iterations: solved.iterations,
            converged: solved.converged,
        })
    }
}

/// One point of a lune's or an ellipse + lune's batch: (s, t'), its search
/// or, once it has ended, its solution, and the search's last evaluation
/// point with its sine and cosine.
#[derive(Clone, Copy, Debug)]
struct LuneLane<T> {
    s: T,
    tp: T,
    state: Result<Search<T>, Solved<T>>,
    last: (T, T, T),
}

impl<T: Scalar> ParallelMap<T> {
    /// A search's `last` before any evaluation (φ = 0: the root's rotation
    /// from it fails unless the root is within a step of 0, where it is
    /// exact).
    const NO_EVALUATION: (T, T, T) = (T::ZERO, T::ZERO, T::ONE);

    /// [`Sampler::sample_batch`] of a lune, [`BATCH`] points: every point's
    /// search started from its guess (`lune_guess`), its first two rounds'
    /// evaluations in lanes where they can be (`first_round_in_lanes`,
    /// `round_in_lanes`), then rounds in which each unfinished search makes
    /// one evaluation, then the points. A
    /// search is a chain of dependent operations; side by side, the chains
    /// of several samples overlap (§18). The same operations as `sample`'s
    /// (`solve_phi`, `sample_partial`), so the same bits.
    fn lune_batch(&self, model: [T; 5], us: &[[T; 2]; BATCH], out: &mut [Option<Sample<T>>]) {
        let half_f = self.cap.projected_solid_angle() * T::HALF;
        let pu = self.cap.phi_u();
        let floor = self.options.floor(half_f);
        let thin_lune = self.thin_lune();
        let (mut lanes, g) = self.lanes_at(us);
        // The guesses in passes over the lanes (`lune_guess`'s operations):
        // the cube roots alone, then the model's steps, which vectorise.
        let mut guess = [T::ZERO; BATCH];
        for (v, &g) in guess.iter_mut().zip(&g) {
            *v = lune_end_start(g);
        }
        for (v, &g) in guess.iter_mut().zip(&g) {
            *v = lune_end_refine(g, *v, model) * pu;
        }
        let targets = g.map(|g| g * half_f);
        // Whether a lane's target is the lune's end (a root without a
        // search, `solve_phi`'s).
        let at_end = |target: T| !(half_f - target > T::ZERO);
        let start = |target: T, guess: T| {
            Search::start(self.options, target, T::ZERO, pu, guess, floor)
                .map_err(|root| Self::solved(root, Self::NO_EVALUATION))
        };
        let budget = self.options.budget::<T>();
        let mut rounds = 0..budget;
        let form = if budget > 0 {
            self.first_round_in_lanes()
        } else {
            None
        };
        // Every search's bracket, tolerance and floor, for the first step.
        let shared = Search::start(self.options, T::ZERO, T::ZERO, pu, T::ZERO, floor);
        if let (Some(form), Ok(shared)) = (form, shared) {
            // The first round as one vector where it can be
            // (`first_round_in_lanes`): the evaluations at each search's
            // start, then its first step (`advance_first_in_lanes`). A
            // search is kept only for a lane that goes on.
            rounds = 1..budget;
            let xs = guess.map(|guess| Search::start_x(T::ZERO, pu.max(T::ZERO), guess));
            let mut values = [(T::ZERO, T::ZERO, T::ZERO); BATCH];
            let mut last = [Self::NO_EVALUATION; BATCH];
            match form {
                LuneArea::Difference => {
                    self.area_lanes(&xs, &mut values, &mut last, Self::difference_parts);
                }
                LuneArea::Thin => self.tangent_lanes(&xs, &mut values, &mut last),
            }
            let mut ended = [false; BATCH];
            let mut next = [(T::ZERO, T::ZERO, T::ZERO, T::ZERO); BATCH];
            advance_first_in_lanes(&shared, &xs, &targets, &values, &mut ended, &mut next);
            for (((((lane, &target), &guess), &ended), &next), &last) in lanes
                .iter_mut()
                .zip(&targets)
                .zip(&guess)
                .zip(&ended)
                .zip(&next)
                .zip(&last)
            {
                lane.state = if at_end(target) {
                    Err(self.lune_end())
                } else if ended {
                    Err(Self::solved(Search::first_round_root(next.0), last))
                } else {
                    lane.last = last;
                    start(target, guess).map(|mut search| {
                        search.go_on_from_first_step(next);
                        search
                    })
                };
            }
            if rounds.start < rounds.end
                && self.round_in_lanes(form, Self::difference_parts, &mut lanes)
            {
                rounds.start += 1;
            }
        } else {
            for ((lane, &target), &guess) in lanes.iter_mut().zip(&targets).zip(&guess) {
                lane.state = if at_end(target) {
                    Err(self.lune_end())
                } else {
                    start(target, guess)
                };
            }
        }
        self.search_rounds(&mut lanes, rounds, thin_lune);
        for (lane, o) in lanes.iter().zip(out.iter_mut()) {
            let solved = lane.solved();
            // A lune's chords all start on the circle: `sample_partial`'s
            // below-tangency case, written out (no choice of chord to make).
            let (sp, cp) = solved.sin_cos();
            *o = Some(Sample {
                direction: self.partial_point(sp, cp, lane.s, lane.tp),
                iterations: solved.iterations,
                converged: solved.converged,
            });
        }
    }
}

impl<T: Scalar> ParallelMap<T> {
    /// A batch's lanes at its points, (s, t') = (s, 2t − 1) with s and t
    /// clamped, no search yet, and each lane's g = |t'| (`sample`'s).
    #[inline(always)]
    fn lanes_at(&self, us: &[[T; 2]; BATCH]) -> ([LuneLane<T>; BATCH], [T; BATCH]) {
        let mut lanes = [LuneLane {
            s: T::ZERO,
            tp: T::ZERO,
            state: Err(self.lune_end()),
            last: Self::NO_EVALUATION,
        }; BATCH];
        let mut g = [T::ZERO; BATCH];
        for ((lane, g), u) in lanes.iter_mut().zip(&mut g).zip(us) {
            let (s, t) = (u[0].clamp01(), u[1].clamp01());
            (lane.s, lane.tp) = (s, T::TWO * t - T::ONE);
            *g = lane.tp.abs();
        }
        (lanes, g)
    }

    /// One round of the unfinished searches with their evaluations in
    /// lanes (`area_lanes` with `parts`, the lune's difference or the
    /// ellipse + lune's sum below the tangency, or `tangent_lanes`: the
    /// first round's, so `search_evaluation`'s bits), then each one's
    /// step, in f64 where a search goes on; returns whether it took the
    /// round. f64's guesses leave about half a lune's lanes searching after
    /// the first round (and seven in eight of an ellipse + lune's), f32's
    /// none on a lune and about one in seven on an ellipse + lune. A lane
    /// whose search has ended is evaluated at 0 and its value not used.
    #[inline(always)]
    fn round_in_lanes(
        &self,
        form: LuneArea,
        parts: impl Fn(&Self, T, T, T, (T, T, T)) -> (T, T, T),
        lanes: &mut [LuneLane<T>; BATCH],
    ) -> bool {
        // f32's guesses leave next to no search going (none on a lune,
        // about one lane in seven on an ellipse + lune): its rounds stay
        // one by one, and its batches the code they were.
        if is_f32_class::<T>() {
            return false;
        }
        let mut xs = [T::ZERO; BATCH];
        let mut searching = false;
        for (x, lane) in xs.iter_mut().zip(lanes.iter()) {
            if let Ok(search) = &lane.state {
                *x = search.x();
                searching = true;
            }
        }
        if !searching {
            return false;
        }
        let mut values = [(T::ZERO, T::ZERO, T::ZERO); BATCH];
        let mut last = [Self::NO_EVALUATION; BATCH];
        match form {
            LuneArea::Difference => self.area_lanes(&xs, &mut values, &mut last, parts),
            LuneArea::Thin => self.tangent_lanes(&xs, &mut values, &mut last),
        }
        for ((lane, &value), &last) in lanes.iter_mut().zip(&values).zip(&last) {
            if let Ok(search) = &mut lane.state {
                lane.last = last;
                if let Some(root) = search.advance((value.0, value.1, Some(value.2))) {
                    lane.state = Err(Self::solved(root, lane.last));
                }
            }
        }
        true
    }

    /// One evaluation of each unfinished search a round, for as many
    /// rounds as `rounds` holds or until every search has ended (§6, §18).
    #[inline(always)]
    fn search_rounds(
        &self,
        lanes: &mut [LuneLane<T>; BATCH],
        rounds: core::ops::Range<u32>,
        thin_lune: bool,
    ) {
        for _ in rounds {
            let mut searching = false;
            for lane in lanes.iter_mut() {
                if let Ok(search) = &mut lane.state {
                    let value = self.search_evaluation(search.x(), thin_lune, &mut lane.last);
                    match search.advance(value) {
                        Some(root) => lane.state = Err(Self::solved(root, lane.last)),
                        None => searching = true,
                    }
                }
            }
            if !searching {
                break;
            }
        }
    }

    /// [`Sampler::sample_batch`] of an ellipse + lune, [`BATCH`] points:
    /// the closed form of each point on an ellipse slice, the search of each
    /// point below the tangency from its guess (`start_phi`'s), its first
    /// round as one vector where it can be (`first_round_in_lanes`), then
    /// rounds in which each unfinished search makes one evaluation, then the
    /// points, each on the chord of its part (`sample_partial`'s). The same
    /// operations as `sample`'s, so the same bits.
    #[inline(never)]
    fn ellipse_lune_batch(
        &self,
        area_at_phi_u: T,
        lower_model: [T; 3],
        us: &[[T; 2]; BATCH],
        out: &mut [Option<Sample<T>>],
    ) {
        let half_f = self.cap.projected_solid_angle() * T::HALF;
        let pu = self.cap.phi_u();
        let floor = self.options.floor(half_f);
        let (mut lanes, g) = self.lanes_at(us);
        let targets = g.map(|g| g * half_f);
        let budget = self.options.budget::<T>();
        let mut rounds = 0..budget;
        // Every search's bracket, tolerance and floor, for the first step
        // (`Err` at budget 0: no search, no rounds).
        let shared = Search::start(self.options, T::ZERO, T::ZERO, pu, T::ZERO, floor);
        match shared {
            Ok(shared) if self.first_round_in_lanes().is_some() => {
                rounds = 1..budget;
                // The guesses in passes: the starts (`below_tangency_start`'s
                // polynomial in every lane, then its other branch where it
                // is taken), then the model's steps.
                let mut guess = [T::ZERO; BATCH];
                for (v, &g) in guess.iter_mut().zip(&g) {
                    *v = first_guess_polynomial(T::PI * g);
                }
                for (v, &g) in guess.iter_mut().zip(&g) {
                    if !first_guess_is_polynomial(T::PI * g) {
                        *v = first_guess_near_right_angle(T::PI * (T::ONE - g));
                    }
                }
                for v in guess.iter_mut() {
                    *v = v.min(pu);
                }
                for (v, &target) in guess.iter_mut().zip(&targets) {
                    *v = self.below_tangency_refined(area_at_phi_u, lower_model, target, *v);
                }
                let xs = guess.map(|guess| Search::start_x(T::ZERO, pu.max(T::ZERO), guess));
                let mut values = [(T::ZERO, T::ZERO, T::ZERO); BATCH];
                let mut last = [Self::NO_EVALUATION; BATCH];
                self.area_lanes(&xs, &mut values, &mut last, Self::sum_parts);
                let mut ended = [false; BATCH];
                let mut next = [(T::ZERO, T::ZERO, T::ZERO, T::ZERO); BATCH];
                advance_first_in_lanes(&shared, &xs, &targets, &values, &mut ended, &mut next);
                let firsts = ended.iter().zip(&next).zip(&last).zip(&guess);
                for ((lane, (&target, &g)), (((&ended, &next), &last), &guess)) in
                    lanes.iter_mut().zip(targets.iter().zip(&g)).zip(firsts)
                {
                    lane.state = if self.in_ellipse_slice(area_at_phi_u, target) {
                        self.start_phi(target, g)
                    } else if ended {
                        Err(Self::solved(Search::first_round_root(next.0), last))
                    } else {
                        lane.last = last;
                        Search::start(self.options, target, T::ZERO, pu, guess, floor)
                            .map(|mut search| {
                                search.go_on_from_first_step(next);
                                search
                            })
                            .map_err(|root| Self::solved(root, Self::NO_EVALUATION))
                    };
                }
                if rounds.start < rounds.end
                    && self.round_in_lanes(LuneArea::Difference, Self::sum_parts, &mut lanes)
                {
                    rounds.start += 1;
                }
            }
            _ => {
                for ((lane, &target), &g) in lanes.iter_mut().zip(&targets).zip(&g) {
                    lane.state = self.start_phi(target, g);
                }
            }
        }
        self.search_rounds(&mut lanes, rounds, false);
        for (lane, o) in lanes.iter().zip(out.iter_mut()) {
            let solved = lane.solved();
            let (sp, cp) = solved.sin_cos();
            let direction = if solved.phi < pu {
                self.partial_point_inline(sp, cp, lane.s, lane.tp)
            } else {
                self.ellipse_chord_point(sp, cp, lane.s, lane.tp)
            };
            *o = Some(Sample {
                direction,
                iterations: solved.iterations,
                converged: solved.converged,
            });
        }
    }

    /// [`Sampler::sample_batch`] of a fully visible cap, [`BATCH`] points
    /// at a time in passes: the ellipse slice's roots
    /// ([`x_plus_sin_root_sin_cos_lanes`], both of the fits' branches in
    /// every lane),
    /// the chord points up to z² (`ellipse_chord_point_parts`), then z's
    /// roots. The same operations as `sample`'s, so the same bits.
    #[inline(never)]
    fn full_batch(&self, us: &[[T; 2]; BATCH], out: &mut [Option<Sample<T>>]) {
        // `sample`'s c = π g and d = π (1 − g), g = |t'|, 1 − g = 2 min(t, 1 − t)
        // (loops, not `map`s, which the compiler leaves as calls).
        let mut st = [(T::ZERO, T::ZERO); BATCH];
        let mut c = [T::ZERO; BATCH];
        let mut d = [T::ZERO; BATCH];
        for (((st, c), d), u) in st.iter_mut().zip(&mut c).zip(&mut d).zip(us) {
            let (s, t) = (u[0].clamp01(), u[1].clamp01());
            *st = (s, t);
            *c = T::PI * (T::TWO * t - T::ONE).abs();
            *d = T::PI * (T::TWO * t.min(T::ONE - t));
        }
        let mut roots = [(T::ZERO, T::ONE); BATCH];
        x_plus_sin_root_sin_cos_lanes(&c, &d, &mut roots);
        let mut xyz = [(T::ZERO, T::ZERO, T::ZERO); BATCH];
        for ((p, &(s, t)), &(sp, cp)) in xyz.iter_mut().zip(&st).zip(&roots) {
            *p = self.ellipse_chord_point_parts(sp, cp, s, T::TWO * t - T::ONE);
        }
        for (o, &(x, y, z2)) in out.iter_mut().zip(&xyz) {
            *o = Some(Sample {
                direction: Vec3::new(x, y, z2.sqrt_pos()),
                iterations: 0,
                converged: true,
            });
        }
    }

    /// The area form whose evaluations a batch's first round of searches
    /// makes as one vector (§18), if any: a closed lune (the area
    /// difference, f32 or f64), an ellipse + lune below its tangency (the
    /// same passes with the sum) or a thin lune's tangent form, with
    /// sin α ≤ ½, so that
    /// y = sin α sin φ ≤ ½ in every lane and asin y − y and the gap's rest
    /// r(y) are their polynomials alone; on a host whose vector unit the
    /// compiler targets (elsewhere the passes' stores cost more than they
    /// save). A thin lune's series (microcontrollers) and its 12-point rule
    /// stay one by one.
    #[inline(always)]
    fn first_round_in_lanes(&self) -> Option<LuneArea> {
        let area = match self.plan {
            Plan::Lune { area, .. } => area,
            // Below the tangency, a circle slice plus an ellipse slice:
            // the closed lune's operations but for the sign.
            Plan::EllipseAndLune { .. } => LuneArea::Difference,
            Plan::Hidden | Plan::Full => return None,
        };
        let in_lanes = match area {
            LuneArea::Difference => is_at_most_f64::<T>(),
            LuneArea::Thin => self.tangent_lune(),
        };
        (SQRT_IN_OWN_PASS && in_lanes && self.cap.sin_cos_alpha().0 <= T::HALF).then_some(area)
    }

    /// A, A′ and A″ at every lane's φ of a closed lune or of an ellipse +
    /// lune below its tangency (`search_evaluation`'s operations, so its
    /// bits: the circle's `circle_parts`, then `parts`, the lune's
    /// `difference_parts` or the ellipse + lune's `sum_parts`) in passes: the
    /// sines and cosines, the square roots alone (libm's, which the compiler
    /// cannot see into), then the areas. `last` gets each lane's φ, sin φ
    /// and cos φ.
    #[inline(always)]
    fn area_lanes(
        &self,
        xs: &[T; BATCH],
        values: &mut [(T, T, T); BATCH],
        last: &mut [(T, T, T); BATCH],
        parts: impl Fn(&Self, T, T, T, (T, T, T)) -> (T, T, T),
    ) {
        let (_, ca) = self.cap.sin_cos_alpha();
        for (last, &x) in last.iter_mut().zip(xs) {
            let (sp, cp) = sin_cos_quadrant(x);
            *last = (x, sp, cp);
        }
        let mut rho = [T::ZERO; BATCH];
        for (rho, &(_, sp, cp)) in rho.iter_mut().zip(last.iter()) {
            *rho = cp.hypot_fast(ca * sp);
        }
        for ((value, &(x, sp, cp)), &rho) in values.iter_mut().zip(last.iter()).zip(&rho) {
            let circle = self.circle_parts(sp, cp, rho, |y, _| asin_minus_x_to_half(y));
            *value = parts(self, x, sp, cp, circle);
        }
    }

    /// A thin lune's tangent-form A, A′ and A″ at every lane's φ
    /// (`search_evaluation`'s operations, so its bits: the cap's
    /// [`Cap::lune_tangent_area`]) in passes, as
    /// [`Self::area_lanes`].
    #[inline(always)]
    fn tangent_lanes(
        &self,
        xs: &[T; BATCH],
        values: &mut [(T, T, T); BATCH],
        last: &mut [(T, T, T); BATCH],
    ) {
        let (_, ca) = self.cap.sin_cos_alpha();
        for (last, &x) in last.iter_mut().zip(xs) {
            let (sp, cp) = sin_cos_quadrant(x);
            *last = (x, sp, cp);
        }
        let mut rho = [T::ZERO; BATCH];
        for (rho, &(_, sp, cp)) in rho.iter_mut().zip(last.iter()) {
            *rho = cp.hypot_fast(ca * sp);
        }
        for ((value, &(x, sp, cp)), &rho) in values.iter_mut().zip(last.iter()).zip(&rho) {
            *value = self
                .cap
                .lune_tangent_parts(x, sp, cp, rho, tangent_gap_rest_to_half);
        }
    }
}

impl<T: Scalar> LuneLane<T> {
    /// The lane's solution: its search's, or the fallback of a search
    /// still going when the rounds end (§6).
    #[inline(always)]
    fn solved(&self) -> Solved<T> {
        match self.state {
            Ok(search) => ParallelMap::solved(search.give_up(), self.last),
            Err(solved) => solved,
        }
    }
}

/// The solution of `solve_phi`.
#[derive(Clone, Copy, Debug)]
struct Solved<T> {
    phi: T,
    /// sin φ and cos φ, when the solver has them.
    sin_cos: Option<(T, T)>,
    iterations: u32,
    converged: bool,
}

impl<T: Scalar> Solved<T> {
    /// sin φ and cos φ: the solver's, else one polynomial pair (§17)
    /// (φ ∈ [0, π/2]).
    #[inline(always)]
    fn sin_cos(&self) -> (T, T) {
        match self.sin_cos {
            Some(sc) => sc,
            None => sin_cos_quadrant(self.phi),
        }
    }
}

/// sin²(x/2).
#[inline]
fn sin2_half<T: Scalar>(x: T) -> T {
    let s = (x * T::HALF).sin();
    s * s
}

impl<T: Scalar> Sampler<T> for ParallelMap<T> {
    /// t' = 2t − 1; y = sign(t') A⁻¹(|t'| F/2); x = (1 − s) x_min + s x_max;
    /// z from the boundary disk where both chord ends are on the ellipse and
    /// from z² = (ρ − x)(ρ + x) where one is on the unit circle, each factor
    /// formed without cancellation (`ellipse_chord_point`, `partial_point`),
    /// so that z keeps full relative precision near the horizon (§4).
    ///
    /// Inlined with the fully visible cap's closed form; a partially visible
    /// cap's root finder is one call away (`sample_partial`).
    #[inline]
    fn sample(&self, u: [T; 2]) -> Option<Sample<T>> {
        let s = u[0].clamp01();
        let t = u[1].clamp01();
        let tp = T::TWO * t - T::ONE;
        match self.plan {
            Plan::Hidden => None,
            Plan::Full => {
                // The whole map is the ellipse slice's: g = (2φ + sin 2φ)/π,
                // with the remainder 1 − g = 2 min(t, 1 − t) exact.
                let g = tp.abs();
                let one_minus_g = T::TWO * t.min(T::ONE - t);
                let r = x_plus_sin_root(T::PI * g, T::PI * one_minus_g);
                Some(Sample {
                    direction: self.ellipse_chord_point(r.sin, r.cos, s, tp),
                    iterations: 0,
                    converged: true,
                })
            }
            _ => self.sample_partial(s, tp),
        }
    }

    /// The points in batches of 16, by the cap's case (§18): a fully
    /// visible cap's in passes that vectorise (`full_batch`), a lune's and
    /// an ellipse + lune's with their searches in lockstep (`lune_batch`,
    /// `ellipse_lune_batch`); the last n mod 16, and a hidden cap's, by
    /// `sample`. Bit for bit `sample`'s.
    fn sample_batch(&self, us: &[[T; 2]], out: &mut [Option<Sample<T>>]) -> usize {
        match self.plan {
            Plan::Lune { model, .. } => {
                in_batches(self, us, out, |u, o| self.lune_batch(model, u, o))
            }
            Plan::EllipseAndLune {
                area_at_phi_u,
                lower_model,
            } => in_batches(self, us, out, |u, o| {
                self.ellipse_lune_batch(area_at_phi_u, lower_model, u, o);
            }),
            Plan::Full => in_batches(self, us, out, |u, o| self.full_batch(u, o)),
            Plan::Hidden => sample_one_by_one(self, us, out),
        }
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

    /// t = ½ + sign(y) A(|y|)/F; s = (x − x_min)/(x_max − x_min), formed as
    /// ((ρ − x_min) − (ρ − x))/w with ρ − x = z²/(ρ + x) (§4).
    fn invert(&self, direction: Vec3<T>) -> Option<[T; 2]> {
        if matches!(self.plan, Plan::Hidden) || !direction.is_finite() {
            return None;
        }
        let (sa, _) = self.cap.sin_cos_alpha();
        let ay = direction.y.abs().min(sa);
        let phi = ay
            .atan2(((sa - ay) * (sa + ay)).sqrt_pos())
            .clamp_to(T::ZERO, self.phi_max());
        let f = self.cap.projected_solid_angle();
        let a = self.partial_area(phi) / f;
        let t = if direction.y.is_sign_negative() {
            T::HALF - a
        } else {
            T::HALF + a
        };
        let c = self.cap.chord(phi);
        let x = direction.x;
        let z = direction.z.max(T::ZERO);
        let w = self.cap.chord_width(&c);
        // x − x_min: directly where x is not near ρ, else as
        // (ρ − x_min) − (ρ − x) with ρ − x = z²/(ρ + x) from the accurate z.
        let x_minus_xmin = if x > c.rho * T::HALF {
            T::TWO * c.rho * sin2_half(c.psi_hi) - z * z / (c.rho + x)
        } else {
            x - self.chord_start(&c)
        };
        let s = if w > T::ZERO {
            x_minus_xmin / w
        } else {
            T::HALF
        };
        Some([s.clamp01(), t.clamp01()])
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::format;
    use std::vec::Vec;

    /// A lune's half area A(φ) = ∫₀^φ w(sin α sin φ') sin α cos φ' dφ' from
    /// the chord of §4 (w = 2ρ sin²((β + γ)/2), cos γ = cos α/ρ,
    /// sin γ = sqrt((sin α − y)(sin α + y))/ρ), independent of the map's
    /// closed forms: the integrand, and A on a fine grid by composite
    /// Simpson (cumulative), inverted by cubic Hermite interpolation.
    struct LuneTruth {
        alpha: f64,
        beta: f64,
        phi_u: f64,
        grid: Vec<(f64, f64, f64)>,
    }

    impl LuneTruth {
        fn density(&self, phi: f64) -> f64 {
            let (sa, ca) = self.alpha.sin_cos();
            let y = sa * phi.sin();
            let rho = (1.0 - y * y).sqrt();
            let gamma = (((sa - y) * (sa + y)).max(0.0).sqrt() / rho).atan2(ca / rho);
            let w = 2.0 * rho * ((self.beta + gamma) * 0.5).sin().powi(2);
            w * sa * phi.cos()
        }

        fn new(alpha: f64, beta: f64) -> Self {
            let p = ((alpha + beta).sin() * (alpha - beta).sin()).sqrt();
            let phi_u = p.atan2(alpha.cos() * beta.sin().abs());
            let mut t = LuneTruth {
                alpha,
                beta,
                phi_u,
                grid: Vec::new(),
            };
            let n = 4000;
            let h = phi_u / n as f64;
            let mut area = 0.0;
            t.grid.push((0.0, 0.0, t.density(0.0)));
            for i in 0..n {
                let (x0, x1) = (i as f64 * h, (i + 1) as f64 * h);
                area +=
                    h / 6.0 * (t.density(x0) + 4.0 * t.density(0.5 * (x0 + x1)) + t.density(x1));
                t.grid.push((x1, area, t.density(x1)));
            }
            t
        }

        fn half_area(&self) -> f64 {
            self.grid.last().unwrap().1
        }

        /// φ with A(φ) = g A_max.
        fn inverse(&self, g: f64) -> f64 {
            let target = g * self.half_area();
            let i = self
                .grid
                .partition_point(|p| p.1 < target)
                .clamp(1, self.grid.len() - 1);
            let ((x0, a0, d0), (x1, a1, d1)) = (self.grid[i - 1], self.grid[i]);
            let h = x1 - x0;
            // Newton on the cubic Hermite piece through both ends.
            let mut x = x0 + h * 0.5;
            for _ in 0..30 {
                let s = (x - x0) / h;
                let (h00, h10, h01, h11) = (
                    2.0 * s.powi(3) - 3.0 * s * s + 1.0,
                    s.powi(3) - 2.0 * s * s + s,
                    -2.0 * s.powi(3) + 3.0 * s * s,
                    s.powi(3) - s * s,
                );
                let a = h00 * a0 + h10 * h * d0 + h01 * a1 + h11 * h * d1;
                let d = self.density(x).max(1e-300);
                x = (x - (a - target) / d).clamp(x0, x1);
            }
            x
        }
    }

    /// Each thin lune reports the plan it is sampled by: the tangent form
    /// where the cap chose it (on hosts, for α up to about 0.9 in f32 and
    /// 1.45 in f64 at any thinness), else the series (α near π/2); a lune
    /// the closed difference serves is `Lune`. The plan follows the cap's
    /// method, which `lunes_take_the_method_their_conditioning_asks_for`
    /// judges against the conditioning written out.
    #[test]
    fn thin_lunes_report_their_plan() {
        fn check<T: crate::Scalar>(a: f64, rel: f64, want: ParallelPlan) {
            let cap = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(-a * (1.0 - rel))).unwrap();
            assert_eq!(
                ParallelMap::new(cap).plan(),
                want,
                "{} α={a} (α+β)/α={rel}",
                T::NAME
            );
        }
        for (a, rel) in [(0.01, 1e-3), (0.3, 0.1), (0.5, 1e-5)] {
            check::<f32>(a, rel, ParallelPlan::TangentLune);
        }
        for (a, rel) in [(0.01, 1e-4), (0.3, 1e-3), (1.2, 1e-6)] {
            check::<f64>(a, rel, ParallelPlan::TangentLune);
        }
        check::<f32>(1.55, 1e-3, ParallelPlan::ThinLune);
        check::<f64>(1.56, 1e-4, ParallelPlan::ThinLune);
        check::<f32>(0.3, 0.9, ParallelPlan::Lune);
    }

    /// The lune model's Taylor data against the independent integral: the
    /// slope at φ = 0 (from the chord there), the third derivative (a
    /// central difference of the integrand) and the tip's cubic closure
    /// A_max − A ≈ D (φ_u − φ)³ (from the integrand, ≈ 3D (φ_u − φ)² near the
    /// tip), each as `lune_end_model` holds it.
    #[test]
    fn lune_model_matches_the_lunes_taylor_data() {
        for alpha in [0.01, 0.1, 0.4, 1.0, 1.5] {
            for rel in [0.1, 0.3, 0.5, 0.7, 0.9, 0.99] {
                let beta = -alpha * rel;
                let truth = LuneTruth::new(alpha, beta);
                let map = ParallelMap::new(Cap::from_angles(alpha, beta).unwrap());
                let Plan::Lune { model, .. } = map.plan else {
                    panic!("not a lune plan: α={alpha} β={beta}");
                };
                let [p1, p2, p3, p4, p5] = model;
                let half = truth.half_area();
                let pu = truth.phi_u;
                let k = 3.0 - p1;
                let g3 = 6.0 * (3.0 * (p2 - p1) + 1.0 - p3);
                let closure = 1.0 + p1 + p2 + p3 + p4 + p5;
                let k_truth = truth.density(0.0) * pu / half;
                let h = 1e-3 * pu;
                let d2 = (2.0 * truth.density(h) - 2.0 * truth.density(0.0)) / (h * h);
                let g3_truth = d2 * pu.powi(3) / half;
                // Richardson on the O(δ) error of the tip estimate.
                let tip = |delta: f64| {
                    truth.density(pu - delta) / (3.0 * delta * delta) * pu.powi(3) / half
                };
                let c_truth = 2.0 * tip(1e-4 * pu) - tip(2e-4 * pu);
                let at = format!("α={alpha} β={beta}");
                assert!(
                    (k - k_truth).abs() <= 1e-9 * k_truth,
                    "k {k} {k_truth} {at}"
                );
                assert!(
                    (g3 - g3_truth).abs() <= 1e-5 * g3_truth.abs().max(1.0),
                    "g3 {g3} {g3_truth} {at}"
                );
                assert!(
                    (closure - c_truth).abs() <= 1e-3 * c_truth,
                    "closure {closure} {c_truth} {at}"
                );
            }
        }
    }

    /// An ellipse + lune's model below the tangency (`odd_quartic_model`)
    /// against the independent integral: the chord-length integrand of §4
    /// (below the tangency an ellipse + lune's chord is a lune's, x from
    /// ρ cos(β + γ) to ρ) gives the slopes k₀ = A′(0) φ_u / A(φ_u) and
    /// k₁ = A′(φ_u) φ_u / A(φ_u) the model holds, and A(φ_u) itself
    /// (composite Simpson) the plan's closed form
    /// a_x a_y (φ_u + sin φ_u cos φ_u) + L.
    #[test]
    fn ellipse_lune_model_matches_its_end_slopes() {
        for alpha in [0.01, 0.1, 0.4, 1.0, 1.5] {
            for rel in [0.02, 0.1, 0.3, 0.5, 0.7, 0.9, 0.98] {
                let beta = alpha * rel;
                let truth = LuneTruth::new(alpha, beta);
                let map = ParallelMap::new(Cap::from_angles(alpha, beta).unwrap());
                let Plan::EllipseAndLune {
                    area_at_phi_u,
                    lower_model: [k0, c3, c4],
                } = map.plan
                else {
                    panic!("not an ellipse + lune plan: α={alpha} β={beta}");
                };
                let (pu, a1) = (truth.phi_u, truth.half_area());
                let k0_truth = truth.density(0.0) * pu / a1;
                let k1_truth = truth.density(pu) * pu / a1;
                // c₃ = 4 − 3k₀ − k₁, c₄ = k₁ + 2k₀ − 3.
                let k1 = 4.0 - 3.0 * k0 - c3;
                let at = format!("α={alpha} β={beta}");
                assert!(
                    (area_at_phi_u - a1).abs() <= 1e-12 * a1,
                    "A(φ_u) {area_at_phi_u} {a1} {at}"
                );
                assert!(
                    (k0 - k0_truth).abs() <= 1e-9 * k0_truth,
                    "k0 {k0} {k0_truth} {at}"
                );
                assert!(
                    (k1 - k1_truth).abs() <= 1e-9 * k0_truth,
                    "k1 {k1} {k1_truth} {at}"
                );
                assert!((c4 - (k1 + 2.0 * k0 - 3.0)).abs() <= 1e-12, "c4 {c4} {at}");
            }
        }
    }

    /// The first guess on a lune against the independent inverse: within
    /// 5e-4 φ_u on lunes with α ≤ 0.6 and |β|/α ≥ 0.2 (measured: 4e-4),
    /// within 1e-3 φ_u at |β|/α = 0.1 (8.5e-4; the closure turns quartic as
    /// β → 0) and within 0.02 φ_u up to α = 1.5 (0.014). The
    /// two-coefficient model of `cubic_end_guess` that it replaced was off
    /// by up to 0.035 φ_u (0.03 at |β|/α = 0.1, 2e-3 at 0.9).
    #[test]
    fn lune_first_guess_is_close_to_the_inverse() {
        for alpha in [0.01, 0.1, 0.3, 0.6, 1.0, 1.5] {
            for rel in [0.1, 0.2, 0.4, 0.6, 0.8, 0.95] {
                let beta = -alpha * rel;
                let truth = LuneTruth::new(alpha, beta);
                let map = ParallelMap::new(Cap::from_angles(alpha, beta).unwrap());
                let Plan::Lune { model, .. } = map.plan else {
                    panic!("not a lune plan: α={alpha} β={beta}");
                };
                let bound = if alpha > 0.6 {
                    0.02
                } else if rel < 0.2 {
                    1e-3
                } else {
                    5e-4
                };
                let mut worst = 0.0f64;
                for i in 1..100 {
                    let g = i as f64 / 100.0;
                    worst = worst
                        .max((map.lune_guess(model, g) - truth.inverse(g)).abs() / truth.phi_u);
                }
                std::println!("α={alpha} β={beta}: {worst:.2e}");
                assert!(worst <= bound, "α={alpha} β={beta}: {worst:e} > {bound:e}");
            }
        }
    }
}
