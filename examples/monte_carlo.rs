//! Many seeded runs of case B (default 1000), in parallel, with a progress bar. Success is
//! judged on the true state: within 0.1 m of the goal, staying there (and at rest) for 1 s.
//! Writes one CSV row per run to `--out`; the last line on stdout is a JSON summary.
//!
//! ```text
//! cargo run --release --example monte_carlo                 # 1000 seeds of case B
//! cargo run --release --example monte_carlo -- --check      # exit 1 unless all succeed
//! cargo run --release --example monte_carlo -- --random     # random start poses and goals
//! ```

mod common;

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

use common::{Kind, Stats, fail};
use fuzzydrive::navigator::{Feedback, NavigatorConfig};
use fuzzydrive::scenario::{Scenario, case_b_disturbance_scaled};
use fuzzydrive::sim::Summary;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;

const HELP: &str = "\
monte_carlo: many seeded closed-loop runs

USAGE: cargo run --release --example monte_carlo -- [OPTIONS]

OPTIONS:
  --runs N             number of runs (default 1000), seeds FIRST..FIRST+N
  --first-seed FIRST   first seed (default 0)
  --noise-scale S      multiply every case-B σ by S (default 1; 0 is case A)
  --random             random start pose (heading uniform in (−π, π], position in
                       [−10, 10]² m) and goal (5 to 30 m away in a uniform direction)
  --controller NAME    fuzzy (default), point (move-to-point), pose (move-to-pose),
                       agile (controllers::AGILE)
  --raw                feed the raw measured pose to the controller (the paper's loop)
  --threads N          worker threads (default: all cores)
  --check              exit with status 1 unless every run succeeds
  --out DIR            output folder (default out/monte_carlo)
  -h, --help           this text
";

fn scenario(seed: u64, scale: f64, random: bool) -> Scenario<f64> {
    let mut s = if random {
        Scenario::random(seed)
    } else {
        Scenario::paper_case_b(seed)
    };
    s.disturbance = case_b_disturbance_scaled(scale);
    s
}

fn main() {
    let (mut runs, mut first, mut scale, mut random, mut check) =
        (1000u64, 0u64, 1.0, false, false);
    let mut kind = Kind::Fuzzy;
    let mut nav = NavigatorConfig::default();
    let mut threads = 0usize;
    let mut out = PathBuf::from("out/monte_carlo");
    let mut parser = lexopt::Parser::from_env();
    let value = |p: &mut lexopt::Parser, what: &str| common::option_value(p, what, fail);
    fn parse<T: std::str::FromStr>(s: &str, what: &str) -> T {
        s.parse()
            .unwrap_or_else(|_| fail(&format!("{what}: bad value {s:?}")))
    }
    while let Some(arg) = parser.next().unwrap_or_else(|e| fail(&e.to_string())) {
        use lexopt::Arg::{Long, Short};
        match arg {
            Long("runs") => runs = parse(&value(&mut parser, "--runs"), "--runs"),
            Long("first-seed") => {
                first = parse(&value(&mut parser, "--first-seed"), "--first-seed")
            }
            Long("noise-scale") => {
                scale = parse(&value(&mut parser, "--noise-scale"), "--noise-scale")
            }
            Long("random") => random = true,
            Long("controller") => {
                kind =
                    Kind::parse(&value(&mut parser, "--controller")).unwrap_or_else(|e| fail(&e));
            }
            Long("raw") => nav = nav.raw(),
            Long("threads") => threads = parse(&value(&mut parser, "--threads"), "--threads"),
            Long("check") => check = true,
            Long("out") => out = PathBuf::from(value(&mut parser, "--out")),
            Short('h') | Long("help") => {
                print!("{HELP}");
                return;
            }
            other => fail(&format!("{}\n\n{HELP}", other.unexpected())),
        }
    }
    if threads > 0 {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build_global()
            .unwrap_or_else(|e| fail(&e.to_string()));
    }

    let bar = ProgressBar::with_draw_target(Some(runs), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} elapsed, eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let started = Instant::now();
    let results: Vec<(Scenario<f64>, Summary<f64>)> = (first..first + runs)
        .into_par_iter()
        .map(|seed| {
            let sc = scenario(seed, scale, random);
            let (summary, _) = common::run(kind, sc, nav, false);
            bar.inc(1);
            (sc, summary)
        })
        .collect();
    bar.finish_and_clear();
    let wall_s = started.elapsed().as_secs_f64();

    std::fs::create_dir_all(&out).unwrap_or_else(|e| fail(&format!("{}: {e}", out.display())));
    let mut csv = String::from(
        "seed,start_x_m,start_y_m,start_theta_rad,goal_x_m,goal_y_m,reached,time_to_goal_s,\
         final_error_m,path_length_m,straight_line_m,max_wheel_radps,control_effort,duration_s,\
         command_variation,time_lower_bound_s\n",
    );
    for (sc, s) in &results {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            sc.seed,
            sc.start.x_m,
            sc.start.y_m,
            sc.start.theta_rad,
            sc.goal_x_m,
            sc.goal_y_m,
            u8::from(s.reached),
            s.time_to_goal_s.unwrap_or(f64::NAN),
            s.final_error_m,
            s.path_length_m,
            sc.straight_line_m(),
            s.max_wheel_radps,
            s.control_effort,
            s.duration_s,
            s.command_variation,
            s.time_lower_bound_s
        );
    }
    let csv_path = out.join("runs.csv");
    std::fs::write(&csv_path, csv)
        .unwrap_or_else(|e| fail(&format!("{}: {e}", csv_path.display())));

    let ok: Vec<_> = results.iter().filter(|(_, s)| s.reached).collect();
    let failed: Vec<u64> = results
        .iter()
        .filter(|(_, s)| !s.reached)
        .map(|(sc, _)| sc.seed)
        .collect();
    let stat = |f: &dyn Fn(&Scenario<f64>, &Summary<f64>) -> f64| {
        Stats::of(ok.iter().map(|(sc, s)| f(sc, s)).collect())
    };
    let time = stat(&|_, s| s.time_to_goal_s.unwrap_or(f64::NAN));
    let error = stat(&|_, s| s.final_error_m);
    let path = stat(&|_, s| s.path_length_m);
    let ratio = stat(&|sc, s| s.path_length_m / sc.straight_line_m());
    let effort = stat(&|_, s| s.control_effort);
    let variation = stat(&|_, s| s.command_variation);
    let bound = stat(&|_, s| s.time_lower_bound_s);
    let to_bound = stat(&|_, s| s.time_to_goal_s.unwrap_or(f64::NAN) / s.time_lower_bound_s);
    let worst_error = results
        .iter()
        .map(|(_, s)| s.final_error_m)
        .fold(0.0, f64::max);

    println!(
        "{} of {} runs reached the goal ({}, {}case B × {scale}{}); {:.1} s wall on {} threads",
        ok.len(),
        runs,
        kind.name(),
        if random {
            "random starts and goals, "
        } else {
            ""
        },
        if nav.feedback == Feedback::Raw {
            ", raw feedback"
        } else {
            ""
        },
        wall_s,
        rayon::current_num_threads(),
    );
    println!(
        "time to goal {:.2} ± {:.2} s (max {:.2}); final error {:.4} m (max {:.4}); path {:.3} m, \
         ratio to straight line ≤ {:.4}; effort {:.0} rad²/s",
        time.mean, time.std, time.max, error.mean, worst_error, path.mean, ratio.max, effort.mean
    );
    println!(
        "command variation {:.1} ± {:.1} rad/s; time to goal / lower bound {:.3} (max {:.3})",
        variation.mean, variation.std, to_bound.mean, to_bound.max
    );
    let faults = results.iter().filter(|(_, s)| s.fault.is_some()).count();
    if !failed.is_empty() {
        println!(
            "failed seeds (first 20): {:?}; {faults} stopped by a navigator fault",
            &failed[..failed.len().min(20)]
        );
    }
    println!("wrote {}", csv_path.display());
    let json = serde_json::json!({
        "controller": kind.name(),
        "runs": runs,
        "first_seed": first,
        "noise_scale": scale,
        "random_starts": random,
        "raw_feedback": nav.feedback == Feedback::Raw,
        "reached": ok.len(),
        "success_rate": ok.len() as f64 / runs.max(1) as f64,
        "failed_seeds": &failed[..failed.len().min(20)],
        "faults": faults,
        "time_to_goal_s": time,
        "final_error_m": error,
        "max_final_error_m": worst_error,
        "path_length_m": path,
        "path_ratio": ratio,
        "control_effort": effort,
        "command_variation": variation,
        "time_lower_bound_s": bound,
        "time_to_bound_ratio": to_bound,
        "wall_time_s": wall_s,
        "threads": rayon::current_num_threads(),
    });
    println!("{json}");
    if check && !failed.is_empty() {
        std::process::exit(1);
    }
}
