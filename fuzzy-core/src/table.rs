//! Rules written with term names: the [`rules!`](crate::rules) macro and the `const fn`
//! behind it.
//!
//! The lookup runs in a `const fn`: in a `const` item, a name that no term has is a compile
//! error that names the rule, the variable and the name (`rule 4: input 2 'distance' has no
//! term 'XB' (its terms: Z, N, M, F)`).

use core::marker::PhantomData;

use crate::error::Message;
use crate::name::Name;
use crate::num::Real;
use crate::rule::{Connective, Literal, Rule};
use crate::sugeno::SugenoOutput;
use crate::variable::Variable;

/// A variable's name and its terms' names (what a rule table is checked against).
#[doc(hidden)]
#[derive(Clone, Copy, Debug)]
pub struct Names<T, const NT: usize> {
    number: PhantomData<fn() -> T>,
    variable: Name,
    terms: [Name; NT],
    len: usize,
}

/// The names of `vars` (inputs, or a Mamdani engine's outputs).
#[doc(hidden)]
pub const fn variable_names<T: Copy, const NT: usize, const N: usize>(
    vars: &[Variable<T, NT>; N],
) -> [Names<T, NT>; N] {
    let mut out = [Names {
        number: PhantomData,
        variable: Name::EMPTY,
        terms: [Name::EMPTY; NT],
        len: 0,
    }; N];
    let mut v = 0;
    while v < N {
        let terms = vars[v].terms();
        let mut t = 0;
        while t < terms.len() {
            out[v].terms[t] = terms[t].name;
            t += 1;
        }
        out[v].variable = vars[v].name;
        out[v].len = terms.len();
        v += 1;
    }
    out
}

/// The names of a Sugeno engine's outputs.
#[doc(hidden)]
pub const fn sugeno_output_names<T: Copy, const NI: usize, const NT: usize, const N: usize>(
    outputs: &[SugenoOutput<T, NI, NT>; N],
) -> [Names<T, NT>; N] {
    let mut out = [Names {
        number: PhantomData,
        variable: Name::EMPTY,
        terms: [Name::EMPTY; NT],
        len: 0,
    }; N];
    let mut v = 0;
    while v < N {
        let terms = outputs[v].terms();
        let mut t = 0;
        while t < terms.len() {
            out[v].terms[t] = terms[t].name;
            t += 1;
        }
        out[v].variable = *outputs[v].name();
        out[v].len = terms.len();
        v += 1;
    }
    out
}

/// One row of a rule table as the macro passes it: the antecedent and consequent text, and
/// the weight if one is given.
#[doc(hidden)]
pub type Row<T> = (&'static str, &'static str, Option<T>);

const fn is_space(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\n' | b'\r')
}

const fn slice(s: &[u8], from: usize, to: usize) -> &[u8] {
    s.split_at(to).0.split_at(from).1
}

