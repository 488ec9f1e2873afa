//! Properties of the three samplers: region membership, unit length, round
//! trips, area preservation (Jacobian, equal-area cells, χ²), the pdf, and
//! continuity. Truth comes from the §3 membership test, finite differences
//! and numerical integration in f64, never from the code under test.

use projcap_testkit as testkit;

use approx::assert_relative_eq;
use projcap::{
    AutoMap, Cap, ConeSampler, CutDiskMap, ParallelMap, RadialMap, RootOptions, Sampler, Scalar,
    Vec3, Visibility,
};
use proptest::prelude::*;
use testkit::{in_cap, to_f64, Rng};

const HALF_PI: f64 = core::f64::consts::FRAC_PI_2;

type BoxedSampler = Box<dyn Sampler<f64>>;

/// α log-uniform in [1e-4, π/2]; β uniform, or near ±α and 0 (the case
/// boundaries) half of the time.
fn cap_strategy() -> impl Strategy<Value = (f64, f64)> {
    let alpha = (-9.2f64..0.4516).prop_map(|l| l.exp().min(HALF_PI));
    (alpha, -1.2f64..1.2, -HALF_PI..HALF_PI, 0u8..4).prop_map(|(a, f, b, pick)| {
        let beta = match pick {
            0 | 1 => b,
            2 => (a * f).clamp(-HALF_PI, HALF_PI),
            _ => (-a * (1.0 - (f.abs() * 0.8).powi(6))).clamp(-HALF_PI, HALF_PI),
        };
        (a, beta)
    })
}

/// s or t in [0, 1], with the ends and out-of-range or NaN values often.
fn unit_strategy() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => 0.0f64..=1.0,
        1 => Just(0.0),
        1 => Just(1.0),
        1 => Just(0.5),
        1 => prop_oneof![Just(-0.5), Just(1.5), Just(f64::NAN), Just(f64::INFINITY), Just(1e-300)],
    ]
}

/// Every sampler of the cap: the cut-disk map where it has one (not on a
/// lune, §20).
pub(crate) fn maps<T: Scalar>(cap: Cap<T>) -> Vec<(&'static str, Box<dyn Sampler<T>>)> {
    let mut maps: Vec<(&'static str, Box<dyn Sampler<T>>)> = vec![
        ("parallel", Box::new(ParallelMap::new(cap))),
        ("auto", Box::new(AutoMap::new(cap))),
        ("radial", Box::new(RadialMap::new(cap))),
        ("radial-single", Box::new(RadialMap::for_single_sample(cap))),
        ("radial-many", Box::new(RadialMap::for_many_samples(cap))),
        ("cone", Box::new(ConeSampler::new(cap))),
    ];
    if let Some(m) = CutDiskMap::new(cap) {
        maps.push(("cut-disk", Box::new(m)));
    }
    maps
}

/// The area-preserving maps of a cap: the parallel and radial maps, and
/// the cut-disk map where it has one (§20).
fn projected_maps(cap: Cap<f64>) -> Vec<(&'static str, BoxedSampler)> {
    let mut maps: Vec<(&'static str, BoxedSampler)> = vec![
        ("parallel", Box::new(ParallelMap::new(cap))),
        ("radial", Box::new(RadialMap::new(cap))),
    ];
    if let Some(m) = CutDiskMap::new(cap) {
        maps.push(("cut-disk", Box::new(m)));
    }
    maps
}

