//! The paper's fuzzy controller on a real robot: an STM32 Nucleo-F401RE (Cortex-M4F, `f32`),
//! two quadrature wheel encoders on timers in encoder mode, a TB6612FNG dual H-bridge.
//!
//! Every 10 ms (TIM5): read both encoder counters → the library's control step
//! ([`ControlLoop::step_encoders`]: odometry, the navigator's fault checks, pose estimate, goal
//! errors, the controller, saturation) → duty cycle and direction pins of both motors; one
//! defmt line per decision. Wiring, flashing and what it logs: `README.md` beside this file.
//!
//! Safe stop: a navigator fault (a stalled, stuck or reversed wheel, an overrun) or a motor
//! driver error sets 0 % duty and pulls the TB6612FNG's STBY low for good. A panic pulls STBY
//! low too; the independent watchdog, fed once per period, then resets the board within 50 ms,
//! as it does if the loop hangs; after a watchdog reset the firmware keeps the motors off.
#![no_std]
#![no_main]

use core::cell::RefCell;
use core::panic::PanicInfo;

use cortex_m::peripheral::DWT;
use cortex_m_rt::entry;
use critical_section::Mutex;
use defmt_rtt as _;
use fuzzydrive::control_loop::ControlLoop;
use fuzzydrive::controllers::{Fuzzy, PAPER_F32};
use fuzzydrive::diffdrive::{Odometry, Pose, Ticks};
use fuzzydrive::motor_driver::{ApplyError, Drive, Forward, InputPair, Motor, WheelMotor};
use fuzzydrive::navigator::{self, Decision, Goal, Navigator, NavigatorConfig};
use fuzzydrive::scenario::ROBOT_F32;
use stm32f4xx_hal::gpio::{Output, PB5};
use stm32f4xx_hal::qei::Qei;
use stm32f4xx_hal::rcc::Config;
use stm32f4xx_hal::watchdog::IndependentWatchdog;
use stm32f4xx_hal::{pac, prelude::*};

/// Where to go, m, from the start pose (0, 0) facing +x.
const GOAL: Goal<f32> = Goal::new(2.0, 1.0);
/// Encoder ticks per wheel revolution after the timers' ×4 quadrature count (for example a
/// 12-line motor encoder behind a 30:1 gearbox: 12 × 4 × 30).
const TICKS_PER_REV: u32 = 1440;
/// The wheel speed at 100 % duty on your supply, rad/s.
const FULL_SCALE_RADPS: f32 = 10.0;
/// The core clock, Hz: the cycle counter measures each period with it.
const SYSCLK_HZ: u32 = 84_000_000;

/// The TB6612FNG's STBY pin (low: both motors off), shared with the panic handler.
static STBY: Mutex<RefCell<Option<PB5<Output>>>> = Mutex::new(RefCell::new(None));

/// STBY high (`true`: the bridge drives) or low (off), if the pin is there.
fn bridge(on: bool) {
    critical_section::with(|cs| {
        if let Ok(mut pin) = STBY.borrow(cs).try_borrow_mut() {
            match pin.as_mut() {
                Some(pin) if on => pin.set_high(),
                Some(pin) => pin.set_low(),
                None => {}
            }
        }
    });
}

/// Both wheels' counts as running 32-bit totals: TIM2 counts 32 bits, TIM4 16, which are
/// extended here by their wrapping differences. The left motor is mounted mirrored, so its
/// encoder counts down going forward: its count is negated.
struct Counters {
    left_total: i32,
    left_raw: u16,
}

impl Counters {
    fn ticks(&mut self, right: &Qei<pac::TIM2>, left: &Qei<pac::TIM4>) -> Ticks {
        let raw = left.count();
        self.left_total = self
            .left_total
            .wrapping_add(i32::from(raw.wrapping_sub(self.left_raw) as i16));
        self.left_raw = raw;
        Ticks {
            right: right.count() as i32,
            left: self.left_total.wrapping_neg(),
        }
    }
}

/// One control period: the library's step on the encoder counts. `scripts/boards.sh` checks
/// in the linked binary that nothing this calls can panic.
#[inline(never)]
fn control_step<C, R, L>(
    robot: &mut ControlLoop<f32, C, R, L>,
    odometry: &mut Odometry<f32>,
    ticks: Ticks,
    elapsed_s: f32,
) -> Result<Decision<f32>, ApplyError<R, L>>
where
    C: navigator::Controller<f32>,
    R: WheelMotor,
    L: WheelMotor,
{
    robot.step_encoders(odometry, ticks, elapsed_s, &GOAL)
}

