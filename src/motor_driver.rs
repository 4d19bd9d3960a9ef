//! From commanded wheel speeds, or duty cycles, to motor drivers: PWM duty cycle and
//! direction through the `embedded-hal` 1.0 traits [`SetDutyCycle`] and [`OutputPin`].
//!
//! Each wheel is an H-bridge channel: a PWM input sets the magnitude, the direction comes from
//! one pin (a *phase/enable* driver: DRV8835 in PH/EN mode, DRV8876, DRV8871 with an
//! inverter) or from two (*IN1/IN2*: TB6612FNG, L298N, whose pins [`InputPair`] drives). The
//! adapter is open loop:
//! - **wheel speeds** ([`Drive::apply`], what the navigator commands): duty = |ω| /
//!   `full_scale_radps` × the PWM's maximum duty; pick `full_scale_radps` as the wheel speed
//!   the motor reaches at 100 % duty on your supply (the
//!   [`WheelLimits`](diffdrive::WheelLimits) already keep commands at or below the limit);
//! - **duty fractions** ([`Drive::apply_duty`], for a controller whose outputs are duty in
//!   [−1, 1], such as a line follower's): duty = |d| × the maximum, capped at 100 %.
//!
//! Both round to nearest; a negative value drives backwards; NaN stops the motor.
//!
//! ```
//! use core::convert::Infallible;
//! use embedded_hal::digital::{ErrorType as PinErrorType, OutputPin};
//! use embedded_hal::pwm::{ErrorType, SetDutyCycle};
//! use fuzzydrive::diffdrive::WheelSpeeds;
//! use fuzzydrive::motor_driver::{Drive, Duty, Forward, InputPair, Motor};
//!
//! // Stand-ins for a HAL's PWM channel and GPIO pin.
//! struct Pwm(u16);
//! impl ErrorType for Pwm { type Error = Infallible; }
//! impl SetDutyCycle for Pwm {
//!     fn max_duty_cycle(&self) -> u16 { 1000 }
//!     fn set_duty_cycle(&mut self, duty: u16) -> Result<(), Infallible> { self.0 = duty; Ok(()) }
//! }
//! struct Pin(bool);
//! impl PinErrorType for Pin { type Error = Infallible; }
//! impl OutputPin for Pin {
//!     fn set_low(&mut self) -> Result<(), Infallible> { self.0 = false; Ok(()) }
//!     fn set_high(&mut self) -> Result<(), Infallible> { self.0 = true; Ok(()) }
//! }
//!
//! // Phase/enable: one direction pin per wheel. The left motor is mounted mirrored: its
//! // "forward" is the low level.
//! let right = Motor::new(Pwm(0), Pin(false), Forward::High);
//! let left = Motor::new(Pwm(0), Pin(false), Forward::Low);
//! let mut drive = Drive::new(right, left, 10.0_f32).unwrap();
//! let [r, l] = drive.apply(WheelSpeeds::new(5.0, -2.5)).unwrap();
//! assert_eq!((r.duty, r.forward), (500, true));
//! assert_eq!((l.duty, l.forward), (250, false));
//! // The same drive commanded in duty: left and right by name.
//! let [r, l] = drive.apply_duty(Duty { left: 0.75, right: -0.2 }).unwrap();
//! assert_eq!((r.duty, r.forward, l.duty, l.forward), (200, false, 750, true));
//! let (right, left) = drive.release();
//! assert_eq!((right.release().1 .0, left.release().1 .0), (false, false));
//!
//! // IN1/IN2 (a TB6612FNG or L298N channel): forward is IN1 high, IN2 low.
//! let mut motor = Motor::new(Pwm(0), InputPair::new(Pin(false), Pin(false)), Forward::High);
//! let _ = motor.set_duty(-0.5_f32);
//! let (pwm, pins) = motor.release();
//! let (in1, in2) = pins.release();
//! assert_eq!((pwm.0, in1.0, in2.0), (500, false, true));
//! ```
//!
//! # Wiring a TB6612FNG
//!
//! A common dual H-bridge for small robots (2.5–13.5 V motor supply, 1.2 A per channel). The
//! L298N takes the same connections (ENA/ENB for PWMA/PWMB, no STBY; 5 V logic, a 2 V drop),
//! but with its enable input low a channel coasts where the TB6612FNG brakes.
//!
//! | TB6612FNG | connect to | |
//! |-----------|------------|-|
//! | PWMA, PWMB | a PWM channel each (right, left) | 1–20 kHz; above 20 kHz the driver's switching losses grow |
//! | AIN1, AIN2 | two GPIO outputs: `InputPair::new(ain1, ain2)` | right wheel's direction |
//! | BIN1, BIN2 | two GPIO outputs: `InputPair::new(bin1, bin2)` | left wheel's direction |
//! | STBY | a GPIO output held high (or VCC) | low puts both channels to sleep: a hardware stop |
//! | VCC | the MCU's 3.3 V | logic supply |
//! | VM | the motor battery | with a 10 µF+ capacitor close to the pin |
//! | GND | battery and MCU ground together | |
//! | AO1/AO2, BO1/BO2 | the right and left motors | swap a motor's wires, or use `Forward::Low`, if it turns backwards |
//!
//! With `Forward::High` a positive command drives IN1 high and IN2 low; with a duty of 0 the
//! channel brakes (PWM low, as the driver's truth table has it).
//!
//! # Wiring it to a real HAL
//!
//! Any HAL that implements `embedded-hal` 1.0 fits; for example with `rp2040-hal` (PWM slice 0
//! for both wheels, GPIO 2–5 for the TB6612FNG's direction inputs):
//!
//! ```ignore
//! let mut pwm = pwm_slices.pwm0;
//! pwm.set_top(6249); // 125 MHz / 6250 = 20 kHz
//! pwm.enable();
//! let (a, b) = (&mut pwm.channel_a, &mut pwm.channel_b);
//! a.output_to(pins.gpio0);
//! b.output_to(pins.gpio1);
//! let (ain1, ain2) = (pins.gpio2.into_push_pull_output(), pins.gpio3.into_push_pull_output());
//! let (bin1, bin2) = (pins.gpio4.into_push_pull_output(), pins.gpio5.into_push_pull_output());
//! let right = Motor::new(a, InputPair::new(ain1, ain2), Forward::High);
//! let left = Motor::new(b, InputPair::new(bin1, bin2), Forward::Low);
//! let mut drive = Drive::new(right, left, 10.0_f32)?;
//! loop {
//!     let decision = navigator.update(measured_pose(), &goal);
//!     drive.apply(decision.command)?;
//!     wait_for_next_period();
//! }
//! ```
//!
//! With `embassy-stm32`, a `SimplePwm`'s channels (`pwm.ch1()`, `pwm.ch2()`) implement
//! `SetDutyCycle` and an `Output` implements `OutputPin` in the same way. The firmware in
//! `examples/firmware` runs the adapter under QEMU with recording stand-ins.

