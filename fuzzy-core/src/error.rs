//! Configuration errors: what is wrong and where.

use core::fmt;

use crate::name::Name;

/// Which part of a configuration an error refers to. Indices are 0-based here and printed
/// 1-based (as in MATLAB's `.fis` files) by `Display`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Place {
    /// The engine as a whole (counts, methods, defuzzifier).
    Engine,
    /// Input variable `index`, and `term` if one term is at fault.
    Input {
        /// Input index.
        index: usize,
        /// Term index, if one term is at fault.
        term: Option<usize>,
    },
    /// Output variable `index`, and `term` if one term is at fault.
    Output {
        /// Output index.
        index: usize,
        /// Term index, if one term is at fault.
        term: Option<usize>,
    },
    /// Rule `index`.
    Rule {
        /// Rule index.
        index: usize,
    },
}

/// What is wrong.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum ErrorKind {
    /// A parameter or range end is NaN or infinite.
    NonFinite,
    /// The range is empty or reversed (`lo < hi` is required).
    EmptyRange,
    /// Shape parameters out of order (e.g. `trimf` needs `a <= b <= c`).
    Unordered,
    /// A width parameter (`gaussmf` sigma, `gbellmf` a) is zero.
    ZeroWidth,
    /// A smooth shape is used but the engine's math backend is `NoMath`.
    NeedsMathBackend,
    /// A variable has no terms.
    NoTerms,
    /// More terms than the engine's term capacity `NT`.
    TooManyTerms,
    /// The engine has no inputs, no outputs or no rules, or more than its capacity.
    BadCount,
    /// A rule names a term index that the variable does not have.
    NoSuchTerm,
    /// A rule weight is not in [0, 1].
    WeightOutOfRange,
    /// A rule has no consequent for any output.
    NoConsequent,
    /// The exact centroid needs piecewise-linear output terms.
    NotPiecewiseLinear,
    /// The exact centroid needs min or product implication and max, sum or probabilistic-OR
    /// aggregation (the other norms make sets it does not integrate: curved, or with jumps).
    NoExactCentroid,
    /// A singleton output term has no area, so a centroid would ignore it.
    ZeroArea,
    /// A sampled defuzzifier needs at least 2 points.
    TooFewPoints,
    /// The range's width `hi − lo` is beyond the largest value of the number type (for
    /// `Q16`: 32768).
    RangeTooWide,
    /// More defuzzifier points than the number type can sum (`Q16`: at most 4095).
    TooManyPoints,
    /// A Sugeno rule negates its consequent, which has no meaning for a crisp rule output.
    NegatedSugenoConsequent,
    /// A consequent's hedges include `not` (feature `hedges`): a consequent's hedges change
    /// the rule's strength, and `not` would fire the term where the rule does not.
    NegatedHedgedConsequent,
    /// A hedged literal (feature `hedges`) whose chain is not one `Hedges::new` makes, or is
    /// empty or `not` alone (`Literal::Is` and `Literal::Not` are those).
    BadHedges,
    /// A Tsukamoto output term is not a monotonic shape (a shoulder, sigmoid, S, Z or concave
    /// shape), so it has no inverse.
    NotMonotonic,
    /// A firing floor (the strength a rule must exceed to fire) is not in [0, 1], or NaN.
    FloorOutOfRange,
    /// A `Discrete` term has no points, or more than [`DISCRETE_POINTS`](crate::DISCRETE_POINTS).
    BadPoints,
    /// A `Discrete` term's degree (a point's y) is not in [0, 1].
    DegreeOutOfRange,
    /// A `Binary` or `Discrete` term in a build without fuzzy-core's feature `discrete` (which
    /// gives them room and code; without it a firmware that uses neither pays nothing for them).
    NeedsFeatureDiscrete,
    /// A `Function` term's formula (feature `function`) does not leave one value, uses a
    /// constant it does not hold or one that is not finite (a deserialised formula).
    MalformedFormula,
    /// A `Function` term's formula reads an input beyond the engine's, or an output that is
    /// not defuzzified before the term's own (itself or a later one).
    FormulaOperand,
    /// An activation method (feature `activation`) with a threshold or value that is not
    /// finite, or other than `General` in an engine whose rules have links (feature
    /// `chained`).
    BadActivation,
}

