//! fuzzylite's `Function` term (feature `function`): a formula as a Takagi-Sugeno output,
//! read from FLL, FCL and `.fis`, evaluated against the formula computed by hand, written
//! back as the same engine; random formulas compile to what a tree evaluation gives, and
//! their written text reads back as the same operations. Also the two rule forms read with
//! them: fuzzylite's `.fis` code `.99` for `any`, and a variable named twice in an OR rule.
#![cfg(feature = "function")]
#![expect(clippy::float_cmp, reason = "the same arithmetic gives the same bits")]

use fuzzy_core::fis::{Fis, FisErrorKind, Format};
use fuzzy_core::formula::{Formula, FormulaError, Operand};
use fuzzy_core::{
    Crisp, ErrorKind, Literal, Mf, Name, Place, Rule, Status, SugenoOptions, SugenoOutput,
    SugenoTerm, Term, Variable,
};
use proptest::prelude::*;

type F = Fis<f64, 2, 3, 3, 8>;

/// Two inputs; `coarse` from constants, `exact` a formula of the inputs, `gap` a formula of
/// both earlier outputs and of `x` (the rule's strength).
const SYSTEM: &str = "\
Engine: waves
InputVariable: angle
  enabled: true
  range: 0.000 3.000
  lock-range: false
  term: low Triangle -3.000 0.000 3.000
  term: high Triangle 0.000 3.000 6.000
InputVariable: gain
  enabled: true
  range: 0.000 2.000
  lock-range: false
  term: any_gain Triangle -2.000 1.000 4.000
OutputVariable: coarse
  enabled: true
  range: -1.000 1.000
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  lock-previous: false
  term: zero Constant 0.000
  term: top Constant 0.900
OutputVariable: exact
  enabled: true
  range: -2.000 2.000
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: 0.500
  lock-previous: false
  term: wave Function gain * sin(angle)
OutputVariable: gap
  enabled: true
  range: 0.000 3.000
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  lock-previous: false
  term: diff Function fabs(exact - coarse) + 0 * x
  term: logged Function log(angle) * x
RuleBlock: 
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: none
  activation: General
  rule: if angle is low then coarse is zero
  rule: if angle is high then coarse is top
  rule: if gain is any then exact is wave and gap is diff
";

fn grid() -> Vec<[f64; 2]> {
    (0..=12)
        .flat_map(|i| (0..=4).map(move |j| [f64::from(i) * 0.25, f64::from(j) * 0.5]))
        .collect()
}

#[test]
fn formulas_of_inputs_and_of_earlier_outputs() {
    let f = F::parse_fll(SYSTEM).unwrap();
    for x in grid() {
        let out = f.infer(&x);
        let (lo, hi) = (1.0 - x[0] / 3.0, x[0] / 3.0);
        let coarse = (lo * 0.0 + hi * 0.9) / (lo + hi);
        let exact = x[1] * libm::sin(x[0]);
        assert_eq!(out.outputs[0], coarse, "{x:?}");
        assert_eq!(out.outputs[1], exact, "{x:?}");
        assert_eq!(out.outputs[2], libm::fabs(exact - coarse), "{x:?}");
        assert_eq!(out.status, [Status::Fired; 3]);
    }
}

#[test]
fn a_formula_that_is_not_finite_gives_the_no_fire_value() {
    // `log(angle)` at 0 is −∞: the output falls back to its default, reported.
    let text = SYSTEM.replace(
        "then exact is wave and gap is diff",
        "then exact is wave and gap is logged",
    );
    let f = F::parse_fll(&text).unwrap();
    let out = f.infer(&[0.0, 1.0]);
    assert_eq!(out.status[2], Status::NonFinite);
    assert_eq!(out.outputs[2], 1.5, "the midpoint: default nan");
    let out = f.infer(&[1.5, 1.0]);
    assert_eq!(out.outputs[2], libm::log(1.5));
    // `sin(angle)/angle` at 0 is NaN: the default 0.5.
    let text = SYSTEM.replace("gain * sin(angle)", "sin(angle)/angle");
    let f = F::parse_fll(&text).unwrap();
    let out = f.infer(&[0.0, 1.0]);
    assert_eq!((out.outputs[1], out.status[1]), (0.5, Status::NonFinite));
    // … and the output after it reads that value, as fuzzylite's outputs read each other's.
    assert_eq!(out.outputs[2], libm::fabs(0.5 - 0.0));
}

