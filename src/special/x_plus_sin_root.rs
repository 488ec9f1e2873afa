//! The root φ ∈ [0, π/2] of 2φ + sin 2φ = c, with sin φ and cos φ, in one
//! evaluation.
//!
//! This is the inverse of the half-ellipse slice of the parallel map
//! (§4): with y = a_y sin φ the slice below height y has area
//! ½ a_x a_y (2φ + sin 2φ)/2, the same equation for every ellipse (§6).
//!
//! *Method (f32-class precision, on targets with f64 in hardware).* No
//! iteration: φ, sin φ and cos φ are each a polynomial of degree 6,
//! evaluated in f64 and rounded once (evaluated in f32 they would be off by
//! up to 3.4 ulp and not monotone where the branches meet). Up to
//! c = 0.6π they are odd or even in c (φ/c, sin φ / c and cos φ in c²,
//! so that tiny c keep their relative precision); beyond, where the root
//! closes on π/2 like the cube root of d = π − c, they are smooth in
//! q = (6d)^(1/3): e/q, cos φ / q and sin φ in q², with e = π − 2φ (the
//! remainder d taken from the caller, exact near c = π). The fits
//! (`tools/fit_x_plus_sin_root.py`: least maximum relative error against
//! the root at 40 digits) are within 8.7e-9 relative, under a tenth of an
//! f32 ulp. A sample's chain then has no sine, cosine, step or division
//! before its point, and a cube root only beyond 0.6π.
//!
//! *Method (f64 and wider; f32 on targets without f64 in hardware).* Up to
//! c = 3π/4 (three quarters of the samples of a full cap): the odd
//! polynomial guess φ₀ = c/4 + c³ Q(c²), Q of degree 5, fitted for least
//! relative error with the leading term c/4 fixed (relative error
//! ≤ 6.1e-7, absolute ≤ 4.2e-7: no cube root, and full relative precision
//! for tiny c). One sin/cos pair at φ₀ (§17's first-quadrant pair)
//! gives the residual f = 2φ₀ + 2 sin φ₀ cos φ₀ − c, f' = 4 cos²φ₀ and
//! f'' = −8 sin φ₀ cos φ₀, and one Halley step δ = 2 f f' / (2 f'² − f f'')
//! (cubic convergence: from the guess's error to ~1e-17, below f64
//! rounding). sin φ and cos φ at φ = φ₀ − δ are the rotation of the pair
//! at φ₀ by −δ, sin δ = δ and cos δ = 1 − δ²/2 to within δ³/6 ≤ 2e-18: no
//! second sin/cos.
//!
//! Beyond 3π/4, where the root closes on π/2 like the cube root of the
//! remainder d = π − c (taken from the caller, exact where c is close to
//! π), the equation is taken in e = π − 2φ: e − sin e = d. A residual in c
//! would be rounding noise there (|f| ~ ε π against f' → 0); this one,
//! `x_minus_sin(e₀) − d`, keeps d's relative precision, and so e and
//! cos φ = sin(e/2) keep theirs down to the smallest d. The guess
//! e₀ = q P(q²), q = (6d)^(1/3), is [`x_plus_sin_inverse`]'s series
//! (relative error ≤ 2.4e-7); one Halley step on it with the pair
//! sin(e₀/2), cos(e₀/2), rotated by −δ/2 as above; a step beyond 1e-6 e₀
//! (NaN included) is not taken. In f32 the pair is §17's polynomial and
//! the cube root the crate's f32 one: no libm call, whose f32 functions
//! work in f64, which those targets emulate. In f64 ([`guess_and_step_f64`])
//! the pair is §17's first-quadrant polynomial pair, q the fits' cube root where
//! 6d ≥ 2⁻¹⁴⁰ (libm's below), and Halley's step near π/2 one division: no
//! libm call on either branch but that rare cube root, so that a batch's
//! lanes take both branches as straight-line code (§18).
//!
//! *Error bound.* f32 by the fits: φ, sin φ and cos φ within 0.6 ulp
//! (measured 0.57, 0.54 and 0.52 on 200 000 points against f64 roots
//! computed without the fits); by the guess and step, the area fraction
//! within 3e-7. f64: |φ − φ*| ≤ 1e-15, and cos φ within 8 ulp relative
//! near π/2; the area fraction within a few ulps of c (tested against an
//! f64 bisection of the same equation, against a series for e − sin e
//! near π/2 and against mpmath through the maps).
//!
//! *Special cases.* c ≤ 0 or NaN gives φ = 0; d ≤ 0 (c ≥ π) gives φ = π/2.

use super::cbrt_f32;
use super::sin_cos_quadrant::sin_cos_quadrant;
use super::x_plus_sin_inverse::{remainder_root_guess, x_plus_sin_inverse_from_remainder};
use super::{horner, Table};
use super::{x_minus_sin_f32_series, x_minus_sin_series};
use crate::scalar::F64_IN_HARDWARE;
use crate::scalar::{is_at_most_f64, is_f32_class};
use crate::Scalar;

/// φ with its sine and cosine (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfAngleRoot<T> {
    /// φ ∈ [0, π/2].
    pub phi: T,
    /// sin φ.
    pub sin: T,
    /// cos φ ≥ 0.
    pub cos: T,
}

impl<T: Scalar> HalfAngleRoot<T> {
    /// φ = 0.
    fn at_zero() -> Self {
        Self {
            phi: T::ZERO,
            sin: T::ZERO,
            cos: T::ONE,
        }
    }

    /// φ = π/2 (the rounded constant, with the exact sine and cosine).
    fn at_right_angle() -> Self {
        Self {
            phi: T::FRAC_PI_2,
            sin: T::ONE,
            cos: T::ZERO,
        }
    }
}

/// Longest Halley step taken: the guess's error bound in φ (1.75e-6) with a
/// margin.
const MAX_STEP: f64 = 2.0e-6;

