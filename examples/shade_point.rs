//! Shade one point of a diffuse floor lit by a sphere light that is cut by
//! the floor's horizon, with `AutoMap` (the map to reach for, its 16
//! samples drawn as one batch), both maps and the cone baseline.
//!
//! Run: `cargo run --example shade_point`

use projcap::{AutoMap, Cap, ConeSampler, ParallelMap, RadialMap, Sampler, Vec3};

fn main() {
    let albedo = 0.8f32;
    let radiance = 5.0f32;
    // Shading point on the floor z = 0, light of radius 1 centred 0.3 below
    // the floor's plane: only a lune of it is visible.
    let (cap, frame) = Cap::from_sphere(
        Vec3::new(0.0f32, 0.0, 0.0),
        Vec3::new(0.0, 0.0, 1.0),
        Vec3::new(2.0, 1.0, -0.3),
        1.0,
    )
    .expect("the point is outside the light");
    println!(
        "visibility {:?}, projected solid angle F = {:e}",
        cap.visibility(),
        cap.projected_solid_angle()
    );
    let exact = albedo / core::f32::consts::PI * radiance * cap.projected_solid_angle();

    // 4 × 4 stratified samples; each estimator term is F · Le · albedo/π.
    let n = 4;
    let strata = |i: usize, j: usize| [(i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32];
    let mut projected = 0.0;
    let mut radial = 0.0;
    let mut cone = 0.0;
    let parallel_map = ParallelMap::new(cap);
    let radial_map = RadialMap::new(cap);
    let cone_sampler = ConeSampler::new(cap);
    for i in 0..n {
        for j in 0..n {
            let u = strata(i, j);
            // Projected maps: no cosine, no sample below the horizon.
            if let Some(s) = parallel_map.sample(u) {
                let _world = s.world_direction(&frame); // trace a shadow ray along this
                projected +=
                    cap.projected_solid_angle() * radiance * albedo / core::f32::consts::PI;
            }
            if radial_map.sample(u).is_some() {
                radial += cap.projected_solid_angle() * radiance * albedo / core::f32::consts::PI;
            }
            // Cone baseline: weight Ω · max(cos θ, 0); below-horizon samples count 0.
            let s = cone_sampler.sample(u).expect("the cone always samples");
            cone += cone_sampler.weight(s.direction) * radiance * albedo / core::f32::consts::PI;
        }
    }
    // The same strata through `AutoMap` (here a lune: the parallel map),
    // drawn as one batch: `sample_batch` is `sample` of each point.
    let us: Vec<[f32; 2]> = (0..n * n).map(|k| strata(k / n, k % n)).collect();
    let mut out = vec![None; us.len()];
    let auto = AutoMap::new(cap);
    let drawn = auto.sample_batch(&us, &mut out);
    let auto_estimate = out[..drawn]
        .iter()
        .flatten()
        .map(|s| auto.weight(s.direction) * radiance * albedo / core::f32::consts::PI)
        .sum::<f32>();
    let m = (n * n) as f32;
    println!("exact      {exact:.6e}");
    println!("auto       {:.6e}", auto_estimate / m);
    println!("parallel   {:.6e}", projected / m);
    println!("radial     {:.6e}", radial / m);
    println!(
        "cone       {:.6e}  (relative error {:.1} %)",
        cone / m,
        100.0 * (cone / m / exact - 1.0).abs()
    );
}