#[test]
fn fll_fcl_and_fis_read_the_same_formulas_and_write_them_back() {
    let f = F::parse_fll(SYSTEM).unwrap();
    // FLL -> FLL: the same engine and the same text again.
    let fll = f.fll().to_string();
    assert!(
        fll.contains("term: diff Function (abs((exact - coarse)) + (0 * x))"),
        "{fll}"
    );
    let back = F::parse_fll(&fll).unwrap();
    assert_eq!(back, f);
    assert_eq!(back.fll().to_string(), fll);
    // `.fis` (fuzzylite's form `'function',[text]`) -> the same outputs.
    let mut fis = String::new();
    f.write_as(Format::Fis, &mut fis).unwrap();
    assert!(
        fis.contains("MF1='wave':'function',[(gain * sin(angle))]"),
        "{fis}"
    );
    let from_fis = F::parse(&fis).unwrap_or_else(|e| panic!("{e}\n{fis}"));
    for x in grid() {
        assert_eq!(from_fis.eval(&x), f.eval(&x), "{x:?}");
    }
    // FCL: `TERM name := Function text;`, the text's parentheses and commas its own.
    let fcl = "\
FUNCTION_BLOCK waves
VAR_INPUT
  angle: REAL;
END_VAR
VAR_OUTPUT
  y: REAL;
END_VAR
FUZZIFY angle
  RANGE := (0.000 .. 3.000);
  TERM low := Triangle -3.000 0.000 3.000;
END_FUZZIFY
DEFUZZIFY y
  RANGE := (-5.000 .. 5.000);
  TERM f := Function max(angle, 1) * pow(angle, 2);
  METHOD : WeightedAverage;
  DEFAULT := 0.000;
END_DEFUZZIFY
RULEBLOCK
  AND : MIN;
  RULE 1 : if angle is low then y is f;
END_RULEBLOCK
END_FUNCTION_BLOCK
";
    let g = Fis::<f64, 1, 1, 1, 1>::parse_fcl(fcl).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(g.eval(&[2.0]), [8.0]);
    assert_eq!(g.eval(&[0.5]), [0.25]);
    // A formula may start with its parenthesis (`Function(angle + 1) * 2`).
    let paren = fcl.replace(
        "Function max(angle, 1) * pow(angle, 2)",
        "Function(angle + 1) * 2",
    );
    let g = Fis::<f64, 1, 1, 1, 1>::parse_fcl(&paren).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(g.eval(&[2.0]), [6.0]);
}

