//! Property tests of the `.fis` and FLL readers and writers.
//!
//! * Arbitrary text, and text made of `.fis`-like tokens and lines, never makes the parser
//!   panic: it gives an engine or an error on a line of the text.
//! * Mutations of valid files (the CLI's fixtures, MATLAB's conformance engines when
//!   `../shared/conformance/matlab` is beside the checkout, and files written here): lines
//!   deleted, duplicated or swapped, numbers replaced (by other numbers, NaN, ±inf, huge and
//!   tiny values), characters deleted or inserted, the text truncated. No panic; whatever
//!   parses writes back to the same engine, in `f64` and in `f32`, and gives finite outputs
//!   in its input ranges, within the output ranges for Mamdani systems (Sugeno outputs are
//!   not limited to their ranges, as in MATLAB).
//! * Random valid engines built in Rust, written with the writer, read back equal; read as
//!   `f32`, written and read again, equal; their Mamdani outputs within the output ranges.
//! * The same for FLL: arbitrary text, FLL-like lines and mutations of FLL files (the seeds
//!   above written as FLL) never make the FLL reader panic; whatever reads, and every engine
//!   above, written as FLL reads back, writes the same text and evaluates bit for bit the same.
#![cfg(feature = "libm")]

use std::path::Path;
use std::sync::OnceLock;

use fuzzy_core::fis::{Fis, FisEngine, FisError, FisMamdani, FisReal, FisSugeno};
use fuzzy_core::{
    AggMethod, AndMethod, AndOr, Connective, Crisp, ImpMethod, Literal, Mf, MfKind, Name, Ops,
    Options, OrMethod, Rule, SugenoMethod, SugenoOptions, SugenoOutput, SugenoTerm, Term, Variable,
};
use proptest::prelude::*;
use proptest::sample::Index;

/// Large enough for every seed file (the conformance engines go up to 7 inputs, 49 terms and
/// 49 rules).
type Big = Fis<f64, 8, 2, 49, 49>;
/// Small capacities, so that "too many" is often hit.
type SmallF32 = Fis<f32, 1, 1, 2, 2>;

/// The error's line is one of the text's lines (line 1 for an empty text).
fn line_in_text(e: &FisError, text: &str) -> bool {
    e.line >= 1 && e.line <= text.lines().count().max(1)
}

fn written<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    f: &Fis<T, NI, NO, NT, NR>,
) -> String {
    let mut s = String::new();
    fuzzy_core::fis::write(f, &mut s).expect("a parsed engine can be written");
    s
}

/// Every number in `text` is at most 1e100 in magnitude. Beyond that a finite output is not
/// guaranteed by the maths (a `linear` coefficient of 1e308 overflows), nor, for ranges whose
/// width or midpoint overflows, by the engine (see `huge_output_range`).
fn moderate_numbers(text: &str) -> bool {
    numbers(text)
        .iter()
        .all(|&(s, e)| text[s..e].parse::<f64>().map_or(true, |x| x.abs() <= 1e100))
}

/// A Mamdani system's outputs `y` are within their output ranges (a Sugeno system's need not
/// be).
fn in_output_ranges<
    T: FisReal,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
>(
    f: &Fis<T, NI, NO, NT, NR>,
    y: &[T; NO],
) -> bool {
    !f.is_mamdani()
        || y.iter().enumerate().take(f.n_outputs()).all(|(o, v)| {
            f.output(o)
                .is_some_and(|(_, (lo, hi))| *v >= lo && *v <= hi)
        })
}

/// `f` written as FLL reads back, writes the same FLL text again, and evaluates exactly as
/// `f` at the corners, the middle and mixed points of its input ranges, once `f` fires rules
/// as fuzzylite does (as FLL reads: `FUZZYLITE_FIRING_FLOOR`).
fn check_fll_round_trip<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    f: &Fis<f64, NI, NO, NT, NR>,
) -> Result<(), TestCaseError> {
    let text = f.fll().to_string();
    let f = &f
        .with_firing_floor(Some(fuzzy_core::fis::FUZZYLITE_FIRING_FLOOR))
        .map_err(|e| TestCaseError::fail(format!("{e}")))?;
    let g = Fis::<f64, NI, NO, NT, NR>::parse_fll(&text)
        .map_err(|e| TestCaseError::fail(format!("FLL does not read back: {e}\n{text}")))?;
    prop_assert_eq!(g.fll().to_string(), text.as_str());
    for k in 0..7u32 {
        let x = probe(f, k);
        let (a, b) = (f.eval(&x), g.eval(&x));
        prop_assert!(
            a.iter().zip(&b).all(|(p, q)| p.to_bits() == q.to_bits()),
            "{a:?} != {b:?} at {x:?}\n{text}"
        );
    }
    Ok(())
}

/// Probe point `k` of `f`'s input ranges: fractions 0, 1, 1/2, then mixed ones per input.
fn probe<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    f: &Fis<f64, NI, NO, NT, NR>,
    k: u32,
) -> [f64; NI] {
    let mut x = [0.0; NI];
    for (i, (slot, v)) in x.iter_mut().zip(f.inputs()).enumerate() {
        let (lo, hi) = v.range();
        let t = match k {
            0 => 0.0,
            1 => 1.0,
            2 => 0.5,
            _ => f64::from((k * 7 + i as u32 * 3) % 11) / 10.0,
        };
        *slot = lo + (hi - lo) * t;
    }
    x
}

/// Whatever parses as `f32`: write → parse gives the same engine.
fn check_f32_round_trip<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    text: &str,
) -> Result<(), TestCaseError> {
    if let Ok(f) = Fis::<f32, NI, NO, NT, NR>::parse(text) {
        let again = written(&f);
        let g = Fis::<f32, NI, NO, NT, NR>::parse(&again);
        prop_assert_eq!(
            g.as_ref().ok(),
            Some(&f),
            "f32: {:?}\n{}",
            g.as_ref().err(),
            again
        );
    }
    Ok(())
}

