//! The tuner's data-file reader on any text: `fuzzydrive_fuzz::tune_data`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| fuzzydrive_fuzz::tune_data(data));
