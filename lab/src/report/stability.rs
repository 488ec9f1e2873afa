//! Stability maps over (α, β): F error, CDF error and iteration counts, with
//! a logarithmic axis for the lune thickness (α + β)/α, which is < 1 for a
//! lune, in [1, 2) for an ellipse + lune and ≥ 2 for a full cap.
//!
//! Truth for the f32 maps is the crate in f64 (nine more digits; its own
//! accuracy, ≤ 1e-12, is checked against mpmath by the tests), for the f64
//! maps the crate in double-double (`crate::dd`, checked against mpmath to
//! 1e-18), and for the CDF the inverse map in the wider type at the sample's
//! direction — the exact cumulative area fraction at the returned direction.
//! The naive column evaluates the closed forms as written (see
//! `accuracy::naive_area`).

use super::accuracy::naive_area;
use super::svg;
use crate::dd::DD;
use projcap::Scalar;
use projcap::{AutoMap, Cap, ParallelMap, RadialMap, Sampler, Vec3, Visibility};
use serde_json::{json, Value};

/// Cell centres: α log-spaced in [1e-4, π/2], thickness log-spaced in
/// [1e-5, 3].
pub struct Grid {
    pub alphas: Vec<f64>,
    pub thickness: Vec<f64>,
}

impl Grid {
    pub fn new(n: usize) -> Self {
        let log_space = |a: f64, b: f64| -> Vec<f64> {
            (0..n)
                .map(|i| (a.ln() + (b.ln() - a.ln()) * (i as f64 + 0.5) / n as f64).exp())
                .collect()
        };
        Grid {
            alphas: log_space(1e-4, core::f64::consts::FRAC_PI_2),
            thickness: log_space(1e-5, 3.0),
        }
    }
    /// β of a cell, clamped to the domain; the f32-rounded (α, β).
    pub fn cap(&self, i: usize, j: usize) -> (f32, f32) {
        let a = self.alphas[i];
        let b = (a * (self.thickness[j] - 1.0))
            .clamp(-core::f64::consts::FRAC_PI_2, core::f64::consts::FRAC_PI_2);
        (a as f32, b as f32)
    }
}

/// Points of the unit square at which each cell's maps are probed.
const PROBES: [[f64; 2]; 8] = [
    [0.1, 0.05],
    [0.5, 0.5],
    [0.9, 0.95],
    [0.3, 0.8],
    [0.7, 0.2],
    [0.02, 0.6],
    [0.98, 0.35],
    [0.5, 0.999],
];

/// The maps of a cell: parallel, radial, `AutoMap`.
const MAPS: usize = 3;

/// A quantity read off a cell, for one map.
type CellValue = Box<dyn Fn(&Cell) -> f64>;

struct Cell {
    f_err_ours: f64,
    f_err_naive: f64,
    /// [parallel, radial, auto] (`AutoMap`: the cut-disk map on an
    /// ellipse + lune, §19, §20).
    cdf_err: [f64; MAPS],
    /// The same in f64, against the crate run in double-double.
    f64_f_err_ours: f64,
    f64_f_err_naive: f64,
    f64_cdf_err: [f64; MAPS],
    iterations: [[f64; 2]; MAPS], // [map][precision]
}

