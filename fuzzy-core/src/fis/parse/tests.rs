//! Each kind of malformed file gives the right error kind on the right 1-based line.
//! (The files use smooth shapes, so these tests need a math backend.)

extern crate std;

use std::string::{String, ToString};
use std::vec::Vec;

use super::super::{Fis, FisError, FisErrorKind, FisWarning, FisWarningKind};
use crate::engine::NoFire;
use crate::error::{ErrorKind, Place};
use crate::mf::Mf;
use crate::name::Name;
use crate::rule::Literal;

/// 2 inputs, 1 output, 3 terms, 4 rules: the base file fills every capacity but the
/// rules, so each "too many" is one step away.
type F = Fis<f64, 2, 1, 3, 4>;

const BASE: &str = include_str!("../testdata/tipper.fis");

const SUGENO: &str = include_str!("../testdata/sugeno.fis");

/// The 1-based number of the only line of `text` equal to `line` (after trimming).
fn line_of(text: &str, line: &str) -> usize {
    let hits: Vec<usize> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.trim() == line)
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(hits.len(), 1, "{line:?} is not exactly once in the text");
    hits[0]
}

/// `text` with the only line equal to `old` replaced by `new` (several lines allowed).
fn replace(text: &str, old: &str, new: &str) -> String {
    line_of(text, old);
    let mut out = String::new();
    for l in text.lines() {
        out.push_str(if l.trim() == old { new } else { l });
        out.push('\n');
    }
    out
}

/// `text` without the only line equal to `old`.
fn delete(text: &str, old: &str) -> String {
    line_of(text, old);
    let mut out = String::new();
    for l in text.lines().filter(|l| l.trim() != old) {
        out.push_str(l);
        out.push('\n');
    }
    out
}

/// `text` with `new` inserted after the only line equal to `anchor`.
fn insert_after(text: &str, anchor: &str, new: &str) -> String {
    replace(text, anchor, &[anchor, "\n", new].concat())
}

#[track_caller]
fn fails(text: &str) -> FisError {
    match F::parse(text) {
        Ok(_) => panic!("parsed, but should not:\n{text}"),
        Err(e) => e,
    }
}

/// Parsing `text` fails with `kind` on the line of `text` equal to `at`.
#[track_caller]
fn fails_at(text: &str, kind: FisErrorKind, at: &str) {
    let e = fails(text);
    assert_eq!(
        e,
        FisError {
            line: line_of(text, at),
            kind
        },
        "{e}\n{text}"
    );
}

/// `base` with the only line `old` replaced by `new` fails with `kind` on that line.
#[track_caller]
fn edit_fails(base: &str, old: &str, new: &str, kind: FisErrorKind) {
    fails_at(&replace(base, old, new), kind, new);
}

#[test]
fn base_files_parse() {
    let f = F::parse(BASE).unwrap();
    assert_eq!(f.name.as_str(), "tipper");
    assert_eq!((f.inputs().len(), f.n_outputs(), f.n_rules()), (2, 1, 3));
    let s = F::parse(SUGENO).unwrap();
    assert!(!s.is_mamdani());
    assert_eq!(s.inputs()[1].terms().len(), 0);
}

#[test]
fn missing_or_misplaced_system() {
    assert_eq!(
        fails(""),
        FisError {
            line: 1,
            kind: FisErrorKind::NoSystem
        }
    );
    assert_eq!(
        fails("% only a comment\n\n# and another\n"),
        FisError {
            line: 1,
            kind: FisErrorKind::NoSystem
        }
    );
    // Without its header the keys of [System] come before any section.
    let t = delete(BASE, "[System]");
    fails_at(&t, FisErrorKind::BeforeSystem, "Name='tipper'");
    let t = insert_after(
        BASE,
        "% A tipper in the layout of MATLAB's writefis.",
        "stray text",
    );
    fails_at(&t, FisErrorKind::BeforeSystem, "stray text");
    let t = ["[Input1]\n", BASE].concat();
    assert_eq!(
        fails(&t),
        FisError {
            line: 1,
            kind: FisErrorKind::BeforeSystem
        }
    );
    // [System] without NumInputs before the first other section.
    let t = delete(BASE, "NumInputs=2");
    fails_at(&t, FisErrorKind::SystemIncomplete, "[Input1]");
    let t = delete(BASE, "Type='mamdani'");
    fails_at(&t, FisErrorKind::SystemIncomplete, "[Input1]");
}

#[test]
fn sections() {
    edit_fails(BASE, "[Input2]", "[Inputs2]", FisErrorKind::UnknownSection);
    edit_fails(BASE, "[Input2]", "[Input]", FisErrorKind::UnknownSection);
    edit_fails(BASE, "[Rules]", "[Rule]", FisErrorKind::UnknownSection);
    edit_fails(
        BASE,
        "[Input2]",
        "[Input2",
        FisErrorKind::Syntax("a section header such as [Input1]"),
    );
    edit_fails(
        BASE,
        "[Input2]",
        "[Input3]",
        FisErrorKind::SectionIndex { index: 3, count: 2 },
    );
    edit_fails(
        BASE,
        "[Input2]",
        "[Input0]",
        FisErrorKind::SectionIndex { index: 0, count: 2 },
    );
    edit_fails(
        BASE,
        "[Output1]",
        "[Output2]",
        FisErrorKind::SectionIndex { index: 2, count: 1 },
    );
    // Section names are case-insensitive; a repeated one is an error on its second header.
    edit_fails(BASE, "[Input2]", "[input1]", FisErrorKind::DuplicateSection);
    let t = replace(BASE, "[Rules]", "[System]");
    let e = fails(&t);
    assert_eq!(
        e,
        FisError {
            line: 38,
            kind: FisErrorKind::DuplicateSection
        }
    );
    let t = [BASE, "[Rules]\n"].concat();
    assert_eq!(
        fails(&t),
        FisError {
            line: 42,
            kind: FisErrorKind::DuplicateSection
        }
    );
    // A missing section is reported on the line of the count that asks for it.
    // Without its header, the keys of [Input2] belong to [Input1]: a duplicate key.
    let t = replace(BASE, "[Input2]", "% no second input");
    fails_at(&t, FisErrorKind::DuplicateKey, "Name='food'");
    let mut t = String::new();
    for (i, l) in BASE.lines().enumerate() {
        if !(23..=29).contains(&(i + 1)) {
            t.push_str(l);
            t.push('\n');
        }
    }
    fails_at(
        &t,
        FisErrorKind::MissingSection {
            what: "Input",
            index: 2,
        },
        "NumInputs=2",
    );
    let t: String = BASE.lines().take(37).flat_map(|l| [l, "\n"]).collect();
    fails_at(
        &t,
        FisErrorKind::MissingSection {
            what: "Rules",
            index: 0,
        },
        "NumRules=3",
    );
}

