//! The differential check of an f32 sampler against the same map in f64,
//! the higher precision as the truth (§10): the fuzz target
//! `f32_against_f64` and the boundary grid of `tests/suite/boundaries.rs`
//! judge by it. The maps are the caller's; nothing here builds a cap.

use projcap::{Sampler, Vec3};

/// One f32 sample at `u` judged by the f64 map: the f32 sample's (s, t),
/// recovered by `m64`'s inverse, within the bound of `u`, and `m32`'s
/// inverse of that direction within the bound of `m64`'s. Returns the
/// largest error as a fraction of its bound, or what broke it.
///
/// The bound, per coordinate: 4e-6, plus nine times the resolution, the
/// largest change of `m64`'s inverse when a component of the direction
/// moves by one f32 ulp (an f32 unit vector locates a point no better: for
/// tiny caps and thin lunes it is the whole story), plus three times what
/// the f32 cap's rounding moves it by (`m64_rounded`: the f64 map of the
/// f32 cap's own sines and cosines, `None` where that cap's case differs),
/// and at least 16 ε₃₂/sin α (a point of a cap of radius α is resolved to
/// ε/α at best).
///
/// Judged only where (s, t) is a function of the direction: in the
/// interior of the square, [1e-4, 1 − 1e-4]² (at its edges a map
/// degenerates: at t = 0 or 1 every s is one point, at the radial map's
/// centre every t), and not where the f64 inverse of the direction, or of
/// a neighbour one ulp away, is clamped at 0 or 1 (there its change under
/// a ulp, clamped too, does not measure the resolution).
pub fn f32_against_f64(
    m32: &dyn Sampler<f32>,
    m64: &dyn Sampler<f64>,
    m64_rounded: Option<&dyn Sampler<f64>>,
    sin_alpha: f64,
    u: [f32; 2],
) -> Result<f64, String> {
    let inside = |u: [f64; 2]| u.iter().all(|&v| (1e-4..=1.0 - 1e-4).contains(&v));
    let clamped = |v: f64| v <= 0.0 || v >= 1.0;
    let u = [u[0].clamp(0.0, 1.0), u[1].clamp(0.0, 1.0)];
    let d = m32
        .sample(u)
        .ok_or_else(|| format!("no f32 sample at {u:?}"))?
        .direction;
    let d64 = Vec3::new(f64::from(d.x), f64::from(d.y), f64::from(d.z));
    let st64 = m64
        .invert(d64)
        .ok_or_else(|| format!("no f64 inverse of {d:?}"))?;
    // The resolution: the f64 inverse's largest change under one f32 ulp
    // of a component (and whether any of those inverses is clamped).
    let ulp = |v: f32| {
        let a = v.abs();
        f64::from(f32::from_bits(a.to_bits() + 1) - a)
    };
    let mut res = [0.0f64; 2];
    let mut at_clamp = [clamped(st64[0]), clamped(st64[1])];
    for step in [
        Vec3::new(ulp(d.x), 0.0, 0.0),
        Vec3::new(0.0, ulp(d.y), 0.0),
        Vec3::new(0.0, 0.0, ulp(d.z)),
    ] {
        for moved in [d64 + step, d64 - step] {
            if let Some(st) = m64.invert(moved) {
                for k in 0..2 {
                    res[k] = res[k].max((st[k] - st64[k]).abs());
                    at_clamp[k] |= clamped(st[k]);
                }
            }
        }
    }
    // What the f32 cap's rounding alone moves the f64 inverse by.
    let rounding = m64_rounded
        .and_then(|m| m.invert(d64))
        .map_or([0.0; 2], |st| {
            [(st[0] - st64[0]).abs(), (st[1] - st64[1]).abs()]
        });
    let u64 = [f64::from(u[0]), f64::from(u[1])];
    let st32 = m32.invert(d);
    let floor = 16.0 * f64::from(f32::EPSILON) / sin_alpha;
    let mut worst = 0.0f64;
    for k in 0..2 {
        let bound = 4e-6 + 9.0 * res[k] + 3.0 * rounding[k] + floor;
        let name = ["s", "t"][k];
        if inside(u64) && !at_clamp[k] {
            let e = (st64[k] - u64[k]).abs();
            worst = worst.max(e / bound);
            if e > bound {
                return Err(format!(
                    "{name} of the f32 sample: {e:e} > {bound:e} (u={u:?} d={d:?})"
                ));
            }
        }
        if let (Some(st32), true) = (st32, inside(st64) && !at_clamp[k]) {
            let e = (f64::from(st32[k]) - st64[k]).abs();
            worst = worst.max(e / bound);
            if e > bound {
                return Err(format!(
                    "f32 inverse's {name}: {e:e} > {bound:e} (u={u:?} d={d:?})"
                ));
            }
        }
    }
    Ok(worst)
}
