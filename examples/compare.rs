//! The comparison table of the README: the fuzzy controller and the classical baselines on
//! case A and on case B (N seeds, default 1000), through the same harness. Prints Markdown.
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
        "| controller | case | success | time to goal (s) | path length (m) | final error (m) | effort (rad²/s) | max wheel (rad/s) |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for kind in Kind::ALL {
        let (a, _) = common::run(kind, Scenario::paper_case_a(), nav, false);
        println!(
            "| {} | A | {} | {:.2} | {:.3} | {:.4} | {:.0} | {:.2} |",
            kind.label(),
            if a.reached { "1/1" } else { "0/1" },
            a.time_to_goal_s.unwrap_or(f64::NAN),
            a.path_length_m,
            a.final_error_m,
            a.control_effort,
            a.max_wheel_radps
        );
        let b: Vec<_> = (0..runs)
            .into_par_iter()
            .map(|seed| common::run(kind, Scenario::paper_case_b(seed), nav, false).0)
            .collect();
        let ok: Vec<_> = b.iter().filter(|s| s.reached).collect();
        let st = |f: fn(&Summary<f64>) -> f64| Stats::of(ok.iter().map(|s| f(s)).collect());
        let (t, p, e, w) = (
            st(|s| s.time_to_goal_s.unwrap_or(f64::NAN)),
            st(|s| s.path_length_m),
            st(|s| s.final_error_m),
            st(|s| s.control_effort),
        );
        let wmax = b.iter().map(|s| s.max_wheel_radps).fold(0.0, f64::max);
        println!(
            "| {} | B | {}/{} | {:.2} ± {:.2} | {:.3} ± {:.3} | {:.4} (max {:.4}) | {:.0} ± {:.0} | {:.2} |",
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
            wmax
        );
    }
}
