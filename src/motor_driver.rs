//! From commanded wheel speeds to motor drivers: PWM duty cycle and direction through the
//! `embedded-hal` 1.0 traits [`SetDutyCycle`] and [`OutputPin`].
//!
//! Each wheel is an H-bridge in *phase/enable* mode (DRV8833, DRV8871, TB6612FNG with one input
//! tied, L298N with an inverter, ...): a PWM input sets the magnitude, a digital input the
//! direction. The adapter is open loop: duty = |ω| / `full_scale_radps` × the PWM's maximum
//! duty, rounded to nearest and capped at 100 %; a NaN command stops the motor. Pick
//! `full_scale_radps` as the wheel speed the motor reaches at 100 % duty on your supply (the
//! [`WheelLimits`](diffdrive::WheelLimits) already keep commands at or below the limit).
//!
//! ```
//! use core::convert::Infallible;
//! use embedded_hal::digital::{ErrorType as PinErrorType, OutputPin};
//! use embedded_hal::pwm::{ErrorType, SetDutyCycle};
//! use fuzzydrive::diffdrive::WheelSpeeds;
//! use fuzzydrive::motor_driver::{Drive, Forward, Motor};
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
//! // The left motor is mounted mirrored: its "forward" is the low level.
//! let right = Motor::new(Pwm(0), Pin(false), Forward::High);
//! let left = Motor::new(Pwm(0), Pin(false), Forward::Low);
//! let mut drive = Drive::new(right, left, 10.0_f32).unwrap();
//! let [r, l] = drive.apply(WheelSpeeds::new(5.0, -2.5)).unwrap();
//! assert_eq!((r.duty, r.forward), (500, true));
//! assert_eq!((l.duty, l.forward), (250, false));
//! let (right, left) = drive.release();
//! assert_eq!((right.release().1 .0, left.release().1 .0), (true, true));
//! ```
//!
//! # Wiring it to a real HAL
//!
//! Any HAL that implements `embedded-hal` 1.0 fits; for example with `rp2040-hal` (PWM slice 0
//! for both wheels, GPIO 2 and 3 for the directions):
//!
//! ```ignore
//! let mut pwm = pwm_slices.pwm0;
//! pwm.set_top(999); // 125 MHz / 1000 = 125 kHz; use set_div_int to slow it down
//! pwm.enable();
//! let (a, b) = (&mut pwm.channel_a, &mut pwm.channel_b);
//! a.output_to(pins.gpio0);
//! b.output_to(pins.gpio1);
//! let right = Motor::new(a, pins.gpio2.into_push_pull_output(), Forward::High);
//! let left = Motor::new(b, pins.gpio3.into_push_pull_output(), Forward::Low);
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
        // NaN is not less than 0: forward (and duty 0 below).
        let forward = speed_radps.partial_cmp(&T::ZERO) != Some(core::cmp::Ordering::Less);
        let magnitude = speed_radps.abs() / full_scale_radps;
        // NaN fails the comparison: stop.
        let fraction = if magnitude >= T::ZERO {
            magnitude.min_of(T::ONE)
        } else {
            T::ZERO
        };
        let duty = fraction * T::from_i32(i32::from(max_duty)) + T::HALF;
        let duty = u16::try_from(duty.to_i32()).unwrap_or(0).min(max_duty);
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
    /// The first failure of the pin or the PWM.
    pub fn set(&mut self, command: MotorCommand) -> Result<(), MotorError<P::Error, D::Error>> {
        let high = command.forward == (self.forward == Forward::High);
        self.direction
            .set_state(PinState::from(high))
            .map_err(MotorError::Direction)?;
        let duty = command.duty.min(self.pwm.max_duty_cycle());
        self.pwm.set_duty_cycle(duty).map_err(MotorError::Pwm)?;
        self.last = MotorCommand { duty, ..command };
        Ok(())
    }

    /// The PWM and the pin back.
    pub fn release(self) -> (P, D) {
        (self.pwm, self.direction)
    }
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

/// Both wheels of a differential drive.
#[derive(Debug)]
pub struct Drive<T, PR, DR, PL, DL> {
    right: Motor<PR, DR>,
    left: Motor<PL, DL>,
    full_scale_radps: T,
}

/// The error of [`Drive::apply`] for these parts.
pub type ApplyError<PR, DR, PL, DL> = DriveError<
    MotorError<
        <PR as embedded_hal::pwm::ErrorType>::Error,
        <DR as embedded_hal::digital::ErrorType>::Error,
    >,
    MotorError<
        <PL as embedded_hal::pwm::ErrorType>::Error,
        <DL as embedded_hal::digital::ErrorType>::Error,
    >,
>;

impl<T, PR, DR, PL, DL> Drive<T, PR, DR, PL, DL>
where
    T: Float,
    PR: SetDutyCycle,
    DR: OutputPin,
    PL: SetDutyCycle,
    DL: OutputPin,
{
    /// Both motors; a wheel speed of `full_scale_radps` gives 100 % duty.
    ///
    /// # Errors
    /// [`ConfigError::Invalid`] naming `full_scale_radps` unless it is finite and > 0.
    pub fn new(
        right: Motor<PR, DR>,
        left: Motor<PL, DL>,
        full_scale_radps: T,
    ) -> Result<Self, ConfigError> {
        check(
            positive(full_scale_radps),
            "full_scale_radps",
            "finite and > 0",
        )?;
        Ok(Self {
            right,
            left,
            full_scale_radps,
        })
    }

    /// Sets both motors for `speeds` (right first); returns what each was set to.
    ///
    /// # Errors
    /// The first motor that failed (the other may not have been updated).
    pub fn apply(
        &mut self,
        speeds: WheelSpeeds<T>,
    ) -> Result<[MotorCommand; 2], ApplyError<PR, DR, PL, DL>> {
        let fs = self.full_scale_radps;
        let r = MotorCommand::for_speed(speeds.right_radps, fs, self.right.max_duty());
        let l = MotorCommand::for_speed(speeds.left_radps, fs, self.left.max_duty());
        self.right.set(r).map_err(DriveError::Right)?;
        self.left.set(l).map_err(DriveError::Left)?;
        Ok([self.right.last(), self.left.last()])
    }

    /// Both motors to 0 % duty (directions unchanged).
    ///
    /// # Errors
    /// As [`Drive::apply`].
    pub fn stop(&mut self) -> Result<(), ApplyError<PR, DR, PL, DL>> {
        let (r, l) = (self.right.last(), self.left.last());
        self.right
            .set(MotorCommand { duty: 0, ..r })
            .map_err(DriveError::Right)?;
        self.left
            .set(MotorCommand { duty: 0, ..l })
            .map_err(DriveError::Left)
    }

    /// The motors back (right, left).
    pub fn release(self) -> (Motor<PR, DR>, Motor<PL, DL>) {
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
}
