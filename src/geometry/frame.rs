//! Vectors and the shading frame (§1, §8).
//!
//! The samplers work in the local frame of a shading point: **Z** is the
//! surface normal, **X** the direction towards the light's centre projected
//! onto the tangent plane, **Y** = Z × X. A [`Frame`] maps local directions to
//! world space and back.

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

    /// Euclidean length, without overflow for large components.
    #[inline]
    #[must_use]
    pub fn length(self) -> T {
        self.x.hypot(self.y).hypot(self.z)
    }

    /// `true` when every component is finite.
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// The vector scaled to unit length, or `None` when it is zero or has a
    /// non-finite component. Accurate for subnormal and huge components.
    #[inline]
    #[must_use]
    pub fn normalized(self) -> Option<Self> {
        // Scale by the largest component first: subnormal components keep
        // too few bits for their length, and 1/|v| may overflow.
        let m = self.x.abs().max(self.y.abs()).max(self.z.abs());
        if !(m > T::ZERO && m.is_finite()) {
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
