//! The speed–accuracy trade-off of the root finder: each map sampled with a
//! smaller iteration budget or a looser tolerance (`RootOptions`, opt-in),
//! with the radial map's one-sample and many-sample set-ups
//! (`RadialMap::for_single_sample`, `RadialMap::for_many_samples`), with
//! `AutoMap` (the map chosen per cap, §19, by `sample` and by
//! `sample_batch`), and with
//! the `FastF32` scalar, timed on the mixed cap distribution in f32
//! at 16 samples a cap and at one, and judged by the exact inverse map (f64)
//! at the returned direction.

use super::svg;
use crate::bench::{caps, run_batch, run_samples, Caps, Rng, SAMPLES_PER_CAP};
use projcap::{
    AutoMap, Cap, ConeSampler, FastF32, ParallelMap, RadialMap, RootOptions, Sampler, Scalar, Vec3,
};
use serde_json::{json, Value};
use std::hint::black_box;
use std::time::Instant;

/// The settings swept: (label, options).
fn settings() -> Vec<(String, RootOptions)> {
    let mut v: Vec<(String, RootOptions)> = [0u32, 1, 2, 3, 4]
        .iter()
        .map(|&n| {
            (
                format!("budget {n}"),
                RootOptions {
                    max_iterations: n,
                    tolerance_ulps: 4,
                },
            )
        })
        .collect();
    for ulps in [1u32 << 20, 1 << 12] {
        v.push((
            format!("tol 2^{} ulps", ulps.trailing_zeros()),
            RootOptions {
                max_iterations: u32::MAX,
                tolerance_ulps: ulps,
            },
        ));
    }
    v.push(("exact (default)".into(), RootOptions::default()));
    v
}

/// The sampler of a mode: "parallel", "radial", "radial-single" or
/// "radial-many" (the radial map's one-sample and many-sample set-ups),
/// "auto" (`AutoMap`); "parallel-batch", "radial-batch" and "auto-batch"
/// are `parallel`, `radial` and `auto` drawn by `sample_batch`; "auto-angles" is `auto` set up by
/// `AutoMap::from_angles_or_hidden` (timed so; judged here by
/// `AutoMap::new` of the same cap, the same map bit for bit by
/// `from_angles_or_hidden_is_new_of_from_angles`).
fn sampler<T: Scalar>(map: &str, cap: Cap<T>, o: RootOptions) -> Box<dyn Sampler<T>> {
    match map {
        "parallel" | "parallel-batch" => Box::new(ParallelMap::new(cap).with_root_options(o)),
        "auto" | "auto-batch" | "auto-angles" => Box::new(AutoMap::new(cap).with_root_options(o)),
        "radial-single" => Box::new(RadialMap::for_single_sample(cap).with_root_options(o)),
        "radial-many" => Box::new(RadialMap::for_many_samples(cap).with_root_options(o)),
        _ => Box::new(RadialMap::new(cap).with_root_options(o)),
    }
}

/// ns a sample at 16 samples a cap and at one (set-up included).
fn time_both<T: Scalar>(
    map: &str,
    o: RootOptions,
    capset: &[(T, T)],
    pts: &[[T; 2]],
    rounds: usize,
) -> (f64, f64) {
    (
        time_ns::<T, SAMPLES_PER_CAP>(map, o, capset, pts, rounds),
        time_ns::<T, 1>(map, o, capset, pts, rounds),
    )
}

fn time_ns<T: Scalar, const PER_CAP: usize>(
    map: &str,
    o: RootOptions,
    capset: &[(T, T)],
    pts: &[[T; 2]],
    rounds: usize,
) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..rounds {
        let start = Instant::now();
        let mut acc = T::ZERO;
        for (i, &(a, b)) in capset.iter().enumerate() {
            let p = &pts[(i * PER_CAP) % pts.len()..][..PER_CAP];
            if map == "cone" {
                // The baseline, by its own constructor (as in `bench`).
                acc += run_samples(&ConeSampler::from_angles(a, b).expect("valid"), p);
                continue;
            }
            // The map from the angles (exact settings only: no options).
            if map == "auto-angles" {
                acc += run_samples(&AutoMap::from_angles_or_hidden(a, b), p);
                continue;
            }
            let cap = Cap::from_angles(a, b).expect("valid");
            match map {
                "parallel" => acc += run_samples(&ParallelMap::new(cap).with_root_options(o), p),
                "parallel-batch" => {
                    acc +=
                        run_batch::<T, _, PER_CAP>(&ParallelMap::new(cap).with_root_options(o), p)
                }
                "radial-single" => {
                    acc += run_samples(&RadialMap::for_single_sample(cap).with_root_options(o), p)
                }
                "radial-many" => {
                    acc += run_samples(&RadialMap::for_many_samples(cap).with_root_options(o), p)
                }
                "radial-batch" => {
                    acc += run_batch::<T, _, PER_CAP>(&RadialMap::new(cap).with_root_options(o), p)
                }
                "auto" => acc += run_samples(&AutoMap::new(cap).with_root_options(o), p),
                "auto-batch" => {
                    acc += run_batch::<T, _, PER_CAP>(&AutoMap::new(cap).with_root_options(o), p)
                }
                _ => acc += run_samples(&RadialMap::new(cap).with_root_options(o), p),
            }
        }
        black_box(acc);
        best = best.min(start.elapsed().as_secs_f64());
    }
    best * 1e9 / (capset.len() * PER_CAP) as f64
}