/// Q of the first guess φ₀ = c/4 + c³ Q(c²) on c ∈ [0, 3π/4] (reweighted
/// least squares on the root computed to 30 digits; relative error of φ₀
/// ≤ 6.1e-7 on a 3000-point check).
const Q_LOW: Table<6> = table![
    0.005_206_741_909_045_314,
    0.000_265_591_112_429_527_7,
    1.115_480_570_847_909e-5,
    3.812_879_384_779_679e-6,
    -4.945_882_129_728_672e-7,
    6.227_830_496_026_28e-8,
];

/// Where the polynomial guess ends: c = 3π/4.
const C_SPLIT: f64 = 0.75 * core::f64::consts::PI;

/// The first guess φ₀ (see the module documentation), for c ∈ (0, π) with
/// d = π − c: |φ₀ − φ| ≤ 1.75e-6, and relative ≤ 6.1e-7 below c = 3π/4.
#[inline]
pub(crate) fn first_guess<T: Scalar>(c: T, d: T) -> T {
    if first_guess_is_polynomial(c) {
        first_guess_polynomial(c)
    } else {
        first_guess_near_right_angle(d)
    }
}

/// Whether [`first_guess`] at c is its polynomial (c ≤ 3π/4).
#[inline(always)]
pub(crate) fn first_guess_is_polynomial<T: Scalar>(c: T) -> bool {
    c <= T::from_f64(C_SPLIT)
}

/// [`first_guess`] for c ≤ 3π/4: c/4 + c³ Q(c²), with no branch (a
/// batch's lanes take it as one vector, §18).
#[inline(always)]
pub(crate) fn first_guess_polynomial<T: Scalar>(c: T) -> T {
    let c2 = c * c;
    c * T::from_f64(0.25) + c * c2 * Q_LOW.horner(c2)
}

/// [`first_guess`] for c > 3π/4, from the remainder d = π − c: half of
/// [`x_plus_sin_inverse`](super::x_plus_sin_inverse)'s root.
#[inline(always)]
pub(crate) fn first_guess_near_right_angle<T: Scalar>(d: T) -> T {
    x_plus_sin_inverse_from_remainder(d) * T::HALF
}

/// Where the f32 method switches from c to the remainder: c = 0.6π.
const C_SPLIT_F32: f64 = 0.6 * core::f64::consts::PI;

/// f32 method, c ≤ 0.6π: φ/c as a polynomial in c² (max relative error 8.72e-09).
const PHI_LOW: [f64; 7] = [
    0.25000000216496215,
    0.005208275607704096,
    0.0002606657271070559,
    1.6265114152579724e-5,
    1.4976171937587336e-6,
    -1.651709669175924e-8,
    2.5308117074432396e-8,
];

/// f32 method, c ≤ 0.6π: sin φ / c in c² (max relative error 2.29e-09).
const SIN_LOW: [f64; 7] = [
    0.25000000056915145,
    0.002604151544326251,
    0.00010585937812677371,
    5.866240930650991e-6,
    4.7052556627284115e-7,
    -3.3480534220967547e-10,
    6.8526115821163184e-9,
];

/// f32 method, c ≤ 0.6π: cos φ in c² (max relative error 8.35e-09).
const COS_LOW: [f64; 7] = [
    0.9999999917102391,
    -0.03124978495137807,
    -0.001140231568476384,
    -6.401325043867301e-5,
    -5.51543429866544e-6,
    4.9332011528245025e-8,
    -8.824739302518051e-8,
];

/// f32 method, c > 0.6π: e/q in w = q², e = π − 2φ, q = (6(π − c))^(1/3) (max relative error 4.87e-09).
const E_HIGH: [f64; 7] = [
    1.0000000049003248,
    0.016666546870205978,
    0.0007147632869095148,
    3.8975344885566136e-5,
    2.982299215365903e-6,
    1.3381526486039758e-9,
    3.736214311587042e-8,
];

/// f32 method, c > 0.6π: cos φ / q in w (max relative error 5.54e-09).
const COS_HIGH: [f64; 7] = [
    0.4999999972116944,
    -0.012499933438822872,
    -0.0004243677127847888,
    -2.1631052563065903e-5,
    -1.6003004721005284e-6,
    -9.846291921324884e-10,
    -1.9510797917816344e-8,
];

/// f32 method, c > 0.6π: sin φ in w (max relative error 6.27e-09).
const SIN_HIGH: [f64; 7] = [
    0.9999999936886752,
    -0.1249998586855651,
    -0.0015630266961189066,
    -6.064426915755102e-5,
    -3.679792181729735e-6,
    -2.7723480001439023e-8,
    -3.627217304678215e-8,
];

/// x^(1/3) for a positive normal f64 x (here 6d, d ∈ [1e-45, 0.4π]: an
/// f32 remainder, so an f64 normal number).
///
/// *Method.* y ≈ x^(−1/3) from a third of a bit pattern subtracted from a
/// constant: that of x · 2⁹⁶ in f32 (normal for every x of the domain;
/// 0x54A2_329D, within 3.5 % of the root over every binade, tuned), so that
/// a batch's lanes take it as 32-bit integers, which the vector unit
/// divides (a 64-bit pattern's division is one lane at a time). Then
/// division-free Newton steps y ← y (4 − x y³)/3, each squaring the
/// relative error, times two: two in f32 (3.5 % → 2.4e-3 → 1.1e-5), y
/// scaled back by 2³², two in f64 (→ 2.6e-10 → rounding); and
/// x^(1/3) = x y², without a division. libm's `cbrt` is correctly
/// rounded, far beyond what the fits' 8.7e-9 need.
///
/// *Error bound.* 4 ulp (7.8e-16 relative, measured on 800 000 points of
/// the domain against libm's `cbrt`; tested to 2e-15).
///
/// *Special cases.* None on the domain. Zero, negative, subnormal or
/// non-finite x give a meaningless finite value or NaN: the caller never
/// passes them (d > 0 and finite is checked before).
#[inline(always)]
fn cube_root_of_positive(x: f64) -> f64 {
    cube_root_from_f32_part(x, inverse_cube_root_f32_part(x))
}

