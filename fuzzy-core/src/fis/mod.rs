//! MATLAB Fuzzy Logic Toolbox `.fis` files and fuzzylite's FLL: heap-free readers and
//! writers; and a reader of FCL (IEC 61131-7, as fuzzylite writes it: [`Fis::parse_fcl`]).
//!
//! [`parse`] reads the text of a `.fis` file into a [`Fis`]: the system's name and a
//! [`FisEngine`], a [`Mamdani`] or [`Sugeno`] engine (or, with the feature `hybrid`, one of
//! each, `FisHybrid`) with run-time operators ([`AndMethod`],
//! [`OrMethod`], [`ImpMethod`], [`AggMethod`]) and capacities `NI` inputs, `NO` outputs, `NT`
//! terms per variable and `NR` rules. Nothing is allocated: the engine is built in place, and
//! a file that exceeds a capacity, or is malformed in any way, gives a [`FisError`] with the
//! line number and what is wrong. [`write()`] (or `Display` of a [`Fis`]) turns an engine back
//! into `.fis` text; parse → write → parse gives the same engine (except for fuzzylite's
//! no-fire keys, which the writer does not write). A parsed engine is `==` to
//! the same system built in Rust (`try_new` with `Variable::with_terms`, MATLAB's options).
//!
//! # What is read, and how
//!
//! * Layout: `[System]` first, then `[Input1]…`, `[Output1]…` and `[Rules]` in any order.
//!   `key=value` lines with or without spaces around `=`, blank lines and indentation
//!   anywhere, comment lines starting with `%` or `#` (Octave's `##`), and a trailing `%`/`#`
//!   comment after a value or rule; `\n` or `\r\n` line ends and an optional UTF-8 byte
//!   order mark. Names in `'single'` (with `''` for a quote) or `"double"`
//!   quotes, at most [`crate::NAME_CAPACITY`] bytes. Parameters as `[a b c]` or `[a, b, c]`.
//!   Every key MATLAB's `writefis` writes is required (except `Version`, which is optional and
//!   not checked); unknown keys are errors, not ignored, so that nothing changes the numbers
//!   silently.
//! * Numbers as MATLAB's reader takes them: a whole number may be written as a decimal
//!   (`NumMFs=2.000`, rule indices and connections `1.000`, as fuzzylite writes them), and a
//!   number may be a constant expression as MATLAB's own example files use: an optional
//!   sign, then decimals and `pi` joined by `*` and `/` (`pi`, `-pi/4`, `2*pi`, `1/3`),
//!   evaluated in `f64`.
//! * Membership functions are read by position, as MATLAB reads them: the k-th `MFn` line of a
//!   section is term k whatever its label says; a label that disagrees (a repeated `MF2=`) is
//!   reported as a [`FisWarning`] ([`Fis::parse_with_warnings`]).
//! * fuzzylite's keys: `Enabled=1` on any variable (`Enabled=0`, a disabled variable, is
//!   [`FisErrorKind::Unsupported`]); on an output `Default=x` (the value when no rule fires,
//!   [`crate::NoFire::Value`]; `Default=nan` keeps MATLAB's midpoint, since an engine here
//!   never returns NaN), `LockPrevious=1` ([`crate::NoFire::Hold`], which wins over
//!   `Default`) and `LockRange` (a Mamdani output is always within its range; `LockRange=1`
//!   on a Sugeno output is unsupported). The writer does not write them back.
//! * A method may be empty (`AndMethod=''`, which fuzzylite writes when no rule uses it) as
//!   long as no rule needs it: AND or OR joining two or more antecedents, implication and
//!   aggregation in a Mamdani system with rules ([`FisErrorKind::EmptyMethod`] otherwise).
//! * `Type`: `mamdani` or `sugeno`; fuzzylite's `tsukamoto` (below) and, with the feature
//!   `hybrid`, its `hybrid`: an output whose terms are `constant` or `linear` is
//!   Takagi-Sugeno (weighted average), the others Mamdani with the system's methods, and each
//!   rule concludes outputs of one kind (`FisHybrid`). fuzzylite's own `.fis` importer gives
//!   every output of such a file the system's `DefuzzMethod`, so its Takagi-Sugeno outputs
//!   come out as the centroid of their constants (the range's midpoint, whatever the inputs);
//!   this reader computes them as fuzzylite does for the same system in FLL. Its exporter
//!   takes `DefuzzMethod` from the first output: `wtaver` or `wtsum` there leaves the Mamdani
//!   outputs MATLAB's centroid. A `Type='hybrid'` file of one kind of output is a system of
//!   that kind.
//! * Methods: `AndMethod` and `ImpMethod` `min`/`prod` and the t-norms of Octave's
//!   fuzzy-logic-toolkit and fuzzylite, as they write them: `einstein_product`,
//!   `hamacher_product`, `bounded_difference`, `drastic_product`, `nilpotent_minimum`;
//!   `OrMethod` `max`/`probor`/`sum`, `AggMethod` `max`/`sum`/`probor`, and both the s-norms
//!   `bounded_sum`, `einstein_sum`, `hamacher_sum`, `drastic_sum`, `nilpotent_maximum`,
//!   `normalized_sum`; `DefuzzMethod` `centroid`/`bisector`/`mom`/`som`/`lom` (Mamdani) or
//!   `wtaver`/`wtsum` (Sugeno). An implication or aggregation other than MATLAB's makes
//!   sets the exact centroid does not integrate (curved, or with jumps): such a system keeps
//!   its sampled centroid and is refused [`crate::Defuzz::ExactCentroid`]
//!   ([`crate::ErrorKind::NoExactCentroid`]).
//!   * `OrMethod='sum'` is not a built-in MATLAB OR: MATLAB calls its `sum` on the operands,
//!     i.e. `a + b`. It is read as [`OrMethod::BoundedSum`] `min(1, a + b)`, which is MATLAB's
//!     value whenever that is a degree (≤ 1), and written back as `sum`.
//!   * Sugeno systems ignore `ImpMethod` and `AggMethod` (as MATLAB's `fis.c` does); the
//!     names are still checked, and the writer emits MATLAB's `prod` and `sum`.
//! * Mamdani defuzzification samples the output range at 101 points, as MATLAB's `evalfis`
//!   does by default ([`crate::Defuzz::MATLAB`]). The number of points is an argument of
//!   `evalfis`, not part of the file; use [`Fis::with_defuzz`] for another count or for the
//!   exact centroid.
//! * Inputs and outputs are not clipped to their ranges and an output whose rules do not fire
//!   takes its range midpoint (MATLAB's behaviour: [`crate::Options::matlab`]).
//! * Membership functions: `trimf`, `trapmf`, `gaussmf`, `gauss2mf`, `gbellmf`, `sigmf`,
//!   `dsigmf`, `psigmf`, `pimf`, `smf`, `zmf`; Sugeno outputs `constant` and `linear`. As in
//!   MATLAB, only the first 3 (`trimf`, `gbellmf`), 2 (`gaussmf`, `sigmf`, `smf`, `zmf`) or 4
//!   (the others) parameters are used and extra ones are accepted; `constant` uses its first
//!   parameter. `linear` needs exactly one coefficient per input plus the constant term.
//!   Shapes fuzzy-core has and MATLAB lacks are written as `fuzzydrive_leftshoulder [b c]`,
//!   `fuzzydrive_rightshoulder [a b]`, `fuzzydrive_rectangle [a b]` and
//!   `fuzzydrive_singleton [c]` (exactly that many parameters); the parser reads them back.
//!   MATLAB does not know these names (a user could supply m-files of that name).
//!   fuzzylite's shapes: `spikemf [center width]`, `cosinemf [center width]` and
//!   `concavemf [inflection end]` ([`Mf::Spike`], [`Mf::Cosine`], [`Mf::Concave`], written
//!   back under these names, which fuzzylite reads), and `rampmf [start end]` and
//!   `rectmf [start end]`, read as the shoulder and the rectangle they are (a third
//!   parameter, fuzzylite's height, must be 1). With the feature `function`, fuzzylite's
//!   `'function',[text]` on a Sugeno output: a formula of the inputs and the outputs before
//!   it ([`crate::formula`]).
//! * Rules: `a1 … an, c1 … cm (weight) : connection`, connection 1 = AND, 2 = OR; index 0 is
//!   "don't care" (antecedent) or "no contribution" (consequent), a negative index is NOT.
//!   Octave's spacing variants are accepted; without the comma the first `n` indices are the
//!   antecedent. An index with a fraction is fuzzylite's code for a hedge (`1.2`: very …),
//!   read with the feature `hedges` and [`FisErrorKind::Unsupported`] without it; in an
//!   antecedent the fraction `.99` is fuzzylite's `any` (degree 1, as "don't care" in an AND
//!   rule; refused in an OR rule with other propositions), `-.99` `not any` (the rule never
//!   fires).
//! * Variables with `NumMFs=0` are allowed where fuzzy-core allows them: Sugeno inputs (used
//!   only by `linear` consequents). Sugeno outputs may have an empty range `[c c]` (its only use
//!   is the no-fire value `c`).
//!
//! Shape parameters, ranges and weights are then validated by the engine's own checks (for
//! example `trimf` needs `a <= b <= c`, as MATLAB's `trimf.m` does); such errors carry the
//! line of the membership function, range or rule at fault.
//!
//! # FLL, fuzzylite's language
//!
//! [`Fis::parse_fll`] reads FLL into the same [`Fis`], through the same checks and errors, and
//! [`write_fll()`] (or [`Fis::fll`]) writes it; FLL → engine → FLL gives the same text, and a
//! `.fis` file's engine written as FLL reads back to an engine that evaluates bit for bit the
//! same. [`Format::of`] tells the two formats apart by content ([`Fis::parse_any`]). What is
//! read, following fuzzylite 6.0's `FllImporter`:
//!
//! * `key: value` lines, `#` comments, blank lines; the blocks `Engine: name`,
//!   `InputVariable: name`, `OutputVariable: name` and `RuleBlock: name` with the keys after
//!   them (`description` anywhere, ignored). Names are one word (fuzzylite's `validName`);
//!   keys, names and methods are case-sensitive, as in fuzzylite.
//! * Variables: `enabled: true` (false is [`FisErrorKind::Unsupported`]), `range: lo hi`
//!   (required), `lock-range` (on inputs: `true` on every input is
//!   [`crate::InputPolicy::Clamp`], fuzzylite's clamping, and inputs must agree; on a Mamdani
//!   output it changes nothing, on a Takagi-Sugeno one it is unsupported), `term: name Type
//!   parameters…`. Outputs: `aggregation` (`accumulation`, fuzzylite 5's name, too),
//!   `defuzzifier`, `default` (a number is [`crate::NoFire::Value`]; `nan` reads as the
//!   midpoint, since an engine here never returns NaN) and `lock-previous` (`lock-valid`):
//!   `true` is [`crate::NoFire::Hold`].
//! * Terms in fuzzylite's parameter order ([`MfKind::fll_name`](crate::MfKind::fll_name),
//!   [`MfKind::fll_order`](crate::MfKind::fll_order): `Gaussian mean sd` is `gaussmf [sd
//!   mean]`, `Bell center width slope` is `gbellmf [width slope center]`, `Sigmoid inflection
//!   slope`, `SigmoidDifference`/`SigmoidProduct left rising falling right`,
//!   `GaussianProduct meanA sdA meanB sdB`): Triangle, Trapezoid (with `-inf -inf c d` or
//!   `a b inf inf`, fuzzylite's open shoulders), Rectangle, Ramp (a shoulder, rising or
//!   falling), Gaussian, GaussianProduct, Bell, Sigmoid, SigmoidDifference, SigmoidProduct,
//!   PiShape, SShape, ZShape, Spike, Cosine, Concave, and with feature `discrete` Binary and
//!   Discrete; `Constant` and `Linear` (one coefficient per input declared before it, then
//!   the constant) on Takagi-Sugeno outputs. An optional last parameter is fuzzylite's
//!   height, which must be 1. With the feature `function`, `Function text` on a
//!   Takagi-Sugeno output: a formula of the inputs and of the outputs declared before it
//!   ([`crate::formula`]; refused, named, without it).
//! * The engine type from the outputs' defuzzifiers: integral (`Centroid`, `Bisector`,
//!   `MeanOfMaximum`, `SmallestOfMaximum`, `LargestOfMaximum`, each with its resolution,
//!   fuzzylite's default 100, read as the number of points) for Mamdani, `WeightedAverage` or
//!   `WeightedSum` (`Automatic` or `TakagiSugeno`) for Sugeno. Every output must have the same
//!   defuzzifier and aggregation, and every rule block the same conjunction and disjunction,
//!   and the same implication where it has rules concluding Mamdani outputs (this engine has
//!   one of each; Takagi-Sugeno outputs use no implication, so a block of theirs may say
//!   `none`); integral defuzzifiers that differ only in resolution (`Centroid 200` and
//!   `Centroid 500`) read with the largest for every output, with a
//!   [`FisWarningKind::Resolution`] ([`Fis::parse_any`] reports it). With the feature
//!   `hybrid`, outputs of both kinds make fuzzylite's hybrid system (`FisHybrid`, in
//!   `FisEngine::Hybrid`): the Mamdani outputs agree among themselves, the weighted ones among
//!   themselves, and each rule concludes outputs of one kind.
//! * Norms by fuzzylite's names: conjunction and implication `Minimum`, `AlgebraicProduct`,
//!   `EinsteinProduct`, `HamacherProduct`, `BoundedDifference`, `DrasticProduct`,
//!   `NilpotentMinimum`; disjunction and aggregation `Maximum`, `AlgebraicSum`,
//!   `BoundedSum`, `EinsteinSum`, `HamacherSum`, `DrasticSum`, `NilpotentMaximum`,
//!   `NormalizedSum`, and aggregation `UnboundedSum` (MATLAB's `sum`); `none` where no rule
//!   needs one; `activation: General` (every rule fires, as in MATLAB), and with the
//!   feature `activation` fuzzylite's other methods in a system of one rule block
//!   ([`crate::activation::Activation`]). Takagi-Sugeno engines ignore implication and
//!   aggregation, as fuzzylite does.
//! * Rules: `if` propositions `variable is [not] term` joined by `and` or by `or` (one of the
//!   two per rule), `then` conclusions `output is [not] term` joined by `and`, optionally
//!   `with weight`. `x is any` (degree 1) stands for no condition on `x`; a rule `if x is not
//!   any` never fires. With the feature `chained`, an output in the antecedent (`if power is
//!   low then …`, fuzzylite's chained systems) is a link on that output's term
//!   (`Rule::with_links`: the degree to which the rules before have activated it, as
//!   fuzzylite computes it). A variable named again in an OR rule (`if d is a or d is b`) is
//!   read as a rule of its own with the same conclusions, right after (exact: the rule must
//!   conclude only Mamdani outputs aggregated by `Maximum`, with disjunction `Maximum`).
//!   Parentheses, mixed `and`/`or`, a variable twice otherwise, an output in the antecedent
//!   without `chained`, and the hedges `very`, `somewhat`, `extremely` and `seldom` without
//!   `hedges` are unsupported, named.
//!
//! The writer writes what FLL holds and `.fis` does not: the defuzzifier's number of points
//! (the exact centroid as `Centroid 100`, fuzzylite's default), clamped inputs and the no-fire
//! values. Names become FLL words: a character other than a letter, digit, `_` or `.` becomes
//! `_`, an empty name `unnamed`, a name that is a rule's keyword gets a trailing `_`, and a
//! term or variable whose word an earlier one of its kind already has gets `_k` (its 1-based
//! position), so that rules, which refer to terms by name, keep their meaning. A singleton is
//! written as `Triangle c c c` (1 at `c` only) and reads back as that triangle, which has the
//! same degrees. Where fuzzylite computes differently from this library (its 1e-6 firing
//! threshold, its midpoint sampling of integral defuzzifiers, NaN when no rule fires), the
//! README lists the differences found on fuzzylite's own examples.

