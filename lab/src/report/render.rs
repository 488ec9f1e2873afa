//! The report's renders: minimal scenes of diffuse surfaces lit by a sphere
//! light and a sun-sized distant light, direct lighting only. They model no
//! more than the question "which sampler, at equal time?" needs:
//!
//! - **Identical primary rays.** One primary ray per pixel centre, traced
//!   once per scene ([`View`]); every run shades the same points.
//! - **Identical random streams.** Each light of each shading point draws its
//!   (s, t) from its own stream, seeded by (run seed, pixel, light), the same
//!   for every sampler and for both stratifications ([`light_points`]), so
//!   runs differ in the sampler (or the stratification) alone, and the
//!   strata of one light never depend on another light.
//! - **Pixel classes from geometry.** A point is *unoccluded* when no
//!   surface can block any light ([`Scene::surely_unoccluded`]); its exact
//!   value is Σ F·Le·ρ/π. The complement is the *penumbra* class (it
//!   includes umbra and every point that merely may be shadowed).
//! - **Cost without the toy's cheap rays.** [`time_shading`] measures, per
//!   shading point, the sampler's own work (set-up and samples) and the
//!   scene's shadow rays apart, so that the report can add a modelled
//!   production ray cost.
//! - **Samples drawn as a renderer draws an n × n set**: a light's points
//!   16 at a time through `Sampler::sample_batch` (bit for bit `sample`'s,
//!   so the images do not depend on it; the timings see the batch).
//!
//! f32 throughout, as a renderer would.

use crate::query::MapKind;
use projcap::stratified::{jittered, SplitMix64};
use projcap::{AutoMap, Cap, ConeSampler, Frame, ParallelMap, RadialMap, Sampler, Vec3};
use std::hint::black_box;
use std::time::Instant;

type V = Vec3<f32>;

#[derive(Clone, Copy)]
struct Sphere {
    centre: V,
    radius: f32,
}

impl Sphere {
    /// Nearest hit distance t > t_min along o + t d (d unit), if any.
    fn hit(&self, o: V, d: V, t_min: f32) -> Option<f32> {
        let oc = o - self.centre;
        let b = oc.dot(d);
        let c = oc.dot(oc) - self.radius * self.radius;
        let disc = b * b - c;
        if disc < 0.0 {
            return None;
        }
        let q = disc.sqrt();
        [-b - q, -b + q].into_iter().find(|&t| t > t_min)
    }

    /// Direction to the centre from `p` and the angular radius there.
    fn cone_from(&self, p: V) -> (V, f32) {
        let v = self.centre - p;
        let d = v.length();
        (v * (1.0 / d), (self.radius / d).min(1.0).asin())
    }
}

/// A light of the scene.
#[derive(Clone, Copy)]
enum Light {
    /// A sphere of constant radiance.
    Sphere { sphere: Sphere, radiance: f32 },
    /// A distant light: direction towards it, angular radius, radiance.
    Distant {
        direction: V,
        angular_radius: f32,
        radiance: f32,
    },
}

impl Light {
    fn radiance(&self) -> f32 {
        match *self {
            Light::Sphere { radiance, .. } | Light::Distant { radiance, .. } => radiance,
        }
    }

    fn cap(&self, p: V, n: V) -> Option<(Cap<f32>, Frame<f32>)> {
        match *self {
            Light::Sphere { sphere, .. } => Cap::from_sphere(p, n, sphere.centre, sphere.radius),
            Light::Distant {
                direction,
                angular_radius,
                ..
            } => Cap::from_distant(n, direction, angular_radius),
        }
        .ok()
    }

    /// Direction to the light's centre from `p` and its angular radius.
    fn cone_from(&self, p: V) -> (V, f32) {
        match *self {
            Light::Sphere { sphere, .. } => sphere.cone_from(p),
            Light::Distant {
                direction,
                angular_radius,
                ..
            } => (direction, angular_radius),
        }
    }

    /// How far a shadow ray from `p` along `w` travels to reach the light
    /// (∞ for a distant light, or when rounding misses the sphere's rim).
    fn distance(&self, p: V, w: V) -> f32 {
        match *self {
            Light::Sphere { sphere, .. } => sphere.hit(p, w, 0.0).unwrap_or(f32::INFINITY),
            Light::Distant { .. } => f32::INFINITY,
        }
    }

