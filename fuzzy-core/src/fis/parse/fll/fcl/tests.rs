//! The FCL reader: fuzzylite's FCL reads as the same engine as its FLL, every statement maps
//! as documented, and each error is on its line.

extern crate std;

use std::string::String;

use super::super::tests::{TIPPER_FLL, edit_in};
use crate::engine::NoFire;
use crate::fis::{Fis, FisEngine, FisErrorKind, Format};

type F = Fis<f64, 2, 2, 5, 5>;

const TIPPER_FCL: &str = include_str!("../../../testdata/tipper.fcl");

/// `TIPPER_FCL` with the first line equal to `old` (trimmed) replaced by `new`, and its
/// number.
fn edit(old: &str, new: &str) -> (String, usize) {
    edit_in(TIPPER_FCL, old, new)
}

/// The tipper with constant outputs, in FCL with `method` and `accu` (what replaces
/// `ACCU : MAX;`), and the FLL it reads as, with `defuzzifier`.
fn with_constants(method: &str, accu: &str, defuzzifier: &str) -> (String, String) {
    let fcl = TIPPER_FCL
        .replace("ACCU : MAX;", accu)
        .replace("METHOD : COG;", method)
        .replace("Triangle 0.000 5.000 10.000", "5")
        .replace("Triangle 10.000 15.000 20.000", "15")
        .replace("Triangle 20.000 25.000 30.000", "25");
    let fll = TIPPER_FLL
        .replace("aggregation: Maximum", "aggregation: none")
        .replace("Centroid 101", defuzzifier)
        .replace("cheap Triangle 0.000 5.000 10.000", "cheap Constant 5")
        .replace(
            "average Triangle 10.000 15.000 20.000",
            "average Constant 15",
        )
        .replace(
            "generous Triangle 20.000 25.000 30.000",
            "generous Constant 25",
        );
    (fcl, fll)
}

/// What a Mamdani system does when no rule fires, for output 0.
fn no_fire(f: &F) -> NoFire<f64> {
    let FisEngine::Mamdani(m) = &f.engine else {
        panic!("Mamdani")
    };
    m.options().no_fire[0]
}

/// Reading `TIPPER_FCL` with `old` replaced by `new` fails on that line; the error.
#[track_caller]
fn fails_at(old: &str, new: &str) -> FisErrorKind {
    let (text, line) = edit(old, new);
    let e = F::parse_fcl(&text).expect_err("should fail");
    assert_eq!(e.line, line, "{e}\n{text}");
    e.kind
}

#[test]
fn fuzzylites_fcl_is_its_fll() {
    assert_eq!(Format::of(TIPPER_FCL), Format::Fcl);
    assert_eq!(Format::from_extension("a/b.FCL"), Some(Format::Fcl));
    let fcl = F::parse_fcl(TIPPER_FCL).unwrap();
    // FCL has no resolution: fuzzylite's default of 100 points.
    let fll = F::parse_fll(&TIPPER_FLL.replace("Centroid 101", "Centroid 100")).unwrap();
    assert_eq!(fcl, fll);
    assert_eq!(F::parse_any(TIPPER_FCL, |_| {}).unwrap(), fll);
    // The inputs in the order declared, though their blocks are not.
    assert_eq!(fcl.inputs()[0].name.as_str(), "service");
    // Read, not written.
    assert!(!fcl.writable_as(Format::Fcl));
    let mut text = String::new();
    assert!(fcl.write_as(Format::Fcl, &mut text).is_err());
}

#[test]
fn statements_map_to_fuzzylites() {
    // Norm, defuzzifier and default names, fuzzylite's abbreviations and its own names.
    let (text, _) = edit("AND : MIN;", "AND : PROD;");
    let text = text.replace("OR : MAX;", "OR : ASUM;");
    let text = text.replace("ACCU : MAX;", "ACCU : NilpotentMaximum;");
    let text = text.replace("METHOD : COG;", "METHOD : COA;");
    let text = text.replace("DEFAULT := nan;", "DEFAULT := 12.5 | NC;");
    let a = F::parse_fcl(&text).unwrap();
    let fll = TIPPER_FLL
        .replace("Centroid 101", "Bisector 100")
        .replace("conjunction: Minimum", "conjunction: AlgebraicProduct")
        .replace("disjunction: Maximum", "disjunction: AlgebraicSum")
        .replace("aggregation: Maximum", "aggregation: NilpotentMaximum")
        .replace("default: nan", "default: 12.5")
        .replace("lock-previous: false", "lock-previous: true");
    assert_eq!(a, F::parse_fll(&fll).unwrap());
    assert_eq!(no_fire(&a), NoFire::Hold);
    // LOCK : PREVIOUS | RANGE, and a DEFAULT's NC beside it (one lock).
    let (text, _) = edit(
        "DEFAULT := nan;",
        "DEFAULT := 3 | NC;\n  LOCK : PREVIOUS | RANGE;",
    );
    assert_eq!(no_fire(&F::parse_fcl(&text).unwrap()), NoFire::Hold);
    // A number is a Constant, weighted by COGS (fuzzylite's WeightedAverage).
    let (text, fll) = with_constants("METHOD : COGS;", "", "WeightedAverage");
    let s = F::parse_fcl(&text).unwrap();
    assert!(!s.is_mamdani());
    assert_eq!(s, F::parse_fll(&fll).unwrap());
    // Comments in both styles, `%` lines, a byte-order mark.
    let text = ["\u{feff}% a note\n# another\n", TIPPER_FCL].concat();
    let text = text.replace(
        "then tip is generous",
        "then tip is generous // and a comment",
    );
    assert_eq!(
        F::parse_fcl(&text).unwrap(),
        F::parse_fcl(TIPPER_FCL).unwrap()
    );
}