use core::fmt;

use diffdrive::{Float, WheelSpeeds};
use embedded_hal::digital::{OutputPin, PinState};
use embedded_hal::pwm::SetDutyCycle;

use crate::error::{ConfigError, check, positive};

/// Which level of the direction input turns the wheel forward (robot moving ahead).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Forward {
    /// A high level drives forward.
    High,
    /// A low level drives forward (typically the mirrored motor).
    Low,
}

/// What a motor was last set to.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MotorCommand {
    /// PWM duty cycle, 0 ..= the PWM's maximum.
    pub duty: u16,
    /// Direction: forward (ω ≥ 0) or backward.
    pub forward: bool,
}

impl MotorCommand {
    /// The command for wheel speed `speed_radps` when `full_scale_radps` (> 0) gives duty
    /// `max_duty`: duty rounded to nearest, capped at `max_duty`; NaN gives 0 (forward).
    pub fn for_speed<T: Float>(speed_radps: T, full_scale_radps: T, max_duty: u16) -> Self {
        Self::for_duty(speed_radps / full_scale_radps, max_duty)
    }

    /// The command for duty fraction `duty` (1: full forward, −1: full backward): duty
    /// `|duty| × max_duty` rounded to nearest, capped at `max_duty`; NaN gives 0 (forward).
    pub fn for_duty<T: Float>(duty: T, max_duty: u16) -> Self {
        // NaN is not less than 0: forward (and duty 0 below).
        let forward = duty.partial_cmp(&T::ZERO) != Some(core::cmp::Ordering::Less);
        let magnitude = duty.abs();
        // NaN fails the comparison: stop.
        let fraction = if magnitude >= T::ZERO {
            magnitude.min_of(T::ONE)
        } else {
            T::ZERO
        };
        let m = i32::from(max_duty);
        let scale = T::from_i32(m);
        let duty = if scale.to_i32() == m {
            (fraction * scale + T::HALF).to_i32()
        } else {
            // A type that cannot hold `max_duty` (Q16 above 32767): |duty|·m = 2a + |duty|·(m
            // mod 2) with a = |duty|·⌊m/2⌋ (which it holds), a's whole part counted apart.
            let a = fraction * T::from_i32(m >> 1);
            // a ≥ 0: its whole part by truncation.
            let whole = a.to_i32();
            let rest = (a - T::from_i32(whole)) * T::TWO + fraction * T::from_i32(m & 1) + T::HALF;
            whole.saturating_mul(2).saturating_add(rest.to_i32())
        };
        let duty = u16::try_from(duty).unwrap_or(0).min(max_duty);
        Self { duty, forward }
    }
}

