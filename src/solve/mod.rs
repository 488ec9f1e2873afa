//! Inverting a monotone partial area (MATH.md §6).
//!
//! *Method.* Safeguarded Newton iteration on G(x) = g for a non-decreasing G
//! with known derivative G' ≥ 0 on a bracket [lo, hi] with G(lo) ≤ g ≤ G(hi):
//! each evaluation narrows the bracket by the sign of G(x) − g; the Newton
//! step is taken when it is finite and stays strictly inside the bracket,
//! otherwise the bracket is bisected. This converges quadratically from a good
//! first guess, and at worst like bisection near the ends where G' → 0.
//!
//! Where G'' is known as well ([`solve_monotone_curved_with`]), the step is
//! Halley's (cubic convergence from the same guess).
//!
//! *Stopping rule.* Stop when G(x) = g exactly (or, for the crate's
//! samplers, within the rounding floor of G: a few ulps of the whole area),
//! when the accepted step is at
//! most a few ulps of x (4 ε |x|), when
//! the bracket has shrunk to that size, when a Halley step δ is short against
//! the distance L to the bracket's ends and the estimate of the error it
//! leaves, (K² + 4/L²)|δ|³ with K = |G''/(2G')| at the iterate, is below that
//! tolerance, or when two successive Newton steps
//! δₙ₋₁, δₙ shrink superlinearly (|δₙ| ≤ |δₙ₋₁|/64, with δₙ₋₁ short
//! against the distance to the bracket's ends) and predict an error |δₙ|³/|δₙ₋₁|² of the
//! new iterate below that tolerance (quadratic convergence makes the last
//! confirming evaluation unnecessary).
//!
//! *Bound.* At most [`Scalar::MAX_ROOT_ITERATIONS`] evaluations of G (or
//! fewer, with [`RootOptions`]), fixed at compile time (48 for f32, 96 for f64: more than bisection alone needs
//! to reach the tolerance from any bracket of the crate).
//!
//! *Fallback.* When the budget is spent, the current iterate (always inside
//! the bracket) is returned and [`Root::converged`] is `false`. The result is a
//! pure function of the input: same input, same output, on every platform
//! (with the default libm backend).
//!
//! *Special cases.* A NaN target, a NaN guess or NaN values of G never leave
//! the bracket: comparisons with NaN fall through to bisection, and a NaN
//! guess is replaced by the bracket's midpoint.

use crate::Scalar;

/// The result of a root search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root<T> {
    /// The solution, always in the initial bracket.
    pub x: T,
    /// Evaluations of G used (≤ [`Scalar::MAX_ROOT_ITERATIONS`]).
    pub iterations: u32,
    /// `false` when the iteration budget ran out before the tolerance was met
    /// (the deterministic fallback of §6 was taken).
    pub converged: bool,
}

/// Knobs of the root finder, for trading accuracy for speed (opt-in: the
/// default is the exact mode, and the lab charts what each setting costs
/// in accuracy).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct RootOptions {
    /// Most evaluations of G; values above [`Scalar::MAX_ROOT_ITERATIONS`]
    /// are clamped to it, 0 returns the first guess unrefined. A sampler's
    /// closed forms that make no evaluation (the f32 ellipse slice on hosts
    /// with f64 hardware, `special::x_plus_sin_root`) are used at any budget.
    pub max_iterations: u32,
    /// Relative tolerance on x, in units of ε (default 4).
    pub tolerance_ulps: u32,
}

impl RootOptions {
    /// The residual below which a sampler's search stops: the tolerance in
    /// ulps of `whole`, the total of the area being inverted (see
    /// `solve_monotone_to_floor`).
    #[inline]
    pub(crate) fn floor<T: Scalar>(&self, whole: T) -> T {
        T::from_f64(self.tolerance_ulps.max(1) as f64) * T::EPSILON * whole.abs()
    }
}

impl Default for RootOptions {
    /// The exact mode: the full iteration bound and a 4-ulp tolerance.
    fn default() -> Self {
        Self {
            max_iterations: u32::MAX,
            tolerance_ulps: 4,
        }
    }
}

/// Solves G(x) = `target` for x in [`lo`, `hi`], where `g(x)` returns
/// (G(x), G'(x)) for a non-decreasing G, starting from `guess`, with the
/// default (exact) [`RootOptions`].
///
/// See the module documentation for the method, the stopping rule and the
/// bounds.
pub fn solve_monotone<T: Scalar, G: FnMut(T) -> (T, T)>(
    g: G,
    target: T,
    lo: T,
    hi: T,
    guess: T,
) -> Root<T> {
    solve_monotone_with(RootOptions::default(), g, target, lo, hi, guess)
}

