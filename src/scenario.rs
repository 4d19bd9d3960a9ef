//! The robot and the task: our robot's numbers ([`ROBOT`]), the paper's go-to-goal scenario
//! (case A without, case B with disturbances) and the default disturbance of case B.
//!
//! All of it is configuration: plain values, validated where they are used
//! ([`Navigator::new`](crate::navigator::Navigator::new),
//! [`Simulation::try_new`](crate::sim::Simulation::try_new)).

use diffdrive::{
    DisturbanceConfig, Float, Geometry, Integrator, MotorModel, Pose, Saturation, Sigma,
    WheelLimits,
};

use crate::error::{ConfigError, check, non_negative, positive};
use crate::navigator::Goal;

/// The robot (configuration): what the [`Navigator`](crate::navigator::Navigator) knows of it
/// and what the [`Simulation`](crate::sim::Simulation)'s plant is. The paper gives no
/// numbers; [`ROBOT`] holds ours.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(bound(
        deserialize = "T: serde::Deserialize<'de>, Geometry<T>: serde::Deserialize<'de>, \
        WheelLimits<T>: serde::Deserialize<'de>, MotorModel<T>: serde::Deserialize<'de>"
    ))
)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Robot<T> {
    /// Wheel radius and track width.
    pub geometry: Geometry<T>,
    /// Wheel-speed limit.
    pub limits: WheelLimits<T>,
    /// How a too-fast command is brought within the limit.
    pub saturation: Saturation,
    /// Motor lag and acceleration limit of both wheels.
    pub motor: MotorModel<T>,
    /// How the plant integrates the pose.
    pub integrator: Integrator,
    /// Control period T_c, s: the controller runs at 1/T_c.
    pub control_period_s: T,
    /// Plant steps per control period (≥ 1): the plant step is T_c / substeps.
    pub plant_substeps: u32,
}

macro_rules! robot {
    ($t:ty) => {
        Robot::<$t> {
            geometry: Geometry::<$t>::new(0.1, 0.5),
            limits: WheelLimits::<$t>::new(10.0),
            saturation: Saturation::TurnPriority,
            motor: MotorModel::<$t>::new(0.05, 20.0),
            integrator: Integrator::ExactArc,
            control_period_s: 0.01,
            plant_substeps: 10,
        }
    };
}

/// Our robot for the paper's scenario (`f64`):
///
/// | | |
/// |---|---|
/// | wheel radius r | 0.1 m |
/// | track width d | 0.5 m |
/// | wheel speed limit | 10 rad/s (1 m/s rim speed) |
/// | saturation | [`Saturation::TurnPriority`] (the fuzzy outputs never reach the limit: F alone is 8.67 rad/s) |
/// | motors | first-order lag τ = 50 ms, acceleration ≤ 20 rad/s² |
/// | controller | 100 Hz (T_c = 10 ms) |
/// | plant | 1 ms steps, exact arc |
///
/// At 8.67 rad/s both wheels move the robot at 0.87 m/s; the fastest fuzzy turn far from the
/// goal (right F, left M) is 0.73 rad/s on a 0.93 m radius.
pub const ROBOT: Robot<f64> = robot!(f64);

/// [`ROBOT`] in `f32`.
pub const ROBOT_F32: Robot<f32> = robot!(f32);

/// [`ROBOT`] in Q16.16 fixed point (feature `fixed`), each value the nearest
/// [`Q16`](fuzzy_core::Q16): for a navigator that runs in integer arithmetic end to end. The
/// simulated plant takes one step per control period (below).
#[cfg(feature = "fixed")]
pub const ROBOT_Q16: Robot<fuzzy_core::Q16> = {
    use fuzzy_core::Q16;
    Robot {
        geometry: Geometry::<Q16>::new(Q16::from_f64(0.1), Q16::from_f64(0.5)),
        limits: WheelLimits::<Q16>::new(Q16::from_f64(10.0)),
        saturation: ROBOT.saturation,
        motor: MotorModel::<Q16>::new(Q16::from_f64(0.05), Q16::from_f64(20.0)),
        integrator: ROBOT.integrator,
        control_period_s: Q16::from_f64(0.01),
        // One plant step per control period: steps of 1 ms move the pose by some 60 steps of
        // 2⁻¹⁶ and turn it by some 50, and rounding each of them drifts the Q16 plant away
        // from the `f64` one (case A 1.2 s early at 10 substeps; 0.06 s at 1). The exact arc
        // and the exact motor lag make one step per period as accurate for the model.
        plant_substeps: 1,
    }
};

