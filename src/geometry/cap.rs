//! Cap geometry: the visible spherical cap, its projection onto the tangent
//! plane, and its projected solid angle (§1, §3, §8, §9).
//!
//! A [`Cap`] is built once per shading point and light. It keeps the sines and
//! cosines of the aperture α and of the elevation β (never re-derived from the
//! angles), the angles α ± β computed without cancellation, the ellipse, the
//! tangency points and the projected solid angle F. Every sampler reads from
//! it.

use super::thin_lune::LuneForm;
use super::{Frame, Vec3};
use crate::scalar::{is_at_most_f64, is_f32_class, F64_IN_HARDWARE};
use crate::special::{segment_area, x_minus_sin};
use crate::Scalar;

/// Which part of the cap is above the horizon (§1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Visibility {
    /// β ≤ −α: nothing is visible; the projected area is 0. Also any cap
    /// whose projected area underflows below the smallest normal number of
    /// the precision (there is nothing to sample, and 1/F would overflow).
    Hidden,
    /// −α < β < 0: the centre is below the horizon; the projection is a lune.
    Lune,
    /// 0 ≤ β < α: the centre is above the horizon; ellipse ∪ lune.
    EllipseAndLune,
    /// β ≥ α: the whole cap is visible; the projection is an ellipse.
    Full,
}

/// Why a cap could not be built. Every constructor returns one of these for
/// out-of-domain input instead of panicking (§9).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CapError {
    /// An input was NaN or infinite (or, for a sphere light, the distance
    /// to its centre overflows).
    NotFinite,
    /// The aperture is not in (0, π/2] (for sines and cosines: sin α ≤ 0 or
    /// cos α < 0; for a sphere: radius ≤ 0).
    ApertureOutOfRange,
    /// The elevation is not in [−π/2, π/2] (cos β < 0).
    ElevationOutOfRange,
    /// A sine/cosine pair or a vector that must be non-zero was zero.
    Degenerate,
    /// The shading point is inside (or on) the sphere light: there is no cap
    /// (§8).
    InsideLight,
}

impl core::fmt::Display for CapError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            CapError::NotFinite => "an input of the cap is NaN or infinite",
            CapError::ApertureOutOfRange => "the cap's aperture is not in (0, π/2]",
            CapError::ElevationOutOfRange => "the cap's elevation is not in [−π/2, π/2]",
            CapError::Degenerate => "a sine/cosine pair or a vector of the cap is zero",
            CapError::InsideLight => "the shading point is inside the sphere light",
        })
    }
}

/// `CapError` is an error type of `core` (stable since Rust 1.81, the
/// crate's minimum), so `?` converts it into `Box<dyn Error>` and friends.
impl core::error::Error for CapError {}

/// The ellipse onto which the cap's boundary circle projects (§3):
/// centre (`centre_x`, 0), semi-axis `semi_x` along X and `semi_y` along Y.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse<T> {
    /// x_e = cos α cos β.
    pub centre_x: T,
    /// a_x = sin α |sin β|.
    pub semi_x: T,
    /// a_y = sin α.
    pub semi_y: T,
}

/// How the half-lune area was evaluated (§9: thin lunes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LuneMethod {
    /// No lune, or the segment difference of §3 is well conditioned
    /// (condition number ≤ 4 in f32, ≤ 64 in f64, ≤ 1e12 in wider types): the maps then use the
    /// closed-form partial areas of §4 and §5 too.
    Closed,
    /// Lune only, α near π/2: the regrouped difference
    /// F = (1 − |sin β|)·seg(u) + cos²α |sin β|·seg(u) − (seg(u) − seg(x_l)),
    /// whose terms are each computed without cancellation.
    Regrouped,
    /// Lune only and thin: the tangent form of §12,
    /// A(φ) = w₀ y − ½ sin²α K g(sin φ) + ½ (sin³α r(sin φ) − r(y)), whose
    /// terms are each computed without cancellation and whose sum is well
    /// conditioned wherever α is not near π/2 (checked at the tip: condition
    /// number ≤ 4 in f32, ≤ 64 in f64). The maps use its partial areas too.
    Tangent,
    /// Lune only and thin: 12-point Gauss–Legendre integration of the
    /// cancellation-free chord length of §4 in the variable φ
    /// (y = sin α sin φ). With [`LuneMethod::Regrouped`], the maps evaluate
    /// their partial areas from the same 12 node values, as the Legendre
    /// series of the integrand ([`crate::special::PrimitiveSeries`]) where its
    /// error estimate is below rounding, else by the 12-point rule on [0, φ].
    Quadrature,
}

/// Sines and cosines of the cap's angles, kept as the caller computed them
/// (§8), plus the cancellation-free differences the thin cases need.
///
/// In declared order (`repr(C)`, the enum last), so that the Cortex-M4F
/// build copies a cap by word moves: in the compiler's own order part of
/// it went through a `memcpy` call (the performance log, session 14).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub(super) struct Trig<T> {
    pub(super) sin_a: T,
    pub(super) cos_a: T,
    /// 1 − cos α, from a half-angle or a product (never 1 − cos α).
    pub(super) vers_a: T,
    pub(super) sin_b: T,
    pub(super) cos_b: T,
    /// sin(α + β).
    pub(super) sin_sum: T,
    /// sin(α − β).
    pub(super) sin_diff: T,
    /// The angles themselves, where the constructor was given them.
    pub(super) angles: Angles<T>,
}

/// The angles α + β, α − β and α as the constructor had them (§8). Only the
/// parallel map's inverse (its chord angles) and [`Cap::alpha`] read them, so
/// a cap built from sines and cosines derives them when asked rather than
/// paying three arctangents at set-up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Angles<T> {
    /// [`Cap::from_angles`]: α and β as given; α ± β are formed from them
    /// (exact where they nearly cancel, Sterbenz).
    Given { alpha: T, beta: T },
    /// [`Cap::from_distant`]: α as given, α ± β from the sines.
    Aperture(T),
    /// [`Cap::from_sin_cos`], [`Cap::from_sphere`]: every angle from the
    /// sines and cosines.
    FromSines,
}

impl<T: Scalar> Trig<T> {
    /// (α + β, α − β): the given angles, else atan2 of their sines and
    /// cosines, cos(α ± β) = cos α cos β ∓ sin α sin β (its cancellation
    /// near a quarter turn costs only absolute error, where atan2 is flat).
    #[inline]
    pub(super) fn sum_diff(&self) -> (T, T) {
        match self.angles {
            Angles::Given { alpha, beta } => (alpha + beta, alpha - beta),
            Angles::Aperture(_) | Angles::FromSines => {
                let cc = self.cos_a * self.cos_b;
                let ss = self.sin_a * self.sin_b;
                (self.sin_sum.atan2(cc - ss), self.sin_diff.atan2(cc + ss))
            }
        }
    }

    /// α: as given, else atan2(sin α, cos α).
    #[inline]
    pub(super) fn alpha(&self) -> T {
        match self.angles {
            Angles::Given { alpha, .. } | Angles::Aperture(alpha) => alpha,
            Angles::FromSines => self.sin_a.atan2(self.cos_a),
        }
    }
}

