//! The failed seeds of the rare-failure battery (README, "Rare failures":
//! `bash scripts/rare_failures.sh`), pinned: the first five seeds of case B at 3× noise that
//! each controller failed, run as the battery runs them (the default navigator, judged on the
//! true state), with how each failed.
//!
//! Two ways, and the test tells them apart by the run's own record:
//!
//! * **orbit**: the paper's controller circles a goal that is abeam and close (README,
//!   "Limits"): still driving at the time limit, its path more than twice the straight line;
//! * **stopped outside**: the arrival latch fired on an estimate within 5 cm of the goal while
//!   the true position was more than the 0.1 m tolerance away (at 3× noise the estimate's σ is
//!   about 2.4 cm per axis), and the robot stayed there; its path is that of a success.
//!
//! A change that fixes one of these (or fails it another way) makes this test fail: then the
//! README's table is out of date too. The seeds also run without a navigator fault.

use fuzzydrive::baselines::{MoveToPoint, MoveToPose};
use fuzzydrive::controllers::{AGILE, Fuzzy, PAPER};
use fuzzydrive::navigator::{Controller, NavigatorConfig};
use fuzzydrive::scenario::{ROBOT, Scenario, case_b_disturbance_scaled};
use fuzzydrive::sim::{Simulation, Summary};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum How {
    Orbit,
    StoppedOutside,
    /// Neither (or a success): what the README's table does not say.
    Other,
}

fn run<C: Controller<f64>>(
    seed: u64,
    controller: impl FnOnce(&Scenario<f64>) -> C,
) -> Summary<f64> {
    let mut sc = Scenario::paper_case_b(seed);
    sc.disturbance = case_b_disturbance_scaled(3.0);
    let c = controller(&sc);
    Simulation::try_new(ROBOT, sc, NavigatorConfig::default(), c)
        .expect("valid")
        .run(|_| {})
}

fn how(s: &Summary<f64>, straight_m: f64) -> How {
    let at_limit = s.duration_s >= 120.0 - 1e-9;
    let stopped = s.final_command.right_radps == 0.0 && s.final_command.left_radps == 0.0;
    match (s.reached, at_limit, stopped) {
        (false, true, false) if s.path_length_m > 2.0 * straight_m => How::Orbit,
        (false, true, true) if s.final_error_m > 0.1 && s.path_length_m < 1.5 * straight_m => {
            How::StoppedOutside
        }
        _ => How::Other,
    }
}

#[track_caller]
fn check(name: &str, seeds: [(u64, How); 5], summary: impl Fn(u64) -> Summary<f64>) {
    let straight_m = Scenario::<f64>::paper_case_b(0).straight_line_m();
    for (seed, expected) in seeds {
        let s = summary(seed);
        assert!(s.fault.is_none(), "{name}, seed {seed}: {s:?}");
        assert_eq!(how(&s, straight_m), expected, "{name}, seed {seed}: {s:?}");
    }
}

#[test]
fn the_papers_controller() {
    use How::{Orbit, StoppedOutside};
    check(
        "fuzzy",
        [
            (254, Orbit),
            (334, Orbit),
            (553, Orbit),
            (830, Orbit),
            (924, StoppedOutside),
        ],
        |seed| run(seed, |_| Fuzzy::new(PAPER)),
    );
}

#[test]
fn agile() {
    use How::StoppedOutside as S;
    check(
        "agile",
        [(6140, S), (8279, S), (17266, S), (27307, S), (29279, S)],
        |seed| run(seed, |_| Fuzzy::new(AGILE)),
    );
}

#[test]
fn move_to_point() {
    use How::StoppedOutside as S;
    check(
        "move-to-point",
        [(811, S), (1953, S), (4894, S), (5715, S), (6594, S)],
        |seed| run(seed, |_| MoveToPoint::corke(ROBOT.geometry)),
    );
}

#[test]
fn move_to_pose() {
    use How::{Other, StoppedOutside as S};
    check(
        "move-to-pose",
        // 11898 stopped outside too, and the wheel noise of 3× case B moved the robot at rest
        // back inside the tolerance in its last second (0.026 m from the goal at 120 s).
        [(1614, S), (8416, S), (9291, S), (9390, S), (11898, Other)],
        |seed| {
            run(seed, |sc| {
                let heading = (sc.goal_y_m - sc.start.y_m).atan2(sc.goal_x_m - sc.start.x_m);
                MoveToPose::standard(ROBOT.geometry, heading).expect("finite")
            })
        },
    );
}
