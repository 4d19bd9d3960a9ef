//! Data fitting: rows of inputs and target outputs, and the error of a system on them.
//!
//! A data file is text, one row per line: the inputs, then the target outputs, as numbers
//! separated by commas (or, in a line without commas, by spaces or tabs). Blank lines and
//! lines starting with `#` or `%` are skipped. The first row may be a header of names; it
//! must then name the model's inputs and outputs in order.

use fuzzy_core::fis::Fis;
use rand_core::{Rng as _, SeedableRng as _};
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::TuneError;
use crate::task::Task;

/// Rows of `inputs` input values and `outputs` target values.
#[derive(Clone, Debug, PartialEq)]
pub struct Dataset {
    inputs: usize,
    outputs: usize,
    values: Vec<f64>,
    lines: Vec<usize>,
}

impl Dataset {
    /// Reads `text`; `names`, if given, are the model's input then output names that a
    /// header row must repeat.
    ///
    /// # Errors
    /// [`TuneError::Data`] naming the line: a row with the wrong number of cells, a cell
    /// that is not a number or not finite, a header that does not name the model's
    /// variables; for a file without rows, line 1 ("no data rows").
    pub fn parse(
        text: &str,
        inputs: usize,
        outputs: usize,
        names: Option<&[&str]>,
    ) -> Result<Self, TuneError> {
        let width = inputs + outputs;
        let mut data = Self {
            inputs,
            outputs,
            values: Vec::new(),
            lines: Vec::new(),
        };
        let mut first = true;
        for (n, raw) in text.lines().enumerate() {
            let line = n + 1;
            let raw = raw.trim_start_matches('\u{feff}').trim();
            if raw.is_empty() || raw.starts_with('#') || raw.starts_with('%') {
                continue;
            }
            let cells: Vec<&str> = if raw.contains(',') {
                raw.split(',').map(str::trim).collect()
            } else {
                raw.split_whitespace().collect()
            };
            let header = first && cells.iter().all(|c| c.parse::<f64>().is_err());
            first = false;
            if cells.len() != width {
                return Err(TuneError::Data {
                    line,
                    reason: format!(
                        "{} column(s) where the model needs {width} ({inputs} input(s), then {outputs} output(s))",
                        cells.len()
                    ),
                });
            }
            if header {
                if let Some(names) = names {
                    let bad = cells
                        .iter()
                        .zip(names)
                        .find(|(c, n)| !c.trim_matches('"').eq_ignore_ascii_case(n));
                    if let Some((c, _)) = bad {
                        return Err(TuneError::Data {
                            line,
                            reason: format!(
                                "header names '{c}' where the model's variables are {}",
                                names.join(", ")
                            ),
                        });
                    }
                }
                continue;
            }
            for (col, cell) in cells.iter().enumerate() {
                let v: f64 = cell.parse().map_err(|_| TuneError::Data {
                    line,
                    reason: format!("column {}: '{cell}' is not a number", col + 1),
                })?;
                if !v.is_finite() {
                    return Err(TuneError::Data {
                        line,
                        reason: format!("column {}: '{cell}' is not finite", col + 1),
                    });
                }
                data.values.push(v);
            }
            data.lines.push(line);
        }
        if data.lines.is_empty() {
            return Err(TuneError::Data {
                line: 1,
                reason: "no data rows".into(),
            });
        }
        Ok(data)
    }

    /// Rows from `(inputs, targets)` pairs (all of the same lengths).
    pub fn from_rows(rows: &[(Vec<f64>, Vec<f64>)]) -> Self {
        let (inputs, outputs) = rows.first().map_or((0, 0), |(x, y)| (x.len(), y.len()));
        Self {
            inputs,
            outputs,
            values: rows
                .iter()
                .flat_map(|(x, y)| x.iter().chain(y).copied())
                .collect(),
            lines: (1..=rows.len()).collect(),
        }
    }

    /// The number of rows.
    pub fn len(&self) -> usize {
        self.lines.len()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.lines.is_empty()
    }

    /// The inputs and targets of row `i`.
    pub fn row(&self, i: usize) -> (&[f64], &[f64]) {
        let w = self.inputs + self.outputs;
        let r = &self.values[i * w..(i + 1) * w];
        r.split_at(self.inputs)
    }

    /// The file line of row `i`.
    pub fn line(&self, i: usize) -> usize {
        self.lines[i]
    }

