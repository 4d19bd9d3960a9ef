//! The parameter vector of a `.fis` system: [`FisSpace`].
//!
//! Every membership-function parameter of the inputs and (Mamdani) outputs is one entry of
//! a table, named `variable.term.k` (`k` 1-based, in MATLAB's parameter order). An entry is
//! *free* (a coordinate of the optimiser's vector), *fixed*, or *tied* to a free one by
//! symmetry. Output ranges, rules and operators never change.
//!
//! Constraints that every candidate meets by construction:
//! * **Bounds**: a position (a foot, peak, shoulder or centre) stays inside its variable's
//!   range (or the initial value, if that lies outside); a width (`gaussmf`'s σ, `gbellmf`'s
//!   `a`) keeps its sign, between 1% of the smaller of its value and the range width and
//!   the larger of the two; a slope or exponent keeps its sign, between a tenth and ten
//!   times its value. [`Spec::bounds`] narrows or replaces these.
//! * **Order**: the positions of a shape stay in order (`trimf` a ≤ b ≤ c, `trapmf`
//!   a ≤ b ≤ c ≤ d, the centres of `gauss2mf`, ...). Bounds are made monotone along each
//!   shape so that limiting each position to its bounds and to its left neighbour keeps the
//!   order; user bounds that contradict it are errors.
//! * **Edges** ([`Spec::pin_edges`], on by default): a position that lies exactly on its
//!   range's end stays there, so a shoulder stays a shoulder.
//! * **Symmetry** ([`Spec::mirror`], [`Spec::same`]): a variable's terms mirror each other
//!   about a centre (term k and term n−1−k: `[a b c]` ↔ `[2m−c 2m−b 2m−a]`), and an output
//!   can copy another's shapes. A go-to-goal controller's left wheel mirrors its right about
//!   angle error 0 when the angle error's sets mirror about 0 and the two wheel outputs share
//!   their sets (the rule table being mirrored already).
//! * **Strong partitions** ([`Spec::partition`]): a variable whose terms sum to 1 everywhere
//!   (each foot on its neighbour's peak) stays so: the feet are tied to the neighbours'
//!   peaks and the peaks stay in order, so only the peaks move (half the parameters of a
//!   triangular partition, and the rule table keeps reading as a map of the output).
//! * **Monotonicity** ([`Spec::monotone`]): for each output and input whose rule table is
//!   monotone in the starting system, a candidate must keep the table monotone in that
//!   direction (terms ranked by position and centroid, `fuzzy_core::monotone`) and its
//!   surface, sampled on a grid, must not step against it by more than the starting
//!   system's surface does. A candidate that breaks either is rejected (infinite cost).

use fuzzy_core::fis::{Fis, FisEngine, MfSlot};
use fuzzy_core::monotone::{Direction, check_rule_table, check_surface};
use fuzzy_core::{Mf, MfKind};

use crate::TuneError;
use crate::optim::{Bounds, check_pair};

/// What a parameter is to its shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// A point on the variable's axis (foot, peak, shoulder, centre, crossover).
    Position,
    /// A width (σ of `gaussmf`, `a` of `gbellmf`): its sign is kept.
    Width,
    /// A slope or exponent (`sigmf`'s `a`, `gbellmf`'s `b`): its sign is kept.
    Slope,
}

/// The roles of a shape's parameters and which of them are ordered (indices into
/// [`Mf::params`]).
fn roles(kind: MfKind) -> (&'static [Role], &'static [usize]) {
    use Role::{Position as P, Slope as S, Width as W};
    match kind {
        MfKind::Triangle => (&[P, P, P], &[0, 1, 2]),
        MfKind::Trapezoid | MfKind::Pi => (&[P, P, P, P], &[0, 1, 2, 3]),
        MfKind::LeftShoulder
        | MfKind::RightShoulder
        | MfKind::Rectangle
        | MfKind::S
        | MfKind::Z => (&[P, P], &[0, 1]),
        MfKind::Singleton => (&[P], &[0]),
        MfKind::Gauss => (&[W, P], &[1]),
        MfKind::Gauss2 => (&[W, P, W, P], &[1, 3]),
        MfKind::Bell => (&[W, S, P], &[2]),
        MfKind::Sigmoid => (&[S, P], &[1]),
        MfKind::DiffSigmoid | MfKind::ProdSigmoid => (&[S, P, S, P], &[1, 3]),
        MfKind::Spike | MfKind::Cosine => (&[P, W], &[0]),
        // Either order is a shape (rising or falling): neither is kept ordered.
        MfKind::Concave | MfKind::Binary => (&[P, P], &[]),
        // Refused by `FisSpace::new` (its parameters are not one shape's fixed set).
        MfKind::Discrete => (&[], &[]),
    }
}

