//! Every sampler at the edges of its cases (§9): caps whose β is a relative
//! 10⁻ᵏ from α, from −α and from 0, or 10⁻ᵏ below π/2, over α from 10⁻⁴
//! to π/2, sampled by `sample_batch` (which `sample` matches bit for bit,
//! `maps.rs`) at the unit square's edges, the floats next to them and
//! next to ½, and a grid. Each direction is held to the fuzz targets'
//! contract, judged in f64 by the testkit's membership test (unit length,
//! inside the cap within 16 ε, above the horizon); its density finite and
//! non-negative; its inverse in the unit square. So is the inverse of
//! directions no sampler returns (the cap's boundary circle, the horizon,
//! the zenith, each also off unit length), `None` only for a hidden cap.
//! In f32, f64 and (with `micromath`) `FastF32`.
//!
//! Such a grid found the cut-disk map's chords past the tangency (the fuzz
//! crash `cut_disk_chords_near_t_1_stay_inside_the_tangency_chord`).
//!
//! The same caps in f32 are then judged by the fuzz target
//! `f32_against_f64`'s differential check (the testkit's
//! `f32_against_f64`): every f32 map by its own map in f64. That found the
//! cut-disk inverse's 1 + ξ cancelling near the ellipse's right end where
//! β is near α (1.2 times its bound at α = 0.70, β 7e-6 below it).

use super::maps::maps;
use projcap::{Cap, Sampler, Scalar, Visibility};

/// The float next to a non-negative `t`, up or down, in T's precision.
fn next<T: Scalar>(t: T, up: bool) -> T {
    let step = |bits: u64| if up { bits + 1 } else { bits - 1 };
    if T::EPSILON.to_f64() > 1e-10 {
        let bits = (t.to_f64() as f32).to_bits();
        T::from_f64(f32::from_bits(step(u64::from(bits)) as u32) as f64)
    } else {
        T::from_f64(f64::from_bits(step(t.to_f64().to_bits())))
    }
}

/// (α, β) at the case boundaries.
fn boundary_caps() -> Vec<(f64, f64)> {
    let half_pi = core::f64::consts::FRAC_PI_2;
    let mut caps = Vec::new();
    for ka in 0..=24 {
        let alpha = (1e-4 * 15_708f64.powf(f64::from(ka) / 24.0)).min(half_pi);
        for k in 0..=16 {
            let e = 10f64.powi(-k);
            for beta in [
                alpha * (1.0 - e),
                alpha * (1.0 + e),
                -alpha * (1.0 - e),
                e * alpha,
                -e * alpha,
                half_pi - e,
                0.0,
            ] {
                if beta.abs() <= half_pi {
                    caps.push((alpha, beta));
                }
            }
        }
    }
    caps
}

/// The coordinates of s and t: the ends, the floats next to them and to
/// ½, and a grid.
fn coordinates<T: Scalar>() -> Vec<T> {
    let mut v = vec![
        T::ZERO,
        T::HALF,
        T::ONE,
        next(T::HALF, false),
        next(T::HALF, true),
    ];
    v.extend([1e-30, 1e-7, 0.3, 0.7].map(T::from_f64));
    // The differential check's edge of the interior, [1e-4, 1 − 1e-4].
    v.extend([1e-4, 2e-4, 1e-3, 0.999, 0.9998, 0.9999].map(T::from_f64));
    let (mut low, mut high) = (T::ZERO, T::ONE);
    for _ in 0..6 {
        low = next(low, true);
        high = next(high, false);
        v.extend([low, high]);
    }
    v.extend((1..8).map(|i| T::from_f64(f64::from(i) / 8.0)));
    v
}

/// Directions that no sampler returns, for the inverses: 32 points of the
/// cap's boundary circle (z taken as |z|), 32 of the horizon, the zenith,
/// and each of them scaled by 2 and by ½.
fn other_directions(alpha: f64, beta: f64) -> Vec<[f64; 3]> {
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    let mut v = vec![[0.0, 0.0, 1.0]];
    for i in 0..32 {
        let th = core::f64::consts::TAU * f64::from(i) / 32.0;
        let (st, ct) = th.sin_cos();
        // c cos α + sin α (cos θ u + sin θ v), u = (−sin β, 0, cos β).
        let p = [
            ca * cb - sa * ct * sb,
            sa * st,
            (ca * sb + sa * ct * cb).abs(),
        ];
        v.push(p);
        v.push([ct, st, 0.0]);
    }
    let scaled: Vec<[f64; 3]> = v
        .iter()
        .flat_map(|d| [d.map(|c| 2.0 * c), d.map(|c| 0.5 * c)])
        .collect();
    v.extend(scaled);
    v
}

