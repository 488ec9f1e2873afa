//! The cut-disk map (§20): t-isocurves are the vertical lines x = const,
//! parallel to the chord through the tangency points, so that the region
//! on either side of that chord is one cut disk.
//!
//! Left of the chord lies the ellipse part (all of the ellipse for a fully
//! visible cap), right of it the unit circle's segment. In the half-angle
//! of each, the area beyond a chord is a segment area, and its inverse is
//! the one equation 2χ + sin 2χ = c of every ellipse slice (§15): a sample
//! costs that closed form and a point, with no search and no per-cap fit.
//! A lune's region (a circle segment minus an ellipse segment) is not one
//! cut disk: this map is for caps whose centre is above the horizon.
//!
//! The point is built from the root's sine and cosine alone, with z from
//! the boundary disk on the ellipse part and z = 2 cos χ sqrt(s (1 − s))
//! on the circle segment: both keep their relative precision near the
//! horizon.

use crate::geometry::{cos_gap, Cap, Vec3, Visibility};
use crate::special::{segment_area, x_plus_sin_root, x_plus_sin_root_sin_cos_lanes};
use crate::warp::{in_batches, sample_one_by_one, Sample, Sampler, BATCH};
use crate::Scalar;

/// Area-preserving map of the unit square onto the projected cap with
/// vertical t-isocurves (§20), for a cap whose centre is above the horizon
/// (β ≥ 0: a fully visible cap or an ellipse + lune).
///
/// Every sample is a closed form: the chord's half-angle from the ellipse
/// slice's inverse (§15), then its point. [`crate::AutoMap`] takes it for
/// an ellipse + lune. See also [`crate::ParallelMap`], whose chords are
/// horizontal and which samples every case, and [`crate::RadialMap`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CutDiskMap<T> {
    cap: Cap<T>,
    plan: Plan<T>,
}

/// Which case of §20 a [`CutDiskMap`] samples, chosen once by its
/// constructor ([`CutDiskMap::plan`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum CutDiskPlan {
    /// Nothing is visible: `sample` returns `None`.
    Hidden,
    /// A full cap: the whole ellipse is one cut disk (§20).
    Full,
    /// Ellipse + lune: the ellipse part left of the tangency chord and the
    /// circle segment right of it, each a cut disk (§20).
    EllipseAndLune,
}

/// The set-up's plan with exactly the data each case needs (§20).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Plan<T> {
    /// Nothing is visible (β ≤ −α, or F underflows).
    Hidden,
    /// β ≥ α: the whole ellipse is one cut disk, 2ψ − sin 2ψ = 2π t.
    Full,
    /// 0 ≤ β < α: the ellipse part (t < τ) and the circle segment.
    EllipseAndLune {
        /// τ = E / F, the ellipse part's share of the area.
        ellipse_share: T,
        /// 2F / (a_x a_y): 2ψ − sin 2ψ = κ t on the ellipse part (0, with
        /// τ = 0, where the part is empty or too thin for κ to be finite).
        ellipse_scale: T,
        /// 2 seg(φ_x), twice the circle segment's area: the bound of its
        /// chords' 2b, which τ's rounding at 1 would let pass beyond the
        /// tangency chord, off the cap.
        segment2: T,
    },
}

/// A chord's equation 2χ + sin 2χ = c (with d = π − c formed without
/// cancellation) and where the chord is (§20).
#[derive(Clone, Copy, Debug)]
struct ChordRoot<T> {
    c: T,
    d: T,
    /// On the circle segment: x = sin χ, half-length cos χ.
    on_circle: bool,
    /// On the ellipse part right of its centre (χ ≥ 0), else left of it
    /// (χ = −φ for the root φ).
    beyond_centre: bool,
}

impl<T: Scalar> CutDiskMap<T> {
    /// Set-up for a cap whose centre is above the horizon, or hidden: the
    /// plan, and for an ellipse + lune its ellipse part's share and scale
    /// (§20). `None` for a lune (−α < β < 0), whose region is not one cut
    /// disk on each side of a chord: see [`crate::ParallelMap`] or
    /// [`crate::AutoMap`].
    #[must_use]
    pub fn new(cap: Cap<T>) -> Option<Self> {
        (cap.visibility() != Visibility::Lune).then(|| Self::above_horizon(cap))
    }