impl ErrorKind {
    /// A one-line description (also the compile-time panic message of `const` constructors).
    pub const fn message(&self) -> &'static str {
        match self {
            Self::NonFinite => "a parameter or range end is NaN or infinite",
            Self::EmptyRange => "the range is empty or reversed (lo < hi is required)",
            Self::RangeTooWide => {
                "the range is wider than the number type can represent (hi - lo overflows)"
            }
            Self::TooManyPoints => "more defuzzifier points than the number type can sum",
            Self::Unordered => {
                "shape parameters are out of order (trimf needs a <= b <= c, trapmf a <= b <= c <= d, shoulders and rectangles a <= b)"
            }
            Self::ZeroWidth => {
                "a width parameter (gaussmf sigma, gbellmf a, spikemf width) is zero (or a cosinemf width not > 0)"
            }
            Self::NeedsMathBackend => {
                "a smooth membership function (or the hedge somewhat or seldom) needs a math backend (enable feature `libm` or `micromath`)"
            }
            Self::NoTerms => "a variable has no terms",
            Self::TooManyTerms => "a variable has more terms than the engine's term capacity",
            Self::BadCount => {
                "the number of inputs, outputs or rules is zero or exceeds the engine's capacity"
            }
            Self::NoSuchTerm => "a rule refers to a term the variable does not have",
            Self::WeightOutOfRange => "a rule weight is not in [0, 1]",
            Self::NoConsequent => "a rule has no consequent for any output",
            Self::NotPiecewiseLinear => {
                "the exact centroid needs piecewise-linear output terms (use a sampled centroid for smooth ones)"
            }
            Self::NoExactCentroid => {
                "the exact centroid needs min or product implication and max, sum or probor aggregation (use a sampled centroid with the others)"
            }
            Self::ZeroArea => "a singleton output term has no area; a centroid would ignore it",
            Self::TooFewPoints => "a sampled defuzzifier needs at least 2 points",
            Self::NegatedSugenoConsequent => "a Sugeno rule cannot negate its consequent",
            Self::BadHedges => {
                "a hedged literal's chain is invalid, empty or 'not' alone (use Literal::Is or Literal::Not for those)"
            }
            Self::NotMonotonic => {
                "a Tsukamoto output term must be monotonic (a ramp or shoulder, sigmoid with a slope, S, Z or concave shape)"
            }
            Self::FloorOutOfRange => {
                "a firing floor (the strength a rule must exceed) is not in [0, 1]"
            }
            Self::BadPoints => "a Discrete term needs 1 to 8 points",
            Self::MalformedFormula => {
                "a Function term's formula does not leave one value or holds a constant that is missing or not finite"
            }
            Self::BadActivation => {
                "an activation method's threshold is not finite, or a method other than General where rules have links"
            }
            Self::FormulaOperand => {
                "a Function term's formula reads an input the engine lacks or an output not defuzzified before its own"
            }
            Self::NeedsFeatureDiscrete => {
                "Binary and Discrete terms need fuzzy-core's feature `discrete`"
            }
            Self::DegreeOutOfRange => {
                "a Discrete term's degrees (the y of its points) must be in [0, 1]"
            }
            Self::NegatedHedgedConsequent => {
                "a consequent's hedges cannot include 'not' (a Mamdani consequent's complement is 'not' alone)"
            }
        }
    }
}

/// A configuration that cannot be used: where, with the names involved, and what is wrong.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ConfigError {
    /// Where.
    pub place: Place,
    /// The variable's name, if the error is in a variable.
    pub variable: Name,
    /// The term's name, if the error is in a term.
    pub term: Name,
    /// What.
    pub kind: ErrorKind,
}

impl ConfigError {
    pub(crate) const fn engine(kind: ErrorKind) -> Self {
        Self {
            place: Place::Engine,
            variable: Name::EMPTY,
            term: Name::EMPTY,
            kind,
        }
    }
    pub(crate) const fn rule(index: usize, kind: ErrorKind) -> Self {
        Self {
            place: Place::Rule { index },
            variable: Name::EMPTY,
            term: Name::EMPTY,
            kind,
        }
    }
}

