//! The host side of the firmware check (`examples/firmware`): runs the device's mission (the
//! paper's case B in `f32`, the motor adapter into recording stand-ins) on the host and prints
//! the same trace, or compares it with a trace the firmware printed under QEMU.
//!
//! The mission is the very file the firmware runs (`examples/firmware/src/mission.rs`, included
//! below), on the same library code; only the compiler's target differs.
//!
//! ```text
//! cargo run --release --example device_trajectory -- --controller q16          # print
//! cargo run --release --example device_trajectory -- --controller f32 --compare out/firmware/m4f-f32.log
//! ```
//!
//! `--compare` exits 0 when the traces are bit-identical (every line the same text, and the
//! trace prints every number in shortest round-trip form, so equal text is equal bits), for
//! both controllers, and the device reported `result PASS`. On a difference it reports the
//! first differing line and, for the diagnosis, the largest position difference.

mod common;
#[path = "firmware/src/mission.rs"]
#[allow(
    dead_code,
    reason = "shared with the firmware, which uses all of it; the host needs less"
)]
mod mission;

use std::path::PathBuf;
use std::process::ExitCode;

use mission::Controller;

const HELP: &str = "\
device_trajectory: the firmware's closed loop (paper case B, f32 plant) on the host

USAGE: cargo run --release --example device_trajectory -- [OPTIONS]

OPTIONS:
  --controller NAME   f32 (PAPER_F32, default), q16 (PAPER_Q16), agile-f32 (AGILE_F32),
                      agile-q16 (AGILE_Q16), track-f32 (TRACKER_F32 on the figure-eight) or
                      track-q16 (TRACKER_Q16)
  --seed N            disturbance seed (default 1, as the firmware)
  --compare FILE      compare with the trace the firmware printed (lines starting with '#' are
                      ignored); exit 1 unless they are bit-identical
  -h, --help          this text
";

fn fail(msg: &str) -> ! {
    eprintln!("device_trajectory: {msg}\n\n{HELP}");
    std::process::exit(2)
}

fn main() -> ExitCode {
    let mut controller = Controller::F32;
    let mut seed = mission::SEED;
    let mut compare: Option<PathBuf> = None;
    let mut parser = lexopt::Parser::from_env();
    let value = |p: &mut lexopt::Parser, what: &str| common::option_value(p, what, fail);
    while let Some(arg) = parser.next().unwrap_or_else(|e| fail(&e.to_string())) {
        use lexopt::Arg::{Long, Short};
        match arg {
            Long("controller") => {
                let name = value(&mut parser, "--controller");
                controller = Controller::from_name(&name)
                    .unwrap_or_else(|| fail(&format!("unknown controller {name:?}")));
            }
            Long("seed") => {
                seed = value(&mut parser, "--seed")
                    .parse()
                    .unwrap_or_else(|_| fail("--seed: bad number"));
            }
            Long("compare") => compare = Some(value(&mut parser, "--compare").into()),
            Short('h') | Long("help") => {
                print!("{HELP}");
                return ExitCode::SUCCESS;
            }
            other => fail(&format!("unexpected argument {other:?}")),
        }
    }

    let mut host = String::new();
    let outcome = match mission::run(&mut host, controller, seed) {
        Ok(o) => o,
        Err(e) => fail(&e.to_string()),
    };
    let Some(path) = compare else {
        print!("{host}");
        return if outcome.passed() {
            ExitCode::SUCCESS
        } else {
            ExitCode::FAILURE
        };
    };
    let device = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())));
    let report = compare_traces(&host, &device);
    println!(
        "{} controller, seed {seed}, {}: {}",
        controller.name(),
        path.display(),
        report.text
    );
    if report.ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// The verdict of [`compare_traces`].
struct Report {
    ok: bool,
    text: String,
}

/// The trace's lines without comments and blank lines (QEMU may end lines with `\r\n`).
fn lines(trace: &str) -> Vec<&str> {
    trace
        .lines()
        .map(str::trim_end)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .collect()
}

/// The fields of an `s` line: step, then the six numbers.
fn sample(line: &str) -> Option<(u32, [f32; 6])> {
    let mut it = line.strip_prefix("s ")?.split(' ');
    let k = it.next()?.parse().ok()?;
    let mut v = [0.0; 6];
    for x in &mut v {
        *x = it.next()?.parse().ok()?;
    }
    Some((k, v))
}

fn compare_traces(host: &str, device: &str) -> Report {
    let (h, d) = (lines(host), lines(device));
    let passed = d.last() == Some(&"result PASS");
    let samples = h.iter().filter(|l| l.starts_with("s ")).count();
    if h == d {
        return Report {
            ok: passed,
            text: format!(
                "bit-identical ({} lines, {samples} samples{})",
                h.len(),
                if passed { "" } else { "; but the run FAILED" }
            ),
        };
    }
    let first = h
        .iter()
        .zip(&d)
        .position(|(a, b)| a != b)
        .unwrap_or(h.len().min(d.len()));
    // Not a tolerance, a diagnosis: how far apart the positions are at the samples both have.
    let ds: Vec<_> = d.iter().filter_map(|l| sample(l)).collect();
    let mut worst = 0.0_f64;
    let mut common = 0;
    for (k, hv) in h.iter().filter_map(|l| sample(l)) {
        if let Some((_, dv)) = ds.iter().find(|(j, _)| *j == k) {
            common += 1;
            for i in 1..=2 {
                worst = worst.max((f64::from(hv[i]) - f64::from(dv[i])).abs());
            }
        }
    }
    Report {
        ok: false,
        text: format!(
            "NOT bit-identical: first difference at line {} (host {:?}, device {:?}); \
             {common} common samples, max |Δx|, |Δy| = {worst:.3e} m{}",
            first + 1,
            h.get(first).copied().unwrap_or("<end>"),
            d.get(first).copied().unwrap_or("<end>"),
            if passed { "" } else { "; the run FAILED" }
        ),
    }
}
