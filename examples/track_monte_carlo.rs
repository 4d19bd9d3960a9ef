//! Many seeded tracking runs: every reference (line, circle, figure-eight) × every tracking
//! controller (the fuzzy tracker; Kanayama and the linear law with their tuned and their
//! published gains), on the same seeds, in parallel. From on the reference under case-B
//! noise, and (with `--offsets`) from the four offset starts (±0.5 m across, ±0.5 rad) without
//! noise. Prints a markdown table; the last line on stdout is a JSON summary.
//!
//! ```text
//! cargo run --release --example track_monte_carlo                  # 1000 seeds
//! cargo run --release --example track_monte_carlo -- --runs 100 --offsets
//! ```

mod common;

use std::time::Instant;

use common::{Stats, TrackController, fail, track_controllers};
use fuzzydrive::navigator::NavigatorConfig;
use fuzzydrive::scenario::ROBOT;
use fuzzydrive::tracking::{Course, TrackSimulation, TrackSummary, TrackTask};
use rayon::prelude::*;

const HELP: &str = "\
track_monte_carlo: seeded tracking runs of every reference and controller

USAGE: cargo run --release --example track_monte_carlo -- [OPTIONS]

OPTIONS:
  --runs N             seeds per reference and controller (default 1000), FIRST..FIRST+N
  --first-seed FIRST   first seed (default 0)
  --noise-scale S      multiply every case-B σ by S (default 1)
  --offsets            also the four offset starts without noise
  --threads N          worker threads (default: all cores)
  -h, --help           this text
";

/// A run that ends more than this far from the reference (steady RMS) lost it, m.
const LOST_M: f64 = 0.1;

#[derive(serde::Serialize)]
struct Row {
    reference: &'static str,
    controller: &'static str,
    gains: Vec<f64>,
    runs: usize,
    lost: usize,
    rms_error_steady_m: Stats,
    max_error_steady_m: Stats,
    rms_error_m: Stats,
    control_effort: Stats,
    command_variation: Stats,
    saturated_fraction: Stats,
}

fn row(
    reference: &'static str,
    controller: &'static str,
    c: &TrackController,
    s: &[TrackSummary<f64>],
) -> Row {
    let of = |f: fn(&TrackSummary<f64>) -> f64| Stats::of(s.iter().map(f).collect());
    Row {
        reference,
        controller,
        gains: c.gains(),
        runs: s.len(),
        lost: s.iter().filter(|s| s.rms_error_steady_m > LOST_M).count(),
        rms_error_steady_m: of(|s| s.rms_error_steady_m),
        max_error_steady_m: of(|s| s.max_error_steady_m),
        rms_error_m: of(|s| s.rms_error_m),
        control_effort: of(|s| s.control_effort),
        command_variation: of(|s| s.command_variation),
        saturated_fraction: of(|s| s.saturated_fraction),
    }
}

fn run(task: TrackTask<f64, Course<f64>>, c: TrackController) -> TrackSummary<f64> {
    TrackSimulation::try_new(ROBOT, task, NavigatorConfig::default(), c)
        .unwrap_or_else(|e| fail(&format!("bad configuration: {e}")))
        .run(|_| {})
}

fn print_table(title: &str, rows: &[Row]) {
    println!("\n{title}\n");
    println!(
        "| reference | controller | runs | lost | steady RMS, mean (p95) | steady max, mean | effort, mean | command variation, mean | saturated |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        println!(
            "| {} | {} | {} | {} | {:.2} mm ({:.2}) | {:.2} mm | {:.0} | {:.1} | {:.3} |",
            r.reference,
            r.controller,
            r.runs,
            r.lost,
            r.rms_error_steady_m.mean * 1e3,
            r.rms_error_steady_m.p95 * 1e3,
            r.max_error_steady_m.mean * 1e3,
            r.control_effort.mean,
            r.command_variation.mean,
            r.saturated_fraction.mean,
        );
    }
}

fn main() {
    let (mut runs, mut first, mut scale, mut offsets, mut threads) =
        (1000u64, 0u64, 1.0_f64, false, 0usize);
    let mut parser = lexopt::Parser::from_env();
    let value = |p: &mut lexopt::Parser, what: &str| common::option_value(p, what, fail);
    while let Some(arg) = parser.next().unwrap_or_else(|e| fail(&e.to_string())) {
        use lexopt::Arg::{Long, Short};
        fn bad<T>(what: &str) -> T {
            fail(&format!("{what}: bad number"))
        }
        match arg {
            Long("runs") => {
                runs = value(&mut parser, "--runs")
                    .parse()
                    .unwrap_or_else(|_| bad("--runs"))
            }
            Long("first-seed") => {
                first = value(&mut parser, "--first-seed")
                    .parse()
                    .unwrap_or_else(|_| bad("--first-seed"));
            }
            Long("noise-scale") => {
                scale = value(&mut parser, "--noise-scale")
                    .parse()
                    .unwrap_or_else(|_| bad("--noise-scale"));
            }
            Long("offsets") => offsets = true,
            Long("threads") => {
                threads = value(&mut parser, "--threads")
                    .parse()
                    .unwrap_or_else(|_| bad("--threads"));
            }
            Short('h') | Long("help") => {
                print!("{HELP}");
                return;
            }
            other => fail(&format!("{}\n\n{HELP}", other.unexpected())),
        }
    }
    if !(scale >= 0.0 && f64::is_finite(scale)) {
        fail("--noise-scale: must be finite and >= 0");
    }
    if threads > 0 {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build_global()
            .unwrap_or_else(|e| fail(&e.to_string()));
    }
    let t0 = Instant::now();
    let controllers = track_controllers();
    let mut noisy = Vec::new();
    let mut offset_rows = Vec::new();
    for course in Course::<f64>::all() {
        for (name, c) in &controllers {
            let s: Vec<TrackSummary<f64>> = (first..first + runs)
                .into_par_iter()
                .map(|seed| run(TrackTask::on(course).with_noise(scale, seed), *c))
                .collect();
            noisy.push(row(course.name(), name, c, &s));
            if offsets {
                let s: Vec<TrackSummary<f64>> =
                    [(0.5, 0.5), (-0.5, -0.5), (0.5, -0.5), (-0.5, 0.5)]
                        .into_par_iter()
                        .map(|(a, h)| run(TrackTask::on(course).with_offset(a, h), *c))
                        .collect();
                offset_rows.push(row(course.name(), name, c, &s));
            }
        }
    }
    print_table(
        &format!(
            "From on the reference, case-B noise × {scale}, seeds {first}..{} (60 s, steady from 10 s):",
            first + runs
        ),
        &noisy,
    );
    if offsets {
        print_table(
            "From 0.5 m across and 0.5 rad off, each side, without noise:",
            &offset_rows,
        );
    }
    let seconds = t0.elapsed().as_secs_f64();
    println!(
        "\n{} runs in {seconds:.1} s on {} threads",
        noisy
            .iter()
            .chain(&offset_rows)
            .map(|r| r.runs)
            .sum::<usize>(),
        rayon::current_num_threads()
    );
    let json = serde_json::json!({
        "runs": runs,
        "first_seed": first,
        "noise_scale": scale,
        "noisy": noisy,
        "offsets": offset_rows,
        "seconds": seconds,
    });
    println!("{json}");
}
