//! `bench`: ns per sample and per set-up of each sampler × precision × cap
//! distribution, all measured in one run (the speed half of the report).
//!
//! Per-sample cost amortises the per-cap set-up over 16 samples per cap:
//! ns_per_sample = (set-up + 16 samples) / 16. A path tracer draws one sample
//! per shading point, so the cost of a cap with a single sample (set-up and
//! one sample, timed as such) is measured too. The radial map is measured
//! with each of its set-ups (`RadialMap::new`, `RadialMap::for_single_sample`
//! and `RadialMap::for_many_samples`) and with `new`'s samples drawn by
//! `Sampler::sample_batch` (a cap's 16 at once), each a record of its own;
//! so is `AutoMap` (§19), by `sample` and by `sample_batch`, and each map
//! built from the angles (`from_angles_or_hidden`), by `sample` and by
//! `sample_batch`.
//! Each figure is the minimum
//! over several rounds of a loop over a fixed set of caps and sample points,
//! the samplers taking turns within each round.

use crate::query::MapKind;
use projcap::{AutoMap, Cap, ConeSampler, ParallelMap, RadialMap, Sampler, Scalar};
use serde_json::{json, Value};
use std::hint::black_box;
use std::time::Instant;

/// Samples per cap in the amortised figure.
pub const SAMPLES_PER_CAP: usize = 16;

/// A cap distribution of the benchmark.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Caps {
    /// α uniform in [0.01, 0.5], β uniform in [−α, π/2].
    Mixed,
    /// α uniform in [0.01, 0.5], β uniform in (−α, α): partially visible.
    Partial,
}

impl Caps {
    pub fn name(self) -> &'static str {
        match self {
            Caps::Mixed => "mixed",
            Caps::Partial => "partial",
        }
    }
}

/// How a sampler is set up for a cap.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetUp {
    /// `new` (the cone: `from_angles`): for any number of samples a cap.
    New,
    /// `RadialMap::for_single_sample`: for one or a few samples a cap.
    SingleSample,
    /// `RadialMap::for_many_samples`: for n × n sets of 64 and more.
    ManySamples,
    /// `RadialMap::new`, its samples drawn by `Sampler::sample_batch` (a
    /// cap's 16 at once, or its one): the n × n stratified set of a cap.
    Batch,
    /// `from_angles_or_hidden` (each map has one): the map from the angles,
    /// built where it is returned (no `Cap` and no `Result` on the way).
    FromAngles,
    /// `FromAngles`, its samples drawn by `Sampler::sample_batch`.
    FromAnglesBatch,
}

impl SetUp {
    pub fn name(self) -> &'static str {
        match self {
            SetUp::New => "new",
            SetUp::SingleSample => "for_single_sample",
            SetUp::ManySamples => "for_many_samples",
            SetUp::Batch => "new, sample_batch",
            SetUp::FromAngles => "from_angles_or_hidden",
            SetUp::FromAnglesBatch => "from_angles_or_hidden, sample_batch",
        }
    }
}

/// One measurement.
#[derive(Clone, Debug)]
pub struct Record {
    pub sampler: MapKind,
    pub set_up: SetUp,
    pub precision: &'static str,
    pub caps: Caps,
    pub ns_per_sample: f64,
    pub ns_setup: f64,
    pub ratio_to_cone: f64,
    /// Set-up and one sample of a cap (one sample per cap).
    pub ns_one_sample: f64,
    /// `ns_one_sample` over the cone's in the same run.
    pub ratio_one_sample: f64,
}

/// One sampler's times on a set of caps: ns a sample at 16 a cap, ns of
/// the set-up alone, ns of a set-up and one sample.
#[derive(Clone, Copy, Debug)]
struct Times {
    per_sample: f64,
    setup: f64,
    one: f64,
}

impl Times {
    /// Each figure's minimum of the two.
    fn min(self, other: Times) -> Times {
        Times {
            per_sample: self.per_sample.min(other.per_sample),
            setup: self.setup.min(other.setup),
            one: self.one.min(other.one),
        }
    }
}

