//! CUDA kernels (PTX) over projcap: one cap per thread, n × n stratified
//! samples at the cell centres, directions (local frame, 3 values each)
//! and pdfs written to global buffers.
//!
//! Each kernel's arguments: `caps` holds (α, β) pairs, `n_caps` of them;
//! `n` is the stratification (n² samples a cap); `dirs` has room for
//! 3 n² `n_caps` values and `pdfs` for n² `n_caps`. Sample k of cap i is at
//! `dirs[3 (i n² + k) ..]`, `pdfs[i n² + k]`. A cap out of the domain, or
//! hidden, writes zeros (pdf 0: no sample).
//!
//! The f32 kernels use `FastF32` (f32-only trigonometry): libm's f32
//! functions work in f64 inside, which consumer GPUs run at a fraction of
//! the f32 rate. `check-ptx.sh` counts what f64 remains.
#![no_std]
#![feature(abi_ptx, stdarch_nvptx)]

use core::arch::nvptx;
#[cfg(feature = "f32")]
use projcap::{AutoMap, FastF32, RadialMap};
use projcap::{Cap, ParallelMap, Sampler, Scalar};

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    // The core has no reachable panic; trap if one were ever reached.
    // SAFETY: `trap` ends the thread; it has no precondition.
    unsafe { nvptx::trap() }
}

/// This thread's index in the grid.
///
/// # Safety
/// Reads the special registers of the launch; valid in a kernel.
#[inline(always)]
unsafe fn thread_index() -> usize {
    // SAFETY: the special registers are defined in every kernel launch.
    unsafe {
        nvptx::_block_idx_x() as usize * nvptx::_block_dim_x() as usize
            + nvptx::_thread_idx_x() as usize
    }
}

/// The shared body: cap `i` from `caps`, its map by `make`, n² samples.
///
/// # Safety
/// The buffers have the sizes the module documentation states.
#[inline(always)]
unsafe fn sample_cap<T: Scalar, M: Sampler<T>>(
    caps: *const T,
    n_caps: u32,
    n: u32,
    dirs: *mut T,
    pdfs: *mut T,
    make: impl Fn(Cap<T>) -> M,
) {
    // SAFETY: this function's contract.
    let Some((i, cap)) = (unsafe { cap_of(caps, n_caps) }) else {
        return;
    };
    // SAFETY: this function's contract.
    unsafe { write_samples(i, n, dirs, pdfs, cap.map(make).as_ref()) }
}

/// This thread's cap index and its cap (`Err` out of the domain); `None`
/// past the last cap.
///
/// # Safety
/// The buffers have the sizes the module documentation states.
#[inline(always)]
unsafe fn cap_of<T: Scalar>(caps: *const T, n_caps: u32) -> Option<(usize, Option<Cap<T>>)> {
    // SAFETY: this function's contract.
    let i = unsafe { thread_index() };
    if i >= n_caps as usize {
        return None;
    }
    // SAFETY: i < n_caps, and `caps` holds 2 n_caps values.
    let (alpha, beta) = unsafe { (*caps.add(2 * i), *caps.add(2 * i + 1)) };
    Some((i, Cap::from_angles(alpha, beta).ok()))
}

/// Cap `i`'s n² samples by `map` (zeros for `None`) into the buffers.
///
/// # Safety
/// The buffers have the sizes the module documentation states.
#[inline(always)]
unsafe fn write_samples<T: Scalar, M: Sampler<T>>(
    i: usize,
    n: u32,
    dirs: *mut T,
    pdfs: *mut T,
    map: Option<&M>,
) {
    let n = n as usize;
    let per = n * n;
    // The cell centres, counted in T (no integer-to-f64 conversion).
    let mut n_t = T::ZERO;
    for _ in 0..n {
        n_t = n_t + T::ONE;
    }
    let inv_n = T::ONE / n_t;
    let (mut col, mut row) = (T::HALF, T::HALF);
    for k in 0..per {
        let (s, t) = (col * inv_n, row * inv_n);
        col = col + T::ONE;
        if (k + 1) % n == 0 {
            col = T::HALF;
            row = row + T::ONE;
        }
        let (d, p) = match map.and_then(|m| m.sample([s, t]).map(|x| (m, x))) {
            Some((m, x)) => (x.direction, m.pdf(x.direction)),
            None => (projcap::Vec3::new(T::ZERO, T::ZERO, T::ZERO), T::ZERO),
        };
        let at = i * per + k;
        // SAFETY: at < n_caps n², within both buffers by the contract.
        unsafe {
            *dirs.add(3 * at) = d.x;
            *dirs.add(3 * at + 1) = d.y;
            *dirs.add(3 * at + 2) = d.z;
            *pdfs.add(at) = p;
        }
    }
}

