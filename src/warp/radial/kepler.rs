//! The lune part of an ellipse + lune, solved in the polar angle ψ of the
//! ray's point on the unit circle, where the sector is Kepler's equation
//! ψ − x_e sin ψ = 2A (§5, §14).

use super::*;

/// The first guess of ψ with ψ − e sin ψ = m, e = x_e ∈ [0, 1] given with
/// 1 − e (§5, §6; see `RadialMap::solve_circle_angle`): Cardano's
/// root of the cubic
/// (1 − e) ψ + e ψ³/6 = m, then one Newton step on
/// (1 − e) ψ + e (ψ³/6 − ψ⁵/120 + ψ⁷/5040). [`KeplerCubic`]'s halves
/// about its one square root.
#[inline]
pub(super) fn kepler_guess<T: Scalar>(m: T, one_minus_e: T, e: T) -> T {
    let cubic = KeplerCubic::new(one_minus_e, e);
    let root = cubic.radicand(m).sqrt_pos();
    cubic.guess(m, root)
}

/// [`kepler_guess`] in two halves about its square root, so that a batch
/// takes them in passes (the roots alone, §18); the per-cap terms
/// 6/e, p/3 = 2(1 − e)/e with it.
#[derive(Clone, Copy)]
pub(super) struct KeplerCubic<T> {
    one_minus_e: T,
    e: T,
    six_over_e: T,
    third: T,
}

impl<T: Scalar> KeplerCubic<T> {
    /// The cubic of 1 − e and e.
    #[inline(always)]
    pub(super) fn new(one_minus_e: T, e: T) -> Self {
        let six_over_e = T::from_f64(6.0) / e;
        Self {
            one_minus_e,
            e,
            six_over_e,
            third: one_minus_e * six_over_e / T::from_f64(3.0),
        }
    }

    /// Below e = 10⁻³ the equation is almost linear: ψ = m/(1 − e).
    #[inline(always)]
    fn linear(&self) -> bool {
        self.e < T::from_f64(1e-3)
    }

    /// Cardano's radicand q²/4 + p³/27 at m, q = 6m/e (0 where the guess is
    /// linear).
    #[inline(always)]
    pub(super) fn radicand(&self, m: T) -> T {
        if self.linear() {
            return T::ZERO;
        }
        let q = m * self.six_over_e;
        q * q * T::from_f64(0.25) + self.third * self.third * self.third
    }