/// Whatever parses: write → parse gives the same engine (in `f64` and `f32`), and the outputs
/// at the corners, the middle and a few other points of the input ranges are within the
/// output ranges (Mamdani) and, if the file's numbers are moderate, finite.
fn check_parsed<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    text: &str,
) -> Result<(), TestCaseError> {
    check_f32_round_trip::<NI, NO, NT, NR>(text)?;
    match Fis::<f64, NI, NO, NT, NR>::parse(text) {
        Err(e) => prop_assert!(line_in_text(&e, text), "{e} outside the text:\n{text}"),
        Ok(f) => {
            let again = written(&f);
            let g = Fis::<f64, NI, NO, NT, NR>::parse(&again);
            prop_assert_eq!(
                g.as_ref().ok(),
                Some(&f),
                "{:?}\n{}",
                g.as_ref().err(),
                again
            );
            check_fll_round_trip(&f)?;
            let n_in = f.inputs().len();
            let moderate = moderate_numbers(text);
            for k in 0..7u32 {
                let x = probe(&f, k);
                let y = f.eval(&x);
                prop_assert!(
                    !moderate || y.iter().take(f.n_outputs()).all(|v| v.is_finite()),
                    "outputs {:?} at {:?}\n{}",
                    y,
                    &x[..n_in],
                    text
                );
                prop_assert!(
                    in_output_ranges(&f, &y),
                    "outputs {:?} outside the ranges at {:?}\n{}",
                    y,
                    &x[..n_in],
                    text
                );
            }
        }
    }
    Ok(())
}

/// Parsing into several capacities and both number types neither panics nor puts an error
/// outside the text; what parses is checked with [`check_parsed`].
fn parse_everywhere(text: &str) -> Result<(), TestCaseError> {
    check_parsed::<8, 2, 49, 49>(text)?;
    check_parsed::<2, 2, 3, 4>(text)?;
    if let Err(e) = SmallF32::parse(text) {
        prop_assert!(line_in_text(&e, text), "{e} outside the text:\n{text}");
    }
    if let Err(e) = Fis::<f32, 8, 2, 49, 49>::parse(text) {
        prop_assert!(line_in_text(&e, text), "{e} outside the text:\n{text}");
    }
    parse_fll_everywhere(text)
}

/// The FLL reader on `text`, as [`parse_everywhere`]: no panic, an error on a line of the
/// text, and what reads round-trips ([`check_fll_round_trip`]) with finite outputs, within
/// the output ranges for Mamdani.
fn parse_fll_everywhere(text: &str) -> Result<(), TestCaseError> {
    fn one<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
        text: &str,
    ) -> Result<(), TestCaseError> {
        match Fis::<f64, NI, NO, NT, NR>::parse_fll(text) {
            Err(e) => prop_assert!(line_in_text(&e, text), "{e} outside the text:\n{text}"),
            Ok(f) => {
                check_fll_round_trip(&f)?;
                for k in 0..7u32 {
                    let x = probe(&f, k);
                    let y = f.eval(&x);
                    prop_assert!(!moderate_numbers(text) || y.iter().all(|v| v.is_finite()));
                    prop_assert!(in_output_ranges(&f, &y), "{y:?} at {x:?}\n{text}");
                }
            }
        }
        Ok(())
    }
    one::<8, 2, 49, 49>(text)?;
    one::<2, 2, 3, 4>(text)?;
    if let Err(e) = Fis::<f32, 1, 1, 2, 2>::parse_fll(text) {
        prop_assert!(line_in_text(&e, text), "{e} outside the text:\n{text}");
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// (a) Arbitrary text and .fis-like token soup.

fn token() -> impl Strategy<Value = String> {
    let fixed = prop::sample::select(vec![
        "[System]",
        "[Input1]",
        "[Input2]",
        "[Input3]",
        "[Output1]",
        "[Output2]",
        "[Rules]",
        "[Input0]",
        "[Foo]",
        "Name",
        "Type",
        "Version",
        "NumInputs",
        "NumOutputs",
        "NumRules",
        "AndMethod",
        "OrMethod",
        "ImpMethod",
        "AggMethod",
        "DefuzzMethod",
        "Range",
        "NumMFs",
        "MF1",
        "MF2",
        "MF3",
        "MF0",
        "MF99",
        "=",
        "'",
        "''",
        "\"",
        "[",
        "]",
        "(",
        ")",
        ",",
        ":",
        ";",
        "\n",
        "\r\n",
        " ",
        "\t",
        "%",
        "#",
        "-",
        "'mamdani'",
        "'sugeno'",
        "'min'",
        "'max'",
        "'prod'",
        "'probor'",
        "'sum'",
        "'centroid'",
        "'wtaver'",
        "'trimf'",
        "'gaussmf'",
        "'constant'",
        "'linear'",
        "'fuzzydrive_singleton'",
        "'x'",
        "0",
        "1",
        "2",
        "-1",
        "0.5",
        "1e3",
        "NaN",
        "inf",
        "-inf",
        "1e999",
        "\u{feff}",
        "é",
        "\0",
    ]);
    prop_oneof![
        6 => fixed.prop_map(String::from),
        1 => any::<f64>().prop_map(|x| x.to_string()),
        1 => any::<i64>().prop_map(|x| x.to_string()),
        1 => "\\PC{0,4}",
    ]
}

fn soup_number() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => (-3i32..12).prop_map(|n| n.to_string()),
        2 => (-10.0f64..10.0).prop_map(|x| format!("{x}")),
        1 => prop::sample::select(vec!["NaN", "inf", "-1e308", "1e-320", "x", ""]).prop_map(String::from),
    ]
}

fn soup_numbers(n: std::ops::Range<usize>) -> impl Strategy<Value = String> {
    prop::collection::vec(soup_number(), n).prop_map(|v| v.join(" "))
}

