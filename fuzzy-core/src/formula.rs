//! Formulas: fuzzylite's `Function` term as a Takagi-Sugeno rule output
//! ([`Crisp::Function`](crate::Crisp::Function)), feature `function`.
//!
//! A [`Formula`] is an expression of the engine's inputs, of the outputs defuzzified before
//! its own (an engine defuzzifies its outputs in order) and of `x`, the rule's strength
//! (fuzzylite's `WeightedAverage` evaluates a Takagi-Sugeno term at the rule's activation
//! degree). It is compiled once, at configuration time, into postfix operations in fixed
//! arrays ([`FORMULA_OPS`] operations, [`FORMULA_CONSTANTS`] constants): no heap, no
//! recursion when it is evaluated, and an evaluation that cannot fail (a result that is not
//! finite, such as `sin(x)/x` at 0, makes the output's value not finite, which the engine's
//! no-fire policy then replaces: [`Status::NonFinite`](crate::Status::NonFinite)).
//!
//! # The language (fuzzylite 6's `Function`)
//! - numbers (`2`, `0.5`, `1e-3`), the names of the engine's variables, and `x`;
//! - the operators, from the tightest: `!` (not) and `~` (negation), `^` (power, right to
//!   left), `*` `/` `%` (remainder, as `fmod`), `+` `-`, `and`, `or`; parentheses; a `-` or
//!   `+` where an operand is expected is a sign (fuzzylite refuses it; written back as `~`);
//! - the functions `abs`, `acos`, `acosh`, `asin`, `asinh`, `atan`, `atanh`, `ceil`, `cos`,
//!   `cosh`, `exp`, `fabs`, `floor`, `log`, `log10`, `log1p`, `round`, `sin`, `sinh`,
//!   `sqrt`, `tan`, `tanh` of one argument and `atan2`, `fmod`, `pow`, `max`, `min`, `eq`,
//!   `neq`, `gt`, `ge`, `lt`, `le` of two.
//!
//! As in fuzzylite, comparisons and logic give 1 or 0 and compare to within 10⁻⁶ (`eq(a, b)`
//! is 1 when |a − b| < 10⁻⁶; `a and b` is 1 when both are 1 to within 10⁻⁶), `round` rounds
//! halves away from zero, and `max`/`min` of a NaN and a number are the number (fuzzylite
//! 6.0's `Op::max`; fuzzylite 7 gives NaN).
//!
//! # Arithmetic
//! A formula computes in `f64` with the `libm` crate whatever the engine's number type (its
//! inputs and outputs are converted), as fuzzylite computes in `double`: one evaluator for
//! `f32`, `f64` and `Q16`, correctly rounded to within an ulp, identical on every target.

use core::fmt;

use crate::name::Name;
use crate::num::Real;

/// The most operations (operands, operators and function calls) a [`Formula`] holds.
pub const FORMULA_OPS: usize = 32;
/// The most distinct numbers a [`Formula`] holds.
pub const FORMULA_CONSTANTS: usize = 8;
/// fuzzylite's tolerance of comparisons (`fuzzylite::macheps`).
const MACHEPS: f64 = 1e-6;
/// The deepest the compiler nests (parentheses, calls, operators' right operands, unary
/// operators): more than any formula of [`FORMULA_OPS`] operations needs as this module
/// writes it.
const MAX_NESTING: usize = 2 * FORMULA_OPS;

/// What a name in a formula stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Operand {
    /// The engine's input with this index.
    Input(u8),
    /// The engine's output with this index; it must come before the output whose term the
    /// formula is.
    Output(u8),
    /// `x`: the rule's strength.
    Arg,
}

/// A function of one argument (operators `~` and `!` included).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[allow(missing_docs)]
pub enum Unary {
    /// `~a`, `-a`.
    Neg,
    /// `!a`: 0 if a is 1 (to within 10⁻⁶), else 1.
    Not,
    /// `abs`, `fabs`.
    Abs,
    Acos,
    Acosh,
    Asin,
    Asinh,
    Atan,
    Atanh,
    Ceil,
    Cos,
    Cosh,
    Exp,
    Floor,
    /// Natural logarithm.
    Log,
    Log10,
    Log1p,
    /// Halves away from zero (fuzzylite's `Op::round`).
    Round,
    Sin,
    Sinh,
    Sqrt,
    Tan,
    Tanh,
}

/// A function of two arguments (the binary operators included).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[allow(missing_docs)]
pub enum Binary {
    Add,
    Sub,
    Mul,
    Div,
    /// `%`, `fmod`: the remainder with the sign of the dividend.
    Rem,
    /// `^`, `pow`.
    Pow,
    /// 1 if both are 1 (to within 10⁻⁶), else 0.
    And,
    /// 1 if either is 1 (to within 10⁻⁶), else 0.
    Or,
    /// `atan2(y, x)`.
    Atan2,
    Eq,
    Neq,
    Gt,
    Ge,
    Lt,
    Le,
    Max,
    Min,
}

/// One step of a formula in postfix order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Op {
    /// Push a variable's value.
    Load(Operand),
    /// Push the formula's constant with this index.
    Const(u8),
    /// Replace the top value by the function of it.
    Unary(Unary),
    /// Replace the two top values (`a` below `b`) by the function of them.
    Binary(Binary),
}

/// Why a formula cannot be compiled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum FormulaError {
    /// The text is empty.
    Empty,
    /// A character that is not part of the language.
    BadChar(char),
    /// A token where another was expected (the text says what was expected).
    Expected(&'static str),
    /// A name that is no variable of the engine (or not one the formula may use).
    UnknownName(Name),
    /// An output that is not defuzzified before the one whose term the formula is (itself or
    /// a later one): its value would be the previous step's.
    LaterOutput(Name),
    /// A name followed by `(` that is no function.
    UnknownFunction(Name),
    /// A function given the wrong number of arguments.
    Arity {
        /// The function.
        function: Name,
        /// How many it takes.
        expected: usize,
    },
    /// More operations than [`FORMULA_OPS`] or numbers than [`FORMULA_CONSTANTS`], or
    /// parentheses nested deeper than twice [`FORMULA_OPS`].
    TooLong {
        /// `"operations"`, `"numbers"` or `"nesting"`.
        what: &'static str,
        /// The capacity.
        capacity: usize,
    },
    /// Operations in an order that does not leave exactly one value (a formula built from
    /// parts), a constant index beyond the constants, or a constant that is not finite.
    Malformed,
}