/// The number of samples that break the contract, the first few printed.
fn broken<T: Scalar>(what: &str) -> usize {
    let mut bad = 0;
    let coords = coordinates::<T>();
    let us: Vec<[T; 2]> = coords
        .iter()
        .flat_map(|&s| coords.iter().map(move |&t| [s, t]))
        .collect();
    let mut report = |msg: String| {
        if bad < 10 {
            eprintln!("{what}: {msg}");
        }
        bad += 1;
    };
    for (alpha, beta) in boundary_caps() {
        let Ok(cap) = Cap::<T>::from_angles(T::from_f64(alpha), T::from_f64(beta)) else {
            continue;
        };
        let (_, ca) = cap.sin_cos_alpha();
        let (sb, cb) = cap.sin_cos_beta();
        let sines = (ca.to_f64(), sb.to_f64(), cb.to_f64());
        let eps = T::EPSILON.to_f64();
        for (name, m) in &maps(cap) {
            let projected = *name != "cone";
            let mut out = vec![None; us.len()];
            m.sample_batch(&us, &mut out);
            for (u, o) in us.iter().zip(&out) {
                let at = || format!("{name} α={alpha:e} β={beta:e} u={u:?}");
                let Some(sample) = o else {
                    continue;
                };
                let d = sample.direction;
                let d64 = projcap_testkit::to_f64(d);
                if let Err(e) = projcap_testkit::check_direction(sines, d64, eps, projected) {
                    report(format!("{}: {e}", at()));
                }
                let pdf = m.pdf(d);
                if !(pdf.is_finite() && pdf >= T::ZERO) {
                    report(format!("{}: pdf {pdf:?}", at()));
                }
                if projected {
                    match m.invert(d) {
                        Some(st) if st.iter().all(|&v| v >= T::ZERO && v <= T::ONE) => {}
                        other => report(format!("{}: inverse {other:?}", at())),
                    }
                }
            }
            // Directions that are no sample: the cap's boundary circle (its
            // upper half mirrored above the horizon), the horizon, the
            // zenith, and each scaled off unit length. The inverse is in
            // the square (or `None` for a hidden cap), the density finite.
            for d in other_directions(alpha, beta) {
                let d = projcap::Vec3::new(T::from_f64(d[0]), T::from_f64(d[1]), T::from_f64(d[2]));
                let pdf = m.pdf(d);
                if !(pdf.is_finite() && pdf >= T::ZERO) {
                    report(format!(
                        "{name} α={alpha:e} β={beta:e} d={d:?}: pdf {pdf:?}"
                    ));
                }
                match m.invert(d) {
                    Some(st) if st.iter().all(|&v| v >= T::ZERO && v <= T::ONE) => {}
                    None if projected && cap.visibility() == Visibility::Hidden => {}
                    other => report(format!(
                        "{name} α={alpha:e} β={beta:e} d={d:?}: inverse {other:?}"
                    )),
                }
            }
        }
    }
    bad
}

#[test]
fn every_sampler_keeps_its_contract_at_the_case_boundaries() {
    assert_eq!(broken::<f32>("f32"), 0, "f32");
    assert_eq!(broken::<f64>("f64"), 0, "f64");
    // The firmware's type (README), whose sine, cosine and arctangent are
    // micromath's polynomials: the same contract.
    #[cfg(feature = "micromath")]
    assert_eq!(broken::<projcap::FastF32>("FastF32"), 0, "FastF32");
}

/// The map of a name for the cap, from `maps.rs`'s list (`None` for the
/// cut-disk map of a lune).
fn named<T: Scalar>(cap: Cap<T>, name: &str) -> Option<Box<dyn Sampler<T>>> {
    maps(cap)
        .into_iter()
        .find(|(n, _)| *n == name)
        .map(|(_, m)| m)
}

#[test]
fn f32_maps_agree_with_f64_at_the_case_boundaries() {
    let coords = coordinates::<f32>();
    let (mut judged, mut worst, mut broken) = (0usize, 0.0f64, Vec::new());
    for (alpha, beta) in boundary_caps() {
        let (a, b) = (alpha as f32, beta as f32);
        let (Ok(c32), Ok(c64)) = (
            Cap::<f32>::from_angles(a, b),
            Cap::<f64>::from_angles(f64::from(a), f64::from(b)),
        ) else {
            continue;
        };
        if c32.visibility() == Visibility::Hidden {
            continue;
        }
        let (sa, ca) = c32.sin_cos_alpha();
        let (sb, cb) = c32.sin_cos_beta();
        let rounded = Cap::<f64>::from_sin_cos(sa.into(), ca.into(), sb.into(), cb.into())
            .ok()
            .filter(|c| c.visibility() == c32.visibility());
        let sin_alpha = c64.sin_cos_alpha().0;
        for name in [
            "parallel",
            "radial",
            "radial-single",
            "radial-many",
            "cut-disk",
            "auto",
        ] {
            let kind = if name.starts_with("radial") {
                "radial"
            } else {
                name
            };
            let (Some(m32), Some(m64)) = (named(c32, name), named(c64, kind)) else {
                continue;
            };
            let m64_rounded = rounded.and_then(|c| named(c, kind));
            for &s in &coords {
                for &t in &coords {
                    match projcap_testkit::f32_against_f64(
                        m32.as_ref(),
                        m64.as_ref(),
                        m64_rounded.as_deref(),
                        sin_alpha,
                        [s, t],
                    ) {
                        Ok(r) => worst = worst.max(r),
                        Err(e) => broken.push(format!("{name} α={a:e} β={b:e}: {e}")),
                    }
                    judged += 1;
                }
            }
        }
    }
    assert!(judged > 1_000_000, "{judged} points");
    assert!(
        broken.is_empty(),
        "{} of {judged}: {:?}",
        broken.len(),
        &broken[..broken.len().min(5)]
    );
    eprintln!("{judged} points, the worst at {worst:.2} of its bound");
}
