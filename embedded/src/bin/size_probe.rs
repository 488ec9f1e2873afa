//! Code-size probe: links exactly the samplers selected by features (none
//! for the baseline), so that `code-size.sh` can report the .text bytes each
//! adds. Inputs come through `black_box` so nothing is constant-folded.
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    debug::exit(debug::EXIT_FAILURE);
    loop {}
}

#[entry]
fn main() -> ! {
    let (a, b, s, t) = (
        black_box(0.3f32),
        black_box(-0.1f32),
        black_box(0.25f32),
        black_box(0.75f32),
    );
    #[allow(unused_mut)]
    let mut acc = 0.0f32;
    // The cone on its own set-up (no cap geometry), the projected maps on a
    // Cap (whose geometry they need).
    #[cfg(feature = "cone")]
    {
        use projcap::Sampler;
        if let Some(x) = projcap::ConeSampler::from_angles(a, b)
            .ok()
            .and_then(|c| c.sample([s, t]))
        {
            acc += x.direction.z;
        }
    }
    #[cfg(any(feature = "parallel", feature = "radial", feature = "auto"))]
    {
        use projcap::{Cap, Sampler};
        if let Ok(cap) = Cap::<f32>::from_angles(a, b) {
            #[cfg(feature = "parallel")]
            if let Some(x) = projcap::ParallelMap::new(cap).sample([s, t]) {
                acc += x.direction.z;
            }
            #[cfg(feature = "radial")]
            if let Some(x) = projcap::RadialMap::new(cap).sample([s, t]) {
                acc += x.direction.z;
            }
            #[cfg(feature = "auto")]
            if let Some(x) = projcap::AutoMap::new(cap).sample([s, t]) {
                acc += x.direction.z;
            }
        }
    }
    black_box((a, b, s, t, acc));
    debug::exit(debug::EXIT_SUCCESS);
    loop {}
}
