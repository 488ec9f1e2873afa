//! Inputs found by the fuzz targets (`fuzz/`), kept as regression tests.
//! Each was a failure before its fix; the comment says what failed.

use projcap::{
    Cap, ConeSampler, CutDiskMap, ParallelMap, RadialMap, Sampler, Scalar, Vec3, Visibility,
};

fn all_samplers<T: Scalar>(cap: Cap<T>) -> [Box<dyn Sampler<T>>; 5] {
    [
        Box::new(ParallelMap::new(cap)),
        Box::new(RadialMap::new(cap)),
        Box::new(RadialMap::for_single_sample(cap)),
        Box::new(RadialMap::for_many_samples(cap)),
        Box::new(ConeSampler::new(cap)),
    ]
}

fn check<T: Scalar>(alpha: T, beta: T) {
    let cap = Cap::from_angles(alpha, beta).unwrap();
    let f = cap.projected_solid_angle();
    assert!(f.is_finite() && f >= T::ZERO);
    for m in all_samplers(cap) {
        for u in [[T::ZERO, T::ZERO], [T::HALF, T::HALF], [T::ONE, T::ONE]] {
            if let Some(s) = m.sample(u) {
                let pdf = m.pdf(s.direction);
                assert!(
                    pdf.is_finite() && pdf >= T::ZERO,
                    "pdf {pdf:?} for α={alpha:?} β={beta:?}"
                );
                assert!(s.direction.is_finite());
            }
        }
        let pdf = m.pdf(Vec3::new(T::ONE, T::ZERO, T::ZERO));
        assert!(pdf.is_finite());
    }
}

#[test]
fn subnormal_aperture_gives_no_nan_pdf() {
    // fuzz parallel_map / radial_map: α = a subnormal, β = 0 had F = 0 and a
    // NaN pdf (0/0); such caps are now reported as hidden.
    check(f32::from_bits(3), 0.0);
    check(f64::from_bits(3), 0.0);
    check(1e-30f32, 1e-31);
    check(1e-200f64, -1e-201);
    let cap = Cap::<f32>::from_angles(f32::from_bits(3), 0.0).unwrap();
    assert_eq!(cap.visibility(), Visibility::Hidden);
    assert!(ParallelMap::new(cap).sample([0.5, 0.5]).is_none());
}

#[test]
fn smallest_caps_with_a_normal_area_still_sample() {
    // The threshold is the smallest normal F: just above it, samples exist.
    let cap = Cap::<f32>::from_angles(1e-15, 0.5).unwrap();
    assert_ne!(cap.visibility(), Visibility::Hidden);
    let s = ParallelMap::new(cap).sample([0.3, 0.3]).unwrap();
    assert!(s.direction.is_finite());
}

/// The direction contract of the fuzz targets (the testkit's
/// `check_direction`: unit length, d · c ≥ cos α − 16 ε, z ≥ 0).
fn assert_in_cap<T: Scalar>(cap: &Cap<T>, d: Vec3<T>) {
    let (_, ca) = cap.sin_cos_alpha();
    let (sb, cb) = cap.sin_cos_beta();
    let sines = (ca.to_f64(), sb.to_f64(), cb.to_f64());
    if let Err(e) = projcap_testkit::check_direction(
        sines,
        projcap_testkit::to_f64(d),
        T::EPSILON.to_f64(),
        true,
    ) {
        panic!("{e}");
    }
}

#[test]
fn subnormal_normal_component_normalises() {
    // fuzz cap_from_world: a normal (0, −4e-45, 0) was scaled by 1/|n| = ∞.
    let n = Vec3::new(0.0f32, -4e-45, 0.0);
    let (cap, frame) = Cap::from_sphere(
        Vec3::new(1.5707966, 0.0, 0.0),
        n,
        Vec3::new(-4e-45, -4e-45, -4e-45),
        0.9999998,
    )
    .unwrap();
    assert!(frame.x.is_finite() && frame.y.is_finite() && frame.z.is_finite());
    assert_eq!(frame.z, Vec3::new(0.0, -1.0, 0.0));
    assert!(cap.projected_solid_angle().is_finite());
}