/// [`cube_root_of_positive`]'s f32 half: (x · 2⁹⁶)^(−1/3) to 1.1e-5, from
/// the seed and two f32 steps. A pass of its own in a batch, so that its
/// lanes fill f32 vectors (beside f64 work they would fill half).
#[inline(always)]
fn inverse_cube_root_f32_part(x: f64) -> f32 {
    const TWO_TO_96: f64 = 7.922816251426434e28; /* 2⁹⁶ */
    let xs = (x * TWO_TO_96) as f32;
    let mut ys = f32::from_bits(0x54A2_329D - xs.to_bits() / 3);
    for _ in 0..2 {
        ys = ys * (4.0 - xs * (ys * ys * ys)) * (1.0 / 3.0);
    }
    ys
}

/// [`cube_root_of_positive`]'s f64 half: y = `ys` · 2³², two f64 steps,
/// then x y².
#[inline(always)]
fn cube_root_from_f32_part(x: f64, ys: f32) -> f64 {
    const TWO_TO_32: f64 = 4294967296.0; /* 2³² */
    let mut y = f64::from(ys) * TWO_TO_32;
    for _ in 0..2 {
        y = y * (4.0 - x * (y * y * y)) * (1.0 / 3.0);
    }
    x * y * y
}

/// The f32 method (see the module documentation): (φ, sin φ, cos φ) from
/// the fits, in f64, for c ∈ (0, π) with d = π − c.
#[inline]
fn direct_in_f64(c: f64, d: f64) -> (f64, f64, f64) {
    if c <= C_SPLIT_F32 {
        let u = c * c;
        (
            c * horner(&PHI_LOW, u),
            c * horner(&SIN_LOW, u),
            horner(&COS_LOW, u),
        )
    } else {
        let q = cube_root_of_positive(6.0 * d);
        let w = q * q;
        let e = q * horner(&E_HIGH, w);
        (
            core::f64::consts::FRAC_PI_2 - 0.5 * e,
            horner(&SIN_HIGH, w),
            q * horner(&COS_HIGH, w),
        )
    }
}

/// Solves 2φ + sin 2φ = `c` for φ ∈ [0, π/2], given also the remainder
/// `d` = π − c (formed by the caller without cancellation); see the module
/// documentation.
#[inline]
pub fn x_plus_sin_root<T: Scalar>(c: T, d: T) -> HalfAngleRoot<T> {
    if !(c > T::ZERO) {
        return HalfAngleRoot::at_zero();
    }
    if !(d > T::ZERO) {
        return HalfAngleRoot::at_right_angle();
    }
    if uses_fits::<T>() {
        // f32-class precision: the fits, in f64, are below a tenth of its
        // ulp; no sine, cosine or step.
        let (phi, sp, cp) = direct_in_f64(c.to_f64(), d.to_f64());
        return HalfAngleRoot {
            phi: T::from_f64(phi).clamp_to(T::ZERO, T::FRAC_PI_2),
            sin: T::from_f64(sp).clamp01(),
            cos: T::from_f64(cp).clamp01(),
        };
    }
    if is_f64_class::<T>() {
        return guess_and_step_f64(c, d);
    }
    guess_and_step(c, d)
}

/// sin φ and cos φ of [`x_plus_sin_root`] in every lane of a batch (§18),
/// bit for bit: a full cap's chord point needs no φ.
///
/// With the f32 fits, each lane evaluates both of `direct_in_f64`'s
/// branches and keeps the one its c selects, so that the fits' pass has no
/// jump and vectorises: a full cap's samples fall on either side of
/// c = 0.6π at random, where a jump would be mispredicted. Each pass keeps
/// to one width where it can, so that its lanes fill their vectors: the
/// cube roots' f32 half, their f64 half, the fits (rounded to T as they
/// are kept), then T's clamps. Elsewhere lane by lane. Special cases as
/// [`x_plus_sin_root`]'s.
#[inline(always)]
pub(crate) fn x_plus_sin_root_sin_cos_lanes<T: Scalar, const N: usize>(
    c: &[T; N],
    d: &[T; N],
    out: &mut [(T, T); N],
) {
    if is_f64_class::<T>() {
        guess_and_step_f64_lanes(c, d, out);
        return;
    }
    if !uses_fits::<T>() {
        for ((o, &c), &d) in out.iter_mut().zip(c).zip(d) {
            let r = x_plus_sin_root(c, d);
            *o = (r.sin, r.cos);
        }
        return;
    }
    // The high branch's q = (6d)^(1/3), in every lane: meaningless where
    // d ≤ 0 or the low branch is taken, and then not kept.
    let mut ys = [0.0f32; N];
    for (ys, &d) in ys.iter_mut().zip(d) {
        *ys = inverse_cube_root_f32_part(6.0 * d.to_f64());
    }
    let mut q = [0.0f64; N];
    for ((q, &d), &ys) in q.iter_mut().zip(d).zip(&ys) {
        *q = cube_root_from_f32_part(6.0 * d.to_f64(), ys);
    }
    // Both branches' fits, one kept by a select rather than a jump, and
    // rounded to T here (so that the next pass is T's alone and fills its
    // vectors).
    let mut fits = [(T::ZERO, T::ZERO); N];
    for ((f, &c), &q) in fits.iter_mut().zip(c).zip(&q) {
        let c = c.to_f64();
        let (u, w) = (c * c, q * q);
        let low = c <= C_SPLIT_F32;
        let sin_low = c * horner(&SIN_LOW, u);
        let sin_high = horner(&SIN_HIGH, w);
        let cos_low = horner(&COS_LOW, u);
        let cos_high = q * horner(&COS_HIGH, w);
        *f = (
            T::from_f64(if low { sin_low } else { sin_high }),
            T::from_f64(if low { cos_low } else { cos_high }),
        );
    }
    // `x_plus_sin_root`'s rounding, clamps and special cases.
    for (((o, &c), &d), &(sp, cp)) in out.iter_mut().zip(c).zip(d).zip(&fits) {
        let (zero, right) = (!(c > T::ZERO), !(d > T::ZERO));
        let (sp, cp) = (sp.clamp01(), cp.clamp01());
        *o = (
            if zero {
                T::ZERO
            } else if right {
                T::ONE
            } else {
                sp
            },
            if zero {
                T::ONE
            } else if right {
                T::ZERO
            } else {
                cp
            },
        );
    }
}

