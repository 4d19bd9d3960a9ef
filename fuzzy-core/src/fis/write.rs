//! The `.fis` writer, in the layout of MATLAB's `writefis`.

use core::fmt::{self, Write};

use super::{Fis, FisEngine, FisReal, MatlabName};
use crate::defuzz::Defuzz;
use crate::mamdani::Mamdani;
use crate::mf::Mf;
use crate::name::Name;
use crate::rule::{Connective, Literal, Rule};
use crate::sugeno::{Crisp, Sugeno, SugenoMethod};
use crate::variable::Variable;

/// Writes `fis` as `.fis` text (see [`write_mamdani`] and [`write_sugeno`]).
///
/// # Errors
/// If `out` fails, or a name contains a line break (which the format cannot hold).
pub fn write<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M>(
    fis: &Fis<T, NI, NO, NT, NR, M>,
    out: &mut impl Write,
) -> fmt::Result {
    match &fis.engine {
        FisEngine::Mamdani(e) => write_mamdani(&fis.name, e, out),
        FisEngine::Sugeno(e) => write_sugeno(&fis.name, e, out),
    }
}

/// Writes a Mamdani engine (with any operator types that have a MATLAB name) as `.fis` text
/// named `name`.
///
/// What the format cannot hold is not written: the number of defuzzification points (MATLAB
/// passes it to `evalfis`; the exact centroid is written as `centroid`), the input policy and
/// the no-fire policies. Reading the text back therefore gives the same engine with MATLAB's
/// options (101-point defuzzification, inputs as they are, midpoint when no rule fires). The
/// shapes MATLAB lacks are written as `fuzzydrive_leftshoulder`, `fuzzydrive_rightshoulder`,
/// `fuzzydrive_rectangle` and `fuzzydrive_singleton`, which [`super::parse`] reads back but
/// MATLAB does not know. [`crate::OrMethod::BoundedSum`] is written as `sum`.
///
/// # Errors
/// If `out` fails, or a name contains a line break.
pub fn write_mamdani<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, A, O, I, G, M>(
    name: &Name,
    e: &Mamdani<T, NI, NO, NT, NR, A, O, I, G, M>,
    out: &mut impl Write,
) -> fmt::Result
where
    T: FisReal,
    A: MatlabName,
    O: MatlabName,
    I: MatlabName,
    G: MatlabName,
{
    let w = &mut Out(out);
    let ops = e.ops();
    let defuzz = match e.defuzz() {
        Defuzz::ExactCentroid | Defuzz::Centroid { .. } => "centroid",
        Defuzz::Bisector { .. } => "bisector",
        Defuzz::MeanOfMaximum { .. } => "mom",
        Defuzz::SmallestOfMaximum { .. } => "som",
        Defuzz::LargestOfMaximum { .. } => "lom",
    };
    let methods = [
        ops.and.matlab_name(),
        ops.or.matlab_name(),
        ops.imp.matlab_name(),
        ops.agg.matlab_name(),
        defuzz,
    ];
    w.system(name, "mamdani", e.inputs().len(), e.outputs().len(), e.rules().len(), methods)?;
    for (i, v) in e.inputs().iter().enumerate() {
        w.variable("Input", i, v)?;
    }
    for (o, v) in e.outputs().iter().enumerate() {
        w.variable("Output", o, v)?;
    }
    w.rules(e.rules(), e.inputs().len(), e.outputs().len())
}

/// Writes a Sugeno engine as `.fis` text named `name`. `ImpMethod` and `AggMethod`, which
/// Sugeno systems do not use, are written as MATLAB's `prod` and `sum`; the input and
/// no-fire policies are not written (see [`write_mamdani`]).
///
/// # Errors
/// If `out` fails, or a name contains a line break.
pub fn write_sugeno<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, A, O, M>(
    name: &Name,
    e: &Sugeno<T, NI, NO, NT, NR, A, O, M>,
    out: &mut impl Write,
) -> fmt::Result
where
    T: FisReal,
    A: MatlabName + Copy,
    O: MatlabName + Copy,
{
    let w = &mut Out(out);
    let method = match e.method() {
        SugenoMethod::WeightedAverage => "wtaver",
        SugenoMethod::WeightedSum => "wtsum",
    };
    let methods = [e.and.matlab_name(), e.or.matlab_name(), "prod", "sum", method];
    let n_in = e.inputs().len();
    w.system(name, "sugeno", n_in, e.outputs().len(), e.rules().len(), methods)?;
    for (i, v) in e.inputs().iter().enumerate() {
        w.variable("Input", i, v)?;
    }
    for (o, v) in e.outputs().iter().enumerate() {
        w.section("Output", o, &v.name, v.lo, v.hi, v.terms().len())?;
        for (k, term) in v.terms().iter().enumerate() {
            w.mf_head(k, &term.name)?;
            match term.f {
                Crisp::Constant(c) => {
                    w.0.write_str("'constant',[")?;
                    w.num(c)?;
                }
                Crisp::Linear { coeffs, offset } => {
                    w.0.write_str("'linear',[")?;
                    for &c in coeffs.iter().take(n_in) {
                        w.num(c)?;
                        w.0.write_char(' ')?;
                    }
                    w.num(offset)?;
                }
            }
            w.0.write_str("]\n")?;
        }
    }
    w.rules(e.rules(), n_in, e.outputs().len())
}

