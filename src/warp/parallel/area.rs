//! The parallel map's partial area A(φ) below the height y = sin α sin φ
//! and its first two derivatives (the table of §4): ellipse slices, circle
//! slices and, for a thin lune, its integrated chord (§9, §12).

use super::*;

impl<T: Scalar> ParallelMap<T> {
    /// A_C(y) = ∫₀^y (sqrt(1 − y'²) − x_e) dy' = y (1 − x_e) + (I(y) − y),
    /// with I(y) − y = ½[(asin y − y) − y · y²/(1 + ρ)] (§4, §9: both
    /// brackets are cancellation-free for tiny caps, x_e ≈ 1), given
    /// asin y − y ([`asin_minus_x`]).
    #[inline(always)]
    fn circle_slice(&self, y: T, rho: T, asin_rest: T) -> T {
        let i_minus_y = T::HALF * (asin_rest - y * y * y / (T::ONE + rho));
        y * self.cap.one_minus_xe() + i_minus_y
    }

    /// The circle slice A_C at y = sin α sin φ and its two derivatives in φ
    /// (the table of §4), given sin φ, cos φ, ρ = hypot(cos φ, cos α sin φ)
    /// and asin y − y (`asin_rest`, [`asin_minus_x`] or, where y ≤ ½ in
    /// every lane of a batch, its polynomial alone).
    #[inline(always)]
    pub(super) fn circle_parts(
        &self,
        sp: T,
        cp: T,
        rho: T,
        asin_rest: impl Fn(T, T) -> T,
    ) -> (T, T, T) {
        let (sa, _) = self.cap.sin_cos_alpha();
        let y = sa * sp;
        let rho_minus_xe = self.cap.one_minus_xe() - y * y / (T::ONE + rho);
        let d = rho_minus_xe * sa * cp;
        let dd = -sa * (y * sa * cp * cp / rho + rho_minus_xe * sp);
        (self.circle_slice(y, rho, asin_rest(y, rho)), d, dd)
    }

    /// A closed lune's A, A' and A'' (the circle slice minus the half
    /// ellipse slice, §4) from the circle's `circle_parts`.
    #[inline(always)]
    pub(super) fn difference_parts(
        &self,
        phi: T,
        sp: T,
        cp: T,
        (c, dc, ddc): (T, T, T),
    ) -> (T, T, T) {
        let e = self.cap.ellipse();
        let axay = e.semi_x * e.semi_y;
        let two_e = axay * (phi + sp * cp);
        let d_two_e = T::TWO * axay * cp * cp;
        let dd_two_e = T::from_f64(-4.0) * axay * sp * cp;
        (
            (c - T::HALF * two_e).max(T::ZERO),
            dc - T::HALF * d_two_e,
            ddc - T::HALF * dd_two_e,
        )
    }

    /// An ellipse + lune's A, A' and A'' below the tangency, φ ≤ φ_u (the
    /// circle slice plus the half ellipse slice, §4) from the circle's
    /// `circle_parts`.
    #[inline(always)]
    pub(super) fn sum_parts(&self, phi: T, sp: T, cp: T, (c, dc, ddc): (T, T, T)) -> (T, T, T) {
        let e = self.cap.ellipse();
        let axay = e.semi_x * e.semi_y;
        let two_e = axay * (phi + sp * cp);
        let d_two_e = T::TWO * axay * cp * cp;
        let dd_two_e = T::from_f64(-4.0) * axay * sp * cp;
        (
            c + T::HALF * two_e,
            dc + T::HALF * d_two_e,
            ddc + T::HALF * dd_two_e,
        )
    }

    /// Partial area A(y(φ)) of the upper half of the region below height
    /// y = sin α sin φ (the table of §4). Thin lunes integrate the
    /// chord length instead of subtracting (§9): by the Legendre series of
    /// the 12-point rule's nodes where that is accurate to rounding, else by
    /// the rule itself on [0, φ].
    #[must_use]
    pub fn partial_area(&self, phi: T) -> T {
        self.area_and_density(phi).0
    }

    /// A(φ) and dA/dφ, with the half-ellipse slice
    /// A_E = ½ a_x a_y (φ + sin φ cos φ) (§4). The derivative comes from the
    /// same closed forms, d(2E)/dφ = 2 a_x a_y cos²φ and
    /// dA_C/dφ = (ρ − x_e) sin α cos φ with ρ − x_e = (1 − x_e) − y²/(1 + ρ),
    /// so that no chord needs evaluating; thin lunes use the chord length
    /// w sin α cos φ of their integrand.
    pub(super) fn area_and_density(&self, phi: T) -> (T, T) {
        let (sp, cp) = phi.sin_cos();
        let (a, d, _) = self.area_and_density_sc(phi, sp, cp);
        (a, d)
    }

    /// [`Self::area_and_density`] given sin φ and cos φ, with d²A/dφ² where
    /// it is a closed form (for Halley's step, §6):
    /// d²(2E)/dφ² = −4 a_x a_y sin φ cos φ and, with dρ/dφ = −y sin α cos φ/ρ,
    /// d²A_C/dφ² = −sin α [y sin α cos²φ/ρ + (ρ − x_e) sin φ].
    #[inline]
    pub(super) fn area_and_density_sc(&self, phi: T, sp: T, cp: T) -> (T, T, Option<T>) {
        let (_, ca) = self.cap.sin_cos_alpha();
        let e = self.cap.ellipse();
        let axay = e.semi_x * e.semi_y;
        let two_e = axay * (phi + sp * cp);
        let d_two_e = T::TWO * axay * cp * cp;
        let dd_two_e = T::from_f64(-4.0) * axay * sp * cp;
        let circle = || self.circle_parts(sp, cp, cp.hypot_fast(ca * sp), asin_minus_x);
        match self.plan {
            Plan::Hidden => (T::ZERO, T::ZERO, None),
            Plan::Full => (two_e, d_two_e, Some(dd_two_e)),
            Plan::EllipseAndLune { .. } => {
                if phi <= self.cap.phi_u() {
                    let (a, d, dd) = self.sum_parts(phi, sp, cp, circle());
                    (a, d, Some(dd))
                } else {
                    (two_e + self.cap.half_lune(), d_two_e, Some(dd_two_e))
                }
            }
            Plan::Lune { area, .. } => match area {
                LuneArea::Difference => {
                    let (a, d, dd) = self.difference_parts(phi, sp, cp, circle());
                    (a, d, Some(dd))
                }
                LuneArea::Thin if self.tangent_lune() => {
                    let (a, d, c) = self.cap.lune_tangent_area(phi, sp, cp);
                    (a, d, Some(c))
                }
                LuneArea::Thin => self.cap.lune_area_density_curvature(phi),
            },
        }
    }
}
