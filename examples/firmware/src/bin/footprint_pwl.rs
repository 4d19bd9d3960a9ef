//! The flash of [`line_follower`](fuzzydrive_firmware::line_follower) with the default math backend (`libm`): one inference
//! on opaque inputs (`scripts/firmware_cost.sh` subtracts `footprint_baseline`).
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m_rt::entry;
use fuzzydrive::fuzzy_core::DefaultMath;
use fuzzydrive_firmware::board;
use fuzzydrive_firmware::line_follower::{LineFollower, line_follower};

const ENGINE: LineFollower<DefaultMath> = line_follower();

#[inline(never)]
fn infer(x: [f32; 3]) -> [f32; 2] {
    ENGINE.eval(&x)
}

#[entry]
fn main() -> ! {
    black_box(infer(black_box([0.3, -0.2, 0.6])));
    board::exit(true)
}

fuzzydrive_firmware::fault_handlers!(quiet);