    /// F·Le at an unoccluded point, in f64.
    fn exact_unoccluded(&self, p: V, n: V) -> f64 {
        let w = |v: V| Vec3::new(v.x as f64, v.y as f64, v.z as f64);
        let cap = match *self {
            Light::Sphere { sphere, .. } => {
                Cap::<f64>::from_sphere(w(p), w(n), w(sphere.centre), sphere.radius as f64)
            }
            Light::Distant {
                direction,
                angular_radius,
                ..
            } => Cap::<f64>::from_distant(w(n), w(direction), angular_radius as f64),
        };
        cap.map_or(0.0, |(c, _)| c.projected_solid_angle()) * self.radiance() as f64
    }
}

/// A sampler built for a light seen from a shading point, as a renderer
/// builds it for `samples` samples of it: the maps through [`Cap`] (the
/// radial map with its one-sample set-up below eight samples, where that is
/// the cheaper), the cone through its own constructors (which skip the
/// projected geometry it does not use).
trait FromLight: Sampler<f32> + Sized {
    fn from_light(light: &Light, p: V, n: V, samples: usize) -> Option<(Self, Frame<f32>)>;
}

impl FromLight for ParallelMap<f32> {
    fn from_light(light: &Light, p: V, n: V, _samples: usize) -> Option<(Self, Frame<f32>)> {
        light.cap(p, n).map(|(c, f)| (ParallelMap::new(c), f))
    }
}

impl FromLight for RadialMap<f32> {
    fn from_light(light: &Light, p: V, n: V, samples: usize) -> Option<(Self, Frame<f32>)> {
        light.cap(p, n).map(|(c, f)| {
            let map = if samples < 8 {
                RadialMap::for_single_sample(c)
            } else {
                RadialMap::new(c)
            };
            (map, f)
        })
    }
}

impl FromLight for AutoMap<f32> {
    fn from_light(light: &Light, p: V, n: V, _samples: usize) -> Option<(Self, Frame<f32>)> {
        light.cap(p, n).map(|(c, f)| (AutoMap::new(c), f))
    }
}

impl FromLight for ConeSampler<f32> {
    fn from_light(light: &Light, p: V, n: V, _samples: usize) -> Option<(Self, Frame<f32>)> {
        match *light {
            Light::Sphere { sphere, .. } => {
                ConeSampler::from_sphere(p, n, sphere.centre, sphere.radius)
            }
            Light::Distant {
                direction,
                angular_radius,
                ..
            } => ConeSampler::from_distant(n, direction, angular_radius),
        }
        .ok()
    }
}

/// `$body` with `$S` bound to the sampler type of `$kind`.
macro_rules! with_kind {
    ($kind:expr, $S:ident => $body:expr) => {
        match $kind {
            MapKind::Parallel => {
                type $S = ParallelMap<f32>;
                $body
            }
            MapKind::Radial => {
                type $S = RadialMap<f32>;
                $body
            }
            MapKind::Auto => {
                type $S = AutoMap<f32>;
                $body
            }
            MapKind::Cone => {
                type $S = ConeSampler<f32>;
                $body
            }
        }
    };
}

/// Which surface a shading point is on.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Surface {
    /// The ground plane z = 0.
    Ground,
    /// The occluder sphere.
    Occluder,
}

/// Pixel classes of the report (from geometry, not from the error).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Class {
    /// No surface can block any light: the exact value is known.
    Unoccluded,
    /// Everything else: some light may be blocked (penumbra or umbra).
    Penumbra,
    /// Every shaded pixel.
    All,
}

impl Class {
    pub const EACH: [Class; 3] = [Class::Unoccluded, Class::Penumbra, Class::All];

    pub fn name(self) -> &'static str {
        match self {
            Class::Unoccluded => "unoccluded",
            Class::Penumbra => "penumbra",
            Class::All => "all",
        }
    }

    /// Whether a point of geometric class `unoccluded` belongs to `self`.
    pub fn holds(self, unoccluded: bool) -> bool {
        match self {
            Class::Unoccluded => unoccluded,
            Class::Penumbra => !unoccluded,
            Class::All => true,
        }
    }
}

/// How the (s, t) of one light are drawn.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Stratification {
    /// One jittered point per cell of an m × m grid.
    Stratified,
    /// m² independent uniform points.
    Independent,
}

