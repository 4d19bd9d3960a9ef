//! The FCL reader: IEC 61131-7's Fuzzy Control Language as fuzzylite reads and writes it
//! (`FclImporter.cpp`, `FclExporter.cpp`), translated statement by statement into the FLL
//! reader's `key: value` lines (fuzzylite's FCL is its FLL in other words: the same terms,
//! parameters and rules), so that both check and build the same way.
//!
//! The blocks: `FUNCTION_BLOCK name`, `VAR_INPUT`/`VAR_OUTPUT … END_VAR` (the variables, in
//! order: `name : REAL;`), `FUZZIFY name … END_FUZZIFY` (an input's `RANGE := (a .. b);`,
//! `TERM t := Shape p…;`, `ENABLED : TRUE;`), `DEFUZZIFY name … END_DEFUZZIFY` (an output's
//! range and terms, `METHOD : COG;`, `ACCU : MAX;`, `DEFAULT := 0 | NC;`, `LOCK : PREVIOUS |
//! RANGE;`), `RULEBLOCK … END_RULEBLOCK` (`AND : MIN;`, `OR : MAX;`, `ACT : MIN;`,
//! `RULE 1 : if … then …;`), `END_FUNCTION_BLOCK` (nothing after it is read). Comments: `//`
//! and `#` to the end of the line, lines starting with `%`. A term is fuzzylite's name and
//! parameters, a number (`Constant`), or IEC's points `(x, y) (x, y) …` (`Discrete`).
//! Inputs and outputs take the order of their declarations, whatever the order of their
//! blocks. Beyond fuzzylite: rule keywords in capitals too (`IF … IS … THEN … WITH 0.5`, as
//! IEC 61131-7 writes them). Stricter than fuzzylite, which drops every `;` and so joins two
//! statements on one line: one statement per line. A statement the reader rewrites (a term,
//! a range, a rule in capitals) has at most 512 characters; a rule in FLL's words any length.

use core::fmt::Write as _;

use super::{Fll, Parser, Res, fail, number};
use crate::fis::{FisErrorKind, FisReal};

/// The longest statement value the reader rewrites into FLL (a term with its parameters, a
/// rule): longer ones are an error naming the limit.
const LINE_ROOM: usize = 512;

type Buf = heapless::String<LINE_ROOM>;

/// A statement too long for [`Buf`], refused by name.
fn too_long<V>(line: usize) -> Res<V> {
    fail(
        line,
        FisErrorKind::Unsupported("an FCL statement longer than 512 characters"),
    )
}

fn syntax<V>(line: usize, expected: &'static str) -> Res<V> {
    fail(line, FisErrorKind::Syntax(expected))
}

/// A line without its comment (`//`, `#`), surrounding space and its closing `;`; `None` for a
/// blank or `%` line. The flag: something follows the `;` (a second statement on the line,
/// which fuzzylite would join to the first: an error here).
fn statement(raw: &str) -> Option<(&str, bool)> {
    let line = raw.split("//").next().unwrap_or("");
    let line = line.split('#').next().unwrap_or("");
    let (line, after) = line.split_once(';').unwrap_or((line, ""));
    let line = line.trim();
    let more = !after.trim_matches([';', ' ', '\t', '\r']).is_empty();
    (!line.is_empty() && !line.starts_with('%')).then_some((line, more))
}

/// The first word of a statement and the rest, trimmed.
fn first_word(s: &str) -> (&str, &str) {
    match s.split_once(char::is_whitespace) {
        Some((w, rest)) => (w, rest.trim()),
        None => (s, ""),
    }
}

/// The value of `KEY : value` or `KEY := value` after the keyword.
fn value_of(rest: &str) -> Option<&str> {
    let rest = rest.trim_start();
    rest.strip_prefix(":=")
        .or_else(|| rest.strip_prefix(':'))
        .map(str::trim)
}

/// The blocks of FCL and what closes each.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Tag {
    VarInput,
    VarOutput,
    Fuzzify,
    Defuzzify,
    RuleBlock,
}

impl Tag {
    fn of(word: &str) -> Option<Self> {
        Some(match word {
            "VAR_INPUT" => Self::VarInput,
            "VAR_OUTPUT" => Self::VarOutput,
            "FUZZIFY" => Self::Fuzzify,
            "DEFUZZIFY" => Self::Defuzzify,
            "RULEBLOCK" => Self::RuleBlock,
            _ => return None,
        })
    }

