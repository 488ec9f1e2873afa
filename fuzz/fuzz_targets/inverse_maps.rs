//! Fuzz target: the inverse maps on arbitrary directions (unit or not,
//! inside the cap or not) and on sampled ones, f32 and f64: no panic, (s, t)
//! in [0, 1]², `None` only for non-finite input or a hidden cap.
#![no_main]

use libfuzzer_sys::fuzz_target;
use projcap::{Cap, Vec3};
use projcap_fuzz::{angles, check_invert, check_map, number, unit_pair, Bytes, Precision};

fn run<T: Precision>(b: &mut Bytes) {
    let (a, be) = angles::<T>(b);
    let Ok(cap) = Cap::<T>::from_angles(a, be) else {
        return;
    };
    let which = b.byte();
    let near = [T::ZERO, T::ONE, -T::ONE];
    let d = Vec3::new(
        number::<T>(b, &near),
        number::<T>(b, &near),
        number::<T>(b, &near),
    );
    check_invert(cap, which, d);
    let u = unit_pair::<T>(b);
    check_map(cap, which, u);
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    run::<f32>(&mut b);
    run::<f64>(&mut b);
});
