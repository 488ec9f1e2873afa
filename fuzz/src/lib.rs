//! Shared input decoding and contract checks for the fuzz targets.
//!
//! Inputs are decoded so that the special values are reached often: each
//! number is chosen by a selector byte among ±0, subnormals, ±∞, NaN, 1,
//! π/2 and its neighbours, values within a few ulps of the case boundaries
//! (β = ±α, β = 0), of the ends of [0, 1] for s and t, or raw bits.

use projcap::{
    AutoMap, Cap, CapError, ConeSampler, CutDiskMap, ParallelMap, RadialMap, Sampler, Scalar, Vec3,
    Visibility,
};

/// A reader of fuzz bytes.
pub struct Bytes<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Self { data, pos: 0 }
    }
    pub fn byte(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }
    pub fn u64(&mut self) -> u64 {
        let mut v = 0u64;
        for _ in 0..8 {
            v = (v << 8) | self.byte() as u64;
        }
        v
    }
    /// Uniform-ish in [0, 1] from 8 bytes.
    pub fn unit(&mut self) -> f64 {
        (self.u64() >> 11) as f64 / ((1u64 << 53) - 1) as f64
    }
}

/// A precision the fuzz targets run in.
pub trait Precision: Scalar {
    /// Reinterprets raw bits.
    fn from_bits64(bits: u64) -> Self;
    /// The next representable number towards +∞ (`k` steps, k may be < 0).
    fn ulps(self, k: i32) -> Self;
    fn subnormal() -> Self;
    fn infinity() -> Self;
    fn nan() -> Self;
}

macro_rules! impl_precision {
    ($t:ty, $bits:ty) => {
        impl Precision for $t {
            fn from_bits64(bits: u64) -> Self {
                <$t>::from_bits(bits as $bits)
            }
            fn ulps(self, k: i32) -> Self {
                if !self.is_finite() {
                    return self;
                }
                let mut v = self;
                for _ in 0..k.unsigned_abs() {
                    v = if k > 0 { v.next_up() } else { v.next_down() };
                }
                v
            }
            fn subnormal() -> Self {
                <$t>::from_bits(3)
            }
            fn infinity() -> Self {
                <$t>::INFINITY
            }
            fn nan() -> Self {
                <$t>::NAN
            }
        }
    };
}
impl_precision!(f32, u32);
impl_precision!(f64, u64);

/// A number that hits the special values often; `near` are values whose
/// neighbourhood matters (case boundaries, ends of ranges).
pub fn number<T: Precision>(b: &mut Bytes, near: &[T]) -> T {
    let sel = b.byte();
    let k = (b.byte() % 9) as i32 - 4;
    match sel % 16 {
        0 => T::ZERO,
        1 => -T::ZERO,
        2 => T::subnormal(),
        3 => -T::subnormal(),
        4 => T::infinity(),
        5 => -T::infinity(),
        6 => T::nan(),
        7 => T::FRAC_PI_2.ulps(k),
        8 | 9 | 10 if !near.is_empty() => near[(b.byte() as usize) % near.len()].ulps(k),
        11 => T::from_bits64(b.u64()),
        _ => T::from_f64(b.unit()),
    }
}

/// An aperture and elevation, often near the case boundaries.
pub fn angles<T: Precision>(b: &mut Bytes) -> (T, T) {
    let mut alpha = number::<T>(
        b,
        &[
            T::from_f64(1e-4),
            T::from_f64(0.00465),
            T::ONE,
            T::FRAC_PI_2,
        ],
    );
    if b.byte() % 2 == 0 && alpha.is_finite() {
        alpha =
            T::from_f64(b.unit() * core::f64::consts::FRAC_PI_2).max(alpha.abs().min(T::FRAC_PI_2));
    }
    let beta = number::<T>(
        b,
        &[
            alpha,
            -alpha,
            T::ZERO,
            T::from_f64(0.5) * alpha,
            -T::from_f64(0.5) * alpha,
        ],
    );
    let beta = if b.byte() % 3 == 0 && beta.is_finite() && alpha.is_finite() {
        // A thin lune: β = −(α − δ) with δ = α·2^(−k).
        let d = alpha * T::from_f64(2f64.powi(-((b.byte() % 40) as i32)));
        -(alpha - d)
    } else {
        beta
    };
    (alpha, beta)
}

