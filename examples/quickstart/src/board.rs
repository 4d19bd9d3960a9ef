//! The stand-in board of the quick start under QEMU: **replace this module with your HAL.**
//!
//! On a real board, [`take`] is your HAL's set-up: `pwm_a`/`pwm_b` are two PWM channels
//! (`embedded_hal::pwm::SetDutyCycle`, at 1–20 kHz), `ain1` … `bin2` four push-pull outputs
//! (`embedded_hal::digital::OutputPin`), `timer` a hardware timer that fires every 10 ms, and
//! `sensor` your line sensor (offset of the line in [−1, 1], positive to the left, and the
//! forward speed as a fraction of the top speed, from the wheel encoders).
//!
//! Here the PWM channels and pins record what they are set to, the sensor sweeps the line from
//! past the right edge to past the left at a low and a high speed and then reads NaN (a
//! fault), and [`Timer::wait`] prints each step's reading and motor commands over semihosting,
//! counts the instructions of the control step (SysTick under QEMU's `-icount shift=10`), checks
//! that the robot turns towards the line and stops on the fault, and ends the run.

use core::convert::Infallible;
use core::sync::atomic::{AtomicBool, AtomicU16, AtomicU32, Ordering::Relaxed};

use cortex_m::peripheral::{SYST, syst::SystClkSource};
use cortex_m_semihosting::{debug, hio};
use embedded_hal::digital::{ErrorType as PinErrorType, OutputPin};
use embedded_hal::pwm::{ErrorType, SetDutyCycle};

/// The duty cycle that is 100 % on the stand-in PWM channels.
const MAX_DUTY: u16 = 1000;
/// The readings: 51 offsets from −1.25 to 1.25 at speed 0.2, the same at 0.9, then NaN.
const STEPS: u32 = 103;

static DUTY: [AtomicU16; 2] = [AtomicU16::new(0), AtomicU16::new(0)];
static LEVEL: [AtomicBool; 4] = [
    AtomicBool::new(false),
    AtomicBool::new(false),
    AtomicBool::new(false),
    AtomicBool::new(false),
];
/// The step being read (set by [`Timer::wait`]).
static STEP: AtomicU32 = AtomicU32::new(0);

/// A PWM channel that records its duty cycle.
pub struct Pwm(usize);

impl ErrorType for Pwm {
    type Error = Infallible;
}

impl SetDutyCycle for Pwm {
    fn max_duty_cycle(&self) -> u16 {
        MAX_DUTY
    }
    fn set_duty_cycle(&mut self, duty: u16) -> Result<(), Infallible> {
        DUTY[self.0].store(duty, Relaxed);
        Ok(())
    }
}

/// An output pin that records its level.
pub struct Pin(usize);

impl PinErrorType for Pin {
    type Error = Infallible;
}

impl OutputPin for Pin {
    fn set_low(&mut self) -> Result<(), Infallible> {
        LEVEL[self.0].store(false, Relaxed);
        Ok(())
    }
    fn set_high(&mut self) -> Result<(), Infallible> {
        LEVEL[self.0].store(true, Relaxed);
        Ok(())
    }
}

/// The line sensor's readings of the step.
pub struct Sensor;

impl Sensor {
    /// Where the line is: −1 far right … 1 far left (here past both ends, then NaN).
    pub fn offset(&self) -> f32 {
        reading(STEP.load(Relaxed)).0
    }
    /// The forward speed as a fraction of the top speed.
    pub fn speed(&self) -> f32 {
        reading(STEP.load(Relaxed)).1
    }
}

fn reading(step: u32) -> (f32, f32) {
    match step {
        0..=50 => (-1.25 + 0.05 * step as f32, 0.2),
        51..=101 => (-1.25 + 0.05 * (step - 51) as f32, 0.9),
        _ => (f32::NAN, 0.5),
    }
}

/// The 100 Hz control period (here: the end of one control step and the start of the next).
pub struct Timer {
    /// Owned, so that nothing else reconfigures it.
    _syst: SYST,
    started: bool,
    out: hio::HostStream,
    /// SysTick at the end of the last `wait`.
    start: u32,
    ticks_per_1000_instructions: u32,
    counted: (u32, u32, u32),
    passed: bool,
}

/// The quick start's parts.
pub struct Board {
    /// PWMA: the right motor's PWM.
    pub pwm_a: Pwm,
    /// AIN1.
    pub ain1: Pin,
    /// AIN2.
    pub ain2: Pin,
    /// PWMB: the left motor's PWM.
    pub pwm_b: Pwm,
    /// BIN1.
    pub bin1: Pin,
    /// BIN2.
    pub bin2: Pin,
    /// The control period.
    pub timer: Timer,
    /// The line sensor.
    pub sensor: Sensor,
}

const SYST_MASK: u32 = 0x00FF_FFFF;

fn ticks(syst_before: u32, syst_after: u32) -> u32 {
    syst_before.wrapping_sub(syst_after) & SYST_MASK
}

/// The board, once.
pub fn take() -> Board {
    let (Some(p), Ok(out)) = (cortex_m::Peripherals::take(), hio::hstdout()) else {
        exit(false)
    };
    let mut syst = p.SYST;
    syst.set_clock_source(SystClkSource::Core);
    syst.set_reload(SYST_MASK);
    syst.clear_current();
    syst.enable_counter();
    // Ticks per instruction: `asm::delay` loops take two instructions per iteration.
    let delay = |n: u32| {
        let t0 = SYST::get_current();
        cortex_m::asm::delay(n);
        ticks(t0, SYST::get_current())
    };
    let (short, long) = (delay(1_000), delay(21_000));
    let ticks_per_1000_instructions = long.saturating_sub(short) / 40;
    Board {
        pwm_a: Pwm(0),
        ain1: Pin(0),
        ain2: Pin(1),
        pwm_b: Pwm(1),
        bin1: Pin(2),
        bin2: Pin(3),
        timer: Timer {
            _syst: syst,
            started: false,
            out,
            start: SYST::get_current(),
            ticks_per_1000_instructions,
            counted: (u32::MAX, 0, 0),
            passed: true,
        },
        sensor: Sensor,
    }
}

