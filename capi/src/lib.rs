//! The C ABI of projcap: caps from angles, spheres and distant lights, and
//! the parallel map, the radial map, `AutoMap` (the map chosen per cap)
//! and the cone sampler (construction,
//! sample, a batch of samples, pdf, weight and invert), in `f32` (suffix
//! `_f`) and `f64` (`_d`).
//! The header is `include/projcap.h`; `tests/header.rs` checks it against
//! this file so that the two cannot drift.
//!
//! Every function returns an error code or a value, never unwinds: the core
//! has no reachable panic, a null pointer is an error code, and a panic
//! could not cross an `extern "C"` boundary anyway (Rust aborts there). The state
//! types are opaque, caller-allocated and plain bytes: copy them freely.
//!
//! # Safety, for every function here
//!
//! Pointers may be null (the function then returns `PROJCAP_ERROR_NULL`, or
//! the documented zero value). A non-null input pointer must point to an
//! object written by a successful call of this library's matching
//! constructor (a `projcap_cap_f` by `projcap_cap_from_*_f`, and so on), and
//! a non-null output pointer to writable memory of the output's type. That
//! is the whole contract a C caller keeps; everything else is checked.
#![allow(non_camel_case_types)]

use core::mem::{align_of, size_of};
use projcap::{
    AutoMap, Cap, CapError, ConeSampler, Frame, ParallelMap, RadialMap, Sampler, Vec3, Visibility,
};

/// Success.
pub const PROJCAP_OK: i32 = 0;
/// An input was NaN or infinite.
pub const PROJCAP_ERROR_NOT_FINITE: i32 = 1;
/// The aperture is not in (0, π/2] (for a sphere: radius ≤ 0).
pub const PROJCAP_ERROR_APERTURE: i32 = 2;
/// The elevation is not in [−π/2, π/2].
pub const PROJCAP_ERROR_ELEVATION: i32 = 3;
/// A vector that must be non-zero was zero.
pub const PROJCAP_ERROR_DEGENERATE: i32 = 4;
/// The shading point is inside the sphere light.
pub const PROJCAP_ERROR_INSIDE_LIGHT: i32 = 5;
/// A pointer argument was null.
pub const PROJCAP_ERROR_NULL: i32 = 6;
/// Nothing to sample or invert: the cap is hidden (or the direction is not
/// finite, for `invert`).
pub const PROJCAP_NOTHING: i32 = 7;

fn code(e: CapError) -> i32 {
    match e {
        CapError::NotFinite => PROJCAP_ERROR_NOT_FINITE,
        CapError::ApertureOutOfRange => PROJCAP_ERROR_APERTURE,
        CapError::ElevationOutOfRange => PROJCAP_ERROR_ELEVATION,
        CapError::Degenerate => PROJCAP_ERROR_DEGENERATE,
        CapError::InsideLight => PROJCAP_ERROR_INSIDE_LIGHT,
    }
}

/// Writes `value` into the caller's opaque storage `out`.
///
/// The compile-time checks below (`fits`) hold for every (T, S) pair this
/// crate uses: S is at least as large and as aligned as T.
fn store<T: Copy, S>(out: *mut S, value: T) -> i32 {
    if out.is_null() {
        return PROJCAP_ERROR_NULL;
    }
    // SAFETY: `out` is non-null and, by the crate's contract, points to
    // writable memory of type S; S is at least as large and as aligned as T
    // (checked at compile time by `fits`), so a T fits at its start. T is
    // Copy (no destructor is skipped and none runs on the old bytes).
    unsafe { out.cast::<T>().write(value) };
    PROJCAP_OK
}

/// Reads the object stored by [`store`] at `p`, or `None` for null.
///
/// # Safety
/// A non-null `p` points to an S that a successful call of the matching
/// constructor filled with a T (the crate's contract).
unsafe fn load<'a, T, S>(p: *const S) -> Option<&'a T> {
    // SAFETY: by the caller's contract `p` is null or points to an
    // initialised, suitably aligned T (written by `store`, alignment
    // checked by `fits`); `as_ref` maps null to None.
    unsafe { p.cast::<T>().as_ref() }
}

/// Writes a plain value through `out`, if it is not null.
fn put<T>(out: *mut T, value: T) -> i32 {
    if out.is_null() {
        return PROJCAP_ERROR_NULL;
    }
    // SAFETY: non-null, and by the crate's contract writable memory of
    // type T (a plain `#[repr(C)]` value or a scalar).
    unsafe { out.write(value) };
    PROJCAP_OK
}

