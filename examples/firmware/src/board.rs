//! The emulated board: its name, text to the host over semihosting, and the exit status.
//!
//! Under QEMU with `-semihosting-config enable=on,target=native`, [`exit`] ends QEMU with status
//! 0 or 1; the panic and HardFault handlers of the binaries exit with 1.

use core::fmt;

use cortex_m_semihosting::{debug, hio};

/// The QEMU board this target runs on, and its core.
pub const BOARD: &str = if cfg!(target_abi = "eabihf") {
    "mps2-an386 (Cortex-M4F)"
} else {
    "microbit (Cortex-M0, no FPU)"
};

/// Ends the program: QEMU exits with status 0 if `success`, else 1.
pub fn exit(success: bool) -> ! {
    debug::exit(if success {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    // Without a debugger that takes the exit request, stop here.
    loop {
        cortex_m::asm::wfi();
    }
}

/// The host's standard output, one semihosting call per line (or per 128 bytes).
pub struct Host {
    stream: hio::HostStream,
    line: [u8; 128],
    len: usize,
}

impl Host {
    /// Opens the host's standard output; `None` without a semihosting host.
    pub fn stdout() -> Option<Self> {
        hio::hstdout().ok().map(|stream| Self {
            stream,
            line: [0; 128],
            len: 0,
        })
    }

    /// Writes out what is buffered.
    ///
    /// # Errors
    /// If the host rejects the write.
    pub fn flush(&mut self) -> fmt::Result {
        let (pending, _) = self.line.split_at(self.len.min(self.line.len()));
        self.len = 0;
        self.stream.write_all(pending).map_err(|()| fmt::Error)
    }
}

impl fmt::Write for Host {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for &b in s.as_bytes() {
            if let Some(slot) = self.line.get_mut(self.len) {
                *slot = b;
                self.len += 1;
            }
            if b == b'\n' || self.len == self.line.len() {
                self.flush()?;
            }
        }
        Ok(())
    }
}

/// Writes `args` to the host's standard output, unbuffered; errors are ignored (for panic
/// messages and faults).
pub fn print_now(args: fmt::Arguments<'_>) {
    if let Ok(mut out) = hio::hstdout() {
        let _ = fmt::Write::write_fmt(&mut out, args);
    }
}

/// Defines the binary's panic handler and HardFault handler: both end the run with failure
/// (exit status 1). `fault_handlers!(report)` prints what happened first; `fault_handlers!(quiet)`
/// formats nothing, for the binaries whose linked code is measured or checked for panics
/// (printing would link `core::fmt`).
#[macro_export]
macro_rules! fault_handlers {
    (report) => {
        #[panic_handler]
        fn panic(info: &core::panic::PanicInfo<'_>) -> ! {
            $crate::board::print_now(format_args!("panic: {info}\n"));
            $crate::board::exit(false)
        }

        #[cortex_m_rt::exception]
        #[allow(
            unsafe_code,
            reason = "cortex-m-rt requires the HardFault handler to be `unsafe`"
        )]
        unsafe fn HardFault(frame: &cortex_m_rt::ExceptionFrame) -> ! {
            $crate::board::print_now(format_args!("HardFault at pc {:#010x}\n", frame.pc()));
            $crate::board::exit(false)
        }
    };
    (quiet) => {
        #[panic_handler]
        fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
            $crate::board::exit(false)
        }

        #[cortex_m_rt::exception]
        #[allow(
            unsafe_code,
            reason = "cortex-m-rt requires the HardFault handler to be `unsafe`"
        )]
        unsafe fn HardFault(_: &cortex_m_rt::ExceptionFrame) -> ! {
            $crate::board::exit(false)
        }
    };
}
