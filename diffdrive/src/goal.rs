//! Goal errors: the paper's "calculation module" (Section III).

use crate::float::{Float, wrap_angle};
use crate::kinematics::Pose;

/// Errors of a pose with respect to a goal position.
///
/// - `distance_m`: D = √((X_T − X)² + (Y_T − Y)²);
/// - `heading_rad`: the desired heading θ_T = atan2(Y_T − Y, X_T − X), in (−π, π];
/// - `angle_error_rad`: θ_T − θ wrapped to (−π, π]; positive means "turn left"
///   (counter-clockwise).
///
/// The paper's "position error = D − distance" is `distance_m` minus whatever
/// stop distance the controller uses.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct GoalErrors<T> {
    /// Distance D to the goal, m (≥ 0).
    pub distance_m: T,
    /// Desired heading θ_T towards the goal, rad.
    pub heading_rad: T,
    /// Heading error θ_T − θ, rad, wrapped to (−π, π].
    pub angle_error_rad: T,
}

/// The goal errors of `pose` with respect to the goal (`goal_x_m`, `goal_y_m`).
///
/// Correct across the ±π seam: a robot facing θ = 3 rad with the goal at
/// θ_T = −3 rad gets an angle error of 2π − 6 ≈ +0.28 rad (turn left a little),
/// not −6 rad.
///
/// Never panics and never returns NaN:
/// - at the goal (D = 0) the desired heading is the current heading, so the
///   angle error is 0 and a controller does not spin on the spot;
/// - if any input is NaN or infinite, the result is all zeros (D = 0, θ_T = 0,
///   error 0), which reads as "arrived" so a controller driven by it stops.
///   Check [`Pose::is_finite`] first if you must tell the cases apart.
///
/// ```
/// use diffdrive::{goal_errors, Pose};
/// let e = goal_errors(Pose::new(0.0, 0.0, 0.0_f64), 20.0, 15.0);
/// assert_eq!(e.distance_m, 25.0);
/// assert!((e.heading_rad - 0.6435011087932844).abs() < 1e-15);
/// assert_eq!(e.angle_error_rad, e.heading_rad);
/// assert!(!e.reached(0.1));
/// ```
pub fn goal_errors<T: Float>(pose: Pose<T>, goal_x_m: T, goal_y_m: T) -> GoalErrors<T> {
    if !(pose.is_finite() && goal_x_m.is_finite() && goal_y_m.is_finite()) {
        return GoalErrors::default();
    }
    let dx = goal_x_m - pose.x_m;
    let dy = goal_y_m - pose.y_m;
    // The distance is ∞ (not NaN) if the difference overflows.
    let (distance_m, bearing_rad) = dx.polar(dy);
    let theta = wrap_angle(pose.theta_rad);
    let heading_rad = if distance_m > T::ZERO {
        wrap_angle(bearing_rad)
    } else {
        theta
    };
    GoalErrors {
        distance_m,
        heading_rad,
        angle_error_rad: wrap_angle(heading_rad - theta),
    }
}

impl<T: Float> GoalErrors<T> {
    /// `true` if the goal is within `tolerance_m` (D ≤ tolerance). A negative or
    /// NaN tolerance is never reached.
    pub fn reached(&self, tolerance_m: T) -> bool {
        self.distance_m <= tolerance_m
    }
}

#[cfg(all(test, feature = "libm"))]
#[expect(clippy::float_cmp, reason = "these tests check exact results")]
mod tests {
    use super::*;
    use core::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn across_the_seam() {
        // Facing 3 rad, goal behind-left at heading −3 rad.
        let p = Pose::new(0.0, 0.0, 3.0);
        let e = goal_errors(p, libm::cos(-3.0), libm::sin(-3.0));
        assert!((e.heading_rad + 3.0).abs() < 1e-12);
        assert!(
            (e.angle_error_rad - (2.0 * PI - 6.0)).abs() < 1e-12,
            "{e:?}"
        );
        // Goal straight behind (θ_T = π) while facing 0: error exactly π, not −π.
        let e = goal_errors(Pose::new(0.0, 0.0, 0.0), -1.0, 0.0);
        assert_eq!(e.heading_rad, PI);
        assert_eq!(e.angle_error_rad, PI);
        // Facing π, goal straight behind at θ_T = 0: error is 0 − π → wrapped to π.
        let e = goal_errors(Pose::new(0.0, 0.0, PI), 1.0, 0.0);
        assert_eq!(e.angle_error_rad, PI);
        // Unwrapped input heading.
        let e = goal_errors(Pose::new(0.0, 0.0, 4.0 * PI + FRAC_PI_2), 0.0, 1.0);
        assert!(e.angle_error_rad.abs() < 1e-12);
    }

    #[test]
    fn at_the_goal_and_bad_inputs() {
        let p = Pose::new(1.0, 2.0, 0.7);
        let e = goal_errors(p, 1.0, 2.0);
        assert_eq!(
            (e.distance_m, e.heading_rad, e.angle_error_rad),
            (0.0, 0.7, 0.0)
        );
        assert!(e.reached(0.0));
        assert!(!e.reached(-1.0) && !e.reached(f64::NAN));
        for e in [
            goal_errors(p, f64::NAN, 0.0),
            goal_errors(p, 0.0, f64::INFINITY),
            goal_errors(Pose::new(f64::NAN, 0.0, 0.0), 0.0, 0.0),
        ] {
            assert_eq!(e, GoalErrors::default());
        }
        let e = goal_errors(Pose::new(-f64::MAX, 0.0, 0.0), f64::MAX, 0.0);
        assert!(e.distance_m.is_infinite() && e.angle_error_rad == 0.0);
    }

    #[test]
    fn f32_works() {
        let e = goal_errors(Pose::new(0.0_f32, 0.0, 0.0), 3.0, 4.0);
        assert_eq!(e.distance_m, 5.0);
        assert!(e.reached(5.0));
    }
}
