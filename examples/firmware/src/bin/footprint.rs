//! The controller's flash and RAM footprint: this binary runs one inference of the build's controller
//! (`f32` or Q16, see the crate docs) on opaque inputs; [`footprint_baseline`](../footprint_baseline)
//! is the same without the inference. `scripts/firmware_cost.sh` subtracts their section sizes.
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m_rt::entry;
use fuzzydrive::controllers::{AGILE_F32, PAPER_F32, TRACKER_F32};
use fuzzydrive::fixed_point::{AGILE_Q16, PAPER_Q16, TRACKER_Q16};
use fuzzydrive::fuzzy_core::Q16;
use fuzzydrive_firmware::{CONTROLLER, Controller, board};

/// One inference of [`PAPER_F32`].
#[inline(never)]
fn infer_f32(x: [f32; 2]) -> [f32; 2] {
    PAPER_F32.eval(&x)
}

/// One inference of [`PAPER_Q16`], as the `cost` binary measures it: `Q16` in, `Q16` out
/// (the closed loop's conversions from and to `f32` are the plant's side, not the controller's).
#[inline(never)]
fn infer_q16(x: [Q16; 2]) -> [Q16; 2] {
    PAPER_Q16.eval(&x)
}

/// One inference of [`AGILE_F32`].
#[inline(never)]
fn infer_agile_f32(x: [f32; 2]) -> [f32; 2] {
    AGILE_F32.eval(&x)
}

/// One inference of [`AGILE_Q16`].
#[inline(never)]
fn infer_agile_q16(x: [Q16; 2]) -> [Q16; 2] {
    AGILE_Q16.eval(&x)
}

/// One inference of [`TRACKER_F32`].
#[inline(never)]
fn infer_tracker_f32(x: [f32; 2]) -> [f32; 1] {
    TRACKER_F32.eval(&x)
}

/// One inference of [`TRACKER_Q16`].
#[inline(never)]
fn infer_tracker_q16(x: [Q16; 2]) -> [Q16; 1] {
    TRACKER_Q16.eval(&x)
}

#[entry]
fn main() -> ! {
    match CONTROLLER {
        Controller::F32 => {
            black_box(infer_f32(black_box([0.3, 12.0])));
        }
        Controller::Q16 | Controller::Fixed => {
            black_box(infer_q16(black_box([
                Q16::from_bits(19_661),
                Q16::from_int(12),
            ])));
        }
        Controller::AgileF32 => {
            black_box(infer_agile_f32(black_box([0.3, 12.0])));
        }
        Controller::AgileQ16 => {
            black_box(infer_agile_q16(black_box([
                Q16::from_bits(19_661),
                Q16::from_int(12),
            ])));
        }
        Controller::TrackF32 => {
            black_box(infer_tracker_f32(black_box([0.05, -0.02])));
        }
        Controller::TrackQ16 => {
            black_box(infer_tracker_q16(black_box([
                Q16::from_bits(3_277),
                Q16::from_bits(-1_311),
            ])));
        }
    }
    board::exit(true)
}

fuzzydrive_firmware::fault_handlers!(quiet);
