//! The opt-in root-finder settings (`RootOptions`, §6) of both maps:
//! a budget bounds the evaluations of every sample, the returned directions
//! stay in the visible cap whatever the budget, and the closed form of the
//! ellipse slice is kept at any budget.

use projcap::stratified::jittered;
use projcap::{Cap, ParallelMap, ParallelPlan, RadialMap, RootOptions, Sampler, Scalar};

/// A grid of caps of all three visible cases.
fn caps<T: Scalar>() -> Vec<Cap<T>> {
    let mut v = Vec::new();
    for &alpha in &[0.003, 0.05, 0.3, 0.9, 1.4] {
        for &rel in &[-0.9, -0.4, -0.05, 0.05, 0.4, 0.9, 1.3, 3.0] {
            let beta: f64 = (alpha * rel).min(1.5);
            if let Ok(c) = Cap::from_angles(T::from_f64(alpha), T::from_f64(beta)) {
                v.push(c);
            }
        }
    }
    v
}

fn budgets_bound_evaluations_and_stay_inside<T: Scalar>() {
    for budget in [0u32, 1, 2] {
        let options = RootOptions {
            max_iterations: budget,
            tolerance_ulps: 4,
        };
        for cap in caps::<T>() {
            let maps: [Box<dyn Sampler<T>>; 3] = [
                Box::new(ParallelMap::new(cap).with_root_options(options)),
                Box::new(RadialMap::new(cap).with_root_options(options)),
                Box::new(RadialMap::for_single_sample(cap).with_root_options(options)),
            ];
            for map in &maps {
                for u in jittered(8, || T::HALF) {
                    let s = map.sample(u).expect("visible cap");
                    assert!(
                        s.iterations <= budget,
                        "{} budget {budget}: {} evaluations",
                        T::NAME,
                        s.iterations
                    );
                    assert!(
                        cap.contains_visible(s.direction),
                        "{} budget {budget}: {:?} outside {:?}",
                        T::NAME,
                        s.direction,
                        cap
                    );
                }
            }
        }
    }
}

#[test]
fn budgets_bound_evaluations_and_stay_inside_f32() {
    budgets_bound_evaluations_and_stay_inside::<f32>();
}

#[test]
fn budgets_bound_evaluations_and_stay_inside_f64() {
    budgets_bound_evaluations_and_stay_inside::<f64>();
}

/// A full cap's parallel map is the ellipse slice's closed form (§15),
/// which is not a search: its samples report no evaluation in either
/// precision, and a budget of 0 gives the very same sample, not the
/// cruder first guess. Every full cap of the grid is compared (and a
/// closed form that reported an evaluation, or a budget that cut it short,
/// fails here).
fn zero_budget_keeps_the_closed_form<T: Scalar>() -> usize {
    let options = RootOptions {
        max_iterations: 0,
        tolerance_ulps: 4,
    };
    let mut compared = 0;
    for cap in caps::<T>() {
        let exact = ParallelMap::new(cap);
        if exact.plan() != ParallelPlan::Full {
            continue;
        }
        let budget0 = ParallelMap::new(cap).with_root_options(options);
        for u in jittered(8, || T::HALF) {
            let a = exact.sample(u).expect("visible cap");
            assert_eq!(a.iterations, 0, "{} at {:?}", T::NAME, cap);
            let b = budget0.sample(u).expect("visible cap");
            assert_eq!(a.direction, b.direction, "{} at {:?}", T::NAME, cap);
            compared += 1;
        }
    }
    compared
}

#[test]
fn zero_budget_keeps_the_closed_form_f32() {
    let n = zero_budget_keeps_the_closed_form::<f32>();
    assert!(n >= 10 * 64, "{n} samples compared");
}

#[test]
fn zero_budget_keeps_the_closed_form_f64() {
    let n = zero_budget_keeps_the_closed_form::<f64>();
    assert!(n >= 10 * 64, "{n} samples compared");
}