/// The documented error of `Cap::from_angles`, computed independently.
pub fn expected_angle_error<T: Scalar>(alpha: T, beta: T) -> Option<CapError> {
    if !alpha.is_finite() || !beta.is_finite() {
        Some(CapError::NotFinite)
    } else if !(alpha > T::ZERO && alpha <= T::FRAC_PI_2) {
        Some(CapError::ApertureOutOfRange)
    } else if !(beta.abs() <= T::FRAC_PI_2) {
        Some(CapError::ElevationOutOfRange)
    } else {
        None
    }
}

/// Checks the geometry a cap exposes.
pub fn check_cap<T: Scalar>(cap: &Cap<T>) {
    let f = cap.projected_solid_angle();
    assert!(f.is_finite() && f >= T::ZERO, "F = {f:?}");
    // F ≤ π sin²α ≤ π, up to the 4-ulp slack of unit length that
    // `from_sin_cos` accepts without renormalising (s² + c² ≤ 1 + 8 ε).
    let slack = 1.0 + 16.0 * T::EPSILON.to_f64();
    assert!(
        f.to_f64() <= core::f64::consts::PI * slack,
        "F = {f:?} above π"
    );
    let omega = cap.solid_angle();
    // Ω = 2π(1 − cos α) may underflow to 0 for subnormal α; never NaN or < 0.
    assert!(omega.is_finite() && omega >= T::ZERO, "Ω = {omega:?}");
    let e = cap.ellipse();
    assert!(e.centre_x.is_finite() && e.semi_x.is_finite() && e.semi_y.is_finite());
    if let Some((x, y)) = cap.tangency() {
        assert!(x.is_finite() && y.is_finite() && x >= T::ZERO && y >= T::ZERO);
    }
    assert_eq!(
        cap.visibility() == Visibility::Hidden,
        f == T::ZERO || cap.visibility() == Visibility::Hidden
    );
}

/// The §3 membership test in f64: x cos β + z sin β ≥ cos α − tol, z ≥ 0.
///
/// Tolerance 16 ε of the precision: every component of a returned unit
/// direction is within a few ulps (≤ 4 ε) of the exact point in the cap,
/// which moves the dot product with the unit cap centre by at most
/// 3 · 4 ε; 16 ε adds a margin for the rounding of sin β and cos β.
/// `what` names the sampler and its input in the panic's message, with the
/// cap.
pub fn check_in_cap<T: Scalar>(cap: &Cap<T>, d: Vec3<T>, projected: bool, what: &str) {
    let (_, ca) = cap.sin_cos_alpha();
    let (sb, cb) = cap.sin_cos_beta();
    let sines = (ca.to_f64(), sb.to_f64(), cb.to_f64());
    let d64 = projcap_testkit::to_f64(d);
    if let Err(e) = projcap_testkit::check_direction(sines, d64, T::EPSILON.to_f64(), projected) {
        panic!("{e} ({what}, {cap:?})");
    }
}

/// The sampler a name stands for, for the cap (`None` for the cut-disk map
/// of a lune, which has none, §20).
pub fn named<T: Scalar>(cap: Cap<T>, name: &str) -> Option<Box<dyn Sampler<T>>> {
    Some(match name {
        "parallel" => Box::new(ParallelMap::new(cap)),
        "radial" => Box::new(RadialMap::new(cap)),
        "radial-single" => Box::new(RadialMap::for_single_sample(cap)),
        "radial-many" => Box::new(RadialMap::for_many_samples(cap)),
        "cut-disk" => Box::new(CutDiskMap::new(cap)?),
        "auto" => Box::new(AutoMap::new(cap)),
        _ => Box::new(ConeSampler::new(cap)),
    })
}

/// The samplers of `which` (0 parallel, 1 radial, 2 cone): each map with
/// every set-up it offers (the radial map's `new`, `for_single_sample` and
/// `for_many_samples`), with the radial map the cut-disk map where the cap
/// has one (§20), and `AutoMap` where it chooses one of them.
pub fn samplers<T: Scalar>(cap: Cap<T>, which: u8) -> Vec<(&'static str, Box<dyn Sampler<T>>)> {
    // `AutoMap` is judged with the maps it chooses from for this cap
    // (§19): the parallel map's on a lune, else the radial or cut-disk map.
    let lune = cap.visibility() == Visibility::Lune;
    let kind = which % 3;
    let names: &[&'static str] = match kind {
        0 if lune => &["parallel", "auto"],
        0 => &["parallel"],
        1 if lune => &["radial", "radial-single", "radial-many"],
        1 => &["radial", "radial-single", "radial-many", "cut-disk", "auto"],
        _ => &["cone"],
    };
    names
        .iter()
        .filter_map(|&name| named(cap, name).map(|m| (name, m)))
        .collect()
}

