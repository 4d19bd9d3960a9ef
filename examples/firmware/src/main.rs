//! The device check: the paper's case B closed on the device (see `mission`), trace over
//! semihosting, exit status 0 when the goal is reached and the motors are at rest.
//!
//! `cargo run --release` (Cortex-M4F, f32 controller) or
//! `cargo run --release --target thumbv6m-none-eabi` (Cortex-M0, Q16 controller).
#![no_std]
#![no_main]

use core::fmt::Write;

use cortex_m_rt::{ExceptionFrame, entry, exception};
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

#[panic_handler]
fn panic(info: &core::panic::PanicInfo<'_>) -> ! {
    board::print_now(format_args!("panic: {info}\n"));
    board::exit(false)
}

#[exception]
#[allow(
    unsafe_code,
    reason = "cortex-m-rt requires the HardFault handler to be `unsafe`"
)]
unsafe fn HardFault(frame: &ExceptionFrame) -> ! {
    board::print_now(format_args!("HardFault at pc {:#010x}\n", frame.pc()));
    board::exit(false)
}
