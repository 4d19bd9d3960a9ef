//! Tunes a tracking controller in closed loop on [`Track::TUNING`] and evaluates it before
//! and after on [`Track::EVALUATION`]: the fuzzy tracker's sets (e_y, e_θ and u kept strong
//! partitions mirrored about 0: only the positive peaks move; the rule table stays), or a
//! classical law's gains, on the same cost and budget. The last stdout line is a JSON report (also written to OUT/NAME.json); for the
//! fuzzy tracker OUT/fuzzy.fis and the tuned sets as Rust.
//!
//! ```text
//! cargo run --release -p fuzzydrive-tune --example tune_track -- \
//!     --controller fuzzy --start docs/figures/tuning/tracker_start.fis
//! cargo run --release -p fuzzydrive-tune --example tune_track -- --controller kanayama
//! ```

use std::fmt::Write as _;
use std::path::PathBuf;

use fuzzy_core::fis::Fis;
use fuzzydrive::controllers::TRACKER;
use fuzzydrive_tune::track::{Track, TrackLaw};
use fuzzydrive_tune::{FisSpace, Optimizer, Progress, Settings, Spec, Task, tune};

const HELP: &str = "\
tune_track: tune a tracking controller in closed loop

USAGE: cargo run --release -p fuzzydrive-tune --example tune_track -- [OPTIONS]

OPTIONS:
  --controller NAME   fuzzy (controllers::TRACKER's sets), kanayama (from the soft
                      gains 1,4,4) or linear (from Klancar's 0.9,85)
  --optimizer NAME    de (default), cmaes, pso, tlbo
  --budget N          cost evaluations (default 1000)
  --seed N            the optimiser's seed (default 1)
  --smoothness W      the weight of the command variation in the cost (default 0.2)
  --start FILE.fis    fuzzy: start from these sets (the shapes, rules and options of
                      controllers::TRACKER; default TRACKER itself); the shipped TRACKER
                      was tuned from docs/figures/tuning/tracker_start.fis
  --out DIR           where NAME.json (and fuzzy.fis) go (default out/tune_track)
  -h, --help          this text
";

fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    std::process::exit(2)
}

/// The tuned sets (inputs and output) as the Rust of `Term::new` lines.
fn rust_terms<const NT: usize, const NR: usize>(f: &Fis<f64, 2, 1, NT, NR>) -> String {
    let mut out = String::new();
    for v in f.inputs().iter().chain(f.mamdani_outputs()) {
        let _ = writeln!(out, "// {}", v.name());
        for t in v.terms() {
            let n = t.mf.kind().arity();
            let args: Vec<String> = t.mf.params()[..n]
                .iter()
                .map(|x| format!("{x:.4}"))
                .collect();
            let _ = writeln!(
                out,
                "Term::new(\"{}\", Mf::{}({})),",
                t.name,
                t.mf.kind().constructor(),
                args.join(", ")
            );
        }
    }
    out
}

/// The sets of the file at `path` with `builtin`'s semantics (it must be shaped like
/// `builtin`: [`fuzzydrive_tune::sets_from`]); exits naming what is wrong.
fn start_from<const NT: usize, const NR: usize>(
    path: &std::path::Path,
    builtin: &Fis<f64, 2, 1, NT, NR>,
) -> Fis<f64, 2, 1, NT, NR> {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| fail(&format!("cannot read {}: {e}", path.display())));
    fuzzydrive_tune::sets_from(&text, builtin)
        .unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())))
}

