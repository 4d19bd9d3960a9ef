//! The `.fis` reader: one pass over the lines, fixed-size state, no allocation.

use super::{Fis, FisEngine, FisError, FisErrorKind, FisReal};
use crate::defuzz::Defuzz;
use crate::error::{ConfigError, ErrorKind, Place};
use crate::mamdani::{Mamdani, Ops, Options};
use crate::mf::Mf;
use crate::name::{NAME_CAPACITY, Name};
use crate::num::Math;
use crate::ops::{AggMethod, AndMethod, ImpMethod, OrMethod};
use crate::rule::{Connective, Literal, Rule};
use crate::sugeno::{Crisp, Sugeno, SugenoMethod, SugenoOptions, SugenoOutput, SugenoTerm};
use crate::variable::{Term, Variable};

type Res<V> = Result<V, FisError>;

const fn fail<V>(line: usize, kind: FisErrorKind) -> Res<V> {
    Err(FisError { line, kind })
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum FisType {
    Mamdani,
    Sugeno,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum DefuzzName {
    Centroid,
    Bisector,
    Mom,
    Som,
    Lom,
    WtAver,
    WtSum,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Section {
    System,
    Input(usize),
    Output(usize),
    Rules,
}

/// A value with the line it was given on.
type At<V> = Option<(V, usize)>;

/// Where the parts of one variable were given (0: not yet).
#[derive(Clone, Copy, Debug)]
struct VarLines<const NT: usize> {
    header: usize,
    name: usize,
    range: usize,
    num_mfs_line: usize,
    num_mfs: usize,
    mf: [usize; NT],
}

impl<const NT: usize> VarLines<NT> {
    const NONE: Self = Self { header: 0, name: 0, range: 0, num_mfs_line: 0, num_mfs: 0, mf: [0; NT] };
}

#[derive(Clone, Copy, Debug, Default)]
struct System {
    header: usize,
    name: At<Name>,
    ty: At<FisType>,
    n_in: At<usize>,
    n_out: At<usize>,
    n_rules: At<usize>,
    and: At<AndMethod>,
    or: At<OrMethod>,
    imp: At<ImpMethod>,
    agg: At<AggMethod>,
    defuzz: At<DefuzzName>,
    version: usize,
}

struct Parser<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize> {
    sys: System,
    section: Option<Section>,
    inputs: [Variable<T, NT>; NI],
    in_lines: [VarLines<NT>; NI],
    m_outs: [Variable<T, NT>; NO],
    s_outs: [SugenoOutput<T, NI, NT>; NO],
    out_lines: [VarLines<NT>; NO],
    rules: [Rule<T, NI, NO>; NR],
    rule_lines: [usize; NR],
    n_rules: usize,
    rules_header: usize,
}

pub(super) fn parse<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M>(
    text: &str,
) -> Res<Fis<T, NI, NO, NT, NR, M>>
where
    T: FisReal,
    M: Math<T>,
{
    let mut p = Parser::<T, NI, NO, NT, NR>::new();
    for (i, raw) in text.lines().enumerate() {
        p.line(i.saturating_add(1), raw)?;
    }
    p.finish()
}

/// `a` equals `b` ignoring ASCII case.
fn is(a: &str, b: &str) -> bool {
    a.eq_ignore_ascii_case(b)
}

/// `s` up to a `%` or `#` comment.
fn strip_comment(s: &str) -> &str {
    s.split(['%', '#']).next().unwrap_or("")
}

/// Nothing but blanks or a comment may follow a value.
fn end(rest: &str, line: usize) -> Res<()> {
    let rest = rest.trim_start();
    if rest.is_empty() || rest.starts_with('%') || rest.starts_with('#') {
        Ok(())
    } else {
        fail(line, FisErrorKind::Syntax("the end of the line after the value"))
    }
}

/// A quoted name at the start of `s` (`'…'` with `''` for a quote, or `"…"`), and the rest.
fn quoted(s: &str, line: usize) -> Res<(Name, &str)> {
    let s = s.trim_start();
    let bytes = s.as_bytes();
    let Some(&q) = bytes.first().filter(|&&b| b == b'\'' || b == b'"') else {
        return fail(line, FisErrorKind::Syntax("a quoted name"));
    };
    let mut buf = [0u8; NAME_CAPACITY];
    let mut len = 0;
    let mut i = 1;
    loop {
        let Some(&b) = bytes.get(i) else {
            return fail(line, FisErrorKind::Syntax("a closing quote"));
        };
        i += 1;
        if b == q {
            if q == b'\'' && bytes.get(i) == Some(&b'\'') {
                i += 1;
            } else {
                break;
            }
        }
        if b.is_ascii_control() {
            return fail(line, FisErrorKind::Syntax("a name without control characters"));
        }
        let Some(slot) = buf.get_mut(len) else {
            return fail(line, FisErrorKind::NameTooLong);
        };
        *slot = b;
        len += 1;
    }
    // Only ASCII quote bytes were removed, so the bytes are still UTF-8.
    let name = buf
        .get(..len)
        .and_then(|b| core::str::from_utf8(b).ok())
        .and_then(Name::try_new)
        .ok_or(FisError { line, kind: FisErrorKind::NameTooLong })?;
    let rest = s.get(i..).unwrap_or("");
    Ok((name, rest))
}

/// A quoted name and nothing after it.
fn quoted_only(s: &str, line: usize) -> Res<Name> {
    let (name, rest) = quoted(s, line)?;
    end(rest, line)?;
    Ok(name)
}

/// `[ … ]` at the start of `s`: the text inside and the rest.
fn bracket(s: &str, line: usize) -> Res<(&str, &str)> {
    let Some(inner) = s.trim_start().strip_prefix('[') else {
        return fail(line, FisErrorKind::Syntax("'[' before the parameters"));
    };
    let Some((inside, rest)) = inner.split_once(']') else {
        return fail(line, FisErrorKind::Syntax("']' after the parameters"));
    };
    Ok((inside, rest))
}

/// The numbers of a parameter list, separated by blanks and/or commas.
fn tokens(inside: &str) -> impl Iterator<Item = &str> + Clone {
    inside.split(|c: char| c.is_whitespace() || c == ',').filter(|t| !t.is_empty())
}

fn number<T: FisReal>(s: &str, line: usize) -> Res<T> {
    T::parse_decimal(s).ok_or(FisError { line, kind: FisErrorKind::BadNumber })
}

/// The first four numbers of a parameter list (the rest are checked to be numbers) and how
/// many there are.
fn params<T: FisReal>(inside: &str, line: usize) -> Res<([T; 4], usize)> {
    let mut p = [T::ZERO; 4];
    let mut n = 0usize;
    for tok in tokens(inside) {
        let x = number::<T>(tok, line)?;
        if let Some(slot) = p.get_mut(n) {
            *slot = x;
        }
        n = n.saturating_add(1);
    }
    Ok((p, n))
}

fn integer(s: &str, line: usize) -> Res<usize> {
    strip_comment(s).trim().parse::<usize>().map_err(|_| FisError { line, kind: FisErrorKind::BadInteger })
}

/// The parts of an `MFk` value: name, type and the text inside the brackets.
fn mf_parts(value: &str, line: usize) -> Res<(Name, Name, &str)> {
    let (name, rest) = quoted(value, line)?;
    let Some(rest) = rest.trim_start().strip_prefix(':') else {
        return fail(line, FisErrorKind::Syntax("':' after the membership function's name"));
    };
    let (ty, rest) = quoted(rest, line)?;
    let rest = rest.trim_start();
    let rest = rest.strip_prefix(',').unwrap_or(rest);
    let (inside, rest) = bracket(rest, line)?;
    end(rest, line)?;
    Ok((name, ty, inside))
}

/// A shape from its MATLAB (or fuzzydrive) type name and parameters; `Ok(None)` if the type
/// is `constant` or `linear`.
fn shape<T: FisReal>(ty: &str, inside: &str, line: usize) -> Res<Option<Mf<T>>> {
    // (name, parameters needed, whether extra parameters are accepted)
    let (needed, extra_ok) = match ty {
        "trimf" | "gbellmf" => (3, true),
        "gaussmf" | "sigmf" | "smf" | "zmf" => (2, true),
        "trapmf" | "gauss2mf" | "dsigmf" | "psigmf" | "pimf" => (4, true),
        "fuzzydrive_leftshoulder" | "fuzzydrive_rightshoulder" | "fuzzydrive_rectangle" => {
            (2, false)
        }
        "fuzzydrive_singleton" => (1, false),
        "constant" | "linear" => return Ok(None),
        _ => return fail(line, FisErrorKind::UnknownMf),
    };
    let (p, n) = params::<T>(inside, line)?;
    if n < needed || (n > needed && !extra_ok) {
        return fail(line, FisErrorKind::ParamCount { expected: needed, found: n });
    }
    let [a, b, c, d] = p;
    let mf = match ty {
        "trimf" => Mf::triangle(a, b, c),
        "gbellmf" => Mf::bell(a, b, c),
        "gaussmf" => Mf::gauss(a, b),
        "sigmf" => Mf::sigmoid(a, b),
        "smf" => Mf::s(a, b),
        "zmf" => Mf::z(a, b),
        "trapmf" => Mf::trapezoid(a, b, c, d),
        "gauss2mf" => Mf::gauss2(a, b, c, d),
        "dsigmf" => Mf::diff_sigmoid(a, b, c, d),
        "psigmf" => Mf::prod_sigmoid(a, b, c, d),
        "pimf" => Mf::pi(a, b, c, d),
        "fuzzydrive_leftshoulder" => Mf::left_shoulder(a, b),
        "fuzzydrive_rightshoulder" => Mf::right_shoulder(a, b),
        "fuzzydrive_rectangle" => Mf::rectangle(a, b),
        _ => Mf::singleton(a),
    };
    Ok(Some(mf))
}

/// A Sugeno output function: `constant [c …]` or `linear [p1 … pn c]` for `n_in` inputs.
fn crisp<T: FisReal, const NI: usize>(ty: &str, inside: &str, n_in: usize, line: usize) -> Res<Crisp<T, NI>> {
    if ty == "constant" {
        let (p, n) = params::<T>(inside, line)?;
        if n < 1 {
            return fail(line, FisErrorKind::ParamCount { expected: 1, found: 0 });
        }
        return Ok(Crisp::Constant(p[0]));
    }
    let found = tokens(inside).count();
    let expected = n_in.saturating_add(1);
    if found != expected {
        return fail(line, FisErrorKind::ParamCount { expected, found });
    }
    let mut coeffs = [T::ZERO; NI];
    let mut offset = T::ZERO;
    for (j, tok) in tokens(inside).enumerate() {
        let x = number::<T>(tok, line)?;
        match coeffs.get_mut(j) {
            Some(c) if j < n_in => *c = x,
            _ => offset = x,
        }
    }
    Ok(Crisp::Linear { coeffs, offset })
}

/// A rule index: 0 don't care, `k` term `k − 1`, `−k` its negation.
fn literal(tok: &str, cap: usize, line: usize) -> Res<Literal> {
    let k: i64 = tok.parse().map_err(|_| FisError { line, kind: FisErrorKind::BadInteger })?;
    let abs = k.unsigned_abs();
    if abs == 0 {
        return Ok(Literal::Any);
    }
    let term = u8::try_from(abs - 1)
        .ok()
        .filter(|&t| usize::from(t) < cap)
        .ok_or(FisError {
            line,
            kind: FisErrorKind::TooMany {
                what: "as a rule's MF index",
                found: usize::try_from(abs).unwrap_or(usize::MAX),
                capacity: cap,
            },
        })?;
    Ok(if k > 0 { Literal::Is(term) } else { Literal::Not(term) })
}

impl<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>
    Parser<T, NI, NO, NT, NR>
{
    fn new() -> Self {
        let filler = Term { name: Name::EMPTY, mf: Mf::Singleton { c: T::ZERO } };
        let var = Variable { name: Name::EMPTY, lo: T::ZERO, hi: T::ZERO, terms: [filler; NT], n_terms: 0 };
        let s_filler = SugenoTerm { name: Name::EMPTY, f: Crisp::Constant(T::ZERO) };
        let s_out =
            SugenoOutput { name: Name::EMPTY, lo: T::ZERO, hi: T::ZERO, terms: [s_filler; NT], n_terms: 0 };
        let rule = Rule {
            antecedent: [Literal::Any; NI],
            consequent: [Literal::Any; NO],
            connective: Connective::And,
            weight: T::ONE,
        };
        Self {
            sys: System::default(),
            section: None,
            inputs: [var; NI],
            in_lines: [VarLines::NONE; NI],
            m_outs: [var; NO],
            s_outs: [s_out; NO],
            out_lines: [VarLines::NONE; NO],
            rules: [rule; NR],
            rule_lines: [0; NR],
            n_rules: 0,
            rules_header: 0,
        }
    }

    fn ty(&self) -> FisType {
        self.sys.ty.map_or(FisType::Mamdani, |t| t.0)
    }

    fn n_in(&self) -> usize {
        self.sys.n_in.map_or(0, |n| n.0)
    }

    fn n_out(&self) -> usize {
        self.sys.n_out.map_or(0, |n| n.0)
    }

    fn line(&mut self, no: usize, raw: &str) -> Res<()> {
        let line = raw.trim();
        if line.is_empty() || line.starts_with('%') || line.starts_with('#') {
            return Ok(());
        }
        if line.starts_with('[') {
            return self.header(no, line);
        }
        match self.section {
            None => fail(no, FisErrorKind::BeforeSystem),
            Some(Section::Rules) => self.rule(no, line),
            Some(section) => {
                let Some((key, value)) = line.split_once('=') else {
                    return fail(no, FisErrorKind::Syntax("key=value"));
                };
                let (key, value) = (key.trim(), value.trim());
                match section {
                    Section::System => self.system_key(no, key, value),
                    Section::Input(i) => self.var_key(no, key, value, true, i),
                    Section::Output(o) => self.var_key(no, key, value, false, o),
                    Section::Rules => Ok(()),
                }
            }
        }
    }

    fn header(&mut self, no: usize, line: &str) -> Res<()> {
        let Some(name) = strip_comment(line).trim().strip_prefix('[').and_then(|s| s.strip_suffix(']'))
        else {
            return fail(no, FisErrorKind::Syntax("a section header such as [Input1]"));
        };
        let name = name.trim();
        let numbered = |prefix: &str| -> Option<Option<usize>> {
            let head = name.get(..prefix.len())?;
            if !is(head, prefix) {
                return None;
            }
            Some(name.get(prefix.len()..).and_then(|n| n.parse::<usize>().ok()))
        };
        let section = if is(name, "System") {
            Section::System
        } else if is(name, "Rules") {
            Section::Rules
        } else if let Some(index) = numbered("Input") {
            Section::Input(index.ok_or(FisError { line: no, kind: FisErrorKind::UnknownSection })?)
        } else if let Some(index) = numbered("Output") {
            Section::Output(index.ok_or(FisError { line: no, kind: FisErrorKind::UnknownSection })?)
        } else {
            return fail(no, FisErrorKind::UnknownSection);
        };
        if section != Section::System {
            if self.sys.header == 0 {
                return fail(no, FisErrorKind::BeforeSystem);
            }
            if self.sys.ty.is_none() || self.sys.n_in.is_none() || self.sys.n_out.is_none() {
                return fail(no, FisErrorKind::SystemIncomplete);
            }
        }
        let (n_in, n_out) = (self.n_in(), self.n_out());
        let slot = match section {
            Section::System => &mut self.sys.header,
            Section::Rules => &mut self.rules_header,
            Section::Input(k) | Section::Output(k) => {
                let (count, lines) = match section {
                    Section::Input(_) => (n_in, &mut self.in_lines[..]),
                    _ => (n_out, &mut self.out_lines[..]),
                };
                match k.checked_sub(1).filter(|&i| i < count).and_then(|i| lines.get_mut(i)) {
                    Some(l) => &mut l.header,
                    None => return fail(no, FisErrorKind::SectionIndex { index: k, count }),
                }
            }
        };
        if *slot != 0 {
            return fail(no, FisErrorKind::DuplicateSection);
        }
        *slot = no;
        self.section = Some(match section {
            Section::Input(k) => Section::Input(k - 1),
            Section::Output(k) => Section::Output(k - 1),
            s => s,
        });
        Ok(())
    }

    fn system_key(&mut self, no: usize, key: &str, value: &str) -> Res<()> {
        fn set<V>(slot: &mut At<V>, v: V, no: usize) -> Res<()> {
            if slot.is_some() {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            *slot = Some((v, no));
            Ok(())
        }
        fn count(value: &str, no: usize, what: &'static str, cap: usize) -> Res<usize> {
            let n = integer(value, no)?;
            if n == 0 {
                fail(no, FisErrorKind::ZeroCount(what))
            } else if n > cap {
                fail(no, FisErrorKind::TooMany { what, found: n, capacity: cap })
            } else {
                Ok(n)
            }
        }
        let method = |_key: &'static str| quoted_only(value, no);
        let s = &mut self.sys;
        if is(key, "Name") {
            set(&mut s.name, quoted_only(value, no)?, no)
        } else if is(key, "Type") {
            let ty = quoted_only(value, no)?;
            let ty = if is(ty.as_str(), "mamdani") {
                FisType::Mamdani
            } else if is(ty.as_str(), "sugeno") {
                FisType::Sugeno
            } else {
                return fail(no, FisErrorKind::UnknownType);
            };
            set(&mut s.ty, ty, no)
        } else if is(key, "Version") {
            if s.version != 0 {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            s.version = no;
            Ok(())
        } else if is(key, "NumInputs") {
            set(&mut s.n_in, count(value, no, "inputs", NI)?, no)
        } else if is(key, "NumOutputs") {
            set(&mut s.n_out, count(value, no, "outputs", NO)?, no)
        } else if is(key, "NumRules") {
            set(&mut s.n_rules, count(value, no, "rules", NR)?, no)
        } else if is(key, "AndMethod") {
            let m = method("AndMethod")?;
            let m = match m.as_str() {
                n if is(n, "min") => AndMethod::Min,
                n if is(n, "prod") => AndMethod::Product,
                _ => return fail(no, FisErrorKind::UnknownMethod("AndMethod")),
            };
            set(&mut s.and, m, no)
        } else if is(key, "OrMethod") {
            let m = method("OrMethod")?;
            let m = match m.as_str() {
                n if is(n, "max") => OrMethod::Max,
                n if is(n, "probor") => OrMethod::ProbOr,
                n if is(n, "sum") => OrMethod::BoundedSum,
                _ => return fail(no, FisErrorKind::UnknownMethod("OrMethod")),
            };
            set(&mut s.or, m, no)
        } else if is(key, "ImpMethod") {
            let m = method("ImpMethod")?;
            let m = match m.as_str() {
                n if is(n, "min") => ImpMethod::Min,
                n if is(n, "prod") => ImpMethod::Product,
                _ => return fail(no, FisErrorKind::UnknownMethod("ImpMethod")),
            };
            set(&mut s.imp, m, no)
        } else if is(key, "AggMethod") {
            let m = method("AggMethod")?;
            let m = match m.as_str() {
                n if is(n, "max") => AggMethod::Max,
                n if is(n, "sum") => AggMethod::Sum,
                n if is(n, "probor") => AggMethod::ProbOr,
                _ => return fail(no, FisErrorKind::UnknownMethod("AggMethod")),
            };
            set(&mut s.agg, m, no)
        } else if is(key, "DefuzzMethod") {
            let m = method("DefuzzMethod")?;
            let m = match m.as_str() {
                n if is(n, "centroid") => DefuzzName::Centroid,
                n if is(n, "bisector") => DefuzzName::Bisector,
                n if is(n, "mom") => DefuzzName::Mom,
                n if is(n, "som") => DefuzzName::Som,
                n if is(n, "lom") => DefuzzName::Lom,
                n if is(n, "wtaver") => DefuzzName::WtAver,
                n if is(n, "wtsum") => DefuzzName::WtSum,
                _ => return fail(no, FisErrorKind::UnknownMethod("DefuzzMethod")),
            };
            set(&mut s.defuzz, m, no)
        } else {
            fail(no, FisErrorKind::UnknownKey)
        }
    }

    fn var_key(&mut self, no: usize, key: &str, value: &str, input: bool, index: usize) -> Res<()> {
        let sugeno_out = !input && self.ty() == FisType::Sugeno;
        let n_in = self.n_in();
        let lines = if input { self.in_lines.get_mut(index) } else { self.out_lines.get_mut(index) };
        let Some(lines) = lines else { return fail(no, FisErrorKind::UnknownSection) };
        let mut name_slot = Name::EMPTY;
        let mut range_slot = None;
        let mut term = None;
        if is(key, "Name") {
            if lines.name != 0 {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            lines.name = no;
            name_slot = quoted_only(value, no)?;
        } else if is(key, "Range") {
            if lines.range != 0 {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            lines.range = no;
            let (inside, rest) = bracket(value, no)?;
            end(rest, no)?;
            let (p, n) = params::<T>(inside, no)?;
            if n != 2 {
                return fail(no, FisErrorKind::ParamCount { expected: 2, found: n });
            }
            range_slot = Some((p[0], p[1]));
        } else if is(key, "NumMFs") {
            if lines.num_mfs_line != 0 {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            let n = integer(value, no)?;
            if n > NT {
                return fail(no, FisErrorKind::TooMany { what: "membership functions", found: n, capacity: NT });
            }
            lines.num_mfs_line = no;
            lines.num_mfs = n;
        } else if let Some(k) = key
            .get(..2)
            .filter(|h| is(h, "MF"))
            .and_then(|_| key.get(2..))
            .and_then(|k| k.parse::<usize>().ok())
        {
            let Some(slot) = k.checked_sub(1).and_then(|i| lines.mf.get_mut(i)) else {
                return fail(
                    no,
                    if k == 0 {
                        FisErrorKind::MfIndex { index: 0, count: lines.num_mfs }
                    } else {
                        FisErrorKind::TooMany { what: "membership functions", found: k, capacity: NT }
                    },
                );
            };
            if *slot != 0 {
                return fail(no, FisErrorKind::DuplicateKey);
            }
            *slot = no;
            let (name, ty, inside) = mf_parts(value, no)?;
            let ty = ty.as_str();
            let mf = shape::<T>(ty, inside, no)?;
            let payload = match (mf, sugeno_out) {
                (Some(mf), false) => Ok(mf),
                (None, true) => Err(crisp::<T, NI>(ty, inside, n_in, no)?),
                _ => return fail(no, FisErrorKind::MfForOtherType),
            };
            term = Some((k - 1, name, payload));
        } else {
            return fail(no, FisErrorKind::UnknownKey);
        }
        let missing = FisError { line: no, kind: FisErrorKind::UnknownSection };
        let (name_ref, lo, hi, n_terms) = match (input, sugeno_out) {
            (true, _) => {
                let v = self.inputs.get_mut(index).ok_or(missing)?;
                if let Some((t, name, Ok(mf))) = term {
                    if let Some(slot) = v.terms.get_mut(t) {
                        *slot = Term { name, mf };
                    }
                }
                (&mut v.name, &mut v.lo, &mut v.hi, &mut v.n_terms)
            }
            (false, false) => {
                let v = self.m_outs.get_mut(index).ok_or(missing)?;
                if let Some((t, name, Ok(mf))) = term {
                    if let Some(slot) = v.terms.get_mut(t) {
                        *slot = Term { name, mf };
                    }
                }
                (&mut v.name, &mut v.lo, &mut v.hi, &mut v.n_terms)
            }
            (false, true) => {
                let v = self.s_outs.get_mut(index).ok_or(missing)?;
                if let Some((t, name, Err(f))) = term {
                    if let Some(slot) = v.terms.get_mut(t) {
                        *slot = SugenoTerm { name, f };
                    }
                }
                (&mut v.name, &mut v.lo, &mut v.hi, &mut v.n_terms)
            }
        };
        if lines.name == no {
            *name_ref = name_slot;
        }
        if let Some((a, b)) = range_slot {
            (*lo, *hi) = (a, b);
        }
        *n_terms = lines.num_mfs;
        Ok(())
    }

    fn rule(&mut self, no: usize, line: &str) -> Res<()> {
        let (n_in, n_out) = (self.n_in(), self.n_out());
        let declared = self.sys.n_rules.map_or(NR, |n| n.0);
        if self.n_rules >= declared {
            let what = "NumRules";
            return fail(
                no,
                FisErrorKind::CountMismatch { what, declared, found: self.n_rules.saturating_add(1) },
            );
        }
        let text = strip_comment(line).trim();
        let Some((left, conn)) = text.rsplit_once(':') else {
            return fail(no, FisErrorKind::Syntax("': connection' at the end of the rule"));
        };
        let connective = match conn.trim().parse::<i64>() {
            Ok(1) => Connective::And,
            Ok(2) => Connective::Or,
            Ok(_) => return fail(no, FisErrorKind::BadConnection),
            Err(_) => return fail(no, FisErrorKind::BadInteger),
        };
        let Some((indices, weight)) = left.split_once('(') else {
            return fail(no, FisErrorKind::Syntax("'(weight)' before the ':'"));
        };
        let Some((weight, after)) = weight.split_once(')') else {
            return fail(no, FisErrorKind::Syntax("')' after the weight"));
        };
        if !after.trim().is_empty() {
            return fail(no, FisErrorKind::Syntax("':' after '(weight)'"));
        }
        let weight = number::<T>(weight.trim(), no)?;
        let mut rule = Rule {
            antecedent: [Literal::Any; NI],
            consequent: [Literal::Any; NO],
            connective,
            weight,
        };
        let cap = NT.min(256);
        let (ante, cons, split) = match indices.split_once(',') {
            Some((a, c)) => (a, c, true),
            None => (indices, "", false),
        };
        let (mut n_a, mut n_c) = (0usize, 0usize);
        for (j, tok) in ante.split_whitespace().enumerate() {
            let lit = literal(tok, cap, no)?;
            if split || j < n_in {
                if let Some(slot) = rule.antecedent.get_mut(n_a) {
                    *slot = lit;
                }
                n_a += 1;
            } else {
                if let Some(slot) = rule.consequent.get_mut(n_c) {
                    *slot = lit;
                }
                n_c += 1;
            }
        }
        for tok in cons.split_whitespace() {
            let lit = literal(tok, cap, no)?;
            if let Some(slot) = rule.consequent.get_mut(n_c) {
                *slot = lit;
            }
            n_c += 1;
        }
        if n_a != n_in {
            return fail(no, FisErrorKind::RuleLength { part: "antecedent", expected: n_in, found: n_a });
        }
        if n_c != n_out {
            return fail(no, FisErrorKind::RuleLength { part: "consequent", expected: n_out, found: n_c });
        }
        let (Some(slot), Some(line_slot)) = (self.rules.get_mut(self.n_rules), self.rule_lines.get_mut(self.n_rules))
        else {
            return fail(no, FisErrorKind::TooMany { what: "rules", found: self.n_rules + 1, capacity: NR });
        };
        *slot = rule;
        *line_slot = no;
        self.n_rules += 1;
        Ok(())
    }

    fn finish<M: Math<T>>(self) -> Res<Fis<T, NI, NO, NT, NR, M>> {
        let s = self.sys;
        if s.header == 0 {
            return fail(1, FisErrorKind::NoSystem);
        }
        let h = s.header;
        let need = |present: bool, key: &'static str| -> Res<()> {
            if present { Ok(()) } else { fail(h, FisErrorKind::MissingKey(key)) }
        };
        need(s.name.is_some(), "Name")?;
        need(s.ty.is_some(), "Type")?;
        need(s.n_in.is_some(), "NumInputs")?;
        need(s.n_out.is_some(), "NumOutputs")?;
        need(s.n_rules.is_some(), "NumRules")?;
        need(s.and.is_some(), "AndMethod")?;
        need(s.or.is_some(), "OrMethod")?;
        need(s.imp.is_some(), "ImpMethod")?;
        need(s.agg.is_some(), "AggMethod")?;
        need(s.defuzz.is_some(), "DefuzzMethod")?;
        let (Some((name, _)), Some((ty, _)), Some((n_in, in_line)), Some((n_out, out_line))) =
            (s.name, s.ty, s.n_in, s.n_out)
        else {
            return fail(h, FisErrorKind::NoSystem);
        };
        let (Some((n_rules, rules_line)), Some((and, _)), Some((or, _)), Some((imp, _)), Some((agg, _))) =
            (s.n_rules, s.and, s.or, s.imp, s.agg)
        else {
            return fail(h, FisErrorKind::NoSystem);
        };
        let Some((defuzz, defuzz_line)) = s.defuzz else { return fail(h, FisErrorKind::NoSystem) };

        // Sections and their keys.
        let check_var = |lines: &VarLines<NT>, what: &'static str, index: usize, at: usize| -> Res<()> {
            if lines.header == 0 {
                return fail(at, FisErrorKind::MissingSection { what, index: index + 1 });
            }
            let h = lines.header;
            if lines.name == 0 {
                return fail(h, FisErrorKind::MissingKey("Name"));
            }
            if lines.range == 0 {
                return fail(h, FisErrorKind::MissingKey("Range"));
            }
            if lines.num_mfs_line == 0 {
                return fail(h, FisErrorKind::MissingKey("NumMFs"));
            }
            for (k, &l) in lines.mf.iter().enumerate() {
                if k < lines.num_mfs && l == 0 {
                    return fail(h, FisErrorKind::MissingMf(k + 1));
                }
                if k >= lines.num_mfs && l != 0 {
                    return fail(l, FisErrorKind::MfIndex { index: k + 1, count: lines.num_mfs });
                }
            }
            Ok(())
        };
        for (i, lines) in self.in_lines.iter().enumerate().take(n_in) {
            check_var(lines, "Input", i, in_line)?;
        }
        for (o, lines) in self.out_lines.iter().enumerate().take(n_out) {
            check_var(lines, "Output", o, out_line)?;
        }
        if self.rules_header == 0 {
            return fail(rules_line, FisErrorKind::MissingSection { what: "Rules", index: 0 });
        }
        if self.n_rules != n_rules {
            return fail(
                rules_line,
                FisErrorKind::CountMismatch { what: "NumRules", declared: n_rules, found: self.n_rules },
            );
        }

        // Rule indices against the declared term counts.
        for (rule, &line) in self.rules.iter().zip(&self.rule_lines).take(self.n_rules) {
            let bad = |input: bool, variable: usize, lit: Literal, terms: usize| -> Res<()> {
                match lit {
                    Literal::Is(t) | Literal::Not(t) if usize::from(t) >= terms => fail(
                        line,
                        FisErrorKind::NoSuchTerm { input, variable: variable + 1, term: usize::from(t) + 1, terms },
                    ),
                    _ => Ok(()),
                }
            };
            for (i, (&lit, lines)) in rule.antecedent.iter().zip(&self.in_lines).enumerate().take(n_in) {
                bad(true, i, lit, lines.num_mfs)?;
            }
            for (o, (&lit, lines)) in rule.consequent.iter().zip(&self.out_lines).enumerate().take(n_out) {
                bad(false, o, lit, lines.num_mfs)?;
            }
        }

        let locate = |e: &ConfigError| -> usize {
            let var_line = |lines: Option<&VarLines<NT>>, term: Option<usize>| {
                let Some(l) = lines else { return h };
                let line = match term {
                    Some(t) => l.mf.get(t).copied().unwrap_or(0),
                    None if matches!(e.kind, ErrorKind::NoTerms | ErrorKind::TooManyTerms) => l.num_mfs_line,
                    None => l.range,
                };
                if line == 0 { l.header } else { line }
            };
            match e.place {
                Place::Engine if e.kind == ErrorKind::TooFewPoints => defuzz_line,
                Place::Engine => h,
                Place::Input { index, term } => var_line(self.in_lines.get(index), term),
                Place::Output { index, term } => var_line(self.out_lines.get(index), term),
                Place::Rule { index } => self.rule_lines.get(index).copied().unwrap_or(h),
            }
        };
        let config = |e: ConfigError| FisError { line: locate(&e), kind: FisErrorKind::Config(e) };

        let engine = match ty {
            FisType::Mamdani => {
                let d = match defuzz {
                    DefuzzName::Centroid => Defuzz::MATLAB,
                    DefuzzName::Bisector => Defuzz::Bisector { points: 101 },
                    DefuzzName::Mom => Defuzz::MeanOfMaximum { points: 101 },
                    DefuzzName::Som => Defuzz::SmallestOfMaximum { points: 101 },
                    DefuzzName::Lom => Defuzz::LargestOfMaximum { points: 101 },
                    DefuzzName::WtAver | DefuzzName::WtSum => {
                        return fail(defuzz_line, FisErrorKind::MethodForOtherType("DefuzzMethod"));
                    }
                };
                let e = Mamdani::assemble(
                    self.inputs,
                    n_in,
                    self.m_outs,
                    n_out,
                    self.rules,
                    n_rules,
                    Ops { and, or, imp, agg },
                    Options::new(d),
                );
                T::check_mamdani(&e).map_err(config)?;
                FisEngine::Mamdani(e)
            }
            FisType::Sugeno => {
                let method = match defuzz {
                    DefuzzName::WtAver => SugenoMethod::WeightedAverage,
                    DefuzzName::WtSum => SugenoMethod::WeightedSum,
                    _ => return fail(defuzz_line, FisErrorKind::MethodForOtherType("DefuzzMethod")),
                };
                let e = Sugeno::assemble(
                    self.inputs,
                    n_in,
                    self.s_outs,
                    n_out,
                    self.rules,
                    n_rules,
                    (and, or),
                    SugenoOptions::matlab().with_method(method),
                );
                T::check_sugeno(&e).map_err(config)?;
                FisEngine::Sugeno(e)
            }
        };
        Ok(Fis { name, engine })
    }
}
