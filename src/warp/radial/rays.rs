//! Rays from the ellipse centre (§5): a ray's distances to the unit circle
//! and to the ellipse, formed without cancellation, and the sectors they
//! bound in closed form.

use super::*;

/// A ray from the ellipse centre: sin θ, cos θ and the distances to the unit
/// circle and to the ellipse along it.
#[derive(Clone, Copy, Debug)]
pub(super) struct Ray<T> {
    pub(super) sin: T,
    pub(super) cos: T,
    /// r_C(θ) = (1 − x_e²) / (sqrt(1 − x_e² sin²θ) + x_e cos θ) (§5, the form
    /// without cancellation for cos θ ≥ 0).
    pub(super) r_c: T,
    /// sqrt(1 − x_e² sin²θ) = r_C + x_e cos θ.
    pub(super) root: T,
}

/// Where a ray meets the ellipse: the ellipse-polar angle χ of the point,
/// tan χ = |sin β| tan θ, its sine and cosine, and the distance r_E (§5).
#[derive(Clone, Copy, Debug)]
pub(super) struct EllipseRay<T> {
    /// tan χ = |sin β| tan θ numerator and denominator: χ = atan2(num, den),
    /// formed only where an area needs the angle.
    pub(super) num: T,
    pub(super) den: T,
    pub(super) sin_chi: T,
    pub(super) cos_chi: T,
    pub(super) r_e: T,
    /// cos²θ + sin²β sin²θ = (a_x / r_E)².
    pub(super) h2: T,
}

impl<T: Scalar> RadialMap<T> {
    #[inline]
    pub(super) fn ray(&self, theta: T) -> Ray<T> {
        let (s, c) = theta.sin_cos();
        self.ray_sc(s, c)
    }

    /// [`RadialMap::ray`] for θ ∈ [0, π/2] (the θ chart's angles, up to
    /// π/4): in f32 its sine and cosine by one polynomial pair, without a branch
    /// ([`sin_cos_quadrant`]).
    #[inline]
    pub(super) fn ray_in_quadrant(&self, theta: T) -> Ray<T> {
        let (s, c) = sin_cos_quadrant(theta);
        self.ray_sc(s, c)
    }