mod error;
#[cfg(feature = "hybrid")]
mod hybrid;
mod parse;
mod write;
mod write_fll;

use core::fmt;

use crate::bounded::Bounded;
use crate::defuzz::Defuzz;
use crate::engine::{Engine, Inference, State};
use crate::error::ConfigError;
use crate::mamdani::{Mamdani, Options};
use crate::mf::Mf;
use crate::name::Name;
use crate::num::{DefaultMath, Math, Real};
use crate::ops::{
    AggMethod, AndMethod, AndOr, BoundedDifference, BoundedSum, DrasticProduct, DrasticSum,
    EinsteinProduct, EinsteinSum, HamacherProduct, HamacherSum, ImpMethod, Max, Min,
    NilpotentMaximum, NilpotentMinimum, NormalizedSum, Ops, OrMethod, ProbOr, Product, Sum,
};
use crate::rule::Rule;
use crate::sugeno::Sugeno;
use crate::variable::Variable;

pub use error::{FisError, FisErrorKind, FisWarning, FisWarningKind};
#[cfg(feature = "hybrid")]
pub use hybrid::{FisHybrid, HybridError};
pub use write::{write, write_mamdani, write_sugeno};
pub use write_fll::{write_fll, write_fll_mamdani, write_fll_sugeno};

/// The largest `f64` below fuzzylite's tolerance 10⁻⁶ (`fuzzylite::macheps`): fuzzylite fires
/// a rule only if its strength, weight included, is at least 10⁻⁶ (its `Op::isGt(degree, 0)`),
/// that is above this; a system read from FLL does the same ([`Fis::firing_floor`]).
pub const FUZZYLITE_FIRING_FLOOR: f64 = 9.999_999_999_999_997e-7;

/// The Mamdani engine a `.fis` file becomes: operators chosen at run time.
pub type FisMamdani<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    M = DefaultMath,
> = Mamdani<T, NI, NO, NT, NR, Ops<AndMethod, OrMethod, ImpMethod, AggMethod>, M>;