fn measure(a32: f32, b32: f32) -> Option<Cell> {
    let c32 = Cap::<f32>::from_angles(a32, b32).ok()?;
    let c64 = Cap::<f64>::from_angles(a32 as f64, b32 as f64).ok()?;
    if c64.visibility() == Visibility::Hidden {
        return None;
    }
    let f = c64.projected_solid_angle();
    let f_err_ours = (c32.projected_solid_angle() as f64 / f - 1.0).abs();
    let naive = naive_area(a32, b32) as f64;
    let f_err_naive = if naive.is_finite() {
        (naive / f - 1.0).abs()
    } else {
        1.0
    };
    let mut cdf_err = [0.0f64; MAPS];
    let mut iterations = [[0.0f64; 2]; MAPS];
    let maps32: [Box<dyn Sampler<f32>>; MAPS] = [
        Box::new(ParallelMap::new(c32)),
        Box::new(RadialMap::new(c32)),
        Box::new(AutoMap::new(c32)),
    ];
    let maps64: [Box<dyn Sampler<f64>>; MAPS] = [
        Box::new(ParallelMap::new(c64)),
        Box::new(RadialMap::new(c64)),
        Box::new(AutoMap::new(c64)),
    ];
    for m in 0..MAPS {
        for p in PROBES {
            let s32 = maps32[m].sample([p[0] as f32, p[1] as f32])?;
            let d = Vec3::new(
                s32.direction.x as f64,
                s32.direction.y as f64,
                s32.direction.z as f64,
            );
            let [s, t] = maps64[m].invert(d)?;
            cdf_err[m] = cdf_err[m]
                .max((t - p[1] as f32 as f64).abs())
                .max((s - p[0] as f32 as f64).abs());
            iterations[m][0] += s32.iterations as f64 / PROBES.len() as f64;
            let s64 = maps64[m].sample(p)?;
            iterations[m][1] += s64.iterations as f64 / PROBES.len() as f64;
        }
    }
    // f64 against double-double.
    let (a64, b64) = (a32 as f64, b32 as f64);
    let cdd = Cap::<DD>::from_angles(DD::from_f64(a64), DD::from_f64(b64)).ok()?;
    let fdd = cdd.projected_solid_angle();
    let rel = |x: f64| ((DD::from_f64(x) - fdd) / fdd).to_f64().abs();
    let f64_f_err_ours = rel(f);
    let naive64 = naive_area(a64, b64);
    let f64_f_err_naive = if naive64.is_finite() {
        rel(naive64)
    } else {
        1.0
    };
    let mapsdd: [Box<dyn Sampler<DD>>; MAPS] = [
        Box::new(ParallelMap::new(cdd)),
        Box::new(RadialMap::new(cdd)),
        Box::new(AutoMap::new(cdd)),
    ];
    let mut f64_cdf_err = [0.0f64; MAPS];
    for m in 0..MAPS {
        for p in PROBES {
            let s64 = maps64[m].sample(p)?;
            let d = s64.direction;
            let [s, t] = mapsdd[m].invert(Vec3::new(
                DD::from_f64(d.x),
                DD::from_f64(d.y),
                DD::from_f64(d.z),
            ))?;
            let e = (s - DD::from_f64(p[0]))
                .to_f64()
                .abs()
                .max((t - DD::from_f64(p[1])).to_f64().abs());
            f64_cdf_err[m] = f64_cdf_err[m].max(e);
        }
    }
    Some(Cell {
        f_err_ours,
        f_err_naive,
        cdf_err,
        f64_f_err_ours,
        f64_f_err_naive,
        f64_cdf_err,
        iterations,
    })
}

