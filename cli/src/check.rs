//! `fuzzydrive check`: what the parser validated, where no rule fires, and the rule table's
//! monotonicity.

use std::collections::VecDeque;
use std::io::Write;

use fuzzy_core::Status;
use fuzzy_core::fis::{Fis, FisEngine};

use crate::model::{Error, defuzz_name};
use crate::monotone::{Trend, rule_table};

/// The default number of grid points per input: at most 1001 and at most 20 000 points in all.
pub fn default_grid(n_inputs: usize) -> usize {
    let mut n = 1001usize;
    while n > 2
        && n.checked_pow(u32::try_from(n_inputs).unwrap_or(u32::MAX))
            .is_none_or(|t| t > 20_000)
    {
        n -= 1;
    }
    n
}

/// A connected set of grid points (axis neighbours) where no rule fires for an output.
#[derive(Debug, Clone, PartialEq)]
pub struct Gap {
    /// Per input, the smallest and largest value in the region.
    pub bounds: Vec<(f64, f64)>,
    /// How many grid points it has.
    pub points: usize,
}

/// Per output, the regions of the `grid^n` input grid where no rule fires, largest first.
pub fn gaps<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    model: &Fis<f64, NI, NO, NT, NR>,
    grid: usize,
) -> Vec<Vec<Gap>> {
    let inputs = model.inputs();
    let n = inputs.len();
    let grid = grid.max(2);
    let axes: Vec<Vec<f64>> = inputs
        .iter()
        .map(|v| {
            let (lo, hi) = v.range();
            (0..grid)
                .map(|k| lo + (hi - lo) * (k as f64 / (grid - 1) as f64))
                .collect()
        })
        .collect();
    let total = grid.pow(u32::try_from(n).unwrap_or(0));
    let n_out = model.n_outputs();
    // no_fire[o][flat index]
    let mut no_fire = vec![vec![false; total]; n_out];
    let mut idx = vec![0usize; n];
    for flat in 0..total {
        let mut rest = flat;
        for d in idx.iter_mut() {
            *d = rest % grid;
            rest /= grid;
        }
        let mut x = [0.0; NI];
        for (i, &k) in idx.iter().enumerate() {
            x[i] = axes[i][k];
        }
        let inf = model.infer(&x);
        for (o, mask) in no_fire.iter_mut().enumerate() {
            mask[flat] = inf.status[o] == Status::NoRuleFired;
        }
    }
    no_fire
        .iter()
        .map(|mask| {
            let mut seen = vec![false; total];
            let mut regions = Vec::new();
            for start in 0..total {
                if !mask[start] || seen[start] {
                    continue;
                }
                let mut bounds = vec![(f64::INFINITY, f64::NEG_INFINITY); n];
                let mut points = 0;
                let mut queue = VecDeque::from([start]);
                seen[start] = true;
                while let Some(p) = queue.pop_front() {
                    points += 1;
                    let mut stride = 1;
                    let mut rest = p;
                    for (i, b) in bounds.iter_mut().enumerate() {
                        let k = rest % grid;
                        rest /= grid;
                        let v = axes[i][k];
                        *b = (b.0.min(v), b.1.max(v));
                        let mut visit = |q: usize| {
                            if mask[q] && !seen[q] {
                                seen[q] = true;
                                queue.push_back(q);
                            }
                        };
                        if k > 0 {
                            visit(p - stride);
                        }
                        if k + 1 < grid {
                            visit(p + stride);
                        }
                        stride *= grid;
                    }
                }
                regions.push(Gap { bounds, points });
            }
            regions.sort_by_key(|r| std::cmp::Reverse(r.points));
            regions
        })
        .collect()
}

