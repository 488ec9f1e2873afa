//! Double-double arithmetic (about 106 bits), as a `projcap::Scalar`, so that
//! the crate's own algorithms can run at higher precision and serve as the
//! truth against which its f64 results are measured (the f64 stability maps).
//! The arithmetic is the classic error-free-transformation scheme (Dekker,
//! Knuth); the elementary functions refine an f64 first guess (Newton for
//! sqrt, cbrt and atan2) or sum Taylor series after reduction by π/2 (sin,
//! cos). Its accuracy is checked against the mpmath truth table in the
//! tests below.

use projcap::Scalar;
use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// hi + lo with |lo| ≤ ulp(hi)/2.
#[derive(Clone, Copy, Default, PartialEq)]
pub struct DD {
    pub hi: f64,
    pub lo: f64,
}

#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

#[inline]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

impl DD {
    pub const fn new(hi: f64, lo: f64) -> Self {
        DD { hi, lo }
    }
    fn from_sum(a: f64, b: f64) -> Self {
        let (hi, lo) = quick_two_sum(a, b);
        DD { hi, lo }
    }
    fn mul_f64(self, b: f64) -> Self {
        let (p, e) = two_prod(self.hi, b);
        DD::from_sum(p, e + self.lo * b)
    }
}

impl Add for DD {
    type Output = DD;
    fn add(self, b: DD) -> DD {
        let (s, e) = two_sum(self.hi, b.hi);
        let (t, f) = two_sum(self.lo, b.lo);
        let (s, e) = quick_two_sum(s, e + t);
        DD::from_sum(s, e + f)
    }
}

impl Neg for DD {
    type Output = DD;
    fn neg(self) -> DD {
        DD::new(-self.hi, -self.lo)
    }
}

impl Sub for DD {
    type Output = DD;
    fn sub(self, b: DD) -> DD {
        self + (-b)
    }
}

impl Mul for DD {
    type Output = DD;
    fn mul(self, b: DD) -> DD {
        let (p, e) = two_prod(self.hi, b.hi);
        DD::from_sum(p, e + (self.hi * b.lo + self.lo * b.hi))
    }
}

impl Div for DD {
    type Output = DD;
    fn div(self, b: DD) -> DD {
        if !b.hi.is_finite() || b.hi == 0.0 || !self.hi.is_finite() {
            return DD::new(self.hi / b.hi, 0.0);
        }
        let q1 = self.hi / b.hi;
        let r = self - b.mul_f64(q1);
        let q2 = r.hi / b.hi;
        let r = r - b.mul_f64(q2);
        let q3 = r.hi / b.hi;
        DD::from_sum(q1, q2) + DD::new(q3, 0.0)
    }
}

impl AddAssign for DD {
    fn add_assign(&mut self, b: DD) {
        *self = *self + b;
    }
}
impl SubAssign for DD {
    fn sub_assign(&mut self, b: DD) {
        *self = *self - b;
    }
}
impl MulAssign for DD {
    fn mul_assign(&mut self, b: DD) {
        *self = *self * b;
    }
}

impl PartialOrd for DD {
    fn partial_cmp(&self, o: &DD) -> Option<Ordering> {
        match self.hi.partial_cmp(&o.hi) {
            Some(Ordering::Equal) => self.lo.partial_cmp(&o.lo),
            other => other,
        }
    }
}

impl fmt::Debug for DD {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?}{:+e}", self.hi, self.lo)
    }
}
impl fmt::Display for DD {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.hi)
    }
}

const PI: DD = DD::new(std::f64::consts::PI, 1.224_646_799_147_353_2e-16);
const HALF_PI: DD = DD::new(std::f64::consts::FRAC_PI_2, 6.123_233_995_736_766e-17);

/// sin and cos of |r| ≤ π/4 by Taylor series (terms to r²⁹/29!).
fn sin_cos_reduced(r: DD) -> (DD, DD) {
    let r2 = r * r;
    // sin r = r Σ (−r²)^k / (2k+1)!, cos r = Σ (−r²)^k / (2k)!
    let mut s = DD::new(0.0, 0.0);
    let mut c = DD::new(0.0, 0.0);
    // Horner from the top, k = 14 .. 0, with exact reciprocals of factorials
    // formed in DD.
    let inv_fact = |n: u32| -> DD {
        let mut f = DD::new(1.0, 0.0);
        for i in 2..=n {
            f = f.mul_f64(i as f64);
        }
        DD::new(1.0, 0.0) / f
    };
    for k in (0..=14u32).rev() {
        s = inv_fact(2 * k + 1) - r2 * s;
        c = inv_fact(2 * k) - r2 * c;
    }
    (r * s, c)
}

