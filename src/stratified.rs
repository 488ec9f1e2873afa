//! Stratified (jittered) point sets of the unit square, without allocation:
//! the (s, t) a renderer feeds the maps so that stratification survives into
//! the estimate (MATH.md §2).
//!
//! The n × n set places one point in each cell [i/n, (i+1)/n) × [j/n, (j+1)/n)
//! at a jittered offset supplied by the caller (any source of uniform numbers
//! in [0, 1); 0.5 gives cell centres). Jitter values outside [0, 1] are
//! clamped into it (NaN reads as 0), and coordinates are kept below 1, so
//! every point is in [0, 1)², in its cell up to the rounding of the cell's
//! upper edge.

use crate::Scalar;

/// The n × n jittered points, row by row (t-major), as an iterator: no
/// storage at all. `jitter` is called twice per point (s first, then t).
pub fn jittered<T: Scalar, J: FnMut() -> T>(
    n: usize,
    mut jitter: J,
) -> impl Iterator<Item = [T; 2]> {
    let nn = T::from_f64(n.max(1) as f64);
    // The largest number below 1: rounding of (i + jitter)/n may reach 1.
    let below_one = T::ONE - T::EPSILON * T::HALF;
    (0..n * n).map(move |k| {
        let (i, j) = (k % n, k / n);
        let js = jitter().clamp_to(T::ZERO, T::ONE);
        let jt = jitter().clamp_to(T::ZERO, T::ONE);
        [
            ((T::from_f64(i as f64) + js) / nn).min(below_one),
            ((T::from_f64(j as f64) + jt) / nn).min(below_one),
        ]
    })
}

/// The n × n jittered points in a fixed-capacity `heapless::Vec` of
/// capacity `CAP`. If n² exceeds `CAP`, n is lowered to ⌊√CAP⌋ (documented
/// clamp; the set stays stratified).
#[cfg(feature = "heapless")]
pub fn jittered_set<T: Scalar, J: FnMut() -> T, const CAP: usize>(
    n: usize,
    jitter: J,
) -> heapless::Vec<[T; 2], CAP> {
    let mut m = n;
    while m * m > CAP {
        m -= 1;
    }
    let mut out = heapless::Vec::new();
    for p in jittered(m, jitter) {
        // Capacity is guaranteed by the clamp above.
        let _ = out.push(p);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_point_per_cell() {
        let mut state = 0.37f64;
        let pts: [[f64; 2]; 16] = {
            let mut a = [[0.0; 2]; 16];
            for (k, p) in jittered(4, || {
                state = (state * 7.13).fract();
                state
            })
            .enumerate()
            {
                a[k] = p;
            }
            a
        };
        let mut seen = [false; 16];
        for p in pts {
            let (i, j) = ((p[0] * 4.0) as usize, (p[1] * 4.0) as usize);
            assert!(!seen[j * 4 + i]);
            seen[j * 4 + i] = true;
        }
        assert!(seen.iter().all(|&b| b));
        // Out-of-range jitter stays inside the cell.
        for p in jittered(3, || 7.0f32) {
            assert!(p[0] < 1.0 && p[1] < 1.0);
        }
    }

    #[cfg(feature = "heapless")]
    #[test]
    fn heapless_set_clamps_to_capacity() {
        let v: heapless::Vec<[f32; 2], 10> = jittered_set(5, || 0.5);
        assert_eq!(v.len(), 9); // 3 × 3 fits in 10
        let v: heapless::Vec<[f64; 2], 64> = jittered_set(8, || 0.5);
        assert_eq!(v.len(), 64);
        assert_eq!(v[0], [1.0 / 16.0, 1.0 / 16.0]);
    }
}
