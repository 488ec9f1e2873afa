//! Stratified (jittered) point sets of the unit square, without allocation:
//! the (s, t) a renderer feeds the maps so that stratification survives into
//! the estimate (§2).
//!
//! The n × n set places one point in each cell [i/n, (i+1)/n) × [j/n, (j+1)/n)
//! at a jittered offset supplied by the caller (any source of uniform numbers
//! in [0, 1); 0.5 gives cell centres). Jitter values outside [0, 1] are
//! clamped into it (NaN reads as 0), and coordinates are kept below 1, so
//! every point is in [0, 1)², in its cell up to the rounding of the cell's
//! upper edge. [`SplitMix64`] is a small deterministic source for that
//! jitter.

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
#[must_use]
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

/// A small deterministic source of uniform numbers for the jitter of
/// [`jittered`]: SplitMix64 (Steele, Lea & Flood, *Fast splittable
/// pseudorandom number generators*, OOPSLA 2014), 64 bits of state, no
/// allocation, the same sequence on every platform. Any seed is valid; the
/// field is the state.
///
/// Each step adds the golden-ratio increment 0x9E3779B97F4A7C15 to the state
/// and returns it through the mixing function
/// z ← (z ⊕ z≫30)·0xBF58476D1CE4E5B9, z ← (z ⊕ z≫27)·0x94D049BB133111EB,
/// z ⊕ z≫31. Not for cryptography; ample for stratification jitter.
///
/// ```
/// use projcap::stratified::{jittered, SplitMix64};
/// let mut rng = SplitMix64(7);
/// let points: Vec<[f32; 2]> = jittered(4, || rng.uniform_f32()).collect();
/// assert_eq!(points.len(), 16);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// The next 64 random bits.
    #[inline]
    #[must_use]
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1) with 53 random bits (every value a multiple of
    /// 2⁻⁵³).
    #[inline]
    #[must_use]
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [0, 1) with 24 random bits (every value a multiple of
    /// 2⁻²⁴, so none rounds up to 1).
    #[inline]
    #[must_use]
    pub fn uniform_f32(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 * (1.0 / (1u32 << 24) as f32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The published SplitMix64 sequence for seed 0.
    #[test]
    fn splitmix64_reference_sequence() {
        let mut r = SplitMix64(0);
        assert_eq!(r.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(r.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        assert_eq!(r.next_u64(), 0x06c4_5d18_8009_454f);
        let mut r = SplitMix64(u64::MAX);
        for _ in 0..1000 {
            let (a, b) = (r.uniform(), r.uniform_f32());
            assert!((0.0..1.0).contains(&a) && (0.0..1.0).contains(&b));
        }
    }

    /// The uniforms are the published SplitMix64 outputs for seed 1234567
    /// (6457827717110365317, 3203168211198807973, 9817491932198370423)
    /// scaled: their top 24 bits over 2²⁴ (f32) and top 53 over 2⁵³ (f64).
    #[test]
    fn uniforms_are_the_reference_bits_scaled() {
        let mut r = SplitMix64(1234567);
        // 6457827717110365317 >> 40 = 5873360, and so on.
        assert_eq!(r.uniform_f32(), 5_873_360.0 / 16_777_216.0);
        assert_eq!(r.uniform_f32(), 2_913_264.0 / 16_777_216.0);
        assert_eq!(
            r.uniform(),
            4_793_697_232_518_735.0 / 9_007_199_254_740_992.0
        );
    }

    /// A jitter at the cell's upper edge lands on the largest number below
    /// 1, not on 1 or further below.
    #[test]
    fn upper_edge_rounds_to_the_largest_number_below_one() {
        let p: [f32; 2] = jittered(1, || 1.0f32).next().unwrap();
        assert_eq!(p, [1.0 - f32::EPSILON / 2.0; 2]);
        let q: [f64; 2] = jittered(3, || 1.0f64).last().unwrap();
        assert_eq!(q, [1.0 - f64::EPSILON / 2.0; 2]);
    }

    /// The fixed-capacity set lowers n to ⌊√CAP⌋ and stays one point per
    /// cell.
    #[cfg(feature = "heapless")]
    #[test]
    fn jittered_set_clamps_n_and_stays_stratified() {
        fn cells<const CAP: usize>(n: usize) -> (usize, bool) {
            let mut k = 0u32;
            let set = jittered_set::<f64, _, CAP>(n, || {
                k += 1;
                f64::from(k % 7) / 7.0
            });
            let m = (set.len() as f64).sqrt() as usize;
            let mut seen = [false; 64];
            for p in &set {
                let c = (p[1] * m as f64) as usize * m + (p[0] * m as f64) as usize;
                seen[c] = true;
            }
            (set.len(), seen.iter().filter(|&&b| b).count() == set.len())
        }
        assert_eq!(cells::<16>(5), (16, true));
        assert_eq!(cells::<17>(5), (16, true));
        assert_eq!(cells::<25>(5), (25, true));
        assert_eq!(cells::<64>(3), (9, true));
        assert_eq!(cells::<64>(0), (0, true));
    }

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