fn dd_sin_cos(x: DD) -> (DD, DD) {
    if !x.hi.is_finite() {
        return (DD::new(f64::NAN, 0.0), DD::new(f64::NAN, 0.0));
    }
    let k = (x.hi / HALF_PI.hi).round();
    let r = x - HALF_PI.mul_f64(k);
    let (s, c) = sin_cos_reduced(r);
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

impl Scalar for DD {
    const ZERO: Self = DD::new(0.0, 0.0);
    const ONE: Self = DD::new(1.0, 0.0);
    const TWO: Self = DD::new(2.0, 0.0);
    const HALF: Self = DD::new(0.5, 0.0);
    const PI: Self = PI;
    const FRAC_PI_2: Self = HALF_PI;
    const TAU: Self = DD::new(
        2.0 * std::f64::consts::PI,
        2.0 * 1.224_646_799_147_353_2e-16,
    );
    const EPSILON: Self = DD::new(4.930_380_657_631_324e-32, 0.0); // 2^-104
    const MIN_POSITIVE: Self = DD::new(f64::MIN_POSITIVE, 0.0);
    const MAX: Self = DD::new(f64::MAX, 0.0);
    const MAX_ROOT_ITERATIONS: u32 = 220;
    const NAME: &'static str = "dd";

    fn from_f64(v: f64) -> Self {
        DD::new(v, 0.0)
    }
    fn to_f64(self) -> f64 {
        self.hi + self.lo
    }
    fn sqrt(self) -> Self {
        if self.hi.is_nan() || self.hi <= 0.0 {
            return DD::new(self.hi.sqrt(), 0.0);
        }
        let x = DD::new(self.hi.sqrt(), 0.0);
        x + (self - x * x) / x.mul_f64(2.0)
    }
    fn cbrt(self) -> Self {
        if self.hi == 0.0 || !self.hi.is_finite() {
            return DD::new(self.hi.cbrt(), 0.0);
        }
        let y = DD::new(self.hi.cbrt(), 0.0);
        y - (y * y * y - self) / (y * y).mul_f64(3.0)
    }
    fn sin(self) -> Self {
        dd_sin_cos(self).0
    }
    fn cos(self) -> Self {
        dd_sin_cos(self).1
    }
    fn sin_cos(self) -> (Self, Self) {
        dd_sin_cos(self)
    }
    fn atan2(self, x: Self) -> Self {
        let t0 = self.hi.atan2(x.hi);
        if !t0.is_finite() || (self.hi == 0.0 && x.hi == 0.0) {
            return DD::new(t0, 0.0);
        }
        // One Newton step on f(θ) = y cos θ − x sin θ doubles the digits.
        let t = DD::new(t0, 0.0);
        let (s, c) = dd_sin_cos(t);
        let num = self * c - x * s;
        let den = x * c + self * s;
        t + num / den
    }
    fn abs(self) -> Self {
        if self.hi < 0.0 || (self.hi == 0.0 && self.lo < 0.0) {
            -self
        } else {
            self
        }
    }
    fn hypot(self, y: Self) -> Self {
        (self * self + y * y).sqrt()
    }
    fn copysign(self, sign: Self) -> Self {
        if self.hi.is_sign_negative() != sign.hi.is_sign_negative() {
            -self
        } else {
            self
        }
    }
    fn is_finite(self) -> bool {
        self.hi.is_finite() && self.lo.is_finite()
    }
    fn is_nan(self) -> bool {
        self.hi.is_nan() || self.lo.is_nan()
    }
    fn is_sign_negative(self) -> bool {
        self.hi.is_sign_negative()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use projcap::Cap;

    #[test]
    fn elementary_functions_are_consistent_to_about_1e_30() {
        for &v in &[0.1f64, 0.7, 1.3, 2.9, -0.4] {
            let x = DD::new(v, 0.0);
            let (s, c) = x.sin_cos();
            let one = s * s + c * c - DD::ONE;
            assert!(one.to_f64().abs() < 1e-30, "{v}: {one:?}");
            let back = s.atan2(c);
            assert!((back - x).to_f64().abs() < 1e-30, "{v}");
            let r = x.abs().sqrt();
            assert!((r * r - x.abs()).to_f64().abs() < 1e-30);
            let q = x.cbrt();
            assert!((q * q * q - x).to_f64().abs() < 1e-30);
        }
    }

    /// A decimal string as a double-double (digits as an exact integer, then
    /// scaled by a power of ten).
    fn parse(s: &str) -> DD {
        let (mant, exp) = s.split_once(['e', 'E']).unwrap_or((s, "0"));
        let exp: i32 = exp.parse().unwrap();
        let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
        let digits = format!("{int}{frac}");
        let mut v = DD::ZERO;
        for ch in digits.chars() {
            v = v.mul_f64(10.0) + DD::from_f64(ch.to_digit(10).unwrap() as f64);
        }
        let k = exp - frac.len() as i32;
        let mut p = DD::ONE;
        for _ in 0..k.abs() {
            p = p.mul_f64(10.0);
        }
        if k >= 0 {
            v * p
        } else {
            v / p
        }
    }

    #[test]
    fn areas_in_double_double_match_the_mpmath_table() {
        // The truth table holds 20 significant digits: parse them in DD.
        let text = projcap_testkit::truth::AREA_CSV;
        let mut worst = 0.0f64;
        let mut n = 0;
        for line in text.lines().skip(1) {
            let v: Vec<&str> = line.split(',').collect();
            let (a, b): (f64, f64) = (v[0].parse().unwrap(), v[1].parse().unwrap());
            let truth = parse(v[2]);
            let Ok(cap) = Cap::<DD>::from_angles(DD::from_f64(a), DD::from_f64(b)) else {
                continue;
            };
            if truth.hi == 0.0 {
                continue;
            }
            let rel = ((cap.projected_solid_angle() - truth) / truth)
                .to_f64()
                .abs();
            if rel > 1e-18 {
                println!(
                    "α={a} β={b} rel={rel:e} {:?} {:?}",
                    cap.lune_method(),
                    cap.visibility()
                );
            }
            worst = worst.max(rel);
            n += 1;
        }
        assert!(n > 300);
        assert!(worst < 1e-18, "worst {worst:e}");
    }
}
