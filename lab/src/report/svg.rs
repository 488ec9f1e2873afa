//! Hand-written SVG charts: line charts (linear or log axes), grouped bars,
//! heat maps and free-form polylines. Small on purpose: one function a chart.

use std::fmt::Write;

/// A data series of a line chart.
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub colour: &'static str,
    /// Drawn dashed (e.g. the independent-sample twin of a series).
    pub dashed: bool,
}

/// Colours for series, in order.
pub const PALETTE: [&str; 11] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2",
    "#bcbd22", "#7f7f7f", "#393b79",
];

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

struct Axis {
    lo: f64,
    hi: f64,
    log: bool,
}

impl Axis {
    fn new(values: impl Iterator<Item = f64>, log: bool) -> Self {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
        if !lo.is_finite() {
            (lo, hi) = (1.0, 10.0);
        }
        if log {
            lo = 10f64.powf(lo.log10().floor());
            hi = 10f64.powf(hi.log10().ceil());
            if hi <= lo {
                hi = lo * 10.0;
            }
        } else {
            if hi <= lo {
                hi = lo + 1.0;
            }
            let pad = 0.05 * (hi - lo);
            lo -= pad;
            hi += pad;
        }
        Axis { lo, hi, log }
    }
    fn frac(&self, v: f64) -> f64 {
        if self.log {
            (v.max(1e-300).log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10())
        } else {
            (v - self.lo) / (self.hi - self.lo)
        }
    }
    fn ticks(&self) -> Vec<f64> {
        if self.log {
            let (a, b) = (
                self.lo.log10().round() as i32,
                self.hi.log10().round() as i32,
            );
            let step = ((b - a) / 8).max(1);
            (a..=b)
                .step_by(step as usize)
                .map(|e| 10f64.powi(e))
                .collect()
        } else {
            (0..=5)
                .map(|k| self.lo + (self.hi - self.lo) * k as f64 / 5.0)
                .collect()
        }
    }
}

fn fmt_tick(v: f64, log: bool) -> String {
    if log {
        format!("1e{}", v.log10().round() as i32)
    } else if v.abs() >= 1000.0 || (v != 0.0 && v.abs() < 0.01) {
        format!("{v:.1e}")
    } else {
        format!("{v:.2}")
    }
}

/// A line chart with markers; `log_x`, `log_y` choose logarithmic axes.
pub fn line_chart(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    log_x: bool,
    log_y: bool,
) -> String {
    // The legend's margin from the longest name (about 6.6 px a character
    // at 12 px), so that none is cut at the right edge.
    let longest = series
        .iter()
        .map(|s| s.name.chars().count())
        .max()
        .unwrap_or(0);
    let mr = (40.0 + 6.6 * longest as f64).max(170.0);
    let (w, h, ml, mt, mb) = (470.0 + mr, 400.0, 70.0, 30.0, 50.0);
    let xa = Axis::new(
        series.iter().flat_map(|s| s.points.iter().map(|p| p.0)),
        log_x,
    );
    let ya = Axis::new(
        series.iter().flat_map(|s| s.points.iter().map(|p| p.1)),
        log_y,
    );
    let px = |v: f64| ml + xa.frac(v) * (w - ml - mr);
    let py = |v: f64| h - mb - ya.frac(v) * (h - mt - mb);
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">"#
    );
    let _ = write!(
        s,
        r#"<rect width="100%" height="100%" fill="white"/><text x="{}" y="18" font-size="14">{}</text>"#,
        ml,
        esc(title)
    );
    for t in xa.ticks() {
        let x = px(t);
        let _ = write!(
            s,
            r##"<line x1="{x}" y1="{}" x2="{x}" y2="{}" stroke="#ddd"/><text x="{x}" y="{}" text-anchor="middle">{}</text>"##,
            mt,
            h - mb,
            h - mb + 16.0,
            fmt_tick(t, log_x)
        );
    }
    for t in ya.ticks() {
        let y = py(t);
        let _ = write!(
            s,
            r##"<line x1="{ml}" y1="{y}" x2="{}" y2="{y}" stroke="#ddd"/><text x="{}" y="{}" text-anchor="end">{}</text>"##,
            w - mr,
            ml - 4.0,
            y + 4.0,
            fmt_tick(t, log_y)
        );
    }
    let _ = write!(
        s,
        r#"<rect x="{ml}" y="{mt}" width="{}" height="{}" fill="none" stroke="black"/>"#,
        w - ml - mr,
        h - mt - mb
    );
    let _ = write!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        ml + (w - ml - mr) / 2.0,
        h - 10.0,
        esc(x_label)
    );
    let _ = write!(
        s,
        r#"<text transform="translate(16,{}) rotate(-90)" text-anchor="middle">{}</text>"#,
        mt + (h - mt - mb) / 2.0,
        esc(y_label)
    );
    for (k, se) in series.iter().enumerate() {
        let pts: Vec<String> = se
            .points
            .iter()
            .filter(|p| {
                p.0.is_finite() && p.1.is_finite() && (!log_y || p.1 > 0.0) && (!log_x || p.0 > 0.0)
            })
            .map(|&(x, y)| format!("{:.1},{:.1}", px(x), py(y)))
            .collect();
        let _ = write!(
            s,
            r#"<polyline points="{}" fill="none" stroke="{}" stroke-width="1.8"{}/>"#,
            pts.join(" "),
            se.colour,
            if se.dashed {
                r#" stroke-dasharray="6 4""#
            } else {
                ""
            }
        );
        for p in &pts {
            let (x, y) = p.split_once(',').unwrap_or(("0", "0"));
            let _ = write!(
                s,
                r#"<circle cx="{x}" cy="{y}" r="3" fill="{}"/>"#,
                se.colour
            );
        }
        let ly = mt + 16.0 * k as f64 + 10.0;
        let _ = write!(
            s,
            r#"<rect x="{}" y="{}" width="{}" height="4" fill="{}"/><text x="{}" y="{}">{}</text>"#,
            w - mr + 10.0,
            ly - 4.0,
            if se.dashed { 6 } else { 12 },
            se.colour,
            w - mr + 28.0,
            ly,
            esc(&se.name)
        );
    }
    s.push_str("</svg>");
    s
}