/// A constructor's (cap, frame) into the caller's storage, or its error
/// code; nothing is written unless both pointers are non-null.
fn store_cap_and_frame<C: Copy, F: Copy, S, G: From<F>>(
    made: Result<(C, F), CapError>,
    out_cap: *mut S,
    out_frame: *mut G,
) -> i32 {
    if out_cap.is_null() || out_frame.is_null() {
        return PROJCAP_ERROR_NULL;
    }
    match made {
        Ok((cap, frame)) => match store(out_cap, cap) {
            PROJCAP_OK => put(out_frame, frame.into()),
            r => r,
        },
        Err(e) => code(e),
    }
}

/// A scene constructor's (map, frame) into the caller's storage; where the
/// map is a hidden cap's, `refused` first says whether the cap constructor
/// refuses the input (its error code, nothing written). Nothing is written
/// unless both pointers are non-null.
fn store_map_and_frame<T: projcap::Scalar, S, G: From<Frame<T>>>(
    (map, frame): (AutoMap<T>, Frame<T>),
    refused: impl Fn() -> Option<CapError>,
    out_map: *mut S,
    out_frame: *mut G,
) -> i32 {
    if out_map.is_null() || out_frame.is_null() {
        return PROJCAP_ERROR_NULL;
    }
    if map.cap().visibility() == Visibility::Hidden {
        if let Some(e) = refused() {
            return code(e);
        }
    }
    match store(out_map, map) {
        PROJCAP_OK => put(out_frame, frame.into()),
        r => r,
    }
}

/// Compile-time check that the opaque storage S can hold a T.
const fn fits<T, S>() -> bool {
    size_of::<T>() <= size_of::<S>() && align_of::<T>() <= align_of::<S>()
}

