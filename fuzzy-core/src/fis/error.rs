//! The errors of reading a `.fis` file: [`FisError`] (the line) and [`FisErrorKind`] (what is
//! wrong there), with their messages.

use core::fmt;

use crate::error::ConfigError;

/// A `.fis` file that cannot be read: the 1-based line and what is wrong there.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FisError {
    /// The line (1-based) the problem is on, or the line of the section or key it concerns.
    pub line: usize,
    /// What is wrong.
    pub kind: FisErrorKind,
}

/// What is wrong with a `.fis` file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum FisErrorKind {
    /// There is no `[System]` section.
    NoSystem,
    /// Something other than a comment or blank line comes before `[System]`.
    BeforeSystem,
    /// `[System]` did not give `Type`, `NumInputs` and `NumOutputs` before the next section.
    SystemIncomplete,
    /// A section name other than `[System]`, `[InputN]`, `[OutputN]` and `[Rules]`.
    UnknownSection,
    /// A section appears twice.
    DuplicateSection,
    /// `[InputN]`/`[OutputN]` with `N` = 0 or beyond `NumInputs`/`NumOutputs`.
    SectionIndex {
        /// The `N` of the section.
        index: usize,
        /// `NumInputs` or `NumOutputs`.
        count: usize,
    },
    /// A section the file needs is missing (`what` is `"Input"`, `"Output"` or `"Rules"`).
    MissingSection {
        /// Which kind of section.
        what: &'static str,
        /// Its 1-based index (0 for `[Rules]`).
        index: usize,
    },
    /// A key this section does not have.
    UnknownKey,
    /// A key given twice in one section.
    DuplicateKey,
    /// A required key is missing from the section that starts on this line.
    MissingKey(&'static str),
    /// The line does not have the expected form; the text says what was expected.
    Syntax(&'static str),
    /// Not a number.
    BadNumber,
    /// Not a whole number (or too large).
    BadInteger,
    /// A name longer than [`crate::NAME_CAPACITY`] bytes.
    NameTooLong,
    /// `Type` is neither `mamdani` nor `sugeno`.
    UnknownType,
    /// A method name this key does not know (the key is given).
    UnknownMethod(&'static str),
    /// A method that exists but not for this type of system (the key is given).
    MethodForOtherType(&'static str),
    /// A membership function type this parser does not know.
    UnknownMf,
    /// A membership function type that is not allowed here (e.g. `linear` on an input, or
    /// `trimf` on a Sugeno output).
    MfForOtherType,
    /// Too few parameters (or, for `linear` and fuzzydrive's own shapes, a wrong number).
    ParamCount {
        /// How many the shape needs.
        expected: usize,
        /// How many the line has.
        found: usize,
    },
    /// More of something than the engine's capacity (`what`: `"inputs"`, `"outputs"`,
    /// `"membership functions"`, `"rules"`).
    TooMany {
        /// What.
        what: &'static str,
        /// How many the file has or declares.
        found: usize,
        /// The capacity.
        capacity: usize,
    },
    /// A count (`NumInputs`, `NumMFs`, `NumRules`, …) is zero where it cannot be.
    ZeroCount(&'static str),
    /// A declared count disagrees with what the file contains.
    CountMismatch {
        /// The key (`"NumRules"`, …).
        what: &'static str,
        /// The declared value.
        declared: usize,
        /// What the file contains.
        found: usize,
    },
    /// An `MFk` line with `k` = 0 or beyond `NumMFs`.
    MfIndex {
        /// The `k`.
        index: usize,
        /// `NumMFs`.
        count: usize,
    },
    /// A membership function `MFk` is missing from the section that starts on this line.
    MissingMf(usize),
    /// A rule with the wrong number of antecedent or consequent indices.
    RuleLength {
        /// `"antecedent"` or `"consequent"`.
        part: &'static str,
        /// `NumInputs` or `NumOutputs`.
        expected: usize,
        /// How many the rule has.
        found: usize,
    },
    /// A rule connection other than 1 (AND) or 2 (OR).
    BadConnection,
    /// A rule refers to a membership function its variable does not have.
    NoSuchTerm {
        /// Whether the variable is an input (else an output).
        input: bool,
        /// The variable's 1-based index.
        variable: usize,
        /// The (absolute) 1-based index the rule gives.
        term: usize,
        /// The variable's `NumMFs`.
        terms: usize,
    },
    /// The engine's configuration checks reject the system.
    Config(ConfigError),
}

impl fmt::Display for FisErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::NoSystem => f.write_str("no [System] section"),
            Self::BeforeSystem => f.write_str("expected [System] first (only comments may come before it)"),
            Self::SystemIncomplete => {
                f.write_str("[System] must give Type, NumInputs and NumOutputs before the other sections")
            }
            Self::UnknownSection => {
                f.write_str("unknown section (expected [System], [InputN], [OutputN] or [Rules])")
            }
            Self::DuplicateSection => f.write_str("this section appears twice"),
            Self::SectionIndex { index, count } => {
                write!(f, "section number {index} is not in 1..={count}")
            }
            Self::MissingSection { what: "Rules", .. } => f.write_str("no [Rules] section"),
            Self::MissingSection { what, index } => write!(f, "no [{what}{index}] section"),
            Self::UnknownKey => f.write_str("unknown key for this section"),
            Self::DuplicateKey => f.write_str("this key appears twice in the section"),
            Self::MissingKey(k) => write!(f, "the section starting here has no {k}="),
            Self::Syntax(expected) => write!(f, "expected {expected}"),
            Self::BadNumber => f.write_str("not a number"),
            Self::BadInteger => f.write_str("not a whole number in range"),
            Self::NameTooLong => {
                write!(f, "name longer than {} bytes", crate::name::NAME_CAPACITY)
            }
            Self::UnknownType => f.write_str("Type must be 'mamdani' or 'sugeno'"),
            Self::UnknownMethod(key) => write!(f, "unknown {key}"),
            Self::MethodForOtherType(key) => {
                write!(f, "this {key} belongs to the other system type (mamdani/sugeno)")
            }
            Self::UnknownMf => f.write_str("unknown membership function type"),
            Self::MfForOtherType => f.write_str(
                "membership function type not allowed here (Sugeno outputs are 'constant' or 'linear', inputs and Mamdani outputs are shapes)",
            ),
            Self::ParamCount { expected, found } => {
                write!(f, "{found} parameter(s) where {expected} are needed")
            }
            Self::TooMany { what, found, capacity } => {
                write!(f, "{found} {what}: more than this engine's capacity of {capacity}")
            }
            Self::ZeroCount(what) => write!(f, "{what} must be at least 1"),
            Self::CountMismatch { what, declared, found } => {
                write!(f, "{what}={declared} but the file has {found}")
            }
            Self::MfIndex { index, count } => write!(f, "MF{index} is not in MF1..MF{count}"),
            Self::MissingMf(k) => write!(f, "the section starting here has no MF{k}"),
            Self::RuleLength { part, expected, found } => {
                write!(f, "rule has {found} {part} index(es) where {expected} are needed")
            }
            Self::BadConnection => f.write_str("rule connection must be 1 (AND) or 2 (OR)"),
            Self::NoSuchTerm { input, variable, term, terms } => write!(
                f,
                "rule refers to MF {term} of {} {variable}, which has {terms}",
                if input { "input" } else { "output" }
            ),
            Self::Config(e) => write!(f, "{e}"),
        }
    }
}

impl fmt::Display for FisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}: {}", self.line, self.kind)
    }
}

impl core::error::Error for FisError {}
