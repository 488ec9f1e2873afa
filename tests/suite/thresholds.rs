//! Both sides of every switching threshold agree (§9): where an
//! evaluation changes method at a threshold, the results just below and just
//! above it must differ only by the change of the input.

use approx::assert_relative_eq;
use projcap::internals::x_minus_sin;
use projcap::{Cap, LuneMethod, ParallelMap, RadialMap, Sampler, Scalar, Visibility};

#[test]
fn x_minus_sin_series_and_direct_forms_meet_at_one() {
    // Series below 1, direct difference from 1 on; the two sides must agree
    // to the precision of the direct form (≈ 6 ε relative).
    let below = x_minus_sin(1.0f64 - 1e-12);
    let above = x_minus_sin(1.0f64 + 1e-12);
    let slope = 1.0 - 1.0f64.cos();
    assert_relative_eq!(above - below, 2e-12 * slope, max_relative = 1e-2);
    let (b32, a32) = (x_minus_sin(1.0f32.next_down()), x_minus_sin(1.0f32));
    assert_relative_eq!(b32, a32, max_relative = 8.0 * f32::EPSILON);
    assert_relative_eq!(
        a32 as f64,
        x_minus_sin(1.0f64),
        max_relative = 8.0 * f32::EPSILON as f64
    );
}

