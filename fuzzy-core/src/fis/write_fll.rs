//! The FLL writer, in the layout of fuzzylite's `FllExporter`.

use core::fmt::{self, Write};

use super::{Fis, FisEngine, FisReal, OperatorName};
use crate::defuzz::Defuzz;
use crate::engine::{InputPolicy, NoFire};
use crate::mamdani::Mamdani;
use crate::mf::{Mf, MfKind};
use crate::name::Name;
use crate::ops::{AndOr, Ops};
use crate::rule::{Connective, Literal, Rule};
use crate::sugeno::{Crisp, Sugeno, SugenoMethod};
use crate::variable::Variable;

/// Writes `fis` as FLL text, fuzzylite's own format (see [`write_fll_mamdani`] and
/// [`write_fll_sugeno`]).
///
/// # Errors
/// If `out` fails.
pub fn write_fll<
    T: FisReal,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    M,
>(
    fis: &Fis<T, NI, NO, NT, NR, M>,
    out: &mut impl Write,
) -> fmt::Result {
    match &fis.engine {
        FisEngine::Mamdani(e) => write_fll_mamdani(&fis.name, e, out),
        FisEngine::Sugeno(e) => write_fll_sugeno(&fis.name, e, out),
        #[cfg(feature = "hybrid")]
        FisEngine::Hybrid(h) => write_fll_hybrid(&fis.name, h, out),
    }
}

/// Writes a hybrid system (feature `hybrid`) as FLL text named `name`: each output as its
/// engine's writer writes it, the rules in order, in one rule block per run of rules of one
/// kind (a Takagi-Sugeno block's implication `none`).
///
/// # Errors
/// If `out` fails.
#[cfg(feature = "hybrid")]
pub fn write_fll_hybrid<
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
    let w = &mut Out(out);
    w.engine_and_inputs(name, m.inputs(), m.input_policy())?;
    let names = || m.outputs().iter().map(|v| v.name);
    let weighted = *h.weighted();
    for (o, &sugeno) in weighted.iter().enumerate().take(m.outputs().len()) {
        if sugeno {
            w.sugeno_output(s, o)?;
        } else {
            w.mamdani_output(m, o)?;
        }
    }
    let terms = |o: usize| {
        let (mt, st) = (
            m.outputs().get(o).map_or(&[][..], |v| v.terms()),
            s.outputs().get(o).map_or(&[][..], |v| v.terms()),
        );
        let sugeno = weighted.get(o) == Some(&true);
        let from_m = mt
            .iter()
            .map(|t| t.name)
            .take(if sugeno { 0 } else { mt.len() });
        let from_s = st
            .iter()
            .map(|t| t.name)
            .take(if sugeno { st.len() } else { 0 });
        from_m.chain(from_s)
    };
    let ops = m.ops();
    let (and, or, imp) = (ops.and.fll_name(), ops.or.fll_name(), ops.imp.fll_name());
    let rules = h.rules();
    let kind = |r: &Rule<T, NI, NO>| super::hybrid::rule_kind(r, &weighted, m.outputs().len());
    let mut start = 0;
    while start < rules.len() {
        let k = kind(&rules[start]);
        let run = rules[start..].iter().take_while(|r| kind(r) == k).count();
        let imp = if k == Some(true) { "none" } else { imp };
        w.rules(
            m.inputs(),
            (names, terms),
            &rules[start..start + run],
            [and, or, imp],
            activation_of(&m.base),
        )?;
        start += run;
    }
    Ok(())
}

/// Writes a Mamdani engine (with any operator types that have an FLL name) as FLL text
/// named `name`.
///
/// FLL holds more of the engine than `.fis` does: the defuzzifier's number of points (its
/// resolution; the exact centroid is written as `Centroid` with fuzzylite's default
/// resolution of 100, which is what fuzzylite computes), clamped inputs (`lock-range: true`
/// on every input) and the no-fire values (`default: x`, `lock-previous: true` for
/// [`NoFire::Hold`], `default: nan` for the midpoint, which is how this library reads
/// fuzzylite's "no value"). Names are FLL words: a byte other than a letter, digit, `_` or `.`
/// is written as `_`, and an empty variable or term name as `unnamed`, as fuzzylite's
/// `Op::validName` makes them. A singleton is written as `Triangle c c c` (1 at `c` only),
/// a shoulder as fuzzylite's `Ramp`.
///
/// # Errors
/// If `out` fails.
pub fn write_fll_mamdani<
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
    w.engine_and_inputs(name, e.inputs(), e.input_policy())?;
    let ops = e.ops();
    let names = || e.outputs().iter().map(|v| v.name);
    for o in 0..e.outputs().len() {
        w.mamdani_output(e, o)?;
    }
    let terms = |o: usize| {
        e.outputs()
            .get(o)
            .map_or(&[][..], |v| v.terms())
            .iter()
            .map(|t| t.name)
    };
    let (and, or, imp) = (ops.and.fll_name(), ops.or.fll_name(), ops.imp.fll_name());
    w.rules(
        e.inputs(),
        (names, terms),
        e.rules(),
        [and, or, imp],
        activation_of(&e.base),
    )
}

