//! `query`: exact batch access to the library for scripts outside Rust.
//!
//! One job per input line, one output line per input line, in order. Numbers
//! are parsed directly in the chosen precision and printed with Rust's
//! shortest round-trip formatting (`{:?}`), so what is printed is exactly
//! what the library returned. A malformed or out-of-domain line prints a line
//! starting with `error:` and processing continues; the exit status is 0
//! unless I/O fails.

use projcap::{AutoMap, Cap, ConeSampler, ParallelMap, RadialMap, Sampler, Scalar, Vec3};
use std::fmt::Debug;
use std::io::{BufRead, BufWriter, Write};
use std::str::FromStr;

#[derive(Clone, Copy)]
enum Job {
    Area,
    Sample(MapKind),
    Invert(MapKind),
}

/// Which sampler a query uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapKind {
    /// The parallel map (§4).
    Parallel,
    /// The radial map (§5).
    Radial,
    /// The map chosen per cap (§19): radial, parallel on lunes.
    Auto,
    /// Uniform cone sampling (§7).
    Cone,
}

impl MapKind {
    /// Parses `parallel`, `radial`, `auto` or `cone`.
    pub fn parse(s: &str) -> Result<Self, String> {
        match s {
            "parallel" => Ok(Self::Parallel),
            "radial" => Ok(Self::Radial),
            "auto" => Ok(Self::Auto),
            "cone" => Ok(Self::Cone),
            _ => Err(format!(
                "unknown map {s:?} (parallel, radial, auto or cone)"
            )),
        }
    }
}

pub fn run(args: &[String]) -> Result<(), String> {
    let kind = args
        .first()
        .map(|s| s.as_str())
        .ok_or("query needs area, sample or invert")?;
    let precision = crate::flag_value(args, "--precision").unwrap_or("f64");
    let map = || -> Result<MapKind, String> {
        MapKind::parse(
            crate::flag_value(args, "--map")
                .ok_or("--map parallel|radial|auto|cone is required")?,
        )
    };
    let job = match kind {
        "area" => Job::Area,
        "sample" => Job::Sample(map()?),
        "invert" => Job::Invert(map()?),
        other => return Err(format!("unknown query {other:?} (area, sample or invert)")),
    };
    let stdin = std::io::stdin();
    let stdout = std::io::stdout();
    let mut out = BufWriter::new(stdout.lock());
    match precision {
        "f32" => process::<f32>(job, stdin.lock(), &mut out),
        "f64" => process::<f64>(job, stdin.lock(), &mut out),
        other => return Err(format!("unknown precision {other:?} (f32 or f64)")),
    }
    .map_err(|e| format!("I/O error: {e}"))?;
    out.flush().map_err(|e| format!("I/O error: {e}"))
}

fn process<T: Scalar + FromStr + Debug>(
    job: Job,
    input: impl BufRead,
    out: &mut impl Write,
) -> std::io::Result<()> {
    for line in input.lines() {
        let line = line?;
        match answer::<T>(job, &line) {
            Ok(s) => writeln!(out, "{s}")?,
            Err(e) => writeln!(out, "error: {e}")?,
        }
    }
    Ok(())
}

fn numbers<T: FromStr>(line: &str, n: usize) -> Result<Vec<T>, String> {
    let v: Vec<&str> = line.split_whitespace().collect();
    if v.len() != n {
        return Err(format!("expected {n} numbers, got {}", v.len()));
    }
    v.iter()
        .map(|s| s.parse::<T>().map_err(|_| format!("not a number: {s:?}")))
        .collect()
}

/// The answer to one input line (without the trailing newline).
fn answer<T: Scalar + FromStr + Debug>(job: Job, line: &str) -> Result<String, String> {
    let cap_of = |a: T, b: T| Cap::<T>::from_angles(a, b).map_err(|e| format!("{e:?}"));
    match job {
        Job::Area => {
            let v = numbers::<T>(line, 2)?;
            Ok(format!("{:?}", cap_of(v[0], v[1])?.projected_solid_angle()))
        }
        Job::Sample(map) => {
            let v = numbers::<T>(line, 4)?;
            let sampler = sampler_for(map, cap_of(v[0], v[1])?);
            Ok(match sampler.sample([v[2], v[3]]) {
                None => "none".to_string(),
                Some(s) => {
                    let d = s.direction;
                    format!(
                        "{:?} {:?} {:?} {:?} {}",
                        d.x,
                        d.y,
                        d.z,
                        sampler.pdf(d),
                        s.iterations
                    )
                }
            })
        }
        Job::Invert(map) => {
            let v = numbers::<T>(line, 5)?;
            let sampler = sampler_for(map, cap_of(v[0], v[1])?);
            match sampler.invert(Vec3::new(v[2], v[3], v[4])) {
                None => Ok("none".to_string()),
                Some([s, t]) => Ok(format!("{s:?} {t:?}")),
            }
        }
    }
}

/// The sampler of `kind` for a cap.
pub fn sampler_for<T: Scalar>(kind: MapKind, cap: Cap<T>) -> Box<dyn Sampler<T>> {
    match kind {
        MapKind::Parallel => Box::new(ParallelMap::new(cap)),
        MapKind::Radial => Box::new(RadialMap::new(cap)),
        MapKind::Auto => Box::new(AutoMap::new(cap)),
        MapKind::Cone => Box::new(ConeSampler::new(cap)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_line_out_per_line_in_with_errors_inline() {
        let input = "0.3 0.5\nnot numbers\n0.3 -0.5\n2.0 0.1\n0.3\n";
        let mut out = Vec::new();
        process::<f64>(Job::Area, input.as_bytes(), &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 5);
        // Exactly what the library returns, in shortest round-trip form.
        let f = Cap::<f64>::from_angles(0.3, 0.5)
            .unwrap()
            .projected_solid_angle();
        assert_eq!(lines[0].parse::<f64>().unwrap(), f);
        assert!(lines[1].starts_with("error:"));
        assert_eq!(lines[2], "0.0");
        assert!(lines[3].starts_with("error:"));
        assert!(lines[4].starts_with("error:"));
    }

    #[test]
    fn sample_and_invert_round_trip_through_text() {
        let mut out = Vec::new();
        process::<f32>(
            Job::Sample(MapKind::Radial),
            "0.3 0.1 0.25 0.75\n0.3 -0.4 0.5 0.5\n".as_bytes(),
            &mut out,
        )
        .unwrap();
        let text = String::from_utf8(out).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[1], "none");
        let f: Vec<f32> = lines[0].split(' ').map(|s| s.parse().unwrap()).collect();
        let cap = Cap::<f32>::from_angles(0.3, 0.1).unwrap();
        let s = RadialMap::new(cap).sample([0.25, 0.75]).unwrap();
        assert_eq!(
            [f[0], f[1], f[2]],
            [s.direction.x, s.direction.y, s.direction.z]
        );
        let mut out = Vec::new();
        let line = format!("0.3 0.1 {:?} {:?} {:?}\n", f[0], f[1], f[2]);
        process::<f32>(Job::Invert(MapKind::Radial), line.as_bytes(), &mut out).unwrap();
        let st: Vec<f32> = String::from_utf8(out)
            .unwrap()
            .trim()
            .split(' ')
            .map(|s| s.parse().unwrap())
            .collect();
        assert!((st[0] - 0.25).abs() < 1e-4 && (st[1] - 0.75).abs() < 1e-4);
    }
}