/// The Sugeno engine a `.fis` file becomes: AND and OR chosen at run time.
pub type FisSugeno<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    M = DefaultMath,
> = Sugeno<T, NI, NO, NT, NR, AndOr<AndMethod, OrMethod>, M>;

/// The engine of a `.fis` file: Mamdani or Sugeno (or hybrid).
///
/// Not exhaustive: the feature `hybrid` adds [`FisEngine::Hybrid`], and a `match` in another
/// crate must not break when some crate in the build turns it on.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum FisEngine<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    M = DefaultMath,
> {
    /// `Type='mamdani'`.
    Mamdani(FisMamdani<T, NI, NO, NT, NR, M>),
    /// `Type='sugeno'`.
    Sugeno(FisSugeno<T, NI, NO, NT, NR, M>),
    /// fuzzylite's hybrid: Mamdani and Takagi-Sugeno outputs (feature `hybrid`;
    /// `Type='hybrid'`).
    #[cfg(feature = "hybrid")]
    Hybrid(FisHybrid<T, NI, NO, NT, NR, M>),
}

/// A fuzzy inference system read from (or to be written as) a `.fis` file: its name and its
/// engine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fis<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    M = DefaultMath,
> {
    /// `[System] Name=`.
    pub name: Name,
    /// The engine.
    pub engine: FisEngine<T, NI, NO, NT, NR, M>,
}

/// A system read at run time on a host, with room for what nearly every model needs: 8
/// inputs, 4 outputs, 64 terms per variable, 256 rules (in `f64`: 83 KB; 163 KB with the
/// features `discrete`, `hedges` and `chained`; 346 KB with `hybrid` as well, which makes
/// room for two engines; `function` and `activation` add 32 bytes to that). The `fuzzydrive`
/// tool's standard tier (with all six).
///
/// Inference costs what the model holds, not what the capacities have room for: the
/// paper-shaped controller of 9 rules takes about as long in this type as in one sized for
/// it exactly (`benches/runtime.rs`).
pub type StandardFis<T = f64, M = DefaultMath> = Fis<T, 8, 4, 64, 256, M>;

/// A system too large for [`StandardFis`]: 16 inputs, 8 outputs, 256 terms per variable (a
/// rule names a term by one byte), 4096 rules (a full grid of 4 inputs with 8 terms each).
/// About 1 MB in `f64` (1.7 MB with the features `discrete`, `hedges` and `chained`, 4 MB
/// with `hybrid` as well): keep it in a `Box`, and parse it on a thread with a stack of tens
/// of megabytes (the `fuzzydrive` tool's large tier gives 64 MB).
pub type LargeFis<T = f64, M = DefaultMath> = Fis<T, 16, 8, 256, 4096, M>;

/// The text formats of a fuzzy system: MATLAB's `.fis`, fuzzylite's FLL, and FCL (read only).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// MATLAB's `.fis` (`[System]`, `key=value`).
    Fis,
    /// fuzzylite's FLL (`Engine:`, `key: value`).
    Fll,
    /// IEC 61131-7's FCL as fuzzylite writes it (`FUNCTION_BLOCK`; [`Fis::parse_fcl`]): read,
    /// not written ([`Fis::write_as`] fails).
    Fcl,
}

impl Format {
    /// The format of `text`, by its content, from its first line that is not blank or a
    /// comment (`%`, `#` or `//`): FCL if it starts with `FUNCTION_BLOCK` (or another FCL
    /// block: `VAR_INPUT`, `FUZZIFY`, …), FLL if it is `Word: …` (`Engine: tipper`), else
    /// `.fis` (whose first such line is `[System]`; an empty or malformed text reads as
    /// `.fis` and gets its errors).
    ///
    /// ```
    /// use fuzzy_core::fis::Format;
    /// assert_eq!(Format::of("% made by MATLAB\n[System]\nName='t'"), Format::Fis);
    /// assert_eq!(Format::of("# fuzzylite\nEngine: t\n"), Format::Fll);
    /// assert_eq!(Format::of("//fuzzylite 6.0\n\nFUNCTION_BLOCK t\n"), Format::Fcl);
    /// assert_eq!(Format::of(""), Format::Fis);
    /// ```
    pub fn of(text: &str) -> Self {
        let first = text
            .strip_prefix('\u{feff}')
            .unwrap_or(text)
            .lines()
            .map(str::trim)
            .find(|l| {
                !l.is_empty() && !l.starts_with('%') && !l.starts_with('#') && !l.starts_with("//")
            });
        let Some(first) = first else {
            return Self::Fis;
        };
        let word = first.split_whitespace().next().unwrap_or("");
        if matches!(
            word,
            "FUNCTION_BLOCK" | "VAR_INPUT" | "VAR_OUTPUT" | "FUZZIFY" | "DEFUZZIFY" | "RULEBLOCK"
        ) {
            return Self::Fcl;
        }
        let fll = first.split_once(':').is_some_and(|(key, _)| {
            !key.is_empty() && key.chars().all(|c| c.is_alphanumeric() || c == '-')
        });
        if fll { Self::Fll } else { Self::Fis }
    }

    /// The format a file name's extension names: `.fis`, `.fll` or `.fcl` (any case).
    pub fn from_extension(path: &str) -> Option<Self> {
        let ext = path.rsplit_once('.')?.1;
        if ext.eq_ignore_ascii_case("fis") {
            Some(Self::Fis)
        } else if ext.eq_ignore_ascii_case("fll") {
            Some(Self::Fll)
        } else if ext.eq_ignore_ascii_case("fcl") {
            Some(Self::Fcl)
        } else {
            None
        }
    }
}

/// Where a membership function sits in a [`Fis`] ([`Fis::with_mfs`]): an input's or an
/// output's term, 0-based.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct MfSlot {
    /// Whether the variable is an output (else an input).
    pub output: bool,
    /// The variable's index among the inputs or the outputs.
    pub variable: usize,
    /// The term's index in the variable.
    pub term: usize,
}

/// Reads `.fis` text into a [`Fis`] with the default math backend (see [`Fis::parse`]).
///
/// # Errors
/// A [`FisError`] with the line and what is wrong if the text is not a valid `.fis` file or
/// exceeds a capacity.
pub fn parse<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    text: &str,
) -> Result<Fis<T, NI, NO, NT, NR>, FisError>
where
    DefaultMath: Math<T>,
{
    Fis::parse(text)
}

impl<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M>
    Fis<T, NI, NO, NT, NR, M>