impl ConfigError {
    /// What is wrong and where, as `Display` prints it, built in a `const fn`: the
    /// compile-time error of an invalid `const` engine says the same as `try_new` at run time
    /// (`rule 3, variable 'distance': a rule refers to a term the variable does not have`).
    pub const fn message(&self) -> Message {
        let mut m = Message::new();
        match self.place {
            Place::Engine => m = m.push("engine"),
            Place::Input { index, term } => m = self.at_variable(m, "input ", index, term),
            Place::Output { index, term } => m = self.at_variable(m, "output ", index, term),
            Place::Rule { index } => {
                m = m.push("rule ").push_count(index + 1);
                if !self.variable.is_empty() {
                    m = m
                        .push(", variable '")
                        .push(self.variable.as_str())
                        .push("'");
                }
            }
        }
        m.push(": ").push(self.kind.message())
    }

    const fn at_variable(
        &self,
        m: Message,
        what: &str,
        index: usize,
        term: Option<usize>,
    ) -> Message {
        let mut m = m
            .push(what)
            .push_count(index + 1)
            .push(" '")
            .push(self.variable.as_str())
            .push("'");
        if let Some(t) = term {
            m = m
                .push(", term ")
                .push_count(t + 1)
                .push(" '")
                .push(self.term.as_str())
                .push("'");
        }
        m
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message().as_str())
    }
}

/// The longest [`Message`], in bytes: room for two names of [`crate::NAME_CAPACITY`] bytes
/// and the longest description.
pub const MESSAGE_CAPACITY: usize = 256;

/// A short text built in a `const fn` (no heap, no formatting machinery): what
/// [`ConfigError::message`] returns. A longer text is cut at a character boundary.
#[derive(Clone, Copy)]
pub struct Message {
    bytes: [u8; MESSAGE_CAPACITY],
    len: usize,
}

impl Message {
    pub(crate) const fn new() -> Self {
        Self {
            bytes: [0; MESSAGE_CAPACITY],
            len: 0,
        }
    }

    /// `s` appended, whole characters only, as far as there is room.
    pub(crate) const fn push(mut self, s: &str) -> Self {
        let src = s.as_bytes();
        let mut end = src.len();
        if end > MESSAGE_CAPACITY - self.len {
            end = MESSAGE_CAPACITY - self.len;
            // Back to a character boundary (no continuation byte first).
            while end > 0 && (src[end] & 0xC0) == 0x80 {
                end -= 1;
            }
        }
        let mut i = 0;
        while i < end {
            self.bytes[self.len] = src[i];
            self.len += 1;
            i += 1;
        }
        self
    }

    /// `n` in decimal appended.
    pub(crate) const fn push_count(self, mut n: usize) -> Self {
        let mut digits = [0u8; 20];
        let mut k = digits.len();
        loop {
            k -= 1;
            digits[k] = b'0' + (n % 10) as u8;
            n /= 10;
            if n == 0 {
                break;
            }
        }
        match core::str::from_utf8(digits.split_at(k).1) {
            Ok(s) => self.push(s),
            Err(_) => self,
        }
    }

    /// The text.
    pub const fn as_str(&self) -> &str {
        match core::str::from_utf8(self.bytes.split_at(self.len).0) {
            Ok(s) => s,
            Err(_) => "",
        }
    }
}

impl fmt::Display for Message {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl fmt::Debug for Message {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.as_str(), f)
    }
}

impl core::error::Error for ConfigError {}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::string::ToString;

    #[test]
    fn display_names_place_and_problem() {
        let e = ConfigError {
            place: Place::Input {
                index: 0,
                term: Some(1),
            },
            variable: Name::new("angle_error"),
            term: Name::new("Z"),
            kind: ErrorKind::Unordered,
        };
        let s = e.to_string();
        assert!(
            s.starts_with("input 1 'angle_error', term 2 'Z': shape parameters"),
            "{s}"
        );
        assert_eq!(
            ConfigError::rule(2, ErrorKind::NoSuchTerm).to_string(),
            "rule 3: a rule refers to a term the variable does not have"
        );
    }
}