fn check_sample<T: Scalar>(alpha: f64, beta: f64, s: f64, t: f64) -> Result<(), TestCaseError> {
    let Ok(cap) = Cap::<T>::from_angles(T::from_f64(alpha), T::from_f64(beta)) else {
        return Ok(());
    };
    // The inputs as the precision holds them.
    let (a, b) = (T::from_f64(alpha).to_f64(), T::from_f64(beta).to_f64());
    let eps = T::EPSILON.to_f64();
    for (name, m) in maps(cap) {
        let sample = m.sample([T::from_f64(s), T::from_f64(t)]);
        if cap.visibility() == Visibility::Hidden && name != "cone" {
            prop_assert!(sample.is_none());
            continue;
        }
        let sample = sample.unwrap();
        let d = to_f64(sample.direction);
        prop_assert!(d.iter().all(|v| v.is_finite()), "{name}: {d:?}");
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        prop_assert!((len - 1.0).abs() <= 8.0 * eps, "{name}: length {len}");
        prop_assert!(sample.iterations <= T::MAX_ROOT_ITERATIONS);
        // Tolerance: a few ulps of the unit vector's components, as an angle.
        let tol = 8.0 * eps;
        let angle = testkit::angle_to_centre(b, d);
        prop_assert!(
            angle <= a + tol,
            "{name}: outside the cap by {} (α={a}, β={b})",
            angle - a
        );
        if name != "cone" {
            prop_assert!(d[2] >= 0.0, "{name}: below the horizon");
            prop_assert!(in_cap(a, b, d, tol));
            // The solid-angle pdf is cos θ / F: zero only on the horizon.
            prop_assert!(
                m.pdf(sample.direction) > T::ZERO || d[2] == 0.0,
                "{name}: pdf 0 at its own sample"
            );
            let inv = m.invert(sample.direction).unwrap();
            prop_assert!(inv.iter().all(|v| (0.0..=1.0).contains(&v.to_f64())));
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn f64_samples_are_unit_finite_inside_the_cap((a, b) in cap_strategy(), s in unit_strategy(), t in unit_strategy()) {
        check_sample::<f64>(a, b, s, t)?;
    }

    #[test]
    fn f32_samples_are_unit_finite_inside_the_cap((a, b) in cap_strategy(), s in unit_strategy(), t in unit_strategy()) {
        check_sample::<f32>(a, b, s, t)?;
    }
}

/// Hemisphere-sized caps (α = π/2 as each precision rounds it), whose lune
/// ends at φ_u = π/2, where the chord's ρ and x_ell both vanish: at the
/// ends of t and s every sample is finite, unit, above the horizon and in
/// the cap (the membership of `check_sample`).
#[test]
fn hemisphere_caps_at_the_ends_of_the_square() {
    for beta in [-1.2, -0.5, -1e-3, 0.0, 0.3, HALF_PI] {
        for s in [0.0, 0.5, 1.0] {
            for t in [0.0, 1e-7, 0.5, 1.0 - 1e-7, 1.0] {
                check_sample::<f64>(HALF_PI, beta, s, t).unwrap();
                check_sample::<f32>(HALF_PI, beta, s, t).unwrap();
            }
        }
    }
}

/// Worst |Δs|, |Δt| of invert ∘ sample over random caps and points.
/// For f32 the errors are scaled by sin α (see the test).
/// How a round trip's cap is built: the constructors keep different
/// inputs (the angles, or only their sines and cosines).
#[derive(Clone, Copy, Debug)]
enum Build {
    Angles,
    SinCos,
    Distant,
}

/// The cap of (α, β) by one constructor, with the aperture it must report:
/// the given angle where the constructor takes one, else atan2 of the sines.
fn build_cap<T: Scalar>(build: Build, a: f64, b: f64) -> Option<(Cap<T>, f64)> {
    let (at, bt) = (T::from_f64(a), T::from_f64(b));
    match build {
        Build::Angles => Cap::from_angles(at, bt).ok().map(|c| (c, at.to_f64())),
        Build::SinCos => {
            let (sa, ca) = (at.sin(), at.cos());
            let cap = Cap::from_sin_cos(sa, ca, bt.sin(), bt.cos()).ok()?;
            Some((cap, libm::atan2(sa.to_f64(), ca.to_f64())))
        }
        Build::Distant => {
            let n = Vec3::new(T::ZERO, T::ZERO, T::ONE);
            let dir = Vec3::new(bt.cos(), T::ZERO, bt.sin());
            let (cap, _) = Cap::from_distant(n, dir, at).ok()?;
            Some((cap, at.to_f64()))
        }
    }
}

fn round_trip_error<T: Scalar>(seed: u64, n: usize, build: Build) -> (f64, f64, String) {
    let mut rng = Rng(seed);
    let mut worst = (0.0f64, 0.0f64, String::new());
    for _ in 0..n {
        let a = (-9.2 + 9.65 * rng.uniform()).exp().min(HALF_PI);
        let b = -a + (HALF_PI + a) * rng.uniform();
        let Some((cap, alpha)) = build_cap::<T>(build, a, b) else {
            continue;
        };
        // Its aperture, as the constructor had it (§8).
        let got = cap.alpha().to_f64();
        assert!(
            (got - alpha).abs() <= 2.0 * T::EPSILON.to_f64() * alpha,
            "{build:?} α = {a}: alpha() {got} against {alpha}"
        );
        if cap.visibility() == Visibility::Hidden {
            continue;
        }
        let s = 0.001 + 0.998 * rng.uniform();
        let t = 0.001 + 0.998 * rng.uniform();
        for (name, m) in maps(cap) {
            let u = [T::from_f64(s), T::from_f64(t)];
            let d = m.sample(u).unwrap().direction;
            let [si, ti] = m.invert(d).unwrap();
            let scale = if T::NAME == "f32" { a.sin() } else { 1.0 };
            let ds = (si.to_f64() - u[0].to_f64()).abs();
            let mut dt = (ti.to_f64() - u[1].to_f64()).abs();
            if name == "cone" {
                dt = dt.min(1.0 - dt); // t is an angle
            }
            let (ds, dt) = (ds * scale, dt * scale);
            if ds.max(dt) > worst.0.max(worst.1) {
                worst.2 = format!("{name} {build:?} α={a} β={b} s={s} t={t}");
            }
            worst.0 = worst.0.max(ds);
            worst.1 = worst.1.max(dt);
        }
    }
    worst
}

/// Each constructor's cap (from the angles, from their sines and cosines,
/// from a distant light's direction) round-trips through every map: the
/// parallel map's inverse reads the angles α ± β, which a cap built from
/// sines derives when asked.
#[test]
fn invert_after_sample_is_the_identity() {
    for (k, build) in [Build::Angles, Build::SinCos, Build::Distant]
        .into_iter()
        .enumerate()
    {
        let n = if k == 0 { 4000 } else { 1000 };
        let (ds, dt, at) = round_trip_error::<f64>(1 + 2 * k as u64, n, build);
        println!("f64 round trip: |Δs| {ds:.2e} |Δt| {dt:.2e} worst at {at}");
        assert!(ds < 1e-8 && dt < 1e-8, "{ds:e} {dt:e} at {at}");
        // In f32 a unit vector resolves a point of a cap of radius α only to
        // about ε/α (ε = 2⁻²³): the round trip is judged against that limit.
        let (ds, dt, at) = round_trip_error::<f32>(2 + 2 * k as u64, n, build);
        println!("f32 round trip: |Δs|·α {ds:.2e} |Δt|·α {dt:.2e} worst at {at} (scaled by sin α)");
        assert!(
            ds < 64.0 * f32::EPSILON as f64 && dt < 64.0 * f32::EPSILON as f64,
            "{ds:e} {dt:e} at {at}"
        );
    }
}

#[test]
fn sample_after_invert_is_the_identity_on_the_region() {
    let mut rng = Rng(7);
    let mut worst = 0.0f64;
    for _ in 0..3000 {
        let a = (-6.0 + 6.45 * rng.uniform()).exp().min(HALF_PI);
        let b = -a + (HALF_PI + a) * rng.uniform();
        let cap = Cap::<f64>::from_angles(a, b).unwrap();
        if cap.visibility() == Visibility::Hidden {
            continue;
        }
        // A direction of the visible cap, drawn independently of the maps.
        let cone = ConeSampler::new(cap);
        let d = cone
            .sample([rng.uniform(), rng.uniform()])
            .unwrap()
            .direction;
        if d.z <= 0.0 {
            continue;
        }
        for (_, m) in projected_maps(cap) {
            let m = m.as_ref();
            let u = m.invert(d).unwrap();
            let back = m.sample(u).unwrap().direction;
            let err = (back - d).length() / a;
            worst = worst.max(err);
        }
    }
    println!("sample∘invert: worst distance / α = {worst:.2e}");
    assert!(worst < 1e-6);
}

/// (x, y) of a sample.
fn xy(m: &dyn Sampler<f64>, s: f64, t: f64) -> [f64; 2] {
    let d = m.sample([s, t]).unwrap().direction;
    [d.x, d.y]
}

#[test]
fn jacobian_of_both_maps_equals_the_projected_area() {
    let mut rng = Rng(11);
    let h = 1e-5;
    let mut worst = 0.0f64;
    for _ in 0..400 {
        let a = 0.02 + 1.5 * rng.uniform();
        let b = -0.8 * a + (HALF_PI + 0.8 * a) * rng.uniform();
        let cap = Cap::<f64>::from_angles(a, b).unwrap();
        let f = cap.projected_solid_angle();
        let s = 0.05 + 0.9 * rng.uniform();
        let t = 0.05 + 0.9 * rng.uniform();
        for (_, m) in projected_maps(cap) {
            let m = m.as_ref();
            let (sp, sm) = (xy(m, s + h, t), xy(m, s - h, t));
            let (tp, tm) = (xy(m, s, t + h), xy(m, s, t - h));
            let ds = [(sp[0] - sm[0]) / (2.0 * h), (sp[1] - sm[1]) / (2.0 * h)];
            let dt = [(tp[0] - tm[0]) / (2.0 * h), (tp[1] - tm[1]) / (2.0 * h)];
            let j = (ds[0] * dt[1] - ds[1] * dt[0]).abs();
            worst = worst.max((j / f - 1.0).abs());
        }
    }
    println!("Jacobian: worst |J/F − 1| = {worst:.2e}");
    assert!(worst < 1e-4);
}

/// Area of the image of the cell [s0, s1] × [t0, t1], by the shoelace
/// formula on its boundary traced with `k` points per edge.
/// The parameter along each edge is eased twice towards both ends, where
/// the maps have unbounded derivatives (w → 0 like a square root, §4).
fn cell_area(m: &dyn Sampler<f64>, s0: f64, s1: f64, t0: f64, t1: f64, k: usize) -> f64 {
    let ease = |u: f64| u * u * (3.0 - 2.0 * u);
    let mut pts = Vec::with_capacity(4 * k);
    for i in 0..k {
        let u = ease(ease(i as f64 / k as f64));
        pts.push(xy(m, s0 + (s1 - s0) * u, t0));
    }
    for i in 0..k {
        let u = ease(ease(i as f64 / k as f64));
        pts.push(xy(m, s1, t0 + (t1 - t0) * u));
    }
    for i in 0..k {
        let u = ease(ease(i as f64 / k as f64));
        pts.push(xy(m, s1 - (s1 - s0) * u, t1));
    }
    for i in 0..k {
        let u = ease(ease(i as f64 / k as f64));
        pts.push(xy(m, s0, t1 - (t1 - t0) * u));
    }
    let mut a = 0.0;
    for i in 0..pts.len() {
        let p = pts[i];
        let q = pts[(i + 1) % pts.len()];
        a += p[0] * q[1] - q[0] * p[1];
    }
    0.5 * a.abs()
}

#[test]
fn cells_of_a_grid_map_to_equal_areas() {
    let n = 6;
    for (a, b) in [
        (0.4, 0.9),
        (0.4, 0.15),
        (1.0, 0.0),
        (0.4, -0.2),
        (1.3, -0.5),
    ] {
        let cap = Cap::<f64>::from_angles(a, b).unwrap();
        let target = cap.projected_solid_angle() / (n * n) as f64;
        for (_, m) in projected_maps(cap) {
            let m = m.as_ref();
            for i in 0..n {
                for j in 0..n {
                    let (s0, s1) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
                    let (t0, t1) = (j as f64 / n as f64, (j + 1) as f64 / n as f64);
                    let area = cell_area(m, s0, s1, t0, t1, 2000);
                    assert_relative_eq!(area, target, max_relative = 2e-4);
                }
            }
        }
    }
}

#[test]
fn chi_square_of_samples_in_strips_of_known_area() {
    // Bins: vertical strips x ∈ [x_k, x_{k+1}] of the region, whose areas
    // come from integrating the membership test; samples from a fixed-seed
    // generator, so the test is deterministic.
    let bins = 10;
    let n = 100_000;
    for (a, b) in [
        (0.4, 0.9),
        (0.4, 0.15),
        (0.4, -0.2),
        (1.2, -0.9),
        (0.05, -0.04),
    ] {
        let cap = Cap::<f64>::from_angles(a, b).unwrap();
        let f = testkit::area_by_membership(a, b);
        // x-range of the region: from the membership test along y = 0 and
        // the ellipse (a conservative range; empty bins are merged below).
        let e = cap.ellipse();
        let x_lo = (e.centre_x - e.semi_x).max(-1.0);
        let edges: Vec<f64> = (0..=bins)
            .map(|k| x_lo + (1.0 - x_lo) * k as f64 / bins as f64)
            .collect();
        let cum: Vec<f64> = edges
            .iter()
            .map(|&c| testkit::area_left_of(a, b, c))
            .collect();
        let probs: Vec<f64> = (0..bins).map(|k| (cum[k + 1] - cum[k]) / f).collect();
        for (name, m) in projected_maps(cap) {
            let m = m.as_ref();
            let mut rng = Rng(42);
            let mut counts = vec![0usize; bins];
            for _ in 0..n {
                let d = m.sample([rng.uniform(), rng.uniform()]).unwrap().direction;
                let k = edges
                    .partition_point(|&c| c <= d.x)
                    .saturating_sub(1)
                    .min(bins - 1);
                counts[k] += 1;
            }
            let mut chi2 = 0.0;
            let mut dof = 0;
            for k in 0..bins {
                let expected = probs[k] * n as f64;
                if expected < 5.0 {
                    assert!(
                        counts[k] < 20,
                        "{name}: {} samples in a bin of area ~0",
                        counts[k]
                    );
                    continue;
                }
                chi2 += (counts[k] as f64 - expected).powi(2) / expected;
                dof += 1;
            }
            // p ≈ 1e-5 for ≤ 9 degrees of freedom.
            println!("α={a} β={b} {name}: χ² = {chi2:.1} with {} dof", dof - 1);
            assert!(chi2 < 40.0, "{name} α={a} β={b}: χ² = {chi2}");
        }
    }
}

#[test]
fn pdf_integrates_to_one_over_the_visible_cap() {
    // ∫ pdf dσ = Ω · mean of pdf over uniform cone samples (a stratified grid):
    // the cone covers the whole cap, visible or not.
    for (a, b) in [
        (0.4, 0.9),
        (0.4, 0.15),
        (1.0, 0.0),
        (0.4, -0.2),
        (1.2, -0.9),
    ] {
        let cap = Cap::<f64>::from_angles(a, b).unwrap();
        let cone = ConeSampler::new(cap);
        let k = 400;
        for (_, m) in projected_maps(cap) {
            let m = m.as_ref();
            let mut sum = 0.0;
            for i in 0..k {
                for j in 0..k {
                    let u = [(i as f64 + 0.5) / k as f64, (j as f64 + 0.5) / k as f64];
                    sum += m.pdf(cone.sample(u).unwrap().direction);
                }
            }
            let integral = cone.solid_angle() * sum / (k * k) as f64;
            assert_relative_eq!(integral, 1.0, max_relative = 2e-3);
        }
    }
}

#[test]
fn pdf_matches_the_density_of_the_map() {
    // The solid-angle density of ω(s, t) is 1 / |∂ω/∂s × ∂ω/∂t|.
    let mut rng = Rng(5);
    let h = 1e-6;
    let mut worst = 0.0f64;
    for _ in 0..300 {
        let a = 0.02 + 1.5 * rng.uniform();
        let b = -0.8 * a + (HALF_PI + 0.8 * a) * rng.uniform();
        let cap = Cap::<f64>::from_angles(a, b).unwrap();
        let (s, t) = (0.05 + 0.9 * rng.uniform(), 0.05 + 0.9 * rng.uniform());
        for m in maps(cap).iter().map(|(_, m)| m) {
            let w = |s: f64, t: f64| m.sample([s, t]).unwrap().direction;
            let ds = (w(s + h, t) - w(s - h, t)) * (0.5 / h);
            let dt = (w(s, t + h) - w(s, t - h)) * (0.5 / h);
            let density = 1.0 / ds.cross(dt).length();
            let pdf = m.pdf(w(s, t));
            worst = worst.max((pdf / density - 1.0).abs());
        }
    }
    println!("pdf vs map density: worst relative difference {worst:.2e}");
    assert!(worst < 1e-4);
}

#[test]
fn maps_are_continuous_across_the_case_boundaries() {
    for a in [0.01f64, 0.3, 1.2] {
        for b0 in [a, 0.0] {
            let below = Cap::<f64>::from_angles(a, b0 - 1e-9 * a).unwrap();
            let above = Cap::<f64>::from_angles(a, b0 + 1e-9 * a).unwrap();
            assert_ne!(below.visibility(), above.visibility());
            assert_relative_eq!(
                below.projected_solid_angle(),
                above.projected_solid_angle(),
                max_relative = 1e-6
            );
            for (s, t) in [(0.1, 0.2), (0.5, 0.5), (0.9, 0.7), (0.3, 0.99), (0.7, 0.03)] {
                let mut pairs: Vec<(BoxedSampler, BoxedSampler)> = vec![
                    (
                        Box::new(ParallelMap::new(below)),
                        Box::new(ParallelMap::new(above)),
                    ),
                    (
                        Box::new(RadialMap::new(below)),
                        Box::new(RadialMap::new(above)),
                    ),
                ];
                // Across β = α (a lune has no cut-disk map).
                if let (Some(m0), Some(m1)) = (CutDiskMap::new(below), CutDiskMap::new(above)) {
                    pairs.push((Box::new(m0), Box::new(m1)));
                }
                for (m0, m1) in pairs {
                    let d0 = m0.sample([s, t]).unwrap().direction;
                    let d1 = m1.sample([s, t]).unwrap().direction;
                    assert!(
                        (d0 - d1).length() < 1e-5 * a,
                        "α={a} β₀={b0} (s,t)=({s},{t}): {d0:?} vs {d1:?}"
                    );
                }
            }
        }
    }
}

/// Largest step between consecutive samples along the lines s = c and
/// t = c, with `n` steps.
fn largest_step(m: &dyn Sampler<f64>, c: f64, n: usize) -> f64 {
    let mut worst = 0.0f64;
    let mut prev = (
        m.sample([0.0, c]).unwrap().direction,
        m.sample([c, 0.0]).unwrap().direction,
    );
    for i in 1..=n {
        let u = i as f64 / n as f64;
        let next = (
            m.sample([u, c]).unwrap().direction,
            m.sample([c, u]).unwrap().direction,
        );
        worst = worst
            .max((next.0 - prev.0).length())
            .max((next.1 - prev.1).length());
        prev = next;
    }
    worst
}

#[test]
fn maps_are_continuous_in_s_and_t() {
    // A jump keeps the largest step between consecutive samples fixed as the
    // lines are refined; a continuous map's shrinks (at worst like h^(1/3),
    // at the ends where the chord closes like a square root, and only once
    // h is well below 1e-3: hence the 128-fold refinement).
    for (a, b) in [
        (0.3, 0.5),
        (0.3, 0.1),
        (0.3, -0.1),
        (1.0, 0.0),
        (0.00465, -0.004),
    ] {
        let cap = Cap::<f64>::from_angles(a, b).unwrap();
        for (name, m) in maps(cap) {
            for c in [0.37, 0.83] {
                let coarse = largest_step(m.as_ref(), c, 500);
                let fine = largest_step(m.as_ref(), c, 64_000);
                assert!(
                    fine <= 0.5 * coarse,
                    "{name} α={a} β={b} c={c}: {coarse:e} → {fine:e}"
                );
            }
        }
    }
}

#[test]
fn world_constructors_agree_with_angles() {
    let mut rng = Rng(3);
    for _ in 0..200 {
        let a = 0.01 + 1.4 * rng.uniform();
        let b = -a + (HALF_PI + a) * rng.uniform() * 0.999;
        let az = 6.0 * rng.uniform();
        // A shading point with a tilted normal: build an orthonormal frame.
        let n = Vec3::new(0.3 * rng.uniform(), -0.2, 1.0)
            .normalized()
            .unwrap();
        let f0 = projcap::Frame::from_normal(n);
        let (tx, ty) = (
            f0.x * az.cos() + f0.y * az.sin(),
            f0.y * az.cos() - f0.x * az.sin(),
        );
        let p = Vec3::new(1.0, 2.0, -0.5);
        let d = 3.0;
        let dir_local = (tx * b.cos() + n * b.sin()).normalized().unwrap();
        let centre = p + dir_local * d;
        let (cap_s, frame) = Cap::<f64>::from_sphere(p, n, centre, d * a.sin()).unwrap();
        let cap_a = Cap::<f64>::from_angles(a, b).unwrap();
        assert_eq!(cap_s.visibility(), cap_a.visibility());
        assert_relative_eq!(
            cap_s.projected_solid_angle(),
            cap_a.projected_solid_angle(),
            max_relative = 1e-9,
            epsilon = 1e-300
        );
        let (cap_d, frame_d) = Cap::<f64>::from_distant(n, dir_local, a).unwrap();
        assert_relative_eq!(
            cap_d.projected_solid_angle(),
            cap_a.projected_solid_angle(),
            max_relative = 1e-9,
            epsilon = 1e-300
        );
        // The frame: X towards the centre, Z the normal.
        assert!((frame.z - n).length() < 1e-12 && (frame.x - tx).length() < 1e-9);
        assert!((frame_d.x - tx).length() < 1e-9);
        let _ = ty;
        if cap_s.visibility() == Visibility::Hidden {
            continue;
        }
        // A local sample, taken to world space, points into the sphere.
        let m = ParallelMap::new(cap_s);
        let smp = m.sample([rng.uniform(), rng.uniform()]).unwrap();
        let w = smp.world_direction(&frame);
        let to_c = (centre - p).normalized().unwrap();
        let angle = 2.0 * ((w - to_c).length() / 2.0).asin();
        assert!(angle <= a + 1e-9, "{angle} > {a}");
        assert!(w.dot(n) >= -1e-12);
    }
    // Inside the light, and bad vectors.
    let z = Vec3::new(0.0, 0.0, 1.0);
    assert_eq!(
        Cap::<f64>::from_sphere(Vec3::default(), z, Vec3::new(0.5, 0.0, 0.0), 1.0).unwrap_err(),
        projcap::CapError::InsideLight
    );
    assert_eq!(
        Cap::<f64>::from_sphere(
            Vec3::default(),
            Vec3::default(),
            Vec3::new(5.0, 0.0, 0.0),
            1.0
        )
        .unwrap_err(),
        projcap::CapError::Degenerate
    );
    assert_eq!(
        Cap::<f32>::from_distant(Vec3::new(0.0, 0.0, 1.0), Vec3::new(f32::NAN, 0.0, 1.0), 0.1)
            .unwrap_err(),
        projcap::CapError::NotFinite
    );
    // A light at the zenith: any tangent X.
    let (cap, frame) =
        Cap::<f64>::from_sphere(Vec3::default(), z, Vec3::new(0.0, 0.0, 4.0), 1.0).unwrap();
    assert_eq!(cap.visibility(), Visibility::Full);
    assert!(frame.x.dot(z).abs() < 1e-15);
}

/// Each world-space input of the scene constructors (§8, §9) is judged on
/// its own: one non-finite vector or length gives `NotFinite` whatever the
/// others are; a radius of ±0 and an angular radius of 0, below 0 or past
/// π/2 give `ApertureOutOfRange`. The cone's constructors agree.
/// f32 caps from a scene keep what their f32 inputs carry (§8): against
/// the same constructor in f64 on the same f32 inputs (the truth: the same
/// formulas in higher precision), the mean errors of sin β and F stay
/// below what two roundings of each length gave, and the frame's normal
/// is correctly rounded where f64 is hardware. Random shading
/// points, normals and sphere lights; distant lights in the same
/// directions. (The worst cases are the inputs' own conditioning, not
/// bounded here.)
#[test]
fn f32_scene_caps_round_their_lengths_once() {
    let eps = f64::from(f32::EPSILON);
    for distant in [false, true] {
        let mut rng = Rng(if distant { 6 } else { 5 });
        let (mut n_caps, mut sum_sb, mut sum_f, mut worst_normal) = (0usize, 0.0, 0.0, 0.0f64);
        for _ in 0..40_000 {
            let mut g = || {
                Vec3::new(
                    (rng.uniform() * 4.0 - 2.0) as f32,
                    (rng.uniform() * 4.0 - 2.0) as f32,
                    (rng.uniform() * 2.0 - 0.5) as f32,
                )
            };
            let (p, n, c) = (g(), g(), g());
            let r = if distant {
                (rng.uniform() * 1.5 + 1e-4) as f32
            } else {
                (0.02 + rng.uniform()) as f32
            };
            let w = |v: Vec3<f32>| Vec3::new(f64::from(v.x), f64::from(v.y), f64::from(v.z));
            let (got, truth) = if distant {
                (
                    Cap::from_distant(n, c, r),
                    Cap::from_distant(w(n), w(c), f64::from(r)),
                )
            } else {
                (
                    Cap::from_sphere(p, n, c, r),
                    Cap::from_sphere(w(p), w(n), w(c), f64::from(r)),
                )
            };
            let (Ok((cap, frame)), Ok((cap64, frame64))) = (got, truth) else {
                continue;
            };
            let f64_area = cap64.projected_solid_angle();
            let f32_area = f64::from(cap.projected_solid_angle());
            // Caps whose case the f32 rounding can flip are the inputs'
            // conditioning, not the constructor's: skipped.
            if f64_area <= 0.0 || (f32_area / f64_area - 1.0).abs() > 1e-3 {
                continue;
            }
            n_caps += 1;
            let sb = cap64.sin_cos_beta().0;
            sum_sb +=
                (f64::from(cap.sin_cos_beta().0) - sb).abs() / sb.abs().max(1.0 / 256.0) / eps;
            sum_f += (f32_area / f64_area - 1.0).abs() / eps;
            for (a, b) in [
                (frame.z.x, frame64.z.x),
                (frame.z.y, frame64.z.y),
                (frame.z.z, frame64.z.z),
            ] {
                // In ulps of the component's binade.
                let ulp = f64::from(f32::EPSILON) * 2f64.powf(b.abs().log2().floor()).max(1e-30);
                worst_normal = worst_normal.max((f64::from(a) - b).abs() / ulp);
            }
        }
        let (mean_sb, mean_f) = (sum_sb / n_caps as f64, sum_f / n_caps as f64);
        println!(
            "distant {distant}: {n_caps} caps, mean |Δ sin β| {mean_sb:.3} ε, mean |ΔF|/F {mean_f:.3} ε, worst normal {worst_normal:.3} ulp"
        );
        assert!(n_caps > 20_000);
        // Measured on these caps, before (two roundings) → after: sphere
        // 1.455 → 1.293 and 4.004 → 3.475, distant 1.341 → 1.063 and
        // 3.830 → 2.762; the normal's worst 3.2 → 0.5 ulp.
        let (sb_bound, f_bound) = if distant { (1.20, 3.25) } else { (1.37, 3.70) };
        assert!(mean_sb <= sb_bound, "{mean_sb}");
        assert!(mean_f <= f_bound, "{mean_f}");
        if cfg!(any(target_arch = "x86_64", target_arch = "aarch64")) {
            assert!(worst_normal <= 0.5 + 1e-6, "{worst_normal}");
        }
    }
}

#[test]
fn scene_constructors_judge_each_input() {
    use projcap::CapError::{ApertureOutOfRange, NotFinite};
    let (p, n, c) = (
        Vec3::new(0.0f32, 0.0, 0.0),
        Vec3::new(0.0, 0.0, 1.0),
        Vec3::new(3.0, 0.0, 1.0),
    );
    let bad = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY];
    for x in bad {
        let v = Vec3::new(x, 0.0, 1.0);
        let sphere = [(v, n, c, 0.5), (p, v, c, 0.5), (p, n, v, 0.5), (p, n, c, x)];
        for (p, n, c, r) in sphere {
            assert_eq!(Cap::from_sphere(p, n, c, r).unwrap_err(), NotFinite);
            assert_eq!(ConeSampler::from_sphere(p, n, c, r).unwrap_err(), NotFinite);
        }
        for (n, l, a) in [(v, c, 0.3), (n, v, 0.3), (n, c, x)] {
            assert_eq!(Cap::from_distant(n, l, a).unwrap_err(), NotFinite);
            assert_eq!(ConeSampler::from_distant(n, l, a).unwrap_err(), NotFinite);
        }
    }
    for r in [0.0, -0.0, -0.5] {
        assert_eq!(
            Cap::from_sphere(p, n, c, r).unwrap_err(),
            ApertureOutOfRange
        );
        assert_eq!(
            ConeSampler::from_sphere(p, n, c, r).unwrap_err(),
            ApertureOutOfRange
        );
    }
    let past_half_pi = f32::from_bits(core::f32::consts::FRAC_PI_2.to_bits() + 1);
    for a in [0.0, -0.0, -0.3, past_half_pi, 2.0] {
        assert_eq!(Cap::from_distant(n, c, a).unwrap_err(), ApertureOutOfRange);
        assert_eq!(
            ConeSampler::from_distant(n, c, a).unwrap_err(),
            ApertureOutOfRange
        );
    }
    // The limits themselves are in the domain.
    assert!(Cap::from_distant(n, c, core::f32::consts::FRAC_PI_2).is_ok());
    assert!(Cap::from_sphere(p, n, c, f32::MIN_POSITIVE).is_ok());
}

/// A small sphere light a hair off the zenith (§8): its centre 1e-13 to
/// the side of the normal at distance 1e-3, so that the tangent towards it
/// is far above rounding (16·d·ε) and must be used. Samples on the rim of
/// every sampler stay within α of the true centre direction (f64, 1e-12):
/// a frame turned away from the centre would put them 2e-10 out.
#[test]
fn a_light_a_hair_off_the_zenith_keeps_its_azimuth() {
    let (p, n) = (Vec3::new(0.0f64, 0.0, 0.0), Vec3::new(0.0, 0.0, 1.0));
    let (d, r, off) = (1e-3, 6e-4, 1e-13);
    for (ox, oy) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
        let c = Vec3::new(ox * off, oy * off, d);
        let (cap, frame) = Cap::from_sphere(p, n, c, r).unwrap();
        let (cone, cone_frame) = ConeSampler::from_sphere(p, n, c, r).unwrap();
        let to_c = c.normalized().unwrap();
        let alpha = (r / c.length()).asin();
        let samplers: [(BoxedSampler, _); 3] = [
            (Box::new(ParallelMap::new(cap)), frame),
            (Box::new(RadialMap::new(cap)), frame),
            (Box::new(cone), cone_frame),
        ];
        for (m, f) in &samplers {
            for k in 0..16 {
                let t = k as f64 / 16.0;
                for s in [1.0, 0.999] {
                    let w = m.sample([s, t]).unwrap().world_direction(f);
                    let angle = 2.0 * ((w - to_c).length() / 2.0).asin();
                    assert!(angle <= alpha + 1e-12, "{angle} > {alpha} at ({s}, {t})");
                }
            }
        }
    }
}