/// The shape that mirrors `kind` (`None`: not every parameter is a position).
const fn mirrored(kind: MfKind) -> Option<MfKind> {
    match kind {
        MfKind::LeftShoulder => Some(MfKind::RightShoulder),
        MfKind::RightShoulder => Some(MfKind::LeftShoulder),
        MfKind::S => Some(MfKind::Z),
        MfKind::Z => Some(MfKind::S),
        MfKind::Triangle
        | MfKind::Trapezoid
        | MfKind::Rectangle
        | MfKind::Singleton
        | MfKind::Pi => Some(kind),
        _ => None,
    }
}

/// Variables (inputs or Mamdani outputs) that mirror about a centre: `(name, centre)`.
pub type Mirrors = Vec<(String, f64)>;
/// Outputs that copy another's sets: `(leader, follower)`.
pub type Copies = Vec<(String, String)>;

/// Which parameters are tuned and how ([`FisSpace::new`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    /// The variables (input or output names) whose parameters are free; `None`: every input
    /// and every Mamdani output.
    pub free: Option<Vec<String>>,
    /// Parameters (`variable.term.k`) fixed although their variable is free.
    pub fixed: Vec<String>,
    /// Bounds `(parameter, lo, hi)` that replace the default of a free parameter.
    pub bounds: Vec<(String, f64, f64)>,
    /// Keep a position that lies exactly on its range's end there (default `true`).
    pub pin_edges: bool,
    /// Variables (inputs or Mamdani outputs, by name) whose terms mirror each other about
    /// the given centre.
    pub mirror: Mirrors,
    /// Output pairs `(leader, follower)` (by name): the follower takes the leader's shapes.
    pub same: Copies,
    /// Variables (by name) kept a strong partition: each foot stays on its neighbour's
    /// peak (or the near end of its plateau), so memberships sum to 1 everywhere; only the
    /// peaks move, in order. The starting variable must be one. (Peaks may meet, at a bound
    /// for example: both terms are then 1 at that one point.)
    pub partition: Vec<String>,
    /// Reject candidates that break the starting system's monotone directions.
    pub monotone: bool,
    /// Grid points per input of the monotonicity surface check (default 9).
    pub monotone_points: u32,
}

impl Default for Spec {
    fn default() -> Self {
        Self {
            free: None,
            fixed: Vec::new(),
            bounds: Vec::new(),
            pin_edges: true,
            mirror: Vec::new(),
            same: Vec::new(),
            partition: Vec::new(),
            monotone: false,
            monotone_points: 9,
        }
    }
}

impl Spec {
    /// The symmetry a go-to-goal controller has, found in `fis`: every input whose range is
    /// symmetric about 0 mirrors about 0, and each output whose terms have the same names,
    /// shapes and range as an earlier output's follows it. Returns what was found (empty
    /// lists if nothing).
    pub fn detect_symmetry<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
        fis: &Fis<f64, NI, NO, NT, NR>,
    ) -> (Mirrors, Copies) {
        let mirror = fis
            .inputs()
            .iter()
            .filter(|v| {
                let (lo, hi) = v.range();
                #[expect(clippy::float_cmp, reason = "an exactly symmetric range is meant")]
                let symmetric = lo == -hi;
                symmetric && !v.terms().is_empty()
            })
            .map(|v| (v.name().as_str().to_owned(), 0.0))
            .collect();
        let outs = fis.mamdani_outputs();
        let mut same = Vec::new();
        let mut taken = vec![false; outs.len()];
        for (i, a) in outs.iter().enumerate() {
            for (j, b) in outs.iter().enumerate().skip(i + 1) {
                let alike = a.range() == b.range()
                    && a.terms().len() == b.terms().len()
                    && a.terms()
                        .iter()
                        .zip(b.terms())
                        .all(|(s, t)| s.name == t.name && s.mf.kind() == t.mf.kind());
                if alike && !taken[i] && !taken[j] {
                    taken[j] = true;
                    same.push((a.name().as_str().to_owned(), b.name().as_str().to_owned()));
                }
            }
        }
        (mirror, same)
    }
}

/// How an entry of the table gets its value.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Source {
    /// Coordinate `i` of the optimiser's vector.
    Free(usize),
    /// Its starting value.
    Fixed,
    /// `scale · table[leader] + offset` (a mirror: −1 and 2m; a copy: 1 and 0).
    Tied {
        leader: usize,
        scale: f64,
        offset: f64,
    },
}

