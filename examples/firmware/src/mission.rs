//! The device check: the paper's case B in closed loop (or the figure-eight tracked by the fuzzy
//! tracker), the motor adapter driven from it, and the trace both sides print.
//!
//! This file is shared: the firmware compiles it as a module of its library, and the host
//! program `examples/device_trajectory.rs` of the main workspace includes it with `#[path]`.
//! Both run the very same code on the same library (`fuzzydrive::navigator` in the
//! `fuzzydrive::sim` loop), so the traces can be compared line by line.
//!
//! # What a run does
//!
//! [`run`] builds the host's closed loop ([`Simulation`] of [`ROBOT_F32`] doing
//! [`Scenario::paper_case_b`] with the default [`NavigatorConfig`]) around the chosen
//! [`Controller`], and steps it to the end. Each control step the saturated wheel-speed
//! command also goes through the motor adapter ([`Drive`]) into recording stand-ins for a
//! board's PWM channels and direction pins ([`RecordingPwm`], [`RecordingPin`]).
//!
//! # The trace
//!
//! Every number is printed with `{:?}`, the shortest decimal that reads back to the same
//! `f32`: equal text means equal bits. Lines:
//!
//! * `s k t_s x_m y_m theta_rad right_radps left_radps duty_right duty_left`: every
//!   [`SAMPLE_EVERY`] control steps and at the last one; the true pose at t_k, the command
//!   decided at t_k and the PWM duty (0..=[`MAX_DUTY`]) it was turned into;
//! * `summary ...` and `motors ...`: the run's [`Summary`] and the stand-ins' records;
//! * `result PASS` or `result FAIL` ([`Outcome::passed`]).
//!
//! The tracking controllers ([`Controller::TrackF32`], [`Controller::TrackQ16`]) run the
//! figure-eight of [`Course::figure_eight`] for 60 s under case B's noise with the same seed
//! ([`TrackSimulation`]); their `s` lines are the same columns and their summary is the
//! run's [`TrackSummary`]. They pass with a steady RMS error below 2 cm.

use core::convert::Infallible;
use core::fmt::{self, Write};

use embedded_hal::digital::{self, OutputPin};
use embedded_hal::pwm::{self, SetDutyCycle};
use fuzzydrive::controllers::{AGILE_F32, Fuzzy, PAPER_F32, TRACKER_F32, Tracker};
use fuzzydrive::diffdrive::{Float, Pose, TrackingErrors, WheelSpeeds};
use fuzzydrive::error::ConfigError;
use fuzzydrive::fixed_point::{AGILE_Q16, PAPER_Q16, TRACKER_Q16};
use fuzzydrive::fuzzy_core::Q16;
use fuzzydrive::motor_driver::{Drive, Forward, Motor};
use fuzzydrive::navigator::{self, NavigatorConfig};
use fuzzydrive::scenario::{ROBOT_F32, ROBOT_Q16, Robot, Scenario};
use fuzzydrive::sim::{Simulation, Summary};
use fuzzydrive::tracking::{Course, TrackSimulation, TrackSummary, TrackTask};

/// The disturbance seed of the device check (the README's case B uses seed 1 too).
pub const SEED: u64 = 1;

/// A trace sample every this many control steps (0.5 s at 100 Hz).
pub const SAMPLE_EVERY: u32 = 50;

/// The stand-in PWM's maximum duty cycle.
pub const MAX_DUTY: u16 = 1000;

/// The wheel speed at 100 % duty, rad/s: the robot's wheel-speed limit.
pub const FULL_SCALE_RADPS: f32 = 10.0;

/// Which controller closes the loop: the paper's or [`AGILE_F32`]'s design, in `f32` or Q16.
/// All run from `static` tables (flash on a microcontroller), by reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Controller {
    /// [`PAPER_F32`]: `f32`, exact centroid (for a core with an FPU).
    F32,
    /// [`PAPER_Q16`]: Q16.16 fixed point, exact centroid (for a core without one); the goal
    /// errors are rounded to Q16 and the wheel speeds converted back to `f32`.
    Q16,
    /// [`AGILE_F32`]: the recommended go-to-goal controller, `f32`.
    AgileF32,
    /// [`AGILE_Q16`]: the same in Q16.16, as [`Controller::Q16`] runs the paper's.
    AgileQ16,
    /// [`TRACKER_F32`]: the fuzzy tracker on the figure-eight, `f32`.
    TrackF32,
    /// [`TRACKER_Q16`]: the same in Q16.16.
    TrackQ16,
    /// [`PAPER_Q16`] with everything else in Q16.16 too: the navigator's estimate, goal errors
    /// and motor model, the plant and its noise ([`ROBOT_Q16`]): integer arithmetic only.
    Fixed,
}

