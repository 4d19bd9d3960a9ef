//! `fuzzydrive codegen`: Rust source of a `const` controller, so firmware needs no parser.
//!
//! The generated item uses fuzzy-core's public `const fn` constructors with the zero-sized
//! operator types (`Min`, `Product`, …) instead of the run-time method enums, and capacities
//! that fit the file exactly. Because the item is a `const`, the compiler runs the engine's
//! configuration checks: generated code that compiles is a valid controller.

use std::fmt::{Debug, Write};

use fuzzy_core::fis::{Fis, FisEngine, FisReal};
use fuzzy_core::{
    AggMethod, AndMethod, Connective, Crisp, Defuzz, ImpMethod, InputPolicy, Literal, Mf, NoFire,
    OrMethod, Rule, SugenoMethod, Variable,
};

use crate::model::Error;

/// A Rust identifier for a `const` made from `name` (upper case, `_` for other characters).
pub fn const_name(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_uppercase()
            } else {
                '_'
            }
        })
        .collect();
    if s.trim_matches('_').is_empty() {
        s = "CONTROLLER".into();
    }
    if s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, '_');
    }
    s
}

/// Whether `s` can name a `const` item.
pub fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    let first_ok = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    first_ok
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && s != "_"
        && !KEYWORDS.contains(&s)
}

const KEYWORDS: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern",
    "false", "fn", "for", "gen", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut",
    "pub", "ref", "return", "self", "Self", "static", "struct", "super", "trait", "true", "type",
    "unsafe", "use", "where", "while",
];

/// The number type's name in Rust.
fn type_name<T: 'static>() -> &'static str {
    if std::any::TypeId::of::<T>() == std::any::TypeId::of::<f32>() {
        "f32"
    } else {
        "f64"
    }
}

fn num<T: Debug>(x: T) -> String {
    format!("{x:?}")
}

/// A formula as the `const` expression that builds it (its postfix operations and
/// constants). Needs `fuzzy-core`'s feature `function` where the code is compiled.
fn formula(f: &fuzzy_core::formula::Formula) -> String {
    use fuzzy_core::formula::{Op, Operand};
    let ops: Vec<String> = f
        .ops()
        .iter()
        .map(|op| match op {
            Op::Load(Operand::Input(i)) => {
                format!("formula::Op::Load(formula::Operand::Input({i}))")
            }
            Op::Load(Operand::Output(i)) => {
                format!("formula::Op::Load(formula::Operand::Output({i}))")
            }
            Op::Load(Operand::Arg) => "formula::Op::Load(formula::Operand::Arg)".to_string(),
            Op::Const(k) => format!("formula::Op::Const({k})"),
            Op::Unary(u) => format!("formula::Op::Unary(formula::Unary::{u:?})"),
            Op::Binary(b) => format!("formula::Op::Binary(formula::Binary::{b:?})"),
        })
        .collect();
    let consts: Vec<String> = f.constants().iter().map(|&c| num(c)).collect();
    format!(
        "Crisp::Function(formula::Formula::new(&[{}], &[{}]))",
        ops.join(", "),
        consts.join(", ")
    )
}

fn mf<T: Debug + Copy>(m: &Mf<T>) -> String {
    let kind = m.kind();
    let params: Vec<String> = (0..m.arity()).filter_map(|i| m.param(i)).map(num).collect();
    if let Mf::Discrete(_) = m {
        // Needs `fuzzy-core`'s feature `discrete` where the code is compiled.
        let points: Vec<String> = params
            .chunks(2)
            .map(|xy| format!("({}, {})", xy[0], xy[1]))
            .collect();
        return format!("Mf::discrete([{}])", points.join(", "));
    }
    format!("Mf::{}({})", kind.constructor(), params.join(", "))
}

fn variable<T: Debug + Copy, const NT: usize>(v: &Variable<T, NT>, out: &mut String) {
    let (lo, hi) = v.range();
    let _ = write!(
        out,
        "            Variable::with_terms({:?}, {}, {}, &[",
        v.name().as_str(),
        num(lo),
        num(hi)
    );
    if v.terms().is_empty() {
        out.push_str("]),\n");
        return;
    }
    out.push('\n');
    for t in v.terms() {
        let _ = writeln!(
            out,
            "                Term::new({:?}, {}),",
            t.name.as_str(),
            mf(&t.mf)
        );
    }
    out.push_str("            ]),\n");
}

