//! The `.fis` writer, in the layout of MATLAB's `writefis`.

use core::fmt::{self, Write};

use super::{Fis, FisEngine, FisReal, OperatorName};
use crate::defuzz::Defuzz;
use crate::mamdani::Mamdani;
use crate::name::Name;
use crate::ops::{AndOr, Ops};
use crate::rule::{Connective, Literal, Rule};
use crate::sugeno::{Crisp, Sugeno, SugenoMethod};
use crate::variable::Variable;

/// Writes `fis` as `.fis` text (see [`write_mamdani`] and [`write_sugeno`]).
///
/// # Errors
/// If `out` fails, or a name contains a control character such as a line break (which the
/// format cannot hold, and the parser rejects).
pub fn write<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize, M>(
    fis: &Fis<T, NI, NO, NT, NR, M>,
    out: &mut impl Write,
) -> fmt::Result {
    // `.fis` has no activation method: every rule fires (fuzzylite's `General`; write FLL).
    #[cfg(feature = "activation")]
    {
        use crate::activation::Activation;
        let general = match &fis.engine {
            FisEngine::Mamdani(e) => matches!(e.base.activation, Activation::General),
            FisEngine::Sugeno(e) => matches!(e.base.activation, Activation::General),
            // (Always: `FisHybrid::try_new`.)
            #[cfg(feature = "hybrid")]
            FisEngine::Hybrid(_) => true,
        };
        if !general {
            return Err(fmt::Error);
        }
    }
    match &fis.engine {
        FisEngine::Mamdani(e) => write_mamdani(&fis.name, e, out),
        FisEngine::Sugeno(e) => write_sugeno(&fis.name, e, out),
        #[cfg(feature = "hybrid")]
        FisEngine::Hybrid(h) => write_hybrid(&fis.name, h, out),
    }
}

/// Writes a hybrid system (feature `hybrid`) as fuzzylite's `Type='hybrid'` `.fis` text named
/// `name`: the Mamdani engine's methods in `[System]`, each output as its engine's writer
/// writes it, the rules in order.
///
/// # Errors
/// If `out` fails, a name contains a control character (see [`write()`]), the
/// Takagi-Sugeno outputs take the weighted sum (one `DefuzzMethod` names the Mamdani
/// outputs' defuzzifier; the reader gives the others the weighted average), or one of them
/// has Tsukamoto terms (shapes, which would read back as a Mamdani output).
#[cfg(feature = "hybrid")]
pub fn write_hybrid<
    T: FisReal,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    M,
>(
    name: &Name,
    h: &super::FisHybrid<T, NI, NO, NT, NR, M>,
    out: &mut impl Write,
) -> fmt::Result {
    let (m, s) = (h.mamdani(), h.sugeno());
    // (`.fis` tells a weighted output by its crisp terms: Tsukamoto shapes would read back as
    // a Mamdani output.)
    let tsukamoto = s
        .outputs()
        .iter()
        .zip(h.weighted())
        .any(|(v, &w)| w && v.terms().iter().any(|t| matches!(t.f, Crisp::Tsukamoto(_))));
    if s.method() != SugenoMethod::WeightedAverage || tsukamoto {
        return Err(fmt::Error);
    }
    let w = &mut Out(out);
    let ops = m.ops();
    let methods = [
        ops.and.matlab_name(),
        ops.or.matlab_name(),
        ops.imp.matlab_name(),
        ops.agg.matlab_name(),
        defuzz_name(m.defuzz()),
    ];
    let counts = (m.outputs().len(), h.rules().len());
    w.system_and_inputs(name, "hybrid", m.inputs(), counts, methods)?;
    for (o, (v, weighted)) in m.outputs().iter().zip(h.weighted()).enumerate() {
        match s.outputs().get(o) {
            Some(sv) if *weighted => {
                w.sugeno_output(o, sv, m.inputs(), s.outputs())?;
            }
            _ => w.variable("Output", o, v)?,
        }
    }
    w.rules(h.rules(), m.inputs().len(), m.outputs().len())
}

