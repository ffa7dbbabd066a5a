//! Fuzz target `parse_text`: see `headneck_fuzz::parse_text_target` (fuzz/src/lib.rs) for what it runs.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| headneck_fuzz::parse_text_target(data));