macro_rules! precision {
    (
        $t:ty, $vec3:ident, $frame:ident, $cap:ident [$cap_words:expr],
        $parallel:ident [$par_words:expr], $radial:ident [$rad_words:expr],
        $auto:ident [$auto_words:expr], $cone:ident [$cone_words:expr],
        from_angles: $from_angles:ident, from_sphere: $from_sphere:ident,
        from_distant: $from_distant:ident, area: $area:ident, to_world: $to_world:ident,
        parallel: ($pn:ident, $ps:ident, $pb:ident, $pp:ident, $pw:ident, $pi:ident),
        radial: ($rn:ident, $rs:ident, $rb:ident, $rp:ident, $rw:ident, $ri:ident),
        radial_single: $rns:ident,
        radial_many: $rnm:ident,
        auto_from_angles: $afa:ident, auto_from_sphere: $afs:ident,
        auto_from_distant: $afd:ident,
        auto: ($an:ident, $as:ident, $ab:ident, $ap:ident, $aw:ident, $ai:ident),
        cone: ($cn:ident, $cs:ident, $cb:ident, $cp:ident, $cw:ident, $ci:ident)
    ) => {
        /// A direction or point (x, y, z).
        #[repr(C)]
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct $vec3 {
            pub x: $t,
            pub y: $t,
            pub z: $t,
        }

        /// The local frame of a cap (§1 of docs/math.md): x towards the
        /// light's centre in the tangent plane, z the normal.
        #[repr(C)]
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct $frame {
            pub x: $vec3,
            pub y: $vec3,
            pub z: $vec3,
        }

        /// Opaque storage of a cap.
        #[repr(C)]
        #[derive(Clone, Copy)]
        pub struct $cap {
            pub opaque: [u64; $cap_words],
        }

        /// Opaque storage of a parallel map.
        #[repr(C)]
        #[derive(Clone, Copy)]
        pub struct $parallel {
            pub opaque: [u64; $par_words],
        }

        /// Opaque storage of a radial map.
        #[repr(C)]
        #[derive(Clone, Copy)]
        pub struct $radial {
            pub opaque: [u64; $rad_words],
        }

        /// Opaque storage of an `AutoMap` (the map chosen per cap, §19 of
        /// docs/math.md).
        #[repr(C)]
        #[derive(Clone, Copy)]
        pub struct $auto {
            pub opaque: [u64; $auto_words],
        }

        /// Opaque storage of a cone sampler.
        #[repr(C)]
        #[derive(Clone, Copy)]
        pub struct $cone {
            pub opaque: [u64; $cone_words],
        }

        const _: () = assert!(fits::<Cap<$t>, $cap>());
        const _: () = assert!(fits::<ParallelMap<$t>, $parallel>());
        const _: () = assert!(fits::<RadialMap<$t>, $radial>());
        const _: () = assert!(fits::<AutoMap<$t>, $auto>());
        const _: () = assert!(fits::<ConeSampler<$t>, $cone>());

        impl From<$vec3> for Vec3<$t> {
            fn from(v: $vec3) -> Self {
                Vec3::new(v.x, v.y, v.z)
            }
        }

        impl From<Vec3<$t>> for $vec3 {
            fn from(v: Vec3<$t>) -> Self {
                $vec3 { x: v.x, y: v.y, z: v.z }
            }
        }

        impl From<Frame<$t>> for $frame {
            fn from(f: Frame<$t>) -> Self {
                $frame {
                    x: f.x.into(),
                    y: f.y.into(),
                    z: f.z.into(),
                }
            }
        }

        /// The cap of aperture `alpha` and elevation `beta` (radians).
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $from_angles(alpha: $t, beta: $t, out: *mut $cap) -> i32 {
            match Cap::from_angles(alpha, beta) {
                Ok(cap) => store(out, cap),
                Err(e) => code(e),
            }
        }

        /// The cap of a sphere light seen from a shading point, and its frame.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $from_sphere(
            point: $vec3,
            normal: $vec3,
            centre: $vec3,
            radius: $t,
            out_cap: *mut $cap,
            out_frame: *mut $frame,
        ) -> i32 {
            store_cap_and_frame(Cap::from_sphere(point.into(), normal.into(), centre.into(), radius), out_cap, out_frame)
        }

        /// The cap of a distant light (direction towards it, angular radius).
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $from_distant(
            normal: $vec3,
            direction: $vec3,
            angular_radius: $t,
            out_cap: *mut $cap,
            out_frame: *mut $frame,
        ) -> i32 {
            store_cap_and_frame(Cap::from_distant(normal.into(), direction.into(), angular_radius), out_cap, out_frame)
        }

        /// The projected solid angle F of a cap; 0 for a null pointer.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $area(cap: *const $cap) -> $t {
            // SAFETY: the crate's contract (see the crate documentation).
            match unsafe { load::<Cap<$t>, $cap>(cap) } {
                Some(c) => c.projected_solid_angle(),
                None => 0.0,
            }
        }

        /// A local direction in world space; (0, 0, 0) for a null frame.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $to_world(frame: *const $frame, local: $vec3) -> $vec3 {
            // SAFETY: a non-null frame points to a projcap frame (the
            // crate's contract); it is a plain `#[repr(C)]` value.
            match unsafe { frame.as_ref() } {
                Some(f) => {
                    let fr = Frame {
                        x: f.x.into(),
                        y: f.y.into(),
                        z: f.z.into(),
                    };
                    fr.to_world(local.into()).into()
                }
                None => $vec3::default(),
            }
        }

        precision!(@sampler $t, $vec3, $cap, $parallel, ParallelMap, ParallelMap::new,
            $pn, $ps, $pb, $pp, $pw, $pi);
        precision!(@sampler $t, $vec3, $cap, $radial, RadialMap, RadialMap::new,
            $rn, $rs, $rb, $rp, $rw, $ri);
        precision!(@sampler $t, $vec3, $cap, $auto, AutoMap, AutoMap::new,
            $an, $as, $ab, $ap, $aw, $ai);
        precision!(@sampler $t, $vec3, $cap, $cone, ConeSampler, ConeSampler::new,
            $cn, $cs, $cb, $cp, $cw, $ci);

        /// The `AutoMap` of the cap of aperture `alpha` and elevation `beta`
        /// (radians), built from the angles (`AutoMap::from_angles_or_hidden`:
        /// the map of the cap constructor `_from_angles` and `_auto_new`,
        /// bit for bit, without the cap built and copied on its own). For
        /// angles the cap constructor refuses, its error code, and nothing
        /// written.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $afa(alpha: $t, beta: $t, out: *mut $auto) -> i32 {
            if out.is_null() {
                return PROJCAP_ERROR_NULL;
            }
            let map = AutoMap::from_angles_or_hidden(alpha, beta);
            // Refused input gives the hidden cap's map: say why instead.
            if map.cap().visibility() == Visibility::Hidden {
                if let Err(e) = Cap::from_angles(alpha, beta) {
                    return code(e);
                }
            }
            store(out, map)
        }
        /// The `AutoMap` of a sphere light seen from a shading point, and the
        /// cap's frame (`AutoMap::from_sphere_or_hidden`: the map of the cap
        /// constructor `_from_sphere` and `_auto_new`, and its frame, bit for
        /// bit). For a scene the cap constructor refuses, its error code,
        /// and nothing written; nothing either unless both pointers are
        /// non-null.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $afs(
            point: $vec3,
            normal: $vec3,
            centre: $vec3,
            radius: $t,
            out_map: *mut $auto,
            out_frame: *mut $frame,
        ) -> i32 {
            let (p, n, c) = (point.into(), normal.into(), centre.into());
            let made = AutoMap::from_sphere_or_hidden(p, n, c, radius);
            let refused = || Cap::from_sphere(p, n, c, radius).err();
            store_map_and_frame(made, refused, out_map, out_frame)
        }
        /// The `AutoMap` of a distant light seen from a surface, and the
        /// cap's frame (`AutoMap::from_distant_or_hidden`: the map of the
        /// cap constructor `_from_distant` and `_auto_new`, and its frame,
        /// bit for bit). For input the cap constructor refuses, its error
        /// code, and nothing written; nothing either unless both pointers
        /// are non-null.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $afd(
            normal: $vec3,
            direction: $vec3,
            angular_radius: $t,
            out_map: *mut $auto,
            out_frame: *mut $frame,
        ) -> i32 {
            let (n, l) = (normal.into(), direction.into());
            let made = AutoMap::from_distant_or_hidden(n, l, angular_radius);
            let refused = || Cap::from_distant(n, l, angular_radius).err();
            store_map_and_frame(made, refused, out_map, out_frame)
        }
        /// The radial map of a cap set up for one or a few samples
        /// (`RadialMap::for_single_sample`: the same map as the radial
        /// `_new`, without the lune's set-up evaluations); sampled, inverted
        /// and weighted by the radial functions.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $rns(cap: *const $cap, out: *mut $radial) -> i32 {
            // SAFETY: the crate's contract (see the crate documentation).
            match unsafe { load::<Cap<$t>, $cap>(cap) } {
                Some(c) => store(out, RadialMap::for_single_sample(*c)),
                None => PROJCAP_ERROR_NULL,
            }
        }

        /// The radial map of a cap set up for many samples
        /// (`RadialMap::for_many_samples`: the same map as the radial `_new`,
        /// with a lune's inverse fitted at set-up where that holds to f32;
        /// it pays from about two dozen samples of the cap); sampled,
        /// inverted and weighted by the radial functions.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $rnm(cap: *const $cap, out: *mut $radial) -> i32 {
            // SAFETY: the crate's contract (see the crate documentation).
            match unsafe { load::<Cap<$t>, $cap>(cap) } {
                Some(c) => store(out, RadialMap::for_many_samples(*c)),
                None => PROJCAP_ERROR_NULL,
            }
        }
    };
    (@sampler $t:ty, $vec3:ident, $cap:ident, $store:ident, $ty:ident, $new:path,
        $n:ident, $s:ident, $b:ident, $p:ident, $w:ident, $i:ident) => {
        /// The sampler of a cap.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $n(cap: *const $cap, out: *mut $store) -> i32 {
            // SAFETY: the crate's contract (see the crate documentation).
            match unsafe { load::<Cap<$t>, $cap>(cap) } {
                Some(c) => store(out, $new(*c)),
                None => PROJCAP_ERROR_NULL,
            }
        }

        /// The direction (local frame) for (s, t) ∈ [0, 1]²;
        /// `PROJCAP_NOTHING` for a hidden cap.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $s(map: *const $store, s: $t, t: $t, out: *mut $vec3) -> i32 {
            // SAFETY: the crate's contract (see the crate documentation).
            let Some(m) = (unsafe { load::<$ty<$t>, $store>(map) }) else {
                return PROJCAP_ERROR_NULL;
            };
            if out.is_null() {
                return PROJCAP_ERROR_NULL;
            }
            match m.sample([s, t]) {
                Some(sample) => put(out, sample.direction.into()),
                None => PROJCAP_NOTHING,
            }
        }

        /// The directions (local frame) of `n` points of the unit square,
        /// (s, t) = (`st[2i]`, `st[2i + 1]`), into `out[0..n]`: each bit
        /// for bit the `_sample` function's (`Sampler::sample_batch`: the
        /// radial map computes a fully visible cap's points 16 at a time, the
        /// parallel map a lune's searches side by side).
        /// `PROJCAP_NOTHING` for a hidden cap, with nothing written; `st`
        /// and `out` may be null when `n` is 0.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation), and
        /// `st` holds 2n values, `out` room for n.
        #[no_mangle]
        pub unsafe extern "C" fn $b(map: *const $store, st: *const $t, n: usize, out: *mut $vec3) -> i32 {
            // SAFETY: the crate's contract (see the crate documentation).
            let Some(m) = (unsafe { load::<$ty<$t>, $store>(map) }) else {
                return PROJCAP_ERROR_NULL;
            };
            if n == 0 {
                return PROJCAP_OK;
            }
            if st.is_null() || out.is_null() {
                return PROJCAP_ERROR_NULL;
            }
            // SAFETY: non-null, and by the caller's contract 2n readable
            // values of $t (a [$t; 2] has $t's alignment) and n writable
            // vectors, which do not overlap them (distinct C types).
            let (us, dirs) = unsafe {
                (
                    core::slice::from_raw_parts(st.cast::<[$t; 2]>(), n),
                    core::slice::from_raw_parts_mut(out, n),
                )
            };
            let mut batch = [None; 64];
            for (chunk, (u, d)) in us.chunks(64).zip(dirs.chunks_mut(64)).enumerate() {
                let k = m.sample_batch(u, &mut batch);
                // A map samples nothing exactly when its cap is hidden: seen
                // in the first chunk, before anything is written.
                if chunk == 0 && batch.first().is_some_and(Option::is_none) {
                    return PROJCAP_NOTHING;
                }
                for (d, smp) in d.iter_mut().zip(batch.iter().take(k)) {
                    *d = smp.map_or_else($vec3::default, |x| x.direction.into());
                }
            }
            PROJCAP_OK
        }

        /// The density of a direction with respect to solid angle; 0
        /// outside the sampled domain or for a null pointer.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $p(map: *const $store, direction: $vec3) -> $t {
            // SAFETY: the crate's contract (see the crate documentation).
            match unsafe { load::<$ty<$t>, $store>(map) } {
                Some(m) => m.pdf(direction.into()),
                None => 0.0,
            }
        }

        /// The Monte Carlo weight of a sampled direction (cos θ / pdf).
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $w(map: *const $store, direction: $vec3) -> $t {
            // SAFETY: the crate's contract (see the crate documentation).
            match unsafe { load::<$ty<$t>, $store>(map) } {
                Some(m) => m.weight(direction.into()),
                None => 0.0,
            }
        }

        /// The (s, t) that `sample` maps to `direction`, into `out_st[0..2]`.
        ///
        /// # Safety
        /// The crate's pointer contract (see the crate documentation).
        #[no_mangle]
        pub unsafe extern "C" fn $i(map: *const $store, direction: $vec3, out_st: *mut [$t; 2]) -> i32 {
            // SAFETY: the crate's contract (see the crate documentation).
            let Some(m) = (unsafe { load::<$ty<$t>, $store>(map) }) else {
                return PROJCAP_ERROR_NULL;
            };
            if out_st.is_null() {
                return PROJCAP_ERROR_NULL;
            }
            match m.invert(direction.into()) {
                Some(st) => put(out_st, st),
                None => PROJCAP_NOTHING,
            }
        }
    };
}