#[test]
fn formula_errors_name_the_line_and_the_problem() {
    let line_of = |needle: &str| SYSTEM.lines().position(|l| l.contains(needle)).unwrap() + 1;
    let cases = [
        (
            "gain * sin(angle)",
            "gain * sin(angle2)",
            FisErrorKind::Formula(FormulaError::UnknownName(Name::new("angle2"))),
        ),
        (
            "gain * sin(angle)",
            "gain * exact",
            FisErrorKind::Formula(FormulaError::LaterOutput(Name::new("exact"))),
        ),
        // (Not declared yet where the term is read.)
        (
            "gain * sin(angle)",
            "gain * gap",
            FisErrorKind::Formula(FormulaError::UnknownName(Name::new("gap"))),
        ),
        (
            "gain * sin(angle)",
            "gain * sinus(angle)",
            FisErrorKind::Formula(FormulaError::UnknownFunction(Name::new("sinus"))),
        ),
        (
            "gain * sin(angle)",
            "gain * (sin(angle)",
            FisErrorKind::Formula(FormulaError::Expected("')'")),
        ),
        (
            "gain * sin(angle)",
            "",
            FisErrorKind::Formula(FormulaError::Empty),
        ),
    ];
    for (from, to, kind) in cases {
        let text = SYSTEM.replace(from, to);
        let e = F::parse_fll(&text).unwrap_err();
        assert_eq!((e.line, e.kind), (line_of("term: wave"), kind), "{to}");
    }
    // The message says what is wrong.
    let e = F::parse_fll(&SYSTEM.replace("gain * sin(angle)", "exact + 1")).unwrap_err();
    assert!(
        e.to_string()
            .contains("'exact' is not defuzzified before this one"),
        "{e}"
    );
    let e = F::parse_fll(&SYSTEM.replace("gain * sin(angle)", "gap + 1")).unwrap_err();
    assert!(e.to_string().contains("declared before"), "{e}");
    // In `.fis` too, on the MF line.
    let f = F::parse_fll(SYSTEM).unwrap();
    let mut fis = String::new();
    f.write_as(Format::Fis, &mut fis).unwrap();
    let bad = fis.replace("[(gain * sin(angle))]", "[gain $ 2]");
    let e = F::parse(&bad).unwrap_err();
    let line = bad.lines().position(|l| l.contains("gain $ 2")).unwrap() + 1;
    assert_eq!(
        (e.line, e.kind),
        (line, FisErrorKind::Formula(FormulaError::BadChar('$')))
    );
}

#[test]
fn configuration_checks_what_a_formula_reads() {
    let x = Variable::new(
        "x",
        0.0,
        1.0,
        [Term::new("a", Mf::triangle(-1.0, 0.0, 2.0))],
    );
    let formula = |ops: &[fuzzy_core::formula::Op]| Crisp::Function(Formula::new(ops, &[]));
    use fuzzy_core::formula::Op::Load;
    let build = |first: Crisp<f64, 1>, second: Crisp<f64, 1>| {
        let outputs = [
            SugenoOutput::new("p", 0.0, 1.0, [SugenoTerm::new("t", first)]),
            SugenoOutput::new("q", 0.0, 1.0, [SugenoTerm::new("t", second)]),
        ];
        let rules = [Rule::new(
            [Literal::Is(0)],
            [Literal::Is(0), Literal::Is(0)],
        )];
        fuzzy_core::Sugeno::<f64, 1, 2, 1, 1, fuzzy_core::AndOr<fuzzy_core::Min, fuzzy_core::Max>>::try_new(
            [x],
            outputs,
            rules,
            fuzzy_core::AndOr {
                and: fuzzy_core::Min,
                or: fuzzy_core::Max,
            },
            SugenoOptions::matlab(),
        )
    };
    let ok = build(Crisp::Constant(0.5), formula(&[Load(Operand::Output(0))])).unwrap();
    assert_eq!(ok.eval(&[0.5]), [0.5, 0.5]);
    for (first, second, place) in [
        // An output reading itself, a later one, an input the engine lacks.
        (
            formula(&[Load(Operand::Output(0))]),
            Crisp::Constant(0.0),
            0,
        ),
        (
            formula(&[Load(Operand::Output(1))]),
            Crisp::Constant(0.0),
            0,
        ),
        (Crisp::Constant(0.0), formula(&[Load(Operand::Input(1))]), 1),
    ] {
        let e = build(first, second).unwrap_err();
        assert_eq!(e.kind, ErrorKind::FormulaOperand);
        assert_eq!(
            e.place,
            Place::Output {
                index: place,
                term: Some(0)
            }
        );
    }
}

#[cfg(feature = "fixed")]
#[test]
fn a_q16_engine_computes_formulas_in_f64() {
    use fuzzy_core::Q16;
    let f = F::parse_fll(SYSTEM).unwrap();
    let fuzzy_core::fis::FisEngine::Sugeno(s) = &f.engine else {
        panic!()
    };
    let q = fuzzy_core::fis::FisSugeno::<Q16, 2, 3, 3, 8>::try_quantize(s).unwrap();
    for x in grid() {
        let out = q.infer(&[Q16::from_f64(x[0]), Q16::from_f64(x[1])]);
        let want = f.eval(&x);
        for (a, b) in out.outputs.iter().zip(want) {
            assert!((a.to_f64() - b).abs() < 1e-3, "{x:?}: {a:?} {b}");
        }
    }
}