#[test]
fn keys() {
    let t = insert_after(BASE, "Version=2.0", "Colour='red'");
    fails_at(&t, FisErrorKind::UnknownKey, "Colour='red'");
    let t = insert_after(BASE, "Name='food'", "Units='g'");
    fails_at(&t, FisErrorKind::UnknownKey, "Units='g'");
    let t = insert_after(BASE, "Name='tip'", "MF='x':'trimf',[0 1 2]");
    fails_at(&t, FisErrorKind::UnknownKey, "MF='x':'trimf',[0 1 2]");
    let t = insert_after(BASE, "Version=2.0", "Version=3.0");
    fails_at(&t, FisErrorKind::DuplicateKey, "Version=3.0");
    let t = insert_after(BASE, "AndMethod='min'", "AndMethod='prod'");
    fails_at(&t, FisErrorKind::DuplicateKey, "AndMethod='prod'");
    let t = insert_after(BASE, "Name='food'", "Name='drink'");
    fails_at(&t, FisErrorKind::DuplicateKey, "Name='drink'");
    let t = insert_after(BASE, "Range=[0 30]", "Range=[0 40]");
    fails_at(&t, FisErrorKind::DuplicateKey, "Range=[0 40]");
    let t = insert_after(BASE, "NumMFs=2", "NumMFs=2 % again");
    fails_at(&t, FisErrorKind::DuplicateKey, "NumMFs=2 % again");
    // The membership functions are read by position (as MATLAB does): a third one where
    // NumMFs=2 is read, as fuzzylite reads it, with a warning (and its out-of-order label).
    let t = insert_after(
        BASE,
        "MF2='delicious':'trapmf',[7 9 10 10]",
        "MF1='also':'trapmf',[0 0 1 3]",
    );
    let mut warnings = Vec::new();
    let fis = F::parse_with_warnings(&t, |w| warnings.push(w.kind)).unwrap();
    assert_eq!(fis.inputs()[1].terms().len(), 3);
    assert_eq!(
        warnings,
        [
            FisWarningKind::BeyondCount {
                what: "NumMFs",
                position: 3,
                count: 2
            },
            FisWarningKind::MfOutOfOrder {
                label: 1,
                position: 3
            }
        ]
    );
    // Required keys: reported on the header of the section that lacks them.
    for key in [
        "Name='tipper'",
        "NumRules=3",
        "AndMethod='min'",
        "OrMethod='max'",
        "ImpMethod='min'",
        "AggMethod='max'",
        "DefuzzMethod='centroid'",
    ] {
        let t = delete(BASE, key);
        let name = key.split('=').next().unwrap();
        let e = fails(&t);
        assert_eq!(e.line, line_of(&t, "[System]"), "{key}: {e}");
        assert!(
            matches!(e.kind, FisErrorKind::MissingKey(k) if k == name),
            "{key}: {e}"
        );
    }
    // Version is optional.
    F::parse(&delete(BASE, "Version=2.0")).unwrap();
    for (key, what) in [("Name='food'", "Name"), ("NumMFs=2", "NumMFs")] {
        let t = delete(BASE, key);
        fails_at(&t, FisErrorKind::MissingKey(what), "[Input2]");
    }
    let t = delete(BASE, "Range=[0 30]");
    fails_at(&t, FisErrorKind::MissingKey("Range"), "[Output1]");
    edit_fails(
        BASE,
        "NumMFs=2",
        "NumMFs 2",
        FisErrorKind::Syntax("key=value"),
    );
}

#[test]
fn names() {
    edit_fails(
        BASE,
        "Name='tipper'",
        "Name=tipper",
        FisErrorKind::Syntax("a quoted name"),
    );
    edit_fails(
        BASE,
        "Name='tipper'",
        "Name='tipper",
        FisErrorKind::Syntax("a closing quote"),
    );
    edit_fails(
        BASE,
        "Name='tipper'",
        "Name='tip'per'",
        FisErrorKind::Syntax("the end of the line after the value"),
    );
    let long = "Name='abcdefghijklmnopqrstuvwxyz0123456'"; // 33 bytes
    let t = replace(BASE, "Name='food'", long);
    fails_at(&t, FisErrorKind::NameTooLong, long);
    let t = replace(
        BASE,
        "Name='food'",
        "Name='abcdefghijklmnopqrstuvwxyz012345'",
    );
    assert_eq!(F::parse(&t).unwrap().inputs()[1].name().as_str().len(), 32);
    edit_fails(
        BASE,
        "Name='food'",
        "Name='fo\u{1}od'",
        FisErrorKind::Syntax("a name without control characters"),
    );
    // Quotes, comment characters and '=' inside names are part of the name.
    let t = replace(BASE, "Name='food'", "Name='it''s % #=[]:' % a comment");
    assert_eq!(
        F::parse(&t).unwrap().inputs()[1].name().as_str(),
        "it's % #=[]:"
    );
    let t = replace(BASE, "Name='food'", "Name=\"it's\"");
    assert_eq!(F::parse(&t).unwrap().inputs()[1].name().as_str(), "it's");
    edit_fails(
        BASE,
        "Name='tipper'",
        "Name='tipper' 'again'",
        FisErrorKind::Syntax("the end of the line after the value"),
    );
}

