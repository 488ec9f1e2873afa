//! The render study: error by pixel class, convergence slopes with and
//! without stratification, and equal-time efficiency under a modelled
//! shadow-ray cost, on two scenes. Writes the PNGs and charts; returns the
//! `render` object of results.json and the report's section.
//!
//! Truth per pixel: the exact Σ F·Le·ρ/π on unoccluded pixels; on the
//! others a reference render (parallel map, m_ref² stratified samples per
//! light, its own seed).

use super::render::{self, Class, Scene, Stratification, Surface, View};
use super::svg;
use crate::bench::sampler_name;
use crate::query::MapKind;
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::Path;

/// The modelled production cost of one shadow ray (ns), added to the
/// scene's own.
pub const RAY_COSTS_NS: [f64; 4] = [0.0, 100.0, 300.0, 1000.0];
/// The ray cost the answer in words assumes (a BVH of a modest scene).
pub const ANSWER_RAY_COST_NS: f64 = 300.0;
/// Equal time means the time the cone takes at this many spp.
const BUDGET_SPP: usize = 64;
const KINDS: [MapKind; 4] = [
    MapKind::Cone,
    MapKind::Parallel,
    MapKind::Radial,
    MapKind::Auto,
];
/// Relative RMSE below this is f32 rounding, not sampling error: no slope.
const ROUNDING_LEVEL: f64 = 1e-5;

fn colour(kind: MapKind) -> &'static str {
    match kind {
        MapKind::Parallel => svg::PALETTE[0],
        MapKind::Radial => svg::PALETTE[1],
        MapKind::Cone => svg::PALETTE[2],
        MapKind::Auto => svg::PALETTE[3],
    }
}

/// One render's error in one class.
struct ClassError {
    scene: &'static str,
    kind: MapKind,
    class: Class,
    strat: Stratification,
    spp: usize,
    rmse: f64,
    relative: f64,
    /// Shadow rays per shading point of the class.
    rays: f64,
    /// Shading points of the class.
    points: usize,
}

/// A sampler's measured cost per shading point of a class.
struct ClassCost {
    scene: &'static str,
    kind: MapKind,
    class: Class,
    spp: usize,
    cost: render::Cost,
}

struct Study {
    errors: Vec<ClassError>,
    costs: Vec<ClassCost>,
}

impl Study {
    fn error(
        &self,
        scene: &str,
        kind: MapKind,
        class: Class,
        strat: Stratification,
        spp: usize,
    ) -> Option<&ClassError> {
        self.errors.iter().find(|e| {
            e.scene == scene
                && e.kind == kind
                && e.class == class
                && e.strat == strat
                && e.spp == spp
        })
    }

    /// Modelled single-core seconds to shade the class at `spp`: measured
    /// sampler and scene cost plus `ray_ns` per shadow ray traced.
    fn seconds(&self, scene: &str, kind: MapKind, class: Class, spp: usize, ray_ns: f64) -> f64 {
        let parts: &[Class] = match class {
            Class::All => &[Class::Unoccluded, Class::Penumbra],
            Class::Unoccluded => &[Class::Unoccluded],
            Class::Penumbra => &[Class::Penumbra],
        };
        parts
            .iter()
            .map(|&c| {
                let cost = self
                    .costs
                    .iter()
                    .find(|k| k.scene == scene && k.kind == kind && k.class == c && k.spp == spp)
                    .map(|k| k.cost.shading_ns);
                let e = self.error(scene, kind, c, Stratification::Stratified, spp);
                match (cost, e) {
                    (Some(ns), Some(e)) => e.points as f64 * (ns + e.rays * ray_ns) * 1e-9,
                    _ => 0.0,
                }
            })
            .sum()
    }

    /// (seconds, rmse) of a sampler's stratified runs at a ray cost.
    fn curve(
        &self,
        scene: &str,
        kind: MapKind,
        class: Class,
        ray_ns: f64,
        spps: &[usize],
    ) -> Vec<(f64, f64)> {
        spps.iter()
            .filter_map(|&spp| {
                self.error(scene, kind, class, Stratification::Stratified, spp)
                    .map(|e| (self.seconds(scene, kind, class, spp, ray_ns), e.rmse))
            })
            .collect()
    }

    /// RMSE of `kind` at the time the cone takes for BUDGET_SPP.
    fn at_equal_time(
        &self,
        scene: &str,
        kind: MapKind,
        class: Class,
        ray_ns: f64,
        spps: &[usize],
    ) -> (f64, f64) {
        let budget = self.seconds(scene, MapKind::Cone, class, BUDGET_SPP, ray_ns);
        (
            budget,
            interpolate_loglog(&self.curve(scene, kind, class, ray_ns, spps), budget),
        )
    }

