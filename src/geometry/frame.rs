//! Vectors and the shading frame (§1, §8).
//!
//! The samplers work in the local frame of a shading point: **Z** is the
//! surface normal, **X** the direction towards the light's centre projected
//! onto the tangent plane, **Y** = Z × X. A [`Frame`] maps local directions to
//! world space and back.

use crate::scalar::{is_f32_class, F64_IN_HARDWARE};
use crate::Scalar;
use core::ops::{Add, Mul, Neg, Sub};

/// A 3-vector (a direction or a point).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec3<T> {
    /// First component.
    pub x: T,
    /// Second component.
    pub y: T,
    /// Third component.
    pub z: T,
}

impl<T: Scalar> Vec3<T> {
    /// Builds a vector from its components.
    #[inline]
    #[must_use]
    pub const fn new(x: T, y: T, z: T) -> Self {
        Self { x, y, z }
    }

    /// Dot product.
    #[inline]
    #[must_use]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Cross product `self × o`.
    #[inline]
    #[must_use]
    pub fn cross(self, o: Self) -> Self {
        Self::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }

    /// Euclidean length, without overflow for large components (§8).
    ///
    /// f32-class components on a target with f64 hardware: the sum of
    /// squares in f64 and one square root, rounded once (no finite f32
    /// square overflows or underflows in f64: within half an ulp, one
    /// correctly rounded step instead of two `hypot` calls). Elsewhere
    /// (f64, and f32 where f64 is emulated) `hypot(hypot(x, y), z)`.
    #[inline]
    #[must_use]
    pub fn length(self) -> T {
        if let Some(l2) = self.length_squared_in_f64() {
            return T::from_f64(Scalar::sqrt(l2));
        }
        self.x.hypot(self.y).hypot(self.z)
    }

    /// |v|² in f64, for f32-class components where f64 is hardware (see
    /// [`Vec3::length`]); `None` elsewhere.
    #[inline(always)]
    fn length_squared_in_f64(self) -> Option<f64> {
        if F64_IN_HARDWARE && is_f32_class::<T>() {
            let (x, y, z) = (self.x.to_f64(), self.y.to_f64(), self.z.to_f64());
            Some(x * x + y * y + z * z)
        } else {
            None
        }
    }

    /// `true` when every component is finite.
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// The vector scaled to unit length, or `None` when it is zero or has a
    /// non-finite component. Accurate for subnormal and huge components
    /// (§8; f32 through f64 as in [`Vec3::length`]).
    #[inline]
    #[must_use]
    pub fn normalized(self) -> Option<Self> {
        // f32 through f64 (see `length`): every component divided by the
        // f64 length, rounded once. Zero and non-finite vectors give a
        // zero, infinite or NaN sum of squares.
        if let Some(l2) = self.length_squared_in_f64() {
            if !(l2 > 0.0 && l2.is_finite()) {
                return None;
            }
            let inv = 1.0 / Scalar::sqrt(l2);
            return Some(Self::new(
                T::from_f64(self.x.to_f64() * inv),
                T::from_f64(self.y.to_f64() * inv),
                T::from_f64(self.z.to_f64() * inv),
            ));
        }
        // Scale by the largest component first: subnormal components keep
        // too few bits for their length, and 1/|v| may overflow.
        // (`max` passes over a NaN component: test each one.)
        let m = self.x.abs().max(self.y.abs()).max(self.z.abs());
        if !(m > T::ZERO && self.is_finite()) {
            return None;
        }
        let v = Self::new(self.x / m, self.y / m, self.z / m);
        let l = v.length();
        Some(Self::new(v.x / l, v.y / l, v.z / l))
    }
}

