//! The tip chart of a lune beyond θ = π/4 (§13): the ray's angle Θ with x
//! scaled by κ = (1 − x_e)/sin α, turned from the tip, and the first guess
//! through knots placed where the area is.

use super::*;

/// The tip chart's angle Θ: the ray's polar angle with x scaled by 1/κ,
/// κ = (1 − x_e)/sin α, tan Θ = κ tan θ, turned from the tip (§13). The
/// lune's x-extent is about 1 − x_e and its y-extent sin α, so in Θ a lune
/// of any size and thickness is spread out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct TipFrame<T> {
    pub(super) kappa: T,
    /// sin Θ_l and cos Θ_l at the tip (θ = φ_l):
    /// tan Θ_l = κ tan φ_l = κ P/(cos α sin²β), from the two products.
    pub(super) sin_cos: (T, T),
}

/// The tip chart and its first guess (§13).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct TipChart<T> {
    pub(super) frame: TipFrame<T>,
    /// The chart's width in x = Θ_l − Θ: Θ_l − Θ_q, tan Θ_q = κ (θ = π/4).
    pub(super) width: T,
    /// The first guess of x from q = f^(1/3) of the remaining-area fraction
    /// f = (A_max − A_r)/(A_max − A_r(π/4)), through knots placed where the
    /// area is.
    pub(super) knots: TipKnots<T>,
}

impl<T: Scalar> TipFrame<T> {
    /// Θ_l, the tip's angle in the chart (§13): the whole lune's width in
    /// x = Θ_l − Θ.
    #[inline]
    pub(super) fn tip_angle(&self) -> T {
        self.sin_cos.0.atan2(self.sin_cos.1)
    }
}

impl<T: Scalar> RadialMap<T> {
    /// The tip chart's frame (§13): κ = (1 − x_e)/sin α and the tip's
    /// sin Θ_l, cos Θ_l from tan Θ_l = κ P/(cos α sin²β) (the two products,
    /// normalised); `None` where both vanish.
    #[inline(always)]
    pub(super) fn tip_frame(&self) -> Option<TipFrame<T>> {
        let cap = &self.cap;
        let (_, ca) = cap.sin_cos_alpha();
        let sb = cap.sin_cos_beta().0.abs();
        let frame = self.degenerate_tip_frame();
        let num = frame.kappa * cap.tangency_p();
        let den = ca * sb * sb;
        let h = num.hypot_fast(den);
        (h > T::ZERO).then(|| TipFrame {
            sin_cos: (num / h, den / h),
            ..frame
        })
    }

    /// The frame where the tip's angle is undefined (`tip_frame` is
    /// `None`): κ with the tip at Θ_l = π/2.
    #[inline(always)]
    fn degenerate_tip_frame(&self) -> TipFrame<T> {
        TipFrame {
            kappa: self.cap.one_minus_xe() / self.cap.sin_cos_alpha().0,
            sin_cos: (T::ONE, T::ZERO),
        }
    }

    /// The tip chart of a lune beyond θ = π/4 (§13): κ, the tip's angle,
    /// the chart's width, and the first guess's knots, given the lune
    /// part's area `total`, the area `span` beyond π/4 and dA_r/dθ there.
    pub(super) fn set_up_tip_chart(&self, total: T, span: T, d_quarter: T) -> TipChart<T> {
        // The chart starts at θ = π/4, tan Θ_q = κ, where
        // dθ/dΘ = κ/n² = (1 + κ²)/(2κ).
        // Θ_l − Θ_q as one arctangent: tan(Θ_l − Θ_q) =
        // (sin Θ_l − κ cos Θ_l)/(cos Θ_l + κ sin Θ_l).
        let (frame, width) = match self.tip_frame() {
            Some(frame) => {
                let (sl, cl) = frame.sin_cos;
                let k = frame.kappa;
                (frame, (sl - k * cl).atan2(cl + k * sl).max(T::ZERO))
            }
            None => (self.degenerate_tip_frame(), T::ZERO),
        };
        let kappa = frame.kappa;
        // dx/dq = 3q² span / A_r'(Θ) (d rest/dx = dA_r/dΘ).
        let slope = |q: T, d: T| T::from_f64(3.0) * q * q * span / d;
        let d_end = d_quarter * (T::ONE + kappa * kappa) / (T::TWO * kappa);
        let knots = TipKnots::place(width, slope(T::ONE, d_end), |x| {
            let (a, d, _) = self.tip_eval(&frame, x).0;
            let q = ((total - a) / span).clamp01().cbrt();
            (q, slope(q, d))
        });
        TipChart {
            frame,
            width,
            knots,
        }
    }

