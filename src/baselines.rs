//! Classical [`Controller`]s to compare the fuzzy ones with, through the same [`Navigator`]
//! and simulation harness ([`sim`](crate::sim), [`tracking`](crate::tracking)):
//!
//! - go-to-goal: proportional **move-to-point** and **move-to-pose** (Corke, *Robotics,
//!   Vision and Control*, §4.1.1; Siegwart & Nourbakhsh, *Autonomous Mobile Robots*, §3.6.2);
//! - trajectory tracking: **Kanayama** et al. (1990) and the **linear** (Samson-type) law of
//!   Klančar et al., *Wheeled Mobile Robotics* (2017), example 3.9.
//!
//! Each is written for the differential drive: it computes a body twist (v, ω) and turns it
//! into wheel speeds with the robot's [`Geometry`]; the [`Navigator`] saturates them (our
//! [`ROBOT`] with [`Saturation::TurnPriority`]: turning first, forward speed gets what is
//! left).
//!
//! [`Navigator`]: crate::navigator::Navigator
//! [`ROBOT`]: crate::scenario::ROBOT
//! [`Saturation::TurnPriority`]: diffdrive::Saturation::TurnPriority

use diffdrive::{
    Float, Geometry, GoalErrors, Pose, TrackingErrors, Twist, WheelSpeeds, wrap_angle,
};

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

/// `x` if it is finite and > 0, else [`ConfigError::Invalid`] naming `name`.
fn gain<T: Float>(x: T, name: &'static str) -> Result<T, ConfigError> {
    if x.is_finite() && x > T::ZERO {
        Ok(x)
    } else {
        Err(ConfigError::invalid(name, "finite and > 0"))
    }
}

/// Kanayama et al., *A stable tracking control method for an autonomous mobile robot* (ICRA
/// 1990): with the [`TrackingErrors`] (e_x, e_y, e_θ) and the reference's twist (v_r, ω_r),
///
/// v = v_r cos e_θ + K_x e_x,  ω = ω_r + v_r (K_y e_y + K_θ sin e_θ).
///
/// Stable for K_x, K_y, K_θ > 0 and v_r > 0; the lateral loop (e_y, e_θ) linearised about
/// the reference is s² + v_r K_θ s + v_r² K_y, critically damped for K_θ = 2√K_y at any
/// reference speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kanayama<T> {
    geometry: Geometry<T>,
    k_x: T,
    k_y: T,
    k_theta: T,
}

impl<T: Float> Kanayama<T> {
    /// Gains `k_x` (1/s), `k_y` (1/m²) and `k_theta` (1/m) for a robot of `geometry`.
    ///
    /// # Errors
    /// [`ConfigError::Invalid`] naming the first gain that is not finite and > 0.
    pub fn try_new(geometry: Geometry<T>, k_x: T, k_y: T, k_theta: T) -> Result<Self, ConfigError> {
        Ok(Self {
            geometry,
            k_x: gain(k_x, "k_x")?,
            k_y: gain(k_y, "k_y")?,
            k_theta: gain(k_theta, "k_theta")?,
        })
    }

    /// The paper's gains, K_x = 10 /s, K_y = 6.4·10⁻³ /cm² = 64 /m², K_θ = 0.16 /cm = 16 /m
    /// (critically damped: 16 = 2√64).
    pub fn published(geometry: Geometry<T>) -> Self {
        Self {
            geometry,
            k_x: T::from_f32(10.0),
            k_y: T::from_f32(64.0),
            k_theta: T::from_f32(16.0),
        }
    }

    /// A soft set, K_x = 1 /s, K_y = 4 /m², K_θ = 4 /m (also critically damped): slower
    /// transients, less of the measurement noise in the command.
    pub fn soft(geometry: Geometry<T>) -> Self {
        Self {
            geometry,
            k_x: T::ONE,
            k_y: T::from_f32(4.0),
            k_theta: T::from_f32(4.0),
        }
    }

    /// K_x = 0.913 /s, K_y = 5.49 /m², K_θ = 3.42 /m: what the tuner finds on the tracking
    /// cost from the soft set (`fuzzydrive_tune::track::Track`, the fuzzy tracker's cost and
    /// budget; README, "Trajectory tracking"), the default of the comparisons. Under-damped
    /// (K_θ = 1.46√K_y): it trades some overshoot from an offset for less measurement noise
    /// in the command.
    pub fn tuned(geometry: Geometry<T>) -> Self {
        Self {
            geometry,
            k_x: T::from_i32(913) / T::from_i32(1000),
            k_y: T::from_i32(549) / T::from_i32(100),
            k_theta: T::from_i32(342) / T::from_i32(100),
        }
    }

    /// The gains (K_x, K_y, K_θ).
    pub fn gains(&self) -> [T; 3] {
        [self.k_x, self.k_y, self.k_theta]
    }
}

impl<T: Float> Controller<T, TrackingErrors<T>> for Kanayama<T> {
    fn command(&mut self, e: &TrackingErrors<T>, _: &Pose<T>) -> WheelSpeeds<T> {
        let r = e.reference.twist;
        let twist = Twist::new(
            r.v_mps * e.e_theta_rad.cos() + self.k_x * e.e_x_m,
            r.omega_radps + r.v_mps * (self.k_y * e.e_y_m + self.k_theta * e.e_theta_rad.sin()),
        );
        self.geometry.wheel_speeds(twist)
    }
}

