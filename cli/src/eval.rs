//! `fuzzydrive eval`: rows of inputs in, rows of outputs out.

use std::io::{BufRead, Write};

use fuzzy_core::Engine;
use fuzzy_core::fis::Fis;

use crate::model::Error;

/// Reads rows of input values (separated by blanks and/or commas; blank lines are skipped)
/// from `input` and writes, per row, the outputs separated by single spaces in shortest
/// round-trip form (`{:?}` of `f64`). Rows are successive steps: an output whose no-fire
/// policy is `Hold` keeps the previous row's value.
///
/// # Errors
/// A row that is not `n` numbers (the message names the line), or an I/O error.
pub fn run<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    model: &Fis<f64, NI, NO, NT, NR>,
    input: impl BufRead,
    mut output: impl Write,
) -> Result<(), Error> {
    let n_in = model.inputs().len();
    let n_out = model.n_outputs();
    let mut state = model.state();
    for (i, line) in input.lines().enumerate() {
        let line =
            line.map_err(|e| Error::new(format!("input line {}: cannot read stdin: {e}", i + 1)))?;
        let x =
            parse_row(&line, n_in).map_err(|e| Error::new(format!("input line {}: {e}", i + 1)))?;
        let Some(x) = x else { continue };
        Engine::step(model, &mut state, &x);
        let y = state.last;
        let mut text = String::new();
        for (k, v) in y.iter().take(n_out).enumerate() {
            if k > 0 {
                text.push(' ');
            }
            text.push_str(&format!("{v:?}"));
        }
        writeln!(output, "{text}")?;
    }
    output.flush()?;
    Ok(())
}

/// The values of one row (`None` for a blank line).
///
/// # Errors
/// A value that is not a number, or not exactly `n` values.
pub fn parse_row<const NI: usize>(line: &str, n: usize) -> Result<Option<[f64; NI]>, String> {
    let tokens: Vec<&str> = line
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
        .collect();
    if tokens.is_empty() {
        return Ok(None);
    }
    if tokens.len() != n {
        return Err(format!(
            "expected {n} input value(s), found {}",
            tokens.len()
        ));
    }
    let mut x = [0.0; NI];
    for (slot, tok) in x.iter_mut().zip(&tokens) {
        *slot = tok
            .parse::<f64>()
            .map_err(|_| format!("'{tok}' is not a number"))?;
    }
    Ok(Some(x))
}