impl Record {
    /// The record of `times`, its ratios taken against the cone's `cone`
    /// timed on the same caps in the same run.
    fn new(
        (sampler, set_up): (MapKind, SetUp),
        precision: &'static str,
        caps: Caps,
        times: Times,
        cone: Times,
    ) -> Self {
        Record {
            sampler,
            set_up,
            precision,
            caps,
            ns_per_sample: times.per_sample,
            ns_setup: times.setup,
            ratio_to_cone: times.per_sample / cone.per_sample,
            ns_one_sample: times.one,
            ratio_one_sample: times.one / cone.one,
        }
    }

    pub fn to_json(&self) -> Value {
        json!({
            "sampler": sampler_name(self.sampler),
            "precision": self.precision,
            "caps": self.caps.name(),
            "ns_per_sample": self.ns_per_sample,
            "ns_setup": self.ns_setup,
            "ratio_to_cone": self.ratio_to_cone,
            "ns_one_sample": self.ns_one_sample,
            "ratio_one_sample": self.ratio_one_sample,
            "set_up": self.set_up.name(),
        })
    }
}

/// The sampler's name with its set-up where that is not `new`.
pub fn mode_name(k: MapKind, set_up: SetUp) -> String {
    match set_up {
        SetUp::New => sampler_name(k).to_string(),
        SetUp::SingleSample => format!("{} (one-sample set-up)", sampler_name(k)),
        SetUp::ManySamples => format!("{} (many-sample set-up)", sampler_name(k)),
        SetUp::Batch => format!("{} (sample_batch)", sampler_name(k)),
        SetUp::FromAngles => format!("{} (from angles)", sampler_name(k)),
        SetUp::FromAnglesBatch => format!("{} (from angles, sample_batch)", sampler_name(k)),
    }
}

pub fn sampler_name(k: MapKind) -> &'static str {
    match k {
        MapKind::Parallel => "parallel",
        MapKind::Radial => "radial",
        MapKind::Auto => "auto",
        MapKind::Cone => "cone",
    }
}

/// The shared deterministic generator of the lab (SplitMix64).
pub use projcap::stratified::SplitMix64 as Rng;

/// (α, β) pairs of a distribution.
pub fn caps(dist: Caps, n: usize, seed: u64) -> Vec<(f64, f64)> {
    let mut rng = Rng(seed);
    (0..n)
        .map(|_| {
            let a = 0.01 + 0.49 * rng.uniform();
            let b = match dist {
                Caps::Mixed => -a + (core::f64::consts::FRAC_PI_2 + a) * rng.uniform(),
                Caps::Partial => -a + 2.0 * a * rng.uniform(),
            };
            (a, b)
        })
        .collect()
}

