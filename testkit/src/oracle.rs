//! The §3 membership test in f64, and the projected area by integrating it:
//! ground truth that uses nothing of the crate's geometry.

/// Angular distance (radians) from `d` to the centre (cos β, 0, sin β) of
/// the cap, in f64 with the cancellation-free chord form 2 asin(|d − c|/2).
pub fn angle_to_centre(beta: f64, d: [f64; 3]) -> f64 {
    let c = [beta.cos(), 0.0, beta.sin()];
    let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    let e = [d[0] / n - c[0], d[1] / n - c[1], d[2] / n - c[2]];
    2.0 * ((e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt() / 2.0).asin()
}

/// Whether `d` is in the visible cap of aperture α and elevation β, up to an
/// angular slack `tol` (radians): within α + tol of the centre and
/// z ≥ −tol.
pub fn in_cap(alpha: f64, beta: f64, d: [f64; 3], tol: f64) -> bool {
    d[2] >= -tol && angle_to_centre(beta, d) <= alpha + tol
}

/// The contract every returned direction meets, judged from the cap's own
/// sines and cosines (so that it holds for any input, also one whose
/// angles are not representable): finite, unit length within 8 ε,
/// d · c ≥ cos α − 16 ε (3 roundings of 4 ε, with a margin for those of
/// sin β and cos β) and, for the projected maps, z ≥ 0. `Err` says which
/// part failed.
pub fn check_direction(
    (cos_a, sin_b, cos_b): (f64, f64, f64),
    d: [f64; 3],
    eps: f64,
    above_horizon: bool,
) -> Result<(), String> {
    let [x, y, z] = d;
    if !(x.is_finite() && y.is_finite() && z.is_finite()) {
        return Err(format!("direction {d:?} is not finite"));
    }
    let len = (x * x + y * y + z * z).sqrt();
    if (len - 1.0).abs() > 8.0 * eps {
        return Err(format!("length {len} of {d:?}"));
    }
    let dot = x * cos_b + z * sin_b;
    if dot < cos_a - 16.0 * eps {
        return Err(format!("outside the cap: {dot} < {cos_a} for {d:?}"));
    }
    if above_horizon && z < 0.0 {
        return Err(format!("below the horizon: {d:?}"));
    }
    Ok(())
}

/// The five-point Gauss–Legendre rule on [−1, 1]: (node, weight).
const GAUSS_LEGENDRE_5: [(f64, f64); 5] = [
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.0, 0.568_888_888_888_888_9),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

/// The §3 membership test of a point (x, y) of the tangent plane: inside
/// the unit disc, and its direction (x, y, sqrt(1 − x² − y²)) within α of
/// the centre (cos β, 0, sin β).
fn membership(alpha: f64, beta: f64) -> impl Fn(f64, f64) -> bool {
    let (ca, sb, cb) = (alpha.cos().max(0.0), beta.sin(), beta.cos());
    move |x: f64, y: f64| {
        let r2 = x * x + y * y;
        r2 <= 1.0 && x * cb + (1.0 - r2).max(0.0).sqrt() * sb >= ca
    }
}

/// The angle φ_l = atan2(y_l, x_l − x_e) of the ray from the ellipse
/// centre (x_e, 0) to the tangency point (x_l, y_l) = (cos α, P)/cos β,
/// P = sqrt(sin(α + β) sin(α − β)) (§3, §5): where a lune ends, and where
/// an ellipse + lune's rays change from the circle to the ellipse. `None`
/// unless the cap is partially visible (|β| < α).
pub fn tangency_ray_angle(alpha: f64, beta: f64) -> Option<f64> {
    let p2 = (alpha + beta).sin() * (alpha - beta).sin();
    let (ca, cb) = (alpha.cos(), beta.cos());
    (p2 > 0.0).then(|| (p2.sqrt() / cb).atan2(ca / cb - ca * cb))
}

/// The radial map's partial area A_r(θ) (§5) by the membership test: the
/// area of the upper half of the projected region between the rays from
/// the ellipse centre (x_e, 0), x_e = cos α cos β, at angles 0 and θ,
/// ½ ∫ Σ (r_out² − r_in²) dθ' over the stretches of each ray inside the
/// region (found by a scan of 2 000 steps and bisection of each crossing),
/// by composite Gauss–Legendre with the panels split at the tangency ray
/// φ_l = atan2(y_l, x_l − x_e) (§3, where the ray's end changes from circle
/// to ellipse). About 1e-10 relative on caps whose lune is not thin.
pub fn sector_area_by_membership(alpha: f64, beta: f64, theta: f64) -> f64 {
    let inside = membership(alpha, beta);
    let (ca, cb) = (alpha.cos(), beta.cos());
    let xe = ca * cb;
    let along = |t: f64| -> f64 {
        let (s, c) = t.sin_cos();
        let at = |r: f64| inside(xe + r * c, r * s);
        let edge = |mut a: f64, mut b: f64| {
            // a is on the side of `at(a)`; b on the other.
            let side = at(a);
            for _ in 0..64 {
                let m = 0.5 * (a + b);
                if at(m) == side {
                    a = m
                } else {
                    b = m
                }
            }
            0.5 * (a + b)
        };
        let (n, reach) = (2000, 2.0);
        let mut sum = 0.0;
        let mut start = if at(0.0) { Some(0.0) } else { None };
        let mut prev = 0.0;
        for k in 1..=n {
            let r = reach * k as f64 / n as f64;
            match (start, at(r)) {
                (None, true) => start = Some(edge(r, prev)),
                (Some(r0), false) => {
                    let r1 = edge(prev, r);
                    sum += r1 * r1 - r0 * r0;
                    start = None;
                }
                _ => {}
            }
            prev = r;
        }
        0.5 * sum
    };
    let phi_l = tangency_ray_angle(alpha, beta).unwrap_or(f64::INFINITY);
    let piece = |lo: f64, hi: f64| {
        let panels = 200;
        let h = (hi - lo) / panels as f64;
        let mut sum = 0.0;
        for k in 0..panels {
            let mid = lo + (k as f64 + 0.5) * h;
            for (x, w) in GAUSS_LEGENDRE_5 {
                sum += w * 0.5 * h * along(mid + 0.5 * h * x);
            }
        }
        sum
    };
    if theta > phi_l {
        piece(0.0, phi_l) + piece(phi_l, theta)
    } else {
        piece(0.0, theta)
    }
}

/// Projected area by direct numerical integration of the §3 membership test
/// in f64: F = 2 ∫ (x_max(y) − x_min(y)) dy, the chord ends found by
/// bisection on membership, integrated by composite Gauss–Legendre on a
/// y-grid refined towards the ends. Independent of the crate (and of the
/// closed forms); accurate to ~1e-9 relative on ordinary caps.
pub fn area_by_membership(alpha: f64, beta: f64) -> f64 {
    area_left_of(alpha, beta, f64::INFINITY)
}

/// Area of {region ∩ x ≤ c} by the same membership integration as
/// [`area_by_membership`] (for χ² bins of exactly known area).
pub fn area_left_of(alpha: f64, beta: f64, c: f64) -> f64 {
    let (sb, cb) = (beta.sin(), beta.cos());
    let inside = membership(alpha, beta);
    let chord = |y: f64| -> f64 {
        let rho = (1.0 - y * y).max(0.0).sqrt();
        let x_in = if sb >= 0.0 {
            rho * cb * (1.0 - 1e-12)
        } else {
            rho * (1.0 - 1e-15)
        };
        if !inside(x_in, y) {
            return 0.0;
        }
        let edge = |mut a: f64, mut b: f64| {
            for _ in 0..80 {
                let m = 0.5 * (a + b);
                if inside(m, y) {
                    a = m
                } else {
                    b = m
                }
            }
            a
        };
        let (lo, hi) = (edge(x_in, -rho), edge(x_in, rho));
        (hi.min(c) - lo).max(0.0)
    };
    let ymax = alpha.sin();
    let n_panels = 400;
    let mut sum = 0.0;
    let h = std::f64::consts::FRAC_PI_2 / n_panels as f64;
    for k in 0..n_panels {
        let mid = (k as f64 + 0.5) * h;
        for (x, w) in GAUSS_LEGENDRE_5 {
            let phi = mid + 0.5 * h * x;
            let y = ymax * phi.sin();
            sum += w * 0.5 * h * chord(y) * ymax * phi.cos();
        }
    }
    2.0 * sum
}

/// r(v) = 2v − asin v − v·sqrt(1 − v²) − v³/3, the rest of the unit circle's
/// gap to its tangent beyond its cubic (docs/math.md §12), by its power
/// series summed in f64 to convergence, independent of the crate's fits:
/// r = Σ_{k≥2} (−aₖ − bₖ) v^(2k+1), with aₖ = (2k)!/(4ᵏ (k!)² (2k+1)) the
/// series of asin and bₖ = (−1)ᵏ C(½, k) that of sqrt(1 − v²). For
/// 0 ≤ v < 1 (it converges like v^(2k) k^(−3/2): slowly near 1).
pub fn tangent_gap_rest_series(v: f64) -> f64 {
    let u = v * v;
    // (2k)!/(4ᵏ (k!)²) and (½ choose k)(−1)ᵏ, each from its k − 1.
    let (mut a, mut b, mut pow, mut sum) = (1.0f64, 1.0f64, v, 0.0f64);
    for k in 1..4000u32 {
        let kf = f64::from(k);
        a *= (2.0 * kf - 1.0) / (2.0 * kf);
        b *= (kf - 1.5) / kf;
        pow *= u;
        let term = (-a / (2.0 * kf + 1.0) - b) * pow;
        if k >= 2 {
            sum += term;
            if term.abs() < 1e-19 * sum.abs() {
                break;
            }
        }
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The oracle's own checks, from values known in closed form: the area
    /// of a full cap is π sin²α sin β, of a cap at β = 0 α − sin α cos α
    /// (§3), and the centre is in its cap while a point 2α away is not.
    #[test]
    fn oracle_agrees_with_closed_forms() {
        for (a, b) in [(0.3f64, 0.5f64), (1.0, 1.2), (0.05, 0.9)] {
            let f = std::f64::consts::PI * a.sin().powi(2) * b.sin();
            assert!((area_by_membership(a, b) / f - 1.0).abs() < 1e-8, "{a} {b}");
        }
        // The radial partial area of a full cap: the ellipse's sector,
        // ½ a_x a_y atan2(sin β sin θ, cos θ) (§5).
        for (a, b, t) in [(0.3f64, 0.5f64, 0.7f64), (0.6, 1.0, 2.5)] {
            let want = 0.5 * a.sin().powi(2) * b.sin() * (b.sin() * t.sin()).atan2(t.cos());
            let got = sector_area_by_membership(a, b, t);
            assert!((got / want - 1.0).abs() < 1e-9, "{a} {b} {t}: {got} {want}");
        }
        let a = 1.0f64;
        let f0 = a - a.sin() * a.cos();
        assert!((area_by_membership(a, 0.0) / f0 - 1.0).abs() < 1e-8);
        let b = 0.4f64;
        assert!(in_cap(0.2, b, [b.cos(), 0.0, b.sin()], 0.0));
        let far = [(b + 0.4).cos(), 0.0, (b + 0.4).sin()];
        assert!(!in_cap(0.2, b, far, 1e-6));
        let (ca, sb, cb) = (0.2f64.cos(), b.sin(), b.cos());
        assert!(check_direction((ca, sb, cb), [b.cos(), 0.0, b.sin()], 1e-16, true).is_ok());
        assert!(check_direction((ca, sb, cb), far, 1e-16, true).is_err());
    }
}