/// A failure of one motor's PWM (`P`) or direction pin (`D`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MotorError<P, D> {
    /// Setting the duty cycle failed.
    Pwm(P),
    /// Setting the direction pin failed.
    Direction(D),
}

impl<P: fmt::Debug, D: fmt::Debug> fmt::Display for MotorError<P, D> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Pwm(e) => write!(f, "PWM: {e:?}"),
            Self::Direction(e) => write!(f, "direction pin: {e:?}"),
        }
    }
}

impl<P: fmt::Debug, D: fmt::Debug> core::error::Error for MotorError<P, D> {}

/// One wheel's H-bridge: a PWM output for the magnitude, a pin for the direction.
#[derive(Debug)]
pub struct Motor<P, D> {
    pwm: P,
    direction: D,
    forward: Forward,
    last: MotorCommand,
}

impl<P: SetDutyCycle, D: OutputPin> Motor<P, D> {
    /// A motor driven by `pwm` and `direction`; `forward` is the level that drives ahead.
    pub fn new(pwm: P, direction: D, forward: Forward) -> Self {
        Self {
            pwm,
            direction,
            forward,
            last: MotorCommand::default(),
        }
    }

    /// The PWM's maximum duty cycle.
    pub fn max_duty(&self) -> u16 {
        self.pwm.max_duty_cycle()
    }

    /// What the motor was last set to.
    pub fn last(&self) -> MotorCommand {
        self.last
    }

    /// Sets the direction, then the duty cycle (capped at the maximum).
    ///
    /// # Errors
    /// The first failure of the pin or the PWM. If the direction pin fails, the duty is set
    /// to 0 (a motor whose direction is unknown is stopped, as far as the PWM takes it).
    pub fn set(&mut self, command: MotorCommand) -> Result<(), MotorError<P::Error, D::Error>> {
        let high = command.forward == (self.forward == Forward::High);
        if let Err(e) = self.direction.set_state(PinState::from(high)) {
            if self.pwm.set_duty_cycle(0).is_ok() {
                self.last.duty = 0;
            }
            return Err(MotorError::Direction(e));
        }
        let duty = command.duty.min(self.pwm.max_duty_cycle());
        self.pwm.set_duty_cycle(duty).map_err(MotorError::Pwm)?;
        self.last = MotorCommand { duty, ..command };
        Ok(())
    }