const fn bytes_eq(a: &[u8], b: &[u8]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

const fn text(b: &[u8]) -> &str {
    match core::str::from_utf8(b) {
        Ok(s) => s,
        Err(_) => "?",
    }
}

/// The start of rule `r`'s error message (1-based, as `Display` of a rule error).
const fn at_rule(r: usize) -> Message {
    Message::new().push("rule ").push_count(r + 1).push(": ")
}

const fn fail(m: Message) -> ! {
    panic!("{}", m.as_str())
}

/// Parses one side of rule `r` (`input`: the antecedent) into `N` literals; returns them and
/// the connective (`,` and `&` are AND, `|` is OR; a consequent has only `,`).
const fn side<T, const N: usize, const NT: usize>(
    r: usize,
    src: &str,
    vars: &[Names<T, NT>; N],
    input: bool,
) -> ([Literal; N], Connective) {
    let what = if input { "input " } else { "output " };
    let s = src.as_bytes();
    let mut lits = [Literal::Any; N];
    let mut conn: Option<u8> = None;
    let (mut i, mut k) = (0, 0);
    loop {
        while i < s.len() && is_space(s[i]) {
            i += 1;
        }
        let negated = i < s.len() && s[i] == b'!';
        if negated {
            i += 1;
            while i < s.len() && is_space(s[i]) {
                i += 1;
            }
        }
        // The name: a quoted string or everything up to the next separator.
        let (start, end);
        if i < s.len() && s[i] == b'"' {
            start = i + 1;
            i = start;
            while i < s.len() && s[i] != b'"' {
                i += 1;
            }
            end = i;
            if i < s.len() {
                i += 1;
            }
        } else {
            start = i;
            while i < s.len() && !matches!(s[i], b',' | b'&' | b'|') {
                i += 1;
            }
            let mut e = i;
            while e > start && is_space(s[e - 1]) {
                e -= 1;
            }
            end = e;
        }
        let name = slice(s, start, end);
        if k >= N {
            fail(
                at_rule(r)
                    .push("more ")
                    .push(what)
                    .push("literals than the engine has ")
                    .push(what)
                    .push("variables (")
                    .push_count(N)
                    .push(")"),
            );
        }
        if name.is_empty() {
            fail(at_rule(r).push("an empty ").push(what).push("literal"));
        }
        let var = &vars[k];
        lits[k] = if bytes_eq(name, b"_") {
            if negated {
                fail(at_rule(r).push("`!_` is not a literal"));
            }
            Literal::Any
        } else {
            let mut t = 0;
            while t < var.len && !bytes_eq(var.terms[t].as_str().as_bytes(), name) {
                t += 1;
            }
            if t == var.len {
                let mut m = at_rule(r)
                    .push(what)
                    .push_count(k + 1)
                    .push(" '")
                    .push(var.variable.as_str())
                    .push("' has no term '")
                    .push(text(name))
                    .push("' (its terms:");
                let mut j = 0;
                while j < var.len {
                    m = m.push(if j == 0 { " " } else { ", " });
                    m = m.push(var.terms[j].as_str());
                    j += 1;
                }
                fail(m.push(")"));
            }
            if t > u8::MAX as usize {
                fail(at_rule(r).push("a rule can name only the first 256 terms of a variable"));
            }
            if negated {
                Literal::Not(t as u8)
            } else {
                Literal::Is(t as u8)
            }
        };
        k += 1;
        while i < s.len() && is_space(s[i]) {
            i += 1;
        }
        if i >= s.len() {
            break;
        }
        let sep = s[i];
        if !matches!(sep, b',' | b'&' | b'|') {
            fail(
                at_rule(r)
                    .push("expected `,` between ")
                    .push(what)
                    .push("literals in '")
                    .push(src)
                    .push("'"),
            );
        }
        if !input && sep != b',' {
            fail(at_rule(r).push("output literals are separated by `,`"));
        }
        let and_like = if sep == b'|' { b'|' } else { b'&' };
        match conn {
            Some(c) if c != and_like => {
                fail(at_rule(r).push("`|` (or) and `,`/`&` (and) mixed in one rule"))
            }
            _ => conn = Some(and_like),
        }
        i += 1;
    }
    if k != N {
        fail(
            at_rule(r)
                .push_count(k)
                .push(" ")
                .push(what)
                .push("literal(s); the engine has ")
                .push_count(N)
                .push(" ")
                .push(what)
                .push("variable(s)"),
        );
    }
    let connective = match conn {
        Some(b'|') => Connective::Or,
        _ => Connective::And,
    };
    (lits, connective)
}

/// The rules of a table written with term names (what [`rules!`](crate::rules) expands to).
///
/// # Panics
/// If a row does not parse or names a term its variable does not have (a compile error in a
/// `const`, naming the rule, the variable and the name).
#[doc(hidden)]
pub const fn table<T: Real, const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    inputs: &[Names<T, NT>; NI],
    outputs: &[Names<T, NT>; NO],
    rows: [Row<T>; NR],
) -> [Rule<T, NI, NO>; NR] {
    let mut rules = [Rule::new([Literal::Any; NI], [Literal::Any; NO]); NR];
    let mut r = 0;
    while r < NR {
        let (ante, cons, weight) = rows[r];
        let (antecedent, connective) = side(r, ante, inputs, true);
        let (consequent, _) = side(r, cons, outputs, false);
        let mut rule = Rule::new(antecedent, consequent).with_connective(connective);
        if let Some(w) = weight {
            rule = rule.with_weight(w);
        }
        rules[r] = rule;
        r += 1;
    }
    rules
}

