//! `inverse-fit`: how well a polynomial fitted per cap at set-up inverts a
//! radial lune's sector area, and what the pieces of such a sample cost —
//! the measurements behind `RadialMap::for_many_samples` (issue 16, the
//! performance log's session-16 entry).
//!
//! Accuracy (f64, every figure against an independent truth): t ↦ θ, with
//! A_r(θ) = t A_r(φ_l) and A_r the map's own `partial_area`, is found by
//! bisection to the last bit; each fit is judged by |A_r(θ_fit)/A_r(φ_l) − t|
//! at 204 points of t, the CDF error a sample from the fit would carry.
//! The fits are in u = (1 − t)^(1/3), which takes the tangency end's
//! cube-root law out (A_r(φ_l) − A_r(θ) ∝ (φ_l − θ)³ there, §5), of
//! either the ray angle θ or the tip chart's angle Θ, tan Θ = κ tan θ with
//! κ = (1 − x_e)/sin α (§13): Chebyshev interpolation at K points, and
//! Hermite interpolation (values and slopes) at m points, degree 2m − 1,
//! which a set-up would build from m sector evaluations with their
//! densities.
//!
//! Cost (f32, the same caps, one run, minimum of the rounds): a cap's
//! set-up and n samples by `RadialMap::new`, the same with the search's
//! budget at 0 (first guess, ray and point: a sample with no evaluation),
//! by `RadialMap::for_many_samples` (the fitted inverse), and one sector
//! evaluation (`partial_area`).

use crate::bench::{caps, Caps, Rng};
use crate::flag_value;
use projcap::{Cap, RadialMap, RootOptions, Sampler};
use std::f64::consts::PI;
use std::hint::black_box;
use std::time::Instant;

/// The chart a fit's values are in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Chart {
    /// The ray angle θ.
    Ray,
    /// The tip chart's Θ, tan Θ = κ tan θ.
    Tip,
}

/// A lune cap in f64 with what the fits need.
struct Lune {
    map: RadialMap<f64>,
    /// φ_l, the last ray's angle.
    theta_l: f64,
    /// A_r(φ_l), the half lune's area.
    area_l: f64,
    /// κ = (1 − x_e)/sin α.
    kappa: f64,
}

impl Lune {
    fn new(alpha: f64, beta: f64) -> Option<Self> {
        let cap = Cap::<f64>::from_angles(alpha, beta).ok()?;
        let (xl, yl) = cap.tangency()?;
        let xe = cap.ellipse().centre_x;
        let theta_l = yl.atan2(xl - xe);
        let kappa = (1.0 - xe) / cap.sin_cos_alpha().0;
        let map = RadialMap::new(cap);
        let area_l = map.partial_area(theta_l);
        (area_l > 0.0).then_some(Self {
            map,
            theta_l,
            area_l,
            kappa,
        })
    }