    /// [`CutDiskMap::new`] of a cap known not to be a lune (a lune's plan
    /// would be `Hidden`). Not inlined on a CPU: inlined into
    /// `AutoMap::new` it slowed the fully visible cap's set-up and one
    /// sample (the performance log has the measurement). Inlined on a GPU,
    /// where the call's frame would add to the kernel's local memory
    /// (`gpu/check-ptx.sh` bounds it).
    #[cfg_attr(target_arch = "nvptx64", inline(always))]
    #[cfg_attr(not(target_arch = "nvptx64"), inline(never))]
    pub(crate) fn above_horizon(cap: Cap<T>) -> Self {
        let plan = match cap.visibility() {
            Visibility::Full => Plan::Full,
            Visibility::EllipseAndLune => {
                // E = a_x a_y (π − seg(φ_u)), the ellipse left of the
                // tangency chord (§3); the circle segment is seg(φ_x) = F − E
                // (taken as seg(φ_x), which F − E would cancel).
                let e = cap.ellipse();
                let axay = e.semi_x * e.semi_y;
                let f = cap.projected_solid_angle();
                let ellipse = axay * (T::PI - segment_area(cap.phi_u()));
                let scale = T::TWO * f / axay;
                // An ellipse part too thin for κ to be finite (a_x a_y = 0,
                // or β of 1e-308 and less) holds no sample: the circle
                // segment takes all. (Where κ is finite, E > 0: π − seg(φ_u)
                // is at least π/2.)
                let (ellipse_share, ellipse_scale) = if scale <= T::MAX {
                    ((ellipse / f).min(T::ONE), scale)
                } else {
                    (T::ZERO, T::ZERO)
                };
                Plan::EllipseAndLune {
                    ellipse_share,
                    ellipse_scale,
                    segment2: T::TWO * segment_area(cap.phi_x()),
                }
            }
            Visibility::Lune | Visibility::Hidden => Plan::Hidden,
        };
        Self { cap, plan }
    }

    /// The map of the cap of (α, β): `CutDiskMap::new(Cap::from_angles(alpha,
    /// beta)?)`; `None` for a lune, and for input [`Cap::from_angles`]
    /// refuses (it says why).
    #[must_use]
    pub fn from_angles(alpha: T, beta: T) -> Option<Self> {
        Cap::from_angles(alpha, beta).ok().and_then(Self::new)
    }

    /// The case the set-up chose (§20).
    #[must_use]
    pub fn plan(&self) -> CutDiskPlan {
        match self.plan {
            Plan::Hidden => CutDiskPlan::Hidden,
            Plan::Full => CutDiskPlan::Full,
            Plan::EllipseAndLune { .. } => CutDiskPlan::EllipseAndLune,
        }
    }

    /// The cap this map samples.
    #[inline]
    #[must_use]
    pub fn cap(&self) -> &Cap<T> {
        &self.cap
    }

    /// Density with respect to projected solid angle: 1/F inside the visible
    /// cap, 0 elsewhere (§2).
    #[must_use]
    pub fn projected_pdf(&self, direction: Vec3<T>) -> T {
        self.cap.projected_map_projected_pdf(direction)
    }

