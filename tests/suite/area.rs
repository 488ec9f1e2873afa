//! Projected solid angle F against independent derivations: the mpmath
//! table of `tests/data` (closed forms at 120 digits, self-checked against
//! integration of the membership test) and, in f64, direct integration of the
//! §3 membership test.

use projcap_testkit as testkit;

use approx::assert_relative_eq;
use projcap::{Cap, CapError, ParallelMap, RadialMap, Sampler, Scalar, Vec3, Visibility};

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

/// Each error's message names its cause (what a renderer prints when `?`
/// passes it on).
#[test]
fn cap_errors_say_what_was_wrong() {
    use CapError::*;
    for (e, words) in [
        (NotFinite, "NaN or infinite"),
        (ApertureOutOfRange, "aperture"),
        (ElevationOutOfRange, "elevation"),
        (Degenerate, "is zero"),
        (InsideLight, "inside the sphere light"),
    ] {
        let text = e.to_string();
        assert!(text.contains(words), "{e:?}: {text:?}");
    }
}

/// Each input of `from_sin_cos` that is NaN or infinite, alone, is named
/// `NotFinite` (not `Degenerate`, which a NaN `hypot` would give, nor a
/// cap); sin α = ±0 is `ApertureOutOfRange` whatever cos α.
#[test]
fn sin_cos_constructor_names_each_bad_input() {
    use CapError::*;
    let good = [0.6f32, 0.8, 0.28, 0.96];
    for slot in 0..4 {
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            let mut v = good;
            v[slot] = bad;
            let got = Cap::<f32>::from_sin_cos(v[0], v[1], v[2], v[3]);
            assert_eq!(got.unwrap_err(), NotFinite, "slot {slot}: {bad}");
        }
    }
    for (z, c) in [(0.0f64, 1.0), (-0.0, 1.0), (0.0, 1e-300)] {
        let got = Cap::<f64>::from_sin_cos(z, c, 0.28, 0.96);
        assert_eq!(got.unwrap_err(), ApertureOutOfRange, "sin α = {z}");
    }
}

/// `from_sin_cos` takes pairs of any length: each is scaled to unit length
/// (its sine and cosine within 2 ε of the angle's, from std's), unless it
/// is unit to within rounding, when it is kept bit for bit (rescaling two
/// pairs by different factors would spoil sin α + sin β). 1 − cos α is
/// 2 sin²(α/2) (no cancellation: within 4 ε, also for α = 1e-8).
#[test]
fn sin_cos_constructor_normalises_pairs_and_keeps_unit_ones() {
    fn check<T: Scalar>(a: f64, b: f64, k: f64, m: f64, tol: f64, inv_tol: f64) {
        let (sa, ca) = (T::from_f64(a.sin()), T::from_f64(a.cos()));
        let (sb, cb) = (T::from_f64(b.sin()), T::from_f64(b.cos()));
        let (ks, kc) = (T::from_f64(k), T::from_f64(m));
        let cap = Cap::<T>::from_sin_cos(sa * ks, ca * ks, sb * kc, cb * kc).unwrap();
        let (s, c) = cap.sin_cos_alpha();
        let (s2, c2) = cap.sin_cos_beta();
        if k == 1.0 && m == 1.0 {
            assert_eq!((s, c, s2, c2), (sa, ca, sb, cb), "{a} {b}: not kept");
        }
        let eps = T::EPSILON.to_f64();
        for (got, want) in [(s, a.sin()), (c, a.cos()), (s2, b.sin()), (c2, b.cos())] {
            assert!(
                (got.to_f64() - want).abs() <= tol * eps,
                "{} {a} {b} ×{k} ×{m}: {got:?} {want}",
                T::NAME
            );
        }
        // The angles α ± β it keeps (the parallel map's inverse reads them)
        // against the ones `from_angles` forms: both caps invert the other's
        // samples to the same point of the square.
        let by_angles = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(b)).unwrap();
        // (At |β| = α two pairs scaled by different factors may round
        // either way of the edge.)
        if (a - b.abs()).abs() > 1e-3 || (k == 1.0 && m == 1.0) {
            assert_eq!(
                cap.visibility(),
                by_angles.visibility(),
                "{a} {b} ×{k} ×{m}"
            );
        }
        let alpha = cap.alpha().to_f64();
        assert!(
            (alpha - a).abs() <= tol * eps * a,
            "{} {a}: α = {alpha}",
            T::NAME
        );
        if cap.visibility() != Visibility::Hidden && a + b > 1e-3 {
            let (mine, theirs) = (ParallelMap::new(cap), ParallelMap::new(by_angles));
            // (t = 0 and 1 are points, where s is free; near them the chords
            // lie inside the ellipse, ψ_lo > 0, which reads α − β.)
            let ts = (0..64)
                .map(|j| (j as f64 + 0.5) / 64.0)
                .chain([0.002, 0.998]);
            for i in 0..=8 {
                for t in ts.clone() {
                    let u = [T::from_f64(i as f64 / 8.0), T::from_f64(t)];
                    let d = theirs.sample(u).unwrap().direction;
                    let back = mine.invert(d).unwrap();
                    for axis in 0..2 {
                        let e = (back[axis].to_f64() - u[axis].to_f64()).abs();
                        assert!(e <= inv_tol, "{} {a} {b} {u:?}: {back:?} ({e:e})", T::NAME);
                    }
                }
            }
        }
        let vers = 2.0 * (0.5 * a).sin().powi(2);
        let got = cap.one_minus_cos_alpha().to_f64();
        assert!(
            (got - vers).abs() <= 4.0 * eps * vers,
            "{} {a}: 1 − cos α {got} {vers}",
            T::NAME
        );
    }
    for (a, b) in [
        (1e-8, -5e-9),
        (0.3, 0.5),
        (0.7, -0.4),
        (1.2, 0.1),
        (0.5, 0.45),
        (1.5, -1.4),
        // The edges: β = −α is hidden, β = α fully visible.
        (1.5, -1.5),
        (0.4, 0.4),
        // β = ±0: ellipse and lune (§1), not a lune.
        (0.4, 0.0),
        (0.4, -0.0),
    ] {
        for (k, m) in [(1.0, 1.0), (3.0, 0.25), (1e-20, 1e20), (1.0 + 1e-6, 1.0)] {
            check::<f64>(a, b, k, m, 2.0, 1e-12);
            check::<f32>(a, b, k, m, 2.0, 5e-4);
        }
    }
}

