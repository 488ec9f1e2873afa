//! Instruction counts of the samplers on the emulated Cortex-M4F: the
//! benchmark's caps (α uniform in [0.01, 0.5]; mixed: β in [−α, π/2],
//! partial: β in (−α, α)), set-up and 16 samples per cap, in f32 (libm) and,
//! with the feature `micromath`, in `FastF32`. Run under qemu with
//! `-icount shift=0`, where the virtual clock advances one nanosecond per
//! guest instruction, so that SysTick (on the processor clock) counts
//! instructions up to a constant factor: the figures are printed relative to
//! the cone's in the same run, which cancels it (`icount.sh`).
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m::peripheral::{syst::SystClkSource, SYST};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use projcap::stratified::SplitMix64;
#[cfg(feature = "auto")]
use projcap::AutoMap;
use projcap::{Cap, ConeSampler, ParallelMap, RadialMap, Sampler, Scalar};

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    hprintln!("icount: PANIC");
    debug::exit(debug::EXIT_FAILURE);
    loop {}
}

const CAPS: usize = 64;
const SAMPLES: usize = 16;

/// SysTick ticks elapsed (a down-counter from its 24-bit reload, enabled by
/// `main`; each run below stays far from a wrap).
fn ticks(f: impl FnOnce()) -> u32 {
    let start = SYST::get_current();
    f();
    let end = SYST::get_current();
    start.wrapping_sub(end) & 0x00ff_ffff
}

fn run<T: Scalar>(partial: bool, kind: u8) -> u32 {
    let mut rng = SplitMix64(7);
    let mut acc = T::ZERO;
    let mut total = 0u32;
    for _ in 0..CAPS {
        let a = 0.01 + 0.49 * rng.uniform();
        let b = if partial {
            -a + 2.0 * a * rng.uniform()
        } else {
            -a + (core::f64::consts::FRAC_PI_2 + a) * rng.uniform()
        };
        let (a, b) = (black_box(T::from_f64(a)), black_box(T::from_f64(b)));
        let pts: [[T; 2]; SAMPLES] =
            core::array::from_fn(|_| [T::from_f64(rng.uniform()), T::from_f64(rng.uniform())]);
        let mut sum = |s: &dyn Sampler<T>| {
            for &u in &pts {
                if let Some(x) = s.sample(black_box(u)) {
                    acc += x.direction.z;
                }
            }
        };
        total += ticks(|| match kind {
            0 => {
                if let Ok(c) = ConeSampler::from_angles(a, b) {
                    sum(&c)
                }
            }
            1 => {
                if let Ok(c) = Cap::from_angles(a, b) {
                    sum(&ParallelMap::new(c))
                }
            }
            #[cfg(feature = "auto")]
            3 => {
                if let Ok(c) = Cap::from_angles(a, b) {
                    sum(&AutoMap::new(c))
                }
            }
            _ => {
                if let Ok(c) = Cap::from_angles(a, b) {
                    sum(&RadialMap::new(c))
                }
            }
        });
    }
    black_box(acc);
    total
}

/// `AutoMap` against the cone, in a build of its own (feature `auto`): a
/// third call site in the same binary moves the inlining of the other two
/// maps, and so their counts.
#[cfg(feature = "auto")]
fn report<T: Scalar>(name: &str) {
    for partial in [false, true] {
        let cone = run::<T>(partial, 0).max(1);
        let auto = run::<T>(partial, 3);
        hprintln!(
            "icount {} {}: cone 1, auto {}.{:02} (ticks {} {})",
            name,
            if partial { "partial" } else { "mixed" },
            auto / cone,
            (auto % cone) * 100 / cone,
            cone,
            auto
        );
    }
}

#[cfg(not(feature = "auto"))]
fn report<T: Scalar>(name: &str) {
    for partial in [false, true] {
        let cone = run::<T>(partial, 0).max(1);
        let par = run::<T>(partial, 1);
        let rad = run::<T>(partial, 2);
        hprintln!(
            "icount {} {}: cone 1, parallel {}.{:02}, radial {}.{:02} (ticks {} {} {})",
            name,
            if partial { "partial" } else { "mixed" },
            par / cone,
            (par % cone) * 100 / cone,
            rad / cone,
            (rad % cone) * 100 / cone,
            cone,
            par,
            rad
        );
    }
}

#[entry]
fn main() -> ! {
    let Some(mut p) = cortex_m::Peripherals::take() else {
        debug::exit(debug::EXIT_FAILURE);
        loop {}
    };
    p.SYST.set_clock_source(SystClkSource::Core);
    p.SYST.set_reload(0x00ff_ffff);
    p.SYST.clear_current();
    p.SYST.enable_counter();
    report::<f32>("f32");
    #[cfg(feature = "micromath")]
    report::<projcap::FastF32>("FastF32");
    debug::exit(debug::EXIT_SUCCESS);
    loop {}
}