impl Stratification {
    pub const EACH: [Stratification; 2] = [Stratification::Stratified, Stratification::Independent];

    pub fn name(self) -> &'static str {
        match self {
            Stratification::Stratified => "stratified",
            Stratification::Independent => "independent",
        }
    }
}

/// The m² points (s, t) of one light at one shading point. Both
/// stratifications draw the same two uniform numbers per point from `rng`
/// (s, then t): stratified points are those numbers moved into their cell.
pub fn light_points(
    m: usize,
    stratification: Stratification,
    rng: &mut SplitMix64,
    mut f: impl FnMut([f32; 2]),
) {
    match stratification {
        Stratification::Stratified => jittered(m, || rng.uniform_f32()).for_each(f),
        Stratification::Independent => {
            for _ in 0..m * m {
                let s = rng.uniform_f32();
                f([s, rng.uniform_f32()]);
            }
        }
    }
}

/// The random stream of light `light` at pixel `pixel` in a run of `seed`.
fn stream(seed: u64, pixel: usize, light: usize) -> SplitMix64 {
    let key = (pixel as u64) << 2 | light as u64;
    SplitMix64(seed ^ (key + 1).wrapping_mul(0xD1B5_4A32_D192_ED03))
}

/// One shading point: a primary ray's first hit on a diffuse surface.
#[derive(Clone, Copy)]
pub struct ShadingPoint {
    /// Index of its pixel, row-major.
    pub pixel: usize,
    /// The hit point moved 2e-4 along the normal (shadow rays start here).
    p: V,
    n: V,
    surface: Surface,
    /// Geometric class: no surface can block any light.
    pub unoccluded: bool,
    /// Σ F·Le·ρ/π in f64: the exact value when unoccluded.
    pub exact: f64,
}

/// The shading points of a scene seen through its camera.
pub struct View {
    pub width: usize,
    pub height: usize,
    pub points: Vec<ShadingPoint>,
}

impl View {
    /// Indices into `points` of the class.
    pub fn class(&self, class: Class) -> Vec<usize> {
        (0..self.points.len())
            .filter(|&i| class.holds(self.points[i].unoccluded))
            .collect()
    }
}

/// A scene of the report.
pub struct Scene {
    /// Short name, used in file names and records.
    pub name: &'static str,
    /// One sentence for the report.
    pub description: &'static str,
    occluder: Sphere,
    lights: [Light; 2],
    albedo: f32,
    eye: V,
    forward: V,
    right: V,
    up: V,
}

/// A primary ray's hit on a diffuse surface: point, normal, surface.
type Hit = (V, V, Surface);

/// How a shadow ray ended.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Ray {
    /// It reached the light.
    Visible,
    /// The ground plane is in the way.
    BlockedByGround,
    /// The occluder sphere is in the way.
    BlockedByOccluder,
}

/// The result of shading one point: the estimate, and the shadow rays traced.
#[derive(Clone, Copy, Default)]
pub struct Shade {
    pub value: f32,
    pub rays: u32,
}

impl Scene {
    fn with_camera(
        name: &'static str,
        description: &'static str,
        occluder: Sphere,
        lights: [Light; 2],
        eye: V,
        target: V,
    ) -> Self {
        let forward = (target - eye).normalized().expect("non-zero");
        let right = forward
            .cross(V::new(0.0, 0.0, 1.0))
            .normalized()
            .expect("non-zero");
        Scene {
            name,
            description,
            occluder,
            lights,
            albedo: 0.7,
            eye,
            forward,
            right,
            up: right.cross(forward),
        }
    }

    /// The hard scene: the sphere light is cut by the ground (ground points
    /// see lunes), a sun-sized light sits 0.004 rad above the horizon (a
    /// thin lune, partly hidden by the ground from the occluder), and an
    /// occluder shadows much of the ground.
    pub fn lune() -> Self {
        let elev: f32 = 0.004;
        Scene::with_camera(
            "lune",
            "a sphere light cut by the ground plane (ground points see lunes), a sun-sized light (angular radius 0.00465) 0.004 rad above the horizon, and an occluder sphere whose shadows cover much of the ground",
            Sphere {
                centre: V::new(-0.9, 0.4, 0.55),
                radius: 0.55,
            },
            [
                Light::Sphere {
                    sphere: Sphere {
                        centre: V::new(1.0, 0.9, 0.2),
                        radius: 0.5,
                    },
                    radiance: 3.0,
                },
                Light::Distant {
                    direction: V::new(-0.9 * elev.cos(), -0.43 * elev.cos(), elev.sin())
                        .normalized()
                        .expect("non-zero"),
                    angular_radius: 0.00465,
                    radiance: 3.0e6,
                },
            ],
            V::new(0.0, -5.0, 1.7),
            V::new(0.2, 0.6, 0.2),
        )
    }