impl fmt::Display for FormulaError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty => f.write_str("empty formula"),
            Self::BadChar(c) => write!(f, "unexpected character {c:?} in the formula"),
            Self::Expected(what) => write!(f, "formula: expected {what}"),
            Self::UnknownName(n) => write!(
                f,
                "formula: no variable '{n}' (a formula reads the inputs and the outputs declared before its own)"
            ),
            Self::LaterOutput(n) => write!(
                f,
                "formula: output '{n}' is not defuzzified before this one (only earlier outputs can be used)"
            ),
            Self::UnknownFunction(n) => write!(f, "formula: no function '{n}'"),
            Self::Arity { function, expected } => write!(
                f,
                "formula: '{function}' takes {expected} argument{}",
                if *expected == 1 { "" } else { "s" }
            ),
            Self::TooLong { what, capacity } => {
                write!(f, "formula: more {what} than the capacity of {capacity}")
            }
            Self::Malformed => f.write_str("formula: operations that do not leave one value"),
        }
    }
}

impl core::error::Error for FormulaError {}

const UNARY_NAMES: [(&str, Unary); 22] = [
    ("abs", Unary::Abs),
    ("acos", Unary::Acos),
    ("acosh", Unary::Acosh),
    ("asin", Unary::Asin),
    ("asinh", Unary::Asinh),
    ("atan", Unary::Atan),
    ("atanh", Unary::Atanh),
    ("ceil", Unary::Ceil),
    ("cos", Unary::Cos),
    ("cosh", Unary::Cosh),
    ("exp", Unary::Exp),
    ("fabs", Unary::Abs),
    ("floor", Unary::Floor),
    ("log", Unary::Log),
    ("log10", Unary::Log10),
    ("log1p", Unary::Log1p),
    ("round", Unary::Round),
    ("sin", Unary::Sin),
    ("sinh", Unary::Sinh),
    ("sqrt", Unary::Sqrt),
    ("tan", Unary::Tan),
    ("tanh", Unary::Tanh),
];

const BINARY_NAMES: [(&str, Binary); 11] = [
    ("atan2", Binary::Atan2),
    ("fmod", Binary::Rem),
    ("pow", Binary::Pow),
    ("max", Binary::Max),
    ("min", Binary::Min),
    ("eq", Binary::Eq),
    ("neq", Binary::Neq),
    ("gt", Binary::Gt),
    ("ge", Binary::Ge),
    ("lt", Binary::Lt),
    ("le", Binary::Le),
];

#[expect(
    clippy::float_cmp,
    reason = "fuzzylite's `Op::isEq`: exactly equal, or within macheps"
)]
fn close(a: f64, b: f64) -> bool {
    // fuzzylite's `Op::isEq`: equal, within macheps, or both NaN.
    a == b || libm::fabs(a - b) < MACHEPS || (a.is_nan() && b.is_nan())
}

fn truth(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

impl Unary {
    /// The function's value.
    #[must_use]
    pub fn apply(self, a: f64) -> f64 {
        match self {
            Self::Neg => -a,
            Self::Not => truth(!close(a, 1.0)),
            Self::Abs => libm::fabs(a),
            Self::Acos => libm::acos(a),
            Self::Acosh => libm::acosh(a),
            Self::Asin => libm::asin(a),
            Self::Asinh => libm::asinh(a),
            Self::Atan => libm::atan(a),
            Self::Atanh => libm::atanh(a),
            Self::Ceil => libm::ceil(a),
            Self::Cos => libm::cos(a),
            Self::Cosh => libm::cosh(a),
            Self::Exp => libm::exp(a),
            Self::Floor => libm::floor(a),
            Self::Log => libm::log(a),
            Self::Log10 => libm::log10(a),
            Self::Log1p => libm::log1p(a),
            Self::Round => {
                if a > 0.0 {
                    libm::floor(a + 0.5)
                } else {
                    libm::ceil(a - 0.5)
                }
            }
            Self::Sin => libm::sin(a),
            Self::Sinh => libm::sinh(a),
            Self::Sqrt => libm::sqrt(a),
            Self::Tan => libm::tan(a),
            Self::Tanh => libm::tanh(a),
        }
    }

    /// The name a formula calls it by (the operator for `~` and `!`).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Neg => "~",
            Self::Not => "!",
            _ => UNARY_NAMES
                .iter()
                .find(|(_, u)| *u == self)
                .map_or("", |(n, _)| n),
        }
    }
}

impl Binary {
    /// The function's value.
    #[must_use]
    pub fn apply(self, a: f64, b: f64) -> f64 {
        match self {
            Self::Add => a + b,
            Self::Sub => a - b,
            Self::Mul => a * b,
            Self::Div => a / b,
            Self::Rem => libm::fmod(a, b),
            Self::Pow => libm::pow(a, b),
            Self::And => truth(close(a, 1.0) && close(b, 1.0)),
            Self::Or => truth(close(a, 1.0) || close(b, 1.0)),
            Self::Atan2 => libm::atan2(a, b),
            Self::Eq => truth(close(a, b)),
            Self::Neq => truth(!close(a, b)),
            Self::Gt => truth(!close(a, b) && a > b),
            Self::Ge => truth(close(a, b) || a > b),
            Self::Lt => truth(!close(a, b) && a < b),
            Self::Le => truth(close(a, b) || a < b),
            // fuzzylite 6.0's `Op::max` and `Op::min`: the number of a NaN and a number, and
            // of equals (0 and −0) the second (a comparison with a NaN is false: `b`).
            Self::Max => {
                if a > b || b.is_nan() {
                    a
                } else {
                    b
                }
            }
            Self::Min => {
                if a < b || b.is_nan() {
                    a
                } else {
                    b
                }
            }
        }
    }

