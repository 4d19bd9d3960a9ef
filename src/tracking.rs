//! Trajectory tracking in closed loop: follow a moving reference (line, circle, figure-eight)
//! with a tracking controller, through the same [`Navigator`], plant and disturbances as
//! go-to-goal, judged on the true state.
//!
//! `no_std`, no allocation, generic over `f32`/`f64`. A [`TrackTask`] names the reference (a
//! [`Trajectory`]), the true start, the disturbances and how long to run; a
//! [`TrackSimulation`] runs it with a controller of [`TrackingErrors`] (the classical
//! [`Kanayama`](crate::baselines::Kanayama) and [`LinearTracker`](crate::baselines::LinearTracker),
//! or the fuzzy [`Tracker`](crate::controllers::Tracker)).
//!
//! # One control step
//!
//! At t_k = k·T_c: the sensor reads the true pose with measurement noise; the navigator
//! estimates the pose and takes the [`TrackingErrors`] of the estimate against the
//! reference at t_k (`trajectory.at(t_k)`, a [`Target`](crate::navigator::Target)); the
//! controller's command is saturated and held for T_c over the plant's substeps.
//!
//! # Metrics
//!
//! See [`TrackSummary`]: position errors are the true distance between the robot and the
//! reference at each control step, over the whole run and in the *steady* window after
//! [`TrackTask::settle_s`]; effort and command variation as for go-to-goal.

use diffdrive::{
    Circle, DisturbanceConfig, Disturbances, FigureEight, Float, Line, Pose, Reference,
    TrackingErrors, Trajectory, WheelSpeeds, tracking_errors,
};

use crate::error::{ConfigError, check, clock_reaches, non_negative, positive};
use crate::navigator::{Controller, Decision, Navigator, NavigatorConfig};
use crate::scenario::{Robot, case_b_disturbance_scaled};
use crate::sim::Plant;

/// The three references of the README, each well within our robot's wheel limit (10 rad/s,
/// 1 m/s at the rim, track 0.5 m), all starting at the origin heading along x:
///
/// | reference | size | speed | largest feed-forward wheel speed |
/// |---|---|---|---|
/// | [`Course::line`] | along x | 0.5 m/s | 5.0 rad/s |
/// | [`Course::circle`] | radius 2 m, turning left | 0.5 m/s (ω 0.25 rad/s) | 5.6 rad/s |
/// | [`Course::figure_eight`] | half-width 3 m, period 40 s | 0.31–0.67 m/s | 7.1 rad/s |
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Course<T> {
    /// A straight line.
    Line(Line<T>),
    /// A circle.
    Circle(Circle<T>),
    /// A figure-eight (lemniscate of Gerono).
    FigureEight(FigureEight<T>),
}

impl<T: Float> Course<T> {
    /// Along x from the origin at 0.5 m/s.
    pub fn line() -> Self {
        match Line::try_new(Pose::default(), T::HALF) {
            Ok(l) => Self::Line(l),
            Err(_) => unreachable!("finite constants"),
        }
    }

    /// Radius 2 m through the origin, turning left, at 0.5 m/s.
    pub fn circle() -> Self {
        match Circle::try_new(Pose::default(), T::TWO, T::HALF) {
            Ok(c) => Self::Circle(c),
            Err(_) => unreachable!("finite constants"),
        }
    }

    /// Half-width 3 m, period 40 s, centred on the origin (it starts there heading 45°).
    pub fn figure_eight() -> Self {
        match FigureEight::try_new(Pose::default(), T::from_i32(3), T::from_i32(40)) {
            Ok(f) => Self::FigureEight(f),
            Err(_) => unreachable!("positive constants"),
        }
    }

    /// The three, in the README's order.
    pub fn all() -> [Self; 3] {
        [Self::line(), Self::circle(), Self::figure_eight()]
    }

    /// `line`, `circle` or `figure8`.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Line(_) => "line",
            Self::Circle(_) => "circle",
            Self::FigureEight(_) => "figure8",
        }
    }

    /// The reference named `name` ([`Course::name`]) with its default size and speed.
    pub fn named(name: &str) -> Option<Self> {
        Self::all().into_iter().find(|c| c.name() == name)
    }
}