/// Times set-up + 16 samples per cap, set-up alone, and set-up + one sample
/// per cap, for one sampler: (ns a sample at 16 per cap, ns a set-up, ns a
/// cap with one sample). Monomorphic loops (no boxing) so that the measured
/// work is the sampler's.
fn time_kind<T: Scalar>(
    kind: MapKind,
    set_up: SetUp,
    caps: &[(T, T)],
    points: &[[T; 2]],
    rounds: usize,
) -> Times {
    let mut best_total = f64::INFINITY;
    let mut best_setup = f64::INFINITY;
    let mut best_one = f64::INFINITY;
    for _ in 0..rounds {
        best_one = best_one.min(time_caps::<T, 1>(kind, set_up, caps, points));
        best_total = best_total.min(time_caps::<T, SAMPLES_PER_CAP>(kind, set_up, caps, points));

        let start = Instant::now();
        for &(a, b) in caps {
            match kind {
                MapKind::Cone => {
                    black_box(ConeSampler::from_angles(black_box(a), black_box(b)).expect("valid"));
                }
                MapKind::Parallel
                    if matches!(set_up, SetUp::FromAngles | SetUp::FromAnglesBatch) =>
                {
                    black_box(ParallelMap::from_angles_or_hidden(
                        black_box(a),
                        black_box(b),
                    ));
                }
                MapKind::Parallel => {
                    black_box(ParallelMap::new(
                        Cap::from_angles(black_box(a), black_box(b)).expect("valid"),
                    ));
                }
                MapKind::Radial if matches!(set_up, SetUp::FromAngles | SetUp::FromAnglesBatch) => {
                    black_box(RadialMap::from_angles_or_hidden(black_box(a), black_box(b)));
                }
                MapKind::Radial if set_up == SetUp::SingleSample => {
                    black_box(RadialMap::for_single_sample(
                        Cap::from_angles(black_box(a), black_box(b)).expect("valid"),
                    ));
                }
                MapKind::Radial if set_up == SetUp::ManySamples => {
                    black_box(RadialMap::for_many_samples(
                        Cap::from_angles(black_box(a), black_box(b)).expect("valid"),
                    ));
                }
                MapKind::Radial => {
                    black_box(RadialMap::new(
                        Cap::from_angles(black_box(a), black_box(b)).expect("valid"),
                    ));
                }
                MapKind::Auto if matches!(set_up, SetUp::FromAngles | SetUp::FromAnglesBatch) => {
                    black_box(AutoMap::from_angles_or_hidden(black_box(a), black_box(b)));
                }
                MapKind::Auto => {
                    black_box(AutoMap::new(
                        Cap::from_angles(black_box(a), black_box(b)).expect("valid"),
                    ));
                }
            }
        }
        best_setup = best_setup.min(start.elapsed().as_secs_f64());
    }
    let n = caps.len() as f64;
    Times {
        per_sample: best_total * 1e9 / (n * SAMPLES_PER_CAP as f64),
        setup: best_setup * 1e9 / n,
        one: best_one * 1e9 / n,
    }
}

/// Seconds for set-up and `PER_CAP` samples of every cap (the points taken
/// in turn from `points`). The count is a constant, so that each loop is
/// compiled for it as a fixed-length one (a run-time count left the cone's
/// 16 samples a cap un-unrolled: 7 → 13–18 ns a sample).
fn time_caps<T: Scalar, const PER_CAP: usize>(
    kind: MapKind,
    set_up: SetUp,
    caps: &[(T, T)],
    points: &[[T; 2]],
) -> f64 {
    let per_cap = PER_CAP;
    let start = Instant::now();
    let mut acc = T::ZERO;
    for (i, &(a, b)) in caps.iter().enumerate() {
        let pts = &points[(i * per_cap) % points.len()..][..per_cap];
        acc += match kind {
            MapKind::Cone => run_samples(&ConeSampler::from_angles(a, b).expect("valid"), pts),
            MapKind::Parallel if set_up == SetUp::FromAngles => {
                run_samples(&ParallelMap::from_angles_or_hidden(a, b), pts)
            }
            MapKind::Parallel if set_up == SetUp::FromAnglesBatch => {
                run_batch::<T, _, PER_CAP>(&ParallelMap::from_angles_or_hidden(a, b), pts)
            }
            MapKind::Parallel => run_samples(
                &ParallelMap::new(Cap::from_angles(a, b).expect("valid")),
                pts,
            ),
            MapKind::Radial if set_up == SetUp::FromAngles => {
                run_samples(&RadialMap::from_angles_or_hidden(a, b), pts)
            }
            MapKind::Radial if set_up == SetUp::FromAnglesBatch => {
                run_batch::<T, _, PER_CAP>(&RadialMap::from_angles_or_hidden(a, b), pts)
            }
            MapKind::Radial if set_up == SetUp::SingleSample => run_samples(
                &RadialMap::for_single_sample(Cap::from_angles(a, b).expect("valid")),
                pts,
            ),
            MapKind::Radial if set_up == SetUp::ManySamples => run_samples(
                &RadialMap::for_many_samples(Cap::from_angles(a, b).expect("valid")),
                pts,
            ),
            MapKind::Radial if set_up == SetUp::Batch => run_batch::<T, _, PER_CAP>(
                &RadialMap::new(Cap::from_angles(a, b).expect("valid")),
                pts,
            ),
            MapKind::Radial => {
                run_samples(&RadialMap::new(Cap::from_angles(a, b).expect("valid")), pts)
            }
            MapKind::Auto if set_up == SetUp::Batch => run_batch::<T, _, PER_CAP>(
                &AutoMap::new(Cap::from_angles(a, b).expect("valid")),
                pts,
            ),
            MapKind::Auto if set_up == SetUp::FromAngles => {
                run_samples(&AutoMap::from_angles_or_hidden(a, b), pts)
            }
            MapKind::Auto if set_up == SetUp::FromAnglesBatch => {
                run_batch::<T, _, PER_CAP>(&AutoMap::from_angles_or_hidden(a, b), pts)
            }
            MapKind::Auto => {
                run_samples(&AutoMap::new(Cap::from_angles(a, b).expect("valid")), pts)
            }
        };
    }
    black_box(acc);
    start.elapsed().as_secs_f64()
}