fn literals(lits: &[Literal]) -> String {
    let parts: Vec<String> = lits
        .iter()
        .map(|l| match l {
            Literal::Any => "Literal::Any".to_string(),
            Literal::Is(t) => format!("Literal::Is({t})"),
            Literal::Not(t) => format!("Literal::Not({t})"),
            // Needs `fuzzy-core`'s feature `hedges` where the code is compiled.
            Literal::Hedged(t, h) => {
                let names: Vec<String> = h.iter().map(|h| format!("Hedge::{h:?}")).collect();
                format!("Literal::Hedged({t}, Hedges::new(&[{}]))", names.join(", "))
            }
            // A literal of a later fuzzy-core: its `Debug` text, which does not compile, so
            // the generated code fails loudly rather than meaning something else.
            other => format!("{other:?}"),
        })
        .collect();
    format!("[{}]", parts.join(", "))
}

fn rules<T: FisReal, const NI: usize, const NO: usize>(
    rs: &[Rule<T, NI, NO>],
    n_in: usize,
    n_out: usize,
    out: &mut String,
) {
    out.push_str("        [\n");
    for r in rs {
        let _ = write!(
            out,
            "            Rule::new({}, {})",
            literals(&r.antecedent()[..n_in]),
            literals(&r.consequent()[..n_out])
        );
        if r.connective() == Connective::Or {
            out.push_str(".with_connective(Connective::Or)");
        }
        // Needs `fuzzy-core`'s feature `chained` where the code is compiled.
        if r.links()[..n_out].iter().any(|l| *l != Literal::Any) {
            let _ = write!(out, ".with_links({})", literals(&r.links()[..n_out]));
        }
        if r.weight() != T::ONE {
            let _ = write!(out, ".with_weight({})", num(r.weight()));
        }
        out.push_str(",\n");
    }
    out.push_str("        ],\n");
}

fn and_name(a: AndMethod) -> &'static str {
    match a {
        AndMethod::Min => "Min",
        AndMethod::Product => "Product",
        AndMethod::EinsteinProduct => "EinsteinProduct",
        AndMethod::HamacherProduct => "HamacherProduct",
        AndMethod::BoundedDifference => "BoundedDifference",
        AndMethod::DrasticProduct => "DrasticProduct",
        AndMethod::NilpotentMinimum => "NilpotentMinimum",
    }
}
fn or_name(o: OrMethod) -> &'static str {
    match o {
        OrMethod::Max => "Max",
        OrMethod::ProbOr => "ProbOr",
        OrMethod::BoundedSum => "BoundedSum",
        OrMethod::EinsteinSum => "EinsteinSum",
        OrMethod::HamacherSum => "HamacherSum",
        OrMethod::DrasticSum => "DrasticSum",
        OrMethod::NilpotentMaximum => "NilpotentMaximum",
        OrMethod::NormalizedSum => "NormalizedSum",
    }
}
fn imp_name(i: ImpMethod) -> &'static str {
    match i {
        ImpMethod::Min => "Min",
        ImpMethod::Product => "Product",
        ImpMethod::EinsteinProduct => "EinsteinProduct",
        ImpMethod::HamacherProduct => "HamacherProduct",
        ImpMethod::BoundedDifference => "BoundedDifference",
        ImpMethod::DrasticProduct => "DrasticProduct",
        ImpMethod::NilpotentMinimum => "NilpotentMinimum",
    }
}
fn agg_name(g: AggMethod) -> &'static str {
    match g {
        AggMethod::Max => "Max",
        AggMethod::Sum => "Sum",
        AggMethod::ProbOr => "ProbOr",
        AggMethod::BoundedSum => "BoundedSum",
        AggMethod::EinsteinSum => "EinsteinSum",
        AggMethod::HamacherSum => "HamacherSum",
        AggMethod::DrasticSum => "DrasticSum",
        AggMethod::NilpotentMaximum => "NilpotentMaximum",
        AggMethod::NormalizedSum => "NormalizedSum",
    }
}

