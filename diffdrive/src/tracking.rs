//! Tracking errors: how far a pose is from a moving reference, in the robot's frame.

use crate::float::{Float, wrap_angle};
use crate::kinematics::Pose;
use crate::trajectory::Reference;

/// The error of a pose against a [`Reference`], in the robot's frame (Kanayama et al. 1990):
///
/// - `e_x_m`: how far the reference is ahead along the robot's heading, m;
/// - `e_y_m`: how far it is to the robot's left, m;
/// - `e_theta_rad`: θ_r − θ wrapped to (−π, π]; positive means "turn left".
///
/// With the pose (x, y, θ) and the reference pose (x_r, y_r, θ_r):
/// e_x = cos θ (x_r − x) + sin θ (y_r − y), e_y = −sin θ (x_r − x) + cos θ (y_r − y).
/// The reference itself (pose and feed-forward twist) comes along, so that a tracker sees
/// everything it needs in one value.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct TrackingErrors<T> {
    /// Along the robot's heading (positive: the reference is ahead), m.
    pub e_x_m: T,
    /// Across it (positive: the reference is to the left), m.
    pub e_y_m: T,
    /// Heading error θ_r − θ, rad, wrapped to (−π, π].
    pub e_theta_rad: T,
    /// The reference the errors are taken against.
    pub reference: Reference<T>,
}

impl<T: Float> TrackingErrors<T> {
    /// The position error √(e_x² + e_y²), m.
    pub fn distance_m(&self) -> T {
        self.e_x_m.hypot(self.e_y_m)
    }
}

/// The [`TrackingErrors`] of `pose` against `reference`.
///
/// Never panics and never returns NaN: if any input is NaN or infinite, the result is all
/// zeros, its reference included (no feed-forward), so a tracker driven by it stops. Check
/// [`Pose::is_finite`] first if you must tell the cases apart.
///
/// ```
/// use diffdrive::{tracking_errors, Pose, Reference, Twist};
/// // The robot faces +y; the reference is 1 m along +x, i.e. to its right.
/// let reference = Reference { pose: Pose::new(1.0, 0.0, 0.0_f64), twist: Twist::new(0.5, 0.0) };
/// let e = tracking_errors(Pose::new(0.0, 0.0, core::f64::consts::FRAC_PI_2), &reference);
/// assert!(e.e_x_m.abs() < 1e-15 && (e.e_y_m + 1.0).abs() < 1e-15);
/// assert!((e.e_theta_rad + core::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
pub fn tracking_errors<T: Float>(pose: Pose<T>, reference: &Reference<T>) -> TrackingErrors<T> {
    let r = reference;
    let finite = pose.is_finite()
        && r.pose.is_finite()
        && r.twist.v_mps.is_finite()
        && r.twist.omega_radps.is_finite();
    if !finite {
        return TrackingErrors::default();
    }
    let (dx, dy) = (r.pose.x_m - pose.x_m, r.pose.y_m - pose.y_m);
    let (s, c) = (pose.theta_rad.sin(), pose.theta_rad.cos());
    let (e_x_m, e_y_m) = (c * dx + s * dy, c * dy - s * dx);
    if !(e_x_m.is_finite() && e_y_m.is_finite()) {
        // The difference overflowed.
        return TrackingErrors::default();
    }
    TrackingErrors {
        e_x_m,
        e_y_m,
        e_theta_rad: wrap_angle(r.pose.theta_rad - pose.theta_rad),
        reference: *r,
    }
}

#[cfg(all(test, feature = "libm"))]
#[expect(clippy::float_cmp, reason = "these tests check exact results")]
mod tests {
    use super::*;
    use crate::kinematics::Twist;
    use core::f64::consts::{FRAC_PI_2, PI};

    fn at(x: f64, y: f64, theta: f64) -> Reference<f64> {
        Reference {
            pose: Pose::new(x, y, theta),
            twist: Twist::new(0.3, 0.1),
        }
    }

    #[test]
    fn hand_computed_cases() {
        // Facing +x: ahead and to the left are +x and +y.
        let e = tracking_errors(Pose::new(0.0, 0.0, 0.0), &at(2.0, 1.0, 0.5));
        assert_eq!((e.e_x_m, e.e_y_m, e.e_theta_rad), (2.0, 1.0, 0.5));
        assert_eq!(e.reference, at(2.0, 1.0, 0.5));
        // Facing −x from (1, 1): the reference at the origin is 1 m ahead and 1 m to the left.
        let e = tracking_errors(Pose::new(1.0, 1.0, PI), &at(0.0, 0.0, PI));
        assert!((e.e_x_m - 1.0).abs() < 1e-15 && (e.e_y_m - 1.0).abs() < 1e-15);
        assert_eq!(e.e_theta_rad, 0.0);
        // Across the ±π seam: the short way round.
        let e = tracking_errors(Pose::new(0.0, 0.0, 3.0), &at(0.0, 0.0, -3.0));
        assert!((e.e_theta_rad - (2.0 * PI - 6.0)).abs() < 1e-15);
        assert_eq!(e.distance_m(), 0.0);
        let e = tracking_errors(Pose::new(0.0, 0.0, -FRAC_PI_2), &at(3.0, 4.0, 0.0));
        assert!((e.e_x_m + 4.0).abs() < 1e-15 && (e.e_y_m - 3.0).abs() < 1e-15);
        assert!((e.distance_m() - 5.0).abs() < 1e-15);
    }

    #[test]
    fn non_finite_inputs_give_zeros() {
        let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
        for b in bad {
            for (pose, r) in [
                (Pose::new(b, 0.0, 0.0), at(1.0, 1.0, 0.0)),
                (Pose::new(0.0, 0.0, b), at(1.0, 1.0, 0.0)),
                (Pose::new(0.0, 0.0, 0.0), at(b, 1.0, 0.0)),
                (
                    Pose::new(0.0, 0.0, 0.0),
                    Reference {
                        twist: Twist::new(b, 0.0),
                        ..at(1.0, 1.0, 0.0)
                    },
                ),
            ] {
                assert_eq!(tracking_errors(pose, &r), TrackingErrors::default());
            }
        }
        // Finite but overflowing.
        let e = tracking_errors(Pose::new(-f64::MAX, 0.0, 0.0), &at(f64::MAX, 0.0, 0.0));
        assert_eq!(e, TrackingErrors::default());
    }
}
