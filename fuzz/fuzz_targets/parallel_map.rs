//! Fuzz target: sample with the parallel_map sampler in f32 and f64 and check the
//! contract (finite unit direction in the cap, z ≥ 0 for the projected maps,
//! iterations within the bound, pdf finite and ≥ 0, inverse in [0, 1]²).
#![no_main]

use libfuzzer_sys::fuzz_target;
use projcap::Cap;
use projcap_fuzz::{angles, check_map, unit_pair, Bytes};

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    let (a, be) = angles::<f32>(&mut b);
    let u = unit_pair::<f32>(&mut b);
    if let Ok(cap) = Cap::from_angles(a, be) {
        check_map(cap, 0, u);
    }
    let (a, be) = angles::<f64>(&mut b);
    let u = unit_pair::<f64>(&mut b);
    if let Ok(cap) = Cap::from_angles(a, be) {
        check_map(cap, 0, u);
    }
});