#[test]
fn any_in_a_fis_rule_is_fuzzylite_code_99() {
    let f = F::parse_fll(SYSTEM).unwrap();
    let mut fis = String::new();
    f.write_as(Format::Fis, &mut fis).unwrap();
    // fuzzylite writes `gain is any` as 0.99: the same rule as MATLAB's 0 (in an AND).
    let rules = fis.find("[Rules]").unwrap();
    let (head, tail) = fis.split_at(rules);
    let coded = format!("{head}{}", tail.replace("0 0, 0 1 1", "0 0.99, 0 1 1"));
    assert_ne!(coded, fis, "{fis}");
    assert_eq!(F::parse(&coded).unwrap(), F::parse(&fis).unwrap());
    // Alone in an OR rule too (an OR of nothing would be 0).
    let alone = format!(
        "{head}{}",
        tail.replace("0 0, 0 1 1 (1) : 1", "0 0.99, 0 1 1 (1) : 2")
    );
    assert_eq!(
        F::parse(&alone).unwrap().eval(&[1.0, 1.0]),
        F::parse(&fis).unwrap().eval(&[1.0, 1.0])
    );
    // A term index before the code is not fuzzylite's `any`.
    let indexed = format!("{head}{}", tail.replace("0 0, 0 1 1", "0 1.99, 0 1 1"));
    assert!(F::parse(&indexed).is_err());
    // `not any` (−0.99) is 0: the rule never fires.
    let never = format!("{head}{}", tail.replace("0 0, 0 1 1", "0 -0.99, 0 1 1"));
    let g = F::parse(&never).unwrap();
    assert_eq!(g.infer(&[1.0, 1.0]).status[1], Status::NoRuleFired);
    // `any` with another proposition in an OR rule would be 1, not the other's degree.
    let or = format!(
        "{head}{}",
        tail.replace("0 0, 0 1 1 (1) : 1", "1 0.99, 0 1 1 (1) : 2")
    );
    assert_ne!(or, fis);
    let e = F::parse(&or).unwrap_err();
    assert!(matches!(e.kind, FisErrorKind::Unsupported(_)), "{e}");
}

/// A Mamdani system whose last rules name one input and one output twice, as fuzzylite's
/// `Laundry` does (feature `chained`).
#[cfg(feature = "chained")]
const TWICE: &str = "\
Engine: wash
InputVariable: load
  enabled: true
  range: 0.000 1.000
  lock-range: false
  term: small Triangle -1.000 0.000 1.000
  term: big Triangle 0.000 1.000 2.000
OutputVariable: soap
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 1000
  default: nan
  lock-previous: false
  term: little Triangle 0.000 0.250 0.500
  term: some Triangle 0.250 0.500 0.750
  term: lots Triangle 0.500 0.750 1.000
OutputVariable: time
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 1000
  default: nan
  lock-previous: false
  term: short Triangle 0.000 0.250 0.500
  term: long Triangle 0.500 0.750 1.000
RuleBlock: 
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: AlgebraicProduct
  activation: General
  rule: if load is small then soap is little
  rule: if load is big then soap is lots
  rule: if load is small or load is big then soap is some with 0.5
  rule: if soap is little or soap is some then time is short
  rule: if soap is lots then time is long
";

