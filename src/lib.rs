//! # projcap
//!
//! Sampling spherical and distant lights in proportion to projected solid
//! angle: the method of Ureña & Georgiev, *Stratified Sampling of Projected
//! Spherical Caps* (EGSR 2018), made exact and robust in single precision.
//!
//! A shading point sees a spherical light as a cap of directions (aperture α,
//! elevation β of its centre, §1). Projected onto the tangent plane
//! the visible part is an ellipse, an ellipse plus a lune, or a lune, of area
//! F, the projected solid angle. The [`ParallelMap`] and the [`RadialMap`] map
//! the unit square onto that region preserving area (and, for a cap whose
//! centre is above the horizon, the [`CutDiskMap`] in closed form, §20;
//! [`AutoMap`] chooses per cap, §19), so that
//!
//! L ≈ (F / N) Σᵢ Lᵢ(ωᵢ) f(ωᵢ)
//!
//! has no cosine, no sample below the horizon, and keeps stratification (§2).
//! [`ConeSampler`] is the usual uniform solid-angle baseline (§7).
//!
//! ```
//! use projcap::{Cap, ParallelMap, Sampler, Vec3};
//!
//! // A sphere light of radius 1 at (3, 0, 0.5) seen from the origin of a
//! // floor with normal +Z: the cap is partly below the horizon.
//! let (cap, frame) = Cap::from_sphere(
//!     Vec3::new(0.0f32, 0.0, 0.0),
//!     Vec3::new(0.0, 0.0, 1.0),
//!     Vec3::new(3.0, 0.0, 0.5),
//!     1.0,
//! )
//! .unwrap();
//! let map = ParallelMap::new(cap);
//! let f = cap.projected_solid_angle();
//! // One sample of a diffuse, unoccluded light of radiance 1: exact.
//! let sample = map.sample([0.3, 0.8]).unwrap();
//! let world = sample.world_direction(&frame);
//! assert!(world.z >= 0.0);
//! let irradiance = f * 1.0;
//! assert!(irradiance > 0.0);
//! ```
//!
//! Everything is `no_std`, allocation-free and generic over [`Scalar`]
//! (`f32`, `f64`). No input panics, loops without bound or returns NaN: bad
//! input gives a [`CapError`], sample coordinates are clamped to [0, 1].
//! Section numbers (§) refer to `docs/math.md` in the repository.

#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![deny(
    clippy::panic,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing
)]
#![cfg_attr(
    test,
    allow(clippy::unwrap_used, clippy::indexing_slicing, clippy::panic)
)]
// `!(x > 0)` is how this crate sends NaN down the error or clamp path: the
// negated comparison is true for NaN, which `x <= 0` is not.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

#[cfg(feature = "micromath")]
mod fast_f32;
mod geometry;
pub mod internals;
mod scalar;
mod solve;
mod special;
pub mod stratified;
mod warp;

#[cfg(feature = "micromath")]
pub use fast_f32::FastF32;
pub use geometry::{Cap, CapError, Ellipse, Frame, LuneMethod, Vec3, Visibility};
pub use scalar::Scalar;
pub use solve::RootOptions;
pub use warp::{
    AutoMap, ConeSampler, CutDiskMap, CutDiskPlan, ParallelMap, ParallelPlan, RadialMap,
    RadialPlan, Sample, Sampler,
};

/// The README's code blocks, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
