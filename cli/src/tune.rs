//! `fuzzydrive tune`: fit a model's membership functions to rows of data.

use std::path::{Path, PathBuf};

use fuzzydrive_tune::{
    Dataset, FisSpace, FitTask, Metric, Optimizer, Progress, Settings, Spec, TuneError, tune,
};

use crate::model::{self, Error, MAX_INPUTS, MAX_OUTPUTS, MAX_RULES, MAX_TERMS};

/// What `fuzzydrive tune` was asked to do.
#[derive(Clone, Debug)]
pub struct Options {
    /// The `.fis` file to start from.
    pub model: PathBuf,
    /// The data file (inputs, then target outputs, per row).
    pub data: PathBuf,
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
    /// Keep the model's monotone directions (hard constraint).
    pub monotone: bool,
    /// The share of rows held out for validation.
    pub validation: f64,
    /// The training cost.
    pub metric: Metric,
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
    /// RMSE on the training rows, before and after.
    pub train_rmse: (f64, f64),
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
        format!(
            "{{\"initial_cost\":{},\"tuned_cost\":{},\"evaluations\":{},\"seconds\":{},\"optimizer\":\"{}\",\"seed\":{},\"train_rmse\":{},\"validation_rmse\":{},\"initial_train_rmse\":{},\"initial_validation_rmse\":{}}}",
            num(self.initial_cost),
            num(self.tuned_cost),
            self.evaluations,
            num(self.seconds),
            self.optimizer,
            self.seed,
            num(self.train_rmse.1),
            self.validation_rmse.map_or("null".into(), |v| num(v.1)),
            num(self.train_rmse.0),
            self.validation_rmse.map_or("null".into(), |v| num(v.0)),
        )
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
    let m = model::load::<f64>(&options.model)?;
    let origin = options.model.display().to_string();
    let in_model = |e: TuneError| Error::new(format!("{origin}: {e}"));
    let text = std::fs::read_to_string(&options.data)
        .map_err(|e| Error::new(format!("cannot read {}: {e}", options.data.display())))?;
    let (ni, no) = (m.inputs().len(), m.n_outputs());
    let mut names: Vec<&str> = m.inputs().iter().map(|v| v.name().as_str()).collect();
    names.extend((0..no).filter_map(|o| m.output(o)).map(|(n, _)| n.as_str()));
    let data = Dataset::parse(&text, ni, no, Some(&names)).map_err(|e| match e {
        TuneError::Data { line, reason } => {
            Error::new(format!("{}:{line}: {reason}", options.data.display()))
        }
        other => Error::new(other.to_string()),
    })?;
    let (train, valid) = data
        .split(options.validation, options.settings.seed)
        .map_err(|e| Error::new(format!("--validation: {e}")))?;
    let mut spec = Spec {
        free: options.free.clone(),
        fixed: options.fix.clone(),
        bounds: options
            .bounds
            .iter()
            .map(|b| bound(b))
            .collect::<Result<_, _>>()?,
        monotone: options.monotone,
        ..Spec::default()
    };
    let mut notes = Vec::new();
    if options.symmetric {
        let (mirror, same) = Spec::detect_symmetry(&m);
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
    let space = FisSpace::<MAX_INPUTS, MAX_OUTPUTS, MAX_TERMS, MAX_RULES>::new(&m, &spec)
        .map_err(in_model)?;
    notes.push(format!(
        "{} free parameter(s): {}",
        space.dim(),
        space.names().join(" ")
    ));
    let fit = FitTask {
        data: &train,
        metric: options.metric,
    };
    let tuned = tune(&space, &fit, &options.settings, progress).map_err(in_model)?;
    let rmse = |d: &Dataset, f: &model::Model| {
        FitTask {
            data: d,
            metric: Metric::Rmse,
        }
        .error(f)
    };
    let report = Report {
        initial_cost: fit.error(&m),
        tuned_cost: tuned.outcome.cost,
        evaluations: tuned.outcome.evaluations,
        seconds: tuned.outcome.seconds,
        optimizer: options.settings.optimizer.name(),
        seed: options.settings.seed,
        train_rmse: (rmse(&train, &m), rmse(&train, &tuned.system)),
        validation_rmse: (!valid.is_empty())
            .then(|| (rmse(&valid, &m), rmse(&valid, &tuned.system))),
        notes,
    };
    write_atomically(&options.out, &tuned.system.to_string())?;
    Ok(report)
}

/// Writes `text` to a temporary file beside `path`, then renames it over `path`: a reader
/// never sees half a file, and a failed run leaves `path` as it was.
fn write_atomically(path: &Path, text: &str) -> Result<(), Error> {
    let name = path
        .file_name()
        .ok_or_else(|| Error::new(format!("--out {}: not a file name", path.display())))?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".tmp{}", std::process::id()));
    let tmp = path.with_file_name(tmp_name);
    let fail = |e: std::io::Error| Error::new(format!("cannot write {}: {e}", path.display()));
    std::fs::write(&tmp, text).map_err(fail)?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        fail(e)
    })
}
