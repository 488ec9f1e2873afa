//! The integration tests as one binary, a module per file: the generic core
//! is monomorphised and linked once for all of them rather than once per
//! file, which keeps a change's rebuild short (and mutation testing,
//! `tools/mutants.sh`, about twice as fast).

mod area;
mod boundaries;
mod fuzz_regressions;
mod maps;
mod root_options;
mod sample_accuracy;
mod spec_sections;
mod thresholds;