/// One membership-function parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    /// `variable.term.k`.
    pub name: String,
    /// Which membership function.
    pub slot: MfSlot,
    /// The index in [`Mf::params`].
    pub index: usize,
    /// What it is to its shape.
    pub role: Role,
    /// The starting value.
    pub start: f64,
    /// Its bounds (a fixed parameter's are its value; a tied one's follow its leader's).
    pub lo: f64,
    /// See `lo`.
    pub hi: f64,
    source: Source,
}

impl Param {
    /// Whether the optimiser moves it.
    pub fn is_free(&self) -> bool {
        matches!(self.source, Source::Free(_))
    }

    /// Whether symmetry ties it to another parameter.
    pub fn is_tied(&self) -> bool {
        matches!(self.source, Source::Tied { .. })
    }
}

/// A monotone direction the starting system has and candidates keep.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Monotone {
    output: usize,
    input: usize,
    direction: Direction,
    /// The starting system's worst surface step against the direction (plus a rounding
    /// allowance).
    tolerance: f64,
}

/// The parameter vector of a system: see the [module docs](self).
#[derive(Clone, Debug)]
pub struct FisSpace<const NI: usize, const NO: usize, const NT: usize, const NR: usize> {
    base: Fis<f64, NI, NO, NT, NR>,
    params: Vec<Param>,
    /// For each coordinate, its entry in `params`.
    free: Vec<usize>,
    /// The entries of each shape that are ordered, in order.
    groups: Vec<Vec<usize>>,
    bounds: Bounds,
    monotone: Vec<Monotone>,
    points: u32,
}

/// The variable of `slot`.
fn variable<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    fis: &Fis<f64, NI, NO, NT, NR>,
    output: bool,
    v: usize,
) -> &fuzzy_core::Variable<f64, NT> {
    if output {
        &fis.mamdani_outputs()[v]
    } else {
        &fis.inputs()[v]
    }
}