/// fuzzylite's FCL names of norms and defuzzifiers (`FclImporter.cpp`) are its FLL names.
#[test]
fn every_abbreviation_is_fuzzylites() {
    let t_norms = [
        ("MIN", "Minimum"),
        ("PROD", "AlgebraicProduct"),
        ("BDIF", "BoundedDifference"),
        ("DPROD", "DrasticProduct"),
        ("EPROD", "EinsteinProduct"),
        ("HPROD", "HamacherProduct"),
        ("NMIN", "NilpotentMinimum"),
    ];
    let s_norms = [
        ("MAX", "Maximum"),
        ("ASUM", "AlgebraicSum"),
        ("BSUM", "BoundedSum"),
        ("NSUM", "NormalizedSum"),
        ("DSUM", "DrasticSum"),
        ("ESUM", "EinsteinSum"),
        ("HSUM", "HamacherSum"),
        ("NMAX", "NilpotentMaximum"),
    ];
    let defuzzifiers = [
        ("COG", "Centroid 100"),
        ("COA", "Bisector 100"),
        ("LM", "SmallestOfMaximum 100"),
        ("RM", "LargestOfMaximum 100"),
        ("MM", "MeanOfMaximum 100"),
    ];
    let fll = TIPPER_FLL.replace("Centroid 101", "Centroid 100");
    for (i, &(t, t_fll)) in t_norms.iter().enumerate() {
        let (s, s_fll) = s_norms[i % s_norms.len()];
        let (d, d_fll) = defuzzifiers[i % defuzzifiers.len()];
        let text = TIPPER_FCL
            .replace("AND : MIN;", &["AND : ", t, ";"].concat())
            .replace("ACT : MIN;", &["ACT : ", t, ";"].concat())
            .replace("OR : MAX;", &["OR : ", s, ";"].concat())
            .replace("ACCU : MAX;", &["ACCU : ", s, ";"].concat())
            .replace("METHOD : COG;", &["METHOD : ", d, ";"].concat());
        let want = fll
            .replace("conjunction: Minimum", &["conjunction: ", t_fll].concat())
            .replace("implication: Minimum", &["implication: ", t_fll].concat())
            .replace("disjunction: Maximum", &["disjunction: ", s_fll].concat())
            .replace("aggregation: Maximum", &["aggregation: ", s_fll].concat())
            .replace("Centroid 100", d_fll);
        assert_eq!(F::parse_fcl(&text), F::parse_fll(&want), "{t} {s} {d}");
    }
    // The last s-norm as aggregation too; a weighted sum.
    let text = TIPPER_FCL.replace("ACCU : MAX;", "ACCU : NMAX;");
    let want = fll.replace("aggregation: Maximum", "aggregation: NilpotentMaximum");
    assert_eq!(F::parse_fcl(&text), F::parse_fll(&want));
    let (text, want) = with_constants("METHOD : COGSS;", "ACCU : NONE;", "WeightedSum");
    let s = F::parse_fcl(&text).unwrap();
    assert!(!s.is_mamdani());
    assert_eq!(s, F::parse_fll(&want).unwrap());
}

#[cfg(feature = "discrete")]
#[test]
fn points_are_a_discrete_term() {
    let (text, _) = edit(
        "TERM rancid := Trapezoid 0.000 0.000 1.000 3.000;",
        "TERM rancid := (0, 1) (1.0,1) ( 3 , 0 );",
    );
    let a = F::parse_fcl(&text).unwrap();
    let fll = TIPPER_FLL.replace("Centroid 101", "Centroid 100").replace(
        "term: rancid Trapezoid 0.000 0.000 1.000 3.000",
        "term: rancid Discrete 0 1 1 1 3 0",
    );
    assert_eq!(a, F::parse_fll(&fll).unwrap());
}