/// The exact mode's cost (§6: first guesses within about one evaluation of
/// the root): on a grid of partially visible caps and of t that includes
/// both ends, where a lune's area closes like the cube of the distance to
/// its tip, every sample of either map takes at most `max` evaluations and
/// `mean` on average. Both precisions. A poorer first guess, or a search
/// that bisects towards a tip, shows here as evaluations (t = 0 and 1 took
/// up to 96 in f64 before the ends were given their closed form).
fn iterations_are_bounded<T: Scalar>(max: u32, mean: f64) {
    let (mut worst, mut sum, mut n) = ([0u32; 2], [0.0f64; 2], 0usize);
    for i in 0..24 {
        let a = 0.02 + 1.5 * (i as f64 / 23.0).powi(2);
        for j in 0..48 {
            let b = -a + 2.0 * a * (j as f64 / 47.0).powi(3);
            let Ok(cap) = Cap::from_angles(T::from_f64(a), T::from_f64(b)) else {
                continue;
            };
            let (par, rad) = (ParallelMap::new(cap), RadialMap::new(cap));
            for k in 0..=64 {
                let u = [T::from_f64(0.5), T::from_f64(k as f64 / 64.0)];
                let its = [par.sample(u), rad.sample(u)].map(|s| s.map_or(0, |s| s.iterations));
                for m in 0..2 {
                    worst[m] = worst[m].max(its[m]);
                    sum[m] += its[m] as f64;
                }
                n += 1;
            }
        }
    }
    for m in 0..2 {
        let avg = sum[m] / n as f64;
        assert!(
            worst[m] <= max && avg <= mean,
            "{} map: at most {} evaluations (bound {max}), {avg:.3} on average (bound {mean})",
            ["parallel", "radial"][m],
            worst[m]
        );
    }
}

#[test]
fn iterations_are_bounded_f32() {
    iterations_are_bounded::<f32>(3, 1.05);
}

#[test]
fn iterations_are_bounded_f64() {
    iterations_are_bounded::<f64>(3, 1.75);
}

/// The one-sample set-up's first guess (`RadialMap::for_single_sample`,
/// the whole-lune tip chart's model, §13), returned unrefined at budget 0
/// and judged by the f64 map's inverse of the guessed direction, on a grid
/// of lunes from α = 10⁻³ to π/2 and jittered (s, t): where the model has
/// its closure and third derivative (|sin β| ≥ sin α/10), t within 0.06 of
/// the input (measured: 0.043); nearer the horizon, with the slope alone,
/// within 0.15 (measured: 0.100); 0.017 on the mean (measured: 0.0163;
/// the closure's reach with 1 + x_e x_l for 1 − x_e x_l reads 0.0180). A
/// guess from a wrong slope, or none, misses by 0.24 to 0.44.
#[test]
fn the_whole_lune_guess_is_close() {
    use projcap::RadialPlan;
    let options = RootOptions {
        max_iterations: 0,
        tolerance_ulps: 4,
    };
    let (mut worst_full, mut worst_slope, mut sum, mut judged) = (0.0f64, 0.0f64, 0.0f64, 0);
    for a in [1e-3, 0.02, 0.1, 0.3, 0.6, 1.0, 1.4, 1.55] {
        for rel in [
            -0.999, -0.95, -0.8, -0.6, -0.4, -0.2, -0.1, -0.05, -0.02, -0.005,
        ] {
            let cap = Cap::<f64>::from_angles(a, a * rel).unwrap();
            let guess = RadialMap::for_single_sample(cap).with_root_options(options);
            if guess.plan() != RadialPlan::LuneWholeTipChart {
                continue;
            }
            let full = (a * rel).sin().abs() >= 0.1 * a.sin();
            let exact = RadialMap::new(cap);
            for u in jittered(8, || 0.5f64) {
                let d = guess.sample(u).unwrap().direction;
                let e = (exact.invert(d).unwrap()[1] - u[1]).abs();
                if full {
                    worst_full = worst_full.max(e);
                } else {
                    worst_slope = worst_slope.max(e);
                }
                sum += e;
                judged += 1;
            }
        }
    }
    let mean = sum / judged as f64;
    println!(
        "whole-lune guess: worst |Δt| {worst_full:.3} (full model), {worst_slope:.3} (slope only), mean {mean:.4} over {judged}"
    );
    assert!(judged >= 1000, "{judged} samples judged");
    assert!(worst_full <= 0.06, "full model: {worst_full:e}");
    assert!(worst_slope <= 0.15, "slope only: {worst_slope:e}");
    assert!(mean <= 0.017, "mean {mean:e}");
}