/// Writes a Sugeno engine as FLL text named `name`: its outputs take fuzzylite's
/// `WeightedAverage TakagiSugeno` or `WeightedSum TakagiSugeno`, terms `Constant` and
/// `Linear`; the rest as [`write_fll_mamdani`].
///
/// # Errors
/// If `out` fails.
pub fn write_fll_sugeno<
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
    w.engine_and_inputs(name, e.inputs(), e.input_policy())?;
    let names = || e.outputs().iter().map(|v| v.name);
    for o in 0..e.outputs().len() {
        w.sugeno_output(e, o)?;
    }
    let terms = |o: usize| {
        e.outputs()
            .get(o)
            .map_or(&[][..], |v| v.terms())
            .iter()
            .map(|t| t.name)
    };
    let ops = e.ops();
    let operators = [ops.and.fll_name(), ops.or.fll_name(), "none"];
    w.rules(
        e.inputs(),
        (names, terms),
        e.rules(),
        operators,
        activation_of(&e.base),
    )
}

impl<W: Write + ?Sized> Out<'_, W> {
    /// Output `o` of a Mamdani engine: its head, aggregation, defuzzifier, no-fire value and
    /// terms.
    fn mamdani_output<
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
        &mut self,
        e: &Mamdani<T, NI, NO, NT, NR, Ops<A, O, I, G>, M>,
        o: usize,
    ) -> fmt::Result
    where
        T: FisReal,
        G: OperatorName,
    {
        let (method, points) = match e.defuzz() {
            Defuzz::ExactCentroid => ("Centroid", 100),
            Defuzz::Centroid { points } => ("Centroid", points),
            Defuzz::Bisector { points } => ("Bisector", points),
            Defuzz::MeanOfMaximum { points } => ("MeanOfMaximum", points),
            Defuzz::SmallestOfMaximum { points } => ("SmallestOfMaximum", points),
            Defuzz::LargestOfMaximum { points } => ("LargestOfMaximum", points),
        };
        let Some(v) = e.outputs().get(o) else {
            return Ok(());
        };
        let w = self;
        let names = || e.outputs().iter().map(|v| v.name);
        w.head("OutputVariable", names(), o, (v.lo, v.hi), false)?;
        writeln!(w.0, "  aggregation: {}", e.ops().agg.fll_name())?;
        writeln!(w.0, "  defuzzifier: {method} {points}")?;
        let no_fire = e.options().no_fire;
        w.no_fire(no_fire.get(o).copied().unwrap_or(NoFire::Midpoint))?;
        w.terms(v)
    }

    /// Output `o` of a Sugeno engine: its head, weighted defuzzifier, no-fire value and
    /// terms.
    fn sugeno_output<T, const NI: usize, const NO: usize, const NT: usize, const NR: usize, P, M>(
        &mut self,
        e: &Sugeno<T, NI, NO, NT, NR, P, M>,
        o: usize,
    ) -> fmt::Result
    where
        T: FisReal,
    {
        let method = match e.method() {
            SugenoMethod::WeightedAverage => "WeightedAverage",
            SugenoMethod::WeightedSum => "WeightedSum",
        };
        let n_in = e.inputs().len();
        let no_fire = e.options().no_fire;
        let names = || e.outputs().iter().map(|v| v.name);
        let Some(v) = e.outputs().get(o) else {
            return Ok(());
        };
        let w = self;
        w.head("OutputVariable", names(), o, (v.lo, v.hi), false)?;
        w.0.write_str("  aggregation: none\n")?;
        // An output's terms are all crisp (Takagi-Sugeno) or all shapes (Tsukamoto): fuzzylite
        // has one kind per output.
        let tsukamoto = |t: &crate::sugeno::SugenoTerm<T, NI>| matches!(t.f, Crisp::Tsukamoto(_));
        let kind = if v.terms().iter().all(tsukamoto) {
            "Tsukamoto"
        } else if v.terms().iter().any(tsukamoto) {
            return Err(fmt::Error);
        } else {
            "TakagiSugeno"
        };
        writeln!(w.0, "  defuzzifier: {method} {kind}")?;
        w.no_fire(no_fire.get(o).copied().unwrap_or(NoFire::Midpoint))?;
        for (k, term) in v.terms().iter().enumerate() {
            w.0.write_str("  term: ")?;
            w.label(v.terms().iter().map(|t| t.name), k)?;
            match term.f {
                Crisp::Constant(c) => {
                    w.0.write_str(" Constant ")?;
                    w.num(c)?;
                }
                Crisp::Tsukamoto(mf) => w.shape(&mf)?,
                Crisp::Linear { coeffs, offset } => {
                    w.0.write_str(" Linear")?;
                    for &c in coeffs.iter().take(n_in) {
                        w.0.write_char(' ')?;
                        w.num(c)?;
                    }
                    w.0.write_char(' ')?;
                    w.num(offset)?;
                }
                #[cfg(feature = "function")]
                Crisp::Function(f) => {
                    use crate::formula::Operand;
                    w.0.write_str(" Function ")?;
                    let inputs = || e.inputs().iter().map(|v| v.name);
                    // Each variable by the label its section has.
                    f.write(&mut *w.0, |v| {
                        let mut s = heapless::String::<{ crate::NAME_CAPACITY + 24 }>::new();
                        let _ = match v {
                            Operand::Input(i) => write_label(&mut s, inputs(), usize::from(i)),
                            Operand::Output(i) => write_label(&mut s, names(), usize::from(i)),
                            Operand::Arg => s.write_str("x"),
                        };
                        s
                    })?;
                }
            }
            w.0.write_char('\n')?;
        }
        Ok(())
    }
}