/// The local frame of a light near the zenith (§8), for a normal off the
/// axes, from a sphere and from a distant light. Above rounding (the
/// tangential part longer than 16 d ε) X is the unit tangent towards the
/// light, and the frame is orthonormal to 4 ε, although v − h n leaves
/// rounding along n of relative size ε d/|v_t| (up to 1/16 here): the
/// Gram–Schmidt step removes it. Within rounding of the zenith (shorter
/// than 16 d ε, where the tangent is noise), the frame is the zenith's
/// own, `Frame::from_normal(n)`, bit for bit, whatever the noise.
fn check_frames_near_the_zenith<T: Scalar>() {
    let eps = T::EPSILON.to_f64();
    let n64 = [0.36, -0.48, 0.8];
    let t64 = [0.8, 0.6, 0.0];
    let p64 = [0.25, -0.5, 0.125];
    let vec = |x: [f64; 3]| Vec3::new(T::from_f64(x[0]), T::from_f64(x[1]), T::from_f64(x[2]));
    let f64s = |v: Vec3<T>| [v.x.to_f64(), v.y.to_f64(), v.z.to_f64()];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let (n, p, d) = (vec(n64), vec(p64), 2.0);
    let zenith = projcap::Frame::from_normal(n.normalized().unwrap());
    for delta in [
        1e-2,
        1e-4,
        300.0 * eps,
        40.0 * eps,
        24.0 * eps,
        8.0 * eps,
        2.0 * eps,
        0.0,
    ] {
        let (c, s) = (delta.cos(), delta.sin());
        let dir: [f64; 3] = core::array::from_fn(|i| n64[i] * c + t64[i] * s);
        let centre = vec(core::array::from_fn(|i| p64[i] + d * dir[i]));
        let (_, sphere) = Cap::from_sphere(p, n, centre, T::from_f64(0.1 * d)).unwrap();
        let (_, distant) = Cap::from_distant(n, vec(dir), T::from_f64(0.01)).unwrap();
        for (name, f) in [("sphere", sphere), ("distant", distant)] {
            let at = |what: &str| format!("{} {name} δ = {delta:e}: {what}", T::NAME);
            if delta < 10.0 * eps {
                assert_eq!(f, zenith, "{}", at("not the zenith's frame"));
                continue;
            }
            let (x, y, z) = (f64s(f.x), f64s(f.y), f64s(f.z));
            for (u, v, want, what) in [
                (x, x, 1.0, "|X|"),
                (y, y, 1.0, "|Y|"),
                (z, z, 1.0, "|Z|"),
                (x, y, 0.0, "X·Y"),
                (x, z, 0.0, "X·Z"),
                (y, z, 0.0, "Y·Z"),
            ] {
                let e = (dot(u, v) - want).abs();
                assert!(e <= 4.0 * eps, "{}", at(&format!("{what} off by {e:e}")));
            }
            assert!(dot(x, t64) >= 0.99, "{}", at("X not towards the light"));
        }
    }
}

