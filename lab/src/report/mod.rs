//! `report`: the main job. Writes `index.html` (open it in a browser),
//! `results.json` (every figure shown), SVG charts and PNG renders into the
//! output directory (default `report/`).

mod accuracy;
mod render;
mod stability;
mod study;
pub mod svg;
mod tradeoff;
mod warp;

use crate::bench::{self, mode_name, sampler_name, PlanRecord, Record};
use crate::query::MapKind;
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

fn bar(len: u64, what: &str) -> ProgressBar {
    let pb = ProgressBar::new(len);
    pb.set_style(
        ProgressStyle::with_template("{msg:<28} [{bar:40}] {pos}/{len} {elapsed}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    pb.set_message(what.to_string());
    pb
}

fn write(dir: &Path, name: &str, bytes: impl AsRef<[u8]>) -> Result<(), String> {
    std::fs::write(dir.join(name), bytes).map_err(|e| format!("writing {name}: {e}"))
}

pub fn run(args: &[String]) -> Result<(), String> {
    let quick = args.iter().any(|a| a == "--quick");
    let out: PathBuf = crate::flag_value(args, "--out").unwrap_or("report").into();
    std::fs::create_dir_all(&out).map_err(|e| format!("creating {}: {e}", out.display()))?;
    let started = Instant::now();
    let mut results = serde_json::Map::new();
    let mut html = String::new();

    // 1. Speed.
    let pb = bar(bench::measure_steps(quick), "speed (bench)");
    let records = bench::measure(quick, || pb.inc(1));
    pb.finish();
    let speed_files = speed_charts(&records);
    for (name, svg) in &speed_files {
        write(&out, name, svg)?;
    }
    results.insert(
        "speed".into(),
        records
            .iter()
            .map(Record::to_json)
            .collect::<Vec<_>>()
            .into(),
    );

    // 1b. Each map's plans: share of the bench's caps, cost, state size.
    let pb = bar(12, "speed by plan");
    let plans = bench::measure_plans(quick, || pb.inc(1));
    pb.finish();
    results.insert(
        "speed_plans".into(),
        plans
            .iter()
            .map(PlanRecord::to_json)
            .collect::<Vec<_>>()
            .into(),
    );

    // 2. Accuracy against the truth tables, and iteration statistics.
    let pb = ProgressBar::new_spinner();
    pb.set_message("accuracy against mpmath truth");
    pb.enable_steady_tick(std::time::Duration::from_millis(120));
    let acc = accuracy::run(quick);
    pb.finish_with_message("accuracy against mpmath truth: done");
    results.insert("accuracy".into(), acc.clone());

    // 2b. The root finder's speed–accuracy trade-off.
    let pb = bar(tradeoff::ticks(), "root-finder trade-off");
    let (trade_files, trade) = tradeoff::run(quick, || pb.inc(1));
    pb.finish();
    for (name, svg) in &trade_files {
        write(&out, name, svg)?;
    }
    results.insert("root_finder_tradeoff".into(), trade.clone());

    // 3. Stability maps.
    let n = if quick { 24 } else { 48 };
    let pb = bar(n as u64, "stability maps");
    let (stab_files, stab) = stability::run(n, || pb.inc(1));
    pb.finish();
    for (name, svg) in &stab_files {
        write(&out, name, svg)?;
    }
    results.insert("stability".into(), stab.clone());

    // 4. Warping plots.
    let warp_files = warp::run();
    for (name, svg) in &warp_files {
        write(&out, name, svg)?;
    }

    // 5. Rendering.
    let config = study::Config::new(quick);
    let pb = bar(config.ticks(), "rendering");
    let study = study::run(&out, &config, || pb.inc(1))?;
    pb.finish();
    results.insert("render".into(), study.json.clone());

    // The answer in words, each sentence with its figures.
    let mut answer = study.answer.clone();
    answer.push(firmware_answer(&records, &stab, &trade));
    results.insert("answer".into(), answer.clone().into());

    results.insert(
        "run".into(),
        json!({"quick": quick, "seconds": started.elapsed().as_secs_f64(),
               "threads": std::thread::available_parallelism().map_or(1, |n| n.get()),
               "target": crate::bench::build_target()}),
    );
    let results = Value::Object(results);
    write(
        &out,
        "results.json",
        serde_json::to_string_pretty(&results).map_err(|e| e.to_string())?,
    )?;

    html_page(
        &mut html,
        &records,
        &plans,
        &acc,
        &stab,
        &stab_files,
        &warp_files,
        &study.html,
        &answer,
        &speed_files,
        &trade,
        quick,
    );
    write(&out, "index.html", &html)?;
    println!(
        "report written to {}/index.html in {:.1} s",
        out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

fn speed_charts(records: &[Record]) -> Vec<(String, String)> {
    let mut files = Vec::new();
    for caps in ["mixed", "partial"] {
        let rows: Vec<(String, f64, &'static str)> = records
            .iter()
            .filter(|r| r.caps.name() == caps)
            .map(|r| {
                let colour = match r.sampler {
                    MapKind::Cone => svg::PALETTE[2],
                    MapKind::Parallel => svg::PALETTE[0],
                    MapKind::Radial => svg::PALETTE[1],
                    MapKind::Auto => svg::PALETTE[3],
                };
                (
                    format!("{} {}", mode_name(r.sampler, r.set_up), r.precision),
                    r.ratio_to_cone,
                    colour,
                )
            })
            .collect();
        let title =
            format!("cost per sample relative to cone sampling, {caps} caps (16 samples per cap)");
        files.push((
            format!("speed_{caps}.svg"),
            svg::bar_chart(&title, "× cone (dashed: 1×)", &rows, Some(1.0)),
        ));
    }
    files
}

/// The firmware sentence of the answer: the f32 map cheaper at one sample
/// per cap in this run, with its accuracy and the FastF32 trade.
fn firmware_answer(records: &[Record], stab: &Value, trade: &Value) -> String {
    // The map's cheaper set-up for one sample.
    let ratio = |kind: MapKind, caps: &str| {
        records
            .iter()
            .filter(|r| r.sampler == kind && r.precision == "f32" && r.caps.name() == caps)
            .map(|r| r.ratio_one_sample)
            .fold(f64::NAN, f64::min)
    };
    let score = |kind: MapKind| (ratio(kind, "mixed") * ratio(kind, "partial")).sqrt();
    let (best, other) = if score(MapKind::Radial) < score(MapKind::Parallel) {
        (MapKind::Radial, MapKind::Parallel)
    } else {
        (MapKind::Parallel, MapKind::Radial)
    };
    let name = sampler_name(best);
    let ns = |scalar: &str| {
        trade
            .as_array()
            .and_then(|rows| {
                rows.iter().find(|r| {
                    r["map"] == name && r["scalar"] == scalar && r["setting"] == "exact (default)"
                })
            })
            .map_or((f64::NAN, f64::NAN), |r| {
                (
                    r["ns_per_sample"].as_f64().unwrap_or(f64::NAN),
                    r["worst_error"].as_f64().unwrap_or(f64::NAN),
                )
            })
    };
    let ((ns_libm, err_libm), (ns_fast, err_fast)) = (ns("f32"), ns("f32-micromath"));
    format!(
        "<b>Firmware (f32, no std): the {name} map in f32.</b> In this run its f32 set-up and one sample cost {:.2}× a cone sample on mixed caps and {:.2}× on partial caps (the {} map: {:.2}× and {:.2}×); \
         its worst f32 CDF error over the stability grid is {} and its worst error on the trade-off caps {} with the default backend, {} with FastF32 ({:.1} against {:.1} ns a sample on this host, which has f64 hardware). \
         The instruction counts on a Cortex-M4F, where f64 is software, are in the repository's <code>docs/firmware.md</code> (measured by <code>embedded/icount.sh</code>, not by this run).",
        ratio(best, "mixed"),
        ratio(best, "partial"),
        sampler_name(other),
        ratio(other, "mixed"),
        ratio(other, "partial"),
        e(&stab[format!("f32_cdf_error_{name}")]["worst"]),
        e(&json!(err_libm)),
        e(&json!(err_fast)),
        ns_libm,
        ns_fast,
    )
}

fn e(v: &Value) -> String {
    match v.as_f64() {
        Some(0.0) => "0".into(),
        Some(x) if x.abs() < 1e-3 || x.abs() >= 1e4 => format!("{x:.2e}"),
        Some(x) => format!("{x:.3}"),
        None => v.to_string(),
    }
}

#[allow(clippy::too_many_arguments)]
fn html_page(
    h: &mut String,
    records: &[Record],
    plans: &[PlanRecord],
    acc: &Value,
    stab: &Value,
    stab_files: &[(String, String)],
    warp_files: &[(String, String)],
    render_html: &str,
    answer: &[String],
    speed_files: &[(String, String)],
    trade: &Value,
    quick: bool,
) {
    let _ = write!(
        h,
        r#"<!doctype html><html><head><meta charset="utf-8"><title>projcap lab report</title>
<style>body{{font-family:sans-serif;max-width:1300px;margin:auto;padding:1em;color:#222}}
table{{border-collapse:collapse;margin:.5em 0}}td,th{{border:1px solid #bbb;padding:3px 8px;text-align:right}}
th{{background:#eee}}td:first-child,th:first-child{{text-align:left}}img{{margin:4px;vertical-align:top}}
.note{{color:#555;font-size:90%}}</style></head><body>
<h1>projcap lab report{}</h1>
<p>Which sampler should I use, and what does it cost? Projected-solid-angle sampling of spherical caps
(Ureña &amp; Georgiev 2018): the <b>parallel</b> and <b>radial</b> maps against <b>cone</b> (uniform solid angle) sampling,
in f32 and f64. All figures are in <code>results.json</code>.</p>"#,
        if quick { " (quick run)" } else { "" }
    );
    h.push_str("<h2>The answer</h2><ul>");
    for sentence in answer {
        let _ = write!(h, "<li>{sentence}</li>");
    }
    h.push_str("</ul><p class=note>Each figure is from this run: the renders of section 4 (shadow rays modelled at 300 ns), the speed and accuracy of sections 1 and 2.</p>");

    // Speed.
    let target = crate::bench::build_target();
    let _ = write!(h, "<h2>1. Speed against accuracy</h2><p class=note>ns per sample with the per-cap set-up amortised over 16 samples per cap; set-up alone; ratio to cone sampling in the same run; and a cap with one sample (set-up and one sample, as a path tracer draws them), timed as such, and the radial map with each of its set-ups (<code>RadialMap::new</code>, <code>RadialMap::for_single_sample</code> for one or a few samples of a cap, and <code>RadialMap::for_many_samples</code>, whose fitted lune inverse pays from about two dozen samples of a cap: at 16 it costs more than <code>new</code>), and <code>new</code>'s samples drawn by <code>Sampler::sample_batch</code>, a cap's 16 at once (bit for bit <code>sample</code>'s; a fully visible cap's batch runs as vector arithmetic, an ellipse + lune's runs its searches side by side; the cut-disk map's ellipse + lune has no search, its roots in vector passes); and <code>AutoMap</code>, the exact map chosen per cap for speed (§19 of docs/math.md: the radial map on fully visible caps, the cut-disk map of §20 on ellipse + lunes, the parallel map on lunes), by <code>sample</code> and by <code>sample_batch</code>, set up by <code>AutoMap::new</code> from a <code>Cap</code> or by <code>AutoMap::from_angles_or_hidden</code> from the angles (the same map, built where it is returned); and each map from the angles (<code>from_angles_or_hidden</code>) by <code>sample</code> and by <code>sample_batch</code> (the parallel map's batch takes a fully visible cap's roots in vector passes and runs an ellipse + lune's and a lune's searches side by side). Mixed caps: α ∈ [0.01, 0.5], β ∈ [−α, π/2]; partial: β ∈ (−α, α). Built for {target}.</p><table><tr><th>sampler</th><th>precision</th><th>caps</th><th>ns/sample</th><th>ns set-up</th><th>× cone</th><th>ns, one sample per cap</th><th>× cone</th></tr>");
    for r in records {
        let _ = write!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.1}</td><td>{:.1}</td><td>{:.2}</td><td>{:.1}</td><td>{:.2}</td></tr>",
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
    h.push_str("</table>");
    for (name, _) in speed_files {
        let _ = write!(h, r#"<img src="{name}">"#);
    }
    h.push_str("<h3>Each map's plans</h3><p class=note>The plan each map's constructor chooses (<code>ParallelPlan</code>, <code>RadialPlan</code>), the share of the distribution's caps that get it, and its cost on those caps, timed as above beside the cone on the same caps. State: the map's size in bytes (the cap and the largest plan).</p><table><tr><th>sampler</th><th>precision</th><th>caps</th><th>plan</th><th>share</th><th>state, bytes</th><th>ns/sample</th><th>× cone</th><th>ns, one sample per cap</th><th>× cone</th></tr>");
    for p in plans {
        let r = &p.timing;
        let _ = write!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.1} %</td><td>{}</td><td>{:.1}</td><td>{:.2}</td><td>{:.1}</td><td>{:.2}</td></tr>",
            mode_name(r.sampler, r.set_up),
            r.precision,
            r.caps.name(),
            p.plan,
            100.0 * p.share,
            p.state_bytes,
            r.ns_per_sample,
            r.ratio_to_cone,
            r.ns_one_sample,
            r.ratio_one_sample
        );
    }
    h.push_str("</table>");
    let _ = write!(h, "<h3>Accuracy (the other axis)</h3><p class=note>Against the mpmath truth of <code>tests/data</code>: exact F of {} caps (f32-representable inputs covering thin lunes down to one f32 step above −α, sun-sized caps at the horizon, β within ulps of α and 0, α up to π/2) and exact images of {} (s, t) points under both maps. “naive”: the closed forms of §3 evaluated as written, like a direct transcription of the paper.</p>", projcap_testkit::area_table().len(), projcap_testkit::sample_table().len());
    h.push_str("<table><tr><th>F relative error</th><th>f32 ours worst</th><th>f32 naive worst</th><th>f64 ours worst</th><th>f64 naive worst</th></tr>");
    if let Some(regions) = acc["area"]["f32"]["ours"].as_object() {
        for region in regions.keys() {
            let g = |p: &str, w: &str| e(&acc["area"][p][w][region]["worst"]);
            let _ = write!(
                h,
                "<tr><td>{region}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                g("f32", "ours"),
                g("f32", "naive"),
                g("f64", "ours"),
                g("f64", "naive")
            );
        }
    }
    let _ = write!(h, "</table><p>Naive f32: {:.0} % of caps above 1e-4 relative error, {:.0} % above 1e-2; projcap f32: worst {}.</p>",
        100.0 * acc["area"]["f32"]["naive_fraction_above_1e-4"].as_f64().unwrap_or(0.0),
        100.0 * acc["area"]["f32"]["naive_fraction_above_1e-2"].as_f64().unwrap_or(0.0),
        e(&acc["area"]["f32"]["ours"]["all caps"]["worst"]));
    h.push_str("<table><tr><th>samples vs exact maps</th><th>worst |Δs|</th><th>worst |Δt|</th><th>pdf vs cos θ/F</th><th>outside cap</th><th>iterations mean / max</th></tr>");
    for p in ["f32", "f64"] {
        for m in ["parallel", "radial"] {
            let s = &acc["samples"][p][m];
            let _ = write!(h, "<tr><td>{m} {p}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.2} / {}</td></tr>", e(&s["s_error"]["worst"]), e(&s["t_error"]["worst"]), e(&s["pdf_relative_error"]["worst"]), s["outside_cap"], s["iterations_mean"].as_f64().unwrap_or(0.0), s["iterations_max"]);
        }
    }
    h.push_str("</table><table><tr><th>root finder, caps uniform over the domain</th><th>mean iterations</th><th>max</th><th>bound</th><th>fallback rate</th></tr>");
    for p in ["f32", "f64"] {
        for m in ["parallel", "radial"] {
            let s = &acc["iterations_uniform_domain"][p][m];
            let _ = write!(
                h,
                "<tr><td>{m} {p}</td><td>{:.2}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                s["mean"].as_f64().unwrap_or(0.0),
                s["max"],
                s["bound"],
                e(&s["fallback_rate"])
            );
        }
    }
    h.push_str("</table>");
    h.push_str("<h3>Root finder: speed against accuracy</h3><p class=note>Opt-in <code>RootOptions</code>: an iteration budget (0 = the first guess alone) or a looser tolerance, against the exact default; the radial map's one-sample and many-sample set-ups (<code>RadialMap::for_single_sample</code>, exact; <code>RadialMap::for_many_samples</code>, the fitted lune inverse of §13); both maps by <code>sample_batch</code> (exact, <code>sample</code>'s bits); and <code>AutoMap</code> (§19, exact, by <code>sample</code> and by <code>sample_batch</code>, from a cap and from the angles); and the opt-in <code>FastF32</code> scalar (f32-only polynomial sin, cos and atan2, micromath beyond their range). Mixed caps, timed at 16 samples a cap (ns a sample, set-up amortised) and at one (ns a cap, set-up and sample), each with its ratio to the cone of the same run in the same scalar; error judged by the exact (f64) inverse map at the returned direction.</p><img src=\"tradeoff.svg\"><img src=\"tradeoff_one.svg\"><table><tr><th>map</th><th>scalar</th><th>setting</th><th>ns/sample</th><th>× cone</th><th>ns, one sample a cap</th><th>× cone</th><th>mean error</th><th>worst error</th><th>worst F error</th><th>samples outside cap</th></tr>");
    if let Some(rows) = trade.as_array() {
        for r in rows {
            let _ = write!(
                h,
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.1}</td><td>{:.2}</td><td>{:.1}</td><td>{:.2}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                r["map"].as_str().unwrap_or(""),
                r["scalar"].as_str().unwrap_or(""),
                r["setting"].as_str().unwrap_or(""),
                r["ns_per_sample"].as_f64().unwrap_or(0.0),
                r["ratio_to_cone"].as_f64().unwrap_or(0.0),
                r["ns_one_sample"].as_f64().unwrap_or(0.0),
                r["ratio_one_sample"].as_f64().unwrap_or(0.0),
                e(&r["mean_error"]),
                e(&r["worst_error"]),
                e(&r["worst_area_error"]),
                r["outside_cap"]
            );
        }
    }
    h.push_str("</table>");

    // Stability.
    h.push_str("<h2>2. Stability maps</h2><p class=note>Over (α, β) with a logarithmic axis for the lune thickness (α+β)/α: below 1 a lune, from 1 to 2 an ellipse + lune, 2 and above a full cap. Truth for f32: the crate in f64 (itself checked to ≤ 1e-12 against mpmath by the tests); for f64: the crate in double-double (checked against mpmath to 1e-18); CDF error = largest |Δs|, |Δt| of the exact inverse map (the wider type) at the sample's direction, over 8 probe points per cell. Grey: hidden or outside the domain.</p><table><tr><th>map</th><th>worst</th><th>mean</th><th>cells above 1e-12</th><th>above 1e-5</th><th>above 1e-2</th></tr>");
    for k in [
        "f32_area_error_ours",
        "f32_area_error_naive",
        "f32_cdf_error_parallel",
        "f32_cdf_error_radial",
        "f32_cdf_error_auto",
        "f64_area_error_ours",
        "f64_area_error_naive",
        "f64_cdf_error_parallel",
        "f64_cdf_error_radial",
        "f64_cdf_error_auto",
    ] {
        let s = &stab[k];
        let pct = |key: &str| 100.0 * s[key].as_f64().unwrap_or(0.0);
        let _ = write!(h, "<tr><td>{k}</td><td>{}</td><td>{}</td><td>{:.1} %</td><td>{:.1} %</td><td>{:.1} %</td></tr>", e(&s["worst"]), e(&s["mean"]), pct("fraction_above_1e-12"), pct("fraction_above_1e-5"), pct("fraction_above_1e-2"));
    }
    h.push_str("</table>");
    for (name, _) in stab_files {
        let _ = write!(h, r#"<img src="{name}">"#);
    }

    // Warping.
    h.push_str("<h2>3. Warping</h2><p class=note>Blue: s-isocurves (s = k/10, t varying); red: t-isocurves. Parallel map: horizontal t-isocurves; radial map: rays from the ellipse centre; cut-disk map (§20, caps whose centre is above the horizon): vertical t-isocurves, parallel to the chord through the tangency points, which splits an ellipse + lune into two cut disks.</p>");
    for (name, _) in warp_files.iter().filter(|f| f.0.starts_with("warp_")) {
        let _ = write!(h, r#"<img src="{name}">"#);
    }
    h.push_str("<p>The radial map as β goes from 1.4 α (full) through α and 0 to −0.6 α (lune): it changes continuously.</p>");
    for (name, _) in warp_files.iter().filter(|f| f.0.starts_with("strip_")) {
        let _ = write!(h, r#"<img src="{name}">"#);
    }

    // Rendering.
    h.push_str(render_html);
    h.push_str("</body></html>");
}