/// The sum of the samples' z (kept from the optimiser), monomorphic.
#[inline]
pub fn run_samples<T: Scalar, S: Sampler<T>>(s: &S, pts: &[[T; 2]]) -> T {
    let mut acc = T::ZERO;
    for &u in pts {
        if let Some(smp) = s.sample(black_box(u)) {
            acc += smp.direction.z;
        }
    }
    acc
}

/// The sum of a batch's z (`Sampler::sample_batch` of `pts`, N of them).
#[inline]
pub fn run_batch<T: Scalar, S: Sampler<T>, const N: usize>(s: &S, pts: &[[T; 2]]) -> T {
    let mut out = [None; N];
    s.sample_batch(black_box(pts), &mut out);
    out.iter()
        .flatten()
        .fold(T::ZERO, |acc, smp| acc + smp.direction.z)
}

/// The projected maps and their set-ups, as the bench times them.
pub const MAPS: [(MapKind, SetUp); 13] = [
    (MapKind::Parallel, SetUp::New),
    (MapKind::Parallel, SetUp::FromAngles),
    (MapKind::Parallel, SetUp::FromAnglesBatch),
    (MapKind::Radial, SetUp::New),
    (MapKind::Radial, SetUp::FromAngles),
    (MapKind::Radial, SetUp::FromAnglesBatch),
    (MapKind::Radial, SetUp::SingleSample),
    (MapKind::Radial, SetUp::ManySamples),
    (MapKind::Radial, SetUp::Batch),
    (MapKind::Auto, SetUp::New),
    (MapKind::Auto, SetUp::Batch),
    (MapKind::Auto, SetUp::FromAngles),
    (MapKind::Auto, SetUp::FromAnglesBatch),
];

/// The bench's inputs: caps per distribution, rounds, and the sample
/// points in both precisions.
struct Inputs {
    n: usize,
    rounds: usize,
    points64: Vec<[f64; 2]>,
    points32: Vec<[f32; 2]>,
}

impl Inputs {
    fn new(quick: bool) -> Self {
        let (n, rounds) = if quick { (2048, 3) } else { (16384, 7) };
        let mut rng = Rng(99);
        let points64: Vec<[f64; 2]> = (0..4096).map(|_| [rng.uniform(), rng.uniform()]).collect();
        let points32 = points64
            .iter()
            .map(|p| [p[0] as f32, p[1] as f32])
            .collect();
        Self {
            n,
            rounds,
            points64,
            points32,
        }
    }
}

/// (α, β) pairs rounded to f32.
fn to_f32(c: &[(f64, f64)]) -> Vec<(f32, f32)> {
    c.iter().map(|&(a, b)| (a as f32, b as f32)).collect()
}

/// How many times [`measure`] calls its `progress`: once a round of each
/// distribution and precision.
pub fn measure_steps(quick: bool) -> u64 {
    4 * Inputs::new(quick).rounds as u64
}