/// Grouped horizontal bars: `rows` of (label, value); a reference line at
/// `reference` (e.g. 1× cone) when given.
pub fn bar_chart(
    title: &str,
    x_label: &str,
    rows: &[(String, f64, &'static str)],
    reference: Option<f64>,
) -> String {
    // The labels' margin from the longest label (about 6.6 px a character
    // at 12 px), so that none is cut at the left edge.
    let longest = rows.iter().map(|r| r.0.chars().count()).max().unwrap_or(0);
    let ml = (16.0 + 6.6 * longest as f64).max(190.0);
    let (w, bar_h, mr, mt) = (450.0 + ml, 18.0, 60.0, 30.0);
    let h = mt + bar_h * rows.len() as f64 + 50.0;
    let max = rows
        .iter()
        .map(|r| r.1)
        .fold(reference.unwrap_or(0.0), f64::max)
        .max(1e-300)
        * 1.05;
    let px = |v: f64| ml + v / max * (w - ml - mr);
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12"><rect width="100%" height="100%" fill="white"/><text x="10" y="18" font-size="14">{}</text>"#,
        esc(title)
    );
    for (i, (label, v, colour)) in rows.iter().enumerate() {
        let y = mt + bar_h * i as f64;
        let _ = write!(
            s,
            r#"<text x="{}" y="{}" text-anchor="end">{}</text><rect x="{ml}" y="{}" width="{:.1}" height="{}" fill="{colour}"/><text x="{}" y="{}">{:.2}</text>"#,
            ml - 6.0,
            y + 13.0,
            esc(label),
            y + 2.0,
            px(*v) - ml,
            bar_h - 4.0,
            px(*v) + 4.0,
            y + 13.0,
            v
        );
    }
    if let Some(r) = reference {
        let x = px(r);
        let _ = write!(
            s,
            r#"<line x1="{x}" y1="{mt}" x2="{x}" y2="{}" stroke="black" stroke-dasharray="4,3"/>"#,
            h - 40.0
        );
    }
    let _ = write!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text></svg>"#,
        ml + (w - ml - mr) / 2.0,
        h - 12.0,
        esc(x_label)
    );
    s
}

/// A colour for t ∈ [0, 1] (dark blue → yellow, a viridis-like ramp).
pub fn ramp(t: f64) -> String {
    let t = t.clamp(0.0, 1.0);
    let stops = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let x = t * 4.0;
    let i = (x.floor() as usize).min(3);
    let f = x - i as f64;
    let (a, b) = (stops[i], stops[i + 1]);
    format!(
        "rgb({:.0},{:.0},{:.0})",
        a.0 + (b.0 - a.0) * f,
        a.1 + (b.1 - a.1) * f,
        a.2 + (b.2 - a.2) * f
    )
}