impl<const NI: usize, const NO: usize, const NT: usize, const NR: usize> FisSpace<NI, NO, NT, NR> {
    /// The space of `fis` as `spec` asks.
    ///
    /// # Errors
    /// A name in `spec` that is not a variable or parameter ([`TuneError::Parameter`]), a
    /// bound that is not finite, reversed, outside the range or against the shape's order
    /// ([`TuneError::Bound`]), a symmetry or monotonicity the starting system does not have
    /// ([`TuneError::Model`]), or nothing left to tune ([`TuneError::NothingToTune`]).
    pub fn new(fis: &Fis<f64, NI, NO, NT, NR>, spec: &Spec) -> Result<Self, TuneError> {
        for v in fis.inputs().iter().chain(fis.mamdani_outputs()) {
            if let Some(t) = v.terms().iter().find(|t| matches!(t.mf, Mf::Discrete(_))) {
                return Err(TuneError::Model(format!(
                    "'{}': term '{}' is a Discrete term, which the tuner does not tune (its points are not one shape's parameters)",
                    v.name(),
                    t.name
                )));
            }
        }
        let var_names: Vec<(bool, usize, String)> = fis
            .inputs()
            .iter()
            .enumerate()
            .map(|(i, v)| (false, i, v.name().as_str().to_owned()))
            .chain(
                fis.mamdani_outputs()
                    .iter()
                    .enumerate()
                    .map(|(i, v)| (true, i, v.name().as_str().to_owned())),
            )
            .collect();
        let find_var = |name: &str| {
            var_names
                .iter()
                .find(|(_, _, n)| n == name)
                .map(|&(o, i, _)| (o, i))
        };
        let mut free_vars = vec![];
        match &spec.free {
            None => free_vars.extend(var_names.iter().map(|&(o, i, _)| (o, i))),
            Some(names) => {
                for n in names {
                    let found = find_var(n).ok_or_else(|| {
                        let sugeno = !fis.is_mamdani()
                            && (0..fis.n_outputs())
                                .any(|o| fis.output(o).is_some_and(|(name, _)| name.as_str() == n));
                        TuneError::Parameter {
                            name: n.clone(),
                            reason: if sugeno {
                                "a Sugeno output's consequents are not tuned".into()
                            } else {
                                format!(
                                    "no such variable (variables: {})",
                                    var_names
                                        .iter()
                                        .map(|(_, _, n)| n.as_str())
                                        .collect::<Vec<_>>()
                                        .join(", ")
                                )
                            },
                        }
                    })?;
                    free_vars.push(found);
                }
            }
        }
        // The table: every parameter, with its default bounds.
        let mut params = Vec::new();
        let mut groups = Vec::new();
        for &(output, v, ref vname) in &var_names {
            let var = variable(fis, output, v);
            let (lo, hi) = var.range();
            let width = hi - lo;
            for (t, term) in var.terms().iter().enumerate() {
                let kind = term.mf.kind();
                let (rs, ordered) = roles(kind);
                let p = term.mf.params();
                let first = params.len();
                for (k, (&role, &value)) in rs.iter().zip(&p).enumerate() {
                    let (plo, phi) = match role {
                        Role::Position => (lo.min(value), hi.max(value)),
                        Role::Width => {
                            let m = value.abs();
                            let (a, b) = (m.min(width) * 0.01, m.max(width));
                            if value < 0.0 { (-b, -a) } else { (a, b) }
                        }
                        Role::Slope => {
                            let m = value.abs();
                            if value < 0.0 {
                                (-10.0 * m, -0.1 * m)
                            } else {
                                (0.1 * m, 10.0 * m)
                            }
                        }
                    };
                    #[expect(clippy::float_cmp, reason = "exactly on the edge is meant")]
                    let on_edge = role == Role::Position && (value == lo || value == hi);
                    let free = free_vars.contains(&(output, v)) && !(spec.pin_edges && on_edge);
                    params.push(Param {
                        name: format!("{vname}.{}.{}", term.name.as_str(), k + 1),
                        slot: MfSlot {
                            output,
                            variable: v,
                            term: t,
                        },
                        index: k,
                        role,
                        start: value,
                        lo: plo,
                        hi: phi,
                        source: if free { Source::Free(0) } else { Source::Fixed },
                    });
                }
                groups.push(ordered.iter().map(|&k| first + k).collect::<Vec<_>>());
            }
        }
        let index_of = |params: &[Param], name: &str| params.iter().position(|p| p.name == name);
        let unknown = |name: &str| TuneError::Parameter {
            name: name.to_owned(),
            reason: "no such parameter (parameters are named variable.term.k, k from 1)".into(),
        };
        for name in &spec.fixed {
            let i = index_of(&params, name).ok_or_else(|| unknown(name))?;
            params[i].source = Source::Fixed;
        }
        // Symmetry ties.
        for (name, centre) in &spec.mirror {
            let (output, v) = find_var(name).ok_or_else(|| TuneError::Parameter {
                name: name.clone(),
                reason: "no such variable to mirror".into(),
            })?;
            let var = variable(fis, output, v);
            let (lo, hi) = var.range();
            if ((lo + hi) / 2.0 - centre).abs() > 1e-9 * (hi - lo) {
                return Err(TuneError::Model(format!(
                    "'{name}' cannot mirror about {centre}: its range [{lo}, {hi}] is not symmetric about it"
                )));
            }
            let terms = var.terms();
            let n = terms.len();
            let base = params
                .iter()
                .position(|p| p.slot.variable == v && p.slot.output == output)
                .ok_or_else(|| TuneError::Model(format!("'{name}' has no parameters to mirror")))?;
            let offsets: Vec<usize> = terms
                .iter()
                .scan(base, |at, t| {
                    let here = *at;
                    *at += t.mf.kind().arity();
                    Some(here)
                })
                .collect();
            for k in 0..n.div_ceil(2) {
                let m = n - 1 - k;
                let (a, b) = (terms[k].mf.kind(), terms[m].mf.kind());
                if mirrored(a) != Some(b) {
                    return Err(TuneError::Model(format!(
                        "'{name}': term '{}' ({}) cannot mirror term '{}' ({}); mirroring needs piecewise-linear or spline shapes that match",
                        terms[m].name.as_str(),
                        b.matlab_name(),
                        terms[k].name.as_str(),
                        a.matlab_name()
                    )));
                }
                let arity = a.arity();
                for i in 0..arity {
                    let (leader, follower) = (offsets[k] + i, offsets[m] + arity - 1 - i);
                    let want = 2.0 * centre - params[leader].start;
                    if (params[follower].start - want).abs() > 1e-9 * (hi - lo) {
                        return Err(TuneError::Model(format!(
                            "'{name}' is not symmetric about {centre}: {} is {} but mirrors {} = {} (expected {want})",
                            params[follower].name,
                            params[follower].start,
                            params[leader].name,
                            params[leader].start
                        )));
                    }
                    if leader == follower {
                        // The centre of the middle term stays on the centre.
                        params[leader].source = Source::Fixed;
                    } else if leader < follower {
                        params[follower].source = Source::Tied {
                            leader,
                            scale: -1.0,
                            offset: 2.0 * centre,
                        };
                        if k == m {
                            // The middle term's left half stays left of the centre.
                            params[leader].hi = params[leader].hi.min(*centre);
                        }
                    }
                }
            }
        }
        for (lead, follow) in &spec.same {
            let var_of = |n: &str| {
                find_var(n)
                    .filter(|&(o, _)| o)
                    .ok_or_else(|| TuneError::Parameter {
                        name: n.to_owned(),
                        reason: "no such Mamdani output to tie".into(),
                    })
            };
            let (a, b) = (var_of(lead)?, var_of(follow)?);
            let of = |v: (bool, usize)| -> Vec<usize> {
                (0..params.len())
                    .filter(|&i| params[i].slot.output == v.0 && params[i].slot.variable == v.1)
                    .collect()
            };
            let (pa, pb) = (of(a), of(b));
            let same_kinds = pa.len() == pb.len()
                && pa.iter().zip(&pb).all(|(&i, &j)| {
                    params[i].index == params[j].index
                        && params[i].role == params[j].role
                        && (params[i].start - params[j].start).abs() <= 1e-12
                });
            if !same_kinds || variable(fis, a.0, a.1).range() != variable(fis, b.0, b.1).range() {
                return Err(TuneError::Model(format!(
                    "output '{follow}' cannot follow '{lead}': their ranges, shapes or parameters differ"
                )));
            }
            for (&i, &j) in pa.iter().zip(&pb) {
                params[j].source = Source::Tied {
                    leader: i,
                    scale: 1.0,
                    offset: 0.0,
                };
            }
        }
        // Strong partitions: feet tied to the neighbours' core ends; the cores in order.
        for name in &spec.partition {
            let (output, v) = find_var(name).ok_or_else(|| TuneError::Parameter {
                name: name.clone(),
                reason: "no such variable to keep a partition".into(),
            })?;
            let of: Vec<usize> = (0..params.len())
                .filter(|&i| params[i].slot.output == output && params[i].slot.variable == v)
                .collect();
            let terms = variable(fis, output, v).terms();
            let (lo, hi) = variable(fis, output, v).range();
            let mut at = of.first().copied().unwrap_or(0);
            // Per term: (left foot, core params, right foot) as indices into `params`.
            let mut parts = Vec::new();
            for t in terms {
                let kind = t.mf.kind();
                let (l, core, r): (Option<usize>, &[usize], Option<usize>) = match kind {
                    MfKind::Triangle => (Some(0), &[1], Some(2)),
                    MfKind::Trapezoid => (Some(0), &[1, 2], Some(3)),
                    MfKind::LeftShoulder => (None, &[0], Some(1)),
                    MfKind::RightShoulder => (Some(0), &[1], None),
                    _ => {
                        return Err(TuneError::Model(format!(
                            "variable '{name}': term '{}' ({}) cannot be part of a strong partition (triangles, trapezoids and shoulders can)",
                            t.name.as_str(),
                            kind.matlab_name()
                        )));
                    }
                };
                parts.push((
                    l.map(|k| at + k),
                    core.iter().map(|k| at + k).collect::<Vec<_>>(),
                    r.map(|k| at + k),
                ));
                at += kind.arity();
            }
            let tie = |params: &mut Vec<Param>, foot: usize, peak: usize| {
                if (params[foot].start - params[peak].start).abs() > 1e-9 * (hi - lo) {
                    return Err(TuneError::Model(format!(
                        "variable '{name}' is not a strong partition: {} is {} but the neighbouring {} is {}",
                        params[foot].name,
                        params[foot].start,
                        params[peak].name,
                        params[peak].start
                    )));
                }
                params[foot].source = Source::Tied {
                    leader: peak,
                    scale: 1.0,
                    offset: 0.0,
                };
                Ok(())
            };
            for k in 0..parts.len() {
                match (parts[k].0, k.checked_sub(1)) {
                    (Some(foot), Some(j)) => {
                        tie(&mut params, foot, *parts[j].1.last().unwrap_or(&foot))?
                    }
                    // The first term's left foot: on the range's end, or its own core start.
                    (Some(foot), None) if (params[foot].start - lo).abs() > 1e-9 * (hi - lo) => {
                        tie(&mut params, foot, parts[k].1[0])?;
                    }
                    _ => {}
                }
                match (parts[k].2, parts.get(k + 1)) {
                    (Some(foot), Some(next)) => tie(&mut params, foot, next.1[0])?,
                    (Some(foot), None) if (params[foot].start - hi).abs() > 1e-9 * (hi - lo) => {
                        tie(&mut params, foot, *parts[k].1.last().unwrap_or(&foot))?;
                    }
                    _ => {}
                }
            }
            if parts
                .iter()
                .enumerate()
                .any(|(k, p)| (p.0.is_none() && k > 0) || (p.2.is_none() && k + 1 < parts.len()))
            {
                return Err(TuneError::Model(format!(
                    "variable '{name}' is not a strong partition: a shoulder that is not at an end"
                )));
            }
            // The cores of all terms, in order.
            groups.push(parts.iter().flat_map(|p| p.1.iter().copied()).collect());
        }
        // A tie to a tied entry: tie to its root instead, so that one pass decodes.
        for i in 0..params.len() {
            let mut hops = 0;
            while let Source::Tied {
                leader,
                scale,
                offset,
            } = params[i].source
            {
                let Source::Tied {
                    leader: next,
                    scale: s2,
                    offset: o2,
                } = params[leader].source
                else {
                    break;
                };
                hops += 1;
                if next == i || hops > params.len() {
                    return Err(TuneError::Model(format!(
                        "{}: its ties form a loop",
                        params[i].name
                    )));
                }
                params[i].source = Source::Tied {
                    leader: next,
                    scale: scale * s2,
                    offset: scale * o2 + offset,
                };
            }
        }
        // User bounds.
        let mut user = vec![false; params.len()];
        for (name, lo, hi) in &spec.bounds {
            let i = index_of(&params, name).ok_or_else(|| unknown(name))?;
            check_pair(name, *lo, *hi)?;
            let p = &params[i];
            if !p.is_free() {
                return Err(TuneError::Parameter {
                    name: name.clone(),
                    reason: if p.is_tied() {
                        "tied to another parameter by symmetry: bound that one".into()
                    } else {
                        "fixed (its variable is not free, it is pinned to a range end, or it is the centre of a mirrored term)".into()
                    },
                });
            }
            if p.role == Role::Position {
                let var = variable(fis, p.slot.output, p.slot.variable);
                let (vlo, vhi) = var.range();
                if *lo < vlo.min(p.start) || *hi > vhi.max(p.start) {
                    return Err(TuneError::Bound {
                        parameter: name.clone(),
                        reason: format!(
                            "[{lo}, {hi}] leaves the range [{vlo}, {vhi}] of '{}'",
                            var.name()
                        ),
                    });
                }
            }
            if p.role != Role::Position && (*lo <= 0.0) != (p.start <= 0.0) {
                return Err(TuneError::Bound {
                    parameter: name.clone(),
                    reason: format!("[{lo}, {hi}] would change the sign of a width or slope"),
                });
            }
            params[i].lo = *lo;
            params[i].hi = *hi;
            user[i] = true;
        }
        // Fixed and tied entries: fixed ones at their value; tied ones take their bounds from
        // their leaders at the end.
        for p in &mut params {
            if matches!(p.source, Source::Fixed) {
                (p.lo, p.hi) = (p.start, p.start);
            }
        }
        // Monotone envelopes along each shape: tighten defaults, refuse contradicting user
        // bounds. Tied entries mirror free ones and are skipped (their leader's order holds).
        for g in &groups {
            let ids: Vec<usize> = g
                .iter()
                .copied()
                .filter(|&i| !params[i].is_tied())
                .collect();
            for w in 1..ids.len() {
                let (a, b) = (ids[w - 1], ids[w]);
                if params[b].lo < params[a].lo {
                    if user[b] || !params[b].is_free() {
                        return Err(order_error(&params[a], &params[b]));
                    }
                    params[b].lo = params[a].lo;
                }
            }
            for w in (1..ids.len()).rev() {
                let (a, b) = (ids[w - 1], ids[w]);
                if params[a].hi > params[b].hi {
                    if user[a] || !params[a].is_free() {
                        return Err(order_error(&params[a], &params[b]));
                    }
                    params[a].hi = params[b].hi;
                }
            }
            for &i in &ids {
                if params[i].lo > params[i].hi {
                    return Err(TuneError::Bound {
                        parameter: params[i].name.clone(),
                        reason: format!(
                            "no room between its neighbours' bounds ([{}, {}])",
                            params[i].lo, params[i].hi
                        ),
                    });
                }
            }
        }
        // Coordinates.
        let mut free = Vec::new();
        for (i, p) in params.iter_mut().enumerate() {
            if let Source::Free(c) = &mut p.source {
                *c = free.len();
                free.push(i);
            }
        }
        for i in 0..params.len() {
            if let Source::Tied {
                leader,
                scale,
                offset,
            } = params[i].source
            {
                let (a, b) = (
                    scale * params[leader].lo + offset,
                    scale * params[leader].hi + offset,
                );
                (params[i].lo, params[i].hi) = (a.min(b), a.max(b));
            }
        }
        if free.is_empty() {
            return Err(TuneError::NothingToTune);
        }
        let bounds = Bounds::new(
            &free
                .iter()
                .map(|&i| (params[i].lo, params[i].hi))
                .collect::<Vec<_>>(),
        )?;
        let mut space = Self {
            base: *fis,
            params,
            free,
            groups,
            bounds,
            monotone: Vec::new(),
            points: spec.monotone_points.max(2),
        };
        if spec.monotone {
            space.monotone = space.monotone_directions()?;
        }
        Ok(space)
    }