    /// The infix operator, for those that have one.
    #[must_use]
    pub const fn operator(self) -> Option<&'static str> {
        Some(match self {
            Self::Add => "+",
            Self::Sub => "-",
            Self::Mul => "*",
            Self::Div => "/",
            Self::Rem => "%",
            Self::Pow => "^",
            Self::And => "and",
            Self::Or => "or",
            _ => return None,
        })
    }

    /// The operator's precedence (higher binds tighter) and whether it groups right to left.
    const fn precedence(self) -> (u8, bool) {
        match self {
            Self::Pow => (90, true),
            Self::Mul | Self::Div | Self::Rem => (80, false),
            Self::Add | Self::Sub => (70, false),
            Self::And => (60, false),
            Self::Or => (50, false),
            _ => (0, false),
        }
    }

    /// The function's name (`pow`, `fmod`, … for the operators' function forms).
    #[must_use]
    pub fn name(self) -> &'static str {
        BINARY_NAMES
            .iter()
            .find(|(_, f)| *f == self)
            .map_or_else(|| self.operator().unwrap_or(""), |(n, _)| n)
    }
}

/// A compiled formula: postfix operations and their constants, in fixed arrays.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Formula {
    ops: [Op; FORMULA_OPS],
    len: u8,
    consts: [f64; FORMULA_CONSTANTS],
    n_consts: u8,
}

/// The placeholder in unused slots.
const NOP: Op = Op::Const(0);

impl Formula {
    /// A formula from its postfix operations and constants, checked.
    ///
    /// # Errors
    /// [`FormulaError::TooLong`] beyond the capacities, [`FormulaError::Malformed`] if the
    /// operations do not leave exactly one value or use a constant beyond `consts`.
    pub const fn try_new(ops: &[Op], consts: &[f64]) -> Result<Self, FormulaError> {
        if ops.len() > FORMULA_OPS {
            return Err(FormulaError::TooLong {
                what: "operations",
                capacity: FORMULA_OPS,
            });
        }
        if consts.len() > FORMULA_CONSTANTS {
            return Err(FormulaError::TooLong {
                what: "numbers",
                capacity: FORMULA_CONSTANTS,
            });
        }
        let mut f = Self {
            ops: [NOP; FORMULA_OPS],
            len: ops.len() as u8,
            consts: [0.0; FORMULA_CONSTANTS],
            n_consts: consts.len() as u8,
        };
        let mut i = 0;
        while i < ops.len() {
            f.ops[i] = ops[i];
            i += 1;
        }
        let mut i = 0;
        while i < consts.len() {
            f.consts[i] = consts[i];
            i += 1;
        }
        match f.check() {
            Ok(()) => Ok(f),
            Err(e) => Err(e),
        }
    }

    /// As [`Formula::try_new`], for `const` engines (what `fuzzydrive codegen` writes).
    ///
    /// # Panics
    /// If [`Formula::try_new`] fails (a compile error in a `const`).
    #[must_use]
    pub const fn new(ops: &[Op], consts: &[f64]) -> Self {
        match Self::try_new(ops, consts) {
            Ok(f) => f,
            Err(_) => panic!("malformed formula"),
        }
    }

    /// Whether the operations leave exactly one value on the stack, never take more than
    /// there are, and use only stored constants (what a deserialised formula must satisfy).
    ///
    /// # Errors
    /// [`FormulaError::Malformed`] if not.
    pub const fn check(&self) -> Result<(), FormulaError> {
        if self.len as usize > FORMULA_OPS || self.n_consts as usize > FORMULA_CONSTANTS {
            return Err(FormulaError::Malformed);
        }
        let mut i = 0;
        while i < self.n_consts as usize {
            if !self.consts[i].is_finite() {
                return Err(FormulaError::Malformed);
            }
            i += 1;
        }
        let mut depth = 0usize;
        let mut i = 0;
        while i < self.len as usize {
            depth = match self.ops[i] {
                Op::Load(_) => depth + 1,
                Op::Const(k) => {
                    if k >= self.n_consts {
                        return Err(FormulaError::Malformed);
                    }
                    depth + 1
                }
                Op::Unary(_) if depth >= 1 => depth,
                Op::Binary(_) if depth >= 2 => depth - 1,
                _ => return Err(FormulaError::Malformed),
            };
            i += 1;
        }
        if depth == 1 {
            Ok(())
        } else {
            Err(FormulaError::Malformed)
        }
    }

    /// Whether every input the formula reads has an index below `n_inputs` and every output
    /// one below `n_outputs` (the outputs defuzzified before the term's own).
    #[must_use]
    pub const fn reads_within(&self, n_inputs: usize, n_outputs: usize) -> bool {
        let mut i = 0;
        while i < self.len as usize && i < FORMULA_OPS {
            match self.ops[i] {
                Op::Load(Operand::Input(k)) if k as usize >= n_inputs => return false,
                Op::Load(Operand::Output(k)) if k as usize >= n_outputs => return false,
                _ => {}
            }
            i += 1;
        }
        true
    }

    /// Compiles `text`; `resolve` says what each name other than `x` stands for (an error
    /// for a name it does not know: [`FormulaError::UnknownName`] or
    /// [`FormulaError::LaterOutput`]).
    ///
    /// ```
    /// use fuzzy_core::formula::{Formula, FormulaError, Operand};
    /// use fuzzy_core::Name;
    /// let f = Formula::parse("sin(inputX)/inputX", |n| match n {
    ///     "inputX" => Ok(Operand::Input(0)),
    ///     _ => Err(FormulaError::UnknownName(Name::new(n))),
    /// })
    /// .unwrap();
    /// assert!((f.eval(&[2.0], &[], 0.0) - libm::sin(2.0) / 2.0).abs() < 1e-15);
    /// ```
    ///
    /// # Errors
    /// The first problem found, [`FormulaError`].
    pub fn parse(
        text: &str,
        resolve: impl FnMut(&str) -> Result<Operand, FormulaError>,
    ) -> Result<Self, FormulaError> {
        let mut p = Compiler {
            lex: Lexer { text, at: 0 },
            out: Self {
                ops: [NOP; FORMULA_OPS],
                len: 0,
                consts: [0.0; FORMULA_CONSTANTS],
                n_consts: 0,
            },
            resolve,
            depth: 0,
        };
        if p.lex.peek()? == Token::End {
            return Err(FormulaError::Empty);
        }
        p.expression(0)?;
        if p.lex.next()? != Token::End {
            return Err(FormulaError::Expected("an operator or the end"));
        }
        p.out.check()?;
        Ok(p.out)
    }