fn main() {
    let mut controller = "fuzzy".to_owned();
    let mut settings = Settings {
        budget: 1000,
        ..Settings::default()
    };
    let mut out = PathBuf::from("out/tune_track");
    let mut smoothness: Option<f64> = None;
    let mut start_file: Option<PathBuf> = None;
    let mut parser = lexopt::Parser::from_env();
    while let Some(arg) = parser.next().unwrap_or_else(|e| fail(&e.to_string())) {
        use lexopt::Arg::{Long, Short};
        fn value_of(parser: &mut lexopt::Parser, what: &str) -> String {
            parser
                .value()
                .ok()
                .and_then(|v| v.into_string().ok())
                .unwrap_or_else(|| fail(&format!("{what} needs a value")))
        }
        fn num<T: std::str::FromStr>(s: &str, what: &str) -> T {
            s.parse()
                .unwrap_or_else(|_| fail(&format!("{what}: bad value {s:?}")))
        }
        match arg {
            Long("controller") => controller = value_of(&mut parser, "--controller"),
            Long("optimizer") => {
                let name = value_of(&mut parser, "--optimizer");
                settings.optimizer = Optimizer::from_name(&name)
                    .unwrap_or_else(|| fail(&format!("--optimizer {name:?}: unknown")));
            }
            Long("budget") => settings.budget = num(&value_of(&mut parser, "--budget"), "--budget"),
            Long("seed") => settings.seed = num(&value_of(&mut parser, "--seed"), "--seed"),
            Long("smoothness") => {
                smoothness = Some(num(&value_of(&mut parser, "--smoothness"), "--smoothness"))
            }
            Long("out") => out = PathBuf::from(value_of(&mut parser, "--out")),
            Long("start") => start_file = Some(PathBuf::from(value_of(&mut parser, "--start"))),
            Short('h') | Long("help") => {
                print!("{HELP}");
                return;
            }
            other => fail(&format!("{}\n\n{HELP}", other.unexpected())),
        }
    }
    std::fs::create_dir_all(&out)
        .unwrap_or_else(|e| fail(&format!("cannot create {}: {e}", out.display())));
    let (mut tuning, mut evaluation) = (Track::TUNING, Track::EVALUATION);
    if let Some(w) = smoothness {
        tuning.smoothness = w;
        evaluation.smoothness = w;
    }
    let mut progress = |p: &Progress| {
        eprint!(
            "\r{} evaluations, best {:.4}   ",
            p.evaluations, p.best_cost
        );
    };
    let report = match controller.as_str() {
        "fuzzy" => {
            let builtin = fuzzydrive_tune::fis_of("tracker", &TRACKER)
                .unwrap_or_else(|e| fail(&e.to_string()));
            let start = match &start_file {
                None => builtin,
                Some(path) => start_from(path, &builtin),
            };
            // Every variable mirrors about 0 and stays a strong partition: the peaks of
            // e_y's and e_θ's positive terms and of u's positive steps move (the table
            // stays the sum of steps; the surface may bend).
            let (mut mirror, _) = Spec::detect_symmetry(&start);
            mirror.push(("u".into(), 0.0));
            let all = vec!["e_y".into(), "e_theta".into(), "u".into()];
            let spec = Spec {
                free: Some(all.clone()),
                partition: all,
                mirror,
                monotone: true,
                ..Spec::default()
            };
            let space = FisSpace::new(&start, &spec).unwrap_or_else(|e| fail(&e.to_string()));
            eprintln!(
                "fuzzy: {} free parameters: {}",
                space.dim(),
                space.names().join(" ")
            );
            let tuned = tune(&space, &tuning, &settings, &mut progress)
                .unwrap_or_else(|e| fail(&e.to_string()));
            eprintln!();
            let first = out.join("fuzzy_start.fis");
            std::fs::write(&first, start.to_string())
                .unwrap_or_else(|e| fail(&format!("cannot write {}: {e}", first.display())));
            let fis = out.join("fuzzy.fis");
            std::fs::write(&fis, tuned.system.to_string())
                .unwrap_or_else(|e| fail(&format!("cannot write {}: {e}", fis.display())));
            let rust = out.join("fuzzy_terms.rs");
            std::fs::write(&rust, rust_terms(&tuned.system))
                .unwrap_or_else(|e| fail(&format!("cannot write {}: {e}", rust.display())));
            serde_json::json!({
                "controller": "fuzzy",
                "smoothness": tuning.smoothness,
                "free": space.names(),
                "initial": tuned.outcome.initial_cost,
                "tuned": tuned.outcome.cost,
                "x": tuned.outcome.x,
                "evaluation_before": evaluation.cost(&start),
                "evaluation_after": evaluation.cost(&tuned.system),
                "evaluations": tuned.outcome.evaluations,
                "seconds": tuned.outcome.seconds,
            })
        }
        "kanayama" | "linear" => {
            let start = if controller == "kanayama" {
                TrackLaw::KANAYAMA_SOFT
            } else {
                TrackLaw::KLANCAR
            };
            // The published presets, and the shipped default (the tuned gains, rounded).
            let presets: &[TrackLaw] = if controller == "kanayama" {
                &[
                    TrackLaw::KANAYAMA_SOFT,
                    TrackLaw::KANAYAMA_PUBLISHED,
                    TrackLaw::KANAYAMA_TUNED,
                ]
            } else {
                &[TrackLaw::KLANCAR, TrackLaw::LINEAR_TUNED]
            };
            let tuned = tune(&start.space(), &tuning, &settings, &mut progress)
                .unwrap_or_else(|e| fail(&e.to_string()));
            eprintln!();
            let presets: Vec<_> = presets
                .iter()
                .map(|p| {
                    serde_json::json!({
                        "gains": p.gains(), "tuning": tuning.cost(p), "evaluation": evaluation.cost(p)
                    })
                })
                .collect();
            serde_json::json!({
                "controller": controller,
                "smoothness": tuning.smoothness,
                "names": start.names(),
                "presets": presets,
                "tuned_gains": tuned.system.gains(),
                "tuned": tuned.outcome.cost,
                "evaluation_after": evaluation.cost(&tuned.system),
                "evaluations": tuned.outcome.evaluations,
                "seconds": tuned.outcome.seconds,
            })
        }
        other => fail(&format!(
            "--controller {other:?}: unknown (fuzzy, kanayama, linear)"
        )),
    };
    let text = serde_json::to_string(&report).expect("plain JSON");
    let path = out.join(format!("{controller}.json"));
    std::fs::write(&path, format!("{text}\n"))
        .unwrap_or_else(|e| fail(&format!("cannot write {}: {e}", path.display())));
    println!("{text}");
}