#[test]
fn numbers_and_integers() {
    edit_fails(
        BASE,
        "MF2='good':'gaussmf',[1.5 5]",
        "MF2='good':'gaussmf',[1.5 five]",
        FisErrorKind::BadNumber,
    );
    edit_fails(
        BASE,
        "MF2='good':'gaussmf',[1.5 5]",
        "MF2='good':'gaussmf',[1.5 5 x]",
        FisErrorKind::BadNumber,
    );
    edit_fails(
        BASE,
        "Range=[0 30]",
        "Range=[0 3O]",
        FisErrorKind::BadNumber,
    );
    edit_fails(
        BASE,
        "Range=[0 30]",
        "Range=[0 1e]",
        FisErrorKind::BadNumber,
    );
    edit_fails(
        BASE,
        "NumInputs=2",
        "NumInputs=two",
        FisErrorKind::BadInteger,
    );
    edit_fails(BASE, "NumMFs=2", "NumMFs=2.5", FisErrorKind::BadInteger);
    edit_fails(BASE, "NumMFs=2", "NumMFs=-2", FisErrorKind::BadInteger);
    edit_fails(BASE, "NumMFs=2", "NumMFs=nan", FisErrorKind::BadInteger);
    edit_fails(BASE, "NumRules=3", "NumRules=-3", FisErrorKind::BadInteger);
    edit_fails(
        BASE,
        "NumRules=3",
        "NumRules=99999999999999999999999",
        FisErrorKind::BadInteger,
    );
    edit_fails(
        BASE,
        "1 1, 1 (1) : 2",
        "1 x, 1 (1) : 2",
        FisErrorKind::BadInteger,
    );
    edit_fails(
        BASE,
        "1 1, 1 (1) : 2",
        "1 1.5, 1 (1) : 2",
        FisErrorKind::Unsupported(if cfg!(feature = "hedges") {
            "a rule index with a fraction that is not one of fuzzylite's hedge codes (.01 seldom, .05 somewhat, .2 very, .3 extremely, .4 very very, .99 any)"
        } else {
            "a rule index with a fraction (fuzzylite's code for a hedge: .01 seldom, .05 somewhat, .2 very, .3 extremely, .4 very very; read with the feature `hedges`)"
        }),
    );
    // Commas, extra blanks and exponents are fine.
    let t = replace(BASE, "Range=[0 30]", "Range=[ 0.0e0 , 3e1 ]");
    assert_eq!(F::parse(&t).unwrap().output(0).unwrap().1, (0.0, 30.0));
}

#[test]
fn brackets() {
    edit_fails(
        BASE,
        "Range=[0 30]",
        "Range=0 30",
        FisErrorKind::Syntax("'[' before the parameters"),
    );
    edit_fails(
        BASE,
        "Range=[0 30]",
        "Range=[0 30",
        FisErrorKind::Syntax("']' after the parameters"),
    );
    edit_fails(
        BASE,
        "Range=[0 30]",
        "Range=[0 30]]",
        FisErrorKind::Syntax("the end of the line after the value"),
    );
    edit_fails(
        BASE,
        "MF1='cheap':'trimf',[0 5 10]",
        "MF1='cheap' 'trimf',[0 5 10]",
        FisErrorKind::Syntax("':' after the membership function's name"),
    );
    edit_fails(
        BASE,
        "MF1='cheap':'trimf',[0 5 10]",
        "MF1='cheap':trimf,[0 5 10]",
        FisErrorKind::Syntax("a quoted name"),
    );
}

#[test]
fn methods_and_type() {
    edit_fails(
        BASE,
        "Type='mamdani'",
        "Type='tsk'",
        FisErrorKind::UnknownType(Name::new("tsk")),
    );
    for (line, key) in [
        ("AndMethod='minimum'", "AndMethod"),
        ("OrMethod='min'", "OrMethod"),
        ("ImpMethod='max'", "ImpMethod"),
        ("AggMethod='prod'", "AggMethod"),
        ("DefuzzMethod='centre'", "DefuzzMethod"),
    ] {
        let old = [
            key,
            "='",
            if key == "DefuzzMethod" {
                "centroid"
            } else if key == "OrMethod" || key == "AggMethod" {
                "max"
            } else {
                "min"
            },
            "'",
        ]
        .concat();
        let t = replace(BASE, &old, line);
        let name = line.split('\'').nth(1).unwrap();
        let name = Name::new(name);
        fails_at(&t, FisErrorKind::UnknownMethod { key, name }, line);
    }
    // Names are case-insensitive (MATLAB's strcmpi is not used, but Octave's files differ).
    F::parse(&replace(BASE, "AndMethod='min'", "AndMethod='PROD'")).unwrap();
    edit_fails(
        BASE,
        "DefuzzMethod='centroid'",
        "DefuzzMethod='wtaver'",
        FisErrorKind::MethodForOtherType("DefuzzMethod"),
    );
    edit_fails(
        SUGENO,
        "DefuzzMethod='wtaver'",
        "DefuzzMethod='centroid'",
        FisErrorKind::MethodForOtherType("DefuzzMethod"),
    );
    // Sugeno systems ignore ImpMethod and AggMethod, but the names are still checked.
    edit_fails(
        SUGENO,
        "AggMethod='sum'",
        "AggMethod='average'",
        FisErrorKind::UnknownMethod {
            key: "AggMethod",
            name: Name::new("average"),
        },
    );
}