/// The linear tracking law of Klančar et al., *Wheeled Mobile Robotics* (2017), example 3.9
/// (a Samson-type law from the linearised error dynamics):
///
/// v = v_r cos e_θ + k_x e_x,  ω = ω_r + k_y e_y + k_θ e_θ,
///
/// with k_x = k_θ = 2ζ√(ω_r² + g v_r²) and k_y = g v_r, recomputed every step from the
/// reference's twist. The book's ζ = 0.9 and g = 85 /m² are in SI units, as ours: no rescaling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearTracker<T> {
    geometry: Geometry<T>,
    zeta: T,
    g: T,
}

impl<T: Float> LinearTracker<T> {
    /// Damping `zeta` and gain `g` (1/m²) for a robot of `geometry`.
    ///
    /// # Errors
    /// [`ConfigError::Invalid`] naming `zeta` or `g` unless both are finite and > 0.
    pub fn try_new(geometry: Geometry<T>, zeta: T, g: T) -> Result<Self, ConfigError> {
        Ok(Self {
            geometry,
            zeta: gain(zeta, "zeta")?,
            g: gain(g, "g")?,
        })
    }

    /// The book's ζ = 0.9, g = 85 /m².
    pub fn klancar(geometry: Geometry<T>) -> Self {
        Self {
            geometry,
            zeta: T::from_i32(9) / T::from_i32(10),
            g: T::from_f32(85.0),
        }
    }

    /// ζ = 0.466, g = 5.66 /m²: what the tuner finds on the tracking cost
    /// (`fuzzydrive_tune::track::Track`, from the book's values, with the fuzzy tracker's
    /// budget; README, "Trajectory tracking"), the default of the comparisons. The book's
    /// g = 85 asks for turns far beyond our robot's wheel limit from an offset start, and the
    /// saturated robot loses the reference.
    pub fn tuned(geometry: Geometry<T>) -> Self {
        Self {
            geometry,
            zeta: T::from_i32(466) / T::from_i32(1000),
            g: T::from_i32(566) / T::from_i32(100),
        }
    }

    /// The parameters (ζ, g).
    pub fn gains(&self) -> [T; 2] {
        [self.zeta, self.g]
    }
}

impl<T: Float> Controller<T, TrackingErrors<T>> for LinearTracker<T> {
    fn command(&mut self, e: &TrackingErrors<T>, _: &Pose<T>) -> WheelSpeeds<T> {
        let r = e.reference.twist;
        let (v_r, w_r) = (r.v_mps, r.omega_radps);
        let k = T::TWO * self.zeta * (w_r * w_r + self.g * v_r * v_r).sqrt();
        let twist = Twist::new(
            v_r * e.e_theta_rad.cos() + k * e.e_x_m,
            w_r + self.g * v_r * e.e_y_m + k * e.e_theta_rad,
        );
        self.geometry.wheel_speeds(twist)
    }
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

    #[test]
    #[expect(clippy::float_cmp, reason = "the presets are exact constants")]
    fn trackers_follow_the_feed_forward_and_correct_towards_the_reference() {
        use diffdrive::Reference;
        let g = ROBOT.geometry;
        let twist = Twist::new(0.5, 0.2);
        let on = TrackingErrors {
            reference: Reference {
                pose: Pose::default(),
                twist,
            },
            ..TrackingErrors::default()
        };
        let left = TrackingErrors { e_y_m: 0.1, ..on };
        let ahead = TrackingErrors { e_x_m: 0.1, ..on };
        let ff = g.wheel_speeds(twist);
        let mut k = Kanayama::published(g);
        let mut l = LinearTracker::klancar(g);
        for c in [
            &mut k as &mut dyn Controller<f64, TrackingErrors<f64>>,
            &mut l,
        ] {
            let w = c.command(&on, &Pose::default());
            assert!((w.right_radps - ff.right_radps).abs() < 1e-12, "{w:?}");
            assert!((w.left_radps - ff.left_radps).abs() < 1e-12, "{w:?}");
            // The reference to the left: turn left more; ahead: faster.
            let w = c.command(&left, &Pose::default());
            assert!(w.right_radps - w.left_radps > ff.right_radps - ff.left_radps);
            let w = c.command(&ahead, &Pose::default());
            assert!(w.right_radps + w.left_radps > ff.right_radps + ff.left_radps);
        }
        let name = |r: Result<Kanayama<f64>, ConfigError>| r.err().map(|e| e.parameter());
        assert_eq!(name(Kanayama::try_new(g, 1.0, 0.0, 1.0)), Some("k_y"));
        assert_eq!(name(Kanayama::try_new(g, f64::NAN, 1.0, 1.0)), Some("k_x"));
        assert_eq!(name(Kanayama::try_new(g, 1.0, 1.0, -1.0)), Some("k_theta"));
        assert_eq!(
            LinearTracker::try_new(g, 0.9, f64::INFINITY)
                .err()
                .map(|e| e.parameter()),
            Some("g")
        );
        assert_eq!(Kanayama::published(g).gains(), [10.0, 64.0, 16.0]);
        assert_eq!(LinearTracker::<f64>::klancar(g).gains(), [0.9, 85.0]);
    }
}