    /// The keyword that closes the block, and the error where it is missing.
    const fn end(self) -> (&'static str, &'static str) {
        match self {
            Self::VarInput | Self::VarOutput => ("END_VAR", "END_VAR to close the block"),
            Self::Fuzzify => ("END_FUZZIFY", "END_FUZZIFY to close the block"),
            Self::Defuzzify => ("END_DEFUZZIFY", "END_DEFUZZIFY to close the block"),
            Self::RuleBlock => ("END_RULEBLOCK", "END_RULEBLOCK to close the block"),
        }
    }
}

/// One block: its tag, the line of its header, what follows the tag on it (a name), and the
/// line after its closing line's.
#[derive(Clone, Copy, Debug)]
struct Block<'a> {
    tag: Tag,
    line: usize,
    name: &'a str,
}

/// The numbered statements of `text` up to `END_FUNCTION_BLOCK`, each with whether more
/// follows its `;`.
fn all_statements(text: &str) -> impl Iterator<Item = (usize, &str, bool)> + Clone {
    text.strip_prefix('\u{feff}')
        .unwrap_or(text)
        .lines()
        .enumerate()
        .filter_map(|(i, raw)| statement(raw).map(|(s, more)| (i.saturating_add(1), s, more)))
        .take_while(|&(_, s, _)| first_word(s).0 != "END_FUNCTION_BLOCK")
}

/// The numbered statements of `text` up to `END_FUNCTION_BLOCK` (one per line: checked first
/// by [`Parser::fcl`]).
fn statements(text: &str) -> impl Iterator<Item = (usize, &str)> + Clone {
    all_statements(text).map(|(no, s, _)| (no, s))
}

/// Every block of the text in order, with the statements inside it; checks the structure
/// (blocks closed, not nested, nothing but `FUNCTION_BLOCK` outside them).
fn for_each_block<'a>(
    text: &'a str,
    mut each: impl FnMut(Block<'a>, &mut dyn Iterator<Item = (usize, &'a str)>) -> Res<()>,
) -> Res<()> {
    let mut it = statements(text);
    while let Some((no, s)) = it.next() {
        let (word, rest) = first_word(s);
        if word == "FUNCTION_BLOCK" {
            continue;
        }
        let Some(tag) = Tag::of(word) else {
            return syntax(
                no,
                "a block: VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY or RULEBLOCK",
            );
        };
        // The block's statements: up to its end, which must come before another block.
        let body = it
            .clone()
            .take_while(|&(_, s)| first_word(s).0 != tag.end().0);
        let mut n = 0usize;
        for (line, s) in body.clone() {
            if Tag::of(first_word(s).0).is_some() || first_word(s).0 == "FUNCTION_BLOCK" {
                return syntax(line, tag.end().1);
            }
            n += 1;
        }
        // Its end must be there.
        if it.clone().nth(n).is_none() {
            return syntax(no, tag.end().1);
        }
        each(
            Block {
                tag,
                line: no,
                name: rest,
            },
            &mut body.clone(),
        )?;
        // Past the body and the closing line.
        it.nth(n);
    }
    Ok(())
}

/// fuzzylite's FCL names of t-norms, s-norms and defuzzifiers (`FclImporter.cpp`) as FLL's;
/// any other name is taken as FLL's own (as fuzzylite does).
fn t_norm(name: &str) -> &str {
    match name {
        "NONE" => "none",
        "MIN" => "Minimum",
        "PROD" => "AlgebraicProduct",
        "BDIF" => "BoundedDifference",
        "DPROD" => "DrasticProduct",
        "EPROD" => "EinsteinProduct",
        "HPROD" => "HamacherProduct",
        "NMIN" => "NilpotentMinimum",
        other => other,
    }
}

fn s_norm(name: &str) -> &str {
    match name {
        "NONE" => "none",
        "MAX" => "Maximum",
        "ASUM" => "AlgebraicSum",
        "BSUM" => "BoundedSum",
        "NSUM" => "NormalizedSum",
        "DSUM" => "DrasticSum",
        "ESUM" => "EinsteinSum",
        "HSUM" => "HamacherSum",
        "NMAX" => "NilpotentMaximum",
        other => other,
    }
}