    /// The chord of t and its root's equation (§20): on the ellipse part
    /// 2ψ − sin 2ψ = k with ψ = π/2 + χ, i.e. c = |k − π|, d = k where
    /// k ≤ π (exact at the ellipse's far end); on the circle segment
    /// 2ω − sin 2ω = 2b with b = (1 − t) F the area beyond the chord and
    /// ω = π/2 − χ, i.e. c = π − 2b, d = 2b (exact at x = 1).
    #[inline(always)]
    fn chord_root(&self, t: T) -> ChordRoot<T> {
        match self.plan {
            Plan::EllipseAndLune {
                ellipse_share,
                ellipse_scale,
                segment2,
            } => {
                // Both parts' equations, one kept by a select rather than
                // a jump (a batch's lanes fall on either part at random).
                let k = ellipse_scale * t;
                let c_ellipse = (k - T::PI).abs();
                let d_ellipse = if k <= T::PI { k } else { T::PI - c_ellipse };
                // 2b = 2F(1 − t), at most the segment's own 2 seg(φ_x): near
                // t = 1 the rounding of τ is large against a thin segment.
                let b2 = (T::TWO * self.cap.projected_solid_angle() * (T::ONE - t)).min(segment2);
                let on_circle = !(t < ellipse_share);
                ChordRoot {
                    c: if on_circle { T::PI - b2 } else { c_ellipse },
                    d: if on_circle { b2 } else { d_ellipse },
                    on_circle,
                    beyond_centre: on_circle || k > T::PI,
                }
            }
            // k = 2π t: c = π |2t − 1|, d = 2π min(t, 1 − t) (exact at
            // both ends), as the parallel map's full cap (§4).
            Plan::Full | Plan::Hidden => ChordRoot {
                c: T::PI * (T::TWO * t - T::ONE).abs(),
                d: T::PI * (T::TWO * t.min(T::ONE - t)),
                on_circle: false,
                beyond_centre: t >= T::HALF,
            },
        }
    }

    /// The point at fraction s of the chord whose root has sine `sp` and
    /// cosine `cp`, but for its last square root: x, y = (2s − 1) h and
    /// z² = z_d² + 4 s (1 − s) h² (§20). On the circle segment x = sin χ,
    /// h = cos χ, z_d = 0. On the ellipse part, in the boundary disk's
    /// coordinates ξ = −sin χ, η = (2s − 1) cos χ: x = x_e + a_x sin χ,
    /// h = sin α cos χ and the disk point's height z_d = cos α sin β +
    /// sin α cos β ξ, formed from non-negative terms: for a full cap
    /// sin(β − α) + sin α cos β (1 − sin χ), for an ellipse + lune
    /// sin α cos β (cos φ_u − sin χ) (§4's boundary disk).
    #[inline(always)]
    fn point_parts(&self, root: &ChordRoot<T>, sp: T, cp: T, s: T) -> (T, T, T) {
        let (sa, _) = self.cap.sin_cos_alpha();
        let (_, cb) = self.cap.sin_cos_beta();
        let e = self.cap.ellipse();
        // Both parts' points, one kept by selects (as `chord_root`).
        let sin_chi = if root.beyond_centre { sp } else { -sp };
        let zd = if matches!(self.plan, Plan::EllipseAndLune { .. }) {
            // cos φ_u − sin χ: a sum left of the centre, else the gap of
            // cos φ_u and cos(π/2 − χ) from the pair that carries it.
            let (spu, cpu) = self.cap.sin_cos_phi_u();
            let right = cos_gap(spu, cpu, cp, sp).max(T::ZERO);
            sa * cb * if root.beyond_centre { right } else { cpu + sp }
        } else {
            // 1 − sin χ, as cos²χ / (1 + sin χ) right of the centre.
            let right = cp * cp / (T::ONE + sp);
            let one_plus_xi = if root.beyond_centre {
                right
            } else {
                T::ONE + sp
            };
            (-self.cap.sin_diff()).max(T::ZERO) + sa * cb * one_plus_xi
        };
        let x_ellipse = e.centre_x + e.semi_x * sin_chi;
        let (x, h, zd) = if root.on_circle {
            (sp, cp, T::ZERO)
        } else {
            (x_ellipse, sa * cp, zd)
        };
        let y = (T::TWO * s - T::ONE) * h;
        let z2 = zd * zd + T::from_f64(4.0) * s * (T::ONE - s) * h * h;
        (x, y, z2)
    }

