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
            let maps: [Box<dyn Sampler<T>>; 2] = [
                Box::new(ParallelMap::new(cap).with_root_options(options)),
                Box::new(RadialMap::new(cap).with_root_options(options)),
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
