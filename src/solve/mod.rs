//! Inverting a monotone partial area (§6).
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
//! with the same arithmetic (with the default libm backend; `scalar.rs`
//! names the one method that differs by target).
//!
//! *Special cases.* A NaN target, a NaN guess or NaN values of G never leave
//! the bracket: comparisons with NaN fall through to bisection, and a NaN
//! guess is replaced by the bracket's midpoint.

mod first_guess;

pub(crate) use first_guess::{
    cubic_end_guess, cubic_end_model, guess_cbrt, lune_end_guess, lune_end_model, lune_end_refine,
    lune_end_start, odd_quartic_guess, odd_quartic_model, odd_quintic_guess, odd_quintic_model,
};

use crate::scalar::is_f32_class;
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
    /// closed forms (every full cap, the ellipse parts, the ellipse slice's
    /// fixed-cost inverse of §15) are not searches: they are used at any
    /// budget and count as no evaluation (§18).
    pub max_iterations: u32,
    /// Relative tolerance on x, in units of ε (default 4).
    pub tolerance_ulps: u32,
}

impl RootOptions {
    /// The evaluations a search may make in `T`: `max_iterations`, at
    /// most [`Scalar::MAX_ROOT_ITERATIONS`].
    #[inline]
    pub(crate) fn budget<T: Scalar>(&self) -> u32 {
        self.max_iterations.min(T::MAX_ROOT_ITERATIONS)
    }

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
    g: G,
    target: T,
    lo: T,
    hi: T,
    guess: T,
    floor: T,
) -> Root<T> {
    match Search::start(options, target, lo, hi, guess, floor) {
        Ok(search) => search.run(g),
        Err(root) => root,
    }
}

/// One evaluation of a search's G at x: (G(x), G'(x), G''(x) or `None`).
pub(crate) type Evaluation<T> = (T, T, Option<T>);

/// [`solve_monotone_to_floor`] as a state between evaluations: the
/// bracket, the iterate and the previous step (§6). The caller evaluates
/// G at [`Search::x`] and hands the result to [`Search::advance`], which
/// either ends the search or moves x; so a batch can advance several
/// searches in lockstep, one evaluation each a round, with the same
/// operations, hence the same bits, as the function (§18).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Search<T> {
    /// The bracket, narrowed by the sign of each residual.
    lo: T,
    hi: T,
    /// The initial bracket (the distance to its ends judges a step).
    lo0: T,
    hi0: T,
    /// Evaluations allowed, and made.
    budget: u32,
    iterations: u32,
    /// Relative tolerance on x, and the residual floor.
    tol: T,
    floor: T,
    target: T,
    /// The iterate: where G is evaluated next.
    x: T,
    /// Length of the previous Newton step (0: the previous step bisected).
    last_newton: T,
}

impl<T: Scalar> Search<T> {
    /// The search of `target` on [`lo`, `hi`] from `guess` (the midpoint
    /// if it is outside); `Err` with the guess unrefined when the budget
    /// is 0.
    #[inline(always)]
    pub(crate) fn start(
        options: RootOptions,
        target: T,
        lo: T,
        hi: T,
        guess: T,
        floor: T,
    ) -> Result<Self, Root<T>> {
        let hi = hi.max(lo);
        let budget = options.budget::<T>();
        let x = Self::start_x(lo, hi, guess);
        if budget == 0 {
            return Err(Root {
                x,
                iterations: 0,
                converged: false,
            });
        }
        Ok(Self {
            lo,
            hi,
            lo0: lo,
            hi0: hi,
            budget,
            iterations: 0,
            tol: T::from_f64(options.tolerance_ulps.max(1) as f64) * T::EPSILON,
            floor,
            target,
            x,
            last_newton: T::ZERO,
        })
    }

    /// Where G is to be evaluated next.
    #[inline(always)]
    pub(crate) fn x(&self) -> T {
        self.x
    }