/// A spherical cap of directions seen from a shading point, in the local
/// frame of §1, with its projected geometry precomputed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cap<T> {
    pub(super) trig: Trig<T>,
    /// 1 − x_e = (1 − cos α) + cos α (1 − cos β).
    pub(super) one_minus_xe: T,
    pub(super) ellipse: Ellipse<T>,
    /// F.
    pub(super) area: T,
    /// The tangency with the unit circle of a partially visible cap;
    /// [`Tangency::NONE`] for the other cases. A field of its own, not
    /// part of [`Shape`]: the maps read it in every partial sample, where a
    /// match on the case would be a branch the plan has already taken.
    pub(super) tangency: Tangency<T>,
    /// The visible part, with what that case alone has.
    pub(super) shape: Shape<T>,
}

/// Which part of a cap is visible (§1), with what only a lune has: how
/// its areas are evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Shape<T> {
    /// [`Visibility::Hidden`]: nothing to sample (F = 0).
    Hidden,
    /// [`Visibility::Full`]: the whole ellipse.
    Full,
    /// [`Visibility::EllipseAndLune`]: its lune is always closed form (§3).
    EllipseAndLune,
    /// [`Visibility::Lune`], with how its areas are evaluated (§9, §12).
    Lune(LuneArea<T>),
}

/// A partially visible cap's tangency with the unit circle (§3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Tangency<T> {
    /// acos u, u = cot α tan|β| (§3): the φ-extent of the lune in the
    /// parallel map and the ellipse-polar angle of the tangency point.
    pub(super) phi_u: T,
    /// acos x_l = atan2(P, cos α) (§3): the half-angle of the circle's
    /// segment beyond the tangency chord, kept for the radial map, whose
    /// ellipse + lune is solved up to the tangency point's polar angle on
    /// the circle, ψ_l = φ_x (§14).
    pub(super) phi_x: T,
    /// sin φ_u and cos φ_u, from the same P and cos α |sin β| as φ_u.
    pub(super) sin_phi_u: T,
    pub(super) cos_phi_u: T,
    /// Half-lune area L (§3).
    pub(super) half_lune: T,
}

impl<T: Scalar> Tangency<T> {
    /// A cap without a tangency (fully visible or hidden): no lune,
    /// φ_u = φ_x = 0.
    const NONE: Self = Self {
        phi_u: T::ZERO,
        phi_x: T::ZERO,
        sin_phi_u: T::ZERO,
        cos_phi_u: T::ONE,
        half_lune: T::ZERO,
    };
}

/// How a lune's F and partial areas are evaluated (§9, §12).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct LuneArea<T> {
    /// How F was evaluated ([`LuneMethod::Closed`] unless a thin lune).
    pub(super) method: LuneMethod,
    /// How a thin lune's partial areas are evaluated (§12): the tangent
    /// form's constants, or the Legendre series of the chord-length
    /// integrand on [0, φ_u] where accurate (§9); else [`LuneForm::Rule`]
    /// (the closed difference, or the 12-point rule for a thin lune whose
    /// series was not kept).
    pub(super) form: LuneForm<T>,
}

/// Whether a lune whose closed form failed its test can be shown to fail
/// the regrouped test too, before that test's arctangent and sines (§12):
/// with S = seg(x_l), T = a_x a_y seg(u) (`subtracted`) and
/// K = (1 − sin²α |sin β|) seg(u), F = S − T = K − d, so a pass would need
/// d < T; and d ≥ 2 sin²φ_x sin Δ, with sin²φ_x = P²/(P² + cos²α) and
/// sin Δ from tan Δ = `tan_num`/`tan_den`. True where that bound reaches
/// 1.01 T: the margin is far above either test's rounding, so the choice
/// is always the full test's. A bound that underflows to 0 (or a NaN)
/// gives false, and the full test decides.
#[inline]
fn regrouping_cannot_pass<T: Scalar>(
    p: T,
    cos_a: T,
    tan_num: T,
    tan_den: T,
    subtracted: T,
) -> bool {
    let d_low = T::TWO * p * p * tan_num / ((p * p + cos_a * cos_a) * tan_num.hypot_fast(tan_den));
    d_low >= T::from_f64(1.01) * subtracted
}

/// F of a fully visible cap, π sin²α |sin β| (§3: the ellipse's area).
#[inline(always)]
fn full_area<T: Scalar>(trig: &Trig<T>) -> T {
    T::PI * trig.sin_a * trig.sin_a * trig.sin_b.abs()
}

/// The frame with Z = `n` and X along the tangential part `vt` of the
/// direction to the light (§8). `vt` is re-orthogonalised against n (one
/// Gram–Schmidt step: the subtraction that formed it leaves rounding noise
/// along n when the light is near the zenith); when it is too short to carry
/// a direction (`usable` false, or zero after the step), any tangent is taken.
fn tangent_frame<T: Scalar>(n: Vec3<T>, vt: Vec3<T>, usable: bool) -> Frame<T> {
    // Normalise first (robustly, also for subnormal lengths), then remove
    // the component along n. vt is tangential by construction: if what is
    // left is short (vt mostly rounding noise along n), take any tangent.
    let x = vt.normalized().map(|x| x - n * x.dot(n));
    match x {
        Some(x) if usable && x.length() >= T::HALF => match x.normalized() {
            Some(x) => Frame::from_normal_and_tangent(n, x),
            None => Frame::from_normal(n),
        },
        _ => Frame::from_normal(n),
    }
}

/// A light seen from a shading point (§8): the sines and cosines of α and
/// β and the local frame, before any projected geometry. Shared by
/// [`Cap::from_sphere`] / [`Cap::from_distant`] and the cone sampler's own
/// constructors, which need no more than this.
pub(crate) struct Sight<T> {
    pub(crate) sin_a: T,
    pub(crate) cos_a: T,
    /// 1 − cos α, without cancellation.
    pub(crate) vers_a: T,
    pub(crate) sin_b: T,
    pub(crate) cos_b: T,
    /// sin α − |sin β|, from unscaled lengths where they exist.
    pub(crate) sa_minus_sb: T,
    pub(crate) frame: Frame<T>,
}

impl<T: Scalar> Sight<T> {
    /// A sphere light; the formulas and errors of [`Cap::from_sphere`].
    #[inline(always)]
    pub(crate) fn of_sphere(
        point: Vec3<T>,
        normal: Vec3<T>,
        centre: Vec3<T>,
        radius: T,
    ) -> Result<Self, CapError> {
        if !(point.is_finite() && normal.is_finite() && centre.is_finite() && radius.is_finite()) {
            return Err(CapError::NotFinite);
        }
        if !(radius > T::ZERO) {
            return Err(CapError::ApertureOutOfRange);
        }
        let n = normal.normalized().ok_or(CapError::Degenerate)?;
        let v = centre - point;
        let d = v.length();
        if !d.is_finite() {
            return Err(CapError::NotFinite);
        }
        if d <= radius {
            return Err(CapError::InsideLight);
        }
        let h = v.dot(n);
        let vt = v - n * h;
        let lt = vt.length();
        let frame = tangent_frame(n, vt, lt > T::from_f64(16.0) * d * T::EPSILON);
        let r = radius;
        // Everything in units of d, so that no product overflows; sin α −
        // |sin β| = (r − |h|)/d from the unscaled lengths.
        let sin_a = r / d;
        let cos_a = ((T::ONE - sin_a) * (T::ONE + sin_a)).sqrt_pos();
        Ok(Self {
            sin_a,
            cos_a,
            vers_a: sin_a * sin_a / (T::ONE + cos_a),
            sin_b: (h / d).clamp_to(-T::ONE, T::ONE),
            cos_b: (lt / d).min(T::ONE),
            sa_minus_sb: (r - h.abs()) / d,
            frame,
        })
    }