precision!(
    f32, projcap_vec3f, projcap_frame_f, projcap_cap_f[24],
    projcap_parallel_f[32], projcap_radial_f[64], projcap_auto_f[64],
    projcap_cone_f[4],
    from_angles: projcap_cap_from_angles_f, from_sphere: projcap_cap_from_sphere_f,
    from_distant: projcap_cap_from_distant_f, area: projcap_cap_projected_solid_angle_f,
    to_world: projcap_frame_to_world_f,
    parallel: (projcap_parallel_new_f, projcap_parallel_sample_f, projcap_parallel_sample_batch_f, projcap_parallel_pdf_f,
        projcap_parallel_weight_f, projcap_parallel_invert_f),
    radial: (projcap_radial_new_f, projcap_radial_sample_f, projcap_radial_sample_batch_f, projcap_radial_pdf_f,
        projcap_radial_weight_f, projcap_radial_invert_f),
    radial_single: projcap_radial_new_single_f,
    radial_many: projcap_radial_new_many_f,
    auto_from_angles: projcap_auto_from_angles_f, auto_from_sphere: projcap_auto_from_sphere_f,
    auto_from_distant: projcap_auto_from_distant_f,
    auto: (projcap_auto_new_f, projcap_auto_sample_f, projcap_auto_sample_batch_f, projcap_auto_pdf_f,
        projcap_auto_weight_f, projcap_auto_invert_f),
    cone: (projcap_cone_new_f, projcap_cone_sample_f, projcap_cone_sample_batch_f, projcap_cone_pdf_f,
        projcap_cone_weight_f, projcap_cone_invert_f)
);

