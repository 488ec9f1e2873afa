//! Fuzz target: caps from (α, β) and from sines and cosines, f32 and f64.
//! Invalid input must give exactly the documented error (and
//! each map's `from_angles_or_hidden` a hidden map); valid input a cap
//! with finite, in-range geometry (and those maps the cap's `new`).
#![no_main]

use libfuzzer_sys::fuzz_target;
use projcap::{AutoMap, Cap, CapError, ParallelMap, RadialMap, Sampler, Visibility};
use projcap_fuzz::{angles, check_cap, expected_angle_error, number, Bytes, Precision};

fn run<T: Precision>(b: &mut Bytes) {
    let (a, be) = angles::<T>(b);
    // The maps from the angles are the maps of their cap, or hidden ones.
    let auto = AutoMap::<T>::from_angles_or_hidden(a, be);
    let parallel = ParallelMap::<T>::from_angles_or_hidden(a, be);
    let radial = RadialMap::<T>::from_angles_or_hidden(a, be);
    match Cap::<T>::from_angles(a, be) {
        Ok(cap) => {
            assert_eq!(expected_angle_error(a, be), None);
            check_cap(&cap);
            assert_eq!(auto, AutoMap::new(cap), "α={a:?} β={be:?}");
            assert_eq!(parallel, ParallelMap::new(cap), "α={a:?} β={be:?}");
            assert_eq!(radial, RadialMap::new(cap), "α={a:?} β={be:?}");
        }
        Err(e) => {
            assert_eq!(Some(e), expected_angle_error(a, be), "α={a:?} β={be:?}");
            for c in [auto.cap(), parallel.cap(), radial.cap()] {
                assert_eq!(c.visibility(), Visibility::Hidden);
            }
            assert!(auto.sample([T::HALF, T::HALF]).is_none());
        }
    }
    // Sines and cosines: raw, or those of the angles.
    let raw = b.byte() % 2 == 0;
    let (sa, ca, sb, cb) = if raw {
        let near = [T::ZERO, T::ONE, -T::ONE];
        (
            number::<T>(b, &near),
            number::<T>(b, &near),
            number::<T>(b, &near),
            number::<T>(b, &near),
        )
    } else {
        let (s, c) = a.sin_cos();
        let (t, d) = be.sin_cos();
        (s, c, t, d)
    };
    match Cap::<T>::from_sin_cos(sa, ca, sb, cb) {
        Ok(cap) => {
            assert!(sa.is_finite() && ca.is_finite() && sb.is_finite() && cb.is_finite());
            check_cap(&cap);
        }
        Err(e) => {
            // The documented order: NotFinite, Degenerate (a zero pair),
            // ApertureOutOfRange (sin α ≤ 0 or cos α < 0), ElevationOutOfRange
            // (cos β < 0); normalisation keeps the signs.
            let expected =
                if !(sa.is_finite() && ca.is_finite() && sb.is_finite() && cb.is_finite()) {
                    CapError::NotFinite
                } else if (sa == T::ZERO && ca == T::ZERO) || (sb == T::ZERO && cb == T::ZERO) {
                    CapError::Degenerate
                } else if !(sa / sa.hypot(ca) > T::ZERO) || ca / sa.hypot(ca) < T::ZERO {
                    // Signs after scaling the pair to unit length (which may
                    // underflow a tiny component to ±0).
                    CapError::ApertureOutOfRange
                } else {
                    CapError::ElevationOutOfRange
                };
            assert_eq!(e, expected, "sin/cos ({sa:?}, {ca:?}, {sb:?}, {cb:?})");
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    run::<f32>(&mut b);
    run::<f64>(&mut b);
});