/// The β at which the lune evaluation switches method, by bisection on
/// β ∈ [−α, 0] (thin → thick).
fn switch_points<T: Scalar>(alpha: T) -> Vec<(T, T, LuneMethod, LuneMethod)> {
    let n = 400;
    let mut out = Vec::new();
    let method = |b: T| Cap::from_angles(alpha, b).unwrap().lune_method();
    let mut prev_b = -alpha * T::from_f64(1.0 - 1e-6);
    let mut prev = method(prev_b);
    for k in 1..n {
        let b = -alpha * T::from_f64(1.0 - k as f64 / n as f64);
        let m = method(b);
        if m != prev {
            // Bisect between prev_b and b.
            let (mut lo, mut hi) = (prev_b, b);
            for _ in 0..80 {
                let mid = (lo + hi) * T::HALF;
                if mid == lo || mid == hi {
                    break;
                }
                if method(mid) == prev {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            out.push((lo, hi, prev, m));
            prev = m;
        }
        prev_b = b;
    }
    out
}

fn check_lune_switches<T: Scalar>(tol: f64) -> usize {
    let mut count = 0;
    for a in [0.001f64, 0.05, 0.3, 0.8, 1.2, 1.5, 1.565] {
        let alpha = T::from_f64(a);
        let a = alpha;
        for (lo, hi, m0, m1) in switch_points(alpha) {
            let c0 = Cap::from_angles(alpha, lo).unwrap();
            let c1 = Cap::from_angles(alpha, hi).unwrap();
            assert_eq!(c0.visibility(), Visibility::Lune);
            let (f0, f1) = (
                c0.projected_solid_angle().to_f64(),
                c1.projected_solid_angle().to_f64(),
            );
            // No jump: the step from lo to hi must match the slope of F seen
            // on either side (one-sided differences over a wider step, each
            // within one method), F(hi) − F(lo) ≈ F'·(hi − lo).
            let f_at = |b: T| {
                Cap::from_angles(alpha, b)
                    .unwrap()
                    .projected_solid_angle()
                    .to_f64()
            };
            let h = T::from_f64(1e-4) * (alpha + lo);
            let slope_left = (f0 - f_at(lo - h)) / h.to_f64();
            let slope_right = (f_at(hi + h) - f1) / h.to_f64();
            let step = (hi - lo).to_f64();
            let jump = (f1 - f0) - 0.5 * (slope_left + slope_right) * step;
            assert!(
                jump.abs() <= tol * f0.max(f1),
                "{} α={a:?}: {m0:?}→{m1:?} jump {jump:e} of F {f0:e}",
                T::NAME
            );
            // And each side against the same input in f64 (accurate to 1e-13
            // by the area tests; a real check for T = f32).
            for (b, f) in [(lo, f0), (hi, f1)] {
                let reference = Cap::<f64>::from_angles(a.to_f64(), b.to_f64())
                    .unwrap()
                    .projected_solid_angle();
                assert_relative_eq!(f, reference, max_relative = tol.max(1e-13));
            }
            // The maps' partial areas switch with F: samples agree too.
            for u in [[0.3, 0.2], [0.7, 0.9], [0.5, 0.5]] {
                let u = [T::from_f64(u[0]), T::from_f64(u[1])];
                for (m0s, m1s) in [
                    (
                        Box::new(ParallelMap::new(c0)) as Box<dyn Sampler<T>>,
                        Box::new(ParallelMap::new(c1)) as Box<dyn Sampler<T>>,
                    ),
                    (Box::new(RadialMap::new(c0)), Box::new(RadialMap::new(c1))),
                ] {
                    let d0 = m0s.sample(u).unwrap().direction;
                    let d1 = m1s.sample(u).unwrap().direction;
                    let dist = (d0 - d1).length().to_f64();
                    assert!(
                        dist <= tol * 100.0 * a.to_f64(),
                        "α={a:?}: {m0:?}→{m1:?} samples differ by {dist:e}"
                    );
                }
            }
            count += 1;
        }
    }
    count
}

#[test]
fn lune_methods_agree_across_their_thresholds_f64() {
    let n = check_lune_switches::<f64>(1e-12);
    assert!(n >= 5, "only {n} switches found");
}

#[test]
fn lune_methods_agree_across_their_thresholds_f32() {
    let n = check_lune_switches::<f32>(2e-5);
    assert!(n >= 5, "only {n} switches found");
}

/// The t (to 60 halvings) at which `below(t)` turns false, as a bracket.
fn bisect_t(mut lo: f64, mut hi: f64, below: impl Fn(f64) -> bool) -> (f64, f64) {
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if below(mid) {
            lo = mid
        } else {
            hi = mid
        }
    }
    (lo, hi)
}

/// Samples at s = ½ and the two ends of a tiny t bracket are neighbours.
fn assert_seamless(m: &dyn Sampler<f64>, lo: f64, hi: f64, a: f64, b: f64) {
    let d0 = m.sample([0.5, lo]).unwrap().direction;
    let d1 = m.sample([0.5, hi]).unwrap().direction;
    assert!((d0 - d1).length() < 1e-9 * a, "α={a} β={b}");
}

#[test]
fn radial_chart_switch_at_a_quarter_turn_is_seamless() {
    // The radial lune part is solved in θ up to π/4 and in π/2 − θ beyond:
    // t just below and above the switch give neighbouring samples.
    for (a, b) in [
        (0.3f64, -0.1f64),
        (0.00465, -0.002),
        (1.2, 0.3),
        (0.8, -0.79),
    ] {
        let cap = Cap::<f64>::from_angles(a, b).unwrap();
        let m = RadialMap::new(cap);
        let quarter = core::f64::consts::FRAC_PI_4;
        // Find t with θ = π/4 by bisection on the sampled ray angle.
        let theta = |t: f64| {
            let d = m.sample([0.5, t]).unwrap().direction;
            d.y.atan2(d.x - cap.ellipse().centre_x)
        };
        if theta(1.0 - 1e-9).is_nan() || theta(1.0 - 1e-9) <= quarter {
            continue;
        }
        let (lo, hi) = bisect_t(0.5, 1.0 - 1e-9, |t| theta(t) < quarter);
        assert_seamless(&m, lo, hi, a, b);
    }
}

#[test]
fn parallel_ellipse_and_lune_pieces_meet_at_the_tangency_height() {
    // Below A(φ_u) the parallel map solves on the lune piece, above it on the
    // ellipse piece: the two must meet.
    for (a, b) in [(0.3f64, 0.1f64), (1.0, 0.5), (0.00465, 0.002), (1.5, 1.0)] {
        let cap = Cap::<f64>::from_angles(a, b).unwrap();
        let m = ParallelMap::new(cap);
        let (_, y_l) = cap.tangency().unwrap();
        let (lo, hi) = bisect_t(0.5, 1.0, |t| m.sample([0.5, t]).unwrap().direction.y < y_l);
        assert_seamless(&m, lo, hi, a, b);
    }
}

/// Each lune gets the method its conditioning asks for (§9): the closed
/// difference where its condition number is within the precision's limit
/// C (4 in f32, 64 in f64); else the tangent form where its condition
/// number at the tip, Σ|terms| / A(φ_u), is within the same C; else the
/// regrouped form where its own is within 4, else quadrature. The truth is
/// the tests' ratios written out in f64: §3's segments,
/// seg(φ) = φ − sin φ cos φ of φ_x and φ_u, with d = seg(φ_u) − seg(φ_x) as
/// a plain difference, and the tangent form's four terms with the gap's rest
/// r(v) = g(v) − v³/3 by its power series (`gap_rest`); lunes within 2 % of
/// any limit are left out, where the crate's own rounding decides.
fn check_lune_method_choice<T: Scalar>(limit: f64) -> [usize; 4] {
    let seg = |phi: f64| phi - phi.sin() * phi.cos();
    let r = (limit - 1.0) / (limit + 1.0);
    let mut seen = [0; 4];
    for i in 0..120 {
        let alpha = T::from_f64(0.02 + 1.55 * i as f64 / 119.0);
        for k in 0..160 {
            let thin = 10f64.powf(-7.0 * k as f64 / 159.0);
            let beta = -alpha * T::from_f64(1.0 - thin);
            let Ok(cap) = Cap::from_angles(alpha, beta) else {
                continue;
            };
            if cap.visibility() != Visibility::Lune {
                continue;
            }
            let (a, b) = (alpha.to_f64(), beta.to_f64());
            let (sa, ca, sb) = (a.sin(), a.cos(), b.sin().abs());
            let p = ((a + b).sin() * (a - b).sin()).sqrt();
            let (phi_x, phi_u) = (p.atan2(ca), p.atan2(ca * sb));
            let (seg_x, seg_u) = (seg(phi_x), seg(phi_u));
            let subtracted = sa * sa * sb * seg_u;
            let kept = (1.0 - sa * sa * sb) * seg_u;
            let d = seg_u - seg_x;
            let closed = subtracted / (r * seg_x);
            let regrouped = d / (0.6 * kept);
            let tangent = tangent_condition(a, b, phi_u) / limit;
            let want = if closed < 0.98 {
                LuneMethod::Closed
            } else if closed > 1.02 && tangent < 0.98 {
                LuneMethod::Tangent
            } else if closed > 1.02 && tangent > 1.02 && regrouped < 0.98 {
                LuneMethod::Regrouped
            } else if closed > 1.02 && tangent > 1.02 && regrouped > 1.02 {
                LuneMethod::Quadrature
            } else {
                continue;
            };
            assert_eq!(
                cap.lune_method(),
                want,
                "{} α = {a}, β = {b}: closed ratio {closed}, tangent ratio {tangent}, \
                 regrouped ratio {regrouped}",
                T::NAME
            );
            seen[match want {
                LuneMethod::Closed => 0,
                LuneMethod::Tangent => 1,
                LuneMethod::Regrouped => 2,
                _ => 3,
            }] += 1;
        }
    }
    seen
}

/// r(v) = 2v − asin v − v sqrt(1 − v²) − v³/3 by its power series (the
/// testkit's) for v < 0.9; at and above, the closed form (which loses at
/// most a few digits there).
fn gap_rest(v: f64) -> f64 {
    if v >= 0.9 {
        return 2.0 * v - v.asin() - v * (1.0 - v * v).sqrt() - v * v * v / 3.0;
    }
    projcap_testkit::oracle::tangent_gap_rest_series(v)
}

/// The tangent form's condition number at the tip of the lune (α, β),
/// Σ|terms| / A(φ_u) (§9), in f64 from the angles.
fn tangent_condition(a: f64, b: f64, phi_u: f64) -> f64 {
    let (sa, sb) = (a.sin(), b.sin().abs());
    let (su, y) = (phi_u.sin(), a.sin() * phi_u.sin());
    let w0 = 2.0 * ((a + b) * 0.5).sin().powi(2);
    let k = (a + b).sin() * (a - b).sin() / (sa + sb);
    let t1 = w0 * y;
    let t2 = 0.5 * sa * sa * k * (su * su * su / 3.0 + gap_rest(su));
    let t3 = 0.5 * sa * sa * sa * gap_rest(su);
    let t4 = 0.5 * gap_rest(y);
    (t1 + t2 + t3 + t4) / (t1 - t2 + t3 - t4)
}

#[test]
fn lunes_take_the_method_their_conditioning_asks_for() {
    for (name, seen) in [
        ("f32", check_lune_method_choice::<f32>(4.0)),
        ("f64", check_lune_method_choice::<f64>(64.0)),
    ] {
        std::println!("{name}: closed, tangent, regrouped, quadrature {seen:?}");
        assert!(
            seen.iter().all(|&n| n >= 50),
            "{name}: too few of a method: {seen:?}"
        );
    }
}