    /// The common scene: a sphere light above the ground (not cut by it), a
    /// sun-sized light 35° high, and a small occluder near a corner, so that
    /// most of the image is unoccluded.
    pub fn open() -> Self {
        let elev: f32 = 0.61;
        Scene::with_camera(
            "open",
            "a sphere light hanging above the ground (no lune on the ground), a sun-sized light 35° above the horizon, and a small occluder near a corner: most pixels are unoccluded",
            Sphere {
                centre: V::new(-1.7, 1.6, 0.3),
                radius: 0.3,
            },
            [
                Light::Sphere {
                    sphere: Sphere {
                        centre: V::new(0.6, 0.7, 1.0),
                        radius: 0.45,
                    },
                    radiance: 3.0,
                },
                Light::Distant {
                    direction: V::new(0.5 * elev.cos(), 0.87 * elev.cos(), elev.sin())
                        .normalized()
                        .expect("non-zero"),
                    angular_radius: 0.00465,
                    radiance: 2.0e4,
                },
            ],
            V::new(0.0, -5.0, 2.2),
            V::new(0.0, 0.6, 0.0),
        )
    }

    /// First hit of a primary ray on a diffuse surface (`None` for the sky
    /// and for the sphere light, which the report shows as emitters).
    fn trace(&self, o: V, d: V) -> Option<(V, V, Surface)> {
        let mut best: Option<(f32, Option<Hit>)> = None;
        if d.z < 0.0 {
            let t = -o.z / d.z;
            best = Some((t, Some((o + d * t, V::new(0.0, 0.0, 1.0), Surface::Ground))));
        }
        if let Some(t) = self.occluder.hit(o, d, 1e-4) {
            if best.map_or(true, |b| t < b.0) {
                let p = o + d * t;
                let n = (p - self.occluder.centre) * (1.0 / self.occluder.radius);
                best = Some((t, Some((p, n, Surface::Occluder))));
            }
        }
        for light in &self.lights {
            if let Light::Sphere { sphere, .. } = light {
                if let Some(t) = sphere.hit(o, d, 1e-4) {
                    if best.map_or(true, |b| t < b.0) {
                        best = Some((t, None));
                    }
                }
            }
        }
        best.and_then(|b| b.1)
    }

    /// The shading points of a `width × height` image.
    pub fn view(&self, width: usize, height: usize) -> View {
        let mut points = Vec::new();
        for y in 0..height {
            for x in 0..width {
                let fx = ((x as f32 + 0.5) / width as f32 * 2.0 - 1.0) * 0.42 * width as f32
                    / height as f32;
                let fy = (1.0 - (y as f32 + 0.5) / height as f32 * 2.0) * 0.42;
                let d = (self.forward + self.right * fx + self.up * fy)
                    .normalized()
                    .expect("non-zero");
                if let Some((hit, n, surface)) = self.trace(self.eye, d) {
                    let p = hit + n * 2e-4;
                    let brdf = self.albedo as f64 / core::f64::consts::PI;
                    points.push(ShadingPoint {
                        pixel: y * width + x,
                        p,
                        n,
                        surface,
                        unoccluded: self.surely_unoccluded(p, surface),
                        exact: self
                            .lights
                            .iter()
                            .map(|l| l.exact_unoccluded(p, n))
                            .sum::<f64>()
                            * brdf,
                    });
                }
            }
        }
        View {
            width,
            height,
            points,
        }
    }

