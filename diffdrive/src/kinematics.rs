//! Geometry, wheel speeds, body twist and pose; the conversions of the paper's
//! eqs. 2–7, the forward kinematics of eq. 8 and the pose integrators.

use crate::error::{Error, tri};
use crate::float::{Float, wrap_angle};

/// Validated robot geometry: wheel radius r and track width d (distance between
/// the two wheel contact points).
///
/// Configuration: immutable once built, can be a `const` (in flash).
///
/// ```
/// use diffdrive::Geometry;
/// const ROBOT: Geometry<f32> = Geometry::<f32>::new(0.05, 0.30);
/// assert_eq!(ROBOT.wheel_radius_m(), 0.05);
/// assert!(Geometry::<f64>::try_new(0.05, -0.3).is_err());
/// ```
///
/// A bad `const` does not compile:
///
/// ```compile_fail
/// use diffdrive::Geometry;
/// const BAD: Geometry<f32> = Geometry::<f32>::new(0.0, 0.30); // "wheel_radius_m"
/// let _ = BAD;
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Geometry<T> {
    wheel_radius_m: T,
    track_width_m: T,
}

macro_rules! geometry_ctors {
    ($t:ty, $c:ident) => {
        impl Geometry<$t> {
            /// Validates the geometry: both values finite and greater than zero.
            ///
            /// # Errors
            /// [`Error::NonFinite`] or [`Error::NonPositive`] naming
            /// `"wheel_radius_m"` or `"track_width_m"`.
            pub const fn try_new(wheel_radius_m: $t, track_width_m: $t) -> Result<Self, Error> {
                let wheel_radius_m =
                    tri!(crate::error::$c::positive(wheel_radius_m, "wheel_radius_m"));
                let track_width_m =
                    tri!(crate::error::$c::positive(track_width_m, "track_width_m"));
                Ok(Self {
                    wheel_radius_m,
                    track_width_m,
                })
            }
        }
        crate::error::checked_new!(Geometry<$t> as "Geometry" { wheel_radius_m, track_width_m });
    };
}
geometry_ctors!(f32, f32);
geometry_ctors!(f64, f64);
#[cfg(feature = "fixed")]
geometry_ctors!(fuzzy_core::Q16, q16);

impl<T: Copy> Geometry<T> {
    /// Wheel radius r in metres.
    pub const fn wheel_radius_m(&self) -> T {
        self.wheel_radius_m
    }
    /// Track width d (wheel separation) in metres.
    pub const fn track_width_m(&self) -> T {
        self.track_width_m
    }
}

impl<T: Float> Geometry<T> {
    /// Body twist from wheel speeds (eqs. 2, 3, 6, 7):
    /// v = r(ωr + ωl)/2, ω = r(ωr − ωl)/d.
    ///
    /// Pure arithmetic: NaN or ∞ in the input propagates to the output (the
    /// integrators, saturation and motors reject non-finite values).
    #[inline]
    pub fn twist(&self, wheels: WheelSpeeds<T>) -> Twist<T> {
        let vr = self.wheel_radius_m * wheels.right_radps; // eq. 2
        let vl = self.wheel_radius_m * wheels.left_radps; // eq. 3
        Twist {
            v_mps: (vr + vl).half(),                     // eq. 6
            omega_radps: (vr - vl) / self.track_width_m, // eq. 7
        }
    }

    /// Wheel speeds for a body twist (eqs. 4, 5, then 2, 3 solved for ω):
    /// ωr = (v + ωd/2)/r, ωl = (v − ωd/2)/r. The inverse of [`twist`](Self::twist).
    #[inline]
    pub fn wheel_speeds(&self, twist: Twist<T>) -> WheelSpeeds<T> {
        let half_turn = (twist.omega_radps * self.track_width_m).half();
        WheelSpeeds {
            right_radps: (twist.v_mps + half_turn) / self.wheel_radius_m, // eq. 4
            left_radps: (twist.v_mps - half_turn) / self.wheel_radius_m,  // eq. 5
        }
    }

