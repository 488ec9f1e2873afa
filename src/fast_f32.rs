//! `FastF32`: f32 with micromath's approximate sine, cosine and arctangent
//! (feature `micromath`), an opt-in speed-for-accuracy trade for firmware
//! without an FPU-friendly libm. The robustness of MATH.md §9 assumes exact
//! trigonometry: with this scalar it holds only to micromath's accuracy.
//!
//! *Method.* sin, cos and atan2 come from `micromath::F32Ext` (polynomial
//! approximations; measured here: sin and cos within 1.1e-3 absolute, atan2
//! within 2.8e-3 rad); sqrt, cbrt and hypot stay exact (libm: on a
//! Cortex-M4F sqrt is one instruction). Everything else is plain f32.
//!
//! *Error bound.* Inherited from micromath: the projected area and the
//! sample positions are accurate to about 1e-3, not to f32 rounding, and the
//! crate's guarantees that rest on exact trigonometry (directions strictly
//! inside the cap, the root finder's few-ulp tolerance) hold only up to that.
//! The lab measures speed and accuracy against the default libm path; the
//! default `f32` path is unchanged by this feature.
//!
//! *Special cases.* As micromath: NaN in gives NaN (the samplers' clamps and
//! error paths still apply).

use crate::Scalar;
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};
use micromath::F32Ext;

/// An f32 whose sin, cos and atan2 are micromath's approximations.
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
pub struct FastF32(pub f32);

impl core::fmt::Display for FastF32 {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        core::fmt::Display::fmt(&self.0, f)
    }
}

impl From<f32> for FastF32 {
    fn from(v: f32) -> Self {
        FastF32(v)
    }
}

macro_rules! binop {
    ($tr:ident, $f:ident, $tra:ident, $fa:ident, $op:tt) => {
        impl $tr for FastF32 {
            type Output = FastF32;
            #[inline]
            fn $f(self, o: FastF32) -> FastF32 {
                FastF32(self.0 $op o.0)
            }
        }
        impl $tra for FastF32 {
            #[inline]
            fn $fa(&mut self, o: FastF32) {
                self.0 = self.0 $op o.0;
            }
        }
    };
}
binop!(Add, add, AddAssign, add_assign, +);
binop!(Sub, sub, SubAssign, sub_assign, -);
binop!(Mul, mul, MulAssign, mul_assign, *);

impl Div for FastF32 {
    type Output = FastF32;
    #[inline]
    fn div(self, o: FastF32) -> FastF32 {
        FastF32(self.0 / o.0)
    }
}

impl Neg for FastF32 {
    type Output = FastF32;
    #[inline]
    fn neg(self) -> FastF32 {
        FastF32(-self.0)
    }
}

impl Scalar for FastF32 {
    const ZERO: Self = FastF32(0.0);
    const ONE: Self = FastF32(1.0);
    const TWO: Self = FastF32(2.0);
    const HALF: Self = FastF32(0.5);
    const PI: Self = FastF32(core::f32::consts::PI);
    const FRAC_PI_2: Self = FastF32(core::f32::consts::FRAC_PI_2);
    const TAU: Self = FastF32(core::f32::consts::TAU);
    const EPSILON: Self = FastF32(f32::EPSILON);
    const MIN_POSITIVE: Self = FastF32(f32::MIN_POSITIVE);
    const MAX: Self = FastF32(f32::MAX);
    const MAX_ROOT_ITERATIONS: u32 = 48;
    const NAME: &'static str = "f32-micromath";

    #[inline]
    fn from_f64(v: f64) -> Self {
        FastF32(v as f32)
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self.0 as f64
    }
    #[inline]
    fn sqrt(self) -> Self {
        FastF32(libm::sqrtf(self.0))
    }
    #[inline]
    fn cbrt(self) -> Self {
        FastF32(libm::cbrtf(self.0))
    }
    #[inline]
    fn sin(self) -> Self {
        FastF32(F32Ext::sin(self.0))
    }
    #[inline]
    fn cos(self) -> Self {
        FastF32(F32Ext::cos(self.0))
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = F32Ext::sin_cos(self.0);
        (FastF32(s), FastF32(c))
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        FastF32(F32Ext::atan2(self.0, x.0))
    }
    #[inline]
    fn abs(self) -> Self {
        FastF32(libm::fabsf(self.0))
    }
    #[inline]
    fn hypot(self, y: Self) -> Self {
        FastF32(libm::hypotf(self.0, y.0))
    }
    #[inline]
    fn copysign(self, sign: Self) -> Self {
        FastF32(libm::copysignf(self.0, sign.0))
    }
    #[inline]
    fn is_finite(self) -> bool {
        self.0.is_finite()
    }
    #[inline]
    fn is_nan(self) -> bool {
        self.0.is_nan()
    }
    #[inline]
    fn is_sign_negative(self) -> bool {
        self.0.is_sign_negative()
    }
}

#[cfg(test)]
mod tests {
    use super::FastF32;
    extern crate std;
    use crate::{Cap, ParallelMap, Sampler, Scalar};

    #[test]
    fn approximate_but_usable() {
        // Measured errors of micromath's approximations (see the module
        // documentation): sin/cos ≤ 1.1e-3, atan2 ≤ 2.8e-3 rad (bounds checked with a margin).
        let (mut es, mut ea) = (0.0f32, 0.0f32);
        for k in 0..2000 {
            let x = k as f32 * 0.0031 - 3.1;
            es = es
                .max((FastF32(x).sin().0 - x.sin()).abs())
                .max((FastF32(x).cos().0 - x.cos()).abs());
            ea = ea.max((FastF32(x).atan2(FastF32(0.7)).0 - x.atan2(0.7)).abs());
        }
        std::println!("micromath errors: sin/cos {es:e}, atan2 {ea:e}");
        assert!(es < 1.1e-3 && ea < 5e-3, "sin/cos {es}, atan2 {ea}");
        let cap = Cap::<FastF32>::from_angles(FastF32(0.3), FastF32(0.5)).unwrap();
        let exact = Cap::<f32>::from_angles(0.3, 0.5)
            .unwrap()
            .projected_solid_angle();
        assert!((cap.projected_solid_angle().0 / exact - 1.0).abs() < 0.02);
        let s = ParallelMap::new(cap)
            .sample([FastF32(0.3), FastF32(0.6)])
            .unwrap();
        assert!(s.direction.is_finite());
    }
}
