//! A minimal scene, rendered with direct lighting only by each sampler: a
//! diffuse ground plane, a diffuse occluder sphere, a sphere light that cuts
//! the ground plane (so that ground points see lunes), and a sun-sized
//! distant light low at the horizon. It models no more than that: one
//! primary ray through each pixel centre (so that all noise is light
//! sampling), f32 throughout, as a renderer would.

use crate::bench::Rng;
use crate::query::MapKind;
use projcap::{Cap, ConeSampler, ParallelMap, RadialMap, Sampler, Vec3};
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
}

/// The scene of the report.
pub struct Scene {
    occluder: Sphere,
    light: Sphere,
    light_radiance: f32,
    sun_direction: V,
    sun_radius: f32,
    sun_radiance: f32,
    albedo: f32,
    eye: V,
    forward: V,
    right: V,
    up: V,
}

impl Scene {
    pub fn new() -> Self {
        let eye = V::new(0.0, -5.0, 1.7);
        let target = V::new(0.2, 0.6, 0.2);
        let forward = (target - eye).normalized().expect("non-zero");
        let right = forward
            .cross(V::new(0.0, 0.0, 1.0))
            .normalized()
            .expect("non-zero");
        let up = right.cross(forward);
        // The sun: 0.004 rad above the horizon with an angular radius of
        // 0.00465: ground points see a thin lune of it.
        let elev: f32 = 0.004;
        Scene {
            occluder: Sphere {
                centre: V::new(-0.9, 0.4, 0.55),
                radius: 0.55,
            },
            light: Sphere {
                centre: V::new(1.0, 0.9, 0.2),
                radius: 0.5,
            },
            light_radiance: 3.0,
            sun_direction: V::new(-0.9 * elev.cos(), -0.43 * elev.cos(), elev.sin())
                .normalized()
                .expect("non-zero"),
            sun_radius: 0.00465,
            sun_radiance: 3.0e6,
            albedo: 0.7,
            eye,
            forward,
            right,
            up,
        }
    }

    /// First hit of a ray: (distance, point, normal, is_light).
    fn trace(&self, o: V, d: V) -> Option<(f32, V, V, bool)> {
        let mut best: Option<(f32, V, V, bool)> = None;
        if d.z < 0.0 {
            let t = -o.z / d.z;
            if t > 1e-4 {
                best = Some((t, o + d * t, V::new(0.0, 0.0, 1.0), false));
            }
        }
        for (s, is_light) in [(self.occluder, false), (self.light, true)] {
            if let Some(t) = s.hit(o, d, 1e-4) {
                if best.map_or(true, |b| t < b.0) {
                    let p = o + d * t;
                    best = Some((t, p, (p - s.centre) * (1.0 / s.radius), is_light));
                }
            }
        }
        best
    }

    /// Whether the segment from p along d is free of the occluder and the
    /// ground up to distance `t_max`.
    fn unoccluded(&self, p: V, d: V, t_max: f32) -> bool {
        if d.z < 0.0 && -p.z / d.z < t_max && p.z > 1e-5 {
            return false;
        }
        self.occluder.hit(p, d, 1e-4).map_or(true, |t| t >= t_max)
    }