#[test]
fn frames_near_the_zenith_are_orthonormal_or_the_zeniths() {
    check_frames_near_the_zenith::<f64>();
    check_frames_near_the_zenith::<f32>();
}

/// `invert` of a direction just outside the region gives the (s, t) of a
/// nearby boundary point (its contract): directions a distance δ beyond a
/// partially visible cap's tangency points (where the lune closes on the
/// horizon), outside the cap by the membership test, come back from
/// `sample(invert(d))` within 16 δ of d, for both maps (measured: 8.9 δ;
/// the region closes in a cusp at the tips).
#[test]
fn directions_beyond_the_tips_invert_to_nearby_points() {
    let mut outside = 0;
    for (a, b) in [
        (0.5f64, -0.2f64),
        (1.0, -0.6),
        (0.3, -0.05),
        (0.5, 0.2),
        (1.2, 0.4),
        (0.4, 0.0),
    ] {
        let cap = Cap::<f64>::from_angles(a, b).unwrap();
        let (xl, yl) = cap.tangency().unwrap();
        let maps: [BoxedSampler; 2] = [
            Box::new(ParallelMap::new(cap)),
            Box::new(RadialMap::new(cap)),
        ];
        for side in [1.0, -1.0] {
            // The tip on the horizon, and the horizon's tangent there
            // pointing away from the region.
            let tip = Vec3::new(xl, side * yl, 0.0);
            let (along, up) = (Vec3::new(-yl, side * xl, 0.0), Vec3::new(0.0, 0.0, 1.0));
            for delta in [1e-3, 1e-6] {
                for k in 0..=8 {
                    let phi = HALF_PI * k as f64 / 8.0;
                    let w = tip + (along * phi.cos() + up * phi.sin()) * delta;
                    let d = w.normalized().unwrap();
                    if in_cap(a, b, to_f64(d), 0.0) {
                        continue;
                    }
                    outside += 1;
                    for m in &maps {
                        let back = m.sample(m.invert(d).unwrap()).unwrap().direction;
                        let e = (back - d).length();
                        assert!(
                            e <= 16.0 * delta,
                            "{a} {b} {side} δ = {delta} φ = {phi}: {e}"
                        );
                    }
                }
            }
        }
    }
    assert!(outside >= 100, "{outside}");
}