    /// The postfix operations.
    #[must_use]
    pub fn ops(&self) -> &[Op] {
        self.ops.get(..usize::from(self.len)).unwrap_or(&[])
    }

    /// The constants the operations refer to.
    #[must_use]
    pub fn constants(&self) -> &[f64] {
        self.consts.get(..usize::from(self.n_consts)).unwrap_or(&[])
    }

    /// The variables the formula reads.
    pub fn operands(&self) -> impl Iterator<Item = Operand> + '_ {
        self.ops().iter().filter_map(|op| match op {
            Op::Load(v) => Some(*v),
            _ => None,
        })
    }

    /// The formula's value for these inputs, outputs defuzzified so far and rule strength
    /// `arg` (`x`); NaN if a variable is beyond the slices (configuration checks prevent
    /// that) or if the arithmetic gives NaN. Never panics.
    #[must_use]
    pub fn eval<T: Real>(&self, inputs: &[T], outputs: &[T], arg: T) -> f64 {
        let mut stack = [0.0f64; FORMULA_OPS];
        let mut n = 0usize;
        for op in self.ops() {
            let v = match *op {
                Op::Load(Operand::Input(i)) => {
                    inputs.get(usize::from(i)).map_or(f64::NAN, |v| v.to_f64())
                }
                Op::Load(Operand::Output(i)) => {
                    outputs.get(usize::from(i)).map_or(f64::NAN, |v| v.to_f64())
                }
                Op::Load(Operand::Arg) => arg.to_f64(),
                Op::Const(k) => self.consts.get(usize::from(k)).copied().unwrap_or(f64::NAN),
                Op::Unary(f) => {
                    n = n.saturating_sub(1);
                    f.apply(stack.get(n).copied().unwrap_or(f64::NAN))
                }
                Op::Binary(f) => {
                    n = n.saturating_sub(2);
                    let a = stack.get(n).copied().unwrap_or(f64::NAN);
                    let b = stack.get(n + 1).copied().unwrap_or(f64::NAN);
                    f.apply(a, b)
                }
            };
            if let Some(slot) = stack.get_mut(n) {
                *slot = v;
            }
            n += 1;
        }
        if n == 1 { stack[0] } else { f64::NAN }
    }

    /// Writes the formula in fuzzylite's language, every binary operation in parentheses
    /// (reads back as the same operations); `name` gives each variable's name.
    ///
    /// # Errors
    /// Those of `out`, and [`fmt::Error`] if a variable's name is not one a formula can say
    /// (a letter or `_`, then letters, digits and `_`; not `x`, which is the rule's strength).
    pub fn write<W: fmt::Write + ?Sized, S: AsRef<str>>(
        &self,
        out: &mut W,
        mut name: impl FnMut(Operand) -> S,
    ) -> fmt::Result {
        // Where each operation's subtree starts.
        let mut start = [0u8; FORMULA_OPS];
        let mut roots = [0u8; FORMULA_OPS];
        let mut n = 0usize;
        for (i, op) in self.ops().iter().enumerate() {
            let s = match op {
                Op::Load(_) | Op::Const(_) => i,
                Op::Unary(_) => {
                    n = n.saturating_sub(1);
                    roots
                        .get(n)
                        .map_or(i, |&r| usize::from(start[usize::from(r)]))
                }
                Op::Binary(_) => {
                    n = n.saturating_sub(2);
                    roots
                        .get(n)
                        .map_or(i, |&r| usize::from(start[usize::from(r)]))
                }
            };
            if let (Some(st), Some(r)) = (start.get_mut(i), roots.get_mut(n)) {
                *st = s as u8;
                *r = i as u8;
            }
            n += 1;
        }
        match self.ops().len().checked_sub(1) {
            Some(root) => self.write_at(out, &mut name, &start, root),
            None => Ok(()),
        }
    }

    fn write_at<W: fmt::Write + ?Sized, S: AsRef<str>>(
        &self,
        out: &mut W,
        name: &mut impl FnMut(Operand) -> S,
        start: &[u8; FORMULA_OPS],
        at: usize,
    ) -> fmt::Result {
        let Some(&op) = self.ops().get(at) else {
            return Ok(());
        };
        // A binary operation's right operand is the subtree ending just before it; the left
        // one ends just before the right one starts.
        let right = at.wrapping_sub(1);
        let left = usize::from(start.get(right).copied().unwrap_or(0)).wrapping_sub(1);
        match op {
            Op::Load(Operand::Arg) => out.write_str("x"),
            Op::Load(v) => {
                let n = name(v);
                if !is_name(n.as_ref()) {
                    // (It would not read back as this variable.)
                    return Err(fmt::Error);
                }
                out.write_str(n.as_ref())
            }
            Op::Const(k) => {
                let c = self.consts.get(usize::from(k)).copied().unwrap_or(f64::NAN);
                // (`{}` never writes an exponent, which fuzzylite could not read; `~c` reads
                // back as the negative number.)
                if c.is_sign_negative() {
                    write!(out, "~{}", -c)
                } else {
                    write!(out, "{c}")
                }
            }
            // The unary operators bind tightest and apply to what follows them: an operand, a
            // call or a parenthesised operation, as every operand is written.
            Op::Unary(Unary::Neg) => {
                out.write_char('~')?;
                self.write_at(out, name, start, right)
            }
            Op::Unary(Unary::Not) => {
                out.write_char('!')?;
                self.write_at(out, name, start, right)
            }
            Op::Unary(f) => {
                write!(out, "{}(", f.name())?;
                self.write_at(out, name, start, right)?;
                out.write_char(')')
            }
            Op::Binary(f) => match f.operator() {
                Some(sym) => {
                    out.write_char('(')?;
                    self.write_at(out, name, start, left)?;
                    write!(out, " {sym} ")?;
                    self.write_at(out, name, start, right)?;
                    out.write_char(')')
                }
                None => {
                    write!(out, "{}(", f.name())?;
                    self.write_at(out, name, start, left)?;
                    out.write_str(", ")?;
                    self.write_at(out, name, start, right)?;
                    out.write_char(')')
                }
            },
        }
    }
}