#[test]
fn radial_lune_with_subnormal_elevation_keeps_unit_length() {
    // fuzz radial_map: β = −4e-45 made a_x underflow to 0, so r_E(π/2) was 0
    // instead of sin α and the sample (x_e, 0, 0) was not a unit vector.
    let cap = Cap::<f32>::from_angles(0.004649998, -4e-45).unwrap();
    let m = RadialMap::new(cap);
    for u in [[0.0, 0.0], [0.5, 0.0], [1.0, 1.0], [0.3, 0.7]] {
        assert_in_cap(&cap, m.sample(u).unwrap().direction);
    }
}

#[test]
fn parallel_map_near_the_horizon_on_the_far_side() {
    // fuzz parallel_map: α = 1.5707843, β = π/2 (a full cap reaching down to
    // 1.2e-5 above the horizon): ρ + x cancelled and z came out 0.
    let cap = Cap::<f32>::from_angles(1.5707843, f32::FRAC_PI_2).unwrap();
    let m = ParallelMap::new(cap);
    for u in [[0.0, 0.968_627_45], [0.0, 0.5], [1.0, 0.03], [0.0, 0.999]] {
        assert_in_cap(&cap, m.sample(u).unwrap().direction);
    }
}

#[test]
fn cone_of_an_underflowing_solid_angle_has_a_finite_pdf() {
    // fuzz cone_sampling: Ω = 2π(1 − cos α) underflowed to 0 and 1/Ω = ∞.
    let cap = Cap::<f32>::from_angles(1e-30, 0.3).unwrap();
    let cone = ConeSampler::new(cap);
    let s = cone.sample([0.5, 0.5]).unwrap();
    assert!(s.direction.is_finite());
    assert_eq!(cone.pdf(s.direction), 0.0);
}

#[test]
fn normals_with_subnormal_components_normalise_to_unit_length() {
    // fuzz cap_from_world: (3e-45, 3e-45, 3e-45) normalised to ~0.6 per
    // component: subnormals keep too few bits for their length.
    for v in [
        Vec3::new(3e-45f32, 3e-45, 3e-45),
        Vec3::new(f32::MAX, f32::MAX, 1.0),
        Vec3::new(1e-40, 0.0, -2e-40),
    ] {
        let n = v.normalized().unwrap();
        assert!((n.length() - 1.0).abs() < 1e-6, "{v:?} → {n:?}");
    }
    assert!(Vec3::new(0.0f64, 0.0, 0.0).normalized().is_none());
    assert!(Vec3::new(f64::INFINITY, 0.0, 0.0).normalized().is_none());
}

#[test]
fn frames_stay_orthonormal_at_subnormal_scales() {
    // fuzz cap_from_world: a light whose tangential offset was subnormal gave
    // an X axis not orthogonal to the normal.
    let n = Vec3::new(1.0f32, 1.0, 1.0);
    for (p, c) in [
        (Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1e-44, 1e-44, 0.0)),
        (Vec3::new(0.0, 0.0, 0.0), Vec3::new(2.0, 2.0, 2.0 - 1e-6)),
    ] {
        if let Ok((_, f)) = Cap::from_sphere(p, n, c, 1e-46) {
            assert!(
                f.x.dot(f.z).abs() < 1e-5 && (f.x.length() - 1.0).abs() < 1e-5,
                "{f:?}"
            );
        }
    }
}