/// [`solve_monotone`] with explicit [`RootOptions`].
pub fn solve_monotone_with<T: Scalar, G: FnMut(T) -> (T, T)>(
    options: RootOptions,
    mut g: G,
    target: T,
    lo: T,
    hi: T,
    guess: T,
) -> Root<T> {
    solve_monotone_curved_with(
        options,
        |x| {
            let (v, d) = g(x);
            (v, d, None)
        },
        target,
        lo,
        hi,
        guess,
    )
}

/// [`solve_monotone_with`] for a G whose second derivative is known too:
/// `g(x)` returns (G(x), G'(x), G''(x) or `None`). Where G'' is given, the
/// step is Halley's, x − (r/G') / (1 − r G''/(2G'²)) with r = G(x) − target
/// (cubic convergence; Newton's where the correction exceeds ½), and a
/// single step is accepted when the estimate of the error left after it,
/// (K² + 4/L²) |δ|³ with K = |G''/(2G')| and L the distance to the bracket's
/// ends, is below the tolerance (see the module documentation).
pub fn solve_monotone_curved_with<T: Scalar, G: FnMut(T) -> (T, T, Option<T>)>(
    options: RootOptions,
    g: G,
    target: T,
    lo: T,
    hi: T,
    guess: T,
) -> Root<T> {
    solve_monotone_to_floor(options, g, target, lo, hi, guess, T::ZERO)
}

/// [`solve_monotone_curved_with`] that also stops when the residual
/// |G(x) − target| is at most `floor`: the caller's bound on the rounding
/// error of its G (a partial area known to a few ulps of the whole area),
/// below which a Newton step would only follow noise and the bracket would
/// shrink by bisection alone. A sampler passes a few ulps of the total
/// area, so that the stop costs at most that fraction of t.
pub(crate) fn solve_monotone_to_floor<T: Scalar, G: FnMut(T) -> (T, T, Option<T>)>(
    options: RootOptions,
    mut g: G,
    target: T,
    lo: T,
    hi: T,
    guess: T,
    floor: T,
) -> Root<T> {
    let mut lo = lo;
    let mut hi = hi.max(lo);
    let (lo0, hi0) = (lo, hi);
    let budget = options.max_iterations.min(T::MAX_ROOT_ITERATIONS);
    let tol = T::from_f64(options.tolerance_ulps.max(1) as f64) * T::EPSILON;
    let mut x = if guess >= lo && guess <= hi {
        guess
    } else {
        (lo + hi) * T::HALF
    };
    if budget == 0 {
        return Root {
            x,
            iterations: 0,
            converged: false,
        };
    }
    let mut iterations = 0;
    // Length of the previous Newton step (0: the previous step bisected).
    let mut last_newton = T::ZERO;
    while iterations < budget {
        iterations += 1;
        let (value, slope, curvature) = g(x);
        let r = value - target;
        if r.abs() <= floor {
            return Root {
                x,
                iterations,
                converged: true,
            };
        }
        if r < T::ZERO {
            lo = x;
        } else if r > T::ZERO {
            hi = x;
        }
        // The choice, the step and the acceptance test below are unchanged
        // when r, G′ and G″ are scaled by one factor: where G′² is not a
        // normal number they are taken in units of |G′| (a tiny cap's areas
        // scale like α³, so that G′² underflows in f32 below α ≈ 5·10⁻⁷ and
        // Halley's step, and with it the one-evaluation acceptance, was
        // lost there).
        let (r, slope, curvature) = {
            let s2 = slope * slope;
            if (s2 >= T::MIN_POSITIVE && s2 <= T::MAX) || !(slope.abs() > T::ZERO) {
                (r, slope, curvature)
            } else {
                let inv = T::ONE / slope.abs();
                (r * inv, slope * inv, curvature.map(|c| c * inv))
            }
        };
        // Halley's step r/G' / (1 − c), c = r G''/(2G'²), where the
        // correction is small (|c| ≤ ½, i.e. |r G''| ≤ G'²), as the one
        // quotient 2 r G' / (2G'² − r G''); else Newton's r/G'.
        let slope2 = slope * slope;
        let (halley, d2) = match curvature {
            Some(d2) => (
                (r * d2).abs() <= slope2 && slope2 >= T::MIN_POSITIVE && slope2 <= T::MAX,
                d2,
            ),
            None => (false, T::ZERO),
        };
        let step_len = if halley {
            T::TWO * r * slope / (T::TWO * slope2 - r * d2)
        } else {
            r / slope
        };
        let newton = x - step_len;
        // A step below the tolerance: x is the root to within it (the
        // step may round onto the bracket's end it just set, which would
        // otherwise send the iteration to bisection).
        if step_len.abs() <= tol * x.abs() + T::MIN_POSITIVE {
            return Root {
                x: newton.clamp_to(lo, hi),
                iterations,
                converged: true,
            };
        }
        let is_newton = newton > lo && newton < hi;
        let next = if is_newton {
            newton
        } else {
            lo + (hi - lo) * T::HALF
        };
        let step = (next - x).abs();
        x = next;
        let scale = tol * x.abs() + T::MIN_POSITIVE;
        if step <= scale || hi - lo <= scale {
            return Root {
                x,
                iterations,
                converged: true,
            };
        }
        // A Halley step short against the distance L to the bracket's ends
        // (where the area functions are singular, §6) whose error estimate
        // (K² + 4/L²)|δ|³ is below the tolerance: accept it. The 4/L² term
        // stands for G‴/(6G′), which K cannot see where G″ vanishes (an
        // inflection point); it bounds it for a cubic end at distance L
        // (1/(3L²)) and for a function analytic on the scale of the bracket.
        // In the quotient-free form: K² = G''²/(4G'²), multiplied through
        // by 4G'² (G'² a normal finite number, checked above).
        let dist = (x - lo0).min(hi0 - x);
        if is_newton
            && halley
            && d2 != T::ZERO
            && step * T::from_f64(16.0) <= dist
            && (d2 * d2 * dist * dist + T::from_f64(16.0) * slope2) * step * step * step
                <= T::from_f64(4.0) * slope2 * scale * dist * dist
        {
            return Root {
                x,
                iterations,
                converged: true,
            };
        }
        // Two Newton steps in a row that shrink superlinearly
        // (|δₙ| ≤ |δₙ₋₁|/64: far below the 2/3 ratio of Newton on a cubic
        // end), the first of them short against the distance to the ends of
        // the bracket, predict the error of the new iterate as
        // |δₙ|³/|δₙ₋₁|²: when that is below the tolerance, accept it without
        // another evaluation.
        if is_newton {
            if last_newton > T::ZERO
                && step * T::from_f64(64.0) <= last_newton
                && last_newton * T::from_f64(16.0) <= (x - lo0).min(hi0 - x)
                && step * step * step <= scale * last_newton * last_newton
            {
                return Root {
                    x,
                    iterations,
                    converged: true,
                };
            }
            last_newton = step;
        } else {
            last_newton = T::ZERO;
        }
    }
    Root {
        x: x.clamp_to(lo, hi),
        iterations,
        converged: false,
    }
}