    /// The rows split into training and validation sets: a share `validation` (0 to < 1) of
    /// the rows, drawn with `seed`, held out (at least one row if the share is positive and
    /// there are at least two rows).
    ///
    /// # Errors
    /// [`TuneError::Setting`] if the share is not in [0, 1).
    pub fn split(&self, validation: f64, seed: u64) -> Result<(Self, Self), TuneError> {
        if !(0.0..1.0).contains(&validation) {
            return Err(TuneError::Setting {
                name: "validation share",
                reason: format!("{validation} is not in [0, 1)"),
            });
        }
        let n = self.len();
        let mut order: Vec<usize> = (0..n).collect();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed ^ 0x5EED_DA7A);
        for i in (1..n).rev() {
            #[expect(clippy::cast_possible_truncation, reason = "i + 1 <= n fits")]
            let j = (rng.next_u64() % (i as u64 + 1)) as usize;
            order.swap(i, j);
        }
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            clippy::cast_precision_loss,
            reason = "a share of a row count"
        )]
        let mut held = (validation * n as f64).round() as usize;
        if validation > 0.0 && n >= 2 {
            held = held.clamp(1, n - 1);
        }
        let mut valid: Vec<usize> = order[..held].to_vec();
        let mut train: Vec<usize> = order[held..].to_vec();
        valid.sort_unstable();
        train.sort_unstable();
        Ok((self.subset(&train), self.subset(&valid)))
    }

    fn subset(&self, rows: &[usize]) -> Self {
        let w = self.inputs + self.outputs;
        Self {
            inputs: self.inputs,
            outputs: self.outputs,
            values: rows
                .iter()
                .flat_map(|&i| self.values[i * w..(i + 1) * w].iter().copied())
                .collect(),
            lines: rows.iter().map(|&i| self.lines[i]).collect(),
        }
    }
}

/// How the error over all rows and outputs is summed up.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Metric {
    /// Root mean square error.
    #[default]
    Rmse,
    /// Mean absolute error.
    Mae,
}

/// The data-fitting task: the [`Metric`] of a system's outputs against the targets, over
/// every row and output.
#[derive(Clone, Copy, Debug)]
pub struct FitTask<'a> {
    /// The rows.
    pub data: &'a Dataset,
    /// The error measure.
    pub metric: Metric,
}

impl FitTask<'_> {
    /// The error of `fis` on the rows (0 for no rows).
    pub fn error<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
        &self,
        fis: &Fis<f64, NI, NO, NT, NR>,
    ) -> f64 {
        let (mut sum, mut count) = (0.0, 0usize);
        let mut x = [0.0; NI];
        for r in 0..self.data.len() {
            let (inputs, targets) = self.data.row(r);
            for (slot, &v) in x.iter_mut().zip(inputs) {
                *slot = v;
            }
            let y = fis.eval(&x);
            for (&yi, &ti) in y.iter().zip(targets) {
                let e = yi - ti;
                sum += match self.metric {
                    Metric::Rmse => e * e,
                    Metric::Mae => e.abs(),
                };
                count += 1;
            }
        }
        if count == 0 {
            return 0.0;
        }
        #[expect(clippy::cast_precision_loss, reason = "a row count")]
        let mean = sum / count as f64;
        match self.metric {
            Metric::Rmse => mean.sqrt(),
            Metric::Mae => mean,
        }
    }
}

impl<const NI: usize, const NO: usize, const NT: usize, const NR: usize>
    Task<Fis<f64, NI, NO, NT, NR>> for FitTask<'_>
{
    fn cost(&self, system: &Fis<f64, NI, NO, NT, NR>) -> f64 {
        self.error(system)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_headers_and_errors() {
        let d = Dataset::parse(
            "# c\nx,y,z\n1, 2, 3\n\n4 5 6\n",
            2,
            1,
            Some(&["x", "y", "z"]),
        )
        .unwrap();
        assert_eq!(d.len(), 2);
        assert_eq!(d.row(1), (&[4.0, 5.0][..], &[6.0][..]));
        assert_eq!(d.line(1), 5);
        let err = |text: &str| {
            Dataset::parse(text, 2, 1, Some(&["x", "y", "z"]))
                .unwrap_err()
                .to_string()
        };
        assert_eq!(
            err("1,2,3\n1,2\n"),
            "line 2: 2 column(s) where the model needs 3 (2 input(s), then 1 output(s))"
        );
        assert_eq!(
            err("1,2,3\n1,b,3\n"),
            "line 2: column 2: 'b' is not a number"
        );
        assert_eq!(
            err("1,2,3\n1,inf,3\n"),
            "line 2: column 2: 'inf' is not finite"
        );
        assert_eq!(err("1,2,NaN\n"), "line 1: column 3: 'NaN' is not finite");
        assert_eq!(err(""), "line 1: no data rows");
        assert_eq!(err("# only\n\n"), "line 1: no data rows");
        assert_eq!(
            err("a,y,z\n1,2,3\n"),
            "line 1: header names 'a' where the model's variables are x, y, z"
        );
    }

    #[test]
    fn split_is_seeded_and_disjoint() {
        let rows: Vec<_> = (0..10).map(|i| (vec![f64::from(i)], vec![0.0])).collect();
        let d = Dataset::from_rows(&rows);
        let (t, v) = d.split(0.3, 4).unwrap();
        assert_eq!((t.len(), v.len()), (7, 3));
        assert_eq!(d.split(0.3, 4).unwrap(), (t.clone(), v.clone()));
        let mut all: Vec<usize> = (0..7)
            .map(|i| t.line(i))
            .chain((0..3).map(|i| v.line(i)))
            .collect();
        all.sort_unstable();
        assert_eq!(all, (1..=10).collect::<Vec<_>>());
        assert!(d.split(1.0, 0).is_err());
    }
}