    /// The guess at m from `root`, the radicand's square root.
    #[inline(always)]
    pub(super) fn guess(&self, m: T, root: T) -> T {
        let (one_minus_e, e, third) = (self.one_minus_e, self.e, self.third);
        let psi = if self.linear() {
            m / one_minus_e.max(T::HALF)
        } else {
            let q = m * self.six_over_e;
            let w = guess_cbrt(q * T::HALF + root);
            // q/(w² + p/3 + p²/(9w²)) with one division.
            let w2 = w * w;
            let den = w2 * (w2 + third) + third * third;
            if den > T::ZERO && den.is_finite() {
                q * w2 / den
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
}

impl<T: Scalar> RadialMap<T> {
    /// Ellipse + lune: A_rC as a function of the polar angle ψ (about the
    /// origin) of the ray's point on the unit circle, with its first two
    /// derivatives, from sin ψ and cos ψ. The sector from the ellipse centre
    /// is the disk's sector ψ/2 less the triangle ½ x_e sin ψ (§5), so
    /// A = ½(ψ − x_e sin ψ) = ½[(ψ − sin ψ) + (1 − x_e) sin ψ],
    /// dA/dψ = ½(1 − x_e cos ψ) = ½[(1 − x_e) + x_e (1 − cos ψ)] and
    /// d²A/dψ² = ½ x_e sin ψ: sums of non-negative terms, with ψ − sin ψ by
    /// its series below 1 ([`x_minus_sin`]) and 1 − cos ψ = sin²ψ/(1 + cos ψ).
    #[inline]
    pub(super) fn circle_angle_eval(&self, psi: T, sp: T, cp: T) -> (T, T, Option<T>) {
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

    /// cos ψ − x_e = (1 − x_e) − sin²ψ/(1 + cos ψ), the circle point's
    /// offset from the ellipse centre along x, r_C cos θ (§5), without
    /// cancellation; ≥ 0 on the lune part (θ ≤ φ_l ≤ π/2), clamped.
    #[inline(always)]
    pub(super) fn circle_point_offset(&self, sp: T, cp: T) -> T {
        (self.cap.one_minus_xe() - sp * sp / (T::ONE + cp)).max(T::ZERO)
    }

    /// Ellipse + lune: (sin ψ, cos ψ) of the circle point (cos ψ, sin ψ)
    /// that ends the lune part's ray (θ ≤ φ_l) whose sector A_rC is
    /// `target`, with the search's evaluations and convergence; ψ ∈ [0, ψ_l]:
    /// ψ − x_e sin ψ = 2 · target is Kepler's equation (eccentricity x_e),
    /// whose area function is smooth and cheap (one sin/cos, no ray per
    /// evaluation; see `circle_angle_eval`). First guess (§6): the cubic
    /// (1 − x_e) ψ + x_e ψ³/6 = m of the series, solved by Cardano's formula
    /// in the cancellation-free form ψ = q/(w² + p/3 + p²/(9w²)),
    /// w³ = q/2 + sqrt(q²/4 + p³/27), p = 6(1 − x_e)/x_e, q = 6m/x_e
    /// (m/(1 − x_e) where x_e < 10⁻³, almost linear), then one Newton step on
    /// the series to ψ⁷. Halley steps follow, stopped at the area's rounding
    /// floor; the root's sine and cosine are the last evaluation's, rotated.
    pub(super) fn solve_circle_angle(
        &self,
        plan: &EllipseLunePlan<T>,
        target: T,
    ) -> ((T, T), u32, bool) {
        let mut last = (T::ZERO, T::ZERO, T::ONE);
        let root = match self.circle_angle_search(plan, target) {
            Ok(search) => search.run(|psi| {
                let (value, at) = self.circle_angle_at(psi);
                last = at;
                value
            }),
            Err(root) => root,
        };
        self.circle_angle_root(last, root)
    }

    /// [`RadialMap::solve_circle_angle`]'s search of `target`, set up from
    /// its first guess; `Err` with the guess at budget 0.
    #[inline]
    pub(super) fn circle_angle_search(
        &self,
        plan: &EllipseLunePlan<T>,
        target: T,
    ) -> Result<Search<T>, Root<T>> {
        let xe = self.cap.ellipse().centre_x;
        let omx = self.cap.one_minus_xe();
        let m = T::TWO * target.max(T::ZERO);
        let guess = kepler_guess(m, omx, xe).clamp_to(T::ZERO, plan.psi_max);
        self.circle_angle_search_from(plan, target, guess)
    }

    /// The cubic of [`RadialMap::circle_angle_search`]'s guess, for a
    /// batch's passes.
    #[inline(always)]
    pub(super) fn circle_angle_cubic(&self) -> KeplerCubic<T> {
        KeplerCubic::new(self.cap.one_minus_xe(), self.cap.ellipse().centre_x)
    }

    /// [`RadialMap::circle_angle_search`] from its guess (in [0, ψ_l]).
    #[inline(always)]
    pub(super) fn circle_angle_search_from(
        &self,
        plan: &EllipseLunePlan<T>,
        target: T,
        guess: T,
    ) -> Result<Search<T>, Root<T>> {
        Search::start(
            self.options,
            target,
            T::ZERO,
            plan.psi_max,
            guess,
            self.options.floor(plan.k),
        )
    }

    /// One evaluation of [`RadialMap::solve_circle_angle`]'s search at ψ,
    /// with (ψ, sin ψ, cos ψ) for the ray.
    #[inline]
    pub(super) fn circle_angle_at(&self, psi: T) -> (Evaluation<T>, (T, T, T)) {
        // ψ ∈ [0, ψ_l] ⊂ [0, π/2]: one polynomial pair (§17).
        let (sp, cp) = sin_cos_quadrant(psi);
        (self.circle_angle_eval(psi, sp, cp), (psi, sp, cp))
    }

    /// (sin ψ, cos ψ) at [`RadialMap::solve_circle_angle`]'s root, from the
    /// last evaluation's (ψ, sin ψ, cos ψ) rotated to it, with the root's
    /// evaluations and convergence.
    #[inline]
    pub(super) fn circle_angle_root(&self, last: (T, T, T), root: Root<T>) -> ((T, T), u32, bool) {
        let sc = rotate_small(last, root.x).unwrap_or_else(|| sin_cos_quadrant(root.x));
        (sc, root.iterations, root.converged)
    }
}
