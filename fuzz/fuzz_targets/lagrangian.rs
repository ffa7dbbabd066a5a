//! Fuzz target `lagrangian`: see `headneck_fuzz::lagrangian_target` (fuzz/src/lib.rs) for what it runs.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| headneck_fuzz::lagrangian_target(data));