impl Timer {
    /// Waits for the next period: here, reports the step just taken and starts the next.
    pub fn wait(&mut self) {
        let end = SYST::get_current();
        if self.started {
            let step = STEP.load(Relaxed);
            self.report(step, ticks(self.start, end));
            STEP.store(step + 1, Relaxed);
            if step + 1 == STEPS {
                self.finish();
            }
        }
        self.started = true;
        self.start = SYST::get_current();
    }

    /// The signed duty of the right and left motors (right: forward is AIN1 high; left,
    /// mirrored: BIN1 low).
    fn duties() -> (i32, i32) {
        let level = |i: usize| LEVEL[i].load(Relaxed);
        let duty = |i: usize| i32::from(DUTY[i].load(Relaxed));
        let right = if level(0) && !level(1) {
            duty(0)
        } else {
            -duty(0)
        };
        let left = if !level(2) && level(3) {
            duty(1)
        } else {
            -duty(1)
        };
        (right, left)
    }

    #[inline(never)]
    fn report(&mut self, step: u32, ticks: u32) {
        let (offset, speed) = reading(step);
        let (right, left) = Self::duties();
        let instructions = ticks
            .saturating_mul(1000)
            .checked_div(self.ticks_per_1000_instructions)
            .unwrap_or(0);
        let (min, max, sum) = self.counted;
        self.counted = (
            min.min(instructions),
            max.max(instructions),
            sum.saturating_add(instructions),
        );
        // Turns towards the line (the right wheel faster when it is to the left), and stops on
        // a NaN reading.
        let ok = if offset.is_nan() {
            right == 0 && left == 0
        } else if offset.abs() >= 0.25 {
            (right > left) == (offset > 0.0)
        } else {
            right > 0 && left > 0
        };
        self.passed &= ok;
        if step % 5 == 0 || !ok || offset.is_nan() {
            // Integers only (offset in hundredths): no `core::fmt` in the binary, whose float
            // formatting alone is about 8 KiB, and no panic path anywhere.
            let mut line = Line::new();
            line.push("step ").int(step as i32, 3).push(" offset ");
            if offset.is_nan() {
                line.push("   NaN");
            } else {
                line.int((offset * 100.0) as i32, 6);
            }
            line.push("/100 speed ").int((speed * 10.0) as i32, 2);
            line.push("/10 -> left ")
                .int(left, 5)
                .push(" right ")
                .int(right, 5);
            line.push(" (of 1000)")
                .push(if ok { "\n" } else { "  WRONG\n" });
            let _ = self.out.write_all(line.as_bytes());
        }
    }

    #[inline(never)]
    fn finish(&mut self) -> ! {
        let (min, max, sum) = self.counted;
        let mut line = Line::new();
        if self.ticks_per_1000_instructions > 0 {
            line.push("instructions per control step: mean ")
                .int((sum / STEPS) as i32, 0)
                .push(", min ")
                .int(min as i32, 0)
                .push(", max ")
                .int(max as i32, 0)
                .push(" (sensor stand-in, controller, motor adapter)\n");
        } else {
            line.push("instructions: not counted (run QEMU with -icount shift=10)\n");
        }
        line.push(if self.passed {
            "result PASS\n"
        } else {
            "result FAIL\n"
        });
        let _ = self.out.write_all(line.as_bytes());
        exit(self.passed)
    }
}

/// Text for the host, cut at 256 bytes.
struct Line {
    bytes: [u8; 256],
    len: usize,
}

impl Line {
    fn new() -> Self {
        Self {
            bytes: [0; 256],
            len: 0,
        }
    }
    fn as_bytes(&self) -> &[u8] {
        self.bytes.split_at(self.len.min(self.bytes.len())).0
    }
    #[inline(never)]
    fn push(&mut self, s: &str) -> &mut Self {
        for &b in s.as_bytes() {
            self.push_byte(b);
        }
        self
    }
    /// `n` in decimal, right-aligned in `width` characters.
    #[inline(never)]
    fn int(&mut self, n: i32, width: usize) -> &mut Self {
        let mut digits = [b' '; 12];
        let mut k = digits.len();
        let mut m = n.unsigned_abs();
        loop {
            k -= 1;
            if let Some(d) = digits.get_mut(k) {
                *d = b'0' + (m % 10) as u8;
            }
            m /= 10;
            if m == 0 || k == 1 {
                break;
            }
        }
        if n < 0 {
            k -= 1;
            if let Some(d) = digits.get_mut(k) {
                *d = b'-';
            }
        }
        let start = k.min(digits.len().saturating_sub(width));
        for &b in digits.get(start..).unwrap_or(&[]) {
            self.push_byte(b);
        }
        self
    }
    fn push_byte(&mut self, b: u8) {
        if let Some(slot) = self.bytes.get_mut(self.len) {
            *slot = b;
            self.len += 1;
        }
    }
}

/// Ends the run: QEMU exits with status 0 if `success`, else 1.
fn exit(success: bool) -> ! {
    debug::exit(if success {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::wfi();
    }
}