/// The maps as SVG files (name, contents) and the summary for results.json.
pub fn run(n: usize, mut tick: impl FnMut()) -> (Vec<(String, String)>, Value) {
    let g = Grid::new(n);
    let mut cells: Vec<Vec<Option<Cell>>> = Vec::with_capacity(n);
    for j in 0..n {
        let row = (0..n).map(|i| {
            let (a, b) = g.cap(i, j);
            measure(a, b)
        });
        cells.push(row.collect());
        tick();
    }
    let x_ticks: Vec<(f64, String)> = [1e-4f64, 1e-3, 1e-2, 0.1, 1.0]
        .iter()
        .map(|&a| {
            (
                (a.ln() - 1e-4f64.ln()) / (core::f64::consts::FRAC_PI_2.ln() - 1e-4f64.ln()),
                format!("{a}"),
            )
        })
        .collect();
    let y_ticks: Vec<(f64, String)> = [1e-5f64, 1e-4, 1e-3, 1e-2, 0.1, 1.0, 2.0]
        .iter()
        .map(|&r| {
            (
                (r.ln() - 1e-5f64.ln()) / (3f64.ln() - 1e-5f64.ln()),
                format!("{r}"),
            )
        })
        .collect();
    let grab = |f: &dyn Fn(&Cell) -> f64| -> Vec<Vec<f64>> {
        cells
            .iter()
            .map(|row| row.iter().map(|c| c.as_ref().map_or(f64::NAN, f)).collect())
            .collect()
    };
    let worst = |v: &[Vec<f64>]| {
        v.iter()
            .flatten()
            .filter(|x| x.is_finite())
            .fold(0.0f64, |a, &b| a.max(b))
    };
    let mean = |v: &[Vec<f64>]| {
        let xs: Vec<f64> = v
            .iter()
            .flatten()
            .copied()
            .filter(|x| x.is_finite())
            .collect();
        xs.iter().sum::<f64>() / xs.len().max(1) as f64
    };
    let frac_above = |v: &[Vec<f64>], thr: f64| {
        let xs: Vec<f64> = v
            .iter()
            .flatten()
            .copied()
            .filter(|x| !x.is_nan())
            .collect();
        xs.iter().filter(|&&x| x > thr).count() as f64 / xs.len().max(1) as f64
    };
    let xl = "aperture α (log)";
    let yl = "thickness (α+β)/α (log)";
    let mut files = Vec::new();
    let mut summary = serde_json::Map::new();
    let err_maps: [(&str, &str, CellValue); 10] = [
        (
            "f64_area_error_ours",
            "F relative error, f64, projcap (truth: double-double)",
            Box::new(|c: &Cell| c.f64_f_err_ours.max(1e-20)),
        ),
        (
            "f64_area_error_naive",
            "F relative error, f64, closed forms as written",
            Box::new(|c: &Cell| c.f64_f_err_naive.max(1e-20)),
        ),
        (
            "f64_cdf_error_parallel",
            "max |Δs|, |Δt| of f64 samples, parallel map",
            Box::new(|c: &Cell| c.f64_cdf_err[0].max(1e-20)),
        ),
        (
            "f64_cdf_error_radial",
            "max |Δs|, |Δt| of f64 samples, radial map",
            Box::new(|c: &Cell| c.f64_cdf_err[1].max(1e-20)),
        ),
        (
            "f64_cdf_error_auto",
            "max |Δs|, |Δt| of f64 samples, AutoMap (cut-disk on ellipse + lunes)",
            Box::new(|c: &Cell| c.f64_cdf_err[2].max(1e-20)),
        ),
        (
            "f32_area_error_ours",
            "F relative error, f32, projcap",
            Box::new(|c: &Cell| c.f_err_ours.max(1e-17)),
        ),
        (
            "f32_area_error_naive",
            "F relative error, f32, closed forms as written",
            Box::new(|c: &Cell| c.f_err_naive.max(1e-17)),
        ),
        (
            "f32_cdf_error_parallel",
            "max |Δs|, |Δt| of f32 samples, parallel map",
            Box::new(|c: &Cell| c.cdf_err[0].max(1e-17)),
        ),
        (
            "f32_cdf_error_radial",
            "max |Δs|, |Δt| of f32 samples, radial map",
            Box::new(|c: &Cell| c.cdf_err[1].max(1e-17)),
        ),
        (
            "f32_cdf_error_auto",
            "max |Δs|, |Δt| of f32 samples, AutoMap (cut-disk on ellipse + lunes)",
            Box::new(|c: &Cell| c.cdf_err[2].max(1e-17)),
        ),
    ];
    for (name, title, f) in err_maps.iter() {
        let v = grab(f.as_ref());
        let lo = if name.starts_with("f64") { 1e-17 } else { 1e-9 };
        files.push((
            format!("{name}.svg"),
            svg::heat_map(title, xl, yl, &x_ticks, &y_ticks, &v, true, lo, 1.0),
        ));
        summary.insert(
            name.to_string(),
            json!({"worst": worst(&v), "mean": mean(&v), "fraction_above_1e-5": frac_above(&v, 1e-5),
                   "fraction_above_1e-2": frac_above(&v, 1e-2), "fraction_above_1e-12": frac_above(&v, 1e-12)}),
        );
    }
    for (m, map) in ["parallel", "radial", "auto"].iter().enumerate() {
        for (p, prec) in ["f32", "f64"].iter().enumerate() {
            let v = grab(&|c: &Cell| c.iterations[m][p]);
            let name = format!("{prec}_iterations_{map}");
            let title = format!("mean root-finder iterations, {map} map, {prec}");
            files.push((
                format!("{name}.svg"),
                svg::heat_map(&title, xl, yl, &x_ticks, &y_ticks, &v, false, 0.0, 12.0),
            ));
            summary.insert(
                name,
                json!({"worst_cell_mean": worst(&v), "mean": mean(&v)}),
            );
        }
    }
    summary.insert("grid".into(), json!({"cells": n * n, "alpha": [1e-4, core::f64::consts::FRAC_PI_2], "thickness": [1e-5, 3.0]}));
    (files, summary.into())
}