precision!(
    f64, projcap_vec3d, projcap_frame_d, projcap_cap_d[48],
    projcap_parallel_d[64], projcap_radial_d[128], projcap_auto_d[128],
    projcap_cone_d[8],
    from_angles: projcap_cap_from_angles_d, from_sphere: projcap_cap_from_sphere_d,
    from_distant: projcap_cap_from_distant_d, area: projcap_cap_projected_solid_angle_d,
    to_world: projcap_frame_to_world_d,
    parallel: (projcap_parallel_new_d, projcap_parallel_sample_d, projcap_parallel_sample_batch_d, projcap_parallel_pdf_d,
        projcap_parallel_weight_d, projcap_parallel_invert_d),
    radial: (projcap_radial_new_d, projcap_radial_sample_d, projcap_radial_sample_batch_d, projcap_radial_pdf_d,
        projcap_radial_weight_d, projcap_radial_invert_d),
    radial_single: projcap_radial_new_single_d,
    radial_many: projcap_radial_new_many_d,
    auto_from_angles: projcap_auto_from_angles_d, auto_from_sphere: projcap_auto_from_sphere_d,
    auto_from_distant: projcap_auto_from_distant_d,
    auto: (projcap_auto_new_d, projcap_auto_sample_d, projcap_auto_sample_batch_d, projcap_auto_pdf_d,
        projcap_auto_weight_d, projcap_auto_invert_d),
    cone: (projcap_cone_new_d, projcap_cone_sample_d, projcap_cone_sample_batch_d, projcap_cone_pdf_d,
        projcap_cone_weight_d, projcap_cone_invert_d)
);