/// sin x and cos x from (x₀, sin x₀, cos x₀) when δ = x − x₀ is at most
/// 2e-6: sin δ = δ and cos δ = 1 − δ²/2 to within δ³/6 ≤ 1.4e-18 (below f64
/// rounding of numbers near 1); `None` for a longer step.
#[inline]
pub(crate) fn rotate_small<T: Scalar>((x0, s0, c0): (T, T, T), x: T) -> Option<(T, T)> {
    let d = x - x0;
    if d.abs() <= T::from_f64(2.0e-6) {
        let k = T::ONE - T::HALF * d * d;
        Some((s0 * k + c0 * d, (c0 * k - s0 * d).max(T::ZERO)))
    } else {
        None
    }
}

/// Where [`TipKnots::place`] cuts the interval at the tip (0, x₁): at
/// x₁/8, close to the tip, where the cube-root interpolant bends most
/// (measured on the radial map's lunes, α ∈ [0.01, 0.5], in its tip chart:
/// evaluations per sample 1.006 / 1.85 in f32 / f64 at x₁/8, 1.023 / 1.85
/// at x₁/4, 1.062 / 1.80 at the midpoint; f32 decides).
const TIP_CUT: f64 = 0.125;

/// First guesses for the inverse of an area that closes like the cube of
/// the distance x to a tip (a lune's end, MATH.md §6): with rest(x) the
/// area between the tip and x and span its value at the far end x = w,
/// x is a smooth function of q = (rest/span)^(1/3) ∈ [0, 1], interpolated
/// through four knots (x, q, dx/dq) placed at set-up where the area is
/// (`place`), by the monotone cubic Hermite interpolant (`guess`), whose
/// five pieces are stored as polynomials in the local variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TipKnots<T> {
    /// Per interval between neighbouring points (the tip, the four knots,
    /// the end at w): [q₀, 1/(q₂ − q₀), c₀, c₁, c₂, c₃], with
    /// x = c₀ + τ(c₁ + τ(c₂ + τ c₃)), τ = (q − q₀)/(q₂ − q₀) ∈ [0, 1].
    pieces: [[T; 6]; 5],
    /// The width w: q = 1 there.
    width: T,
}