/// A line of an `[InputN]`/`[OutputN]` section, right or wrong.
fn variable_line() -> impl Strategy<Value = String> {
    let mut types: Vec<&str> = MfKind::ALL.map(MfKind::matlab_name).to_vec();
    types.extend(["constant", "linear", "nope"]);
    let mf_type = prop::sample::select(types);
    prop_oneof![
        1 => Just("Name='v'".to_owned()),
        2 => soup_numbers(0..4).prop_map(|n| format!("Range=[{n}]")),
        2 => soup_number().prop_map(|n| format!("NumMFs={n}")),
        6 => (0u8..5, mf_type, soup_numbers(0..6)).prop_map(|(k, t, n)| format!("MF{k}='m':'{t}',[{n}]")),
        1 => "\\PC{0,12}",
    ]
}

/// A rule line, right or wrong.
fn rule_line() -> impl Strategy<Value = String> {
    prop_oneof![
        8 => (soup_numbers(0..4), soup_numbers(0..3), soup_number(), soup_number())
            .prop_map(|(a, c, w, k)| format!("{a}, {c} ({w}) : {k}")),
        1 => (soup_numbers(0..6), soup_number()).prop_map(|(a, k)| format!("{a} (1) : {k}")),
        1 => "\\PC{0,12}",
    ]
}

/// A section: a header and lines of its kind.
fn section_block() -> impl Strategy<Value = String> {
    let header = prop::sample::select(vec![
        "[Input1]",
        "[Input2]",
        "[Input3]",
        "[Output1]",
        "[Output2]",
        "[Output0]",
    ]);
    prop_oneof![
        4 => (header, prop::collection::vec(variable_line(), 0..8)).prop_map(|(h, l)| [h.to_owned(), l.join("\n")].join("\n")),
        1 => prop::collection::vec(rule_line(), 0..6).prop_map(|l| ["[Rules]".to_owned(), l.join("\n")].join("\n")),
        1 => Just("[System]".to_owned()),
    ]
}

/// Any line that could be in a `.fis` file.
fn fis_line() -> impl Strategy<Value = String> {
    let key = prop::sample::select(vec![
        "NumInputs",
        "NumOutputs",
        "NumRules",
        "NumMFs",
        "Version",
    ]);
    let method = prop::sample::select(vec![
        "Type='mamdani'",
        "Type='sugeno'",
        "AndMethod='min'",
        "AndMethod='prod'",
        "OrMethod='max'",
        "OrMethod='probor'",
        "ImpMethod='min'",
        "AggMethod='max'",
        "AggMethod='sum'",
        "DefuzzMethod='centroid'",
        "DefuzzMethod='bisector'",
        "DefuzzMethod='wtaver'",
        "Name='n'",
    ]);
    let section = prop::sample::select(vec![
        "[System]",
        "[Input1]",
        "[Input2]",
        "[Output1]",
        "[Output2]",
        "[Rules]",
    ]);
    prop_oneof![
        2 => section.prop_map(String::from),
        2 => method.prop_map(String::from),
        2 => (key, soup_number()).prop_map(|(k, n)| format!("{k}={n}")),
        4 => variable_line(),
        4 => rule_line(),
        1 => Just(String::new()),
    ]
}

proptest! {
    #[test]
    fn arbitrary_text_never_panics(text in any::<String>()) {
        parse_everywhere(&text)?;
    }

    #[test]
    fn token_soup_never_panics(tokens in prop::collection::vec(token(), 0..80)) {
        parse_everywhere(&tokens.concat())?;
    }

    #[test]
    fn line_soup_never_panics(lines in prop::collection::vec(fis_line(), 0..40)) {
        parse_everywhere(&["[System]".to_owned(), lines.join("\n")].join("\n"))?;
    }

    /// A [System] section and plausible sections: the parser gets past the header.
    #[test]
    fn fis_shaped_soup_never_panics(
        n in (1usize..3, 1usize..3, 1usize..4),
        mamdani in any::<bool>(),
        body in prop::collection::vec(section_block(), 0..6),
    ) {
        let (n_in, n_out, n_rules) = n;
        let ty = if mamdani { "mamdani" } else { "sugeno" };
        let defuzz = if mamdani { "centroid" } else { "wtaver" };
        let text = format!(
            "[System]\nName='soup'\nType='{ty}'\nNumInputs={n_in}\nNumOutputs={n_out}\nNumRules={n_rules}\n\
             AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='{defuzz}'\n{}",
            body.join("\n")
        );
        parse_everywhere(&text)?;
    }
}

// ---------------------------------------------------------------------------------------
// (b) Mutations of valid files.

/// The seed files: the CLI's fixtures, MATLAB's conformance engines if present, and a few
/// written here (every shape, Sugeno with linear outputs, a one-input system).
fn seeds() -> &'static [String] {
    static SEEDS: OnceLock<Vec<String>> = OnceLock::new();
    SEEDS.get_or_init(|| {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut files = Vec::new();
        for dir in [
            root.join("../cli/tests/fixtures"),
            root.join("../../shared/conformance/matlab"),
        ] {
            let Ok(entries) = std::fs::read_dir(&dir) else {
                println!("mutation seeds: {} not found, skipped", dir.display());
                continue;
            };
            let mut paths: Vec<_> = entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "fis"))
                .collect();
            paths.sort();
            for p in paths {
                files.push(
                    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display())),
                );
            }
        }
        files.extend(GENERATED.iter().map(|s| (*s).to_owned()));
        for f in &files {
            Big::parse(f).unwrap_or_else(|e| panic!("seed does not parse: {e}\n{f}"));
        }
        files
    })
}