#[cfg(feature = "chained")]
#[test]
fn a_variable_twice_in_an_or_rule_reads_as_one_rule_per_proposition() {
    type G = Fis<f64, 1, 2, 3, 8>;
    let f = G::parse_fll(TWICE).unwrap();
    assert_eq!(f.rules().len(), 7);
    // The same as the rules written apart.
    let apart = TWICE
        .replace(
            "rule: if load is small or load is big then soap is some with 0.5",
            "rule: if load is small then soap is some with 0.5\n  rule: if load is big then soap is some with 0.5",
        )
        .replace(
            "rule: if soap is little or soap is some then time is short",
            "rule: if soap is little then time is short\n  rule: if soap is some then time is short",
        );
    assert_eq!(G::parse_fll(&apart).unwrap(), f);
    // … which is the OR: the same outputs, bit for bit, as the OR of two distinct variables
    // with the same values (a second input `load2` = `load`, a second output `soap2` that
    // its rules make `soap`'s twin).
    let twin = TWICE
        .replace(
            "OutputVariable: soap\n",
            &format!("{}OutputVariable: soap\n", twin_of(TWICE, "load")),
        )
        .replace(
            "OutputVariable: time\n",
            &format!("{}OutputVariable: time\n", twin_of(TWICE, "soap")),
        )
        .replace(
            "load is small or load is big",
            "load is small or load2 is big",
        )
        .replace(
            "soap is little or soap is some",
            "soap is little or soap2 is some",
        )
        .replace(
            "  rule: if load is small then soap is little\n",
            "  rule: if load is small then soap is little and soap2 is little\n",
        )
        .replace(
            "  rule: if load is big then soap is lots\n",
            "  rule: if load is big then soap is lots and soap2 is lots\n",
        )
        .replace(
            "then soap is some with 0.5",
            "then soap is some and soap2 is some with 0.5",
        );
    let g = Fis::<f64, 2, 3, 3, 8>::parse_fll(&twin).unwrap_or_else(|e| panic!("{e}\n{twin}"));
    assert_eq!(g.rules().len(), 5);
    for i in 0..=40 {
        let v = f64::from(i) * 0.025;
        let (a, b) = (f.eval(&[v]), g.eval(&[v, v]));
        assert_eq!((a[0], a[1]), (b[0], b[2]), "at {v}");
        assert_eq!(b[1], b[0]);
    }
    // Refused where splitting would change the result.
    for (from, to) in [
        (
            "load is small or load is big",
            "load is small and load is big",
        ),
        (
            "aggregation: Maximum\n  defuzzifier: Centroid 1000\n  default: nan\n  lock-previous: false\n  term: little",
            "aggregation: AlgebraicSum\n  defuzzifier: Centroid 1000\n  default: nan\n  lock-previous: false\n  term: little",
        ),
        ("disjunction: Maximum", "disjunction: AlgebraicSum"),
        (
            "if soap is little or soap is some then time is short",
            "if soap is little or soap is some then soap is lots",
        ),
    ] {
        let text = TWICE.replace(from, to);
        assert_ne!(text, TWICE, "{to}");
        let e = G::parse_fll(&text).unwrap_err();
        assert!(matches!(e.kind, FisErrorKind::Unsupported(_)), "{to}: {e}");
        assert!(e.line > 0, "{to}");
    }
}

/// The block of variable `name` (input or output) of `text`, renamed `name2`.
#[cfg(feature = "chained")]
fn twin_of(text: &str, name: &str) -> String {
    let kind = if text.contains(&format!("InputVariable: {name}\n")) {
        "InputVariable"
    } else {
        "OutputVariable"
    };
    let start = text.find(&format!("{kind}: {name}\n")).unwrap();
    let rest = &text[start + 1..];
    let end = start
        + 1
        + ["InputVariable:", "OutputVariable:", "RuleBlock:"]
            .iter()
            .filter_map(|k| rest.find(k))
            .min()
            .unwrap();
    text[start..end].replacen(name, &format!("{name}2"), 1)
}

#[test]
fn x_is_the_rules_strength() {
    // One rule fires, at strength 0.5 · 1/3 (its weight, `angle` a third of its way up):
    // `x` is that, so the weighted average of z = 1 + x is 1 + 1/6.
    let text = SYSTEM
        .replace("term: diff Function fabs(exact - coarse) + 0 * x", "term: diff Function 1 + x")
        .replace(
            "rule: if gain is any then exact is wave and gap is diff",
            "rule: if gain is any then exact is wave\n  rule: if angle is high then gap is diff with 0.5",
        );
    let f = Fis::<f64, 2, 3, 3, 8>::parse_fll(&text).unwrap();
    let y = f.eval(&[1.0, 1.0])[2];
    assert!((y - (1.0 + 0.5 / 3.0)).abs() < 1e-15, "{y}");
}