#[test]
fn capacities_and_counts() {
    edit_fails(
        BASE,
        "NumInputs=2",
        "NumInputs=3",
        FisErrorKind::TooMany {
            what: "inputs",
            found: 3,
            capacity: 2,
        },
    );
    edit_fails(
        BASE,
        "NumOutputs=1",
        "NumOutputs=2",
        FisErrorKind::TooMany {
            what: "outputs",
            found: 2,
            capacity: 1,
        },
    );
    edit_fails(
        BASE,
        "NumRules=3",
        "NumRules=5",
        FisErrorKind::TooMany {
            what: "rules",
            found: 5,
            capacity: 4,
        },
    );
    edit_fails(
        BASE,
        "NumMFs=2",
        "NumMFs=4",
        FisErrorKind::TooMany {
            what: "membership functions",
            found: 4,
            capacity: 3,
        },
    );
    let t = insert_after(
        BASE,
        "MF3='generous':'trimf',[20 25 30]",
        "MF4='lavish':'trimf',[25 30 30]",
    );
    // One more than NumMFs=3 is read (with a warning), but not past the capacity of 3.
    fails_at(
        &t,
        FisErrorKind::TooMany {
            what: "membership functions",
            found: 4,
            capacity: 3,
        },
        "MF4='lavish':'trimf',[25 30 30]",
    );
    // Without NumMFs first, the 4th is past the capacity.
    let t = t.replacen("Range=[0 30]\nNumMFs=3\n", "Range=[0 30]\n", 1);
    let t = insert_after(&t, "MF4='lavish':'trimf',[25 30 30]", "NumMFs=3");
    fails_at(
        &t,
        FisErrorKind::TooMany {
            what: "membership functions",
            found: 4,
            capacity: 3,
        },
        "MF4='lavish':'trimf',[25 30 30]",
    );
    for (line, what) in [
        ("NumInputs=0", "inputs"),
        ("NumOutputs=0", "outputs"),
        ("NumRules=0", "rules"),
    ] {
        let key = line.split('=').next().unwrap();
        let old = BASE.lines().find(|l| l.starts_with(key)).unwrap();
        let t = replace(BASE, old, line);
        fails_at(&t, FisErrorKind::ZeroCount(what), line);
    }
    // Rules against NumRules: more are read, as fuzzylite reads them, with a warning on the
    // first extra rule; too few are an error on NumRules.
    let t = insert_after(BASE, "3 2, 3 (1) : 2", "1 2, 1 (1) : 1");
    let mut warnings = Vec::new();
    let fis = F::parse_with_warnings(&t, |w| warnings.push(w)).unwrap();
    assert_eq!(fis.n_rules(), 4);
    let line = t.lines().position(|l| l == "1 2, 1 (1) : 1").unwrap() + 1;
    assert_eq!(
        warnings,
        [FisWarning {
            line,
            kind: FisWarningKind::BeyondCount {
                what: "NumRules",
                position: 4,
                count: 3
            }
        }]
    );
    let t = delete(BASE, "2 0, 2 (1) : 1");
    fails_at(
        &t,
        FisErrorKind::CountMismatch {
            what: "NumRules",
            declared: 3,
            found: 2,
        },
        "NumRules=3",
    );
    // MF lines against NumMFs.
    // (By position: the section has 2 of its 3.)
    let t = delete(BASE, "MF2='good':'gaussmf',[1.5 5]");
    fails_at(&t, FisErrorKind::MissingMf(3), "[Input1]");
    // More than NumMFs after it: read, with a warning (before it: `MfIndex`, below).
    let t = replace(BASE, "NumMFs=2", "NumMFs=1");
    let mut warnings = Vec::new();
    F::parse_with_warnings(&t, |w| warnings.push(w.kind)).unwrap();
    assert_eq!(
        warnings,
        [FisWarningKind::BeyondCount {
            what: "NumMFs",
            position: 2,
            count: 1
        }]
    );
    // A label out of order reads by position, with a warning.
    let t = replace(
        BASE,
        "MF1='rancid':'trapmf',[0 0 1 3]",
        "MF0='rancid':'trapmf',[0 0 1 3]",
    );
    let mut warnings = Vec::new();
    F::parse_with_warnings(&t, |w| warnings.push(w.kind)).unwrap();
    assert_eq!(
        warnings,
        [FisWarningKind::MfOutOfOrder {
            label: 0,
            position: 1
        }]
    );
}

#[test]
fn membership_functions() {
    edit_fails(
        BASE,
        "MF1='cheap':'trimf',[0 5 10]",
        "MF1='cheap':'triangle',[0 5 10]",
        FisErrorKind::UnknownMf(Name::new("triangle")),
    );
    // Too few parameters for every MATLAB shape; extra parameters are accepted.
    for (ty, needed) in [
        ("trimf", 3),
        ("gbellmf", 3),
        ("gaussmf", 2),
        ("sigmf", 2),
        ("smf", 2),
        ("zmf", 2),
        ("trapmf", 4),
        ("gauss2mf", 4),
        ("dsigmf", 4),
        ("psigmf", 4),
        ("pimf", 4),
    ] {
        let params: Vec<&str> = ["1", "2", "3", "4"].into_iter().take(needed - 1).collect();
        let line = ["MF1='cheap':'", ty, "',[", &params.join(" "), "]"].concat();
        let t = replace(BASE, "MF1='cheap':'trimf',[0 5 10]", &line);
        fails_at(
            &t,
            FisErrorKind::ParamCount {
                expected: needed,
                found: needed - 1,
            },
            &line,
        );
    }
    let t = replace(
        BASE,
        "MF1='cheap':'trimf',[0 5 10]",
        "MF1='cheap':'trimf',[0 5 10 99]",
    );
    F::parse(&t).unwrap();
    // fuzzydrive's own shapes need exactly their parameters.
    for (ty, needed, given) in [
        ("fuzzydrive_leftshoulder", 2, "0 5 10"),
        ("fuzzydrive_rightshoulder", 2, "0"),
        ("fuzzydrive_rectangle", 2, "0 1 2"),
        ("fuzzydrive_singleton", 1, "5 6"),
    ] {
        let line = ["MF1='cheap':'", ty, "',[", given, "]"].concat();
        let t = replace(BASE, "MF1='cheap':'trimf',[0 5 10]", &line);
        let found = given.split(' ').count();
        fails_at(
            &t,
            FisErrorKind::ParamCount {
                expected: needed,
                found,
            },
            &line,
        );
    }
    edit_fails(
        BASE,
        "Range=[0 30]",
        "Range=[0 30 60]",
        FisErrorKind::ParamCount {
            expected: 2,
            found: 3,
        },
    );
    edit_fails(
        BASE,
        "Range=[0 30]",
        "Range=[]",
        FisErrorKind::ParamCount {
            expected: 2,
            found: 0,
        },
    );
    // Crisp functions belong to Sugeno outputs only, shapes not there.
    edit_fails(
        BASE,
        "MF1='cheap':'trimf',[0 5 10]",
        "MF1='cheap':'constant',[5]",
        FisErrorKind::MfForOtherType,
    );
    edit_fails(
        BASE,
        "MF1='rancid':'trapmf',[0 0 1 3]",
        "MF1='rancid':'linear',[1 2 3]",
        FisErrorKind::MfForOtherType,
    );
    // A shape on a Sugeno output is fuzzylite's Tsukamoto inference: a monotonic one inverts
    // (fuzzylite writes such files; MATLAB refuses them), another is an error on its line.
    let t = replace(
        SUGENO,
        "MF1='k':'constant',[0.5]",
        "MF1='k':'trimf',[0 0.5 1]",
    );
    let e = F::parse(&t).unwrap_err();
    assert!(
        matches!(e.kind, FisErrorKind::Config(c) if c.kind == ErrorKind::NotMonotonic),
        "{e}"
    );
    let t = replace(SUGENO, "MF1='k':'constant',[0.5]", "MF1='k':'rampmf',[0 1]");
    let f = F::parse(&t).unwrap();
    let crate::fis::FisEngine::Sugeno(s) = f.engine else {
        panic!("Sugeno")
    };
    assert_eq!(
        s.outputs()[0].terms()[0].f,
        crate::sugeno::Crisp::Tsukamoto(Mf::right_shoulder(0.0, 1.0))
    );
    edit_fails(
        SUGENO,
        "MF2='l':'linear',[1 2 0.25]",
        "MF2='l':'linear',[1 0.25]",
        FisErrorKind::ParamCount {
            expected: 3,
            found: 2,
        },
    );
    edit_fails(
        SUGENO,
        "MF2='l':'linear',[1 2 0.25]",
        "MF2='l':'linear',[1 2 3 0.25]",
        FisErrorKind::ParamCount {
            expected: 3,
            found: 4,
        },
    );
    edit_fails(
        SUGENO,
        "MF2='l':'linear',[1 2 0.25]",
        "MF2='l':'linear',[1 two 0.25]",
        FisErrorKind::BadNumber,
    );
    edit_fails(
        SUGENO,
        "MF1='k':'constant',[0.5]",
        "MF1='k':'constant',[]",
        FisErrorKind::ParamCount {
            expected: 1,
            found: 0,
        },
    );
}