const GENERATED: [&str; 3] = [
    "[System]\nName='shapes'\nType='mamdani'\nNumInputs=2\nNumOutputs=1\nNumRules=4\n\
     AndMethod='prod'\nOrMethod='probor'\nImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='mom'\n\n\
     [Input1]\nName='a'\nRange=[-1 1]\nNumMFs=4\nMF1='t':'trimf',[-1 -0.5 0]\n\
     MF2='g2':'gauss2mf',[0.1 -0.2 0.2 0.2]\nMF3='b':'gbellmf',[0.25 2.5 0.5]\nMF4='p':'pimf',[0 0.2 0.4 0.9]\n\n\
     [Input2]\nName='b'\nRange=[0 10]\nNumMFs=3\nMF1='s':'smf',[2 8]\nMF2='z':'zmf',[2 8]\n\
     MF3='ds':'dsigmf',[5 2 5 7]\n\n\
     [Output1]\nName='u'\nRange=[-5 5]\nNumMFs=3\nMF1='l':'fuzzydrive_leftshoulder',[-4 0]\n\
     MF2='r':'fuzzydrive_rectangle',[-1 1]\nMF3='one':'fuzzydrive_singleton',[2.5]\n\n\
     [Rules]\n1 1, 1 (1) : 1\n-2 0, -2 (0.5) : 1\n3 -3, 3 (0.25) : 2\n4 2, 2 (0.1) : 2\n",
    "[System]\nName='linear'\nType='sugeno'\nNumInputs=2\nNumOutputs=2\nNumRules=3\n\
     AndMethod='prod'\nOrMethod='max'\nImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtaver'\n\n\
     [Input1]\nName='x'\nRange=[0 1]\nNumMFs=2\nMF1='lo':'trapmf',[0 0 0.3 0.7]\nMF2='hi':'psigmf',[20 0.4 -20 1.2]\n\n\
     [Input2]\nName='y'\nRange=[-3 3]\nNumMFs=1\nMF1='mid':'gaussmf',[1 0]\n\n\
     [Output1]\nName='u'\nRange=[-10 10]\nNumMFs=2\nMF1='c':'constant',[1.25]\nMF2='l':'linear',[2 -1 0.5]\n\n\
     [Output2]\nName='v'\nRange=[0 0]\nNumMFs=1\nMF1='k':'constant',[0]\n\n\
     [Rules]\n1 1, 1 1 (1) : 1\n2 -1, 2 0 (0.75) : 1\n-1 0, 2 1 (1) : 2\n",
    "[System]\nName='one'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=2\n\
     AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='centroid'\n\
     [Input1]\nName='e'\nRange=[-1 1]\nNumMFs=2\nMF1='n':'trimf',[-1 -1 1]\nMF2='p':'trimf',[-1 1 1]\n\
     [Output1]\nName='u'\nRange=[0 1]\nNumMFs=2\nMF1='lo':'trimf',[0 0 1]\nMF2='hi':'trimf',[0 1 1]\n\
     [Rules]\n1, 1 (1) : 1\n2, 2 (1) : 1\n",
];

#[derive(Clone, Debug)]
enum Mutation {
    DeleteLine(Index),
    DuplicateLine(Index),
    SwapLines(Index, Index),
    ReplaceNumber(Index, String),
    DeleteChar(Index),
    InsertChar(Index, char),
    Truncate(Index),
}

fn replacement_number() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => (-100i32..100).prop_map(|n| n.to_string()),
        3 => (-100.0f64..100.0).prop_map(|x| x.to_string()),
        1 => any::<f64>().prop_map(|x| format!("{x:e}")),
        2 => prop::sample::select(vec![
            "NaN", "nan", "inf", "-inf", "Inf", "1e308", "-1e308", "1.7976931348623157e308", "1e309",
            "1e-308", "5e-324", "0", "-0", "1e15", "-1e15", "1e38", "3.5e38", "99999999999999999999",
            "", "1.2.3", "--1", "0x10",
        ])
        .prop_map(String::from),
    ]
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let ch = prop_oneof![
        3 => prop::sample::select(vec![
            '[', ']', '\'', '"', '=', ',', ':', '(', ')', '%', '#', '-', '.', 'e', '0', '1', '9', ' ', '\n',
            '\t', '\r',
        ]),
        1 => any::<char>(),
    ];
    prop_oneof![
        2 => any::<Index>().prop_map(Mutation::DeleteLine),
        2 => any::<Index>().prop_map(Mutation::DuplicateLine),
        2 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
        4 => (any::<Index>(), replacement_number()).prop_map(|(i, n)| Mutation::ReplaceNumber(i, n)),
        2 => any::<Index>().prop_map(Mutation::DeleteChar),
        2 => (any::<Index>(), ch).prop_map(|(i, c)| Mutation::InsertChar(i, c)),
        1 => any::<Index>().prop_map(Mutation::Truncate),
    ]
}

/// Byte ranges of the numbers in `text`: runs of `0-9 . e E + -` with a digit in them.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = None;
    let numeric = |c: char| c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '+' | '-');
    for (i, c) in text
        .char_indices()
        .chain(std::iter::once((text.len(), ' ')))
    {
        match (start, numeric(c)) {
            (None, true) => start = Some(i),
            (Some(s), false) => {
                if text[s..i].bytes().any(|b| b.is_ascii_digit()) {
                    out.push((s, i));
                }
                start = None;
            }
            _ => {}
        }
    }
    out
}