where
    T: FisReal,
    M: Math<T>,
{
    /// Reads `.fis` text (the whole file) into an engine with math backend `M`.
    ///
    /// # Errors
    /// A [`FisError`] with the 1-based line number and what is wrong: bad syntax, unknown
    /// keys, methods or shapes, counts that disagree with the sections, a capacity exceeded,
    /// or a configuration the engine's checks reject.
    pub fn parse(text: &str) -> Result<Self, FisError> {
        parse::parse(text, &mut |_| {})
    }

    /// Reads FLL text, fuzzylite's own format (the whole file), into an engine with math
    /// backend `M`; see the [module documentation](self) for what is read and how.
    ///
    /// ```
    /// # #[cfg(feature = "libm")] {
    /// use fuzzy_core::fis::Fis;
    /// let text = "Engine: tip\nInputVariable: service\n  range: 0 10\n\
    ///             term: poor Ramp 5 0\n  term: good Ramp 5 10\n\
    ///             OutputVariable: tip\n  range: 0 30\n  aggregation: Maximum\n\
    ///             defuzzifier: Centroid 200\n  default: nan\n\
    ///             term: low Triangle 0 5 10\n  term: high Triangle 20 25 30\n\
    ///             RuleBlock:\n  conjunction: Minimum\n  implication: Minimum\n\
    ///             rule: if service is poor then tip is low\n\
    ///             rule: if service is good then tip is high with 0.5\n";
    /// let fis = Fis::<f64, 1, 1, 2, 2>::parse_fll(text).unwrap();
    /// assert_eq!(fis.name.as_str(), "tip");
    /// // Only "good" holds at 10: "high", cut at the rule weight 0.5, centred on 25.
    /// assert!((fis.eval(&[10.0])[0] - 25.0).abs() < 1e-2);
    /// // Written back as FLL and read again: the same engine.
    /// assert_eq!(Fis::<f64, 1, 1, 2, 2>::parse_fll(&fis.fll().to_string()).unwrap(), fis);
    /// # }
    /// ```
    ///
    /// # Errors
    /// A [`FisError`] with the 1-based line and what is wrong, as for [`Fis::parse`]; also
    /// rules that name an undeclared variable or term, and what fuzzylite has that this
    /// library does not compute yet ([`FisErrorKind::Unsupported`], naming it).
    pub fn parse_fll(text: &str) -> Result<Self, FisError> {
        parse::parse_fll(text, &mut |_| {})
    }

    /// Reads FCL text (IEC 61131-7's Fuzzy Control Language, as fuzzylite writes and reads
    /// it: `FUNCTION_BLOCK`, `FUZZIFY`, `DEFUZZIFY`, `RULEBLOCK`) into an engine with math
    /// backend `M`. fuzzylite's FCL is its FLL in other words (the same terms, parameters and
    /// rules; `METHOD : COG` for `Centroid`, `ACT : MIN` for the implication, …), so it reads
    /// with FLL's semantics, fuzzylite's firing threshold included; an integral defuzzifier
    /// has fuzzylite's default resolution of 100 points (FCL has no word for it). Beyond
    /// fuzzylite, rule keywords may be capitals, as IEC 61131-7 writes them. Read only: FCL
    /// is written as FLL or `.fis` ([`Fis::write_as`]).
    ///
    /// ```
    /// # #[cfg(feature = "libm")] {
    /// use fuzzy_core::fis::Fis;
    /// let fcl = "FUNCTION_BLOCK tipper\n\
    ///     VAR_INPUT\n  service : REAL;\nEND_VAR\n\
    ///     VAR_OUTPUT\n  tip : REAL;\nEND_VAR\n\
    ///     FUZZIFY service\n  RANGE := (0 .. 10);\n\
    ///       TERM poor := Triangle 0 0 5;\n  TERM good := (5, 0) (10, 1);\nEND_FUZZIFY\n\
    ///     DEFUZZIFY tip\n  RANGE := (0 .. 30);\n  TERM cheap := Triangle 0 5 10;\n\
    ///       TERM generous := Triangle 20 25 30;\n  METHOD : COG;\n  ACCU : MAX;\n\
    ///       DEFAULT := nan;\nEND_DEFUZZIFY\n\
    ///     RULEBLOCK\n  AND : MIN;\n  ACT : MIN;\n\
    ///       RULE 1 : IF service IS poor THEN tip IS cheap;\n\
    ///       RULE 2 : if service is good then tip is generous;\nEND_RULEBLOCK\n\
    ///     END_FUNCTION_BLOCK\n";
    /// # #[cfg(feature = "discrete")] {
    /// let fis = Fis::<f64, 1, 1, 2, 2>::parse_fcl(fcl).unwrap();
    /// assert_eq!(fis.inputs()[0].terms()[1].name.as_str(), "good");
    /// assert!((fis.eval(&[0.0])[0] - 5.0).abs() < 0.1);
    /// # }
    /// # }
    /// ```
    ///
    /// # Errors
    /// A [`FisError`] with the 1-based line and what is wrong, as for [`Fis::parse_fll`]; also
    /// blocks not closed or of undeclared variables, and statements FCL does not have.
    pub fn parse_fcl(text: &str) -> Result<Self, FisError> {
        parse::parse_fcl(text)
    }

    /// Reads `.fis`, FLL or FCL text, whichever it is ([`Format::of`]).
    ///
    /// # Errors
    /// As [`Fis::parse`], [`Fis::parse_fll`] or [`Fis::parse_fcl`].
    pub fn parse_any(text: &str, mut warn: impl FnMut(FisWarning)) -> Result<Self, FisError> {
        match Format::of(text) {
            Format::Fis => Self::parse_with_warnings(text, warn),
            Format::Fll => parse::parse_fll(text, &mut warn),
            Format::Fcl => Self::parse_fcl(text),
        }
    }

    /// [`Fis::parse`], calling `warn` for each [`FisWarning`]: what reads, as MATLAB reads
    /// it, but may not be what the author meant (for example a repeated `MF2` label).
    ///
    /// ```
    /// # #[cfg(feature = "libm")] {
    /// use fuzzy_core::fis::{Fis, FisWarningKind};
    /// let text = "[System]\nName='t'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=1\n\
    ///             AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\n\
    ///             DefuzzMethod='centroid'\n[Input1]\nName='x'\nRange=[0 1]\nNumMFs=2\n\
    ///             MF1='lo':'trimf',[0 0 1]\nMF1='hi':'trimf',[0 1 1]\n\
    ///             [Output1]\nName='y'\nRange=[0 1]\nNumMFs=1\nMF1='a':'trimf',[0 0.5 1]\n\
    ///             [Rules]\n2, 1 (1) : 1\n";
    /// let mut warnings = Vec::new();
    /// let fis = Fis::<f64, 1, 1, 2, 1>::parse_with_warnings(text, |w| warnings.push(w)).unwrap();
    /// assert_eq!(fis.inputs()[0].terms()[1].name.as_str(), "hi");
    /// assert_eq!(warnings[0].line, 17);
    /// assert_eq!(warnings[0].kind, FisWarningKind::MfOutOfOrder { label: 1, position: 2 });
    /// # }
    /// ```
    ///
    /// # Errors
    /// As [`Fis::parse`].
    pub fn parse_with_warnings(
        text: &str,
        mut warn: impl FnMut(FisWarning),
    ) -> Result<Self, FisError> {
        parse::parse(text, &mut warn)
    }

    /// The same system with Mamdani defuzzifier `defuzz` (for example
    /// [`Defuzz::ExactCentroid`] or `Defuzz::Centroid { points: 1001 }`), checked again.
    /// Sugeno systems have no defuzzifier and are returned unchanged.
    ///
    /// # Errors
    /// If the engine's checks reject the defuzzifier (fewer than 2 points, or the exact
    /// centroid with smooth output shapes or with an implication or aggregation other than
    /// MATLAB's: [`crate::ErrorKind::NoExactCentroid`]).
    pub fn with_defuzz(mut self, defuzz: Defuzz) -> Result<Self, ConfigError> {
        if let FisEngine::Mamdani(m) = self.engine {
            self.engine = FisEngine::Mamdani(T::check_mamdani(Mamdani { defuzz, ..m })?);
        }
        #[cfg(feature = "hybrid")]
        if let FisEngine::Hybrid(h) = self.engine {
            let h = h.map_engines(|m, s| Ok((T::check_mamdani(Mamdani { defuzz, ..m })?, s)))?;
            self.engine = FisEngine::Hybrid(h);
        }
        Ok(self)
    }

    /// The same system with `options`, checked again: the input policy and the no-fire
    /// values for both kinds, the defuzzifier for a Mamdani system. A `.fis` file has none of
    /// these (it reads as [`Options::matlab`]); this is how a host tool gives a file's system
    /// the semantics of a `const` engine, for example clamped inputs and the exact centroid.
    ///
    /// # Errors
    /// If the engine's checks reject the options (as [`Fis::with_defuzz`]).
    pub fn with_options(mut self, options: Options<T, NO>) -> Result<Self, ConfigError> {
        let mamdani = |mut m: FisMamdani<T, NI, NO, NT, NR, M>| {
            m.base.input_policy = options.inputs;
            m.no_fire = options.no_fire;
            m.defuzz = options.defuzz;
            T::check_mamdani(m)
        };
        let sugeno = |mut s: FisSugeno<T, NI, NO, NT, NR, M>| {
            s.base.input_policy = options.inputs;
            s.no_fire = options.no_fire;
            T::check_sugeno(&mut s).map(|()| s)
        };
        self.engine = match self.engine {
            FisEngine::Mamdani(m) => FisEngine::Mamdani(mamdani(m)?),
            FisEngine::Sugeno(s) => FisEngine::Sugeno(sugeno(s)?),
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(h) => {
                FisEngine::Hybrid(h.map_engines(|m, s| Ok((mamdani(m)?, sugeno(s)?)))?)
            }
        };
        Ok(self)
    }

    /// The strength a rule must exceed to fire, if one is set: fuzzylite's,
    /// [`FUZZYLITE_FIRING_FLOOR`], for a system read from FLL; none for `.fis`, where every
    /// rule above 0 fires, as in MATLAB. (A rule's strength at or below it reads as 0 in
    /// `Inference::strengths`.)
    pub fn firing_floor(&self) -> Option<T> {
        match &self.engine {
            FisEngine::Mamdani(m) => m.base.firing_floor,
            FisEngine::Sugeno(s) => s.base.firing_floor,
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(h) => h.mamdani().base.firing_floor,
        }
    }

    /// The same system with activation method `activation` (feature `activation`).
    ///
    /// # Errors
    /// `ErrorKind::BadActivation` if its threshold is not finite or the rules have links.
    #[cfg(feature = "activation")]
    pub fn with_activation(
        self,
        activation: crate::activation::Activation<T>,
    ) -> Result<Self, ConfigError> {
        self.with_rule_base(|base| base.activation = activation)
    }

    /// The same system with its rules firing only above strength `floor` (`None`: above 0),
    /// for example fuzzylite's rule activation ([`FUZZYLITE_FIRING_FLOOR`]) for a `.fis` file.
    ///
    /// # Errors
    /// `ErrorKind::FloorOutOfRange` if it is not in [0, 1].
    pub fn with_firing_floor(self, floor: Option<T>) -> Result<Self, ConfigError> {
        self.with_rule_base(|base| base.firing_floor = floor)
    }

    /// The same system with `edit` applied to the rule base of each of its engines, each
    /// checked again.
    fn with_rule_base(
        mut self,
        edit: impl Fn(&mut crate::engine::RuleBase<T, NI, NO, NT, NR>),
    ) -> Result<Self, ConfigError> {
        let mamdani = |mut m: FisMamdani<T, NI, NO, NT, NR, M>| {
            edit(&mut m.base);
            T::check_mamdani(m)
        };
        let sugeno = |mut s: FisSugeno<T, NI, NO, NT, NR, M>| {
            edit(&mut s.base);
            T::check_sugeno(&mut s).map(|()| s)
        };
        self.engine = match self.engine {
            FisEngine::Mamdani(m) => FisEngine::Mamdani(mamdani(m)?),
            FisEngine::Sugeno(s) => FisEngine::Sugeno(sugeno(s)?),
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(h) => {
                FisEngine::Hybrid(h.map_engines(|m, s| Ok((mamdani(m)?, sugeno(s)?)))?)
            }
        };
        Ok(self)
    }

    /// The same system with every membership function of the inputs (and of a Mamdani
    /// system's outputs, [`Fis::mamdani_outputs`]; a hybrid system's inputs alone) replaced by
    /// `f(slot, shape)`, checked again as the parser checks a
    /// file. Names, ranges, rules, operators and Sugeno consequents stay as they are. This is
    /// how a tuner rebuilds a system from new parameters ([`Mf::params`], [`Mf::from_params`]).
    ///
    /// # Errors
    /// What the engine's checks report for the new shapes (for example
    /// [`ErrorKind::Unordered`](crate::ErrorKind::Unordered) for a `trimf` with `a > b`), naming
    /// the variable and term.
    pub fn with_mfs(
        mut self,
        mut f: impl FnMut(MfSlot, Mf<T>) -> Mf<T>,
    ) -> Result<Self, ConfigError> {
        // Every term of the inputs, then of the outputs if given, through `f`.
        let mut map = |base: &mut crate::engine::RuleBase<T, NI, NO, NT, NR>,
                       outputs: Option<&mut Bounded<Variable<T, NT>, NO>>| {
            let n = base.inputs.as_slice().len();
            for (v, var) in base.inputs.slots_mut().iter_mut().take(n).enumerate() {
                var.map_mfs(|term, mf| {
                    let slot = MfSlot {
                        output: false,
                        variable: v,
                        term,
                    };
                    f(slot, mf)
                });
            }
            let Some(outputs) = outputs else {
                return;
            };
            let n = outputs.as_slice().len();
            for (v, var) in outputs.slots_mut().iter_mut().take(n).enumerate() {
                var.map_mfs(|term, mf| {
                    let slot = MfSlot {
                        output: true,
                        variable: v,
                        term,
                    };
                    f(slot, mf)
                });
            }
        };
        self.engine = match self.engine {
            FisEngine::Mamdani(mut m) => {
                map(&mut m.base, Some(&mut m.outputs));
                FisEngine::Mamdani(T::check_mamdani(m)?)
            }
            FisEngine::Sugeno(mut s) => {
                map(&mut s.base, None);
                T::check_sugeno(&mut s)?;
                FisEngine::Sugeno(s)
            }
            // The inputs alone, as for Sugeno (`mamdani_outputs` is empty for a hybrid
            // system too), once, in the Mamdani engine; the Sugeno engine gets the same.
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(h) => FisEngine::Hybrid(h.map_engines(|mut m, mut s| {
                map(&mut m.base, None);
                s.base.inputs = m.base.inputs;
                T::check_sugeno(&mut s)?;
                Ok((T::check_mamdani(m)?, s))
            })?),
        };
        Ok(self)
    }

    /// The crisp outputs for inputs `x` (entries past the input count are ignored, outputs
    /// past the output count are 0).
    #[must_use]
    pub fn eval(&self, x: &[T; NI]) -> [T; NO] {
        match &self.engine {
            FisEngine::Mamdani(e) => e.eval(x),
            FisEngine::Sugeno(e) => e.eval(x),
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(e) => e.eval(x),
        }
    }

    /// Outputs, their status and every rule's firing strength for inputs `x`.
    #[must_use]
    pub fn infer(&self, x: &[T; NI]) -> Inference<T, NO, NR> {
        match &self.engine {
            FisEngine::Mamdani(e) => e.infer(x),
            FisEngine::Sugeno(e) => e.infer(x),
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(e) => e.infer(x),
        }
    }
}