    /// Where a search of [`Search::start`] on [`lo`, `hi`] (hi ≥ lo) from
    /// `guess` is first evaluated: the guess, or the midpoint if it is
    /// outside.
    #[inline(always)]
    pub(crate) fn start_x(lo: T, hi: T, guess: T) -> T {
        if guess >= lo && guess <= hi {
            guess
        } else {
            (lo + hi) * T::HALF
        }
    }

    /// The search run to its end by evaluations of `g` at x: at most the
    /// budget's, then [`Search::give_up`] (the loop of
    /// [`solve_monotone_to_floor`]).
    #[inline(always)]
    pub(crate) fn run<G: FnMut(T) -> Evaluation<T>>(mut self, mut g: G) -> Root<T> {
        for _ in 0..self.budget {
            if let Some(root) = self.advance(g(self.x)) {
                return root;
            }
        }
        self.give_up()
    }

    /// The budget spent: the iterate, in the bracket, not converged (§6's
    /// fallback).
    #[inline(always)]
    pub(crate) fn give_up(&self) -> Root<T> {
        Root {
            x: self.x.clamp_to(self.lo, self.hi),
            iterations: self.iterations,
            converged: false,
        }
    }

    /// One evaluation (G(x), G'(x), G''(x) or `None`) at [`Search::x`]:
    /// the root when the search has converged, `None` when x has moved and
    /// G is to be evaluated there (once the caller has made the budget's
    /// evaluations, [`RootOptions::budget`], it takes [`Search::give_up`]).
    #[inline(always)]
    pub(crate) fn advance(&mut self, (value, slope, curvature): Evaluation<T>) -> Option<Root<T>> {
        let x = self.x;
        let (lo0, hi0, tol) = (self.lo0, self.hi0, self.tol);
        self.iterations += 1;
        let iterations = self.iterations;
        let r = value - self.target;
        if r.abs() <= self.floor {
            return Some(Root {
                x,
                iterations,
                converged: true,
            });
        }
        if r < T::ZERO {
            self.lo = x;
        } else if r > T::ZERO {
            self.hi = x;
        }
        let (lo, hi) = (self.lo, self.hi);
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
            return Some(Root {
                x: newton.clamp_to(lo, hi),
                iterations,
                converged: true,
            });
        }
        let is_newton = newton > lo && newton < hi;
        let next = if is_newton {
            newton
        } else {
            lo + (hi - lo) * T::HALF
        };
        let step = (next - x).abs();
        let x = next;
        self.x = x;
        let scale = tol * x.abs() + T::MIN_POSITIVE;
        if step <= scale || hi - lo <= scale {
            return Some(Root {
                x,
                iterations,
                converged: true,
            });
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
            return Some(Root {
                x,
                iterations,
                converged: true,
            });
        }
        // Two Newton steps in a row that shrink superlinearly
        // (|δₙ| ≤ |δₙ₋₁|/64: far below the 2/3 ratio of Newton on a cubic
        // end), the first of them short against the distance to the ends of
        // the bracket, predict the error of the new iterate as
        // |δₙ|³/|δₙ₋₁|²: when that is below the tolerance, accept it without
        // another evaluation.
        if is_newton {
            let last_newton = self.last_newton;
            if last_newton > T::ZERO
                && step * T::from_f64(64.0) <= last_newton
                && last_newton * T::from_f64(16.0) <= (x - lo0).min(hi0 - x)
                && step * step * step <= scale * last_newton * last_newton
            {
                return Some(Root {
                    x,
                    iterations,
                    converged: true,
                });
            }
            self.last_newton = step;
        } else {
            self.last_newton = T::ZERO;
        }
        None
    }
}