    /// `true` when no surface can block any light at `p` (a margin of 1e-3
    /// rad throughout):
    ///
    /// - the ground can block only points above it (a ground point's shadow
    ///   rays go up): it cannot when every light's cap is above the horizon;
    /// - the occluder can block only points off it (a ray leaving a sphere's
    ///   surface outwards never meets it again): it cannot when its cap is
    ///   disjoint from every light's cap.
    pub fn surely_unoccluded(&self, p: V, surface: Surface) -> bool {
        let (occ_dir, occ_a) = self.occluder.cone_from(p);
        self.lights.iter().all(|light| {
            let (dir, a) = light.cone_from(p);
            let above_ground =
                surface == Surface::Ground || dir.z.clamp(-1.0, 1.0).asin() > a + 1e-3;
            let apart = surface == Surface::Occluder
                || dir.dot(occ_dir).clamp(-1.0, 1.0).acos() > a + occ_a + 1e-3;
            above_ground && apart
        })
    }

    /// How a shadow ray from the shading point along `w` (world, unit) ends.
    ///
    /// Why the self-tests are skipped: a ground point's rays go up, and a
    /// ray leaving the convex occluder outwards cannot meet it again; testing
    /// them anyway would only find rounding (self-intersection), never a
    /// shadow.
    pub fn shadow_ray(&self, sp: &ShadingPoint, light: usize, w: V) -> Ray {
        let light = &self.lights[light];
        let reach = light.distance(sp.p, w);
        if sp.surface != Surface::Ground && w.z < 0.0 && -sp.p.z / w.z < reach {
            return Ray::BlockedByGround;
        }
        if sp.surface != Surface::Occluder
            && self.occluder.hit(sp.p, w, 0.0).is_some_and(|t| t < reach)
        {
            return Ray::BlockedByOccluder;
        }
        Ray::Visible
    }

    /// Direct lighting at `sp` from every light with m² samples each from
    /// sampler `S`; with `TRACE = false` the shadow rays are skipped
    /// (the sampler's own cost) and the value is meaningless.
    fn shade<S: FromLight, const TRACE: bool>(
        &self,
        sp: &ShadingPoint,
        m: usize,
        stratification: Stratification,
        seed: u64,
    ) -> Shade {
        let brdf = self.albedo / core::f32::consts::PI;
        let mut out = Shade::default();
        for (l, light) in self.lights.iter().enumerate() {
            let Some((sampler, frame)) = S::from_light(light, sp.p, sp.n, m * m) else {
                continue;
            };
            let mut sum = 0.0f32;
            let mut rng = stream(seed, sp.pixel, l);
            // The light's points are drawn by `sample_batch`, 16 at a time,
            // as a renderer draws an n × n set (its samples are `sample`'s
            // bit for bit).
            let mut samples = [None; CHUNK];
            let mut shade_chunk = |points: &[[f32; 2]]| {
                let n = sampler.sample_batch(points, &mut samples);
                for s in samples[..n].iter().flatten() {
                    // F for the maps; Ω·max(cos θ, 0) for the cone, whose
                    // samples below the horizon need no ray.
                    let weight = sampler.weight(s.direction);
                    if weight.is_nan() || weight <= 0.0 {
                        continue;
                    }
                    let w = s.world_direction(&frame);
                    if TRACE {
                        out.rays += 1;
                        if self.shadow_ray(sp, l, w) == Ray::Visible {
                            sum += weight;
                        }
                    } else {
                        sum += weight * (w.x + w.y + w.z);
                    }
                }
            };
            let mut chunk = [[0.0f32; 2]; CHUNK];
            let mut filled = 0;
            light_points(m, stratification, &mut rng, |u| {
                chunk[filled] = u;
                filled += 1;
                if filled == CHUNK {
                    shade_chunk(&chunk);
                    filled = 0;
                }
            });
            shade_chunk(&chunk[..filled]);
            out.value += sum * light.radiance() * brdf / (m * m) as f32;
        }
        out
    }
}

/// Points a shading point's light is sampled by at a time
/// (`Sampler::sample_batch`): the radial map's batch.
const CHUNK: usize = 16;

/// Shades the points `which` of `view` with `kind`, m² samples per light,
/// on every core. Returns one [`Shade`] per index of `which`.
pub fn render(
    scene: &Scene,
    view: &View,
    which: &[usize],
    kind: MapKind,
    m: usize,
    stratification: Stratification,
    seed: u64,
) -> Vec<Shade> {
    with_kind!(kind, S => render_with::<S>(scene, view, which, m, stratification, seed))
}