impl<T: Float> Robot<T> {
    /// The plant step T_c / substeps, s.
    pub fn plant_dt_s(&self) -> T {
        self.control_period_s / T::from_i32(i32::try_from(self.plant_substeps).unwrap_or(1))
    }

    /// Checks the timing (the other fields are validated by their own constructors).
    ///
    /// # Errors
    /// [`ConfigError::Invalid`] naming `control_period_s` or `plant_substeps`.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check(
            positive(self.control_period_s),
            "control_period_s",
            "finite and > 0",
        )?;
        check(
            self.plant_substeps >= 1 && self.plant_substeps <= 1_000_000,
            "plant_substeps",
            "in 1..=1000000",
        )
    }
}

/// The default disturbance of case B, as continuous intensities:
///
/// | channel | intensity | per 10 ms sample |
/// |---|---|---|
/// | each wheel speed (process) | 0.05 rad/√s | σ 0.5 rad/s |
/// | x, y measured (measurement) | 0.005 m·√s | σ 0.05 m |
/// | θ measured (measurement) | 0.002 rad·√s | σ 0.02 rad |
///
/// Per-sample σ = intensity / √(sample period): the wheel noise is drawn every plant step
/// (1 ms: σ 1.58 rad/s per sample, the same integrated disturbance as 0.5 rad/s held over
/// 10 ms), the measurement noise every control step. Changing either period leaves the
/// disturbance's power unchanged.
pub fn case_b_disturbance<T: Float>() -> DisturbanceConfig<T> {
    case_b_disturbance_scaled(T::ONE)
}

/// [`case_b_disturbance`] with every σ multiplied by `scale` (0: none).
pub fn case_b_disturbance_scaled<T: Float>(scale: T) -> DisturbanceConfig<T> {
    let mut d = DisturbanceConfig::none();
    let c = |x: f32| Sigma::Intensity(T::from_f32(x) * scale);
    d.wheel_noise = c(0.05);
    d.measurement_noise.x = c(0.005);
    d.measurement_noise.y = c(0.005);
    d.measurement_noise.theta = c(0.002);
    d
}

/// One go-to-goal task and how it is judged (configuration).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Scenario<T, const P: usize = 0> {
    /// Start pose (true).
    pub start: Pose<T>,
    /// Goal x, m.
    pub goal_x_m: T,
    /// Goal y, m.
    pub goal_y_m: T,
    /// Disturbances (none for case A).
    pub disturbance: DisturbanceConfig<T, P>,
    /// Seed of the disturbances.
    pub seed: u64,
    /// Success radius around the goal, judged on the true position, m.
    pub tolerance_m: T,
    /// How long the robot must stay within the tolerance, and at rest, s.
    pub dwell_s: T,
    /// Time limit, s.
    pub max_time_s: T,
}

impl<T: Float> Scenario<T> {
    /// The paper's Section IV, case A: from (0, 0), heading 0, to (20 m, 15 m), no disturbance;
    /// tolerance 0.1 m, dwell 1 s, at most 120 s.
    pub fn paper_case_a() -> Self {
        Self {
            start: Pose::new(T::ZERO, T::ZERO, T::ZERO),
            goal_x_m: T::from_f32(20.0),
            goal_y_m: T::from_f32(15.0),
            disturbance: DisturbanceConfig::none(),
            seed: 0,
            tolerance_m: T::from_f32(0.1),
            dwell_s: T::ONE,
            max_time_s: T::from_f32(120.0),
        }
    }

    /// Case B: case A with [`case_b_disturbance`] and `seed`.
    pub fn paper_case_b(seed: u64) -> Self {
        Self {
            disturbance: case_b_disturbance(),
            seed,
            ..Self::paper_case_a()
        }
    }
}