impl<T: Float> Trajectory<T> for Course<T> {
    fn at(&self, t_s: T) -> Reference<T> {
        match self {
            Self::Line(l) => l.at(t_s),
            Self::Circle(c) => c.at(t_s),
            Self::FigureEight(f) => f.at(t_s),
        }
    }
}

/// One tracking task and how long it runs (configuration).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct TrackTask<T, R, const P: usize = 0> {
    /// The reference trajectory.
    pub reference: R,
    /// The true start pose.
    pub start: Pose<T>,
    /// Disturbances.
    pub disturbance: DisturbanceConfig<T, P>,
    /// Seed of the disturbances.
    pub seed: u64,
    /// Length of the run, s.
    pub duration_s: T,
    /// Start of the steady window of the metrics, s (the transient before it is not counted).
    pub settle_s: T,
}

impl<T: Float, R: Trajectory<T>> TrackTask<T, R> {
    /// `reference` from on it (the start is the reference's pose at t = 0), without
    /// disturbance, for 60 s with a steady window from 10 s.
    pub fn on(reference: R) -> Self {
        Self {
            start: reference.at(T::ZERO).pose,
            reference,
            disturbance: DisturbanceConfig::none(),
            seed: 0,
            duration_s: T::from_i32(60),
            settle_s: T::from_i32(10),
        }
    }

    /// The same task with case B's disturbance (see
    /// [`case_b_disturbance`](crate::scenario::case_b_disturbance)) times `scale`, and `seed`.
    pub fn with_noise(self, scale: T, seed: u64) -> Self {
        Self {
            disturbance: case_b_disturbance_scaled(scale),
            seed,
            ..self
        }
    }

    /// The same task from an offset start: `across_m` to the left of the reference's start
    /// (negative: right) and turned by `heading_rad` (positive: left).
    pub fn with_offset(self, across_m: T, heading_rad: T) -> Self {
        let p = self.reference.at(T::ZERO).pose;
        let (s, c) = (p.theta_rad.sin(), p.theta_rad.cos());
        Self {
            start: Pose::new(
                p.x_m - s * across_m,
                p.y_m + c * across_m,
                p.theta_rad + heading_rad,
            ),
            ..self
        }
    }
}

impl<T: Float, R: Trajectory<T>, const P: usize> TrackTask<T, R, P> {
    /// Checks the task for `robot`.
    ///
    /// # Errors
    /// [`ConfigError::Invalid`] naming `start`, `duration_s` or `settle_s`, or `reference` if
    /// its feed-forward wheel speeds (the wheel speeds of its twist) exceed the robot's wheel
    /// limit at some control step of the run: too fast, or too tight a turn for this robot.
    pub fn validate(&self, robot: &Robot<T>) -> Result<(), ConfigError> {
        check(self.start.is_finite(), "start", "finite")?;
        check(positive(self.duration_s), "duration_s", "finite and > 0")?;
        check(
            clock_reaches(self.duration_s, robot.control_period_s),
            "duration_s",
            "at most 2³¹ − 1 control periods, within the number type's range (Q16: 327 s at \
             10 ms)",
        )?;
        check(
            non_negative(self.settle_s) && self.settle_s < self.duration_s,
            "settle_s",
            "finite, ≥ 0 and < duration_s",
        )?;
        let limit = robot.limits.max_radps();
        let n = (self.duration_s / robot.control_period_s).to_i32();
        for k in 0..=n {
            let r = self.reference.at(T::from_i32(k) * robot.control_period_s);
            let w = robot.geometry.wheel_speeds(r.twist);
            let fits =
                r.pose.is_finite() && w.right_radps.abs() <= limit && w.left_radps.abs() <= limit;
            check(
                fits,
                "reference",
                "feed-forward wheel speeds within the robot's wheel limit at every control step (slower, or a wider turn)",
            )?;
        }
        Ok(())
    }
}