/// `DefuzzMethod` of a Mamdani defuzzifier.
fn defuzz_name(d: Defuzz) -> &'static str {
    match d {
        Defuzz::ExactCentroid | Defuzz::Centroid { .. } => "centroid",
        Defuzz::Bisector { .. } => "bisector",
        Defuzz::MeanOfMaximum { .. } => "mom",
        Defuzz::SmallestOfMaximum { .. } => "som",
        Defuzz::LargestOfMaximum { .. } => "lom",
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
/// If `out` fails, or a name contains a control character (see [`write()`]).
pub fn write_mamdani<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    A,
    O,
    I,
    G,
    M,
>(
    name: &Name,
    e: &Mamdani<T, NI, NO, NT, NR, Ops<A, O, I, G>, M>,
    out: &mut impl Write,
) -> fmt::Result
where
    T: FisReal,
    A: OperatorName,
    O: OperatorName,
    I: OperatorName,
    G: OperatorName,
{
    let w = &mut Out(out);
    let ops = e.ops();
    let defuzz = defuzz_name(e.defuzz());
    let methods = [
        ops.and.matlab_name(),
        ops.or.matlab_name(),
        ops.imp.matlab_name(),
        ops.agg.matlab_name(),
        defuzz,
    ];
    let counts = (e.outputs().len(), e.rules().len());
    w.system_and_inputs(name, "mamdani", e.inputs(), counts, methods)?;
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
/// If `out` fails, or a name contains a control character (see [`write()`]).
pub fn write_sugeno<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    A,
    O,
    M,
>(
    name: &Name,
    e: &Sugeno<T, NI, NO, NT, NR, AndOr<A, O>, M>,
    out: &mut impl Write,
) -> fmt::Result
where
    T: FisReal,
    A: OperatorName,
    O: OperatorName,
{
    let w = &mut Out(out);
    let method = match e.method() {
        SugenoMethod::WeightedAverage => "wtaver",
        SugenoMethod::WeightedSum => "wtsum",
    };
    let methods = [
        e.ops().and.matlab_name(),
        e.ops().or.matlab_name(),
        "prod",
        "sum",
        method,
    ];
    let n_in = e.inputs().len();
    let counts = (e.outputs().len(), e.rules().len());
    // fuzzylite's `Type='tsukamoto'`: output shapes inverted at the rule's strength.
    let tsukamoto = e
        .outputs()
        .iter()
        .any(|v| v.terms().iter().any(|t| matches!(t.f, Crisp::Tsukamoto(_))));
    let ty = if tsukamoto { "tsukamoto" } else { "sugeno" };
    w.system_and_inputs(name, ty, e.inputs(), counts, methods)?;
    for (o, v) in e.outputs().iter().enumerate() {
        w.sugeno_output(o, v, e.inputs(), e.outputs())?;
    }
    w.rules(e.rules(), n_in, e.outputs().len())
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
        // What the parser reads back: a line break ends the line, and other control
        // characters (a tab, NUL) are refused there too.
        if s.chars().any(|c| c.is_ascii_control()) {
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

    /// The `[System]` section, then the `[InputN]` sections of `inputs`.
    fn system_and_inputs<T: FisReal, const NT: usize>(
        &mut self,
        name: &Name,
        ty: &str,
        inputs: &[Variable<T, NT>],
        (n_out, n_rules): (usize, usize),
        [and, or, imp, agg, defuzz]: [&str; 5],
    ) -> fmt::Result {
        let n_in = inputs.len();
        self.0.write_str("[System]\nName=")?;
        self.name(name)?;
        write!(
            self.0,
            "\nType='{ty}'\nVersion=2.0\nNumInputs={n_in}\nNumOutputs={n_out}\nNumRules={n_rules}\n"
        )?;
        write!(
            self.0,
            "AndMethod='{and}'\nOrMethod='{or}'\nImpMethod='{imp}'\nAggMethod='{agg}'\nDefuzzMethod='{defuzz}'\n"
        )?;
        for (i, v) in inputs.iter().enumerate() {
            self.variable("Input", i, v)?;
        }
        Ok(())
    }

    fn section<T: FisReal>(
        &mut self,
        what: &str,
        index: usize,
        name: &Name,
        lo: T,
        hi: T,
        n: usize,
    ) -> fmt::Result {
        write!(self.0, "\n[{what}{}]\nName=", index + 1)?;
        self.name(name)?;
        self.0.write_str("\nRange=[")?;
        self.num(lo)?;
        self.0.write_char(' ')?;
        self.num(hi)?;
        writeln!(self.0, "]\nNumMFs={n}")
    }

    /// The `[OutputN]` section of a Sugeno output (the engine's `inputs` and `outputs` name
    /// a formula's variables).
    #[cfg_attr(not(feature = "function"), expect(unused_variables))]
    fn sugeno_output<T: FisReal, const NI: usize, const NT: usize>(
        &mut self,
        o: usize,
        v: &crate::sugeno::SugenoOutput<T, NI, NT>,
        inputs: &[Variable<T, NT>],
        outputs: &[crate::sugeno::SugenoOutput<T, NI, NT>],
    ) -> fmt::Result {
        let n_in = inputs.len();
        let w = self;
        w.section("Output", o, &v.name, v.lo, v.hi, v.terms().len())?;
        for (k, term) in v.terms().iter().enumerate() {
            w.mf_head(k, &term.name)?;
            match term.f {
                Crisp::Constant(c) => {
                    w.0.write_str("'constant',[")?;
                    w.num(c)?;
                }
                Crisp::Tsukamoto(mf) => w.shape(&mf)?,
                Crisp::Linear { coeffs, offset } => {
                    w.0.write_str("'linear',[")?;
                    for &c in coeffs.iter().take(n_in) {
                        w.num(c)?;
                        w.0.write_char(' ')?;
                    }
                    w.num(offset)?;
                }
                // fuzzylite's `.fis` form: the formula between the brackets.
                #[cfg(feature = "function")]
                Crisp::Function(f) => {
                    use crate::formula::Operand;
                    w.0.write_str("'function',[")?;
                    f.write(w.0, |v| {
                        match v {
                            Operand::Input(i) => inputs.get(usize::from(i)).map(|v| v.name),
                            Operand::Output(i) => outputs.get(usize::from(i)).map(|v| v.name),
                            Operand::Arg => Some(Name::new("x")),
                        }
                        .unwrap_or(Name::EMPTY)
                    })?;
                }
            }
            w.0.write_str("]\n")?;
        }
        Ok(())
    }

    fn mf_head(&mut self, k: usize, name: &Name) -> fmt::Result {
        write!(self.0, "MF{}=", k + 1)?;
        self.name(name)?;
        self.0.write_char(':')
    }

    fn variable<T: FisReal, const NT: usize>(
        &mut self,
        what: &str,
        index: usize,
        v: &Variable<T, NT>,
    ) -> fmt::Result {
        self.section(what, index, &v.name, v.lo, v.hi, v.terms().len())?;
        for (k, term) in v.terms().iter().enumerate() {
            self.mf_head(k, &term.name)?;
            self.shape(&term.mf)?;
            self.0.write_str("]\n")?;
        }
        Ok(())
    }

    /// A shape as `.fis` writes it after `MFk='name':`, up to the closing bracket:
    /// `'trimf',[1 2 3`.
    fn shape<T: FisReal>(&mut self, mf: &crate::mf::Mf<T>) -> fmt::Result {
        let kind = mf.kind();
        write!(self.0, "'{}',[", kind.matlab_name())?;
        for (j, x) in (0..mf.arity()).filter_map(|i| mf.param(i)).enumerate() {
            if j > 0 {
                self.0.write_char(' ')?;
            }
            self.num(x)?;
        }
        Ok(())
    }

    /// A rule index: 0, `k`, `−k`, or with fuzzylite's hedge code as its fraction (`2.3`).
    fn index(&mut self, lit: Literal, consequent: bool) -> fmt::Result {
        let _ = consequent;
        match lit {
            Literal::Any => self.0.write_char('0'),
            Literal::Is(t) => write!(self.0, "{}", u16::from(t) + 1),
            Literal::Not(t) => write!(self.0, "-{}", u16::from(t) + 1),
            #[cfg(feature = "hedges")]
            Literal::Hedged(t, h) => {
                let (negated, code) = crate::hedge::fis_code(h).ok_or(fmt::Error)?;
                if negated && consequent {
                    return Err(fmt::Error);
                }
                let sign = if negated { "-" } else { "" };
                write!(self.0, "{sign}{}.{code}", u16::from(t) + 1)
            }
        }
    }

    fn rules<T: FisReal, const NI: usize, const NO: usize>(
        &mut self,
        rules: &[Rule<T, NI, NO>],
        n_in: usize,
        n_out: usize,
    ) -> fmt::Result {
        self.0.write_str("\n[Rules]\n")?;
        for rule in rules {
            // `.fis` has no output in an antecedent (a chained system: write FLL).
            #[cfg(feature = "chained")]
            if rule.has_links() {
                return Err(fmt::Error);
            }
            for (j, lit) in rule.antecedent.iter().take(n_in).enumerate() {
                if j > 0 {
                    self.0.write_char(' ')?;
                }
                self.index(*lit, false)?;
            }
            self.0.write_str(",")?;
            // fuzzylite reads a conclusion's hedges as applying to the later conclusions too
            // (see `crate::hedge`): each column writes what its chain adds to the last one's.
            #[cfg(feature = "hedges")]
            let mut carried = crate::hedge::Hedges::NONE;
            for lit in rule.consequent.iter().take(n_out) {
                self.0.write_char(' ')?;
                #[cfg(feature = "hedges")]
                {
                    let chain = match *lit {
                        Literal::Any => {
                            self.0.write_char('0')?;
                            continue;
                        }
                        Literal::Hedged(_, h) => h,
                        Literal::Is(_) | Literal::Not(_) => crate::hedge::Hedges::NONE,
                    };
                    // A column whose chain does not extend the carried one cannot be written.
                    let own = chain.after(carried).ok_or(fmt::Error)?;
                    if matches!(lit, Literal::Not(_)) && !carried.is_empty() {
                        return Err(fmt::Error);
                    }
                    carried = chain;
                    if let Literal::Hedged(t, _) = *lit {
                        self.index(Literal::hedged(t, own), true)?;
                        continue;
                    }
                }
                self.index(*lit, true)?;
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

#[cfg(all(test, any(feature = "libm", feature = "micromath")))]
#[expect(clippy::float_cmp, reason = "round trips are exact")]
mod tests {
    //! parse → write → parse gives the same engine; the text has MATLAB's layout.

    extern crate std;

    use std::string::String;

    use super::super::{Fis, FisEngine, FisMamdani, FisSugeno};
    use crate::defuzz::Defuzz;
    use crate::mamdani::Options;
    use crate::mf::{Mf, MfKind};
    use crate::name::Name;
    use crate::ops::{AggMethod, AndMethod, AndOr, ImpMethod, Ops, OrMethod};
    use crate::rule::{Connective, Literal, Rule};
    use crate::sugeno::{Crisp, SugenoMethod, SugenoOptions, SugenoOutput, SugenoTerm};
    use crate::variable::{Term, Variable};

    /// Every membership function type, NOT and don't care on both sides, weights, AND and OR,
    /// awkward numbers and names.
    const ALL_FEATURES: &str = include_str!("testdata/all_features.fis");

    type M5 = Fis<f64, 2, 2, 5, 5>;

    fn text_of<
        T: crate::fis::FisReal,
        const NI: usize,
        const NO: usize,
        const NT: usize,
        const NR: usize,
    >(
        f: &Fis<T, NI, NO, NT, NR>,
    ) -> String {
        let mut s = String::new();
        super::write(f, &mut s).unwrap();
        s
    }

    #[test]
    fn every_feature_round_trips() {
        let a = M5::parse(ALL_FEATURES).unwrap();
        let text = text_of(&a);
        let b = M5::parse(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(a, b);
        // The writer's own text is a fixed point, and `Display` is the writer.
        assert_eq!(text_of(&b), text);
        assert_eq!(std::format!("{b}"), text);
        // What was read is what was written.
        assert_eq!(b.name.as_str(), "every 'feature'");
        assert_eq!(b.inputs()[1].name().as_str(), "b % not a comment");
        assert_eq!(b.inputs()[1].range().1, 0.1 + 0.2);
        assert_eq!(b.inputs()[1].terms()[4].mf, Mf::s(1e-300, 0.2));
        let FisEngine::Mamdani(m) = &b.engine else {
            panic!("Mamdani")
        };
        assert_eq!(
            *m.ops(),
            Ops {
                and: AndMethod::Product,
                or: OrMethod::BoundedSum,
                imp: ImpMethod::Product,
                agg: AggMethod::ProbOr
            }
        );
        assert_eq!(m.defuzz(), Defuzz::LargestOfMaximum { points: 101 });
        let r = m.rules();
        assert_eq!(r[1].antecedent(), &[Literal::Not(1), Literal::Any]);
        assert_eq!(r[1].consequent(), &[Literal::Not(1), Literal::Is(0)]);
        assert_eq!(
            (r[1].weight(), r[2].connective(), r[4].weight()),
            (0.5, Connective::Or, 0.0)
        );
        // Every shape name appears (`Binary` and `Discrete` with their feature: the next
        // test).
        for ty in MfKind::ALL
            .into_iter()
            .filter(|&k| !matches!(k, MfKind::Binary | MfKind::Discrete))
            .map(MfKind::matlab_name)
        {
            assert!(
                text.contains(&["'", ty, "',["].concat()),
                "{ty} missing:\n{text}"
            );
        }
        assert!(text.contains("\n-2 0, -2 1 (0.5) : 1\n"), "{text}");
        assert!(text.contains("OrMethod='sum'\n"), "{text}");
    }

    /// fuzzylite's `Discrete` terms (a jump, a plateau, one point, the most points) through
    /// both writers and back, in `f64` and `f32`, and as a reader of each format sees them.
    #[test]
    #[cfg(feature = "discrete")]
    fn discrete_terms_round_trip() {
        use crate::fis::Format;
        let text = "[System]\nName='d'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=2\n\
            AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='centroid'\n\n\
            [Input1]\nName='x'\nRange=[0 6]\nNumMFs=3\n\
            MF1='small':'discretemf',[0 1 1 1 2 0.8 5 0]\n\
            MF2='high':'discretemf',[1 0 2 0.2 2 0.5 4 0.8 6 1]\n\
            MF3='below':'binarymf',[1.5 -2]\n\n\
            [Output1]\nName='y'\nRange=[0 80]\nNumMFs=3\n\
            MF1='one':'discretemf',[40 0.5]\n\
            MF2='most':'discretemf',[10 0 20 0.5 30 1 40 1 50 0.2 60 0.2 70 0.1 80 0]\n\
            MF3='upper':'binarymf',[60 80]\n\n\
            [Rules]\n1, 1 (1) : 1\n2, 2 (1) : 1\n3, 3 (0.5) : 1\n";
        let a = M5::parse(text).unwrap();
        let Mf::Discrete(p) = a.inputs()[0].terms()[1].mf else {
            panic!("Discrete")
        };
        assert_eq!((p.len(), p.get(2)), (5, Some((2.0, 0.5))));
        let fis = text_of(&a);
        assert!(
            fis.contains("MF2='high':'discretemf',[1 0 2 0.2 2 0.5 4 0.8 6 1]"),
            "{fis}"
        );
        assert_eq!(M5::parse(&fis).unwrap(), a);
        let mut fll = std::string::String::new();
        a.write_as(Format::Fll, &mut fll).unwrap();
        assert!(
            fll.contains("term: high Discrete 1 0 2 0.2 2 0.5 4 0.8 6 1\n"),
            "{fll}"
        );
        assert!(fll.contains("term: below Binary 1.5 -2\n"), "{fll}");
        let b = M5::parse_fll(&fll).unwrap();
        assert_eq!(b.inputs(), a.inputs());
        assert_eq!(b.mamdani_outputs(), a.mamdani_outputs());
        let c = Fis::<f32, 2, 2, 5, 5>::parse(text).unwrap();
        assert_eq!(Fis::<f32, 2, 2, 5, 5>::parse(&text_of(&c)).unwrap(), c);
        // The same numbers from either engine.
        for x in [0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 5.5, 6.0] {
            assert_eq!(
                a.eval(&[x, 0.0])[0].to_bits(),
                M5::parse(&fis).unwrap().eval(&[x, 0.0])[0].to_bits()
            );
        }
    }

    #[test]
    fn every_feature_round_trips_in_f32() {
        let a = Fis::<f32, 2, 2, 5, 5>::parse(ALL_FEATURES).unwrap();
        let b = Fis::<f32, 2, 2, 5, 5>::parse(&text_of(&a)).unwrap();
        assert_eq!(a, b);
        assert_eq!(b.inputs()[1].range().1, 0.3f32);
    }

    #[test]
    fn layout_is_matlabs() {
        let f = Fis::<f64, 1, 1, 2, 2>::parse(
            "[System]\nName='t'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=2\nAndMethod='min'\n\
             OrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='centroid'\n[Input1]\nName='x'\n\
             Range=[0,1]\nNumMFs=2\nMF1='lo':'trimf',[0,0,1]\nMF2='hi':'trimf',[0,1,1]\n[Output1]\nName='y'\n\
             Range=[0.0 1e1]\nNumMFs=2\nMF1='lo':'trimf',[0 0 10]\nMF2='hi':'trimf',[0 10 10]\n[Rules]\n\
             1, 1 (1) : 1\n-2, 2 (0.5) : 2\n",
        )
        .unwrap();
        let want = include_str!("testdata/layout.fis");
        assert_eq!(text_of(&f), want);
    }

    const SUGENO: &str = include_str!("testdata/sugeno_linear.fis");

    #[test]
    fn sugeno_round_trips() {
        type S = Fis<f64, 3, 2, 2, 3>;
        let a = S::parse(SUGENO).unwrap();
        let text = text_of(&a);
        let b = S::parse(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(a, b);
        assert_eq!(text_of(&b), text);
        // MATLAB's `prod`/`sum` for the methods Sugeno systems ignore.
        assert!(
            text.contains("ImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtsum'\n"),
            "{text}"
        );
        assert!(
            text.contains("MF2='l':'linear',[1.5 -2 0.125 7]\n"),
            "{text}"
        );
        assert!(
            text.contains("[Input2]\nName='unused'\nRange=[0 1]\nNumMFs=0\n\n"),
            "{text}"
        );
        assert!(text.contains("Range=[3 3]"), "{text}");
        let FisEngine::Sugeno(s) = &b.engine else {
            panic!("Sugeno")
        };
        assert_eq!(s.method(), SugenoMethod::WeightedSum);
        assert_eq!(
            *s.ops(),
            AndOr {
                and: AndMethod::Min,
                or: OrMethod::ProbOr
            }
        );
        assert_eq!(
            s.outputs()[0].terms()[1].f,
            Crisp::Linear {
                coeffs: [1.5, -2.0, 0.125],
                offset: 7.0
            }
        );
        let Crisp::Constant(c) = s.outputs()[1].terms()[0].f else {
            panic!("constant")
        };
        assert!(c == 0.0 && c.is_sign_negative());
    }

    #[test]
    fn numbers_round_trip_bit_for_bit() {
        for x in [
            0.1,
            1.0 / 3.0,
            1e-300,
            5e-324,
            123_456_789.012_345_68,
            1e21,
            -2.5e-8,
            f64::MAX / 4.0,
        ] {
            let mut s = String::new();
            crate::fis::FisReal::write_decimal(x, &mut s).unwrap();
            assert!(!s.ends_with(".0"), "{s}");
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
        }
        for x in [0.1f32, 1.0 / 3.0, 1e-45, 3.4e38, 16_777_217.0] {
            let mut s = String::new();
            crate::fis::FisReal::write_decimal(x, &mut s).unwrap();
            assert_eq!(s.parse::<f32>().unwrap().to_bits(), x.to_bits(), "{s}");
        }
    }

    #[test]
    fn engines_built_in_rust_round_trip() {
        // Fewer terms than the capacity, so that unused slots matter for `==`.
        let x = Variable::with_terms(
            "x",
            -1.0,
            1.0,
            &[
                Term::new("n", Mf::left_shoulder(-1.0, 0.0)),
                Term::new("p", Mf::right_shoulder(0.0, 1.0)),
            ],
        );
        let y = Variable::with_terms("y", 0.0, 4.0, &[Term::new("m", Mf::gauss(1.0, 2.0))]);
        let u = Variable::with_terms(
            "u",
            0.0,
            10.0,
            &[
                Term::new("lo", Mf::triangle(0.0, 0.0, 10.0)),
                Term::new("hi", Mf::triangle(0.0, 10.0, 10.0)),
            ],
        );
        let rules = [
            Rule::new([Literal::Is(0), Literal::Any], [Literal::Is(0)]),
            Rule::new([Literal::Not(1), Literal::Is(0)], [Literal::Not(1)])
                .with_connective(Connective::Or),
            Rule::new([Literal::Is(1), Literal::Not(0)], [Literal::Is(1)]).with_weight(0.375),
        ];
        let ops = Ops {
            and: AndMethod::Min,
            or: OrMethod::ProbOr,
            imp: ImpMethod::Min,
            agg: AggMethod::Sum,
        };
        let m = FisMamdani::<f64, 2, 1, 3, 3>::try_new([x, y], [u], rules, ops, Options::matlab())
            .unwrap();
        let fis = Fis {
            name: Name::new("built"),
            engine: FisEngine::Mamdani(m),
        };
        let back = Fis::<f64, 2, 1, 3, 3>::parse(&text_of(&fis)).unwrap();
        assert_eq!(back, fis);
        // The exact centroid is written as `centroid` and read back as MATLAB's 101 points.
        let exact = fis.with_defuzz(Defuzz::ExactCentroid).unwrap();
        let back = Fis::<f64, 2, 1, 3, 3>::parse(&text_of(&exact)).unwrap();
        assert_eq!(back, fis);

        let out = SugenoOutput::with_terms(
            "v",
            -1.0,
            1.0,
            &[
                SugenoTerm::new("a", Crisp::Constant(0.5)),
                SugenoTerm::new(
                    "b",
                    Crisp::Linear {
                        coeffs: [2.0, -1.0],
                        offset: 0.25,
                    },
                ),
            ],
        );
        let rules = [
            Rule::new([Literal::Is(0), Literal::Any], [Literal::Is(0)]),
            Rule::new([Literal::Is(1), Literal::Not(0)], [Literal::Is(1)]).with_weight(0.5),
        ];
        let s = FisSugeno::<f64, 2, 1, 3, 2>::try_new(
            [x, y],
            [out],
            rules,
            AndOr {
                and: AndMethod::Product,
                or: OrMethod::Max,
            },
            SugenoOptions::matlab(),
        )
        .unwrap();
        let fis = Fis {
            name: Name::new("built s"),
            engine: FisEngine::Sugeno(s),
        };
        assert_eq!(Fis::<f64, 2, 1, 3, 2>::parse(&text_of(&fis)).unwrap(), fis);
    }

    #[test]
    fn a_control_character_in_a_name_cannot_be_written() {
        // The parser refuses them, so writing them would break the round trip.
        for bad in ["two\nlines", "cr\r", "tab\there", "nul\0", "del\x7f"] {
            let mut f = M5::parse(ALL_FEATURES).unwrap();
            f.name = Name::new(bad);
            let mut s = String::new();
            assert!(super::write(&f, &mut s).is_err(), "{bad:?}");
            let text =
                ALL_FEATURES.replace("Name='every ''feature'''", &["Name='", bad, "'"].concat());
            assert!(M5::parse(&text).is_err(), "{bad:?}");
        }
        // Any other character is fine, quotes and non-ASCII included.
        let mut f = M5::parse(ALL_FEATURES).unwrap();
        f.name = Name::new("'q' \"d\" %#=[]:, é ∆");
        let back = M5::parse(&text_of(&f)).unwrap();
        assert_eq!(back, f);
    }
}