    /// Direct lighting at a diffuse point from both lights with `m × m`
    /// stratified samples each.
    fn shade(&self, kind: MapKind, p: V, n: V, m: usize, rng: &mut Rng) -> f32 {
        let brdf = self.albedo / core::f32::consts::PI;
        let p = p + n * 2e-4;
        let mut total = 0.0f32;
        let lights = [
            Cap::from_sphere(p, n, self.light.centre, self.light.radius)
                .ok()
                .map(|c| (c, self.light_radiance, true)),
            Cap::from_distant(n, self.sun_direction, self.sun_radius)
                .ok()
                .map(|c| (c, self.sun_radiance, false)),
        ];
        for (cap_frame, le, is_sphere) in lights.into_iter().flatten() {
            let (cap, frame) = cap_frame;
            let sampler: Box<dyn Sampler<f32>> = match kind {
                MapKind::Parallel => Box::new(ParallelMap::new(cap)),
                MapKind::Radial => Box::new(RadialMap::new(cap)),
                MapKind::Cone => Box::new(ConeSampler::new(cap)),
            };
            let cone = ConeSampler::new(cap);
            let mut sum = 0.0f32;
            for i in 0..m {
                for j in 0..m {
                    let u = [
                        (i as f32 + rng.uniform() as f32) / m as f32,
                        (j as f32 + rng.uniform() as f32) / m as f32,
                    ];
                    let Some(s) = sampler.sample(u) else { continue };
                    let weight = match kind {
                        MapKind::Cone => cone.weight(s.direction),
                        _ => cap.projected_solid_angle(),
                    };
                    if weight <= 0.0 {
                        continue;
                    }
                    let w = s.world_direction(&frame);
                    let t_max = if is_sphere {
                        self.light.hit(p, w, 0.0).unwrap_or(f32::INFINITY)
                    } else {
                        f32::INFINITY
                    };
                    if self.unoccluded(p, w, t_max) {
                        sum += weight * le * brdf;
                    }
                }
            }
            total += sum / (m * m) as f32;
        }
        total
    }

    /// `true` for a ground point from which neither light can be blocked:
    /// the occluder's cap is disjoint from both light caps (angle between
    /// the centres above the sum of the apertures, with a margin). Rays from
    /// the ground go up, so the ground itself never blocks them.
    fn surely_unoccluded(&self, p: V, n: V) -> bool {
        if n.z < 0.999 {
            return false;
        }
        let cap_of = |c: V, r: f32| -> (V, f32) {
            let v = c - p;
            let d = v.length();
            (v * (1.0 / d), (r / d).min(1.0).asin())
        };
        let (occ_dir, occ_a) = cap_of(self.occluder.centre, self.occluder.radius);
        let (light_dir, light_a) = cap_of(self.light.centre, self.light.radius);
        let apart = |a: V, b: V, limit: f32| a.dot(b).clamp(-1.0, 1.0).acos() > limit + 1e-3;
        apart(occ_dir, light_dir, occ_a + light_a)
            && apart(occ_dir, self.sun_direction, occ_a + self.sun_radius)
    }

    /// Exact direct lighting for an unoccluded diffuse point: Σ F Le ρ/π.
    fn unoccluded_exact(&self, p: V, n: V) -> f64 {
        let p = p + n * 2e-4;
        let brdf = self.albedo as f64 / core::f64::consts::PI;
        let mut total = 0.0;
        let to64 = |v: V| Vec3::new(v.x as f64, v.y as f64, v.z as f64);
        if let Ok((c, _)) = Cap::<f64>::from_sphere(
            to64(p),
            to64(n),
            to64(self.light.centre),
            self.light.radius as f64,
        ) {
            total += c.projected_solid_angle() * self.light_radiance as f64 * brdf;
        }
        if let Ok((c, _)) =
            Cap::<f64>::from_distant(to64(n), to64(self.sun_direction), self.sun_radius as f64)
        {
            total += c.projected_solid_angle() * self.sun_radiance as f64 * brdf;
        }
        total
    }
}

/// One rendered image: linear radiance per pixel (NaN for emitter and sky
/// pixels), per pixel whether it may be occluded, and the exact unoccluded
/// value Σ F Le ρ/π (in f64).
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub pixels: Vec<f32>,
    pub blocked: Vec<bool>,
    pub exact: Vec<f64>,
    pub seconds: f64,
}