/// Name `k` of `names` as a unique FLL word: its bytes as [`word_char`] makes them
/// (`unnamed` if empty), with `_k` (1-based) appended if an earlier name is the same word
/// (a `.fis` file may give two terms one name; rules in FLL refer to terms by name).
fn write_label<W: Write + ?Sized>(
    out: &mut W,
    names: impl Iterator<Item = Name> + Clone,
    k: usize,
) -> fmt::Result {
    let Some(name) = names.clone().nth(k) else {
        return out.write_str("unnamed");
    };
    let s = name.as_str();
    if s.is_empty() {
        out.write_str("unnamed")?;
    }
    for c in s.chars() {
        out.write_char(word_char(c))?;
    }
    if names.clone().take(k).any(|n| same_word(&n, &name)) {
        // `_k`, repeated until no name of the list is that word (a later `x_2` would
        // otherwise share the label of a second `x`).
        let mut digits = [0u8; 20];
        let mut at = digits.len();
        let mut n = k + 1;
        while n > 0 || at == digits.len() {
            at -= 1;
            digits[at] = b'0' + (n % 10) as u8;
            n /= 10;
        }
        let number = core::str::from_utf8(&digits[at..]).unwrap_or("0");
        let mut times = 1;
        while names.clone().any(|n| is_suffixed(&n, &name, number, times)) {
            times += 1;
        }
        for _ in 0..times {
            write!(out, "_{number}")?;
        }
    } else if KEYWORDS.iter().any(|w| same_word(&Name::new(w), &name)) {
        // A rule could not tell the name from the word.
        out.write_char('_')?;
    }
    Ok(())
}

/// An engine's activation method (feature `activation`; without it every rule fires).
#[cfg(feature = "activation")]
type Act<T> = crate::activation::Activation<T>;
/// An engine's activation method (feature `activation`; without it every rule fires).
#[cfg(not(feature = "activation"))]
type Act<T> = core::marker::PhantomData<T>;

/// The activation method of a rule base.
fn activation_of<T: Copy, const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    base: &crate::engine::RuleBase<T, NI, NO, NT, NR>,
) -> Act<T> {
    #[cfg(feature = "activation")]
    return base.activation;
    #[cfg(not(feature = "activation"))]
    {
        let _ = base;
        core::marker::PhantomData
    }
}

/// An FLL word's byte: a letter, digit, `_` or `.` as it is, anything else `_`.
fn word_char(c: char) -> char {
    if c.is_ascii_alphanumeric() || c == '_' || c == '.' {
        c
    } else {
        '_'
    }
}