    /// Forward kinematics in the world frame, eq. 8:
    /// ẋ = r/2 cos θ (ωr + ωl), ẏ = r/2 sin θ (ωr + ωl), θ̇ = r/d (ωr − ωl).
    #[inline]
    pub fn pose_rate(&self, theta_rad: T, wheels: WheelSpeeds<T>) -> PoseRate<T> {
        self.twist(wheels).pose_rate(theta_rad)
    }
}

/// Angular speeds of the two wheels, positive when the wheel drives the robot
/// forward.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct WheelSpeeds<T> {
    /// Right wheel ωr, rad/s.
    pub right_radps: T,
    /// Left wheel ωl, rad/s.
    pub left_radps: T,
}

impl<T> WheelSpeeds<T> {
    /// Both wheel speeds.
    pub const fn new(right_radps: T, left_radps: T) -> Self {
        Self {
            right_radps,
            left_radps,
        }
    }
}

impl<T: Float> WheelSpeeds<T> {
    /// Both wheels at rest.
    pub const ZERO: Self = Self::new(T::ZERO, T::ZERO);

    /// `true` if neither speed is NaN or infinite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.right_radps.is_finite() && self.left_radps.is_finite()
    }
}

/// Body twist at the mid-point between the wheels: forward speed v and yaw rate ω
/// (positive counter-clockwise).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Twist<T> {
    /// Forward speed v, m/s.
    pub v_mps: T,
    /// Yaw rate ω, rad/s, counter-clockwise positive.
    pub omega_radps: T,
}

impl<T> Twist<T> {
    /// A twist.
    pub const fn new(v_mps: T, omega_radps: T) -> Self {
        Self { v_mps, omega_radps }
    }
}

impl<T: Float> Twist<T> {
    /// `true` if neither component is NaN or infinite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.v_mps.is_finite() && self.omega_radps.is_finite()
    }

    /// World-frame pose rate for heading `theta_rad` (first form of eq. 8):
    /// ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω.
    #[inline]
    pub fn pose_rate(&self, theta_rad: T) -> PoseRate<T> {
        let (sin, cos) = theta_rad.sin_cos();
        PoseRate {
            x_mps: self.v_mps * cos,
            y_mps: self.v_mps * sin,
            theta_radps: self.omega_radps,
        }
    }
}

/// Time derivative of a [`Pose`] in the world frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct PoseRate<T> {
    /// ẋ, m/s.
    pub x_mps: T,
    /// ẏ, m/s.
    pub y_mps: T,
    /// θ̇, rad/s.
    pub theta_radps: T,
}

/// Robot pose in the world frame: position of the wheel-axle mid-point and
/// heading θ, counter-clockwise from the x axis.
///
/// The integrators keep θ wrapped to (−π, π]; a pose you build yourself may hold
/// any finite θ.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Pose<T> {
    /// x, m.
    pub x_m: T,
    /// y, m.
    pub y_m: T,
    /// Heading θ, rad, counter-clockwise from the x axis.
    pub theta_rad: T,
}

/// How [`Pose::step`] integrates a constant twist over one step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Integrator {
    /// The exact arc of a constant twist (the straight line when ω = 0). The
    /// reference: error is rounding only, whatever the step.
    #[default]
    ExactArc,
    /// Classic fourth-order Runge–Kutta. Local error O((ω·dt)⁵).
    Rk4,
    /// Explicit Euler, as a naive Simulink model or firmware loop does. Local
    /// error O((ω·dt)²): drifts outwards on circles.
    Euler,
}

/// sin(h)/h, exact to rounding for every h (series near 0, no 0/0), per number type.
#[inline]
fn sinc<T: Float>(h: T) -> T {
    T::sinc(h)
}

impl<T> Pose<T> {
    /// A pose (θ is stored as given, not wrapped).
    pub const fn new(x_m: T, y_m: T, theta_rad: T) -> Self {
        Self {
            x_m,
            y_m,
            theta_rad,
        }
    }
}