fn render_with<S: FromLight>(
    scene: &Scene,
    view: &View,
    which: &[usize],
    m: usize,
    stratification: Stratification,
    seed: u64,
) -> Vec<Shade> {
    let threads = std::thread::available_parallelism()
        .map_or(2, |n| n.get())
        .min(8);
    let mut out = vec![Shade::default(); which.len()];
    // Interleaved chunks balance the threads (shadows are not uniform).
    let chunk = 64;
    std::thread::scope(|sc| {
        let mut parts: Vec<Vec<(usize, &mut Shade)>> = (0..threads).map(|_| Vec::new()).collect();
        for (k, slot) in out.iter_mut().enumerate() {
            parts[(k / chunk) % threads].push((k, slot));
        }
        for part in parts {
            sc.spawn(move || {
                for (k, slot) in part {
                    let sp = &view.points[which[k]];
                    *slot = scene.shade::<S, true>(sp, m, stratification, seed);
                }
            });
        }
    });
    out
}

/// Per-shading-point cost of one sampler, single-threaded: nanoseconds for
/// the sampler's own work (set-up and m² samples per light), nanoseconds
/// with the scene's shadow rays added, and the rays traced per point.
#[derive(Clone, Copy, Debug)]
pub struct Cost {
    pub sampler_ns: f64,
    pub shading_ns: f64,
    pub rays: f64,
}

/// Measures [`Cost`] over (at most) `points` of the indices `which`, spread
/// evenly; the minimum of `rounds` rounds.
pub fn time_shading(
    scene: &Scene,
    view: &View,
    which: &[usize],
    kind: MapKind,
    m: usize,
    points: usize,
    rounds: usize,
) -> Cost {
    with_kind!(kind, S => time_with::<S>(scene, view, which, m, points, rounds))
}

fn time_with<S: FromLight>(
    scene: &Scene,
    view: &View,
    which: &[usize],
    m: usize,
    points: usize,
    rounds: usize,
) -> Cost {
    if which.is_empty() {
        return Cost {
            sampler_ns: 0.0,
            shading_ns: 0.0,
            rays: 0.0,
        };
    }
    let step = which.len().div_ceil(points.max(1));
    let subset: Vec<&ShadingPoint> = which
        .iter()
        .step_by(step)
        .map(|&i| &view.points[i])
        .collect();
    let strat = Stratification::Stratified;
    let (mut best_sampler, mut best_shading, mut rays) = (f64::INFINITY, f64::INFINITY, 0u64);
    for _ in 0..rounds.max(1) {
        let start = Instant::now();
        for sp in &subset {
            black_box(scene.shade::<S, false>(black_box(sp), m, strat, 5).value);
        }
        best_sampler = best_sampler.min(start.elapsed().as_secs_f64());
        let start = Instant::now();
        rays = 0;
        for sp in &subset {
            let s = scene.shade::<S, true>(black_box(sp), m, strat, 5);
            rays += s.rays as u64;
            black_box(s.value);
        }
        best_shading = best_shading.min(start.elapsed().as_secs_f64());
    }
    let n = subset.len() as f64;
    Cost {
        sampler_ns: best_sampler / n * 1e9,
        shading_ns: best_shading / n * 1e9,
        rays: rays as f64 / n,
    }
}

/// How the shadow rays from one surface end.
#[derive(Clone, Copy, Default, Debug)]
pub struct Outcomes {
    pub rays: u64,
    pub visible: u64,
    pub blocked_by_ground: u64,
    pub blocked_by_occluder: u64,
    /// Rays that a test against the point's own surface (which
    /// [`Scene::shadow_ray`] skips) would have found blocked: rounding, not
    /// shadow, since such a ray cannot meet its own surface.
    pub self_intersections: u64,
}

/// [`Outcomes`] of the shadow rays of `kind` at m² stratified samples per
/// light from every shading point on `surface`.
pub fn ray_outcomes(
    scene: &Scene,
    view: &View,
    surface: Surface,
    kind: MapKind,
    m: usize,
) -> Outcomes {
    with_kind!(kind, S => outcomes_with::<S>(scene, view, surface, m))
}