    /// A distant light; the formulas and errors of [`Cap::from_distant`].
    #[inline(always)]
    pub(crate) fn of_distant(
        normal: Vec3<T>,
        direction: Vec3<T>,
        angular_radius: T,
    ) -> Result<Self, CapError> {
        if !(normal.is_finite() && direction.is_finite() && angular_radius.is_finite()) {
            return Err(CapError::NotFinite);
        }
        if !(angular_radius > T::ZERO && angular_radius <= T::FRAC_PI_2) {
            return Err(CapError::ApertureOutOfRange);
        }
        let n = normal.normalized().ok_or(CapError::Degenerate)?;
        let l = direction.normalized().ok_or(CapError::Degenerate)?;
        let h = l.dot(n).clamp_to(-T::ONE, T::ONE);
        let lt = l - n * h;
        let cos_b = lt.length().min(T::ONE);
        let frame = tangent_frame(n, lt, cos_b > T::from_f64(16.0) * T::EPSILON);
        let (sin_a, cos_a) = angular_radius.sin_cos();
        let half = (angular_radius * T::HALF).sin();
        Ok(Self {
            sin_a,
            cos_a: cos_a.max(T::ZERO),
            vers_a: T::TWO * half * half,
            sin_b: h,
            cos_b,
            sa_minus_sb: sin_a - h.abs(),
            frame,
        })
    }
}

/// The domain of (α, β) (§9): finite, 0 < α ≤ π/2, |β| ≤ π/2 with
/// the precision's rounded π/2; the documented error otherwise.
pub(crate) fn check_angles<T: Scalar>(alpha: T, beta: T) -> Result<(), CapError> {
    if !alpha.is_finite() || !beta.is_finite() {
        Err(CapError::NotFinite)
    } else if !(alpha > T::ZERO && alpha <= T::FRAC_PI_2) {
        Err(CapError::ApertureOutOfRange)
    } else if !(beta.abs() <= T::FRAC_PI_2) {
        Err(CapError::ElevationOutOfRange)
    } else {
        Ok(())
    }
}

/// Scales (s, c) to unit length unless it already is within rounding
/// (a few ulps), so that exact input is kept bit for bit: rescaling two pairs
/// by different factors would spoil sin α + sin β for thin lunes. `None` for
/// a zero pair.
fn normalize_pair<T: Scalar>(s: T, c: T) -> Option<(T, T)> {
    let n = s.hypot(c);
    if !(n > T::ZERO) {
        return None;
    }
    if (n - T::ONE).abs() <= T::from_f64(4.0) * T::EPSILON {
        Some((s, c))
    } else {
        Some((s / n, c / n))
    }
}

impl<T: Scalar> Cap<T> {
    /// The cap of aperture `alpha` and elevation `beta` (radians, §1).
    ///
    /// Domain: 0 < α ≤ π/2 and −π/2 ≤ β ≤ π/2, with π/2 rounded to the
    /// precision ([`Scalar::FRAC_PI_2`]); the cosines are clamped at 0, so the
    /// rounded constant is accepted. The angle that subtracts (α + β for
    /// β < 0, α − β for β ≥ 0) is formed from the angles: exact in floating
    /// point where it is small (Sterbenz: thin lunes, β ∈ [−α, −α/2], and
    /// near-full caps). The one that adds takes its sine from
    /// sin α cos β + cos α |sin β|, so that α − β ≈ π loses nothing.
    /// 1 − cos α = sin²α / (1 + cos α) (no cancellation, and no third sine).
    ///
    /// # Errors
    /// [`CapError::NotFinite`], [`CapError::ApertureOutOfRange`],
    /// [`CapError::ElevationOutOfRange`].
    #[inline]
    pub fn from_angles(alpha: T, beta: T) -> Result<Self, CapError> {
        let (trig, visibility) = Self::trig_of_angles(alpha, beta)?;
        Ok(Self::from_trig(trig, visibility))
    }

    /// [`Cap::from_angles`] up to the sines and the case: the trigonometry
    /// of §8, shared with [`Cap::full_of_angles`].
    #[inline(always)]
    fn trig_of_angles(alpha: T, beta: T) -> Result<(Trig<T>, Visibility), CapError> {
        check_angles(alpha, beta)?;
        let (sin_a, cos_a) = alpha.sin_cos();
        let (sin_b, cos_b) = beta.sin_cos();
        let sum = alpha + beta;
        let diff = alpha - beta;
        // Where α ± β adds two angles of one sign it may be rounded (and near
        // π its sine would lose everything): take the sum of the two positive
        // products instead. Where it subtracts, it is exact for the cases that
        // matter (Sterbenz) and the sine of the angle is used.
        let p = sin_a * cos_b.max(T::ZERO);
        let q = cos_a.max(T::ZERO) * sin_b.abs();
        let (sin_sum, sin_diff) = if beta < T::ZERO {
            (sum.sin(), p + q)
        } else {
            (p + q, diff.sin())
        };
        let visibility = if sum <= T::ZERO {
            Visibility::Hidden
        } else if beta < T::ZERO {
            Visibility::Lune
        } else if diff > T::ZERO {
            Visibility::EllipseAndLune
        } else {
            Visibility::Full
        };
        let trig = Trig {
            sin_a,
            cos_a: cos_a.max(T::ZERO),
            vers_a: sin_a * sin_a / (T::ONE + cos_a.max(T::ZERO)),
            sin_b,
            cos_b: cos_b.max(T::ZERO),
            sin_sum,
            sin_diff,
            angles: Angles::Given { alpha, beta },
        };
        Ok((trig, visibility))
    }

    /// [`Cap::from_angles`] of a fully visible cap, with no call and no
    /// copy: the cap's fields from the sines in one expression, so that a
    /// caller's map can be built around it where it is returned
    /// ([`Cap::map_of_angles`]). `None` for every other
    /// case, for a cap whose F underflows (hidden, §9) and for input
    /// [`Cap::from_angles`] refuses.
    #[inline(always)]
    pub(crate) fn full_of_angles(alpha: T, beta: T) -> Option<Self> {
        let (trig, visibility) = Self::trig_of_angles(alpha, beta).ok()?;
        Self::full_of(trig, visibility)
    }

    /// The cap of `trig` where it is fully visible, its fields formed in one
    /// expression (F = π sin²α sin β, §3); `None` on every other case, and
    /// for a cap whose F underflows (hidden, §9). See
    /// [`Cap::full_of_angles`], [`Cap::full_of_sight`].
    #[inline(always)]
    fn full_of(trig: Trig<T>, visibility: Visibility) -> Option<Self> {
        if visibility != Visibility::Full {
            return None;
        }
        let area = full_area(&trig);
        if !(area >= T::MIN_POSITIVE) {
            return None;
        }
        Some(Self {
            area,
            shape: Shape::Full,
            ..Self::unfilled(trig)
        })
    }

    /// `map(cap)` of the cap of (α, β), the maps' `from_angles_or_hidden`
    /// (§19): a fully visible cap from [`Cap::full_of_angles`], built
    /// where `map` builds its map; any other from [`Cap::from_angles`];
    /// [`Cap::hidden`] for input [`Cap::from_angles`] refuses.
    #[inline(always)]
    pub(crate) fn map_of_angles<M>(alpha: T, beta: T, map: impl Fn(Self) -> M) -> M {
        // β ≥ α is the fully visible case (§1) for every valid input.
        if beta >= alpha {
            if let Some(cap) = Self::full_of_angles(alpha, beta) {
                return map(cap);
            }
        }
        match Self::from_angles(alpha, beta) {
            Ok(cap) => map(cap),
            Err(_) => map(Self::hidden()),
        }
    }