impl<T: Scalar> TipKnots<T> {
    /// Places the knots one at a time where the samples are: each cuts the
    /// interval between neighbouring points (the ends included, q = 0 at
    /// the tip and 1 at w) that holds the largest share of the area,
    /// q₂³ − q₁³ (samples are uniform in rest/span = q³), at its midpoint,
    /// or at x₁/8 for the interval at the tip ([`TIP_CUT`]). Four
    /// evaluations of `knot`, which returns
    /// (q, dx/dq) at x; `end_slope` is dx/dq at w, where q = 1.
    ///
    /// Then each interval's cubic Hermite piece through its ends with their
    /// slopes: at the tip (q = 0) the slope is the secant to the first knot
    /// (the tip's own slope, (span/C)^(1/3) for rest ≈ C x³, is not formed).
    /// Slopes are limited to [0, 3 · secant] (monotone on each interval,
    /// Fritsch–Carlson), so that the guess never leaves its interval (a
    /// guess clamped onto the tip, where the density is 0, would send the
    /// search to bisection); a slope that is not finite gives the
    /// interval's secant, an interval of no width in q its midpoint.
    #[inline(always)]
    pub(crate) fn place(width: T, end_slope: T, mut knot: impl FnMut(T) -> (T, T)) -> Self {
        // pts[..n], in increasing x: the tip, the knots so far, the end.
        let mut pts = [(T::ZERO, T::ZERO, T::ZERO); 6];
        if let Some(end) = pts.get_mut(1) {
            *end = (width, T::ONE, end_slope);
        }
        for n in 2..6 {
            // The interval with the largest share (the first of equals;
            // NaN shares are never chosen over the tip's).
            let mut best = (0, T::ZERO, (T::ZERO, width));
            for (i, (a, b)) in pts.iter().zip(pts.iter().skip(1)).take(n - 1).enumerate() {
                let share = b.1 * b.1 * b.1 - a.1 * a.1 * a.1;
                if share > best.1 {
                    best = (i, share, (a.0, b.0));
                }
            }
            let (i, _, (xa, xb)) = best;
            let x = if i == 0 {
                xb * T::from_f64(TIP_CUT)
            } else {
                T::HALF * (xa + xb)
            };
            let (q, slope) = knot(x);
            // Shift pts[i + 1..n] up by one and put the knot at i + 1.
            for j in (i + 2..=n).rev() {
                if let Some(&p) = pts.get(j - 1) {
                    if let Some(d) = pts.get_mut(j) {
                        *d = p;
                    }
                }
            }
            if let Some(d) = pts.get_mut(i + 1) {
                *d = (x, q, slope);
            }
        }
        // The tip's slope: the secant to the first knot.
        if let Some(&(x1, q1, _)) = pts.get(1) {
            if let Some(tip) = pts.first_mut() {
                tip.2 = if q1 > T::ZERO { x1 / q1 } else { T::ZERO };
            }
        }
        let mut pieces = [[T::ZERO; 6]; 5];
        for (piece, (&(x0, q0, m0), &(x2, q2, m2))) in
            pieces.iter_mut().zip(pts.iter().zip(pts.iter().skip(1)))
        {
            let h = q2 - q0;
            *piece = if h > T::ZERO {
                let secant = (x2 - x0) / h;
                let limit = |m: T| {
                    if m.is_finite() {
                        m.clamp_to(T::ZERO, T::from_f64(3.0) * secant)
                    } else {
                        secant
                    }
                };
                let (d0, d2) = (h * limit(m0), h * limit(m2));
                let three = T::from_f64(3.0);
                [
                    q0,
                    T::ONE / h,
                    x0,
                    d0,
                    three * (x2 - x0) - T::TWO * d0 - d2,
                    T::TWO * (x0 - x2) + d0 + d2,
                ]
            } else {
                [q0, T::ZERO, T::HALF * (x0 + x2), T::ZERO, T::ZERO, T::ZERO]
            };
        }
        Self { pieces, width }
    }