/// Rules written as the tables print them, with term names, for any number of inputs and
/// outputs; checked when the crate compiles if used in a `const`.
///
/// `rules![INPUTS, OUTPUTS; [a, b, …] => [y, z, …], …]`: per rule, one literal per input
/// and one per output, in the order of the variables, where a literal is a term name (an
/// identifier, or a string such as `"very far"`), `!name` for "is not" and `_` for "don't
/// care" (an input) or "no conclusion" (an output). Inputs are joined by AND (`,` or `&`), or
/// by OR when written with `|`. A weight follows as `@ 0.5` (any expression of the number
/// type: `@ W` for a constant `W`). `INPUTS` and `OUTPUTS` are the
/// arrays of [`Variable`]s the engine is built from (for a Sugeno engine write
/// `rules![sugeno: INPUTS, OUTPUTS; …]`, the outputs being [`SugenoOutput`]s).
///
/// A name that no term of its variable has fails to compile with a message that names the
/// rule, the variable and the name:
///
/// ```compile_fail
/// use fuzzy_core::{rules, Mf, Rule, Term, Variable};
/// const IN: [Variable<f32, 2>; 1] = [Variable::new("distance", 0.0, 1.0, [
///     Term::new("near", Mf::left_shoulder(0.0, 1.0)),
///     Term::new("far", Mf::right_shoulder(0.0, 1.0)),
/// ])];
/// const OUT: [Variable<f32, 2>; 1] = [Variable::new("speed", 0.0, 1.0, [
///     Term::new("slow", Mf::triangle(0.0, 0.0, 1.0)),
///     Term::new("fast", Mf::triangle(0.0, 1.0, 1.0)),
/// ])];
/// // error: rule 2: input 1 'distance' has no term 'farr' (its terms: near, far)
/// const RULES: [Rule<f32, 1, 1>; 2] = rules![IN, OUT; [near] => [slow], [farr] => [fast]];
/// ```
///
/// A controller with three inputs:
///
/// ```
/// use fuzzy_core::{rules, Mamdani, Mf, Ops, Options, Term, Variable};
///
/// const THREE: [Term<f32>; 3] = [
///     Term::new("N", Mf::left_shoulder(-1.0, 0.0)),
///     Term::new("Z", Mf::triangle(-1.0, 0.0, 1.0)),
///     Term::new("P", Mf::right_shoulder(0.0, 1.0)),
/// ];
/// const INPUTS: [Variable<f32, 3>; 3] = [
///     Variable::new("offset", -1.0, 1.0, THREE),
///     Variable::new("heading", -1.0, 1.0, THREE),
///     // Fewer terms than the capacity: an array of any length up to it.
///     Variable::new("speed", 0.0, 1.0, [
///         Term::new("slow", Mf::left_shoulder(0.0, 1.0)),
///         Term::new("fast", Mf::right_shoulder(0.0, 1.0)),
///     ]),
/// ];
/// const OUTPUTS: [Variable<f32, 3>; 1] = [Variable::new("steer", -1.0, 1.0, THREE)];
/// type Steer = Mamdani<f32, 3, 1, 3, 5>;
/// const STEER: Steer = Steer::new(
///     INPUTS,
///     OUTPUTS,
///     rules![INPUTS, OUTPUTS;
///         [N, _, _] => [P],
///         [P, _, _] => [N],
///         [Z, N, slow] => [P],
///         [Z, P, slow] => [N],
///         [_ | Z | fast] => [Z] @ 0.5, // OR: heading Z or speed fast
///     ],
///     Ops::MIN_MAX,
///     Options::exact(),
/// );
/// let steer = STEER.eval(&[-0.8, 0.0, 0.5])[0];
/// assert!(steer > 0.0, "{steer}"); // the line is to the left: steer towards it
/// assert_eq!(STEER.rules()[4].weight(), 0.5);
/// ```
#[macro_export]
macro_rules! rules {
    (sugeno: $inputs:expr, $outputs:expr;
        $( [$($a:tt)*] => [$($c:tt)*] $(@ $w:expr)? ),* $(,)?) => {
        $crate::__table::table(
            &$crate::__table::variable_names(&$inputs),
            &$crate::__table::sugeno_output_names(&$outputs),
            [$((
                ::core::stringify!($($a)*),
                ::core::stringify!($($c)*),
                $crate::__rules_weight!($($w)?),
            )),*],
        )
    };
    ($inputs:expr, $outputs:expr;
        $( [$($a:tt)*] => [$($c:tt)*] $(@ $w:expr)? ),* $(,)?) => {
        $crate::__table::table(
            &$crate::__table::variable_names(&$inputs),
            &$crate::__table::variable_names(&$outputs),
            [$((
                ::core::stringify!($($a)*),
                ::core::stringify!($($c)*),
                $crate::__rules_weight!($($w)?),
            )),*],
        )
    };
}

/// The weight of a row of [`rules!`]: `None`, or `Some(w)`.
#[doc(hidden)]
#[macro_export]
macro_rules! __rules_weight {
    () => {
        ::core::option::Option::None
    };
    ($w:expr) => {
        ::core::option::Option::Some($w)
    };
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "weights are copied, not computed")]
mod tests {
    extern crate std;
    use crate::{Defuzz, Literal, Mamdani, Mf, Ops, Options, Rule, Term, Variable};

