//! Loading a `.fis` model, choosing its defuzzifier and finding variables by name.

use std::fmt;
use std::path::Path;

use fuzzy_core::fis::{Fis, FisEngine, FisReal};
use fuzzy_core::{DefaultMath, Defuzz, Math};

/// The most inputs a model may have.
pub const MAX_INPUTS: usize = 8;
/// The most outputs a model may have.
pub const MAX_OUTPUTS: usize = 4;
/// The most membership functions a variable may have (a Sugeno output often has one per rule).
pub const MAX_TERMS: usize = 64;
/// The most rules a model may have.
pub const MAX_RULES: usize = 256;

/// A model read from a `.fis` file, with this tool's capacities.
pub type Model<T = f64> = Fis<T, MAX_INPUTS, MAX_OUTPUTS, MAX_TERMS, MAX_RULES>;

/// A failure with a message for the user (printed as `fuzzydrive: <message>`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    message: String,
    io: Option<std::io::ErrorKind>,
}

impl Error {
    /// A failure described by `message`.
    pub fn new(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            io: None,
        }
    }

    /// Whether this is a write to a closed pipe (`fuzzydrive eval … | head`), which is not
    /// a failure.
    pub fn is_broken_pipe(&self) -> bool {
        self.io == Some(std::io::ErrorKind::BrokenPipe)
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

impl From<std::io::Error> for Error {
    fn from(e: std::io::Error) -> Self {
        Self {
            message: e.to_string(),
            io: Some(e.kind()),
        }
    }
}

/// Which defuzzifier a Mamdani model runs with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DefuzzChoice {
    /// The file's method with MATLAB's 101 points (what `evalfis` does).
    #[default]
    Matlab,
    /// The file's method with this many points.
    Points(u16),
    /// The exact centroid (the file must say `centroid`).
    Exact,
}

/// Reads and parses `path`.
///
/// # Errors
/// The file cannot be read, or it is not a valid `.fis` file within this tool's capacities
/// (the message gives `path:line:` and what is wrong).
pub fn load<T: FisReal>(path: &Path) -> Result<Box<Model<T>>, Error>
where
    DefaultMath: Math<T>,
{
    let bytes = std::fs::read(path)
        .map_err(|e| Error::new(format!("cannot read {}: {e}", path.display())))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        // Name the line: a file saved in a legacy encoding (names with `ä` in Latin-1) fails here.
        let bytes = e.as_bytes();
        let at = e.utf8_error().valid_up_to();
        let line = bytes[..at].iter().filter(|&&b| b == b'\n').count() + 1;
        Error::new(format!(
            "{}:{line}: not UTF-8 text (byte 0x{:02X}); save the file as UTF-8",
            path.display(),
            bytes.get(at).copied().unwrap_or(0)
        ))
    })?;
    parse_text(&text, &path.display().to_string())
}

/// Parses `.fis` text; `origin` names it in messages.
///
/// # Errors
/// As [`load`].
pub fn parse_text<T: FisReal>(text: &str, origin: &str) -> Result<Box<Model<T>>, Error>
where
    DefaultMath: Math<T>,
{
    match Model::<T>::parse(text) {
        Ok(m) => Ok(Box::new(m)),
        Err(e) => {
            let capacity = matches!(e.kind, fuzzy_core::fis::FisErrorKind::TooMany { .. });
            let hint = if capacity {
                format!(
                    " (fuzzydrive handles at most {MAX_INPUTS} inputs, {MAX_OUTPUTS} outputs, {MAX_TERMS} membership functions per variable and {MAX_RULES} rules)"
                )
            } else {
                String::new()
            };
            Err(Error::new(format!("{origin}:{}: {}{hint}", e.line, e.kind)))
        }
    }
}

/// `model` with the defuzzifier `choice`.
///
/// # Errors
/// `--points`/`--exact` on a Sugeno model, `--exact` on a method other than `centroid`, or a
/// defuzzifier the model's shapes do not allow (the exact centroid needs piecewise-linear
/// output shapes).
pub fn with_defuzz<T: FisReal>(
    model: Box<Model<T>>,
    choice: DefuzzChoice,
) -> Result<Box<Model<T>>, Error>
where
    DefaultMath: Math<T>,
{
    let FisEngine::Mamdani(m) = &model.engine else {
        return match choice {
            DefuzzChoice::Matlab => Ok(model),
            _ => Err(Error::new(format!(
                "'{}' is a Sugeno system, which has no defuzzifier: --points and --exact apply to Mamdani systems",
                model.name
            ))),
        };
    };
    let current = m.defuzz();
    let defuzz = match choice {
        DefuzzChoice::Matlab => return Ok(model),
        DefuzzChoice::Exact if matches!(current, Defuzz::Centroid { .. }) => Defuzz::ExactCentroid,
        DefuzzChoice::Exact => {
            return Err(Error::new(format!(
                "--exact needs DefuzzMethod='centroid'; '{}' uses {}",
                model.name,
                defuzz_name(current)
            )));
        }
        DefuzzChoice::Points(points) => match current {
            Defuzz::ExactCentroid | Defuzz::Centroid { .. } => Defuzz::Centroid { points },
            Defuzz::Bisector { .. } => Defuzz::Bisector { points },
            Defuzz::MeanOfMaximum { .. } => Defuzz::MeanOfMaximum { points },
            Defuzz::SmallestOfMaximum { .. } => Defuzz::SmallestOfMaximum { points },
            Defuzz::LargestOfMaximum { .. } => Defuzz::LargestOfMaximum { points },
        },
    };
    let name = model.name;
    (*model)
        .with_defuzz(defuzz)
        .map(Box::new)
        .map_err(|e| Error::new(format!("'{name}' cannot use {}: {e}", defuzz_name(defuzz))))
}

/// The MATLAB name of a defuzzifier (`exact centroid` for ours).
pub fn defuzz_name(d: Defuzz) -> &'static str {
    match d {
        Defuzz::ExactCentroid => "the exact centroid",
        Defuzz::Centroid { .. } => "centroid",
        Defuzz::Bisector { .. } => "bisector",
        Defuzz::MeanOfMaximum { .. } => "mom",
        Defuzz::SmallestOfMaximum { .. } => "som",
        Defuzz::LargestOfMaximum { .. } => "lom",
    }
}

/// The index of the input named `spec`, or given by its 1-based number.
///
/// # Errors
/// No such input.
pub fn input_index<T: FisReal>(model: &Model<T>, spec: &str) -> Result<usize, Error> {
    let names: Vec<&str> = model.inputs().iter().map(|v| v.name().as_str()).collect();
    find(&names, spec)
        .ok_or_else(|| Error::new(format!("no input '{spec}' (inputs: {})", names.join(", "))))
}

/// The index of the output named `spec`, or given by its 1-based number.
///
/// # Errors
/// No such output.
pub fn output_index<T: FisReal>(model: &Model<T>, spec: &str) -> Result<usize, Error> {
    let names: Vec<&str> = (0..model.n_outputs())
        .filter_map(|o| model.output(o))
        .map(|(n, _)| n.as_str())
        .collect();
    find(&names, spec).ok_or_else(|| {
        Error::new(format!(
            "no output '{spec}' (outputs: {})",
            names.join(", ")
        ))
    })
}

fn find(names: &[&str], spec: &str) -> Option<usize> {
    names
        .iter()
        .position(|n| *n == spec)
        .or_else(|| names.iter().position(|n| n.eq_ignore_ascii_case(spec)))
        .or_else(|| {
            spec.parse::<usize>()
                .ok()
                .filter(|&k| k >= 1 && k <= names.len())
                .map(|k| k - 1)
        })
}
