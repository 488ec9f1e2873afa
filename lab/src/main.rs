//! `projcap-lab`: the project's main job.
//!
//! - `projcap-lab [report] [--out DIR] [--quick]`: the report (index.html,
//!   results.json, SVG charts, PNG renders) in `report/` by default;
//! - `projcap-lab query area|sample|invert ...`: a batch interface for
//!   scripts, one output line per input line;
//! - `projcap-lab bench --json [--quick]`: the speed measurements alone;
//! - `projcap-lab inverse-fit [--caps N]`: the study of a fitted inverse
//!   for the radial map's lunes (accuracy by degree, cost of its pieces).

mod bench;
mod dd;
mod inverse_fit;
mod query;
mod report;

use std::process::ExitCode;

fn usage() -> &'static str {
    "usage:
  projcap-lab [report] [--out DIR] [--quick]
  projcap-lab query area --precision f32|f64             (stdin: alpha beta)
  projcap-lab query sample --map parallel|radial|auto|cone --precision f32|f64   (stdin: alpha beta s t)
  projcap-lab query invert --map parallel|radial|auto|cone --precision f32|f64   (stdin: alpha beta x y z)
  projcap-lab bench --json [--quick]
  projcap-lab inverse-fit [--caps N]"
}

/// The value following `--name` in `args`, if any.
fn flag_value<'a>(args: &'a [String], name: &str) -> Option<&'a str> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .map(|s| s.as_str())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let command = args.first().map(|s| s.as_str()).unwrap_or("report");
    // The arguments after the command (none when it was defaulted).
    let rest = args.get(1..).unwrap_or(&[]);
    let result = match command {
        "query" => query::run(rest),
        "bench" => bench::run(rest),
        "report" => report::run(rest),
        "inverse-fit" => inverse_fit::run(rest),
        s if s.starts_with("--") => report::run(&args),
        "-h" | "--help" | "help" => {
            println!("{}", usage());
            Ok(())
        }
        other => Err(format!("unknown command {other:?}\n{}", usage())),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("projcap-lab: {e}");
            ExitCode::from(2)
        }
    }
}
