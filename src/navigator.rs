//! The on-robot side: what a robot runs once per control period, in firmware or in the
//! [`Simulation`](crate::sim::Simulation).
//!
//! `no_std`, no allocation, generic over `f32`/`f64`. A [`Navigator`] turns a measured pose into
//! a saturated wheel-speed command for a [`Target`] (a fixed [`Goal`], or a trajectory's
//! [`Reference`] at the time of the step), with a [`Controller`]
//! (the paper's fuzzy one through [`Fuzzy`](crate::controllers::Fuzzy), or a [baseline](crate::baselines)).
//!
//! # One control step
//!
//! [`Navigator::update`], with the pose measured at t_k (or [`Navigator::update_with`], with a
//! [`Measurement`]: a pose or none, the wheel speeds if the robot measures them, the time since
//! the previous step):
//!
//! 1. predicts the pose from the previous estimate and the last command (the robot's motor
//!    model and kinematics over the elapsed time), checks the measurement against the
//!    prediction and the wheels against the motor model ([faults](self#faults)), and updates
//!    the pose estimate ([`Feedback`]);
//! 2. asks the target for the error of the estimate ([`Target::error`]; for a [`Goal`] its
//!    [`GoalErrors`]);
//! 3. applies the [`Arrival`] latch to the distance the target has left
//!    ([`Target::remaining_m`]);
//! 4. unless arrived or faulted, asks the [`Controller`] for wheel speeds and saturates them
//!    ([`Robot::limits`], [`Robot::saturation`]); arrived or faulted, it commands zero and
//!    resets the controller.
//!
//! The [`Decision`] holds the estimate, the error, the command, the latch and the fault.
//!
//! # Arrival
//!
//! The paper's rule tables make the robot turn hard near the goal whenever the angle error is
//! large (row P, column Z of Table II gives the right wheel F), and at the goal the angle
//! error of a noisy measurement is meaningless: a robot that keeps obeying it near the goal
//! jitters or circles. The [`Navigator`] therefore latches **arrived** once the *estimated*
//! distance falls to [`Arrival::stop_radius_m`] and then commands zero on both wheels; it
//! resumes only if the estimate later leaves [`Arrival::resume_radius_m`] (hysteresis: a push
//! moves the robot away, it comes back). Together with the output set S being symmetric about
//! 0 (the fuzzy speeds already fall towards 0 as the distance does), this brings the robot to
//! rest at the goal as in the paper's Fig. 17. A target without a distance left (`None` from
//! [`Target::remaining_m`]) never latches.
//!
//! # Feedback
//!
//! The paper feeds the measured pose straight to the controller ([`Feedback::Raw`]). With the
//! default measurement noise (σ 5 cm) the measured distance near the goal is off by about
//! that much, so a latch on it stops the robot anywhere up to ~10 cm early. [`Feedback::Smoothed`]
//! (the default) is a fixed-gain complementary filter: predict with the robot's own model
//! (commanded wheel speeds through a copy of the motor model, then the kinematics), correct
//! by `gain` × (measurement − prediction). It needs no extra sensor; with gain 0.05 at 100 Hz
//! its steady-state noise is √(g/(2−g)) ≈ 0.16 of the measurement's (σ ≈ 8 mm for 5 cm) and
//! its time constant T_c/g = 0.2 s.
//!
//! # Faults
//!
//! What a robot meets, what the navigator does about it ([`Supervision`] holds the limits), and
//! the closed-loop test that shows it (`tests/faults.rs`). Each fault **latches**: from that
//! step on the command is zero on both wheels (duty 0 through
//! [`motor_driver`](crate::motor_driver)), the controller is reset, and the [`Decision`] names
//! the [`Fault`] until [`Navigator::clear_fault`]; the estimate is then taken afresh from the
//! next measurement.
//!
//! | fault | how it shows | what the navigator does |
//! |---|---|---|
//! | lost measurement (no pose, or a non-finite one, for k steps) | [`Measurement::pose`] is `None` | steers on its prediction (dead reckoning) for up to [`Supervision::max_coast_s`]; beyond, [`Fault::MeasurementLost`]. Before the first pose it commands zero and waits, without a fault |
//! | measurement jump (a pose that teleports) | the pose is more than [`Supervision::max_jump_m`] from the prediction | rejects it and coasts as for a lost one; if the jump persists beyond `max_coast_s`, [`Fault::MeasurementJump`] |
//! | control period overrun | [`Measurement::elapsed_s`] over [`Supervision::max_elapsed_periods`] periods (or not a positive number) | predicts over the true elapsed time below the limit; beyond, [`Fault::Overrun`] |
//! | stalled encoder, stuck wheel | a wheel measured turning less than a quarter as far as the motor model predicts, over [`Supervision::wheel_window_s`] | [`Fault::WheelStalled`] |
//! | reversed encoder (or motor wiring) | as for a stall, with the wheel measured turning the other way at the last step | [`Fault::WheelReversed`] |
//!
//! The wheel checks need measured wheel speeds ([`Measurement::wheels`], from encoders:
//! [`Odometry::read`](diffdrive::Odometry::read)); they look only at a wheel the model predicts
//! turning at [`Supervision::wheel_min_radps`] or faster, so a robot at rest never trips them.
//! Without wheel sensing a stuck wheel goes unseen by the navigator. The defaults latched no
//! fault in 6,000 closed-loop runs of the paper's case B at 0×, 1× and 3× noise
//! (`tests/faults.rs`); the pose gate is 15σ of case B's measurement noise, so at 1× it never
//! rejects a reading, and at 3× (5σ) rarely (a rejected reading is skipped, as a lost one).
//! Until a first pose arrives (at the start, after [`Navigator::clear_fault`]) the navigator
//! commands zero and checks neither the coast time nor the elapsed time.