fn apply(text: &str, m: &Mutation) -> String {
    let mut lines: Vec<&str> = text.lines().collect();
    let join = |lines: &[&str]| lines.iter().flat_map(|l| [*l, "\n"]).collect::<String>();
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    match m {
        Mutation::DeleteLine(i) if !lines.is_empty() => {
            lines.remove(i.index(lines.len()));
            join(&lines)
        }
        Mutation::DuplicateLine(i) if !lines.is_empty() => {
            let k = i.index(lines.len());
            lines.insert(k, lines[k]);
            join(&lines)
        }
        Mutation::SwapLines(a, b) if !lines.is_empty() => {
            let n = lines.len();
            lines.swap(a.index(n), b.index(n));
            join(&lines)
        }
        Mutation::ReplaceNumber(i, new) => {
            let nums = numbers(text);
            if nums.is_empty() {
                return text.to_owned();
            }
            let (s, e) = nums[i.index(nums.len())];
            [&text[..s], new.as_str(), &text[e..]].concat()
        }
        Mutation::DeleteChar(i) if !chars.is_empty() => {
            let (at, c) = chars[i.index(chars.len())];
            [&text[..at], &text[at + c.len_utf8()..]].concat()
        }
        Mutation::InsertChar(i, c) => {
            let at = if chars.is_empty() {
                0
            } else {
                chars[i.index(chars.len())].0
            };
            let mut s = text.to_owned();
            s.insert(at, *c);
            s
        }
        Mutation::Truncate(i) => {
            let mut at = i.index(text.len() + 1);
            while !text.is_char_boundary(at) {
                at -= 1;
            }
            text[..at].to_owned()
        }
        _ => text.to_owned(),
    }
}

proptest! {
    #[test]
    fn mutated_files_never_panic_and_round_trip(
        seed in any::<Index>(),
        mutations in prop::collection::vec(mutation(), 1..5),
    ) {
        let seeds = seeds();
        let mut text = seeds[seed.index(seeds.len())].clone();
        for m in &mutations {
            text = apply(&text, m);
        }
        parse_everywhere(&text)?;
    }

    /// One number replaced: most such files still parse, so the round trip and the outputs
    /// are checked often.
    #[test]
    fn one_number_replaced(seed in any::<Index>(), at in any::<Index>(), new in replacement_number()) {
        let seeds = seeds();
        let text = apply(&seeds[seed.index(seeds.len())], &Mutation::ReplaceNumber(at, new));
        parse_everywhere(&text)?;
    }
}

/// The seeds written as FLL, and the FLL fixture.
fn fll_seeds() -> &'static [String] {
    static SEEDS: OnceLock<Vec<String>> = OnceLock::new();
    SEEDS.get_or_init(|| {
        let mut files: Vec<String> = seeds()
            .iter()
            .map(|t| Big::parse(t).unwrap().fll().to_string())
            .collect();
        files.push(include_str!("../src/fis/testdata/tipper.fll").to_owned());
        for f in &files {
            Big::parse_fll(f).unwrap_or_else(|e| panic!("FLL seed does not parse: {e}\n{f}"));
        }
        files
    })
}

/// A line of FLL: the keys and values fuzzylite writes, some wrong.
fn fll_line() -> impl Strategy<Value = String> {
    let word = prop::sample::select(vec![
        "x", "y", "u", "lo", "hi", "is", "not", "any", "and", "or", "then", "with", "very", "if",
    ]);
    let term = prop::sample::select(
        MfKind::ALL
            .map(MfKind::fll_name)
            .into_iter()
            .chain(["Constant", "Linear", "Discrete", "Blob"])
            .collect::<Vec<_>>(),
    );
    prop_oneof![
        (
            prop::sample::select(vec![
                "InputVariable",
                "OutputVariable",
                "RuleBlock",
                "Engine"
            ]),
            word.clone()
        )
            .prop_map(|(k, w)| format!("{k}: {w}")),
        soup_numbers(0..4).prop_map(|n| format!("  range: {n}")),
        (word.clone(), term, soup_numbers(0..6))
            .prop_map(|(w, t, n)| format!("  term: {w} {t} {n}")),
        prop::collection::vec(word, 1..12).prop_map(|w| format!("  rule: {}", w.join(" "))),
        prop::sample::select(vec![
            "  aggregation: Maximum",
            "  aggregation: none",
            "  defuzzifier: Centroid 50",
            "  defuzzifier: WeightedAverage",
            "  conjunction: Minimum",
            "  disjunction: none",
            "  implication: AlgebraicProduct",
            "  lock-range: true",
            "  default: 1",
            "  lock-previous: true",
            "  enabled: false",
            "  activation: General",
            "# comment",
        ])
        .prop_map(str::to_owned),
    ]
}

proptest! {
    #[test]
    fn mutated_fll_files_never_panic_and_round_trip(
        seed in any::<Index>(),
        mutations in prop::collection::vec(mutation(), 1..5),
    ) {
        let seeds = fll_seeds();
        let mut text = seeds[seed.index(seeds.len())].clone();
        for m in &mutations {
            text = apply(&text, m);
        }
        parse_fll_everywhere(&text)?;
    }

    #[test]
    fn fll_number_replaced(seed in any::<Index>(), at in any::<Index>(), new in replacement_number()) {
        let seeds = fll_seeds();
        let text = apply(&seeds[seed.index(seeds.len())], &Mutation::ReplaceNumber(at, new));
        parse_fll_everywhere(&text)?;
    }

    #[test]
    fn fll_line_soup_never_panics(lines in prop::collection::vec(fll_line(), 0..40)) {
        parse_fll_everywhere(&lines.join("\n"))?;
    }
}

#[test]
fn seeds_round_trip() {
    type Big32 = Fis<f32, 8, 2, 49, 49>;
    for text in seeds() {
        let f = Big::parse(text).unwrap();
        assert_eq!(Big::parse(&written(&f)).unwrap(), f);
        // Every seed reads as `f32` too, and round-trips there.
        let g = Big32::parse(text).unwrap_or_else(|e| panic!("f32: {e}\n{text}"));
        assert_eq!(Big32::parse(&written(&g)).unwrap(), g);
    }
}

// ---------------------------------------------------------------------------------------
// (c) Random valid engines, built in Rust, written and read back.

