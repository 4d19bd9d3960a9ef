//! The controller's flash and RAM footprint: this binary runs one inference of the build's controller
//! (`f32` or Q16, see the crate docs) on opaque inputs; [`footprint_baseline`](../footprint_baseline)
//! is the same without the inference. `scripts/firmware_cost.sh` subtracts their section sizes.
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m_rt::entry;
use fuzzydrive::controllers::PAPER_F32;
use fuzzydrive::fixed_point::PAPER_Q16;
use fuzzydrive::fuzzy_core::Q16;
use fuzzydrive_firmware::{CONTROLLER, Controller, board};

/// One inference of [`PAPER_F32`].
#[inline(never)]
fn infer_f32(x: [f32; 2]) -> [f32; 2] {
    PAPER_F32.eval(&x)
}

/// One inference of [`PAPER_Q16`], inputs and outputs converted from and to `f32` as in the
/// closed loop.
#[inline(never)]
fn infer_q16(x: [f32; 2]) -> [f32; 2] {
    PAPER_Q16.eval(&x.map(Q16::from_f32)).map(Q16::to_f32)
}

#[entry]
fn main() -> ! {
    let x = [0.3_f32, 12.0];
    let y = match CONTROLLER {
        Controller::F32 => infer_f32(black_box(x)),
        Controller::Q16 => infer_q16(black_box(x)),
    };
    black_box(y);
    board::exit(true)
}

fuzzydrive_firmware::fault_handlers!(quiet);
