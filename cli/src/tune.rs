//! `fuzzydrive tune`: fit a model's membership functions to rows of data, or tune them
//! against the closed-loop go-to-goal battery.

use std::path::{Path, PathBuf};

use fuzzy_core::fis::{Fis, FisReal, Format};
use fuzzydrive_tune::goal::GoToGoal;
use fuzzydrive_tune::{
    Dataset, FisSpace, FitTask, Metric, Optimizer, Progress, Settings, Spec, TuneError, tune,
};

use fuzzydrive::battery::Score;

use crate::model::{self, Error, MAX_INPUTS, MAX_OUTPUTS, MAX_RULES, MAX_TERMS};

/// What `fuzzydrive tune` was asked to do.
#[derive(Clone, Debug)]
pub struct Options {
    /// The `.fis` file to start from.
    pub model: PathBuf,
    /// What the cost is.
    pub job: Job,
    /// Where the tuned `.fis` file goes (written only when tuning has finished).
    pub out: PathBuf,
    /// Optimiser, budget, seed, threads.
    pub settings: Settings,
    /// Variables whose parameters are free (`None`: all).
    pub free: Option<Vec<String>>,
    /// Parameters fixed although their variable is free.
    pub fix: Vec<String>,
    /// `PARAM=LO:HI` bounds.
    pub bounds: Vec<String>,
    /// Tie the go-to-goal symmetry found in the model.
    pub symmetric: bool,
    /// Variables kept strong partitions.
    pub partition: Vec<String>,
    /// The Mamdani defuzzifier the model is tuned with (MATLAB's 101 points by default).
    pub defuzz: model::DefuzzChoice,
    /// Keep the model's monotone directions (hard constraint).
    pub monotone: bool,
}

/// What `fuzzydrive tune` minimises.
#[derive(Clone, Debug)]
pub enum Job {
    /// Fit rows of data.
    Data {
        /// The data file (inputs, then target outputs, per row).
        data: PathBuf,
        /// The share of rows held out for validation.
        validation: f64,
        /// The training cost.
        metric: Metric,
    },
    /// The closed-loop go-to-goal battery ([`GoToGoal`]): the model's inputs are the angle
    /// error and the distance, its outputs the right and left wheel speeds, in that order.
    GoToGoal(GoToGoal),
}

/// What a finished run reports (the JSON line).
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The training cost of the model as given.
    pub initial_cost: f64,
    /// The training cost of the tuned model.
    pub tuned_cost: f64,
    /// Cost evaluations.
    pub evaluations: usize,
    /// Wall-clock seconds of the optimisation.
    pub seconds: f64,
    /// The optimiser's name.
    pub optimizer: &'static str,
    /// The seed.
    pub seed: u64,
    /// The task's name (`data` or `go-to-goal`).
    pub task: &'static str,
    /// RMSE on the training rows, before and after (data fitting).
    pub train_rmse: Option<(f64, f64)>,
    /// The battery's score before and after (go-to-goal).
    pub scores: Option<(Score, Score)>,
    /// RMSE on the validation rows, before and after (`None` without validation rows).
    pub validation_rmse: Option<(f64, f64)>,
    /// Free parameters, and what symmetry tied.
    pub notes: Vec<String>,
}

impl Report {
    /// The JSON object: the costs, evaluations, time, optimiser, seed and the tuned
    /// model's training and validation RMSE.
    pub fn json(&self) -> String {
        let num = |x: f64| {
            if x.is_finite() {
                format!("{x}")
            } else {
                "null".to_owned()
            }
        };
        let mut json = format!(
            "{{\"task\":\"{}\",\"initial_cost\":{},\"tuned_cost\":{},\"evaluations\":{},\"seconds\":{},\"optimizer\":\"{}\",\"seed\":{}",
            self.task,
            num(self.initial_cost),
            num(self.tuned_cost),
            self.evaluations,
            num(self.seconds),
            self.optimizer,
            self.seed,
        );
        if let Some(train) = self.train_rmse {
            json += &format!(
                ",\"train_rmse\":{},\"validation_rmse\":{},\"initial_train_rmse\":{},\"initial_validation_rmse\":{}",
                num(train.1),
                self.validation_rmse.map_or("null".into(), |v| num(v.1)),
                num(train.0),
                self.validation_rmse.map_or("null".into(), |v| num(v.0)),
            );
        }
        if let Some((before, after)) = &self.scores {
            let score = |s: &Score| {
                format!(
                    "{{\"runs\":{},\"failures\":{},\"mean_time_s\":{},\"time_ratio\":{},\"path_ratio\":{},\"effort_ratio\":{},\"smoothness_ratio\":{}}}",
                    s.runs,
                    s.failures,
                    num(s.mean_time_s),
                    num(s.time_ratio),
                    num(s.path_ratio),
                    num(s.effort_ratio),
                    num(s.smoothness_ratio)
                )
            };
            json += &format!(
                ",\"initial_score\":{},\"tuned_score\":{}",
                score(before),
                score(after)
            );
        }
        json + "}"
    }
}