/// Mean and worst max(|Δs|, |Δt|) of T samples judged by the exact (f64)
/// inverse map, the worst relative F error, and the number of samples
/// outside their cap (§3 test in f64, 16 ε of f32 tolerance).
fn accuracy<T: Scalar>(
    map: &str,
    o: RootOptions,
    acc_caps: &[(f64, f64)],
) -> (f64, f64, f64, usize) {
    let (mut worst, mut sum, mut n, mut f_worst, mut outside) =
        (0.0f64, 0.0f64, 0usize, 0.0f64, 0usize);
    let mut rng = Rng(17);
    for &(a, b) in acc_caps {
        let (a32, b32) = (a as f32, b as f32);
        let Ok(ct) = Cap::<T>::from_angles(T::from_f64(a32 as f64), T::from_f64(b32 as f64)) else {
            continue;
        };
        let Ok(c64) = Cap::<f64>::from_angles(a32 as f64, b32 as f64) else {
            continue;
        };
        let u = [rng.uniform() as f32, rng.uniform() as f32];
        if c64.projected_solid_angle() > 0.0 {
            f_worst = f_worst.max(
                (ct.projected_solid_angle().to_f64() / c64.projected_solid_angle() - 1.0).abs(),
            );
        }
        let ut = [T::from_f64(u[0] as f64), T::from_f64(u[1] as f64)];
        let m = sampler(map, ct, o);
        // A batch mode's sample is the batch's own (of one point).
        let mut one = [None];
        let s = if map.ends_with("-batch") {
            m.sample_batch(&[ut], &mut one);
            one[0]
        } else {
            m.sample(ut)
        };
        let Some(s) = s else {
            continue;
        };
        let exact: Box<dyn Sampler<f64>> = if map == "parallel" {
            Box::new(ParallelMap::new(c64))
        } else if map.starts_with("auto") {
            // The map it chose, judged by the same map in f64.
            Box::new(AutoMap::new(c64))
        } else {
            Box::new(RadialMap::new(c64))
        };
        let d = Vec3::new(
            s.direction.x.to_f64(),
            s.direction.y.to_f64(),
            s.direction.z.to_f64(),
        );
        let (sb, cb) = c64.sin_cos_beta();
        let sines = (c64.sin_cos_alpha().1, sb, cb);
        let eps = f32::EPSILON as f64;
        if projcap_testkit::check_direction(sines, [d.x, d.y, d.z], eps, true).is_err() {
            outside += 1;
        }
        let Some([si, ti]) = exact.invert(d) else {
            continue;
        };
        let e = (si - u[0] as f64).abs().max((ti - u[1] as f64).abs());
        worst = worst.max(e);
        sum += e;
        n += 1;
    }
    (sum / n.max(1) as f64, worst, f_worst, outside)
}

