//! The comparison tables of the README: the fuzzy controllers and the classical baselines on
//! case A and on case B (N seeds, default 1000), and on the goals close by (0.2–2 m in every
//! direction from four headings), through the same harness. Prints Markdown.
//!
//! ```text
//! cargo run --release --example compare [-- --runs N]
//! ```

mod common;

use common::{Kind, Stats, fail};
use fuzzydrive::navigator::NavigatorConfig;
use fuzzydrive::scenario::Scenario;
use fuzzydrive::sim::Summary;
use rayon::prelude::*;

fn main() {
    let mut runs = 1000u64;
    let mut parser = lexopt::Parser::from_env();
    while let Some(arg) = parser.next().unwrap_or_else(|e| fail(&e.to_string())) {
        match arg {
            lexopt::Arg::Long("runs") => {
                let v = parser.value().ok().and_then(|v| v.into_string().ok());
                runs = v
                    .and_then(|v| v.parse().ok())
                    .unwrap_or_else(|| fail("--runs needs an integer"));
            }
            lexopt::Arg::Short('h') | lexopt::Arg::Long("help") => {
                println!(
                    "compare: fuzzy vs baselines\n\nUSAGE: cargo run --release --example compare -- [--runs N]"
                );
                return;
            }
            other => fail(&other.unexpected().to_string()),
        }
    }
    let nav = NavigatorConfig::default();
    println!(
        "| controller | case | success | time to goal (s) | path length (m) | final error (m) | effort (rad²/s) | max wheel (rad/s) | command variation (rad/s) | time / lower bound |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for kind in Kind::ALL {
        let (a, _) = common::run(kind, Scenario::paper_case_a(), nav, false);
        println!(
            "| {} | A | {} | {:.2} | {:.3} | {:.4} | {:.0} | {:.2} | {:.1} | {:.3} |",
            kind.label(),
            if a.reached { "1/1" } else { "0/1" },
            a.time_to_goal_s.unwrap_or(f64::NAN),
            a.path_length_m,
            a.final_error_m,
            a.control_effort,
            a.max_wheel_radps,
            a.command_variation,
            a.time_to_goal_s.unwrap_or(f64::NAN) / a.time_lower_bound_s
        );
        let b: Vec<_> = (0..runs)
            .into_par_iter()
            .map(|seed| common::run(kind, Scenario::paper_case_b(seed), nav, false).0)
            .collect();
        let ok: Vec<_> = b.iter().filter(|s| s.reached).collect();
        let st = |f: fn(&Summary<f64>) -> f64| Stats::of(ok.iter().map(|s| f(s)).collect());
        let (t, p, e, w, v, lb) = (
            st(|s| s.time_to_goal_s.unwrap_or(f64::NAN)),
            st(|s| s.path_length_m),
            st(|s| s.final_error_m),
            st(|s| s.control_effort),
            st(|s| s.command_variation),
            st(|s| s.time_to_goal_s.unwrap_or(f64::NAN) / s.time_lower_bound_s),
        );
        let wmax = b.iter().map(|s| s.max_wheel_radps).fold(0.0, f64::max);
        println!(
            "| {} | B | {}/{} | {:.2} ± {:.2} | {:.3} ± {:.3} | {:.4} (max {:.4}) | {:.0} ± {:.0} | {:.2} | {:.1} ± {:.1} | {:.3} |",
            kind.label(),
            ok.len(),
            runs,
            t.mean,
            t.std,
            p.mean,
            p.std,
            e.mean,
            e.max,
            w.mean,
            w.std,
            wmax,
            v.mean,
            v.std,
            lb.mean
        );
    }
    near_goals(nav);
}

/// The goals close by ([`common::near_goals`]): per controller, how many are reached, and the
/// time to goal against move-to-point's on the same case.
fn near_goals(nav: NavigatorConfig<f64>) {
    let cases = common::near_goals();
    let time = |s: &Summary<f64>| s.time_to_goal_s.unwrap_or(f64::NAN);
    let point: Vec<Summary<f64>> = cases
        .par_iter()
        .map(|sc| common::run(Kind::Point, *sc, nav, false).0)
        .collect();
    println!();
    println!(
        "| controller | goals 0.2–2 m, 8 directions, 4 headings | reached | time to goal (s) | time / move-to-point's (mean, max) | path / straight line (max) | time / lower bound |"
    );
    println!("|---|---|---|---|---|---|---|");
    for kind in Kind::ALL {
        let runs: Vec<Summary<f64>> = cases
            .par_iter()
            .map(|sc| common::run(kind, *sc, nav, false).0)
            .collect();
        let ok: Vec<usize> = (0..runs.len()).filter(|&i| runs[i].reached).collect();
        let ratio = Stats::of(
            ok.iter()
                .map(|&i| time(&runs[i]) / time(&point[i]))
                .collect(),
        );
        let t = Stats::of(ok.iter().map(|&i| time(&runs[i])).collect());
        let path = Stats::of(
            ok.iter()
                .map(|&i| runs[i].path_length_m / cases[i].straight_line_m())
                .collect(),
        );
        let lb = Stats::of(
            ok.iter()
                .map(|&i| time(&runs[i]) / runs[i].time_lower_bound_s)
                .collect(),
        );
        println!(
            "| {} | {} | {}/{} | {:.2} (max {:.2}) | {:.3}, {:.3} | {:.3} | {:.3} |",
            kind.label(),
            cases.len(),
            ok.len(),
            cases.len(),
            t.mean,
            t.max,
            ratio.mean,
            ratio.max,
            path.max,
            lb.mean
        );
    }
}
