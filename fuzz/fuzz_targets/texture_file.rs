//! Fuzz target: [`j3d_fuzz::texture_file`] on every input libFuzzer makes up.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| j3d_fuzz::texture_file(data));