/// All measurements of the benchmark, in one run. The samplers take turns
/// within each round (the cone first), and each keeps its minimum over the
/// rounds: a burst of load on the machine then slows one round of every
/// sampler, not every round of one, and the ratios to the cone hold.
pub fn measure(quick: bool, mut progress: impl FnMut()) -> Vec<Record> {
    let inputs = Inputs::new(quick);
    let modes: Vec<(MapKind, SetUp)> = std::iter::once((MapKind::Cone, SetUp::New))
        .chain(MAPS)
        .collect();
    let mut out = Vec::new();
    for caps_kind in [Caps::Mixed, Caps::Partial] {
        let c = caps(caps_kind, inputs.n, 7);
        let c32 = to_f32(&c);
        for precision in ["f32", "f64"] {
            let mut best: Vec<Option<Times>> = vec![None; modes.len()];
            for _ in 0..inputs.rounds {
                for (&(kind, set_up), best) in modes.iter().zip(best.iter_mut()) {
                    let times = if precision == "f32" {
                        time_kind(kind, set_up, &c32, &inputs.points32, 1)
                    } else {
                        time_kind(kind, set_up, &c, &inputs.points64, 1)
                    };
                    *best = Some(best.map_or(times, |b| b.min(times)));
                }
                progress();
            }
            let best: Vec<Times> = best.into_iter().flatten().collect();
            let cone = best[0];
            for (&mode, &times) in modes.iter().zip(&best) {
                out.push(Record::new(mode, precision, caps_kind, times, cone));
            }
        }
    }
    out
}

/// One plan's share of a distribution's caps and its cost on them.
#[derive(Clone, Debug)]
pub struct PlanRecord {
    /// The plan's name (`ParallelPlan` / `RadialPlan`).
    pub plan: String,
    /// The fraction of the distribution's caps that get this plan.
    pub share: f64,
    /// The map's size in bytes (cap and plan; the same for every plan).
    pub state_bytes: usize,
    /// The timings on this plan's caps, the ratios against the cone on the
    /// same caps.
    pub timing: Record,
}

impl PlanRecord {
    pub fn to_json(&self) -> Value {
        let mut v = self.timing.to_json();
        v["plan"] = json!(self.plan);
        v["share"] = json!(self.share);
        v["state_bytes"] = json!(self.state_bytes);
        v
    }
}

/// The plan a map of `kind` and `set_up` chooses for a cap, and the map's
/// size in bytes.
fn plan_of<T: Scalar>(kind: MapKind, set_up: SetUp, cap: Cap<T>) -> (String, usize) {
    use std::mem::size_of;
    match (kind, set_up) {
        (MapKind::Parallel, _) => (
            format!("{:?}", ParallelMap::new(cap).plan()),
            size_of::<ParallelMap<T>>(),
        ),
        (MapKind::Radial, SetUp::SingleSample) => (
            format!("{:?}", RadialMap::for_single_sample(cap).plan()),
            size_of::<RadialMap<T>>(),
        ),
        (
            MapKind::Radial,
            SetUp::New | SetUp::Batch | SetUp::FromAngles | SetUp::FromAnglesBatch,
        ) => (
            format!("{:?}", RadialMap::new(cap).plan()),
            size_of::<RadialMap<T>>(),
        ),
        (MapKind::Radial, SetUp::ManySamples) => (
            format!("{:?}", RadialMap::for_many_samples(cap).plan()),
            size_of::<RadialMap<T>>(),
        ),
        (MapKind::Auto, _) => (
            match AutoMap::new(cap) {
                AutoMap::Radial(m) => format!("Radial {:?}", m.plan()),
                AutoMap::Parallel(m) => format!("Parallel {:?}", m.plan()),
                AutoMap::CutDisk(m) => format!("CutDisk {:?}", m.plan()),
                other => format!("{other:?}"),
            },
            size_of::<AutoMap<T>>(),
        ),
        (MapKind::Cone, _) => ("Cone".into(), size_of::<ConeSampler<T>>()),
    }
}

/// Each map's plans over the bench's caps: per set-up, precision and
/// distribution, the caps grouped by the plan the map chooses, each group
/// timed as `measure` times a distribution (at 16 samples a cap and at one)
/// beside the cone on the same caps.
pub fn measure_plans(quick: bool, mut progress: impl FnMut()) -> Vec<PlanRecord> {
    let inputs = Inputs::new(quick);
    let mut out = Vec::new();
    for caps_kind in [Caps::Mixed, Caps::Partial] {
        let c = caps(caps_kind, inputs.n, 7);
        let c32 = to_f32(&c);
        for precision in ["f32", "f64"] {
            for (kind, set_up) in MAPS {
                let run = PlanRun {
                    kind,
                    set_up,
                    caps_kind,
                    precision,
                    rounds: inputs.rounds,
                };
                if precision == "f32" {
                    run.plans_of(&c32, &inputs.points32, &mut out);
                } else {
                    run.plans_of(&c, &inputs.points64, &mut out);
                }
                progress();
            }
        }
    }
    out
}

