//! Compiles the host-computed truth into the firmware, and puts memory.x
//! where the linker finds it:
//!
//! - a subset of the mpmath table `tests/data/area_truth.csv` (exact F of
//!   f32 inputs, read by the testkit);
//! - the host's own f32 samples of those caps (the crate built for the
//!   host, where f64 is hardware) and the f64 samples, so that the
//!   self-test measures how far the firmware's f32 samples are from the
//!   host's and from f64 (README, "One output on every target").
use projcap::{Cap, ConeSampler, ParallelMap, RadialMap, Sampler, Visibility};
use std::fmt::Write;
use std::path::PathBuf;

/// The (s, t) of the self-test: cell centres of a 4 × 4 grid.
fn points() -> impl Iterator<Item = [f64; 2]> {
    (0..16).map(|k| [((k / 4) as f64 + 0.5) / 4.0, ((k % 4) as f64 + 0.5) / 4.0])
}

/// The samples in `T` of the caps that are visible in f32 (the firmware
/// walks those); NaN where `T` finds no sample.
fn samples<T: projcap::Scalar>(alpha: f32, beta: f32) -> Vec<[f64; 3]> {
    match Cap::<f32>::from_angles(alpha, beta) {
        Ok(c) if c.visibility() != Visibility::Hidden => {}
        _ => return Vec::new(),
    }
    let Ok(cap) = Cap::<T>::from_angles(T::from_f64(alpha as f64), T::from_f64(beta as f64)) else {
        return vec![[f64::NAN; 3]; 48];
    };
    let maps: [&dyn Sampler<T>; 3] = [
        &ParallelMap::new(cap),
        &RadialMap::new(cap),
        &ConeSampler::new(cap),
    ];
    let mut out = Vec::new();
    for m in maps {
        for p in points() {
            let u = [T::from_f64(p[0]), T::from_f64(p[1])];
            out.push(m.sample(u).map_or([f64::NAN; 3], |s| {
                [
                    s.direction.x.to_f64(),
                    s.direction.y.to_f64(),
                    s.direction.z.to_f64(),
                ]
            }));
        }
    }
    out
}

fn main() {
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    std::fs::copy("memory.x", out.join("memory.x")).unwrap();
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rerun-if-changed=../tests/data/area_truth.csv");
    println!("cargo:rerun-if-changed=../src");
    let mut s = String::from("/// (alpha, beta, F) from the mpmath truth table, every 7th row.\npub const CAPS: &[(f32, f32, f32)] = &[\n");
    let mut host = String::from("/// The host's f32 samples of the visible CAPS (parallel, radial, cone; 16 points each), as bits.\npub const HOST_F32: &[[u32; 3]] = &[\n");
    let mut wide = String::from(
        "/// The same samples in f64 on the host.\npub const HOST_F64: &[[f64; 3]] = &[\n",
    );
    for (i, row) in projcap_testkit::area_table().iter().enumerate() {
        if i % 7 != 0 {
            continue;
        }
        let (a, b) = (row.alpha as f32, row.beta as f32);
        writeln!(s, "    ({a:?}f32, {b:?}f32, {:?}f32),", row.area as f32).unwrap();
        for d in samples::<f32>(a, b) {
            let bits = d.map(|x| (x as f32).to_bits());
            writeln!(
                host,
                "    [{:#x}, {:#x}, {:#x}],",
                bits[0], bits[1], bits[2]
            )
            .unwrap();
        }
        let lit = |x: f64| {
            if x.is_nan() {
                "f64::NAN".to_string()
            } else {
                format!("{x:?}")
            }
        };
        for d in samples::<f64>(a, b) {
            writeln!(wide, "    [{}, {}, {}],", lit(d[0]), lit(d[1]), lit(d[2])).unwrap();
        }
    }
    for t in [&mut s, &mut host, &mut wide] {
        t.push_str("];\n");
    }
    std::fs::write(out.join("caps.rs"), s + &host + &wide).unwrap();
}