#[test]
fn one_projected_sample_gives_the_exact_answer_for_a_diffuse_unoccluded_light() {
    // Outgoing radiance of a diffuse receiver (albedo ρ) lit by a light of
    // constant radiance Le: Lo = (ρ/π) Le F, F from integrating the
    // membership test (independent of the crate).
    let (rho, le) = (0.7, 3.0);
    for (a, b) in [
        (0.3, 0.5),
        (0.3, 0.1),
        (0.3, -0.1),
        (1.2, -0.9),
        (0.00465, -0.002),
    ] {
        let exact = rho / core::f64::consts::PI * le * testkit::area_by_membership(a, b);
        let cap = Cap::<f64>::from_angles(a, b).unwrap();
        let f = cap.projected_solid_angle();
        let mut rng = Rng(9);
        let mut cone_min = f64::INFINITY;
        let mut cone_max = 0.0f64;
        let cone = ConeSampler::new(cap);
        for _ in 0..64 {
            let u = [rng.uniform(), rng.uniform()];
            for (_, m) in projected_maps(cap) {
                let m = m.as_ref();
                let d = m.sample(u).unwrap().direction;
                // Le is seen only inside the cap; the estimator has no cosine.
                let li = if in_cap(a, b, to_f64(d), 1e-12) {
                    le
                } else {
                    0.0
                };
                let estimate = f * li * rho / core::f64::consts::PI;
                assert_relative_eq!(estimate, exact, max_relative = 1e-6);
            }
            let d = cone.sample(u).unwrap().direction;
            let estimate = cone.weight(d) * le * rho / core::f64::consts::PI;
            cone_min = cone_min.min(estimate);
            cone_max = cone_max.max(estimate);
        }
        // The cone baseline is noisy: its single-sample estimates spread.
        assert!(
            cone_max - cone_min > 0.1 * exact,
            "cone spread {cone_min}..{cone_max} vs {exact}"
        );
    }
}

#[test]
fn hidden_caps_and_bad_sample_coordinates() {
    let hidden = Cap::<f32>::from_angles(0.3, -0.4).unwrap();
    assert!(ParallelMap::new(hidden).sample([0.5, 0.5]).is_none());
    assert!(RadialMap::new(hidden).sample([0.5, 0.5]).is_none());
    assert!(ParallelMap::new(hidden)
        .invert(Vec3::new(1.0, 0.0, 0.0))
        .is_none());
    assert!(ConeSampler::new(hidden).sample([0.5, 0.5]).is_some());
    let cap = Cap::<f32>::from_angles(0.3, 0.1).unwrap();
    for (_, m) in maps(cap) {
        // NaN reads as 0, out-of-range values clamp.
        assert_eq!(m.sample([f32::NAN, 0.3]), m.sample([0.0, 0.3]));
        assert_eq!(m.sample([0.2, 7.0]), m.sample([0.2, 1.0]));
        assert_eq!(m.sample([-3.0, f32::NEG_INFINITY]), m.sample([0.0, 0.0]));
        assert!(m.invert(Vec3::new(f32::NAN, 0.0, 1.0)).is_none());
        assert_eq!(m.pdf(Vec3::new(0.0, 0.0, -1.0)), 0.0);
    }
}

proptest! {
    /// The cone's own scene constructors (§7, §8) give the sampler and frame
    /// of the cap route bit for bit, and the solid angle of the light seen
    /// from the point: 2π(1 − sqrt(1 − r²/d²)) from the lengths in f64 for
    /// a sphere, 4π sin²(α/2) for a distant light.
    #[test]
    fn cone_from_scene_matches_the_cap_route(
        p in prop::array::uniform3(-2.0f32..2.0),
        n in prop::array::uniform3(-1.0f32..1.0),
        c in prop::array::uniform3(-4.0f32..4.0),
        r in 0.001f32..1.5,
        l in prop::array::uniform3(-1.0f32..1.0),
        a in 0.0001f32..core::f32::consts::FRAC_PI_2,
        u in prop::array::uniform2(0.0f32..1.0),
    ) {
        let v = |x: [f32; 3]| Vec3::new(x[0], x[1], x[2]);
        let (p, n, c, l) = (v(p), v(n), v(c), v(l));
        let pairs = [
            (ConeSampler::from_sphere(p, n, c, r), Cap::from_sphere(p, n, c, r)),
            (ConeSampler::from_distant(n, l, a), Cap::from_distant(n, l, a)),
        ];
        for (own, via_cap) in pairs {
            match (own, via_cap) {
                (Ok((cone, f)), Ok((cap, g))) => {
                    prop_assert_eq!(cone, ConeSampler::new(cap));
                    prop_assert_eq!(f, g);
                    let (s0, s1) = (cone.sample(u), ConeSampler::new(cap).sample(u));
                    prop_assert_eq!(s0.map(|s| s.direction), s1.map(|s| s.direction));
                }
                (Err(e), Err(f)) => prop_assert_eq!(e, f),
                (x, y) => prop_assert!(false, "{:?} against {:?}", x.map(|_| ()), y.map(|_| ())),
            }
        }
        if let Ok((cone, _)) = ConeSampler::from_distant(n, l, a) {
            let half = (a as f64 / 2.0).sin();
            let omega = core::f64::consts::TAU * 2.0 * half * half;
            prop_assert!((cone.solid_angle() as f64 / omega - 1.0).abs() < 1e-5);
            let (cap, _) = Cap::from_distant(n, l, a).unwrap();
            prop_assert!((cap.solid_angle() as f64 / omega - 1.0).abs() < 1e-5);
        }
        if let Ok((cone, _)) = ConeSampler::from_sphere(p, n, c, r) {
            let (c64, p64) = (to_f64(c), to_f64(p));
            let d = (0..3).map(|k| (c64[k] - p64[k]).powi(2)).sum::<f64>().sqrt();
            let s = r as f64 / d;
            let omega = core::f64::consts::TAU * s * s / (1.0 + (1.0 - s * s).sqrt());
            prop_assert!((cone.solid_angle() as f64 / omega - 1.0).abs() < 1e-5);
        }
    }
}

/// The cone's own set-up from angles (§7): Ω = 4π sin²(α/2) in f64, its
/// weight Ω·max(z, 0), and its density: 1/Ω a hair inside the rim
/// (θ = 0.999 α from the centre), 0 a hair outside (1.001 α) and opposite
/// the centre, positive at every sample on the rim; both precisions.
#[test]
fn cone_from_angles_has_the_caps_solid_angle_and_membership() {
    fn check<T: Scalar>(tol: f64) {
        for (a, b) in [(0.001f64, 0.3), (0.1, -0.05), (0.7, 0.2), (1.5, 1.0)] {
            let cone = ConeSampler::<T>::from_angles(T::from_f64(a), T::from_f64(b)).unwrap();
            let (a, b) = (T::from_f64(a).to_f64(), T::from_f64(b).to_f64());
            let omega = 4.0 * core::f64::consts::PI * (a / 2.0).sin().powi(2);
            assert!(
                (cone.solid_angle().to_f64() / omega - 1.0).abs() <= tol,
                "{} α {a}",
                T::NAME
            );
            // Directions at angle θ from c = (cos β, 0, sin β), towards e₁ and e₂.
            let at = |th: f64, phi: f64| {
                let (c, e1) = ([b.cos(), 0.0, b.sin()], [-b.sin(), 0.0, b.cos()]);
                let w = [
                    th.cos() * c[0] + th.sin() * phi.cos() * e1[0],
                    th.sin() * phi.sin(),
                    th.cos() * c[2] + th.sin() * phi.cos() * e1[2],
                ];
                Vec3::new(T::from_f64(w[0]), T::from_f64(w[1]), T::from_f64(w[2]))
            };
            // The weight Ω·max(cos θ, 0) (§7) of directions above and below
            // the horizon, against Ω and z in f64.
            for (th, phi) in [(0.5, 0.0), (0.9, 2.0), (0.3, 3.5)] {
                let d = at(th * a, phi);
                let want = omega * d.z.to_f64().max(0.0);
                let got = cone.weight(d).to_f64();
                assert!(
                    (got - want).abs() <= tol * omega,
                    "{} weight {got} against {want}",
                    T::NAME
                );
            }
            // Every sample has a positive density, on the rim (s = 1) too;
            // t = 0 inverts to 0, not to its twin 1 ([0, 1) is the range).
            for k in 0..64 {
                let u = [T::ONE, T::from_f64(k as f64 / 64.0)];
                let smp = cone.sample(u).unwrap();
                assert!(
                    cone.pdf(smp.direction) > T::ZERO,
                    "{} α {a}: rim sample at t {k}/64",
                    T::NAME
                );
            }
            let d0 = cone.sample([T::HALF, T::ZERO]).unwrap().direction;
            assert_eq!(cone.invert(d0).unwrap()[1], T::ZERO);
            for phi in [0.0, 1.0, 2.5, 4.0] {
                let inside = cone.pdf(at(0.999 * a, phi)).to_f64();
                assert!(
                    (inside * omega - 1.0).abs() <= tol,
                    "{} α {a}: {inside}",
                    T::NAME
                );
                assert_eq!(cone.pdf(at(1.001 * a, phi)), T::ZERO, "{} α {a}", T::NAME);
                assert_eq!(cone.pdf(at(core::f64::consts::PI, phi)), T::ZERO);
            }
        }
    }
    check::<f32>(1e-5);
    check::<f64>(1e-12);
}

