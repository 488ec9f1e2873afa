//! Compiles the host-computed truth into the firmware: a subset of the
//! mpmath table `tests/data/area_truth.csv` (exact F of f32 inputs, read by
//! the testkit), and
//! puts memory.x where the linker finds it.
use std::fmt::Write;
use std::path::PathBuf;

fn main() {
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    std::fs::copy("memory.x", out.join("memory.x")).unwrap();
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rerun-if-changed=../tests/data/area_truth.csv");
    let mut s = String::from("/// (alpha, beta, F) from the mpmath truth table, every 7th row.\npub const CAPS: &[(f32, f32, f32)] = &[\n");
    for (i, row) in projcap_testkit::area_table().iter().enumerate() {
        if i % 7 != 0 {
            continue;
        }
        // Keep inputs inside the f32 domain (all are f32 values already).
        writeln!(
            s,
            "    ({:?}f32, {:?}f32, {:?}f32),",
            row.alpha as f32, row.beta as f32, row.area as f32
        )
        .unwrap();
    }
    s.push_str("];\n");
    std::fs::write(out.join("caps.rs"), s).unwrap();
}