fn outcomes_with<S: FromLight>(scene: &Scene, view: &View, surface: Surface, m: usize) -> Outcomes {
    let mut o = Outcomes::default();
    for sp in view.points.iter().filter(|p| p.surface == surface) {
        for (l, light) in scene.lights.iter().enumerate() {
            let Some((sampler, frame)) = S::from_light(light, sp.p, sp.n, m * m) else {
                continue;
            };
            let mut rng = stream(3, sp.pixel, l);
            light_points(m, Stratification::Stratified, &mut rng, |u| {
                let Some(s) = sampler.sample(u) else { return };
                let weight = sampler.weight(s.direction);
                if weight.is_nan() || weight <= 0.0 {
                    return;
                }
                let w = s.world_direction(&frame);
                o.rays += 1;
                match scene.shadow_ray(sp, l, w) {
                    Ray::Visible => o.visible += 1,
                    Ray::BlockedByGround => o.blocked_by_ground += 1,
                    Ray::BlockedByOccluder => o.blocked_by_occluder += 1,
                }
                let reach = light.distance(sp.p, w);
                let own = match surface {
                    Surface::Ground => w.z < 0.0 && -sp.p.z / w.z < reach,
                    Surface::Occluder => {
                        scene.occluder.hit(sp.p, w, 1e-4).is_some_and(|t| t < reach)
                    }
                };
                o.self_intersections += own as u64;
            });
        }
    }
    o
}

/// Root-mean-square error of `values` (one per index of `which`) against
/// `truth` (the same length), and the mean of the truth.
pub fn rmse(values: &[f32], truth: &[f64]) -> (f64, f64) {
    let n = values.len().max(1) as f64;
    let sq: f64 = values
        .iter()
        .zip(truth)
        .map(|(&v, &t)| (v as f64 - t).powi(2))
        .sum();
    ((sq / n).sqrt(), truth.iter().sum::<f64>() / n)
}

/// Largest relative error against the exact value over unoccluded points.
pub fn unoccluded_error(view: &View, values: &[f32]) -> f64 {
    view.points
        .iter()
        .zip(values)
        .filter(|(p, _)| p.unoccluded && p.exact > 0.0)
        .map(|(p, &v)| (v as f64 / p.exact - 1.0).abs())
        .fold(0.0, f64::max)
}

/// PNG bytes of an RGB8 image.
pub fn png_bytes(width: usize, height: usize, rgb: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, width as u32, height as u32);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header().expect("png header");
        w.write_image_data(rgb).expect("png data");
    }
    out
}

/// Tone-mapped PNG of per-point values (`values[k]` for `view.points[k]`);
/// pixels with no shading point (sky, emitters) are pale.
pub fn to_png(view: &View, values: &[f32], exposure: f32) -> Vec<u8> {
    let mut rgb = vec![[235u8, 235, 255]; view.width * view.height];
    for (p, &v) in view.points.iter().zip(values) {
        let g = ((v * exposure).clamp(0.0, 1.0)).powf(1.0 / 2.2);
        let c = (g * 255.0).round() as u8;
        rgb[p.pixel] = [c, c, c];
    }
    png_bytes(view.width, view.height, rgb.as_flattened())
}

/// PNG of |value − truth| relative to the truth's mean, ×`gain`.
pub fn error_png(view: &View, values: &[f32], truth: &[f64], gain: f64) -> Vec<u8> {
    let mean = truth.iter().sum::<f64>() / truth.len().max(1) as f64;
    let mut rgb = vec![[40u8, 40, 40]; view.width * view.height];
    for ((p, &v), &t) in view.points.iter().zip(values).zip(truth) {
        let e = ((v as f64 - t).abs() / mean * gain).clamp(0.0, 1.0);
        rgb[p.pixel] = [
            (255.0 * e) as u8,
            (255.0 * e * 0.3) as u8,
            (60.0 * (1.0 - e)) as u8,
        ];
    }
    png_bytes(view.width, view.height, rgb.as_flattened())
}