/// Whether `s` reads as a variable's name in a formula.
fn is_name(s: &str) -> bool {
    let mut chars = s.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && s != "x"
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Token<'a> {
    Number(f64),
    Word(&'a str),
    Sym(char),
    End,
}

struct Lexer<'a> {
    text: &'a str,
    at: usize,
}

impl<'a> Lexer<'a> {
    fn peek(&mut self) -> Result<Token<'a>, FormulaError> {
        let at = self.at;
        let t = self.next();
        self.at = at;
        t
    }

    fn next(&mut self) -> Result<Token<'a>, FormulaError> {
        let rest = self.text.get(self.at..).unwrap_or("");
        let trimmed = rest.trim_start();
        self.at += rest.len() - trimmed.len();
        let Some(c) = trimmed.chars().next() else {
            return Ok(Token::End);
        };
        let bytes = trimmed.as_bytes();
        let take = |n: usize| trimmed.get(..n).unwrap_or("");
        if c.is_ascii_digit() || c == '.' {
            let mut n = 0;
            while bytes
                .get(n)
                .is_some_and(|b| b.is_ascii_digit() || *b == b'.')
            {
                n += 1;
            }
            if matches!(bytes.get(n), Some(b'e' | b'E')) {
                let mut m = n + 1;
                if matches!(bytes.get(m), Some(b'+' | b'-')) {
                    m += 1;
                }
                if bytes.get(m).is_some_and(u8::is_ascii_digit) {
                    while bytes.get(m).is_some_and(u8::is_ascii_digit) {
                        m += 1;
                    }
                    n = m;
                }
            }
            self.at += n;
            return match take(n).parse::<f64>() {
                Ok(c) if c.is_finite() => Ok(Token::Number(c)),
                _ => Err(FormulaError::Expected("a finite number")),
            };
        }
        if c.is_ascii_alphabetic() || c == '_' {
            let n = bytes
                .iter()
                .position(|b| !(b.is_ascii_alphanumeric() || *b == b'_'))
                .unwrap_or(bytes.len());
            self.at += n;
            return Ok(Token::Word(take(n)));
        }
        if "+-*/%^~!(),".contains(c) {
            self.at += 1;
            return Ok(Token::Sym(c));
        }
        Err(FormulaError::BadChar(c))
    }
}

struct Compiler<'a, R> {
    lex: Lexer<'a>,
    out: Formula,
    resolve: R,
    depth: usize,
}

impl<R: FnMut(&str) -> Result<Operand, FormulaError>> Compiler<'_, R> {
    fn emit(&mut self, op: Op) -> Result<(), FormulaError> {
        let slot =
            self.out
                .ops
                .get_mut(usize::from(self.out.len))
                .ok_or(FormulaError::TooLong {
                    what: "operations",
                    capacity: FORMULA_OPS,
                })?;
        *slot = op;
        self.out.len += 1;
        Ok(())
    }

    /// Negates the value just compiled: a number becomes the negative number (so that a
    /// negative constant, written `(~c)`, reads back as the same operations), anything else
    /// gets a negation.
    fn negate(&mut self) -> Result<(), FormulaError> {
        let last = usize::from(self.out.len).checked_sub(1);
        if let Some(Op::Const(k)) = last.and_then(|i| self.out.ops.get(i).copied()) {
            let c = self.out.consts.get(usize::from(k)).copied().unwrap_or(0.0);
            self.out.len -= 1;
            // The constant goes if nothing else uses it and it is the last one stored.
            let used = self.out.ops().contains(&Op::Const(k));
            if !used && usize::from(k) + 1 == usize::from(self.out.n_consts) {
                self.out.n_consts -= 1;
                if let Some(slot) = self.out.consts.get_mut(usize::from(k)) {
                    *slot = 0.0;
                }
            }
            return self.constant(-c);
        }
        self.emit(Op::Unary(Unary::Neg))
    }

    fn constant(&mut self, c: f64) -> Result<(), FormulaError> {
        let known = self
            .out
            .constants()
            .iter()
            .position(|k| k.to_bits() == c.to_bits());
        let k = match known {
            Some(k) => k,
            None => {
                let k = usize::from(self.out.n_consts);
                let slot = self.out.consts.get_mut(k).ok_or(FormulaError::TooLong {
                    what: "numbers",
                    capacity: FORMULA_CONSTANTS,
                })?;
                *slot = c;
                self.out.n_consts += 1;
                k
            }
        };
        self.emit(Op::Const(k as u8))
    }

    /// One level deeper: at most [`MAX_NESTING`] (each level is a frame of the compiler's
    /// recursion).
    fn enter(&mut self) -> Result<(), FormulaError> {
        self.depth += 1;
        if self.depth > MAX_NESTING {
            return Err(FormulaError::TooLong {
                what: "nesting",
                capacity: MAX_NESTING,
            });
        }
        Ok(())
    }

    /// Precedence climbing: an operand, then operators binding tighter than `min`.
    fn expression(&mut self, min: u8) -> Result<(), FormulaError> {
        self.enter()?;
        self.operand()?;
        loop {
            let f = match self.lex.peek()? {
                Token::Sym('+') => Binary::Add,
                Token::Sym('-') => Binary::Sub,
                Token::Sym('*') => Binary::Mul,
                Token::Sym('/') => Binary::Div,
                Token::Sym('%') => Binary::Rem,
                Token::Sym('^') => Binary::Pow,
                Token::Word("and") => Binary::And,
                Token::Word("or") => Binary::Or,
                _ => break,
            };
            let (p, right) = f.precedence();
            if p <= min {
                break;
            }
            self.lex.next()?;
            self.expression(if right { p - 1 } else { p })?;
            self.emit(Op::Binary(f))?;
        }
        self.depth -= 1;
        Ok(())
    }

    fn operand(&mut self) -> Result<(), FormulaError> {
        match self.lex.next()? {
            Token::Number(c) => self.constant(c),
            // fuzzylite's unary operators bind tighter than `^`; a sign binds as in
            // arithmetic (`-2^2` is −4).
            Token::Sym(c @ ('~' | '!')) => {
                self.enter()?;
                self.operand()?;
                self.depth -= 1;
                if c == '~' {
                    self.negate()
                } else {
                    self.emit(Op::Unary(Unary::Not))
                }
            }
            Token::Sym('-') => {
                self.expression(80)?;
                self.negate()
            }
            Token::Sym('+') => self.expression(80),
            Token::Sym('(') => {
                self.expression(0)?;
                match self.lex.next()? {
                    Token::Sym(')') => Ok(()),
                    _ => Err(FormulaError::Expected("')'")),
                }
            }
            Token::Word(w) => {
                if self.lex.peek()? != Token::Sym('(') {
                    let v = if w == "x" {
                        Operand::Arg
                    } else {
                        (self.resolve)(w)?
                    };
                    return self.emit(Op::Load(v));
                }
                self.lex.next()?;
                let name = || Name::new(w.get(..crate::NAME_CAPACITY).unwrap_or(w));
                let op = if let Some(&(_, f)) = UNARY_NAMES.iter().find(|(n, _)| *n == w) {
                    Op::Unary(f)
                } else if let Some(&(_, f)) = BINARY_NAMES.iter().find(|(n, _)| *n == w) {
                    Op::Binary(f)
                } else {
                    return Err(FormulaError::UnknownFunction(name()));
                };
                let expected = if matches!(op, Op::Unary(_)) { 1 } else { 2 };
                let mut given = 0;
                loop {
                    self.expression(0)?;
                    given += 1;
                    match self.lex.next()? {
                        Token::Sym(',') => {}
                        Token::Sym(')') => break,
                        _ => return Err(FormulaError::Expected("',' or ')'")),
                    }
                }
                if given != expected {
                    return Err(FormulaError::Arity {
                        function: name(),
                        expected,
                    });
                }
                self.emit(op)
            }
            Token::End => Err(FormulaError::Expected("an operand")),
            Token::Sym(_) => Err(FormulaError::Expected("an operand")),
        }
    }
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "these tests check exact values")]
mod tests {
    use super::*;
    extern crate std;
    use std::string::{String, ToString};