impl<T: Float> Pose<T> {
    /// `true` if no coordinate is NaN or infinite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.x_m.is_finite() && self.y_m.is_finite() && self.theta_rad.is_finite()
    }

    /// Advances the pose by `dt_s` seconds of a constant `twist`.
    ///
    /// The result's θ is wrapped to (−π, π].
    ///
    /// Never panics and never produces NaN: if `dt_s` is NaN, infinite, zero or
    /// negative, if `twist` or `self` is not finite, or if the result would
    /// overflow, the step is a no-op and `self` is returned unchanged (θ not
    /// re-wrapped).
    ///
    /// ```
    /// use diffdrive::{Integrator, Pose, Twist};
    /// let p = Pose::new(0.0, 0.0, 0.0_f64);
    /// let q = p.step(Twist::new(1.0, 0.0), 2.0, Integrator::ExactArc);
    /// assert_eq!(q, Pose::new(2.0, 0.0, 0.0));
    /// assert_eq!(p.step(Twist::new(1.0, 0.0), f64::NAN, Integrator::Rk4), p);
    /// ```
    #[must_use]
    pub fn step(self, twist: Twist<T>, dt_s: T, integrator: Integrator) -> Self {
        if !(dt_s > T::ZERO && dt_s.is_finite() && twist.is_finite() && self.is_finite()) {
            return self;
        }
        let next = match integrator {
            Integrator::ExactArc => self.exact_arc(twist, dt_s),
            Integrator::Rk4 => self.rk4(twist, dt_s),
            Integrator::Euler => self.euler(twist, dt_s),
        };
        if next.is_finite() {
            Pose {
                theta_rad: wrap_angle(next.theta_rad),
                ..next
            }
        } else {
            self
        }
    }

    /// The arc as a chord: length v·dt·sinc(ω·dt/2) along the mid-step heading
    /// θ + ω·dt/2. Equal to ROS 2 `diff_drive_controller`'s exact odometry
    /// (r(sin θ₁ − sin θ₀), −r(cos θ₁ − cos θ₀)) but without its cancellation,
    /// and for tiny |ω·dt| it is the same straight (mid-point) line.
    fn exact_arc(self, twist: Twist<T>, dt_s: T) -> Self {
        let dtheta = twist.omega_radps * dt_s;
        let half = dtheta.half();
        let chord = twist.v_mps * dt_s * sinc(half);
        let (sin, cos) = (self.theta_rad + half).sin_cos();
        Pose {
            x_m: self.x_m + chord * cos,
            y_m: self.y_m + chord * sin,
            theta_rad: self.theta_rad + dtheta,
        }
    }

    fn rk4(self, twist: Twist<T>, dt_s: T) -> Self {
        // The rate depends on θ only, and θ is linear in time for a constant
        // twist, so k2 = k3 and RK4 reduces to Simpson's rule on (cos θ, sin θ).
        let k1 = twist.pose_rate(self.theta_rad);
        let k2 = twist.pose_rate(self.theta_rad + (twist.omega_radps * dt_s).half());
        let k4 = twist.pose_rate(self.theta_rad + twist.omega_radps * dt_s);
        let w = dt_s / T::from_f32(6.0);
        let four = T::from_f32(4.0);
        Pose {
            x_m: self.x_m + w * (k1.x_mps + four * k2.x_mps + k4.x_mps),
            y_m: self.y_m + w * (k1.y_mps + four * k2.y_mps + k4.y_mps),
            theta_rad: self.theta_rad + twist.omega_radps * dt_s,
        }
    }

    fn euler(self, twist: Twist<T>, dt_s: T) -> Self {
        let k = twist.pose_rate(self.theta_rad);
        Pose {
            x_m: self.x_m + k.x_mps * dt_s,
            y_m: self.y_m + k.y_mps * dt_s,
            theta_rad: self.theta_rad + k.theta_radps * dt_s,
        }
    }
}

#[cfg(all(test, feature = "libm"))]
#[expect(clippy::float_cmp, reason = "these tests check exact results")]
mod tests {
    use super::*;
    use core::f64::consts::{FRAC_PI_2, PI};

