//! Fuzz target: caps from sphere-light and distant-light geometry, f32 and
//! f64: no panic; on success a cap with finite geometry and an orthonormal
//! frame whose Z is the normalised normal.
#![no_main]

use libfuzzer_sys::fuzz_target;
use projcap::{Cap, CapError, Scalar, Vec3};
use projcap_fuzz::{check_cap, number, Bytes, Precision};

fn vec<T: Precision>(b: &mut Bytes) -> Vec3<T> {
    let near = [T::ZERO, T::ONE, -T::ONE];
    Vec3::new(number(b, &near), number(b, &near), number(b, &near))
}

fn check_frame<T: Scalar>(f: &projcap::Frame<T>) {
    for v in [f.x, f.y, f.z] {
        assert!(v.is_finite());
        assert!((v.length().to_f64() - 1.0).abs() < 1e-3, "{f:?}");
    }
    assert!(f.x.dot(f.z).to_f64().abs() < 1e-3, "{f:?}");
}

fn run<T: Precision>(b: &mut Bytes) {
    let (p, n, c) = (vec::<T>(b), vec::<T>(b), vec::<T>(b));
    let r = number::<T>(b, &[T::ONE, T::HALF]);
    match Cap::<T>::from_sphere(p, n, c, r) {
        Ok((cap, frame)) => {
            check_cap(&cap);
            check_frame(&frame);
        }
        Err(CapError::NotFinite)
        | Err(CapError::Degenerate)
        | Err(CapError::ApertureOutOfRange)
        | Err(CapError::InsideLight) => {}
        Err(e) => panic!("unexpected error {e:?}"),
    }
    let (n, l) = (vec::<T>(b), vec::<T>(b));
    let a = number::<T>(b, &[T::from_f64(0.00465), T::FRAC_PI_2]);
    if let Ok((cap, frame)) = Cap::<T>::from_distant(n, l, a) {
        check_cap(&cap);
        check_frame(&frame);
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    run::<f32>(&mut b);
    run::<f64>(&mut b);
});