fn defuzz(d: Defuzz) -> String {
    match d {
        Defuzz::ExactCentroid => "Defuzz::ExactCentroid".into(),
        Defuzz::Centroid { points } => format!("Defuzz::Centroid {{ points: {points} }}"),
        Defuzz::Bisector { points } => format!("Defuzz::Bisector {{ points: {points} }}"),
        Defuzz::MeanOfMaximum { points } => format!("Defuzz::MeanOfMaximum {{ points: {points} }}"),
        Defuzz::SmallestOfMaximum { points } => {
            format!("Defuzz::SmallestOfMaximum {{ points: {points} }}")
        }
        Defuzz::LargestOfMaximum { points } => {
            format!("Defuzz::LargestOfMaximum {{ points: {points} }}")
        }
    }
}

/// The math backend a generated controller is built with (its last type parameter).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MathBackend {
    /// `NoMath`: piecewise-linear shapes only, nothing linked.
    None,
    /// `Libm` (the `fuzzy-core` feature `libm`, on by default).
    Libm,
    /// `Micromath` (the `fuzzy-core` feature `micromath`: smaller, approximate).
    Micromath,
}

impl MathBackend {
    fn type_name(self) -> &'static str {
        match self {
            Self::None => "NoMath",
            Self::Libm => "Libm",
            Self::Micromath => "Micromath",
        }
    }
}

/// The first thing of `fis` that needs a math backend, described for a message (`input 1
/// 'x', term 2 'g'`): a smooth shape, a Tsukamoto inverse with a logarithm or square root, a
/// hedge with a square root.
fn first_smooth<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    fis: &Fis<T, NI, NO, NT, NR>,
) -> Option<String> {
    let find = |what: &str, vars: &mut dyn Iterator<Item = &Variable<T, NT>>| {
        vars.enumerate().find_map(|(i, v)| {
            v.terms().iter().enumerate().find_map(|(k, t)| {
                (!t.mf.is_piecewise_linear()).then(|| {
                    format!(
                        "{what} {} '{}', term {} '{}' ({})",
                        i + 1,
                        v.name(),
                        k + 1,
                        t.name,
                        t.mf.kind().matlab_name()
                    )
                })
            })
        })
    };
    let inputs = find("input", &mut fis.inputs().iter());
    let shapes = match &fis.engine {
        FisEngine::Mamdani(m) => inputs.or_else(|| find("output", &mut m.outputs().iter())),
        FisEngine::Sugeno(s) => inputs.or_else(|| {
            // A Tsukamoto term whose inverse takes a logarithm or a square root.
            s.outputs().iter().enumerate().find_map(|(o, v)| {
                v.terms().iter().enumerate().find_map(|(k, t)| match t.f {
                    Crisp::Tsukamoto(mf) if mf.tsukamoto_needs_math() => Some(format!(
                        "output {} '{}', term {} '{}' (its Tsukamoto inverse)",
                        o + 1,
                        v.name(),
                        k + 1,
                        t.name
                    )),
                    _ => None,
                })
            })
        }),
        // (`generate` refuses a hybrid system, and any other.)
        _ => inputs,
    };
    shapes.or_else(|| {
        // A hedge that takes a square root (`somewhat`, `seldom`).
        let rules: Vec<(Vec<Literal>, Vec<Literal>)> = fis
            .rules()
            .iter()
            .map(|r| {
                (
                    r.antecedent().to_vec(),
                    [&r.consequent()[..], r.links()].concat(),
                )
            })
            .collect();
        rules.iter().enumerate().find_map(|(r, (a, c))| {
            a.iter()
                .chain(c)
                .any(|l| matches!(l, Literal::Hedged(_, h) if h.needs_math()))
                .then(|| format!("rule {}, a hedge somewhat or seldom", r + 1))
        })
    })
}