impl Controller {
    /// The name on the command line and in the trace: `f32` or `q16`.
    pub const fn name(self) -> &'static str {
        match self {
            Controller::F32 => "f32",
            Controller::Q16 => "q16",
            Controller::AgileF32 => "agile-f32",
            Controller::AgileQ16 => "agile-q16",
            Controller::TrackF32 => "track-f32",
            Controller::TrackQ16 => "track-q16",
            Controller::Fixed => "fixed",
        }
    }

    /// The controller named by [`name`](Self::name).
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "f32" => Some(Controller::F32),
            "q16" => Some(Controller::Q16),
            "agile-f32" => Some(Controller::AgileF32),
            "agile-q16" => Some(Controller::AgileQ16),
            "track-f32" => Some(Controller::TrackF32),
            "track-q16" => Some(Controller::TrackQ16),
            "fixed" => Some(Controller::Fixed),
            _ => None,
        }
    }

    /// What it is, in words.
    pub const fn description(self) -> &'static str {
        match self {
            Controller::F32 => "PAPER_F32 (f32, exact centroid)",
            Controller::Q16 => "PAPER_Q16 (Q16.16 fixed point, exact centroid)",
            Controller::AgileF32 => "AGILE_F32 (f32, exact centroid)",
            Controller::AgileQ16 => "AGILE_Q16 (Q16.16 fixed point, exact centroid)",
            Controller::TrackF32 => "TRACKER_F32 (f32, exact centroid), figure-eight",
            Controller::TrackQ16 => {
                "TRACKER_Q16 (Q16.16 fixed point, exact centroid), figure-eight"
            }
            Controller::Fixed => {
                "PAPER_Q16 with the navigator, plant and noise in Q16.16 too (ROBOT_Q16)"
            }
        }
    }
}

/// A PWM channel that records what it is set to (stands in for a board's timer channel).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RecordingPwm {
    /// The duty cycle now.
    pub duty: u16,
    /// How many times it was set.
    pub writes: u32,
    /// The largest duty cycle it was ever set to.
    pub max_duty: u16,
}

impl pwm::ErrorType for RecordingPwm {
    type Error = Infallible;
}

impl SetDutyCycle for RecordingPwm {
    fn max_duty_cycle(&self) -> u16 {
        MAX_DUTY
    }

    fn set_duty_cycle(&mut self, duty: u16) -> Result<(), Infallible> {
        self.duty = duty;
        self.writes = self.writes.saturating_add(1);
        self.max_duty = self.max_duty.max(duty);
        Ok(())
    }
}

/// A GPIO output that records its level and how often it changed (stands in for a direction
/// pin).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RecordingPin {
    /// The level now.
    pub high: bool,
    /// How many times the level changed.
    pub changes: u32,
}

impl RecordingPin {
    fn set(&mut self, high: bool) {
        if high != self.high {
            self.changes = self.changes.saturating_add(1);
        }
        self.high = high;
    }
}

impl digital::ErrorType for RecordingPin {
    type Error = Infallible;
}

impl OutputPin for RecordingPin {
    fn set_low(&mut self) -> Result<(), Infallible> {
        self.set(false);
        Ok(())
    }

    fn set_high(&mut self) -> Result<(), Infallible> {
        self.set(true);
        Ok(())
    }
}

/// Both wheels through the adapter into the stand-ins. The right motor drives forward on a
/// high level, the (mirrored) left one on a low level.
pub type StandInDrive<T = f32> = Drive<T, StandInMotor, StandInMotor>;

/// One wheel's motor: a recording PWM and direction pin.
pub type StandInMotor = Motor<RecordingPwm, RecordingPin>;

/// The adapter around fresh stand-ins: [`FULL_SCALE_RADPS`] is 100 % duty.
pub fn stand_in_drive<T: Float>() -> StandInDrive<T> {
    let right = Motor::new(
        RecordingPwm::default(),
        RecordingPin::default(),
        Forward::High,
    );
    let left = Motor::new(
        RecordingPwm::default(),
        RecordingPin::default(),
        Forward::Low,
    );
    match Drive::new(right, left, T::from_f32(FULL_SCALE_RADPS)) {
        Ok(drive) => drive,
        Err(_) => unreachable!("FULL_SCALE_RADPS is finite and > 0"),
    }
}

