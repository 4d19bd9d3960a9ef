//! The paper's fuzzy controller in Q16.16 fixed point on a real robot: a Raspberry Pi Pico
//! (RP2040, Cortex-M0+, no FPU), two quadrature wheel encoders decoded by the PIO, a
//! TB6612FNG dual H-bridge. The whole loop is in Q16.16 (no floating point in the control
//! step).
//!
//! Every 10 ms (the 1 MHz hardware timer): read both encoder counts → the library's control
//! step ([`ControlLoop::step_encoders`]: odometry, the navigator's fault checks, pose estimate,
//! goal errors, the controller, saturation, all in Q16) → duty cycle and direction pins of both
//! motors; one defmt line per decision. Wiring, flashing and what it logs: `README.md`.
//!
//! Safe stop: a navigator fault (a stalled, stuck or reversed wheel, an overrun) or a motor
//! driver error sets 0 % duty and pulls the TB6612FNG's STBY low for good. A panic pulls STBY
//! low and leaves a mark in a watchdog scratch register; the watchdog, fed once per period,
//! then resets the chip within 50 ms, as it does if the loop hangs. After a reset with the mark
//! (a panic) the firmware keeps the motors off for that boot; after a hang it starts again.
#![no_std]
#![no_main]

use core::cell::RefCell;
use core::panic::PanicInfo;

use critical_section::Mutex;
use defmt_rtt as _;
use embedded_hal::digital::OutputPin;
use fuzzydrive::control_loop::ControlLoop;
use fuzzydrive::controllers::Fuzzy;
use fuzzydrive::diffdrive::{Odometry, Pose, Ticks};
use fuzzydrive::fixed_point::PAPER_Q16;
use fuzzydrive::fuzzy_core::Q16;
use fuzzydrive::motor_driver::{ApplyError, Drive, Forward, InputPair, Motor, WheelMotor};
use fuzzydrive::navigator::{self, Decision, Goal, Navigator, NavigatorConfig};
use fuzzydrive::scenario::ROBOT_Q16;
use hal::fugit::ExtU32;
use hal::gpio::ValidFunction;
use hal::gpio::bank0::Gpio22;
use hal::gpio::{FunctionPio0, FunctionPio1, FunctionSioOutput, Pin, PinId, PullDown, PullUp};
use hal::pio::{PIO, ValidStateMachine};
use hal::pio::{PIOBuilder, PIOExt, Rx, ShiftDirection, StateMachineIndex, UninitStateMachine};
use hal::watchdog::ScratchRegister;
use hal::{Clock, pac};
use rp2040_hal as hal;

/// The second-stage bootloader for the Pico's W25Q080 flash.
// SAFETY: `memory.x` places the `.boot2` section in the first 256 bytes of flash, where the
// RP2040's boot ROM loads it from; nothing else is in that section. The one `unsafe` of this
// firmware (edition 2024 spells a link section as one).
#[allow(unsafe_code)]
#[unsafe(link_section = ".boot2")]
#[used]
pub static BOOT2_FIRMWARE: [u8; 256] = rp2040_boot2::BOOT_LOADER_W25Q080;

/// Where to go, m, from the start pose (0, 0) facing +x.
const GOAL: Goal<Q16> = Goal::new(Q16::from_int(2), Q16::from_int(1));
/// Encoder ticks per wheel revolution after the ×4 quadrature count (for example a 12-line
/// motor encoder behind a 30:1 gearbox: 12 × 4 × 30).
const TICKS_PER_REV: u32 = 1440;
/// The wheel speed at 100 % duty on your supply, rad/s.
const FULL_SCALE_RADPS: Q16 = Q16::from_int(10);
/// The Pico's crystal, Hz.
const XTAL_HZ: u32 = 12_000_000;
/// PWM frequency, Hz.
const PWM_HZ: u32 = 20_000;
/// The control period, µs (100 Hz).
const PERIOD_US: u64 = 10_000;
/// What the panic handler leaves in watchdog scratch register 0 (it survives the watchdog's
/// reset, not a power cycle).
const PANICKED: u32 = 0x5AFE_0FF5;

