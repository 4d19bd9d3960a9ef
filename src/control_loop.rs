//! What a robot's firmware runs every control period, in one place: sensing → [`Navigator`] →
//! [`Drive`] (PWM and direction pins). The QEMU firmware and the board firmwares
//! (`examples/firmware`, `examples/board-*`) all call [`ControlLoop::step`].
//!
//! `no_std`, no allocation, never panics. On a robot with wheel encoders the measurement comes
//! from [`Odometry::read`](diffdrive::Odometry::read) ([`ControlLoop::step_encoders`] does
//! both); a robot with another pose sensor passes its [`Measurement`]. A
//! [fault](crate::navigator#faults) stops both motors (0 % duty) and keeps them stopped until
//! [`ControlLoop::clear_fault`]; so does a motor driver that reports an error.
//!
//! ```
//! use core::convert::Infallible;
//! use embedded_hal::digital::{ErrorType as PinErrorType, OutputPin};
//! use embedded_hal::pwm::{ErrorType, SetDutyCycle};
//! use fuzzydrive::control_loop::ControlLoop;
//! use fuzzydrive::controllers::{AGILE, Fuzzy};
//! use fuzzydrive::diffdrive::{Odometry, Pose, Ticks};
//! use fuzzydrive::motor_driver::{Drive, Forward, Motor};
//! use fuzzydrive::navigator::{Fault, Goal, Navigator, NavigatorConfig, Wheel};
//! use fuzzydrive::scenario::ROBOT;
//!
//! // Stand-ins for a HAL's PWM channel and GPIO pin.
//! struct Pwm(u16);
//! impl ErrorType for Pwm { type Error = Infallible; }
//! impl SetDutyCycle for Pwm {
//!     fn max_duty_cycle(&self) -> u16 { 1000 }
//!     fn set_duty_cycle(&mut self, duty: u16) -> Result<(), Infallible> { self.0 = duty; Ok(()) }
//! }
//! struct Pin;
//! impl PinErrorType for Pin { type Error = Infallible; }
//! impl OutputPin for Pin {
//!     fn set_low(&mut self) -> Result<(), Infallible> { Ok(()) }
//!     fn set_high(&mut self) -> Result<(), Infallible> { Ok(()) }
//! }
//!
//! let navigator = Navigator::new(ROBOT, NavigatorConfig::default(), Fuzzy::new(AGILE)).unwrap();
//! let drive = Drive::new(
//!     Motor::new(Pwm(0), Pin, Forward::High),
//!     Motor::new(Pwm(0), Pin, Forward::Low),
//!     10.0,
//! )
//! .unwrap();
//! let mut odometry =
//!     Odometry::try_new(ROBOT.geometry, 2048, Ticks::default(), Pose::default()).unwrap();
//! let mut robot = ControlLoop::new(navigator, drive);
//! let goal = Goal::new(2.0, 1.0);
//! // The encoders never move: after the motors' lag, the wheel check stops the robot.
//! let mut fault = None;
//! for _ in 0..100 {
//!     let ticks = Ticks::default();
//!     let d = robot.step_encoders(&mut odometry, ticks, ROBOT.control_period_s, &goal).unwrap();
//!     fault = fault.or(d.fault);
//! }
//! assert!(matches!(fault, Some(Fault::WheelStalled(Wheel::Right | Wheel::Left))));
//! let (right, left) = robot.release().1.release();
//! assert_eq!((right.release().0 .0, left.release().0 .0), (0, 0), "0 % duty");
//! ```

use diffdrive::{Float, Odometry, Ticks};

use crate::motor_driver::{ApplyError, Drive, WheelMotor};
use crate::navigator::{Controller, Decision, Measurement, Navigator, Target};

/// The robot's side of the loop (state): the [`Navigator`] and the motors' [`Drive`].
#[derive(Debug)]
pub struct ControlLoop<T, C, R, L> {
    navigator: Navigator<T, C>,
    drive: Drive<T, R, L>,
}

impl<T: Float, C, R: WheelMotor, L: WheelMotor> ControlLoop<T, C, R, L> {
    /// The loop of `navigator` and `drive`.
    pub fn new(navigator: Navigator<T, C>, drive: Drive<T, R, L>) -> Self {
        Self { navigator, drive }
    }

    /// One control period on a [`Measurement`]: the navigator decides and the motors are set
    /// to its command; on a fault, to 0 % duty. Never panics.
    ///
    /// # Errors
    /// The motor driver's error; both motors were then told to stop ([`Drive::stop`]: each
    /// tried, a motor whose direction pin failed set to 0 % duty), and the decision is lost for
    /// this period.
    pub fn step<K>(
        &mut self,
        measurement: Measurement<T>,
        target: &K,
    ) -> Result<Decision<T, K::Error>, ApplyError<R, L>>
    where
        K: Target<T>,
        C: Controller<T, K::Error>,
    {
        let decision = self.navigator.update_with(measurement, target);
        let set = if decision.fault.is_some() {
            self.drive.stop()
        } else {
            self.drive.apply(decision.command).map(|_| ())
        };
        match set {
            Ok(()) => Ok(decision),
            Err(e) => {
                let _ = self.drive.stop();
                Err(e)
            }
        }
    }

    /// One control period on the wheel encoders: the counters `ticks` read `elapsed_s` after
    /// the previous step give `odometry`'s pose and the wheel speeds ([`Odometry::read`]),
    /// then as [`step`](Self::step).
    ///
    /// # Errors
    /// As [`step`](Self::step).
    pub fn step_encoders<K>(
        &mut self,
        odometry: &mut Odometry<T>,
        ticks: Ticks,
        elapsed_s: T,
        target: &K,
    ) -> Result<Decision<T, K::Error>, ApplyError<R, L>>
    where
        K: Target<T>,
        C: Controller<T, K::Error>,
    {
        let reading = odometry.read(ticks, elapsed_s);
        self.step(Measurement::odometry(reading, elapsed_s), target)
    }

    /// Clears the navigator's latched fault ([`Navigator::clear_fault`]).
    pub fn clear_fault(&mut self) {
        self.navigator.clear_fault();
    }

    /// The navigator.
    pub fn navigator(&self) -> &Navigator<T, C> {
        &self.navigator
    }

    /// The motors to 0 % duty now (for a stop the firmware decides itself).
    ///
    /// # Errors
    /// The motor driver's error.
    pub fn stop(&mut self) -> Result<(), ApplyError<R, L>> {
        self.drive.stop()
    }

    /// The parts back.
    pub fn release(self) -> (Navigator<T, C>, Drive<T, R, L>) {
        (self.navigator, self.drive)
    }
}