/// `RadialMap::for_single_sample` is the radial map of `RadialMap::new`:
/// the same plan and bit-identical samples wherever `new`'s plan needs no
/// evaluation at set-up, and on the lunes where it does (the tip chart's
/// knots, the χ series) the whole-lune tip chart, whose samples land on the
/// same rays within the search's tolerance: judged by the f64 map's inverse,
/// t within 1e-12 in f64 and, in f32, within the bound of the differential
/// fuzz target's order (4e-6 beyond 16 ε/sin α; measured: 3.5e-14 and 2.7e-7).
#[test]
fn the_single_sample_set_up_is_the_same_map() {
    use projcap::RadialPlan;
    fn worst<T: Scalar>() -> (f64, usize) {
        let (mut worst, mut judged) = (0.0f64, 0);
        for a in [1e-6, 1e-3, 0.05, 0.3, 0.8, 1.3, 1.55] {
            for rel in [-0.999, -0.9, -0.6, -0.3, -0.05, -1e-3, 0.0, 0.4, 0.99, 1.2] {
                let (ta, tb) = (T::from_f64(a), T::from_f64(a * rel));
                let (Ok(cap), Ok(c64)) = (
                    Cap::from_angles(ta, tb),
                    Cap::from_angles(ta.to_f64(), tb.to_f64()),
                ) else {
                    continue;
                };
                let (many, one) = (RadialMap::new(cap), RadialMap::for_single_sample(cap));
                let truth = RadialMap::new(c64);
                let tabled = matches!(
                    many.plan(),
                    RadialPlan::LuneThetaAndTip | RadialPlan::LuneChiSeries
                );
                if tabled {
                    assert!(
                        matches!(
                            one.plan(),
                            RadialPlan::LuneWholeTipChart | RadialPlan::LuneTheta
                        ),
                        "α={a} β={}: {:?}",
                        a * rel,
                        one.plan()
                    );
                } else {
                    assert_eq!(one.plan(), many.plan(), "α={a} β={}", a * rel);
                }
                for u in projcap::stratified::jittered(8, || T::HALF) {
                    let (Some(x), Some(y)) = (many.sample(u), one.sample(u)) else {
                        assert!(many.sample(u).is_none() && one.sample(u).is_none());
                        continue;
                    };
                    if !tabled {
                        assert_eq!(x.direction, y.direction, "α={a} β={} u={u:?}", a * rel);
                        continue;
                    }
                    let t = |d: Vec3<T>| {
                        let d = Vec3::new(d.x.to_f64(), d.y.to_f64(), d.z.to_f64());
                        truth.invert(d).unwrap()[1]
                    };
                    // What an f32 direction resolves (none of it in f64).
                    let floor = if T::NAME == "f32" {
                        16.0 * T::EPSILON.to_f64() / c64.sin_cos_alpha().0
                    } else {
                        0.0
                    };
                    let e = (t(x.direction) - t(y.direction)).abs();
                    let tol = if T::NAME == "f32" { 4e-6 } else { 1e-12 };
                    assert!(e <= tol + floor, "α={a} β={} u={u:?}: {e:e}", a * rel);
                    worst = worst.max(e);
                    judged += 1;
                }
            }
        }
        (worst, judged)
    }
    let (w64, n64) = worst::<f64>();
    let (w32, n32) = worst::<f32>();
    println!("single vs new: f64 {w64:.2e} over {n64}, f32 {w32:.2e} over {n32}");
    assert!(
        n64 >= 1000 && n32 >= 1000,
        "{n64} {n32} lune samples judged"
    );
}

/// `sample_batch` is `sample`, bit for bit, for every sampler and case
/// (fully visible caps, where the radial map computes whole batches in
/// passes; ellipse + lunes, whose batch runs its Kepler searches in
/// lockstep; the others, sampled one by one), with the exact search and
/// with budgets of 0, 1 and 2 evaluations (the searches' fallbacks), for
/// batch lengths around the radial batch's 16, slices of unequal lengths,
/// and points outside the square (clamped) — in both precisions. The count
/// returned is the shorter slice's length, and `out` past it is left as it
/// was.
#[test]
fn sample_batch_is_sample_bit_for_bit() {
    fn same<T: Scalar>(a: &Option<projcap::Sample<T>>, b: &Option<projcap::Sample<T>>) -> bool {
        match (a, b) {
            (None, None) => true,
            (Some(a), Some(b)) => {
                to_f64(a.direction).map(f64::to_bits) == to_f64(b.direction).map(f64::to_bits)
                    && a.iterations == b.iterations
                    && a.converged == b.converged
            }
            _ => false,
        }
    }
    fn check<T: Scalar>() {
        let mut rng = Rng(18);
        let edges = [0.0, 1.0, -0.5, 2.0, f64::NAN, 0.5];
        let mut us: Vec<[T; 2]> = Vec::new();
        for i in 0..70 {
            let (a, b) = if i < 12 {
                (edges[i % 6], edges[(i / 6 + 3) % 6])
            } else {
                (rng.uniform(), rng.uniform())
            };
            us.push([T::from_f64(a), T::from_f64(b)]);
        }
        let mut caps = Vec::new();
        for _ in 0..60 {
            let a = (0.001 + 1.5 * rng.uniform()).min(HALF_PI);
            let b = match caps.len() % 5 {
                0 => a + (HALF_PI - a) * rng.uniform(),
                1 => a * rng.uniform(),
                2 => -a * rng.uniform(),
                // Thin lunes (their areas' own forms, §12).
                3 => -a * (1.0 - 1e-3 * rng.uniform()),
                _ => -a - 0.1 * rng.uniform(),
            };
            caps.push((a, b.clamp(-HALF_PI, HALF_PI)));
        }
        let mut batches = 0;
        for (a, b) in caps {
            let cap = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(b)).unwrap();
            let budget = |max_iterations| RootOptions {
                max_iterations,
                tolerance_ulps: 4,
            };
            let mut samplers: Vec<Box<dyn Sampler<T>>> = vec![
                Box::new(ConeSampler::new(cap)),
                Box::new(AutoMap::new(cap)),
                Box::new(ParallelMap::new(cap)),
                Box::new(RadialMap::new(cap)),
                Box::new(RadialMap::for_single_sample(cap)),
                Box::new(RadialMap::for_many_samples(cap)),
                Box::new(RadialMap::new(cap).with_root_options(budget(0))),
                Box::new(RadialMap::new(cap).with_root_options(budget(1))),
                Box::new(RadialMap::new(cap).with_root_options(budget(2))),
                Box::new(ParallelMap::new(cap).with_root_options(budget(0))),
                Box::new(ParallelMap::new(cap).with_root_options(budget(1))),
                Box::new(ParallelMap::new(cap).with_root_options(budget(2))),
            ];
            if let Some(m) = CutDiskMap::new(cap) {
                samplers.push(Box::new(m));
            }
            for m in &samplers {
                for (n_us, n_out) in [
                    (0, 0),
                    (1, 1),
                    (15, 15),
                    (16, 16),
                    (17, 17),
                    (40, 33),
                    (33, 40),
                    (70, 70),
                ] {
                    let marker = Some(projcap::Sample {
                        direction: Vec3::new(T::from_f64(9.0), T::ZERO, T::ZERO),
                        iterations: 99,
                        converged: false,
                    });
                    let mut out = vec![marker; n_out];
                    let n = m.sample_batch(&us[..n_us], &mut out);
                    assert_eq!(n, n_us.min(n_out), "{} ({a}, {b})", T::NAME);
                    for (i, o) in out.iter().enumerate() {
                        let want = if i < n { m.sample(us[i]) } else { marker };
                        assert!(
                            same(o, &want),
                            "{} ({a}, {b}) {n_us}/{n_out} point {i}: {o:?} against {want:?}",
                            T::NAME
                        );
                    }
                    batches += 1;
                }
            }
        }
        assert!(batches > 0);
    }
    check::<f32>();
    check::<f64>();
}

/// The same map (every field) with the same samples bit for bit
/// (direction, evaluations, convergence) at `us`.
fn same_map<T: Scalar, M: Sampler<T> + PartialEq + core::fmt::Debug>(
    got: M,
    want: M,
    us: &[[T; 2]],
    at: &str,
) {
    let bits = |x: Option<projcap::Sample<T>>| {
        x.map(|x| {
            (
                to_f64(x.direction).map(f64::to_bits),
                x.iterations,
                x.converged,
            )
        })
    };
    assert_eq!(got, want, "{at}");
    for &u in us {
        assert_eq!(bits(got.sample(u)), bits(want.sample(u)), "{at} u={u:?}");
    }
}

/// The square's points of the from-constructors' tests: 12 on the edges
/// and outside (0, 1, −½, 2, NaN, ½ paired), then random ones.
fn square_points<T: Scalar>(rng: &mut Rng, n: usize) -> Vec<[T; 2]> {
    let edges = [0.0, 1.0, -0.5, 2.0, f64::NAN, 0.5];
    (0..n)
        .map(|i| {
            let (s, t) = if i < 12 {
                (edges[i % 6], edges[(i / 6 + 3) % 6])
            } else {
                (rng.uniform(), rng.uniform())
            };
            [T::from_f64(s), T::from_f64(t)]
        })
        .collect()
}

/// Each map's `from_angles_or_hidden(α, β)` (`AutoMap`'s, `ParallelMap`'s,
/// `RadialMap`'s) is its `new(Cap::from_angles(α, β)?)`: the same map
/// (every field), and the same samples bit for bit
/// (direction, evaluations, convergence) at points inside, on the edges of
/// and outside the square, on every case: fully visible caps (including
/// β = α exactly and β = π/2), ellipse + lunes, lunes (thin ones too),
/// hidden caps and caps too small to see. For input `Cap::from_angles`
/// refuses (NaN, infinite, α ∉ (0, π/2], |β| > π/2) it is the map of a
/// hidden cap, with no sample and density 0. Both precisions.
#[test]
fn from_angles_or_hidden_is_new_of_from_angles() {
    fn check<T: Scalar>() -> [usize; 5] {
        let mut rng = Rng(24);
        let us: Vec<[T; 2]> = square_points(&mut rng, 40);
        let mut angles: Vec<(T, T)> = Vec::new();
        for i in 0..600 {
            let a = (0.001 + 1.5 * rng.uniform()).min(HALF_PI);
            let b = match i % 6 {
                0 => a + (HALF_PI - a) * rng.uniform(),
                1 => a * rng.uniform(),
                2 => -a * rng.uniform(),
                3 => -a * (1.0 - 1e-3 * rng.uniform()),
                4 => -a - 0.1 * rng.uniform(),
                _ => a,
            };
            angles.push((T::from_f64(a), T::from_f64(b.clamp(-HALF_PI, HALF_PI))));
        }
        let pi2 = T::FRAC_PI_2;
        let tiny = T::MIN_POSITIVE;
        for (a, b) in [
            (pi2, pi2),
            (pi2, T::ZERO),
            (tiny, tiny),
            (tiny, pi2),
            (T::from_f64(1e-30), T::from_f64(0.5)),
            (T::from_f64(0.3), pi2),
            (T::from_f64(f64::NAN), T::ONE),
            (T::ONE, T::from_f64(f64::NAN)),
            (T::from_f64(f64::INFINITY), T::ONE),
            (T::ZERO, T::ONE),
            (-T::ONE, T::ONE),
            (T::from_f64(1.6), T::from_f64(1.6)),
            (T::ONE, T::from_f64(1.6)),
            (T::ONE, T::from_f64(-1.6)),
        ] {
            angles.push((a, b));
        }
        // Hidden, lune, ellipse + lune, fully visible, refused.
        let mut by_case = [0usize; 5];
        for (a, b) in angles {
            let at = format!("{} ({a:?}, {b:?})", T::NAME);
            let map = AutoMap::from_angles_or_hidden(a, b);
            let Ok(cap) = Cap::from_angles(a, b) else {
                let parallel = ParallelMap::from_angles_or_hidden(a, b);
                let radial = RadialMap::from_angles_or_hidden(a, b);
                for c in [map.cap(), parallel.cap(), radial.cap()] {
                    assert_eq!(c.visibility(), Visibility::Hidden, "{at}");
                }
                for &u in &us {
                    assert!(map.sample(u).is_none(), "{at}");
                    assert!(
                        parallel.sample(u).is_none() && radial.sample(u).is_none(),
                        "{at}"
                    );
                }
                let d = Vec3::new(T::ZERO, T::ZERO, T::ONE);
                assert_eq!(map.pdf(d), T::ZERO);
                by_case[4] += 1;
                continue;
            };
            same_map(map, AutoMap::new(cap), &us, &at);
            same_map(
                ParallelMap::from_angles_or_hidden(a, b),
                ParallelMap::new(cap),
                &us,
                &at,
            );
            same_map(
                RadialMap::from_angles_or_hidden(a, b),
                RadialMap::new(cap),
                &us,
                &at,
            );
            by_case[cap.visibility() as usize] += 1;
        }
        by_case
    }
    for counts in [check::<f32>(), check::<f64>()] {
        assert!(counts.iter().all(|&n| n >= 8), "{counts:?}");
    }
}