fn defuzzifier(name: &str) -> &str {
    match name {
        "COG" => "Centroid",
        "COA" => "Bisector",
        "LM" => "SmallestOfMaximum",
        "RM" => "LargestOfMaximum",
        "MM" => "MeanOfMaximum",
        "COGS" => "WeightedAverage",
        "COGSS" => "WeightedSum",
        other => other,
    }
}

fn boolean(value: &str, no: usize) -> Res<&'static str> {
    match value {
        "TRUE" => Ok("true"),
        "FALSE" => Ok("false"),
        _ => syntax(no, "TRUE or FALSE"),
    }
}

/// `format_args!` into `buf`, or an error naming the room.
fn put(buf: &mut Buf, no: usize, args: core::fmt::Arguments<'_>) -> Res<()> {
    buf.clear();
    buf.write_fmt(args).or_else(|_| too_long(no))
}

/// `(a .. b)` as FLL's `a b`.
fn range(value: &str, no: usize, buf: &mut Buf) -> Res<()> {
    let inner = value.trim();
    let inner = inner
        .strip_prefix('(')
        .and_then(|v| v.strip_suffix(')'))
        .unwrap_or(inner);
    let Some((a, b)) = inner.split_once("..") else {
        return syntax(no, "a range (lo .. hi)");
    };
    put(buf, no, format_args!("{} {}", a.trim(), b.trim()))
}

/// `name := value` as FLL's `name Type parameters`: fuzzylite's `Shape p…`, a number (a
/// `Constant`), or IEC's points `(x, y) …` (a `Discrete` term). As fuzzylite, parentheses and
/// commas separate parameters like spaces (`Triangle 0, 1, 2`).
fn term<T: FisReal>(rest: &str, no: usize, buf: &mut Buf) -> Res<()> {
    let Some((name, value)) = rest.split_once(":=") else {
        return syntax(no, "TERM name := value");
    };
    let (name, value) = (name.trim(), value.trim());
    // A formula is text: its parentheses and commas are its own.
    if let Some(formula) = value.strip_prefix("Function") {
        if formula.starts_with(|c: char| c.is_whitespace() || c == '(') {
            return put(buf, no, format_args!("{name} Function {}", formula.trim()));
        }
    }
    let mut tokens = value
        .split(['(', ')', ',', ' ', '\t'])
        .filter(|t| !t.is_empty())
        .peekable();
    let class = if value.starts_with('(') {
        "Discrete"
    } else if tokens.peek().is_some_and(|t| number::<T>(t, no).is_ok()) {
        "Constant"
    } else {
        tokens.next().unwrap_or("")
    };
    put(buf, no, format_args!("{name} {class}"))?;
    for tok in tokens {
        if buf.push(' ').is_err() || buf.push_str(tok).is_err() {
            return too_long(no);
        }
    }
    Ok(())
}

/// The keywords of a rule, in IEC 61131-7's capitals.
const CAPITALS: [&str; 7] = ["IF", "IS", "AND", "OR", "NOT", "THEN", "WITH"];

/// A rule's text with IEC's capital keywords in FLL's words: the text itself if it has none
/// (any length), else rewritten into `buf` (at most 512 characters).
fn rule<'a>(text: &'a str, no: usize, buf: &'a mut Buf) -> Res<&'a str> {
    if !text.split_whitespace().any(|w| CAPITALS.contains(&w)) {
        return Ok(text);
    }
    buf.clear();
    for (i, word) in text.split_whitespace().enumerate() {
        let space = if i > 0 { buf.push(' ') } else { Ok(()) };
        let pushed = if CAPITALS.contains(&word) {
            word.chars()
                .try_for_each(|c| buf.push(c.to_ascii_lowercase()))
        } else {
            buf.push_str(word)
        };
        if space.is_err() || pushed.is_err() {
            return fail(
                no,
                FisErrorKind::Unsupported(
                    "an FCL rule in capitals longer than 512 characters (write its keywords in lower case)",
                ),
            );
        }
    }
    Ok(buf.as_str())
}