    /// Lune only: `lune_part_eval` at the ray of the tip chart's x = Θ_l − Θ
    /// (tan Θ = κ tan θ), with dA/dΘ and d²A/dΘ², and the ray (§5, §6).
    ///
    /// Θ is turned from the tip, cos Θ = cos Θ_l cos x + sin Θ_l sin x and
    /// sin Θ = sin Θ_l cos x − cos Θ_l sin x, so that near the tip, where
    /// Θ_l may be within rounding of π/2, the ray keeps its distance from
    /// π/2 (as a sum). The ray is (cos θ, sin θ) = (κ cos Θ, sin Θ)/n,
    /// n = hypot(κ cos Θ, sin Θ); θ' = dθ/dΘ = κ/n² and
    /// θ'' = −2κ sin Θ cos Θ (1 − κ²)/n⁴ (d(n²)/dΘ = 2 sin Θ cos Θ (1 − κ²)),
    /// so dA/dΘ = A_θ θ' and d²A/dΘ² = A_θθ θ'² + A_θ θ''.
    #[inline]
    pub(super) fn tip_eval(&self, frame: &TipFrame<T>, x: T) -> ((T, T, Option<T>), Ray<T>) {
        let Some((ray, n, sc, cc)) = self.tip_ray(frame, x) else {
            let ray = self.ray_sc(T::ZERO, T::ONE);
            return (self.lune_part_eval(ray), ray);
        };
        let k = frame.kappa;
        let inv_n2 = T::ONE / (n * n);
        let t1 = k * inv_n2;
        let t2 = -(T::TWO * k * sc * cc * (T::ONE - k) * (T::ONE + k)) * inv_n2 * inv_n2;
        let (a, d, dd) = self.lune_part_eval(ray);
        ((a, d * t1, dd.map(|v| v * t1 * t1 + d * t2)), ray)
    }

    /// The ray of the tip chart's x (see `tip_eval`), with n, sin Θ and
    /// cos Θ; `None` where n = 0.
    #[inline]
    pub(super) fn tip_ray(&self, frame: &TipFrame<T>, x: T) -> Option<(Ray<T>, T, T, T)> {
        // x ∈ [0, Θ_l − Θ(π/4)] ⊂ [0, π/2]: one polynomial pair (§17).
        let (sx, cx) = sin_cos_quadrant(x);
        let (sl, cl) = frame.sin_cos;
        let cc = cl * cx + sl * sx;
        let sc = (sl * cx - cl * sx).max(T::ZERO);
        self.ray_scaled(sc, frame.kappa * cc)
            .map(|(ray, n)| (ray, n, sc, cc))
    }

    /// The knots' first guess of x = Θ_l − Θ (§13) for a lune's ray beyond
    /// θ = π/4: `total` is the lune part's area and `quarter_area` its part
    /// up to π/4.
    #[inline]
    pub(super) fn tip_guess(&self, tip: &TipChart<T>, total: T, quarter_area: T, target: T) -> T {
        let span = total - quarter_area;
        // Area beyond the ray, from the tip x = 0.
        let rest = (total - target).max(T::ZERO);
        // Closes like x³: x is smooth in q = f^(1/3).
        let q = if span > T::ZERO {
            (rest / span).clamp01().cbrt()
        } else {
            T::ZERO
        };
        tip.knots.guess(q)
    }

    /// The first guess of x = Θ_l − Θ over the whole lune (a lune set up
    /// for one sample, §13): the model of `set_up_whole_tip_chart` in
    /// v = Θ/Θ_l ([`lune_end_guess`]), `total` the lune part's area. Out of
    /// line, so that a second inlined copy of the model's inverse does not
    /// change how the parallel map's is compiled (the performance log,
    /// session 13).
    #[inline(never)]
    pub(super) fn whole_tip_guess(&self, chart: &WholeTipChart<T>, total: T, target: T) -> T {
        let frac = if total > T::ZERO {
            (target / total).clamp01()
        } else {
            T::ZERO
        };
        chart.width * (T::ONE - lune_end_guess(frac, chart.model))
    }