    /// Sets the motor for duty fraction `duty` in [−1, 1] ([`MotorCommand::for_duty`]).
    ///
    /// # Errors
    /// As [`Motor::set`].
    pub fn set_duty<T: Float>(&mut self, duty: T) -> Result<(), MotorError<P::Error, D::Error>> {
        self.set(MotorCommand::for_duty(duty, self.max_duty()))
    }

    /// The PWM and the direction pin(s) back.
    pub fn release(self) -> (P, D) {
        (self.pwm, self.direction)
    }
}

/// What [`Drive`] needs of each wheel's motor: implemented by [`Motor`], and by your own type
/// for a driver that is not a PWM and pins (a smart motor controller on a bus, a simulator).
pub trait WheelMotor {
    /// A failure to set the motor.
    type Error;
    /// The largest duty cycle (100 %).
    fn max_duty(&self) -> u16;
    /// Sets direction and duty cycle.
    ///
    /// # Errors
    /// The driver's failure.
    fn set(&mut self, command: MotorCommand) -> Result<(), Self::Error>;
    /// What the motor was last set to.
    fn last(&self) -> MotorCommand;
}

impl<P: SetDutyCycle, D: OutputPin> WheelMotor for Motor<P, D> {
    type Error = MotorError<P::Error, D::Error>;
    fn max_duty(&self) -> u16 {
        Motor::max_duty(self)
    }
    fn set(&mut self, command: MotorCommand) -> Result<(), Self::Error> {
        Motor::set(self, command)
    }
    fn last(&self) -> MotorCommand {
        Motor::last(self)
    }
}

/// The two direction inputs of an IN1/IN2 H-bridge channel (TB6612FNG, L298N) as one
/// direction pin: high is IN1 high and IN2 low, low the reverse. The pin going low is set
/// first, so both are never high together on a change of direction.
#[derive(Debug)]
pub struct InputPair<A, B> {
    in1: A,
    in2: B,
}

impl<A: OutputPin, B: OutputPin> InputPair<A, B> {
    /// The channel's IN1 and IN2 pins.
    pub fn new(in1: A, in2: B) -> Self {
        Self { in1, in2 }
    }

    /// The pins back (IN1, IN2).
    pub fn release(self) -> (A, B) {
        (self.in1, self.in2)
    }
}

/// A failure of one pin of an [`InputPair`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputPairError<A, B> {
    /// Setting IN1 failed.
    In1(A),
    /// Setting IN2 failed.
    In2(B),
}

impl<A: fmt::Debug, B: fmt::Debug> embedded_hal::digital::Error for InputPairError<A, B> {
    fn kind(&self) -> embedded_hal::digital::ErrorKind {
        embedded_hal::digital::ErrorKind::Other
    }
}

impl<A: OutputPin, B: OutputPin> embedded_hal::digital::ErrorType for InputPair<A, B> {
    type Error = InputPairError<A::Error, B::Error>;
}

impl<A: OutputPin, B: OutputPin> OutputPin for InputPair<A, B> {
    fn set_low(&mut self) -> Result<(), Self::Error> {
        self.in1.set_low().map_err(InputPairError::In1)?;
        self.in2.set_high().map_err(InputPairError::In2)
    }
    fn set_high(&mut self) -> Result<(), Self::Error> {
        self.in2.set_low().map_err(InputPairError::In2)?;
        self.in1.set_high().map_err(InputPairError::In1)
    }
}

/// Duty fractions of both wheels in [−1, 1] (named, so that the order cannot be mixed up).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Duty<T> {
    /// The left wheel's duty (positive: forward).
    pub left: T,
    /// The right wheel's duty.
    pub right: T,
}