    /// The directions of the starting system's rule tables, with its surface's own worst
    /// step as the tolerance.
    fn monotone_directions(&self) -> Result<Vec<Monotone>, TuneError> {
        let FisEngine::Mamdani(m) = &self.base.engine else {
            return Err(TuneError::Model(
                "monotonicity is checked for Mamdani systems only".into(),
            ));
        };
        let mut found = Vec::new();
        for o in 0..m.outputs().len() {
            let (olo, ohi) = m.outputs()[o].range();
            for i in 0..m.inputs().len() {
                let report = check_rule_table(m, o, i, None, |_, _| {});
                let direction = report.direction;
                if report.pairs == 0
                    || !report.is_monotone()
                    || !matches!(
                        direction,
                        Direction::NonDecreasing | Direction::NonIncreasing
                    )
                {
                    continue;
                }
                let surface = check_surface(&self.base, o, i, direction, self.points);
                found.push(Monotone {
                    output: o,
                    input: i,
                    direction,
                    tolerance: surface.worst + 1e-9 * (ohi - olo),
                });
            }
        }
        if found.is_empty() {
            return Err(TuneError::Model(
                "--monotone: no output's rule table is monotone along any input in the starting system".into(),
            ));
        }
        Ok(found)
    }

    /// The number of free coordinates.
    pub fn dim(&self) -> usize {
        self.free.len()
    }