/// The words of an FLL rule, which a variable or term name must not be.
const KEYWORDS: [&str; 12] = [
    "if",
    "is",
    "then",
    "and",
    "or",
    "with",
    "not",
    "any",
    "very",
    "somewhat",
    "extremely",
    "seldom",
];

/// Whether two names are the same FLL word.
fn same_word(a: &Name, b: &Name) -> bool {
    let (a, b) = (a.as_str(), b.as_str());
    a.chars().count() == b.chars().count()
        && a.chars()
            .zip(b.chars())
            .all(|(x, y)| word_char(x) == word_char(y))
}

/// Whether `n` is the FLL word of `base` followed by `_number` `times` times.
fn is_suffixed(n: &Name, base: &Name, number: &str, times: usize) -> bool {
    let suffix =
        core::iter::repeat_n(number, times).flat_map(|d| core::iter::once('_').chain(d.chars()));
    let want = base.as_str().chars().map(word_char).chain(suffix);
    n.as_str().chars().map(word_char).eq(want)
}

struct Out<'a, W: ?Sized>(&'a mut W);

impl<W: Write + ?Sized> Out<'_, W> {
    fn num<T: FisReal>(&mut self, x: T) -> fmt::Result {
        let mut adapter = Adapter(&mut *self.0);
        x.write_decimal(&mut adapter)
    }

    /// An activation method as fuzzylite writes it (`First 1 0.000`, `Threshold >= 0.5`).
    #[cfg(feature = "activation")]
    fn activation<T: FisReal>(&mut self, a: Act<T>) -> fmt::Result {
        use crate::activation::Activation as A;
        self.0.write_str(a.fll_name())?;
        match a {
            A::First { rules, threshold } | A::Last { rules, threshold } => {
                write!(self.0, " {rules} ")?;
                self.num(threshold)
            }
            A::Highest { rules } | A::Lowest { rules } => write!(self.0, " {rules}"),
            A::Threshold { comparison, value } => {
                write!(self.0, " {} ", comparison.symbol())?;
                self.num(value)
            }
            A::General | A::Proportional => Ok(()),
        }
    }

    /// Every rule fires (fuzzylite's `General`: the only method without the feature).
    #[cfg(not(feature = "activation"))]
    fn activation<T>(&mut self, _: Act<T>) -> fmt::Result {
        self.0.write_str("General")
    }

    /// Name `k` of `names` as a unique FLL word ([`write_label`]).
    fn label(&mut self, names: impl Iterator<Item = Name> + Clone, k: usize) -> fmt::Result {
        write_label(&mut *self.0, names, k)
    }

    fn engine_and_inputs<T: FisReal, const NT: usize>(
        &mut self,
        name: &Name,
        inputs: &[Variable<T, NT>],
        policy: InputPolicy,
    ) -> fmt::Result {
        self.0.write_str("Engine: ")?;
        for c in name.as_str().chars() {
            self.0.write_char(word_char(c))?;
        }
        self.0.write_char('\n')?;
        let lock = policy == InputPolicy::Clamp;
        let names = || inputs.iter().map(|v| v.name);
        for (i, v) in inputs.iter().enumerate() {
            self.head("InputVariable", names(), i, (v.lo, v.hi), lock)?;
            self.terms(v)?;
        }
        Ok(())
    }

    /// `Kind: name`, `enabled`, `range` and `lock-range`.
    fn head<T: FisReal>(
        &mut self,
        kind: &str,
        names: impl Iterator<Item = Name> + Clone,
        k: usize,
        (lo, hi): (T, T),
        lock: bool,
    ) -> fmt::Result {
        write!(self.0, "{kind}: ")?;
        self.label(names, k)?;
        self.0.write_str("\n  enabled: true\n  range: ")?;
        self.num(lo)?;
        self.0.write_char(' ')?;
        self.num(hi)?;
        writeln!(self.0, "\n  lock-range: {lock}")
    }

    fn no_fire<T: FisReal>(&mut self, no_fire: NoFire<T>) -> fmt::Result {
        match no_fire {
            NoFire::Value(x) => {
                self.0.write_str("  default: ")?;
                self.num(x)?;
                self.0.write_str("\n  lock-previous: false\n")
            }
            NoFire::Midpoint => self.0.write_str("  default: nan\n  lock-previous: false\n"),
            NoFire::Hold => self.0.write_str("  default: nan\n  lock-previous: true\n"),
        }
    }

    fn terms<T: FisReal, const NT: usize>(&mut self, v: &Variable<T, NT>) -> fmt::Result {
        for (k, term) in v.terms().iter().enumerate() {
            self.0.write_str("  term: ")?;
            self.label(v.terms().iter().map(|t| t.name), k)?;
            self.shape(&term.mf)?;
            self.0.write_char('\n')?;
        }
        Ok(())
    }

    /// A shape as FLL writes it after the term's name: ` Triangle 1 2 3`.
    fn shape<T: FisReal>(&mut self, mf: &Mf<T>) -> fmt::Result {
        let kind = mf.kind();
        let step = matches!(*mf, Mf::LeftShoulder { b, c } if b == c)
            || matches!(*mf, Mf::RightShoulder { a, b } if a == b);
        let name = if step { "Trapezoid" } else { kind.fll_name() };
        write!(self.0, " {name}")?;
        let p = mf.params();
        let (values, n) = match *mf {
            Mf::Singleton { c } => ([c; MfKind::MAX_ARITY], 3),
            // Its points, in the same order as in `.fis`.
            Mf::Discrete(_) => {
                for x in (0..mf.arity()).filter_map(|i| mf.param(i)) {
                    self.0.write_char(' ')?;
                    self.num(x)?;
                }
                return Ok(());
            }
            // A step is no `Ramp` (fuzzylite's is 0 everywhere when start = end).
            Mf::LeftShoulder { b, c } if b == c => {
                self.0.write_str(" -inf -inf")?;
                ([b; MfKind::MAX_ARITY], 2)
            }
            Mf::RightShoulder { a, b } if a == b => {
                self.0.write_char(' ')?;
                self.num(a)?;
                self.0.write_char(' ')?;
                self.num(b)?;
                return self.0.write_str(" inf inf");
            }
            _ => {
                let mut q = p;
                for (slot, &j) in q.iter_mut().zip(&kind.fll_order()) {
                    *slot = p.get(j).copied().unwrap_or(*slot);
                }
                (q, kind.arity())
            }
        };
        for &x in values.iter().take(n) {
            self.0.write_char(' ')?;
            self.num(x)?;
        }
        Ok(())
    }

    /// The rule block: operators, then each rule in words. `outputs` gives the outputs'
    /// names and each output's term names.
    fn rules<T, const NI: usize, const NO: usize, const NT: usize, N, Tn>(
        &mut self,
        inputs: &[Variable<T, NT>],
        (outputs, terms): (impl Fn() -> N, impl Fn(usize) -> Tn),
        rules: &[Rule<T, NI, NO>],
        [and, or, imp]: [&str; 3],
        activation: Act<T>,
    ) -> fmt::Result
    where
        T: FisReal,
        N: Iterator<Item = Name> + Clone,
        Tn: Iterator<Item = Name> + Clone,
    {
        write!(
            self.0,
            "RuleBlock: \n  enabled: true\n  conjunction: {and}\n  disjunction: {or}\n  implication: {imp}\n  activation: "
        )?;
        self.activation(activation)?;
        self.0.write_char('\n')?;
        let input_names = || inputs.iter().map(|v| v.name);
        for rule in rules {
            self.0.write_str("  rule: if")?;
            let mut first = true;
            // The connective before every proposition but the first.
            let mut join = |out: &mut Self| {
                let word = match (first, rule.connective) {
                    (true, _) => "",
                    (false, Connective::And) => " and",
                    (false, Connective::Or) => " or",
                };
                first = false;
                out.0.write_str(word)
            };
            for (i, (v, lit)) in inputs.iter().zip(&rule.antecedent).enumerate() {
                let Some((t, hedges)) = hedge_words(*lit) else {
                    continue;
                };
                join(self)?;
                let term_names = v.terms().iter().map(|t| t.name);
                self.proposition((input_names(), i), hedges, (term_names, usize::from(t)))?;
            }
            // Conditions on outputs' terms (feature `chained`), after the inputs'.
            #[cfg(feature = "chained")]
            for (o, lit) in rule.links.iter().enumerate().take(outputs().count()) {
                let Some((t, hedges)) = hedge_words(*lit) else {
                    continue;
                };
                join(self)?;
                self.proposition((outputs(), o), hedges, (terms(o), usize::from(t)))?;
            }
            if first {
                // No input named: an AND of nothing is 1, fuzzylite's `any`; an OR of nothing
                // is 0, `not any`.
                self.0.write_char(' ')?;
                self.label(input_names(), 0)?;
                self.0.write_str(match rule.connective {
                    Connective::And => " is any",
                    Connective::Or => " is not any",
                })?;
            }
            self.0.write_str(" then")?;
            let mut first = true;
            for (o, lit) in conclusions(&rule.consequent, outputs().count())? {
                let Some((t, hedges)) = hedge_words(lit) else {
                    continue;
                };
                if !first {
                    self.0.write_str(" and")?;
                }
                first = false;
                self.proposition((outputs(), o), hedges, (terms(o), usize::from(t)))?;
            }
            if rule.weight != T::ONE {
                self.0.write_str(" with ")?;
                self.num(rule.weight)?;
            }
            self.0.write_char('\n')?;
        }
        Ok(())
    }

    fn proposition(
        &mut self,
        (variables, v): (impl Iterator<Item = Name> + Clone, usize),
        hedges: impl Iterator<Item = &'static str>,
        (terms, t): (impl Iterator<Item = Name> + Clone, usize),
    ) -> fmt::Result {
        self.0.write_char(' ')?;
        self.label(variables, v)?;
        self.0.write_str(" is ")?;
        for h in hedges {
            self.0.write_str(h)?;
            self.0.write_char(' ')?;
        }
        self.label(terms, t)
    }
}

