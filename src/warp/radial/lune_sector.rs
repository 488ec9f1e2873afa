//! A lune's sector A_r(θ) = A_rC − A_rE and its first two derivatives (§5,
//! §6), with thin lunes cut into pieces that form no difference (§9).

use super::*;

impl<T: Scalar> RadialMap<T> {
    /// Lune only: r_C − r_E = z_E² / (r_C + r_E + 2 x_e cos θ), where z_E is
    /// the height of the cap boundary point on the ray,
    /// z_E = sin α cos β (cos χ − cos φ_u), χ its ellipse-polar angle
    /// ([`Cap::lune_boundary_height`] at χ: the thickness from the kept
    /// sin(α + β) near χ = 0, the better-conditioned pair of cos χ − cos φ_u
    /// near the tip; from |p(r_C)|² − |p(r_E)|² = z_E²).
    #[inline]
    pub(super) fn lune_gap(&self, ray: Ray<T>, er: EllipseRay<T>) -> T {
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
    pub(super) fn lune_part_eval(&self, ray: Ray<T>) -> (T, T, Option<T>) {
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
    pub(super) fn lune_part_area(&self, ray: Ray<T>) -> T {
        self.lune_part_eval(ray).0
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
    pub(super) fn lune_sector(&self, ray: Ray<T>, er: EllipseRay<T>, gap: T) -> T {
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
        let base = self.cap.lune_area_below_sc(phi_e, ratio);
        let wedge = integrate_4(T::ZERO, T::ONE, |v| {
            let y = y_c - h * v;
            let rho = ((T::ONE - y) * (T::ONE + y)).sqrt_pos();
            v * (T::TWO * y_c - h * v) / (rho + rho_c)
        });
        base + h * h * wedge + T::HALF * gap * gap * ray.sin * ray.cos
    }
}
