//! The `std` feature's backend of [`crate::Scalar`] for `f32` and `f64`:
//! the standard library's methods, that is the platform's math library
//! (whose results may differ from libm's, and between platforms, by an
//! ulp). Without the feature, `libm` serves (`scalar.rs`).
//! Its own file so that the mutation runs, which build without `std`, can
//! test it in a pass of their own (`tools/mutants.sh --std`).

extern crate std;
#[inline]
pub fn sqrtf(x: f32) -> f32 {
    x.sqrt()
}
#[inline]
pub fn cbrtf(x: f32) -> f32 {
    x.cbrt()
}
#[inline]
pub fn cbrt(x: f64) -> f64 {
    x.cbrt()
}
#[inline]
pub fn sinf(x: f32) -> f32 {
    x.sin()
}
#[inline]
pub fn cosf(x: f32) -> f32 {
    x.cos()
}
#[inline]
pub fn sincosf(x: f32) -> (f32, f32) {
    x.sin_cos()
}
#[inline]
pub fn atan2f(y: f32, x: f32) -> f32 {
    y.atan2(x)
}
#[inline]
pub fn fabsf(x: f32) -> f32 {
    x.abs()
}
#[inline]
pub fn hypotf(x: f32, y: f32) -> f32 {
    x.hypot(y)
}
#[inline]
pub fn copysignf(x: f32, y: f32) -> f32 {
    x.copysign(y)
}
#[inline]
pub fn sqrt(x: f64) -> f64 {
    x.sqrt()
}
#[inline]
pub fn sin(x: f64) -> f64 {
    x.sin()
}
#[inline]
pub fn cos(x: f64) -> f64 {
    x.cos()
}
#[inline]
pub fn sincos(x: f64) -> (f64, f64) {
    x.sin_cos()
}
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    y.atan2(x)
}
#[inline]
pub fn fabs(x: f64) -> f64 {
    x.abs()
}
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    x.hypot(y)
}
#[inline]
pub fn copysign(x: f64, y: f64) -> f64 {
    x.copysign(y)
}