/// One map's weight and densities at its sample of (0.3, 0.6) against the
/// true F, and both densities 0 below the horizon; false if the cap has no
/// sample.
fn check_map<S: Sampler<f64>>(
    map: &S,
    projected_pdf: impl Fn(Vec3<f64>) -> f64,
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
    let below = Vec3::new(0.0, 0.0, -1.0);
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

/// The tangency point of a partially visible cap (§3) is where the
/// projected boundary ellipse touches the unit circle: on the circle, on
/// the ellipse ((x − x_e)/a_x)² + (y/a_y)² = 1, and at x_l = cos α/cos β
/// (from the angles in f64), y_l ≥ 0; no point for other caps.
#[test]
fn the_tangency_point_is_where_the_ellipse_touches_the_circle() {
    fn check<T: Scalar>(tol: f64) {
        for (a, b) in [
            (0.3, 0.1),
            (0.3, -0.1),
            (0.7, 0.69),
            (1.2, -0.9),
            (1.5, 0.05),
            (0.05, -0.02),
        ] {
            let cap = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(b)).unwrap();
            let (x, y) = cap.tangency().unwrap();
            let (x, y) = (x.to_f64(), y.to_f64());
            let e = cap.ellipse();
            let (xe, ax, ay) = (e.centre_x.to_f64(), e.semi_x.to_f64(), e.semi_y.to_f64());
            let on_ellipse = ((x - xe) / ax).powi(2) + (y / ay).powi(2);
            let at = format!("{} {a} {b}: ({x}, {y})", T::NAME);
            assert!(
                (x * x + y * y - 1.0).abs() <= tol,
                "{at}: not on the circle"
            );
            assert!(
                (on_ellipse - 1.0).abs() <= tol / (ax * ax),
                "{at}: not on the ellipse"
            );
            assert!((x - a.cos() / b.cos()).abs() <= tol && y >= 0.0, "{at}");
        }
        for (a, b) in [(0.3, 0.5), (0.3, -0.5), (1.0, 1.0)] {
            let cap = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(b)).unwrap();
            assert_eq!(cap.tangency(), None, "{a} {b}");
        }
    }
    check::<f64>(1e-14);
    check::<f32>(2e-6);
}