/// `.with_inputs(..)` and `.with_no_fire(..)` for options other than MATLAB's.
fn policies<T: Debug + Copy + PartialEq>(inputs: InputPolicy, no_fire: &[NoFire<T>]) -> String {
    let mut s = String::new();
    if inputs == InputPolicy::Clamp {
        s.push_str(".with_inputs(InputPolicy::Clamp)");
    }
    let text = |nf: &NoFire<T>| match nf {
        NoFire::Midpoint => "NoFire::Midpoint".to_string(),
        NoFire::Hold => "NoFire::Hold".to_string(),
        NoFire::Value(v) => format!("NoFire::Value({})", num(*v)),
    };
    if let Some(first) = no_fire.first() {
        if no_fire.iter().all(|nf| nf == first) {
            if *first != NoFire::Midpoint {
                let _ = write!(s, ".with_no_fire_all({})", text(first));
            }
        } else {
            for (o, nf) in no_fire.iter().enumerate() {
                if *nf != NoFire::Midpoint {
                    let _ = write!(s, ".with_no_fire({o}, {})", text(nf));
                }
            }
        }
    }
    s
}

/// Whether `s` is a Rust path such as `::fuzzy_core` or `fuzzydrive::fuzzy_core`.
pub fn is_path(s: &str) -> bool {
    let s = s.strip_prefix("::").unwrap_or(s);
    !s.is_empty()
        && s.split("::")
            .all(|seg| is_identifier(seg) || matches!(seg, "crate" | "self" | "super"))
}

/// The path of `fuzzy-core` in generated code by default.
pub const FUZZY_CORE: &str = "::fuzzy_core";