    /// The bounded search of §6 in the tip chart's x ∈ [0, width] for the
    /// ray whose lune sector is `target`, from `guess`; `total` is the lune
    /// part's area. Both tip charts reach it from one call in `solve_lune`,
    /// so that the search is compiled once, inlined there.
    pub(super) fn search_tip_frame(
        &self,
        frame: &TipFrame<T>,
        width: T,
        total: T,
        target: T,
        guess: T,
    ) -> (Ray<T>, u32, bool) {
        let floor = self.options.floor(total);
        // The tip itself (t = 0 or 1, target = total): x = 0 is the root,
        // and a search would bisect towards it to the smallest normal
        // number, the tolerance being relative to x (§6).
        if !(total - target > T::ZERO) {
            let ray = self
                .tip_ray(frame, T::ZERO)
                .map_or_else(|| self.ray_sc(T::ZERO, T::ONE), |r| r.0);
            return (ray, 0, true);
        }
        let mut last = None;
        // In x the area decreases: the search is on −A (dA/dx = −dA/dΘ).
        let root = solve_monotone_to_floor(
            self.options,
            |x| {
                let ((a, d, dd), ray) = self.tip_eval(frame, x);
                last = Some((x, ray));
                (-a, d, dd.map(|v| -v))
            },
            -target,
            T::ZERO,
            width,
            guess,
            floor,
        );
        let ray = match last {
            Some((x, ray)) if x == root.x => ray,
            _ => self
                .tip_ray(frame, root.x)
                .map_or_else(|| self.ray_sc(T::ZERO, T::ONE), |r| r.0),
        };
        (ray, root.iterations, root.converged)
    }

    /// The whole-lune tip chart of a single sample's set-up (§13): the
    /// frame, Θ_l, and the model of [`lune_end_model`] in v = Θ/Θ_l from
    /// closed forms (no evaluation), `total` being the lune part's area
    /// A_max, `d0` = A_r'(0) and `d3` = A_r‴(0) in θ:
    ///
    /// - the slope k = A'(0) Θ_l/A_max, A'(0) = d₀/κ (dθ/dΘ = 1/κ at 0);
    /// - g₃ = A‴(0) Θ_l³/A_max with A‴(0) = [2 d₀ (κ² − 1) + d₃]/κ³, from
    ///   θ = Θ/κ + Θ³ (κ² − 1)/(3κ³) + O(Θ⁵) (tan Θ = κ tan θ);
    /// - the closure C = c Θ_l³/A_max of A_max − A ≈ c x³ at the tip: the
    ///   cusp between circle and ellipse holds Δκ d³/6 beyond a cut at
    ///   distance d from the tip along its tangent. The parallel map's
    ///   closure (§4: |sin β| P²/6 in φ, y_l − y ≈ cos α |sin β|/cos β ·
    ///   (φ_u − φ), the tangent at the angle whose sine is cos α/cos β from
    ///   the horizontal) gives Δκ/6 = P²/(6 sin²β); a ray at x from the
    ///   tip cuts the tangent at d = |ET| θ'_l x/cos(θ_l − ψ_l), with θ'_l =
    ///   κ/n² at Θ_l, E the ellipse centre, T the tip, ψ_l its polar angle:
    ///   |ET|/cos(θ_l − ψ_l) = |ET|²/(1 − x_e x_l), |ET|² = (cos²α sin⁴β +
    ///   P²)/cos²β, x_l = cos α/cos β (x_e < 0: no cancellation).
    pub(super) fn set_up_whole_tip_chart(&self, total: T, d0: T, d3: T) -> WholeTipChart<T> {
        let (frame, width) = match self.tip_frame() {
            Some(frame) => (frame, frame.tip_angle()),
            None => (self.degenerate_tip_frame(), T::ZERO),
        };
        let cap = &self.cap;
        let (_, ca) = cap.sin_cos_alpha();
        let (sb, cb) = cap.sin_cos_beta();
        let p = cap.tangency_p();
        let kappa = frame.kappa;
        let (sl, cl) = frame.sin_cos;
        let inv = T::ONE / total;
        let w3 = width * width * width;
        let k3 = kappa * kappa * kappa;
        let k = d0 * width / kappa * inv;
        let g3 = (T::TWO * d0 * (kappa - T::ONE) * (kappa + T::ONE) + d3) / k3 * w3 * inv;
        let theta_slope = kappa / (kappa * cl * (kappa * cl) + sl * sl);
        let et2 = (ca * sb * sb * (ca * sb * sb) + p * p) / (cb * cb);
        let xl = ca / cb;
        let reach = theta_slope * et2 / (T::ONE - cap.ellipse().centre_x * xl);
        let closure = p * p / (T::from_f64(6.0) * sb * sb) * (reach * reach * reach) * w3 * inv;
        // Near the horizon (|sin β| < sin α/10) the cusp's asymptote holds
        // only very near the tip (its coefficient grows like 1/sin²β): there
        // the slope alone ([`cubic_end_guess`]'s model) guesses better
        // (measured: within 0.10 of t against 0.31).
        let model = if sb.abs() >= T::from_f64(0.1) * cap.sin_cos_alpha().0 {
            lune_end_model(k, g3, closure)
        } else {
            cubic_end_model(k)
        };
        WholeTipChart {
            frame,
            width,
            model,
        }
    }
}