#[test]
fn each_error_is_on_its_line() {
    let syntax = |k: FisErrorKind| matches!(k, FisErrorKind::Syntax(_));
    // Structure: an unknown block, a block opened inside another, one never closed.
    assert!(syntax(fails_at("VAR_INPUT", "VAR_IN")));
    assert!(syntax(fails_at(
        "TERM good := Gaussian 5.000 1.500;",
        "FUZZIFY food"
    )));
    let (text, _) = edit("END_RULEBLOCK", "");
    let e = F::parse_fcl(&text).unwrap_err();
    assert!(syntax(e.kind));
    let header = 1 + text.lines().position(|l| l == "RULEBLOCK").unwrap();
    assert_eq!(e.line, header, "{e}");
    // Declarations: twice, malformed, a block of an undeclared variable, twice.
    assert_eq!(
        fails_at("food: REAL;", "service: REAL;"),
        FisErrorKind::DuplicateSection
    );
    assert!(syntax(fails_at("food: REAL;", "food REAL;")));
    assert!(syntax(fails_at("FUZZIFY food", "FUZZIFY drink")));
    assert!(syntax(fails_at("DEFUZZIFY tip", "DEFUZZIFY tips")));
    assert_eq!(
        fails_at("FUZZIFY service", "FUZZIFY food"),
        FisErrorKind::DuplicateSection
    );
    // Statements: unknown, without a value, malformed.
    assert_eq!(
        fails_at("ACCU : MAX;", "ACCUMULATE : MAX;"),
        FisErrorKind::UnknownKey
    );
    assert_eq!(
        fails_at("ACT : MIN;", "METHOD : COG;"),
        FisErrorKind::UnknownKey
    );
    assert!(syntax(fails_at("ACT : MIN;", "ACT MIN;")));
    assert!(syntax(fails_at(
        "RANGE := (0.000 .. 30.000);",
        "RANGE := (0.000, 30.000);"
    )));
    assert!(syntax(fails_at(
        "DEFAULT := nan;",
        "DEFAULT := nan | KEEP;"
    )));
    assert!(syntax(fails_at("DEFAULT := nan;", "LOCK : NOTHING;")));
    assert!(syntax(fails_at("ENABLED : TRUE;", "ENABLED : yes;")));
    assert!(syntax(fails_at(
        "TERM good := Gaussian 5.000 1.500;",
        "TERM good = Gaussian 5.000 1.500;"
    )));
    assert!(matches!(
        fails_at("METHOD : COG;", "METHOD : MEAN;"),
        FisErrorKind::UnknownMethod { .. }
    ));
    // What FLL refuses, on the FCL line: a term's parameters, a rule's words.
    assert!(matches!(
        fails_at(
            "TERM good := Gaussian 5.000 1.500;",
            "TERM good := Gaussian 5.000;"
        ),
        FisErrorKind::ParamCount { .. }
    ));
    assert!(matches!(
        fails_at(
            "RULE 2 : IF service IS good THEN tip IS average;",
            "RULE 2 : if service is fine then tip is average"
        ),
        FisErrorKind::UnknownTerm { .. }
    ));
    // Two statements on a line (fuzzylite would join them): refused.
    assert!(syntax(fails_at(
        "ACCU : MAX;",
        "ACCU : MAX; DEFAULT := nan;"
    )));
    // LOCK: one flag or both, once each.
    assert!(syntax(fails_at(
        "DEFAULT := nan;",
        "LOCK : PREVIOUS | PREVIOUS;"
    )));
    assert!(syntax(fails_at(
        "DEFAULT := nan;",
        "LOCK : PREVIOUS | RANGE | RANGE;"
    )));
    // A declaration beyond the capacity: on its line.
    let (text, line) = edit("food: REAL;", "food: REAL;\n  drink: REAL;");
    let e = F::parse_fcl(&text).unwrap_err();
    assert_eq!(
        (e.line, e.kind),
        (
            line + 1,
            FisErrorKind::TooMany {
                what: "inputs",
                found: 3,
                capacity: 2
            }
        )
    );
    // A rule of any length in FLL's words; one in capitals only up to 512 characters.
    let weight = ["0.5", &"0".repeat(600)].concat();
    let (text, _) = edit(
        "RULE 1 : if service is poor or food is rancid then tip is cheap",
        &[
            "RULE 1 : if service is poor or food is rancid then tip is cheap with ",
            &weight,
        ]
        .concat(),
    );
    assert!(F::parse_fcl(&text).is_ok());
    assert!(matches!(
        fails_at(
            "RULE 1 : if service is poor or food is rancid then tip is cheap",
            &[
                "RULE 1 : IF service IS poor THEN tip IS cheap WITH ",
                &weight
            ]
            .concat()
        ),
        FisErrorKind::Unsupported(_)
    ));
    // A statement too long to rewrite is refused by name.
    let long = ["TERM good := Gaussian 5.000 1.500", &" 0".repeat(300), ";"].concat();
    assert!(matches!(
        fails_at("TERM good := Gaussian 5.000 1.500;", &long),
        FisErrorKind::Unsupported(_)
    ));
    // No input at all.
    let e = F::parse_fcl("FUNCTION_BLOCK x\nEND_FUNCTION_BLOCK\n").unwrap_err();
    assert_eq!(e.kind, FisErrorKind::ZeroCount("inputs"));
    // A declared input without its block: no range, on its declaration.
    let (text, line) = edit("food: REAL;", "food: REAL;\n  drink: REAL;");
    let e = Fis::<f64, 3, 2, 5, 5>::parse_fcl(&text).unwrap_err();
    assert_eq!(
        (e.line, e.kind),
        (line + 1, FisErrorKind::MissingKey("range"))
    );
}