/// Writes the report; returns the number of warnings (outputs with gaps, non-monotone
/// input/output pairs).
///
/// # Errors
/// I/O.
pub fn run<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    model: &Fis<f64, NI, NO, NT, NR>,
    grid: Option<usize>,
    mut out: impl Write,
) -> Result<usize, Error> {
    let inputs = model.inputs();
    let n_out = model.n_outputs();
    let kind = match &model.engine {
        FisEngine::Mamdani(m) => {
            let points = m
                .defuzz()
                .points()
                .map_or(String::new(), |p| format!(", {p} points"));
            format!("Mamdani, {}{points}", defuzz_name(m.defuzz()))
        }
        FisEngine::Sugeno(s) => match s.method() {
            fuzzy_core::SugenoMethod::WeightedAverage => "Sugeno, wtaver".to_string(),
            fuzzy_core::SugenoMethod::WeightedSum => "Sugeno, wtsum".to_string(),
        },
        FisEngine::Hybrid(h) => {
            let m = h.mamdani();
            let points = m
                .defuzz()
                .points()
                .map_or(String::new(), |p| format!(", {p} points"));
            let weighted = h.weighted().iter().take(n_out).filter(|w| **w).count();
            let method = match h.sugeno().method() {
                fuzzy_core::SugenoMethod::WeightedAverage => "wtaver",
                fuzzy_core::SugenoMethod::WeightedSum => "wtsum",
            };
            format!(
                "hybrid: {} Mamdani output(s), {}{points}; {weighted} Takagi-Sugeno, {method}",
                n_out - weighted,
                defuzz_name(m.defuzz())
            )
        }
        _ => "a kind of system this tool does not name".to_string(),
    };
    writeln!(
        out,
        "ok: '{}' ({kind}): {} input(s), {n_out} output(s), {} rule(s)",
        model.name,
        inputs.len(),
        model.n_rules()
    )?;
    let mut warnings = 0;
    let grid = grid.unwrap_or_else(|| default_grid(inputs.len())).max(2);
    let total = grid.checked_pow(u32::try_from(inputs.len()).unwrap_or(u32::MAX));
    let Some(total) = total.filter(|&t| t <= 50_000_000) else {
        return Err(Error::new(format!(
            "--grid {grid} gives too many points for {} inputs",
            inputs.len()
        )));
    };
    writeln!(
        out,
        "coverage: {grid} point(s) per input over the input ranges ({total} points)"
    )?;
    for (o, regions) in gaps(model, grid).iter().enumerate() {
        let name = model
            .output(o)
            .map(|(n, _)| n.to_string())
            .unwrap_or_default();
        if regions.is_empty() {
            writeln!(out, "  output '{name}': a rule fires at every grid point")?;
            continue;
        }
        warnings += 1;
        let missing: usize = regions.iter().map(|r| r.points).sum();
        writeln!(
            out,
            "  warning: output '{name}': no rule fires at {missing} of {total} points ({:.2}%), in {} region(s); the output falls back to its range midpoint there:",
            100.0 * missing as f64 / total as f64,
            regions.len()
        )?;
        for r in regions.iter().take(8) {
            let parts: Vec<String> = r
                .bounds
                .iter()
                .zip(inputs)
                .map(|((lo, hi), v)| format!("{} in [{lo}, {hi}]", v.name()))
                .collect();
            writeln!(out, "    {} ({} point(s))", parts.join(", "), r.points)?;
        }
        if regions.len() > 8 {
            writeln!(out, "    … and {} more region(s)", regions.len() - 8)?;
        }
    }
    writeln!(
        out,
        "monotonicity (rule table only: AND rules that differ in one input):"
    )?;
    for (o, trends) in rule_table(model).iter().enumerate() {
        let name = model
            .output(o)
            .map(|(n, _)| n.to_string())
            .unwrap_or_default();
        let parts: Vec<String> = trends
            .iter()
            .zip(inputs)
            .map(|(t, v)| {
                if matches!(t, Trend::NotMonotone { .. }) {
                    warnings += 1;
                }
                format!("{}: {t}", v.name())
            })
            .collect();
        writeln!(out, "  output '{name}': {}", parts.join("; "))?;
    }
    Ok(warnings)
}
