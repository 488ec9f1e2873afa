//! The crate's building blocks, for its lab, tests and fuzz targets: the
//! special functions of §9–§15 and the bounded root finder of §6.
//!
//! Not part of the renderer-facing API and not covered by semantic
//! versioning: names and signatures here may change in any release. A
//! renderer needs only the items at the crate root.

pub use crate::solve::{solve_monotone, solve_monotone_curved_with, solve_monotone_with, Root};
pub use crate::special::{
    asin_minus_x, integrate_12, integrate_4, segment_area, x_minus_sin, x_plus_sin_inverse,
    x_plus_sin_root, HalfAngleRoot, PrimitiveSeries,
};