    const TERMS: [Term<f64>; 3] = [
        Term::new("NB", Mf::left_shoulder(-1.0, 0.0)),
        Term::new("very small", Mf::triangle(-1.0, 0.0, 1.0)),
        Term::new("PB", Mf::right_shoulder(0.0, 1.0)),
    ];
    const IN: [Variable<f64, 3>; 2] = [
        Variable::new("a", -1.0, 1.0, TERMS),
        Variable::new("b", -1.0, 1.0, [TERMS[0], TERMS[2]]),
    ];
    const OUT: [Variable<f64, 3>; 2] = [
        Variable::new("y", -1.0, 1.0, TERMS),
        Variable::new("z", -1.0, 1.0, TERMS),
    ];

    #[test]
    fn names_become_indices() {
        const R: [Rule<f64, 2, 2>; 4] = rules![IN, OUT;
            [NB, PB] => [PB, _],
            [!"very small" & _] => ["very small", NB] @ 0.25,
            [ ! NB | PB ] => [_, PB],
            [PB,NB]=>[NB,NB]
        ];
        assert_eq!(R[0].antecedent(), &[Literal::Is(0), Literal::Is(1)]);
        assert_eq!(R[0].consequent(), &[Literal::Is(2), Literal::Any]);
        assert_eq!(R[1].antecedent(), &[Literal::Not(1), Literal::Any]);
        assert_eq!(R[1].consequent(), &[Literal::Is(1), Literal::Is(0)]);
        assert_eq!(R[1].weight(), 0.25);
        assert_eq!(R[2].antecedent(), &[Literal::Not(0), Literal::Is(1)]);
        assert_eq!(R[2].connective(), crate::Connective::Or);
        assert_eq!(R[3].antecedent(), &[Literal::Is(2), Literal::Is(0)]);
        assert_eq!(R[0].connective(), crate::Connective::And);
        // The same engine as with indices.
        let by_index = [
            Rule::new(
                [Literal::Is(0), Literal::Is(1)],
                [Literal::Is(2), Literal::Any],
            ),
            Rule::new(
                [Literal::Not(1), Literal::Any],
                [Literal::Is(1), Literal::Is(0)],
            )
            .with_weight(0.25),
            Rule::new(
                [Literal::Not(0), Literal::Is(1)],
                [Literal::Any, Literal::Is(2)],
            )
            .with_connective(crate::Connective::Or),
            Rule::new(
                [Literal::Is(2), Literal::Is(0)],
                [Literal::Is(0), Literal::Is(0)],
            ),
        ];
        assert_eq!(R, by_index);
        let e = Mamdani::<f64, 2, 2, 3, 4>::new(
            IN,
            OUT,
            R,
            Ops::MIN_MAX,
            Options::new(Defuzz::ExactCentroid),
        );
        assert_eq!(e.rules(), &by_index);
    }

    fn message(f: impl FnOnce() + std::panic::UnwindSafe) -> std::string::String {
        let e = std::panic::catch_unwind(f).unwrap_err();
        e.downcast_ref::<std::string::String>()
            .cloned()
            .or_else(|| e.downcast_ref::<&str>().map(|s| (*s).into()))
            .unwrap()
    }

    #[test]
    fn weights_are_expressions_and_tables_can_be_long() {
        const W: f64 = 0.125;
        const R: [Rule<f64, 2, 2>; 2] =
            rules![IN, OUT; [NB, PB] => [PB, _] @ W, [PB, NB] => [NB, NB] @ 2.0 * W];
        assert_eq!((R[0].weight(), R[1].weight()), (0.125, 0.25));
        // 300 rows (a 3-input table of 7 × 7 × 6), past the macro recursion limit of 128.
        macro_rules! many {
            ($($n:literal)*) => { rules![IN, OUT; $( [NB, PB] => [PB, NB] @ $n as f64 / 300.0, )*] };
        }
        const LONG: [Rule<f64, 2, 2>; 300] = many!(
            1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30
            31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60
            61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90
            91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120
            121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150
            151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180
            181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210
            211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240
            241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270
            271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300
        );
        assert_eq!(LONG[299].weight(), 1.0);
        assert_eq!(LONG[0].antecedent(), &[Literal::Is(0), Literal::Is(1)]);
    }

