//! Fuzz target: sample with the parallel sampler in f32 and f64 and check the
//! contract (finite unit direction in the cap, z ≥ 0 for the projected maps,
//! iterations within the bound, pdf finite and ≥ 0, inverse in [0, 1]²).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| projcap_fuzz::fuzz_map(data, 0));