/// A failure of the right or the left motor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DriveError<R, L> {
    /// The right motor failed.
    Right(R),
    /// The left motor failed.
    Left(L),
}

impl<R: fmt::Display, L: fmt::Display> fmt::Display for DriveError<R, L> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Right(e) => write!(f, "right motor: {e}"),
            Self::Left(e) => write!(f, "left motor: {e}"),
        }
    }
}

impl<R: fmt::Display + fmt::Debug, L: fmt::Display + fmt::Debug> core::error::Error
    for DriveError<R, L>
{
}

/// Both wheels of a differential drive: two [`WheelMotor`]s, usually [`Motor`]s.
#[derive(Debug)]
pub struct Drive<T, R, L> {
    right: R,
    left: L,
    /// Duty fraction per rad/s, 1 / the full-scale speed: a product per wheel, not a quotient
    /// (a division is dear on a core without an FPU: 457 of the M0's 11,593 instructions of
    /// the all-`Q16` control step).
    duty_per_radps: T,
}

/// The error of [`Drive::apply`] for motors `R` (right) and `L` (left).
pub type ApplyError<R, L> = DriveError<<R as WheelMotor>::Error, <L as WheelMotor>::Error>;

impl<T: Float, R: WheelMotor, L: WheelMotor> Drive<T, R, L> {
    /// Both motors; a wheel speed of `full_scale_radps` gives 100 % duty.
    ///
    /// # Errors
    /// [`ConfigError::Invalid`] naming `full_scale_radps` unless it is finite and > 0.
    pub fn new(right: R, left: L, full_scale_radps: T) -> Result<Self, ConfigError> {
        check(
            positive(full_scale_radps),
            "full_scale_radps",
            "finite and > 0",
        )?;
        // Never 0 for a finite positive value, in any of the number types (the smallest
        // inverses: 2.9e-39 in `f32`, 2⁻¹⁵ in `Q16`).
        let duty_per_radps = T::ONE / full_scale_radps;
        Ok(Self {
            right,
            left,
            duty_per_radps,
        })
    }

    /// Both motors commanded in duty fractions only ([`Drive::apply_duty`]; a wheel speed of
    /// 1 is 100 % duty for [`Drive::apply`]).
    pub fn for_duty(right: R, left: L) -> Self {
        Self {
            right,
            left,
            duty_per_radps: T::ONE,
        }
    }

    /// Sets both motors for `speeds` (right first); returns what each was set to (right,
    /// left).
    ///
    /// # Errors
    /// The first motor that failed (the other may not have been updated).
    pub fn apply(&mut self, speeds: WheelSpeeds<T>) -> Result<[MotorCommand; 2], ApplyError<R, L>> {
        // In floating point the duty is that of `MotorCommand::for_speed` or a count apart (at
        // a rounding boundary); in `Q16` the inverse is rounded to 2⁻¹⁶, so a duty is off by
        // up to 2⁻¹⁷ × full scale (in rad/s) of the full duty: 3 counts of 65535 at 10 rad/s.
        let k = self.duty_per_radps;
        let r = MotorCommand::for_duty(speeds.right_radps * k, self.right.max_duty());
        let l = MotorCommand::for_duty(speeds.left_radps * k, self.left.max_duty());
        self.set(r, l)
    }

    /// Sets both motors for duty fractions `duty`; returns what each was set to (right,
    /// left, as [`Drive::apply`]).
    ///
    /// # Errors
    /// As [`Drive::apply`].
    pub fn apply_duty(&mut self, duty: Duty<T>) -> Result<[MotorCommand; 2], ApplyError<R, L>> {
        let r = MotorCommand::for_duty(duty.right, self.right.max_duty());
        let l = MotorCommand::for_duty(duty.left, self.left.max_duty());
        self.set(r, l)
    }