/// Whether [`x_plus_sin_root`] takes the fits for T.
#[inline]
fn uses_fits<T: Scalar>() -> bool {
    F32_FITS_IN_F64 && is_f32_class::<T>()
}

/// Whether f32 roots come from the fits evaluated in f64: on targets with
/// f64 arithmetic in hardware ([`F64_IN_HARDWARE`]). Elsewhere (32-bit Arm
/// and RISC-V microcontrollers, GPUs) f64 is emulated or slow, and f32
/// takes the guess and Halley step of [`guess_and_step`], whose f32
/// operations are native.
const F32_FITS_IN_F64: bool = F64_IN_HARDWARE;

/// The root from the first guess, one sin/cos pair and one Halley step
/// (the f64 method of the module documentation), for c ∈ (0, π), d = π − c.
#[inline]
fn guess_and_step<T: Scalar>(c: T, d: T) -> HalfAngleRoot<T> {
    if !first_guess_is_polynomial(c) {
        return step_near_right_angle(d);
    }
    let phi0 = first_guess_polynomial(c);
    let (sp, cp) = sin_cos_quadrant(phi0);
    let (num, den) = low_step_fraction(c, phi0, sp, cp);
    let mut delta = num / den;
    if !(delta.abs() <= T::from_f64(MAX_STEP)) {
        delta = T::ZERO;
    }
    let phi = phi0 - delta;
    if !(phi < T::FRAC_PI_2) {
        return HalfAngleRoot::at_right_angle();
    }
    if !(phi > T::ZERO) {
        return HalfAngleRoot::at_zero();
    }
    let (sin, cos) = rotate_back(sp, cp, delta);
    HalfAngleRoot {
        phi,
        sin: sin.clamp01(),
        cos: cos.clamp01(),
    }
}

/// Longest Halley step taken near the right angle, relative to e₀: the
/// guess's relative error bound (2.4e-7) with a margin.
const MAX_RELATIVE_E_STEP: f64 = 1.0e-6;

/// [`guess_and_step`] for c > 3π/4 (§15), in e = π − 2φ, which solves
/// e − sin e = d: the residual `x_minus_sin(e₀) − d` keeps d's relative
/// precision, so e, and cos φ = sin(e/2), keep theirs as φ closes on π/2
/// (a residual in c would be rounding noise of ε π there). The guess e₀ of
/// [`remainder_root_guess`], the pair sin(e₀/2), cos(e₀/2), and one Halley
/// step in the form δ = n / (1 − n cos(e₀/2) / (2 sin(e₀/2))),
/// n = g / g′, g′ = 1 − cos e₀ = 2 sin²(e₀/2), g″ = sin e₀ (no product of
/// two small terms to underflow); the pair is rotated by −δ/2.
#[inline]
fn step_near_right_angle<T: Scalar>(d: T) -> HalfAngleRoot<T> {
    // f32's cube root in f32 (libm's `cbrtf` works in f64, which the
    // targets that take this method emulate).
    let six_d = T::from_f64(6.0) * d;
    let q = if is_f32_class::<T>() {
        T::from_f64(f64::from(cbrt_f32(six_d.to_f64() as f32)))
    } else {
        six_d.cbrt()
    };
    let e0 = remainder_root_guess(q);
    let (sh, ch) = sin_cos_quadrant(e0 * T::HALF);
    // f32's shorter series of e − sin e where it is enough.
    let series = || {
        if is_f32_class::<T>() {
            x_minus_sin_f32_series(e0)
        } else {
            x_minus_sin_series(e0)
        }
    };
    let (num, den) = high_newton_fraction(d, e0, sh, ch, series);
    let n = num / den;
    // Halley's factor 1/(1 − n g″/(2g′)) differs from 1 by about the
    // guess's relative error (2.4e-7): f32 takes Newton's step, whose
    // error (5.8e-14 e) is below its rounding, without the division.
    let mut delta = if is_f32_class::<T>() {
        n
    } else {
        n / (T::ONE - n * ch / (T::TWO * sh))
    };
    // Skip a step the guess's error cannot need (NaN included).
    if !(delta.abs() <= T::from_f64(MAX_RELATIVE_E_STEP) * e0) {
        delta = T::ZERO;
    }
    let e = e0 - delta;
    if !(e > T::ZERO) {
        return HalfAngleRoot::at_right_angle();
    }
    // cos φ = sin(e/2), sin φ = cos(e/2), e/2 = e₀/2 − δ/2.
    let (cos, sin) = rotate_back(sh, ch, delta * T::HALF);
    HalfAngleRoot {
        phi: (T::FRAC_PI_2 - e * T::HALF).clamp_to(T::ZERO, T::FRAC_PI_2),
        sin: sin.clamp01(),
        cos: cos.clamp01(),
    }
}

/// Whether T is f64 itself (neither f32-class nor the lab's wider types):
/// the f64 method of [`guess_and_step_f64`], whose lanes vectorise.
#[inline(always)]
fn is_f64_class<T: Scalar>() -> bool {
    is_at_most_f64::<T>() && !is_f32_class::<T>()
}

/// Where [`cube_root_f64`] leaves the crate's cube root for libm's: below
/// 2⁻¹⁴⁰ and above 2³⁰, so that the seed's f32 image x · 2⁹⁶ is normal and
/// finite with a margin (it is from 2⁻²²² to 2³²).
const FAST_CUBE_RANGE: (f64, f64) = (
    7.174_648_137_343_064e-43, /* 2⁻¹⁴⁰ */
    1_073_741_824.0,           /* 2³⁰ */
);