/// The header `include/projcap.h` against this file: every prototype's
/// return and parameter types, derived from the Rust functions' own
/// signatures (a wrong type, a missing or extra function, or a renamed one
/// fails), and every opaque type's size.
#[cfg(test)]
mod header {
    use super::*;
    use std::collections::BTreeSet;
    use std::format;
    use std::string::{String, ToString};
    use std::vec::Vec;

    const HEADER: &str = include_str!("../include/projcap.h");

    /// The C spelling of a Rust type of the ABI.
    trait CType {
        fn c() -> String;
    }
    macro_rules! named {
        ($($t:ty => $c:expr),* $(,)?) => {$(
            impl CType for $t {
                fn c() -> String {
                    $c.to_string()
                }
            }
        )*};
    }
    named!(
        f32 => "float", f64 => "double", i32 => "int32_t", usize => "size_t",
        [f32; 2] => "float[2]", [f64; 2] => "double[2]",
        projcap_vec3f => "projcap_vec3f", projcap_vec3d => "projcap_vec3d",
        projcap_frame_f => "projcap_frame_f", projcap_frame_d => "projcap_frame_d",
        projcap_cap_f => "projcap_cap_f", projcap_cap_d => "projcap_cap_d",
        projcap_parallel_f => "projcap_parallel_f", projcap_parallel_d => "projcap_parallel_d",
        projcap_radial_f => "projcap_radial_f", projcap_radial_d => "projcap_radial_d",
        projcap_auto_f => "projcap_auto_f", projcap_auto_d => "projcap_auto_d",
        projcap_cone_f => "projcap_cone_f", projcap_cone_d => "projcap_cone_d",
    );
    impl<T: CType> CType for *mut T {
        fn c() -> String {
            format!("{} *", T::c())
        }
    }
    impl<T: CType> CType for *const T {
        fn c() -> String {
            format!("const {} *", T::c())
        }
    }

    /// "ret name(params)" from a function pointer's type.
    trait Proto {
        fn proto(name: &str) -> String;
    }
    macro_rules! proto {
        ($($a:ident),*) => {
            impl<R: CType, $($a: CType),*> Proto for unsafe extern "C" fn($($a),*) -> R {
                fn proto(name: &str) -> String {
                    let params: Vec<String> = [$($a::c()),*].to_vec();
                    format!("{} {}({})", R::c(), name, params.join(", "))
                }
            }
        };
    }
    proto!(A, B);
    proto!(A, B, C);
    proto!(A, B, C, D);
    proto!(A, B, C, D, E);
    proto!(A, B, C, D, E, F);
    impl<R: CType, A: CType> Proto for unsafe extern "C" fn(A) -> R {
        fn proto(name: &str) -> String {
            format!("{} {}({})", R::c(), name, A::c())
        }
    }

    fn of<P: Proto>(_: P, name: &str) -> String {
        P::proto(name)
    }

    macro_rules! rust_side {
        ($($f:ident: $ty:ty),* $(,)?) => {
            [$(of($f as $ty, stringify!($f))),*]
        };
    }