    fn names(n: &str) -> Result<Operand, FormulaError> {
        match n {
            "a" => Ok(Operand::Input(0)),
            "b" => Ok(Operand::Input(1)),
            "y" => Ok(Operand::Output(0)),
            "late" => Err(FormulaError::LaterOutput(Name::new(n))),
            _ => Err(FormulaError::UnknownName(Name::new(n))),
        }
    }

    fn eval(text: &str, a: f64, b: f64) -> f64 {
        Formula::parse(text, names)
            .unwrap()
            .eval(&[a, b], &[10.0], 0.25)
    }

    fn text(f: &Formula) -> String {
        let mut s = String::new();
        f.write(&mut s, |v| match v {
            Operand::Input(0) => "a",
            Operand::Input(_) => "b",
            Operand::Output(_) => "y",
            Operand::Arg => "x",
        })
        .unwrap();
        s
    }

    #[test]
    fn arithmetic_and_precedence() {
        assert_eq!(eval("1 + 2 * 3", 0.0, 0.0), 7.0);
        assert_eq!(eval("(1 + 2) * 3", 0.0, 0.0), 9.0);
        assert_eq!(eval("2 ^ 3 ^ 2", 0.0, 0.0), 512.0);
        assert_eq!(eval("10 - 4 - 3", 0.0, 0.0), 3.0);
        assert_eq!(eval("12 / 3 / 2", 0.0, 0.0), 2.0);
        assert_eq!(eval("7 % 4", 0.0, 0.0), 3.0);
        assert_eq!(eval("-7 % 4", 0.0, 0.0), -3.0);
        assert_eq!(eval("-2^2", 0.0, 0.0), -4.0);
        // A sign on a number is a negative number (`(~1.5)` is how one is written).
        let f = Formula::parse("-1.5 + ~1.5 * 1.5", names).unwrap();
        assert_eq!(f.constants(), &[-1.5, 1.5]);
        assert!(!f.ops().contains(&Op::Unary(Unary::Neg)));
        assert_eq!(f.eval::<f64>(&[], &[], 0.0), -1.5 - 2.25);
        assert_eq!(eval("~2^2", 0.0, 0.0), 4.0);
        assert_eq!(eval("3 * -2", 0.0, 0.0), -6.0);
        assert_eq!(eval("+3", 0.0, 0.0), 3.0);
        assert!((eval("1.5e2 + 2E-1", 0.0, 0.0) - 150.2).abs() < 1e-12);
        assert_eq!(
            Formula::parse("1e999", names),
            Err(FormulaError::Expected("a finite number"))
        );
        assert_eq!(eval("a * b + y + x", 2.0, 3.0), 16.25);
    }