use core::fmt;

use diffdrive::{
    Float, GoalErrors, Motors, OdometryReading, Pose, Reference, TrackingErrors, WheelSpeeds,
    goal_errors, tracking_errors, wrap_angle,
};

use crate::error::{ConfigError, check, non_negative};
use crate::scenario::Robot;

/// What the navigator steers towards in one control step: turns the pose estimate into the
/// error its controller sees.
pub trait Target<T> {
    /// The error a controller of this target sees (for a [`Goal`], [`GoalErrors`]).
    type Error: Copy;

    /// The error of the pose `estimate`.
    fn error(&self, estimate: &Pose<T>) -> Self::Error;

    /// The distance left for the [`Arrival`] latch, m; `None`: the task never arrives.
    fn remaining_m(&self, error: &Self::Error) -> Option<T>;
}

/// A fixed goal position.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Goal<T> {
    /// x, m.
    pub x_m: T,
    /// y, m.
    pub y_m: T,
}

impl<T> Goal<T> {
    /// The goal (`x_m`, `y_m`).
    pub const fn new(x_m: T, y_m: T) -> Self {
        Self { x_m, y_m }
    }
}

/// The [`GoalErrors`] of the estimate ([`goal_errors`]); the distance left is their distance.
impl<T: Float> Target<T> for Goal<T> {
    type Error = GoalErrors<T>;

    fn error(&self, estimate: &Pose<T>) -> GoalErrors<T> {
        goal_errors(*estimate, self.x_m, self.y_m)
    }

    fn remaining_m(&self, error: &GoalErrors<T>) -> Option<T> {
        Some(error.distance_m)
    }
}

/// A reference of a trajectory at the time of the control step (`trajectory.at(t)`): the
/// [`TrackingErrors`] of the estimate ([`tracking_errors`]); tracking never arrives.
impl<T: Float> Target<T> for Reference<T> {
    type Error = TrackingErrors<T>;

    fn error(&self, estimate: &Pose<T>) -> TrackingErrors<T> {
        tracking_errors(*estimate, self)
    }

    fn remaining_m(&self, _: &TrackingErrors<T>) -> Option<T> {
        None
    }
}

/// A controller: a task error `E` in (by default the [`GoalErrors`] of a [`Goal`]), wheel speeds
/// out.
///
/// Called once per control step with the error of the navigator's pose estimate and the
/// estimate itself; the result is saturated by the navigator. Implemented by [`Fuzzy`](crate::controllers::Fuzzy) and by
/// the classical [`baselines`](crate::baselines). Implementations must not panic and should
/// return finite values (a non-finite command is stopped by the saturation).
pub trait Controller<T, E = GoalErrors<T>> {
    /// Wheel speeds for the error `error` of the pose estimate `estimate`.
    fn command(&mut self, error: &E, estimate: &Pose<T>) -> WheelSpeeds<T>;

    /// Forgets any internal state (called while the navigator's arrival latch is on).
    /// Default: nothing.
    fn reset(&mut self) {}
}

impl<T, E, C: Controller<T, E> + ?Sized> Controller<T, E> for &mut C {
    fn command(&mut self, error: &E, estimate: &Pose<T>) -> WheelSpeeds<T> {
        (**self).command(error, estimate)
    }
    fn reset(&mut self) {
        (**self).reset();
    }
}

/// How the navigator turns measurements into the pose it controls on.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Feedback<T> {
    /// The measured pose as it is (the paper's loop).
    Raw,
    /// Complementary filter: predict with the commanded wheel speeds through the robot's motor
    /// model and kinematics, then move the prediction `gain` (0 < gain ≤ 1) of the way to the
    /// measurement (θ along the shorter arc).
    Smoothed {
        /// Correction gain per control step, in (0, 1]; 1 is [`Feedback::Raw`].
        gain: T,
    },
}

/// The arrival latch (see the [module docs](self#arrival)).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Arrival<T> {
    /// Latch "arrived" (command zero) once the distance left ([`Target::remaining_m`]) of the
    /// estimate is ≤ this, m.
    pub stop_radius_m: T,
    /// Resume control once the distance left of the estimate is > this, m (≥ `stop_radius_m`).
    pub resume_radius_m: T,
}

/// The limits of the fault checks (see the [module docs](self#faults)).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Supervision<T> {
    /// The longest stretch without an accepted pose that the navigator steers on its
    /// prediction, s (≥ 0); beyond, [`Fault::MeasurementLost`] (or [`Fault::MeasurementJump`]).
    pub max_coast_s: T,
    /// A pose farther than this from the prediction is rejected as a jump, m (> 0; +∞: none
    /// is).
    pub max_jump_m: T,
    /// A step more than this many control periods after the previous one is an overrun
    /// ([`Fault::Overrun`]; ≥ 1, +∞: never).
    pub max_elapsed_periods: T,
    /// The wheel checks look at a wheel the model predicts turning at least this fast, rad/s
    /// (> 0; +∞: never).
    pub wheel_min_radps: T,
    /// ... over windows this long, s (> 0, finite).
    pub wheel_window_s: T,
}

