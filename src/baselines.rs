//! Classical go-to-goal [`Controller`]s to compare the fuzzy one with, through the same
//! [`Navigator`] and [`sim`](crate::sim) harness: proportional **move-to-point** and
//! **move-to-pose** (Corke, *Robotics, Vision and Control*, §4.1.1; Siegwart & Nourbakhsh,
//! *Autonomous Mobile Robots*, §3.6.2), written for the differential drive: each computes a
//! body twist (v, ω) and turns it into wheel speeds with the robot's [`Geometry`]; the
//! [`Navigator`] saturates them (our [`ROBOT`] with [`Saturation::TurnPriority`]: turning
//! first, forward speed gets what is left).
//!
//! [`Navigator`]: crate::navigator::Navigator
//! [`ROBOT`]: crate::scenario::ROBOT
//! [`Saturation::TurnPriority`]: diffdrive::Saturation::TurnPriority

use diffdrive::{Float, Geometry, GoalErrors, Pose, Twist, WheelSpeeds, wrap_angle};

use crate::error::ConfigError;
use crate::navigator::Controller;

/// Proportional move-to-point: v = K_v·ρ, ω = K_h·α, with ρ the distance and α the angle
/// error (Corke's Robotics Toolbox: K_v = 0.5, K_h = 1.5, [`MoveToPoint::corke`]).
///
/// Far from the goal v is far beyond the wheel limit, so the saturation policy matters:
/// with `ClipEach` both wheels clip to the limit and the turn is lost (see
/// [`diffdrive::Saturation`]); `TurnPriority` keeps it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MoveToPoint<T> {
    geometry: Geometry<T>,
    k_v: T,
    k_h: T,
}

impl<T: Float> MoveToPoint<T> {
    /// Gains `k_v` (1/s) and `k_h` (1/s) for a robot of `geometry`.
    ///
    /// # Errors
    /// [`ConfigError::Invalid`] naming `k_v` or `k_h` unless both are finite and > 0.
    pub fn try_new(geometry: Geometry<T>, k_v: T, k_h: T) -> Result<Self, ConfigError> {
        if !(k_v.is_finite() && k_v > T::ZERO) {
            return Err(ConfigError::invalid("k_v", "finite and > 0"));
        }
        if !(k_h.is_finite() && k_h > T::ZERO) {
            return Err(ConfigError::invalid("k_h", "finite and > 0"));
        }
        Ok(Self { geometry, k_v, k_h })
    }

    /// Corke's gains K_v = 0.5, K_h = 1.5.
    pub fn corke(geometry: Geometry<T>) -> Self {
        Self {
            geometry,
            k_v: T::HALF,
            k_h: T::from_f32(1.5),
        }
    }
}

impl<T: Float> Controller<T> for MoveToPoint<T> {
    fn command(&mut self, e: &GoalErrors<T>, _: &Pose<T>) -> WheelSpeeds<T> {
        let twist = Twist::new(self.k_v * e.distance_m, self.k_h * e.angle_error_rad);
        self.geometry.wheel_speeds(twist)
    }
}

/// Which way [`MoveToPose`] drives; chosen once, at the first command.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// The goal was within ±90° of the heading: drive forwards.
    Forward,
    /// The goal was behind: drive backwards (and arrive facing the goal heading).
    Backward,
}

/// Proportional move-to-pose: with ρ the distance, α the angle error and
/// β = θ* − θ − α (θ* the goal heading), v = K_ρ·ρ, ω = K_α·α + K_β·β.
///
/// The linearised closed loop is locally exponentially stable iff K_ρ > 0, K_β < 0 and
/// K_α − K_ρ > 0; Siegwart's strong-stability condition K_α + 5/3·K_β − 2/π·K_ρ > 0 keeps
/// α within (−π/2, π/2] along the way. [`MoveToPose::try_new`] checks all four; the
/// issue's gains (K_ρ, K_α, K_β) = (1, 5, −2) ([`MoveToPose::standard`]) satisfy them
/// (5 − 10/3 − 2/π = 1.03 > 0). If the goal is behind the robot at the first command
/// (|α| > π/2) it drives backwards, as Corke's Toolbox does.
///
/// The paper's goal has no heading; our examples give θ* the direction of the straight line
/// from the start to the goal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MoveToPose<T> {
    geometry: Geometry<T>,
    k_rho: T,
    k_alpha: T,
    k_beta: T,
    goal_theta_rad: T,
    direction: Option<Direction>,
}

