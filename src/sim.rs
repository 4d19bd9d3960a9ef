//! The closed-loop go-to-goal harness: robot numbers, the paper's scenario, the on-robot
//! [`Navigator`] and a heap-free [`Simulation`] stepper with its summary metrics.
//!
//! `no_std`, no allocation, generic over `f32`/`f64`. Tests, examples, benchmarks and firmware
//! share it: the [`Navigator`] is everything a real robot runs (pose estimate, arrival logic,
//! controller, saturation); the [`Simulation`] adds the world (plant, motors, disturbances) and
//! the bookkeeping.
//!
//! # One control step
//!
//! At t_k = k·T_c (T_c = [`Robot::control_period_s`]):
//!
//! 1. the sensor reads the true pose with measurement noise ([`Disturbances::measure`]);
//! 2. the [`Navigator`] updates its pose estimate ([`Feedback`]), computes the goal errors of
//!    the estimate, applies the [`Arrival`] latch, asks the [`GoToGoal`] controller for wheel
//!    speeds and saturates them ([`Robot::limits`], [`Robot::saturation`]);
//! 3. the command is held for T_c while the plant runs [`Robot::plant_substeps`] steps of
//!    T_c / substeps: motors ([`Robot::motor`]), process disturbance on the wheel speeds,
//!    kinematics with [`Robot::integrator`].
//!
//! The [`Simulation`] yields one [`Record`] per control step and accumulates a [`Summary`].
//!
//! # Arrival and success
//!
//! The paper's rule tables make the robot turn hard near the goal whenever the angle error is
//! large (row P, column Z of Table II gives the right wheel F), and at the goal the angle
//! error of a noisy measurement is meaningless: a robot that keeps obeying it near the goal
//! jitters or circles. The [`Navigator`] therefore latches **arrived** once the *estimated*
//! distance falls to [`Arrival::stop_radius_m`] and then commands zero on both wheels; it
//! resumes only if the estimate later leaves [`Arrival::resume_radius_m`] (hysteresis: a push
//! moves the robot away, it comes back). Together with the output set S being symmetric about
//! 0 (the fuzzy speeds already fall towards 0 as the distance does), this brings the robot to
//! rest at the goal as in the paper's Fig. 17.
//!
//! Success is judged on the **true** state, never on a measurement: a run has *reached* the
//! goal when the true position has stayed within [`Scenario::tolerance_m`] for
//! [`Scenario::dwell_s`] **and** the robot has been stopped (arrival latched) for as long. The
//! run ends then, or at [`Scenario::max_time_s`].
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
//! # Metrics
//!
//! See [`Summary`]: time to goal (start of the final in-tolerance window), final true
//! error, true path length up to the time to goal, largest |commanded wheel speed| and the
//! control effort ∫(ωr² + ωl²) dt of the commanded speeds (rad²/s).

use core::fmt;

use diffdrive::{
    DisturbanceConfig, Disturbances, Float, Geometry, GoalErrors, Integrator, MotorModel, Motors,
    Pose, Saturation, Sigma, WheelLimits, WheelSpeeds, goal_errors, wrap_angle,
};

/// A rejected configuration value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ConfigError {
    /// `parameter` does not satisfy `requirement`.
    Invalid {
        /// The field or gain, as spelled in the code.
        parameter: &'static str,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// The disturbance configuration was rejected.
    Disturbance(diffdrive::Error),
}

impl ConfigError {
    pub(crate) const fn invalid(parameter: &'static str, requirement: &'static str) -> Self {
        Self::Invalid {
            parameter,
            requirement,
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ConfigError::Invalid {
                parameter,
                requirement,
            } => {
                write!(f, "`{parameter}` must satisfy: {requirement}")
            }
            ConfigError::Disturbance(e) => write!(f, "disturbance: {e}"),
        }
    }
}

impl core::error::Error for ConfigError {}

/// `Ok(())` if `ok`, else the error.
fn check(ok: bool, parameter: &'static str, requirement: &'static str) -> Result<(), ConfigError> {
    if ok {
        Ok(())
    } else {
        Err(ConfigError::invalid(parameter, requirement))
    }
}

/// Finite and > 0.
fn positive<T: Float>(x: T) -> bool {
    x.is_finite() && x > T::ZERO
}

/// Finite and ≥ 0.
fn non_negative<T: Float>(x: T) -> bool {
    x.is_finite() && x >= T::ZERO
}

/// The simulated robot (configuration). The paper gives no numbers; [`ROBOT`] holds ours.
#[derive(Clone, Copy, Debug, PartialEq)]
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

