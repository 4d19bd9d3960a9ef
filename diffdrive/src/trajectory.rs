//! Reference trajectories for tracking: straight line, circle, figure-eight.

use crate::error::Error;
use crate::float::{Float, wrap_angle};
use crate::kinematics::{Integrator, Pose, Twist};

/// A reference at one instant: where the robot should be and how it should be
/// moving (the feed-forward twist; `Geometry::wheel_speeds` turns it into wheel
/// speeds).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Reference<T> {
    /// Reference pose, θ wrapped to (−π, π].
    pub pose: Pose<T>,
    /// Reference body twist (v, ω).
    pub twist: Twist<T>,
}

/// A reference trajectory: a reference pose and twist for every time t ≥ 0.
///
/// The trajectories here are feasible for a differential drive: the pose
/// follows from integrating the twist (eq. 8).
pub trait Trajectory<T> {
    /// The reference at `t_s` seconds after the start. Never panics, never NaN:
    /// a NaN or infinite `t_s` is taken as 0.
    fn at(&self, t_s: T) -> Reference<T>;
}

fn check_pose<T: Float>(p: Pose<T>, name: &'static str) -> Result<Pose<T>, Error> {
    if p.is_finite() {
        Ok(Pose {
            theta_rad: wrap_angle(p.theta_rad),
            ..p
        })
    } else {
        Err(Error::NonFinite(name))
    }
}

fn check_finite<T: Float>(x: T, name: &'static str) -> Result<T, Error> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::NonFinite(name))
    }
}

fn check_positive<T: Float>(x: T, name: &'static str) -> Result<T, Error> {
    if check_finite(x, name)? > T::ZERO {
        Ok(x)
    } else {
        Err(Error::NonPositive(name))
    }
}

fn finite_time<T: Float>(t_s: T) -> T {
    if t_s.is_finite() { t_s } else { T::ZERO }
}

/// A constant twist from a start pose, exactly integrated (both line and circle).
fn constant_twist<T: Float>(start: Pose<T>, twist: Twist<T>, t_s: T) -> Reference<T> {
    let t_s = finite_time(t_s);
    let pose = if t_s >= T::ZERO {
        start.step(twist, t_s, Integrator::ExactArc)
    } else {
        // Before the start: run the same arc backwards.
        start.step(
            Twist::new(-twist.v_mps, -twist.omega_radps),
            -t_s,
            Integrator::ExactArc,
        )
    };
    Reference { pose, twist }
}

/// A straight line from `start` along its heading at constant `speed_mps`
/// (negative: reversing along the line).
///
/// ```
/// use diffdrive::{Line, Pose, Trajectory};
/// let line = Line::try_new(Pose::new(1.0, 2.0, 0.0_f64), 0.5).unwrap();
/// let r = line.at(4.0);
/// assert_eq!((r.pose.x_m, r.pose.y_m, r.twist.v_mps, r.twist.omega_radps), (3.0, 2.0, 0.5, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Line<T> {
    start: Pose<T>,
    speed_mps: T,
}

impl<T: Float> Line<T> {
    /// A line; θ of `start` is wrapped.
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming `"start"` or `"speed_mps"`.
    pub fn try_new(start: Pose<T>, speed_mps: T) -> Result<Self, Error> {
        Ok(Self {
            start: check_pose(start, "start")?,
            speed_mps: check_finite(speed_mps, "speed_mps")?,
        })
    }
}

impl<T: Float> Trajectory<T> for Line<T> {
    fn at(&self, t_s: T) -> Reference<T> {
        constant_twist(self.start, Twist::new(self.speed_mps, T::ZERO), t_s)
    }
}

/// A circle through `start`, tangent to its heading, of radius |`radius_m`|:
/// a positive radius turns left (counter-clockwise for a positive speed), a
/// negative one right. ω = `speed_mps` / `radius_m`.
///
/// ```
/// use diffdrive::{Circle, Pose, Trajectory};
/// use core::f64::consts::PI;
/// let c = Circle::try_new(Pose::new(0.0, 0.0, 0.0), 2.0, PI).unwrap();
/// let half = c.at(2.0); // half a lap: opposite side, facing back
/// assert!((half.pose.x_m).abs() < 1e-12 && (half.pose.y_m - 4.0).abs() < 1e-12);
/// assert_eq!(half.pose.theta_rad, PI);
/// assert_eq!(half.twist.omega_radps, PI / 2.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Circle<T> {
    start: Pose<T>,
    twist: Twist<T>,
}