/// Each map's `from_sphere_or_hidden` and `from_distant_or_hidden`
/// (`AutoMap`'s, `ParallelMap`'s, `RadialMap`'s) are its `new` of
/// `Cap::from_sphere`'s and `Cap::from_distant`'s cap with its frame: the same map (every field), the same frame, and the same
/// samples bit for bit, on scenes of every case (fully visible, ellipse +
/// lune, lune, hidden; the light at the zenith and on the horizon; tiny and
/// hemisphere-wide lights; normals not of unit length). For input those
/// constructors refuse (a point inside the sphere, a zero normal or
/// direction, radius ≤ 0 or an angular radius outside (0, π/2], NaN or
/// infinite values) it is the map of a hidden cap, with no sample and
/// density 0, and the world's axes. Both precisions.
#[test]
fn from_sphere_and_distant_or_hidden_are_new_of_their_caps() {
    fn check<T: Scalar>() -> [usize; 5] {
        let mut rng = Rng(25);
        let us: Vec<[T; 2]> = square_points(&mut rng, 40);
        let v = |x: f64, y: f64, z: f64| Vec3::new(T::from_f64(x), T::from_f64(y), T::from_f64(z));
        let axes = projcap::Frame {
            x: v(1.0, 0.0, 0.0),
            y: v(0.0, 1.0, 0.0),
            z: v(0.0, 0.0, 1.0),
        };
        // Hidden, lune, ellipse + lune, fully visible, refused.
        let mut by_case = [0usize; 5];
        type Made<T> = (
            (AutoMap<T>, projcap::Frame<T>),
            (ParallelMap<T>, projcap::Frame<T>),
            (RadialMap<T>, projcap::Frame<T>),
        );
        let mut judge = |made: Made<T>,
                         want: Result<(Cap<T>, projcap::Frame<T>), projcap::CapError>,
                         at: &str| {
            let ((map, frame), (parallel, pf), (radial, rf)) = made;
            match want {
                Ok((cap, want_frame)) => {
                    for f in [frame, pf, rf] {
                        assert_eq!(f, want_frame, "{at}");
                    }
                    same_map(map, AutoMap::new(cap), &us, at);
                    same_map(parallel, ParallelMap::new(cap), &us, at);
                    same_map(radial, RadialMap::new(cap), &us, at);
                    by_case[cap.visibility() as usize] += 1;
                }
                Err(_) => {
                    for c in [map.cap(), parallel.cap(), radial.cap()] {
                        assert_eq!(c.visibility(), Visibility::Hidden, "{at}");
                    }
                    for f in [frame, pf, rf] {
                        assert_eq!(f, axes, "{at}");
                    }
                    assert!(us.iter().all(|&u| map.sample(u).is_none()), "{at}");
                    assert!(us.iter().all(|&u| parallel.sample(u).is_none()), "{at}");
                    assert!(us.iter().all(|&u| radial.sample(u).is_none()), "{at}");
                    assert_eq!(map.pdf(v(0.0, 0.0, 1.0)), T::ZERO, "{at}");
                    by_case[4] += 1;
                }
            }
        };
        let sphere = |p, n, c, r| {
            (
                AutoMap::from_sphere_or_hidden(p, n, c, r),
                ParallelMap::from_sphere_or_hidden(p, n, c, r),
                RadialMap::from_sphere_or_hidden(p, n, c, r),
            )
        };
        let distant = |n, l, a| {
            (
                AutoMap::from_distant_or_hidden(n, l, a),
                ParallelMap::from_distant_or_hidden(n, l, a),
                RadialMap::from_distant_or_hidden(n, l, a),
            )
        };
        // Scenes: a random point and normal (not of unit length), the
        // light's centre at distance d in the direction of elevation β
        // (random azimuth), a sphere of radius d sin α and a distant light
        // of aperture α.
        for i in 0..900 {
            let a = (0.001 + 1.5 * rng.uniform()).min(HALF_PI);
            let b = match i % 6 {
                0 => a + (HALF_PI - a) * rng.uniform(),
                1 => a * rng.uniform(),
                2 => -a * rng.uniform(),
                3 => -a - 0.1 * rng.uniform(),
                4 => HALF_PI,
                _ => 0.0,
            }
            .clamp(-HALF_PI, HALF_PI);
            let nz = [
                rng.uniform() - 0.5,
                rng.uniform() - 0.5,
                rng.uniform() - 0.5,
            ];
            let len = (nz[0] * nz[0] + nz[1] * nz[1] + nz[2] * nz[2])
                .sqrt()
                .max(1e-3);
            let n = [nz[0] / len, nz[1] / len, nz[2] / len];
            // A tangent t ⊥ n and the light's direction cos β t + sin β n.
            let pick = if n[0].abs() < 0.9 {
                [1.0, 0.0, 0.0]
            } else {
                [0.0, 1.0, 0.0]
            };
            let dot = pick[0] * n[0] + pick[1] * n[1] + pick[2] * n[2];
            let t0 = [
                pick[0] - dot * n[0],
                pick[1] - dot * n[1],
                pick[2] - dot * n[2],
            ];
            let tl = (t0[0] * t0[0] + t0[1] * t0[1] + t0[2] * t0[2]).sqrt();
            let w = [
                n[1] * t0[2] - n[2] * t0[1],
                n[2] * t0[0] - n[0] * t0[2],
                n[0] * t0[1] - n[1] * t0[0],
            ];
            let phi = core::f64::consts::TAU * rng.uniform();
            let (sp, cp) = phi.sin_cos();
            let dir: Vec<f64> = (0..3)
                .map(|k| b.cos() * (cp * t0[k] / tl + sp * w[k] / tl) + b.sin() * n[k])
                .collect();
            let d = 0.5 + 10.0 * rng.uniform();
            let p = [
                rng.uniform() * 4.0 - 2.0,
                rng.uniform() * 4.0 - 2.0,
                rng.uniform(),
            ];
            let scale = 0.5 + 3.0 * rng.uniform();
            let point = v(p[0], p[1], p[2]);
            let normal = v(n[0] * scale, n[1] * scale, n[2] * scale);
            let centre = v(p[0] + d * dir[0], p[1] + d * dir[1], p[2] + d * dir[2]);
            let radius = T::from_f64(d * a.sin());
            let at = format!("{} sphere {i} (α {a}, β {b})", T::NAME);
            judge(
                sphere(point, normal, centre, radius),
                Cap::from_sphere(point, normal, centre, radius),
                &at,
            );
            let direction = v(dir[0] * scale, dir[1] * scale, dir[2] * scale);
            let at = format!("{} distant {i} (α {a}, β {b})", T::NAME);
            judge(
                distant(normal, direction, T::from_f64(a)),
                Cap::from_distant(normal, direction, T::from_f64(a)),
                &at,
            );
        }
        // Refused input, and the edges of the domain.
        let o = v(0.0, 0.0, 0.0);
        let up = v(0.0, 0.0, 1.0);
        let nan = T::from_f64(f64::NAN);
        let inf = T::from_f64(f64::INFINITY);
        for (point, normal, centre, radius) in [
            (o, up, v(0.0, 0.0, 1.0), T::from_f64(2.0)),
            (o, up, v(0.0, 0.0, 1.0), T::ONE),
            (o, o, v(0.0, 0.0, 3.0), T::ONE),
            (o, up, v(3.0, 0.0, 0.0), T::ZERO),
            (o, up, v(3.0, 0.0, 0.0), -T::ONE),
            (o, up, v(3.0, 0.0, 0.0), nan),
            (v(nan.to_f64(), 0.0, 0.0), up, v(3.0, 0.0, 0.0), T::ONE),
            (o, up, v(inf.to_f64(), 0.0, 0.0), T::ONE),
            (o, up, v(0.0, 0.0, 3.0), T::ONE),
            (o, up, v(3.0, 0.0, 0.0), T::ONE),
            (o, up, v(0.0, 0.0, -3.0), T::ONE),
            (o, up, v(1e30, 0.0, 1e29), T::from_f64(1e-20)),
        ] {
            let at = format!(
                "{} sphere {point:?} {normal:?} {centre:?} {radius:?}",
                T::NAME
            );
            judge(
                sphere(point, normal, centre, radius),
                Cap::from_sphere(point, normal, centre, radius),
                &at,
            );
        }
        for (normal, direction, alpha) in [
            (o, up, T::from_f64(0.1)),
            (up, o, T::from_f64(0.1)),
            (up, up, T::ZERO),
            (up, up, T::from_f64(1.6)),
            (up, up, nan),
            (up, v(1.0, 0.0, 0.0), inf),
            (up, up, T::FRAC_PI_2),
            (up, v(1.0, 0.0, 0.0), T::FRAC_PI_2),
            (up, v(1.0, 0.0, -1e-3), T::from_f64(0.01)),
        ] {
            let at = format!("{} distant {normal:?} {direction:?} {alpha:?}", T::NAME);
            judge(
                distant(normal, direction, alpha),
                Cap::from_distant(normal, direction, alpha),
                &at,
            );
        }
        by_case
    }
    for counts in [check::<f32>(), check::<f64>()] {
        assert!(counts.iter().all(|&n| n >= 8), "{counts:?}");
    }
}