/// A formula tree, evaluated directly (the reference, fuzzylite's semantics) and written in
/// infix with only the parentheses fuzzylite's precedences need.
#[derive(Clone, Debug)]
enum Tree {
    Num(f64),
    Var(u8),
    Un(&'static str, Box<Tree>),
    Bin(&'static str, Box<Tree>, Box<Tree>),
}

/// fuzzylite's `Op::isEq`.
fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() < 1e-6 || (a.is_nan() && b.is_nan())
}

fn truth(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

/// A binary operator's precedence and whether it groups right to left (functions: none).
fn precedence(op: &str) -> Option<(u8, bool)> {
    Some(match op {
        "^" => (90, true),
        "*" | "/" | "%" => (80, false),
        "+" | "-" => (70, false),
        "and" => (60, false),
        "or" => (50, false),
        _ => return None,
    })
}

impl Tree {
    fn eval(&self, v: &[f64; 3]) -> f64 {
        match self {
            Tree::Num(c) => *c,
            Tree::Var(i) => v[usize::from(*i)],
            Tree::Un(f, a) => {
                let a = a.eval(v);
                match *f {
                    "~" | "-" => -a,
                    "!" => truth(!close(a, 1.0)),
                    "sin" => libm::sin(a),
                    "exp" => libm::exp(a),
                    "fabs" => libm::fabs(a),
                    "sqrt" => libm::sqrt(a),
                    "round" => {
                        if a > 0.0 {
                            libm::floor(a + 0.5)
                        } else {
                            libm::ceil(a - 0.5)
                        }
                    }
                    _ => unreachable!(),
                }
            }
            Tree::Bin(f, a, b) => {
                let (a, b) = (a.eval(v), b.eval(v));
                match *f {
                    "+" => a + b,
                    "-" => a - b,
                    "*" => a * b,
                    "/" => a / b,
                    "^" => libm::pow(a, b),
                    "%" => libm::fmod(a, b),
                    "and" => truth(close(a, 1.0) && close(b, 1.0)),
                    "or" => truth(close(a, 1.0) || close(b, 1.0)),
                    "atan2" => libm::atan2(a, b),
                    "gt" => truth(!close(a, b) && a > b),
                    "le" => truth(close(a, b) || a < b),
                    "max" => {
                        if a.is_nan() {
                            b
                        } else if b.is_nan() || a > b {
                            a
                        } else {
                            b
                        }
                    }
                    _ => unreachable!(),
                }
            }
        }
    }

    fn text(&self) -> String {
        match self {
            Tree::Num(c) => format!("{c}"),
            Tree::Var(i) => ["a", "b", "x"][usize::from(*i)].to_string(),
            // `~` and `!` bind tightest: an operation under them needs parentheses.
            Tree::Un(op @ ("~" | "!"), a) => match **a {
                Tree::Bin(f, ..) if precedence(f).is_some() => format!("{op}({})", a.text()),
                // (`~-a` would read as `~` of a sign: the same.)
                _ => format!("{op}{}", a.text()),
            },
            // A sign binds tighter than `*` and looser than `^`; in parentheses of its own,
            // so that it cannot take what follows (`(-a) ^ 2`).
            Tree::Un("-", a) => match **a {
                Tree::Bin(f, ..) if precedence(f).is_some_and(|(p, _)| p <= 80) => {
                    format!("(-({}))", a.text())
                }
                _ => format!("(-{})", a.text()),
            },
            Tree::Un(f, a) => format!("{f}( {} )", a.text()),
            Tree::Bin(f, a, b) => match precedence(f) {
                None => format!("{f}({},{})", a.text(), b.text()),
                Some((p, right)) => {
                    let side = |t: &Tree, left: bool| {
                        let needs = match t {
                            Tree::Bin(g, ..) => precedence(g)
                                .is_some_and(|(q, _)| q < p || (q == p && right == left)),
                            _ => false,
                        };
                        if needs {
                            format!("({})", t.text())
                        } else {
                            t.text()
                        }
                    };
                    format!("{} {f} {}", side(a, true), side(b, false))
                }
            },
        }
    }
}

fn tree() -> impl Strategy<Value = Tree> {
    let leaf = prop_oneof![
        (0u32..1000).prop_map(|n| Tree::Num(f64::from(n) / 8.0)),
        (0u8..3).prop_map(Tree::Var),
        Just(Tree::Num(1.0)),
    ];
    leaf.prop_recursive(4, 14, 2, |inner| {
        prop_oneof![
            (
                prop::sample::select(vec!["~", "-", "!", "sin", "exp", "fabs", "sqrt", "round"]),
                inner.clone()
            )
                .prop_map(|(f, a)| Tree::Un(f, Box::new(a))),
            (
                prop::sample::select(vec![
                    "+", "-", "*", "/", "^", "%", "and", "or", "atan2", "gt", "le", "max"
                ]),
                inner.clone(),
                inner
            )
                .prop_map(|(f, a, b)| Tree::Bin(f, Box::new(a), Box::new(b))),
        ]
    })
}

fn names(n: &str) -> Result<Operand, FormulaError> {
    match n {
        "a" => Ok(Operand::Input(0)),
        "b" => Ok(Operand::Output(0)),
        _ => Err(FormulaError::UnknownName(Name::new(n))),
    }
}

proptest! {
    #[test]
    fn formulas_compute_what_their_tree_does(t in tree(), a in -4.0f64..4.0, b in -4.0f64..4.0, x in 0.0f64..1.0) {
        let text = t.text();
        let f = match Formula::parse(&text, names) {
            Ok(f) => f,
            // (A tree beyond the capacities: refused by name, never wrong.)
            Err(FormulaError::TooLong { .. }) => return Ok(()),
            Err(e) => panic!("{text}: {e}"),
        };
        let got = f.eval(&[a], &[b], x);
        let want = t.eval(&[a, b, x]);
        prop_assert!(got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()), "{text}: {got} vs {want}");
        // Written and read again: the same operations.
        let mut written = String::new();
        f.write(&mut written, |v| match v {
            Operand::Input(_) => "a",
            Operand::Output(_) => "b",
            Operand::Arg => "x",
        }).unwrap();
        prop_assert_eq!(Formula::parse(&written, names).unwrap(), f, "{} -> {}", text, written);
    }
}

/// In a hybrid system a formula reads the inputs and earlier Takagi-Sugeno outputs; a
/// Mamdani output is computed by the other engine, so a formula reading one is refused.
#[cfg(feature = "hybrid")]
#[test]
fn a_hybrid_formula_reads_no_mamdani_output() {
    let text = "\
Engine: mixed
InputVariable: level
  enabled: true
  range: 0.000 1.000
  lock-range: false
  term: low Triangle -1.000 0.000 1.000
  term: high Triangle 0.000 1.000 2.000
OutputVariable: valve
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  lock-previous: false
  term: shut Triangle 0.000 0.000 0.500
  term: open Triangle 0.500 1.000 1.000
OutputVariable: pump
  enabled: true
  range: 0.000 2.000
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  lock-previous: false
  term: run Function 2 * level
OutputVariable: alarm
  enabled: true
  range: 0.000 4.000
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  lock-previous: false
  term: ring Function pump + level
RuleBlock: mamdani
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if level is low then valve is shut
  rule: if level is high then valve is open
RuleBlock: sugeno
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: none
  activation: General
  rule: if level is any then pump is run and alarm is ring
";
    type H = Fis<f64, 1, 3, 2, 4>;
    let h = H::parse_fll(text).unwrap_or_else(|e| panic!("{e}"));
    assert!(matches!(h.engine, fuzzy_core::fis::FisEngine::Hybrid(_)));
    let out = h.eval(&[0.25]);
    assert_eq!((out[1], out[2]), (0.5, 0.75));
    assert_eq!(H::parse_fll(&h.fll().to_string()).unwrap(), h);
    let e = H::parse_fll(&text.replace("pump + level", "valve + level")).unwrap_err();
    assert!(e.to_string().contains("Mamdani output"), "{e}");
}