impl<T: Float> Default for Supervision<T> {
    /// Coast for at most 0.2 s (20 steps at 100 Hz, 20 cm at 1 m/s); reject a pose 0.75 m off
    /// the prediction (15σ of case B's measurement noise); an overrun beyond 5 periods; wheels
    /// checked above 3 rad/s (under a third of the paper's wheel limit) over 0.1 s.
    fn default() -> Self {
        Self {
            max_coast_s: T::from_f32(0.2),
            max_jump_m: T::from_f32(0.75),
            max_elapsed_periods: T::from_i32(5),
            wheel_min_radps: T::from_i32(3),
            wheel_window_s: T::from_f32(0.1),
        }
    }
}

impl<T: Float> Supervision<T> {
    /// Checks every value.
    ///
    /// # Errors
    /// [`ConfigError::Invalid`] naming the parameter.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check(
            non_negative(self.max_coast_s),
            "max_coast_s",
            "finite and ≥ 0",
        )?;
        check(self.max_jump_m > T::ZERO, "max_jump_m", "> 0 (+∞: off)")?;
        check(
            self.max_elapsed_periods >= T::ONE,
            "max_elapsed_periods",
            "≥ 1 (+∞: off)",
        )?;
        check(
            self.wheel_min_radps > T::ZERO,
            "wheel_min_radps",
            "> 0 (+∞: off)",
        )?;
        check(
            self.wheel_window_s.is_finite() && self.wheel_window_s > T::ZERO,
            "wheel_window_s",
            "finite and > 0",
        )
    }
}

/// The navigator's configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct NavigatorConfig<T> {
    /// Pose feedback.
    pub feedback: Feedback<T>,
    /// Arrival latch.
    pub arrival: Arrival<T>,
    /// Fault checks.
    pub supervision: Supervision<T>,
}

impl<T: Float> Default for NavigatorConfig<T> {
    /// Smoothed feedback with gain 0.05; stop at 0.05 m (half the 0.1 m tolerance), resume
    /// beyond 0.25 m; the default [`Supervision`].
    fn default() -> Self {
        Self {
            feedback: Feedback::Smoothed {
                gain: T::from_f32(0.05),
            },
            arrival: Arrival {
                stop_radius_m: T::from_f32(0.05),
                resume_radius_m: T::from_f32(0.25),
            },
            supervision: Supervision::default(),
        }
    }
}

impl<T: Float> NavigatorConfig<T> {
    /// The same configuration with [`Feedback::Raw`].
    pub fn raw(self) -> Self {
        Self {
            feedback: Feedback::Raw,
            ..self
        }
    }

    /// Checks every value.
    ///
    /// # Errors
    /// [`ConfigError::Invalid`] naming `gain`, `stop_radius_m`, `resume_radius_m` or a
    /// [`Supervision`] parameter.
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.supervision.validate()?;
        if let Feedback::Smoothed { gain } = self.feedback {
            check(gain > T::ZERO && gain <= T::ONE, "gain", "in (0, 1]")?;
        }
        let a = self.arrival;
        check(
            non_negative(a.stop_radius_m),
            "stop_radius_m",
            "finite and ≥ 0",
        )?;
        check(
            a.resume_radius_m.is_finite() && a.resume_radius_m >= a.stop_radius_m,
            "resume_radius_m",
            "finite and ≥ stop_radius_m",
        )
    }
}

/// What the robot sensed for one control step (see [`Navigator::update_with`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Measurement<T> {
    /// The measured pose; `None` when the sensor gave no reading this period (a non-finite
    /// pose counts as none).
    pub pose: Option<Pose<T>>,
    /// The measured mean wheel speeds since the previous step (from encoders), rad/s; `None`
    /// without wheel sensing (the wheel checks then rest).
    pub wheels: Option<WheelSpeeds<T>>,
    /// Time since the previous step, s: the control period when on time (not checked until a
    /// first pose is accepted: at the start and after [`Navigator::clear_fault`]).
    pub elapsed_s: T,
}

impl<T> Measurement<T> {
    /// A pose measured `elapsed_s` after the previous step, without wheel sensing.
    pub const fn pose(pose: Pose<T>, elapsed_s: T) -> Self {
        Self {
            pose: Some(pose),
            wheels: None,
            elapsed_s,
        }
    }

    /// No reading this period.
    pub const fn missing(elapsed_s: T) -> Self {
        Self {
            pose: None,
            wheels: None,
            elapsed_s,
        }
    }

    /// Encoder odometry read `elapsed_s` after the previous step: its pose and wheel speeds.
    pub fn odometry(reading: OdometryReading<T>, elapsed_s: T) -> Self {
        Self {
            pose: Some(reading.pose),
            wheels: Some(reading.wheels),
            elapsed_s,
        }
    }
}

/// One of the robot's wheels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Wheel {
    /// The right wheel.
    Right,
    /// The left wheel.
    Left,
}

/// A fault the navigator detected (see the [module docs](self#faults)); it latches the
/// command at zero until [`Navigator::clear_fault`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Fault {
    /// No pose for longer than [`Supervision::max_coast_s`].
    MeasurementLost,
    /// Poses rejected as jumps (farther than [`Supervision::max_jump_m`] from the prediction)
    /// for longer than [`Supervision::max_coast_s`].
    MeasurementJump,
    /// A step more than [`Supervision::max_elapsed_periods`] control periods after the
    /// previous one, or an elapsed time that is not a positive number.
    Overrun,
    /// The wheel turned less than a quarter as far as the motor model predicts: a stalled
    /// encoder or a stuck wheel.
    WheelStalled(Wheel),
    /// The wheel turned the other way: a reversed encoder (or motor wiring).
    WheelReversed(Wheel),
}