/// (svg files, results).
pub fn run(quick: bool, mut tick: impl FnMut()) -> (Vec<(String, String)>, Value) {
    let (n_time, n_acc, rounds) = if quick {
        (1024, 2000, 2)
    } else {
        (8192, 20000, 5)
    };
    let capset: Vec<(f32, f32)> = caps(Caps::Mixed, n_time, 7)
        .iter()
        .map(|&(a, b)| (a as f32, b as f32))
        .collect();
    let mut rng = Rng(5);
    let pts: Vec<[f32; 2]> = (0..4096)
        .map(|_| [rng.uniform() as f32, rng.uniform() as f32])
        .collect();
    let acc_caps = caps(Caps::Mixed, n_acc, 11);
    let mut series = Vec::new();
    let mut series_one = Vec::new();
    let mut rows = Vec::new();
    // The cone of the same run, f32 and FastF32, for the ratios.
    let o = RootOptions::default();
    let cone = time_both("cone", o, &capset, &pts, rounds);
    let cf: Vec<(FastF32, FastF32)> = capset
        .iter()
        .map(|&(a, b)| (FastF32(a), FastF32(b)))
        .collect();
    let pf: Vec<[FastF32; 2]> = pts.iter().map(|p| [FastF32(p[0]), FastF32(p[1])]).collect();
    let cone_fast = time_both("cone", o, &cf, &pf, rounds);
    let mut row = |map: &str,
                   scalar: &str,
                   label: &str,
                   o: RootOptions,
                   (ns, ns_one): (f64, f64),
                   (mean, worst, f_worst, outside): (f64, f64, f64, usize)| {
        let (c, c_one) = if scalar == "f32" { cone } else { cone_fast };
        rows.push(json!({"map": map, "scalar": scalar, "setting": label, "max_iterations": o.max_iterations.min(48), "tolerance_ulps": o.tolerance_ulps,
                         "ns_per_sample": ns, "ratio_to_cone": ns / c, "ns_one_sample": ns_one, "ratio_one_sample": ns_one / c_one,
                         "mean_error": mean, "worst_error": worst, "worst_area_error": f_worst, "outside_cap": outside}));
    };
    let mut point = |name: String, colour: &'static str, points: Vec<(f64, f64, f64)>| {
        series.push(svg::Series {
            name: name.clone(),
            points: points.iter().map(|p| (p.0, p.2)).collect(),
            colour,
            dashed: false,
        });
        series_one.push(svg::Series {
            name,
            points: points.iter().map(|p| (p.1, p.2)).collect(),
            colour,
            dashed: false,
        });
    };
    for (k, map) in ["parallel", "radial"].iter().enumerate() {
        let mut points = Vec::new();
        for (label, o) in settings() {
            let ns = time_both(map, o, &capset, &pts, rounds);
            let acc = accuracy::<f32>(map, o, &acc_caps);
            tick();
            points.push((ns.0, ns.1, acc.0.max(1e-12)));
            row(map, "f32", &label, o, ns, acc);
        }
        point(format!("{map} f32"), svg::PALETTE[k], points);
        // The micromath scalar, exact root-finder settings: its own point.
        let o = RootOptions::default();
        let ns = time_both(map, o, &cf, &pf, rounds);
        let acc = accuracy::<FastF32>(map, o, &acc_caps);
        tick();
        point(
            format!("{map} f32-micromath"),
            svg::PALETTE[k + 3],
            vec![(ns.0, ns.1, acc.0.max(1e-12))],
        );
        row(map, "f32-micromath", "exact (default)", o, ns, acc);
    }
    // The radial map's other set-ups, both maps' batches and the map
    // chosen per cap (§19), exact: a point each (the one-sample set-up, the
    // many-sample one with its fitted lune inverse, the parallel and radial
    // batches; `AutoMap` by `sample`, by `sample_batch` and from the
    // angles). (map, mode, point's name, colour, setting.)
    let o = RootOptions::default();
    for (map, mode, label, colour, setting) in [
        (
            "parallel",
            "parallel-batch",
            "parallel f32 sample_batch",
            10,
            "sample_batch (exact, sample's bits)",
        ),
        (
            "radial",
            "radial-single",
            "radial f32 one-sample",
            2,
            "one-sample set-up (exact)",
        ),
        (
            "radial",
            "radial-many",
            "radial f32 many-sample",
            5,
            "many-sample set-up (fitted lune inverse)",
        ),
        (
            "radial",
            "radial-batch",
            "radial f32 sample_batch",
            6,
            "sample_batch (exact, sample's bits)",
        ),
        ("auto", "auto", "auto f32", 7, "exact (default)"),
        (
            "auto",
            "auto-batch",
            "auto f32 sample_batch",
            8,
            "sample_batch (exact, sample's bits)",
        ),
        (
            "auto",
            "auto-angles",
            "auto f32 from angles",
            9,
            "from_angles_or_hidden (exact, new's bits)",
        ),
    ] {
        let ns = time_both(mode, o, &capset, &pts, rounds);
        let acc = accuracy::<f32>(mode, o, &acc_caps);
        tick();
        point(
            label.to_string(),
            svg::PALETTE[colour],
            vec![(ns.0, ns.1, acc.0.max(1e-12))],
        );
        row(map, "f32", setting, o, ns, acc);
    }
    let chart = svg::line_chart(
        "speed against accuracy, mixed caps, 16 samples a cap",
        "ns per sample",
        "mean max(|Δs|, |Δt|)",
        &series,
        true,
        true,
    );
    let chart_one = svg::line_chart(
        "speed against accuracy, mixed caps, one sample a cap (set-up and sample)",
        "ns per cap",
        "mean max(|Δs|, |Δt|)",
        &series_one,
        true,
        true,
    );
    (
        vec![
            ("tradeoff.svg".into(), chart),
            ("tradeoff_one.svg".into(), chart_one),
        ],
        Value::Array(rows),
    )
}

/// Number of progress ticks of [`run`].
pub fn ticks() -> u64 {
    2 * (settings().len() as u64 + 1) + 5
}