    type F2<A, B, R> = unsafe extern "C" fn(A, B) -> R;
    type F3<A, B, C, R> = unsafe extern "C" fn(A, B, C) -> R;
    type F4<A, B, C, D, R> = unsafe extern "C" fn(A, B, C, D) -> R;
    type F5<A, B, C, D, E, R> = unsafe extern "C" fn(A, B, C, D, E) -> R;
    type F6<A, B, C, D, E, G, R> = unsafe extern "C" fn(A, B, C, D, E, G) -> R;
    type F1<A, R> = unsafe extern "C" fn(A) -> R;

    /// The header's prototypes, parameter names dropped (`T name[2]` is a
    /// pointer to T[2]).
    fn header_prototypes() -> BTreeSet<String> {
        let mut set = BTreeSet::new();
        for line in HEADER.lines().map(str::trim) {
            let Some(open) = line.find("(") else { continue };
            if !line.ends_with(");") || line.starts_with('#') || line.starts_with('*') {
                continue;
            }
            let head = &line[..open];
            let params = &line[open + 1..line.len() - 2];
            let (ret, name) = head.rsplit_once(' ').unwrap();
            let params: Vec<String> = params
                .split(',')
                .map(|p| {
                    let p = p.trim();
                    let (ty, last) = p.rsplit_once([' ', '*']).unwrap();
                    let stars = if p[ty.len()..].starts_with('*') || ty.ends_with('*') {
                        " *"
                    } else {
                        ""
                    };
                    let ty = ty.trim_end_matches(['*', ' ']).trim();
                    match last.find('[') {
                        Some(i) => format!("{ty}{} *", &last[i..]),
                        None => format!("{ty}{stars}"),
                    }
                })
                .collect();
            set.insert(format!("{} {}({})", ret.trim(), name, params.join(", ")));
        }
        set
    }

    #[test]
    fn prototypes_match_the_rust_functions() {
        let mut rust: BTreeSet<String> = BTreeSet::new();
        macro_rules! both {
            ($t:ty, $v:ty, $fr:ty, $cap:ty, $par:ty, $rad:ty, $cone:ty,
             $fa:ident, $fs:ident, $fd:ident, $ar:ident, $tw:ident, $rns:ident, $rnm:ident,
             $afa:ident, $afs:ident, $afd:ident, $auto:ty,
             $($n:ident, $s:ident, $b:ident, $p:ident, $w:ident, $i:ident, $st:ty);*) => {
                rust.extend(rust_side!(
                    $fa: F3<$t, $t, *mut $cap, i32>,
                    $fs: F6<$v, $v, $v, $t, *mut $cap, *mut $fr, i32>,
                    $fd: F5<$v, $v, $t, *mut $cap, *mut $fr, i32>,
                    $ar: F1<*const $cap, $t>,
                    $tw: F2<*const $fr, $v, $v>,
                    $rns: F2<*const $cap, *mut $rad, i32>,
                    $rnm: F2<*const $cap, *mut $rad, i32>,
                    $afa: F3<$t, $t, *mut $auto, i32>,
                    $afs: F6<$v, $v, $v, $t, *mut $auto, *mut $fr, i32>,
                    $afd: F5<$v, $v, $t, *mut $auto, *mut $fr, i32>,
                ));
                $(rust.extend(rust_side!(
                    $n: F2<*const $cap, *mut $st, i32>,
                    $s: F4<*const $st, $t, $t, *mut $v, i32>,
                    $b: F4<*const $st, *const $t, usize, *mut $v, i32>,
                    $p: F2<*const $st, $v, $t>,
                    $w: F2<*const $st, $v, $t>,
                    $i: F3<*const $st, $v, *mut [$t; 2], i32>,
                ));)*
            };
        }
        both!(f32, projcap_vec3f, projcap_frame_f, projcap_cap_f, projcap_parallel_f,
            projcap_radial_f, projcap_cone_f,
            projcap_cap_from_angles_f, projcap_cap_from_sphere_f, projcap_cap_from_distant_f,
            projcap_cap_projected_solid_angle_f, projcap_frame_to_world_f,
            projcap_radial_new_single_f, projcap_radial_new_many_f,
            projcap_auto_from_angles_f, projcap_auto_from_sphere_f,
            projcap_auto_from_distant_f, projcap_auto_f,
            projcap_parallel_new_f, projcap_parallel_sample_f, projcap_parallel_sample_batch_f,
            projcap_parallel_pdf_f,
            projcap_parallel_weight_f, projcap_parallel_invert_f, projcap_parallel_f;
            projcap_radial_new_f, projcap_radial_sample_f, projcap_radial_sample_batch_f,
            projcap_radial_pdf_f,
            projcap_radial_weight_f, projcap_radial_invert_f, projcap_radial_f;
            projcap_auto_new_f, projcap_auto_sample_f, projcap_auto_sample_batch_f,
            projcap_auto_pdf_f,
            projcap_auto_weight_f, projcap_auto_invert_f, projcap_auto_f;
            projcap_cone_new_f, projcap_cone_sample_f, projcap_cone_sample_batch_f,
            projcap_cone_pdf_f,
            projcap_cone_weight_f, projcap_cone_invert_f, projcap_cone_f);
        both!(f64, projcap_vec3d, projcap_frame_d, projcap_cap_d, projcap_parallel_d,
            projcap_radial_d, projcap_cone_d,
            projcap_cap_from_angles_d, projcap_cap_from_sphere_d, projcap_cap_from_distant_d,
            projcap_cap_projected_solid_angle_d, projcap_frame_to_world_d,
            projcap_radial_new_single_d, projcap_radial_new_many_d,
            projcap_auto_from_angles_d, projcap_auto_from_sphere_d,
            projcap_auto_from_distant_d, projcap_auto_d,
            projcap_parallel_new_d, projcap_parallel_sample_d, projcap_parallel_sample_batch_d,
            projcap_parallel_pdf_d,
            projcap_parallel_weight_d, projcap_parallel_invert_d, projcap_parallel_d;
            projcap_radial_new_d, projcap_radial_sample_d, projcap_radial_sample_batch_d,
            projcap_radial_pdf_d,
            projcap_radial_weight_d, projcap_radial_invert_d, projcap_radial_d;
            projcap_auto_new_d, projcap_auto_sample_d, projcap_auto_sample_batch_d,
            projcap_auto_pdf_d,
            projcap_auto_weight_d, projcap_auto_invert_d, projcap_auto_d;
            projcap_cone_new_d, projcap_cone_sample_d, projcap_cone_sample_batch_d,
            projcap_cone_pdf_d,
            projcap_cone_weight_d, projcap_cone_invert_d, projcap_cone_d);
        let header = header_prototypes();
        assert_eq!(rust.len(), 68);
        let missing: Vec<_> = rust.difference(&header).collect();
        let extra: Vec<_> = header.difference(&rust).collect();
        assert!(
            missing.is_empty() && extra.is_empty(),
            "not in the header: {missing:#?}\nonly in the header: {extra:#?}"
        );
    }