/// Renders with `m × m` stratified samples per light per pixel.
pub fn render(
    scene: &Scene,
    kind: MapKind,
    m: usize,
    width: usize,
    height: usize,
    seed: u64,
) -> Image {
    let start = Instant::now();
    let threads = std::thread::available_parallelism()
        .map_or(2, |n| n.get())
        .min(8);
    let rows_per = height.div_ceil(threads);
    let mut pixels = vec![f32::NAN; width * height];
    let mut blocked = vec![false; width * height];
    let mut exact = vec![f64::NAN; width * height];
    std::thread::scope(|sc| {
        let chunks = pixels
            .chunks_mut(rows_per * width)
            .zip(blocked.chunks_mut(rows_per * width))
            .zip(exact.chunks_mut(rows_per * width));
        for (k, ((px, bl), ex)) in chunks.enumerate() {
            sc.spawn(move || {
                for (idx, (v, (b, e))) in px
                    .iter_mut()
                    .zip(bl.iter_mut().zip(ex.iter_mut()))
                    .enumerate()
                {
                    let (x, y) = (idx % width, k * rows_per + idx / width);
                    let mut rng =
                        Rng(seed ^ ((y * width + x) as u64).wrapping_mul(0x2545_F491_4F6C_DD1D));
                    let fx = ((x as f32 + 0.5) / width as f32 * 2.0 - 1.0) * 0.42 * width as f32
                        / height as f32;
                    let fy = (1.0 - (y as f32 + 0.5) / height as f32 * 2.0) * 0.42;
                    let d = (scene.forward + scene.right * fx + scene.up * fy)
                        .normalized()
                        .expect("non-zero");
                    match scene.trace(scene.eye, d) {
                        Some((_, _, _, true)) => *v = f32::NAN,
                        Some((_, p, n, false)) => {
                            *v = scene.shade(kind, p, n, m, &mut rng);
                            *b = !scene.surely_unoccluded(p, n);
                            *e = scene.unoccluded_exact(p, n);
                        }
                        None => *v = f32::NAN,
                    }
                }
            });
        }
    });
    Image {
        width,
        height,
        pixels,
        blocked,
        exact,
        seconds: start.elapsed().as_secs_f64(),
    }
}

/// Root-mean-square difference over shaded pixels.
pub fn rmse(a: &Image, reference: &Image) -> f64 {
    let (mut sum, mut n) = (0.0f64, 0usize);
    for (x, r) in a.pixels.iter().zip(&reference.pixels) {
        if x.is_finite() && r.is_finite() {
            sum += (*x as f64 - *r as f64).powi(2);
            n += 1;
        }
    }
    (sum / n.max(1) as f64).sqrt()
}

/// Largest relative error against Σ F Le ρ/π over the ground pixels that no
/// shadow can reach (there the projected maps must be exact).
pub fn unoccluded_error(a: &Image, reference: &Image) -> (f64, usize) {
    let (mut worst, mut n) = (0.0f64, 0usize);
    for i in 0..a.pixels.len() {
        let (x, e) = (a.pixels[i], reference.exact[i]);
        if x.is_finite() && e.is_finite() && e > 0.0 && !reference.blocked[i] {
            worst = worst.max((x as f64 / e - 1.0).abs());
            n += 1;
        }
    }
    (worst, n)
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

/// Tone-mapped PNG of an image (emitters white, sky dark blue).
pub fn to_png(img: &Image, exposure: f32) -> Vec<u8> {
    let mut rgb = Vec::with_capacity(img.pixels.len() * 3);
    for &v in &img.pixels {
        if v.is_nan() {
            rgb.extend_from_slice(&[235, 235, 255]);
            continue;
        }
        let g = ((v * exposure).clamp(0.0, 1.0)).powf(1.0 / 2.2);
        let c = (g * 255.0).round() as u8;
        rgb.extend_from_slice(&[c, c, c]);
    }
    png_bytes(img.width, img.height, &rgb)
}

/// PNG of |a − reference| relative to the reference's mean, ×`gain`.
pub fn error_png(a: &Image, reference: &Image, gain: f32) -> Vec<u8> {
    let mean = {
        let v: Vec<f32> = reference
            .pixels
            .iter()
            .copied()
            .filter(|x| x.is_finite())
            .collect();
        v.iter().sum::<f32>() / v.len().max(1) as f32
    };
    let mut rgb = Vec::with_capacity(a.pixels.len() * 3);
    for (x, r) in a.pixels.iter().zip(&reference.pixels) {
        if !(x.is_finite() && r.is_finite()) {
            rgb.extend_from_slice(&[40, 40, 40]);
            continue;
        }
        let e = ((x - r).abs() / mean * gain).clamp(0.0, 1.0);
        rgb.extend_from_slice(&[
            (255.0 * e) as u8,
            (255.0 * e * 0.3) as u8,
            (60.0 * (1.0 - e)) as u8,
        ]);
    }
    png_bytes(a.width, a.height, &rgb)
}