    /// The bounds of the free coordinates.
    pub fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    /// The starting system's coordinates.
    pub fn start(&self) -> Vec<f64> {
        self.free.iter().map(|&i| self.params[i].start).collect()
    }

    /// Every parameter (free, fixed and tied).
    pub fn params(&self) -> &[Param] {
        &self.params
    }

    /// The names of the free coordinates, in order.
    pub fn names(&self) -> Vec<&str> {
        self.free
            .iter()
            .map(|&i| self.params[i].name.as_str())
            .collect()
    }

    /// The starting system.
    pub fn base(&self) -> &Fis<f64, NI, NO, NT, NR> {
        &self.base
    }

    /// Every parameter's value for coordinates `x`: each limited to its bounds and, along
    /// its shape, to at least its left neighbour; tied ones set from their leaders.
    pub fn decode(&self, x: &[f64]) -> Vec<f64> {
        let mut table: Vec<f64> = self
            .params
            .iter()
            .map(|p| match p.source {
                Source::Free(c) => {
                    let v = x.get(c).copied().unwrap_or(p.start);
                    if v.is_nan() {
                        p.lo
                    } else {
                        v.clamp(p.lo, p.hi)
                    }
                }
                Source::Fixed | Source::Tied { .. } => p.start,
            })
            .collect();
        for g in &self.groups {
            let mut prev: Option<f64> = None;
            for &i in g {
                if self.params[i].is_tied() {
                    continue;
                }
                if let Some(prev) = prev {
                    table[i] = table[i]
                        .max(prev)
                        .clamp(self.params[i].lo, self.params[i].hi);
                }
                prev = Some(table[i]);
            }
        }
        for (i, p) in self.params.iter().enumerate() {
            if let Source::Tied {
                leader,
                scale,
                offset,
            } = p.source
            {
                table[i] = scale * table[leader] + offset;
            }
        }
        table
    }