    #[test]
    fn errors_name_rule_variable_and_term() {
        let cases: [(fn(), &str); 5] = [
            (
                || {
                    let _ = rules![IN, OUT; [NB, PB] => [PB, NB], [NB, Z] => [PB, NB]];
                },
                "rule 2: input 2 'b' has no term 'Z' (its terms: NB, PB)",
            ),
            (
                || {
                    let _ = rules![IN, OUT; [NB] => [PB, NB]];
                },
                "rule 1: 1 input literal(s); the engine has 2 input variable(s)",
            ),
            (
                || {
                    let _ = rules![IN, OUT; [NB, PB, PB] => [PB, NB]];
                },
                "rule 1: more input literals than the engine has input variables (2)",
            ),
            (
                || {
                    let _ = rules![IN, OUT; [NB, PB] => [PB | NB]];
                },
                "rule 1: output literals are separated by `,`",
            ),
            (
                || {
                    let _ = rules![IN, OUT; [NB | PB & NB] => [PB, NB]];
                },
                "rule 1: `|` (or) and `,`/`&` (and) mixed in one rule",
            ),
        ];
        for (f, want) in cases {
            assert_eq!(message(f), want);
        }
    }

    #[test]
    fn index_errors_name_the_variable_at_run_and_compile_time() {
        use std::string::ToString;
        let bad = [Rule::new(
            [Literal::Is(0), Literal::Is(2)],
            [Literal::Is(0), Literal::Any],
        )];
        type E = Mamdani<f64, 2, 2, 3, 1>;
        let e = E::try_new(IN, OUT, bad, Ops::MIN_MAX, Options::exact()).unwrap_err();
        let want = "rule 1, variable 'b': a rule refers to a term the variable does not have";
        assert_eq!(e.to_string(), want);
        // `new` panics with the same text: the compile error of an invalid `const` engine.
        let got = message(|| {
            let _ = E::new(IN, OUT, bad, Ops::MIN_MAX, Options::exact());
        });
        assert_eq!(got, want);
        const MESSAGE: crate::Message =
            crate::ConfigError::rule(0, crate::ErrorKind::NoSuchTerm).message();
        assert_eq!(
            MESSAGE.as_str(),
            "rule 1: a rule refers to a term the variable does not have"
        );
    }

    #[test]
    fn sugeno_tables_and_options() {
        use crate::{Crisp, InputPolicy, Sugeno, SugenoOptions, SugenoOutput, SugenoTerm};
        const OUT: [SugenoOutput<f64, 2, 3>; 1] = [SugenoOutput::with_terms(
            "u",
            -1.0,
            1.0,
            &[
                SugenoTerm::new("neg", Crisp::Constant(-1.0)),
                SugenoTerm::new("pos", Crisp::Constant(1.0)),
            ],
        )];
        type S = Sugeno<f64, 2, 1, 3, 2>;
        const E: S = S::new(
            IN,
            OUT,
            rules![sugeno: IN, OUT; [NB, _] => [pos], [PB, _] => [neg]],
            crate::AndOr::PRODUCT_PROBOR,
            SugenoOptions::matlab(),
        );
        const CLAMPED: S = E.with_options(E.options().with_inputs(InputPolicy::Clamp));
        assert_eq!(CLAMPED.input_policy(), InputPolicy::Clamp);
        assert_eq!(CLAMPED.eval(&[-5.0, 0.0]), E.eval(&[-1.0, 0.0]));
        assert_eq!(E.eval(&[-1.0, 0.0]), [1.0]);
    }

    #[test]
    fn more_terms_than_the_capacity_name_the_variable() {
        let got = message(|| {
            let _: Variable<f64, 2> = Variable::new("offset", -1.0, 1.0, TERMS);
        });
        assert_eq!(
            got,
            "variable 'offset': 3 terms, more than the engine's term capacity 2"
        );
    }

    #[test]
    fn with_options_is_checked_and_names_the_fault() {
        use std::string::ToString;
        const R: [Rule<f64, 2, 2>; 1] = rules![IN, OUT; [NB, PB] => [PB, NB]];
        type E = Mamdani<f64, 2, 2, 3, 1>;
        const EXACT: E = E::new(IN, OUT, R, Ops::MIN_MAX, Options::exact());
        // A `const` variant of a `const` engine, without a `match`.
        const CLAMPED: E = EXACT.with_options(
            EXACT
                .options()
                .with_inputs(crate::InputPolicy::Clamp)
                .with_no_fire_all(crate::NoFire::Value(0.0)),
        );
        assert_eq!(CLAMPED.input_policy(), crate::InputPolicy::Clamp);
        assert_eq!(CLAMPED.eval(&[-9.0, 9.0]), EXACT.eval(&[-1.0, 1.0]));
        let bad = Options {
            defuzz: Defuzz::Centroid { points: 1 },
            ..EXACT.options()
        };
        let want = "engine: a sampled defuzzifier needs at least 2 points";
        assert_eq!(EXACT.try_with_options(bad).unwrap_err().to_string(), want);
        assert_eq!(
            message(|| {
                let _ = EXACT.with_options(bad);
            }),
            want
        );
    }
}