/// Sample one map at (s, t), with each of its set-ups, and check the whole
/// contract.
pub fn check_map<T: Scalar>(cap: Cap<T>, which: u8, u: [T; 2]) {
    for (name, sampler) in samplers(cap, which) {
        check_sampler(&cap, name, sampler.as_ref(), u);
        check_batch(name, sampler.as_ref(), u);
    }
}

/// `sample_batch` of 17 points spread from (s, t) over the square (one
/// batch of 16 and a remainder of one) is `sample` of each, bit for bit
/// (§18).
fn check_batch<T: Scalar>(name: &str, sampler: &dyn Sampler<T>, u: [T; 2]) {
    let (s0, t0) = (u[0].to_f64(), u[1].to_f64());
    let mut us = [[T::ZERO; 2]; 17];
    for (i, p) in us.iter_mut().enumerate() {
        // The input first, then a golden-ratio walk from it.
        let k = i as f64;
        let wrap = |x: f64| if x.is_finite() { x - x.floor() } else { x };
        *p = if i == 0 {
            u
        } else {
            [
                T::from_f64(wrap(s0 + 0.618_033_988_749_894_9 * k)),
                T::from_f64(wrap(t0 + 0.754_877_666_246_692_7 * k)),
            ]
        };
    }
    let mut out = [None; 17];
    assert_eq!(
        sampler.sample_batch(&us, &mut out),
        17,
        "{name}: batch count"
    );
    for (i, (&p, got)) in us.iter().zip(&out).enumerate() {
        let want = sampler.sample(p);
        let bits = |x: &Option<projcap::Sample<T>>| {
            x.map(|x| {
                (
                    projcap_testkit::to_f64(x.direction).map(f64::to_bits),
                    x.iterations,
                    x.converged,
                )
            })
        };
        assert_eq!(bits(got), bits(&want), "{name}: batch point {i} at {p:?}");
    }
}

/// [`check_map`] for one sampler.
fn check_sampler<T: Scalar>(cap: &Cap<T>, name: &str, sampler: &dyn Sampler<T>, u: [T; 2]) {
    let projected = name != "cone";
    let Some(s) = sampler.sample(u) else {
        assert!(
            projected && cap.visibility() == Visibility::Hidden,
            "{name}: None for a visible cap"
        );
        return;
    };
    assert!(!(projected && cap.visibility() == Visibility::Hidden));
    assert!(
        s.iterations <= T::MAX_ROOT_ITERATIONS,
        "{name}: {} iterations",
        s.iterations
    );
    check_in_cap(cap, s.direction, projected, &format!("{name} at {u:?}"));
    let pdf = sampler.pdf(s.direction);
    assert!(pdf.is_finite() && pdf >= T::ZERO, "{name}: pdf {pdf:?}");
    let inv = sampler
        .invert(s.direction)
        .expect("finite direction of a visible cap");
    for v in inv {
        assert!(v >= T::ZERO && v <= T::ONE, "{name}: invert gave {inv:?}");
    }
}

/// Invert an arbitrary direction: no panic, (s, t) in [0, 1]² or `None` for
/// non-finite input or a hidden cap.
pub fn check_invert<T: Scalar>(cap: Cap<T>, which: u8, d: Vec3<T>) {
    for (_, sampler) in samplers(cap, which) {
        check_invert_one(&cap, which, sampler.as_ref(), d);
    }
}

/// [`check_invert`] for one sampler.
fn check_invert_one<T: Scalar>(cap: &Cap<T>, which: u8, sampler: &dyn Sampler<T>, d: Vec3<T>) {
    let pdf = sampler.pdf(d);
    assert!(pdf.is_finite() && pdf >= T::ZERO, "pdf {pdf:?} at {d:?}");
    match sampler.invert(d) {
        Some(st) => {
            assert!(d.is_finite());
            for v in st {
                assert!(v >= T::ZERO && v <= T::ONE, "invert gave {st:?} for {d:?}");
            }
        }
        None => {
            assert!(!d.is_finite() || (which % 3 != 2 && cap.visibility() == Visibility::Hidden))
        }
    }
}

