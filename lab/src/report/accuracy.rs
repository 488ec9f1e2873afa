//! Accuracy against the independent truth of `tests/data` (mpmath; see
//! `tests/data/gen_truth.py`), a naive evaluation of the closed forms for
//! comparison, and root-finder statistics over the whole domain.

use crate::bench::Rng;
use projcap::{Cap, ParallelMap, RadialMap, Sampler, Scalar, Visibility};
use projcap_testkit::{area_table as area_rows, in_cap, sample_table, to_f64, AreaRow};
use serde_json::{json, Value};

/// F by the §3 closed forms evaluated as written (acos of x_l and of u, the
/// segment difference for lunes, sines and cosines re-derived from the
/// angles): what a direct transcription, like the paper's reference code,
/// computes. Shown next to the crate's F to make the hazards visible.
pub fn naive_area<T: Scalar>(alpha: T, beta: T) -> T {
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    let seg = |c: T| {
        let c = c.clamp_to(-T::ONE, T::ONE);
        acos(c) - c * (T::ONE - c * c).sqrt_pos()
    };
    if beta <= -alpha {
        return T::ZERO;
    }
    let axay = sa * sa * sb.abs();
    if beta >= alpha {
        return T::PI * axay;
    }
    let xl = ca / cb;
    let u = ca / sa * (sb.abs() / cb);
    if beta >= T::ZERO {
        axay * (T::PI - seg(u)) + seg(xl)
    } else {
        seg(xl) - axay * seg(u)
    }
}

/// acos from atan2 and sqrt (Scalar carries no acos: the crate never needs it).
fn acos<T: Scalar>(c: T) -> T {
    ((T::ONE - c) * (T::ONE + c)).sqrt_pos().atan2(c)
}

/// The regions of the domain where methods fail (§9), for the
/// per-region table. A cap may belong to several.
pub fn regions(alpha: f64, beta: f64) -> Vec<&'static str> {
    let mut r = Vec::new();
    let thickness = (alpha + beta) / alpha;
    if beta <= -alpha {
        r.push("hidden");
        return r;
    }
    if beta < 0.0 && thickness < 1e-2 {
        r.push("thin lune ((α+β)/α < 1e-2)");
    } else if beta < 0.0 {
        r.push("lune");
    } else if beta < alpha {
        r.push("ellipse + lune");
    } else {
        r.push("full");
    }
    if alpha < 0.01 {
        r.push("tiny cap (α < 0.01)");
    }
    if beta < alpha && beta > 0.99 * alpha {
        r.push("near full (β > 0.99 α)");
    }
    if beta.abs() < 1e-3 * alpha {
        r.push("grazing centre (|β| < 1e-3 α)");
    }
    if alpha > 1.5 {
        r.push("α near π/2 (α > 1.5)");
    }
    r
}

#[derive(Default, Clone)]
struct Stat {
    worst: f64,
    at: (f64, f64),
    sum: f64,
    n: usize,
}

impl Stat {
    fn add(&mut self, e: f64, at: (f64, f64)) {
        if e > self.worst || self.n == 0 {
            self.worst = e;
            self.at = at;
        }
        self.sum += e;
        self.n += 1;
    }
    fn json(&self) -> Value {
        json!({"worst": self.worst, "mean": if self.n > 0 { self.sum / self.n as f64 } else { 0.0 },
               "worst_at": {"alpha": self.at.0, "beta": self.at.1}, "caps": self.n})
    }
}

/// Relative error of F for one precision, ours and naive, per region.
fn area_errors<T: Scalar>() -> Value {
    let mut ours: std::collections::BTreeMap<&str, Stat> = Default::default();
    let mut naive: std::collections::BTreeMap<&str, Stat> = Default::default();
    for row in area_rows() {
        let (a, b) = (T::from_f64(row.alpha), T::from_f64(row.beta));
        let Ok(cap) = Cap::<T>::from_angles(a, b) else {
            continue;
        };
        let rel = |f: f64| {
            if row.area == 0.0 {
                f.abs()
            } else {
                (f / row.area - 1.0).abs()
            }
        };
        let e_ours = rel(cap.projected_solid_angle().to_f64());
        let f_naive = naive_area(a, b).to_f64();
        let e_naive = if f_naive.is_finite() {
            rel(f_naive)
        } else {
            f64::INFINITY
        };
        for region in regions(row.alpha, row.beta).into_iter().chain(["all caps"]) {
            ours.entry(region)
                .or_default()
                .add(e_ours, (row.alpha, row.beta));
            naive
                .entry(region)
                .or_default()
                .add(e_naive.min(1e300), (row.alpha, row.beta));
        }
    }
    let table = |m: &std::collections::BTreeMap<&str, Stat>| -> Value {
        m.iter()
            .map(|(k, v)| ((*k).to_string(), v.json()))
            .collect::<serde_json::Map<_, _>>()
            .into()
    };
    // Share of caps (F > 0) whose naive F is off by more than `thr`
    // (a NaN counts as off).
    let naive_errors: Vec<f64> = area_rows()
        .iter()
        .filter(|r| {
            r.area > 0.0 && Cap::<T>::from_angles(T::from_f64(r.alpha), T::from_f64(r.beta)).is_ok()
        })
        .map(|r| {
            (naive_area(T::from_f64(r.alpha), T::from_f64(r.beta)).to_f64() / r.area - 1.0).abs()
        })
        .collect();
    let naive_bad = |thr: f64| {
        naive_errors
            .iter()
            .filter(|e| e.is_nan() || **e > thr)
            .count() as f64
            / naive_errors.len().max(1) as f64
    };
    json!({"ours": table(&ours), "naive": table(&naive),
           "naive_fraction_above_1e-4": naive_bad(1e-4), "naive_fraction_above_1e-2": naive_bad(1e-2)})
}