/// A literal's term and the hedge words before it (`None` for `Any`).
fn hedge_words(lit: Literal) -> Option<(u8, impl Iterator<Item = &'static str>)> {
    #[cfg(feature = "hedges")]
    let (t, hedges) = match lit {
        Literal::Any => return None,
        Literal::Is(t) => (t, crate::hedge::Hedges::NONE),
        Literal::Not(t) => (t, crate::hedge::Hedges::new(&[crate::hedge::Hedge::Not])),
        Literal::Hedged(t, h) => (t, h),
    };
    #[cfg(feature = "hedges")]
    return Some((t, hedges.iter().map(crate::hedge::Hedge::name)));
    #[cfg(not(feature = "hedges"))]
    match lit {
        Literal::Any => None,
        Literal::Is(t) => Some((t, None.into_iter())),
        Literal::Not(t) => Some((t, Some("not").into_iter())),
    }
}

/// The conclusions of a rule in the order to write them, each with the hedges it adds to the
/// ones before it: fuzzylite carries a conclusion's hedges on to the later conclusions of the
/// same rule (see `crate::hedge`), so the chains are written shortest first, each the
/// continuation of the last. `Err` if they do not nest that way (no FLL text reads as them).
fn conclusions<const NO: usize>(
    consequent: &[Literal; NO],
    n: usize,
) -> Result<impl Iterator<Item = (usize, Literal)>, fmt::Error> {
    #[cfg(feature = "hedges")]
    {
        use crate::hedge::Hedges;
        let chain = |lit: Literal| match lit {
            Literal::Hedged(_, h) => h.len(),
            _ => 0,
        };
        // Insertion sort by chain length (stable): the outputs in writing order.
        let mut order: [usize; NO] = core::array::from_fn(|o| o);
        let n = n.min(NO);
        for i in 1..n {
            let mut j = i;
            while j > 0 && chain(consequent[order[j - 1]]) > chain(consequent[order[j]]) {
                order.swap(j - 1, j);
                j -= 1;
            }
        }
        let mut out = [(0usize, Literal::Any); NO];
        let mut carried = Hedges::NONE;
        for (slot, &o) in out.iter_mut().zip(&order).take(n) {
            let lit = consequent[o];
            *slot = match lit {
                Literal::Hedged(t, h) => {
                    let own = h.after(carried).ok_or(fmt::Error)?;
                    carried = h;
                    (o, Literal::hedged(t, own))
                }
                Literal::Is(_) | Literal::Not(_) if !carried.is_empty() => return Err(fmt::Error),
                _ => (o, lit),
            };
        }
        Ok(out.into_iter().take(n))
    }
    #[cfg(not(feature = "hedges"))]
    Ok(consequent.iter().copied().enumerate().take(n))
}

/// Lets a `W: Write + ?Sized` be used as `&mut dyn Write`.
struct Adapter<'a, W: ?Sized>(&'a mut W);

impl<W: Write + ?Sized> Write for Adapter<'_, W> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        self.0.write_str(s)
    }
}