/// A go-to-goal controller: goal errors in, wheel speeds out.
///
/// Called once per control step with the errors of the navigator's pose estimate; the result
/// is saturated by the navigator. Implemented by [`Fuzzy`](crate::controllers::Fuzzy) and by the classical
/// [`baselines`](crate::baselines). Implementations must not panic and should return finite
/// values (a non-finite command is stopped by the saturation).
pub trait GoToGoal<T> {
    /// Wheel speeds for goal errors `errors` of the estimated pose `pose`, with the goal at
    /// (`goal_x_m`, `goal_y_m`).
    fn command(
        &mut self,
        errors: &GoalErrors<T>,
        pose: &Pose<T>,
        goal_x_m: T,
        goal_y_m: T,
    ) -> WheelSpeeds<T>;

    /// Forgets any internal state (called when the navigator latches "arrived"). Default:
    /// nothing.
    fn reset(&mut self) {}
}

impl<T, C: GoToGoal<T> + ?Sized> GoToGoal<T> for &mut C {
    fn command(
        &mut self,
        errors: &GoalErrors<T>,
        pose: &Pose<T>,
        goal_x_m: T,
        goal_y_m: T,
    ) -> WheelSpeeds<T> {
        (**self).command(errors, pose, goal_x_m, goal_y_m)
    }
    fn reset(&mut self) {
        (**self).reset();
    }
}

/// How the navigator turns measurements into the pose it controls on.
#[derive(Clone, Copy, Debug, PartialEq)]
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

/// The arrival latch (see the [module docs](self#arrival-and-success)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arrival<T> {
    /// Latch "arrived" (command zero) once the estimated distance is ≤ this, m.
    pub stop_radius_m: T,
    /// Resume control once the estimated distance is > this, m (≥ `stop_radius_m`).
    pub resume_radius_m: T,
}

/// The navigator's configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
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

/// What the navigator decided in one control step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Decision<T> {
    /// The pose estimate the decision is based on.
    pub estimate: Pose<T>,
    /// Goal errors of the estimate.
    pub errors: GoalErrors<T>,
    /// The saturated wheel-speed command.
    pub command: WheelSpeeds<T>,
    /// Whether the arrival latch is on (the command is then zero).
    pub arrived: bool,
}

/// The on-robot side: pose estimate, arrival latch, controller and saturation (state).
///
/// Firmware runs this with real measurements; the [`Simulation`] runs it against the plant.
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

impl<T: Float, C: GoToGoal<T>> Navigator<T, C> {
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

