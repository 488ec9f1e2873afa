//! Samples of both projected maps against the exact maps computed by
//! `tests/data/gen_truth.py` (mpmath, 60 digits): the error of each returned
//! direction, judged by its two smaller components, is turned into errors in
//! s and t through the exact inverse map's derivatives.

use projcap_testkit as testkit;

use projcap::stratified::jittered;
use projcap::{AutoMap, Cap, CutDiskMap, ParallelMap, RadialMap, Sampler, Scalar};

/// The sampler a test's map name stands for: "parallel", "radial",
/// "cutdisk" (`CutDiskMap`, whose rows are caps with β ≥ 0, §20), or
/// "auto" (`AutoMap`, judged on each row by the truth of the map it
/// chooses for that row's cap), "radial-single" (the radial map set up for one sample,
/// `RadialMap::for_single_sample`, judged by the radial map's truth), or
/// "radial-many" (set up for many, `RadialMap::for_many_samples`, judged
/// the same way).
fn sampler<T: Scalar>(map: &str, cap: Cap<T>) -> Box<dyn Sampler<T>> {
    match map {
        "parallel" => Box::new(ParallelMap::new(cap)),
        "radial" => Box::new(RadialMap::new(cap)),
        "auto" => Box::new(AutoMap::new(cap)),
        "cutdisk" => Box::new(CutDiskMap::new(cap).expect("a cap with β ≥ 0")),
        "radial-single" => Box::new(RadialMap::for_single_sample(cap)),
        "radial-many" => Box::new(RadialMap::for_many_samples(cap)),
        _ => panic!("no map {map}"),
    }
}

/// The truth table's name of a test's map (its set-ups share its truth).
fn table_name(map: &str) -> &str {
    map.strip_suffix("-single")
        .or_else(|| map.strip_suffix("-many"))
        .unwrap_or(map)
}

/// Whether a truth row judges a test's map: its table's, or for "auto"
/// the table of the map §19 gives the row's cap (the parallel map's on a
/// lune, β < 0; the cut-disk map's on an ellipse + lune, 0 ≤ β < α; the
/// radial map's elsewhere).
fn judges(map: &str, r: &testkit::SampleRow) -> bool {
    if map == "auto" {
        r.map
            == if r.beta < 0.0 {
                "parallel"
            } else if r.beta < r.alpha {
                "cutdisk"
            } else {
                "radial"
            }
    } else {
        r.map == table_name(map)
    }
}

struct Worst {
    ds: (f64, f64, f64),
    dt: (f64, f64, f64),
    max_iterations: u32,
    mean_iterations: f64,
    n: usize,
}

fn measure<T: Scalar>(map_name: &str) -> Worst {
    measure_rows::<T>(map_name, |_| true)
}

fn measure_rows<T: Scalar>(map_name: &str, keep: impl Fn(&testkit::SampleRow) -> bool) -> Worst {
    let mut w = Worst {
        ds: (0.0, 0.0, 0.0),
        dt: (0.0, 0.0, 0.0),
        max_iterations: 0,
        mean_iterations: 0.0,
        n: 0,
    };
    let mut total_iterations = 0u64;
    for r in testkit::sample_table()
        .iter()
        .filter(|r| judges(map_name, r) && keep(r))
    {
        let Ok(cap) = Cap::<T>::from_angles(T::from_f64(r.alpha), T::from_f64(r.beta)) else {
            assert_eq!(
                T::NAME,
                "f64",
                "only f32's rounded π/2 may fall outside the f64 domain"
            );
            continue;
        };
        let u = [T::from_f64(r.s), T::from_f64(r.t)];
        let sample = sampler(map_name, cap).sample(u).expect("visible cap");
        let d = testkit::to_f64(sample.direction);
        assert!(d.iter().all(|v| v.is_finite()));
        assert!(d[2] >= 0.0);
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        assert!(
            (len - 1.0).abs() <= 8.0 * T::EPSILON.to_f64(),
            "length {len}"
        );
        assert!(sample.iterations <= T::MAX_ROOT_ITERATIONS);
        let (ds, dt) = r.st_error(d);
        if ds > w.ds.0 {
            w.ds = (ds, r.alpha, r.beta);
        }
        if dt > w.dt.0 {
            w.dt = (dt, r.alpha, r.beta);
        }
        w.max_iterations = w.max_iterations.max(sample.iterations);
        total_iterations += sample.iterations as u64;
        w.n += 1;
    }
    w.mean_iterations = total_iterations as f64 / w.n as f64;
    println!(
        "{map_name} {}: worst |Δs| {:.2e} at α={} β={}; worst |Δt| {:.2e} at α={} β={}; iterations max {} mean {:.2} over {} samples",
        T::NAME, w.ds.0, w.ds.1, w.ds.2, w.dt.0, w.dt.1, w.dt.2, w.max_iterations, w.mean_iterations, w.n
    );
    w
}

