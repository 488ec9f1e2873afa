//! Geometry: the frame, the cap and its projection onto the tangent plane
//! (§1, §3, §8), the chords of the projected region (§4) and the thin
//! lunes' integrated chord length (§9, §12), shared by both maps.

mod cap;
mod chord;
mod frame;
mod thin_lune;

pub(crate) use cap::{check_angles, Sight};
pub use cap::{Cap, CapError, Ellipse, LuneMethod, Visibility};
use cap::{Tangency, Trig};
pub(crate) use chord::{cos_gap, cos_gap_quotient, Chord};
pub use frame::{Frame, Vec3};
