//! What every check of projcap judges against, written once: the truth
//! tables of `tests/data/` (mpmath, 40 digits, by `gen_truth.py`:
//! independent of the crate), the §3 membership oracle in f64, the
//! projected area by direct integration of that oracle, and the error
//! measure of a sample against its exact image.
//!
//! Used by `tests/`, `lab/`, `fuzz/` and `embedded/`'s build script. Nothing
//! here calls the crate's geometry: a check built on it stays independent
//! of the code under test. (The differential check, [`f32_against_f64`],
//! judges an f32 map by the same map in f64, both the caller's.)

pub mod differential;
pub mod oracle;
pub mod truth;

pub use differential::f32_against_f64;
pub use oracle::{
    angle_to_centre, area_by_membership, area_left_of, check_direction, in_cap,
    sector_area_by_membership, tangency_ray_angle,
};
pub use truth::{area_table, exact_area_for, sample_table, AreaRow, SampleRow};

/// A small deterministic generator (SplitMix64) for reproducible checks.
pub use projcap::stratified::SplitMix64 as Rng;

use projcap::{Scalar, Vec3};

/// A direction's components in f64.
pub fn to_f64<T: Scalar>(v: Vec3<T>) -> [f64; 3] {
    [v.x.to_f64(), v.y.to_f64(), v.z.to_f64()]
}