    #[test]
    fn functions_and_logic() {
        assert_eq!(eval("fabs(a - b)", 1.0, 3.0), 2.0);
        assert_eq!(eval("max(a, b) - min(a, b)", 1.0, 3.0), 2.0);
        assert_eq!(eval("pow(2, 10)", 0.0, 0.0), 1024.0);
        assert_eq!(eval("fmod(7, 4)", 0.0, 0.0), 3.0);
        assert_eq!(eval("atan2(1, 1)", 0.0, 0.0), core::f64::consts::FRAC_PI_4);
        assert_eq!(eval("round(2.5) + round(-2.5)", 0.0, 0.0), 0.0);
        assert_eq!(eval("round(0.49999999999999994)", 0.0, 0.0), 1.0);
        assert_eq!(eval("eq(a, b)", 1.0, 1.0 + 1e-7), 1.0);
        assert_eq!(eval("gt(a, b)", 1.0, 1.0 - 1e-7), 0.0);
        // Within, not at: a difference of exactly the tolerance is a difference.
        assert_eq!(eval("eq(a, b)", 0.0, 1e-6), 0.0);
        assert_eq!(
            eval("gt(a, b) + ge(a, a) + lt(b, a) + le(a, b)", 2.0, 1.0),
            3.0
        );
        assert_eq!(eval("neq(a, b)", 2.0, 1.0), 1.0);
        assert_eq!(eval("1 and 1 or 0", 0.0, 0.0), 1.0);
        assert_eq!(eval("1 and 0", 0.0, 0.0), 0.0);
        assert_eq!(eval("!1 + !0", 0.0, 0.0), 1.0);
        assert_eq!(eval("max(a, b) + min(b, a)", f64::NAN, 1.0), 2.0);
        assert!(eval("sin(a)/a", 0.0, 0.0).is_nan());
        assert!((eval("sin(a)/a", 1e-3, 0.0) - 0.999_999_833_333_341_6).abs() < 1e-15);
        for (f, a, want) in [
            ("exp(a)", 1.0, core::f64::consts::E),
            ("log(a)", core::f64::consts::E, 1.0),
            ("log10(a)", 1000.0, 3.0),
            ("sqrt(a)", 9.0, 3.0),
            ("cos(a)", 0.0, 1.0),
            ("tanh(a)", 0.0, 0.0),
            ("floor(a) + ceil(a)", 1.5, 3.0),
            ("abs(a)", -2.0, 2.0),
        ] {
            assert!((eval(f, a, 0.0) - want).abs() < 1e-15, "{f}");
        }
    }

    #[test]
    fn comparisons_each_way() {
        for (f, a, b, want) in [
            ("gt(a, b)", 2.0, 1.0, 1.0f64),
            ("gt(a, b)", 1.0, 2.0, 0.0),
            ("ge(a, b)", 2.0, 1.0, 1.0),
            ("ge(a, b)", 1.0, 2.0, 0.0),
            ("lt(a, b)", 2.0, 1.0, 0.0),
            ("lt(a, b)", 1.0, 2.0, 1.0),
            ("le(a, b)", 2.0, 1.0, 0.0),
            ("le(a, b)", 1.0, 2.0, 1.0),
            ("le(a, b)", 1.0, 1.0 + 5e-7, 1.0),
            ("lt(a, b)", 1.0, 1.0 + 5e-7, 0.0),
            ("max(a, b)", -0.0, 0.0, 0.0),
            ("min(a, b)", 0.0, -0.0, -0.0),
            ("max(a, b)", 1.0, f64::NAN, 1.0),
            ("min(a, b)", f64::NAN, 1.0, 1.0),
        ] {
            let got = eval(f, a, b);
            assert!(got.to_bits() == want.to_bits(), "{f} at {a}, {b}: {got}");
        }
        assert!(eval("max(a, b)", f64::NAN, f64::NAN).is_nan());
    }

    #[test]
    fn names_and_operators() {
        assert_eq!(Unary::Neg.name(), "~");
        assert_eq!(Unary::Not.name(), "!");
        assert_eq!(Unary::Abs.name(), "abs");
        let ops = [
            (Binary::Add, "+"),
            (Binary::Sub, "-"),
            (Binary::Mul, "*"),
            (Binary::Div, "/"),
            (Binary::Rem, "%"),
            (Binary::Pow, "^"),
            (Binary::And, "and"),
            (Binary::Or, "or"),
        ];
        for (b, sym) in ops {
            assert_eq!(b.operator(), Some(sym));
        }
        assert_eq!(Binary::Atan2.operator(), None);
        assert_eq!(
            (Binary::Rem.name(), Binary::Max.name(), Binary::Add.name()),
            ("fmod", "max", "+")
        );
    }