/// Errors of samples against the exact maps: |Δs|, |Δt| (judged by the two
/// smaller components, through the exact inverse's derivatives), membership
/// and the pdf against cos θ / F.
fn sample_errors<T: Scalar>() -> Value {
    let mut out = serde_json::Map::new();
    for map_name in ["parallel", "radial"] {
        let (mut ds, mut dt, mut pdf) = (Stat::default(), Stat::default(), Stat::default());
        let mut outside = 0usize;
        let mut max_it = 0u32;
        let mut sum_it = 0u64;
        let mut n = 0usize;
        for row in sample_table().iter().filter(|r| r.map == map_name) {
            let (alpha, beta, s, t) = (row.alpha, row.beta, row.s, row.t);
            let Ok(cap) = Cap::<T>::from_angles(T::from_f64(alpha), T::from_f64(beta)) else {
                continue;
            };
            let sampler: Box<dyn Sampler<T>> = if map_name == "parallel" {
                Box::new(ParallelMap::new(cap))
            } else {
                Box::new(RadialMap::new(cap))
            };
            let Some(smp) = sampler.sample([T::from_f64(s), T::from_f64(t)]) else {
                continue;
            };
            let d = to_f64(smp.direction);
            let (es, et) = row.st_error(d);
            ds.add(es, (alpha, beta));
            dt.add(et, (alpha, beta));
            // cos θ / F with the exact direction and the exact F of these inputs.
            let (a32, b32) = (T::from_f64(alpha).to_f64(), T::from_f64(beta).to_f64());
            if let Some(f) = exact_area_for(a32, b32) {
                let p = sampler.pdf(smp.direction).to_f64();
                if row.dir[2] > 1e-30 {
                    pdf.add((p / (row.dir[2] / f) - 1.0).abs(), (alpha, beta));
                }
            }
            if !in_cap(a32, b32, d, 8.0 * T::EPSILON.to_f64()) || d[2] < 0.0 {
                outside += 1;
            }
            max_it = max_it.max(smp.iterations);
            sum_it += smp.iterations as u64;
            n += 1;
        }
        out.insert(
            map_name.to_string(),
            json!({"s_error": ds.json(), "t_error": dt.json(), "pdf_relative_error": pdf.json(),
                   "outside_cap": outside, "samples": n, "iterations_max": max_it,
                   "iterations_mean": sum_it as f64 / n.max(1) as f64}),
        );
    }
    out.into()
}

/// The truth table's F for inputs equal (as f64) to the given ones.
fn exact_area_for(alpha: f64, beta: f64) -> Option<f64> {
    thread_local! {
        static ROWS: Vec<AreaRow> = area_rows();
    }
    ROWS.with(|rows| projcap_testkit::exact_area_for(rows, alpha, beta))
}

/// Root-finder statistics for caps drawn uniformly from the whole domain
/// (α uniform in (0, π/2], β uniform in (−α, π/2]) and uniform (s, t).
pub fn iteration_stats<T: Scalar>(n: usize) -> Value {
    let mut out = serde_json::Map::new();
    for map_name in ["parallel", "radial"] {
        let mut rng = Rng(2024);
        let (mut sum, mut max, mut fallbacks, mut count) = (0u64, 0u32, 0usize, 0usize);
        while count < n {
            let a = (core::f64::consts::FRAC_PI_2 * (1.0 - rng.uniform())).max(1e-6);
            let b = -a + (core::f64::consts::FRAC_PI_2 + a) * rng.uniform();
            let Ok(cap) = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(b)) else {
                continue;
            };
            if cap.visibility() == Visibility::Hidden {
                continue;
            }
            let u = [T::from_f64(rng.uniform()), T::from_f64(rng.uniform())];
            let smp = if map_name == "parallel" {
                ParallelMap::new(cap).sample(u)
            } else {
                RadialMap::new(cap).sample(u)
            };
            let Some(smp) = smp else { continue };
            sum += smp.iterations as u64;
            max = max.max(smp.iterations);
            fallbacks += usize::from(!smp.converged);
            count += 1;
        }
        out.insert(
            map_name.to_string(),
            json!({"mean": sum as f64 / n as f64, "max": max, "bound": T::MAX_ROOT_ITERATIONS,
                   "fallback_rate": fallbacks as f64 / n as f64, "samples": n}),
        );
    }
    out.into()
}

/// Everything of this section, for results.json.
pub fn run(quick: bool) -> Value {
    let n = if quick { 20_000 } else { 200_000 };
    json!({
        "area": {"f32": area_errors::<f32>(), "f64": area_errors::<f64>()},
        "samples": {"f32": sample_errors::<f32>(), "f64": sample_errors::<f64>()},
        "iterations_uniform_domain": {"f32": iteration_stats::<f32>(n), "f64": iteration_stats::<f64>(n)},
    })
}