#[test]
fn rules() {
    let rule = "1 1, 1 (1) : 2";
    let bad = |new: &str, kind: FisErrorKind| fails_at(&replace(BASE, rule, new), kind, new);
    bad("1 1, 1 (1) : 3", FisErrorKind::BadConnection);
    bad("1 1, 1 (1) : 0", FisErrorKind::BadConnection);
    bad("1 1, 1 (1) : and", FisErrorKind::BadInteger);
    bad(
        "1 1, 1 (1)",
        FisErrorKind::Syntax("': connection' at the end of the rule"),
    );
    bad(
        "1 1, 1 1 : 2",
        FisErrorKind::Syntax("'(weight)' before the ':'"),
    );
    bad(
        "1 1, 1 (1 : 2",
        FisErrorKind::Syntax("')' after the weight"),
    );
    bad(
        "1 1, 1 (1) 1 : 2",
        FisErrorKind::Syntax("':' after '(weight)'"),
    );
    bad("1 1, 1 (heavy) : 2", FisErrorKind::BadNumber);
    bad("1 1, 1 () : 2", FisErrorKind::BadNumber);
    bad(
        "1, 1 (1) : 2",
        FisErrorKind::RuleLength {
            part: "antecedent",
            expected: 2,
            found: 1,
        },
    );
    bad(
        "1 1 1, 1 (1) : 2",
        FisErrorKind::RuleLength {
            part: "antecedent",
            expected: 2,
            found: 3,
        },
    );
    bad(
        "1 1, (1) : 2",
        FisErrorKind::RuleLength {
            part: "consequent",
            expected: 1,
            found: 0,
        },
    );
    bad(
        "1 1, 1 1 (1) : 2",
        FisErrorKind::RuleLength {
            part: "consequent",
            expected: 1,
            found: 2,
        },
    );
    bad(
        "1 1 1 1 (1) : 2",
        FisErrorKind::RuleLength {
            part: "consequent",
            expected: 1,
            found: 2,
        },
    );
    bad("1 1, 1, 1 (1) : 2", FisErrorKind::BadInteger);
    // Indices beyond a variable's NumMFs, positive or negated, on either side.
    let no_such = |input, variable, term, terms| FisErrorKind::NoSuchTerm {
        input,
        variable,
        term,
        terms,
    };
    bad("1 3, 1 (1) : 2", no_such(true, 2, 3, 2));
    bad("1 -3, 1 (1) : 2", no_such(true, 2, 3, 2));
    bad("1 1, 4 (1) : 2", no_such(false, 1, 4, 3));
    bad("1 1, -4 (1) : 2", no_such(false, 1, 4, 3));
    // Beyond the term capacity (3) too: still a wrong index, not a capacity problem.
    bad("4 1, 1 (1) : 2", no_such(true, 1, 4, 3));
    bad("1 1, 1000 (1) : 2", no_such(false, 1, 1000, 3));
    bad(
        "-99999999999 1, 1 (1) : 2",
        no_such(true, 1, 99_999_999_999, 3),
    );
    bad(
        "99999999999999999999 1, 1 (1) : 2",
        FisErrorKind::BadInteger,
    );
    // The engine's checks, on the rule's line.
    let rule_err = |kind: ErrorKind| move |k: FisErrorKind| matches!(k, FisErrorKind::Config(e) if e.kind == kind && e.place == Place::Rule { index: 0 });
    for (new, kind) in [
        ("1 1, 1 (1.5) : 2", ErrorKind::WeightOutOfRange),
        ("1 1, 1 (-0.1) : 2", ErrorKind::WeightOutOfRange),
        ("1 1, 1 (NaN) : 2", ErrorKind::WeightOutOfRange),
        ("1 1, 1 (inf) : 2", ErrorKind::WeightOutOfRange),
        ("1 1, 0 (1) : 2", ErrorKind::NoConsequent),
    ] {
        let t = replace(BASE, rule, new);
        let e = fails(&t);
        assert_eq!(e.line, line_of(&t, new), "{new}: {e}");
        assert!(rule_err(kind)(e.kind), "{new}: {e}");
    }
    // Accepted forms: NOT, don't care, OR, weights, Octave's spacing, no comma, comments.
    for ok in [
        "-1 0, -1 (0.25) : 2",
        "1 1,1(1):1",
        "  1  1 ,  1  ( 1 )  :  1  ",
        "1 1 1 (1) : 1",
        "1 1, 1 (1) : 1 % c",
        "1 1, 1 (0) : 1",
    ] {
        F::parse(&replace(BASE, rule, ok)).unwrap_or_else(|e| panic!("{ok}: {e}"));
    }
    // A Sugeno consequent cannot be negated.
    let t = replace(SUGENO, "2 0, 2 (0.5) : 1", "2 0, -2 (0.5) : 1");
    let e = F::parse(&t).unwrap_err();
    assert_eq!(e.line, line_of(&t, "2 0, -2 (0.5) : 1"), "{e}");
    assert!(
        matches!(e.kind, FisErrorKind::Config(c) if c.kind == ErrorKind::NegatedSugenoConsequent),
        "{e}"
    );
    // A Sugeno input without terms can only be "don't care".
    edit_fails(
        SUGENO,
        "1 0, 1 (1) : 1",
        "1 1, 1 (1) : 1",
        no_such(true, 2, 1, 0),
    );
}

