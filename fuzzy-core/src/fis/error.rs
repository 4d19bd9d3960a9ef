//! The errors of reading a `.fis` file: [`FisError`] (the line) and [`FisErrorKind`] (what is
//! wrong there), with their messages; and what the reader accepts but reports,
//! [`FisWarning`].

use core::fmt;

use crate::error::ConfigError;
use crate::name::Name;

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
    /// A required key is missing from the section that starts on this line: a `.fis` key
    /// (`"NumMFs"`, written `NumMFs=`) or an FLL key (lower case, `"range"`, written `range:`).
    MissingKey(&'static str),
    /// The line does not have the expected form; the text says what was expected.
    Syntax(&'static str),
    /// Not a number.
    BadNumber,
    /// Not a whole number (or too large).
    BadInteger,
    /// A name longer than [`crate::NAME_CAPACITY`] bytes.
    NameTooLong,
    /// `Type` is neither `mamdani` nor `sugeno` (the name given).
    UnknownType(Name),
    /// A method name this key does not know.
    UnknownMethod {
        /// The key (`"AndMethod"`, …).
        key: &'static str,
        /// The name given.
        name: Name,
    },
    /// A method that exists but not for this type of system (the key is given).
    MethodForOtherType(&'static str),
    /// A membership function type this parser does not know (the name given).
    UnknownMf(Name),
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
    /// An `MFk` line beyond `NumMFs` (the membership functions count by position, as MATLAB
    /// reads them; `index` is the position).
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
    /// A method given as `''` (fuzzylite writes that when no rule uses it) that a rule needs:
    /// AND or OR joining two antecedents, implication and aggregation in a Mamdani system.
    EmptyMethod {
        /// The key (`"AndMethod"`, …).
        key: &'static str,
        /// The first rule (1-based) that needs it.
        rule: usize,
    },
    /// Something other readers write that this one does not support yet; the text says what.
    Unsupported(&'static str),
    /// A `Discrete` term whose numbers are not 1 to [`DISCRETE_POINTS`](crate::DISCRETE_POINTS)
    /// `x y` pairs (and, in FLL, fuzzylite's height of 1 after them); `found` numbers.
    DiscretePoints {
        /// How many numbers the term has.
        found: usize,
    },
    /// An FLL rule names a variable that is not declared before it.
    UnknownVariable(Name),
    /// An FLL rule names a term its variable does not have.
    UnknownTerm {
        /// The variable.
        variable: Name,
        /// The term the rule names.
        term: Name,
    },
    /// The engine's configuration checks reject the system.
    Config(ConfigError),
    /// A `Function` term's formula cannot be compiled (feature `function`).
    #[cfg(feature = "function")]
    Formula(crate::formula::FormulaError),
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
            Self::MissingKey(k) => {
                let fll = k.starts_with(|c: char| c.is_ascii_lowercase());
                write!(f, "the section starting here has no {k}{}", if fll { ":" } else { "=" })
            }
            Self::Syntax(expected) => write!(f, "expected {expected}"),
            Self::BadNumber => f.write_str("not a number"),
            Self::BadInteger => f.write_str("not a whole number in range"),
            Self::NameTooLong => {
                write!(f, "name longer than {} bytes", crate::name::NAME_CAPACITY)
            }
            Self::UnknownType(name) => {
                let hybrid = if cfg!(feature = "hybrid") {
                    " and 'hybrid'"
                } else {
                    " ('hybrid' with the feature `hybrid`)"
                };
                write!(
                    f,
                    "Type '{name}': this reader knows 'mamdani', 'sugeno', 'tsukamoto'{hybrid}"
                )
            }
            Self::UnknownMethod { key, name } => {
                let known = match key {
                    "AndMethod" => {
                        "min, prod, einstein_product, hamacher_product, bounded_difference, drastic_product, nilpotent_minimum"
                    }
                    "ImpMethod" => {
                        "min, prod, einstein_product, hamacher_product, bounded_difference, drastic_product, nilpotent_minimum"
                    }
                    "OrMethod" => {
                        "max, probor, sum, bounded_sum, einstein_sum, hamacher_sum, drastic_sum, nilpotent_maximum, normalized_sum"
                    }
                    "AggMethod" => {
                        "max, sum, probor, bounded_sum, einstein_sum, hamacher_sum, drastic_sum, nilpotent_maximum, normalized_sum"
                    }
                    "DefuzzMethod" => "centroid, bisector, mom, som, lom, wtaver, wtsum",
                    // FLL
                    "conjunction" => {
                        "Minimum, AlgebraicProduct, EinsteinProduct, HamacherProduct, BoundedDifference, DrasticProduct, NilpotentMinimum, none"
                    }
                    "implication" => {
                        "Minimum, AlgebraicProduct, EinsteinProduct, HamacherProduct, BoundedDifference, DrasticProduct, NilpotentMinimum, none"
                    }
                    "disjunction" => {
                        "Maximum, AlgebraicSum, BoundedSum, EinsteinSum, HamacherSum, DrasticSum, NilpotentMaximum, NormalizedSum, none"
                    }
                    "aggregation" => {
                        "Maximum, AlgebraicSum, UnboundedSum, BoundedSum, EinsteinSum, HamacherSum, DrasticSum, NilpotentMaximum, NormalizedSum, none"
                    }
                    "activation" => "General",
                    _ => {
                        "Centroid, Bisector, MeanOfMaximum, SmallestOfMaximum, LargestOfMaximum, WeightedAverage, WeightedSum"
                    }
                };
                write!(f, "unknown {key} '{name}' (this reader knows {known})")
            }
            Self::MethodForOtherType(key) => {
                write!(f, "this {key} belongs to the other system type (mamdani/sugeno)")
            }
            Self::UnknownMf(name) => write!(f, "unknown membership function type '{name}'"),
            #[cfg(feature = "function")]
            Self::Formula(e) => write!(f, "{e}"),
            Self::MfForOtherType => f.write_str(
                "membership function type not allowed here (Sugeno outputs are 'constant', 'linear' or fuzzylite's 'function', inputs and Mamdani outputs are shapes)",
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
            Self::MfIndex { index, count } => {
                write!(f, "membership function {index} of a section with NumMFs={count}")
            }
            Self::MissingMf(k) => write!(
                f,
                "the section starting here has no membership function {k} (they count by position)"
            ),
            Self::RuleLength { part, expected, found } => {
                write!(f, "rule has {found} {part} index(es) where {expected} are needed")
            }
            Self::BadConnection => f.write_str("rule connection must be 1 (AND) or 2 (OR)"),
            Self::NoSuchTerm { input, variable, term, terms } => write!(
                f,
                "rule refers to MF {term} of {} {variable}, which has {terms}",
                if input { "input" } else { "output" }
            ),
            Self::EmptyMethod { key, rule } => {
                write!(f, "{key} is empty, but rule {rule} needs it")
            }
            Self::Unsupported(what) => write!(f, "not supported: {what}"),
            Self::DiscretePoints { found } => {
                if crate::DISCRETE_POINTS == 0 {
                    f.write_str(
                        "fuzzylite's Discrete term needs feature `discrete` of fuzzy-core (this build has no room for its points)",
                    )
                } else {
                    write!(
                        f,
                        "a Discrete term needs 1 to {} pairs 'x y' (x ascending, y in [0, 1]): found {found} number(s)",
                        crate::DISCRETE_POINTS
                    )
                }
            }
            Self::UnknownVariable(name) => {
                write!(f, "no variable '{name}' declared before this rule")
            }
            Self::UnknownTerm { variable, term } => {
                write!(f, "variable '{variable}' has no term '{term}'")
            }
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

/// Something in a `.fis` file that reads (as MATLAB reads it) but may not say what its
/// author meant: the line and what.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FisWarning {
    /// The 1-based line.
    pub line: usize,
    /// What.
    pub kind: FisWarningKind,
}

/// What a [`FisWarning`] reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum FisWarningKind {
    /// An `MFk` key whose `k` is not its position in the section (a repeated or skipped
    /// label): MATLAB reads the membership functions by position, and so does this reader.
    MfOutOfOrder {
        /// The `k` of the label.
        label: usize,
        /// The 1-based position, which is the term's index.
        position: usize,
    },
    /// A membership function beyond its section's `NumMFs`, or a rule beyond `NumRules`:
    /// read, as fuzzylite reads every such line (the first one beyond is reported).
    BeyondCount {
        /// `"NumMFs"` or `"NumRules"`.
        what: &'static str,
        /// The 1-based position of the first membership function or rule beyond the count.
        position: usize,
        /// The count the file declares.
        count: usize,
    },
    /// FLL outputs whose integral defuzzifiers differ only in resolution (`Centroid 200`
    /// and `Centroid 500`): this engine has one defuzzifier, so every output is read with
    /// the largest resolution (warned of at each output whose resolution is smaller).
    Resolution {
        /// This output's resolution.
        given: u16,
        /// The resolution read for every output.
        read: u16,
    },
}

impl fmt::Display for FisWarningKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::MfOutOfOrder { label, position } => write!(
                f,
                "MF{label} is membership function {position} of its section; read by position, as MATLAB does, as MF{position}"
            ),
            Self::BeyondCount {
                what,
                position,
                count,
            } => write!(
                f,
                "{} {position} where {what}={count}; read, with every one after it, as fuzzylite reads them",
                if what == "NumRules" {
                    "rule"
                } else {
                    "membership function"
                }
            ),
            Self::Resolution { given, read } => write!(
                f,
                "an integral defuzzifier of {given} points where another output's has {read}: this engine has one defuzzifier, so every output is read with {read} points"
            ),
        }
    }
}

impl fmt::Display for FisWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}: warning: {}", self.line, self.kind)
    }
}