impl fmt::Display for Fault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let side = |w: &Wheel| match w {
            Wheel::Right => "right",
            Wheel::Left => "left",
        };
        match self {
            Self::MeasurementLost => f.write_str("no pose measurement for too long"),
            Self::MeasurementJump => f.write_str("the pose measurement jumped and stayed off"),
            Self::Overrun => f.write_str("the control period overran"),
            Self::WheelStalled(w) => write!(f, "the {} wheel stalled", side(w)),
            Self::WheelReversed(w) => write!(f, "the {} wheel turned backwards", side(w)),
        }
    }
}

/// What the navigator decided in one control step; `E` is the [`Target::Error`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Decision<T, E = GoalErrors<T>> {
    /// The pose estimate the decision is based on.
    pub estimate: Pose<T>,
    /// The target's error of the estimate.
    pub errors: E,
    /// The saturated wheel-speed command.
    pub command: WheelSpeeds<T>,
    /// Whether the arrival latch is on (the command is then zero).
    pub arrived: bool,
    /// The latched fault, if any (the command is then zero).
    pub fault: Option<Fault>,
}

/// The on-robot side: pose estimate, arrival latch, controller and saturation (state).
///
/// Firmware runs this with real measurements; the [`Simulation`](crate::sim::Simulation) runs
/// it against the plant.
#[derive(Clone, Debug)]
pub struct Navigator<T, C> {
    robot: Robot<T>,
    config: NavigatorConfig<T>,
    controller: C,
    /// The robot's own model of its motors, for the prediction.
    motors: Motors<T>,
    estimate: Option<Pose<T>>,
    last_command: WheelSpeeds<T>,
    arrived: bool,
    fault: Option<Fault>,
    /// Time since the last accepted pose, s, and whether the last reading was a jump.
    coast_s: T,
    jumped: bool,
    /// The wheel checks' windows: right, left.
    wheels: [WheelWindow<T>; 2],
}

/// One wheel's check window (state): its length so far and the predicted and measured wheel
/// angles over it.
#[derive(Clone, Copy, Debug)]
struct WheelWindow<T> {
    length_s: T,
    predicted_rad: T,
    measured_rad: T,
}

impl<T: Float> WheelWindow<T> {
    /// Nothing seen yet.
    const EMPTY: Self = Self {
        length_s: T::ZERO,
        predicted_rad: T::ZERO,
        measured_rad: T::ZERO,
    };

    /// One step of `dt_s` with `wheel` predicted at `predicted` and measured at `measured`,
    /// rad/s: the fault once a full window shows less than a quarter of the predicted angle.
    fn step(
        &mut self,
        wheel: Wheel,
        (predicted, measured): (T, T),
        dt_s: T,
        s: &Supervision<T>,
    ) -> Option<Fault> {
        let turned_back = predicted * self.predicted_rad < T::ZERO;
        // (A NaN prediction is not checked.)
        let checked = predicted.abs() >= s.wheel_min_radps;
        if !checked || turned_back {
            *self = Self::EMPTY;
            if !checked {
                return None;
            }
        }
        let measured = if measured.is_finite() {
            measured
        } else {
            T::ZERO
        };
        self.length_s = self.length_s + dt_s;
        self.predicted_rad = self.predicted_rad + predicted * dt_s;
        self.measured_rad = self.measured_rad + measured * dt_s;
        // Half a step of slack: ten steps of 0.01 s add up to a little less than 0.1.
        if self.length_s < s.wheel_window_s - dt_s.half() {
            return None;
        }
        let along = |x: T| if predicted < T::ZERO { -x } else { x };
        let quarter = |x: T| x.abs().half().half();
        let short = along(self.measured_rad) < quarter(self.predicted_rad);
        *self = Self::EMPTY;
        // Which way the wheel turns now tells a reversed wheel from a stalled one, also when
        // the window began before the fault.
        match (short, along(measured) <= -quarter(predicted)) {
            (false, _) => None,
            (true, true) => Some(Fault::WheelReversed(wheel)),
            (true, false) => Some(Fault::WheelStalled(wheel)),
        }
    }
}

/// Whether a measurement (`dx_m`, `dy_m`) from the prediction (both finite) is a jump:
/// farther than `max_jump_m`, compared squared (no square root; a difference too large to
/// square is +∞, a jump unless the gate is off).
fn is_jump<T: Float>(dx_m: T, dy_m: T, max_jump_m: T) -> bool {
    dx_m * dx_m + dy_m * dy_m > max_jump_m * max_jump_m
}

impl<T: Float, C> Navigator<T, C> {
    /// A navigator for `robot` with `config` around `controller`.
    ///
    /// # Errors
    /// As [`Robot::validate`] and [`NavigatorConfig::validate`].
    pub fn new(
        robot: Robot<T>,
        config: NavigatorConfig<T>,
        controller: C,
    ) -> Result<Self, ConfigError> {
        robot.validate()?;
        config.validate()?;
        Ok(Self {
            robot,
            config,
            controller,
            motors: Motors::new(robot.motor),
            estimate: None,
            last_command: WheelSpeeds::ZERO,
            arrived: false,
            fault: None,
            coast_s: T::ZERO,
            jumped: false,
            wheels: [WheelWindow::EMPTY; 2],
        })
    }

    /// The controller.
    pub fn controller(&self) -> &C {
        &self.controller
    }

    /// Whether the arrival latch is on.
    pub fn arrived(&self) -> bool {
        self.arrived
    }

    /// The latched fault, if any.
    pub fn fault(&self) -> Option<Fault> {
        self.fault
    }