impl<T: Float> MoveToPose<T> {
    /// Gains (`k_rho`, `k_alpha`, `k_beta`) and goal heading `goal_theta_rad` for a robot of
    /// `geometry`.
    ///
    /// # Errors
    /// [`ConfigError::Invalid`] naming the gain if a gain is not finite or a stability
    /// condition fails: `k_rho` > 0, `k_beta` < 0, `k_alpha` > `k_rho`, and
    /// `k_alpha` + 5/3·`k_beta` − 2/π·`k_rho` > 0 (reported on `k_alpha`); `goal_theta_rad`
    /// if it is not finite.
    pub fn try_new(
        geometry: Geometry<T>,
        k_rho: T,
        k_alpha: T,
        k_beta: T,
        goal_theta_rad: T,
    ) -> Result<Self, ConfigError> {
        // Finite first, so the comparisons below are total.
        let finite = k_rho.is_finite() && k_alpha.is_finite() && k_beta.is_finite();
        if !finite {
            return Err(ConfigError::invalid("k_rho, k_alpha, k_beta", "finite"));
        }
        if k_rho <= T::ZERO {
            return Err(ConfigError::invalid("k_rho", "k_rho > 0 (stability)"));
        }
        if k_beta >= T::ZERO {
            return Err(ConfigError::invalid("k_beta", "k_beta < 0 (stability)"));
        }
        if k_alpha - k_rho <= T::ZERO {
            return Err(ConfigError::invalid(
                "k_alpha",
                "k_alpha − k_rho > 0 (stability)",
            ));
        }
        let strong = k_alpha + T::from_f32(5.0 / 3.0) * k_beta - T::TWO / T::PI * k_rho;
        if strong <= T::ZERO {
            return Err(ConfigError::invalid(
                "k_alpha",
                "k_alpha + 5/3·k_beta − 2/π·k_rho > 0 (strong stability)",
            ));
        }
        if !goal_theta_rad.is_finite() {
            return Err(ConfigError::invalid("goal_theta_rad", "finite"));
        }
        Ok(Self {
            geometry,
            k_rho,
            k_alpha,
            k_beta,
            goal_theta_rad,
            direction: None,
        })
    }

    /// The gains (K_ρ, K_α, K_β) = (1, 5, −2).
    ///
    /// # Errors
    /// Only if `goal_theta_rad` is not finite.
    pub fn standard(geometry: Geometry<T>, goal_theta_rad: T) -> Result<Self, ConfigError> {
        Self::try_new(geometry, T::ONE, T::from_f32(5.0), -T::TWO, goal_theta_rad)
    }

    /// The direction chosen at the first command (`None` before it).
    pub fn direction(&self) -> Option<Direction> {
        self.direction
    }
}

impl<T: Float> Controller<T> for MoveToPose<T> {
    fn command(&mut self, e: &GoalErrors<T>, estimate: &Pose<T>) -> WheelSpeeds<T> {
        let half_pi = T::PI * T::HALF;
        let direction = *self
            .direction
            .get_or_insert(if e.angle_error_rad.abs() > half_pi {
                Direction::Backward
            } else {
                Direction::Forward
            });
        let (alpha, sign) = match direction {
            Direction::Forward => (e.angle_error_rad, T::ONE),
            Direction::Backward => (wrap_angle(e.angle_error_rad - T::PI), -T::ONE),
        };
        // Driving backwards the "heading" is θ + π and the goal heading θ* + π: β is the same
        // expression.
        let beta = wrap_angle(self.goal_theta_rad - estimate.theta_rad - alpha);
        let twist = Twist::new(
            sign * self.k_rho * e.distance_m,
            self.k_alpha * alpha + self.k_beta * beta,
        );
        self.geometry.wheel_speeds(twist)
    }

    /// Keeps the direction: resuming after a push is still the same manoeuvre.
    fn reset(&mut self) {}
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::ROBOT;

    #[test]
    fn stability_conditions_are_checked() {
        let g = ROBOT.geometry;
        assert!(MoveToPose::standard(g, 0.3).is_ok());
        let name = |r: Result<MoveToPose<f64>, ConfigError>| match r {
            Err(ConfigError::Invalid { parameter, .. }) => parameter,
            _ => "ok",
        };
        assert_eq!(name(MoveToPose::try_new(g, -1.0, 5.0, -2.0, 0.0)), "k_rho");
        assert_eq!(name(MoveToPose::try_new(g, 1.0, 5.0, 2.0, 0.0)), "k_beta");
        assert_eq!(name(MoveToPose::try_new(g, 3.0, 2.0, -1.0, 0.0)), "k_alpha");
        // Locally stable but not strongly: 3 + 5/3·(−2) − 2/π·1 < 0.
        assert_eq!(name(MoveToPose::try_new(g, 1.0, 3.0, -2.0, 0.0)), "k_alpha");
        assert_eq!(
            name(MoveToPose::try_new(g, 1.0, 5.0, -2.0, f64::NAN)),
            "goal_theta_rad"
        );
        assert!(MoveToPoint::try_new(g, 0.0, 1.0).is_err());
    }

    #[test]
    fn signs() {
        let g = ROBOT.geometry;
        let e = GoalErrors {
            distance_m: 2.0,
            heading_rad: 0.5,
            angle_error_rad: 0.5,
        };
        let w = MoveToPoint::corke(g).command(&e, &Pose::default());
        assert!(w.right_radps > w.left_radps && w.left_radps > 0.0, "{w:?}");
        let mut c = MoveToPose::standard(g, 0.0).unwrap();
        let w = c.command(&e, &Pose::default());
        assert!(w.right_radps > w.left_radps, "{w:?}");
        assert_eq!(c.direction(), Some(Direction::Forward));
        let behind = GoalErrors {
            distance_m: 2.0,
            heading_rad: 3.0,
            angle_error_rad: 3.0,
        };
        let mut c = MoveToPose::standard(g, 3.0).unwrap();
        let w = c.command(&behind, &Pose::default());
        assert!(w.right_radps + w.left_radps < 0.0, "backwards: {w:?}");
    }
}
