//! Trajectory tracking: follow a line, a circle or a figure-eight with the fuzzy tracker or a
//! classical one (Kanayama, the linear law), through the same navigator, plant and noise as
//! go-to-goal. Writes a CSV of every control step and three figures (SVG) to `--out`; the last
//! line on stdout is a JSON summary.
//!
//! ```text
//! cargo run --release --example track                                     # figure-eight, fuzzy
//! cargo run --release --example track -- --reference circle --controller kanayama --disturbance
//! cargo run --release --example track -- --start 0,0.5,0.5                # an offset start
//! ```

mod common;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use common::{
    LIGHT, MEASURED, ORANGE, REFERENCE, ROBOT_COLOUR, TrackController as Choice, fail, numbers,
};
use fuzzydrive::baselines::{Kanayama, LinearTracker};
use fuzzydrive::diffdrive::{Pose, TrackingErrors, WheelSpeeds};
use fuzzydrive::navigator::NavigatorConfig;
use fuzzydrive::scenario::ROBOT;
use fuzzydrive::tracking::{Course, TrackRecord, TrackSimulation, TrackSummary, TrackTask};

const HELP: &str = "\
track: one closed-loop run of trajectory tracking

USAGE: cargo run --release --example track -- [OPTIONS]

OPTIONS:
  --reference NAME     line (0.5 m/s along x), circle (radius 2 m, 0.5 m/s) or figure8
                       (half-width 3 m, period 40 s; default); all start at the origin
  --controller NAME    fuzzy (controllers::TRACKER, default), kanayama or linear
  --gains A,B[,C]      the classical gains: kanayama K_x,K_y,K_theta (default the tuned
                       0.913,5.49,3.42; the soft set is 1,4,4, the published 10,64,16),
                       linear zeta,g (default the tuned 0.466,5.66; the book's is 0.9,85)
  --disturbance        case B's process and measurement noise
  --noise-scale S      multiply every disturbance σ by S (default 1; implies --disturbance)
  --seed N             seed of the disturbances (default 1)
  --start X,Y,THETA    true start pose, m, m, rad (default: on the reference)
  --duration S         length of the run, s (default 60; the steady window starts at 10 s)
  --raw                feed the raw measured pose to the controller
  --out DIR            output folder (default out/track)
  -h, --help           this text
";

/// The JSON summary: what the run was, and its [`TrackSummary`].
#[derive(serde::Serialize)]
struct Report<'a> {
    reference: &'a str,
    controller: &'a str,
    gains: Vec<f64>,
    seed: u64,
    noise_scale: f64,
    start: [f64; 3],
    #[serde(flatten)]
    summary: &'a TrackSummary<f64>,
}