/// The variables a `VAR_INPUT` (or `VAR_OUTPUT`) block declares, in order: `each(line, name)`.
fn declarations<'a>(
    text: &'a str,
    tag: Tag,
    mut each: impl FnMut(usize, &'a str) -> Res<()>,
) -> Res<()> {
    for_each_block(text, |b, body| {
        if b.tag != tag {
            return Ok(());
        }
        for (line, s) in body {
            let Some((name, ty)) = s.split_once(':') else {
                return syntax(line, "a variable: name : REAL");
            };
            let (name, ty) = (name.trim(), ty.trim());
            if name.is_empty()
                || name.contains(char::is_whitespace)
                || ty.is_empty()
                || ty.contains(':')
            {
                return syntax(line, "a variable: name : REAL");
            }
            each(line, name)?;
        }
        Ok(())
    })
}

/// Declared variables: name and line.
type Declared<'a, const N: usize> = heapless::Vec<(&'a str, usize), N>;

/// The variables the `tag` blocks declare, in order, each once, at most `N` (`what`: inputs
/// or outputs, for the error).
fn declared<'a, const N: usize>(
    text: &'a str,
    tag: Tag,
    what: &'static str,
) -> Res<Declared<'a, N>> {
    let mut list = Declared::<N>::new();
    declarations(text, tag, |line, name| {
        if list.iter().any(|&(n, _)| n == name) {
            return fail(line, FisErrorKind::DuplicateSection);
        }
        let found = list.len() + 1;
        list.push((name, line)).or(fail(
            line,
            FisErrorKind::TooMany {
                what,
                found,
                capacity: N,
            },
        ))
    })?;
    Ok(list)
}