/// The optimiser named `name`.
///
/// # Errors
/// An unknown name (the message lists the known ones).
pub fn optimizer(name: &str) -> Result<Optimizer, Error> {
    Optimizer::from_name(name).ok_or_else(|| {
        Error::new(format!(
            "--optimizer '{name}': unknown (known: {})",
            Optimizer::ALL.map(Optimizer::name).join(", ")
        ))
    })
}

/// Parses `PARAM=LO:HI`.
fn bound(spec: &str) -> Result<(String, f64, f64), Error> {
    let bad = || {
        Error::new(format!(
            "--bound '{spec}': expected PARAM=LO:HI (for example angle_error.Z.1=-2:-0.5)"
        ))
    };
    let (name, range) = spec.split_once('=').ok_or_else(bad)?;
    let (lo, hi) = range.split_once(':').ok_or_else(bad)?;
    let lo: f64 = lo.trim().parse().map_err(|_| bad())?;
    let hi: f64 = hi.trim().parse().map_err(|_| bad())?;
    Ok((name.trim().to_owned(), lo, hi))
}

/// Runs the tuning and writes `options.out` when it has finished; `progress` sees each
/// generation.
///
/// # Errors
/// A model or data file that cannot be read or does not fit (the message names the file and
/// line, or the parameter), bad settings, or a failed write.
pub fn run(
    options: &Options,
    progress: &mut (dyn FnMut(&Progress) + Send),
) -> Result<Report, Error> {
    // What cannot be written is said before the search, not after it.
    if Format::from_extension(&options.out.to_string_lossy()) == Some(Format::Fcl) {
        return Err(Error::new(format!(
            "{}: FCL is read, not written: give a path ending in .fis or .fll",
            options.out.display()
        )));
    }
    // The tuner works in the standard tier (its search spaces copy the model).
    let m = model::load::<f64>(&options.model).map_err(|e| {
        if e.is_capacity() {
            Error::new(format!(
                "{e}; `tune` works within these (the other commands read larger models)"
            ))
        } else {
            e
        }
    })?;
    let m = model::with_defuzz(m, options.defuzz)?;
    let origin = options.model.display().to_string();
    let in_model = |e: TuneError| Error::new(format!("{origin}: {e}"));
    let (spec, mut notes) = spec(options, &m)?;
    let report = |initial_cost, outcome: &fuzzydrive_tune::Outcome, task, notes| Report {
        task,
        initial_cost,
        tuned_cost: outcome.cost,
        evaluations: outcome.evaluations,
        seconds: outcome.seconds,
        optimizer: options.settings.optimizer.name(),
        seed: options.settings.seed,
        train_rmse: None,
        validation_rmse: None,
        scores: None,
        notes,
    };
    let (report, text) = match &options.job {
        Job::Data {
            data,
            validation,
            metric,
        } => {
            let text = std::fs::read_to_string(data)
                .map_err(|e| Error::new(format!("cannot read {}: {e}", data.display())))?;
            let (ni, no) = (m.inputs().len(), m.n_outputs());
            let mut names: Vec<&str> = m.inputs().iter().map(|v| v.name().as_str()).collect();
            names.extend((0..no).filter_map(|o| m.output(o)).map(|(n, _)| n.as_str()));
            let rows = Dataset::parse(&text, ni, no, Some(&names)).map_err(|e| match e {
                TuneError::Data { line, reason } => {
                    Error::new(format!("{}:{line}: {reason}", data.display()))
                }
                other => Error::new(other.to_string()),
            })?;
            let (train, valid) = rows
                .split(*validation, options.settings.seed)
                .map_err(|e| Error::new(format!("--validation: {e}")))?;
            let space = FisSpace::<MAX_INPUTS, MAX_OUTPUTS, MAX_TERMS, MAX_RULES>::new(&m, &spec)
                .map_err(in_model)?;
            notes.push(free_note(&space.names()));
            let fit = FitTask {
                data: &train,
                metric: *metric,
            };
            let tuned = tune(&space, &fit, &options.settings, progress).map_err(in_model)?;
            let rmse = |d: &Dataset, f: &model::Model| {
                FitTask {
                    data: d,
                    metric: Metric::Rmse,
                }
                .error(f)
            };
            let mut r = report(fit.error(&m), &tuned.outcome, "data", notes);
            r.train_rmse = Some((rmse(&train, &m), rmse(&train, &tuned.system)));
            r.validation_rmse =
                (!valid.is_empty()).then(|| (rmse(&valid, &m), rmse(&valid, &tuned.system)));
            (r, text_as(&tuned.system, &options.out)?)
        }
        Job::GoToGoal(task) => {
            let (ni, no) = (m.inputs().len(), m.n_outputs());
            if (ni, no) != (2, 2) {
                return Err(Error::new(format!(
                    "{origin}: --task go-to-goal needs 2 inputs (angle error, distance) and 2 outputs (right, left wheel speed); the model has {ni} and {no}"
                )));
            }
            // The same system at the task's shape (2 inputs, 2 outputs): the writer's text
            // reads back exactly (`.fis`, or FLL for what `.fis` cannot hold, such as some
            // hedges), with the firing floor and the defuzzifier chosen.
            let format = if m.writable_as(Format::Fis) {
                Format::Fis
            } else {
                Format::Fll
            };
            let mut text = String::new();
            m.write_as(format, &mut text)
                .map_err(|_| Error::new(format!("{origin}: cannot be written as .fis or FLL")))?;
            let mut g = Fis::<f64, 2, 2, MAX_TERMS, MAX_RULES>::parse_any(&text, |_| {})
                .and_then(|g| {
                    g.with_firing_floor(m.firing_floor())
                        .map_err(|e| fuzzy_core::fis::FisError {
                            line: 0,
                            kind: fuzzy_core::fis::FisErrorKind::Config(e),
                        })
                })
                .map_err(|e| Error::new(format!("{origin}: {e}")))?;
            if let fuzzy_core::fis::FisEngine::Mamdani(e) = &m.engine {
                g = g
                    .with_defuzz(e.defuzz())
                    .map_err(|e| Error::new(format!("{origin}: {e}")))?;
            }
            let space = FisSpace::new(&g, &spec).map_err(in_model)?;
            notes.push(free_note(&space.names()));
            let tuned = tune(&space, task, &options.settings, progress).map_err(in_model)?;
            let before = task.score_engine(&g);
            let mut r = report(before.cost, &tuned.outcome, "go-to-goal", notes);
            r.scores = Some((before, task.score_engine(&tuned.system)));
            (r, text_as(&tuned.system, &options.out)?)
        }
    };
    crate::model::write_atomically(&options.out, &text)?;
    Ok(report)
}