impl<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M> Engine<NI, NO>
    for Fis<T, NI, NO, NT, NR, M>
where
    T: FisReal,
    M: Math<T>,
{
    type Num = T;
    type Inference = Inference<T, NO, NR>;
    fn eval(&self, x: &[T; NI]) -> [T; NO] {
        Self::eval(self, x)
    }
    fn infer(&self, x: &[T; NI]) -> Inference<T, NO, NR> {
        Self::infer(self, x)
    }
    fn step(&self, state: &mut State<T, NO>, x: &[T; NI]) -> Inference<T, NO, NR> {
        match &self.engine {
            FisEngine::Mamdani(e) => e.step(state, x),
            FisEngine::Sugeno(e) => e.step(state, x),
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(e) => e.step(state, x),
        }
    }
    fn state(&self) -> State<T, NO> {
        match &self.engine {
            FisEngine::Mamdani(e) => e.state(),
            FisEngine::Sugeno(e) => e.state(),
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(e) => e.state(),
        }
    }
    fn input_count(&self) -> usize {
        self.inputs().len()
    }
    fn output_count(&self) -> usize {
        self.n_outputs()
    }
    fn rule_count(&self) -> usize {
        self.n_rules()
    }
    fn input_range(&self, i: usize) -> Option<(T, T)> {
        self.inputs().get(i).map(Variable::range)
    }
    fn output_range(&self, o: usize) -> Option<(T, T)> {
        self.output(o).map(|(_, range)| range)
    }
}

impl<T: Copy, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M>
    Fis<T, NI, NO, NT, NR, M>
{
    /// Its activation method (feature `activation`): `General` unless an FLL file said
    /// otherwise (a hybrid system's is `General`).
    #[cfg(feature = "activation")]
    pub fn activation(&self) -> crate::activation::Activation<T> {
        match &self.engine {
            FisEngine::Mamdani(m) => m.base.activation,
            FisEngine::Sugeno(s) => s.base.activation,
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(h) => h.mamdani().base.activation,
        }
    }

    /// Whether the engine is Mamdani.
    pub const fn is_mamdani(&self) -> bool {
        matches!(self.engine, FisEngine::Mamdani(_))
    }

    /// The input variables.
    pub fn inputs(&self) -> &[Variable<T, NT>] {
        match &self.engine {
            FisEngine::Mamdani(e) => e.inputs(),
            FisEngine::Sugeno(e) => e.inputs(),
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(e) => e.mamdani().inputs(),
        }
    }

    /// The output variables of a Mamdani system (their terms are membership functions);
    /// empty for a Sugeno system, whose outputs are consequent functions, and for a hybrid
    /// one (feature `hybrid`: its engines are [`FisHybrid::mamdani`] and
    /// [`FisHybrid::sugeno`]).
    pub fn mamdani_outputs(&self) -> &[Variable<T, NT>] {
        match &self.engine {
            FisEngine::Mamdani(e) => e.outputs(),
            FisEngine::Sugeno(_) => &[],
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(_) => &[],
        }
    }

    /// The number of outputs.
    pub fn n_outputs(&self) -> usize {
        match &self.engine {
            FisEngine::Mamdani(e) => e.outputs().len(),
            FisEngine::Sugeno(e) => e.outputs().len(),
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(e) => e.mamdani().outputs().len(),
        }
    }

    /// The name and range of output `o`, if there is one.
    pub fn output(&self, o: usize) -> Option<(&Name, (T, T))> {
        match &self.engine {
            FisEngine::Mamdani(e) => e.outputs().get(o).map(|v| (v.name(), v.range())),
            FisEngine::Sugeno(e) => e.outputs().get(o).map(|v| (v.name(), v.range())),
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(e) => {
                if e.weighted().get(o) == Some(&true) {
                    e.sugeno().outputs().get(o).map(|v| (v.name(), v.range()))
                } else {
                    e.mamdani().outputs().get(o).map(|v| (v.name(), v.range()))
                }
            }
        }
    }

    /// The number of rules.
    pub fn n_rules(&self) -> usize {
        self.rules().len()
    }

    /// The rules, in order.
    pub fn rules(&self) -> &[Rule<T, NI, NO>] {
        match &self.engine {
            FisEngine::Mamdani(e) => e.rules(),
            FisEngine::Sugeno(e) => e.rules(),
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(e) => e.rules(),
        }
    }
}

/// The FLL text of a [`Fis`] ([`Fis::fll`]).
#[derive(Clone, Copy, Debug)]
pub struct FllText<'a, T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M>(
    &'a Fis<T, NI, NO, NT, NR, M>,
);

impl<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M> fmt::Display
    for FllText<'_, T, NI, NO, NT, NR, M>
{
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_fll(self.0, f)
    }
}