    /// Clears a latched fault (an operator's decision): control resumes at the next step, on
    /// an estimate taken afresh from the next measured pose.
    pub fn clear_fault(&mut self) {
        self.fault = None;
        self.estimate = None;
        self.coast_s = T::ZERO;
        self.jumped = false;
        self.wheels = [WheelWindow::EMPTY; 2];
    }

    /// One control step (see the [module docs](self#one-control-step)): the decision for the
    /// pose `measured` now, one control period after the previous step, and `target`. Call
    /// once per control period. Never panics.
    ///
    /// The same as [`update_with`](Self::update_with) with
    /// [`Measurement::pose`]`(measured, control_period_s)`.
    #[must_use = "the decision's command is what the motors must be set to"]
    pub fn update<K>(&mut self, measured: Pose<T>, target: &K) -> Decision<T, K::Error>
    where
        K: Target<T>,
        C: Controller<T, K::Error>,
    {
        let period_s = self.robot.control_period_s;
        self.update_with(Measurement::pose(measured, period_s), target)
    }

    /// One control step on what the robot sensed: a pose or none, the wheel speeds if it
    /// measures them, the time since the previous step. Checks them for
    /// [faults](self#faults). Never panics.
    ///
    /// ```
    /// use fuzzydrive::controllers::{AGILE, Fuzzy};
    /// use fuzzydrive::navigator::{Fault, Goal, Measurement, Navigator, NavigatorConfig};
    /// use fuzzydrive::scenario::ROBOT;
    /// use fuzzydrive::diffdrive::{Pose, WheelSpeeds};
    ///
    /// let mut nav = Navigator::new(ROBOT, NavigatorConfig::default(), Fuzzy::new(AGILE)).unwrap();
    /// let goal = Goal::new(20.0, 15.0);
    /// let d = nav.update_with(Measurement::pose(Pose::default(), 0.01), &goal);
    /// assert!(d.fault.is_none() && d.command != WheelSpeeds::ZERO);
    /// // The sensor goes quiet: the navigator steers on its prediction for 0.2 s, then stops.
    /// let mut steps = 0;
    /// while nav.update_with(Measurement::missing(0.01), &goal).fault.is_none() {
    ///     steps += 1;
    /// }
    /// assert_eq!((steps, nav.fault()), (20, Some(Fault::MeasurementLost)));
    /// let d = nav.update_with(Measurement::pose(Pose::default(), 0.01), &goal);
    /// assert_eq!(d.command, WheelSpeeds::ZERO, "latched until cleared");
    /// ```
    #[must_use = "the decision's command is what the motors must be set to"]
    pub fn update_with<K>(
        &mut self,
        measurement: Measurement<T>,
        target: &K,
    ) -> Decision<T, K::Error>
    where
        K: Target<T>,
        C: Controller<T, K::Error>,
    {
        let estimate = self.sense(&measurement);
        let errors = target.error(&estimate.unwrap_or_default());
        let a = self.config.arrival;
        self.arrived = match (estimate, target.remaining_m(&errors)) {
            (None, _) | (_, None) => false,
            (_, Some(d)) if self.arrived => d <= a.resume_radius_m,
            (_, Some(d)) => d <= a.stop_radius_m,
        };
        let command = match estimate {
            Some(e) if !self.arrived && self.fault.is_none() => {
                let raw = self.controller.command(&errors, &e);
                self.robot.limits.saturate(raw, self.robot.saturation)
            }
            _ => {
                self.controller.reset();
                WheelSpeeds::ZERO
            }
        };
        self.last_command = command;
        Decision {
            estimate: estimate.unwrap_or_default(),
            errors,
            command,
            arrived: self.arrived,
            fault: self.fault,
        }
    }

    /// Latches `fault` unless one is latched already.
    fn trip(&mut self, fault: Fault) {
        self.fault = self.fault.or(Some(fault));
    }

