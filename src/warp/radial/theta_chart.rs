//! A lune's sector searched in the ray angle θ (§5, §6): the whole lune
//! where it ends within θ ≤ π/4, else up to π/4 before the tip chart.

use super::*;

/// The first guess of an area with slope d₀ at 0 and value `top` at `hi`:
/// the quadratic A ≈ d₀ x + c x², c = (top − d₀ hi)/hi², inverted as
/// x = 2A/(d₀ + sqrt(d₀² + 4cA)) (no cancellation), clamped to [0, hi]; the
/// linear guess where that has no root.
#[inline]
pub(super) fn quadratic_guess<T: Scalar>(d0: T, top: T, hi: T, target: T) -> T {
    if !(hi > T::ZERO && top > T::ZERO) {
        return T::ZERO;
    }
    let c = (top - d0 * hi) / (hi * hi);
    let disc = d0 * d0 + T::from_f64(4.0) * c * target;
    let den = d0 + disc.sqrt_pos();
    if disc >= T::ZERO && den > T::ZERO {
        (T::TWO * target / den).clamp_to(T::ZERO, hi)
    } else {
        (target / top).clamp01() * hi
    }
}

/// The chart a lune sample is searched in (see `solve_lune`).
enum Chart<'a, T> {
    /// The ray angle θ ∈ [0, hi], from `guess`.
    Theta { hi: T, guess: T },
    /// The tip chart's x ∈ [0, width] in `frame`, from `guess`.
    Tip {
        frame: &'a TipFrame<T>,
        width: T,
        guess: T,
    },
}