    const G: Geometry<f64> = Geometry::<f64>::new(0.05, 0.3);

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn geometry_rejects_bad_values_naming_them() {
        assert_eq!(
            Geometry::<f64>::try_new(0.0, 1.0),
            Err(Error::NonPositive("wheel_radius_m"))
        );
        assert_eq!(
            Geometry::<f32>::try_new(1.0, f32::NAN),
            Err(Error::NonFinite("track_width_m"))
        );
        assert_eq!(
            Geometry::<f32>::try_new(f32::INFINITY, 1.0),
            Err(Error::NonFinite("wheel_radius_m"))
        );
        assert_eq!(
            Geometry::<f64>::try_new(1.0, -2.0),
            Err(Error::NonPositive("track_width_m"))
        );
    }

    #[test]
    #[should_panic(expected = "track_width_m")]
    fn new_panics_naming_the_parameter() {
        let _ = Geometry::<f64>::new(0.05, 0.0);
    }

    #[test]
    fn equal_wheels_go_straight_opposite_wheels_turn_in_place() {
        let t = G.twist(WheelSpeeds::new(10.0, 10.0));
        assert!(close(t.v_mps, 0.5, 1e-15) && t.omega_radps == 0.0);
        let t = G.twist(WheelSpeeds::new(10.0, -10.0));
        assert!(t.v_mps == 0.0 && close(t.omega_radps, 2.0 * 0.5 / 0.3, 1e-12));

        let mut p = Pose::default();
        for _ in 0..100 {
            p = p.step(G.twist(WheelSpeeds::new(4.0, 4.0)), 0.01, Integrator::Euler);
        }
        assert!(close(p.x_m, 0.2, 1e-12) && p.y_m == 0.0 && p.theta_rad == 0.0);

        let mut p = Pose::new(1.0, 2.0, 0.0);
        for _ in 0..100 {
            p = p.step(
                G.twist(WheelSpeeds::new(3.0, -3.0)),
                0.01,
                Integrator::ExactArc,
            );
        }
        assert!(p.x_m == 1.0 && p.y_m == 2.0);
        assert!(close(p.theta_rad, 3.0 * 0.05 * 2.0 / 0.3, 1e-12));
    }

    #[test]
    fn conversions_round_trip() {
        let w = WheelSpeeds::new(7.5, -2.25);
        let back = G.wheel_speeds(G.twist(w));
        assert!(close(back.right_radps, w.right_radps, 1e-12));
        assert!(close(back.left_radps, w.left_radps, 1e-12));
    }

    #[test]
    fn eq8_matches_twist_form() {
        let w = WheelSpeeds::new(3.0, 1.0);
        let r = G.pose_rate(0.3, w);
        let (rr, d) = (0.05, 0.3);
        assert!(close(r.x_mps, rr / 2.0 * libm::cos(0.3) * 4.0, 1e-15));
        assert!(close(r.y_mps, rr / 2.0 * libm::sin(0.3) * 4.0, 1e-15));
        assert!(close(r.theta_radps, rr / d * 2.0, 1e-15));
    }

    #[test]
    fn exact_arc_closes_a_circle_in_one_or_many_steps() {
        let tw = Twist::new(1.0, 1.0); // radius 1, period 2π
        let p0 = Pose::new(0.0, 0.0, 0.0);
        let quarter = p0.step(tw, FRAC_PI_2, Integrator::ExactArc);
        assert!(close(quarter.x_m, 1.0, 1e-15) && close(quarter.y_m, 1.0, 1e-15));
        assert!(close(quarter.theta_rad, FRAC_PI_2, 1e-15));
        let mut p = p0;
        for _ in 0..1000 {
            p = p.step(tw, 2.0 * PI / 1000.0, Integrator::ExactArc);
        }
        assert!(
            close(p.x_m, 0.0, 1e-12) && close(p.y_m, 0.0, 1e-12),
            "{p:?}"
        );
    }

