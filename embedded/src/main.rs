//! Firmware self-test: samples a fixed set of caps with both projected maps
//! and the cone in f32 (and, with the feature `micromath`, in `FastF32`) on
//! the (emulated) Cortex-M4F, checks the invariants —
//! finite unit directions inside the cap, z ≥ 0 for the projected maps, the
//! inverse round trip, F against values computed on the host — prints a
//! one-line summary over semihosting and exits with success or failure;
//! and compares its f32 samples with the host's (README, "One output on
//! every target").
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use projcap::{Cap, ConeSampler, ParallelMap, RadialMap, Sampler, Scalar, Vec3, Visibility};

include!(concat!(env!("OUT_DIR"), "/caps.rs"));

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    hprintln!("projcap selftest: PANIC");
    debug::exit(debug::EXIT_FAILURE);
    loop {}
}

/// §3 membership in f64 with the fuzz targets' tolerance (16 ε of f32).
fn in_cap<T: Scalar>(cap: &Cap<T>, d: Vec3<T>, projected: bool) -> bool {
    let (_, ca) = cap.sin_cos_alpha();
    let (sb, cb) = cap.sin_cos_beta();
    let (x, y, z) = (d.x.to_f64(), d.y.to_f64(), d.z.to_f64());
    let eps = f32::EPSILON as f64;
    let len2 = x * x + y * y + z * z;
    x.is_finite()
        && y.is_finite()
        && z.is_finite()
        && (len2 - 1.0).abs() <= 16.0 * eps
        && x * cb.to_f64() + z * sb.to_f64() >= ca.to_f64() - 16.0 * eps
        && (!projected || z >= 0.0)
}

/// The checks of the module documentation for one scalar type: (checks,
/// failures).
fn run<T: Scalar>() -> (u32, u32) {
    let (mut checks, mut failures) = (0u32, 0u32);
    let mut check = |ok: bool| {
        checks += 1;
        if !ok {
            failures += 1;
        }
    };
    for &(alpha, beta, f_host) in CAPS {
        let Ok(cap) = Cap::<T>::from_angles(T::from_f64(alpha as f64), T::from_f64(beta as f64))
        else {
            check(false);
            continue;
        };
        let f = cap.projected_solid_angle().to_f64();
        let f_host = f_host as f64;
        check(if f_host == 0.0 {
            f == 0.0
        } else {
            ((f / f_host) - 1.0).abs() <= 1e-5
        });
        if cap.visibility() == Visibility::Hidden {
            continue;
        }
        let maps: [(&dyn Sampler<T>, bool); 3] = [
            (&ParallelMap::new(cap), true),
            (&RadialMap::new(cap), true),
            (&ConeSampler::new(cap), false),
        ];
        for (m, projected) in maps {
            for i in 0..4 {
                for j in 0..4 {
                    let u = [
                        T::from_f64((i as f64 + 0.5) / 4.0),
                        T::from_f64((j as f64 + 0.5) / 4.0),
                    ];
                    let Some(s) = m.sample(u) else {
                        check(false);
                        continue;
                    };
                    check(in_cap(&cap, s.direction, projected));
                    check(s.iterations <= 48);
                    // Round trip, within what an f32 direction resolves on a
                    // cap of radius α (about ε / α).
                    let tol = 1e-4 + 64.0 * f32::EPSILON as f64 / cap.sin_cos_alpha().0.to_f64();
                    match m.invert(s.direction) {
                        Some([si, ti]) => {
                            let dt = (ti.to_f64() - u[1].to_f64()).abs();
                            let dt = if projected { dt } else { dt.min(1.0 - dt) };
                            check((si.to_f64() - u[0].to_f64()).abs() <= tol && dt <= tol);
                        }
                        None => check(false),
                    }
                }
            }
        }
    }
    (checks, failures)
}

