//! Criterion benches: each sampler × visibility case × precision, with the
//! per-cap set-up and the per-sample cost measured separately (issue
//! "Performance"), the samples drawn one by one (`sample/…`) and a cap's
//! 16 at a time (`batch/…`, `Sampler::sample_batch`). Caps: α uniform in [0.01, 0.5] and β uniform over the
//! case's range of elevations (§1), 256 caps, 16 points per cap.
//!
//! `cargo bench --bench samplers` (add a filter such as `sample/parallel` to
//! run a part). The lab's `bench` gives the ratios to cone sampling in one
//! run; these give per-case figures with confidence intervals.

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use projcap::{AutoMap, Cap, ConeSampler, ParallelMap, RadialMap, Sampler, Scalar};

const CAPS: usize = 256;
const SAMPLES_PER_CAP: usize = 16;

/// SplitMix64, uniform in [0, 1).
use projcap::stratified::SplitMix64 as Rng;

#[derive(Clone, Copy)]
enum Case {
    Full,
    EllipseAndLune,
    Lune,
}

impl Case {
    fn name(self) -> &'static str {
        match self {
            Case::Full => "full",
            Case::EllipseAndLune => "ellipse_lune",
            Case::Lune => "lune",
        }
    }

    fn caps<T: Scalar>(self) -> Vec<(T, T)> {
        let mut rng = Rng(17);
        (0..CAPS)
            .map(|_| {
                let a = 0.01 + 0.49 * rng.uniform();
                let u = rng.uniform();
                let b = match self {
                    Case::Full => a + (core::f64::consts::FRAC_PI_2 - a) * u,
                    Case::EllipseAndLune => a * u,
                    // Strictly above −α, so that no cap is hidden.
                    Case::Lune => -a * (1.0 - u) * 0.999,
                };
                (T::from_f64(a), T::from_f64(b))
            })
            .collect()
    }
}

fn points<T: Scalar>() -> Vec<[T; 2]> {
    let mut rng = Rng(99);
    (0..CAPS * SAMPLES_PER_CAP)
        .map(|_| [T::from_f64(rng.uniform()), T::from_f64(rng.uniform())])
        .collect()
}

/// One sampler: set-up of `CAPS` caps, and `SAMPLES_PER_CAP` samples of each
/// pre-built sampler.
fn bench_sampler<T: Scalar, S: Sampler<T>>(
    c: &mut Criterion,
    name: &str,
    precision: &str,
    case: Case,
    build: impl Fn(T, T) -> S,
) {
    let caps = case.caps::<T>();
    let pts = points::<T>();
    let samplers: Vec<S> = caps.iter().map(|&(a, b)| build(a, b)).collect();
    let mut group = c.benchmark_group(format!("setup/{name}/{}/{precision}", case.name()));
    group.throughput(Throughput::Elements(CAPS as u64));
    group.bench_function("per_cap", |bch| {
        bch.iter(|| {
            for &(a, b) in &caps {
                black_box(build(black_box(a), black_box(b)));
            }
        })
    });
    group.finish();
    let mut group = c.benchmark_group(format!("sample/{name}/{}/{precision}", case.name()));
    group.throughput(Throughput::Elements((CAPS * SAMPLES_PER_CAP) as u64));
    group.bench_function("per_sample", |bch| {
        bch.iter(|| {
            let mut acc = T::ZERO;
            for (i, s) in samplers.iter().enumerate() {
                for &u in &pts[i * SAMPLES_PER_CAP..(i + 1) * SAMPLES_PER_CAP] {
                    if let Some(smp) = s.sample(black_box(u)) {
                        acc += smp.direction.z;
                    }
                }
            }
            black_box(acc)
        })
    });
    group.finish();
    // The same samples drawn a cap's 16 at a time (`Sampler::sample_batch`,
    // bit for bit `sample`'s).
    let mut group = c.benchmark_group(format!("batch/{name}/{}/{precision}", case.name()));
    group.throughput(Throughput::Elements((CAPS * SAMPLES_PER_CAP) as u64));
    group.bench_function("per_sample", |bch| {
        let mut out = [None; SAMPLES_PER_CAP];
        bch.iter(|| {
            let mut acc = T::ZERO;
            for (i, s) in samplers.iter().enumerate() {
                let us = &pts[i * SAMPLES_PER_CAP..(i + 1) * SAMPLES_PER_CAP];
                let n = s.sample_batch(black_box(us), &mut out);
                for smp in out[..n].iter().flatten() {
                    acc += smp.direction.z;
                }
            }
            black_box(acc)
        })
    });
    group.finish();
}

fn bench_precision<T: Scalar>(c: &mut Criterion, precision: &str) {
    for case in [Case::Full, Case::EllipseAndLune, Case::Lune] {
        bench_sampler(c, "cone", precision, case, |a: T, b: T| {
            ConeSampler::from_angles(a, b).expect("valid cap")
        });
        bench_sampler(c, "parallel", precision, case, |a: T, b: T| {
            ParallelMap::new(Cap::from_angles(a, b).expect("valid cap"))
        });
        bench_sampler(c, "radial", precision, case, |a: T, b: T| {
            RadialMap::new(Cap::from_angles(a, b).expect("valid cap"))
        });
        bench_sampler(c, "auto", precision, case, |a: T, b: T| {
            AutoMap::new(Cap::from_angles(a, b).expect("valid cap"))
        });
    }
}

fn samplers(c: &mut Criterion) {
    bench_precision::<f32>(c, "f32");
    bench_precision::<f64>(c, "f64");
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(20)
        .warm_up_time(std::time::Duration::from_millis(300))
        .measurement_time(std::time::Duration::from_millis(800));
    targets = samplers
}
criterion_main!(benches);
