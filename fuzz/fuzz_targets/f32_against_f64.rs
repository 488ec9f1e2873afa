//! Fuzz target, differential: the same cap and (s, t) in f32 and in f64;
//! the f32 area, sample and inverse judged by the f64 map within the
//! documented f32 bounds (see `check_f32_against_f64`), so that the fuzzer
//! hunts accuracy regressions, not only NaNs and out-of-domain values.
#![no_main]

use libfuzzer_sys::fuzz_target;
use projcap_fuzz::{angles, check_f32_against_f64, unit_pair, Bytes};

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    let (a, be) = angles::<f32>(&mut b);
    let which = b.byte();
    let u = unit_pair::<f32>(&mut b);
    check_f32_against_f64(a, be, which, u);
});