/// One control step of a [`TrackSimulation`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct TrackRecord<T> {
    /// Control step index k.
    pub step: u32,
    /// Time t_k = k·T_c, s.
    pub time_s: T,
    /// The true pose at t_k.
    pub pose: Pose<T>,
    /// The tracking errors of the true pose (their `reference` is the reference at t_k).
    pub true_errors: TrackingErrors<T>,
    /// The measured pose at t_k.
    pub measured: Pose<T>,
    /// The navigator's decision (its estimate, the errors it saw, the command).
    pub decision: Decision<T, TrackingErrors<T>>,
    /// Mean actual wheel speeds over [t_k, t_k + T_c); at the last record, the speeds at t_k.
    pub wheels: WheelSpeeds<T>,
}

/// The metrics of a tracking run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct TrackSummary<T> {
    /// RMS of the true position error over every control step, m.
    pub rms_error_m: T,
    /// RMS of the true position error in the steady window (from `settle_s`), m.
    pub rms_error_steady_m: T,
    /// Largest true position error in the steady window, m.
    pub max_error_steady_m: T,
    /// RMS of the true heading error in the steady window, rad.
    pub rms_heading_error_rad: T,
    /// ∫(ωr² + ωl²) dt of the commanded wheel speeds over the run, rad²/s.
    pub control_effort: T,
    /// Total variation of the commanded wheel speeds, Σ(|Δωr| + |Δωl|) over the control steps
    /// (from rest), rad/s.
    pub command_variation: T,
    /// The share of control steps whose command is at the wheel limit (saturated).
    pub saturated_fraction: T,
    /// Largest |commanded wheel speed|, rad/s.
    pub max_wheel_radps: T,
    /// Simulated time, s.
    pub duration_s: T,
    /// Control steps taken.
    pub steps: u32,
}

/// Running sums of a tracking run (state).
#[derive(Clone, Copy, Debug)]
struct Sums<T> {
    all: (T, u32),
    steady: (T, u32),
    heading: T,
    saturated: u32,
    last: WheelSpeeds<T>,
    summary: TrackSummary<T>,
}

impl<T: Float> Sums<T> {
    fn new() -> Self {
        Self {
            all: (T::ZERO, 0),
            steady: (T::ZERO, 0),
            heading: T::ZERO,
            saturated: 0,
            last: WheelSpeeds::ZERO,
            summary: TrackSummary {
                rms_error_m: T::ZERO,
                rms_error_steady_m: T::ZERO,
                max_error_steady_m: T::ZERO,
                rms_heading_error_rad: T::ZERO,
                control_effort: T::ZERO,
                command_variation: T::ZERO,
                saturated_fraction: T::ZERO,
                max_wheel_radps: T::ZERO,
                duration_s: T::ZERO,
                steps: 0,
            },
        }
    }

    fn observe(&mut self, steady: bool, e: &TrackingErrors<T>, command: WheelSpeeds<T>, limit: T) {
        let d2 = e.e_x_m * e.e_x_m + e.e_y_m * e.e_y_m;
        self.all = (self.all.0 + d2, self.all.1 + 1);
        let s = &mut self.summary;
        if steady {
            self.steady = (self.steady.0 + d2, self.steady.1 + 1);
            self.heading = self.heading + e.e_theta_rad * e.e_theta_rad;
            s.max_error_steady_m = s.max_error_steady_m.max_of(d2.sqrt());
        }
        let (r, l) = (command.right_radps, command.left_radps);
        let peak = r.abs().max_of(l.abs());
        // A saturated command has a wheel at the limit (to rounding).
        if peak >= limit * T::from_f32(0.999_999) {
            self.saturated += 1;
        }
        s.max_wheel_radps = s.max_wheel_radps.max_of(peak);
        s.command_variation = s.command_variation
            + (r - self.last.right_radps).abs()
            + (l - self.last.left_radps).abs();
        self.last = command;
    }

    fn finish(&mut self, t: T, steps: u32) -> TrackSummary<T> {
        let rms = |(sum, n): (T, u32)| {
            if n == 0 {
                T::ZERO
            } else {
                (sum / T::from_i32(i32::try_from(n).unwrap_or(i32::MAX))).sqrt()
            }
        };
        let s = &mut self.summary;
        s.rms_error_m = rms(self.all);
        s.rms_error_steady_m = rms(self.steady);
        s.rms_heading_error_rad = rms((self.heading, self.steady.1));
        let n = T::from_i32(i32::try_from(self.all.1.max(1)).unwrap_or(i32::MAX));
        s.saturated_fraction = T::from_i32(i32::try_from(self.saturated).unwrap_or(i32::MAX)) / n;
        s.duration_s = t;
        s.steps = steps;
        *s
    }
}