/// A finite number of any magnitude now and then, else one in `[lo, hi]`.
fn in_range(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => (0.0f64..=1.0).prop_map(move |t| lo + (hi - lo) * t),
        1 => prop::sample::select(vec![lo, hi, (lo + hi) / 2.0]),
    ]
}

fn sorted(lo: f64, hi: f64, n: usize) -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(in_range(lo, hi), n).prop_map(|mut v| {
        v.sort_by(f64::total_cmp);
        v
    })
}

/// A valid shape of any kind over `[lo, hi]`.
fn shape(lo: f64, hi: f64) -> impl Strategy<Value = Mf<f64>> {
    let w = hi - lo;
    let p = move || in_range(lo, hi);
    let width = move || prop_oneof![(0.01 * w)..w, (-w)..(-0.01 * w)];
    let slope = move || (-50.0 / w)..(50.0 / w);
    prop_oneof![
        sorted(lo, hi, 3).prop_map(|v| Mf::triangle(v[0], v[1], v[2])),
        sorted(lo, hi, 4).prop_map(|v| Mf::trapezoid(v[0], v[1], v[2], v[3])),
        sorted(lo, hi, 2).prop_map(|v| Mf::left_shoulder(v[0], v[1])),
        sorted(lo, hi, 2).prop_map(|v| Mf::right_shoulder(v[0], v[1])),
        sorted(lo, hi, 2).prop_map(|v| Mf::rectangle(v[0], v[1])),
        p().prop_map(Mf::singleton),
        (width(), p()).prop_map(|(s, c)| Mf::gauss(s, c)),
        (width(), p(), width(), p()).prop_map(|(s1, c1, s2, c2)| Mf::gauss2(s1, c1, s2, c2)),
        (width(), 0.1f64..5.0, p()).prop_map(|(a, b, c)| Mf::bell(a, b, c)),
        (slope(), p()).prop_map(|(a, c)| Mf::sigmoid(a, c)),
        (slope(), p(), slope(), p()).prop_map(|(a, b, c, d)| Mf::diff_sigmoid(a, b, c, d)),
        (slope(), p(), slope(), p()).prop_map(|(a, b, c, d)| Mf::prod_sigmoid(a, b, c, d)),
        sorted(lo, hi, 4).prop_map(|v| Mf::pi(v[0], v[1], v[2], v[3])),
        (p(), p()).prop_map(|(a, b)| Mf::s(a, b)),
        (p(), p()).prop_map(|(a, b)| Mf::z(a, b)),
    ]
}

/// A name of at most 32 bytes, with quotes, comment characters and non-ASCII letters.
fn name() -> impl Strategy<Value = String> {
    prop_oneof!["[ -~]{0,32}", "[a-zé∆ ']{0,10}"]
}

fn range() -> impl Strategy<Value = (f64, f64)> {
    (
        -1000.0f64..1000.0,
        prop_oneof![0.001f64..1.0, 1.0f64..2000.0],
    )
        .prop_map(|(lo, w)| (lo, lo + w))
}

#[derive(Clone, Debug)]
struct VarSpec {
    name: String,
    lo: f64,
    hi: f64,
    terms: Vec<(String, Mf<f64>)>,
}

fn var_spec(min_terms: usize) -> impl Strategy<Value = VarSpec> {
    (name(), range()).prop_flat_map(move |(name, (lo, hi))| {
        prop::collection::vec((name_short(), shape(lo, hi)), min_terms..=4).prop_map(move |terms| {
            VarSpec {
                name: name.clone(),
                lo,
                hi,
                terms,
            }
        })
    })
}

fn name_short() -> impl Strategy<Value = String> {
    "[A-Za-z0-9_ '%#=:]{0,12}"
}

fn variable(v: &VarSpec) -> Variable<f64, 4> {
    let terms: Vec<Term<f64>> = v.terms.iter().map(|(n, mf)| Term::new(n, *mf)).collect();
    Variable::with_terms(&v.name, v.lo, v.hi, &terms)
}

#[derive(Clone, Debug)]
enum OutSpec {
    Mamdani(VarSpec),
    Sugeno {
        name: String,
        lo: f64,
        hi: f64,
        terms: Vec<(String, Crisp<f64, 3>)>,
    },
}

fn crisp() -> impl Strategy<Value = Crisp<f64, 3>> {
    let c = || prop_oneof![4 => -100.0f64..100.0, 1 => any::<f64>().prop_filter("finite", |x| x.is_finite())];
    prop_oneof![
        c().prop_map(Crisp::Constant),
        ([c(), c(), c()], c()).prop_map(|(coeffs, offset)| Crisp::Linear { coeffs, offset }),
    ]
}

fn sugeno_out() -> impl Strategy<Value = OutSpec> {
    (
        name(),
        -100.0f64..100.0,
        prop_oneof![Just(0.0), 0.0f64..100.0],
        prop::collection::vec((name_short(), crisp()), 1..=4),
    )
        .prop_map(|(name, lo, w, terms)| OutSpec::Sugeno {
            name,
            lo,
            hi: lo + w,
            terms,
        })
}

/// Per input and per output a literal code (0 any, 1 is, 2 not) and a term choice; OR (else
/// AND); the weight.
type RuleSpec = (Vec<(u8, Index)>, Vec<(u8, Index)>, bool, f64);

#[derive(Clone, Debug)]
struct EngineSpec {
    name: String,
    inputs: Vec<VarSpec>,
    outputs: Vec<OutSpec>,
    rules: Vec<RuleSpec>,
    methods: (u8, u8, u8, u8, u8),
}