fn check<T: Scalar>(map_name: &str, bound: f64) {
    let w = measure::<T>(map_name);
    // The cut-disk map's rows are the caps with β ≥ 0 alone (§20).
    let rows = if map_name == "cutdisk" { 1000 } else { 2000 };
    assert!(w.n > rows, "{map_name}: {} rows", w.n);
    assert!(
        w.ds.0 <= bound,
        "{map_name} {}: |Δs| {:e} at α={} β={}",
        T::NAME,
        w.ds.0,
        w.ds.1,
        w.ds.2
    );
    assert!(
        w.dt.0 <= bound,
        "{map_name} {}: |Δt| {:e} at α={} β={}",
        T::NAME,
        w.dt.0,
        w.dt.1,
        w.dt.2
    );
}

#[test]
fn parallel_map_f32_within_1e_5_in_s_and_t() {
    check::<f32>("parallel", 1e-5);
}

#[test]
fn parallel_map_f64_within_1e_12_in_s_and_t() {
    check::<f64>("parallel", 1e-12);
}

#[test]
fn radial_map_f32_within_1e_5_in_s_and_t() {
    check::<f32>("radial", 1e-5);
}

#[test]
fn radial_map_f64_within_1e_12_in_s_and_t() {
    check::<f64>("radial", 1e-12);
}

#[test]
fn auto_map_f32_within_1e_5_in_s_and_t() {
    check::<f32>("auto", 1e-5);
}

#[test]
fn auto_map_f64_within_1e_12_in_s_and_t() {
    check::<f64>("auto", 1e-12);
}

#[test]
fn cut_disk_map_f32_within_1e_5_in_s_and_t() {
    check::<f32>("cutdisk", 1e-5);
}

#[test]
fn cut_disk_map_f64_within_1e_12_in_s_and_t() {
    check::<f64>("cutdisk", 1e-12);
}

#[test]
fn radial_map_for_one_sample_f32_within_1e_5_in_s_and_t() {
    check::<f32>("radial-single", 1e-5);
}

#[test]
fn radial_map_for_one_sample_f64_within_1e_12_in_s_and_t() {
    check::<f64>("radial-single", 1e-12);
}

#[test]
fn radial_map_for_many_samples_f32_within_1e_5_in_s_and_t() {
    check::<f32>("radial-many", 1e-5);
}

#[test]
fn radial_map_for_many_samples_f64_within_1e_12_in_s_and_t() {
    check::<f64>("radial-many", 1e-12);
}

/// The thinnest lunes of the truth, (α + β)/α from 1e-5 down to one f32
/// step above −α (about 7e-8), with truth at 100 digits checked against
/// 140 (`tests/data/gen_truth.py`): the f64 claim of 1e-12 and the f32
/// bound hold there too, for both maps; and the table does reach them.
#[test]
fn thinnest_lunes_hold_both_claims() {
    let thin = |r: &testkit::SampleRow| r.beta < 0.0 && (r.alpha + r.beta) / r.alpha < 1e-5;
    let thinnest = testkit::sample_table()
        .iter()
        .filter(|r| thin(r))
        .map(|r| (r.alpha + r.beta) / r.alpha)
        .fold(1.0f64, f64::min);
    assert!(thinnest < 1e-7, "thinnest lune of the table: {thinnest:e}");
    for map in ["parallel", "radial", "auto", "radial-single", "radial-many"] {
        let w = measure_rows::<f64>(map, thin);
        assert!(w.n >= 200, "{map}: {} thin samples", w.n);
        assert!(
            w.ds.0 <= 1e-12 && w.dt.0 <= 1e-12,
            "{map} f64: {:e} {:e}",
            w.ds.0,
            w.dt.0
        );
        let w = measure_rows::<f32>(map, thin);
        assert!(
            w.ds.0 <= 1e-5 && w.dt.0 <= 1e-5,
            "{map} f32: {:e} {:e}",
            w.ds.0,
            w.dt.0
        );
    }
}