    /// One control step: the decision for the pose `measured` now and the goal
    /// (`goal_x_m`, `goal_y_m`). Call once per control period. Never panics.
    pub fn update(&mut self, measured: Pose<T>, goal_x_m: T, goal_y_m: T) -> Decision<T> {
        let estimate = self.estimate(measured);
        let errors = goal_errors(estimate, goal_x_m, goal_y_m);
        let a = self.config.arrival;
        self.arrived = if self.arrived {
            errors.distance_m <= a.resume_radius_m
        } else {
            errors.distance_m <= a.stop_radius_m
        };
        let command = if self.arrived {
            self.controller.reset();
            WheelSpeeds::ZERO
        } else {
            let raw = self
                .controller
                .command(&errors, &estimate, goal_x_m, goal_y_m);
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

/// One control step of a [`Simulation`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Record<T> {
    /// Control step index k.
    pub step: u32,
    /// Time t_k = k·T_c, s.
    pub time_s: T,
    /// The true pose at t_k.
    pub pose: Pose<T>,
    /// Goal errors of the true pose.
    pub true_errors: GoalErrors<T>,
    /// The measured pose at t_k.
    pub measured: Pose<T>,
    /// The navigator's decision (its estimate, the errors it saw, the command).
    pub decision: Decision<T>,
    /// Mean actual wheel speeds over [t_k, t_k + T_c) (motors plus process disturbance); at the
    /// last record, the speeds at t_k.
    pub wheels: WheelSpeeds<T>,
}

/// The metrics of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary<T> {
    /// The true position stayed within the tolerance for the dwell time, with the robot at
    /// rest (arrival latched) as long.
    pub reached: bool,
    /// Start of the final in-tolerance window (true position), s; `None` if never reached.
    pub time_to_goal_s: Option<T>,
    /// True distance to the goal at the end, m.
    pub final_error_m: T,
    /// True path length up to the time to goal (to the end if not reached), m.
    pub path_length_m: T,
    /// Largest |commanded wheel speed|, rad/s.
    pub max_wheel_radps: T,
    /// ∫(ωr² + ωl²) dt of the commanded wheel speeds over the run, rad²/s.
    pub control_effort: T,
    /// Total |heading change| of the true pose over the run (control-step increments), rad.
    pub turned_rad: T,
    /// Simulated time, s.
    pub duration_s: T,
    /// Control steps taken.
    pub steps: u32,
    /// The last command.
    pub final_command: WheelSpeeds<T>,
    /// The actual wheel speeds at the end (noise included).
    pub final_wheels: WheelSpeeds<T>,
}

/// The closed-loop simulation (state); an [`Iterator`] over [`Record`]s.
#[derive(Clone, Debug)]
pub struct Simulation<T, C, const P: usize = 0> {
    robot: Robot<T>,
    scenario: Scenario<T, P>,
    navigator: Navigator<T, C>,
    disturbances: Disturbances<T, P>,
    motors: Motors<T>,
    pose: Pose<T>,
    plant_dt_s: T,
    substeps: T,
    step: u32,
    done: bool,
    in_tolerance_since: Option<(T, T)>,
    arrived_since: Option<T>,
    summary: Summary<T>,
}

impl<T: Float, C: GoToGoal<T>, const P: usize> Simulation<T, C, P> {
    /// A simulation of `robot` doing `scenario`, navigating with `navigator` around
    /// `controller`.
    ///
    /// # Errors
    /// A [`ConfigError`] naming the bad value.
    pub fn try_new(
        robot: Robot<T>,
        scenario: Scenario<T, P>,
        navigator: NavigatorConfig<T>,
        controller: C,
    ) -> Result<Self, ConfigError> {
        scenario.validate()?;
        let navigator = Navigator::new(robot, navigator, controller)?;
        let disturbances = Disturbances::try_new(scenario.disturbance, scenario.seed)
            .map_err(ConfigError::Disturbance)?;
        let max_steps = scenario.max_time_s / robot.control_period_s;
        check(
            max_steps <= T::from_i32(i32::MAX),
            "max_time_s",
            "at most 2³¹ − 1 control periods",
        )?;
        let e = goal_errors(scenario.start, scenario.goal_x_m, scenario.goal_y_m);
        Ok(Self {
            robot,
            scenario,
            navigator,
            disturbances,
            motors: Motors::new(robot.motor),
            pose: scenario.start,
            plant_dt_s: robot.plant_dt_s(),
            substeps: T::from_i32(i32::try_from(robot.plant_substeps).unwrap_or(1)),
            step: 0,
            done: false,
            in_tolerance_since: None,
            arrived_since: None,
            summary: Summary {
                reached: false,
                time_to_goal_s: None,
                final_error_m: e.distance_m,
                path_length_m: T::ZERO,
                max_wheel_radps: T::ZERO,
                control_effort: T::ZERO,
                turned_rad: T::ZERO,
                duration_s: T::ZERO,
                steps: 0,
                final_command: WheelSpeeds::ZERO,
                final_wheels: WheelSpeeds::ZERO,
            },
        })
    }