/// A tracking run in closed loop (state); an [`Iterator`] over [`TrackRecord`]s.
#[derive(Clone, Debug)]
pub struct TrackSimulation<T, R, C, const P: usize = 0> {
    robot: Robot<T>,
    task: TrackTask<T, R, P>,
    navigator: Navigator<T, C>,
    plant: Plant<T, P>,
    step: u32,
    last_step: u32,
    done: bool,
    sums: Sums<T>,
}

impl<T, R, C, const P: usize> TrackSimulation<T, R, C, P>
where
    T: Float,
    R: Trajectory<T>,
    C: Controller<T, TrackingErrors<T>>,
{
    /// A simulation of `robot` doing `task` with a navigator of `navigator` around
    /// `controller` (its arrival latch is never used: tracking does not arrive).
    ///
    /// # Errors
    /// As [`TrackTask::validate`], [`Navigator::new`] and the disturbance configuration.
    pub fn try_new(
        robot: Robot<T>,
        task: TrackTask<T, R, P>,
        navigator: NavigatorConfig<T>,
        controller: C,
    ) -> Result<Self, ConfigError> {
        let navigator = Navigator::new(robot, navigator, controller)?;
        task.validate(&robot)?;
        let disturbances =
            Disturbances::try_new(task.disturbance, task.seed).map_err(ConfigError::Disturbance)?;
        let last_step = u32::try_from(
            (task.duration_s / robot.control_period_s + T::HALF)
                .floor()
                .to_i32(),
        )
        .unwrap_or(0);
        Ok(Self {
            robot,
            plant: Plant::new(robot, disturbances, task.start),
            task,
            navigator,
            step: 0,
            last_step,
            done: false,
            sums: Sums::new(),
        })
    }

    /// The task.
    pub fn task(&self) -> &TrackTask<T, R, P> {
        &self.task
    }

    /// The navigator.
    pub fn navigator(&self) -> &Navigator<T, C> {
        &self.navigator
    }

    /// Runs to the end, calling `on_record` for each control step; returns the summary.
    pub fn run(mut self, mut on_record: impl FnMut(&TrackRecord<T>)) -> TrackSummary<T> {
        while let Some(r) = self.step() {
            on_record(&r);
        }
        self.sums.summary
    }

    /// The metrics so far (final once [`step`](Self::step) has returned `None`).
    pub fn summary(&self) -> TrackSummary<T> {
        self.sums.summary
    }

    /// Whether the run has ended.
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// One control step: measure, decide, then (unless the run ends here) hold the command
    /// over one control period. `None` once the run has ended. Never panics.
    pub fn step(&mut self) -> Option<TrackRecord<T>> {
        if self.done {
            return None;
        }
        let tc = self.robot.control_period_s;
        let t = T::from_i32(i32::try_from(self.step).unwrap_or(i32::MAX)) * tc;
        let reference = self.task.reference.at(t);
        let true_errors = tracking_errors(self.plant.pose, &reference);
        let measured = self.plant.measure();
        let decision = self.navigator.update(measured, &reference);
        let steady = t >= self.task.settle_s;
        self.sums.observe(
            steady,
            &true_errors,
            decision.command,
            self.robot.limits.max_radps(),
        );
        let mut record = TrackRecord {
            step: self.step,
            time_s: t,
            pose: self.plant.pose,
            true_errors,
            measured,
            decision,
            wheels: self.plant.wheels(),
        };
        if self.step >= self.last_step {
            self.done = true;
            self.sums.finish(t, self.step);
            return Some(record);
        }
        let (mean, _) = self.plant.hold(decision.command);
        record.wheels = mean;
        let (r, l) = (decision.command.right_radps, decision.command.left_radps);
        self.sums.summary.control_effort = self.sums.summary.control_effort + (r * r + l * l) * tc;
        self.step = self.step.saturating_add(1);
        Some(record)
    }
}