    /// The knots (x, q), in increasing x.
    #[cfg(test)]
    pub(crate) fn knots(&self) -> [(T, T); 4] {
        let mut k = [(T::ZERO, T::ZERO); 4];
        for (k, p) in k.iter_mut().zip(self.pieces.iter().skip(1)) {
            *k = (p[2], p[0]);
        }
        k
    }

    /// x at q = (rest/span)^(1/3): the piece of the interval holding q (see
    /// `place`), clamped to the interval's ends.
    #[inline]
    pub(crate) fn guess(&self, q: T) -> T {
        let mut hi = self.width;
        let mut piece = [T::ZERO; 6];
        // The last interval whose start is below q (the first if none).
        for (k, p) in self.pieces.iter().enumerate() {
            if k == 0 || q > p[0] {
                piece = *p;
                hi = self.pieces.get(k + 1).map_or(self.width, |next| next[2]);
            }
        }
        let [q0, inv_h, c0, c1, c2, c3] = piece;
        let t = ((q - q0) * inv_h).clamp01();
        (c0 + t * (c1 + t * (c2 + t * c3))).clamp_to(c0.min(hi), hi.max(c0))
    }
}

/// The first guess for an area that closes cubically at its end and is odd
/// about its start (a lune, whose region is symmetric about y = 0, MATH.md
/// §6): v ∈ [0, 1] with 1 − (1 − v)³ (1 + a v + b v²) = g, the model that is
/// exact at both ends, closes like (1 − v)³, starts with slope 3 − a (the
/// caller matches that to the area's k = A'(0) · extent / A_max with
/// a = 3 − k, clamped to [−1, 3]) and with zero curvature (b = 3a − 3, the
/// odd symmetry): [`lune_end_guess`] with p₁ = a, p₂ = b and no higher
/// terms (two Newton steps from the pure closure's root; a third changed
/// the maps' evaluations per sample by less than 0.01).
#[inline]
pub(crate) fn cubic_end_guess<T: Scalar>(g: T, a: T) -> T {
    let b = T::from_f64(3.0) * (a - T::ONE);
    lune_end_guess(g, [a, b, T::ZERO, T::ZERO, T::ZERO])
}

/// The per-cap model of [`lune_end_guess`] for an area g(v) (normalised,
/// v ∈ [0, 1]) that is odd about its start and closes cubically at its end,
/// 1 − g ≈ C (1 − v)³ (a lune in the parallel map, MATH.md §6):
/// 1 − g = (1 − v)³ P(v), P(v) = 1 + p₁ v + … + p₅ v⁵, whose coefficients
/// match the area's Taylor data at both ends. Expanding (1 − v)³ P(v), the
/// coefficient of vⁿ is pₙ − 3pₙ₋₁ + 3pₙ₋₂ − pₙ₋₃, so
///
/// - slope k = g′(0): p₁ = 3 − k (clamped to [−1, 3], as for
///   [`cubic_end_guess`]);
/// - no v² term (odd): p₂ = 3p₁ − 3;
/// - g‴(0) = g₃: p₃ = 3p₂ − 3p₁ + 1 − g₃/6;
/// - no v⁴ term (odd): p₄ = 3p₃ − 3p₂ + p₁;
/// - the closure's coefficient C = P(1): p₅ = C − (1 + p₁ + p₂ + p₃ + p₄).
///
/// Non-finite g₃ or C (a degenerate cap) give the two-coefficient model of
/// [`cubic_end_guess`], a non-finite k its p₁ = 0. Formed once at set-up.
#[inline]
pub(crate) fn lune_end_model<T: Scalar>(k: T, g3: T, closure: T) -> [T; 5] {
    let three = T::from_f64(3.0);
    let p1 = if k.is_finite() {
        (three - k).clamp_to(-T::ONE, three)
    } else {
        T::ZERO
    };
    let p2 = three * p1 - three;
    if !(g3.is_finite() && closure.is_finite()) {
        return [p1, p2, T::ZERO, T::ZERO, T::ZERO];
    }
    let p3 = three * (p2 - p1) + T::ONE - g3 * T::from_f64(1.0 / 6.0);
    let p4 = three * (p3 - p2) + p1;
    let p5 = closure - (T::ONE + p1 + p2 + p3 + p4);
    [p1, p2, p3, p4, p5]
}

