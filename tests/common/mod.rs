//! Shared test helpers: the truth tables written by `tests/data/gen_truth.py`
//! (mpmath, independent of the crate) and f64 reference geometry taken
//! straight from the §3 membership test.
#![allow(dead_code)]

use projcap::{Scalar, Vec3};

/// One row of `area_truth.csv`.
pub struct AreaRow {
    pub alpha: f64,
    pub beta: f64,
    pub area: f64,
}

pub fn area_table() -> Vec<AreaRow> {
    let text = include_str!("../data/area_truth.csv");
    text.lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            AreaRow {
                alpha: v[0],
                beta: v[1],
                area: v[2],
            }
        })
        .collect()
}

/// One row of `sample_truth.csv`: the exact image of (s, t), the index of
/// its largest component, and the derivatives of the exact inverse map with
/// respect to the two other components (a, b in index order).
pub struct SampleRow {
    pub map: String,
    pub alpha: f64,
    pub beta: f64,
    pub s: f64,
    pub t: f64,
    pub dir: [f64; 3],
    pub big: usize,
    pub ds_da: f64,
    pub ds_db: f64,
    pub dt_da: f64,
    pub dt_db: f64,
}

impl SampleRow {
    /// First-order errors (|Δs|, |Δt|) of a returned direction, judged by
    /// its two smaller components.
    pub fn st_error(&self, d: [f64; 3]) -> (f64, f64) {
        let others: Vec<usize> = (0..3).filter(|&i| i != self.big).collect();
        let da = d[others[0]] - self.dir[others[0]];
        let db = d[others[1]] - self.dir[others[1]];
        (
            (self.ds_da * da + self.ds_db * db).abs(),
            (self.dt_da * da + self.dt_db * db).abs(),
        )
    }
}

pub fn sample_table() -> Vec<SampleRow> {
    let text = include_str!("../data/sample_truth.csv");
    text.lines()
        .skip(1)
        .map(|l| {
            let mut it = l.split(',');
            let map = it.next().unwrap().to_string();
            let v: Vec<f64> = it.map(|x| x.parse().unwrap()).collect();
            SampleRow {
                map,
                alpha: v[0],
                beta: v[1],
                s: v[2],
                t: v[3],
                dir: [v[4], v[5], v[6]],
                big: v[7] as usize,
                ds_da: v[8],
                ds_db: v[9],
                dt_da: v[10],
                dt_db: v[11],
            }
        })
        .collect()
}

pub fn to_f64<T: Scalar>(v: Vec3<T>) -> [f64; 3] {
    [v.x.to_f64(), v.y.to_f64(), v.z.to_f64()]
}

/// Angular distance (radians) from `d` to the cap centre, evaluated in f64
/// with the cancellation-free chord form 2 asin(|d − c|/2).
pub fn angle_to_centre(alpha_beta: (f64, f64), d: [f64; 3]) -> f64 {
    let (_, beta) = alpha_beta;
    let c = [beta.cos(), 0.0, beta.sin()];
    let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    let e = [d[0] / n - c[0], d[1] / n - c[1], d[2] / n - c[2]];
    2.0 * ((e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt() / 2.0).asin()
}

/// The §3 membership test in f64: x cos β + z sin β ≥ cos α, z ≥ 0, up to
/// an angular slack `tol` (radians).
pub fn in_cap(alpha: f64, beta: f64, d: [f64; 3], tol: f64) -> bool {
    d[2] >= -tol && angle_to_centre((alpha, beta), d) <= alpha + tol
}

/// Projected area by direct numerical integration of the §3 membership test
/// in f64: F = 2 ∫ (x_max(y) − x_min(y)) dy, the chord ends found by
/// bisection on membership, integrated by composite Gauss–Legendre on a
/// y-grid refined towards the ends. Independent of the crate (and of the
/// closed forms); accurate to ~1e-9 relative on ordinary caps.
pub fn area_by_membership(alpha: f64, beta: f64) -> f64 {
    area_left_of(alpha, beta, f64::INFINITY)
}

/// Area of {region ∩ x ≤ c} by the same membership integration as
/// [`area_by_membership`] (for χ² bins of exactly known area).
pub fn area_left_of(alpha: f64, beta: f64, c: f64) -> f64 {
    let (ca, sb, cb) = (alpha.cos().max(0.0), beta.sin(), beta.cos());
    let inside = |x: f64, y: f64| {
        let r2 = x * x + y * y;
        r2 <= 1.0 && x * cb + (1.0 - r2).max(0.0).sqrt() * sb >= ca
    };
    let chord = |y: f64| -> f64 {
        let rho = (1.0 - y * y).max(0.0).sqrt();
        let x_in = if sb >= 0.0 {
            rho * cb * (1.0 - 1e-12)
        } else {
            rho * (1.0 - 1e-15)
        };
        if !inside(x_in, y) {
            return 0.0;
        }
        let edge = |mut a: f64, mut b: f64| {
            for _ in 0..80 {
                let m = 0.5 * (a + b);
                if inside(m, y) {
                    a = m
                } else {
                    b = m
                }
            }
            a
        };
        let (lo, hi) = (edge(x_in, -rho), edge(x_in, rho));
        (hi.min(c) - lo).max(0.0)
    };
    let ymax = alpha.sin();
    let n_panels = 400;
    let nodes = [
        (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
        (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
        (0.0, 0.568_888_888_888_888_9),
        (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
        (0.906_179_845_938_664, 0.236_926_885_056_189_1),
    ];
    let mut sum = 0.0;
    let h = std::f64::consts::FRAC_PI_2 / n_panels as f64;
    for k in 0..n_panels {
        let mid = (k as f64 + 0.5) * h;
        for (x, w) in nodes {
            let phi = mid + 0.5 * h * x;
            let y = ymax * phi.sin();
            sum += w * 0.5 * h * chord(y) * ymax * phi.cos();
        }
    }
    2.0 * sum
}

/// A small deterministic generator (SplitMix64) for reproducible tests.
#[allow(unused_imports)]
pub use projcap::stratified::SplitMix64 as Rng;