/// Root-finder evaluations per sample, caps uniform over the domain
/// (α uniform in (0, π/2], β uniform in (−α, π/2]) and uniform (s, t):
/// (mean, largest, fallback rate) over 50 000 samples of a fixed-seed
/// generator.
fn domain_iterations<T: Scalar>(map: &str) -> (f64, u32, f64) {
    let mut rng = testkit::Rng(2024);
    let (mut total, mut n, mut fallbacks, mut largest) = (0u64, 0u64, 0u64, 0u32);
    while n < 50_000 {
        let a = (core::f64::consts::FRAC_PI_2 * (1.0 - rng.uniform())).max(1e-6);
        let b = -a + (core::f64::consts::FRAC_PI_2 + a) * rng.uniform();
        let Ok(cap) = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(b)) else {
            continue;
        };
        let u = [T::from_f64(rng.uniform()), T::from_f64(rng.uniform())];
        let Some(s) = sampler(map, cap).sample(u) else {
            continue;
        };
        assert!(s.iterations <= T::MAX_ROOT_ITERATIONS);
        total += s.iterations as u64;
        largest = largest.max(s.iterations);
        fallbacks += u64::from(!s.converged);
        n += 1;
    }
    (
        total as f64 / n as f64,
        largest,
        fallbacks as f64 / n as f64,
    )
}

/// The f32 target: at most two evaluations per sample on average for both
/// maps, and no sample near the bound (a search that falls to bisection,
/// as a step rounding onto the bracket's end once made it, takes 20 to 48).
#[test]
fn f32_root_finder_averages_at_most_two_evaluations_over_the_domain() {
    for map in ["parallel", "radial", "radial-single", "radial-many"] {
        let (mean, largest, fallback) = domain_iterations::<f32>(map);
        println!(
            "{map} f32: mean {mean:.3} evaluations per sample, largest {largest}, fallback rate {fallback}"
        );
        assert!(mean <= 2.0, "{map}: {mean}");
        assert!(largest <= 12, "{map}: {largest}");
        assert_eq!(fallback, 0.0, "{map}");
    }
}

/// The same in f64: the guesses and Halley steps leave about one more
/// evaluation for the extra digits at most.
#[test]
fn f64_root_finder_stays_near_two_evaluations_over_the_domain() {
    for map in ["parallel", "radial", "radial-single", "radial-many"] {
        let (mean, largest, fallback) = domain_iterations::<f64>(map);
        println!(
            "{map} f64: mean {mean:.3} evaluations per sample, largest {largest}, fallback rate {fallback}"
        );
        assert!(mean <= 2.5, "{map}: {mean}");
        assert!(largest <= 12, "{map}: {largest}");
        assert_eq!(fallback, 0.0, "{map}");
    }
}

/// Tiny caps just below the horizon (the lab's stability map found them):
/// a first guess that lands on a lune's tip, where the density is 0, sends
/// the search to bisection (a mean of 14 evaluations per sample once); the
/// radial map's lune solved in the ray angle's complement η, where a small
/// cap's area crowds within ~α of the tip, took up to 5.25 at α = 10⁻⁴ and
/// 9–16 per sample at α = 10⁻⁷ to 10⁻⁹ (f64); and in f32, where a tiny
/// cap's G′² (~α⁶) underflowed below α ≈ 5·10⁻⁷, Halley's one-evaluation
/// acceptance was lost (1.75 and 2.00 at α = 10⁻⁸). Per cap over the 8 × 8
/// cell centres, α from 10⁻⁸ to 10⁻²: in f32 a mean ≤ 1.25 and every count
/// ≤ 2, in f64 ≤ 2.25 and ≤ 3 (measured: 1.00 and 1; 2.00 and 2); set up
/// for one sample (no knots), f32 ≤ 2.5 and ≤ 3, f64 ≤ 3.25 and ≤ 4
/// (measured: 2.25 and 3; 2.75 and 3).
#[test]
fn tiny_caps_below_the_horizon_take_few_evaluations() {
    fn per_cap<T: Scalar>(map: &str) -> (f64, u32, f64, f64) {
        let (mut worst_mean, mut largest, mut at) = (0.0f64, 0u32, (0.0, 0.0));
        for a in [1e-8, 1e-6, 1e-4, 3e-4, 1e-3, 1e-2] {
            for rel in [-0.015, -0.06, -0.15, -0.5, -0.9] {
                let Ok(cap) = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(a * rel)) else {
                    continue;
                };
                let m = sampler(map, cap);
                let mut total = 0u32;
                for u in jittered(8, || T::HALF) {
                    let s = m.sample(u);
                    let it = s.map_or(0, |s| s.iterations);
                    total += it;
                    largest = largest.max(it);
                }
                let mean = total as f64 / 64.0;
                if mean > worst_mean {
                    (worst_mean, at) = (mean, (a, a * rel));
                }
            }
        }
        (worst_mean, largest, at.0, at.1)
    }
    for map in ["parallel", "radial", "radial-single", "radial-many"] {
        for (name, (mean, largest, a, b)) in
            [("f32", per_cap::<f32>(map)), ("f64", per_cap::<f64>(map))]
        {
            println!("{map} {name}: worst mean {mean:.2} at α={a} β={b}, largest {largest}");
            // A single sample's set-up has no knots: a cruder first guess.
            let (bound, most) = match (map, name) {
                ("radial-single", "f32") => (2.5, 3),
                ("radial-single", _) => (3.25, 4),
                (_, "f32") => (1.25, 2),
                _ => (2.25, 3),
            };
            assert!(mean <= bound, "{map} {name}: {mean} at α={a} β={b}");
            assert!(largest <= most, "{map} {name}: {largest}");
        }
    }
}