#[test]
fn without_num_rules_too_many_rules_is_a_capacity_error() {
    let mut t = delete(BASE, "NumRules=3");
    for r in ["1 2, 1 (1) : 1", "2 2, 1 (1) : 1"] {
        t.push_str(r);
        t.push('\n');
    }
    // 5 rules, capacity 4: the 5th rule's line.
    fails_at(
        &t,
        FisErrorKind::TooMany {
            what: "rules",
            found: 5,
            capacity: 4,
        },
        "2 2, 1 (1) : 1",
    );
}

#[test]
fn engine_checks_on_the_line_at_fault() {
    let config = |text: &str, at: &str, kind: ErrorKind, place: Place| {
        let e = fails(text);
        assert_eq!(e.line, line_of(text, at), "{e}");
        match e.kind {
            FisErrorKind::Config(c) => assert_eq!((c.kind, c.place), (kind, place), "{e}"),
            other => panic!("expected a configuration error, got {other}"),
        }
    };
    let t = replace(
        BASE,
        "MF2='average':'trimf',[10 15 20]",
        "MF2='average':'trimf',[10 25 20]",
    );
    config(
        &t,
        "MF2='average':'trimf',[10 25 20]",
        ErrorKind::Unordered,
        Place::Output {
            index: 0,
            term: Some(1),
        },
    );
    let t = replace(
        BASE,
        "MF1='rancid':'trapmf',[0 0 1 3]",
        "MF1='rancid':'trapmf',[0 0 NaN 3]",
    );
    config(
        &t,
        "MF1='rancid':'trapmf',[0 0 NaN 3]",
        ErrorKind::NonFinite,
        Place::Input {
            index: 1,
            term: Some(0),
        },
    );
    let t = replace(
        BASE,
        "MF2='good':'gaussmf',[1.5 5]",
        "MF2='good':'gaussmf',[0 5]",
    );
    config(
        &t,
        "MF2='good':'gaussmf',[0 5]",
        ErrorKind::ZeroWidth,
        Place::Input {
            index: 0,
            term: Some(1),
        },
    );
    let t = replace(
        BASE,
        "MF2='good':'gaussmf',[1.5 5]",
        "MF2='good':'gaussmf',[1.5 1e999]",
    );
    config(
        &t,
        "MF2='good':'gaussmf',[1.5 1e999]",
        ErrorKind::NonFinite,
        Place::Input {
            index: 0,
            term: Some(1),
        },
    );
    let t = replace(BASE, "Range=[0 30]", "Range=[30 0]");
    config(
        &t,
        "Range=[30 0]",
        ErrorKind::EmptyRange,
        Place::Output {
            index: 0,
            term: None,
        },
    );
    let t = replace(BASE, "Range=[0 30]", "Range=[0 inf]");
    config(
        &t,
        "Range=[0 inf]",
        ErrorKind::NonFinite,
        Place::Output {
            index: 0,
            term: None,
        },
    );
    // A Mamdani input without terms, on its NumMFs line (the rules do not use it).
    let t = replace(BASE, "NumMFs=2", "NumMFs=0");
    let t = delete(&t, "MF1='rancid':'trapmf',[0 0 1 3]");
    let t = delete(&t, "MF2='delicious':'trapmf',[7 9 10 10]");
    let t = replace(&t, "1 1, 1 (1) : 2", "1 0, 1 (1) : 2");
    let t = replace(&t, "3 2, 3 (1) : 2", "3 0, 3 (1) : 2");
    config(
        &t,
        "NumMFs=0",
        ErrorKind::NoTerms,
        Place::Input {
            index: 1,
            term: None,
        },
    );
    // A singleton Mamdani output cannot have an exact centroid, but may be sampled.
    let t = replace(
        BASE,
        "MF1='cheap':'trimf',[0 5 10]",
        "MF1='cheap':'fuzzydrive_singleton',[5]",
    );
    let f = F::parse(&t).unwrap();
    let e = f.with_defuzz(crate::Defuzz::ExactCentroid).unwrap_err();
    assert_eq!(e.kind, ErrorKind::ZeroArea);
}

#[test]
fn layout_variants() {
    // Sections in another order, CRLF line ends, indentation, comments everywhere, a BOM.
    let mut t = String::from("\u{feff}");
    let rules_at = BASE.find("[Rules]").unwrap();
    let system_end = BASE.find("[Input1]").unwrap();
    t.push_str(&BASE[..system_end]);
    t.push_str(&BASE[rules_at..]);
    t.push_str("% between\n");
    t.push_str(&BASE[system_end..rules_at]);
    let t = t
        .replace('\n', "\r\n")
        .replace("Name=", "  Name = ")
        .replace("[Input1]", "[Input1] % the first");
    let a = F::parse(BASE).unwrap();
    let b = F::parse(&t).unwrap_or_else(|e| panic!("{e}\n{t}"));
    assert_eq!(a, b);
    // Line numbers count CRLF lines and blank lines.
    let t = replace(BASE, "Range=[0 30]", "Range=[0 x]").replace('\n', "\r\n");
    assert_eq!(fails(&t).line, 32);
}

