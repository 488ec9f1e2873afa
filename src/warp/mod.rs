//! The shape shared by the three samplers: per-cap set-up once, then
//! `sample`, `pdf` and `invert` (§2).

mod auto;
mod cone;
mod cut_disk;
mod parallel;
mod radial;

pub use auto::AutoMap;
pub use cone::ConeSampler;
pub use cut_disk::{CutDiskMap, CutDiskPlan};
pub use parallel::{ParallelMap, ParallelPlan};
pub use radial::{RadialMap, RadialPlan};

use crate::geometry::{Frame, Vec3};
use crate::Scalar;

/// One sampled direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample<T> {
    /// Unit direction in the local frame of §1 (Z = normal).
    pub direction: Vec3<T>,
    /// Evaluations of the partial area the bounded search made for this
    /// sample (§6, §18): 0 for closed forms (a full cap, an ellipse part,
    /// the ellipse slice's inverse of §15) and for the cone, in every
    /// precision.
    pub iterations: u32,
    /// `false` when the root finder's budget ran out and its deterministic
    /// fallback was returned (§6).
    pub converged: bool,
}

impl<T: Scalar> Sample<T> {
    /// The direction in world space, with the frame returned by the cap's
    /// constructor (§8).
    #[inline]
    #[must_use]
    pub fn world_direction(&self, frame: &Frame<T>) -> Vec3<T> {
        frame.to_world(self.direction)
    }
}

/// A map from the unit square onto the directions of a cap.
///
/// Sample coordinates outside [0, 1] are clamped to it and NaN is read as 0
/// ([`Scalar::clamp01`]): every sample is inside the region whatever the
/// input.
pub trait Sampler<T: Scalar> {
    /// The direction for the point (s, t) of the unit square, or `None` when
    /// there is nothing to sample (a hidden cap for the projected maps: the
    /// documented no-op).
    #[must_use]
    fn sample(&self, u: [T; 2]) -> Option<Sample<T>>;

    /// Density of `direction` (a unit vector, local frame) with respect to
    /// solid angle; 0 outside the sampled domain.
    #[must_use]
    fn pdf(&self, direction: Vec3<T>) -> T;

    /// The Monte Carlo weight of a direction that `sample` returned, for a
    /// cosine-weighted integrand: L ≈ (1/N) Σᵢ weight(ωᵢ) Lᵢ(ωᵢ) f(ωᵢ), i.e.
    /// max(cos θ, 0) / pdf. F for the projected maps (their samples are all
    /// in the visible cap, §2; 0 for a hidden cap), Ω · max(cos θ, 0) for
    /// the cone (§7). Not a membership test: see [`Sampler::pdf`].
    #[must_use]
    fn weight(&self, direction: Vec3<T>) -> T;

    /// The point (s, t) ∈ [0, 1]² that `sample` maps to `direction`, or `None`
    /// for a non-finite direction or an empty domain. Directions outside the
    /// domain give the (s, t) of a nearby boundary point (test membership with
    /// `pdf`).
    #[must_use]
    fn invert(&self, direction: Vec3<T>) -> Option<[T; 2]>;

    /// [`Sampler::sample`] of each point of `us`, into `out`, for as many
    /// points as both slices hold; returns that count. `out[i]` is
    /// `self.sample(us[i])`, bit for bit: a batch changes how the work is
    /// laid out, not its result. For the n × n stratified set of one cap
    /// (§2, §18): both maps compute a fully visible cap's batch in passes
    /// that the compiler can vectorise; the parallel map runs a lune's and
    /// an ellipse + lune's searches side by side, the radial map an
    /// ellipse + lune's (its lunes, and the cone, sample one by one).
    ///
    /// See also [`crate::stratified::jittered`] for the points.
    fn sample_batch(&self, us: &[[T; 2]], out: &mut [Option<Sample<T>>]) -> usize {
        sample_one_by_one(self, us, out)
    }
}

/// Points a batch takes at a time (§18): sixteen, a 4 × 4 stratified
/// set; four vectors of four f32.
pub(crate) const BATCH: usize = 16;

/// `batch` of each run of [`BATCH`] points of `us`, for as many points as
/// both slices hold, the last n mod 16 by the sampler's `sample`; returns
/// that count (§18): the loop of every map's `sample_batch`.
#[inline(always)]
pub(crate) fn in_batches<T: Scalar, S: Sampler<T> + ?Sized>(
    sampler: &S,
    us: &[[T; 2]],
    out: &mut [Option<Sample<T>>],
    batch: impl Fn(&[[T; 2]; BATCH], &mut [Option<Sample<T>>]),
) -> usize {
    let n = us.len().min(out.len());
    let (us, out) = (
        us.get(..n).unwrap_or(&[]),
        out.get_mut(..n).unwrap_or(&mut []),
    );
    let mut u_chunks = us.chunks_exact(BATCH);
    let mut o_chunks = out.chunks_exact_mut(BATCH);
    for (u, o) in (&mut u_chunks).zip(&mut o_chunks) {
        if let Ok(u) = <&[[T; 2]; BATCH]>::try_from(u) {
            batch(u, o);
        }
    }
    sample_one_by_one(sampler, u_chunks.remainder(), o_chunks.into_remainder());
    n
}

/// [`Sampler::sample`] of each point of `us` into `out`, for as many points
/// as both slices hold; returns that count. The default `sample_batch`,
/// and the radial map's for the cases it does not batch.
#[inline]
pub(crate) fn sample_one_by_one<T: Scalar, S: Sampler<T> + ?Sized>(
    sampler: &S,
    us: &[[T; 2]],
    out: &mut [Option<Sample<T>>],
) -> usize {
    let mut n = 0;
    for (o, &u) in out.iter_mut().zip(us) {
        *o = sampler.sample(u);
        n += 1;
    }
    n
}
