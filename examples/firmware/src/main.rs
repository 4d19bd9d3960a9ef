//! The device check: the paper's case B closed on the device (see `mission`), trace over
//! semihosting, exit status 0 when the goal is reached and the motors are at rest.
//!
//! `cargo run --release` (Cortex-M4F, f32 controller) or
//! `cargo run --release --target thumbv6m-none-eabi` (Cortex-M0, Q16 controller).
#![no_std]
#![no_main]

use core::fmt::Write;

use cortex_m_rt::entry;
use fuzzydrive_firmware::board::{self, BOARD, Host};
use fuzzydrive_firmware::{CONTROLLER, mission};

#[entry]
fn main() -> ! {
    let Some(mut out) = Host::stdout() else {
        board::exit(false)
    };
    let _ = writeln!(out, "# board {BOARD}");
    let passed = match mission::run(&mut out, CONTROLLER, mission::SEED) {
        Ok(outcome) => outcome.passed(),
        Err(e) => {
            let _ = writeln!(out, "error: {e}");
            false
        }
    };
    let _ = out.flush();
    board::exit(passed)
}

fuzzydrive_firmware::fault_handlers!(report);