    /// A cap with nothing visible: `Cap::from_sin_cos(1, 0, −1, 0)`
    /// (α = π/2, the centre straight below the horizon), the cap of the
    /// maps' `from_angles_or_hidden` for input [`Cap::from_angles`]
    /// refuses.
    #[inline]
    pub(crate) fn hidden() -> Self {
        let trig = Trig {
            sin_a: T::ONE,
            cos_a: T::ZERO,
            vers_a: T::ONE,
            sin_b: -T::ONE,
            cos_b: T::ZERO,
            sin_sum: T::ZERO,
            sin_diff: T::ZERO,
            angles: Angles::FromSines,
        };
        Self::unfilled(trig)
    }

    /// The cap given by sin α, cos α, sin β, cos β (§8: callers that
    /// have these from vectors keep their precision).
    ///
    /// Each pair is normalised by its `hypot` (a no-op for exact input). The
    /// sums are formed without cancellation:
    /// sin(α ± β) = sin α cos β ± cos α sin β when both terms have one sign,
    /// else (sin α − sin β)(sin α + sin β) / sin(α ∓ β);
    /// 1 − cos α = sin²α / (1 + cos α).
    ///
    /// # Errors
    /// [`CapError::NotFinite`]; [`CapError::Degenerate`] for a zero pair;
    /// [`CapError::ApertureOutOfRange`] when sin α ≤ 0 or cos α < 0;
    /// [`CapError::ElevationOutOfRange`] when cos β < 0.
    pub fn from_sin_cos(sin_a: T, cos_a: T, sin_b: T, cos_b: T) -> Result<Self, CapError> {
        if !(sin_a.is_finite() && cos_a.is_finite() && sin_b.is_finite() && cos_b.is_finite()) {
            return Err(CapError::NotFinite);
        }
        let (sin_a, cos_a) = normalize_pair(sin_a, cos_a).ok_or(CapError::Degenerate)?;
        let (sin_b, cos_b) = normalize_pair(sin_b, cos_b).ok_or(CapError::Degenerate)?;
        if !(sin_a > T::ZERO) || cos_a.is_sign_negative() && cos_a != T::ZERO {
            return Err(CapError::ApertureOutOfRange);
        }
        if cos_b.is_sign_negative() && cos_b != T::ZERO {
            return Err(CapError::ElevationOutOfRange);
        }
        let vers_a = sin_a * sin_a / (T::ONE + cos_a);
        let sa_minus_sb = sin_a - sin_b.abs();
        Ok(Self::from_sines(
            sin_a,
            cos_a,
            vers_a,
            sin_b,
            cos_b,
            sa_minus_sb,
        ))
    }

    /// The cap from unit sine/cosine pairs, 1 − cos α, and sin α − |sin β|
    /// (which the caller forms as exactly as its inputs allow): the shared
    /// end of [`Cap::from_sin_cos`], [`Cap::from_sphere`] and
    /// [`Cap::from_distant`].
    ///
    /// sin α cos β and cos α |sin β| are both ≥ 0: the larger of
    /// sin(α ± |β|) is their sum, the smaller (sin²α − sin²β) / (their sum),
    /// with sin²α − sin²β = (sin α − |sin β|)(sin α + |sin β|); no
    /// cancellation. The angles α ± β then come from atan2 of their sines and
    /// cosines, the case from their signs (§1).
    fn from_sines(sin_a: T, cos_a: T, vers_a: T, sin_b: T, cos_b: T, sa_minus_sb: T) -> Self {
        let (trig, visibility) =
            Self::trig_of_sines(sin_a, cos_a, vers_a, sin_b, cos_b, sa_minus_sb);
        Self::from_trig(trig, visibility)
    }

    /// [`Cap::from_sines`] up to the case: sin(α ± β) by the product
    /// identity and the visibility of §1, shared with [`Cap::full_of_sight`].
    #[inline(always)]
    fn trig_of_sines(
        sin_a: T,
        cos_a: T,
        vers_a: T,
        sin_b: T,
        cos_b: T,
        sa_minus_sb: T,
    ) -> (Trig<T>, Visibility) {
        let big = sin_a * cos_b + cos_a * sin_b.abs();
        let small = if big > T::ZERO {
            sa_minus_sb * (sin_a + sin_b.abs()) / big
        } else {
            T::ZERO
        };
        let (sin_sum, sin_diff) = if sin_b < T::ZERO {
            (small, big)
        } else {
            (big, small)
        };
        // Hidden is β ≤ −α (§1), where sin(α + β) ≤ 0. Not from the sign of
        // sin(α + β) alone: at α = β = π/2 (the hemisphere at the zenith,
        // α + β = π) it is 0 too, and the whole sky is visible.
        let visibility = if sin_b < T::ZERO {
            if sin_sum > T::ZERO {
                Visibility::Lune
            } else {
                Visibility::Hidden
            }
        } else if sin_diff > T::ZERO {
            Visibility::EllipseAndLune
        } else {
            Visibility::Full
        };
        let trig = Trig {
            sin_a,
            cos_a,
            vers_a,
            sin_b,
            cos_b,
            sin_sum,
            sin_diff,
            angles: Angles::FromSines,
        };
        (trig, visibility)
    }

    /// The cap of a sphere light of centre `centre` and radius `radius` seen
    /// from the shading point `point` with unit normal `normal` (world space),
    /// and the local frame of §1 (§8).
    ///
    /// With v = centre − point, d = |v|, h = n·v, v_t = v − h n:
    /// sin α = r/d, cos α = sqrt((1 − sin α)(1 + sin α)), sin β = h/d,
    /// cos β = |v_t|/d, and sin(α ± β) from the exact identity
    /// sin(α+β) sin(α−β) = (r − h)(r + h)/d², with r + h (or r − h) formed
    /// from the unscaled lengths, so that a sphere that barely rises above
    /// the horizon keeps its precision. X = v_t/|v_t|,
    /// or any tangent when the centre is at the zenith.
    ///
    /// # Errors
    /// [`CapError::NotFinite`]; [`CapError::Degenerate`] for a zero normal;
    /// [`CapError::ApertureOutOfRange`] for radius ≤ 0;
    /// [`CapError::InsideLight`] when d ≤ r.
    pub fn from_sphere(
        point: Vec3<T>,
        normal: Vec3<T>,
        centre: Vec3<T>,
        radius: T,
    ) -> Result<(Self, Frame<T>), CapError> {
        let v = Sight::of_sphere(point, normal, centre, radius)?;
        Ok((Self::from_sight(&v), v.frame))
    }

    /// The cap of a distant (sun-like) light of world direction `direction`
    /// (towards the light) and angular radius `angular_radius` seen from a
    /// surface of unit normal `normal`, and the local frame (§8).
    ///
    /// sin β = n·ℓ, cos β = |ℓ − (n·ℓ) n|; α enters through its sine and
    /// cosine (and the half-angle for 1 − cos α); sin(α ± β) from the product
    /// identity as in [`Cap::from_sin_cos`].
    ///
    /// # Errors
    /// [`CapError::NotFinite`]; [`CapError::Degenerate`] for a zero vector;
    /// [`CapError::ApertureOutOfRange`] for a radius outside (0, π/2].
    pub fn from_distant(
        normal: Vec3<T>,
        direction: Vec3<T>,
        angular_radius: T,
    ) -> Result<(Self, Frame<T>), CapError> {
        let v = Sight::of_distant(normal, direction, angular_radius)?;
        let mut cap = Self::from_sight(&v);
        // Keep the given angle rather than its atan2 round trip.
        cap.trig.angles = Angles::Aperture(angular_radius);
        Ok((cap, v.frame))
    }