/// Rust source of `pub const <ident>: …` equal to `fis` (the same engine with zero-sized
/// operators, its input and no-fire policies), with a header that names `source`.
/// `math` is the backend (default: [`MathBackend::None`] when every shape is piecewise
/// linear, else [`MathBackend::Libm`]); `krate` the path of `fuzzy-core` in the code that
/// includes it ([`FUZZY_CORE`], or `fuzzydrive::fuzzy_core` in a crate that depends on the
/// facade only).
///
/// # Errors
/// If `ident` is not a Rust identifier or `krate` not a path, or `math` is
/// [`MathBackend::None`] and a shape is smooth (the message names it).
pub fn generate<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    fis: &Fis<T, NI, NO, NT, NR>,
    ident: &str,
    source: &str,
    math: Option<MathBackend>,
    krate: &str,
) -> Result<String, Error>
where
    T: FisReal + 'static,
{
    if !is_identifier(ident) {
        return Err(Error::new(format!(
            "'{ident}' is not a Rust identifier for the const item"
        )));
    }
    if !is_path(krate) {
        return Err(Error::new(format!(
            "--crate '{krate}': not a Rust path (for example fuzzydrive::fuzzy_core)"
        )));
    }
    let k = krate;
    let smooth = first_smooth(fis);
    let math = match (math, &smooth) {
        (Some(MathBackend::None), Some(at)) => {
            return Err(Error::new(format!(
                "--math none: {at} needs a math backend (--math libm or micromath)"
            )));
        }
        (Some(m), _) => m,
        (None, None) => MathBackend::None,
        (None, Some(_)) => MathBackend::Libm,
    };
    let m_ty = math.type_name();
    let ty = type_name::<T>();
    let n_in = fis.inputs().len();
    let n_out = fis.n_outputs();
    let n_rules = fis.n_rules();
    let max_terms = |counts: &mut dyn Iterator<Item = usize>| counts.max().unwrap_or(1);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "// Generated by `fuzzydrive codegen` from {source} (FIS '{}'); regenerate rather than edit.",
        fis.name.as_str().replace(['\n', '\r'], " ")
    );
    s.push_str(
        "// The item is a `const`: the compiler runs fuzzy-core's configuration checks, so an\n",
    );
    s.push_str(
        "// invalid controller fails to build. Needs the `fuzzy-core` crate (no_std, no heap)",
    );
    s.push_str(match math {
        MathBackend::None => {
            ";\n// every shape is piecewise linear: no math backend (`NoMath`) is linked.\n\n"
        }
        MathBackend::Libm => {
            " with its\n// feature `libm` (the default) for the smooth shapes.\n\n"
        }
        MathBackend::Micromath => {
            " with its\n// feature `micromath` for the smooth shapes (approximate, smaller).\n\n"
        }
    });
    let inputs_doc: Vec<String> = fis
        .inputs()
        .iter()
        .map(|v| format!("`{}` [{:?}, {:?}]", v.name(), v.range().0, v.range().1))
        .collect();
    let discrete = fis
        .inputs()
        .iter()
        .chain(fis.mamdani_outputs())
        .flat_map(|v| v.terms())
        .any(|t| matches!(t.mf, Mf::Discrete(_)));
    if discrete {
        s.push_str("// Its `Discrete` terms need fuzzy-core's feature `discrete`.\n\n");
    }
    let formulas = match &fis.engine {
        FisEngine::Sugeno(e) => e
            .outputs()
            .iter()
            .flat_map(|v| v.terms())
            .any(|t| matches!(t.f, Crisp::Function(_))),
        _ => false,
    };
    if formulas {
        s.push_str("// Its `Function` terms need fuzzy-core's feature `function`.\n\n");
    }
    match &fis.engine {
        FisEngine::Hybrid(_) => {
            return Err(Error::new(format!(
                "'{}' is a hybrid system (Mamdani and Takagi-Sugeno outputs): codegen writes one `const` engine, a Mamdani or a Sugeno one; split the system into two files, one per kind",
                fis.name
            )));
        }
        FisEngine::Mamdani(m) => {
            let nt = max_terms(
                &mut m
                    .inputs()
                    .iter()
                    .chain(m.outputs())
                    .map(|v| v.terms().len()),
            )
            .max(1);
            let ops = m.ops();
            let (a, o, i, g) = (
                and_name(ops.and),
                or_name(ops.or),
                imp_name(ops.imp),
                agg_name(ops.agg),
            );
            let outputs_doc: Vec<String> = m
                .outputs()
                .iter()
                .map(|v| format!("`{}` [{:?}, {:?}]", v.name(), v.range().0, v.range().1))
                .collect();
            let _ = writeln!(
                s,
                "/// Mamdani controller `{}`: inputs {}; outputs {}; {n_rules} rules; {}.",
                fis.name,
                inputs_doc.join(", "),
                outputs_doc.join(", "),
                crate::model::defuzz_name(m.defuzz())
            );
            let _ = writeln!(
                s,
                "pub const {ident}: {k}::Mamdani<{ty}, {n_in}, {n_out}, {nt}, {n_rules}, {k}::Ops<{k}::{a}, {k}::{o}, {k}::{i}, {k}::{g}>, {k}::{m_ty}> = {{"
            );
            let _ = write!(
                s,
                "    use {k}::*;\n    Mamdani::<{ty}, {n_in}, {n_out}, {nt}, {n_rules}, Ops<{a}, {o}, {i}, {g}>, {m_ty}>::new(\n        [\n"
            );
            for v in m.inputs() {
                variable(v, &mut s);
            }
            s.push_str("        ],\n        [\n");
            for v in m.outputs() {
                variable(v, &mut s);
            }
            s.push_str("        ],\n");
            rules(m.rules(), n_in, n_out, &mut s);
            let _ = writeln!(
                s,
                "        Ops {{ and: {a}, or: {o}, imp: {i}, agg: {g} }},"
            );
            let _ = writeln!(
                s,
                "        Options::new({}){},",
                defuzz(m.defuzz()),
                policies(m.input_policy(), &m.no_fire()[..n_out])
            );
            s.push_str("    )\n");
            floor(m.firing_floor(), &mut s);
            activation(fis.activation(), &mut s);
            s.push_str("};\n");
        }
        FisEngine::Sugeno(e) => {
            let nt = max_terms(
                &mut e
                    .inputs()
                    .iter()
                    .map(|v| v.terms().len())
                    .chain(e.outputs().iter().map(|v| v.terms().len())),
            )
            .max(1);
            let (a, o) = (and_name(e.ops().and), or_name(e.ops().or));
            let outputs_doc: Vec<String> = e
                .outputs()
                .iter()
                .map(|v| format!("`{}` [{:?}, {:?}]", v.name(), v.range().0, v.range().1))
                .collect();
            let _ = writeln!(
                s,
                "/// Sugeno controller `{}`: inputs {}; outputs {}; {n_rules} rules; {:?}.",
                fis.name,
                inputs_doc.join(", "),
                outputs_doc.join(", "),
                e.method()
            );
            let _ = writeln!(
                s,
                "pub const {ident}: {k}::Sugeno<{ty}, {n_in}, {n_out}, {nt}, {n_rules}, {k}::AndOr<{k}::{a}, {k}::{o}>, {k}::{m_ty}> = {{"
            );
            let _ = write!(
                s,
                "    use {k}::*;\n    Sugeno::<{ty}, {n_in}, {n_out}, {nt}, {n_rules}, AndOr<{a}, {o}>, {m_ty}>::new(\n        [\n"
            );
            for v in e.inputs() {
                variable(v, &mut s);
            }
            s.push_str("        ],\n        [\n");
            for v in e.outputs() {
                let (lo, hi) = v.range();
                let _ = writeln!(
                    s,
                    "            SugenoOutput::with_terms({:?}, {}, {}, &[",
                    v.name().as_str(),
                    num(lo),
                    num(hi)
                );
                for t in v.terms() {
                    let f = match t.f {
                        Crisp::Constant(c) => format!("Crisp::Constant({})", num(c)),
                        Crisp::Tsukamoto(m) => format!("Crisp::Tsukamoto({})", mf(&m)),
                        Crisp::Linear { coeffs, offset } => {
                            let cs: Vec<String> = coeffs[..n_in].iter().map(|&c| num(c)).collect();
                            format!(
                                "Crisp::Linear {{ coeffs: [{}], offset: {} }}",
                                cs.join(", "),
                                num(offset)
                            )
                        }
                        Crisp::Function(f) => formula(&f),
                        // A term of a later fuzzy-core: its `Debug` text, which does not
                        // compile, so that the generated code cannot silently differ.
                        other => format!("{other:?}"),
                    };
                    let _ = writeln!(
                        s,
                        "                SugenoTerm::new({:?}, {f}),",
                        t.name.as_str()
                    );
                }
                s.push_str("            ]),\n");
            }
            s.push_str("        ],\n");
            rules(e.rules(), n_in, n_out, &mut s);
            let _ = writeln!(s, "        AndOr {{ and: {a}, or: {o} }},");
            let method = match e.method() {
                SugenoMethod::WeightedAverage => "SugenoMethod::WeightedAverage",
                SugenoMethod::WeightedSum => "SugenoMethod::WeightedSum",
            };
            let _ = writeln!(
                s,
                "        SugenoOptions::matlab().with_method({method}){},",
                policies(e.input_policy(), &e.no_fire()[..n_out])
            );
            s.push_str("    )\n");
            floor(e.firing_floor(), &mut s);
            activation(fis.activation(), &mut s);
            s.push_str("};\n");
        }
        _ => {
            return Err(Error::new(format!(
                "'{}': codegen writes Mamdani and Sugeno systems only",
                fis.name
            )));
        }
    }
    Ok(s)
}