/// Sample coordinates, often at or just outside the ends of [0, 1].
pub fn unit_pair<T: Precision>(b: &mut Bytes) -> [T; 2] {
    let near = [T::ZERO, T::ONE, T::HALF];
    [number::<T>(b, &near), number::<T>(b, &near)]
}

/// The whole body of the three sampler targets: decode a cap and (s, t) in
/// f32, then in f64, and check sampler `which` (0 parallel, 1 radial, 2 cone).
pub fn fuzz_map(data: &[u8], which: u8) {
    let mut b = Bytes::new(data);
    let (a, be) = angles::<f32>(&mut b);
    let u = unit_pair::<f32>(&mut b);
    if let Ok(cap) = Cap::from_angles(a, be) {
        check_map(cap, which, u);
    }
    let (a, be) = angles::<f64>(&mut b);
    let u = unit_pair::<f64>(&mut b);
    if let Ok(cap) = Cap::from_angles(a, be) {
        check_map(cap, which, u);
    }
}

/// The differential check: a cap and (s, t) sampled in f32 and judged by the
/// f64 map (the independent higher-precision evaluation of the same
/// formulas), for `which` = 0 (parallel) or 1 (radial, with the cut-disk map
/// and `AutoMap` where the cap has them): each f32 sampler by its own map in f64.
///
/// The documented f32 bounds (README, docs/accuracy.md): F within 4e-6
/// relative (the stability grid's worst is 8.5e-7); the f32 sample's (s, t),
/// recovered by the f64 inverse, within 4e-6 of the input plus what the f32
/// direction and the f32 cap's rounding can resolve there; the f32 inverse
/// of that direction within the same bound of the f64 one
/// ([`projcap_testkit::f32_against_f64`] has the bound and where it is
/// judged).
pub fn check_f32_against_f64(alpha: f32, beta: f32, which: u8, u: [f32; 2]) {
    let (Ok(c32), Ok(c64)) = (
        Cap::<f32>::from_angles(alpha, beta),
        Cap::<f64>::from_angles(alpha as f64, beta as f64),
    ) else {
        return;
    };
    let (f32_area, f64_area) = (
        c32.projected_solid_angle() as f64,
        c64.projected_solid_angle(),
    );
    if c32.visibility() == Visibility::Hidden {
        // Only where F underflows in f32.
        assert!(
            c64.visibility() == Visibility::Hidden || f64_area < 1e-36,
            "f32 hidden, f64 F = {f64_area:e} (α={alpha:e} β={beta:e})"
        );
        return;
    }
    assert!(
        (f32_area / f64_area - 1.0).abs() <= 4e-6,
        "F {f32_area:e} against {f64_area:e} (α={alpha:e} β={beta:e})"
    );
    // Every f32 set-up of the map against the f64 map of its kind (the
    // radial map's set-ups against `RadialMap::new`, the others against
    // themselves in f64).
    // The f64 map of the f32 cap's own sines and cosines: what their
    // rounding alone moves (s, t) by.
    let (sa, ca) = c32.sin_cos_alpha();
    let (sb, cb) = c32.sin_cos_beta();
    let rounded = Cap::<f64>::from_sin_cos(sa as f64, ca as f64, sb as f64, cb as f64)
        .ok()
        .filter(|c| c.visibility() == c32.visibility());
    for (name, m32) in samplers(c32, which % 2) {
        let kind = if name.starts_with("radial") { "radial" } else { name };
        let m64 = named(c64, kind).expect("the same case in f64");
        let m64_rounded = rounded.and_then(|c| named(c, kind));
        check_f32_sampler(
            alpha,
            beta,
            &c64,
            m32.as_ref(),
            m64.as_ref(),
            m64_rounded.as_deref(),
            u,
        );
    }
}

/// [`check_f32_against_f64`] for one f32 sampler: the testkit's
/// [`projcap_testkit::f32_against_f64`], which panics here with its finding.
fn check_f32_sampler(
    alpha: f32,
    beta: f32,
    c64: &Cap<f64>,
    m32: &dyn Sampler<f32>,
    m64: &dyn Sampler<f64>,
    m64_rounded: Option<&dyn Sampler<f64>>,
    u: [f32; 2],
) {
    let sin_alpha = c64.sin_cos_alpha().0;
    if let Err(e) = projcap_testkit::f32_against_f64(m32, m64, m64_rounded, sin_alpha, u) {
        panic!("{e} (α={alpha:e} β={beta:e})");
    }
}