fn main() {
    let mut course = Course::<f64>::figure_eight();
    let mut controller = "fuzzy".to_string();
    let mut gains: Option<Vec<f64>> = None;
    let mut noise: Option<f64> = None;
    let mut seed = 1;
    let mut start: Option<Pose<f64>> = None;
    let mut duration = 60.0;
    let mut nav = NavigatorConfig::default();
    let mut out = PathBuf::from("out/track");

    let mut parser = lexopt::Parser::from_env();
    let value = |p: &mut lexopt::Parser, what: &str| common::option_value(p, what, fail);
    while let Some(arg) = parser.next().unwrap_or_else(|e| fail(&e.to_string())) {
        use lexopt::Arg::{Long, Short};
        match arg {
            Long("reference") => {
                let name = value(&mut parser, "--reference");
                course = Course::named(&name).unwrap_or_else(|| {
                    fail(&format!(
                        "--reference {name}: expected line, circle or figure8"
                    ))
                });
            }
            Long("controller") => controller = value(&mut parser, "--controller"),
            Long("gains") => {
                let s = value(&mut parser, "--gains");
                let v: Result<Vec<f64>, _> = s.split(',').map(|x| x.trim().parse()).collect();
                gains = Some(v.unwrap_or_else(|_| fail(&format!("--gains {s}: bad number"))));
            }
            Long("disturbance") => noise = Some(noise.unwrap_or(1.0)),
            Long("noise-scale") => {
                let s = value(&mut parser, "--noise-scale");
                noise = Some(
                    s.parse()
                        .unwrap_or_else(|_| fail("--noise-scale: bad number")),
                );
            }
            Long("seed") => {
                let s = value(&mut parser, "--seed");
                seed = s.parse().unwrap_or_else(|_| fail("--seed: bad integer"));
            }
            Long("start") => {
                let [x, y, t] = numbers::<3>(&value(&mut parser, "--start"), "--start");
                start = Some(Pose::new(x, y, t));
            }
            Long("duration") => {
                let s = value(&mut parser, "--duration");
                duration = s.parse().unwrap_or_else(|_| fail("--duration: bad number"));
            }
            Long("raw") => nav = nav.raw(),
            Long("out") => out = PathBuf::from(value(&mut parser, "--out")),
            Short('h') | Long("help") => {
                print!("{HELP}");
                return;
            }
            other => fail(&format!("{}\n\n{HELP}", other.unexpected())),
        }
    }

    let g = ROBOT.geometry;
    let gain_count = |n: usize, what: &str| {
        if let Some(v) = &gains {
            if v.len() != n {
                fail(&format!("--gains: {what} takes {n} gains, got {}", v.len()));
            }
        }
    };
    let choice = match controller.as_str() {
        "fuzzy" => {
            if gains.is_some() {
                fail("--gains: the fuzzy tracker has no gains to set");
            }
            Choice::fuzzy()
        }
        "kanayama" => {
            gain_count(3, "kanayama");
            Choice::Kanayama(match &gains {
                Some(v) => Kanayama::try_new(g, v[0], v[1], v[2])
                    .unwrap_or_else(|e| fail(&format!("--gains: {e}"))),
                None => Kanayama::tuned(g),
            })
        }
        "linear" => {
            gain_count(2, "linear");
            Choice::Linear(match &gains {
                Some(v) => LinearTracker::try_new(g, v[0], v[1])
                    .unwrap_or_else(|e| fail(&format!("--gains: {e}"))),
                None => LinearTracker::tuned(g),
            })
        }
        other => fail(&format!(
            "--controller {other}: expected fuzzy, kanayama or linear"
        )),
    };
    let used_gains = choice.gains();

    let mut task = TrackTask::on(course);
    task.duration_s = duration;
    if let Some(s) = noise {
        task = task.with_noise(s, seed);
    } else {
        task.seed = seed;
    }
    if let Some(p) = start {
        task.start = p;
    }
    let sim = TrackSimulation::try_new(ROBOT, task, nav, choice).unwrap_or_else(|e| {
        let hint = match e.parameter() {
            "reference" => " (the reference is too fast or turns too tightly for the robot)",
            "duration_s" => " (--duration)",
            "start" => " (--start)",
            _ => "",
        };
        fail(&format!("bad configuration: {e}{hint}"))
    });
    let mut records = Vec::new();
    let summary = sim.run(|r| records.push(*r));

    std::fs::create_dir_all(&out).unwrap_or_else(|e| fail(&format!("{}: {e}", out.display())));
    let csv = out.join("run.csv");
    write_csv(&csv, &records).unwrap_or_else(|e| fail(&format!("{}: {e}", csv.display())));
    let what = format!("{} — {controller}", course.name());
    for (file, done) in [
        (
            "path.svg",
            plot_path(&out.join("path.svg"), &what, &records),
        ),
        (
            "errors.svg",
            plot_errors(&out.join("errors.svg"), &what, &records),
        ),
        (
            "wheels.svg",
            plot_wheels(&out.join("wheels.svg"), &what, &records),
        ),
    ] {
        done.unwrap_or_else(|e| fail(&format!("{file}: {e}")));
    }

    println!(
        "{} with {controller}, seed {seed}: RMS error {:.4} m (steady, from {} s: {:.4} m, at most {:.4} m), effort {:.0}, command variation {:.1}",
        course.name(),
        summary.rms_error_m,
        task.settle_s,
        summary.rms_error_steady_m,
        summary.max_error_steady_m,
        summary.control_effort,
        summary.command_variation,
    );
    println!("wrote {} and 3 figures to {}", csv.display(), out.display());
    let json = serde_json::to_string(&Report {
        reference: course.name(),
        controller: &controller,
        gains: used_gains,
        seed,
        noise_scale: noise.unwrap_or(0.0),
        start: [task.start.x_m, task.start.y_m, task.start.theta_rad],
        summary: &summary,
    })
    .unwrap_or_else(|e| fail(&format!("summary: {e}")));
    println!("{json}");
}