/// The TB6612FNG's STBY pin (low: both motors off) and the watchdog, shared with the panic
/// handler.
struct Safety {
    stby: Pin<Gpio22, FunctionSioOutput, PullDown>,
    watchdog: hal::Watchdog,
}

static SAFETY: Mutex<RefCell<Option<Safety>>> = Mutex::new(RefCell::new(None));

/// `f` on the shared pin and watchdog, if they are there (and not in use: a panic inside
/// `with_safety` itself does nothing here).
fn with_safety(f: impl FnOnce(&mut Safety)) {
    critical_section::with(|cs| {
        if let Ok(mut safety) = SAFETY.borrow(cs).try_borrow_mut() {
            if let Some(safety) = safety.as_mut() {
                f(safety);
            }
        }
    });
}

/// The x4 quadrature decoder of pico-examples' `quadrature_encoder.pio`, as a PIO program: a
/// jump table at address 0 indexed by the previous and the new state of pins A and B, the
/// count in Y, pushed to the RX FIFO after every sample. It counts up when B leads A.
fn quadrature_program() -> pio::Program<32> {
    pio::pio_asm!(
        ".origin 0",
        // previous 00
        "    jmp update",
        "    jmp decrement",
        "    jmp increment",
        "    jmp update",
        // previous 01
        "    jmp increment",
        "    jmp update",
        "    jmp update",
        "    jmp decrement",
        // previous 10
        "    jmp decrement",
        "    jmp update",
        "    jmp update",
        "    jmp increment",
        // previous 11
        "    jmp update",
        "    jmp increment",
        "decrement:",
        "    jmp y--, update",
        ".wrap_target",
        "update:",
        "    mov isr, y",
        "    push noblock",
        "    out isr, 2",
        "    in pins, 2",
        "    mov osr, isr",
        "    mov pc, isr",
        "increment:",
        "    mov y, ~y",
        "    jmp y--, increment_cont",
        "increment_cont:",
        "    mov y, ~y",
        ".wrap",
    )
    .program
}

/// One wheel's encoder: a PIO state machine running [`quadrature_program`] on pins A and A + 1.
struct Encoder<SM: ValidStateMachine> {
    rx: Rx<SM>,
}

impl<SM: ValidStateMachine> Encoder<SM> {
    /// The count now: the state machine pushes it after every sample, so the freshest value
    /// is the one after the FIFO is drained.
    fn count(&mut self) -> i32 {
        while self.rx.read().is_some() {}
        loop {
            if let Some(v) = self.rx.read() {
                return v as i32;
            }
        }
    }
}

/// Installs the decoder in `pio` (at address 0, as its jump table needs: one PIO block per
/// encoder) and starts it on `sm` with pins `a` and `b` (b = a + 1); `None` if the pins are not
/// consecutive or the program does not fit.
fn encoder<P, S, F, A, B>(
    pio: &mut PIO<P>,
    sm: UninitStateMachine<(P, S)>,
    a: Pin<A, F, PullUp>,
    b: Pin<B, F, PullUp>,
) -> Option<Encoder<(P, S)>>
where
    P: PIOExt,
    S: StateMachineIndex,
    F: hal::gpio::Function,
    A: PinId + ValidFunction<F>,
    B: PinId + ValidFunction<F>,
{
    let base = a.id().num;
    if b.id().num != base + 1 {
        return None;
    }
    let program = pio.install(&quadrature_program()).ok()?;
    if program.offset() != 0 {
        return None;
    }
    let (mut sm, rx, _) = PIOBuilder::from_installed_program(program)
        .in_pin_base(base)
        .in_shift_direction(ShiftDirection::Left)
        .out_shift_direction(ShiftDirection::Right)
        .buffers(hal::pio::Buffers::OnlyRx)
        // 125 MHz / 16: about a million samples per second.
        .clock_divisor_fixed_point(16, 0)
        .build(sm);
    sm.set_pindirs([
        (base, hal::pio::PinDir::Input),
        (base + 1, hal::pio::PinDir::Input),
    ]);
    // Y = 0, and the previous state is the pins' state now (no false first step).
    sm.exec_instruction(pio::Instruction {
        operands: pio::InstructionOperands::SET {
            destination: pio::SetDestination::Y,
            data: 0,
        },
        delay: 0,
        side_set: None,
    });
    sm.exec_instruction(pio::Instruction {
        operands: pio::InstructionOperands::MOV {
            destination: pio::MovDestination::OSR,
            op: pio::MovOperation::None,
            source: pio::MovSource::PINS,
        },
        delay: 0,
        side_set: None,
    });
    sm.start();
    Some(Encoder { rx })
}