/// The first rounds of searches side by side: [`Search::advance`] of each
/// lane's first evaluation, for searches started by [`Search::start`] on
/// one bracket, tolerance and floor (`shared`'s), with every test formed
/// and each outcome selected in place of `advance`'s branches, so that the
/// lanes run as one vector (§18). The same operations as `advance` on a
/// search with no Newton step yet (whose superlinear test cannot pass), so
/// the same bits; `advance_first_in_lanes_is_advance_bit_for_bit` holds it
/// to `advance` over every branch. Each lane gets whether its search ended
/// and, in `next`, the root or the next iterate with its bracket and
/// Newton step, for [`Search::first_round_root`] or
/// [`Search::go_on_from_first_step`].
#[inline(always)]
pub(crate) fn advance_first_in_lanes<T: Scalar, const N: usize>(
    shared: &Search<T>,
    xs: &[T; N],
    targets: &[T; N],
    values: &[(T, T, T); N],
    ended: &mut [bool; N],
    next: &mut [(T, T, T, T); N],
) {
    let (lo0, hi0, tol, floor) = (shared.lo0, shared.hi0, shared.tol, shared.floor);
    let sixteen = T::from_f64(16.0);
    let four = T::from_f64(4.0);
    for ((((ended, next), &x), &target), &(value, slope, d2)) in ended
        .iter_mut()
        .zip(next.iter_mut())
        .zip(xs)
        .zip(targets)
        .zip(values)
    {
        // `advance`'s steps, in its order (its comments say why).
        let r = value - target;
        let on_floor = r.abs() <= floor;
        let lo = if r < T::ZERO { x } else { lo0 };
        let hi = if r > T::ZERO { x } else { hi0 };
        let s2 = slope * slope;
        let normal = (s2 >= T::MIN_POSITIVE) & (s2 <= T::MAX) | !(slope.abs() > T::ZERO);
        let inv = T::ONE / slope.abs();
        let (r, slope, d2) = if normal {
            (r, slope, d2)
        } else {
            (r * inv, slope * inv, d2 * inv)
        };
        let slope2 = slope * slope;
        let halley = ((r * d2).abs() <= slope2) & (slope2 >= T::MIN_POSITIVE) & (slope2 <= T::MAX);
        let step_len = if halley {
            T::TWO * r * slope / (T::TWO * slope2 - r * d2)
        } else {
            r / slope
        };
        let newton = x - step_len;
        let short = step_len.abs() <= tol * x.abs() + T::MIN_POSITIVE;
        let is_newton = (newton > lo) & (newton < hi);
        let x1 = if is_newton {
            newton
        } else {
            lo + (hi - lo) * T::HALF
        };
        let step = (x1 - x).abs();
        let scale = tol * x1.abs() + T::MIN_POSITIVE;
        let small = (step <= scale) | (hi - lo <= scale);
        let dist = (x1 - lo0).min(hi0 - x1);
        let accepted = is_newton
            & halley
            & (d2 != T::ZERO)
            & (step * sixteen <= dist)
            & ((d2 * d2 * dist * dist + sixteen * slope2) * step * step * step
                <= four * slope2 * scale * dist * dist);
        *ended = on_floor | short | small | accepted;
        let root = if short { newton.clamp_to(lo, hi) } else { x1 };
        *next = (
            if on_floor { x } else { root },
            lo,
            hi,
            if is_newton { step } else { T::ZERO },
        );
    }
}

impl<T: Scalar> Search<T> {
    /// A lane's [`advance_first_in_lanes`] step applied to its search
    /// (started, with no evaluation yet) where the step did not end it: the
    /// search moved to the step's iterate, bracket and Newton step, as
    /// [`Search::advance`] would have left it.
    #[inline(always)]
    pub(crate) fn go_on_from_first_step(&mut self, (x, lo, hi, last_newton): (T, T, T, T)) {
        self.iterations += 1;
        (self.lo, self.hi, self.x, self.last_newton) = (lo, hi, x, last_newton);
    }

    /// The root of a search that ended in its first round at `x`, as
    /// [`Search::advance`] returns it.
    #[inline(always)]
    pub(crate) fn first_round_root(x: T) -> Root<T> {
        Root {
            x,
            iterations: 1,
            converged: true,
        }
    }
}