/// The number of goals close by of [`Scenario::near_goal`].
pub const NEAR_GOALS: usize = 128;

/// SplitMix64 (Steele, Lea and Flood 2014): the next uniform number in [0, 1) of `state`.
#[cfg(feature = "libm")]
fn splitmix(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

#[cfg(feature = "libm")]
impl Scenario<f64> {
    /// Goal close by number `i` (of [`NEAR_GOALS`], wrapping past it): from (0, 0), the goal
    /// 0.2, 0.5, 1 or 2 m away in one of 8 directions (every 45°, from −135° to 180°), the
    /// robot heading 0, 90°, −90° or 180°; no disturbance, at most 30 s. A controller whose
    /// wheels never turn backwards circles the goals abeam.
    pub fn near_goal(i: usize) -> Self {
        use core::f64::consts::PI;
        let i = i % NEAR_GOALS;
        let d = [0.2, 0.5, 1.0, 2.0][i / 32];
        let phi = -PI + PI / 4.0 * f64::from(((i / 4) % 8) as u8 + 1);
        let theta = [0.0, PI / 2.0, -PI / 2.0, PI][i % 4];
        Self {
            start: Pose::new(0.0, 0.0, theta),
            goal_x_m: d * Float::cos(phi),
            goal_y_m: d * Float::sin(phi),
            max_time_s: 30.0,
            ..Self::paper_case_a()
        }
    }

    /// A random start and goal, from `seed` alone: the start in [−10, 10]² m with a heading
    /// uniform in (−π, π], the goal 5 to 30 m away in a uniform direction; case B's
    /// disturbance with `seed`, at most 120 s.
    pub fn random(seed: u64) -> Self {
        use core::f64::consts::PI;
        let mut st = seed ^ 0x5eed_0f5a_f7a1_1e55;
        let mut u = || splitmix(&mut st);
        let (x, y) = (20.0 * u() - 10.0, 20.0 * u() - 10.0);
        let theta = PI - 2.0 * PI * u();
        let (d, phi) = (5.0 + 25.0 * u(), PI - 2.0 * PI * u());
        Self {
            start: Pose::new(x, y, theta),
            goal_x_m: x + d * Float::cos(phi),
            goal_y_m: y + d * Float::sin(phi),
            ..Self::paper_case_b(seed)
        }
    }
}

impl<T: Float, const P: usize> Scenario<T, P> {
    /// The same scenario with `disturbance` (which may have another number of pushes).
    pub fn with_disturbance<const Q: usize>(
        self,
        disturbance: DisturbanceConfig<T, Q>,
    ) -> Scenario<T, Q> {
        Scenario {
            start: self.start,
            goal_x_m: self.goal_x_m,
            goal_y_m: self.goal_y_m,
            disturbance,
            seed: self.seed,
            tolerance_m: self.tolerance_m,
            dwell_s: self.dwell_s,
            max_time_s: self.max_time_s,
        }
    }

    /// The goal, as the navigator's [`Target`](crate::navigator::Target).
    pub const fn goal(&self) -> Goal<T> {
        Goal::new(self.goal_x_m, self.goal_y_m)
    }

    /// Length of the straight line from the start to the goal, m.
    pub fn straight_line_m(&self) -> T {
        (self.goal_x_m - self.start.x_m).hypot(self.goal_y_m - self.start.y_m)
    }

    /// Checks every value.
    ///
    /// # Errors
    /// [`ConfigError`] naming the field.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check(self.start.is_finite(), "start", "finite")?;
        check(self.goal_x_m.is_finite(), "goal_x_m", "finite")?;
        check(self.goal_y_m.is_finite(), "goal_y_m", "finite")?;
        check(
            non_negative(self.tolerance_m),
            "tolerance_m",
            "finite and ≥ 0",
        )?;
        check(non_negative(self.dwell_s), "dwell_s", "finite and ≥ 0")?;
        check(positive(self.max_time_s), "max_time_s", "finite and > 0")?;
        self.disturbance
            .validate()
            .map_err(ConfigError::Disturbance)
    }
}