/// fuzz f32_against_f64: near the zenith (β = π/2 in f32) the parallel
/// map's f32 inverse took the chord's length from two angles near β, and
/// its s was off by 8.3e-5 from the f64 inverse of the same direction (the
/// truth here: the same formulas in twice the precision).
#[test]
fn zenith_chord_length_keeps_its_digits() {
    // β = 1.570796 (three f32 ulps below π/2), as the fuzzer wrote it.
    let (a, b) = (9.999_997_6e-5_f32, f32::from_bits(0x3fc9_0fd8));
    let d = Vec3::new(3.139_045_6e-7_f32, 3.745_069_5e-11, 1.0);
    let s32 = ParallelMap::new(Cap::from_angles(a, b).unwrap())
        .invert(d)
        .unwrap();
    let d64 = Vec3::new(d.x as f64, d.y as f64, d.z as f64);
    let s64 = ParallelMap::new(Cap::from_angles(a as f64, b as f64).unwrap())
        .invert(d64)
        .unwrap();
    for k in 0..2 {
        assert!((s32[k] as f64 - s64[k]).abs() <= 1e-6, "{s32:?} {s64:?}");
    }
}

/// fuzz f32_against_f64: a small cap on the horizon (α = 5.9e-6,
/// β = 4.3e-8, an ellipse + lune), the direction of its f32 sample at
/// (0.7408, 0.9961) past the tangency ray: in f32 the ray's angle and the
/// tangency ray's both rounded to the value next to π/2, the comparison of
/// the two said "not past", and the radial inverse's s was 0.325. The f64
/// inverse of the same direction (the same formulas in twice the
/// precision) gives 0.7408.
#[test]
fn radial_inverse_past_the_tangency_of_a_cap_on_the_horizon() {
    let (a, b) = (f32::from_bits(0x36c6_de33), f32::from_bits(0x3338_8000));
    let d = Vec3::new(1.0f32, 3.405_160_7e-6, 4.884_581_4e-6);
    let s32 = RadialMap::new(Cap::from_angles(a, b).unwrap())
        .invert(d)
        .unwrap();
    let d64 = Vec3::new(d.x as f64, d.y as f64, d.z as f64);
    let s64 = RadialMap::new(Cap::from_angles(a as f64, b as f64).unwrap())
        .invert(d64)
        .unwrap();
    for k in 0..2 {
        assert!((s32[k] as f64 - s64[k]).abs() <= 1e-4, "{s32:?} {s64:?}");
    }
}

#[test]
fn fitted_lune_inverse_holds_near_the_last_ray() {
    // fuzz f32_against_f64: the many-sample set-up's fitted inverse, with
    // its nodes in increasing order, put t = ½ + 2.4e-7 of this cap 2.3e-4
    // away in t (the Newton form's terms grew to 10³ near q = 1, and its
    // f32 coefficients lost the sum); Leja's order keeps them small.
    let (a, b) = (1.546_229_8f32, -1.352_951f32);
    let cap = Cap::<f32>::from_angles(a, b).unwrap();
    let exact = RadialMap::new(Cap::<f64>::from_angles(f64::from(a), f64::from(b)).unwrap());
    let map = RadialMap::for_many_samples(cap);
    for t in [0.5f32, 0.500_000_24, 0.501, 0.6] {
        let d = map.sample([0.032_425_404, t]).unwrap().direction;
        let [x, y, z] = projcap_testkit::to_f64(d);
        let st = exact.invert(Vec3::new(x, y, z)).unwrap();
        assert!((st[1] - f64::from(t)).abs() <= 1e-6, "t = {t}: {}", st[1]);
    }
}