/// One map, set-up, distribution and precision of [`measure_plans`].
#[derive(Clone, Copy)]
struct PlanRun {
    kind: MapKind,
    set_up: SetUp,
    caps_kind: Caps,
    precision: &'static str,
    rounds: usize,
}

impl PlanRun {
    /// The caps grouped by this map's plan, each group timed beside the cone.
    fn plans_of<T: Scalar>(&self, caps: &[(T, T)], points: &[[T; 2]], out: &mut Vec<PlanRecord>) {
        let PlanRun {
            kind,
            set_up,
            caps_kind,
            precision,
            rounds,
        } = *self;
        // (plan, the map's bytes, the plan's caps)
        type PlanCaps<T> = (String, usize, Vec<(T, T)>);
        let mut groups: Vec<PlanCaps<T>> = Vec::new();
        for &(a, b) in caps {
            let Ok(cap) = Cap::from_angles(a, b) else {
                continue;
            };
            let (plan, bytes) = plan_of(kind, set_up, cap);
            match groups.iter_mut().find(|g| g.0 == plan) {
                Some(g) => g.2.push((a, b)),
                None => groups.push((plan, bytes, vec![(a, b)])),
            }
        }
        // In the order of the plan enums' variants (closed forms first).
        const ORDER: [&str; 11] = [
            "Hidden",
            "Full",
            "EllipseAndLune",
            "Lune",
            "TangentLune",
            "ThinLune",
            "LuneTheta",
            "LuneThetaAndTip",
            "LuneChiSeries",
            "LuneWholeTipChart",
            "LuneFittedTip",
        ];
        groups.sort_by_key(|g| ORDER.iter().position(|&p| p == g.0).unwrap_or(ORDER.len()));
        for (plan, state_bytes, group) in groups {
            let times = time_kind(kind, set_up, &group, points, rounds);
            let cone = time_kind(MapKind::Cone, SetUp::New, &group, points, rounds);
            out.push(PlanRecord {
                plan,
                share: group.len() as f64 / caps.len() as f64,
                state_bytes,
                timing: Record::new((kind, set_up), precision, caps_kind, times, cone),
            });
        }
    }
}

/// Prints records as one pretty JSON array.
fn print_json(v: Vec<Value>) -> Result<(), String> {
    println!(
        "{}",
        serde_json::to_string_pretty(&v).map_err(|e| e.to_string())?
    );
    Ok(())
}

/// The target this build's timings are for: the architecture and the
/// vector features the compiler was allowed (the default x86-64 target has
/// SSE2 alone; `RUSTFLAGS="-C target-cpu=…"` adds more, and moves the
/// figures: the README's speed section).
pub fn build_target() -> String {
    let features: Vec<&str> = [
        ("sse2", cfg!(target_feature = "sse2")),
        ("sse4.1", cfg!(target_feature = "sse4.1")),
        ("avx", cfg!(target_feature = "avx")),
        ("avx2", cfg!(target_feature = "avx2")),
        ("fma", cfg!(target_feature = "fma")),
        ("avx512f", cfg!(target_feature = "avx512f")),
        ("neon", cfg!(target_feature = "neon")),
    ]
    .into_iter()
    .filter_map(|(name, on)| on.then_some(name))
    .collect();
    format!("{} ({})", std::env::consts::ARCH, features.join(", "))
}