/// Whether [`cube_root_f64`] takes [`cube_root_of_positive`] at x (NaN:
/// not).
#[inline(always)]
fn in_fast_cube_range(x: f64) -> bool {
    x >= FAST_CUBE_RANGE.0 && x <= FAST_CUBE_RANGE.1
}

/// x^(1/3) for x ≥ 0 in f64 (T f64, the value in T): [`cube_root_of_positive`]
/// (an f32 seed and division-free steps, straight-line code that a
/// batch's lanes take as vectors; within 4 ulp) on [2⁻¹⁴⁰, 2³⁰], libm's
/// correctly rounded `cbrt` elsewhere (0, and tiny or huge x: rare). The
/// cube root of §15's f64 method and of the f64 first guesses (§16), whose
/// steps need no more.
#[inline(always)]
pub(crate) fn cube_root_f64<T: Scalar>(x: T) -> T {
    if in_fast_cube_range(x.to_f64()) {
        T::from_f64(cube_root_of_positive(x.to_f64()))
    } else {
        x.cbrt()
    }
}

/// The f64 method's Halley step for c ≤ 3π/4 as a fraction (numerator,
/// denominator): δ = 2 f f′ / (2 f′² − f f″) for f = 2φ₀ + sin 2φ₀ − c,
/// f′ = 4 cos²φ₀, f″ = −8 sin φ₀ cos φ₀, from the pair at φ₀.
#[inline(always)]
fn low_step_fraction<T: Scalar>(c: T, phi0: T, sp: T, cp: T) -> (T, T) {
    let spcp = sp * cp;
    let f = T::TWO * (phi0 + spcp) - c;
    let df = T::from_f64(4.0) * cp * cp;
    let ddf = T::from_f64(-8.0) * spcp;
    (T::TWO * f * df, T::TWO * df * df - f * ddf)
}

/// The Newton quotient beyond 3π/4 as a fraction: n = g / g′ for
/// g = e₀ − sin e₀ − d, g′ = 1 − cos e₀ = 2 sin²(e₀/2), from the pair
/// sin(e₀/2), cos(e₀/2) (§15). e − sin e is `series` below 1 (where the
/// difference would cancel), called only there, and from the pair above;
/// a batch's lanes pass a value formed in every lane and keep one by a
/// select.
#[inline(always)]
fn high_newton_fraction<T: Scalar>(
    d: T,
    e0: T,
    sh: T,
    ch: T,
    series: impl FnOnce() -> T,
) -> (T, T) {
    let g = if e0 < T::ONE {
        series()
    } else {
        e0 - T::TWO * sh * ch
    };
    (g - d, T::TWO * sh * sh)
}

/// Halley's step δ = n / (1 − n g″/(2 g′)) from Newton's quotient n, with
/// g″/(2 g′) = cos(e₀/2) / (2 sin(e₀/2)), in the form 2 sin(e₀/2) n /
/// (2 sin(e₀/2) − n cos(e₀/2)): one division, and no product of two small
/// terms to underflow (sin(e₀/2) ≥ 1.5e-108 for every f64 d > 0).
#[inline(always)]
fn halley_from_newton<T: Scalar>(n: T, sh: T, ch: T) -> T {
    let sh2 = T::TWO * sh;
    sh2 * n / (sh2 - n * ch)
}

/// (sin, cos) of a − r from the pair (`s`, `c`) at a, for a step r small
/// enough that sin r = r and cos r = 1 − r²/2 to within r³/6 (the steps'
/// bounds make that below f64's rounding): no second sine and cosine.
#[inline(always)]
fn rotate_back<T: Scalar>(s: T, c: T, r: T) -> (T, T) {
    let k = T::ONE - T::HALF * r * r;
    (s * k - c * r, c * k + s * r)
}

/// The f64 method (module documentation) for c ∈ (0, π), d = π − c: up to
/// 3π/4 the polynomial guess, §17's first-quadrant pair (degrees 13 and 14
/// in f64, no range reduction, no branch) and one Halley step; beyond, in
/// e = π − 2φ on e − sin e = d, the remainder's guess from q = (6d)^(1/3)
/// ([`cube_root_f64`]), the pair at e₀/2 and Halley's step. The same
/// operations as [`guess_and_step_f64_lanes`], so its bits.
#[inline]
fn guess_and_step_f64<T: Scalar>(c: T, d: T) -> HalfAngleRoot<T> {
    if first_guess_is_polynomial(c) {
        /* c ≤ 3π/4 */
        let phi0 = first_guess_polynomial(c);
        let (sp, cp) = sin_cos_quadrant(phi0);
        let (num, den) = low_step_fraction(c, phi0, sp, cp);
        let mut delta = num / den;
        // Skip a step the guess's error cannot need (NaN included).
        if !(delta.abs() <= T::from_f64(MAX_STEP)) {
            delta = T::ZERO;
        }
        // φ₀ ≤ 0.69 here, and the step is the guess's error (within
        // 6.1e-7 φ₀): φ is in (0, π/2) but where c/4 underflows (φ₀ = 0,
        // δ = −0: the pair is (0, 1) exactly).
        let (sin, cos) = rotate_back(sp, cp, delta);
        return HalfAngleRoot {
            phi: (phi0 - delta).clamp_to(T::ZERO, T::FRAC_PI_2),
            sin: sin.clamp01(),
            cos: cos.clamp01(),
        };
    }
    /* 3π/4 < c < π */
    let q = cube_root_f64(T::from_f64(6.0) * d);
    let e0 = remainder_root_guess(q);
    let (sh, ch) = sin_cos_quadrant(e0 * T::HALF);
    let (num, den) = high_newton_fraction(d, e0, sh, ch, || x_minus_sin_series(e0));
    let mut delta = halley_from_newton(num / den, sh, ch);
    if !(delta.abs() <= T::from_f64(MAX_RELATIVE_E_STEP) * e0) {
        delta = T::ZERO;
    }
    // e₀ > 0 (q > 0 for every d > 0) and |δ| ≤ 10⁻⁶ e₀: e > 0.
    let e = e0 - delta;
    // cos φ = sin(e/2), sin φ = cos(e/2), e/2 = e₀/2 − δ/2.
    let (cos, sin) = rotate_back(sh, ch, delta * T::HALF);
    HalfAngleRoot {
        phi: (T::FRAC_PI_2 - e * T::HALF).clamp_to(T::ZERO, T::FRAC_PI_2),
        sin: sin.clamp01(),
        cos: cos.clamp01(),
    }
}