/// One CSV row per control step.
fn write_csv(path: &Path, records: &[TrackRecord<f64>]) -> std::io::Result<()> {
    let mut s = String::from(
        "t_s,x_m,y_m,theta_rad,ref_x_m,ref_y_m,ref_theta_rad,ref_v_mps,ref_omega_radps,\
         e_x_m,e_y_m,e_theta_rad,meas_x_m,meas_y_m,meas_theta_rad,est_x_m,est_y_m,est_theta_rad,\
         est_e_x_m,est_e_y_m,est_e_theta_rad,cmd_right_radps,cmd_left_radps,right_radps,left_radps\n",
    );
    for r in records {
        let (e, d, rf) = (&r.true_errors, &r.decision, &r.true_errors.reference);
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.time_s,
            r.pose.x_m,
            r.pose.y_m,
            r.pose.theta_rad,
            rf.pose.x_m,
            rf.pose.y_m,
            rf.pose.theta_rad,
            rf.twist.v_mps,
            rf.twist.omega_radps,
            e.e_x_m,
            e.e_y_m,
            e.e_theta_rad,
            r.measured.x_m,
            r.measured.y_m,
            r.measured.theta_rad,
            d.estimate.x_m,
            d.estimate.y_m,
            d.estimate.theta_rad,
            d.errors.e_x_m,
            d.errors.e_y_m,
            d.errors.e_theta_rad,
            d.command.right_radps,
            d.command.left_radps,
            r.wheels.right_radps,
            r.wheels.left_radps,
        );
    }
    std::fs::write(path, s)
}

type Err = Box<dyn std::error::Error>;

fn noisy(records: &[TrackRecord<f64>]) -> bool {
    records.iter().any(|r| r.measured != r.pose)
}

/// The path against the reference (and the measurements, if noisy).
fn plot_path(path: &Path, what: &str, records: &[TrackRecord<f64>]) -> Result<(), Err> {
    let mut curves = Vec::new();
    if noisy(records) {
        let m = records.iter().map(|r| (r.measured.x_m, r.measured.y_m));
        curves.push(("measured (every 5th)", MEASURED, m.collect()));
    }
    let rf = records.iter().map(|r| {
        let p = r.true_errors.reference.pose;
        (p.x_m, p.y_m)
    });
    curves.push(("reference", REFERENCE, rf.collect()));
    let robot = records.iter().map(|r| (r.pose.x_m, r.pose.y_m));
    curves.push(("robot", ROBOT_COLOUR, robot.collect()));
    common::plot_paths(
        path,
        &format!("Path against the reference: {what}"),
        &curves,
    )
}

fn series(records: &[TrackRecord<f64>], f: impl Fn(&TrackRecord<f64>) -> f64) -> Vec<(f64, f64)> {
    records.iter().map(|r| (r.time_s, f(r))).collect()
}

/// e_x, e_y and e_θ over time: true, and as the controller saw them (if noisy).
fn plot_errors(path: &Path, what: &str, records: &[TrackRecord<f64>]) -> Result<(), Err> {
    let panel = |name: &'static str, f: fn(&TrackingErrors<f64>) -> f64| {
        let mut curves = Vec::new();
        if noisy(records) {
            curves.push((
                "controller's (estimate)",
                ORANGE,
                series(records, |r| f(&r.decision.errors)),
            ));
        }
        curves.push(("true", ROBOT_COLOUR, series(records, |r| f(&r.true_errors))));
        (name, curves)
    };
    common::plot_panels(
        path,
        &format!("Tracking errors: {what}"),
        &[
            panel("e_x, along (m)", |e| e.e_x_m),
            panel("e_y, across (m)", |e| e.e_y_m),
            panel("e_θ, heading (rad)", |e| e.e_theta_rad),
        ],
    )
}

/// Wheel speeds over time: commanded, actual mean per control period, and the reference's
/// feed-forward.
fn plot_wheels(path: &Path, what: &str, records: &[TrackRecord<f64>]) -> Result<(), Err> {
    let g = ROBOT.geometry;
    let wheel = |pick: fn(WheelSpeeds<f64>) -> f64| {
        vec![
            (
                "actual (mean per 10 ms)",
                LIGHT,
                series(records, |r| pick(r.wheels)),
            ),
            (
                "feed-forward",
                REFERENCE,
                series(records, |r| {
                    pick(g.wheel_speeds(r.true_errors.reference.twist))
                }),
            ),
            (
                "commanded",
                ROBOT_COLOUR,
                series(records, |r| pick(r.decision.command)),
            ),
        ]
    };
    common::plot_panels(
        path,
        &format!("Wheel speeds: {what}"),
        &[
            ("right wheel (rad/s)", wheel(|w| w.right_radps)),
            ("left wheel (rad/s)", wheel(|w| w.left_radps)),
        ],
    )
}
