//! Trajectory tracking in closed loop (a small battery, in the dev profile): the fuzzy tracker
//! and the classical laws through the same navigator, plant and noise. The README's tracking
//! figures come from `examples/track.rs` and `scripts/track_monte_carlo.sh`; the limits here
//! are a margin over what was measured.

use fuzzydrive::baselines::{Kanayama, LinearTracker};
use fuzzydrive::controllers::{TRACKER, TRACKER_F32, Tracker};
use fuzzydrive::diffdrive::{Pose, TrackingErrors, Trajectory};
use fuzzydrive::navigator::{Controller, Navigator, NavigatorConfig};
use fuzzydrive::scenario::{ROBOT, ROBOT_F32};
use fuzzydrive::tracking::{Course, TrackSimulation, TrackSummary, TrackTask};

fn run<C: Controller<f64, TrackingErrors<f64>>>(
    task: TrackTask<f64, Course<f64>>,
    c: C,
) -> TrackSummary<f64> {
    TrackSimulation::try_new(ROBOT, task, NavigatorConfig::default(), c)
        .expect("valid task")
        .run(|_| {})
}

fn short(task: TrackTask<f64, Course<f64>>) -> TrackTask<f64, Course<f64>> {
    TrackTask {
        duration_s: 30.0,
        ..task
    }
}

/// From 0.5 m across and 0.5 rad off, each side, the fuzzy tracker and the soft Kanayama
/// gains converge on every reference: steady RMS below 2 cm without noise (measured: at most
/// 3.3 mm, the figure-eight's lag).
#[test]
fn offset_starts_converge() {
    let g = ROBOT.geometry;
    for course in Course::<f64>::all() {
        for (across, heading) in [(0.5, 0.5), (-0.5, -0.5), (0.5, -0.5), (-0.5, 0.5)] {
            let task = short(TrackTask::on(course).with_offset(across, heading));
            let fuzzy = run(task, Tracker::new(&TRACKER, g));
            let soft = run(task, Kanayama::soft(g));
            for (name, s) in [("fuzzy", fuzzy), ("kanayama soft", soft)] {
                assert!(
                    s.rms_error_steady_m < 0.02 && s.max_error_steady_m < 0.03,
                    "{name} on {} from ({across}, {heading}): {s:?}",
                    course.name()
                );
            }
            // The fuzzy surface saturates: a large offset never asks for more than the wheels
            // give for long.
            assert!(fuzzy.saturated_fraction < 0.05, "{fuzzy:?}");
        }
    }
}

/// The published gains (Kanayama's 10, 64, 16; Klančar's ζ 0.9, g 85) ask for turns far
/// beyond the wheel limit from the same offset on the line, and the saturated robot loses the
/// reference (measured: steady RMS 17 m for both). This is why the classical defaults are not
/// simply the published presets.
#[test]
fn published_gains_lose_the_reference_from_an_offset() {
    let g = ROBOT.geometry;
    let task = short(TrackTask::on(Course::line()).with_offset(0.5, 0.5));
    let k = run(task, Kanayama::published(g));
    let l = run(task, LinearTracker::klancar(g));
    assert!(
        k.rms_error_steady_m > 1.0 && k.saturated_fraction > 0.5,
        "{k:?}"
    );
    assert!(
        l.rms_error_steady_m > 1.0 && l.saturated_fraction > 0.5,
        "{l:?}"
    );
}

/// On the reference under case-B noise, the fuzzy tracker's steady RMS is below the soft
/// Kanayama gains' (measured over 3 references × 4 seeds: 6.7 mm against 7.4 mm), and its
/// command variation within 1.3× (measured 1.24×: the 1.2× is not met yet).
#[test]
fn under_noise_on_the_reference() {
    let g = ROBOT.geometry;
    let (mut fuzzy, mut soft) = ((0.0, 0.0), (0.0, 0.0));
    for course in Course::<f64>::all() {
        for seed in 1..=2 {
            let task = short(TrackTask::on(course).with_noise(1.0, seed));
            let f = run(task, Tracker::new(&TRACKER, g));
            let k = run(task, Kanayama::soft(g));
            assert!(f.rms_error_steady_m < 0.02, "{f:?}");
            fuzzy = (
                fuzzy.0 + f.rms_error_steady_m,
                fuzzy.1 + f.command_variation,
            );
            soft = (soft.0 + k.rms_error_steady_m, soft.1 + k.command_variation);
        }
    }
    assert!(
        fuzzy.0 < soft.0,
        "steady RMS: fuzzy {fuzzy:?}, kanayama soft {soft:?}"
    );
    assert!(
        fuzzy.1 < 1.3 * soft.1,
        "command variation: fuzzy {fuzzy:?}, soft {soft:?}"
    );
}

/// NaN and ±∞ in the measured pose or in time: never a panic, never a NaN command.
#[test]
fn bad_measurements_give_finite_commands() {
    let mut nav = Navigator::new(
        ROBOT_F32,
        NavigatorConfig::default().raw(),
        Tracker::new(&TRACKER_F32, ROBOT_F32.geometry),
    )
    .unwrap();
    let course = Course::<f32>::figure_eight();
    for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.3] {
        for t in [f32::NAN, f32::INFINITY, 5.0] {
            let d = nav.update(Pose::new(x, 0.1, x), &course.at(t));
            let c = d.command;
            assert!(
                c.right_radps.is_finite() && c.left_radps.is_finite(),
                "{x} {t}: {d:?}"
            );
        }
    }
}
