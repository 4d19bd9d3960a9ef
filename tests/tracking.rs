//! Trajectory tracking in closed loop (a small battery, in the dev profile): the fuzzy tracker
//! and the classical laws through the same navigator, plant and noise. The README's tracking
//! figures come from `examples/track.rs` and `examples/track_monte_carlo.rs`; the limits here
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

/// From 0.5 m across and 0.5 rad off, each side, the three default controllers (the fuzzy
/// tracker, Kanayama's and the linear law with their tuned gains) converge on every
/// reference: steady RMS below 2 cm without noise (measured over these 30 s runs: at most
/// 4.1 mm, the linear law on the figure-eight, where the feed-forward lags through the
/// motors).
#[test]
fn offset_starts_converge() {
    let g = ROBOT.geometry;
    for course in Course::<f64>::all() {
        for (across, heading) in [(0.5, 0.5), (-0.5, -0.5), (0.5, -0.5), (-0.5, 0.5)] {
            let task = short(TrackTask::on(course).with_offset(across, heading));
            let fuzzy = run(task, Tracker::new(&TRACKER, g));
            let kanayama = run(task, Kanayama::tuned(g));
            let linear = run(task, LinearTracker::tuned(g));
            for (name, s) in [("fuzzy", fuzzy), ("kanayama", kanayama), ("linear", linear)] {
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

/// On the reference under case-B noise (3 references × seeds 0–7, 60 s as in the Monte
/// Carlo), against the better classical tracker (Kanayama's law with its tuned gains; the
/// linear law is behind both): the fuzzy tracker's steady RMS error is no larger, and its
/// command variation and control effort are within the 1.2×. Measured on this
/// battery: RMS 0.981 ×, variation 0.998 ×, effort 1.000 ×. The margin is small (the
/// 1000-seed means: 0.97–0.98 ×), so the battery is not smaller: on 2 seeds of 30 s the
/// fuzzy tracker is 1.7 % behind.
#[test]
fn under_noise_on_the_reference() {
    const SEEDS: u64 = 8;
    let g = ROBOT.geometry;
    // (steady RMS, command variation, control effort), summed over the runs.
    let mut sums = [[0.0; 3]; 3];
    for course in Course::<f64>::all() {
        for seed in 0..SEEDS {
            let task = TrackTask::on(course).with_noise(1.0, seed);
            let runs = [
                run(task, Tracker::new(&TRACKER, g)),
                run(task, Kanayama::tuned(g)),
                run(task, LinearTracker::tuned(g)),
            ];
            assert!(runs[0].rms_error_steady_m < 0.02, "{:?}", runs[0]);
            for (sum, s) in sums.iter_mut().zip(&runs) {
                sum[0] += s.rms_error_steady_m;
                sum[1] += s.command_variation;
                sum[2] += s.control_effort;
            }
        }
    }
    let [fuzzy, kanayama, linear] = sums;
    let ratio = |k: usize| fuzzy[k] / kanayama[k];
    eprintln!(
        "fuzzy / kanayama: RMS {:.4}, variation {:.4}, effort {:.4}; linear / kanayama RMS {:.4}",
        ratio(0),
        ratio(1),
        ratio(2),
        linear[0] / kanayama[0]
    );
    assert!(linear[0] > kanayama[0], "{linear:?} {kanayama:?}");
    assert!(
        ratio(0) <= 1.0,
        "steady RMS: fuzzy {fuzzy:?}, kanayama {kanayama:?}"
    );
    assert!(ratio(1) < 1.2, "command variation: {fuzzy:?}, {kanayama:?}");
    assert!(ratio(2) < 1.2, "control effort: {fuzzy:?}, {kanayama:?}");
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