    /// The cap of a light seen from a shading point (§8): its sines and
    /// cosines as [`Sight`] formed them.
    #[inline(always)]
    fn from_sight(v: &Sight<T>) -> Self {
        Self::from_sines(v.sin_a, v.cos_a, v.vers_a, v.sin_b, v.cos_b, v.sa_minus_sb)
    }

    /// [`Cap::from_sight`] where its cap is fully visible, its fields formed
    /// in one expression (as [`Cap::full_of_angles`]); `None` on every other
    /// case, and for a cap whose F underflows (hidden, §9).
    #[inline(always)]
    fn full_of_sight(v: &Sight<T>) -> Option<Self> {
        let (trig, visibility) =
            Self::trig_of_sines(v.sin_a, v.cos_a, v.vers_a, v.sin_b, v.cos_b, v.sa_minus_sb);
        Self::full_of(trig, visibility)
    }

    /// `(map(cap), frame)` of [`Cap::from_sphere`]'s cap and frame, the maps'
    /// `from_sphere_or_hidden` (§8, §19; see [`Cap::map_of_sight`]).
    #[inline(always)]
    pub(crate) fn map_of_sphere<M>(
        point: Vec3<T>,
        normal: Vec3<T>,
        centre: Vec3<T>,
        radius: T,
        map: impl Fn(Self) -> M,
    ) -> (M, Frame<T>) {
        Self::map_of_sight(Sight::of_sphere(point, normal, centre, radius), None, map)
    }

    /// `(map(cap), frame)` of [`Cap::from_distant`]'s cap and frame, the
    /// maps' `from_distant_or_hidden` (§8, §19; see [`Cap::map_of_sight`]).
    #[inline(always)]
    pub(crate) fn map_of_distant<M>(
        normal: Vec3<T>,
        direction: Vec3<T>,
        angular_radius: T,
        map: impl Fn(Self) -> M,
    ) -> (M, Frame<T>) {
        let sight = Sight::of_distant(normal, direction, angular_radius);
        Self::map_of_sight(sight, Some(angular_radius), map)
    }

    /// `(map(cap), frame)` of a light seen from a shading point, the maps'
    /// `from_sphere_or_hidden` and `from_distant_or_hidden` (§8, §19):
    /// `sight`'s cap (a distant light's keeping its given `aperture`), a
    /// fully visible one from [`Cap::full_of_sight`], built where `map`
    /// builds its map, with `sight`'s frame; for a refused `sight`, the map
    /// of [`Cap::hidden`] and the world's axes.
    #[inline(always)]
    fn map_of_sight<M>(
        sight: Result<Sight<T>, CapError>,
        aperture: Option<T>,
        map: impl Fn(Self) -> M,
    ) -> (M, Frame<T>) {
        let Ok(v) = sight else {
            let axes = Frame {
                x: Vec3::new(T::ONE, T::ZERO, T::ZERO),
                y: Vec3::new(T::ZERO, T::ONE, T::ZERO),
                z: Vec3::new(T::ZERO, T::ZERO, T::ONE),
            };
            return (map(Self::hidden()), axes);
        };
        let with_aperture = |mut cap: Self| {
            if let Some(a) = aperture {
                cap.trig.angles = Angles::Aperture(a);
            }
            cap
        };
        match Self::full_of_sight(&v) {
            Some(cap) => (map(with_aperture(cap)), v.frame),
            None => (map(with_aperture(Self::from_sight(&v))), v.frame),
        }
    }

    /// The same partially visible cap in f64, built from its angles (§8)
    /// so that its geometry is consistent to f64's rounding: the given α
    /// and β where the constructor had them, else α from its sine and
    /// cosine (those the cap is built on) and β as (α + β) − α, with α + β
    /// from its sine
    /// and cos(α + β) = cos α cos β − sin α sin β (a sum of two positive
    /// terms for a lune), so that a thin lune keeps the thickness this cap
    /// has rather than the one its rounded sines would give. (The f32
    /// values of the sines themselves are not a consistent f64 cap:
    /// sin²α + cos²α differs from 1 by an f32 rounding, which f64 work at
    /// the lune's tip would resolve.) For set-up work that f32 cannot
    /// resolve (the radial map's fitted lune inverse, §13); `None` where the
    /// angles fall outside the domain.
    #[inline(never)]
    pub(crate) fn widened(&self) -> Option<Cap<f64>> {
        let t = &self.trig;
        let (alpha, beta) = match t.angles {
            Angles::Given { alpha, beta } => (alpha.to_f64(), beta.to_f64()),
            Angles::Aperture(_) | Angles::FromSines => {
                let (sa, ca) = (t.sin_a.to_f64(), t.cos_a.to_f64());
                let (sb, cb) = (t.sin_b.to_f64(), t.cos_b.to_f64());
                let alpha = sa.atan2(ca);
                let sum = t.sin_sum.to_f64().atan2(ca * cb - sa * sb);
                (alpha, sum - alpha)
            }
        };
        Cap::<f64>::from_angles(alpha, beta).ok()
    }

    /// Derives the projected geometry (§3) from the trigonometric inputs.
    #[inline(always)]
    fn from_trig(trig: Trig<T>, visibility: Visibility) -> Self {
        let mut cap = Self::unfilled(trig);
        cap.compute_area(visibility);
        // A visible cap whose F underflows below the smallest normal number
        // (α of ~1e-19 in f32, ~1e-154 in f64, less at grazing elevations)
        // has nothing to sample, and 1/F would overflow: it is reported as
        // hidden (the documented clamp of §9's tiny caps).
        if !(cap.area >= T::MIN_POSITIVE) {
            cap.shape = Shape::Hidden;
            cap.area = T::ZERO;
            cap.tangency = Tangency::NONE;
        }
        cap
    }

    /// The cap of `trig` before its case is filled in (§3): the ellipse and
    /// 1 − x_e from the sines, hidden, F = 0.
    #[inline(always)]
    fn unfilled(trig: Trig<T>) -> Self {
        let Trig {
            sin_a,
            cos_a,
            vers_a,
            sin_b,
            cos_b,
            ..
        } = trig;
        let vers_b = sin_b * sin_b / (T::ONE + cos_b);
        Self {
            trig,
            one_minus_xe: vers_a + cos_a * vers_b,
            ellipse: Ellipse {
                centre_x: cos_a * cos_b,
                semi_x: sin_a * sin_b.abs(),
                semi_y: sin_a,
            },
            area: T::ZERO,
            tangency: Tangency::NONE,
            shape: Shape::Hidden,
        }
    }

    /// F and the case-specific quantities of §3 (φ_u and its sine and
    /// cosine, L). The fully visible case is one product, inlined; the
    /// partially visible ones are `compute_partial_area`.
    #[inline(always)]
    fn compute_area(&mut self, visibility: Visibility) {
        match visibility {
            Visibility::Hidden => {}
            Visibility::Full => {
                self.shape = Shape::Full;
                self.area = full_area(&self.trig);
            }
            Visibility::EllipseAndLune | Visibility::Lune => self.compute_partial_area(visibility),
        }
    }