/// [`write_samples`] as a function of its own (its frame apart from the
/// caller's).
///
/// # Safety
/// The buffers have the sizes the module documentation states.
#[cfg(feature = "f32")]
#[inline(never)]
unsafe fn write_samples_apart<M: Sampler<FastF32>>(
    i: usize,
    n: u32,
    dirs: *mut FastF32,
    pdfs: *mut FastF32,
    map: Option<&M>,
) {
    // SAFETY: forwarded contract.
    unsafe { write_samples(i, n, dirs, pdfs, map) }
}

/// The parallel map in f32 (`FastF32`): see the module documentation.
#[cfg(feature = "f32")]
///
/// # Safety
/// The buffers have the sizes the module documentation states.
#[no_mangle]
pub unsafe extern "ptx-kernel" fn projcap_parallel_f32(
    caps: *const FastF32,
    n_caps: u32,
    n: u32,
    dirs: *mut FastF32,
    pdfs: *mut FastF32,
) {
    // SAFETY: forwarded contract.
    unsafe { sample_cap(caps, n_caps, n, dirs, pdfs, ParallelMap::new) }
}

/// The radial map in f32 (`FastF32`): see the module documentation.
#[cfg(feature = "f32")]
///
/// # Safety
/// The buffers have the sizes the module documentation states.
#[no_mangle]
pub unsafe extern "ptx-kernel" fn projcap_radial_f32(
    caps: *const FastF32,
    n_caps: u32,
    n: u32,
    dirs: *mut FastF32,
    pdfs: *mut FastF32,
) {
    // SAFETY: forwarded contract.
    unsafe { sample_cap(caps, n_caps, n, dirs, pdfs, RadialMap::new) }
}

/// The radial map in f32 (`FastF32`) set up for few samples a cap
/// (`RadialMap::for_single_sample`, the cheaper below eight samples: n ≤ 2);
/// see the module documentation. A kernel of its own: with both set-ups in
/// one kernel its frame outgrew the local-memory bound of `check-ptx.sh`.
#[cfg(feature = "f32")]
///
/// # Safety
/// The buffers have the sizes the module documentation states.
#[no_mangle]
pub unsafe extern "ptx-kernel" fn projcap_radial_single_f32(
    caps: *const FastF32,
    n_caps: u32,
    n: u32,
    dirs: *mut FastF32,
    pdfs: *mut FastF32,
) {
    // SAFETY: forwarded contract.
    unsafe { sample_cap(caps, n_caps, n, dirs, pdfs, RadialMap::for_single_sample) }
}

/// `AutoMap` in f32 (`FastF32`): the radial map, the cut-disk map on
/// ellipse + lunes, the parallel map on lunes, chosen per cap (§19 of
/// docs/math.md); see the module documentation. A kernel of its own, like
/// the one-sample set-up's.
#[cfg(feature = "f32")]
///
/// # Safety
/// The buffers have the sizes the module documentation states.
#[no_mangle]
pub unsafe extern "ptx-kernel" fn projcap_auto_f32(
    caps: *const FastF32,
    n_caps: u32,
    n: u32,
    dirs: *mut FastF32,
    pdfs: *mut FastF32,
) {
    // Each map's loop a function of its own, so that the kernel's frame
    // is the larger of the two maps', within `check-ptx.sh`'s bound (one
    // loop over the enum, or both inlined, is not: the performance log,
    // session 20).
    // SAFETY: forwarded contract.
    let Some((i, cap)) = (unsafe { cap_of(caps, n_caps) }) else {
        return;
    };
    // SAFETY: forwarded contract.
    unsafe {
        match cap.map(AutoMap::new) {
            Some(AutoMap::Parallel(m)) => write_samples_apart(i, n, dirs, pdfs, Some(&m)),
            Some(AutoMap::Radial(m)) => write_samples_apart(i, n, dirs, pdfs, Some(&m)),
            Some(AutoMap::CutDisk(m)) => write_samples_apart(i, n, dirs, pdfs, Some(&m)),
            Some(other) => write_samples_apart(i, n, dirs, pdfs, Some(&other)),
            None => write_samples::<FastF32, RadialMap<FastF32>>(i, n, dirs, pdfs, None),
        }
    }
}

/// The parallel map in f64: see the module documentation.
#[cfg(feature = "f64")]
///
/// # Safety
/// The buffers have the sizes the module documentation states.
#[no_mangle]
pub unsafe extern "ptx-kernel" fn projcap_parallel_f64(
    caps: *const f64,
    n_caps: u32,
    n: u32,
    dirs: *mut f64,
    pdfs: *mut f64,
) {
    // SAFETY: forwarded contract.
    unsafe { sample_cap(caps, n_caps, n, dirs, pdfs, ParallelMap::new) }
}
