//! The control step linked without a reachable panic: `scripts/firmware.sh` checks that this
//! binary's symbol table has no panic handler (`rust_begin_unwind`) and no
//! `core::panicking::*` function, while `control_step` is there.
//!
//! `control_step` is what the robot runs every 10 ms: the [`Navigator`] (pose estimate, goal
//! errors, arrival latch, the paper's controller, saturation) and the motor adapter into the
//! PWM stand-ins. `main` feeds it the measurements of the closed loop of case B (the
//! [`Simulation`]'s plant and disturbances, also linked) until the goal is reached, so the
//! whole loop is covered. Nothing is formatted (the formatting machinery has panic paths of its
//! own); the verdict is the exit status and a fixed line.
//!
//! The linker removes every function that nothing calls, so if any path of the loop could
//! panic, the handler would be in the binary. It is not: the optimiser proved every bounds
//! check, division and `unwrap` on the way unreachable.
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m_rt::entry;
use cortex_m_semihosting::hio;
use fuzzydrive::controllers::{AGILE_F32, Fuzzy, PAPER_F32};
use fuzzydrive::diffdrive::Pose;
use fuzzydrive::fixed_point::{AGILE_Q16, PAPER_Q16};
use fuzzydrive::navigator::{self, Decision, Goal, Navigator, NavigatorConfig};
use fuzzydrive::scenario::{ROBOT_F32, Scenario};
use fuzzydrive::sim::Simulation;
use fuzzydrive_firmware::mission::{self, StandInDrive};
use fuzzydrive_firmware::{CONTROLLER, Controller, board};

/// One control step of the robot: decide, then set both motors.
#[inline(never)]
fn control_step<C: navigator::Controller<f32>>(
    navigator: &mut Navigator<f32, C>,
    drive: &mut StandInDrive,
    measured: Pose<f32>,
    goal: &Goal<f32>,
) -> Decision<f32> {
    let decision = navigator.update(measured, goal);
    let Ok(_) = drive.apply(decision.command);
    decision
}

/// Case B to the end, the robot's side through [`control_step`]; `true` if the goal was
/// reached and the motors are at rest.
fn run<C: navigator::Controller<f32> + Copy>(controller: C) -> bool {
    let scenario = Scenario::<f32>::paper_case_b(black_box(mission::SEED));
    let config = NavigatorConfig::default();
    let Ok(mut sim) = Simulation::try_new(ROBOT_F32, scenario, config, controller) else {
        return false;
    };
    let Ok(mut navigator) = Navigator::new(ROBOT_F32, config, controller) else {
        return false;
    };
    let mut drive = mission::stand_in_drive();
    let goal = scenario.goal();
    let mut same = true;
    while let Some(record) = sim.step() {
        // The robot's own navigator sees the same measurement and must decide the same.
        let decision = control_step(&mut navigator, &mut drive, record.measured, &goal);
        same &= decision.command == record.decision.command;
    }
    let (right, left) = drive.release();
    let at_rest = right.release().0.duty == 0 && left.release().0.duty == 0;
    same && at_rest && sim.summary().reached
}

#[entry]
fn main() -> ! {
    // Both number types of the build's design are linked (the choice goes through
    // `black_box`); the other design is not (`cfg!` is a constant).
    let q16 = matches!(
        black_box(CONTROLLER),
        Controller::Q16 | Controller::AgileQ16
    );
    let passed = match (cfg!(feature = "agile"), q16) {
        (false, false) => run(Fuzzy::new(&PAPER_F32)),
        (false, true) => run(Fuzzy::new(&PAPER_Q16)),
        (true, false) => run(Fuzzy::new(&AGILE_F32)),
        (true, true) => run(Fuzzy::new(&AGILE_Q16)),
    };
    if let Ok(mut out) = hio::hstdout() {
        let _ = out.write_all(if passed {
            b"panic_free: case B reached through control_step, motors at rest\n"
        } else {
            b"panic_free: FAILED\n"
        });
    }
    board::exit(passed)
}

// Unreachable: the check is that the linker dropped them.
fuzzydrive_firmware::fault_handlers!(quiet);