    /// [`Cap::compute_area`] for a partially visible cap: φ_u, L and F (§3),
    /// a thin lune's by quadrature (§9).
    #[inline]
    fn compute_partial_area(&mut self, visibility: Visibility) {
        let Trig { cos_a, sin_b, .. } = self.trig;
        let sb = sin_b.abs();
        let axay = self.ellipse.semi_x * self.ellipse.semi_y;
        let cap = self;
        // P = sqrt(sin(α+β) sin(α−β)) = cos β · y_l (no cancellation).
        let p = (cap.trig.sin_sum.max(T::ZERO) * cap.trig.sin_diff.max(T::ZERO)).sqrt();
        let phi_x = p.atan2(cos_a);
        let phi_u = p.atan2(cos_a * sb);
        let mut tangency = Tangency {
            phi_u,
            phi_x,
            ..Tangency::NONE
        };
        let q = cos_a * sb;
        let h = p.hypot(q);
        if h > T::ZERO {
            tangency.sin_phi_u = p / h;
            tangency.cos_phi_u = q / h;
        }
        let seg_x = segment_area(phi_x);
        let seg_u = segment_area(phi_u);
        if visibility == Visibility::EllipseAndLune {
            tangency.half_lune = (T::HALF * (seg_x - axay * seg_u)).max(T::ZERO);
            cap.area = axay * (T::PI - seg_u) + seg_x;
            cap.tangency = tangency;
            cap.shape = Shape::EllipseAndLune;
        } else {
            let mut lune = LuneArea {
                method: LuneMethod::Closed,
                form: LuneForm::Rule,
            };
            let (f, method) = cap.lune_area(p, phi_x, phi_u, seg_x, seg_u);
            lune.method = method;
            // A thin lune: the tangent form where it is well conditioned
            // (no series to fit), else as before. (The form is built only
            // where f64 is hardware, §12.)
            let tangent = if method == LuneMethod::Closed || !F64_IN_HARDWARE {
                None
            } else {
                cap.tangent_lune_area(&tangency)
            };
            let f = if let Some((f, form)) = tangent {
                lune.method = LuneMethod::Tangent;
                lune.form = form;
                f
            } else if method == LuneMethod::Closed {
                f
            } else {
                let (half_area, series) = cap.fit_lune_series(&tangency);
                lune.form = series.map_or(LuneForm::Rule, LuneForm::Series);
                if method == LuneMethod::Quadrature {
                    T::TWO * half_area
                } else {
                    f
                }
            };
            cap.area = f.max(T::ZERO);
            tangency.half_lune = cap.area * T::HALF;
            cap.tangency = tangency;
            cap.shape = Shape::Lune(lune);
        }
    }

    /// Projected area of a lune-only cap, F = seg(x_l) − a_x a_y seg(u)
    /// (§3), by the best-conditioned of three evaluations (§9).
    fn lune_area(&self, p: T, phi_x: T, phi_u: T, seg_x: T, seg_u: T) -> (T, LuneMethod) {
        let Trig {
            cos_a,
            sin_b,
            cos_b,
            ..
        } = self.trig;
        let sb = sin_b.abs();
        let subtracted = self.ellipse.semi_x * self.ellipse.semi_y * seg_u;
        // Condition number of the difference, (S + T)/(S − T) ≤ C, i.e.
        // T ≤ S (C − 1)/(C + 1), with C = 4 in f32 and 64 in f64 (measured:
        // larger C lets the closed partial areas of the maps exceed 1e-6 and
        // 1e-13 of F).
        let c = if is_f32_class::<T>() {
            T::from_f64(4.0)
        } else if is_at_most_f64::<T>() {
            T::from_f64(64.0)
        } else {
            // Wider types (double-double, used as a truth by the lab).
            T::from_f64(1e12)
        };
        if subtracted * (c + T::ONE) <= seg_x * (c - T::ONE) {
            return (seg_x - subtracted, LuneMethod::Closed);
        }
        // Regrouped: 1 − sin²α |sin β| = (1 − |sin β|) + cos²α |sin β|, and
        // seg(u) − seg(x_l) = Δ − cos(φ_u + φ_x) sin Δ with Δ = φ_u − φ_x,
        // = (Δ − sin Δ) + 2 sin²((φ_u+φ_x)/2) sin Δ, where
        // tan Δ = P cos α (1 − |sin β|) / (cos²α |sin β| + P²).
        let one_minus_sb = cos_b * cos_b / (T::ONE + sb);
        let (tan_num, tan_den) = (p * cos_a * one_minus_sb, cos_a * cos_a * sb + p * p);
        if regrouping_cannot_pass(p, cos_a, tan_num, tan_den, subtracted) {
            return (T::ZERO, LuneMethod::Quadrature);
        }
        let t1 = one_minus_sb * seg_u;
        let t2 = cos_a * cos_a * sb * seg_u;
        let delta = tan_num.atan2(tan_den);
        let half_sum = ((phi_u + phi_x) * T::HALF).sin();
        let d = x_minus_sin(delta) + T::TWO * half_sum * half_sum * delta.sin();
        let kept = t1 + t2;
        // Condition number (kept + d)/(kept − d) ≤ 4 ⇔ d ≤ 0.6 kept.
        if d <= T::from_f64(0.6) * kept {
            return (kept - d, LuneMethod::Regrouped);
        }
        // The caller integrates (see `fit_lune_series`).
        (T::ZERO, LuneMethod::Quadrature)
    }

    /// Which part of the cap is visible (§1).
    #[inline]
    #[must_use]
    pub fn visibility(&self) -> Visibility {
        match self.shape {
            Shape::Hidden => Visibility::Hidden,
            Shape::Full => Visibility::Full,
            Shape::EllipseAndLune => Visibility::EllipseAndLune,
            Shape::Lune(_) => Visibility::Lune,
        }
    }

    /// The ellipse onto which the cap's boundary projects (§3).
    #[inline]
    #[must_use]
    pub fn ellipse(&self) -> Ellipse<T> {
        self.ellipse
    }

    /// The tangency point (x_l, y_l) with the unit circle, y_l ≥ 0, when the
    /// cap is partially visible (§3): x_l = cos α / cos β,
    /// y_l = sqrt(sin(α − β) sin(α + β)) / cos β. The other is (x_l, −y_l).
    #[inline]
    #[must_use]
    pub fn tangency(&self) -> Option<(T, T)> {
        match self.shape {
            Shape::Lune(_) | Shape::EllipseAndLune => {
                let cb = self.trig.cos_b.max(T::MIN_POSITIVE);
                let (ca, p) = (self.trig.cos_a, self.tangency_p());
                Some(((ca / cb).min(T::ONE), (p / cb).min(T::ONE)))
            }
            _ => None,
        }
    }

    /// Partly above and partly below the horizon (|β| < α, §1): a lune, or
    /// an ellipse and a lune.
    #[inline]
    #[must_use]
    pub fn is_partially_visible(&self) -> bool {
        matches!(self.shape, Shape::Lune(_) | Shape::EllipseAndLune)
    }

    /// Projected solid angle F of the visible part of the cap (§2, §3): the
    /// area of its projection onto the tangent plane. 0 for a hidden cap.
    #[inline]
    #[must_use]
    pub fn projected_solid_angle(&self) -> T {
        self.area
    }

    /// Solid angle of the whole cap, Ω = 2π(1 − cos α), with 1 − cos α
    /// formed without cancellation (2 sin²(α/2) or sin²α/(1 + cos α), §7).
    #[inline]
    #[must_use]
    pub fn solid_angle(&self) -> T {
        T::TAU * self.trig.vers_a
    }