/// The parallel lune batch's lanes (§18: where sin α ≤ ½ its guesses, its
/// first round's evaluations and its first steps are vectors, with the
/// branches of `Search::advance` as selects, and its second round's
/// evaluations too, where a search goes on) against `sample`, bit for bit
/// with the evaluations made: 600 lunes of the bench's apertures
/// (α ∈ [0.01, 0.52], β ∈ (−α, 0), a third of them thin: the closed form,
/// the tangent form and, where that is not kept, the series), 64 points
/// each, at the exact budget and budgets 1 and 2, in both precisions.
#[test]
fn lune_batch_lanes_are_sample_bit_for_bit() {
    fn check<T: Scalar>() -> usize {
        let mut rng = Rng(21);
        let us: Vec<[T; 2]> = (0..64)
            .map(|_| [T::from_f64(rng.uniform()), T::from_f64(rng.uniform())])
            .collect();
        let mut compared = 0;
        for i in 0..600 {
            let a = 0.01 + 0.51 * rng.uniform();
            let b = if i % 3 == 0 {
                -a * (1.0 - 10f64.powf(-1.0 - 5.0 * rng.uniform()))
            } else {
                -a * rng.uniform()
            };
            let cap = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(b)).unwrap();
            for budget in [None, Some(1), Some(2)] {
                let mut m = ParallelMap::new(cap);
                if let Some(max_iterations) = budget {
                    m = m.with_root_options(RootOptions {
                        max_iterations,
                        tolerance_ulps: 4,
                    });
                }
                let mut out = vec![None; us.len()];
                m.sample_batch(&us, &mut out);
                for (u, o) in us.iter().zip(&out) {
                    let want = m.sample(*u);
                    let same = match (o, &want) {
                        (Some(a), Some(b)) => {
                            to_f64(a.direction).map(f64::to_bits)
                                == to_f64(b.direction).map(f64::to_bits)
                                && a.iterations == b.iterations
                                && a.converged == b.converged
                        }
                        (None, None) => true,
                        _ => false,
                    };
                    assert!(
                        same,
                        "{} α={a} β={b} {budget:?} {u:?}: {o:?} against {want:?}",
                        T::NAME
                    );
                    compared += 1;
                }
            }
        }
        compared
    }
    assert_eq!(check::<f32>() + check::<f64>(), 2 * 600 * 3 * 64);
}

/// `AutoMap` is the map §19 gives the cap's case, read from the angles (a
/// lune, −α < β < 0: the parallel map; an ellipse + lune, 0 ≤ β < α: the
/// cut-disk map; else the radial map): the same
/// samples, inverses and root-finder settings bit for bit, and its weight
/// and densities those of §2 for the cap's F (F, 1/F, cos θ / F).
#[test]
fn auto_map_is_the_map_its_case_asks_for() {
    fn check<T: Scalar>() {
        let mut rng = Rng(20);
        let budget0 = RootOptions {
            max_iterations: 0,
            tolerance_ulps: 4,
        };
        let mut seen = [0usize; 3];
        for i in 0..200 {
            let a = (0.001 + 1.5 * rng.uniform()).min(HALF_PI);
            let b = match i % 5 {
                0 => a + (HALF_PI - a) * rng.uniform(),
                1 => a * rng.uniform(),
                2 => -a * rng.uniform(),
                3 => -a * (1.0 - 1e-3 * rng.uniform()),
                _ => -a - 0.1 * rng.uniform(),
            };
            let cap = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(b.max(-HALF_PI))).unwrap();
            let f = cap.projected_solid_angle();
            let lune = b < 0.0 && f > T::ZERO;
            // From the angles as the precision holds them (β < α in T).
            let ellipse_lune = !lune && b >= 0.0 && T::from_f64(b) < T::from_f64(a) && f > T::ZERO;
            let auto = AutoMap::new(cap);
            assert_eq!(matches!(auto, AutoMap::Parallel(_)), lune, "α={a} β={b}");
            assert_eq!(
                matches!(auto, AutoMap::CutDisk(_)),
                ellipse_lune,
                "α={a} β={b}"
            );
            seen[usize::from(lune) + 2 * usize::from(ellipse_lune)] += 1;
            assert_eq!(auto.cap(), &cap);
            let chosen: Box<dyn Sampler<T>> = if lune {
                Box::new(ParallelMap::new(cap))
            } else if ellipse_lune {
                Box::new(CutDiskMap::new(cap).unwrap())
            } else {
                Box::new(RadialMap::new(cap))
            };
            let chosen0: Box<dyn Sampler<T>> = if lune {
                Box::new(ParallelMap::new(cap).with_root_options(budget0))
            } else if ellipse_lune {
                // A closed form: the budget changes nothing.
                Box::new(CutDiskMap::new(cap).unwrap())
            } else {
                Box::new(RadialMap::new(cap).with_root_options(budget0))
            };
            let auto0 = auto.with_root_options(budget0);
            for _ in 0..4 {
                let u = [T::from_f64(rng.uniform()), T::from_f64(rng.uniform())];
                assert_eq!(auto.sample(u), chosen.sample(u), "α={a} β={b}");
                assert_eq!(auto0.sample(u), chosen0.sample(u), "α={a} β={b}, budget 0");
                let Some(s) = auto.sample(u) else {
                    assert_eq!(f, T::ZERO, "α={a} β={b}: None for a visible cap");
                    continue;
                };
                let d = s.direction;
                assert_eq!(auto.invert(d), chosen.invert(d));
                assert_eq!(auto.weight(d), f);
                let eps = T::EPSILON.to_f64();
                let (pdf, ppdf) = (auto.pdf(d).to_f64(), auto.projected_pdf(d).to_f64());
                let f = f.to_f64();
                let z = d.z.to_f64().max(0.0);
                assert!(
                    (ppdf * f - 1.0).abs() <= 4.0 * eps,
                    "projected pdf {ppdf} F {f}"
                );
                assert!(
                    (pdf * f - z).abs() <= 8.0 * eps * z.max(f64::MIN_POSITIVE),
                    "pdf {pdf}"
                );
            }
        }
        assert!(seen.iter().all(|&n| n > 30), "{seen:?}");
    }
    check::<f32>();
    check::<f64>();
}

/// The cut-disk map's inverse reads which part a direction is on, and the
/// ellipse's ξ, from 1 − x = (y² + z²)/(1 + x): on a small cap near the
/// horizon the whole ellipse part lies within an ulp or two of x = 1 in
/// f32, so the f32 sample's x cannot place it, while y and z do. f32
/// samples of such ellipse + lunes, inverted by the f64 map, land within
/// 1e-5 of their (s, t) (the lab's stability grid found 0.49 when the part
/// was told from x).
#[test]
fn cut_disk_inverse_places_small_caps_near_the_horizon() {
    let mut worst = (0.0f64, 0.0f64, 0.0f64);
    for i in 0..24 {
        let a = 10f64.powf(-4.0 + 2.5 * i as f64 / 23.0);
        for frac in [1e-3, 0.01, 0.03, 0.1, 0.5, 0.9] {
            let (a32, b32) = (a as f32, (a * frac) as f32);
            let c32 = Cap::<f32>::from_angles(a32, b32).unwrap();
            let c64 = Cap::<f64>::from_angles(a32 as f64, b32 as f64).unwrap();
            let (m32, m64) = (CutDiskMap::new(c32).unwrap(), CutDiskMap::new(c64).unwrap());
            for j in 0..25 {
                let u = [
                    0.02 + 0.96 * (j % 5) as f64 / 4.0,
                    0.02 + 0.96 * (j / 5) as f64 / 4.0,
                ];
                let d = m32.sample([u[0] as f32, u[1] as f32]).unwrap().direction;
                let d64 = Vec3::new(d.x as f64, d.y as f64, d.z as f64);
                let [s, t] = m64.invert(d64).unwrap();
                let e = (s - u[0] as f32 as f64)
                    .abs()
                    .max((t - u[1] as f32 as f64).abs());
                if e > worst.0 {
                    worst = (e, a, frac);
                }
            }
        }
    }
    println!("cut-disk f32 → f64 inverse on small caps: worst {worst:?}");
    assert!(worst.0 <= 1e-5, "{worst:?}");
}

/// On the circle segment, where a chord's ends are on the horizon, the
/// cut-disk map's inverse forms a small s as z² / (2 sin ω (sin ω − y))
/// from the direction's z, not as ½ + y / (2 sin ω), whose sum cancels
/// (§20): the round trip keeps s's relative precision down to s = 1e-9.
#[test]
fn cut_disk_inverse_keeps_a_small_s_on_the_circle_segment() {
    let mut worst = 0.0f64;
    for (a, b) in [(0.3, 0.1), (0.05, 0.002), (1.2, 0.2), (0.01, 0.001)] {
        let m = CutDiskMap::<f64>::from_angles(a, b).unwrap();
        for t in [0.97, 0.99, 0.999] {
            for s in [1e-9, 1e-6, 1e-3] {
                let d = m.sample([s, t]).unwrap().direction;
                // On the circle segment: beyond the tangency chord.
                let (xl, _) = m.cap().tangency().unwrap();
                assert!(d.x >= xl, "α={a} β={b} t={t}: not on the circle segment");
                let [si, _] = m.invert(d).unwrap();
                worst = worst.max((si / s - 1.0).abs());
            }
        }
    }
    println!("cut-disk small s on the circle segment: worst relative {worst:e}");
    assert!(worst <= 1e-12, "{worst:e}");
}

/// At β = 0 the ellipse is a segment (a_x = 0) and the cut-disk map's
/// region is the circle segment alone: a direction a hair short of the
/// tangency chord (outside the region) inverts to the nearby chord's (s, t)
/// by the circle segment's formulas, not to the empty ellipse part's (§20).
#[test]
fn cut_disk_inverse_at_a_horizon_centre_reads_the_circle_segment() {
    for a in [0.3f64, 1.0] {
        let m = CutDiskMap::<f64>::from_angles(a, 0.0).unwrap();
        let (xl, yl) = m.cap().tangency().unwrap();
        for frac in [-0.5, 0.25, 0.5] {
            let x = xl * (1.0 - 1e-9);
            let y = frac * yl;
            let z = (1.0 - x * x - y * y).sqrt();
            let [s, t] = m.invert(Vec3::new(x, y, z)).unwrap();
            let want = 0.5 * (1.0 + y / y.hypot(z));
            assert!(
                (s - want).abs() < 1e-6 && t < 1e-6,
                "α={a}: ({s}, {t}), want s = {want}"
            );
        }
    }
}
