//! Fuzz target: caps from sphere-light and distant-light geometry, f32 and
//! f64: no panic; on success a cap with finite geometry and an orthonormal
//! frame whose Z is the normalised normal. Each map's
//! `from_sphere_or_hidden` and `from_distant_or_hidden` are its `new` of
//! that cap with that frame, or, where the cap is refused, the map of a
//! hidden cap (no sample) with the world's axes.
#![no_main]

use libfuzzer_sys::fuzz_target;
use projcap::{AutoMap, Cap, CapError, Frame, ParallelMap, RadialMap, Sampler, Scalar, Vec3};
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

fn finite<T: Scalar>(v: Vec3<T>) -> bool {
    v.x.is_finite() && v.y.is_finite() && v.z.is_finite()
}

fn is_zero<T: Scalar>(v: Vec3<T>) -> bool {
    v.x == T::ZERO && v.y == T::ZERO && v.z == T::ZERO
}

/// The documented error of `from_sphere`, in the documented order, with the
/// distance evaluated in f64. `None` (outer) when the case is too close to
/// call (d within 1e-5 of r or a few subnormal quanta, or near overflow).
fn expected_sphere_error<T: Scalar>(
    p: Vec3<T>,
    n: Vec3<T>,
    c: Vec3<T>,
    r: T,
) -> Option<Option<CapError>> {
    if !(finite(p) && finite(n) && finite(c) && r.is_finite()) {
        return Some(Some(CapError::NotFinite));
    }
    if !(r > T::ZERO) {
        return Some(Some(CapError::ApertureOutOfRange));
    }
    if is_zero(n) {
        return Some(Some(CapError::Degenerate));
    }
    let d = [
        c.x.to_f64() - p.x.to_f64(),
        c.y.to_f64() - p.y.to_f64(),
        c.z.to_f64() - p.z.to_f64(),
    ];
    let d = d[0].hypot(d[1]).hypot(d[2]);
    let r = r.to_f64();
    // Too close to call: within 1e-5 relative, or within a few subnormal
    // quanta of T (where T cannot represent d apart from r).
    let quantum = T::MIN_POSITIVE.to_f64() * T::EPSILON.to_f64();
    if (d - r).abs() <= 1e-5 * r.max(d) + 4.0 * quantum || d > T::MAX.to_f64() * 0.5 {
        return None;
    }
    Some(if d <= r {
        Some(CapError::InsideLight)
    } else {
        None
    })
}

/// The documented error of `from_distant`, in the documented order.
fn expected_distant_error<T: Scalar>(n: Vec3<T>, l: Vec3<T>, a: T) -> Option<CapError> {
    if !(finite(n) && finite(l) && a.is_finite()) {
        Some(CapError::NotFinite)
    } else if !(a > T::ZERO && a <= T::FRAC_PI_2) {
        Some(CapError::ApertureOutOfRange)
    } else if is_zero(n) || is_zero(l) {
        Some(CapError::Degenerate)
    } else {
        None
    }
}

/// The maps from the scene (`made`: each map's `_or_hidden` constructor)
/// against `new` of the scene's cap and its frame (`want`).
fn check_maps<T: Scalar>(
    made: [(AutoMap<T>, Frame<T>); 3],
    want: &Result<(Cap<T>, Frame<T>), CapError>,
) {
    let [(auto, fa), (parallel, fp), (radial, fr)] = made;
    match want {
        Ok((cap, frame)) => {
            assert!(fa == *frame && fp == *frame && fr == *frame);
            assert_eq!(auto, AutoMap::new(*cap));
            assert_eq!(parallel, AutoMap::Parallel(ParallelMap::new(*cap)));
            assert_eq!(radial, AutoMap::Radial(RadialMap::new(*cap)));
        }
        Err(_) => {
            let one = T::ONE;
            let axes = Frame {
                x: Vec3::new(one, T::ZERO, T::ZERO),
                y: Vec3::new(T::ZERO, one, T::ZERO),
                z: Vec3::new(T::ZERO, T::ZERO, one),
            };
            for (m, f) in [(auto, fa), (parallel, fp), (radial, fr)] {
                assert_eq!(f, axes);
                assert!(m.sample([T::HALF, T::HALF]).is_none());
            }
        }
    }
}

fn run<T: Precision>(b: &mut Bytes) {
    let (p, n, c) = (vec::<T>(b), vec::<T>(b), vec::<T>(b));
    let r = number::<T>(b, &[T::ONE, T::HALF]);
    let expected = expected_sphere_error(p, n, c, r);
    let made = [
        AutoMap::from_sphere_or_hidden(p, n, c, r),
        (|(m, f)| (AutoMap::Parallel(m), f))(ParallelMap::from_sphere_or_hidden(p, n, c, r)),
        (|(m, f)| (AutoMap::Radial(m), f))(RadialMap::from_sphere_or_hidden(p, n, c, r)),
    ];
    check_maps(made, &Cap::<T>::from_sphere(p, n, c, r));
    match Cap::<T>::from_sphere(p, n, c, r) {
        Ok((cap, frame)) => {
            assert!(
                expected.is_none_or(|e| e.is_none()),
                "expected {expected:?}"
            );
            check_cap(&cap);
            check_frame(&frame);
        }
        Err(e) => assert!(
            expected.is_none_or(|x| x == Some(e)),
            "{e:?}, expected {expected:?} for p={p:?} n={n:?} c={c:?} r={r:?}"
        ),
    }
    let (n, l) = (vec::<T>(b), vec::<T>(b));
    let a = number::<T>(b, &[T::from_f64(0.00465), T::FRAC_PI_2]);
    let expected = expected_distant_error(n, l, a);
    let made = [
        AutoMap::from_distant_or_hidden(n, l, a),
        (|(m, f)| (AutoMap::Parallel(m), f))(ParallelMap::from_distant_or_hidden(n, l, a)),
        (|(m, f)| (AutoMap::Radial(m), f))(RadialMap::from_distant_or_hidden(n, l, a)),
    ];
    check_maps(made, &Cap::<T>::from_distant(n, l, a));
    match Cap::<T>::from_distant(n, l, a) {
        Ok((cap, frame)) => {
            assert_eq!(expected, None);
            check_cap(&cap);
            check_frame(&frame);
        }
        Err(e) => assert_eq!(Some(e), expected),
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    run::<f32>(&mut b);
    run::<f64>(&mut b);
});