/// `.with_firing_floor(x)` for an engine that has one (a system read from FLL fires rules
/// as fuzzylite does).
/// `.with_activation(…)` for an engine whose activation method is not fuzzylite's `General`
/// (needs `fuzzy-core`'s feature `activation` where the code is compiled).
fn activation<T: Debug + Copy>(a: fuzzy_core::activation::Activation<T>, s: &mut String) {
    use fuzzy_core::activation::Activation as A;
    let text = match a {
        A::General => return,
        A::First { rules, threshold } => {
            format!("First {{ rules: {rules}, threshold: {} }}", num(threshold))
        }
        A::Last { rules, threshold } => {
            format!("Last {{ rules: {rules}, threshold: {} }}", num(threshold))
        }
        A::Highest { rules } => format!("Highest {{ rules: {rules} }}"),
        A::Lowest { rules } => format!("Lowest {{ rules: {rules} }}"),
        A::Proportional => "Proportional".to_string(),
        A::Threshold { comparison, value } => format!(
            "Threshold {{ comparison: activation::Comparison::{comparison:?}, value: {} }}",
            num(value)
        ),
    };
    let _ = writeln!(s, "    .with_activation(activation::Activation::{text})");
}

fn floor<T: Debug + Copy>(floor: Option<T>, s: &mut String) {
    if let Some(x) = floor {
        let _ = writeln!(s, "    .with_firing_floor({})", num(x));
    }
}
