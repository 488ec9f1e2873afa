//! Samples of both projected maps against the exact maps computed by
//! `tests/data/gen_truth.py` (mpmath, 60 digits): the error of each returned
//! direction, judged by its two smaller components, is turned into errors in
//! s and t through the exact inverse map's derivatives.

mod common;

use projcap::{Cap, ParallelMap, RadialMap, Sampler, Scalar};

struct Worst {
    ds: (f64, f64, f64),
    dt: (f64, f64, f64),
    max_iterations: u32,
    mean_iterations: f64,
    n: usize,
}

fn measure<T: Scalar>(map_name: &str) -> Worst {
    let mut w = Worst {
        ds: (0.0, 0.0, 0.0),
        dt: (0.0, 0.0, 0.0),
        max_iterations: 0,
        mean_iterations: 0.0,
        n: 0,
    };
    let mut total_iterations = 0u64;
    for r in common::sample_table().iter().filter(|r| r.map == map_name) {
        let Ok(cap) = Cap::<T>::from_angles(T::from_f64(r.alpha), T::from_f64(r.beta)) else {
            assert_eq!(
                T::NAME,
                "f64",
                "only f32's rounded π/2 may fall outside the f64 domain"
            );
            continue;
        };
        let u = [T::from_f64(r.s), T::from_f64(r.t)];
        let sample = if map_name == "parallel" {
            ParallelMap::new(cap).sample(u)
        } else {
            RadialMap::new(cap).sample(u)
        }
        .expect("visible cap");
        let d = common::to_f64(sample.direction);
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
    assert!(w.n > 2000);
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