    /// How the lune area was evaluated (for the lab's stability charts).
    #[inline]
    #[must_use]
    pub fn lune_method(&self) -> LuneMethod {
        match self.shape {
            Shape::Lune(lune) => lune.method,
            _ => LuneMethod::Closed,
        }
    }

    /// sin α and cos α.
    #[inline]
    #[must_use]
    pub fn sin_cos_alpha(&self) -> (T, T) {
        (self.trig.sin_a, self.trig.cos_a)
    }

    /// sin β and cos β.
    #[inline]
    #[must_use]
    pub fn sin_cos_beta(&self) -> (T, T) {
        (self.trig.sin_b, self.trig.cos_b)
    }

    /// 1 − cos α, without cancellation.
    #[inline]
    #[must_use]
    pub fn one_minus_cos_alpha(&self) -> T {
        self.trig.vers_a
    }

    /// The aperture α in radians.
    #[inline]
    #[must_use]
    pub fn alpha(&self) -> T {
        self.trig.alpha()
    }

    /// The cap centre c = (cos β, 0, sin β) in the local frame (§1).
    #[inline]
    #[must_use]
    pub fn centre(&self) -> Vec3<T> {
        Vec3::new(self.trig.cos_b, T::ZERO, self.trig.sin_b)
    }

    /// `true` when the unit direction ω (local frame) lies in the cap:
    /// 1 − ω·c = |ω − c|²/2 ≤ 1 − cos α (the §3 membership test, in the
    /// form without cancellation), accepting a slack so that every
    /// direction a sampler returns is accepted: |ω − c|² ≤ r² + 16 ε
    /// (r + r² + ε) with r² = 2 (1 − cos α), about 8 ε (1 + r) in distance
    /// (and ε² more for caps narrower than ε). Visibility (z ≥ 0) is not
    /// tested here.
    #[inline]
    #[must_use]
    pub fn contains(&self, omega: Vec3<T>) -> bool {
        let d = omega - self.centre();
        let d2 = d.dot(d);
        let two_v = T::TWO * self.trig.vers_a;
        let slack = T::from_f64(16.0) * T::EPSILON * (two_v.sqrt() + two_v + T::EPSILON);
        d2 <= two_v + slack
    }

    /// `true` when the unit direction ω is in the visible part of the cap:
    /// finite, z ≥ 0, [`Cap::contains`], and the cap not hidden.
    #[inline]
    #[must_use]
    pub fn contains_visible(&self, omega: Vec3<T>) -> bool {
        self.shape != Shape::Hidden
            && omega.is_finite()
            && omega.z >= T::ZERO
            && self.contains(omega)
    }

    /// Density of the projected maps at ω with respect to solid angle:
    /// cos θ / F inside the visible cap, 0 elsewhere (§2).
    #[inline]
    pub(crate) fn projected_map_pdf(&self, omega: Vec3<T>) -> T {
        if self.contains_visible(omega) {
            omega.z / self.area
        } else {
            T::ZERO
        }
    }

    /// Density of the projected maps with respect to projected solid angle:
    /// 1/F inside the visible cap, 0 elsewhere (§2).
    #[inline]
    pub(crate) fn projected_map_projected_pdf(&self, omega: Vec3<T>) -> T {
        if self.contains_visible(omega) {
            T::ONE / self.area
        } else {
            T::ZERO
        }
    }

    // ---- crate-internal accessors used by the maps ----