    /// The opaque types' word counts, the vectors' and frames' layouts.
    #[test]
    fn type_sizes_match_the_header() {
        let words = |name: &str| -> usize {
            let line = HEADER
                .lines()
                .find(|l| l.contains(&format!("}} {name};")) && l.contains("opaque["))
                .unwrap_or_else(|| panic!("{name} not in the header"));
            let n = &line[line.find("opaque[").unwrap() + 7..];
            n[..n.find(']').unwrap()].parse().unwrap()
        };
        macro_rules! check {
            ($($t:ident),*) => {$(
                assert_eq!(8 * words(stringify!($t)), size_of::<$t>(), stringify!($t));
            )*};
        }
        check!(
            projcap_cap_f,
            projcap_parallel_f,
            projcap_radial_f,
            projcap_auto_f,
            projcap_cone_f,
            projcap_cap_d,
            projcap_parallel_d,
            projcap_radial_d,
            projcap_auto_d,
            projcap_cone_d
        );
        assert!(HEADER.contains("typedef struct { float x, y, z; } projcap_vec3f;"));
        assert!(HEADER.contains("typedef struct { double x, y, z; } projcap_vec3d;"));
        assert_eq!(size_of::<projcap_vec3f>(), 12);
        assert_eq!(size_of::<projcap_frame_d>(), 72);
        for (name, value) in [
            ("PROJCAP_OK", PROJCAP_OK),
            ("PROJCAP_ERROR_NOT_FINITE", PROJCAP_ERROR_NOT_FINITE),
            ("PROJCAP_ERROR_APERTURE", PROJCAP_ERROR_APERTURE),
            ("PROJCAP_ERROR_ELEVATION", PROJCAP_ERROR_ELEVATION),
            ("PROJCAP_ERROR_DEGENERATE", PROJCAP_ERROR_DEGENERATE),
            ("PROJCAP_ERROR_INSIDE_LIGHT", PROJCAP_ERROR_INSIDE_LIGHT),
            ("PROJCAP_ERROR_NULL", PROJCAP_ERROR_NULL),
            ("PROJCAP_NOTHING", PROJCAP_NOTHING),
        ] {
            assert!(
                HEADER.contains(&format!("#define {name} {value}\n")),
                "{name}"
            );
        }
    }
}