impl<T: Float> Circle<T> {
    /// A circle; θ of `start` is wrapped.
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming `"start"`, `"radius_m"` or `"speed_mps"`;
    /// [`Error::Zero`]`("radius_m")`.
    pub fn try_new(start: Pose<T>, radius_m: T, speed_mps: T) -> Result<Self, Error> {
        let start = check_pose(start, "start")?;
        let radius_m = check_finite(radius_m, "radius_m")?;
        let speed_mps = check_finite(speed_mps, "speed_mps")?;
        if radius_m == T::ZERO {
            return Err(Error::Zero("radius_m"));
        }
        let omega_radps = check_finite(speed_mps / radius_m, "radius_m")?;
        Ok(Self {
            start,
            twist: Twist::new(speed_mps, omega_radps),
        })
    }
}

impl<T: Float> Trajectory<T> for Circle<T> {
    fn at(&self, t_s: T) -> Reference<T> {
        constant_twist(self.start, self.twist, t_s)
    }
}

/// A figure-eight (lemniscate of Gerono) through `center`:
/// x = a sin Ωt, y = (a/2) sin 2Ωt in a frame rotated by `center.theta_rad`,
/// with a = `half_width_m` and Ω = 2π / `period_s`.
///
/// It starts at the centre heading 45° (in that frame), runs the right lobe
/// clockwise and the left lobe counter-clockwise. The speed stays within
/// 0.66·aΩ ≤ v ≤ √2·aΩ (v² = a²Ω²(cos² Ωt + cos² 2Ωt)), so v and ω are always
/// defined.
///
/// ```
/// use diffdrive::{FigureEight, Pose, Trajectory};
/// let eight = FigureEight::try_new(Pose::new(0.0, 0.0, 0.0_f64), 2.0, 20.0).unwrap();
/// let r = eight.at(5.0); // a quarter period: the right tip, heading south
/// assert!((r.pose.x_m - 2.0).abs() < 1e-12 && r.pose.y_m.abs() < 1e-12);
/// assert!((r.pose.theta_rad + core::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FigureEight<T> {
    center: Pose<T>,
    half_width_m: T,
    rate_radps: T,
}

impl<T: Float> FigureEight<T> {
    /// A figure-eight; θ of `center` is wrapped.
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming `"center"`, and [`Error::NonFinite`] or
    /// [`Error::NonPositive`] naming `"half_width_m"` or `"period_s"`.
    pub fn try_new(center: Pose<T>, half_width_m: T, period_s: T) -> Result<Self, Error> {
        Ok(Self {
            center: check_pose(center, "center")?,
            half_width_m: check_positive(half_width_m, "half_width_m")?,
            rate_radps: check_positive(T::TAU / check_positive(period_s, "period_s")?, "period_s")?,
        })
    }
}

impl<T: Float> Trajectory<T> for FigureEight<T> {
    fn at(&self, t_s: T) -> Reference<T> {
        let (a, w) = (self.half_width_m, self.rate_radps);
        let phase = w * finite_time(t_s);
        let (s1, c1) = (phase.sin(), phase.cos());
        let (s2, c2) = ((phase * T::TWO).sin(), (phase * T::TWO).cos());
        // Local position and its first two derivatives.
        let (x, y) = (a * s1, a * T::HALF * s2);
        let (xd, yd) = (a * w * c1, a * w * c2);
        let (xdd, ydd) = (-a * w * w * s1, -T::TWO * a * w * w * s2);
        let speed2 = xd * xd + yd * yd;
        let (sc, cc) = (self.center.theta_rad.sin(), self.center.theta_rad.cos());
        let pose = Pose {
            x_m: self.center.x_m + cc * x - sc * y,
            y_m: self.center.y_m + sc * x + cc * y,
            theta_rad: wrap_angle(yd.atan2(xd) + self.center.theta_rad),
        };
        let twist = if speed2 > T::ZERO {
            Twist::new(speed2.sqrt(), (xd * ydd - yd * xdd) / speed2)
        } else {
            Twist::default() // only if aΩ underflows to 0
        };
        Reference { pose, twist }
    }
}