    /// The ray of direction (c, s)/n, n = hypot(c, s) > 0 (c ≥ 0), and n:
    /// with R = hypot(c, s sqrt(1 − x_e²)) = n · sqrt(1 − x_e² sin²θ),
    /// r_C = (1 − x_e²) n/(R + x_e c) and the root R/n, so that the two
    /// square roots are independent and one division by n remains (the
    /// critical path of [`RadialMap::ray_sc`] after a normalisation; the
    /// ray's r_C of §5). `None` where n = 0.
    #[inline]
    pub(super) fn ray_scaled(&self, s: T, c: T) -> Option<(Ray<T>, T)> {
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
    pub(super) fn ray_scaled_in_range(&self, s: T, c: T) -> (Ray<T>, T) {
        let [n2, big_r2] = self.ray_scaled_radicands(s, c);
        self.ray_scaled_from_roots(s, c, n2.sqrt(), big_r2.sqrt())
    }

    /// The two squares whose roots [`RadialMap::ray_scaled_in_range`]
    /// takes: n² = c² + s² and R² = c² + s² (1 − x_e²).
    #[inline(always)]
    pub(super) fn ray_scaled_radicands(&self, s: T, c: T) -> [T; 2] {
        [c * c + s * s, c * c + s * s * self.one_minus_xe2]
    }

    /// [`RadialMap::ray_scaled_in_range`] given n and R (the roots of
    /// [`RadialMap::ray_scaled_radicands`]).
    #[inline(always)]
    pub(super) fn ray_scaled_from_roots(&self, s: T, c: T, n: T, big_r: T) -> (Ray<T>, T) {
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
    pub(super) fn ray_sc(&self, s: T, c: T) -> Ray<T> {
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
    pub(super) fn ellipse_ray(&self, ray: Ray<T>) -> EllipseRay<T> {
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
    pub(super) fn circle_sector(&self, ray: Ray<T>) -> T {
        let xe = self.cap.ellipse().centre_x;
        let sin_psi = ray.r_c * ray.sin;
        let psi_minus_sin = asin_minus_x(sin_psi, xe + ray.r_c * ray.cos);
        T::HALF * (psi_minus_sin + self.cap.one_minus_xe() * sin_psi)
    }

    /// χ(θ) = atan2(|sin β| sin θ, cos θ), so A_rE(θ) = ½ a_x a_y χ (§5).
    #[inline]
    pub(super) fn chi(&self, ray: Ray<T>) -> T {
        (self.cap.sin_cos_beta().0.abs() * ray.sin).atan2(ray.cos)
    }

    /// r_E(θ) = a_x / sqrt(cos²θ + sin²β sin²θ), written
    /// sin α / hypot(cos θ / |sin β|, sin θ) so that a tiny |sin β| (whose
    /// a_x = sin α |sin β| may underflow) still gives r_E(π/2) = sin α.
    #[inline]
    pub(super) fn r_e(&self, ray: Ray<T>) -> T {
        let sb = self.cap.sin_cos_beta().0.abs();
        if sb > T::ZERO {
            self.cap.sin_cos_alpha().0 / (ray.cos / sb).hypot(ray.sin)
        } else {
            T::ZERO
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::{Cap, RadialMap, Scalar};

    /// `ray_scaled` at every scale of normal (c, s), from where c² + s²
    /// underflows to where it overflows: the ray's direction, n and r_C
    /// against the formulas in f64 on the unscaled inputs: (c, s)/hypot(c, s)
    /// and r_C = (1 − x_e²)/(sqrt(1 − x_e² sin²θ) + x_e cos θ) (§5).
    /// (Below the normal range n itself is subnormal and keeps too few
    /// digits; the crate's rays are never there.)
    fn check<T: Scalar>(scales: &[f64], eps: f64) {
        let map =
            RadialMap::new(Cap::<T>::from_angles(T::from_f64(0.4), T::from_f64(-0.2)).unwrap());
        let xe = map.cap.ellipse().centre_x.to_f64();
        for &k in scales {
            for (c0, s0) in [
                (0.8f64, 0.6f64),
                (0.1, 0.995),
                (1.0, 0.0),
                (0.0, 1.0),
                (0.6, 0.3),
            ] {
                let (c, s) = (T::from_f64(c0 * k), T::from_f64(s0 * k));
                let (cf, sf) = (c.to_f64() / k, s.to_f64() / k);
                let n = cf.hypot(sf);
                let (want_c, want_s) = (cf / n, sf / n);
                let want_rc =
                    (1.0 - xe * xe) / ((1.0 - xe * xe * want_s * want_s).sqrt() + xe * want_c);
                let (ray, got_n) = map.ray_scaled(s, c).unwrap();
                let tol = 4.0 * eps;
                assert!(
                    (ray.cos.to_f64() - want_c).abs() <= tol,
                    "cos at scale {k}: {} against {want_c} ({c0}, {s0})",
                    ray.cos.to_f64()
                );
                assert!((ray.sin.to_f64() - want_s).abs() <= tol, "sin at scale {k}");
                assert!(
                    (got_n.to_f64() / (n * k) - 1.0).abs() <= tol,
                    "n at scale {k}"
                );
                assert!(
                    (ray.r_c.to_f64() / want_rc - 1.0).abs() <= 8.0 * eps,
                    "r_C at scale {k}"
                );
            }
        }
        assert!(map.ray_scaled(T::ZERO, T::ZERO).is_none());
    }

    /// The radial map's partial area A_r(θ) of a fully visible cap, whose
    /// projected region is the ellipse (§3), against the sector integral
    /// ∫₀^θ ½ r(φ)² dφ about the ellipse centre, r the distance to the
    /// ellipse ((x − x_e)/a_x)² + (y/a_y)² = 1, by composite Simpson on
    /// 20 000 intervals (f64).
    #[test]
    fn partial_area_of_a_full_cap_is_the_ellipse_sector() {
        for (a, b) in [(0.4f64, 0.9f64), (0.3, 0.31), (1.2, 1.3), (0.05, 1.5)] {
            let cap = Cap::<f64>::from_angles(a, b).unwrap();
            let map = RadialMap::new(cap);
            let e = cap.ellipse();
            let (ax, ay) = (e.semi_x, e.semi_y);
            // The ellipse's distance from its centre along the angle p.
            let r = |p: f64| 1.0 / ((p.cos() / ax).powi(2) + (p.sin() / ay).powi(2)).sqrt();
            for theta in [0.3f64, 1.0, 2.0, 3.0, core::f64::consts::PI] {
                let n = 20_000;
                let h = theta / n as f64;
                let mut sum = 0.5 * r(0.0).powi(2) + 0.5 * r(theta).powi(2);
                for k in 1..n {
                    let w = if k % 2 == 1 { 4.0 } else { 2.0 };
                    sum += w * 0.5 * r(k as f64 * h).powi(2);
                }
                let want = sum * h / 3.0;
                let got = map.partial_area(theta);
                assert!(
                    (got / want - 1.0).abs() < 1e-6,
                    "α {a}, β {b}, θ {theta}: {got} against {want}"
                );
            }
        }
    }

    #[test]
    fn ray_scaled_holds_at_every_scale() {
        check::<f32>(
            &[1e-37, 1e-25, 1e-19, 1e-3, 1.0, 1e3, 1e19, 1e25, 1e37],
            f32::EPSILON as f64,
        );
        check::<f64>(
            &[1e-300, 1e-160, 1e-3, 1.0, 1e3, 1e160, 1e300],
            f64::EPSILON,
        );
    }
}
