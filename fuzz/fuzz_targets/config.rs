//! Fuzz target `config`: see `headneck_fuzz::config_target` (fuzz/src/lib.rs) for what it runs.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| headneck_fuzz::config_target(data));