impl<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M>
    Fis<T, NI, NO, NT, NR, M>
{
    /// The system as FLL text (`Display`; see [`write_fll()`]); `Display` of the [`Fis`]
    /// itself is `.fis` text.
    pub const fn fll(&self) -> FllText<'_, T, NI, NO, NT, NR, M> {
        FllText(self)
    }

    /// Whether [`Fis::write_as`] in `format` succeeds (on a writer that does not fail
    /// itself): `.fis` cannot hold a name with a control character (a line break, say) or, with
    /// the feature `hedges`, a hedge chain that fuzzylite's `.fis` codes do not name
    /// (`somewhat very`, say) or, with the feature `chained`, an output in an antecedent
    /// (`Rule::with_links`); FLL cannot hold consequent hedges that do not nest
    /// (which no reader makes; see `Literal::Hedged`).
    pub fn writable_as(&self, format: Format) -> bool {
        struct Sink;
        impl fmt::Write for Sink {
            fn write_str(&mut self, _: &str) -> fmt::Result {
                Ok(())
            }
        }
        self.write_as(format, &mut Sink).is_ok()
    }

    /// The system as text in `format`.
    ///
    /// # Errors
    /// If `out` fails (or, for `.fis`, a name holds a control character); always for
    /// [`Format::Fcl`], which is read, not written.
    pub fn write_as(&self, format: Format, out: &mut impl fmt::Write) -> fmt::Result {
        match format {
            Format::Fis => write(self, out),
            Format::Fll => write_fll(self, out),
            // Read only (see `Format::Fcl`).
            Format::Fcl => Err(fmt::Error),
        }
    }
}

impl<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M> fmt::Display
    for Fis<T, NI, NO, NT, NR, M>
where
    T: FisReal,
{
    /// The `.fis` text of the system (see [`write()`]). It fails, so `to_string` panics, for a
    /// system that `.fis` cannot hold ([`Fis::writable_as`] says which): use
    /// [`Fis::write_as`] where one can come about.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write(self, f)
    }
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A number type `.fis` files can be read into and written from: `f32` and `f64`.
///
/// Sealed: the parser needs exact decimal conversion and the engines' configuration checks,
/// which exist for these two types.
pub trait FisReal: Real + sealed::Sealed {
    /// The number written in `s` (Rust's float syntax, which covers MATLAB's), correctly
    /// rounded to this type; `None` if `s` is not a number.
    fn parse_decimal(s: &str) -> Option<Self>;

    /// Writes the shortest decimal that reads back as exactly this value, without a
    /// trailing `.0` (`1`, `0.25`, `1e-7`).
    ///
    /// # Errors
    /// If `out` fails.
    fn write_decimal(self, out: &mut dyn fmt::Write) -> fmt::Result;

    /// The configuration checks of a Mamdani engine of this number type: the engine with
    /// what they prove recorded in it.
    ///
    /// # Errors
    /// What `try_new` would report.
    fn check_mamdani<
        const NI: usize,
        const NO: usize,
        const NT: usize,
        const NR: usize,
        M: Math<Self>,
    >(
        engine: FisMamdani<Self, NI, NO, NT, NR, M>,
    ) -> Result<FisMamdani<Self, NI, NO, NT, NR, M>, ConfigError>;

    /// The configuration checks of a Sugeno engine of this number type, in place (with what
    /// they prove recorded in it).
    ///
    /// # Errors
    /// What `try_new` would report.
    fn check_sugeno<
        const NI: usize,
        const NO: usize,
        const NT: usize,
        const NR: usize,
        M: Math<Self>,
    >(
        engine: &mut FisSugeno<Self, NI, NO, NT, NR, M>,
    ) -> Result<(), ConfigError>;
}

/// A fixed buffer that collects `Debug` output of a float (at most 32 bytes are needed).
struct NumBuf {
    bytes: [u8; 48],
    len: usize,
}

impl fmt::Write for NumBuf {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let end = self.len.checked_add(s.len()).ok_or(fmt::Error)?;
        let dst = self.bytes.get_mut(self.len..end).ok_or(fmt::Error)?;
        dst.copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

/// Writes `x`'s `Debug` form (shortest round-trip) without a trailing `.0`.
fn write_float(x: impl fmt::Debug, out: &mut dyn fmt::Write) -> fmt::Result {
    let mut buf = NumBuf {
        bytes: [0; 48],
        len: 0,
    };
    fmt::write(&mut buf, format_args!("{x:?}"))?;
    let text = buf
        .bytes
        .get(..buf.len)
        .and_then(|b| core::str::from_utf8(b).ok())
        .ok_or(fmt::Error)?;
    out.write_str(text.strip_suffix(".0").unwrap_or(text))
}

macro_rules! impl_fis_real {
    ($t:ty) => {
        impl FisReal for $t {
            fn parse_decimal(s: &str) -> Option<Self> {
                s.parse::<$t>().ok()
            }
            fn write_decimal(self, out: &mut dyn fmt::Write) -> fmt::Result {
                write_float(self, out)
            }
            fn check_mamdani<
                const NI: usize,
                const NO: usize,
                const NT: usize,
                const NR: usize,
                M: Math<Self>,
            >(
                engine: FisMamdani<Self, NI, NO, NT, NR, M>,
            ) -> Result<FisMamdani<Self, NI, NO, NT, NR, M>, ConfigError> {
                // (The `const` checks cannot see run-time operators.)
                if matches!(engine.defuzz, Defuzz::ExactCentroid) && !engine.exact_ops() {
                    return Err(ConfigError::engine(
                        crate::error::ErrorKind::NoExactCentroid,
                    ));
                }
                engine.checked()
            }
            fn check_sugeno<
                const NI: usize,
                const NO: usize,
                const NT: usize,
                const NR: usize,
                M: Math<Self>,
            >(
                engine: &mut FisSugeno<Self, NI, NO, NT, NR, M>,
            ) -> Result<(), ConfigError> {
                engine.check_in_place()
            }
        }
    };
}
impl_fis_real!(f32);
impl_fis_real!(f64);

/// The names of an operator in the file formats: MATLAB's in `.fis` (`"min"`, `"prod"`,
/// `"max"`, `"probor"`, `"sum"`) and fuzzylite's in FLL (`"Minimum"`, `"AlgebraicProduct"`,
/// `"Maximum"`, `"AlgebraicSum"`, `"BoundedSum"`, `"UnboundedSum"`), for the writers.
/// Implemented by the zero-sized operators and the run-time enums.
pub trait OperatorName {
    /// The name as it appears in a `.fis` file.
    fn matlab_name(&self) -> &'static str;
    /// The name as it appears in an FLL file.
    fn fll_name(&self) -> &'static str;
}

macro_rules! operator_name {
    ($($t:ty => $n:literal, $f:literal),* $(,)?) => {
        $(impl OperatorName for $t {
            fn matlab_name(&self) -> &'static str {
                $n
            }
            fn fll_name(&self) -> &'static str {
                $f
            }
        })*
    };
}
operator_name!(
    Min => "min", "Minimum",
    Product => "prod", "AlgebraicProduct",
    Max => "max", "Maximum",
    ProbOr => "probor", "AlgebraicSum",
    BoundedSum => "sum", "BoundedSum",
    Sum => "sum", "UnboundedSum",
    EinsteinProduct => "einstein_product", "EinsteinProduct",
    EinsteinSum => "einstein_sum", "EinsteinSum",
    HamacherProduct => "hamacher_product", "HamacherProduct",
    HamacherSum => "hamacher_sum", "HamacherSum",
    BoundedDifference => "bounded_difference", "BoundedDifference",
    DrasticProduct => "drastic_product", "DrasticProduct",
    DrasticSum => "drastic_sum", "DrasticSum",
    NilpotentMinimum => "nilpotent_minimum", "NilpotentMinimum",
    NilpotentMaximum => "nilpotent_maximum", "NilpotentMaximum",
    NormalizedSum => "normalized_sum", "NormalizedSum",
);

/// The run-time enums name each variant as its zero-sized operator does.
macro_rules! operator_enum_name {
    ($($e:ident { $($v:ident),* })*) => {
        $(impl OperatorName for $e {
            fn matlab_name(&self) -> &'static str {
                match self {
                    $(Self::$v => $v.matlab_name(),)*
                }
            }
            fn fll_name(&self) -> &'static str {
                match self {
                    $(Self::$v => $v.fll_name(),)*
                }
            }
        })*
    };
}
operator_enum_name! {
    AndMethod { Min, Product, EinsteinProduct, HamacherProduct, BoundedDifference, DrasticProduct, NilpotentMinimum }
    OrMethod { Max, ProbOr, BoundedSum, EinsteinSum, HamacherSum, DrasticSum, NilpotentMaximum, NormalizedSum }
    ImpMethod { Min, Product, EinsteinProduct, HamacherProduct, BoundedDifference, DrasticProduct, NilpotentMinimum }
}