/// Evaluations per sample of one map over a grid of caps (β = rel · α) at
/// the centres of 8 × 8 cells: (mean, largest).
fn grid_evaluations<T: Scalar>(map: &str, alphas: &[f64], rels: &[f64]) -> (f64, u32) {
    let (mut total, mut n, mut largest) = (0u64, 0u64, 0u32);
    for &a in alphas {
        for &rel in rels {
            let Ok(cap) = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(a * rel)) else {
                continue;
            };
            let sampler: Box<dyn Sampler<T>> = if map == "parallel" {
                Box::new(ParallelMap::new(cap))
            } else {
                Box::new(RadialMap::new(cap))
            };
            for u in jittered(8, || T::HALF) {
                if let Some(s) = sampler.sample(u) {
                    total += s.iterations as u64;
                    largest = largest.max(s.iterations);
                    n += 1;
                }
            }
        }
    }
    (total as f64 / n as f64, largest)
}

/// The radial map's ellipse + lune solves its lune part as Kepler's
/// equation in the circle point's angle, from a guess good enough for one
/// Halley step (§5, §6): over a grid of such caps, from tiny to
/// hemispherical and from grazing to nearly full, no sample takes more than
/// two evaluations, and the mean is at most one.
#[test]
fn radial_ellipse_and_lune_takes_one_evaluation() {
    let alphas = [
        1e-4,
        1e-3,
        0.01,
        0.1,
        0.5,
        1.0,
        1.4,
        core::f64::consts::FRAC_PI_2,
    ];
    let rels = [1e-6, 1e-3, 0.05, 0.3, 0.6, 0.9, 0.999, 0.999_999];
    for (name, (mean, largest)) in [
        ("f32", grid_evaluations::<f32>("radial", &alphas, &rels)),
        ("f64", grid_evaluations::<f64>("radial", &alphas, &rels)),
    ] {
        println!("radial ellipse + lune {name}: mean {mean:.3}, largest {largest}");
        assert!(mean <= 1.0, "{name}: {mean}");
        assert!(largest <= 2, "{name}: {largest}");
    }
}

/// The parallel map's lunes start from a first guess that matches the
/// area's slope and third derivative at y = 0 and its cubic closure at the
/// tip (§4, §6), close enough for one Halley step in f32: over a
/// grid of lunes from tiny to α = 1 and from thick to thin, the f32 mean is
/// at most 1.1 evaluations per sample and no sample takes more than two;
/// f64, with its extra digits, at most 1.8 and 3 (measured: 1.000 and 1;
/// 1.64 and 3). The two-coefficient guess before it took 1.46 in f32 here.
#[test]
fn parallel_lune_takes_one_evaluation_in_f32() {
    let alphas = [1e-4, 1e-3, 0.01, 0.1, 0.3, 0.5, 1.0];
    let rels = [-0.05, -0.2, -0.4, -0.6, -0.8, -0.95, -0.999];
    for (name, (mean, largest), bounds) in [
        (
            "f32",
            grid_evaluations::<f32>("parallel", &alphas, &rels),
            (1.1, 2),
        ),
        (
            "f64",
            grid_evaluations::<f64>("parallel", &alphas, &rels),
            (1.8, 3),
        ),
    ] {
        println!("parallel lune {name}: mean {mean:.3}, largest {largest}");
        assert!(mean <= bounds.0, "{name}: {mean}");
        assert!(largest <= bounds.1, "{name}: {largest}");
    }
}

/// The radial map's thin f32 lunes (|β| ≥ 0.65α) are solved on a Legendre
/// series in the ellipse-polar angle χ from a first guess with the series'
/// end data (§5, §6, §9): over a grid of them from tiny to α = 1.4,
/// at most 1.1 evaluations per sample on average and never more than two
/// (measured 1.000 and 1; the plain cubic-closure guess took 1.18 here).
#[test]
fn radial_thin_lune_takes_one_evaluation_in_f32() {
    let alphas = [1e-3, 0.05, 0.3, 0.8, 1.4];
    let rels = [-0.7, -0.9, -0.99];
    let (mean, largest) = grid_evaluations::<f32>("radial", &alphas, &rels);
    println!("radial thin lune f32: mean {mean:.3}, largest {largest}");
    assert!(mean <= 1.1, "{mean}");
    assert!(largest <= 2, "{largest}");
}
