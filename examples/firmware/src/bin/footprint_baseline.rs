//! The baseline of `footprint`: the same program without the inference, so that the difference of
//! their section sizes is what the controller costs in flash and RAM (`scripts/firmware_cost.sh`).
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m_rt::entry;
use fuzzydrive_firmware::board;

#[entry]
fn main() -> ! {
    let x = [0.3_f32, 12.0];
    let y = black_box(x);
    black_box(y);
    board::exit(true)
}

fuzzydrive_firmware::fault_handlers!(quiet);