    /// [`Sampler::sample_batch`] of [`BATCH`] points in passes that
    /// vectorise: the chords' equations, their roots
    /// ([`x_plus_sin_root_sin_cos_lanes`]), the points up to z², then z's
    /// roots. The same operations as `sample`'s, so the same bits.
    #[inline(never)]
    fn batch(&self, us: &[[T; 2]; BATCH], out: &mut [Option<Sample<T>>]) {
        // (Loops over arrays of one field each, not `map`s, which the
        // compiler leaves as calls.)
        let mut s = [T::ZERO; BATCH];
        let mut c = [T::ZERO; BATCH];
        let mut d = [T::ZERO; BATCH];
        let mut on_circle = [false; BATCH];
        let mut beyond_centre = [false; BATCH];
        for (i, u) in us.iter().enumerate() {
            let r = self.chord_root(u[1].clamp01());
            if let (Some(s), Some(c), Some(d), Some(on), Some(beyond)) = (
                s.get_mut(i),
                c.get_mut(i),
                d.get_mut(i),
                on_circle.get_mut(i),
                beyond_centre.get_mut(i),
            ) {
                (*s, *c, *d, *on, *beyond) =
                    (u[0].clamp01(), r.c, r.d, r.on_circle, r.beyond_centre);
            }
        }
        let mut sin_cos = [(T::ZERO, T::ONE); BATCH];
        x_plus_sin_root_sin_cos_lanes(&c, &d, &mut sin_cos);
        let mut xyz = [(T::ZERO, T::ZERO, T::ZERO); BATCH];
        for ((((p, &(sp, cp)), &s), &on_circle), &beyond_centre) in xyz
            .iter_mut()
            .zip(&sin_cos)
            .zip(&s)
            .zip(&on_circle)
            .zip(&beyond_centre)
        {
            let r = ChordRoot {
                c: T::ZERO,
                d: T::ZERO,
                on_circle,
                beyond_centre,
            };
            *p = self.point_parts(&r, sp, cp, s);
        }
        for (o, &(x, y, z2)) in out.iter_mut().zip(&xyz) {
            *o = Some(Sample {
                direction: Vec3::new(x, y, z2.sqrt_pos()),
                iterations: 0,
                converged: true,
            });
        }
    }
}

impl<T: Scalar> Sampler<T> for CutDiskMap<T> {
    /// The chord x = const of t, left of which the area is t F: its
    /// half-angle from 2χ + sin 2χ = c in closed form (§15), then the point
    /// at y = (2s − 1) h on it, z free of cancellation (§20).
    #[inline]
    fn sample(&self, u: [T; 2]) -> Option<Sample<T>> {
        if matches!(self.plan, Plan::Hidden) {
            return None;
        }
        let s = u[0].clamp01();
        let root = self.chord_root(u[1].clamp01());
        let r = x_plus_sin_root(root.c, root.d);
        let (x, y, z2) = self.point_parts(&root, r.sin, r.cos, s);
        Some(Sample {
            direction: Vec3::new(x, y, z2.sqrt_pos()),
            iterations: 0,
            converged: true,
        })
    }

    /// The points in batches of 16 in passes (`batch`), the last n mod 16
    /// and a hidden cap's by `sample` (§18). Bit for bit `sample`'s.
    fn sample_batch(&self, us: &[[T; 2]], out: &mut [Option<Sample<T>>]) -> usize {
        if matches!(self.plan, Plan::Hidden) {
            return sample_one_by_one(self, us, out);
        }
        in_batches(self, us, out, |u, o| self.batch(u, o))
    }

    /// cos θ / F inside the visible cap, 0 elsewhere (§2).
    fn pdf(&self, direction: Vec3<T>) -> T {
        self.cap.projected_map_pdf(direction)
    }

    /// F, the projected solid angle (§2): the same for every sample.
    #[inline]
    fn weight(&self, _direction: Vec3<T>) -> T {
        self.cap.projected_solid_angle()
    }

