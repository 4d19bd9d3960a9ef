//! The flash of [`line_follower`](fuzzydrive_firmware::line_follower) with the default math
//! backend (`libm`), or with `NoMath` under the feature `nomath`: one inference on opaque
//! inputs (`scripts/firmware_cost.sh` subtracts `footprint_baseline`).
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m_rt::entry;
use fuzzydrive_firmware::board;
use fuzzydrive_firmware::line_follower::{LineFollower, line_follower};

#[cfg(not(feature = "nomath"))]
type Backend = fuzzydrive::fuzzy_core::DefaultMath;
#[cfg(feature = "nomath")]
type Backend = fuzzydrive::fuzzy_core::NoMath;

const ENGINE: LineFollower<Backend> = line_follower();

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