/// PNG of the pixel classes: unoccluded green, penumbra orange.
pub fn class_png(view: &View) -> Vec<u8> {
    let mut rgb = vec![[235u8, 235, 255]; view.width * view.height];
    for p in &view.points {
        rgb[p.pixel] = if p.unoccluded {
            [90, 170, 90]
        } else {
            [230, 140, 40]
        };
    }
    png_bytes(view.width, view.height, rgb.as_flattened())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Strata are kept per light: m × m stratified points put exactly one
    /// point in each cell, whatever the stream; independent ones draw the
    /// same numbers.
    #[test]
    fn stratified_points_fill_every_cell_once() {
        for m in [1usize, 2, 3, 8, 16] {
            let mut cells = vec![0u32; m * m];
            let (mut a, mut b) = (stream(9, 1234, 1), stream(9, 1234, 1));
            let mut strat = Vec::new();
            light_points(m, Stratification::Stratified, &mut a, |u| {
                let (i, j) = ((u[0] * m as f32) as usize, (u[1] * m as f32) as usize);
                cells[j.min(m - 1) * m + i.min(m - 1)] += 1;
                strat.push(u);
            });
            assert!(cells.iter().all(|&c| c == 1), "m = {m}: {cells:?}");
            let mut k = 0;
            light_points(m, Stratification::Independent, &mut b, |u| {
                let cell = [(k % m) as f32, (k / m) as f32];
                for d in 0..2 {
                    assert!((0.0..1.0).contains(&u[d]));
                    assert!((strat[k][d] - (cell[d] + u[d]) / m as f32).abs() < 1e-6);
                }
                k += 1;
            });
            assert_eq!(k, m * m);
        }
    }

    /// Streams of different lights and pixels differ.
    #[test]
    fn streams_are_distinct() {
        let first = |p, l| stream(1, p, l).next_u64();
        assert_ne!(first(0, 0), first(0, 1));
        assert_ne!(first(0, 0), first(1, 0));
        assert_ne!(first(4, 0), first(1, 0));
    }

    /// On unoccluded points the projected maps are exact at one sample
    /// (f32 rounding aside), and the cone is not; the classes are not empty.
    #[test]
    fn unoccluded_points_are_exact_for_the_maps() {
        for scene in [Scene::lune(), Scene::open()] {
            let view = scene.view(48, 30);
            let which = view.class(Class::Unoccluded);
            assert!(
                which.len() > 100,
                "{}: {} unoccluded",
                scene.name,
                which.len()
            );
            assert!(!view.class(Class::Penumbra).is_empty());
            for kind in [
                MapKind::Parallel,
                MapKind::Radial,
                MapKind::Auto,
                MapKind::Cone,
            ] {
                let shades = render(
                    &scene,
                    &view,
                    &which,
                    kind,
                    1,
                    Stratification::Independent,
                    7,
                );
                let worst = which
                    .iter()
                    .zip(&shades)
                    .map(|(&i, s)| (s.value as f64 / view.points[i].exact - 1.0).abs())
                    .fold(0.0, f64::max);
                if kind == MapKind::Cone {
                    assert!(worst > 0.1, "{}: cone worst {worst}", scene.name);
                } else {
                    assert!(worst < 1e-5, "{} {kind:?}: worst {worst}", scene.name);
                }
            }
        }
    }

    /// Nothing drops a stratum: for every shading point and light whose cap
    /// is visible, each of the m² stratified points gives a sample (the
    /// sun's thin lunes included), so the average over m² keeps every
    /// stratum's weight; with either set-up of the radial map.
    #[test]
    fn every_stratum_gives_a_sample() {
        fn check<S: FromLight>(scene: &Scene, view: &View, samples: usize) -> usize {
            let mut n = 0;
            for sp in &view.points {
                for (l, light) in scene.lights.iter().enumerate() {
                    let Some((cap, _)) = light.cap(sp.p, sp.n) else {
                        continue;
                    };
                    if cap.projected_solid_angle() == 0.0 {
                        continue;
                    }
                    let (sampler, _) =
                        S::from_light(light, sp.p, sp.n, samples).expect("same inputs as the cap");
                    let mut rng = stream(2, sp.pixel, l);
                    light_points(4, Stratification::Stratified, &mut rng, |u| {
                        assert!(
                            sampler.sample(u).is_some(),
                            "{}: pixel {} light {l} at {u:?}",
                            scene.name,
                            sp.pixel
                        );
                        n += 1;
                    });
                }
            }
            n
        }
        for scene in [Scene::lune(), Scene::open()] {
            let view = scene.view(40, 25);
            for n in [
                check::<ParallelMap<f32>>(&scene, &view, 16),
                check::<RadialMap<f32>>(&scene, &view, 16),
                check::<RadialMap<f32>>(&scene, &view, 1),
                check::<ConeSampler<f32>>(&scene, &view, 16),
            ] {
                assert!(n > 16 * view.points.len(), "{}: {n}", scene.name);
            }
        }
    }
}