    /// Inverse of `sample` (§20). On the circle segment (x ≥ x_l, tested
    /// as 1 − x ≤ y_l² / (1 + x_l)):
    /// ω = atan2(sqrt(y² + z²), x), t = 1 − seg(ω)/F and
    /// s = ½ (1 + y / sin ω), formed as z² / (2 sin ω (sin ω − y)) for
    /// y < 0. On the ellipse part: ξ = (x_e − x)/a_x with
    /// x_e − x = (1 − x) − (1 − x_e) where x > ½, sin ψ = sqrt((1 − ξ)(1 + ξ)),
    /// 1 + ξ = (x_R − x)/a_x from (1 − x) − (1 − x_R) there,
    /// ψ = atan2(sin ψ, ξ), t = a_x a_y seg(ψ)/F and
    /// s = ½ (1 + η / sin ψ), η = y / sin α.
    fn invert(&self, direction: Vec3<T>) -> Option<[T; 2]> {
        if matches!(self.plan, Plan::Hidden) || !direction.is_finite() {
            return None;
        }
        let f = self.cap.projected_solid_angle();
        let (x, y, z) = (direction.x, direction.y, direction.z.max(T::ZERO));
        let (sa, _) = self.cap.sin_cos_alpha();
        let e = self.cap.ellipse();
        // 1 − x, with (y² + z²)/(1 + x) where x is near 1 (a cap near the
        // horizon): from the direction's small components, which carry its
        // digits, for the part's test and the ellipse's ξ alike.
        let one_minus_x = if x > T::HALF {
            (y * y + z * z) / (T::ONE + x)
        } else {
            T::ONE - x
        };
        // Beyond the tangency chord: 1 − x ≤ 1 − x_l = y_l² / (1 + x_l).
        let on_circle = match (self.plan, self.cap.tangency()) {
            (Plan::EllipseAndLune { .. }, Some((xl, yl))) => {
                !(e.semi_x > T::ZERO) || one_minus_x <= yl * yl / (T::ONE + xl)
            }
            _ => false,
        };
        let (s, t) = if on_circle {
            let h = y.hypot(z);
            let omega = h.atan2(x.max(T::ZERO));
            let t = T::ONE - segment_area(omega) / f;
            let s = if !(h > T::ZERO) {
                T::HALF
            } else if y < T::ZERO {
                z * z / (T::TWO * h * (h - y))
            } else {
                T::HALF + y / (T::TWO * h)
            };
            (s, t)
        } else {
            // x_e − x as (1 − x) − (1 − x_e) where x is near 1, else
            // directly (near the zenith both are small and exact).
            let ax = e.semi_x;
            let xe_minus_x = if x > T::HALF {
                one_minus_x - self.cap.one_minus_xe()
            } else {
                e.centre_x - x
            };
            let one_minus_xi = ((ax - xe_minus_x) / ax).max(T::ZERO);
            // 1 + ξ = (x_R − x)/a_x, x_R = x_e + a_x = cos(α − β) (§20):
            // near the ellipse's right end, where x is near 1, as
            // (1 − x) − (1 − x_R) with 1 − x_R = sin²(α − β)/(1 + x_R), since
            // a_x − (1 − x_e) cancels where x_R is near 1 (β near α).
            let x_r_minus_x = if x > T::HALF {
                let sd = self.cap.sin_diff();
                one_minus_x - sd * sd / (T::ONE + e.centre_x + ax)
            } else {
                ax + xe_minus_x
            };
            let one_plus_xi = (x_r_minus_x / ax).max(T::ZERO);
            let xi = (xe_minus_x / ax).clamp_to(-T::ONE, T::ONE);
            let sin_psi = (one_minus_xi * one_plus_xi).sqrt_pos();
            let psi = sin_psi.atan2(xi);
            let t = ax * e.semi_y * segment_area(psi) / f;
            let s = if sin_psi > T::ZERO {
                T::HALF + y / (T::TWO * sa * sin_psi)
            } else {
                T::HALF
            };
            (s, t)
        };
        Some([s.clamp01(), t.clamp01()])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lunes_have_no_cut_disk_map() {
        assert!(CutDiskMap::<f64>::from_angles(0.3, -0.1).is_none());
        assert!(CutDiskMap::<f32>::from_angles(0.3, -0.1).is_none());
        assert!(CutDiskMap::<f64>::from_angles(0.3, 0.1).is_some());
        assert!(CutDiskMap::<f64>::from_angles(0.3, 0.5).is_some());
        let hidden = CutDiskMap::<f64>::from_angles(0.3, -0.5).unwrap();
        assert!(hidden.sample([0.5, 0.5]).is_none());
        assert!(hidden.invert(Vec3::new(0.0, 0.0, 1.0)).is_none());
    }
}
