//! The opt-in root-finder settings (`RootOptions`, §6) of both maps:
//! a budget bounds the evaluations of every sample, the returned directions
//! stay in the visible cap whatever the budget, and the closed form of the
//! ellipse slice is kept wherever it costs no evaluation.

use projcap::stratified::jittered;
use projcap::{Cap, ParallelMap, RadialMap, RootOptions, Sampler, Scalar};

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

/// Where the parallel map's full cap is a closed form that makes no
/// evaluation (the default reports 0 iterations), a budget of 0 must give
/// the very same sample, not the cruder first guess.
fn zero_budget_keeps_the_closed_form<T: Scalar>() -> usize {
    let options = RootOptions {
        max_iterations: 0,
        tolerance_ulps: 4,
    };
    let mut compared = 0;
    for cap in caps::<T>() {
        let exact = ParallelMap::new(cap);
        let budget0 = ParallelMap::new(cap).with_root_options(options);
        for u in jittered(8, || T::HALF) {
            let a = exact.sample(u).expect("visible cap");
            if a.iterations != 0 {
                continue;
            }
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
    // Where f32's fits are in use (targets with f64 in hardware), every full
    // cap's samples are compared.
    if cfg!(any(target_arch = "x86_64", target_arch = "aarch64")) {
        assert!(n > 500, "{n} samples compared");
    }
}

#[test]
fn zero_budget_keeps_the_closed_form_f64() {
    zero_budget_keeps_the_closed_form::<f64>();
}