/// `cap_from_angles` (session 17): sines within 4 ulps of unit length that
/// `from_sin_cos` keeps as they are, at α = π/2 and β = −π/2, give a lune
/// whose sin(α + β), from (sin α − sin β)(sin α + sin β)/sin(α − β), is far
/// above 1: 5.7e37 for (1.0000001, 4e-45, −1e-45, −0), where the tangent
/// form's w₀ = sin²(α + β)/(1 + cos(α + β)) overflowed and F was ∞, and
/// 3.8e7 for (1.0000004, 1.87e-14, −1, 0), where F was 1.5e15. The form now
/// takes a lune's own sines only (sin(α + β) ≤ 1, finite terms), and these
/// caps keep their former F (0 and 5.5e-28), at most π.
#[test]
fn inconsistent_sines_give_a_bounded_area() {
    for (sa, ca, sb, cb) in [
        (1.000_000_1f32, 4e-45, -1e-45, -0.0),
        (1.000_000_4, 1.873_138_5e-14, -1.0, 0.0),
    ] {
        let cap = Cap::<f32>::from_sin_cos(sa, ca, sb, cb).unwrap();
        let f = cap.projected_solid_angle();
        assert!(
            f.is_finite() && (0.0..=core::f32::consts::PI).contains(&f),
            "F = {f:?}"
        );
        for m in all_samplers(cap) {
            for u in [[0.0, 0.0], [0.5, 0.5], [1.0, 1.0]] {
                if let Some(s) = m.sample(u) {
                    assert!(s.direction.is_finite());
                    assert!(m.pdf(s.direction).is_finite());
                }
            }
        }
    }
}

/// A map equals its copy: a state with a NaN in it does not.
fn equals_itself<M: PartialEq + Copy + core::fmt::Debug>(map: M, what: &str) {
    let copy = map;
    assert!(map == copy, "{what}: {map:?}");
}

/// Every map of the cap, as each constructor builds it, equals itself, and
/// `AutoMap::from_angles_or_hidden` equals `AutoMap::new` of the cap.
fn maps_equal_themselves<T: Scalar>(alpha: T, beta: T) {
    let Ok(cap) = Cap::from_angles(alpha, beta) else {
        return;
    };
    let at = format!("α={alpha:?} β={beta:?}");
    let auto = projcap::AutoMap::new(cap);
    equals_itself(auto, &format!("AutoMap, {at}"));
    assert_eq!(
        projcap::AutoMap::from_angles_or_hidden(alpha, beta),
        auto,
        "AutoMap from the angles, {at}"
    );
    equals_itself(ParallelMap::new(cap), &format!("ParallelMap, {at}"));
    equals_itself(RadialMap::new(cap), &format!("RadialMap::new, {at}"));
    equals_itself(
        RadialMap::for_single_sample(cap),
        &format!("RadialMap::for_single_sample, {at}"),
    );
    equals_itself(
        RadialMap::for_many_samples(cap),
        &format!("RadialMap::for_many_samples, {at}"),
    );
}

#[test]
fn tiny_lunes_keep_no_nan_in_their_plans() {
    // fuzz cap_from_angles: an f64 lune of α = 2.07e-81 (F = 3.7e-245) had
    // `RadialMap::new`'s θ-chart model [NaN, NaN, NaN, 0] (its quarter's
    // area subnormal), so that the map was not equal to itself and
    // `from_angles_or_hidden` not equal to `new` of its cap.
    let (a0, b0) = (2.0743324776533e-81f64, -1.8150409179466375e-81);
    maps_equal_themselves(a0, b0);
    // Its ±2 % neighbourhood: within ±20 % a sixth of the caps had such a
    // model (1/A(quarter) overflowing, A about α⁴).
    for i in -20..=20 {
        for j in -20..=20 {
            maps_equal_themselves(a0 * (1.0 + i as f64 * 1e-3), b0 * (1.0 + j as f64 * 1e-3));
        }
    }
    // Every partially visible case down to the smallest caps with a normal
    // area, in both precisions.
    for k in 0..=200 {
        let t = k as f64 / 200.0;
        for frac in [-0.999, -0.9, -0.5, -0.1, -1e-3, 1e-3, 0.1, 0.5, 0.9, 0.999] {
            let a64 = 10f64.powf(-300.0 * (1.0 - t) - 1.0 * t);
            maps_equal_themselves(a64, a64 * frac);
            let a32 = 10f64.powf(-37.0 * (1.0 - t) - 1.0 * t) as f32;
            maps_equal_themselves(a32, a32 * frac as f32);
        }
    }
}