/// The first guess v ∈ [0, 1] with g(v) = g for the model of
/// [`lune_end_model`]: two Newton steps on (1 − v)³ P(v) = 1 − g from the
/// pure closure's v = 1 − (1 − g)^(1/3), each clamped to [0, 1] and skipped
/// where the model is not decreasing. No transcendental function but one
/// cube root. A third step brings the guess from within 3e-4 to within
/// 1e-5 of the model's root on thin lunes, but its latency (every later
/// operation of the sample waits on it) cost more than the evaluations it
/// saved: f32 lunes 1.001 → 1.000 evaluations per sample, +10 % in time.
#[inline]
pub(crate) fn lune_end_guess<T: Scalar>(g: T, [p1, p2, p3, p4, p5]: [T; 5]) -> T {
    let target = T::ONE - g.clamp01();
    let three = T::from_f64(3.0);
    let four = T::from_f64(4.0);
    let five = T::from_f64(5.0);
    let mut v = T::ONE - target.cbrt();
    for _ in 0..2 {
        let w = T::ONE - v;
        let p = T::ONE + v * (p1 + v * (p2 + v * (p3 + v * (p4 + v * p5))));
        let dp = p1 + v * (T::TWO * p2 + v * (three * p3 + v * (four * p4 + v * five * p5)));
        let f = w * w * w * p - target;
        let df = w * w * (w * dp - three * p);
        if df < T::ZERO {
            v = (v - f / df).clamp_to(T::ZERO, T::ONE);
        }
    }
    v
}

/// The per-cap model of [`odd_quartic_guess`] for an area that is odd about
/// its start (symmetric region, MATH.md §6) with normalised slopes k₀ at
/// v = 0 and k₁ at v = 1 (slope · extent / total): [k₀, c₃, c₄] of
/// m(v) = k₀ v + c₃ v³ + c₄ v⁴, c₃ = 4 − 3k₀ − k₁, c₄ = k₁ + 2k₀ − 3 (zero
/// curvature at 0, m(1) = 1, m'(1) = k₁). Formed once at set-up.
#[inline]
pub(crate) fn odd_quartic_model<T: Scalar>(k0: T, k1: T) -> [T; 3] {
    [
        k0,
        T::from_f64(4.0) - T::from_f64(3.0) * k0 - k1,
        k1 + T::TWO * k0 - T::from_f64(3.0),
    ]
}

/// The first guess v ∈ [0, 1] with m(v) = g for the model of
/// [`odd_quartic_model`]: [`odd_quintic_guess`] with c₅ = 0.
#[inline]
pub(crate) fn odd_quartic_guess<T: Scalar>(g: T, [k0, c3, c4]: [T; 3], start: T) -> T {
    odd_quintic_guess(g, [k0, c3, c4, T::ZERO], start)
}

/// The per-cap model of [`odd_quintic_guess`] (MATH.md §6):
/// [`odd_quartic_model`] with the area's third derivative too, m(v) = k₀ v + c₃ v³ + c₄ v⁴ + c₅ v⁵ with
/// c₃ = g₃/6 (g₃ = m‴(0), the normalised third derivative), m(1) = 1 and
/// m'(1) = k₁: c₅ = k₁ + 3k₀ + c₃ − 4, c₄ = 1 − k₀ − c₃ − c₅. Non-finite g₃
/// gives the quartic (c₅ = 0). Formed once at set-up.
#[inline]
pub(crate) fn odd_quintic_model<T: Scalar>(k0: T, k1: T, g3: T) -> [T; 4] {
    if !g3.is_finite() {
        let [k0, c3, c4] = odd_quartic_model(k0, k1);
        return [k0, c3, c4, T::ZERO];
    }
    let c3 = g3 * T::from_f64(1.0 / 6.0);
    let c5 = k1 + T::from_f64(3.0) * k0 + c3 - T::from_f64(4.0);
    [k0, c3, T::ONE - k0 - c3 - c5, c5]
}

