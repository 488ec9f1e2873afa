//! The exact map that costs least for a cap's case (§19).

use super::{CutDiskMap, ParallelMap, RadialMap, Sample, Sampler};
use crate::geometry::{Cap, Frame, Vec3, Visibility};
use crate::solve::RootOptions;
use crate::Scalar;

/// Area-preserving map of the unit square onto the projected cap, chosen
/// once per cap by its case for speed (§19): the radial map on a fully
/// visible cap (and a hidden one), the cut-disk map on an ellipse + lune,
/// the parallel map on a lune.
///
/// The maps are exact and sample the same density (cos θ / F), so the
/// choice moves only the cost and the shape of the strata; a cap's n × n
/// set is stratified by one map. The choice is a jump across β = 0 and
/// β = α: a renderer that needs the map to move continuously with the
/// shading point (a shift mapping between neighbouring paths) should keep
/// one map ([`ParallelMap`] or [`RadialMap`], which sample every case).
///
/// The variants are the maps themselves: match on them for a map's own
/// plan or methods (non-exhaustive: a later map may join them). See also
/// [`RadialMap`], [`ParallelMap`], [`CutDiskMap`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum AutoMap<T> {
    /// The radial map (§5): fully visible caps and hidden caps.
    Radial(RadialMap<T>),
    /// The parallel map (§4): lunes (−α < β < 0).
    Parallel(ParallelMap<T>),
    /// The cut-disk map (§20): ellipse + lunes (0 ≤ β < α).
    CutDisk(CutDiskMap<T>),
}

impl<T: Scalar> AutoMap<T> {
    /// Set-up for one cap, for any number of samples: [`RadialMap::new`],
    /// [`CutDiskMap::new`] or [`ParallelMap::new`] by the cap's
    /// [`Visibility`] (§19). (For the cases it gives the radial map,
    /// `RadialMap::for_single_sample` plans as `new` does, and the cut-disk
    /// map has one set-up, so one set-up serves one sample a cap and many.)
    #[inline(always)]
    #[must_use]
    pub fn new(cap: Cap<T>) -> Self {
        match cap.visibility() {
            Visibility::Lune => Self::Parallel(ParallelMap::new(cap)),
            Visibility::EllipseAndLune => Self::CutDisk(CutDiskMap::above_horizon(cap)),
            Visibility::Full | Visibility::Hidden => Self::Radial(RadialMap::new(cap)),
        }
    }

    /// The map of the cap of (α, β): `AutoMap::new(Cap::from_angles(alpha,
    /// beta)?)`, bit for bit, with no `Result` around it, so that the map is
    /// built where it is returned (a `Result` of a map this size is written
    /// whole, then copied). A fully visible cap (§3, §5) also skips the cap
    /// built and copied on its own: its fields are formed from the sines
    /// with the map's, in one expression. The constructor for one sample a
    /// cap, and for a cap's whole set when its angles are at hand (§19).
    ///
    /// For input [`Cap::from_angles`] refuses (an angle NaN, infinite or out
    /// of range), the map of a hidden cap (the cap of
    /// `Cap::from_sin_cos(1, 0, −1, 0)`): [`Sampler::sample`] gives `None`
    /// and the densities are 0. [`Cap::from_angles`] says why.
    ///
    /// See also [`AutoMap::new`], for a cap built otherwise.
    #[inline(always)]
    #[must_use]
    pub fn from_angles_or_hidden(alpha: T, beta: T) -> Self {
        Cap::map_of_angles(alpha, beta, Self::new)
    }

    /// The map of a sphere light of centre `centre` and radius `radius`
    /// seen from the shading point `point` with normal `normal`, with the
    /// cap's local frame: `AutoMap::new` of [`Cap::from_sphere`]'s cap, and
    /// its frame, bit for bit, returned as themselves (no `Result`, §19),
    /// a fully visible cap's fields formed with the map's. The constructor
    /// for one sample a cap, and for a cap's whole set, in a renderer's
    /// scene (§8).
    ///
    /// For input [`Cap::from_sphere`] refuses (a point inside the light, a
    /// zero normal, radius ≤ 0, a value NaN or infinite), the map of a
    /// hidden cap and the world's axes as the frame: [`Sampler::sample`]
    /// gives `None` and the densities are 0. [`Cap::from_sphere`] says why.
    ///
    /// See also [`AutoMap::from_distant_or_hidden`], and
    /// [`AutoMap::from_angles_or_hidden`].
    #[inline(always)]
    #[must_use]
    pub fn from_sphere_or_hidden(
        point: Vec3<T>,
        normal: Vec3<T>,
        centre: Vec3<T>,
        radius: T,
    ) -> (Self, Frame<T>) {
        Cap::map_of_sphere(point, normal, centre, radius, Self::new)
    }