    #[test]
    fn capacities_and_nesting() {
        use Op::*;
        // Exactly the capacities: 32 operations, 8 numbers.
        let mut ops = std::vec![Load(Operand::Arg)];
        for _ in 0..15 {
            ops.extend([Load(Operand::Input(0)), Binary(self::Binary::Add)]);
        }
        ops.push(Unary(self::Unary::Neg));
        assert_eq!(ops.len(), FORMULA_OPS);
        let f = Formula::try_new(&ops, &[]).unwrap();
        assert!(f.reads_within(1, 0) && !f.reads_within(0, 0));
        assert_eq!(f.eval(&[1.0], &[], 0.5), -15.5);
        ops.push(Unary(self::Unary::Neg));
        assert!(matches!(
            Formula::try_new(&ops, &[]),
            Err(FormulaError::TooLong {
                what: "operations",
                ..
            })
        ));
        let eight = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0];
        let mut sum = std::vec![Const(0)];
        for k in 1..8 {
            sum.extend([Const(k), Binary(self::Binary::Add)]);
        }
        assert_eq!(
            Formula::try_new(&sum, &eight)
                .unwrap()
                .eval::<f64>(&[], &[], 0.0),
            36.0
        );
        assert!(matches!(
            Formula::try_new(&sum, &[1.0; 9]),
            Err(FormulaError::TooLong {
                what: "numbers",
                ..
            })
        ));
        // A number that is not finite, an operation before its operands.
        assert_eq!(
            Formula::try_new(&[Const(0)], &[f64::NAN]),
            Err(FormulaError::Malformed)
        );
        assert_eq!(
            Formula::try_new(&[Const(7)], &eight),
            Ok(Formula::new(&[Const(7)], &eight))
        );
        assert_eq!(
            Formula::try_new(&[Unary(self::Unary::Sin), Load(Operand::Arg)], &[]),
            Err(FormulaError::Malformed)
        );
        assert_eq!(
            Formula::try_new(
                &[
                    Load(Operand::Arg),
                    Binary(self::Binary::Add),
                    Load(Operand::Arg)
                ],
                &[]
            ),
            Err(FormulaError::Malformed)
        );
        // Nesting between the number of operations and the limit reads, up to the limit.
        let deep = "(".repeat(50) + "a" + &")".repeat(50);
        assert!(Formula::parse(&deep, names).is_ok());
        let deepest = "(".repeat(MAX_NESTING - 1) + "a" + &")".repeat(MAX_NESTING - 1);
        assert!(Formula::parse(&deepest, names).is_ok());
        let beyond = "(".repeat(MAX_NESTING) + "a" + &")".repeat(MAX_NESTING);
        assert!(Formula::parse(&beyond, names).is_err());
        // Depth is nesting, not length: many shallow parts in a row read (16 parts of 5
        // levels: 80 in all, beyond the limit, were the depth not given back after each).
        let flat = std::vec!["((((a))))"; 16].join(" + ");
        assert!(Formula::parse(&flat, names).is_ok());
        let signs = std::vec!["~~~~1"; 16].join(" + ");
        assert_eq!(
            Formula::parse(&signs, names)
                .unwrap()
                .eval::<f64>(&[], &[], 0.0),
            16.0
        );
    }

    /// A deserialised formula is checked: lengths beyond the arrays.
    #[cfg(feature = "serde")]
    #[test]
    fn deserialised_formulas_are_checked() {
        let f = Formula::parse("a + 1", names).unwrap();
        let json = serde_json::to_string(&f).unwrap();
        let g: Formula = serde_json::from_str(&json).unwrap();
        assert_eq!((g, g.check()), (f, Ok(())));
        for (from, to) in [
            ("\"len\":3", "\"len\":40"),
            ("\"n_consts\":1", "\"n_consts\":9"),
        ] {
            assert!(json.contains(from), "{json}");
            let bad: Formula = serde_json::from_str(&json.replace(from, to)).unwrap();
            assert_eq!(bad.check(), Err(FormulaError::Malformed));
            // (Evaluating or writing it anyway does not panic.)
            let _ = bad.eval::<f64>(&[1.0], &[], 0.0);
            let _ = bad.write(&mut String::new(), |_| "a");
        }
    }

    #[test]
    fn errors_name_what_is_wrong() {
        let err = |t: &str| Formula::parse(t, names).unwrap_err();
        assert_eq!(err(""), FormulaError::Empty);
        assert_eq!(err("  "), FormulaError::Empty);
        assert_eq!(err("a $ b"), FormulaError::BadChar('$'));
        assert_eq!(err("a +"), FormulaError::Expected("an operand"));
        assert_eq!(err("(a"), FormulaError::Expected("')'"));
        assert_eq!(err("a b"), FormulaError::Expected("an operator or the end"));
        assert_eq!(err("q + 1"), FormulaError::UnknownName(Name::new("q")));
        assert_eq!(err("late"), FormulaError::LaterOutput(Name::new("late")));
        assert_eq!(
            err("foo(1)"),
            FormulaError::UnknownFunction(Name::new("foo"))
        );
        assert_eq!(
            err("pow(1)"),
            FormulaError::Arity {
                function: Name::new("pow"),
                expected: 2
            }
        );
        assert_eq!(
            err("sin(1, 2)"),
            FormulaError::Arity {
                function: Name::new("sin"),
                expected: 1
            }
        );
        let long = "a+".repeat(20) + "a";
        assert!(matches!(
            err(&long),
            FormulaError::TooLong {
                what: "operations",
                ..
            }
        ));
        assert!(matches!(
            err("1+2+3+4+5+6+7+8+9"),
            FormulaError::TooLong {
                what: "numbers",
                ..
            }
        ));
        let deep = "(".repeat(70) + "a" + &")".repeat(70);
        assert!(matches!(
            err(&deep),
            FormulaError::TooLong {
                what: "nesting",
                ..
            }
        ));
        let unary = "~".repeat(70) + "a";
        assert!(matches!(err(&unary), FormulaError::TooLong { .. }));
        assert!(err("1..2").to_string().contains("number"));
    }

    #[test]
    fn built_from_parts_is_checked() {
        use Op::*;
        let f = Formula::new(
            &[Load(Operand::Input(0)), Const(0), Binary(self::Binary::Mul)],
            &[2.0],
        );
        assert_eq!(f.eval(&[3.0f32], &[], 0.0), 6.0);
        assert_eq!(
            Formula::try_new(&[Load(Operand::Arg), Load(Operand::Arg)], &[]),
            Err(FormulaError::Malformed)
        );
        assert_eq!(
            Formula::try_new(&[Unary(self::Unary::Sin)], &[]),
            Err(FormulaError::Malformed)
        );
        assert_eq!(
            Formula::try_new(&[Const(1)], &[2.0]),
            Err(FormulaError::Malformed)
        );
        assert_eq!(Formula::try_new(&[], &[]), Err(FormulaError::Malformed));
        // An input beyond the slice is NaN, not a panic.
        let g = Formula::new(&[Load(Operand::Input(5))], &[]);
        assert!(g.eval::<f64>(&[1.0], &[], 0.0).is_nan());
    }

    #[test]
    fn written_text_reads_back_as_the_same_operations() {
        for t in [
            "sin(a)/a",
            "fabs(y - b)",
            "-2^2 + ~3 * !x",
            "2 ^ 3 ^ 2 - (1 - 2) - 1",
            "a % b + fmod(a, b) + atan2(a, b) + eq(a, 1) and 1 or 0",
            "max(a, -1.5) * 0.1",
            "log1p(exp(a)) / (1 + 2) / 3",
            "~~~~~~~~~~~~~~~~~a + -1.5 * ~2 ^ ~3",
            "!a and !(b or ~0) or -(a)",
        ] {
            let f = Formula::parse(t, names).unwrap();
            let s = text(&f);
            let g = Formula::parse(&s, names).unwrap();
            assert_eq!(f, g, "{t} -> {s}");
            assert_eq!(
                f.eval(&[0.7, 0.3], &[0.2], 0.5).to_bits(),
                g.eval(&[0.7, 0.3], &[0.2], 0.5).to_bits()
            );
        }
        assert_eq!(
            text(&Formula::parse("sin(a)/a", names).unwrap()),
            "(sin(a) / a)"
        );
        assert_eq!(
            text(&Formula::parse("-2 * -a", names).unwrap()),
            "(~2 * ~a)"
        );
        // A name the language cannot say is not written.
        let f = Formula::parse("a + 1", names).unwrap();
        for bad in ["my var", "1a", "a.b", "x", ""] {
            let mut s = String::new();
            assert!(f.write(&mut s, |_| bad).is_err(), "{bad}");
        }
    }
}