fn free_note(names: &[&str]) -> String {
    format!("{} free parameter(s): {}", names.len(), names.join(" "))
}

/// The tunable set of `m` that `options` asks for, and notes on what symmetry tied.
fn spec(options: &Options, m: &model::Model) -> Result<(Spec, Vec<String>), Error> {
    let origin = options.model.display();
    let mut spec = Spec {
        free: options.free.clone(),
        fixed: options.fix.clone(),
        bounds: options
            .bounds
            .iter()
            .map(|b| bound(b))
            .collect::<Result<_, _>>()?,
        monotone: options.monotone,
        partition: options.partition.clone(),
        ..Spec::default()
    };
    let mut notes = Vec::new();
    if options.symmetric {
        let (mirror, same) = Spec::detect_symmetry(m);
        if mirror.is_empty() && same.is_empty() {
            return Err(Error::new(format!(
                "{origin}: --symmetric: no input has a range symmetric about 0 and no two outputs have the same sets"
            )));
        }
        for (n, c) in &mirror {
            notes.push(format!("symmetric: '{n}' mirrors about {c}"));
        }
        for (a, b) in &same {
            notes.push(format!("symmetric: '{b}' takes the sets of '{a}'"));
        }
        (spec.mirror, spec.same) = (mirror, same);
    }
    Ok((spec, notes))
}

/// `system` as text in the format `path`'s extension names (`.fll`: FLL, else `.fis`; `run`
/// refuses `.fcl` first).
fn text_as<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    system: &Fis<T, NI, NO, NT, NR>,
    path: &Path,
) -> Result<String, Error> {
    let format = Format::from_extension(&path.to_string_lossy()).unwrap_or(Format::Fis);
    let mut text = String::new();
    // Writing to a String fails only for what the format cannot hold: in `.fis`, hedges
    // without one of fuzzylite's codes (names with control characters the parser refused).
    system.write_as(format, &mut text).map_err(|_| {
        Error::new(format!(
            "{}: the tuned system's hedges cannot be written as .fis (write .fll instead)",
            path.display()
        ))
    })?;
    Ok(text)
}