#[entry]
fn main() -> ! {
    let (Some(dp), Some(mut cp)) = (pac::Peripherals::take(), cortex_m::Peripherals::take()) else {
        halt()
    };
    // A stopped loop (a panic, a hang) ends in a watchdog reset; after one, stay stopped.
    let after_watchdog = dp.RCC.csr().read().wdgrstf().bit_is_set();
    dp.RCC.csr().modify(|_, w| w.rmvf().set_bit());

    // 84 MHz from the ST-LINK's 8 MHz clock (HSE bypass), as the Nucleo is shipped.
    let mut rcc = dp.RCC.freeze(
        Config::hse(8.MHz())
            .bypass_hse_oscillator()
            .sysclk(SYSCLK_HZ.Hz()),
    );
    let gpioa = dp.GPIOA.split(&mut rcc);
    let gpiob = dp.GPIOB.split(&mut rcc);
    let gpioc = dp.GPIOC.split(&mut rcc);

    // STBY low: the bridge is off until the loop runs.
    let mut stby = gpiob.pb5.into_push_pull_output();
    stby.set_low();
    critical_section::with(|cs| STBY.borrow(cs).replace(Some(stby)));
    if after_watchdog {
        defmt::error!("reset by the watchdog (a panic or a hang): the motors stay off");
        halt()
    }

    // Encoders: right on TIM2 (PA0, PA1), left on TIM4 (PB6, PB7), with pull-ups for
    // open-collector outputs.
    let right_encoder = Qei::new(
        dp.TIM2,
        (
            gpioa.pa0.internal_pull_up(true),
            gpioa.pa1.internal_pull_up(true),
        ),
        &mut rcc,
    );
    let left_encoder = Qei::new(
        dp.TIM4,
        (
            gpiob.pb6.internal_pull_up(true),
            gpiob.pb7.internal_pull_up(true),
        ),
        &mut rcc,
    );

    // PWM at 20 kHz on TIM3: PWMA on PA6 (CH1, right), PWMB on PA7 (CH2, left).
    let (_, (ch1, ch2, ..)) = dp.TIM3.pwm_hz(20.kHz(), &mut rcc);
    let mut pwm_a = ch1.with(gpioa.pa6);
    let mut pwm_b = ch2.with(gpioa.pa7);
    pwm_a.set_duty(0);
    pwm_b.set_duty(0);
    pwm_a.enable();
    pwm_b.enable();
    let ain = InputPair::new(
        gpiob.pb0.into_push_pull_output(),
        gpiob.pb1.into_push_pull_output(),
    );
    let bin = InputPair::new(
        gpioc.pc0.into_push_pull_output(),
        gpioc.pc1.into_push_pull_output(),
    );
    // The left motor is mirrored: its forward is IN1 low, IN2 high.
    let right = Motor::new(pwm_a, ain, Forward::High);
    let left = Motor::new(pwm_b, bin, Forward::Low);
    let (Ok(drive), Ok(navigator)) = (
        Drive::new(right, left, FULL_SCALE_RADPS),
        Navigator::new(
            ROBOT_F32,
            NavigatorConfig::default(),
            Fuzzy::new(&PAPER_F32),
        ),
    ) else {
        halt()
    };
    let mut robot = ControlLoop::new(navigator, drive);
    let mut counters = Counters {
        left_total: 0,
        left_raw: left_encoder.count(),
    };
    let start = counters.ticks(&right_encoder, &left_encoder);
    let Ok(mut odometry) =
        Odometry::try_new(ROBOT_F32.geometry, TICKS_PER_REV, start, Pose::default())
    else {
        halt()
    };

    // The control period from TIM5; each period measured with the cycle counter, so that an
    // overrun reaches the navigator as it happened.
    cp.DCB.enable_trace();
    cp.DWT.enable_cycle_counter();
    let mut timer = dp.TIM5.counter_hz(&mut rcc);
    if timer.start(100.Hz()).is_err() {
        halt()
    }
    // The watchdog: 50 ms (five periods) without a feed resets the board; paused while a
    // debugger halts the core.
    let mut watchdog = IndependentWatchdog::new(dp.IWDG);
    watchdog.stop_on_debug(&dp.DBGMCU, true);
    watchdog.start(50.millis());
    defmt::info!("start: goal ({}, {}) m", GOAL.x_m, GOAL.y_m);
    bridge(true);
    let mut last = DWT::cycle_count();
    loop {
        let _ = nb::block!(timer.wait());
        watchdog.feed();
        let now = DWT::cycle_count();
        let elapsed_s = now.wrapping_sub(last) as f32 / SYSCLK_HZ as f32;
        last = now;
        let ticks = counters.ticks(&right_encoder, &left_encoder);
        match control_step(&mut robot, &mut odometry, ticks, elapsed_s) {
            Ok(d) => {
                defmt::info!("{}", d);
                if let Some(fault) = d.fault {
                    bridge(false);
                    defmt::error!("fault {}: stopped", fault);
                    halt_fed(&mut watchdog)
                }
            }
            Err(_) => {
                bridge(false);
                defmt::error!("the motor driver failed: stopped");
                halt_fed(&mut watchdog)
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

/// Waits for good with the motors stopped, feeding the watchdog so that the stop is not
/// undone by a reset.
fn halt_fed(watchdog: &mut IndependentWatchdog) -> ! {
    loop {
        watchdog.feed();
        cortex_m::asm::nop();
    }
}

/// Pulls STBY low, logs the panic and waits: the watchdog, no longer fed, resets the board
/// within 50 ms (during the reset every pin is an input and STBY's pull-down keeps the
/// TB6612FNG off), and after the reset `main` sees the watchdog reset and stays stopped.
#[panic_handler]
fn panic(info: &PanicInfo<'_>) -> ! {
    bridge(false);
    defmt::error!("panic: {}", defmt::Display2Format(info));
    loop {
        cortex_m::asm::nop();
    }
}