/// A lune beyond θ = π/4 set up for one sample (§13): the tip chart over
/// the whole lune, whose first guess needs no evaluation at set-up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct WholeTipChart<T> {
    pub(super) frame: TipFrame<T>,
    /// Θ_l: x = Θ_l − Θ runs from the tip (0) to the ray θ = 0.
    pub(super) width: T,
    /// The first guess's model in v = Θ/Θ_l ([`lune_end_model`]).
    pub(super) model: [T; 5],
}

/// Where [`TipKnots::place`] cuts the interval at the tip (0, x₁): at
/// x₁/8, close to the tip, where the cube-root interpolant bends most (the
/// cut that left the fewest f32 evaluations a sample; the performance log
/// has the comparison).
const TIP_CUT: f64 = 0.125;

/// First guesses for the inverse of an area that closes like the cube of
/// the distance x to a tip (a lune's end, §6): with rest(x) the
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

    /// dx/dq at the end w (q = 1) of the last piece, after the limit.
    #[cfg(test)]
    pub(crate) fn end_slope(&self) -> T {
        let [_, inv_h, _, c1, c2, c3] = self.pieces[4];
        (c1 + T::TWO * c2 + T::from_f64(3.0) * c3) * inv_h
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The placement rule on rest = (x/w)³, where q = x/w: the first knot
    /// cuts the tip's interval at x₁/8, each later one halves the interval
    /// holding the largest share q₂³ − q₁³. By hand: shares 1, then 0.998
    /// ([1/8, 1]), 0.822 ([9/16, 1]), 0.523 ([25/32, 1]), so the knots are
    /// 1/8, 9/16, 25/32 and 57/64 of w; and an area crowded at the tip
    /// picks inner intervals.
    #[test]
    fn knots_split_the_largest_share() {
        for w in [1.0f64, 2.5] {
            let knot = |x: f64| ((x / w).powi(3).cbrt(), w);
            let k = TipKnots::place(w, w, knot);
            let want = [1.0 / 8.0, 9.0 / 16.0, 25.0 / 32.0, 57.0 / 64.0];
            for ((x, q), f) in k.knots().into_iter().zip(want) {
                assert!((x - f * w).abs() <= 1e-15 * w, "{w}: x {x} for {f}");
                assert!((q - f).abs() <= 4e-16, "{w}: q {q} for {f}");
            }
            // Area crowded at the tip, q = (x/w)^(1/4): shares 0.79
            // ([1/8, 1]), 0.44 ([1/8, 9/16]), 0.35 ([9/16, 1]) pick 9/16,
            // 11/32 and 25/32.
            let knot = |x: f64| ((x / w).powf(0.25), w);
            let k = TipKnots::place(w, w, knot);
            let want = [4.0 / 32.0, 11.0 / 32.0, 18.0 / 32.0, 25.0 / 32.0];
            for ((x, _), f) in k.knots().into_iter().zip(want) {
                assert!((x - f * w).abs() <= 1e-15 * w, "{w}: x {x} for {f}");
            }
        }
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

    /// The pieces against the cubic Hermite interpolant written in its
    /// basis h₀₀ … h₁₁, with the documented slopes: the tip's the secant
    /// to the first knot; elsewhere the knot's slope limited to
    /// [0, 3 · secant] per interval, and the secant where it is not
    /// finite. On q = √(x/w), w = 2, with the knots' slopes spoilt (7 times
    /// too steep, negative, NaN, infinite) and the end's 100 times too
    /// steep, so that every limit acts.
    #[test]
    fn pieces_are_the_limited_hermite_interpolant() {
        let w = 2.0f64;
        let spoil = [7.0, -1.0, f64::NAN, f64::INFINITY];
        let mut calls = [(0.0f64, 0.0f64, 0.0f64); 4];
        let mut n = 0;
        let k = TipKnots::place(w, 100.0 * 2.0 * w, |x| {
            let q = (x / w).sqrt();
            let m = 2.0 * w * q * spoil[n];
            calls[n] = (x, q, m);
            n += 1;
            (q, m)
        });
        assert_eq!(n, 4);
        // The points in increasing x: the tip, the knots, the end.
        calls.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        let mut pts = [(0.0f64, 0.0f64, 0.0f64); 6];
        pts[1..5].copy_from_slice(&calls);
        pts[5] = (w, 1.0, 100.0 * 2.0 * w);
        pts[0].2 = pts[1].0 / pts[1].1;
        let hermite = |i: usize, q: f64| {
            let ((x0, q0, m0), (x2, q2, m2)) = (pts[i], pts[i + 1]);
            let h = q2 - q0;
            let secant = (x2 - x0) / h;
            let limit = |m: f64| {
                if m.is_finite() {
                    m.clamp(0.0, 3.0 * secant)
                } else {
                    secant
                }
            };
            let t = (q - q0) / h;
            let (t2, t3) = (t * t, t * t * t);
            (2.0 * t3 - 3.0 * t2 + 1.0) * x0
                + (t3 - 2.0 * t2 + t) * h * limit(m0)
                + (3.0 * t2 - 2.0 * t3) * x2
                + (t3 - t2) * h * limit(m2)
        };
        for j in 0..=1000 {
            let q = j as f64 / 1000.0;
            let i = (1..5).rev().find(|&i| q > pts[i].1).unwrap_or(0);
            let want = hermite(i, q);
            assert!(
                (k.guess(q) - want).abs() <= 1e-14 * w,
                "{q}: {} {want}",
                k.guess(q)
            );
        }
        // The end's slope is the last interval's limit, 3 · secant.
        let last = 3.0 * (w - pts[4].0) / (1.0 - pts[4].1);
        assert!(
            (k.end_slope() - last).abs() <= 1e-12 * last,
            "{}",
            k.end_slope()
        );
    }

    /// An interval of no width in q (no area between the tip and the first
    /// knot) gives its midpoint, at q = 0, where it is the only interval
    /// that starts at q.
    #[test]
    fn an_interval_without_area_gives_its_midpoint() {
        let w = 2.0f64;
        let knot = |x: f64| {
            let q = ((x - 0.25 * w) / (0.75 * w)).max(0.0);
            (q, 0.75 * w)
        };
        let k = TipKnots::place(w, 0.75 * w, knot);
        assert_eq!(k.knots()[0], (w / 8.0, 0.0));
        assert_eq!(k.guess(0.0), w / 16.0);
        // Above q = 0 the next interval, from the first knot on.
        let g = k.guess(1e-9);
        assert!(g >= w / 8.0 && g <= w / 8.0 + 1e-6, "{g}");
    }

    /// Of intervals with equal shares, the first is cut. With q = ½ at the
    /// first knot (w/8) and, at the second (9w/16), a q whose cube is
    /// exactly 9/16 in f64 (found by search), the intervals [½, q] and
    /// [q, 1] hold 7/16 each: the third knot placed halves [w/8, 9w/16].
    #[test]
    fn equal_shares_cut_the_first() {
        // (9/16 − 1/8 and 1 − 9/16 are then both exactly 7/16.)
        let p = 0.5625f64;
        let root = p.cbrt().to_bits() as i64;
        let Some(v) = (-40..40)
            .map(|d| f64::from_bits((root + d) as u64))
            .find(|&c| c * c * c == p)
        else {
            panic!("no f64 whose cube is 9/16 near its cube root");
        };
        let w = 2.0f64;
        let mut xs = [0.0f64; 4];
        let mut calls = 0;
        TipKnots::place(w, 1.0, |x| {
            xs[calls] = x;
            calls += 1;
            match calls {
                1 => (0.5, 1.0),
                2 => (v, 1.0),
                _ => ((x / w).cbrt(), 1.0),
            }
        });
        assert_eq!(xs[..3], [w / 8.0, 9.0 * w / 16.0, 11.0 * w / 32.0]);
    }
}