    /// The system for coordinates `x`, or `None` if it is rejected: the engine's checks
    /// fail (they cannot for shapes kept in order) or, with [`Spec::monotone`], a
    /// monotone direction is broken.
    pub fn build(&self, x: &[f64]) -> Option<Fis<f64, NI, NO, NT, NR>> {
        let table = self.decode(x);
        let mut at = 0;
        let fis = self
            .base
            .with_mfs(|_, mf| {
                let arity = mf.kind().arity();
                let mut p = mf.params();
                p[..arity].copy_from_slice(&table[at..at + arity]);
                at += arity;
                Mf::from_params(mf.kind(), p)
            })
            .ok()?;
        self.is_monotone(&fis).then_some(fis)
    }

    /// Whether `fis` keeps every monotone direction of the starting system.
    pub fn is_monotone(&self, fis: &Fis<f64, NI, NO, NT, NR>) -> bool {
        let FisEngine::Mamdani(m) = &fis.engine else {
            return self.monotone.is_empty();
        };
        self.monotone.iter().all(|c| {
            check_rule_table(m, c.output, c.input, Some(c.direction), |_, _| {}).is_monotone()
        }) && self.monotone.iter().all(|c| {
            check_surface(fis, c.output, c.input, c.direction, self.points).worst <= c.tolerance
        })
    }