/// `contains` is the membership test with its documented slack,
/// |ω − c|² ≤ r² + S, S = 16 ε (r + r² + ε), r² = 4 sin²(α/2) (from α in
/// f64): points at r² + S/2 are in, points at r² + 2S out, for caps from
/// wide to narrower than ε (where the ε² term is all the slack), along
/// the y axis (exact offsets from the centre) and along the cap's meridian.
#[test]
fn contains_accepts_its_slack_and_no_more() {
    fn check<T: Scalar>() {
        let eps = T::EPSILON.to_f64();
        for (a, b) in [
            (0.3, 0.5),
            (1.2, -0.3),
            (1e-3, 0.2),
            (1e-9, 0.7),
            (1e-18, 0.4),
        ] {
            let cap = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(b)).unwrap();
            let c = cap.centre();
            let r2 = 4.0 * (0.5 * a).sin().powi(2);
            let slack = 16.0 * eps * (r2.sqrt() + r2 + eps);
            let meridian = Vec3::new(-c.z, T::ZERO, c.x);
            let (mut inside, mut outside) = (0, 0);
            for (u, name) in [
                (Vec3::new(T::ZERO, T::ONE, T::ZERO), "y"),
                (meridian, "meridian"),
            ] {
                for lambda in [0.5, 2.0] {
                    let dist = T::from_f64((r2 + lambda * slack).sqrt());
                    let w = c + u * dist;
                    // The offset as rounded, in f64 (exact for f32; for f64
                    // the difference of near numbers is exact too).
                    let d = [
                        (w.x - c.x).to_f64(),
                        (w.y - c.y).to_f64(),
                        (w.z - c.z).to_f64(),
                    ];
                    let got = ((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - r2) / slack;
                    let at = format!("{} {a} {b} {name}: {got} S", T::NAME);
                    if got < 0.75 {
                        assert!(cap.contains(w), "{at}: rejected");
                        inside += 1;
                    } else if got > 1.33 {
                        assert!(!cap.contains(w), "{at}: accepted");
                        outside += 1;
                    }
                }
            }
            assert!(
                inside >= 1 && outside >= 1,
                "{} {a} {b}: {inside} {outside}",
                T::NAME
            );
        }
    }
    check::<f64>();
    check::<f32>();
}

/// The radial map's partial area A_r(θ) (§5, public) against the
/// membership test integrated along the rays from the ellipse centre
/// (`testkit::sector_area_by_membership`): a full cap, ellipse + lune caps
/// on both sides of the tangency ray (the lune sector below it, K plus the
/// ellipse's sector beyond), and a lune, at f64 (1e-12 of F) and f32 (4e-7).
#[test]
fn radial_partial_area_is_the_sector_of_the_region() {
    fn check<T: Scalar>(tol: f64) {
        for (a, b) in [
            (0.4, 0.7),
            (0.5, 0.2),
            (1.0, 0.3),
            (0.3, 0.05),
            (1.3, 0.9),
            (0.5, -0.2),
            (1.0, -0.6),
        ] {
            let cap = Cap::<T>::from_angles(T::from_f64(a), T::from_f64(b)).unwrap();
            let m = RadialMap::new(cap);
            let f = cap.projected_solid_angle().to_f64();
            // A lune ends at its tip's ray φ_l; the other caps at π.
            let end = if b < 0.0 {
                testkit::tangency_ray_angle(a, b).unwrap()
            } else {
                core::f64::consts::PI
            };
            // (Near a lune's tip the stretches along a ray get thinner than
            // the oracle's scan.)
            let reach = if b < 0.0 { 0.9 } else { 0.999 };
            for k in 1..=6 {
                let theta = end * k as f64 / 6.0 * reach;
                let want = testkit::sector_area_by_membership(a, b, theta);
                let got = m.partial_area(T::from_f64(theta)).to_f64();
                assert!(
                    (got - want).abs() <= tol * f,
                    "{} {a} {b} θ = {theta}: {got} {want} (F = {f})",
                    T::NAME
                );
            }
        }
    }
    // Measured: 3.2e-15 and 5.4e-8 of F.
    check::<f64>(1e-12);
    check::<f32>(4e-7);
}