/// [`guess_and_step_f64`]'s sin φ and cos φ in every lane of a batch
/// (§18), bit for bit: both branches in every lane, one kept by selects,
/// so that the lanes run as straight-line code and vectorise (a batch's c
/// fall on either side of 3π/4 at random, where a jump would be
/// mispredicted). Passes: the cube roots' f32 half, their f64 half,
/// libm's cube root where 6d is outside [2⁻¹⁴⁰, 2³⁰] ([`cube_root_f64`];
/// rare), then the guesses, the one pair each lane needs (at φ₀ or at
/// e₀/2), the steps and the rotations.
#[inline(always)]
fn guess_and_step_f64_lanes<T: Scalar, const N: usize>(
    c: &[T; N],
    d: &[T; N],
    out: &mut [(T, T); N],
) {
    let mut six_d = [T::ZERO; N];
    for (x, &d) in six_d.iter_mut().zip(d) {
        *x = T::from_f64(6.0) * d;
    }
    let mut ys = [0.0f32; N];
    for (ys, &x) in ys.iter_mut().zip(&six_d) {
        *ys = inverse_cube_root_f32_part(x.to_f64());
    }
    // q in every lane: meaningless where the low branch is taken or d ≤ 0,
    // and then not kept.
    let mut q = [T::ZERO; N];
    for ((q, &x), &ys) in q.iter_mut().zip(&six_d).zip(&ys) {
        *q = T::from_f64(cube_root_from_f32_part(x.to_f64(), ys));
    }
    for (q, &x) in q.iter_mut().zip(&six_d) {
        if !in_fast_cube_range(x.to_f64()) {
            *q = x.cbrt();
        }
    }
    for (((o, &c), &d), &q) in out.iter_mut().zip(c).zip(d).zip(&q) {
        let low = first_guess_is_polynomial(c);
        let phi0 = first_guess_polynomial(c);
        let e0 = remainder_root_guess(q);
        let (sa, ca) = sin_cos_quadrant(if low { phi0 } else { e0 * T::HALF });
        let (num_low, den_low) = low_step_fraction(c, phi0, sa, ca);
        let series = x_minus_sin_series(e0);
        let (num_high, den_high) = high_newton_fraction(d, e0, sa, ca, || series);
        let quotient = if low { num_low } else { num_high } / if low { den_low } else { den_high };
        let halley_high = halley_from_newton(quotient, sa, ca);
        let (mut delta, bound) = if low {
            (quotient, T::from_f64(MAX_STEP))
        } else {
            (halley_high, T::from_f64(MAX_RELATIVE_E_STEP) * e0)
        };
        if !(delta.abs() <= bound) {
            delta = T::ZERO;
        }
        let (s1, c1) = rotate_back(sa, ca, if low { delta } else { delta * T::HALF });
        let (sin, cos) = if low { (s1, c1) } else { (c1, s1) };
        // `x_plus_sin_root`'s special cases, in its order.
        *o = if !(c > T::ZERO) {
            (T::ZERO, T::ONE)
        } else if !(d > T::ZERO) {
            (T::ONE, T::ZERO)
        } else {
            (sin.clamp01(), cos.clamp01())
        };
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::{cube_root_of_positive, x_plus_sin_root, x_plus_sin_root_sin_cos_lanes};
    use crate::Scalar;
    use core::f64::consts::PI;

    /// The lanes' sines and cosines are `x_plus_sin_root`'s bit for bit, in
    /// every lane of a batch that mixes both branches of the fits (c on
    /// either side of 0.6π, and on it), the special cases (c ≤ 0, d ≤ 0,
    /// NaN) and tiny and near-π arguments; in f32 (the fits) and f64
    /// (lane by lane).
    #[test]
    fn lanes_are_the_root_bit_for_bit() {
        fn check<T: Scalar>() {
            let mut cs = std::vec::Vec::new();
            let split = 0.6 * PI;
            for c in [0.0, -1.0, f64::NAN, 1e-30, 1e-7, split, PI, 4.0] {
                cs.push((c, PI - c));
            }
            cs.push((split, 0.0));
            cs.push((1.0, f64::NAN));
            cs.push((PI - 1e-7, 1e-7));
            cs.push((PI - 1e-30, 1e-30));
            for i in 0..=2000 {
                let c = PI * i as f64 / 2000.0;
                cs.push((c, PI - c));
            }
            for chunk in cs.chunks(16) {
                let mut c = [T::ZERO; 16];
                let mut d = [T::ZERO; 16];
                for (k, &(ck, dk)) in chunk.iter().enumerate() {
                    (c[k], d[k]) = (T::from_f64(ck), T::from_f64(dk));
                }
                let mut out = [(T::ZERO, T::ZERO); 16];
                x_plus_sin_root_sin_cos_lanes(&c, &d, &mut out);
                for k in 0..16 {
                    let r = x_plus_sin_root(c[k], d[k]);
                    let (sin, cos) = out[k];
                    assert!(
                        sin.to_f64().to_bits() == r.sin.to_f64().to_bits()
                            && cos.to_f64().to_bits() == r.cos.to_f64().to_bits(),
                        "{} c = {:e}, d = {:e}: {:?} against {:?}",
                        T::NAME,
                        c[k].to_f64(),
                        d[k].to_f64(),
                        (sin.to_f64(), cos.to_f64()),
                        (r.sin.to_f64(), r.cos.to_f64())
                    );
                }
            }
        }
        check::<f32>();
        #[cfg(feature = "micromath")]
        check::<crate::FastF32>();
        check::<f64>();
    }

    /// The cube root of the f32 fits' argument 6d, d ∈ [1e-45, 0.4π],
    /// within 2e-15 relative of libm's correctly rounded `cbrt` (an
    /// independent evaluation): on a log-uniform and a uniform grid, and at
    /// the ends.
    #[test]
    fn cube_root_within_a_few_ulps_of_libm() {
        let top = 6.0 * 0.4 * PI;
        let n = 40_000;
        let mut worst = 0.0f64;
        for i in 0..=n {
            let f = i as f64 / n as f64;
            let lo = 6.0 * f32::from_bits(1) as f64;
            for x in [lo * (top / lo).powf(f), top * f.max(1e-9)] {
                let want = libm::cbrt(x);
                worst = worst.max((cube_root_of_positive(x) / want - 1.0).abs());
            }
        }
        assert!(worst <= 2e-15, "worst relative error {worst:e}");
    }

    /// `cube_root_f64` within 2e-15 of libm's `cbrt` over its fast range
    /// [2⁻¹⁴⁰, 2³⁰] (log-uniform, and every power of two there with its
    /// neighbours), and libm's own bits outside it (0, subnormals, tiny
    /// and huge x, ∞) and at NaN.
    #[test]
    fn cube_root_f64_is_within_a_few_ulps_of_libm_everywhere() {
        use super::cube_root_f64;
        let (lo, hi) = (2f64.powi(-140), 2f64.powi(30));
        let mut worst = 0.0f64;
        let mut xs = std::vec::Vec::new();
        for i in 0..=40_000 {
            xs.push(lo * (hi / lo).powf(i as f64 / 40_000.0));
        }
        for k in -140..=30 {
            let x = 2f64.powi(k);
            xs.extend([
                x,
                f64::from_bits(x.to_bits() - 1),
                f64::from_bits(x.to_bits() + 1),
            ]);
        }
        for x in xs {
            let want = libm::cbrt(x);
            worst = worst.max((cube_root_f64(x) / want - 1.0).abs());
        }
        assert!(worst <= 2e-15, "worst relative error {worst:e}");
        for x in [
            0.0,
            5e-324,
            1e-300,
            lo / 2.0,
            hi * 2.0,
            1e300,
            f64::INFINITY,
        ] {
            assert_eq!(cube_root_f64(x).to_bits(), libm::cbrt(x).to_bits(), "{x:e}");
        }
        assert!(cube_root_f64(f64::NAN).is_nan());
    }

    /// Bisection of 2φ + sin 2φ = c in f64 (independent of the guess).
    fn bisect(c: f64) -> f64 {
        let (mut lo, mut hi) = (0.0f64, PI / 2.0);
        for _ in 0..200 {
            let m = 0.5 * (lo + hi);
            if 2.0 * m + (2.0 * m).sin() < c {
                lo = m;
            } else {
                hi = m;
            }
        }
        0.5 * (lo + hi)
    }

    #[test]
    fn matches_bisection_f64_and_f32() {
        let mut worst64 = 0.0f64;
        let mut worst32 = 0.0f64;
        for k in 1..20_000 {
            let g = k as f64 / 20_000.0;
            let c = PI * g;
            let truth = bisect(c);
            let r = x_plus_sin_root(c, PI * (1.0 - g));
            // Error in the area fraction: the equation's own measure.
            let area = |p: f64| (2.0 * p + (2.0 * p).sin()) / PI;
            worst64 = worst64.max((area(r.phi) - g).abs());
            assert!((r.sin - r.phi.sin()).abs() < 1e-15, "{g}");
            assert!((r.cos - r.phi.cos()).abs() < 1e-15, "{g}");
            // In φ, to the resolution the equation allows: rounding noise
            // of ~ε π in the residual over the slope 4 cos²φ.
            let slope = 4.0 * truth.cos().powi(2);
            assert!(
                (r.phi - truth).abs() * slope < 4e-15,
                "{g} {} {truth}",
                r.phi
            );
            // f32 by both methods: the fits of this target and the guess
            // and step of targets without hardware f64.
            let (c32, d32) = ((PI * g) as f32, (PI * (1.0 - g)) as f32);
            for r32 in [x_plus_sin_root(c32, d32), super::guess_and_step(c32, d32)] {
                worst32 = worst32.max((area(r32.phi as f64) - g).abs());
                assert!((r32.sin as f64 - (r32.phi as f64).sin()).abs() < 2e-7);
            }
        }
        assert!(worst64 < 4e-16, "{worst64}");
        assert!(worst32 < 3e-7, "{worst32}");
    }

    /// The first guess within the bound the Halley step's guard assumes
    /// (1.75e-6 absolute), and within 6.1e-7 relative on the polynomial's
    /// range (so that one step reaches f64 precision for tiny c too).
    #[test]
    fn first_guess_within_its_bounds() {
        let mut worst_abs = 0.0f64;
        let mut worst_rel = 0.0f64;
        for k in 1..20_000 {
            let g = k as f64 / 20_000.0;
            let truth = bisect(PI * g);
            let guess = super::first_guess(PI * g, PI * (1.0 - g));
            worst_abs = worst_abs.max((guess - truth).abs());
            // The documented split, 3π/4, written out: not read from the
            // code under test.
            if g <= 0.75 {
                worst_rel = worst_rel.max((guess - truth).abs() / truth);
            }
        }
        for e in 1..=30 {
            let c = 10f64.powi(-e);
            let guess = super::first_guess(c, PI - c);
            worst_rel = worst_rel.max((guess - bisect(c)).abs() / bisect(c));
        }
        assert!(worst_abs < 1.75e-6, "{worst_abs}");
        assert!(worst_rel < 6.2e-7, "{worst_rel}");
    }

    /// e = π − 2φ from the remainder d = π − c: e − sin e = d, by Newton on
    /// the series Σ (−1)ᵏ e^(2k+3)/(2k+3)! (no cancellation; d ≤ π/2).
    fn e_from_remainder(d: f64) -> f64 {
        let mut e = (6.0 * d).cbrt();
        for _ in 0..50 {
            let (mut term, mut f, mut df) = (e * e * e / 6.0, 0.0, 0.0);
            for k in 0..30 {
                f += term;
                df += term * (2 * k + 3) as f64 / e;
                term *= -e * e / (((2 * k + 4) * (2 * k + 5)) as f64);
            }
            e -= (f - d) / df;
        }
        e
    }

    /// The f32 method (fits evaluated in f64, no step) against f64 truths
    /// independent of the fits (bisection in c up to c = 0.6π, Newton on the
    /// series in the remainder d above, each from the input the method
    /// takes there, as the two f32 inputs need not add up to π): φ, sin φ
    /// and cos φ each within 0.6 ulp of their f32 values (relative: near
    /// c = 0 and c = π, sin φ and cos φ are tiny), on 200 000 points and at
    /// powers of ten towards both ends.
    #[test]
    fn f32_method_is_within_an_ulp() {
        let ulps = |got: f32, truth: f64| {
            let ulp = f32::EPSILON as f64 * truth.abs().max(f32::MIN_POSITIVE as f64);
            (got as f64 - truth).abs() / ulp
        };
        let mut worst = [0.0f64; 3];
        let mut check = |c: f32, d: f32| {
            let truth = if (c as f64) <= super::C_SPLIT_F32 {
                let phi = bisect(c as f64);
                [phi, phi.sin(), phi.cos()]
            } else {
                let e = e_from_remainder(d as f64);
                [PI / 2.0 - e / 2.0, (e / 2.0).cos(), (e / 2.0).sin()]
            };
            let r = fits(c, d);
            for (k, got) in r.into_iter().enumerate() {
                worst[k] = worst[k].max(ulps(got, truth[k]));
            }
        };
        for k in 1..200_000 {
            let g = k as f64 / 200_000.0;
            check((PI * g) as f32, (PI * (1.0 - g)) as f32);
        }
        for e in 1..=30 {
            let small = 10f64.powi(-e);
            check(small as f32, (PI - small) as f32);
            check((PI - small) as f32, small as f32);
        }
        std::println!("worst ulps (φ, sin φ, cos φ): {worst:.3?}");
        assert!(worst.iter().all(|&w| w <= 0.6), "{worst:?}");
    }

    /// The f32 method's (φ, sin φ, cos φ) as `x_plus_sin_root` returns
    /// them: on the hosts the tests run on (f64 in hardware), the fits.
    fn fits(c: f32, d: f32) -> [f32; 3] {
        let r = x_plus_sin_root(c, d);
        [r.phi, r.sin, r.cos]
    }

    /// The f32 method is monotone where its branches meet (c = 0.6π): over
    /// the 20 000 f32 values of c around it, φ and sin φ never decrease
    /// and cos φ never increases.
    #[test]
    fn f32_method_is_monotone_across_the_split() {
        let mut c = (0.6 * PI) as f32;
        for _ in 0..10_000 {
            c = f32::from_bits(c.to_bits() - 1);
        }
        let mut prev = fits(c, (PI - c as f64) as f32);
        for _ in 0..20_000 {
            c = f32::from_bits(c.to_bits() + 1);
            let r = fits(c, (PI - c as f64) as f32);
            assert!(r[0] >= prev[0] && r[1] >= prev[1] && r[2] <= prev[2], "{c}");
            prev = r;
        }
    }

    /// Near φ = π/2 the f64 root keeps cos φ's relative precision: for e
    /// from 1e-100 to 1.7 (d down to 1e-301, far below f32's range),
    /// d = e − sin e by its Taylor series summed here to convergence
    /// (every term positive in pairs, no cancellation), and cos φ against
    /// sin(e/2) from libm, within 8 ulp; and the f32 guess and step (the
    /// microcontrollers' method) within 1.5 f32 ulp (measured 0.96; the
    /// guess alone, 2.4e-7 relative, is 2 ulp). (A step on
    /// 2φ + sin 2φ − c could not: its residual is rounding noise of ε π
    /// there.)
    #[test]
    fn near_the_right_angle_cos_keeps_its_relative_precision() {
        let x_minus_sin = |e: f64| {
            let (mut term, mut sum, mut k) = (e * e * e / 6.0, 0.0f64, 1.0f64);
            while term.abs() > 1e-20 * sum.abs().max(f64::MIN_POSITIVE) {
                sum += term;
                term *= -e * e / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
                k += 1.0;
            }
            sum
        };
        let (mut worst64, mut worst32) = (0.0f64, 0.0f64);
        for i in 0..=2000 {
            let e = 10f64.powf(-100.0 + 100.23 * i as f64 / 2000.0);
            let d = x_minus_sin(e);
            if d >= PI / 4.0 {
                break;
            }
            let want = (0.5 * e).sin();
            let r = x_plus_sin_root(PI - d, d);
            worst64 = worst64.max(((r.cos - want) / want).abs() / f64::EPSILON);
            let r32 = super::guess_and_step((PI - d) as f32, d as f32);
            let want32 = want;
            if d as f32 > f32::MIN_POSITIVE * 1e6 {
                let rel = ((r32.cos as f64 - want32) / want32).abs() / f32::EPSILON as f64;
                worst32 = worst32.max(rel);
            }
        }
        assert!(worst64 <= 8.0, "f64: {worst64} ulp");
        assert!(worst32 <= 1.5, "f32 guess and step: {worst32} ulp");
    }

    #[test]
    fn ends_and_nan() {
        let r = x_plus_sin_root(f64::NAN, f64::NAN);
        assert_eq!((r.phi, r.sin, r.cos), (0.0, 0.0, 1.0));
        let r = x_plus_sin_root(PI, 0.0);
        assert_eq!((r.phi, r.sin, r.cos), (PI / 2.0, 1.0, 0.0));
        let r = x_plus_sin_root(1e-30f32, core::f32::consts::PI);
        assert!((r.phi / 2.5e-31 - 1.0).abs() < 1e-6, "{}", r.phi);
    }
}