    /// The new estimate from `m` (and the last command), with the fault checks; `None` until
    /// a first pose is accepted.
    fn sense(&mut self, m: &Measurement<T>) -> Option<Pose<T>> {
        let s = self.config.supervision;
        let period_s = self.robot.control_period_s;
        let dt = m.elapsed_s;
        let usable = dt > T::ZERO && dt.is_finite();
        // Until a first pose is accepted (at the start, after `clear_fault`) the time since
        // the previous step means nothing: it is not checked.
        if self.estimate.is_some() && !(usable && dt <= s.max_elapsed_periods * period_s) {
            self.trip(Fault::Overrun);
        }
        // Predict over the elapsed time, or over one period if it is not a positive number.
        let dt = if usable { dt } else { period_s };
        let before = self.motors.speeds();
        let after = self.motors.step(self.last_command, dt);
        let mean = WheelSpeeds::new(
            (before.right_radps + after.right_radps).half(),
            (before.left_radps + after.left_radps).half(),
        );
        if let Some(w) = m.wheels {
            let [right, left] = &mut self.wheels;
            let found = [
                right.step(Wheel::Right, (mean.right_radps, w.right_radps), dt, &s),
                left.step(Wheel::Left, (mean.left_radps, w.left_radps), dt, &s),
            ];
            for fault in found.into_iter().flatten() {
                self.trip(fault);
            }
        }
        let predicted = self.estimate.map(|prev| {
            let twist = self.robot.geometry.twist(mean);
            prev.step(twist, dt, self.robot.integrator)
        });
        let measured = m.pose.filter(Pose::is_finite);
        let accepted = match (measured, predicted) {
            (Some(p), Some(q)) if is_jump(p.x_m - q.x_m, p.y_m - q.y_m, s.max_jump_m) => {
                self.jumped = true;
                None
            }
            (p, _) => {
                self.jumped = false;
                p
            }
        };
        let est = match (accepted, predicted) {
            (Some(measured), Some(p)) => match self.config.feedback {
                Feedback::Raw => measured,
                Feedback::Smoothed { gain: g } => {
                    let corrected = Pose::new(
                        p.x_m + g * (measured.x_m - p.x_m),
                        p.y_m + g * (measured.y_m - p.y_m),
                        wrap_angle(p.theta_rad + g * wrap_angle(measured.theta_rad - p.theta_rad)),
                    );
                    if corrected.is_finite() {
                        corrected
                    } else {
                        measured
                    }
                }
            },
            (Some(measured), None) => measured,
            // No pose yet: nothing to coast on, and nothing to time (the command is zero).
            (None, None) => return None,
            (None, p) => {
                self.coast_s = self.coast_s + dt;
                if self.coast_s > s.max_coast_s + dt.half() {
                    self.trip(if self.jumped {
                        Fault::MeasurementJump
                    } else {
                        Fault::MeasurementLost
                    });
                }
                self.estimate = p.filter(Pose::is_finite).or(self.estimate);
                return self.estimate;
            }
        };
        self.coast_s = T::ZERO;
        self.estimate = Some(est);
        self.estimate
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use crate::controllers::{Fuzzy, PAPER};
    use crate::scenario::ROBOT;
    use std::vec::Vec;

    /// A target that is never reached: the goal's errors without a distance left.
    struct Endless(Goal<f64>);

    impl Target<f64> for Endless {
        type Error = GoalErrors<f64>;
        fn error(&self, estimate: &Pose<f64>) -> GoalErrors<f64> {
            self.0.error(estimate)
        }
        fn remaining_m(&self, _: &GoalErrors<f64>) -> Option<f64> {
            None
        }
    }

    #[test]
    fn arrival_latches_on_the_distance_left_only() {
        let config = NavigatorConfig::default().raw();
        let mut nav = Navigator::new(ROBOT, config, Fuzzy::new(PAPER)).unwrap();
        let at_goal = Pose::new(1.0, 2.0, 0.0);
        let goal = Goal::new(1.0, 2.0);
        let d = nav.update(at_goal, &goal);
        assert!(d.arrived && d.command == WheelSpeeds::ZERO, "{d:?}");
        let d = nav.update(at_goal, &Endless(goal));
        assert!(!d.arrived && !nav.arrived(), "{d:?}");
        assert_eq!(d.errors, goal.error(&at_goal));
    }

    #[test]
    fn bad_config_names_the_parameter() {
        let config = NavigatorConfig::<f64> {
            feedback: Feedback::Smoothed { gain: 1.5 },
            ..NavigatorConfig::default()
        };
        let e = Navigator::new(ROBOT, config, Fuzzy::new(PAPER)).err();
        assert_eq!(e.map(|e| e.parameter()), Some("gain"));
    }

    /// Each limit at and just past its bound: the value the documentation allows is accepted,
    /// the one it excludes names its parameter.
    #[test]
    fn each_limit_is_checked_at_its_bound() {
        let named = |config: NavigatorConfig<f64>| config.validate().err().map(|e| e.parameter());
        let with = |f: &dyn Fn(&mut NavigatorConfig<f64>)| {
            let mut c = NavigatorConfig::default();
            f(&mut c);
            c
        };
        let inf = f64::INFINITY;
        type Edit<'a> = &'a dyn Fn(&mut NavigatorConfig<f64>);
        let cases: [(Edit<'_>, Option<&str>); 16] = [
            (&|c| c.supervision.max_coast_s = 0.0, None),
            (&|c| c.supervision.max_jump_m = 0.0, Some("max_jump_m")),
            (&|c| c.supervision.max_jump_m = inf, None),
            (&|c| c.supervision.max_elapsed_periods = 1.0, None),
            (
                &|c| c.supervision.wheel_min_radps = 0.0,
                Some("wheel_min_radps"),
            ),
            (&|c| c.supervision.wheel_min_radps = inf, None),
            (
                &|c| c.supervision.wheel_window_s = 0.0,
                Some("wheel_window_s"),
            ),
            (
                &|c| c.supervision.wheel_window_s = inf,
                Some("wheel_window_s"),
            ),
            (
                &|c| c.feedback = Feedback::Smoothed { gain: 0.0 },
                Some("gain"),
            ),
            (
                &|c| c.feedback = Feedback::Smoothed { gain: -0.5 },
                Some("gain"),
            ),
            (&|c| c.feedback = Feedback::Smoothed { gain: 1.0 }, None),
            (&|c| c.arrival.stop_radius_m = 0.0, None),
            (
                &|c| {
                    c.arrival = Arrival {
                        stop_radius_m: 0.125,
                        resume_radius_m: 0.125,
                    }
                },
                None,
            ),
            (
                &|c| {
                    c.arrival = Arrival {
                        stop_radius_m: 0.125,
                        resume_radius_m: 0.1,
                    }
                },
                Some("resume_radius_m"),
            ),
            (
                &|c| c.arrival.resume_radius_m = inf,
                Some("resume_radius_m"),
            ),
            (&|c| c.arrival.stop_radius_m = -0.01, Some("stop_radius_m")),
        ];
        for (i, (f, want)) in cases.into_iter().enumerate() {
            assert_eq!(named(with(f)), want, "case {i}");
        }
        assert_eq!(named(NavigatorConfig::default()), None);
    }

    /// `raw` changes the feedback only.
    #[test]
    fn raw_keeps_the_rest_of_the_configuration() {
        let mut c = NavigatorConfig::<f64>::default();
        c.arrival.stop_radius_m = 0.01;
        c.supervision.max_coast_s = 0.5;
        let raw = c.raw();
        assert_eq!(raw.feedback, Feedback::Raw);
        assert_eq!((raw.arrival, raw.supervision), (c.arrival, c.supervision));
    }

    #[test]
    fn faults_say_what_happened() {
        use std::string::ToString;
        let cases = [
            (Fault::MeasurementLost, "no pose measurement for too long"),
            (
                Fault::MeasurementJump,
                "the pose measurement jumped and stayed off",
            ),
            (Fault::Overrun, "the control period overran"),
            (Fault::WheelStalled(Wheel::Right), "the right wheel stalled"),
            (
                Fault::WheelReversed(Wheel::Left),
                "the left wheel turned backwards",
            ),
        ];
        for (fault, text) in cases {
            assert_eq!(fault.to_string(), text);
        }
    }

    /// A controller that returns a fixed command and counts its resets.
    struct Fixed {
        command: WheelSpeeds<f64>,
        resets: u32,
    }

    impl Controller<f64> for Fixed {
        fn command(&mut self, _: &GoalErrors<f64>, _: &Pose<f64>) -> WheelSpeeds<f64> {
            self.command
        }
        fn reset(&mut self) {
            self.resets += 1;
        }
    }

    /// Through `&mut C`: the command is the controller's (saturated), and the latch resets
    /// it; the accessors show the latch and the fault.
    #[test]
    fn a_borrowed_controller_is_commanded_and_reset() {
        let mut fixed = Fixed {
            command: WheelSpeeds::new(2.0, -1.5),
            resets: 0,
        };
        let config = NavigatorConfig::default().raw();
        let mut nav = Navigator::new(ROBOT, config, &mut fixed).unwrap();
        let goal = Goal::new(0.3, 0.0);
        let d = nav.update(Pose::default(), &goal);
        assert_eq!(d.command, WheelSpeeds::new(2.0, -1.5));
        assert!(!d.arrived && !nav.arrived() && nav.fault().is_none());
        let d = nav.update(Pose::new(0.26, 0.0, 0.0), &goal);
        assert!(d.arrived && nav.arrived(), "{d:?}");
        assert_eq!(d.command, WheelSpeeds::ZERO);
        // Too late by far: an overrun, the command zero, the controller reset again.
        let d = nav.update_with(Measurement::pose(Pose::new(0.26, 0.0, 0.0), 1.0), &goal);
        assert_eq!(
            (d.fault, nav.fault()),
            (Some(Fault::Overrun), Some(Fault::Overrun))
        );
        assert_eq!(fixed.resets, 2);
    }

    /// Arrival hysteresis: latched within the stop radius, held up to the resume radius,
    /// released beyond it, and latched again only within the stop radius.
    #[test]
    fn arrival_has_hysteresis() {
        let config = NavigatorConfig::default().raw();
        let mut nav = Navigator::new(ROBOT, config, Fuzzy::new(PAPER)).unwrap();
        let goal = Goal::new(0.0, 0.0);
        for (x, arrived) in [
            (0.04, true),
            (0.2, true),
            (0.3, false),
            (0.1, false),
            (0.05, true),
        ] {
            let d = nav.update(Pose::new(x, 0.0, 0.0), &goal);
            assert_eq!(d.arrived, arrived, "at {x}: {d:?}");
            assert_eq!(d.command == WheelSpeeds::ZERO, arrived, "at {x}: {d:?}");
        }
    }

    /// The complementary filter moves a prediction `gain` of the way to the measurement, θ
    /// along the shorter arc. At rest (arrived: the command was zero) the prediction is the
    /// previous estimate, so the result is exact.
    #[test]
    fn smoothing_moves_the_prediction_gain_of_the_way() {
        let config = NavigatorConfig {
            feedback: Feedback::Smoothed { gain: 0.25 },
            ..NavigatorConfig::default()
        };
        let mut nav = Navigator::new(ROBOT, config, Fuzzy::new(PAPER)).unwrap();
        let goal = Goal::new(1.0, 2.0);
        let d = nav.update(Pose::new(1.0, 2.0, 0.5), &goal);
        assert!(d.arrived && d.estimate == Pose::new(1.0, 2.0, 0.5), "{d:?}");
        let d = nav.update(Pose::new(1.125, 1.5, 1.0), &goal);
        assert_eq!(d.estimate, Pose::new(1.03125, 1.875, 0.625));
        // Across ±π: from 3 towards −3 is 2π − 6 forwards, not 6 backwards.
        let mut nav = Navigator::new(ROBOT, config, Fuzzy::new(PAPER)).unwrap();
        let _ = nav.update(Pose::new(1.0, 2.0, 3.0), &goal);
        let d = nav.update(Pose::new(1.0, 2.0, -3.0), &goal);
        let want = wrap_angle(3.0 + 0.25 * (core::f64::consts::TAU - 6.0));
        assert!((d.estimate.theta_rad - want).abs() < 1e-12, "{d:?}");
    }

    /// The jump gate compares the distance from the prediction in both axes, and a reading
    /// exactly at the limit is not a jump.
    #[test]
    fn the_jump_gate_is_a_circle() {
        assert!(!is_jump(0.5, 0.0, 0.5));
        assert!(!is_jump(0.0, -0.5, 0.5));
        assert!(is_jump(0.0, 0.75, 0.5));
        assert!(is_jump(-0.75, 0.0, 0.5));
        assert!(is_jump(0.375, 0.375, 0.5));
        assert!(!is_jump(0.25, 0.375, 0.5));
        assert!(!is_jump(0.0, 0.0, 0.5));
        assert!(!is_jump(3.0, 4.0, f64::INFINITY));
        // In the loop: a reading 1 m off sideways is skipped.
        let mut nav =
            Navigator::new(ROBOT, NavigatorConfig::default().raw(), Fuzzy::new(PAPER)).unwrap();
        let goal = Goal::new(0.0, 0.0);
        let _ = nav.update(Pose::new(0.0, 0.0, 0.0), &goal);
        let d = nav.update(Pose::new(0.0, 1.0, 0.0), &goal);
        assert_eq!(d.estimate, Pose::new(0.0, 0.0, 0.0));
    }

    /// The coast limit: 0.2 s of missing readings at 100 Hz are bridged (20 steps), the 21st
    /// trips; a zero, negative or NaN elapsed time is an overrun.
    #[test]
    fn coast_limit_and_bad_elapsed_times() {
        let goal = Goal::new(20.0, 15.0);
        let start = || {
            let mut nav =
                Navigator::new(ROBOT, NavigatorConfig::default(), Fuzzy::new(PAPER)).unwrap();
            let _ = nav.update(Pose::default(), &goal);
            nav
        };
        let mut nav = start();
        for step in 1..=20 {
            let d = nav.update_with(Measurement::missing(0.01), &goal);
            assert!(
                d.fault.is_none() && d.command != WheelSpeeds::ZERO,
                "step {step}"
            );
        }
        let d = nav.update_with(Measurement::missing(0.01), &goal);
        assert_eq!(d.fault, Some(Fault::MeasurementLost));
        for dt in [0.0, -0.01, f64::NAN, f64::INFINITY, 0.051] {
            let mut nav = start();
            let d = nav.update_with(Measurement::pose(Pose::default(), dt), &goal);
            assert_eq!(d.fault, Some(Fault::Overrun), "{dt}");
        }
        let mut nav = start();
        let d = nav.update_with(Measurement::pose(Pose::default(), 0.05), &goal);
        assert_eq!(d.fault, None);
    }

    /// One wheel's window on exact binary steps (dt 1/8 s, window 1/2 s: a verdict every
    /// fourth step).
    #[test]
    fn a_wheel_window_tells_stalled_from_reversed() {
        let s = Supervision {
            wheel_min_radps: 3.0,
            wheel_window_s: 0.5,
            ..Supervision::default()
        };
        let dt = 0.125;
        let run_in = |s: &Supervision<f64>, steps: &[(f64, f64)]| {
            let mut w = WheelWindow::EMPTY;
            let mut out = Vec::new();
            for &step in steps {
                out.push(w.step(Wheel::Left, step, dt, s));
            }
            out
        };
        let run = |steps: &[(f64, f64)]| run_in(&s, steps);
        let stalled = Some(Fault::WheelStalled(Wheel::Left));
        let reversed = Some(Fault::WheelReversed(Wheel::Left));
        // As predicted, or a quarter of it exactly: no fault; less: a stall, at the fourth
        // step and not before.
        for (p, m, verdict) in [
            (8.0, 8.0, None),
            (8.0, 2.0, None),
            (8.0, 1.5, stalled),
            (8.0, 0.0, stalled),
            (8.0, f64::NAN, stalled),
            (8.0, -2.0, reversed),
            (8.0, -8.0, reversed),
            (-8.0, -8.0, None),
            (-8.0, -2.0, None),
            (-8.0, 0.0, stalled),
            (-8.0, 8.0, reversed),
            (3.0, 0.0, stalled),
        ] {
            let v = run(&[(p, m); 8]);
            assert_eq!(
                v,
                [None, None, None, verdict, None, None, None, verdict],
                "{p} {m}"
            );
        }
        // Below the checked speed: never a verdict, and the window starts again.
        assert_eq!(run(&[(2.5, 0.0); 8]), [None; 8]);
        let v = run(&[
            (8.0, 0.0),
            (8.0, 0.0),
            (2.0, 0.0),
            (8.0, 0.0),
            (8.0, 0.0),
            (8.0, 0.0),
            (8.0, 0.0),
        ]);
        assert_eq!(v, [None, None, None, None, None, None, stalled]);
        // Turning back starts the window again, both ways.
        for p in [8.0, -8.0] {
            let v = run(&[
                (p, 0.0),
                (p, 0.0),
                (p, 0.0),
                (-p, 0.0),
                (-p, 0.0),
                (-p, 0.0),
                (-p, 0.0),
            ]);
            assert_eq!(v, [None, None, None, None, None, None, stalled], "{p}");
        }
        // The verdict looks at the last step: stalled over the window, turning backwards now.
        let v = run(&[(8.0, 0.0), (8.0, 0.0), (8.0, 0.0), (8.0, -2.0)]);
        assert_eq!(v, [None, None, None, reversed]);
        let v = run(&[(8.0, 0.0), (8.0, 0.0), (8.0, 0.0), (8.0, -1.5)]);
        assert_eq!(v, [None, None, None, stalled]);
        // The slack is half a step, its end included: a window of 4.5 steps gives its verdict
        // after 4.
        let s45 = Supervision {
            wheel_window_s: 0.5625,
            ..s
        };
        let v = run_in(&s45, &[(8.0, 0.0); 5]);
        assert_eq!(v, [None, None, None, stalled, None]);
    }
}