    /// The smallest ray cost (ns) from which `kind` beats the cone at equal
    /// time for every larger cost tried up to 10 µs: Some(0) if it always
    /// does, None if it never does by 10 µs.
    fn break_even(&self, scene: &str, kind: MapKind, class: Class, spps: &[usize]) -> Option<f64> {
        let beats = |c: f64| {
            let (_, mine) = self.at_equal_time(scene, kind, class, c, spps);
            let (_, cone) = self.at_equal_time(scene, MapKind::Cone, class, c, spps);
            mine < cone
        };
        let grid = [
            0.0, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1e3, 2e3, 5e3, 1e4,
        ];
        let flags: Vec<bool> = grid.iter().map(|&c| beats(c)).collect();
        let first = (0..grid.len()).find(|&k| flags[k..].iter().all(|&b| b))?;
        if first == 0 {
            return Some(0.0);
        }
        let (mut lo, mut hi) = (grid[first - 1], grid[first]);
        for _ in 0..30 {
            let mid = 0.5 * (lo + hi);
            if beats(mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        Some(hi)
    }
}

/// Least-squares slope of ln rmse against ln spp; None when every point is
/// at rounding level.
fn slope(points: &[(f64, f64, f64)]) -> Option<f64> {
    // (spp, rmse, relative)
    if points.iter().all(|p| p.2 < ROUNDING_LEVEL) || points.len() < 2 {
        return None;
    }
    let xy: Vec<(f64, f64)> = points
        .iter()
        .map(|p| (p.0.ln(), p.1.max(1e-300).ln()))
        .collect();
    let n = xy.len() as f64;
    let (mx, my) = (
        xy.iter().map(|p| p.0).sum::<f64>() / n,
        xy.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxy: f64 = xy.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = xy.iter().map(|p| (p.0 - mx).powi(2)).sum();
    Some(sxy / sxx)
}

/// Log–log interpolation of y at x over points sorted by x (extrapolated
/// with the end slopes).
pub fn interpolate_loglog(points: &[(f64, f64)], x: f64) -> f64 {
    let mut p: Vec<(f64, f64)> = points
        .iter()
        .filter(|q| q.0 > 0.0 && q.1.is_finite())
        .map(|q| (q.0.ln(), q.1.max(1e-300).ln()))
        .collect();
    p.sort_by(|a, b| a.0.total_cmp(&b.0));
    match p.len() {
        0 => return f64::NAN,
        1 => return p[0].1.exp(),
        _ => {}
    }
    let x = x.ln();
    let k = p
        .windows(2)
        .position(|w| x <= w[1].0)
        .unwrap_or(p.len() - 2);
    let (a, b) = (p[k], p[k + 1]);
    (a.1 + (x - a.0) / (b.0 - a.0) * (b.1 - a.1)).exp()
}

fn write(dir: &Path, name: &str, bytes: impl AsRef<[u8]>) -> Result<(), String> {
    std::fs::write(dir.join(name), bytes).map_err(|e| format!("writing {name}: {e}"))
}

fn e3(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.abs() < 1e-2 || x.abs() >= 1e4 {
        format!("{x:.2e}")
    } else {
        format!("{x:.3}")
    }
}

/// The output of the study.
pub struct Output {
    pub json: Value,
    pub html: String,
    /// Sentences of the answer that rest on the renders (the report adds
    /// the firmware one), each with its figures.
    pub answer: Vec<String>,
}

/// The size of a study.
pub struct Config {
    width: usize,
    height: usize,
    /// m of the m × m samples per light of each run (must include 8, the
    /// equal-time budget's √64).
    ms: Vec<usize>,
    /// m of the penumbra reference.
    m_ref: usize,
    /// Samples a timing pass aims at, and rounds (minimum kept).
    timing_samples: usize,
    rounds: usize,
}

impl Config {
    pub fn new(quick: bool) -> Self {
        if quick {
            Config {
                width: 96,
                height: 60,
                ms: vec![1, 2, 4, 8],
                m_ref: 24,
                timing_samples: 20_000,
                rounds: 1,
            }
        } else {
            Config {
                width: 200,
                height: 125,
                ms: vec![1, 2, 4, 8, 16],
                m_ref: 64,
                timing_samples: 100_000,
                rounds: 2,
            }
        }
    }

    /// How many ticks `run` makes.
    pub fn ticks(&self) -> u64 {
        2 * (1 + KINDS.len() * (2 * self.ms.len() + 1)) as u64
    }
}

pub fn run(out: &Path, config: &Config, mut tick: impl FnMut()) -> Result<Output, String> {
    let (w, h, m_ref) = (config.width, config.height, config.m_ref);
    let ms: &[usize] = &config.ms;
    let (timing_samples, rounds) = (config.timing_samples, config.rounds);
    let spps: Vec<usize> = ms.iter().map(|m| m * m).collect();
    let exposure = 1.6;
    let scenes = [Scene::lune(), Scene::open()];
    let mut study = Study {
        errors: Vec::new(),
        costs: Vec::new(),
    };
    let mut files: Vec<(String, String)> = Vec::new(); // (scene, file)
    let mut scenes_json = Vec::new();
    let mut unoccluded_worst = Vec::new();
    let mut outcomes = Vec::new();
    for scene in &scenes {
        let view: View = scene.view(w, h);
        let all: Vec<usize> = (0..view.points.len()).collect();
        let penumbra = view.class(Class::Penumbra);
        let unoccluded = view.class(Class::Unoccluded);

        // Truth: exact where unoccluded, a reference render elsewhere.
        let reference = render::render(
            scene,
            &view,
            &penumbra,
            MapKind::Parallel,
            m_ref,
            Stratification::Stratified,
            1,
        );
        tick();
        let mut truth: Vec<f64> = view.points.iter().map(|p| p.exact).collect();
        for (&i, s) in penumbra.iter().zip(&reference) {
            truth[i] = s.value as f64;
        }
        let name = format!("render_{}_reference.png", scene.name);
        let truth32: Vec<f32> = truth.iter().map(|&t| t as f32).collect();
        write(out, &name, render::to_png(&view, &truth32, exposure))?;
        files.push((scene.name.into(), name));
        let name = format!("render_{}_classes.png", scene.name);
        write(out, &name, render::class_png(&view))?;
        files.push((scene.name.into(), name));
        scenes_json.push(json!({"scene": scene.name, "description": scene.description,
            "width": w, "height": h, "shading_points": view.points.len(),
            "unoccluded_points": unoccluded.len(), "penumbra_points": penumbra.len(),
            "reference": {"sampler": "parallel", "stratification": "stratified", "spp": m_ref * m_ref}}));

        for &kind in &KINDS {
            for strat in Stratification::EACH {
                for &m in ms {
                    let spp = m * m;
                    // The same seed for every sampler and stratification.
                    let shades =
                        render::render(scene, &view, &all, kind, m, strat, 1000 + m as u64);
                    tick();
                    let values: Vec<f32> = shades.iter().map(|s| s.value).collect();
                    for class in Class::EACH {
                        let idx: Vec<usize> = all
                            .iter()
                            .copied()
                            .filter(|&i| class.holds(view.points[i].unoccluded))
                            .collect();
                        let v: Vec<f32> = idx.iter().map(|&i| values[i]).collect();
                        let t: Vec<f64> = idx.iter().map(|&i| truth[i]).collect();
                        let (rmse, mean) = render::rmse(&v, &t);
                        let rays = idx.iter().map(|&i| shades[i].rays as f64).sum::<f64>()
                            / idx.len().max(1) as f64;
                        study.errors.push(ClassError {
                            scene: scene.name,
                            kind,
                            class,
                            strat,
                            spp,
                            rmse,
                            relative: if mean > 0.0 { rmse / mean } else { 0.0 },
                            rays,
                            points: idx.len(),
                        });
                    }
                    if strat == Stratification::Stratified {
                        unoccluded_worst.push(
                            json!({"scene": scene.name, "sampler": sampler_name(kind), "spp": spp,
                            "max_relative_error": render::unoccluded_error(&view, &values)}),
                        );
                        if spp <= 64 {
                            let name = format!(
                                "render_{}_{}_{spp}spp.png",
                                scene.name,
                                sampler_name(kind)
                            );
                            write(out, &name, render::to_png(&view, &values, exposure))?;
                            files.push((scene.name.into(), name));
                        }
                        if m == 1 {
                            let name =
                                format!("error_{}_{}_1spp.png", scene.name, sampler_name(kind));
                            write(out, &name, render::error_png(&view, &values, &truth, 4.0))?;
                            files.push((scene.name.into(), name));
                        }
                    }
                }
            }
            // The sampler's cost per shading point, by class.
            for class in [Class::Unoccluded, Class::Penumbra] {
                let idx = view.class(class);
                for &m in ms {
                    let points = (timing_samples / (2 * m * m)).clamp(50, 2000);
                    let cost = render::time_shading(scene, &view, &idx, kind, m, points, rounds);
                    study.costs.push(ClassCost {
                        scene: scene.name,
                        kind,
                        class,
                        spp: m * m,
                        cost,
                    });
                }
            }
            tick();
            for surface in [Surface::Ground, Surface::Occluder] {
                let o = render::ray_outcomes(scene, &view, surface, kind, 4);
                outcomes.push(json!({"scene": scene.name, "sampler": sampler_name(kind),
                    "surface": format!("{surface:?}").to_lowercase(), "spp": 16, "rays": o.rays,
                    "visible": o.visible, "blocked_by_ground": o.blocked_by_ground,
                    "blocked_by_occluder": o.blocked_by_occluder, "self_intersections": o.self_intersections}));
            }
        }
    }

    // Records.
    let classes: Vec<Value> = study
        .errors
        .iter()
        .map(|e| json!({"scene": e.scene, "sampler": sampler_name(e.kind), "class": e.class.name(),
            "stratification": e.strat.name(), "spp": e.spp, "rmse": e.rmse, "relative_rmse": e.relative,
            "shadow_rays_per_point": e.rays, "points": e.points}))
        .collect();
    let mut slopes = Vec::new();
    for scene in &scenes {
        for &kind in &KINDS {
            for class in Class::EACH {
                for strat in Stratification::EACH {
                    let pts: Vec<(f64, f64, f64)> = spps
                        .iter()
                        .filter_map(|&spp| study.error(scene.name, kind, class, strat, spp))
                        .map(|e| (e.spp as f64, e.rmse, e.relative))
                        .collect();
                    slopes.push(json!({"scene": scene.name, "sampler": sampler_name(kind), "class": class.name(),
                        "stratification": strat.name(), "slope": slope(&pts)}));
                }
            }
        }
    }
    let slope_of =
        |scene: &str, kind: MapKind, class: Class, strat: Stratification| -> Option<f64> {
            slopes
                .iter()
                .find(|s| {
                    s["scene"] == scene
                        && s["sampler"] == sampler_name(kind)
                        && s["class"] == class.name()
                        && s["stratification"] == strat.name()
                })
                .and_then(|s| s["slope"].as_f64())
        };
    let costs: Vec<Value> = study
        .costs
        .iter()
        .map(|c| json!({"scene": c.scene, "sampler": sampler_name(c.kind), "class": c.class.name(), "spp": c.spp,
            "sampler_ns_per_point": c.cost.sampler_ns, "shading_ns_per_point": c.cost.shading_ns,
            "scene_ray_ns": if c.cost.rays > 0.0 { (c.cost.shading_ns - c.cost.sampler_ns) / c.cost.rays } else { 0.0 },
            "shadow_rays_per_point": c.cost.rays}))
        .collect();
    let mut model = Vec::new();
    for scene in &scenes {
        for &kind in &KINDS {
            for class in Class::EACH {
                for &c in &RAY_COSTS_NS {
                    for &spp in &spps {
                        if let Some(e) =
                            study.error(scene.name, kind, class, Stratification::Stratified, spp)
                        {
                            model.push(json!({"scene": scene.name, "sampler": sampler_name(kind), "class": class.name(),
                                "ray_cost_ns": c, "spp": spp, "seconds": study.seconds(scene.name, kind, class, spp, c),
                                "rmse": e.rmse}));
                        }
                    }
                }
            }
        }
    }
    let mut equal_time = Vec::new();
    let mut break_even = Vec::new();
    for scene in &scenes {
        for class in Class::EACH {
            for &c in &RAY_COSTS_NS {
                for &kind in &KINDS {
                    let (budget, rmse) = study.at_equal_time(scene.name, kind, class, c, &spps);
                    equal_time.push(json!({"scene": scene.name, "sampler": sampler_name(kind), "class": class.name(),
                        "ray_cost_ns": c, "budget_seconds": budget, "rmse": rmse}));
                }
            }
            for kind in [MapKind::Parallel, MapKind::Radial, MapKind::Auto] {
                break_even.push(json!({"scene": scene.name, "sampler": sampler_name(kind), "class": class.name(),
                    "ray_cost_ns": study.break_even(scene.name, kind, class, &spps)}));
            }
        }
    }
    let eq = |scene: &str, kind: MapKind, class: Class, c: f64| {
        study.at_equal_time(scene, kind, class, c, &spps).1
    };

    // Charts: convergence per scene and class, stratified solid and
    // independent dashed; RMSE against modelled time per ray cost.
    let mut charts: Vec<(String, String)> = Vec::new();
    for scene in &scenes {
        for class in Class::EACH {
            let mut series = Vec::new();
            for &kind in &KINDS {
                for strat in Stratification::EACH {
                    let points: Vec<(f64, f64)> = spps
                        .iter()
                        .filter_map(|&spp| study.error(scene.name, kind, class, strat, spp))
                        .map(|e| (e.spp as f64, e.relative.max(1e-9)))
                        .collect();
                    let s = slope_of(scene.name, kind, class, strat)
                        .map_or("exact".into(), |s| format!("{s:.2}"));
                    series.push(svg::Series {
                        name: format!("{} {} ({s})", sampler_name(kind), strat.name()),
                        points,
                        colour: colour(kind),
                        dashed: strat == Stratification::Independent,
                    });
                }
            }
            let name = format!("render_{}_{}_convergence.svg", scene.name, class.name());
            let title = format!(
                "{} scene, {} pixels: relative RMSE against spp (slope)",
                scene.name,
                class.name()
            );
            write(
                out,
                &name,
                svg::line_chart(
                    &title,
                    "samples per light per pixel",
                    "relative RMSE (floor 1e-9)",
                    &series,
                    true,
                    true,
                ),
            )?;
            charts.push((scene.name.into(), name));
        }
        for &c in &RAY_COSTS_NS {
            let mut series = Vec::new();
            for class in [Class::All, Class::Penumbra] {
                for &kind in &KINDS {
                    series.push(svg::Series {
                        name: format!("{} {}", sampler_name(kind), class.name()),
                        points: study.curve(scene.name, kind, class, c, &spps),
                        colour: colour(kind),
                        dashed: class == Class::Penumbra,
                    });
                }
            }
            let name = format!("render_{}_time_{}ns.svg", scene.name, c as u64);
            let title = format!(
                "{} scene, shadow ray +{} ns: RMSE against time",
                scene.name, c as u64
            );
            write(
                out,
                &name,
                svg::line_chart(
                    &title,
                    "modelled single-core seconds (1 to 256 spp)",
                    "RMSE",
                    &series,
                    true,
                    true,
                ),
            )?;
            charts.push((scene.name.into(), name));
        }
    }

    // The answer in words, from the figures above.
    let c = ANSWER_RAY_COST_NS;
    let mean_truth = |scene: &str, class: Class| {
        study
            .error(scene, MapKind::Cone, class, Stratification::Stratified, 1)
            .map_or(f64::NAN, |e| e.rmse / e.relative)
    };
    let one_spp = |kind: MapKind, scene: &str| {
        study
            .error(scene, kind, Class::All, Stratification::Stratified, 1)
            .map_or(f64::NAN, |e| e.relative)
    };
    let eq_all =
        |kind: MapKind, scene: &str| eq(scene, kind, Class::All, c) / mean_truth(scene, Class::All);
    // The pick: lowest geometric mean over the scenes; and each scene's own.
    let pick = |f: &dyn Fn(MapKind, &str) -> f64, scene: Option<&str>| -> MapKind {
        let score = |k: MapKind| match scene {
            Some(sc) => f(k, sc),
            None => scenes
                .iter()
                .map(|sc| f(k, sc.name).max(1e-300).ln())
                .sum::<f64>(),
        };
        *KINDS
            .iter()
            .min_by(|&&a, &&b| score(a).total_cmp(&score(b)))
            .expect("four samplers")
    };
    let what = |k: MapKind| {
        if k == MapKind::Cone {
            "cone sampler"
        } else if k == MapKind::Parallel {
            "parallel map"
        } else if k == MapKind::Auto {
            "auto map (AutoMap: the radial map, the cut-disk map on ellipse + lunes, the parallel map on lunes)"
        } else {
            "radial map"
        }
    };
    let versus = |f: &dyn Fn(MapKind, &str) -> f64, best: MapKind, scene: &str| -> String {
        let others: Vec<String> = KINDS
            .iter()
            .filter(|&&k| k != best)
            .map(|&k| format!("{} {}", sampler_name(k), e3(f(k, scene))))
            .collect();
        format!(
            "{} against {} in the {scene} scene",
            e3(f(best, scene)),
            others.join(", ")
        )
    };
    // Share of a scene's squared error (all pixels) in its penumbra pixels.
    let penumbra_share = |kind: MapKind, scene: &str, spp: usize| {
        let e = |class| study.error(scene, kind, class, Stratification::Stratified, spp);
        match (e(Class::Penumbra), e(Class::All)) {
            (Some(p), Some(a)) if a.rmse > 0.0 => {
                p.points as f64 * p.rmse.powi(2) / (a.points as f64 * a.rmse.powi(2))
            }
            _ => f64::NAN,
        }
    };
    let exceptions = |f: &dyn Fn(MapKind, &str) -> f64, best: MapKind, spp: usize| -> String {
        let mut out = String::new();
        for scene in &scenes {
            let w = pick(f, Some(scene.name));
            let gain = 1.0 - f(w, scene.name) / f(best, scene.name);
            if w != best && gain > 0.02 {
                let _ = write!(
                    out,
                    " In the {} scene the {} is lower by {:.0} % ({:.0} % of the {}'s squared error there is in penumbra pixels, {} % of the pixels).",
                    scene.name,
                    what(w),
                    100.0 * gain,
                    100.0 * penumbra_share(best, scene.name, spp),
                    sampler_name(best),
                    study
                        .error(scene.name, best, Class::Penumbra, Stratification::Stratified, 1)
                        .zip(study.error(scene.name, best, Class::All, Stratification::Stratified, 1))
                        .map_or("?".into(), |(p, a)| format!("{:.0}", 100.0 * p.points as f64 / a.points as f64)),
                );
            }
        }
        out
    };
    let mut answer = Vec::new();
    let cost1 = |kind: MapKind, scene: &str, ray: f64| {
        study.seconds(scene, kind, Class::All, 1, ray)
            / study.seconds(scene, MapKind::Cone, Class::All, 1, ray)
    };
    // At one sample the maps' errors may tie (within 2 % in every scene):
    // then the one cheaper at +c ns a ray.
    let best_one = {
        let best = pick(&one_spp, None);
        let twin = match best {
            MapKind::Parallel => Some(MapKind::Radial),
            MapKind::Radial => Some(MapKind::Parallel),
            MapKind::Cone | MapKind::Auto => None,
        };
        match twin {
            Some(t)
                if scenes.iter().all(|sc| {
                    (one_spp(t, sc.name) / one_spp(best, sc.name) - 1.0).abs() < 0.02
                }) =>
            {
                let cost = |k| {
                    scenes
                        .iter()
                        .map(|sc| cost1(k, sc.name, c).ln())
                        .sum::<f64>()
                };
                if cost(t) < cost(best) {
                    t
                } else {
                    best
                }
            }
            _ => best,
        }
    };
    answer.push(format!(
        "<b>One sample per pixel: the {}.</b> Relative RMSE over all pixels at 1 spp per light: {}; {}. Unoccluded pixels are exact with either map.{} Its shading (with ties between the maps, within 2 %, settled by this cost) costs {:.2}× the cone's in the open scene with the scene's own rays, {:.2}× with rays at +{c} ns.",
        what(best_one),
        versus(&one_spp, best_one, scenes[1].name),
        versus(&one_spp, best_one, scenes[0].name),
        exceptions(&one_spp, best_one, 1),
        cost1(best_one, scenes[1].name, 0.0),
        cost1(best_one, scenes[1].name, c),
    ));
    let best_eq = pick(&eq_all, None);
    let fmt_slope = |v: Option<f64>| v.map_or("exact".into(), |v| format!("{v:.2}"));
    let be = |kind: MapKind, scene: &str, class: Class| -> String {
        let b = break_even.iter().find(|b| {
            b["scene"] == scene && b["sampler"] == sampler_name(kind) && b["class"] == class.name()
        });
        match b.and_then(|b| b["ray_cost_ns"].as_f64()) {
            Some(0.0) => "at any ray cost".to_string(),
            Some(x) => format!("from {x:.0} ns a ray"),
            None => "at no ray cost up to 10 µs".to_string(),
        }
    };
    let other_map = if best_eq == MapKind::Radial {
        MapKind::Parallel
    } else {
        MapKind::Radial
    };
    answer.push(format!(
        "<b>n×n per pixel: the {}.</b> Relative RMSE over all pixels at equal time (the cone's time for {BUDGET_SPP} spp, shadow rays at +{c} ns): {}; {}.{} \
         Stratification pays: in the lune scene's penumbrae the error falls with slope {} (parallel) and {} (radial) stratified, {} and {} with independent samples. \
         Against the cone at equal time over all pixels, the {} wins {} in the open scene and {} in the lune scene (the {}: {} and {}).",
        what(best_eq),
        versus(&eq_all, best_eq, scenes[1].name),
        versus(&eq_all, best_eq, scenes[0].name),
        exceptions(&eq_all, best_eq, BUDGET_SPP),
        fmt_slope(slope_of("lune", MapKind::Parallel, Class::Penumbra, Stratification::Stratified)),
        fmt_slope(slope_of("lune", MapKind::Radial, Class::Penumbra, Stratification::Stratified)),
        fmt_slope(slope_of("lune", MapKind::Parallel, Class::Penumbra, Stratification::Independent)),
        fmt_slope(slope_of("lune", MapKind::Radial, Class::Penumbra, Stratification::Independent)),
        sampler_name(best_eq),
        be(best_eq, "open", Class::All),
        be(best_eq, "lune", Class::All),
        sampler_name(other_map),
        be(other_map, "open", Class::All),
        be(other_map, "lune", Class::All),
    ));

    // The section.
    let mut html = String::new();
    let _ = write!(
        html,
        "<h2>4. Rendering: which sampler, at equal time?</h2><p class=note>Two scenes of diffuse surfaces, direct lighting only, {w}×{h} pixels, one primary ray per pixel centre (the same for every run); \
         each light of each pixel draws its (s, t) from its own random stream, the same for every sampler and for both stratifications (stratified: one jittered point per cell of an m×m grid; independent: the same numbers unstratified). \
         Pixel classes come from geometry: <i>unoccluded</i> when no surface can block any light (truth: the exact Σ F·Le·ρ/π), <i>penumbra</i> otherwise (truth: parallel map at {} spp). \
         Relative RMSE = RMSE / mean truth of the class. Time: each sampler's own cost and the scene's shadow rays, measured per shading point on one core, plus a modelled production shadow-ray cost of 0, 100, 300 or 1000 ns per ray traced (the cone traces none for samples below the horizon).</p>",
        m_ref * m_ref
    );
    for (k, scene) in scenes.iter().enumerate() {
        let sj = &scenes_json[k];
        let _ = write!(
            html,
            "<h3>4.{} The {} scene</h3><p>{}: {} shading points, {} unoccluded, {} penumbra.</p><p>",
            k + 1,
            scene.name,
            scene.description,
            sj["shading_points"],
            sj["unoccluded_points"],
            sj["penumbra_points"]
        );
        for f in ["reference", "classes"] {
            let _ = write!(
                html,
                r#"<img src="render_{}_{f}.png" width="300" title="{f}"> "#,
                scene.name
            );
        }
        html.push_str("</p><p class=note>Left: the truth. Right: the pixel classes (green unoccluded, orange penumbra).</p><table><tr><th>sampler</th>");
        for spp in spps.iter().filter(|&&s| s <= 64) {
            let _ = write!(html, "<th>{spp} spp</th>");
        }
        html.push_str("<th>|error| at 1 spp ×4</th></tr>");
        for &kind in &KINDS {
            let _ = write!(html, "<tr><td>{}</td>", sampler_name(kind));
            for spp in spps.iter().filter(|&&s| s <= 64) {
                let _ = write!(
                    html,
                    r#"<td><img src="render_{}_{}_{spp}spp.png" width="200"></td>"#,
                    scene.name,
                    sampler_name(kind)
                );
            }
            let _ = write!(
                html,
                r#"<td><img src="error_{}_{}_1spp.png" width="200"></td></tr>"#,
                scene.name,
                sampler_name(kind)
            );
        }
        html.push_str("</table><table><tr><th>relative RMSE (stratified / independent)</th>");
        for spp in &spps {
            let _ = write!(html, "<th>{spp} spp</th>");
        }
        html.push_str("<th>slope</th></tr>");
        for class in Class::EACH {
            for &kind in &KINDS {
                let _ = write!(html, "<tr><td>{} {}</td>", sampler_name(kind), class.name());
                for &spp in &spps {
                    let a = study
                        .error(scene.name, kind, class, Stratification::Stratified, spp)
                        .map_or(f64::NAN, |e| e.relative);
                    let b = study
                        .error(scene.name, kind, class, Stratification::Independent, spp)
                        .map_or(f64::NAN, |e| e.relative);
                    let _ = write!(html, "<td>{} / {}</td>", e3(a), e3(b));
                }
                let f = |st| {
                    slope_of(scene.name, kind, class, st)
                        .map_or("exact".into(), |v: f64| format!("{v:.2}"))
                };
                let _ = write!(
                    html,
                    "<td>{} / {}</td></tr>",
                    f(Stratification::Stratified),
                    f(Stratification::Independent)
                );
            }
        }
        html.push_str("</table><p>");
        for (_, f) in charts
            .iter()
            .filter(|(s, f)| s == scene.name && f.contains("convergence"))
        {
            let _ = write!(html, r#"<img src="{f}" width="430">"#);
        }
        html.push_str("</p><table><tr><th>RMSE at equal time (the cone's time for 64 spp)</th>");
        for &c in &RAY_COSTS_NS {
            let _ = write!(html, "<th>ray +{c} ns</th>");
        }
        html.push_str("</tr>");
        for class in Class::EACH {
            for &kind in &KINDS {
                let _ = write!(html, "<tr><td>{} {}</td>", sampler_name(kind), class.name());
                for &c in &RAY_COSTS_NS {
                    let _ = write!(html, "<td>{}</td>", e3(eq(scene.name, kind, class, c)));
                }
                html.push_str("</tr>");
            }
        }
        html.push_str("</table><table><tr><th>break-even ray cost against the cone</th><th>unoccluded</th><th>penumbra</th><th>all</th></tr>");
        for kind in [MapKind::Parallel, MapKind::Radial, MapKind::Auto] {
            let _ = write!(html, "<tr><td>{}</td>", sampler_name(kind));
            for class in Class::EACH {
                let b = break_even.iter().find(|b| {
                    b["scene"] == scene.name
                        && b["sampler"] == sampler_name(kind)
                        && b["class"] == class.name()
                });
                let txt = match b.and_then(|b| b["ray_cost_ns"].as_f64()) {
                    Some(0.0) => "always better".to_string(),
                    Some(x) => format!("{x:.0} ns"),
                    None => "not by 10 µs".to_string(),
                };
                let _ = write!(html, "<td>{txt}</td>");
            }
            html.push_str("</tr>");
        }
        html.push_str("</table><table><tr><th>cost per shading point (1 core)</th>");
        for spp in &spps {
            let _ = write!(html, "<th>{spp} spp</th>");
        }
        html.push_str("</tr>");
        for &kind in &KINDS {
            for class in [Class::Unoccluded, Class::Penumbra] {
                let _ = write!(
                    html,
                    "<tr><td>{} {}: sampler ns / with rays ns / rays</td>",
                    sampler_name(kind),
                    class.name()
                );
                for &spp in &spps {
                    match study.costs.iter().find(|k| {
                        k.scene == scene.name && k.kind == kind && k.class == class && k.spp == spp
                    }) {
                        Some(k) => {
                            let _ = write!(
                                html,
                                "<td>{:.0} / {:.0} / {:.1}</td>",
                                k.cost.sampler_ns, k.cost.shading_ns, k.cost.rays
                            );
                        }
                        None => html.push_str("<td></td>"),
                    }
                }
                html.push_str("</tr>");
            }
        }
        html.push_str("</table><p>");
        for (_, f) in charts
            .iter()
            .filter(|(s, f)| s == scene.name && f.contains("_time_"))
        {
            let _ = write!(html, r#"<img src="{f}" width="430">"#);
        }
        html.push_str("</p>");
    }
    let sum = |surface: &str, key: &str| -> u64 {
        outcomes
            .iter()
            .filter(|o| o["surface"] == surface)
            .map(|o| o[key].as_u64().unwrap_or(0))
            .sum()
    };
    let _ = write!(
        html,
        "<h3>4.3 Dark samples: shadow or self-intersection?</h3><p>A shadow ray never tests its own surface: a ground point's rays go up, and a ray leaving the convex occluder cannot meet it again. \
         Testing it anyway (as the first version of this scene did, with its 2e-4 offset) finds {} self-intersections in {} rays from the occluder and {} in {} from the ground (16 spp, both scenes, every sampler). \
         The dark samples on the occluder's lit side are real shadows: the ground blocks {} of those {} rays, the part of the sun below the horizon and of the sphere light below the ground.</p><table><tr><th>scene</th><th>sampler</th><th>surface</th><th>rays</th><th>visible</th><th>blocked by the ground</th><th>by the occluder</th><th>self-intersections if tested</th></tr>",
        sum("occluder", "self_intersections"),
        sum("occluder", "rays"),
        sum("ground", "self_intersections"),
        sum("ground", "rays"),
        sum("occluder", "blocked_by_ground"),
        sum("occluder", "rays"),
    );
    for o in &outcomes {
        let _ = write!(
            html,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            o["scene"].as_str().unwrap_or(""),
            o["sampler"].as_str().unwrap_or(""),
            o["surface"].as_str().unwrap_or(""),
            o["rays"],
            o["visible"],
            o["blocked_by_ground"],
            o["blocked_by_occluder"],
            o["self_intersections"]
        );
    }
    html.push_str("</table>");

    let json = json!({
        "scenes": scenes_json,
        "classes": classes,
        "slopes": slopes,
        "costs": costs,
        "equal_time_model": model,
        "equal_time": equal_time,
        "break_even": break_even,
        "unoccluded_max_relative_error": unoccluded_worst,
        "shadow_ray_outcomes": outcomes,
        "ray_costs_ns": RAY_COSTS_NS,
        "budget_spp": BUDGET_SPP,
        "answer_ray_cost_ns": ANSWER_RAY_COST_NS,
    });
    Ok(Output { json, html, answer })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slope_of_a_power_law() {
        let pts: Vec<(f64, f64, f64)> = [1.0f64, 4.0, 16.0, 64.0]
            .iter()
            .map(|&n| (n, 0.3 * n.powf(-0.75), 0.1))
            .collect();
        assert!((slope(&pts).unwrap() + 0.75).abs() < 1e-12);
        let flat: Vec<(f64, f64, f64)> = pts.iter().map(|p| (p.0, 1e-8, 1e-7)).collect();
        assert_eq!(slope(&flat), None);
    }

    #[test]
    fn loglog_interpolation_is_exact_on_power_laws() {
        let pts: Vec<(f64, f64)> = [1.0f64, 2.0, 8.0]
            .iter()
            .map(|&x| (x, 5.0 * x.powf(-0.5)))
            .collect();
        for x in [0.5, 1.0, 3.0, 8.0, 20.0] {
            let want = 5.0 * f64::powf(x, -0.5);
            assert!(
                (interpolate_loglog(&pts, x) / want - 1.0).abs() < 1e-12,
                "{x}"
            );
        }
    }

    /// A tiny study writes every record the README documents, with its
    /// fields; stratified and independent runs at 1 spp draw the same
    /// numbers (identical streams), so their errors are equal.
    #[test]
    fn records_match_the_readme() {
        let dir = std::env::temp_dir().join(format!("projcap-study-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let config = Config {
            width: 24,
            height: 15,
            ms: vec![1, 8],
            m_ref: 8,
            timing_samples: 2000,
            rounds: 1,
        };
        let mut ticks = 0;
        let out = run(&dir, &config, || ticks += 1).unwrap();
        assert_eq!(ticks, config.ticks());
        std::fs::remove_dir_all(&dir).unwrap();
        let readme = include_str!("../../../README.md");
        let mut checked = 0;
        for line in readme.lines().filter(|l| l.starts_with("| `render.")) {
            let cells: Vec<&str> = line.split(" | ").collect();
            let key = cells[0]
                .trim_start_matches("| `render.")
                .trim_end_matches('`');
            let records = out.json[key]
                .as_array()
                .unwrap_or_else(|| panic!("render.{key} missing"));
            assert!(!records.is_empty(), "{key}");
            let fields: Vec<&str> = cells[1]
                .split('`')
                .skip(1)
                .step_by(2)
                .filter(|f| f.chars().all(|c| c.is_ascii_lowercase() || c == '_'))
                .collect();
            for r in records {
                for f in &fields {
                    let documented_value = [
                        "unoccluded",
                        "penumbra",
                        "all",
                        "stratified",
                        "independent",
                        "null",
                    ]
                    .contains(f);
                    assert!(
                        documented_value || r.get(*f).is_some(),
                        "render.{key} lacks {f}: {r}"
                    );
                }
            }
            checked += 1;
        }
        assert_eq!(checked, 6);
        let classes = out.json["classes"].as_array().unwrap();
        // scenes × samplers × stratifications × ms × classes
        assert_eq!(classes.len(), 2 * KINDS.len() * 2 * 2 * 3);
        for r in classes
            .iter()
            .filter(|r| r["spp"] == 1 && r["stratification"] == "stratified")
        {
            let twin = classes.iter().find(|q| {
                q["spp"] == 1
                    && q["stratification"] == "independent"
                    && q["scene"] == r["scene"]
                    && q["sampler"] == r["sampler"]
                    && q["class"] == r["class"]
            });
            assert_eq!(twin.map(|q| &q["rmse"]), Some(&r["rmse"]), "{r}");
        }
        assert_eq!(out.answer.len(), 2);
    }
}