/// The hemisphere at the zenith (α = β = π/2, given exactly as sines and
/// cosines, or as the precision's π/2 for a distant light along the
/// normal) is the whole sky: fully visible, F = π (∫ cos θ dω over the
/// hemisphere). sin(α + β) is 0 there, as for a hidden cap. Its mirror
/// below the horizon (β = −π/2) is hidden.
#[test]
fn the_hemisphere_at_the_zenith_is_the_whole_sky() {
    fn check<T: Scalar>() {
        let (one, zero) = (T::ONE, T::ZERO);
        let n = Vec3::new(zero, zero, one);
        let caps = [
            Cap::<T>::from_sin_cos(one, zero, one, zero).unwrap(),
            Cap::<T>::from_distant(n, n, T::FRAC_PI_2).unwrap().0,
            Cap::<T>::from_angles(T::FRAC_PI_2, T::FRAC_PI_2).unwrap(),
        ];
        for (k, cap) in caps.into_iter().enumerate() {
            assert_eq!(cap.visibility(), Visibility::Full, "{} {k}", T::NAME);
            let f = cap.projected_solid_angle().to_f64();
            assert!(
                (f - core::f64::consts::PI).abs() <= 4.0 * T::EPSILON.to_f64(),
                "{} {k}: {f}",
                T::NAME
            );
        }
        // Both maps cover it: unit directions in the upper hemisphere, of
        // solid-angle density cos θ/π.
        let cap = caps[0];
        for m in [
            &ParallelMap::new(cap) as &dyn Sampler<T>,
            &RadialMap::new(cap),
        ] {
            for i in 0..=8 {
                for j in 0..=8 {
                    let u = [T::from_f64(i as f64 / 8.0), T::from_f64(j as f64 / 8.0)];
                    let d = m.sample(u).unwrap().direction;
                    let len = d.length().to_f64();
                    assert!(
                        (len - 1.0).abs() <= 4.0 * T::EPSILON.to_f64() && d.z >= zero,
                        "{d:?}"
                    );
                    let (pdf, want) = (m.pdf(d).to_f64(), d.z.to_f64() / core::f64::consts::PI);
                    assert!(
                        (pdf - want).abs() <= 1e-5 * want + 1e-30,
                        "{} {u:?}: pdf {pdf} {want}",
                        T::NAME
                    );
                    // (Interior points: the square's edges meet at points and
                    // seams of the disc.)
                    if (1..8).contains(&i) && (1..8).contains(&j) {
                        let back = m.invert(d).unwrap();
                        let e = (back[0].to_f64() - u[0].to_f64()).abs();
                        let e = e.max((back[1].to_f64() - u[1].to_f64()).abs());
                        assert!(e <= 1e-4, "{} {u:?}: inverse {back:?}", T::NAME);
                    }
                }
            }
        }
        let below = Cap::<T>::from_sin_cos(one, zero, -one, zero).unwrap();
        assert_eq!(below.visibility(), Visibility::Hidden, "{}", T::NAME);
    }
    check::<f64>();
    check::<f32>();
}

/// f32 thin lunes (β → −α, §9, §12) hold the accuracy target F ≤ 1e-6
/// relative, and their mean error stays near the rounding of the inputs'
/// sines: 20 000 lunes, α log-uniform in [1e-4, 1.5], (α + β)/α
/// log-uniform in [1e-7, 1], against F of the same (f32) angles in f64
/// (within 1e-12 of the mpmath table). The near-base form of the chord's
/// height is what holds the mean: evaluating every node by the tip form
/// reads 2.2e-7 mean and 1.5e-6 worst.
#[test]
fn f32_thin_lunes_hold_f_to_1e_6() {
    let mut rng = projcap::stratified::SplitMix64(2026);
    let (mut sum, mut worst, mut n) = (0.0f64, 0.0f64, 0usize);
    while n < 20_000 {
        let a = ((-9.2 + 9.6 * rng.uniform()).exp().min(1.5) as f32).max(1e-4);
        let b = -a * (1.0 - 10f64.powf(-7.0 * rng.uniform())) as f32;
        let (Ok(c32), Ok(c64)) = (
            Cap::<f32>::from_angles(a, b),
            Cap::<f64>::from_angles(f64::from(a), f64::from(b)),
        ) else {
            continue;
        };
        if c32.visibility() != Visibility::Lune {
            continue;
        }
        let truth = c64.projected_solid_angle();
        let e = (f64::from(c32.projected_solid_angle()) - truth).abs() / truth;
        sum += e;
        worst = worst.max(e);
        n += 1;
    }
    let mean = sum / n as f64;
    std::println!("f32 thin lunes: F mean error {mean:.3e}, worst {worst:.3e}");
    assert!(worst <= 1e-6, "worst {worst:e}");
    assert!(mean <= 1.2e-7, "mean {mean:e}");
}