impl<T, R, C, const P: usize> Iterator for TrackSimulation<T, R, C, P>
where
    T: Float,
    R: Trajectory<T>,
    C: Controller<T, TrackingErrors<T>>,
{
    type Item = TrackRecord<T>;
    fn next(&mut self) -> Option<TrackRecord<T>> {
        self.step()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::baselines::Kanayama;
    use crate::scenario::ROBOT;

    #[test]
    fn the_default_references_fit_and_too_fast_ones_are_refused() {
        for c in Course::<f64>::all() {
            assert!(TrackTask::on(c).validate(&ROBOT).is_ok(), "{}", c.name());
            assert_eq!(Course::<f64>::named(c.name()), Some(c));
        }
        // 1.2 m/s is beyond the 1 m/s rim speed; a 0.2 m radius at 0.5 m/s needs 6.25 rad/s
        // more on the outer wheel.
        let fast = Course::Line(Line::try_new(Pose::default(), 1.2).unwrap());
        let tight = Course::Circle(Circle::try_new(Pose::default(), 0.2, 0.5).unwrap());
        for c in [fast, tight] {
            let e = TrackTask::on(c).validate(&ROBOT).unwrap_err();
            assert_eq!(e.parameter(), "reference");
            let sim = TrackSimulation::try_new(
                ROBOT,
                TrackTask::on(c),
                NavigatorConfig::default(),
                Kanayama::soft(ROBOT.geometry),
            );
            assert_eq!(sim.err().map(|e| e.parameter()), Some("reference"));
        }
        let bad = TrackTask {
            settle_s: 60.0,
            ..TrackTask::on(Course::line())
        };
        assert_eq!(bad.validate(&ROBOT).unwrap_err().parameter(), "settle_s");
        let bad = TrackTask {
            start: Pose::new(f64::NAN, 0.0, 0.0),
            ..TrackTask::on(Course::line())
        };
        assert_eq!(bad.validate(&ROBOT).unwrap_err().parameter(), "start");
    }

    #[test]
    fn an_offset_start_is_where_it_says() {
        let t = TrackTask::on(Course::<f64>::line()).with_offset(0.5, -0.5);
        assert_eq!(t.start, Pose::new(0.0, 0.5, -0.5));
        let e = tracking_errors(t.start, &t.reference.at(0.0));
        assert!((e.e_y_m + 0.5 * 0.5_f64.cos()).abs() < 1e-12, "{e:?}");
    }

    #[test]
    #[expect(clippy::float_cmp, reason = "500 steps of 10 ms are exactly 5 s")]
    fn a_run_records_every_step_and_sums_up() {
        let task = TrackTask::on(Course::<f64>::circle()).with_noise(1.0, 3);
        let sim = TrackSimulation::try_new(
            ROBOT,
            TrackTask {
                duration_s: 5.0,
                settle_s: 1.0,
                ..task
            },
            NavigatorConfig::default(),
            Kanayama::soft(ROBOT.geometry),
        )
        .unwrap();
        let mut n = 0;
        let mut effort = 0.0_f64;
        let mut last = WheelSpeeds::<f64>::ZERO;
        let mut variation = 0.0_f64;
        let s = sim.run(|r| {
            assert_eq!(r.step, n);
            n += 1;
            let c = r.decision.command;
            if r.time_s < 5.0 {
                effort += (c.right_radps.powi(2) + c.left_radps.powi(2)) * 0.01;
            }
            variation +=
                (c.right_radps - last.right_radps).abs() + (c.left_radps - last.left_radps).abs();
            last = c;
        });
        assert_eq!((n, s.steps), (501, 500));
        assert!((s.control_effort - effort).abs() < 1e-9 * effort, "{s:?}");
        assert!((s.command_variation - variation).abs() < 1e-9 * variation);
        assert!(s.rms_error_m > 0.0 && s.rms_error_m < 0.1, "{s:?}");
        assert!(s.max_error_steady_m >= s.rms_error_steady_m);
        assert_eq!(s.duration_s, 5.0);
    }
}
