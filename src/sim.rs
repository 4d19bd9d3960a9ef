//! The closed loop: a heap-free [`Simulation`] of the plant around the on-robot
//! [`Navigator`], its [`Record`]s and the [`Summary`] of a run.
//!
//! `no_std`, no allocation, generic over `f32`/`f64`. Tests, examples, benchmarks and firmware
//! share it: the [`Navigator`] is everything a real robot runs; the [`Simulation`] adds the
//! world (plant, motors, disturbances) of a [`Scenario`] and judges the run on the true state.
//!
//! # One control step
//!
//! At t_k = k·T_c (T_c = [`Robot::control_period_s`]):
//!
//! 1. the sensor reads the true pose with measurement noise ([`Disturbances::measure`]);
//! 2. the [`Navigator`] decides for the scenario's [`Goal`](crate::navigator::Goal)
//!    ([one control step](crate::navigator#one-control-step) of the navigator);
//! 3. the command is held for T_c while the plant runs [`Robot::plant_substeps`] steps of
//!    T_c / substeps: motors ([`Robot::motor`]), process disturbance on the wheel speeds,
//!    kinematics with [`Robot::integrator`].
//!
//! The [`Simulation`] yields one [`Record`] per control step and accumulates a [`Summary`].
//!
//! # Success
//!
//! Success is judged on the **true** state, never on a measurement: a run has *reached* the
//! goal when the true position has stayed within [`Scenario::tolerance_m`] for
//! [`Scenario::dwell_s`] **and** the robot has been stopped (the navigator's
//! [arrival latch](crate::navigator#arrival) on) for as long. The run ends then, or at
//! [`Scenario::max_time_s`].
//!
//! # Metrics
//!
//! See [`Summary`]: time to goal (start of the final in-tolerance window), final true
//! error, true path length up to the time to goal, largest |commanded wheel speed| and the
//! control effort ∫(ωr² + ωl²) dt of the commanded speeds (rad²/s).

use diffdrive::{Disturbances, Float, GoalErrors, Motors, Pose, WheelSpeeds, wrap_angle};

use crate::error::{ConfigError, check, clock_reaches};
use crate::navigator::{Controller, Decision, Fault, Navigator, NavigatorConfig, Target};
use crate::scenario::{Robot, Scenario};

/// One control step of a [`Simulation`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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

/// The metrics of a run (see the [module docs](self#metrics)).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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
    /// Total variation of the commanded wheel speeds, Σ(|Δωr| + |Δωl|) over the control steps
    /// (from rest: the first command counts in full), rad/s: how smooth the command is.
    pub command_variation: T,
    /// The time-optimal lower bound on the time to goal at the robot's wheel limit: the pure
    /// turn to face the goal plus the straight run at full speed, |α₀|/ω_max + (ρ₀ − tolerance)/v_max
    /// (0 if the start is within tolerance), s. No controller can do better; the motor lag and
    /// acceleration limit make the true limit somewhat later.
    pub time_lower_bound_s: T,
    /// Simulated time, s.
    pub duration_s: T,
    /// Control steps taken.
    pub steps: u32,
    /// The last command.
    pub final_command: WheelSpeeds<T>,
    /// The actual wheel speeds at the end (noise included).
    pub final_wheels: WheelSpeeds<T>,
    /// The first fault the navigator latched ([faults](crate::navigator#faults)); the robot
    /// stopped there.
    pub fault: Option<Fault>,
}

/// The closed-loop simulation (state); an [`Iterator`] over [`Record`]s.
#[derive(Clone, Debug)]
pub struct Simulation<T, C, const P: usize = 0> {
    robot: Robot<T>,
    scenario: Scenario<T, P>,
    navigator: Navigator<T, C>,
    plant: Plant<T, P>,
    step: u32,
    done: bool,
    metrics: Metrics<T>,
}

/// The world around the navigator (state): the true pose, the motors and the disturbances;
/// shared by the go-to-goal [`Simulation`] and the tracking one
/// ([`crate::tracking::TrackSimulation`]).
#[derive(Clone, Debug)]
pub(crate) struct Plant<T, const P: usize> {
    robot: Robot<T>,
    disturbances: Disturbances<T, P>,
    motors: Motors<T>,
    pub(crate) pose: Pose<T>,
    plant_dt_s: T,
    substeps: T,
}