    /// The map of a distant (sun-like) light of world direction `direction`
    /// (towards the light) and angular radius `angular_radius` seen from a
    /// surface of normal `normal`, with the cap's local frame:
    /// `AutoMap::new` of [`Cap::from_distant`]'s cap, and its frame, bit for
    /// bit, returned as themselves (§8, §19; as
    /// [`AutoMap::from_sphere_or_hidden`]).
    ///
    /// For input [`Cap::from_distant`] refuses (a zero vector, a radius
    /// outside (0, π/2], a value NaN or infinite), the map of a hidden cap
    /// and the world's axes. [`Cap::from_distant`] says why.
    #[inline(always)]
    #[must_use]
    pub fn from_distant_or_hidden(
        normal: Vec3<T>,
        direction: Vec3<T>,
        angular_radius: T,
    ) -> (Self, Frame<T>) {
        Cap::map_of_distant(normal, direction, angular_radius, Self::new)
    }

    /// The same map with other root-finder settings (an opt-in speed for
    /// accuracy trade; the default is exact, §6).
    #[must_use]
    pub fn with_root_options(self, options: RootOptions) -> Self {
        match self {
            Self::Radial(m) => Self::Radial(m.with_root_options(options)),
            Self::Parallel(m) => Self::Parallel(m.with_root_options(options)),
            // A closed form: no root finder to set.
            Self::CutDisk(m) => Self::CutDisk(m),
        }
    }

    /// The cap this map samples.
    #[inline]
    #[must_use]
    pub fn cap(&self) -> &Cap<T> {
        match self {
            Self::Radial(m) => m.cap(),
            Self::Parallel(m) => m.cap(),
            Self::CutDisk(m) => m.cap(),
        }
    }

    /// Density with respect to projected solid angle: 1/F inside the visible
    /// cap, 0 elsewhere (§2).
    #[must_use]
    pub fn projected_pdf(&self, direction: Vec3<T>) -> T {
        match self {
            Self::Radial(m) => m.projected_pdf(direction),
            Self::Parallel(m) => m.projected_pdf(direction),
            Self::CutDisk(m) => m.projected_pdf(direction),
        }
    }
}

impl<T: Scalar> Sampler<T> for AutoMap<T> {
    /// The chosen map's [`Sampler::sample`].
    #[inline]
    fn sample(&self, u: [T; 2]) -> Option<Sample<T>> {
        match self {
            Self::Radial(m) => m.sample(u),
            Self::Parallel(m) => m.sample(u),
            Self::CutDisk(m) => m.sample(u),
        }
    }

    /// The chosen map's [`Sampler::pdf`]: cos θ / F inside the visible cap.
    #[inline]
    fn pdf(&self, direction: Vec3<T>) -> T {
        match self {
            Self::Radial(m) => m.pdf(direction),
            Self::Parallel(m) => m.pdf(direction),
            Self::CutDisk(m) => m.pdf(direction),
        }
    }

    /// The chosen map's [`Sampler::weight`]: F.
    #[inline]
    fn weight(&self, direction: Vec3<T>) -> T {
        match self {
            Self::Radial(m) => m.weight(direction),
            Self::Parallel(m) => m.weight(direction),
            Self::CutDisk(m) => m.weight(direction),
        }
    }

    /// Inverse of the chosen map's `sample`.
    #[inline]
    fn invert(&self, direction: Vec3<T>) -> Option<[T; 2]> {
        match self {
            Self::Radial(m) => m.invert(direction),
            Self::Parallel(m) => m.invert(direction),
            Self::CutDisk(m) => m.invert(direction),
        }
    }

    /// The chosen map's [`Sampler::sample_batch`], bit for bit its `sample`
    /// (§18).
    fn sample_batch(&self, us: &[[T; 2]], out: &mut [Option<Sample<T>>]) -> usize {
        match self {
            Self::Radial(m) => m.sample_batch(us, out),
            Self::Parallel(m) => m.sample_batch(us, out),
            Self::CutDisk(m) => m.sample_batch(us, out),
        }
    }
}
