//! The FCL reader on any text: `fuzzydrive_fuzz::parse_fcl`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| fuzzydrive_fuzz::parse_fcl(data));