/// From a `mint` vector (feature `mint`): glam's, nalgebra's and cgmath's
/// vectors convert into `mint::Vector3` and so into `Vec3`, field by field.
#[cfg(feature = "mint")]
impl<T> From<mint::Vector3<T>> for Vec3<T> {
    #[inline]
    fn from(v: mint::Vector3<T>) -> Self {
        Vec3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

/// Into a `mint` vector (feature `mint`): the inverse of
/// `From<mint::Vector3<T>>`.
#[cfg(feature = "mint")]
impl<T> From<Vec3<T>> for mint::Vector3<T> {
    #[inline]
    fn from(v: Vec3<T>) -> Self {
        mint::Vector3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

impl<T: Scalar> Add for Vec3<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<T: Scalar> Sub for Vec3<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<T: Scalar> Mul<T> for Vec3<T> {
    type Output = Self;
    #[inline]
    fn mul(self, k: T) -> Self {
        Self::new(self.x * k, self.y * k, self.z * k)
    }
}

impl<T: Scalar> Neg for Vec3<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}

/// An orthonormal frame: the local axes X, Y, Z expressed in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame<T> {
    /// Local X (towards the light's centre, in the tangent plane).
    pub x: Vec3<T>,
    /// Local Y = Z × X.
    pub y: Vec3<T>,
    /// Local Z, the surface normal.
    pub z: Vec3<T>,
}

impl<T: Scalar> Frame<T> {
    /// The frame whose Z is the unit normal `n` and whose X is the unit
    /// tangent `x` (caller guarantees orthonormality); Y = Z × X.
    #[inline]
    #[must_use]
    pub fn from_normal_and_tangent(n: Vec3<T>, x: Vec3<T>) -> Self {
        Self {
            x,
            y: n.cross(x),
            z: n,
        }
    }

    /// A frame with Z = `n` (unit) and an arbitrary tangent X, chosen without
    /// branches on the direction except the sign of n.z (the construction of
    /// Duff et al. 2017, "Building an orthonormal basis, revisited"): used
    /// when the light's centre is at the zenith and X is free (§1).
    #[must_use]
    pub fn from_normal(n: Vec3<T>) -> Self {
        let sign = T::ONE.copysign(n.z);
        let a = -T::ONE / (sign + n.z);
        let b = n.x * n.y * a;
        let x = Vec3::new(T::ONE + sign * n.x * n.x * a, sign * b, -sign * n.x);
        let y = Vec3::new(b, sign + n.y * n.y * a, -n.y);
        Self { x, y, z: n }
    }

    /// Local direction → world: `v.x X + v.y Y + v.z Z` (§8).
    #[inline]
    #[must_use]
    pub fn to_world(&self, v: Vec3<T>) -> Vec3<T> {
        self.x * v.x + self.y * v.y + self.z * v.z
    }

    /// World direction → local coordinates.
    #[inline]
    #[must_use]
    pub fn to_local(&self, v: Vec3<T>) -> Vec3<T> {
        Vec3::new(v.dot(self.x), v.dot(self.y), v.dot(self.z))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_normal_is_orthonormal() {
        for n in [
            Vec3::new(0.0f64, 0.0, 1.0),
            Vec3::new(0.0, 0.0, -1.0),
            Vec3::new(0.3, -0.4, 0.5).normalized().unwrap(),
            Vec3::new(1.0, 0.0, 0.0),
        ] {
            let f = Frame::from_normal(n);
            for (a, b) in [(f.x, f.y), (f.y, f.z), (f.x, f.z)] {
                assert!(a.dot(b).abs() < 1e-15);
            }
            for v in [f.x, f.y, f.z] {
                assert!((v.length() - 1.0).abs() < 1e-15);
            }
            // Right-handed: X × Y = Z.
            assert!((f.x.cross(f.y) - f.z).length() < 1e-15);
        }
    }

    /// `to_world` is the inverse of `to_local` (its dot products, another
    /// formula) and sends the local axes to X, Y and Z, on frames from
    /// normals of every octant and on directions with every component set.
    #[test]
    fn to_world_inverts_to_local() {
        let normals = [
            Vec3::new(0.3f64, -0.4, 0.5),
            Vec3::new(-0.7, 0.1, -0.2),
            Vec3::new(0.0, 0.0, 1.0),
            Vec3::new(0.2, 0.9, -0.05),
        ];
        for n in normals {
            let f = Frame::from_normal(n.normalized().unwrap());
            for (e, axis) in [
                (Vec3::new(1.0, 0.0, 0.0), f.x),
                (Vec3::new(0.0, 1.0, 0.0), f.y),
                (Vec3::new(0.0, 0.0, 1.0), f.z),
            ] {
                assert!((f.to_world(e) - axis).length() < 1e-15);
            }
            for v in [Vec3::new(0.6, -0.48, 0.64), Vec3::new(-0.1, 0.7, 0.2)] {
                let back = f.to_local(f.to_world(v));
                assert!((back - v).length() < 1e-14, "{v:?} -> {back:?}");
            }
        }
    }

    /// |x − truth| in ulps of the f32 result's binade.
    fn ulps(got: f32, truth: f64) -> f64 {
        let spacing = if got == 0.0 {
            f64::from(f32::from_bits(1))
        } else {
            let e = f64::from(got.abs()).log2().floor();
            2f64.powf(e - 23.0).max(f64::from(f32::from_bits(1)))
        };
        (f64::from(got) - truth).abs() / spacing
    }

    /// f32 vectors of every scale, subnormal to near overflow, signs mixed.
    fn f32_vectors() -> impl Iterator<Item = Vec3<f32>> {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1);
            state
        };
        (0..20_000).map(move |_| {
            let scale = (next() >> 40) as i32 % 250 - 140;
            let mut c = || {
                let r = next();
                let m = 1.0 + (r >> 41) as f64 / (1u64 << 23) as f64;
                let sign = if r & 1 == 0 { 1.0 } else { -1.0 };
                // Components up to 2^6 apart in scale, so that none is lost.
                let e = scale - ((r >> 8) % 7) as i32;
                (sign * m * 2f64.powi(e)) as f32
            };
            Vec3::new(c(), c(), c())
        })
    }

    /// f32 lengths and unit vectors are rounded once (within half an ulp of
    /// the exact value, taken here from f64 `hypot`, another formula) where
    /// f64 is hardware, at every scale from subnormal to near overflow.
    #[test]
    fn f32_lengths_and_unit_vectors_are_rounded_once() {
        if !F64_IN_HARDWARE {
            return;
        }
        let mut checked = 0;
        for v in f32_vectors() {
            let (x, y, z) = (f64::from(v.x), f64::from(v.y), f64::from(v.z));
            let truth = libm::hypot(libm::hypot(x, y), z);
            if !(truth < f64::from(f32::MAX)) {
                continue;
            }
            let len = v.length();
            assert!(
                ulps(len, truth) <= 0.5 + 1e-6,
                "|{v:?}| = {len:e}, exact {truth:e}"
            );
            let u = v.normalized().unwrap();
            for (got, c) in [(u.x, x), (u.y, y), (u.z, z)] {
                assert!(
                    ulps(got, c / truth) <= 0.5 + 1e-6,
                    "{v:?}: {got:e} against {:e}",
                    c / truth
                );
            }
            checked += 1;
        }
        assert!(checked > 19_000);
    }

    /// The documented results at the edges: no unit vector for a zero or
    /// non-finite vector, an exact one for a single subnormal or huge
    /// component, and lengths that overflow to ∞ only where the exact length
    /// exceeds f32::MAX (both precisions).
    #[test]
    fn normalized_and_length_at_the_edges() {
        fn check<T: Scalar>() {
            let v =
                |x: f64, y: f64, z: f64| Vec3::new(T::from_f64(x), T::from_f64(y), T::from_f64(z));
            assert!(v(0.0, 0.0, 0.0).normalized().is_none());
            assert!(v(-0.0, 0.0, -0.0).normalized().is_none());
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                assert!(v(bad, 1.0, 0.0).normalized().is_none());
                assert!(v(0.0, 1.0, bad).normalized().is_none());
            }
            let tiny = T::MIN_POSITIVE.to_f64() * 2f64.powi(-10);
            let u = v(0.0, -tiny, 0.0).normalized().unwrap();
            assert_eq!((u.x.to_f64(), u.y.to_f64(), u.z.to_f64()), (0.0, -1.0, 0.0));
            let big = T::MAX.to_f64();
            let u = v(big, big, big).normalized().unwrap();
            let third = (1.0f64 / 3.0).sqrt();
            for c in [u.x, u.y, u.z] {
                assert!((c.to_f64() - third).abs() <= 2.0 * T::EPSILON.to_f64());
            }
            assert!(!v(big, big, 0.0).length().is_finite());
            let len = v(big * 0.5, big * 0.5, 0.0).length().to_f64();
            assert!((len / (big * 0.5 * 2f64.sqrt()) - 1.0).abs() <= 2.0 * T::EPSILON.to_f64());
            assert_eq!(v(3.0, 4.0, 12.0).length().to_f64(), 13.0);
        }
        check::<f32>();
        check::<f64>();
    }

    /// Negation flips every component (and is the difference from zero),
    /// with signed zeros and at the largest magnitudes.
    #[test]
    fn negation_flips_each_component() {
        let v = Vec3::new(1.5f32, -2.25, f32::MAX);
        let n = -v;
        assert_eq!((n.x, n.y, n.z), (-1.5, 2.25, -f32::MAX));
        assert_eq!(n, Vec3::new(0.0, 0.0, 0.0) - v);
        assert!((-Vec3::new(0.0f64, 0.0, 0.0)).x.is_sign_negative());
    }
}