impl<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>
    Parser<T, NI, NO, NT, NR>
{
    /// Reads FCL `text` into the parser's state through [`Parser::fll_line`]; the number of
    /// the last line read.
    pub(super) fn fcl(&mut self, f: &mut Fll<NO>, text: &str) -> Res<usize> {
        if let Some((no, _, _)) = all_statements(text).find(|&(_, _, more)| more) {
            return syntax(no, "one statement per line (nothing after its ;)");
        }
        let mut buf = Buf::new();
        // The engine: FUNCTION_BLOCK's name (none without one).
        let header = statements(text).find(|&(_, s)| first_word(s).0 == "FUNCTION_BLOCK");
        let (no, name) = header.map_or((1, ""), |(no, s)| (no, first_word(s).1));
        self.fll_line(f, no, "Engine", name)?;
        // The declarations (one pass each: the checks below are linear in the text for each
        // of at most NI + NO variables).
        let inputs = declared::<NI>(text, Tag::VarInput, "inputs")?;
        let outputs = declared::<NO>(text, Tag::VarOutput, "outputs")?;
        let of = |list: &[(&str, usize)], name: &str| list.iter().any(|&(n, _)| n == name);
        for_each_block(text, |b, _| match b.tag {
            Tag::Fuzzify if !of(&inputs, b.name) => {
                syntax(b.line, "FUZZIFY of an input declared in VAR_INPUT")
            }
            Tag::Defuzzify if !of(&outputs, b.name) => {
                syntax(b.line, "DEFUZZIFY of an output declared in VAR_OUTPUT")
            }
            _ => Ok(()),
        })?;
        // The variables in the order declared, each with its block's statements.
        for (list, tag, key) in [
            (inputs.as_slice(), Tag::Fuzzify, "InputVariable"),
            (outputs.as_slice(), Tag::Defuzzify, "OutputVariable"),
        ] {
            for &(name, declared_at) in list {
                let mut found = false;
                for_each_block(text, |b, body| {
                    if b.tag != tag || b.name != name {
                        return Ok(());
                    }
                    if core::mem::replace(&mut found, true) {
                        return fail(b.line, FisErrorKind::DuplicateSection);
                    }
                    self.fll_line(f, b.line, key, name)?;
                    // fuzzylite's lock-previous: set by `DEFAULT := x | NC`, set or cleared by
                    // `LOCK`, the last of them deciding; one `lock-previous` for the block.
                    let mut lock = None;
                    for (no, s) in body {
                        let output = tag == Tag::Defuzzify;
                        self.fcl_variable(f, no, s, output, &mut lock, &mut buf)?;
                    }
                    if let Some((true, line)) = lock {
                        self.fll_line(f, line, "lock-previous", "true")?;
                    }
                    Ok(())
                })?;
                if !found {
                    // (Then its range is missing, which the checks say on this line.)
                    self.fll_line(f, declared_at, key, name)?;
                }
            }
        }
        // The rule blocks, in order.
        for_each_block(text, |b, body| {
            if b.tag != Tag::RuleBlock {
                return Ok(());
            }
            self.fll_line(f, b.line, "RuleBlock", b.name)?;
            for (no, s) in body {
                let (word, rest) = first_word(s);
                let (key, value) = match word {
                    "AND" | "OR" | "ACT" | "ENABLED" => {
                        let Some(v) = value_of(rest) else {
                            return syntax(no, "KEY : value");
                        };
                        match word {
                            "AND" => ("conjunction", t_norm(v)),
                            "OR" => ("disjunction", s_norm(v)),
                            "ACT" => ("implication", t_norm(v)),
                            _ => ("enabled", boolean(v, no)?),
                        }
                    }
                    "RULE" => {
                        // `RULE 1 : text` (the number is a label).
                        let Some((_, text)) = rest.split_once(':') else {
                            return syntax(no, "RULE n : if … then …");
                        };
                        ("rule", rule(text.trim(), no, &mut buf)?)
                    }
                    _ => return fail(no, FisErrorKind::UnknownKey),
                };
                self.fll_line(f, no, key, value)?;
            }
            Ok(())
        })?;
        Ok(statements(text).last().map_or(1, |(no, _)| no))
    }

    /// One statement of a FUZZIFY (`output` false) or DEFUZZIFY block; `lock`: the block's
    /// lock-previous so far and the line that set it.
    fn fcl_variable(
        &mut self,
        f: &mut Fll<NO>,
        no: usize,
        s: &str,
        output: bool,
        lock: &mut Option<(bool, usize)>,
        buf: &mut Buf,
    ) -> Res<()> {
        let (word, rest) = first_word(s);
        if word == "TERM" {
            term::<T>(rest, no, buf)?;
            return self.fll_line(f, no, "term", buf.as_str());
        }
        let Some(value) = value_of(rest) else {
            return syntax(no, "KEY : value or KEY := value");
        };
        match word {
            "RANGE" => {
                range(value, no, buf)?;
                self.fll_line(f, no, "range", buf.as_str())
            }
            "ENABLED" => self.fll_line(f, no, "enabled", boolean(value, no)?),
            "METHOD" if output => self.fll_line(f, no, "defuzzifier", defuzzifier(value)),
            "ACCU" if output => self.fll_line(f, no, "aggregation", s_norm(value)),
            "DEFAULT" if output => {
                // `DEFAULT := x` or `x | NC` (no change: hold the previous value).
                let (x, nc) = match value.split_once('|') {
                    Some((x, nc)) if nc.trim() == "NC" => (x.trim(), true),
                    Some(_) => return syntax(no, "DEFAULT := value or value | NC"),
                    None => (value, false),
                };
                if nc {
                    *lock = Some((true, no));
                }
                self.fll_line(f, no, "default", x)
            }
            "LOCK" if output => {
                // One flag, or both (fuzzylite's `parseLocks`).
                let mut flags = value.split('|').map(str::trim);
                let (a, b) = (flags.next().unwrap_or(""), flags.next());
                let (previous, range) = match (a, b, flags.next()) {
                    ("PREVIOUS", None, None) => (true, false),
                    ("RANGE", None, None) => (false, true),
                    ("PREVIOUS", Some("RANGE"), None) | ("RANGE", Some("PREVIOUS"), None) => {
                        (true, true)
                    }
                    _ => return syntax(no, "LOCK : PREVIOUS, RANGE or PREVIOUS | RANGE"),
                };
                *lock = Some((previous, no));
                if range {
                    self.fll_line(f, no, "lock-range", "true")?;
                }
                Ok(())
            }
            _ => fail(no, FisErrorKind::UnknownKey),
        }
    }
}

// (The tests' models have smooth shapes: they need a math backend, as FLL's do.)
#[cfg(all(test, feature = "libm"))]
mod tests;