    /// The monotone directions kept, as `(output, input, direction)`.
    pub fn monotone_directions_kept(&self) -> Vec<(usize, usize, Direction)> {
        self.monotone
            .iter()
            .map(|c| (c.output, c.input, c.direction))
            .collect()
    }
}

fn order_error(a: &Param, b: &Param) -> TuneError {
    TuneError::Bound {
        parameter: if a.is_free() {
            a.name.clone()
        } else {
            b.name.clone()
        },
        reason: format!(
            "contradicts the shape's order: {} must not exceed {}, but their bounds are [{}, {}] and [{}, {}]",
            a.name, b.name, a.lo, a.hi, b.lo, b.hi
        ),
    }
}

/// The `.fis` system in `text` with the semantics (options) of `builtin`, for starting a
/// tuning run from other sets: a `.fis` file has no input policy or no-fire value. The file
/// must be shaped like `builtin`: the same variables (names and ranges), term names and
/// shapes, rules and operators; only the shapes' parameters may differ.
///
/// # Errors
/// [`TuneError::Model`] naming the parse error, or what is not shaped like `builtin`.
pub fn sets_from<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    text: &str,
    builtin: &Fis<f64, NI, NO, NT, NR>,
) -> Result<Fis<f64, NI, NO, NT, NR>, TuneError> {
    let FisEngine::Mamdani(m) = &builtin.engine else {
        return Err(TuneError::Model(
            "the built-in system is not Mamdani".into(),
        ));
    };
    let fis = Fis::<f64, NI, NO, NT, NR>::parse(text)
        .map_err(|e| TuneError::Model(e.to_string()))?
        .with_options(m.options())
        .map_err(|e| TuneError::Model(e.to_string()))?;
    let shape = |f: &Fis<f64, NI, NO, NT, NR>| {
        let kinds = |v: &[fuzzy_core::Variable<f64, NT>]| -> Vec<_> {
            v.iter()
                .flat_map(|v| {
                    let head = (*v.name(), v.range());
                    v.terms().iter().map(move |t| (head, t.name, t.mf.kind()))
                })
                .collect()
        };
        let FisEngine::Mamdani(m) = &f.engine else {
            return None;
        };
        Some((
            kinds(f.inputs()),
            kinds(f.mamdani_outputs()),
            m.rules().to_vec(),
            *m.ops(),
        ))
    };
    if shape(&fis) == shape(builtin) {
        Ok(fis)
    } else {
        Err(TuneError::Model(format!(
            "not shaped like '{}' (the same variables, ranges, terms, shapes, rules and operators)",
            builtin.name
        )))
    }
}

/// The `const` engine `engine` as a run-time `.fis` system named `name` with the same
/// semantics (its options: input policy, no-fire values, defuzzifier; its firing floor), the
/// start of a tuning run.
///
/// # Errors
/// [`TuneError::Model`] if the written text does not read back (it always does for an engine
/// the crate built) or the options are rejected.
pub fn fis_of<const NI: usize, const NO: usize, const NT: usize, const NR: usize, A, O, I, G, M>(
    name: &str,
    engine: &fuzzy_core::Mamdani<f64, NI, NO, NT, NR, fuzzy_core::Ops<A, O, I, G>, M>,
) -> Result<Fis<f64, NI, NO, NT, NR>, TuneError>
where
    A: fuzzy_core::fis::OperatorName,
    O: fuzzy_core::fis::OperatorName,
    I: fuzzy_core::fis::OperatorName,
    G: fuzzy_core::fis::OperatorName,
{
    let mut text = String::new();
    fuzzy_core::fis::write_mamdani(&fuzzy_core::Name::new(name), engine, &mut text)
        .map_err(|_| TuneError::Model(format!("{name}: cannot write it as .fis text")))?;
    Fis::parse(&text)
        .map_err(|e| TuneError::Model(format!("{name} as .fis: {e}")))?
        .with_options(engine.options())
        .and_then(|f| f.with_firing_floor(engine.firing_floor()))
        .map_err(|e| TuneError::Model(format!("{name}: {e}")))
}
