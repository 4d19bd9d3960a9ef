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
//! [`Navigator::update`], with the pose measured at t_k:
//!
//! 1. updates the pose estimate ([`Feedback`]);
//! 2. asks the target for the error of the estimate ([`Target::error`]; for a [`Goal`] its
//!    [`GoalErrors`]);
//! 3. applies the [`Arrival`] latch to the distance the target has left
//!    ([`Target::remaining_m`]);
//! 4. unless arrived, asks the [`Controller`] for wheel speeds and saturates them
//!    ([`Robot::limits`], [`Robot::saturation`]); arrived, it commands zero and resets the
//!    controller.
//!
//! The [`Decision`] holds the estimate, the error, the command and the latch.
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

use diffdrive::{
    Float, GoalErrors, Motors, Pose, Reference, TrackingErrors, WheelSpeeds, goal_errors,
    tracking_errors, wrap_angle,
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

/// The navigator's configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct NavigatorConfig<T> {
    /// Pose feedback.
    pub feedback: Feedback<T>,
    /// Arrival latch.
    pub arrival: Arrival<T>,
}

impl<T: Float> Default for NavigatorConfig<T> {
    /// Smoothed feedback with gain 0.05; stop at 0.05 m (half the 0.1 m tolerance), resume
    /// beyond 0.25 m.
    fn default() -> Self {
        Self {
            feedback: Feedback::Smoothed {
                gain: T::from_f32(0.05),
            },
            arrival: Arrival {
                stop_radius_m: T::from_f32(0.05),
                resume_radius_m: T::from_f32(0.25),
            },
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
    /// [`ConfigError::Invalid`] naming `gain`, `stop_radius_m` or `resume_radius_m`.
    pub fn validate(&self) -> Result<(), ConfigError> {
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

    /// One control step (see the [module docs](self#one-control-step)): the decision for the
    /// pose `measured` now and `target`. Call once per control period. Never panics.
    #[must_use = "the decision's command is what the motors must be set to"]
    pub fn update<K>(&mut self, measured: Pose<T>, target: &K) -> Decision<T, K::Error>
    where
        K: Target<T>,
        C: Controller<T, K::Error>,
    {
        let estimate = self.estimate(measured);
        let errors = target.error(&estimate);
        let a = self.config.arrival;
        self.arrived = match target.remaining_m(&errors) {
            None => false,
            Some(d) if self.arrived => d <= a.resume_radius_m,
            Some(d) => d <= a.stop_radius_m,
        };
        let command = if self.arrived {
            self.controller.reset();
            WheelSpeeds::ZERO
        } else {
            let raw = self.controller.command(&errors, &estimate);
            self.robot.limits.saturate(raw, self.robot.saturation)
        };
        self.last_command = command;
        Decision {
            estimate,
            errors,
            command,
            arrived: self.arrived,
        }
    }

    /// The new estimate from `measured` (and the last command).
    fn estimate(&mut self, measured: Pose<T>) -> Pose<T> {
        let gain = match (self.config.feedback, self.estimate) {
            (Feedback::Raw, _) | (_, None) => None,
            (Feedback::Smoothed { gain }, Some(_)) => Some(gain),
        };
        let before = self.motors.speeds();
        let after = self
            .motors
            .step(self.last_command, self.robot.control_period_s);
        let est = match (gain, self.estimate) {
            (Some(g), Some(prev)) => {
                let mean = WheelSpeeds::new(
                    (before.right_radps + after.right_radps) * T::HALF,
                    (before.left_radps + after.left_radps) * T::HALF,
                );
                let twist = self.robot.geometry.twist(mean);
                let p = prev.step(twist, self.robot.control_period_s, self.robot.integrator);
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
            _ => measured,
        };
        self.estimate = Some(est);
        est
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controllers::{Fuzzy, PAPER};
    use crate::scenario::ROBOT;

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
}