    #[test]
    fn exact_arc_agrees_with_rk4_at_small_dt_and_euler_drifts() {
        let tw = Twist::new(0.8, 1.3);
        let (mut a, mut r, mut e) = (Pose::default(), Pose::default(), Pose::default());
        for _ in 0..1000 {
            a = a.step(tw, 1e-3, Integrator::ExactArc);
            r = r.step(tw, 1e-3, Integrator::Rk4);
            e = e.step(tw, 1e-3, Integrator::Euler);
        }
        let d_rk4 = libm::hypot(a.x_m - r.x_m, a.y_m - r.y_m);
        let d_euler = libm::hypot(a.x_m - e.x_m, a.y_m - e.y_m);
        assert!(d_rk4 < 1e-12, "{d_rk4}");
        assert!(d_euler > 1e-4 && d_euler < 1e-3, "{d_euler}");
        assert!(close(a.theta_rad, r.theta_rad, 1e-12));
    }

    #[test]
    fn tiny_turn_rate_gives_the_straight_line_limit() {
        let p = Pose::new(0.0, 0.0, 0.25).step(Twist::new(2.0, 1e-12), 0.5, Integrator::ExactArc);
        assert!(close(p.x_m, libm::cos(0.25), 1e-12) && close(p.y_m, libm::sin(0.25), 1e-12));
        // Continuity across the series threshold.
        let h = f64::from(1e-3_f32);
        assert!(close(sinc(h * (1.0 - 1e-9)), sinc(h * (1.0 + 1e-9)), 1e-15));
        let hf = 1e-3_f32;
        assert!((sinc(hf * 0.999_9) - sinc(hf * 1.000_1)).abs() <= 2.0 * f32::EPSILON);
    }

    #[test]
    fn heading_stays_wrapped_across_the_seam() {
        let mut p = Pose::new(0.0, 0.0, 3.1);
        for _ in 0..100 {
            p = p.step(Twist::new(0.0, 1.0), 0.01, Integrator::Rk4);
            assert!(p.theta_rad > -PI && p.theta_rad <= PI);
        }
        assert!(close(p.theta_rad, 4.1 - 2.0 * PI, 1e-12));
    }

    #[test]
    fn finite_means_both_components() {
        assert!(Twist::new(1.0, -2.0).is_finite());
        assert!(!Twist::new(f64::NAN, 0.0).is_finite());
        assert!(!Twist::new(0.0, f64::INFINITY).is_finite());
        assert!(!WheelSpeeds::new(0.0, f64::NAN).is_finite());
    }

    #[test]
    fn bad_steps_are_no_ops() {
        let p = Pose::new(1.0, -1.0, 0.5);
        let tw = Twist::new(1.0, 0.2);
        for dt in [0.0, -0.1, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for i in [Integrator::ExactArc, Integrator::Rk4, Integrator::Euler] {
                assert_eq!(p.step(tw, dt, i), p);
            }
        }
        assert_eq!(
            p.step(Twist::new(f64::NAN, 0.0), 0.1, Integrator::ExactArc),
            p
        );
        assert_eq!(
            p.step(Twist::new(0.0, f64::INFINITY), 0.1, Integrator::Rk4),
            p
        );
        let bad = Pose::new(f64::NAN, 0.0, 0.0);
        let stepped = bad.step(tw, 0.1, Integrator::Euler);
        assert!(stepped.x_m.is_nan() && stepped.y_m == 0.0);
        // Overflow is refused too.
        let far = Pose::new(f64::MAX, 0.0, 0.0);
        assert_eq!(
            far.step(Twist::new(f64::MAX, 0.0), 10.0, Integrator::Euler),
            far
        );
    }

    #[test]
    fn works_in_f32() {
        const G32: Geometry<f32> = Geometry::<f32>::new(0.05, 0.3);
        let p = Pose::new(0.0_f32, 0.0, 0.0).step(
            G32.twist(WheelSpeeds::new(10.0, 10.0)),
            1.0,
            Integrator::ExactArc,
        );
        assert!((p.x_m - 0.5).abs() < 1e-6);
    }
}
