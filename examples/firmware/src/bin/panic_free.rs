//! The control step linked without a reachable panic: `scripts/firmware.sh` checks that this
//! binary's symbol table has no panic handler (`rust_begin_unwind`) and no
//! `core::panicking::*` function, while `control_step` is there.
//!
//! `control_step` is what the robot runs every 10 ms: the library's [`ControlLoop::step`],
//! the one the board firmwares run too: the [`Navigator`] (fault checks, pose estimate, goal
//! errors, arrival latch, the paper's controller, saturation) and the motor adapter into the
//! PWM stand-ins. `main` feeds it the measurements of the closed loop of case B (the
//! [`Simulation`]'s plant and disturbances, also linked) until the goal is reached, so the
//! whole loop is covered. Nothing is formatted (the formatting machinery has panic paths of its
//! own); the verdict is the exit status and a fixed line.
//!
//! With the feature `fixed`, `control_step` in Q16.16 throughout (navigator, controller,
//! duty; the simulation closing the loop in Q16 too): the binary then links no floating-point
//! routine at all, which `scripts/firmware.sh` checks.
//!
//! With the feature `track`, `track_step` instead: the same navigator with the fuzzy tracker
//! (`TRACKER_F32` and `TRACKER_Q16`) against the figure-eight's reference at the step's time,
//! fed by the tracking simulation of the firmware's tracking run.
//!
//! The linker removes every function that nothing calls, so if any path of the loop could
//! panic, the handler would be in the binary. It is not: the optimiser proved every bounds
//! check, division and `unwrap` on the way unreachable.
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m_rt::entry;
use cortex_m_semihosting::hio;
use fuzzydrive::control_loop::ControlLoop;
use fuzzydrive::controllers::{AGILE_F32, Fuzzy, PAPER_F32, TRACKER_F32, Tracker};
use fuzzydrive::diffdrive::{Float, Pose, Reference, TrackingErrors, Trajectory};
use fuzzydrive::fixed_point::{AGILE_Q16, PAPER_Q16, TRACKER_Q16};
use fuzzydrive::navigator::{self, Decision, Goal, Measurement, Navigator, NavigatorConfig};
use fuzzydrive::scenario::{ROBOT_F32, ROBOT_Q16, Robot as RobotConfig, Scenario};
use fuzzydrive::sim::Simulation;
use fuzzydrive::tracking::{Course, TrackSimulation, TrackTask};
use fuzzydrive_firmware::mission::{self, StandInMotor};
use fuzzydrive_firmware::{CONTROLLER, Controller, board};

/// The robot's loop: the navigator and the stand-in motors.
type Robot<C, T = f32> = ControlLoop<T, C, StandInMotor, StandInMotor>;

/// One control step of the robot: decide, then set both motors.
#[inline(never)]
fn control_step<T: Float, C: navigator::Controller<T>>(
    robot: &mut Robot<C, T>,
    measured: Pose<T>,
    goal: &Goal<T>,
    period_s: T,
) -> Decision<T> {
    let m = Measurement::pose(measured, period_s);
    let Ok(decision) = robot.step(m, goal);
    decision
}

/// Case B to the end with `robot` (`f32`, or everything in Q16 with the feature `fixed`), the
/// robot's side through [`control_step`]; `true` if the goal was reached and the motors are
/// at rest.
fn run<T: Float, C: navigator::Controller<T> + Copy>(robot: RobotConfig<T>, controller: C) -> bool {
    let scenario = Scenario::<T>::paper_case_b(black_box(mission::SEED));
    let config = NavigatorConfig::default();
    let Ok(mut sim) = Simulation::try_new(robot, scenario, config, controller) else {
        return false;
    };
    let Ok(navigator) = Navigator::new(robot, config, controller) else {
        return false;
    };
    let period_s = robot.control_period_s;
    let mut robot = ControlLoop::new(navigator, mission::stand_in_drive());
    let goal = scenario.goal();
    let mut same = true;
    while let Some(record) = sim.step() {
        // The robot's own navigator sees the same measurement and must decide the same.
        let decision = control_step(&mut robot, record.measured, &goal, period_s);
        same &= decision.command == record.decision.command;
    }
    let (right, left) = robot.release().1.release();
    let at_rest = right.release().0.duty == 0 && left.release().0.duty == 0;
    same && at_rest && sim.summary().reached
}

/// One control step of the tracking robot: decide against the reference, set both motors.
#[inline(never)]
fn track_step<C: navigator::Controller<f32, TrackingErrors<f32>>>(
    robot: &mut Robot<C>,
    measured: Pose<f32>,
    reference: &Reference<f32>,
) -> Decision<f32, TrackingErrors<f32>> {
    let m = Measurement::pose(measured, ROBOT_F32.control_period_s);
    let Ok(decision) = robot.step(m, reference);
    decision
}

/// The firmware's tracking run to the end, the robot's side through [`track_step`]; `true`
/// if every decision was the simulation's and the steady RMS error is below 2 cm.
fn run_track<C: navigator::Controller<f32, TrackingErrors<f32>> + Copy>(controller: C) -> bool {
    let course = Course::<f32>::figure_eight();
    let task = TrackTask::on(course).with_noise(1.0, black_box(mission::SEED));
    let config = NavigatorConfig::default();
    let Ok(mut sim) = TrackSimulation::try_new(ROBOT_F32, task, config, controller) else {
        return false;
    };
    let Ok(navigator) = Navigator::new(ROBOT_F32, config, controller) else {
        return false;
    };
    let mut robot = ControlLoop::new(navigator, mission::stand_in_drive());
    let mut same = true;
    while let Some(record) = sim.step() {
        let reference = course.at(record.time_s);
        let decision = track_step(&mut robot, record.measured, &reference);
        same &= decision.command == record.decision.command;
    }
    same && sim.summary().rms_error_steady_m < 0.02
}

#[entry]
fn main() -> ! {
    // Both number types of the build's design are linked (the choice goes through
    // `black_box`); the other design is not (`cfg!` is a constant).
    let q16 = matches!(
        black_box(CONTROLLER),
        Controller::Q16 | Controller::AgileQ16 | Controller::TrackQ16
    );
    let g = ROBOT_F32.geometry;
    let passed = match (cfg!(feature = "track"), cfg!(feature = "agile"), q16) {
        // Everything in Q16: no floating point in the binary (`scripts/firmware.sh`).
        _ if cfg!(feature = "fixed") => run(ROBOT_Q16, Fuzzy::new(&PAPER_Q16)),
        (true, _, false) => run_track(Tracker::new(&TRACKER_F32, g)),
        (true, _, true) => run_track(Tracker::new(&TRACKER_Q16, g)),
        (false, false, false) => run(ROBOT_F32, Fuzzy::new(&PAPER_F32)),
        (false, false, true) => run(ROBOT_F32, Fuzzy::new(&PAPER_Q16)),
        (false, true, false) => run(ROBOT_F32, Fuzzy::new(&AGILE_F32)),
        (false, true, true) => run(ROBOT_F32, Fuzzy::new(&AGILE_Q16)),
    };
    if let Ok(mut out) = hio::hstdout() {
        let _ = out.write_all(match (passed, cfg!(feature = "track")) {
            (true, false) => b"panic_free: case B reached through control_step, motors at rest\n",
            (true, true) => b"panic_free: the figure-eight tracked through track_step\n",
            (false, _) => b"panic_free: FAILED\n",
        });
    }
    board::exit(passed)
}

// Unreachable: the check is that the linker dropped them.
fuzzydrive_firmware::fault_handlers!(quiet);