/// A heat map of `values[row][col]` (row 0 at the bottom) with the colour
/// scale log10 between `lo` and `hi`; NaN cells are grey (not applicable).
#[allow(clippy::too_many_arguments)]
pub fn heat_map(
    title: &str,
    x_label: &str,
    y_label: &str,
    x_ticks: &[(f64, String)],
    y_ticks: &[(f64, String)],
    values: &[Vec<f64>],
    log_scale: bool,
    lo: f64,
    hi: f64,
) -> String {
    let rows = values.len();
    let cols = values.first().map_or(0, |r| r.len());
    let (w, h, ml, mr, mt, mb) = (420.0, 360.0, 60.0, 80.0, 30.0, 45.0);
    let cw = (w - ml - mr) / cols.max(1) as f64;
    let ch = (h - mt - mb) / rows.max(1) as f64;
    let scale = |v: f64| {
        if log_scale {
            (v.max(1e-300).log10() - lo.log10()) / (hi.log10() - lo.log10())
        } else {
            (v - lo) / (hi - lo)
        }
    };
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="11"><rect width="100%" height="100%" fill="white"/><text x="10" y="18" font-size="13">{}</text>"#,
        esc(title)
    );
    for (r, row) in values.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            let fill = if v.is_nan() {
                "#ccc".to_string()
            } else {
                ramp(scale(v))
            };
            let _ = write!(
                s,
                r#"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="{fill}"/>"#,
                ml + c as f64 * cw,
                h - mb - (r + 1) as f64 * ch,
                cw + 0.3,
                ch + 0.3
            );
        }
    }
    for (f, label) in x_ticks {
        let x = ml + f * (w - ml - mr);
        let _ = write!(
            s,
            r#"<text x="{x:.1}" y="{}" text-anchor="middle">{}</text>"#,
            h - mb + 14.0,
            esc(label)
        );
    }
    for (f, label) in y_ticks {
        let y = h - mb - f * (h - mt - mb);
        let _ = write!(
            s,
            r#"<text x="{}" y="{:.1}" text-anchor="end">{}</text>"#,
            ml - 4.0,
            y + 4.0,
            esc(label)
        );
    }
    let _ = write!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        ml + (w - ml - mr) / 2.0,
        h - 8.0,
        esc(x_label)
    );
    let _ = write!(
        s,
        r#"<text transform="translate(14,{}) rotate(-90)" text-anchor="middle">{}</text>"#,
        mt + (h - mt - mb) / 2.0,
        esc(y_label)
    );
    // Colour bar.
    for k in 0..50 {
        let f = k as f64 / 49.0;
        let _ = write!(
            s,
            r#"<rect x="{}" y="{:.1}" width="14" height="{:.1}" fill="{}"/>"#,
            w - mr + 12.0,
            h - mb - (k + 1) as f64 * (h - mt - mb) / 50.0,
            (h - mt - mb) / 50.0 + 0.3,
            ramp(f)
        );
    }
    let fmt = |v: f64| {
        if log_scale {
            format!("1e{:.0}", v.log10())
        } else {
            format!("{v:.1}")
        }
    };
    let _ = write!(
        s,
        r#"<text x="{}" y="{}">{}</text><text x="{}" y="{}">{}</text></svg>"#,
        w - mr + 30.0,
        h - mb,
        fmt(lo),
        w - mr + 30.0,
        mt + 10.0,
        fmt(hi)
    );
    s
}

/// A square plot of polylines in [x0, x1] × [y0, y1] with a unit circle arc.
pub fn polylines(
    title: &str,
    bounds: (f64, f64, f64, f64),
    lines: &[(Vec<(f64, f64)>, &'static str)],
    size: f64,
) -> String {
    let (x0, x1, y0, y1) = bounds;
    let span = (x1 - x0).max(y1 - y0);
    let m = 20.0;
    // Equal scales on both axes, the content centred.
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let px = |x: f64| size / 2.0 + (x - cx) / span * (size - 2.0 * m);
    let py = |y: f64| size / 2.0 + 4.0 - (y - cy) / span * (size - 2.0 * m);
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{size}" height="{}" font-family="sans-serif" font-size="11"><rect width="100%" height="100%" fill="white"/><text x="6" y="14">{}</text>"#,
        size + 4.0,
        esc(title)
    );
    for (pts, colour) in lines {
        let p: Vec<String> = pts
            .iter()
            .map(|&(x, y)| format!("{:.2},{:.2}", px(x), py(y)))
            .collect();
        let _ = write!(
            s,
            r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="0.8"/>"#,
            p.join(" ")
        );
    }
    s.push_str("</svg>");
    s
}