/// One control period: the library's step on the encoder counts. `scripts/boards.sh` checks
/// in the linked binary that nothing this calls can panic.
#[inline(never)]
fn control_step<C, R, L>(
    robot: &mut ControlLoop<Q16, C, R, L>,
    odometry: &mut Odometry<Q16>,
    ticks: Ticks,
    elapsed_s: Q16,
) -> Result<Decision<Q16>, ApplyError<R, L>>
where
    C: navigator::Controller<Q16>,
    R: WheelMotor,
    L: WheelMotor,
{
    robot.step_encoders(odometry, ticks, elapsed_s, &GOAL)
}

#[hal::entry]
fn main() -> ! {
    let Some(mut pac) = pac::Peripherals::take() else {
        halt()
    };
    let mut watchdog = hal::Watchdog::new(pac.WATCHDOG);
    // A panic leaves its mark before the watchdog resets the chip: then stay stopped, once.
    let after_panic = watchdog.read_scratch(ScratchRegister::Scratch0) == PANICKED;
    watchdog.write_scratch(ScratchRegister::Scratch0, 0);
    let Ok(clocks) = hal::clocks::init_clocks_and_plls(
        XTAL_HZ,
        pac.XOSC,
        pac.CLOCKS,
        pac.PLL_SYS,
        pac.PLL_USB,
        &mut pac.RESETS,
        &mut watchdog,
    ) else {
        halt()
    };
    let sio = hal::Sio::new(pac.SIO);
    let pins = hal::gpio::Pins::new(
        pac.IO_BANK0,
        pac.PADS_BANK0,
        sio.gpio_bank0,
        &mut pac.RESETS,
    );

    // STBY low: the bridge is off until the loop runs.
    let stby = pins
        .gpio22
        .into_push_pull_output_in_state(hal::gpio::PinState::Low);
    if after_panic {
        defmt::error!("reset after a panic: the motors stay off (reset again to start)");
        halt()
    }

    // PWM slice 0 at 20 kHz: PWMA on GP16 (channel A, right), PWMB on GP17 (B, left).
    let slices = hal::pwm::Slices::new(pac.PWM, &mut pac.RESETS);
    let mut pwm = slices.pwm0;
    let top = clocks.system_clock.freq().to_Hz() / PWM_HZ - 1;
    pwm.set_div_int(1);
    pwm.set_div_frac(0);
    pwm.set_top(u16::try_from(top).unwrap_or(u16::MAX));
    pwm.enable();
    let mut pwm_a = pwm.channel_a;
    let mut pwm_b = pwm.channel_b;
    let _ = pwm_a.output_to(pins.gpio16);
    let _ = pwm_b.output_to(pins.gpio17);
    let ain = InputPair::new(
        pins.gpio18.into_push_pull_output(),
        pins.gpio19.into_push_pull_output(),
    );
    let bin = InputPair::new(
        pins.gpio20.into_push_pull_output(),
        pins.gpio21.into_push_pull_output(),
    );
    // The left motor is mirrored: its forward is IN1 low, IN2 high.
    let right = Motor::new(pwm_a, ain, Forward::High);
    let left = Motor::new(pwm_b, bin, Forward::Low);

    // Encoders: right on GP12/GP13 (PIO0), left on GP10/GP11 (PIO1).
    let (mut pio0, sm0, ..) = pac.PIO0.split(&mut pac.RESETS);
    let (mut pio1, sm1, ..) = pac.PIO1.split(&mut pac.RESETS);
    let right_encoder = encoder(
        &mut pio0,
        sm0,
        pins.gpio12.reconfigure::<FunctionPio0, PullUp>(),
        pins.gpio13.reconfigure::<FunctionPio0, PullUp>(),
    );
    let left_encoder = encoder(
        &mut pio1,
        sm1,
        pins.gpio10.reconfigure::<FunctionPio1, PullUp>(),
        pins.gpio11.reconfigure::<FunctionPio1, PullUp>(),
    );
    let (Some(mut right_encoder), Some(mut left_encoder)) = (right_encoder, left_encoder) else {
        halt()
    };
    // The left motor is mounted mirrored, so its encoder counts down going forward.
    let mut ticks = || Ticks {
        right: right_encoder.count(),
        left: left_encoder.count().wrapping_neg(),
    };

    // Everything in Q16.16: the paper's controller (`PAPER_Q16`), the navigator and the
    // odometry (`ROBOT_Q16`). No floating point in the control step.
    let (Ok(drive), Ok(navigator)) = (
        Drive::new(right, left, FULL_SCALE_RADPS),
        Navigator::new(
            ROBOT_Q16,
            NavigatorConfig::default(),
            Fuzzy::new(&PAPER_Q16),
        ),
    ) else {
        halt()
    };
    let mut robot = ControlLoop::new(navigator, drive);
    let Ok(mut odometry) =
        Odometry::try_new(ROBOT_Q16.geometry, TICKS_PER_REV, ticks(), Pose::default())
    else {
        halt()
    };

    let timer = hal::Timer::new(pac.TIMER, &mut pac.RESETS, &clocks);
    watchdog.start(50_000.micros());
    critical_section::with(|cs| SAFETY.borrow(cs).replace(Some(Safety { stby, watchdog })));
    defmt::info!("start: goal ({}, {}) m", GOAL.x_m, GOAL.y_m);
    with_safety(|s| {
        let _ = s.stby.set_high();
    });
    let mut last = timer.get_counter().ticks();
    let mut next = last + PERIOD_US;
    loop {
        while timer.get_counter().ticks() < next {}
        let now = timer.get_counter().ticks();
        // Drift-free, and after an overrun the next period starts now.
        next = (next + PERIOD_US).max(now + 1);
        // µs to Q16 seconds without a division: × 2¹⁶/10⁶ = × 4295/2¹⁶ (8·10⁻⁶ high),
        // capped at 0.5 s (far past the overrun limit), where the product still fits.
        let us = now.wrapping_sub(last).min(500_000) as u32;
        let elapsed_s = Q16::from_bits(((us * 4295 + (1 << 15)) >> 16) as i32);
        last = now;
        with_safety(|s| s.watchdog.feed());
        match control_step(&mut robot, &mut odometry, ticks(), elapsed_s) {
            Ok(d) => {
                defmt::info!("{}", d);
                if let Some(fault) = d.fault {
                    defmt::error!("fault {}: stopped", fault);
                    halt_stopped()
                }
            }
            Err(_) => {
                defmt::error!("the motor driver failed: stopped");
                halt_stopped()
            }
        }
    }
}

/// Waits for good before the watchdog runs (the motors were never started).
fn halt() -> ! {
    loop {
        cortex_m::asm::wfi();
    }
}

/// STBY low, then waits for good, feeding the watchdog so that the stop is not undone by a
/// reset.
fn halt_stopped() -> ! {
    with_safety(|s| {
        let _ = s.stby.set_low();
    });
    loop {
        with_safety(|s| s.watchdog.feed());
        cortex_m::asm::nop();
    }
}

/// Pulls STBY low, leaves the mark, logs the panic and waits: the watchdog, no longer fed,
/// resets the chip within 50 ms (during the reset every pin is an input and STBY's pull-down
/// keeps the TB6612FNG off), and after the reset `main` finds the mark and stays stopped.
#[panic_handler]
fn panic(info: &PanicInfo<'_>) -> ! {
    with_safety(|s| {
        let _ = s.stby.set_low();
        s.watchdog
            .write_scratch(ScratchRegister::Scratch0, PANICKED);
    });
    defmt::error!("panic: {}", defmt::Display2Format(info));
    loop {
        cortex_m::asm::nop();
    }
}