    #[inline]
    pub(crate) fn one_minus_xe(&self) -> T {
        self.one_minus_xe
    }
    /// A lune's partial-area form (§12); [`LuneForm::Rule`] for any other
    /// cap (the closed difference).
    #[inline(always)]
    pub(super) fn lune_form(&self) -> &LuneForm<T> {
        match &self.shape {
            Shape::Lune(lune) => &lune.form,
            _ => &LuneForm::Rule,
        }
    }
    /// φ_u = acos(cot α tan|β|) (§3; 0 unless partially visible).
    #[inline]
    pub(crate) fn phi_u(&self) -> T {
        self.tangency.phi_u
    }
    /// φ_x = atan2(P, cos α), the tangency point's polar angle on the unit
    /// circle (§3, §14; 0 unless partially visible).
    #[inline]
    pub(crate) fn phi_x(&self) -> T {
        self.tangency.phi_x
    }
    /// sin φ_u and cos φ_u (partially visible caps; (0, 1) otherwise).
    #[inline]
    pub(crate) fn sin_cos_phi_u(&self) -> (T, T) {
        (self.tangency.sin_phi_u, self.tangency.cos_phi_u)
    }
    /// P = sqrt(sin(α + β) sin(α − β)) = cos β · y_l (§3; 0 unless
    /// partially visible).
    #[inline]
    pub(crate) fn tangency_p(&self) -> T {
        (self.trig.sin_sum.max(T::ZERO) * self.trig.sin_diff.max(T::ZERO)).sqrt()
    }
    /// sin(α + β) (the kept, cancellation-free value).
    #[inline]
    pub(crate) fn sin_sum(&self) -> T {
        self.trig.sin_sum
    }
    #[inline]
    pub(crate) fn half_lune(&self) -> T {
        self.tangency.half_lune
    }
    #[inline]
    pub(crate) fn sin_diff(&self) -> T {
        self.trig.sin_diff
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::{regrouping_cannot_pass, Cap};
    use crate::special::x_minus_sin;

    /// `Cap::full_of_angles` is `Cap::from_angles` on every fully visible
    /// cap whose F is a normal number (β from α to π/2, α from 1e-6 to π/2,
    /// both precisions), and `None` on every other case: ellipse + lunes,
    /// lunes, hidden caps, caps whose F underflows and refused input.
    #[test]
    fn full_of_angles_is_from_angles_on_full_caps_only() {
        fn check<T: crate::Scalar>() {
            let t = T::from_f64;
            for i in 0..=40 {
                let a = 1e-6f64.powf(1.0 - f64::from(i) / 40.0) * core::f64::consts::FRAC_PI_2;
                for k in 0..=20 {
                    let rel = f64::from(k) / 20.0;
                    let (at, bt) = (
                        t(a),
                        t(a + (core::f64::consts::FRAC_PI_2 - a) * rel).min(T::FRAC_PI_2),
                    );
                    let full = Cap::full_of_angles(at, bt);
                    assert_eq!(
                        full,
                        Cap::from_angles(at, bt).ok(),
                        "{} ({a}, {rel})",
                        T::NAME
                    );
                    assert!(full.is_some(), "{} ({a}, {rel})", T::NAME);
                    for b in [0.5 * a, 0.0, -0.5 * a, -a, -1.5 * a] {
                        assert_eq!(
                            Cap::full_of_angles(at, t(b)),
                            None,
                            "{} ({a}, {b})",
                            T::NAME
                        );
                    }
                }
            }
            // F underflows (hidden, §9); refused input.
            let tiny = T::MIN_POSITIVE;
            for (a, b) in [
                (tiny, tiny),
                (tiny, T::ONE),
                (T::ZERO, T::ONE),
                (t(2.0), t(2.0)),
                (T::ONE, t(f64::NAN)),
            ] {
                assert_eq!(
                    Cap::full_of_angles(a, b),
                    None,
                    "{} ({a:?}, {b:?})",
                    T::NAME
                );
            }
        }
        check::<f32>();
        check::<f64>();
    }

    /// The kept φ_x is acos x_l, the tangency point's polar angle on the
    /// unit circle (§3, §14), against atan2(y_l, x_l) in f64 from the
    /// angles (x_l = cos α/cos β, y_l = sqrt(sin(α − β) sin(α + β))/cos β),
    /// within 4 ulps of the precision on partially visible caps of both
    /// kinds (thin lunes and caps near β = α included, where φ_x → 0), and
    /// 0 on fully visible and hidden caps.
    #[test]
    fn phi_x_is_the_tangency_points_polar_angle() {
        fn check<T: crate::Scalar>(eps: f64) {
            let mut worst = 0.0f64;
            for i in 0..=30 {
                let a = T::from_f64(1e-4f64.powf(1.0 - f64::from(i) / 30.0) * 1.5);
                for k in 1..40 {
                    let b = T::from_f64(a.to_f64() * (f64::from(k) / 20.0 - 1.0));
                    let cap = Cap::from_angles(a, b).unwrap();
                    let (a64, b64) = (a.to_f64(), b.to_f64());
                    let y = ((a64 - b64).sin() * (a64 + b64).sin()).sqrt() / b64.cos();
                    let truth = y.atan2(a64.cos() / b64.cos());
                    let err = (cap.phi_x().to_f64() - truth).abs() / (truth * eps);
                    assert!(err <= 4.0, "{} ({a64}, {b64}): {err} ulps", T::NAME);
                    worst = worst.max(err);
                }
                let a64 = a.to_f64();
                for b in [a64, (1.2 * a64).min(1.57), -a64, -(1.2 * a64).min(1.57)] {
                    let cap = Cap::from_angles(a, T::from_f64(b)).unwrap();
                    assert!(!cap.is_partially_visible());
                    assert_eq!(cap.phi_x(), T::ZERO, "{} ({a:?}, {b})", T::NAME);
                }
            }
            std::println!("{}: φ_x worst {worst:.2} ulps", T::NAME);
        }
        check::<f32>(f64::from(f32::EPSILON));
        check::<f64>(f64::EPSILON);
    }

    /// `Cap::full_of_sight` is `Cap::from_sight` on every fully visible cap
    /// of a sphere light or a distant light whose F is a normal number (the
    /// light's centre from the cap's rim up to the zenith, apertures from
    /// 1e-6 to π/2, both precisions), and `None` on every other case:
    /// ellipse + lunes, lunes, hidden caps and caps whose F underflows.
    #[test]
    fn full_of_sight_is_from_sight_on_full_caps_only() {
        use super::{Sight, Vec3, Visibility};
        fn check<T: crate::Scalar>() {
            let t = T::from_f64;
            let (o, up) = (
                Vec3::new(t(0.0), t(0.0), t(0.0)),
                Vec3::new(t(0.0), t(0.0), t(1.0)),
            );
            let (mut full, mut other) = (0, 0);
            for i in 0..=40 {
                let a = 1e-6f64.powf(1.0 - f64::from(i) / 40.0) * core::f64::consts::FRAC_PI_2;
                for k in -20..=20 {
                    // β from −1.5α to π/2 (the rim at β = α).
                    let b = if k < 0 {
                        1.5 * a * f64::from(k) / 20.0
                    } else {
                        a + (core::f64::consts::FRAC_PI_2 - a) * f64::from(k) / 20.0
                    };
                    let dir = Vec3::new(t(b.cos()), t(0.0), t(b.sin()));
                    let sights = [
                        Sight::of_sphere(o, up, dir * t(3.0), t(3.0 * a.sin())),
                        Sight::of_distant(up, dir, t(a)),
                    ];
                    for v in sights.into_iter().flatten() {
                        let cap = Cap::from_sight(&v);
                        let got = Cap::full_of_sight(&v);
                        if cap.visibility() == Visibility::Full {
                            assert_eq!(got, Some(cap), "{} (α {a}, β {b})", T::NAME);
                            full += 1;
                        } else {
                            assert_eq!(got, None, "{} (α {a}, β {b})", T::NAME);
                            other += 1;
                        }
                    }
                }
            }
            // F underflows (hidden, §9).
            let tiny = T::MIN_POSITIVE;
            let v = Sight::of_sphere(o, up, up * t(3.0), tiny).unwrap();
            assert_eq!(Cap::from_sight(&v).visibility(), Visibility::Hidden);
            assert_eq!(Cap::full_of_sight(&v), None);
            assert!(full > 500 && other > 500, "{full} {other}");
        }
        check::<f32>();
        check::<f64>();
    }

    /// `Cap::hidden()` is the cap `Cap::from_sin_cos(1, 0, −1, 0)` builds,
    /// field for field, in both precisions.
    #[test]
    fn hidden_is_the_cap_of_its_sines() {
        assert_eq!(
            Cap::<f32>::hidden(),
            Cap::from_sin_cos(1.0, 0.0, -1.0, 0.0).unwrap()
        );
        assert_eq!(
            Cap::<f64>::hidden(),
            Cap::from_sin_cos(1.0, 0.0, -1.0, 0.0).unwrap()
        );
    }

    /// The regrouped test's pre-check (§12) never rejects a lune the full
    /// test passes, and rejects almost every thin lune below α = 1, which
    /// is what it is for (the floor of 85 % fails a bound weakened by 2P
    /// in place of P²). The truth is the full test written out in f64 from
    /// the angles (Δ by its arctangent, the half-sum's sine), on lunes
    /// whose closed form fails in f32; the pre-check runs on the f32
    /// rounding of its inputs.
    #[test]
    fn regrouping_pre_check_is_sound_and_decisive() {
        let (mut passes, mut small, mut small_skipped) = (0, 0, 0);
        for i in 0..200 {
            let a = 0.005 + 1.565 * f64::from(i) / 199.0;
            for k in 0..120 {
                let b = -a * (1.0 - 10f64.powf(-7.0 * f64::from(k) / 119.0));
                let (sa, ca, sb, cb) = (a.sin(), a.cos(), b.sin().abs(), b.cos());
                let p = ((a + b).sin() * (a - b).sin()).sqrt();
                let (phi_x, phi_u) = (p.atan2(ca), p.atan2(ca * sb));
                let seg = |phi: f64| phi - phi.sin() * phi.cos();
                let subtracted = sa * sa * sb * seg(phi_u);
                if subtracted <= 0.6 * seg(phi_x) {
                    continue;
                }
                let one_minus_sb = cb * cb / (1.0 + sb);
                let (num, den) = (p * ca * one_minus_sb, ca * ca * sb + p * p);
                let delta = num.atan2(den);
                let half_sum = ((phi_u + phi_x) * 0.5).sin();
                let d = x_minus_sin(delta) + 2.0 * half_sum * half_sum * delta.sin();
                let kept = (1.0 - sa * sa * sb) * seg(phi_u);
                let skipped = regrouping_cannot_pass(
                    p as f32,
                    ca as f32,
                    num as f32,
                    den as f32,
                    subtracted as f32,
                );
                if d <= 0.6 * kept {
                    passes += 1;
                    assert!(!skipped, "α = {a}, β = {b}: skipped a lune the test passes");
                }
                if a < 1.0 {
                    small += 1;
                    small_skipped += usize::from(skipped);
                }
            }
        }
        assert!(passes >= 100, "only {passes} lunes pass the full test");
        assert!(
            small_skipped * 100 >= small * 85,
            "{small_skipped} of {small} thin lunes below α = 1 skipped"
        );
    }
}