/// What a go-to-goal run ended with (its numbers in `T`: `f32`, or [`Q16`] for
/// [`Controller::Fixed`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GoalOutcome<T = f32> {
    /// The closed loop's metrics.
    pub summary: Summary<T>,
    /// The right motor's PWM and direction pin at the end.
    pub right: (RecordingPwm, RecordingPin),
    /// The left motor's.
    pub left: (RecordingPwm, RecordingPin),
}

impl<T> GoalOutcome<T> {
    /// The goal was reached (judged on the true state) and both motors are at 0 % duty.
    pub fn passed(&self) -> bool {
        self.summary.reached && self.right.0.duty == 0 && self.left.0.duty == 0
    }
}

/// What a tracking run ended with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackOutcome {
    /// The closed loop's metrics.
    pub summary: TrackSummary<f32>,
    /// The right motor's PWM and direction pin at the end.
    pub right: (RecordingPwm, RecordingPin),
    /// The left motor's.
    pub left: (RecordingPwm, RecordingPin),
}

/// What a run ended with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// Go to the goal.
    Goal(GoalOutcome),
    /// Track the figure-eight.
    Track(TrackOutcome),
    /// Go to the goal, everything in Q16.16.
    GoalQ16(GoalOutcome<Q16>),
}

impl Outcome {
    /// Go-to-goal: the goal was reached (judged on the true state) and both motors are at 0 %
    /// duty at the end. Tracking: the steady RMS error is below 2 cm.
    pub fn passed(&self) -> bool {
        match self {
            Self::Goal(o) => o.passed(),
            Self::GoalQ16(o) => o.passed(),
            Self::Track(o) => o.summary.rms_error_steady_m < 0.02,
        }
    }
}

/// Why a run could not be done.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Failure {
    /// The simulation rejected its configuration.
    Config(ConfigError),
    /// Writing the trace failed.
    Output,
}

impl From<fmt::Error> for Failure {
    fn from(_: fmt::Error) -> Self {
        Failure::Output
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::Config(e) => write!(f, "configuration: {e}"),
            Failure::Output => f.write_str("writing the trace failed"),
        }
    }
}

/// Runs case B with `seed` and `controller` to the end, writing the trace to `out`.
///
/// # Errors
/// [`Failure`] if the configuration is rejected or `out` fails.
pub fn run(out: &mut impl Write, controller: Controller, seed: u64) -> Result<Outcome, Failure> {
    let task = match controller {
        Controller::TrackF32 | Controller::TrackQ16 => {
            "tracking the figure-eight under case B's noise"
        }
        _ => "case B of the paper",
    };
    writeln!(
        out,
        "{task}, seed {seed}, controller {} = {}",
        controller.name(),
        controller.description()
    )?;
    writeln!(
        out,
        "columns: s k t_s x_m y_m theta_rad right_radps left_radps duty_right duty_left \
         (every {SAMPLE_EVERY} control steps and the last)"
    )?;
    match controller {
        Controller::F32 => {
            run_with(out, ROBOT_F32, Fuzzy::new(&PAPER_F32), seed).map(Outcome::Goal)
        }
        Controller::Q16 => {
            run_with(out, ROBOT_F32, Fuzzy::new(&PAPER_Q16), seed).map(Outcome::Goal)
        }
        Controller::AgileF32 => {
            run_with(out, ROBOT_F32, Fuzzy::new(&AGILE_F32), seed).map(Outcome::Goal)
        }
        Controller::AgileQ16 => {
            run_with(out, ROBOT_F32, Fuzzy::new(&AGILE_Q16), seed).map(Outcome::Goal)
        }
        Controller::Fixed => {
            run_with(out, ROBOT_Q16, Fuzzy::new(&PAPER_Q16), seed).map(Outcome::GoalQ16)
        }
        Controller::TrackF32 => {
            track_with(out, Tracker::new(&TRACKER_F32, ROBOT_F32.geometry), seed)
        }
        Controller::TrackQ16 => {
            track_with(out, Tracker::new(&TRACKER_Q16, ROBOT_F32.geometry), seed)
        }
    }
}