impl OperatorName for AggMethod {
    fn matlab_name(&self) -> &'static str {
        match self {
            Self::Max => "max",
            // MATLAB's `sum` aggregation is the plain sum.
            Self::Sum => "sum",
            Self::ProbOr => "probor",
            // fuzzylite's and Octave's names (as an OR, MATLAB's `sum` is the bounded sum).
            Self::BoundedSum => "bounded_sum",
            Self::EinsteinSum => EinsteinSum.matlab_name(),
            Self::HamacherSum => HamacherSum.matlab_name(),
            Self::DrasticSum => DrasticSum.matlab_name(),
            Self::NilpotentMaximum => NilpotentMaximum.matlab_name(),
            Self::NormalizedSum => NormalizedSum.matlab_name(),
        }
    }
    fn fll_name(&self) -> &'static str {
        match self {
            Self::Max => Max.fll_name(),
            Self::Sum => Sum.fll_name(),
            Self::ProbOr => ProbOr.fll_name(),
            Self::BoundedSum => BoundedSum.fll_name(),
            Self::EinsteinSum => EinsteinSum.fll_name(),
            Self::HamacherSum => HamacherSum.fll_name(),
            Self::DrasticSum => DrasticSum.fll_name(),
            Self::NilpotentMaximum => NilpotentMaximum.fll_name(),
            Self::NormalizedSum => NormalizedSum.fll_name(),
        }
    }
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "the outputs compared are exact")]
mod tests {
    //! The error texts say what is wrong; `with_defuzz` and the accessors.

    extern crate std;

    use std::string::ToString;

    use super::*;
    use crate::error::{ErrorKind, Place};

    #[test]
    fn every_error_kind_says_what_is_wrong() {
        use FisErrorKind as K;
        let config = ConfigError {
            place: Place::Input {
                index: 1,
                term: Some(0),
            },
            variable: Name::new("food"),
            term: Name::new("rancid"),
            kind: ErrorKind::Unordered,
        };
        let cases = [
            (K::NoSystem, "no [System] section"),
            (
                K::BeforeSystem,
                "expected [System] first (only comments may come before it)",
            ),
            (
                K::SystemIncomplete,
                "[System] must give Type, NumInputs and NumOutputs before the other sections",
            ),
            (
                K::UnknownSection,
                "unknown section (expected [System], [InputN], [OutputN] or [Rules])",
            ),
            (K::DuplicateSection, "this section appears twice"),
            (
                K::SectionIndex { index: 3, count: 2 },
                "section number 3 is not in 1..=2",
            ),
            (
                K::MissingSection {
                    what: "Rules",
                    index: 0,
                },
                "no [Rules] section",
            ),
            (
                K::MissingSection {
                    what: "Input",
                    index: 2,
                },
                "no [Input2] section",
            ),
            (K::UnknownKey, "unknown key for this section"),
            (K::DuplicateKey, "this key appears twice in the section"),
            (
                K::MissingKey("NumMFs"),
                "the section starting here has no NumMFs=",
            ),
            (K::Syntax("a quoted name"), "expected a quoted name"),
            (K::BadNumber, "not a number"),
            (K::BadInteger, "not a whole number in range"),
            (K::NameTooLong, "name longer than 32 bytes"),
            (
                K::UnknownType(Name::new("type-2")),
                if cfg!(feature = "hybrid") {
                    "Type 'type-2': this reader knows 'mamdani', 'sugeno', 'tsukamoto' and 'hybrid'"
                } else {
                    "Type 'type-2': this reader knows 'mamdani', 'sugeno', 'tsukamoto' ('hybrid' with the feature `hybrid`)"
                },
            ),
            (
                K::UnknownMethod {
                    key: "ImpMethod",
                    name: Name::new("yager"),
                },
                "unknown ImpMethod 'yager' (this reader knows min, prod, einstein_product, hamacher_product, bounded_difference, drastic_product, nilpotent_minimum)",
            ),
            (
                K::MethodForOtherType("DefuzzMethod"),
                "this DefuzzMethod belongs to the other system type (mamdani/sugeno)",
            ),
            (
                K::UnknownMf(Name::new("rampmf")),
                "unknown membership function type 'rampmf'",
            ),
            (
                K::ParamCount {
                    expected: 3,
                    found: 2,
                },
                "2 parameter(s) where 3 are needed",
            ),
            (
                K::TooMany {
                    what: "rules",
                    found: 300,
                    capacity: 256,
                },
                "300 rules: more than this engine's capacity of 256",
            ),
            (K::ZeroCount("inputs"), "inputs must be at least 1"),
            (
                K::CountMismatch {
                    what: "NumRules",
                    declared: 3,
                    found: 4,
                },
                "NumRules=3 but the file has 4",
            ),
            (
                K::MfIndex { index: 4, count: 3 },
                "membership function 4 of a section with NumMFs=3",
            ),
            (
                K::MissingMf(2),
                "the section starting here has no membership function 2 (they count by position)",
            ),
            (
                K::RuleLength {
                    part: "antecedent",
                    expected: 2,
                    found: 3,
                },
                "rule has 3 antecedent index(es) where 2 are needed",
            ),
            (
                K::BadConnection,
                "rule connection must be 1 (AND) or 2 (OR)",
            ),
            (
                K::NoSuchTerm {
                    input: true,
                    variable: 2,
                    term: 4,
                    terms: 3,
                },
                "rule refers to MF 4 of input 2, which has 3",
            ),
            (
                K::NoSuchTerm {
                    input: false,
                    variable: 1,
                    term: 1,
                    terms: 0,
                },
                "rule refers to MF 1 of output 1, which has 0",
            ),
            (
                K::Config(config),
                "input 2 'food', term 1 'rancid': shape parameters are out of order (trimf needs a <= b <= c, trapmf a <= b <= c <= d, shoulders and rectangles a <= b)",
            ),
        ];
        for (kind, text) in cases {
            assert_eq!(kind.to_string(), text, "{kind:?}");
        }
        assert!(
            K::MfForOtherType
                .to_string()
                .starts_with("membership function type not allowed here")
        );
        let e = FisError {
            line: 17,
            kind: K::MissingMf(2),
        };
        assert_eq!(
            e.to_string(),
            "line 17: the section starting here has no membership function 2 (they count by position)"
        );
        let _: &dyn core::error::Error = &e;
    }

    const TWO_OUT: &str = include_str!("testdata/two_outputs.fis");

    #[test]
    #[cfg(any(feature = "libm", feature = "micromath"))]
    fn accessors_and_defuzzifier() {
        let f = Fis::<f64, 2, 3, 2, 2>::parse(TWO_OUT).unwrap();
        assert!(f.is_mamdani());
        assert_eq!((f.inputs().len(), f.n_outputs(), f.n_rules()), (1, 2, 1));
        assert_eq!(
            f.output(1).map(|(n, r)| (n.as_str(), r)),
            Some(("z", (-1.0, 1.0)))
        );
        assert!(f.output(2).is_none());
        let y = f.eval(&[0.5, 0.0]);
        assert!(
            (y[0] - 1.0).abs() < 1e-12 && y[1].abs() < 1e-12 && y[2] == 0.0,
            "{y:?}"
        );
        assert_eq!(f.infer(&[0.5, 0.0]).outputs, y);
        // A smooth output shape has no exact centroid: refused, the engine unchanged.
        let e = f.with_defuzz(Defuzz::ExactCentroid).unwrap_err();
        assert_eq!(
            (e.kind, e.place),
            (
                ErrorKind::NotPiecewiseLinear,
                Place::Output {
                    index: 1,
                    term: Some(0)
                }
            )
        );
        assert_eq!(
            f.with_defuzz(Defuzz::Centroid { points: 1 })
                .unwrap_err()
                .kind,
            ErrorKind::TooFewPoints
        );
        let g = f.with_defuzz(Defuzz::Bisector { points: 1001 }).unwrap();
        let FisEngine::Mamdani(m) = &g.engine else {
            panic!("Mamdani")
        };
        assert_eq!(m.defuzz(), Defuzz::Bisector { points: 1001 });
    }

    /// `with_options` gives a file's system a `const` engine's semantics: clamped inputs,
    /// a no-fire value, another defuzzifier; the shapes and rules stay as they are.
    #[test]
    #[cfg(feature = "libm")]
    fn with_options_sets_the_semantics_a_file_cannot_hold() {
        use crate::engine::{InputPolicy, NoFire};
        let f = Fis::<f64, 2, 1, 3, 3>::parse(include_str!("testdata/tipper.fis")).unwrap();
        let options = Options::new(Defuzz::Centroid { points: 501 })
            .with_inputs(InputPolicy::Clamp)
            .with_no_fire_all(NoFire::Value(7.0));
        let g = f.with_options(options).unwrap();
        let FisEngine::Mamdani(m) = &g.engine else {
            panic!("Mamdani")
        };
        assert_eq!(m.options(), options);
        assert_eq!(g.eval(&[15.0, 4.0]), g.eval(&[10.0, 4.0]));
        assert_ne!(f.eval(&[15.0, 4.0]), f.eval(&[10.0, 4.0]));
        assert_eq!(g.eval(&[f64::NAN, f64::NAN]), [7.0]);
        assert_eq!(g.inputs(), f.inputs());
    }