#[cfg(all(test, feature = "libm"))]
#[expect(clippy::float_cmp, reason = "these tests check exact results")]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    /// The pose rate implied by the twist must match the time derivative of the pose.
    fn consistent<Tr: Trajectory<f64>>(tr: &Tr) {
        let h = 1e-5;
        for k in 0..50 {
            let t = f64::from(k) * 0.37;
            let (a, b, r) = (tr.at(t - h), tr.at(t + h), tr.at(t));
            let rate = r.twist.pose_rate(r.pose.theta_rad);
            assert!(
                ((b.pose.x_m - a.pose.x_m) / (2.0 * h) - rate.x_mps).abs() < 1e-6,
                "t {t}"
            );
            assert!(
                ((b.pose.y_m - a.pose.y_m) / (2.0 * h) - rate.y_mps).abs() < 1e-6,
                "t {t}"
            );
            let dth = wrap_angle(b.pose.theta_rad - a.pose.theta_rad) / (2.0 * h);
            assert!((dth - r.twist.omega_radps).abs() < 1e-5, "t {t}");
        }
    }

    #[test]
    fn all_trajectories_are_feasible() {
        consistent(&Line::try_new(Pose::new(1.0, -1.0, 2.0), 0.7).unwrap());
        consistent(&Circle::try_new(Pose::new(1.0, -1.0, 2.0), -1.5, 0.7).unwrap());
        consistent(&FigureEight::try_new(Pose::new(3.0, 1.0, 0.4), 2.0, 17.0).unwrap());
    }

    #[test]
    fn circle_closes_and_runs_clockwise_for_negative_radius() {
        let c = Circle::try_new(Pose::new(0.0, 0.0, 0.0), -1.0, 1.0).unwrap();
        let lap = c.at(2.0 * PI);
        assert!(lap.pose.x_m.abs() < 1e-12 && lap.pose.y_m.abs() < 1e-12);
        assert!(c.at(PI).pose.y_m + 2.0 < 1e-12);
    }

    #[test]
    fn figure_eight_is_periodic_and_crosses_the_centre() {
        let e = FigureEight::try_new(Pose::new(0.0, 0.0, 0.0), 1.0, 10.0).unwrap();
        let (a, b) = (e.at(0.0), e.at(10.0));
        assert!((a.pose.x_m - b.pose.x_m).abs() < 1e-12 && (a.pose.y_m - b.pose.y_m).abs() < 1e-12);
        let mid = e.at(5.0);
        assert!(mid.pose.x_m.abs() < 1e-12 && mid.pose.y_m.abs() < 1e-12);
        assert!((a.pose.theta_rad - PI / 4.0).abs() < 1e-12);
        assert!((mid.pose.theta_rad - 3.0 * PI / 4.0).abs() < 1e-12);
        for k in 0..100 {
            assert!(e.at(f64::from(k) * 0.1).twist.v_mps > 0.66 * 2.0 * PI / 10.0);
        }
    }

    #[test]
    fn bad_parameters_and_times() {
        let p = Pose::new(0.0, 0.0, 0.0_f32);
        assert_eq!(Circle::try_new(p, 0.0, 1.0), Err(Error::Zero("radius_m")));
        assert_eq!(
            Line::try_new(p, f32::NAN),
            Err(Error::NonFinite("speed_mps"))
        );
        assert_eq!(
            FigureEight::try_new(p, 1.0, -1.0),
            Err(Error::NonPositive("period_s"))
        );
        assert_eq!(
            Line::try_new(Pose::new(f32::NAN, 0.0, 0.0), 1.0),
            Err(Error::NonFinite("start"))
        );
        let l = Line::try_new(p, 1.0).unwrap();
        assert_eq!(l.at(f32::NAN).pose, p);
        assert_eq!(l.at(f32::INFINITY).pose, p);
        assert_eq!(l.at(-2.0).pose.x_m, -2.0);
    }
}