/// sin x and cos x from the last evaluation's (x₀, sin x₀, cos x₀), x₀
/// and x in [0, π/2], by the rotation sin x = s₀ cos δ + c₀ sin δ,
/// cos x = c₀ cos δ − s₀ sin δ, δ = x − x₀ (§6, the root's sine and
/// cosine); `None` for a longer step.
///
/// - f32 (and [`crate::FastF32`]): |δ| ≤ 1/64 and |δ| ≤ ¼ min(s₀, c₀),
///   so that neither sum cancels (x keeps ¾ of x₀'s distance from 0 and
///   π/2); a search's last, accepted Halley step nearly always is within
///   both. cos δ = 1 − δ²/2 and sin δ = δ (1 − δ²/6), within
///   δ⁴/24 ≤ 2.5e-9 (0.04 ulp at 1); the product form, as δ³ would go
///   subnormal for the tiny steps of a converged search (from
///   |δ| < 5e-13, at hundreds of cycles an operation). Each sum is the
///   kept value plus a small correction. The pair's own error is carried
///   over: within 3 ulps of each value, 2 of the larger of it and its
///   value at x₀ (the test).
/// - Else (f64) |δ| ≤ 2e-6 with sin δ = δ and cos δ = 1 − δ²/2, within
///   δ³/6 ≤ 1.4e-18 (below f64 rounding of numbers near 1).
#[inline]
pub(crate) fn rotate_small<T: Scalar>((x0, s0, c0): (T, T, T), x: T) -> Option<(T, T)> {
    let d = x - x0;
    if is_f32_class::<T>() {
        let ad = d.abs();
        // Each bound tested on its own, not against `s0.min(c0)`, whose
        // NaN guard is a chain of selects; a NaN fails either way.
        let four_ad = T::from_f64(4.0) * ad;
        if (ad <= T::from_f64(0.015625 /* 1/64 */)) & (four_ad <= s0) & (four_ad <= c0) {
            let d2 = d * d;
            let h = T::HALF * d2;
            let sd = d * (T::ONE - d2 * T::from_f64(1.0 / 6.0));
            return Some((s0 + (c0 * sd - s0 * h), c0 - (s0 * sd + c0 * h)));
        }
        return None;
    }
    if d.abs() <= T::from_f64(2.0e-6) {
        let k = T::ONE - T::HALF * d * d;
        Some((s0 * k + c0 * d, (c0 * k - s0 * d).max(T::ZERO)))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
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
    /// bisect the bracket down (about 50 evaluations in f32).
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

    /// A battery of monotone G with roots known in closed form (cube
    /// roots at a cubic end, an inflection, a steep tanh, a line): every
    /// root within the tolerance of the truth, with G″ and without, from
    /// guesses near and far, in a bounded number of evaluations.
    #[test]
    fn roots_are_within_tolerance_of_the_truth() {
        // (G with G′ and G″, its root as a function of the target, the
        // bracket, and the scale below which the error counts as absolute:
        // x³'s roots keep their relative precision towards 0, while the
        // others form x − ½ and so know x to ε absolutely).
        type Case = (fn(f64) -> (f64, f64, f64), fn(f64) -> f64, f64, f64, f64);
        let cases: [Case; 6] = [
            // G = x³ on [0, 2]: G′(0) = 0, the cubic end.
            (
                |x| (x * x * x, 3.0 * x * x, 6.0 * x),
                |t| t.cbrt(),
                0.0,
                2.0,
                0.0,
            ),
            // G = (x − ½)³ + (x − ½)/100: an inflection where G″ = 0.
            (
                |x| {
                    let u = x - 0.5;
                    (u * u * u + u / 100.0, 3.0 * u * u + 0.01, 6.0 * u)
                },
                |t| {
                    // By bisection (Cardano's form cancels here).
                    let (mut lo, mut hi) = (0.0f64, 1.0f64);
                    for _ in 0..80 {
                        let mid = 0.5 * (lo + hi);
                        let u = mid - 0.5;
                        if u * u * u + u / 100.0 < t {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                    }
                    0.5 * (lo + hi)
                },
                0.0,
                1.0,
                1.0,
            ),
            // G = tanh(20 (x − ½)): steep in the middle, flat at the ends.
            (
                |x| {
                    let th = (20.0 * (x - 0.5)).tanh();
                    let d = 20.0 * (1.0 - th * th);
                    (th, d, -40.0 * th * d)
                },
                |t| 0.5 + t.atanh() / 20.0,
                0.0,
                1.0,
                1.0,
            ),
            // G = (x − 2)³ on [2, 4] and 1 − (3 − x)³ on [2, 3]: cubic ends
            // at a bracket's start and at its end, away from 0 (the
            // acceptance tests measure distances from the bracket's ends).
            (
                |x| {
                    let u = x - 2.0;
                    (u * u * u, 3.0 * u * u, 6.0 * u)
                },
                |t| 2.0 + t.cbrt(),
                2.0,
                4.0,
                0.0,
            ),
            (
                |x| {
                    let w = 3.0 - x;
                    (1.0 - w * w * w, 3.0 * w * w, -6.0 * w)
                },
                |t| 3.0 - (1.0 - t).cbrt(),
                2.0,
                3.0,
                0.0,
            ),
            // G = 3x + 1 on [−1, 1].
            (
                |x| (3.0 * x + 1.0, 3.0, 0.0),
                |t| (t - 1.0) / 3.0,
                -1.0,
                1.0,
                1.0,
            ),
        ];
        let mut worst = 0.0f64;
        let mut most = [0; 6];
        for (k, (g, root, lo, hi, scale)) in cases.iter().enumerate() {
            let (g0, g1) = (g(*lo).0, g(*hi).0);
            for i in 1..40 {
                let want = lo + (hi - lo) * (i as f64 / 40.0).powi(3);
                let target = g(want).0;
                if !(target > g0 && target < g1) {
                    continue;
                }
                let truth = root(target);
                for guess in [want * (1.0 + 1e-3), lo + 0.3 * (hi - lo), *hi] {
                    for curved in [true, false] {
                        let r = solve_monotone_curved_with(
                            RootOptions::default(),
                            |x| {
                                let (v, d, d2) = g(x);
                                (v, d, curved.then_some(d2))
                            },
                            target,
                            *lo,
                            *hi,
                            guess,
                        );
                        // In ε of the root's scale plus its conditioning: a G
                        // known to ε|G| moves the root by that over G′.
                        let cond = target.abs() / g(truth).1;
                        let e = (r.x - truth).abs()
                            / (f64::EPSILON * (truth.abs().max(*scale) + cond).max(1e-300));
                        assert!(r.converged, "case {k} target {target} guess {guess}");
                        // (The tolerance is 4ε|x|; measured 3.94.)
                        assert!(e <= 4.5, "case {k} target {target} guess {guess}: {e} ulps");
                        worst = worst.max(e);
                        most[k] = most[k].max(r.iterations);
                    }
                }
            }
        }
        std::println!("battery: worst {worst:.2} ε, at most {most:?} evaluations");
        // Measured [32, 13, 25, 32, 12, 5]: x³ bisects towards tiny roots from
        // far guesses, the tanh from its flat ends.
        let bound = [36, 16, 30, 36, 14, 6];
        assert!((0..6).all(|k| most[k] <= bound[k]), "{most:?}");
    }

    /// The floor of `RootOptions`: its tolerance in ulps of the whole area
    /// (at least one), as documented.
    #[test]
    fn floor_is_the_tolerance_in_ulps_of_the_whole() {
        let o = RootOptions::default();
        assert_eq!(o.floor(2.0f64), 4.0 * f64::EPSILON * 2.0);
        assert_eq!(o.floor(-3.0f64), 4.0 * f64::EPSILON * 3.0);
        assert_eq!(o.floor(0.5f32), 4.0 * f32::EPSILON * 0.5);
        let one = RootOptions {
            max_iterations: 10,
            tolerance_ulps: 0,
        };
        assert_eq!(one.floor(1.0f64), f64::EPSILON);
    }

    /// The search starts from the guess where it lies in the bracket, and
    /// from the bracket's midpoint where it does not (or is NaN): with no
    /// evaluation allowed, that start is what is returned.
    #[test]
    fn an_outside_guess_starts_at_the_midpoint() {
        let none = RootOptions {
            max_iterations: 0,
            tolerance_ulps: 4,
        };
        let g = |x: f64| (x, 1.0);
        for (lo, hi) in [(0.0, 1.0), (2.0, 6.0), (-3.0, -1.0)] {
            for guess in [hi + 1.0, lo - 1.0, f64::NAN, f64::INFINITY] {
                let r = solve_monotone_with(none, g, 0.0, lo, hi, guess);
                assert_eq!(
                    (r.x, r.iterations, r.converged),
                    ((lo + hi) / 2.0, 0, false)
                );
            }
            let inside = lo + 0.25 * (hi - lo);
            assert_eq!(solve_monotone_with(none, g, 0.0, lo, hi, inside).x, inside);
            assert_eq!(solve_monotone_with(none, g, 0.0, lo, hi, hi).x, hi);
        }
    }

    /// A start where G′ = 0 but G″ ≠ 0 (x² at 0): neither Newton's nor
    /// Halley's step is defined there, and the search goes on by
    /// bisection to the root.
    #[test]
    fn a_start_where_the_slope_vanishes() {
        let g = |x: f64| (x * x, 2.0 * x, Some(2.0));
        let r = solve_monotone_curved_with(RootOptions::default(), g, 0.25, 0.0, 1.0, 0.0);
        assert!(
            r.converged && (r.x - 0.5).abs() <= 4.0 * f64::EPSILON,
            "{r:?}"
        );
    }

    /// `advance_first_in_lanes` then `first_round_root` or
    /// `go_on_from_first_step` against
    /// `Search::advance` on the same fresh searches, bit for bit (the root,
    /// or else the whole state left for the next round, compared by their
    /// `Debug` text, which tells NaNs and signed zeros apart): 160 000
    /// lanes in each precision, of random and of special values, so that
    /// every branch of `advance` is taken (on the floor, a step below the
    /// tolerance, a bracket below it, the Halley acceptance, bisection,
    /// slopes whose square is not a normal number, zero or NaN input), on
    /// brackets from 0 and away from it, wide and a few ulps across, with a
    /// floor and without, and with steps that land on a bracket's end.
    #[test]
    fn advance_first_in_lanes_is_advance_bit_for_bit() {
        fn check<T: Scalar + core::fmt::Debug>() {
            let mut state = 0x9e37_79b9_7f4a_7c15u64;
            let mut u = move || {
                state = state
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                (state >> 11) as f64 / (1u64 << 53) as f64
            };
            let options = RootOptions::default();
            let special = [
                0.0,
                -0.0,
                1e-30,
                1e-20,
                1e-12,
                1e30,
                1e20,
                f64::INFINITY,
                f64::NAN,
                -1.0,
            ];
            let (mut ended, mut moved, mut bisected, mut odd_slopes) = (0, 0, 0, 0);
            for batch in 0..10_000 {
                // The batch's bracket and floor, shared by its lanes.
                let lo0 = if batch % 2 == 0 { 0.0 } else { 0.25 + u() };
                let width = if batch % 5 == 0 {
                    4e-6 * (1.0 + lo0)
                } else {
                    1.25
                };
                let (lo, hi) = (T::from_f64(lo0), T::from_f64(lo0 + width));
                let floor = if batch % 3 == 0 {
                    T::ZERO
                } else {
                    T::from_f64(4.0) * T::EPSILON
                };
                let Ok(shared) = Search::start(options, T::ZERO, lo, hi, lo, floor) else {
                    panic!("a search with a budget");
                };
                let mut xs = [T::ZERO; 16];
                let mut targets = [T::ZERO; 16];
                let mut values = [(T::ZERO, T::ZERO, T::ZERO); 16];
                for k in 0..16 {
                    let x = match (u() * 8.0) as u32 {
                        0 => lo,
                        1 => lo + T::from_f64(width * u() * 1e-6),
                        2 => hi,
                        _ => lo + T::from_f64(width * u()),
                    }
                    .min(hi);
                    let target = T::from_f64(u());
                    let pick = |u: f64, v: f64| special[((u * 10.0) as usize).min(9)] * v;
                    // A value near the target (on the floor, a short step,
                    // a Halley step) or anywhere; slopes and curvatures of
                    // every size; or a Newton step onto an end (a power of
                    // two slope, no curvature).
                    let slope = match (u() * 6.0) as u32 {
                        0 => pick(u(), 1.0),
                        1 => 10f64.powf(-40.0 * u()),
                        2 => 10f64.powf(10.0 + 30.0 * u()),
                        _ => 0.1 + 2.0 * u(),
                    };
                    let gap = match (u() * 7.0) as u32 {
                        0 => 0.0,
                        1 => 1e-9 * (u() - 0.5),
                        2 => 1e-5 * (u() - 0.5),
                        3 => 1e-2 * (u() - 0.5),
                        4 => pick(u(), 1.0),
                        _ => u() - 0.5,
                    };
                    let curvature = match (u() * 5.0) as u32 {
                        0 => 0.0,
                        1 => pick(u(), u() - 0.5),
                        _ => 4.0 * (u() - 0.5),
                    };
                    let (value, slope, curvature) = if u() < 0.1 {
                        let slope = T::from_f64(0.5);
                        let end = if u() < 0.5 { lo } else { hi };
                        (target + slope * (x - end), slope, T::ZERO)
                    } else {
                        (
                            target + T::from_f64(gap),
                            T::from_f64(slope),
                            T::from_f64(curvature),
                        )
                    };
                    // The search's own iterate (a guess outside the
                    // bracket starts at its midpoint).
                    let Ok(fresh) = Search::start(options, target, lo, hi, x, floor) else {
                        panic!("a search with a budget");
                    };
                    xs[k] = fresh.x();
                    targets[k] = target;
                    values[k] = (value, slope, curvature);
                    let s2 = slope * slope;
                    if !(s2 >= T::MIN_POSITIVE && s2 <= T::MAX) {
                        odd_slopes += 1;
                    }
                }
                let mut lane_ended = [false; 16];
                let mut next = [(T::ZERO, T::ZERO, T::ZERO, T::ZERO); 16];
                advance_first_in_lanes(&shared, &xs, &targets, &values, &mut lane_ended, &mut next);
                for k in 0..16 {
                    let Ok(fresh) = Search::start(options, targets[k], lo, hi, xs[k], floor) else {
                        panic!("a search with a budget");
                    };
                    assert_eq!(fresh.x().to_f64(), xs[k].to_f64());
                    let (mut want, mut got) = (fresh, fresh);
                    let (v, s, c) = values[k];
                    let want_root = want.advance((v, s, Some(c)));
                    let got_root = if lane_ended[k] {
                        Some(Search::first_round_root(next[k].0))
                    } else {
                        got.go_on_from_first_step(next[k]);
                        None
                    };
                    // An ended search's state is not read again.
                    let text = |root: Option<Root<T>>, search: Search<T>| match root {
                        Some(root) => std::format!("{root:?}"),
                        None => std::format!("{search:?}"),
                    };
                    assert_eq!(
                        text(want_root, want),
                        text(got_root, got),
                        "x {:?} target {:?} values {:?} bracket {:?}",
                        xs[k],
                        targets[k],
                        values[k],
                        (lo, hi, floor)
                    );
                    match want_root {
                        Some(_) => ended += 1,
                        None if want.x() == (want.lo + want.hi) * T::HALF => bisected += 1,
                        None => moved += 1,
                    }
                }
            }
            assert!(
                ended > 40_000 && moved > 10_000 && bisected > 20_000 && odd_slopes > 5_000,
                "{ended} {moved} {bisected} {odd_slopes}"
            );
        }
        check::<f32>();
        check::<f64>();
    }

    /// f32's `rotate_small` from the polynomial pair at x₀ against f64's
    /// sine and cosine at x: within 3 ulps of each (f32's ulp of the true
    /// value; measured 2.73), and within 2 of the larger of it and its
    /// value at x₀ (measured 1.86): the pair's own error is carried over,
    /// and doubles in ulps where x falls in the binade below x₀'s. And its
    /// refusal past a step of 1/64 or a quarter of min(sin x₀, cos x₀).
    #[test]
    fn rotate_small_f32_within_three_ulps() {
        use crate::special::sin_cos_quadrant;
        let ulp = |want: f64| {
            let w = want as f32;
            (f32::from_bits(w.to_bits() + 1) - w) as f64
        };
        let (mut worst, mut worst_larger, mut rotated) = (0.0f64, 0.0f64, 0usize);
        for i in 0..=4096 {
            let x0 = i as f32 * (core::f32::consts::FRAC_PI_2 / 4096.0);
            let (s0, c0) = sin_cos_quadrant(x0);
            let x0f = x0 as f64;
            for j in -20..=20 {
                for d in [j as f32 / 1024.0, j as f32 * 3.1e-7, j as f32 * 1.7e-9] {
                    let x = x0 + d;
                    let d = x - x0;
                    match rotate_small((x0, s0, c0), x) {
                        Some((s, c)) => {
                            rotated += 1;
                            let xf = x as f64;
                            for (got, want, at_x0) in
                                [(s, xf.sin(), x0f.sin()), (c, xf.cos(), x0f.cos())]
                            {
                                let e = (got as f64 - want).abs();
                                worst = worst.max(e / ulp(want));
                                worst_larger = worst_larger.max(e / ulp(want.max(at_x0)));
                            }
                        }
                        None => assert!(
                            d.abs() > 1.0 / 64.0 || 4.0 * d.abs() > s0.min(c0),
                            "refused a short step {d} at {x0}"
                        ),
                    }
                }
            }
        }
        assert!(rotated > 300_000, "{rotated}");
        assert!(
            worst <= 3.0 && worst_larger <= 2.0,
            "{worst}, {worst_larger} ulp"
        );
    }

    /// f64's `rotate_small` against libm's sine and cosine of the rotated
    /// angle, and its refusal beyond a step of 2e-6.
    #[test]
    fn rotate_small_matches_libm() {
        let mut worst = 0.0f64;
        for i in 0..=64 {
            let x0 = 1.5 * i as f64 / 64.0;
            let start = (x0, x0.sin(), x0.cos());
            for d in [-1.9e-6, -3e-7, -1e-12, 0.0, 1e-9, 4e-7, 1.99e-6] {
                let x = x0 + d;
                let rotated = rotate_small(start, x);
                assert!(rotated.is_some(), "a short step");
                let (s, c) = rotated.unwrap_or((f64::NAN, f64::NAN));
                worst = worst.max((s - x.sin()).abs()).max((c - x.cos()).abs());
            }
            assert!(rotate_small(start, x0 + 2.1e-6).is_none());
            assert!(rotate_small(start, x0 - 2.1e-6).is_none());
        }
        assert!(worst <= 4.0 * f64::EPSILON, "{worst}");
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
}