fn track_with<C: navigator::Controller<f32, TrackingErrors<f32>>>(
    out: &mut impl Write,
    controller: C,
    seed: u64,
) -> Result<Outcome, Failure> {
    let task = TrackTask::on(Course::figure_eight()).with_noise(1.0, seed);
    let mut sim = TrackSimulation::try_new(ROBOT_F32, task, NavigatorConfig::default(), controller)
        .map_err(Failure::Config)?;
    let mut drive = stand_in_drive();
    while let Some(record) = sim.step() {
        let Ok([right, left]) = drive.apply(record.decision.command);
        if record.step % SAMPLE_EVERY == 0 || sim.is_done() {
            sample(
                out,
                (record.step, record.time_s),
                record.pose,
                record.decision.command,
                right.duty,
                left.duty,
            )?;
        }
    }
    let summary = sim.summary();
    let (right, left) = drive.release();
    let outcome = TrackOutcome {
        summary,
        right: right.release(),
        left: left.release(),
    };
    let s = &outcome.summary;
    writeln!(
        out,
        "summary rms_error_m={:?} rms_error_steady_m={:?} max_error_steady_m={:?} \
         rms_heading_error_rad={:?} control_effort={:?} command_variation={:?} \
         saturated_fraction={:?} duration_s={:?} steps={}",
        s.rms_error_m,
        s.rms_error_steady_m,
        s.max_error_steady_m,
        s.rms_heading_error_rad,
        s.control_effort,
        s.command_variation,
        s.saturated_fraction,
        s.duration_s,
        s.steps
    )?;
    write_motors(out, &outcome.right, &outcome.left)?;
    let outcome = Outcome::Track(outcome);
    writeln!(
        out,
        "result {}",
        if outcome.passed() { "PASS" } else { "FAIL" }
    )?;
    Ok(outcome)
}

fn run_with<T: Float, C: navigator::Controller<T>>(
    out: &mut impl Write,
    robot: Robot<T>,
    controller: C,
    seed: u64,
) -> Result<GoalOutcome<T>, Failure> {
    let mut sim = Simulation::try_new(
        robot,
        Scenario::paper_case_b(seed),
        NavigatorConfig::default(),
        controller,
    )
    .map_err(Failure::Config)?;
    let mut drive = stand_in_drive();
    while let Some(record) = sim.step() {
        let Ok([right, left]) = drive.apply(record.decision.command);
        if record.step % SAMPLE_EVERY == 0 || sim.is_done() {
            sample(
                out,
                (record.step, record.time_s),
                record.pose,
                record.decision.command,
                right.duty,
                left.duty,
            )?;
        }
    }
    let summary = sim.summary();
    let (right, left) = drive.release();
    let outcome = GoalOutcome {
        summary,
        right: right.release(),
        left: left.release(),
    };
    write_summary(out, &outcome)?;
    Ok(outcome)
}

/// One `s` line.
fn sample<T: fmt::Debug>(
    out: &mut impl Write,
    (step, time_s): (u32, T),
    p: Pose<T>,
    c: WheelSpeeds<T>,
    duty_right: u16,
    duty_left: u16,
) -> fmt::Result {
    writeln!(
        out,
        "s {step} {time_s:?} {:?} {:?} {:?} {:?} {:?} {duty_right} {duty_left}",
        p.x_m, p.y_m, p.theta_rad, c.right_radps, c.left_radps
    )
}

/// The `summary`, `motors` and `result` lines.
fn write_summary<T: fmt::Debug + Copy>(out: &mut impl Write, o: &GoalOutcome<T>) -> fmt::Result {
    let s = &o.summary;
    write!(out, "summary reached={} time_to_goal_s=", s.reached)?;
    match s.time_to_goal_s {
        Some(t) => write!(out, "{t:?}")?,
        None => out.write_str("none")?,
    }
    writeln!(
        out,
        " final_error_m={:?} path_length_m={:?} max_wheel_radps={:?} control_effort={:?} \
         duration_s={:?} steps={}",
        s.final_error_m,
        s.path_length_m,
        s.max_wheel_radps,
        s.control_effort,
        s.duration_s,
        s.steps
    )?;
    write_motors(out, &o.right, &o.left)?;
    writeln!(out, "result {}", if o.passed() { "PASS" } else { "FAIL" })
}

/// The `motors` lines.
fn write_motors(
    out: &mut impl Write,
    right: &(RecordingPwm, RecordingPin),
    left: &(RecordingPwm, RecordingPin),
) -> fmt::Result {
    for (name, (pwm, pin)) in [("right", right), ("left", left)] {
        writeln!(
            out,
            "motors {name} duty_writes={} final_duty={} max_duty={} direction_pin_high={} \
             direction_changes={}",
            pwm.writes, pwm.duty, pwm.max_duty, pin.high, pin.changes
        )?;
    }
    Ok(())
}
