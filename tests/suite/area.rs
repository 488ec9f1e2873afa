//! Projected solid angle F against independent derivations: the mpmath
//! table of `tests/data` (closed forms at 120 digits, self-checked against
//! integration of the membership test) and, in f64, direct integration of the
//! §3 membership test.

use projcap_testkit as testkit;

use approx::assert_relative_eq;
use projcap::{Cap, CapError, Scalar, Visibility};

/// Worst relative error of F over the truth grid, and where.
fn worst_area_error<T: Scalar>() -> (f64, f64, f64, usize) {
    let mut worst = (0.0, 0.0, 0.0, 0);
    let mut n = 0;
    for row in testkit::area_table() {
        let cap = match Cap::<T>::from_angles(T::from_f64(row.alpha), T::from_f64(row.beta)) {
            Ok(c) => c,
            Err(e) => {
                // f32's rounded π/2 is above f64's: out of the f64 domain.
                assert_eq!(T::NAME, "f64");
                assert!(
                    row.alpha > core::f64::consts::FRAC_PI_2
                        || row.beta.abs() > core::f64::consts::FRAC_PI_2
                );
                assert!(matches!(
                    e,
                    CapError::ApertureOutOfRange | CapError::ElevationOutOfRange
                ));
                continue;
            }
        };
        let f = cap.projected_solid_angle().to_f64();
        assert!(f.is_finite() && f >= 0.0);
        let err = if row.area == 0.0 {
            f
        } else {
            (f / row.area - 1.0).abs()
        };
        if err > worst.0 {
            worst = (err, row.alpha, row.beta, 0);
        }
        n += 1;
    }
    worst.3 = n;
    worst
}

#[test]
fn f64_area_matches_high_precision_truth_to_1e_12() {
    let (err, a, b, n) = worst_area_error::<f64>();
    println!("f64: worst relative error of F {err:.3e} at alpha={a} beta={b} over {n} caps");
    assert!(n > 300);
    assert!(err <= 1e-12, "worst {err:e} at α={a} β={b}");
}

#[test]
fn f32_area_matches_high_precision_truth_to_1e_5() {
    let (err, a, b, n) = worst_area_error::<f32>();
    println!("f32: worst relative error of F {err:.3e} at alpha={a} beta={b} over {n} caps");
    assert!(n > 300);
    assert!(err <= 1e-5, "worst {err:e} at α={a} β={b}");
}

#[test]
fn area_matches_integration_of_membership_in_every_case() {
    let caps = [
        (0.3, 0.5, Visibility::Full),
        (1.2, 1.4, Visibility::Full),
        (0.3, 0.1, Visibility::EllipseAndLune),
        (1.0, 0.0, Visibility::EllipseAndLune),
        (1.4, 0.7, Visibility::EllipseAndLune),
        (0.3, -0.1, Visibility::Lune),
        (1.2, -0.9, Visibility::Lune),
        (0.8, -0.7, Visibility::Lune),
        (0.5, -0.6, Visibility::Hidden),
    ];
    for (a, b, vis) in caps {
        let truth = testkit::area_by_membership(a, b);
        let c64 = Cap::<f64>::from_angles(a, b).unwrap();
        let c32 = Cap::<f32>::from_angles(a as f32, b as f32).unwrap();
        assert_eq!(c64.visibility(), vis);
        assert_eq!(c32.visibility(), vis);
        if vis == Visibility::Hidden {
            assert_eq!(truth, 0.0);
            assert_eq!(c64.projected_solid_angle(), 0.0);
            assert_eq!(c32.projected_solid_angle(), 0.0);
            continue;
        }
        assert_relative_eq!(c64.projected_solid_angle(), truth, max_relative = 1e-8);
        // f32 inputs are rounded: compare with the truth for the rounded input.
        let truth32 = testkit::area_by_membership(a as f32 as f64, b as f32 as f64);
        assert_relative_eq!(
            c32.projected_solid_angle() as f64,
            truth32,
            max_relative = 1e-5
        );
    }
}

#[test]
fn math_md_reference_values() {
    let table: [(f64, f64, f64); 10] = [
        (0.3, 0.5, 0.1315362332927183),
        (0.3, 0.1, 0.03416994457643523),
        (0.3, -0.1, 0.006779431295273926),
        (1.0, 0.0, 0.5453512865871592),
        (0.8, 0.0001, 0.3002940366184392),
        (1.2, -0.9, 0.04496349440279322),
        (1.5, 1.5, 3.118042550510819),
        (0.02, -0.015, 1.834243473662661e-7),
        (0.00465, 0.002, 1.532654197851445e-7),
        (0.00465, -0.0046, 9.081670327119438e-13),
    ];
    for (a, b, f) in table {
        let cap = Cap::<f64>::from_angles(a, b).unwrap();
        assert_relative_eq!(cap.projected_solid_angle(), f, max_relative = 1e-13);
    }
}

#[test]
fn full_cap_area_is_pi_sin2_alpha_sin_beta_and_solid_angle_uses_half_angles() {
    let cap = Cap::<f64>::from_angles(0.4, 1.1).unwrap();
    assert_relative_eq!(
        cap.projected_solid_angle(),
        core::f64::consts::PI * 0.4f64.sin().powi(2) * 1.1f64.sin(),
        max_relative = 1e-15
    );
    // Ω = 2π(1 − cos α): for a sun-sized cap in f32 the half-angle form keeps
    // its precision, where 1 − cos α in f32 would be off by ~1 %.
    let sun = Cap::<f32>::from_angles(0.00465, 0.3).unwrap();
    let exact = 2.0 * core::f64::consts::PI * 2.0 * (0.00465f32 as f64 / 2.0).sin().powi(2);
    assert_relative_eq!(sun.solid_angle() as f64, exact, max_relative = 1e-6);
}

