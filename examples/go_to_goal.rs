//! The paper's Section IV: drive from (0, 0) to (20 m, 15 m) with the fuzzy controller; case A
//! (no disturbance) by default, case B with `--disturbance`. Writes a CSV of every control
//! step and the paper's figures (SVG) to `--out`; the last line on stdout is a JSON summary.
//!
//! ```text
//! cargo run --release --example go_to_goal                          # case A
//! cargo run --release --example go_to_goal -- --disturbance --seed 7 # case B
//! ```

mod common;

use std::path::PathBuf;

use common::{Kind, fail, numbers};
use fuzzydrive::diffdrive::Pose;
use fuzzydrive::navigator::NavigatorConfig;
use fuzzydrive::scenario::{Scenario, case_b_disturbance_scaled};
use fuzzydrive::sim::Summary;

const HELP: &str = "\
go_to_goal: one closed-loop run of the paper's scenario

USAGE: cargo run --release --example go_to_goal -- [OPTIONS]

OPTIONS:
  --disturbance        case B: process noise on the wheels, measurement noise on the pose
  --noise-scale S      multiply every disturbance σ by S (default 1; implies --disturbance)
  --seed N             seed of the disturbances (default 1)
  --start X,Y,THETA    start pose, m, m, rad (default 0,0,0)
  --goal X,Y           goal, m (default 20,15)
  --controller NAME    fuzzy (default), point (move-to-point), pose (move-to-pose),
                       agile (controllers::AGILE)
  --raw                feed the raw measured pose to the controller (the paper's loop)
  --max-time S         time limit, s (default 120)
  --out DIR            output folder (default out/go_to_goal)
  -h, --help           this text
";

/// The JSON summary: the run's [`Summary`] and what the run was.
#[derive(serde::Serialize)]
struct Report<'a> {
    case: &'a str,
    controller: &'a str,
    seed: u64,
    straight_line_m: f64,
    #[serde(flatten)]
    summary: &'a Summary<f64>,
}

fn main() {
    let mut scenario = Scenario::<f64>::paper_case_a();
    scenario.seed = 1;
    let mut noise: Option<f64> = None;
    let mut kind = Kind::Fuzzy;
    let mut nav = NavigatorConfig::default();
    let mut out = PathBuf::from("out/go_to_goal");

    let mut parser = lexopt::Parser::from_env();
    let value = |p: &mut lexopt::Parser, what: &str| common::option_value(p, what, fail);
    while let Some(arg) = parser.next().unwrap_or_else(|e| fail(&e.to_string())) {
        use lexopt::Arg::{Long, Short};
        match arg {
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
                scenario.seed = s.parse().unwrap_or_else(|_| fail("--seed: bad integer"));
            }
            Long("start") => {
                let [x, y, t] = numbers::<3>(&value(&mut parser, "--start"), "--start");
                scenario.start = Pose::new(x, y, t);
            }
            Long("goal") => {
                let [x, y] = numbers::<2>(&value(&mut parser, "--goal"), "--goal");
                (scenario.goal_x_m, scenario.goal_y_m) = (x, y);
            }
            Long("controller") => {
                kind =
                    Kind::parse(&value(&mut parser, "--controller")).unwrap_or_else(|e| fail(&e));
            }
            Long("raw") => nav = nav.raw(),
            Long("max-time") => {
                let s = value(&mut parser, "--max-time");
                scenario.max_time_s = s.parse().unwrap_or_else(|_| fail("--max-time: bad number"));
            }
            Long("out") => out = PathBuf::from(value(&mut parser, "--out")),
            Short('h') | Long("help") => {
                print!("{HELP}");
                return;
            }
            other => fail(&format!("{}\n\n{HELP}", other.unexpected())),
        }
    }
    if let Some(s) = noise {
        scenario.disturbance = case_b_disturbance_scaled(s);
    }
    let case = if noise.is_some() { "B" } else { "A" };

    let (summary, records) = common::run(kind, scenario, nav, true);

    std::fs::create_dir_all(&out).unwrap_or_else(|e| fail(&format!("{}: {e}", out.display())));
    let csv = out.join("run.csv");
    common::write_csv(&csv, &records).unwrap_or_else(|e| fail(&format!("{}: {e}", csv.display())));
    let what = if noise.is_some() {
        "with disturbances"
    } else {
        "without disturbances"
    };
    let name = kind.label();
    let figures = [
        ("trajectory.svg", format!("Navigation {what} — {name}")),
        ("pose.svg", format!("x, y, θ {what}")),
        ("wheels.svg", format!("Wheel speeds {what}")),
        ("errors.svg", format!("Errors {what}")),
    ];
    for (i, (file, title)) in figures.iter().enumerate() {
        let path = out.join(file);
        let done = match i {
            0 => common::plot_trajectory(&path, title, &records, &scenario),
            1 => common::plot_pose(&path, title, &records),
            2 => common::plot_wheels(&path, title, &records),
            _ => common::plot_errors(&path, title, &records),
        };
        done.unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())));
    }

    println!(
        "case {case}, {}, seed {}: {} after {:.2} s; final error {:.4} m, path {:.3} m (straight line {:.3} m)",
        kind.name(),
        scenario.seed,
        if summary.reached {
            "reached"
        } else {
            "NOT reached"
        },
        summary.time_to_goal_s.unwrap_or(summary.duration_s),
        summary.final_error_m,
        summary.path_length_m,
        scenario.straight_line_m(),
    );
    println!("wrote {} and 4 figures to {}", csv.display(), out.display());
    let json = serde_json::to_string(&Report {
        case,
        controller: kind.name(),
        seed: scenario.seed,
        straight_line_m: scenario.straight_line_m(),
        summary: &summary,
    })
    .unwrap_or_else(|e| fail(&format!("summary: {e}")));
    println!("{json}");
    if !summary.reached {
        std::process::exit(1);
    }
}