impl<T: Scalar> RadialMap<T> {
    /// The ray θ ∈ [0, φ_l] of a lune at which its sector is `target` (§6),
    /// as follows.
    ///
    /// The unknown is θ up to π/4 and beyond it x = Θ_l − Θ, the tip
    /// chart's angle from the tip (`tip_eval`): a small cap's lune spans
    /// ~α² in x and ~α in y, so in θ nearly all of its area lies within ~α
    /// of π/2 (finer than the spacing of f32 numbers near π/2 for the
    /// tiniest), while in Θ, with x scaled by 1/κ, it spreads over the
    /// chart; turned from the tip, the ray keeps its distance from π/2 near
    /// it and its sine and cosine their relative precision. Steps are
    /// Halley's where the curvature is known
    /// (see `lune_part_eval`), and the search stops at the area's rounding
    /// floor. First guesses (§6): a lune that ends within the θ-chart closes
    /// like (φ_l − θ)³, and [`cubic_end_guess`] inverts that; otherwise the
    /// θ-chart's area is odd in θ and [`odd_quintic_guess`] matches its
    /// slopes at both ends and its third derivative at 0 (from
    /// A ≈ d₀ θ + c θ² through the chart's end). In the
    /// tip chart x is interpolated in the cube root of the remaining area,
    /// through four set-up knots with their slopes ([`TipKnots`]); set up
    /// for one sample, the whole lune is searched in the tip chart from the
    /// closure model of its end data (`whole_tip_guess`, §13).
    ///
    /// `rest` is 1 − |t'|, the fraction of the lune part beyond the ray,
    /// formed exactly from t: the fitted inverse (§13) reads it in place of
    /// the target.
    pub(super) fn solve_lune(&self, plan: &LunePlan<T>, target: T, rest: T) -> (Ray<T>, u32, bool) {
        let quarter = T::FRAC_PI_2 * T::HALF;
        let total = self.cap.projected_solid_angle() * T::HALF;
        let theta_max = plan.tangency.theta_max;
        // Where the search runs: the θ chart up to `hi`, or the tip chart
        // (beyond π/4, or over the whole lune set up for one sample). Each
        // search is called from one place, so that it is compiled once.
        let chart = match &plan.chart {
            LuneChart::Chi(cs) => return self.solve_chi(target, cs),
            LuneChart::Fitted(fit) => return (self.fitted_tip_ray(fit, rest), 0, true),
            LuneChart::Theta { shape } => {
                let frac = if total > T::ZERO {
                    (target / total).clamp01()
                } else {
                    T::ZERO
                };
                Chart::Theta {
                    hi: theta_max,
                    guess: theta_max * cubic_end_guess(frac, *shape),
                }
            }
            LuneChart::ThetaAndTip(tt) => match &tt.tip {
                Some(tip) if !(target <= tt.area_quarter) => Chart::Tip {
                    frame: &tip.frame,
                    width: tip.width,
                    guess: self.tip_guess(tip, total, tt.area_quarter, target),
                },
                _ => {
                    let top = tt.area_quarter;
                    let frac = if top > T::ZERO {
                        (target / top).clamp01()
                    } else {
                        T::ZERO
                    };
                    // The odd quartic through the chart's end with both
                    // slopes, from A ≈ d₀ θ + c θ² through (π/4, top).
                    let start = quadratic_guess(tt.density_at_0, top, quarter, target);
                    Chart::Theta {
                        hi: quarter,
                        guess: odd_quintic_guess(frac, tt.theta_model, start / quarter) * quarter,
                    }
                }
            },
            LuneChart::WholeTip(w) => Chart::Tip {
                frame: &w.frame,
                width: w.width,
                guess: self.whole_tip_guess(w, total, target),
            },
        };
        let (hi, guess) = match chart {
            Chart::Tip {
                frame,
                width,
                guess,
            } => return self.search_tip_frame(frame, width, total, target, guess),
            Chart::Theta { hi, guess } => (hi, guess),
        };
        let floor = self.options.floor(total);
        // The lune's end (t = 0 or 1, target = total): its tip, where the
        // area's slope vanishes and a search would only bisect towards it
        // (§6).
        if !(total - target > T::ZERO) {
            return (self.ray_in_quadrant(hi), 0, true);
        }
        let mut last = None;
        let root = solve_monotone_to_floor(
            self.options,
            |th| {
                let ray = self.ray_in_quadrant(th);
                last = Some((th, ray));
                self.lune_part_eval(ray)
            },
            target,
            T::ZERO,
            hi,
            guess,
            floor,
        );
        let ray = match last {
            Some((th, ray)) if th == root.x => ray,
            _ => self.ray_in_quadrant(root.x),
        };
        (ray, root.iterations, root.converged)
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::quadratic_guess;

    /// The quadratic model's inverse against the quadratic formula in its
    /// textbook form (f64, an independent expression): A = d₀ x + c x²,
    /// c = (top − d₀ hi)/hi², solved for x ∈ [0, hi]; the linear guess
    /// beyond the model's reach; zero for an empty chart.
    #[test]
    fn quadratic_guess_inverts_the_quadratic() {
        let mut worst = 0.0f64;
        for i in 0..40 {
            for j in 0..40 {
                let hi = 0.1 + 0.7 * i as f64 / 39.0;
                let d0 = 0.05 + 3.0 * j as f64 / 39.0;
                let top = 0.6 * hi;
                let c = (top - d0 * hi) / (hi * hi);
                for k in 0..=20 {
                    let target = top * k as f64 / 20.0;
                    let want = if c.abs() < 1e-12 {
                        target / d0
                    } else {
                        (-d0 + (d0 * d0 + 4.0 * c * target).sqrt()) / (2.0 * c)
                    };
                    let got = quadratic_guess(d0, top, hi, target);
                    worst = worst.max((got - want.clamp(0.0, hi)).abs() / hi);
                }
            }
        }
        assert!(worst < 1e-12, "worst {worst:e} of the chart");
        // Beyond the chart's area (no root): the linear guess, clamped.
        assert_eq!(quadratic_guess(2.0f64, 0.5, 0.5, 0.75), 0.5);
        let x = quadratic_guess(2.0f64, 0.5, 0.5, 0.6);
        assert!((0.0..=0.5).contains(&x));
        // No root of the model (a target past the chart's area, c < 0):
        // the linear guess, here the chart's end, where the quadratic's
        // formula would give 2A/d₀ = 0.8.
        assert_eq!(quadratic_guess(0.5f64, 0.1, 1.0, 0.2), 1.0);
        // A zero slope at 0 and a zero target: 0, not 0/0.
        assert_eq!(quadratic_guess(0.0f64, 0.5, 1.0, 0.0), 0.0);
        // An empty or degenerate chart.
        assert_eq!(quadratic_guess(1.0f64, 0.0, 0.5, 0.1), 0.0);
        assert_eq!(quadratic_guess(1.0f64, 0.5, 0.0, 0.1), 0.0);
        assert_eq!(quadratic_guess(1.0f64, 0.5, -1.0, 0.1), 0.0);
    }
}