    /// The robot.
    pub fn robot(&self) -> &Robot<T> {
        &self.robot
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario<T, P> {
        &self.scenario
    }

    /// The navigator.
    pub fn navigator(&self) -> &Navigator<T, C> {
        &self.navigator
    }

    /// The metrics so far (final once [`step`](Self::step) has returned `None`).
    pub fn summary(&self) -> Summary<T> {
        self.summary
    }

    /// Whether the run has ended.
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// Runs to the end, calling `on_record` for each control step; returns the summary.
    pub fn run(mut self, mut on_record: impl FnMut(&Record<T>)) -> Summary<T> {
        while let Some(r) = self.step() {
            on_record(&r);
        }
        self.summary
    }

    /// One control step: measure, decide, then (unless the run ends here) hold the command
    /// over one control period of plant steps. Returns the step's record, or `None` once the
    /// run has ended (reached, or out of time). Never panics.
    pub fn step(&mut self) -> Option<Record<T>> {
        if self.done {
            return None;
        }
        let sc = self.scenario;
        let tc = self.robot.control_period_s;
        let t = T::from_i32(i32::try_from(self.step).unwrap_or(i32::MAX)) * tc;
        let true_errors = goal_errors(self.pose, sc.goal_x_m, sc.goal_y_m);
        let s = &mut self.summary;
        s.final_error_m = true_errors.distance_m;
        s.duration_s = t;
        s.steps = self.step;
        if true_errors.distance_m <= sc.tolerance_m {
            if self.in_tolerance_since.is_none() {
                self.in_tolerance_since = Some((t, s.path_length_m));
            }
        } else {
            self.in_tolerance_since = None;
        }

        let measured = self.disturbances.measure(self.pose, tc);
        let decision = self.navigator.update(measured, sc.goal_x_m, sc.goal_y_m);
        if decision.arrived {
            if self.arrived_since.is_none() {
                self.arrived_since = Some(t);
            }
        } else {
            self.arrived_since = None;
        }
        let dwelt = |since: Option<T>| since.is_some_and(|t0| t - t0 >= sc.dwell_s);
        let settled = dwelt(self.in_tolerance_since.map(|(t0, _)| t0)) && dwelt(self.arrived_since);
        let command = decision.command;
        let mut record = Record {
            step: self.step,
            time_s: t,
            pose: self.pose,
            true_errors,
            measured,
            decision,
            wheels: self.motors.speeds(),
        };
        let s = &mut self.summary;
        s.final_command = command;
        if settled || t >= sc.max_time_s {
            self.done = true;
            s.reached = settled;
            if let Some((t0, path)) = self.in_tolerance_since.filter(|_| settled) {
                s.time_to_goal_s = Some(t0);
                s.path_length_m = path;
            }
            s.final_wheels = self.motors.speeds();
            return Some(record);
        }

        // Hold the command over one control period.
        let start = self.pose;
        let (mut sum_r, mut sum_l) = (T::ZERO, T::ZERO);
        let mut wheels = self.motors.speeds();
        for _ in 0..self.robot.plant_substeps {
            let d = self.disturbances.process(self.plant_dt_s);
            wheels = d.apply_to_wheels(self.motors.step(command, self.plant_dt_s));
            sum_r = sum_r + wheels.right_radps;
            sum_l = sum_l + wheels.left_radps;
            let twist = self.robot.geometry.twist(wheels);
            self.pose = d.apply_to_pose(self.pose.step(
                twist,
                self.plant_dt_s,
                self.robot.integrator,
            ));
        }
        record.wheels = WheelSpeeds::new(sum_r / self.substeps, sum_l / self.substeps);
        let s = &mut self.summary;
        s.final_wheels = wheels;
        s.path_length_m =
            s.path_length_m + (self.pose.x_m - start.x_m).hypot(self.pose.y_m - start.y_m);
        s.turned_rad = s.turned_rad + wrap_angle(self.pose.theta_rad - start.theta_rad).abs();
        let (r, l) = (command.right_radps, command.left_radps);
        s.max_wheel_radps = s.max_wheel_radps.max_of(r.abs()).max_of(l.abs());
        s.control_effort = s.control_effort + (r * r + l * l) * tc;
        self.step = self.step.saturating_add(1);
        Some(record)
    }
}

impl<T: Float, C: GoToGoal<T>, const P: usize> Iterator for Simulation<T, C, P> {
    type Item = Record<T>;
    fn next(&mut self) -> Option<Record<T>> {
        self.step()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controllers::{Fuzzy, PAPER, PAPER_F32};

    #[test]
    fn case_a_in_both_float_types() {
        let a = Simulation::try_new(
            ROBOT,
            Scenario::paper_case_a(),
            NavigatorConfig::default(),
            Fuzzy::new(PAPER),
        )
        .unwrap()
        .run(|_| {});
        assert!(a.reached, "{a:?}");
        let b = Simulation::try_new(
            ROBOT_F32,
            Scenario::paper_case_a(),
            NavigatorConfig::default(),
            Fuzzy::new(PAPER_F32),
        )
        .unwrap()
        .run(|_| {});
        assert!(b.reached, "{b:?}");
        let dt = a.time_to_goal_s.unwrap() - f64::from(b.time_to_goal_s.unwrap());
        assert!(dt.abs() < 0.05, "{a:?} {b:?}");
    }

    #[test]
    fn bad_configs_name_the_parameter() {
        let mut robot = ROBOT;
        robot.plant_substeps = 0;
        let e = Simulation::try_new(
            robot,
            Scenario::paper_case_a(),
            NavigatorConfig::default(),
            Fuzzy::new(PAPER),
        );
        assert!(matches!(
            e.err(),
            Some(ConfigError::Invalid {
                parameter: "plant_substeps",
                ..
            })
        ));
        let mut sc = Scenario::paper_case_a();
        sc.goal_x_m = f64::NAN;
        let e = Simulation::try_new(ROBOT, sc, NavigatorConfig::default(), Fuzzy::new(PAPER));
        assert!(matches!(
            e.err(),
            Some(ConfigError::Invalid {
                parameter: "goal_x_m",
                ..
            })
        ));
        let mut nav = NavigatorConfig::<f64>::default();
        nav.arrival.resume_radius_m = 0.0;
        let e = Simulation::try_new(ROBOT, Scenario::paper_case_a(), nav, Fuzzy::new(PAPER));
        assert!(matches!(
            e.err(),
            Some(ConfigError::Invalid {
                parameter: "resume_radius_m",
                ..
            })
        ));
    }
}