impl<T: Float, const P: usize> Plant<T, P> {
    /// `robot` at rest at `start`, disturbed by `disturbances`.
    pub(crate) fn new(robot: Robot<T>, disturbances: Disturbances<T, P>, start: Pose<T>) -> Self {
        Self {
            robot,
            disturbances,
            motors: Motors::new(robot.motor),
            pose: start,
            plant_dt_s: robot.plant_dt_s(),
            substeps: T::from_i32(i32::try_from(robot.plant_substeps).unwrap_or(1)),
        }
    }

    /// The sensor's reading of the true pose (measurement noise over one control period).
    pub(crate) fn measure(&mut self) -> Pose<T> {
        self.disturbances
            .measure(self.pose, self.robot.control_period_s)
    }

    /// The actual wheel speeds now.
    pub(crate) fn wheels(&self) -> WheelSpeeds<T> {
        self.motors.speeds()
    }

    /// Holds `command` over one control period of plant steps; returns the mean and the last
    /// actual wheel speeds.
    pub(crate) fn hold(&mut self, command: WheelSpeeds<T>) -> (WheelSpeeds<T>, WheelSpeeds<T>) {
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
        let mean = WheelSpeeds::new(sum_r / self.substeps, sum_l / self.substeps);
        (mean, wheels)
    }
}

impl<T: Float, C: Controller<T>, const P: usize> Simulation<T, C, P> {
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
        check(
            clock_reaches(scenario.max_time_s, robot.control_period_s),
            "max_time_s",
            "at most 2³¹ − 1 control periods, within the number type's range (Q16: 327 s at \
             10 ms)",
        )?;
        let start = scenario.goal().error(&scenario.start);
        Ok(Self {
            robot,
            scenario,
            navigator,
            plant: Plant::new(robot, disturbances, scenario.start),
            step: 0,
            done: false,
            metrics: Metrics::new(
                &scenario,
                start,
                time_lower_bound_s(&robot, &scenario, start),
            ),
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
        self.metrics.summary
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
        self.metrics.summary
    }

    /// One control step: measure, decide, then (unless the run ends here) hold the command
    /// over one control period of plant steps. Returns the step's record, or `None` once the
    /// run has ended (reached, or out of time). Never panics.
    pub fn step(&mut self) -> Option<Record<T>> {
        if self.done {
            return None;
        }
        let tc = self.robot.control_period_s;
        let t = T::from_i32(i32::try_from(self.step).unwrap_or(i32::MAX)) * tc;
        let goal = self.scenario.goal();
        let true_errors = goal.error(&self.plant.pose);
        self.metrics
            .observe_pose(self.step, t, true_errors.distance_m);

        let measured = self.plant.measure();
        let decision = self.navigator.update(measured, &goal);
        let settled = self.metrics.observe_decision(t, &decision);
        let mut record = Record {
            step: self.step,
            time_s: t,
            pose: self.plant.pose,
            true_errors,
            measured,
            decision,
            wheels: self.plant.wheels(),
        };
        if settled || t >= self.scenario.max_time_s {
            self.done = true;
            self.metrics.finish(settled, self.plant.wheels());
            return Some(record);
        }

        let start = self.plant.pose;
        let (mean, last) = self.plant.hold(decision.command);
        record.wheels = mean;
        self.metrics
            .observe_period(start, self.plant.pose, decision.command, last, tc);
        self.step = self.step.saturating_add(1);
        Some(record)
    }
}

impl<T: Float, C: Controller<T>, const P: usize> Iterator for Simulation<T, C, P> {
    type Item = Record<T>;
    fn next(&mut self) -> Option<Record<T>> {
        self.step()
    }
}

/// The judge of a run (state): success (see the [module docs](self#success)) and the
/// [`Summary`], from what happens on the true side of the loop.
#[derive(Clone, Copy, Debug)]
struct Metrics<T> {
    tolerance_m: T,
    dwell_s: T,
    /// Start time and path length of the current in-tolerance window.
    in_tolerance_since: Option<(T, T)>,
    /// Start time of the current arrival latch.
    arrived_since: Option<T>,
    summary: Summary<T>,
}

impl<T: Float> Metrics<T> {
    /// Nothing observed yet; `start` are the true goal errors at the start.
    fn new<const P: usize>(scenario: &Scenario<T, P>, start: GoalErrors<T>, bound_s: T) -> Self {
        Self {
            tolerance_m: scenario.tolerance_m,
            dwell_s: scenario.dwell_s,
            in_tolerance_since: None,
            arrived_since: None,
            summary: Summary {
                reached: false,
                time_to_goal_s: None,
                final_error_m: start.distance_m,
                path_length_m: T::ZERO,
                max_wheel_radps: T::ZERO,
                control_effort: T::ZERO,
                turned_rad: T::ZERO,
                command_variation: T::ZERO,
                time_lower_bound_s: bound_s,
                duration_s: T::ZERO,
                steps: 0,
                final_command: WheelSpeeds::ZERO,
                final_wheels: WheelSpeeds::ZERO,
                fault: None,
            },
        }
    }