/// The MATLAB (or fuzzydrive) type name of a shape, its parameters and how many there are.
fn shape<T: Copy>(mf: &Mf<T>) -> (&'static str, [T; 4], usize) {
    match *mf {
        Mf::Triangle { a, b, c } => ("trimf", [a, b, c, c], 3),
        Mf::Trapezoid { a, b, c, d } => ("trapmf", [a, b, c, d], 4),
        Mf::LeftShoulder { b, c } => ("fuzzydrive_leftshoulder", [b, c, c, c], 2),
        Mf::RightShoulder { a, b } => ("fuzzydrive_rightshoulder", [a, b, b, b], 2),
        Mf::Rectangle { a, b } => ("fuzzydrive_rectangle", [a, b, b, b], 2),
        Mf::Singleton { c } => ("fuzzydrive_singleton", [c, c, c, c], 1),
        Mf::Gauss { sigma, c } => ("gaussmf", [sigma, c, c, c], 2),
        Mf::Gauss2 { sigma1, c1, sigma2, c2 } => ("gauss2mf", [sigma1, c1, sigma2, c2], 4),
        Mf::Bell { a, b, c } => ("gbellmf", [a, b, c, c], 3),
        Mf::Sigmoid { a, c } => ("sigmf", [a, c, c, c], 2),
        Mf::DiffSigmoid { a1, c1, a2, c2 } => ("dsigmf", [a1, c1, a2, c2], 4),
        Mf::ProdSigmoid { a1, c1, a2, c2 } => ("psigmf", [a1, c1, a2, c2], 4),
        Mf::Pi { a, b, c, d } => ("pimf", [a, b, c, d], 4),
        Mf::S { a, b } => ("smf", [a, b, b, b], 2),
        Mf::Z { a, b } => ("zmf", [a, b, b, b], 2),
    }
}

struct Out<'a, W: ?Sized>(&'a mut W);

impl<W: Write + ?Sized> Out<'_, W> {
    fn num<T: FisReal>(&mut self, x: T) -> fmt::Result {
        let mut adapter = Adapter(&mut *self.0);
        x.write_decimal(&mut adapter)
    }

    /// `'name'` with `''` for a quote.
    fn name(&mut self, name: &Name) -> fmt::Result {
        let s = name.as_str();
        if s.contains(['\n', '\r']) {
            return Err(fmt::Error);
        }
        self.0.write_char('\'')?;
        for (i, part) in s.split('\'').enumerate() {
            if i > 0 {
                self.0.write_str("''")?;
            }
            self.0.write_str(part)?;
        }
        self.0.write_char('\'')
    }

    fn system(
        &mut self,
        name: &Name,
        ty: &str,
        n_in: usize,
        n_out: usize,
        n_rules: usize,
        [and, or, imp, agg, defuzz]: [&str; 5],
    ) -> fmt::Result {
        self.0.write_str("[System]\nName=")?;
        self.name(name)?;
        write!(self.0, "\nType='{ty}'\nVersion=2.0\nNumInputs={n_in}\nNumOutputs={n_out}\nNumRules={n_rules}\n")?;
        write!(
            self.0,
            "AndMethod='{and}'\nOrMethod='{or}'\nImpMethod='{imp}'\nAggMethod='{agg}'\nDefuzzMethod='{defuzz}'\n"
        )
    }

    fn section<T: FisReal>(&mut self, what: &str, index: usize, name: &Name, lo: T, hi: T, n: usize) -> fmt::Result {
        write!(self.0, "\n[{what}{}]\nName=", index + 1)?;
        self.name(name)?;
        self.0.write_str("\nRange=[")?;
        self.num(lo)?;
        self.0.write_char(' ')?;
        self.num(hi)?;
        writeln!(self.0, "]\nNumMFs={n}")
    }

    fn mf_head(&mut self, k: usize, name: &Name) -> fmt::Result {
        write!(self.0, "MF{}=", k + 1)?;
        self.name(name)?;
        self.0.write_char(':')
    }

    fn variable<T: FisReal, const NT: usize>(&mut self, what: &str, index: usize, v: &Variable<T, NT>) -> fmt::Result {
        self.section(what, index, &v.name, v.lo, v.hi, v.terms().len())?;
        for (k, term) in v.terms().iter().enumerate() {
            self.mf_head(k, &term.name)?;
            let (ty, p, n) = shape(&term.mf);
            write!(self.0, "'{ty}',[")?;
            for (j, &x) in p.iter().take(n).enumerate() {
                if j > 0 {
                    self.0.write_char(' ')?;
                }
                self.num(x)?;
            }
            self.0.write_str("]\n")?;
        }
        Ok(())
    }

    fn rules<T: FisReal, const NI: usize, const NO: usize>(
        &mut self,
        rules: &[Rule<T, NI, NO>],
        n_in: usize,
        n_out: usize,
    ) -> fmt::Result {
        self.0.write_str("\n[Rules]\n")?;
        for rule in rules {
            let index = |lit: &Literal| match *lit {
                Literal::Any => 0,
                Literal::Is(t) => i32::from(t) + 1,
                Literal::Not(t) => -(i32::from(t) + 1),
            };
            for (j, lit) in rule.antecedent.iter().take(n_in).enumerate() {
                if j > 0 {
                    self.0.write_char(' ')?;
                }
                write!(self.0, "{}", index(lit))?;
            }
            self.0.write_str(",")?;
            for lit in rule.consequent.iter().take(n_out) {
                write!(self.0, " {}", index(lit))?;
            }
            self.0.write_str(" (")?;
            self.num(rule.weight)?;
            let conn = match rule.connective {
                Connective::And => 1,
                Connective::Or => 2,
            };
            writeln!(self.0, ") : {conn}")?;
        }
        Ok(())
    }
}

/// Lets a `W: Write + ?Sized` be used as `&mut dyn Write`.
struct Adapter<'a, W: ?Sized>(&'a mut W);

impl<W: Write + ?Sized> Write for Adapter<'_, W> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        self.0.write_str(s)
    }
}