/// The first guess v ∈ [0, 1] with m(v) = g for the model of
/// [`odd_quintic_model`]: two Newton steps on the polynomial from `start`
/// (a third changed the evaluations per sample of the maps by less than
/// 0.01 on average, measured with the quartic); `start` itself where
/// k₀ ≤ 0 (no model).
#[inline]
pub(crate) fn odd_quintic_guess<T: Scalar>(g: T, [k0, c3, c4, c5]: [T; 4], start: T) -> T {
    if !(k0 > T::ZERO) {
        return start;
    }
    let g = g.clamp01();
    let mut v = start.clamp01();
    for _ in 0..2 {
        let v2 = v * v;
        let m = v * (k0 + v2 * (c3 + v * (c4 + c5 * v)));
        let dm = k0
            + v2 * (T::from_f64(3.0) * c3
                + v * (T::from_f64(4.0) * c4 + T::from_f64(5.0) * c5 * v));
        if dm > T::ZERO {
            v = (v - (m - g) / dm).clamp01();
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_cube_root_and_respects_bracket() {
        let r = solve_monotone(|x: f64| (x * x * x, 3.0 * x * x), 2.0, 0.0, 2.0, 1.0);
        assert!(r.converged);
        assert!((r.x - 2f64.cbrt()).abs() < 1e-15);
        // Target above the range: ends at the bracket's top.
        let r = solve_monotone(|x: f32| (x, 1.0), 5.0, 0.0, 1.0, 0.5);
        assert!(r.x <= 1.0 && r.x >= 0.99);
    }

    #[test]
    fn nan_everywhere_stays_in_bracket_and_is_bounded() {
        let r = solve_monotone(|_x: f32| (f32::NAN, f32::NAN), 0.5, 0.0, 1.0, f32::NAN);
        assert!(r.x >= 0.0 && r.x <= 1.0);
        assert!(r.iterations <= f32::MAX_ROOT_ITERATIONS);
    }

    /// A Newton step far below an ulp of x rounds back onto x, the bracket
    /// end the residual's sign has just set: the search must end there, not
    /// bisect the bracket down (it once took ~50 evaluations).
    #[test]
    fn a_step_below_the_tolerance_ends_the_search() {
        // G = 1 + 1000 (x − ½), target one ulp below G(½) = 1: the residual
        // 2⁻⁵³ over the slope is far below an ulp of ½.
        let target = 1.0 - (2.0f64).powi(-53);
        let g = |x: f64| (1.0 + 1000.0 * (x - 0.5), 1000.0);
        let r = solve_monotone(g, target, 0.0, 1.0, 0.5);
        assert!(r.converged);
        assert!(r.iterations <= 2, "{}", r.iterations);
        assert!((r.x - 0.5).abs() <= 2.0 * f64::EPSILON);
    }

    /// A G known only to a rounding floor (here: ±1e-12 of deterministic
    /// noise): below the floor the residual carries no information, and the
    /// search stops there instead of bisecting towards relative precision.
    #[test]
    fn the_residual_floor_stops_a_noisy_search() {
        let noisy = |x: f64| (x + 1e-12 * (1e9 * x).sin(), 1.0, None);
        let target = 3e-11;
        let r =
            solve_monotone_to_floor(RootOptions::default(), noisy, target, 0.0, 1.0, 0.4, 2e-12);
        assert!(r.converged);
        assert!(r.iterations <= 3, "{}", r.iterations);
        assert!((noisy(r.x).0 - target).abs() <= 2e-12);
        // Without the floor the same search runs on towards relative
        // precision of a tiny x.
        let r0 = solve_monotone_to_floor(RootOptions::default(), noisy, target, 0.0, 1.0, 0.4, 0.0);
        assert!(
            r0.iterations > r.iterations,
            "{} {}",
            r0.iterations,
            r.iterations
        );
    }

    /// A slope whose square overflows must not turn Halley's quotient into
    /// a zero step (which would end the search at the guess).
    #[test]
    fn huge_slopes_still_converge() {
        let g = |x: f32| (1e20 * (x - 0.25) + x * x, 1e20 + 2.0 * x, Some(2.0));
        let r = solve_monotone_curved_with(RootOptions::default(), g, 0.0, 0.0, 1.0, 0.9);
        assert!(r.converged);
        assert!((r.x - 0.25).abs() < 1e-6, "{}", r.x);
    }

    /// Halley's steps and their one-evaluation acceptance do not depend on
    /// the function's scale: G = λ (x + x³) with λ = 1 and with λ = 10⁻³⁰
    /// in f32, whose G′² (10⁻⁶⁰) is far below the smallest normal number,
    /// take the same evaluations to the same root.
    #[test]
    fn tiny_slopes_keep_halleys_steps() {
        let solve = |lam: f32| {
            let g = move |x: f32| {
                (
                    lam * (x + x * x * x),
                    lam * (1.0 + 3.0 * x * x),
                    Some(lam * 6.0 * x),
                )
            };
            let target = lam * 0.6;
            solve_monotone_to_floor(
                RootOptions::default(),
                g,
                target,
                0.0,
                1.0,
                0.45,
                4.0 * f32::EPSILON * target,
            )
        };
        let (one, tiny) = (solve(1.0), solve(1e-30));
        assert!(one.converged && tiny.converged);
        assert!(one.iterations <= 3, "{}", one.iterations);
        assert_eq!(one.iterations, tiny.iterations);
        assert!(
            (one.x - tiny.x).abs() <= 4.0 * f32::EPSILON,
            "{} {}",
            one.x,
            tiny.x
        );
    }

    #[test]
    fn flat_derivative_at_the_end_falls_back_to_bisection() {
        // G(x) = 1 − (1 − x)³ has G'(1) = 0.
        let g = |x: f64| (1.0 - (1.0 - x).powi(3), 3.0 * (1.0 - x).powi(2));
        let r = solve_monotone(g, 1.0 - 1e-12, 0.0, 1.0, 0.5);
        assert!(r.converged);
        assert!((r.x - (1.0 - 1e-4)).abs() < 1e-9);
        assert!(r.iterations <= f64::MAX_ROOT_ITERATIONS);
    }

    /// The tip knots on rest(x) = x³ (1 + 3x + 10x⁴), w = 1 (cubic at the
    /// tip, then far from it; the true inverse by bisection): the guess
    /// passes through each knot, never decreases in q, stays in [0, w] (NaN
    /// and out-of-range q included), lands within 5e-4 of the target's area
    /// fraction (measured: 2.1e-4) and within 3e-3 of the inverse (2.0e-3,
    /// in the tip's interval).
    #[test]
    fn tip_knots_interpolate_the_inverse_monotonically() {
        let rest = |x: f64| x * x * x * (1.0 + 3.0 * x + 10.0 * x.powi(4));
        let d_rest = |x: f64| x * x * (3.0 + 12.0 * x + 70.0 * x.powi(4));
        let span = rest(1.0);
        // dx/dq = 3q² span / rest'(x).
        let knot = |x: f64| {
            let q = (rest(x) / span).cbrt();
            (q, 3.0 * q * q * span / d_rest(x))
        };
        let k = TipKnots::place(1.0f64, knot(1.0).1, knot);
        let inverse = |q: f64| {
            let target = q * q * q * span;
            let (mut lo, mut hi) = (0.0f64, 1.0f64);
            for _ in 0..100 {
                let m = 0.5 * (lo + hi);
                if rest(m) < target {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            0.5 * (lo + hi)
        };
        for (x, q) in k.knots() {
            assert!((k.guess(q) - x).abs() <= 1e-15, "{x} {q}");
        }
        let (mut prev, mut worst) = (0.0f64, 0.0f64);
        for i in 0..=2000 {
            let q = i as f64 / 2000.0;
            let g = k.guess(q);
            assert!(
                g >= prev && (0.0..=1.0).contains(&g),
                "{q}: {g} after {prev}"
            );
            // What a sample sees: the area fraction at the guess against
            // the target's (and x against the inverse, loosely: the tip's
            // interval, with its secant slope, holds almost no area).
            worst = worst.max((rest(g) / span - q * q * q).abs());
            assert!((g - inverse(q)).abs() <= 3e-3, "{q}: {g}");
            prev = g;
        }
        assert!(worst <= 5e-4, "worst area fraction error {worst}");
        for q in [f64::NAN, -1.0, 2.0, f64::INFINITY] {
            assert!((0.0..=1.0).contains(&k.guess(q)), "{q}");
        }
    }

    /// The lune guess stays finite and in [0, 1] for any model and target,
    /// degenerate ones included, and inverts the model exactly at its ends.
    #[test]
    fn lune_end_guess_is_bounded_for_any_input() {
        let nan = f32::NAN;
        let models = [
            lune_end_model(2.0f32, -3.0, 1.1),
            lune_end_model(nan, nan, nan),
            lune_end_model(2.0, f32::INFINITY, 1.0),
            lune_end_model(f32::INFINITY, 1.0, nan),
            lune_end_model(1e30, -1e30, 1e30),
        ];
        for m in models {
            for g in [
                nan,
                -1.0,
                0.0,
                1e-30,
                0.3,
                0.999_999,
                1.0,
                2.0,
                f32::INFINITY,
            ] {
                let v = lune_end_guess(g, m);
                assert!((0.0..=1.0).contains(&v), "{m:?} {g}: {v}");
            }
        }
        let m = lune_end_model(2.0f64, -3.0, 1.1);
        assert_eq!(lune_end_guess(0.0, m), 0.0);
        assert_eq!(lune_end_guess(1.0, m), 1.0);
    }
}