    /// Control step `step` at `t`, s: the true pose is `distance_m` from the goal.
    fn observe_pose(&mut self, step: u32, t: T, distance_m: T) {
        let s = &mut self.summary;
        s.final_error_m = distance_m;
        s.duration_s = t;
        s.steps = step;
        let inside = distance_m <= self.tolerance_m;
        since(&mut self.in_tolerance_since, inside, (t, s.path_length_m));
    }

    /// The navigator's decision at `t`, s; `true` once the run has settled (success).
    fn observe_decision<E>(&mut self, t: T, decision: &Decision<T, E>) -> bool {
        since(&mut self.arrived_since, decision.arrived, t);
        self.summary.fault = self.summary.fault.or(decision.fault);
        let (now, before) = (decision.command, self.summary.final_command);
        self.summary.command_variation = self.summary.command_variation
            + (now.right_radps - before.right_radps).abs()
            + (now.left_radps - before.left_radps).abs();
        self.summary.final_command = now;
        let dwelt = |since: Option<T>| since.is_some_and(|t0| t - t0 >= self.dwell_s);
        dwelt(self.in_tolerance_since.map(|(t0, _)| t0)) && dwelt(self.arrived_since)
    }

    /// The run ends, `settled` or not, with the actual wheel speeds `wheels`.
    fn finish(&mut self, settled: bool, wheels: WheelSpeeds<T>) {
        let s = &mut self.summary;
        s.reached = settled;
        if let Some((t0, path)) = self.in_tolerance_since.filter(|_| settled) {
            s.time_to_goal_s = Some(t0);
            s.path_length_m = path;
        }
        s.final_wheels = wheels;
    }

