//! What can go wrong before tuning starts: each error names the parameter, file line or
//! setting at fault.

use std::fmt;

/// A tuning problem that cannot be set up.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum TuneError {
    /// A bound is not a pair of finite numbers with `lo <= hi`, or it contradicts the
    /// shape's order or another bound. `parameter` is `variable.term.k` (k 1-based, in
    /// MATLAB's parameter order) or an optimiser coordinate `#i`.
    Bound {
        /// The parameter.
        parameter: String,
        /// What is wrong.
        reason: String,
    },
    /// A parameter or variable named in the specification does not exist or cannot be
    /// given a bound (fixed, or tied to another by symmetry).
    Parameter {
        /// The name as given.
        name: String,
        /// What is wrong.
        reason: String,
    },
    /// Every parameter is fixed: nothing to tune.
    NothingToTune,
    /// The model cannot be tuned as asked (a symmetry or monotonicity requirement the
    /// starting system does not meet, a Sugeno output asked to be free, ...).
    Model(String),
    /// A data file cell, row or line is wrong: `line` is 1-based.
    Data {
        /// The file's line.
        line: usize,
        /// What is wrong.
        reason: String,
    },
    /// A setting is out of range (`budget`, `threads`, `validation share`, ...).
    Setting {
        /// The setting.
        name: &'static str,
        /// What is wrong.
        reason: String,
    },
}

impl fmt::Display for TuneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Bound { parameter, reason } => write!(f, "bound of {parameter}: {reason}"),
            Self::Parameter { name, reason } => write!(f, "'{name}': {reason}"),
            Self::NothingToTune => f.write_str("nothing to tune: every parameter is fixed"),
            Self::Model(m) => f.write_str(m),
            Self::Data { line, reason } => write!(f, "line {line}: {reason}"),
            Self::Setting { name, reason } => write!(f, "{name}: {reason}"),
        }
    }
}

impl std::error::Error for TuneError {}