#[test]
fn error_text_names_the_line_and_the_problem() {
    let t = replace(BASE, "AndMethod='min'", "AndMethod='minimum'");
    assert_eq!(
        fails(&t).to_string(),
        "line 9: unknown AndMethod 'minimum' (this reader knows min, prod, einstein_product, hamacher_product, bounded_difference, drastic_product, nilpotent_minimum)"
    );
    let t = replace(BASE, "1 1, 1 (1) : 2", "4 1, 1 (1) : 2");
    assert_eq!(
        fails(&t).to_string(),
        "line 39: rule refers to MF 4 of input 1, which has 3"
    );
    let t = replace(
        BASE,
        "MF2='average':'trimf',[10 15 20]",
        "MF2='average':'trimf',[10 25 20]",
    );
    let s = fails(&t).to_string();
    assert!(
        s.starts_with(
            "line 35: output 1 'tip', term 2 'average': shape parameters are out of order"
        ),
        "{s}"
    );
    let t = replace(BASE, "NumInputs=2", "NumInputs=3");
    assert_eq!(
        fails(&t).to_string(),
        "line 6: 3 inputs: more than this engine's capacity of 2"
    );
}

/// `.fis` as other tools write it: fuzzylite's numbers for indices and counts, its extra
/// keys and empty methods, MATLAB's constant expressions and labels read by position.
#[test]
#[expect(
    clippy::float_cmp,
    reason = "the same system gives exactly the same outputs"
)]
fn files_as_written_in_the_wild() {
    let parse = |t: &str| F::parse(t).unwrap_or_else(|e| panic!("{e}\n{t}"));
    let base = parse(BASE);
    // fuzzylite writes every index, weight and connection as a decimal.
    let mut t = String::from(BASE);
    for (old, new) in [
        ("1 1, 1 (1) : 2", "1.000 1.000 , 1.000 (1.000) : 2.000"),
        ("2 0, 2 (1) : 1", "2.000 0.000 , 2.000 (1.000) : 1"),
        ("NumMFs=2", "NumMFs = 2.000"),
        ("NumInputs=2", "NumInputs = 2"),
    ] {
        t = replace(&t, old, new);
    }
    let f = parse(&t);
    assert_eq!(f.eval(&[3.0, 8.0]), base.eval(&[3.0, 8.0]));
    let rules = |f: &F| f.rules().to_vec();
    assert_eq!(rules(&f), rules(&base));
    // Negated indices as decimals.
    let t = replace(BASE, "2 0, 2 (1) : 1", "-2.0 0, 2 (1) : 1");
    assert_eq!(rules(&parse(&t))[1].antecedent[0], Literal::Not(1));

    // MATLAB's constant expressions.
    for (text, value) in [
        ("pi", core::f64::consts::PI),
        ("-pi/4", -core::f64::consts::FRAC_PI_4),
        ("2*pi", 2.0 * core::f64::consts::PI),
        ("PI/2", core::f64::consts::FRAC_PI_2),
        ("1/4", 0.25),
        ("3*2/4", 1.5),
        ("+0.5e1*2", 10.0),
    ] {
        let t = replace(BASE, "Range=[0 30]", &["Range=[-40 ", text, "]"].concat());
        assert_eq!(parse(&t).output(0).unwrap().1, (-40.0, value), "{text}");
    }
    for bad in ["pi/0", "2*-pi", "pi*", "*pi", "2pi", "pi/x", "--pi", "(pi)"] {
        let new = ["Range=[-40 ", bad, "]"].concat();
        edit_fails(BASE, "Range=[0 30]", &new, FisErrorKind::BadNumber);
    }

    // fuzzylite's extra keys: Enabled on any variable, Default, LockPrevious and LockRange
    // on an output.
    let t = insert_after(BASE, "Name='service'", "Enabled=1");
    let t = insert_after(
        &t,
        "Name='tip'",
        "Enabled=1.000\nDefault=nan\nLockPrevious=0\nLockRange=0",
    );
    let f = parse(&t);
    assert_eq!(f.eval(&[3.0, 8.0]), base.eval(&[3.0, 8.0]));
    let no_fire = |t: &str| match parse(t).engine {
        crate::fis::FisEngine::Mamdani(m) => m.no_fire[0],
        crate::fis::FisEngine::Sugeno(s) => s.no_fire[0],
        #[cfg(feature = "hybrid")]
        crate::fis::FisEngine::Hybrid(h) => h.mamdani().no_fire[0],
    };
    assert_eq!(no_fire(&t), NoFire::Midpoint);
    let t = insert_after(BASE, "Name='tip'", "Default=7.5");
    assert_eq!(no_fire(&t), NoFire::Value(7.5));
    for keys in ["Default=7.5\nLockPrevious=1", "LockPrevious=1\nDefault=7.5"] {
        let t = insert_after(BASE, "Name='tip'", keys);
        assert_eq!(no_fire(&t), NoFire::Hold, "{keys}");
    }
    let t = insert_after(BASE, "Name='tip'", "LockRange=1");
    parse(&t);
    let t = insert_after(SUGENO, "Name='y'", "Default=0.25");
    assert_eq!(no_fire(&t), NoFire::Value(0.25));
    let t = insert_after(SUGENO, "Name='y'", "LockRange=1");
    fails_at(
        &t,
        FisErrorKind::Unsupported(
            "LockRange=1 on a Sugeno output (fuzzylite's lock-range: clamping the output to its range)",
        ),
        "LockRange=1",
    );
    let t = insert_after(BASE, "Name='service'", "Enabled=0");
    fails_at(
        &t,
        FisErrorKind::Unsupported("a disabled variable (Enabled=0)"),
        "Enabled=0",
    );
    let t = insert_after(BASE, "Name='service'", "Enabled=2");
    fails_at(&t, FisErrorKind::Syntax("0 or 1"), "Enabled=2");
    let t = insert_after(BASE, "Name='tip'", "Default=7\nDefault=8");
    fails_at(&t, FisErrorKind::DuplicateKey, "Default=8");
    let t = insert_after(BASE, "Name='tip'", "Default=x");
    fails_at(&t, FisErrorKind::BadNumber, "Default=x");
    let t = insert_after(BASE, "Name='tip'", "Default=-inf");
    fails_at(
        &t,
        FisErrorKind::Syntax("a finite number, or nan for none"),
        "Default=-inf",
    );
    let t = insert_after(BASE, "Name='tip'", "Default=-nan");
    assert_eq!(no_fire(&t), NoFire::Midpoint);
    let t = insert_after(BASE, "Name='tip'", "LockValid=1");
    assert_eq!(no_fire(&t), NoFire::Hold);
    // Only outputs have Default.
    let t = insert_after(BASE, "Name='service'", "Default=1");
    fails_at(&t, FisErrorKind::UnknownKey, "Default=1");

    // An empty method is fine while no rule needs it: the base's AND rule has one
    // antecedent, its first OR rule two.
    let t = replace(BASE, "AndMethod='min'", "AndMethod = ''");
    assert_eq!(parse(&t).eval(&[3.0, 8.0]), base.eval(&[3.0, 8.0]));
    let t = replace(BASE, "OrMethod='max'", "OrMethod=''");
    fails_at(
        &t,
        FisErrorKind::EmptyMethod {
            key: "OrMethod",
            rule: 1,
        },
        "OrMethod=''",
    );
    let t = replace(BASE, "ImpMethod='min'", "ImpMethod=''");
    fails_at(
        &t,
        FisErrorKind::EmptyMethod {
            key: "ImpMethod",
            rule: 1,
        },
        "ImpMethod=''",
    );
    let t = insert_after(BASE, "AndMethod='min'", "AndMethod=''");
    fails_at(&t, FisErrorKind::DuplicateKey, "AndMethod=''");
    let t = replace(BASE, "AndMethod='min'", "AndMethod=''\nAndMethod=''");
    assert_eq!(fails(&t).kind, FisErrorKind::DuplicateKey);
    // Empty, then by name: the second line, before any later error.
    let t = replace(BASE, "AndMethod='min'", "AndMethod=''\nAndMethod='prod'");
    let t = replace(&t, "Range=[0 30]", "Range=[0 x]");
    fails_at(&t, FisErrorKind::DuplicateKey, "AndMethod='prod'");
    // A Sugeno system neither implies nor aggregates.
    let t = replace(SUGENO, "ImpMethod='prod'", "ImpMethod=''");
    let t = replace(&t, "AggMethod='sum'", "AggMethod=''");
    parse(&t);

    // Membership functions by position, with a warning where a label disagrees.
    let t = replace(
        BASE,
        "MF2='delicious':'trapmf',[7 9 10 10]",
        "MF1='delicious':'trapmf',[7 9 10 10]",
    );
    let mut warnings = Vec::new();
    let f = F::parse_with_warnings(&t, |w| warnings.push(w)).unwrap();
    assert_eq!(f.eval(&[3.0, 8.0]), base.eval(&[3.0, 8.0]));
    assert_eq!(
        warnings,
        [FisWarning {
            line: line_of(&t, "MF1='delicious':'trapmf',[7 9 10 10]"),
            kind: FisWarningKind::MfOutOfOrder {
                label: 1,
                position: 2
            }
        }]
    );
    assert_eq!(
        warnings[0].to_string(),
        "line 28: warning: MF1 is membership function 2 of its section; read by position, as MATLAB does, as MF2"
    );
    let mut none = 0;
    F::parse_with_warnings(BASE, |_| none += 1).unwrap();
    assert_eq!(none, 0);

    // Octave's Einstein operators, as AND and OR; written back by name.
    let t = replace(BASE, "AndMethod='min'", "AndMethod='einstein_product'");
    let t = replace(&t, "OrMethod='max'", "OrMethod='einstein_sum'");
    let f = parse(&t);
    let text = f.to_string();
    assert!(
        text.contains("AndMethod='einstein_product'") && text.contains("OrMethod='einstein_sum'")
    );
    assert_eq!(F::parse(&text).unwrap(), f);
    // Rule 1 is `service poor OR food rancid` (OR of 2 antecedents): its strength is the
    // Einstein sum of the two degrees, so the output differs from max's.
    assert_ne!(f.eval(&[1.0, 2.0]), base.eval(&[1.0, 2.0]));
    edit_fails(
        BASE,
        "ImpMethod='min'",
        "ImpMethod='yager'",
        FisErrorKind::UnknownMethod {
            key: "ImpMethod",
            name: Name::new("yager"),
        },
    );

    // fuzzylite's rampmf and rectmf are fuzzy-core's shoulders and rectangle.
    let mf = |new: &str| {
        let t = replace(BASE, "MF1='cheap':'trimf',[0 5 10]", new);
        parse(&t).mamdani_outputs()[0].terms()[0].mf
    };
    assert_eq!(
        mf("MF1='cheap':'rampmf',[0 10]"),
        Mf::right_shoulder(0.0, 10.0)
    );
    assert_eq!(
        mf("MF1='cheap':'rampmf',[10 0 1]"),
        Mf::left_shoulder(0.0, 10.0)
    );
    assert_eq!(mf("MF1='cheap':'rectmf',[0 10]"), Mf::rectangle(0.0, 10.0));
    for (new, kind) in [
        (
            "MF1='cheap':'rampmf',[5 5]",
            FisErrorKind::Unsupported("rampmf with start = end (0 everywhere in fuzzylite)"),
        ),
        (
            "MF1='cheap':'rectmf',[0 10 0.5]",
            FisErrorKind::Unsupported("a term height other than 1 (fuzzylite's third parameter)"),
        ),
        (
            "MF1='cheap':'rampmf',[0]",
            FisErrorKind::ParamCount {
                expected: 2,
                found: 1,
            },
        ),
        ("MF1='cheap':'rectmf',[10 0]", FisErrorKind::BadNumber),
    ] {
        let e = fails(&replace(BASE, "MF1='cheap':'trimf',[0 5 10]", new));
        if !matches!(kind, FisErrorKind::BadNumber) {
            assert_eq!(e.kind, kind, "{new}");
        } else {
            // An inverted rectangle is the engine's error, on the line.
            assert!(matches!(e.kind, FisErrorKind::Config(_)), "{new}: {e}");
        }
    }
}