    /// One control period of `control_period_s` under `command`: the true pose went from
    /// `start` to `end`, the actual wheel speeds ended at `wheels`.
    fn observe_period(
        &mut self,
        start: Pose<T>,
        end: Pose<T>,
        command: WheelSpeeds<T>,
        wheels: WheelSpeeds<T>,
        control_period_s: T,
    ) {
        let s = &mut self.summary;
        s.final_wheels = wheels;
        s.path_length_m = s.path_length_m + (end.x_m - start.x_m).hypot(end.y_m - start.y_m);
        s.turned_rad = s.turned_rad + wrap_angle(end.theta_rad - start.theta_rad).abs();
        let (r, l) = (command.right_radps, command.left_radps);
        s.max_wheel_radps = s.max_wheel_radps.max_of(r.abs()).max_of(l.abs());
        s.control_effort = s.control_effort + (r * r + l * l) * control_period_s;
    }
}

/// [`Summary::time_lower_bound_s`] of `robot` from goal errors `start` under `scenario`'s
/// tolerance: pivoting at ±ω_max per wheel turns the body at 2·r·ω_max/d, driving straight at
/// ω_max moves it at r·ω_max.
fn time_lower_bound_s<T: Float, const P: usize>(
    robot: &Robot<T>,
    scenario: &Scenario<T, P>,
    start: GoalErrors<T>,
) -> T {
    let run_m = start.distance_m - scenario.tolerance_m;
    if run_m <= T::ZERO {
        return T::ZERO;
    }
    let (r, d) = (
        robot.geometry.wheel_radius_m(),
        robot.geometry.track_width_m(),
    );
    let wheel = robot.limits.max_radps();
    let turn_radps = T::from_i32(2) * r * wheel / d;
    start.angle_error_rad.abs() / turn_radps + run_m / (r * wheel)
}

/// Keeps in `start` the start of the current stretch of `on`: `now` when one begins, `None`
/// when it ends.
fn since<V>(start: &mut Option<V>, on: bool, now: V) {
    *start = if on { start.take().or(Some(now)) } else { None };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controllers::{Fuzzy, PAPER, PAPER_F32};
    use crate::scenario::{ROBOT, ROBOT_F32};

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

    /// The lower bound of case A by hand (25 m at 1 m/s less the tolerance, plus atan2(15, 20)
    /// at 4 rad/s), below the time to goal; the command's total variation is at least what
    /// the first command and the stop at the goal take (each wheel from 0 to its peak and back).
    #[test]
    #[expect(
        clippy::float_cmp,
        reason = "the bound is exactly 0 within the tolerance"
    )]
    fn lower_bound_and_command_variation() {
        let sc = Scenario::paper_case_a();
        let s = Simulation::try_new(ROBOT, sc, NavigatorConfig::default(), Fuzzy::new(PAPER))
            .unwrap()
            .run(|_| {});
        let by_hand = (25.0 - sc.tolerance_m) / 1.0 + 15f64.atan2(20.0) / 4.0;
        assert!((s.time_lower_bound_s - by_hand).abs() < 1e-12, "{s:?}");
        assert!(s.time_lower_bound_s < s.time_to_goal_s.unwrap());
        assert!(s.command_variation >= 2.0 * s.max_wheel_radps, "{s:?}");
        // From within the tolerance there is nothing to do.
        let mut near = sc;
        (near.goal_x_m, near.goal_y_m) = (0.01, 0.0);
        let s = Simulation::try_new(ROBOT, near, NavigatorConfig::default(), Fuzzy::new(PAPER))
            .unwrap()
            .summary();
        assert_eq!(s.time_lower_bound_s, 0.0);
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

    #[cfg(feature = "serde")]
    #[test]
    fn summaries_records_and_configurations_round_trip_through_json() {
        extern crate std;
        use std::string::ToString;
        let sim = Simulation::try_new(
            ROBOT,
            Scenario::paper_case_b(3),
            NavigatorConfig::default(),
            Fuzzy::new(PAPER),
        )
        .unwrap();
        let mut last = None;
        let summary = sim.run(|r| last = Some(*r));
        let text = serde_json::to_string(&summary).unwrap();
        assert_eq!(
            serde_json::from_str::<Summary<f64>>(&text).unwrap(),
            summary
        );
        let record = last.unwrap();
        let text = serde_json::to_string(&record).unwrap();
        assert_eq!(serde_json::from_str::<Record<f64>>(&text).unwrap(), record);
        let text = serde_json::to_string(&NavigatorConfig::<f64>::default()).unwrap();
        let nav: NavigatorConfig<f64> = serde_json::from_str(&text).unwrap();
        assert_eq!(nav, NavigatorConfig::default());
        let sc = Scenario::<f64>::paper_case_b(3);
        let text = serde_json::to_string(&sc).unwrap();
        assert_eq!(serde_json::from_str::<Scenario<f64>>(&text).unwrap(), sc);
        // The robot's parts are read through their checked constructors.
        let text = serde_json::to_string(&ROBOT)
            .unwrap()
            .replace("\"wheel_radius_m\":0.1", "\"wheel_radius_m\":-0.1");
        let err = serde_json::from_str::<crate::scenario::Robot<f64>>(&text).unwrap_err();
        assert!(err.to_string().contains("wheel_radius_m"), "{err}");
    }
}