#[test]
fn cut_disk_maps_of_a_subnormal_elevation_sample_unit_directions() {
    // fuzz radial_map and inverse_maps: an f64 ellipse + lune of
    // α = 1.4907, β = 1.5e-323 had the ellipse part's κ = 2F/(a_x a_y)
    // overflow, so that t = 1.5e-323 gave k = ∞ and the direction
    // (0.0800, −0, 0), of length 0.08. Such a part now holds no sample.
    fn check_all<T: Scalar>(alpha: T, betas: &[T]) {
        for &beta in betas {
            let Some(m) = CutDiskMap::from_angles(alpha, beta) else {
                continue;
            };
            let tiny = T::MIN_POSITIVE * T::EPSILON;
            for u in [
                [tiny, tiny],
                [T::ZERO, T::ZERO],
                [T::HALF, tiny],
                [T::ONE, T::ONE],
                [T::HALF, T::HALF],
            ] {
                let d = m.sample(u).unwrap().direction;
                let len = (d.x * d.x + d.y * d.y + d.z * d.z).sqrt().to_f64();
                assert!(
                    (len - 1.0).abs() <= 8.0 * T::EPSILON.to_f64(),
                    "α={alpha:?} β={beta:?} u={u:?}: {d:?}"
                );
                assert!(
                    m.cap().contains_visible(d),
                    "α={alpha:?} β={beta:?} u={u:?}: {d:?}"
                );
            }
        }
    }
    let betas64: Vec<f64> = [1.5e-323, 5e-324, 1e-310, 2.2e-308, 1e-300]
        .into_iter()
        .collect();
    for alpha in [1.4907165140563332, 0.3, 1e-3] {
        check_all(alpha, &betas64);
    }
    let betas32 = [f32::from_bits(1), f32::from_bits(1000), 1e-38, 1e-30];
    for alpha in [1.4907165f32, 0.3, 1e-3] {
        check_all(alpha, &betas32);
    }
}

#[test]
fn cut_disk_inverse_near_the_zenith_keeps_x_e_minus_x() {
    // fuzz f32_against_f64: a fully visible f32 cap of α = 6.16e-3 at the
    // zenith (β = π/2) inverted a direction to an s 4.2e-4 from the f64
    // inverse's, beyond the target's bound of 3.4e-4: x_e − x was formed as
    // (1 − x) − (1 − x_e), whose rounding at 1 is large against
    // a_x = sin α where x_e and x are small. It is formed directly there
    // now. The f32 inverse of f32 samples against the f64 inverse of the
    // same directions, held to that target's bound: 4e-6 + 9 × what one
    // f32 ulp of a component moves the f64 inverse by + 16 ε / sin α.
    let mut worst = 0.0f64;
    for alpha in [1e-3f32, 6.159_142_6e-3, 0.05, 0.3] {
        // β = π/2 and the fuzz input's 1.570796 (3 ulps below it).
        for beta in [
            core::f32::consts::FRAC_PI_2,
            f32::from_bits(0x3fc9_0fd8),
            1.5,
            1.2,
        ] {
            let (Some(m32), Some(m64)) = (
                CutDiskMap::<f32>::from_angles(alpha, beta),
                CutDiskMap::<f64>::from_angles(alpha as f64, beta as f64),
            ) else {
                continue;
            };
            let floor = 16.0 * f32::EPSILON as f64 / (alpha as f64).sin();
            for i in 0..1600 {
                let u = [
                    (i % 40) as f32 / 39.0,
                    1e-4 + 0.9998 * (i / 40) as f32 / 39.0,
                ];
                let d = m32.sample(u).unwrap().direction;
                let d64 = Vec3::new(d.x as f64, d.y as f64, d.z as f64);
                let st64 = m64.invert(d64).unwrap();
                if !st64.iter().all(|&v| (1e-4..=1.0 - 1e-4).contains(&v)) {
                    continue;
                }
                let ulp = |v: f32| (f32::from_bits(v.abs().to_bits() + 1) - v.abs()) as f64;
                let mut res = [0.0f64; 2];
                for step in [
                    Vec3::new(ulp(d.x), 0.0, 0.0),
                    Vec3::new(0.0, ulp(d.y), 0.0),
                    Vec3::new(0.0, 0.0, ulp(d.z)),
                ] {
                    for moved in [d64 + step, d64 - step] {
                        let st = m64.invert(moved).unwrap();
                        res[0] = res[0].max((st[0] - st64[0]).abs());
                        res[1] = res[1].max((st[1] - st64[1]).abs());
                    }
                }
                let st32 = m32.invert(d).unwrap();
                for k in 0..2 {
                    let bound = 4e-6 + 9.0 * res[k] + floor;
                    worst = worst.max((st32[k] as f64 - st64[k]).abs() / bound);
                }
            }
        }
    }
    println!("worst error / bound {worst}");
    assert!(worst <= 1.0, "{worst}");
}