fn engine_spec(n_in: usize, n_out: usize, n_rules: usize) -> impl Strategy<Value = EngineSpec> {
    let weight = prop_oneof![Just(1.0), Just(0.0), 0.0f64..=1.0];
    // Code 3, with the feature `hedges`: a hedged term.
    let codes = if cfg!(feature = "hedges") { 4 } else { 3 };
    let lits = move |n: usize| prop::collection::vec((0u8..codes, any::<Index>()), n);
    let rules = prop::collection::vec((lits(n_in), lits(n_out), any::<bool>(), weight), n_rules);
    let methods = (0u8..2, 0u8..3, 0u8..2, 0u8..3, 0u8..5);
    any::<bool>().prop_flat_map(move |mamdani| {
        let inputs = prop::collection::vec(var_spec(usize::from(mamdani)), n_in);
        let outputs = if mamdani {
            prop::collection::vec(var_spec(1).prop_map(OutSpec::Mamdani), n_out).boxed()
        } else {
            prop::collection::vec(sugeno_out(), n_out).boxed()
        };
        (name(), inputs, outputs, rules.clone(), methods.clone()).prop_map(
            |(name, inputs, outputs, rules, methods)| EngineSpec {
                name,
                inputs,
                outputs,
                rules,
                methods,
            },
        )
    })
}

fn literal(code: u8, term: Index, n_terms: usize, negate_ok: bool, antecedent: bool) -> Literal {
    if n_terms == 0 {
        return Literal::Any;
    }
    let t = u8::try_from(term.index(n_terms)).unwrap();
    let _ = antecedent;
    match code {
        1 => Literal::Is(t),
        2 if negate_ok => Literal::Not(t),
        2 => Literal::Is(t),
        #[cfg(feature = "hedges")]
        3 => {
            // Chains `.fis` codes name (`not` outside only in an antecedent).
            use fuzzy_core::Hedge::{Extremely, Not, Seldom, Somewhat, Very};
            let chains: [&[fuzzy_core::Hedge]; 8] = [
                &[Very],
                &[Somewhat],
                &[Extremely],
                &[Seldom],
                &[Very, Very],
                &[Not, Seldom],
                &[Not, Extremely],
                &[Not, Very, Very],
            ];
            let n = if antecedent { 8 } else { 5 };
            Literal::Hedged(t, fuzzy_core::Hedges::new(chains[term.index(n * 8) / 8]))
        }
        _ => Literal::Any,
    }
}

/// fuzzylite carries a conclusion's hedges on to the later ones: the consequent as the
/// readers give it (each output's chain in effect), from one in which each output's hedges
/// are its own.
fn carried(consequent: &mut [Literal]) {
    #[cfg(feature = "hedges")]
    {
        let mut carried = fuzzy_core::Hedges::NONE;
        for lit in consequent {
            *lit = match *lit {
                Literal::Hedged(t, own) => {
                    carried = carried.then(own).unwrap();
                    Literal::Hedged(t, carried)
                }
                Literal::Is(t) | Literal::Not(t) if !carried.is_empty() => {
                    Literal::Hedged(t, carried)
                }
                other => other,
            };
        }
    }
    let _ = consequent;
}

/// The engine of `spec`, with capacities that fit it exactly (`try_new` needs that).
fn build<const NI: usize, const NO: usize, const NR: usize>(
    spec: &EngineSpec,
) -> Fis<f64, NI, NO, 4, NR> {
    let inputs: [Variable<f64, 4>; NI] = std::array::from_fn(|i| variable(&spec.inputs[i]));
    let mamdani = matches!(spec.outputs[0], OutSpec::Mamdani(_));
    let out_terms = |o: usize| match &spec.outputs[o] {
        OutSpec::Mamdani(v) => v.terms.len(),
        OutSpec::Sugeno { terms, .. } => terms.len(),
    };
    let rules: [Rule<f64, NI, NO>; NR] = std::array::from_fn(|r| {
        let (ante, cons, or, w) = &spec.rules[r];
        let a = std::array::from_fn(|i| {
            literal(ante[i].0, ante[i].1, spec.inputs[i].terms.len(), true, true)
        });
        let mut c: [Literal; NO] =
            std::array::from_fn(|o| literal(cons[o].0, cons[o].1, out_terms(o), mamdani, false));
        if c.iter().all(|l| *l == Literal::Any) {
            c[0] = Literal::Is(0);
        }
        carried(&mut c);
        let rule = Rule::new(a, c).with_weight(*w);
        if *or {
            rule.with_connective(Connective::Or)
        } else {
            rule
        }
    });
    let (and, or, imp, agg, defuzz) = spec.methods;
    let and = [AndMethod::Min, AndMethod::Product][usize::from(and)];
    let or = [OrMethod::Max, OrMethod::ProbOr, OrMethod::BoundedSum][usize::from(or)];
    let name = Name::try_new(&spec.name).unwrap();
    let engine = if mamdani {
        let outputs: [Variable<f64, 4>; NO] = std::array::from_fn(|o| match &spec.outputs[o] {
            OutSpec::Mamdani(v) => variable(v),
            OutSpec::Sugeno { .. } => unreachable!("all outputs have one type"),
        });
        let imp = [ImpMethod::Min, ImpMethod::Product][usize::from(imp)];
        let agg = [AggMethod::Max, AggMethod::Sum, AggMethod::ProbOr][usize::from(agg)];
        let d = [
            fuzzy_core::Defuzz::MATLAB,
            fuzzy_core::Defuzz::Bisector { points: 101 },
            fuzzy_core::Defuzz::MeanOfMaximum { points: 101 },
            fuzzy_core::Defuzz::SmallestOfMaximum { points: 101 },
            fuzzy_core::Defuzz::LargestOfMaximum { points: 101 },
        ][usize::from(defuzz)];
        let m = FisMamdani::<f64, NI, NO, 4, NR>::try_new(
            inputs,
            outputs,
            rules,
            Ops { and, or, imp, agg },
            Options::new(d),
        )
        .unwrap_or_else(|e| panic!("{e}: {spec:?}"));
        FisEngine::Mamdani(m)
    } else {
        let outputs: [SugenoOutput<f64, NI, 4>; NO] =
            std::array::from_fn(|o| match &spec.outputs[o] {
                OutSpec::Sugeno {
                    name,
                    lo,
                    hi,
                    terms,
                } => {
                    let terms: Vec<SugenoTerm<f64, NI>> = terms
                        .iter()
                        .map(|(n, f)| {
                            let f = match *f {
                                Crisp::Constant(c) => Crisp::Constant(c),
                                Crisp::Tsukamoto(mf) => Crisp::Tsukamoto(mf),
                                Crisp::Linear { coeffs, offset } => Crisp::Linear {
                                    coeffs: std::array::from_fn(|i| coeffs[i]),
                                    offset,
                                },
                                #[cfg(feature = "function")]
                                Crisp::Function(f) => Crisp::Function(f),
                                _ => unreachable!("the generator makes no other term"),
                            };
                            SugenoTerm::new(n, f)
                        })
                        .collect();
                    SugenoOutput::with_terms(name, *lo, *hi, &terms)
                }
                OutSpec::Mamdani(_) => unreachable!("all outputs have one type"),
            });
        let method = if defuzz % 2 == 0 {
            SugenoMethod::WeightedAverage
        } else {
            SugenoMethod::WeightedSum
        };
        let s = FisSugeno::<f64, NI, NO, 4, NR>::try_new(
            inputs,
            outputs,
            rules,
            AndOr { and, or },
            SugenoOptions::matlab().with_method(method),
        )
        .unwrap_or_else(|e| panic!("{e}: {spec:?}"));
        FisEngine::Sugeno(s)
    };
    Fis { name, engine }
}