    fn set(
        &mut self,
        r: MotorCommand,
        l: MotorCommand,
    ) -> Result<[MotorCommand; 2], ApplyError<R, L>> {
        self.right.set(r).map_err(DriveError::Right)?;
        self.left.set(l).map_err(DriveError::Left)?;
        Ok([self.right.last(), self.left.last()])
    }

    /// Both motors to 0 % duty (directions unchanged): both are tried, also when the right
    /// one fails.
    ///
    /// # Errors
    /// The first motor that failed.
    pub fn stop(&mut self) -> Result<(), ApplyError<R, L>> {
        let (r, l) = (self.right.last(), self.left.last());
        let right = self.right.set(MotorCommand { duty: 0, ..r });
        let left = self.left.set(MotorCommand { duty: 0, ..l });
        right.map_err(DriveError::Right)?;
        left.map_err(DriveError::Left)
    }

    /// The motors back (right, left).
    pub fn release(self) -> (R, L) {
        (self.right, self.left)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn duty_rounds_caps_and_stops_on_nan() {
        let c = |w: f32| MotorCommand::for_speed(w, 10.0, 1000);
        assert_eq!(
            c(5.0),
            MotorCommand {
                duty: 500,
                forward: true
            }
        );
        assert_eq!(
            c(-5.0),
            MotorCommand {
                duty: 500,
                forward: false
            }
        );
        assert_eq!(c(0.00049).duty, 0);
        assert_eq!(c(0.0051).duty, 1);
        assert_eq!(c(25.0).duty, 1000);
        assert_eq!(
            c(f32::NEG_INFINITY),
            MotorCommand {
                duty: 1000,
                forward: false
            }
        );
        assert_eq!(
            c(f32::NAN),
            MotorCommand {
                duty: 0,
                forward: true
            }
        );
        assert_eq!(MotorCommand::for_speed(9.99, 10.0, u16::MAX).duty, 65469);
        assert_eq!(
            MotorCommand::for_speed(1e9_f64, 10.0, u16::MAX).duty,
            u16::MAX
        );
    }

    /// In Q16, whose largest value is below a 16-bit timer's 65535: the same duties as `f64`.
    #[cfg(feature = "fixed")]
    #[test]
    fn q16_duty_for_any_pwm_resolution() {
        use fuzzy_core::Q16;
        /// A PWM of any resolution.
        struct Wide(u16);
        impl embedded_hal::pwm::ErrorType for Wide {
            type Error = core::convert::Infallible;
        }
        impl SetDutyCycle for Wide {
            fn max_duty_cycle(&self) -> u16 {
                self.0
            }
            fn set_duty_cycle(&mut self, _: u16) -> Result<(), Self::Error> {
                Ok(())
            }
        }
        for max_duty in [1000, 32767, 32768, 40000, u16::MAX] {
            for k in -40..=40 {
                let f = f64::from(k) / 32.0;
                let want = MotorCommand::for_duty(Q16::from_f64(f).to_f64(), max_duty);
                assert_eq!(
                    MotorCommand::for_duty(Q16::from_f64(f), max_duty),
                    want,
                    "fraction {f}, max {max_duty}"
                );
            }
            // Through `Drive`, which multiplies by the inverse of the full scale (rounded to
            // 2⁻¹⁶): within 2⁻¹⁷ × full scale of the full duty, plus the count of rounding.
            for fs in [1, 10, 50] {
                let mut drive = Drive::new(
                    Motor::new(Wide(max_duty), Pin(false), Forward::High),
                    Motor::new(Wide(max_duty), Pin(false), Forward::High),
                    Q16::from_int(fs),
                )
                .unwrap();
                for k in 0..=100 {
                    let w = Q16::from_f64(f64::from(k) * f64::from(fs) / 97.0);
                    let Ok([got, _]) = drive.apply(WheelSpeeds::new(w, w)) else {
                        panic!("stand-ins do not fail")
                    };
                    let fraction = (w.to_f64() / f64::from(fs)).min(1.0);
                    let exact = fraction * f64::from(max_duty);
                    let bound = 1.0 + f64::from(fs) / 131_072.0 * f64::from(max_duty) * fraction;
                    let err = (f64::from(got.duty) - exact).abs();
                    assert!(err <= bound, "{w} of {fs} rad/s, max {max_duty}: {got:?}");
                }
            }
            // A speed over the full scale: the quotient rounded to 2⁻¹⁶ once, so at most a
            // count apart from the exact duty.
            for fs in [1, 10, 50, 300] {
                for k in 0..=100 {
                    let w = Q16::from_f64(f64::from(k) * f64::from(fs) / 97.0);
                    let got = MotorCommand::for_speed(w, Q16::from_int(fs), max_duty);
                    let exact = (w.to_f64() / f64::from(fs)).min(1.0) * f64::from(max_duty);
                    let err = (f64::from(got.duty) - exact.round()).abs();
                    assert!(err <= 1.0, "{w} of {fs} rad/s, max {max_duty}: {got:?}");
                }
            }
        }
    }

    #[test]
    fn duty_fractions_are_speeds_over_the_full_scale() {
        for w in [
            -12.0_f32,
            -5.0,
            -0.0049,
            0.0,
            0.33,
            7.77,
            10.0,
            31.0,
            f32::NAN,
        ] {
            assert_eq!(
                MotorCommand::for_duty(w / 10.0, 1000),
                MotorCommand::for_speed(w, 10.0, 1000),
                "{w}"
            );
        }
        assert_eq!(MotorCommand::for_duty(-1.5_f64, 255).duty, 255);
        assert!(!MotorCommand::for_duty(-0.5_f64, 255).forward);
    }

    /// A PWM that records its duty; a pin that fails when told to.
    struct Pwm(u16);
    impl embedded_hal::pwm::ErrorType for Pwm {
        type Error = core::convert::Infallible;
    }
    impl SetDutyCycle for Pwm {
        fn max_duty_cycle(&self) -> u16 {
            1000
        }
        fn set_duty_cycle(&mut self, duty: u16) -> Result<(), Self::Error> {
            self.0 = duty;
            Ok(())
        }
    }
    struct Pin(bool);
    #[derive(Debug)]
    struct PinFailed;
    impl embedded_hal::digital::Error for PinFailed {
        fn kind(&self) -> embedded_hal::digital::ErrorKind {
            embedded_hal::digital::ErrorKind::Other
        }
    }
    impl embedded_hal::digital::ErrorType for Pin {
        type Error = PinFailed;
    }
    impl OutputPin for Pin {
        fn set_low(&mut self) -> Result<(), PinFailed> {
            if self.0 { Err(PinFailed) } else { Ok(()) }
        }
        fn set_high(&mut self) -> Result<(), PinFailed> {
            self.set_low()
        }
    }

    #[test]
    fn a_failing_direction_pin_stops_its_motor_and_stop_tries_both() {
        let mut drive = Drive::new(
            Motor::new(Pwm(0), Pin(false), Forward::High),
            Motor::new(Pwm(0), Pin(false), Forward::Low),
            10.0_f32,
        )
        .unwrap();
        drive.apply(WheelSpeeds::new(5.0, 5.0)).unwrap();
        let (mut right, left) = drive.release();
        right.direction.0 = true;
        let mut drive = Drive::new(right, left, 10.0).unwrap();
        // The right pin fails: its duty goes to 0, and the left motor is still stopped.
        assert!(matches!(
            drive.apply(WheelSpeeds::new(5.0, 5.0)),
            Err(DriveError::Right(MotorError::Direction(_)))
        ));
        assert!(matches!(drive.stop(), Err(DriveError::Right(_))));
        let (right, left) = drive.release();
        assert_eq!((right.pwm.0, left.pwm.0), (0, 0));
        assert_eq!((right.last().duty, left.last().duty), (0, 0));
    }
}