/// The float below a positive `t` in T's own precision.
fn float_below<T: Scalar>(t: T) -> T {
    if T::EPSILON.to_f64() > 1e-10 {
        T::from_f64(f32::from_bits((t.to_f64() as f32).to_bits() - 1) as f64)
    } else {
        T::from_f64(f64::from_bits(t.to_f64().to_bits() - 1))
    }
}

#[test]
fn cut_disk_chords_near_t_1_stay_inside_the_tangency_chord() {
    // fuzz inverse_maps: the f64 ellipse + lune of α = 0.741176, β 3.2e-11
    // below it, sampled at t = 1 − 3 ulps, gave x = 1 − 3.08e-11, 1.5e-12
    // left of the tangency chord's x_l = cos α / cos β, so 1.1e-12 off the
    // cap (the bound is 16 ε): its circle segment holds only 3.1e-16 F, and
    // τ = E / F rounded at 1 let the chord's 2b = 2F(1 − t) pass the
    // segment's own 2 seg(φ_x). Now 2b is bounded by it. Swept here: caps
    // whose segment is from a few ulps of F up, at the 80 top floats of t.
    fn sweep<T: Scalar>(alphas: &[f64]) -> usize {
        let mut outside = 0;
        for &alpha in alphas {
            for k in 0..40 {
                let beta = alpha * (1.0 - 10f64.powf(-0.3 * k as f64));
                let Some(m) = CutDiskMap::<T>::from_angles(T::from_f64(alpha), T::from_f64(beta))
                else {
                    continue;
                };
                let auto = projcap::AutoMap::new(*m.cap());
                let mut t = T::ONE;
                for _ in 0..80 {
                    for s in [T::ZERO, T::HALF, T::ONE] {
                        for d in [m.sample([s, t]), auto.sample([s, t])] {
                            let d = d.unwrap().direction;
                            let (_, ca) = m.cap().sin_cos_alpha();
                            let (sb, cb) = m.cap().sin_cos_beta();
                            let sines = (ca.to_f64(), sb.to_f64(), cb.to_f64());
                            let d64 = projcap_testkit::to_f64(d);
                            let eps = T::EPSILON.to_f64();
                            if projcap_testkit::check_direction(sines, d64, eps, true).is_err() {
                                outside += 1;
                            }
                        }
                    }
                    t = float_below(t);
                }
            }
        }
        outside
    }
    let alphas = [0.05, 0.741_176_470_588_235_3, 1.2, 1.5];
    assert_eq!(sweep::<f64>(&alphas), 0, "f64");
    assert_eq!(sweep::<f32>(&alphas), 0, "f32");
    // The fuzz input itself.
    let m =
        CutDiskMap::<f64>::from_angles(0.741_176_470_588_235_3, 0.741_176_470_556_278_2).unwrap();
    let d = m.sample([1.0, 0.999_999_999_999_999_7]).unwrap().direction;
    assert_in_cap(m.cap(), d);
}