/// How the firmware's f32 samples compare with the host's (built into
/// HOST_F32 by build.rs) and with f64 (HOST_F64).
struct AgainstHost {
    samples: u32,
    identical: u32,
    /// Largest |Δ| of a direction component, firmware against host f32.
    max_diff: f64,
    /// The same over sin α (the cap's radius): the difference in units of
    /// the cap's size.
    max_diff_over_radius: f64,
    /// Largest |Δ| against f64, firmware and host.
    firmware_from_f64: f64,
    host_from_f64: f64,
    /// Whether both tables were walked in step.
    aligned: bool,
}

fn against_host() -> AgainstHost {
    let mut r = AgainstHost {
        samples: 0,
        identical: 0,
        max_diff: 0.0,
        max_diff_over_radius: 0.0,
        firmware_from_f64: 0.0,
        host_from_f64: 0.0,
        aligned: true,
    };
    let mut k = 0usize;
    for &(alpha, beta, _) in CAPS {
        let Ok(cap) = Cap::<f32>::from_angles(alpha, beta) else {
            continue;
        };
        if cap.visibility() == Visibility::Hidden {
            continue;
        }
        let radius = cap.sin_cos_alpha().0 as f64;
        let maps: [&dyn Sampler<f32>; 3] = [
            &ParallelMap::new(cap),
            &RadialMap::new(cap),
            &ConeSampler::new(cap),
        ];
        for m in maps {
            for p in 0..16 {
                let u = [((p / 4) as f32 + 0.5) / 4.0, ((p % 4) as f32 + 0.5) / 4.0];
                let (Some(host), Some(wide)) = (HOST_F32.get(k), HOST_F64.get(k)) else {
                    r.aligned = false;
                    return r;
                };
                k += 1;
                let d = m.sample(u).map_or([f32::NAN; 3], |s| {
                    [s.direction.x, s.direction.y, s.direction.z]
                });
                r.samples += 1;
                let mut same = true;
                for c in 0..3 {
                    let h = f32::from_bits(host[c]);
                    same &= d[c].to_bits() == host[c];
                    let diff = (d[c] as f64 - h as f64).abs();
                    let diff = if diff.is_nan() { f64::INFINITY } else { diff };
                    r.max_diff = r.max_diff.max(diff);
                    r.max_diff_over_radius = r.max_diff_over_radius.max(diff / radius);
                    r.firmware_from_f64 = r.firmware_from_f64.max((d[c] as f64 - wide[c]).abs());
                    r.host_from_f64 = r.host_from_f64.max((h as f64 - wide[c]).abs());
                }
                r.identical += same as u32;
            }
        }
    }
    r.aligned &= k == HOST_F32.len() && k == HOST_F64.len();
    r
}

/// The bound README.md states for f32 samples, firmware against host
/// (absolute, on a direction component; about 4 ulps at 1). The one method
/// that differs by target (§15's fits, used only where f64 is hardware, §17)
/// measured 1 ulp.
const HOST_BOUND: f64 = 5.0e-7;

#[entry]
fn main() -> ! {
    let (checks, failures) = run::<f32>();
    let host = against_host();
    hprintln!(
        "projcap host vs firmware (f32, default backend): {} samples, {} bit-identical, max |diff| {:e} ({:e} of sin alpha); from f64: firmware {:e}, host {:e}",
        host.samples,
        host.identical,
        host.max_diff,
        host.max_diff_over_radius,
        host.firmware_from_f64,
        host.host_from_f64
    );
    let (checks, failures) = (
        checks + 2,
        failures + (!host.aligned) as u32 + (!(host.max_diff <= HOST_BOUND)) as u32,
    );
    // FastF32 (feature `micromath`): the same checks.
    #[cfg(feature = "micromath")]
    let (checks, failures) = {
        let (c, f) = run::<projcap::FastF32>();
        (checks + c, failures + f)
    };
    hprintln!(
        "projcap selftest: {} caps, {} checks, {} failures",
        CAPS.len(),
        checks,
        failures
    );
    debug::exit(if failures == 0 {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {}
}
