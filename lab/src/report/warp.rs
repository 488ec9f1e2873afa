//! Warping plots: how each map deforms the unit square (its s- and
//! t-isocurves) for the three visible cases (the cut-disk map for the two
//! it samples), and a strip of the radial map
//! as β moves from above α to below 0, showing that it changes continuously.

use super::svg;
use projcap::{Cap, CutDiskMap, ParallelMap, RadialMap, Sampler};

const S_COLOUR: &str = "#1f77b4";
const T_COLOUR: &str = "#d62728";

/// Isocurves s = k/n (t varying) and t = k/n (s varying), in the (x, y) plane.
fn isocurves(m: &dyn Sampler<f64>, n: usize, steps: usize) -> Vec<(Vec<(f64, f64)>, &'static str)> {
    let mut lines = Vec::new();
    let xy = |s: f64, t: f64| {
        m.sample([s, t])
            .map(|d| (d.direction.x, d.direction.y))
            .unwrap_or((0.0, 0.0))
    };
    for k in 0..=n {
        let c = k as f64 / n as f64;
        lines.push((
            (0..=steps)
                .map(|i| xy(c, i as f64 / steps as f64))
                .collect(),
            S_COLOUR,
        ));
        lines.push((
            (0..=steps)
                .map(|i| xy(i as f64 / steps as f64, c))
                .collect(),
            T_COLOUR,
        ));
    }
    lines
}

fn bounds(lines: &[(Vec<(f64, f64)>, &'static str)]) -> (f64, f64, f64, f64) {
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (pts, _) in lines {
        for &(x, y) in pts {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    let pad = 0.03 * (x1 - x0).max(y1 - y0);
    (x0 - pad, x1 + pad, y0 - pad, y1 + pad)
}

/// (file name, svg) for every plot.
pub fn run() -> Vec<(String, String)> {
    let mut files = Vec::new();
    let cases = [
        ("ellipse", 0.5, 1.0),
        ("ellipse_lune", 0.5, 0.2),
        ("lune", 0.7, -0.2),
    ];
    for (case, a, b) in cases {
        let cap = Cap::<f64>::from_angles(a, b).expect("valid cap");
        let mut maps: Vec<(&str, Box<dyn Sampler<f64>>)> = vec![
            ("parallel", Box::new(ParallelMap::new(cap))),
            ("radial", Box::new(RadialMap::new(cap))),
        ];
        // The cut-disk map where the cap has one (§20: not on a lune).
        if let Some(m) = CutDiskMap::new(cap) {
            maps.push(("cut_disk", Box::new(m)));
        }
        for (name, m) in maps {
            let lines = isocurves(m.as_ref(), 10, 200);
            let title = format!("{} map, {case} (α = {a}, β = {b})", name.replace('_', "-"));
            files.push((
                format!("warp_{name}_{case}.svg"),
                svg::polylines(&title, bounds(&lines), &lines, 300.0),
            ));
        }
    }
    // The radial map as β sweeps across β = α and β = 0.
    let a = 0.5;
    for (k, frac) in [1.4, 1.0, 0.7, 0.3, 0.0, -0.3, -0.6].iter().enumerate() {
        let b = a * frac;
        let cap = Cap::<f64>::from_angles(a, b).expect("valid cap");
        let lines = isocurves(&RadialMap::new(cap), 8, 120);
        let title = format!("β = {frac} α");
        files.push((
            format!("strip_radial_{k}.svg"),
            svg::polylines(&title, bounds(&lines), &lines, 180.0),
        ));
    }
    files
}