    /// θ with A_r(θ) = t A_r(φ_l), by bisection to the last bit.
    fn theta(&self, t: f64) -> f64 {
        let (mut lo, mut hi) = (0.0f64, self.theta_l);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if self.map.partial_area(mid) < t * self.area_l {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// The fitted function: the chart's angle at u = (1 − t)^(1/3).
    fn chart_angle(&self, chart: Chart, u: f64) -> f64 {
        let theta = self.theta(1.0 - u * u * u);
        match chart {
            Chart::Ray => theta,
            Chart::Tip => (self.kappa * theta.tan()).atan(),
        }
    }

    /// θ from the chart's angle, clamped to the lune.
    fn ray_angle(&self, chart: Chart, v: f64) -> f64 {
        let theta = match chart {
            Chart::Ray => v,
            Chart::Tip => (v.tan() / self.kappa).atan(),
        };
        theta.clamp(0.0, self.theta_l)
    }

    /// |A_r(θ)/A_r(φ_l) − t|.
    fn cdf_error(&self, theta: f64, t: f64) -> f64 {
        (self.map.partial_area(theta) / self.area_l - t).abs()
    }
}

/// Chebyshev points of [0, 1], largest first.
fn chebyshev_points(k: usize) -> Vec<f64> {
    (0..k)
        .map(|j| 0.5 + 0.5 * ((2 * j + 1) as f64 * PI / (2 * k) as f64).cos())
        .collect()
}

/// The interpolant of `values` at `chebyshev_points(k)`, by its Chebyshev
/// coefficients, evaluated by Clenshaw's recurrence.
fn chebyshev_fit(values: &[f64]) -> impl Fn(f64) -> f64 {
    let k = values.len();
    let coef: Vec<f64> = (0..k)
        .map(|m| {
            let sum: f64 = values
                .iter()
                .enumerate()
                .map(|(j, v)| v * ((m * (2 * j + 1)) as f64 * PI / (2 * k) as f64).cos())
                .sum();
            sum * if m == 0 { 1.0 } else { 2.0 } / k as f64
        })
        .collect();
    move |u: f64| {
        let x = 2.0 * u - 1.0;
        let (mut b1, mut b2) = (0.0, 0.0);
        for &c in coef.iter().skip(1).rev() {
            let b0 = 2.0 * x * b1 - b2 + c;
            b2 = b1;
            b1 = b0;
        }
        x * b1 - b2 + coef[0]
    }
}

/// The Hermite interpolant of values and slopes at `nodes` (degree
/// 2m − 1), in Newton form from confluent divided differences.
fn hermite_fit(nodes: &[f64], values: &[f64], slopes: &[f64]) -> impl Fn(f64) -> f64 {
    let z: Vec<f64> = nodes.iter().flat_map(|&u| [u, u]).collect();
    let k = z.len();
    let mut column: Vec<f64> = (0..k).map(|i| values[i / 2]).collect();
    let mut coef = vec![column[0]];
    for level in 1..k {
        column = (0..k - level)
            .map(|i| {
                if level == 1 && i % 2 == 0 {
                    slopes[i / 2]
                } else {
                    (column[i + 1] - column[i]) / (z[i + level] - z[i])
                }
            })
            .collect();
        coef.push(column[0]);
    }
    move |u: f64| {
        let last = coef.len() - 1;
        (0..last)
            .rev()
            .fold(coef[last], |p, i| coef[i] + (u - z[i]) * p)
    }
}

/// Worst CDF error of each fit over the lunes: (Chebyshev by K, Hermite by
/// m) for each chart.
fn accuracy(lunes: &[Lune], ks: &[usize], ms: &[usize]) -> Vec<(Chart, Vec<f64>, Vec<f64>)> {
    let tests: Vec<f64> = (0..200)
        .map(|i| (i as f64 + 0.5) / 200.0)
        .chain([1e-6, 1e-4, 0.999, 0.99999])
        .collect();
    [Chart::Ray, Chart::Tip]
        .into_iter()
        .map(|chart| {
            let mut cheb = vec![0.0f64; ks.len()];
            let mut herm = vec![0.0f64; ms.len()];
            for lune in lunes {
                let judge = |fit: &dyn Fn(f64) -> f64| {
                    tests
                        .iter()
                        .map(|&t| lune.cdf_error(lune.ray_angle(chart, fit((1.0 - t).cbrt())), t))
                        .fold(0.0f64, f64::max)
                };
                for (worst, &k) in cheb.iter_mut().zip(ks) {
                    let values: Vec<f64> = chebyshev_points(k)
                        .iter()
                        .map(|&u| lune.chart_angle(chart, u))
                        .collect();
                    *worst = worst.max(judge(&chebyshev_fit(&values)));
                }
                for (worst, &m) in herm.iter_mut().zip(ms) {
                    let nodes = chebyshev_points(m);
                    let values: Vec<f64> =
                        nodes.iter().map(|&u| lune.chart_angle(chart, u)).collect();
                    // Slopes by central differences of the bisected truth
                    // (a set-up would have them from the sector's density).
                    let h = 1e-5;
                    let slopes: Vec<f64> = nodes
                        .iter()
                        .map(|&u| {
                            (lune.chart_angle(chart, u + h) - lune.chart_angle(chart, u - h))
                                / (2.0 * h)
                        })
                        .collect();
                    *worst = worst.max(judge(&hermite_fit(&nodes, &values, &slopes)));
                }
            }
            (chart, cheb, herm)
        })
        .collect()
}

/// ns a cap, f32: set-up and n samples by `RadialMap::new` (exact, and
/// with the search's budget at 0), set-up and one sector evaluation,
/// set-up alone, and set-up and n samples by `RadialMap::for_many_samples`.
fn cost(caps: &[(f32, f32, f32)], n: usize, rounds: usize) -> [f64; 5] {
    let mut rng = Rng(5);
    let pts: Vec<[f32; 2]> = (0..8192)
        .map(|_| [rng.uniform_f32(), rng.uniform_f32()])
        .collect();
    let budget_0 = RootOptions {
        max_iterations: 0,
        ..RootOptions::default()
    };
    let mut best = [f64::INFINITY; 5];
    for _ in 0..rounds {
        for (mode, best) in best.iter_mut().enumerate() {
            let start = Instant::now();
            let mut acc = 0.0f32;
            for (i, &(a, b, theta_l)) in caps.iter().enumerate() {
                let Ok(cap) = Cap::<f32>::from_angles(black_box(a), black_box(b)) else {
                    continue;
                };
                let map = if mode == 4 {
                    RadialMap::for_many_samples(cap)
                } else {
                    RadialMap::new(cap)
                };
                match mode {
                    2 => acc += map.partial_area(black_box(theta_l * 0.5)),
                    3 => acc += black_box(&map).cap().projected_solid_angle(),
                    _ => {}
                }
                if mode == 2 || mode == 3 {
                    continue;
                }
                let map = if mode == 1 {
                    map.with_root_options(budget_0)
                } else {
                    map
                };
                for u in &pts[(i * n) % pts.len()..][..n] {
                    if let Some(s) = map.sample(*u) {
                        acc += s.direction.z;
                    }
                }
            }
            black_box(acc);
            *best = best.min(start.elapsed().as_secs_f64() * 1e9 / caps.len() as f64);
        }
    }
    best
}

pub fn run(args: &[String]) -> Result<(), String> {
    let count: usize = flag_value(args, "--caps")
        .map(|v| v.parse().map_err(|_| format!("bad --caps {v:?}")))
        .transpose()?
        .unwrap_or(400);
    // The bench's partial caps that are lunes (β < 0), as f32 values.
    let mut angles = Vec::new();
    let mut seed = 7;
    while angles.len() < count {
        angles.extend(
            caps(Caps::Partial, 4 * count, seed)
                .into_iter()
                .filter(|&(_, b)| b < 0.0)
                .map(|(a, b)| (a as f32, b as f32)),
        );
        seed += 1;
    }
    angles.truncate(count);
    let lunes: Vec<Lune> = angles
        .iter()
        .filter_map(|&(a, b)| Lune::new(a as f64, b as f64))
        .collect();
    let (ks, ms) = ([8, 12, 16, 20, 24, 32], [6, 8, 10, 12]);
    println!(
        "worst |A_r(θ_fit)/A_r(φ_l) − t| over {} lunes (f64, u = (1 − t)^(1/3))",
        lunes.len()
    );
    for (chart, cheb, herm) in accuracy(&lunes, &ks, &ms) {
        let name = match chart {
            Chart::Ray => "θ(u)",
            Chart::Tip => "Θ(u)",
        };
        for (k, e) in ks.iter().zip(&cheb) {
            println!("  {name}  Chebyshev, {k:2} points: {e:.2e}");
        }
        for (m, e) in ms.iter().zip(&herm) {
            println!(
                "  {name}  Hermite, {m:2} points (degree {:2}): {e:.2e}",
                2 * m - 1
            );
        }
    }
    let caps32: Vec<(f32, f32, f32)> = angles
        .iter()
        .filter_map(|&(a, b)| {
            let cap = Cap::<f32>::from_angles(a, b).ok()?;
            let (xl, yl) = cap.tangency()?;
            Some((a, b, yl.atan2(xl - cap.ellipse().centre_x)))
        })
        .collect();
    println!(
        "ns a cap, f32, {} lunes, minimum of 15 rounds:",
        caps32.len()
    );
    for n in [1, 16, 64, 256] {
        let [exact, guess, eval, setup, many] = cost(&caps32, n, 15);
        println!(
            "  n = {n:3}: set-up and n samples {exact:8.1}, at budget 0 {guess:8.1}, \
             for_many_samples {many:8.1}; set-up {setup:6.1}, one sector evaluation {:5.1}",
            eval - setup
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A polynomial of degree 7 and its derivative.
    fn p7(u: f64) -> f64 {
        (((((((0.3 * u - 1.1) * u + 0.7) * u + 2.0) * u - 0.4) * u + 1.5) * u - 3.0) * u) + 0.25
    }
    fn dp7(u: f64) -> f64 {
        let h = 1e-6;
        (p7(u + h) - p7(u - h)) / (2.0 * h)
    }

    /// Both interpolants reproduce a polynomial of their degree: Chebyshev
    /// at 8 points, Hermite at 4 points with slopes (degree 7); with one
    /// point fewer neither does.
    #[test]
    fn interpolants_reproduce_their_degree() {
        let grid: Vec<f64> = (0..=50).map(|i| i as f64 / 50.0).collect();
        let worst = |fit: &dyn Fn(f64) -> f64| {
            grid.iter()
                .map(|&u| (fit(u) - p7(u)).abs())
                .fold(0.0f64, f64::max)
        };
        for (k, ok) in [(8, true), (7, false)] {
            let values: Vec<f64> = chebyshev_points(k).iter().map(|&u| p7(u)).collect();
            let e = worst(&chebyshev_fit(&values));
            assert_eq!(e < 1e-12, ok, "Chebyshev, {k} points: {e:e}");
        }
        for (m, ok) in [(4, true), (3, false)] {
            let nodes = chebyshev_points(m);
            let values: Vec<f64> = nodes.iter().map(|&u| p7(u)).collect();
            let slopes: Vec<f64> = nodes.iter().map(|&u| dp7(u)).collect();
            let e = worst(&hermite_fit(&nodes, &values, &slopes));
            assert_eq!(e < 1e-8, ok, "Hermite, {m} points: {e:e}");
        }
    }

    /// The bisected truth inverts the map's sector area to rounding, and
    /// the tip chart's angle maps back to the ray angle.
    #[test]
    fn bisection_truth_inverts_the_sector() {
        let lune = Lune::new(0.3, -0.1).unwrap();
        for t in [1e-6, 0.1, 0.5, 0.9, 0.999_999] {
            let theta = lune.theta(t);
            assert!(lune.cdf_error(theta, t) < 1e-14, "t = {t}");
            let u = (1.0 - t).cbrt();
            let back = lune.ray_angle(Chart::Tip, lune.chart_angle(Chart::Tip, u));
            assert!((back - theta).abs() < 1e-14 * lune.theta_l, "t = {t}");
        }
    }
}