    /// `Fis` steps its engine: under `Hold`, a `State` built with NaN or ±∞ gives the
    /// midpoint, for a Mamdani and a Sugeno file alike (and a Mamdani one limits a finite held
    /// value to the range).
    #[test]
    #[cfg(any(feature = "libm", feature = "micromath"))]
    fn hold_with_a_bad_state() {
        use crate::engine::{NoFire, Status};
        let hold = [NoFire::Hold; 3];
        let mut f = Fis::<f64, 1, 3, 2, 2>::parse(TWO_OUT).unwrap();
        if let FisEngine::Mamdani(m) = &mut f.engine {
            m.no_fire = hold;
        }
        let sugeno = TWO_OUT
            .replace("Type='mamdani'", "Type='sugeno'")
            .replace("DefuzzMethod='centroid'", "DefuzzMethod='wtaver'")
            .replace("MF1='a':'trimf',[0 1 2]", "MF1='a':'constant',[1.5]")
            .replace("MF1='g':'gaussmf',[0.5 0]", "MF1='g':'linear',[2 -1]");
        let mut g = Fis::<f64, 1, 3, 2, 2>::parse(&sugeno).unwrap();
        if let FisEngine::Sugeno(s) = &mut g.engine {
            s.no_fire = hold;
        }
        // Outputs y on [0, 2] and z on [−1, 1]; x = 3 is outside the input's term: no rule
        // fires.
        for (fis, big) in [(&f, [2.0, 1.0]), (&g, [7.0, 7.0])] {
            for (held, want) in [
                ([f64::NAN, f64::INFINITY], [1.0, 0.0]),
                ([f64::NEG_INFINITY, f64::NAN], [1.0, 0.0]),
                ([7.0, 7.0], big),
                ([0.5, -0.25], [0.5, -0.25]),
            ] {
                let mut state = State {
                    last: [held[0], held[1], 0.0],
                };
                let out = Engine::step(fis, &mut state, &[3.0]);
                assert_eq!(out.status[..2], [Status::NoRuleFired; 2]);
                assert_eq!(out.outputs[..2], want, "{held:?}");
            }
        }
    }

    /// A NaN computed by a parsed Sugeno file (consequents 2x and −2x overflow to +∞ and −∞
    /// at x = 1e308) gives the midpoint with `NonFinite`, as the engine does.
    #[test]
    fn a_nan_from_a_parsed_file_gives_the_no_fire_value() {
        use crate::engine::Status;
        let text = "[System]\nName='n'\nType='sugeno'\nNumInputs=1\nNumOutputs=1\n\
            NumRules=2\nAndMethod='prod'\nOrMethod='probor'\nImpMethod='prod'\n\
            AggMethod='sum'\nDefuzzMethod='wtaver'\n[Input1]\nName='x'\nRange=[0 10]\n\
            NumMFs=1\nMF1='hi':'fuzzydrive_rightshoulder',[0 10]\n[Output1]\nName='y'\n\
            Range=[-4 6]\nNumMFs=2\nMF1='up':'linear',[2 0]\nMF2='down':'linear',[-2 0]\n\
            [Rules]\n1, 1 (1) : 1\n1, 2 (1) : 1\n";
        let f = Fis::<f64, 1, 1, 2, 2>::parse(text).unwrap();
        let out = f.infer(&[1e308]);
        assert_eq!((out.outputs, out.status), ([1.0], [Status::NonFinite]));
        assert_eq!(f.eval(&[5.0]), [0.0]);
    }

    /// `with_mfs` rebuilds the shapes it is given and checks them as the parser does.
    #[test]
    #[cfg(any(feature = "libm", feature = "micromath"))]
    fn with_mfs_rebuilds_and_checks() {
        let f = Fis::<f64, 1, 2, 2, 2>::parse(TWO_OUT).unwrap();
        let mut seen = std::vec::Vec::new();
        let g = f
            .with_mfs(|slot, mf| {
                seen.push(slot);
                match mf {
                    Mf::Triangle { a, b, c } => Mf::triangle(a, b + 0.5, c),
                    other => other,
                }
            })
            .unwrap();
        assert_eq!(seen.len(), f.inputs()[0].terms().len() + 2);
        assert!(!seen[0].output && seen.last().unwrap().output);
        assert_ne!(g, f);
        assert_eq!(g.inputs()[0].terms()[0].mf, Mf::triangle(0.0, 1.0, 1.0));
        // Parse the written text back: the same engine.
        assert_eq!(Fis::<f64, 1, 2, 2, 2>::parse(&g.to_string()).unwrap(), g);
        let e = f
            .with_mfs(|slot, mf| match mf {
                Mf::Triangle { a, b, c } if !slot.output => Mf::triangle(c, b, a),
                other => other,
            })
            .unwrap_err();
        assert_eq!(
            (e.kind, e.place),
            (
                ErrorKind::Unordered,
                Place::Input {
                    index: 0,
                    term: Some(0)
                }
            )
        );
        assert_eq!(g.mamdani_outputs().len(), 2);
    }

    #[test]
    fn sugeno_has_no_defuzzifier() {
        let text = TWO_OUT
            .replace("Type='mamdani'", "Type='sugeno'")
            .replace("DefuzzMethod='centroid'", "DefuzzMethod='wtaver'")
            .replace("MF1='a':'trimf',[0 1 2]", "MF1='a':'constant',[1.5]")
            .replace("MF1='g':'gaussmf',[0.5 0]", "MF1='g':'linear',[2 -1]");
        let f = Fis::<f32, 1, 2, 1, 1>::parse(&text).unwrap();
        assert!(!f.is_mamdani());
        assert_eq!(f.with_defuzz(Defuzz::ExactCentroid).unwrap(), f);
        assert_eq!(f.eval(&[0.5]), [1.5, 0.0]);
    }

    /// The same model in an engine sized for it and in the standard tier's capacities gives
    /// the same numbers bit for bit, `infer`'s strengths included (past the rule count: 0):
    /// the work follows the model's counts, and no slot past them is read.
    /// Found by fuzzing (`fuzz/seeds/eval_fis/found_bisector_output_terms_past_the_range.fll`,
    /// reduced): in `f32` the top sample of a 313-point bisector on [0, 10] is 10.000001, and
    /// the bisector returned it unclamped.
    #[test]
    #[cfg(any(feature = "libm", feature = "micromath"))] // gaussian terms
    fn the_bisector_stays_in_the_output_range() {
        let text = "Engine: tipper
InputVariable: service
  range: 0 10
  term: poor Gaussian 0 1.5
  term: good Gaussian 5 1.5
  term: excellent Gaussian 10 1.5
OutputVariable: tip
  range: 0 10
  aggregation: Maximum
  defuzzifier: Bisector 313
  default: 0
  term: cheap Triangle 2 5 10
  term: average Triangle 10 15 20
RuleBlock:
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  rule: if service is poor then tip is cheap
  rule: if service is good then tip is average
";
        let fis = StandardFis::<f32>::parse_fll(text).unwrap();
        for x in [0.0, 2.5, 5.0, 7.5, 10.0] {
            let y = fis.eval(&[x, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])[0];
            assert!((0.0..=10.0).contains(&y), "{x}: {y}");
        }
    }

    #[test]
    #[cfg(any(feature = "libm", feature = "micromath"))] // the files have smooth shapes
    fn capacities_do_not_change_the_numbers() {
        fn check<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(text: &str) {
            let tight = Fis::<f64, NI, NO, NT, NR>::parse(text).unwrap();
            let wide = <StandardFis>::parse(text).unwrap();
            let n = tight.inputs().len();
            let (mut state_t, mut state_w) = (tight.state(), wide.state());
            let specials = [f64::NAN, f64::INFINITY, -f64::INFINITY, -1e300, 1e-310];
            for k in 0..400usize {
                let mut x = [0.0; NI];
                let mut xw = [0.0; 8];
                for i in 0..n {
                    let (lo, hi) = tight.inputs()[i].range();
                    let v = if k % 37 == 36 {
                        specials[(k / 37 + i) % specials.len()]
                    } else {
                        let u = ((k * (2 * i + 3) + i) % 23) as f64 / 22.0;
                        lo - 0.1 * (hi - lo) + 1.2 * (hi - lo) * u
                    };
                    (x[i], xw[i]) = (v, v);
                }
                let (a, b) = (tight.infer(&x), wide.infer(&xw));
                for o in 0..NO {
                    assert_eq!(a.outputs[o].to_bits(), b.outputs[o].to_bits(), "{x:?}");
                    assert_eq!(a.status[o], b.status[o]);
                }
                assert!(b.outputs[NO..].iter().all(|&y| y == 0.0));
                for (r, &w) in b.strengths.iter().enumerate() {
                    let want = a.strengths.get(r).copied().unwrap_or(0.0);
                    assert_eq!(w.to_bits(), want.to_bits(), "rule {r} at {x:?}");
                }
                let (a, b) = (tight.step(&mut state_t, &x), wide.step(&mut state_w, &xw));
                assert_eq!(a.outputs[..], b.outputs[..NO]);
            }
        }
        check::<2, 2, 5, 5>(include_str!("testdata/all_features.fis"));
        check::<3, 2, 2, 3>(include_str!("testdata/sugeno_linear.fis"));
        check::<2, 1, 3, 3>(include_str!("testdata/tipper.fis"));
        check::<1, 2, 3, 4>(TWO_OUT);
    }
}
