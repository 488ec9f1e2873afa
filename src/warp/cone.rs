//! Uniform solid-angle (cone) sampling of the whole cap, the baseline every
//! comparison is made against (§7).
//!
//! 1 − cos θ_c = s (1 − cos α) with 1 − cos α = 2 sin²(α/2), so that a
//! sun-sized cap does not collapse to a point; sin θ_c = sqrt(q (2 − q)),
//! q = s (1 − cos α); φ = 2π t;
//! ω = cos θ_c c + sin θ_c (cos φ e₁ + sin φ e₂), c = (cos β, 0, sin β),
//! e₁ = (−sin β, 0, cos β), e₂ = (0, 1, 0). Density 1/Ω, Ω = 2π(1 − cos α).
//! Samples below the horizon are returned (they carry zero weight) so that
//! stratification is not broken.

use crate::geometry::Vec3;
use crate::geometry::{Cap, CapError, Frame, Sight};
use crate::warp::{Sample, Sampler};
use crate::Scalar;

/// Uniform sampling of the cap's solid angle (§7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConeSampler<T> {
    sin_b: T,
    cos_b: T,
    /// 1 − cos α.
    vers_a: T,
    /// Ω = 2π (1 − cos α).
    solid_angle: T,
}

impl<T: Scalar> ConeSampler<T> {
    /// The cone sampler of a cap (takes only α and β from it), by value
    /// like [`crate::ParallelMap::new`] and [`crate::RadialMap::new`].
    #[inline]
    #[must_use]
    pub fn new(cap: Cap<T>) -> Self {
        let (sin_b, cos_b) = cap.sin_cos_beta();
        Self::from_parts(sin_b, cos_b, cap.one_minus_cos_alpha())
    }

    /// The cone sampler for aperture `alpha` and elevation `beta` directly,
    /// without the projected geometry a [`Cap`] computes (the baseline's own,
    /// minimal set-up). Same domain and errors as [`Cap::from_angles`].
    ///
    /// # Errors
    /// [`CapError::NotFinite`], [`CapError::ApertureOutOfRange`],
    /// [`CapError::ElevationOutOfRange`].
    pub fn from_angles(alpha: T, beta: T) -> Result<Self, CapError> {
        crate::geometry::check_angles(alpha, beta)?;
        let h = (alpha * T::HALF).sin();
        let (sin_b, cos_b) = beta.sin_cos();
        Ok(Self::from_parts(sin_b, cos_b.max(T::ZERO), T::TWO * h * h))
    }

    /// The cone sampler of a sphere light seen from a shading point, and the
    /// local frame, without the projected geometry a [`Cap`] computes: the
    /// formulas of [`Cap::from_sphere`] up to sin β, cos β and 1 − cos α
    /// (§8), so that the baseline pays only for its own set-up. The sampler
    /// equals `ConeSampler::new(Cap::from_sphere(..)?.0)` bit for bit.
    ///
    /// # Errors
    /// Those of [`Cap::from_sphere`].
    pub fn from_sphere(
        point: Vec3<T>,
        normal: Vec3<T>,
        centre: Vec3<T>,
        radius: T,
    ) -> Result<(Self, Frame<T>), CapError> {
        let v = Sight::of_sphere(point, normal, centre, radius)?;
        Ok((Self::from_parts(v.sin_b, v.cos_b, v.vers_a), v.frame))
    }

    /// The cone sampler of a distant light, and the local frame: the
    /// formulas of [`Cap::from_distant`] up to sin β, cos β and 1 − cos α
    /// (§8). Equals `ConeSampler::new(Cap::from_distant(..)?.0)` bit for bit.
    ///
    /// # Errors
    /// Those of [`Cap::from_distant`].
    pub fn from_distant(
        normal: Vec3<T>,
        direction: Vec3<T>,
        angular_radius: T,
    ) -> Result<(Self, Frame<T>), CapError> {
        let v = Sight::of_distant(normal, direction, angular_radius)?;
        Ok((Self::from_parts(v.sin_b, v.cos_b, v.vers_a), v.frame))
    }

    fn from_parts(sin_b: T, cos_b: T, vers_a: T) -> Self {
        Self {
            sin_b,
            cos_b,
            vers_a,
            solid_angle: T::TAU * vers_a,
        }
    }

    /// Ω, the cap's solid angle.
    #[inline]
    #[must_use]
    pub fn solid_angle(&self) -> T {
        self.solid_angle
    }

    #[inline]
    fn centre(&self) -> Vec3<T> {
        Vec3::new(self.cos_b, T::ZERO, self.sin_b)
    }

    #[inline]
    fn e1(&self) -> Vec3<T> {
        Vec3::new(-self.sin_b, T::ZERO, self.cos_b)
    }

    fn inside(&self, d: Vec3<T>) -> bool {
        let v = d - self.centre();
        let two_v = T::TWO * self.vers_a;
        let slack = T::from_f64(16.0) * T::EPSILON * (two_v.sqrt() + two_v + T::EPSILON);
        d.is_finite() && v.dot(v) <= two_v + slack
    }
}

impl<T: Scalar> Sampler<T> for ConeSampler<T> {
    /// Always `Some`: the cone is sampled whether or not it is visible.
    fn sample(&self, u: [T; 2]) -> Option<Sample<T>> {
        let s = u[0].clamp01();
        let t = u[1].clamp01();
        let q = s * self.vers_a;
        let cos_t = T::ONE - q;
        let sin_t = (q * (T::TWO - q)).sqrt_pos();
        let (sp, cp) = (T::TAU * t).sin_cos();
        let c = self.centre();
        let e1 = self.e1();
        let direction = Vec3::new(
            cos_t * c.x + sin_t * cp * e1.x,
            sin_t * sp,
            cos_t * c.z + sin_t * cp * e1.z,
        );
        Some(Sample {
            direction,
            iterations: 0,
            converged: true,
        })
    }

    /// 1/Ω inside the cap (above or below the horizon), 0 elsewhere. A cap
    /// whose Ω underflows below the smallest normal number (α ≲ 1e-19 in
    /// f32) has no finite density: its pdf is reported as 0 (documented
    /// clamp; its samples are the centre direction).
    fn pdf(&self, direction: Vec3<T>) -> T {
        if self.solid_angle >= T::MIN_POSITIVE && self.inside(direction) {
            T::ONE / self.solid_angle
        } else {
            T::ZERO
        }
    }

    /// Ω · max(cos θ, 0) (§7): samples below the horizon are kept and carry
    /// zero, so that stratification is not broken.
    #[inline]
    fn weight(&self, direction: Vec3<T>) -> T {
        self.solid_angle * direction.z.max(T::ZERO)
    }

    /// s = (1 − cos θ_c)/(1 − cos α) with 1 − cos θ_c = |ω − c|²/2;
    /// t = atan2(ω·e₂, ω·e₁)/(2π), wrapped to [0, 1).
    fn invert(&self, direction: Vec3<T>) -> Option<[T; 2]> {
        if !direction.is_finite() {
            return None;
        }
        let v = direction - self.centre();
        let s = T::HALF * v.dot(v) / self.vers_a;
        let phi = direction.y.atan2(direction.dot(self.e1()));
        let mut t = phi / T::TAU;
        if t < T::ZERO {
            t += T::ONE;
        }
        Some([s.clamp01(), t.clamp01()])
    }
}