pub fn run(args: &[String]) -> Result<(), String> {
    let quick = args.iter().any(|a| a == "--quick");
    let json_out = args.iter().any(|a| a == "--json");
    if args.iter().any(|a| a == "--plans") {
        let recs = measure_plans(quick, || {});
        if json_out {
            return print_json(recs.iter().map(PlanRecord::to_json).collect());
        }
        println!(
            "{:<32} {:<4} {:<8} {:<18} {:>6} {:>6} {:>10} {:>7} {:>10} {:>7}",
            "sampler",
            "prec",
            "caps",
            "plan",
            "share",
            "bytes",
            "ns/sample",
            "× cone",
            "ns 1/cap",
            "× cone"
        );
        for r in &recs {
            let t = &r.timing;
            println!(
                "{:<32} {:<4} {:<8} {:<18} {:>6.3} {:>6} {:>10.1} {:>7.2} {:>10.1} {:>7.2}",
                mode_name(t.sampler, t.set_up),
                t.precision,
                t.caps.name(),
                r.plan,
                r.share,
                r.state_bytes,
                t.ns_per_sample,
                t.ratio_to_cone,
                t.ns_one_sample,
                t.ratio_one_sample
            );
        }
        println!("built for {}", build_target());
        return Ok(());
    }
    let recs = measure(quick, || {});
    if json_out {
        return print_json(recs.iter().map(Record::to_json).collect());
    }
    println!(
        "{:<32} {:<4} {:<8} {:>12} {:>10} {:>8} {:>12} {:>8}",
        "sampler", "prec", "caps", "ns/sample", "ns setup", "× cone", "ns 1/cap", "× cone"
    );
    for r in &recs {
        println!(
            "{:<32} {:<4} {:<8} {:>12.1} {:>10.1} {:>8.2} {:>12.1} {:>8.2}",
            mode_name(r.sampler, r.set_up),
            r.precision,
            r.caps.name(),
            r.ns_per_sample,
            r.ns_setup,
            r.ratio_to_cone,
            r.ns_one_sample,
            r.ratio_one_sample
        );
    }
    println!("built for {}", build_target());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every cap of a distribution gets exactly one plan, and each map's
    /// case plans cover the caps of that case: the shares of a map's plans
    /// sum to one, its full-cap plan's share is the share of β ≥ α and its
    /// ellipse + lune plan's that of 0 ≤ β < α, both counted from the
    /// angles (§1), not from the maps.
    #[test]
    fn plan_shares_cover_the_caps_of_each_case() {
        let recs = measure_plans(true, || {});
        for caps_kind in [Caps::Mixed, Caps::Partial] {
            let c = caps(caps_kind, 2048, 7);
            let full = c.iter().filter(|&&(a, b)| b >= a).count() as f64 / c.len() as f64;
            let el = c.iter().filter(|&&(a, b)| b >= 0.0 && b < a).count() as f64 / c.len() as f64;
            for precision in ["f32", "f64"] {
                for (kind, set_up) in MAPS {
                    let mine: Vec<&PlanRecord> = recs
                        .iter()
                        .filter(|r| {
                            let t = &r.timing;
                            t.caps == caps_kind
                                && t.precision == precision
                                && t.sampler == kind
                                && t.set_up == set_up
                        })
                        .collect();
                    let total: f64 = mine.iter().map(|r| r.share).sum();
                    assert!((total - 1.0).abs() < 1e-12, "{kind:?} {set_up:?}: {total}");
                    // (`AutoMap`'s plans are named with their map first.)
                    let share = |p: &str| {
                        mine.iter()
                            .find(|r| r.plan.rsplit(' ').next() == Some(p))
                            .map_or(0.0, |r| r.share)
                    };
                    // f32 rounding of (α, β) may move a cap across β = α.
                    let slack = if precision == "f32" {
                        2.0 / c.len() as f64
                    } else {
                        0.0
                    };
                    assert!((share("Full") - full).abs() <= slack, "{kind:?} full");
                    assert!(
                        (share("EllipseAndLune") - el).abs() <= slack,
                        "{kind:?} e+l"
                    );
                    for r in &mine {
                        assert!(r.timing.ns_per_sample > 0.0 && r.timing.ns_one_sample > 0.0);
                        assert!(r.state_bytes >= std::mem::size_of::<Cap<f32>>());
                    }
                }
            }
        }
    }
}