#[test]
fn out_of_domain_inputs_are_errors() {
    use CapError::*;
    assert_eq!(
        Cap::<f64>::from_angles(f64::NAN, 0.1).unwrap_err(),
        NotFinite
    );
    assert_eq!(
        Cap::<f32>::from_angles(0.1, f32::INFINITY).unwrap_err(),
        NotFinite
    );
    assert_eq!(
        Cap::<f64>::from_angles(0.0, 0.1).unwrap_err(),
        ApertureOutOfRange
    );
    assert_eq!(
        Cap::<f64>::from_angles(-0.1, 0.1).unwrap_err(),
        ApertureOutOfRange
    );
    assert_eq!(
        Cap::<f64>::from_angles(1.6, 0.1).unwrap_err(),
        ApertureOutOfRange
    );
    assert_eq!(
        Cap::<f64>::from_angles(0.1, 1.6).unwrap_err(),
        ElevationOutOfRange
    );
    assert_eq!(
        Cap::<f64>::from_angles(0.1, -1.6).unwrap_err(),
        ElevationOutOfRange
    );
    assert_eq!(
        Cap::<f32>::from_sin_cos(0.0, 0.0, 0.5, 0.5).unwrap_err(),
        Degenerate
    );
    assert_eq!(
        Cap::<f32>::from_sin_cos(-0.5, 0.8, 0.5, 0.5).unwrap_err(),
        ApertureOutOfRange
    );
    assert_eq!(
        Cap::<f32>::from_sin_cos(0.6, -0.8, 0.5, 0.5).unwrap_err(),
        ApertureOutOfRange
    );
    assert_eq!(
        Cap::<f32>::from_sin_cos(0.6, 0.8, 0.6, -0.8).unwrap_err(),
        ElevationOutOfRange
    );
    // The precision's own rounded π/2 is accepted for both angles.
    assert!(Cap::<f32>::from_angles(f32::FRAC_PI_2, f32::FRAC_PI_2).is_ok());
    assert!(Cap::<f64>::from_angles(f64::FRAC_PI_2, -f64::FRAC_PI_2).is_ok());
    let hidden = Cap::<f64>::from_angles(0.2, -0.2).unwrap();
    assert_eq!(hidden.visibility(), Visibility::Hidden);
    assert_eq!(hidden.projected_solid_angle(), 0.0);
}

#[test]
fn sin_cos_constructor_agrees_with_angles() {
    for (a, b) in [
        (0.3f64, 0.5f64),
        (0.3, 0.1),
        (0.3, -0.1),
        (1.2, -0.9),
        (0.00465, -0.0046),
        (1.5, 1.5),
    ] {
        let ca = Cap::<f64>::from_angles(a, b).unwrap();
        let cs = Cap::<f64>::from_sin_cos(a.sin(), a.cos(), b.sin(), b.cos()).unwrap();
        assert_eq!(ca.visibility(), cs.visibility());
        // Thin lunes are conditioned on the inputs: sin α + sin β rounds.
        let tol = if a + b < 1e-3 { 1e-9 } else { 1e-13 };
        assert_relative_eq!(
            ca.projected_solid_angle(),
            cs.projected_solid_angle(),
            max_relative = tol
        );
    }
}

/// One map's weight and densities at its sample of (0.3, 0.6) against the
/// true F, and both densities 0 below the horizon; false if the cap has no
/// sample.
fn check_map<S: projcap::Sampler<f64>>(
    map: &S,
    projected_pdf: impl Fn(projcap::Vec3<f64>) -> f64,
    area: f64,
) -> bool {
    let Some(s) = map.sample([0.3, 0.6]) else {
        return false;
    };
    let d = s.direction;
    let (weight, pdf, projected) = (map.weight(d), map.pdf(d), projected_pdf(d));
    assert!(
        (weight / area - 1.0).abs() <= 1e-12,
        "F {area}: weight {weight}"
    );
    assert!(
        (projected * area - 1.0).abs() <= 1e-12,
        "F {area}: {projected}"
    );
    assert!(
        (pdf * area / d.z - 1.0).abs() <= 1e-12,
        "F {area}: pdf {pdf}"
    );
    let below = projcap::Vec3::new(0.0, 0.0, -1.0);
    assert_eq!(
        (map.pdf(below), projected_pdf(below)),
        (0.0, 0.0),
        "F {area}"
    );
    true
}

/// Both maps' Monte Carlo weight is F and their densities 1/F (projected)
/// and cos θ/F (solid angle) inside the cap, against the mpmath table's F,
/// at one of their own samples; 0 outside (a direction below the horizon).
#[test]
fn map_weights_and_densities_follow_the_truth_table() {
    use projcap::{ParallelMap, RadialMap};
    let mut n = 0;
    for row in testkit::area_table() {
        let Ok(cap) = Cap::<f64>::from_angles(row.alpha, row.beta) else {
            continue;
        };
        if row.area <= 1e-200 {
            continue;
        }
        let parallel = ParallelMap::new(cap);
        let radial = RadialMap::new(cap);
        if check_map(&parallel, |d| parallel.projected_pdf(d), row.area) {
            n += 1;
        }
        check_map(&radial, |d| radial.projected_pdf(d), row.area);
    }
    assert!(n > 300, "{n}");
}