fn round_trip<const NI: usize, const NO: usize, const NR: usize>(
    spec: &EngineSpec,
) -> Result<(), TestCaseError> {
    let fis = build::<NI, NO, NR>(spec);
    let text = written(&fis);
    let back = Fis::<f64, NI, NO, 4, NR>::parse(&text);
    prop_assert_eq!(
        back.as_ref().ok(),
        Some(&fis),
        "{:?}\n{}",
        back.as_ref().err(),
        text
    );
    // Larger capacities read the same system: it writes the same text.
    let big = Big::parse(&text).map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
    prop_assert_eq!(written(&big), text.as_str());
    // Read as `f32` (every number rounded once), written and read again: the same engine.
    match Fis::<f32, NI, NO, 4, NR>::parse(&text) {
        Ok(f) => {
            let again = written(&f);
            let g = Fis::<f32, NI, NO, 4, NR>::parse(&again);
            prop_assert_eq!(
                g.as_ref().ok(),
                Some(&f),
                "{:?}\n{}",
                g.as_ref().err(),
                again
            );
        }
        // Rounding to `f32` may merge or overflow parameters (a triangle's vertices that
        // differ by less than an `f32` ulp, a coefficient beyond 3.4e38): then an error.
        Err(e) => prop_assert!(line_in_text(&e, &text), "{e}"),
    }
    // As FLL: reads back, evaluates the same (names become FLL words).
    check_fll_round_trip(&fis)?;
    // The middle, the corners and a point inside the input ranges: finite, and within the
    // output ranges for Mamdani.
    for t in [0.5, 0.0, 1.0, 0.3] {
        let mut x = [0.0; NI];
        for (slot, v) in x.iter_mut().zip(fis.inputs()) {
            *slot = v.range().0 + (v.range().1 - v.range().0) * t;
        }
        let y = fis.eval(&x);
        prop_assert!(y.iter().all(|v| v.is_finite()), "{y:?}");
        prop_assert!(in_output_ranges(&fis, &y), "{y:?} at {x:?}\n{text}");
    }
    Ok(())
}

proptest! {
    #[test]
    fn random_engines_round_trip_1_1_2(spec in engine_spec(1, 1, 2)) {
        round_trip::<1, 1, 2>(&spec)?;
    }

    #[test]
    fn random_engines_round_trip_2_1_4(spec in engine_spec(2, 1, 4)) {
        round_trip::<2, 1, 4>(&spec)?;
    }

    #[test]
    fn random_engines_round_trip_3_2_6(spec in engine_spec(3, 2, 6)) {
        round_trip::<3, 2, 6>(&spec)?;
    }
}

/// The numbers the writer prints read back bit for bit, whatever they are.
#[test]
fn any_finite_parameter_round_trips() {
    let mut rng = 0x9e37_79b9_7f4a_7c15u64;
    let mut text = String::new();
    for _ in 0..2000 {
        // xorshift64*: every bit pattern class, filtered to finite values.
        rng ^= rng >> 12;
        rng ^= rng << 25;
        rng ^= rng >> 27;
        let x = f64::from_bits(rng.wrapping_mul(0x2545_f491_4f6c_dd1d));
        if !x.is_finite() {
            continue;
        }
        text.clear();
        x.write_decimal(&mut text).unwrap();
        assert!(!text.ends_with(".0"), "{text}");
        assert_eq!(
            f64::parse_decimal(&text).map(f64::to_bits),
            Some(x.to_bits()),
            "{text}"
        );
    }
}

/// An output range whose width overflows `f64` is refused when the file is read (it would
/// overflow the sample positions); a range that is merely huge works and gives finite
/// outputs, with both the sampled and the exact centroid.
#[test]
fn huge_output_range() {
    let text = GENERATED[2].replacen("Range=[0 1]", "Range=[-1e308 1e308]", 1);
    let e = Big::parse(&text).expect_err("a width beyond f64::MAX is refused");
    assert!(e.to_string().contains("wider"), "{e}");
    let text = GENERATED[2].replacen("Range=[0 1]", "Range=[-8e307 8e307]", 1);
    let f = Big::parse(&text).expect("a width of 1.6e308 is representable");
    for x in [0.0, 0.3, 1.0] {
        let y = f.eval(&[x, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])[0];
        assert!(y.is_finite(), "{y}");
    }
}
