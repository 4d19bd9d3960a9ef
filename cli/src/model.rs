//! Loading a `.fis` model, choosing its defuzzifier and finding variables by name.

use std::fmt;
use std::path::Path;

use fuzzy_core::fis::{Fis, FisEngine, FisReal, LargeFis, StandardFis};
use fuzzy_core::{DefaultMath, Defuzz, InputPolicy, Math, NoFire};

/// The most inputs a model may have in the standard tier ([`Model`]).
pub const MAX_INPUTS: usize = 8;
/// The most outputs a model may have in the standard tier.
pub const MAX_OUTPUTS: usize = 4;
/// The most membership functions a variable may have in the standard tier (a Sugeno output
/// often has one per rule).
pub const MAX_TERMS: usize = 64;
/// The most rules a model may have in the standard tier.
pub const MAX_RULES: usize = 256;

/// The most inputs a model may have at all (the large tier, [`LargeModel`]).
pub const LARGE_INPUTS: usize = 16;
/// The most outputs a model may have at all.
pub const LARGE_OUTPUTS: usize = 8;
/// The most membership functions a variable may have at all: a rule names a term by one byte
/// (`Literal::Is(u8)`, terms 0 to 255).
pub const LARGE_TERMS: usize = 256;
/// The most rules a model may have at all: 4 inputs of 8 terms, a full grid, is 4096.
pub const LARGE_RULES: usize = 4096;

/// A model read from a `.fis` or FLL file, in the standard tier of this tool's capacities
/// (346 KB with this tool's features, what nearly every model needs).
///
/// A model beyond it is read in the large tier ([`LargeModel`], 4 MB): every command
/// is generic over the capacities, and the tool tries the standard tier first. Inference
/// costs what the model holds, not what the tier has room for (`benches/runtime.rs`).
pub type Model<T = f64> = StandardFis<T>;

/// A model beyond the standard tier: up to [`LARGE_INPUTS`] inputs, [`LARGE_OUTPUTS`]
/// outputs, [`LARGE_TERMS`] terms per variable and [`LARGE_RULES`] rules.
pub type LargeModel<T = f64> = LargeFis<T>;

// The tiers' capacities are those of `fuzzy_core`'s types (a mismatch does not compile).
const _: fn(Model) -> Fis<f64, MAX_INPUTS, MAX_OUTPUTS, MAX_TERMS, MAX_RULES> = |m| m;
const _: fn(LargeModel) -> Fis<f64, LARGE_INPUTS, LARGE_OUTPUTS, LARGE_TERMS, LARGE_RULES> = |m| m;

/// The stack of the thread that reads and runs a model: a large-tier model is 4 MB (with
/// this tool's features) and the parser holds a few copies of it.
pub const STACK_BYTES: usize = 64 << 20;

/// A failure with a message for the user (printed as `fuzzydrive: <message>`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    message: String,
    io: Option<std::io::ErrorKind>,
    capacity: bool,
}

impl Error {
    /// A failure described by `message`.
    pub fn new(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            io: None,
            capacity: false,
        }
    }

    /// Whether this is a write to a closed pipe (`fuzzydrive eval … | head`), which is not
    /// a failure.
    pub fn is_broken_pipe(&self) -> bool {
        self.io == Some(std::io::ErrorKind::BrokenPipe)
    }

    /// Whether a model did not fit the capacities it was read with (a larger tier may hold
    /// it).
    pub fn is_capacity(&self) -> bool {
        self.capacity
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

impl From<std::io::Error> for Error {
    fn from(e: std::io::Error) -> Self {
        Self {
            message: e.to_string(),
            io: Some(e.kind()),
            capacity: false,
        }
    }
}

/// Which defuzzifier a Mamdani model runs with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DefuzzChoice {
    /// The file's method with MATLAB's 101 points (what `evalfis` does).
    #[default]
    Matlab,
    /// The file's method with this many points.
    Points(u16),
    /// The exact centroid (the file must say `centroid`).
    Exact,
}

/// Reads and parses `path` in the standard tier ([`Model`]).
///
/// # Errors
/// The file cannot be read, or it is not a valid `.fis` file within this tool's capacities
/// (the message gives `path:line:` and what is wrong).
pub fn load<T: FisReal>(path: &Path) -> Result<Box<Model<T>>, Error>
where
    DefaultMath: Math<T>,
{
    load_in(path)
}

/// As [`load`], with capacities `NI`, `NO`, `NT` and `NR`.
///
/// # Errors
/// As [`load`]; [`Error::is_capacity`] tells a model beyond these capacities.
pub fn load_in<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    path: &Path,
) -> Result<Box<Fis<T, NI, NO, NT, NR>>, Error>
where
    DefaultMath: Math<T>,
{
    parse_text_in(&read_text(path)?, &path.display().to_string())
}

/// The text of `path`.
///
/// # Errors
/// The file cannot be read, or it is not UTF-8 (the message names the line).
pub fn read_text(path: &Path) -> Result<String, Error> {
    let bytes = std::fs::read(path)
        .map_err(|e| Error::new(format!("cannot read {}: {e}", path.display())))?;
    String::from_utf8(bytes).map_err(|e| {
        // Name the line: a file saved in a legacy encoding (names with `ä` in Latin-1) fails here.
        let bytes = e.as_bytes();
        let at = e.utf8_error().valid_up_to();
        let line = bytes[..at].iter().filter(|&&b| b == b'\n').count() + 1;
        Error::new(format!(
            "{}:{line}: not UTF-8 text (byte 0x{:02X}); save the file as UTF-8",
            path.display(),
            bytes.get(at).copied().unwrap_or(0)
        ))
    })
}

/// Parses `.fis`, FLL or FCL text, whichever it is by content ([`fuzzy_core::fis::Format::of`]),
/// in the standard tier; `origin` names it in messages. What reads but may not be what the
/// author meant (a repeated `MF2` label, read by position as MATLAB does) is printed to
/// stderr as `fuzzydrive: origin:line: warning: …`.
///
/// # Errors
/// As [`load`].
pub fn parse_text<T: FisReal>(text: &str, origin: &str) -> Result<Box<Model<T>>, Error>
where
    DefaultMath: Math<T>,
{
    parse_text_in(text, origin)
}

/// As [`parse_text`], with capacities `NI`, `NO`, `NT` and `NR`.
///
/// # Errors
/// As [`load`]; [`Error::is_capacity`] tells a model beyond these capacities.
pub fn parse_text_in<
    T: FisReal,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
>(
    text: &str,
    origin: &str,
) -> Result<Box<Fis<T, NI, NO, NT, NR>>, Error>
where
    DefaultMath: Math<T>,
{
    let mut warnings = Vec::new();
    let parsed = Fis::<T, NI, NO, NT, NR>::parse_any(text, |w| warnings.push(w));
    // A model too large for these capacities prints its warnings when a tier reads it (see
    // [`in_tiers`]), not once per tier tried.
    let capacity = matches!(
        &parsed,
        Err(e) if matches!(
            e.kind,
            fuzzy_core::fis::FisErrorKind::TooMany {
                what: "inputs" | "outputs" | "membership functions" | "rules",
                ..
            }
        )
    );
    if !capacity {
        for w in &warnings {
            eprintln!("fuzzydrive: {origin}:{}: warning: {}", w.line, w.kind);
        }
    }
    match parsed {
        Ok(m) => Ok(Box::new(m)),
        Err(e) => {
            let hint = if capacity {
                format!(
                    " (fuzzydrive reads at most {NI} inputs, {NO} outputs, {NT} membership functions per variable and {NR} rules)"
                )
            } else {
                String::new()
            };
            let mut error = Error::new(format!("{origin}:{}: {}{hint}", e.line, e.kind));
            error.capacity = capacity;
            Err(error)
        }
    }
}

/// Runs `f` with the standard tier's capacities, and again with the large tier's if a model
/// it reads is beyond the standard tier ([`Error::is_capacity`]), on a thread with a stack
/// of [`STACK_BYTES`]. `f` must parse its model before it writes anything, and read its file
/// once, before (a pipe cannot be read twice).
///
/// # Errors
/// `f`'s, or a thread that cannot start.
pub fn in_tiers<R: Send>(f: impl Tiered<R> + Sync) -> Result<R, Error> {
    std::thread::scope(|scope| {
        std::thread::Builder::new()
            .stack_size(STACK_BYTES)
            .spawn_scoped(scope, || {
                match f.run::<MAX_INPUTS, MAX_OUTPUTS, MAX_TERMS, MAX_RULES>() {
                    Err(e) if e.is_capacity() => {
                        f.run::<LARGE_INPUTS, LARGE_OUTPUTS, LARGE_TERMS, LARGE_RULES>()
                    }
                    other => other,
                }
            })
            .map_err(|e| Error::new(format!("cannot start a thread: {e}")))?
            .join()
            .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
    })
}

/// Work generic over a tier's capacities (see [`in_tiers`]).
pub trait Tiered<R> {
    /// Does the work with capacities `NI`, `NO`, `NT` and `NR`.
    ///
    /// # Errors
    /// Any; one with [`Error::is_capacity`] from reading the model makes [`in_tiers`] try
    /// the next tier.
    fn run<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
        &self,
    ) -> Result<R, Error>;
}

/// `model` with the defuzzifier `choice`.
///
/// # Errors
/// `--points`/`--exact` on a Sugeno model, `--exact` on a method other than `centroid`, or a
/// defuzzifier the model's shapes do not allow (the exact centroid needs piecewise-linear
/// output shapes).
pub fn with_defuzz<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    model: Box<Fis<T, NI, NO, NT, NR>>,
    choice: DefuzzChoice,
) -> Result<Box<Fis<T, NI, NO, NT, NR>>, Error>
where
    DefaultMath: Math<T>,
{
    // (A hybrid system's Mamdani outputs take the choice; its weighted ones have none.)
    let current = match &model.engine {
        FisEngine::Mamdani(m) => m.defuzz(),
        FisEngine::Hybrid(h) => h.mamdani().defuzz(),
        _ => {
            return match choice {
                DefuzzChoice::Matlab => Ok(model),
                _ => Err(Error::new(format!(
                    "'{}' is a Sugeno system, which has no defuzzifier: --points and --exact apply to Mamdani systems",
                    model.name
                ))),
            };
        }
    };
    let defuzz = match choice {
        DefuzzChoice::Matlab => return Ok(model),
        DefuzzChoice::Exact if matches!(current, Defuzz::Centroid { .. }) => Defuzz::ExactCentroid,
        DefuzzChoice::Exact => {
            return Err(Error::new(format!(
                "--exact needs DefuzzMethod='centroid'; '{}' uses {}",
                model.name,
                defuzz_name(current)
            )));
        }
        DefuzzChoice::Points(points) => match current {
            Defuzz::ExactCentroid | Defuzz::Centroid { .. } => Defuzz::Centroid { points },
            Defuzz::Bisector { .. } => Defuzz::Bisector { points },
            Defuzz::MeanOfMaximum { .. } => Defuzz::MeanOfMaximum { points },
            Defuzz::SmallestOfMaximum { .. } => Defuzz::SmallestOfMaximum { points },
            Defuzz::LargestOfMaximum { .. } => Defuzz::LargestOfMaximum { points },
        },
    };
    let name = model.name;
    (*model)
        .with_defuzz(defuzz)
        .map(Box::new)
        .map_err(|e| Error::new(format!("'{name}' cannot use {}: {e}", defuzz_name(defuzz))))
}

/// What a model does with inputs outside their ranges and outputs no rule fires for. A `.fis`
/// file cannot say (MATLAB evaluates shapes beyond the range and gives the midpoint); a
/// `const` engine can, and `codegen` writes these into the generated controller.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Policy {
    /// Clamp each input to its range first (a `.fis` written for MATLAB often has `trapmf`
    /// feet beyond the range: past them no rule fires).
    pub clamp: bool,
    /// The value of an output when no rule fires for it: one policy for every output, or one
    /// per output (empty: the file's, which is MATLAB's midpoint unless fuzzylite's `Default`
    /// or `LockPrevious` says otherwise).
    pub no_fire: Vec<NoFire<f64>>,
}

impl Policy {
    /// Parses a `--no-fire` value: `midpoint`, `hold` or a number, or a comma-separated list
    /// of them, one per output.
    ///
    /// # Errors
    /// Anything else, or a number that is not finite.
    pub fn parse_no_fire(s: &str) -> Result<Vec<NoFire<f64>>, Error> {
        s.split(',')
            .map(|p| match p.trim() {
                "midpoint" => Ok(NoFire::Midpoint),
                "hold" => Ok(NoFire::Hold),
                v => match v.parse::<f64>() {
                    Ok(x) if x.is_finite() => Ok(NoFire::Value(x)),
                    _ => Err(Error::new(format!(
                        "--no-fire '{s}': '{}' is not midpoint, hold or a finite number",
                        p.trim()
                    ))),
                },
            })
            .collect()
    }
}

/// `model` with input and no-fire policy `policy` (its defuzzifier kept).
///
/// # Errors
/// A no-fire value the number type cannot hold (for example beyond `f32`'s range), or a
/// list of no-fire values whose length is neither 1 nor the number of outputs.
pub fn with_policy<T: FisReal, const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    model: Box<Fis<T, NI, NO, NT, NR>>,
    policy: &Policy,
) -> Result<Box<Fis<T, NI, NO, NT, NR>>, Error>
where
    DefaultMath: Math<T>,
{
    let n_out = model.n_outputs();
    if !matches!(policy.no_fire.len(), 0 | 1) && policy.no_fire.len() != n_out {
        return Err(Error::new(format!(
            "--no-fire: {} values for the {n_out} outputs of '{}' (give one for all, or one per output)",
            policy.no_fire.len(),
            model.name
        )));
    }
    if !policy.clamp && policy.no_fire.is_empty() {
        return Ok(model);
    }
    // The file's own no-fire values stand where `--no-fire` gives none.
    let (defuzz, file) = match &model.engine {
        FisEngine::Mamdani(m) => (m.defuzz(), *m.no_fire()),
        FisEngine::Sugeno(s) => (Defuzz::MATLAB, *s.no_fire()),
        FisEngine::Hybrid(h) => {
            let (m, s) = (h.mamdani().no_fire(), h.sugeno().no_fire());
            let each = std::array::from_fn(|o| if h.weighted()[o] { s[o] } else { m[o] });
            (h.mamdani().defuzz(), each)
        }
        _ => {
            return Err(Error::new(format!(
                "'{}': --clamp and --no-fire apply to Mamdani, Sugeno and hybrid systems",
                model.name
            )));
        }
    };
    let mut options = fuzzy_core::Options::new(defuzz).with_inputs(if policy.clamp {
        InputPolicy::Clamp
    } else {
        InputPolicy::AsIs
    });
    for (o, &from_file) in file.iter().enumerate().take(n_out) {
        let nf = match policy.no_fire.get(o).or(policy.no_fire.first()) {
            None => from_file,
            Some(NoFire::Midpoint) => NoFire::Midpoint,
            Some(NoFire::Hold) => NoFire::Hold,
            Some(&NoFire::Value(v)) => NoFire::Value(T::from_f64(v)),
        };
        options = options.with_no_fire(o, nf);
    }
    let name = model.name;
    (*model)
        .with_options(options)
        .map(Box::new)
        .map_err(|e| Error::new(format!("'{name}' cannot use --no-fire: {e}")))
}

/// The MATLAB name of a defuzzifier (`exact centroid` for ours).
pub fn defuzz_name(d: Defuzz) -> &'static str {
    match d {
        Defuzz::ExactCentroid => "the exact centroid",
        Defuzz::Centroid { .. } => "centroid",
        Defuzz::Bisector { .. } => "bisector",
        Defuzz::MeanOfMaximum { .. } => "mom",
        Defuzz::SmallestOfMaximum { .. } => "som",
        Defuzz::LargestOfMaximum { .. } => "lom",
    }
}

/// The index of the input named `spec`, or given by its 1-based number.
///
/// # Errors
/// No such input.
pub fn input_index<
    T: FisReal,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
>(
    model: &Fis<T, NI, NO, NT, NR>,
    spec: &str,
) -> Result<usize, Error> {
    let names: Vec<&str> = model.inputs().iter().map(|v| v.name().as_str()).collect();
    find(&names, spec)
        .ok_or_else(|| Error::new(format!("no input '{spec}' (inputs: {})", names.join(", "))))
}

/// The index of the output named `spec`, or given by its 1-based number.
///
/// # Errors
/// No such output.
pub fn output_index<
    T: FisReal,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
>(
    model: &Fis<T, NI, NO, NT, NR>,
    spec: &str,
) -> Result<usize, Error> {
    let names: Vec<&str> = (0..model.n_outputs())
        .filter_map(|o| model.output(o))
        .map(|(n, _)| n.as_str())
        .collect();
    find(&names, spec).ok_or_else(|| {
        Error::new(format!(
            "no output '{spec}' (outputs: {})",
            names.join(", ")
        ))
    })
}

fn find(names: &[&str], spec: &str) -> Option<usize> {
    names
        .iter()
        .position(|n| *n == spec)
        .or_else(|| names.iter().position(|n| n.eq_ignore_ascii_case(spec)))
        .or_else(|| {
            spec.parse::<usize>()
                .ok()
                .filter(|&k| k >= 1 && k <= names.len())
                .map(|k| k - 1)
        })
}

/// Writes `text` to a temporary file beside `path`, then renames it over `path`: a reader
/// never sees half a file, and a failed run leaves `path` as it was.
///
/// # Errors
/// `path` has no file name, or the file cannot be written.
pub fn write_atomically(path: &Path, text: &str) -> Result<(), Error> {
    let name = path
        .file_name()
        .ok_or_else(|| Error::new(format!("{}: not a file name", path.display())))?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".tmp{}", std::process::id()));
    let tmp = path.with_file_name(tmp_name);
    let fail = |e: std::io::Error| Error::new(format!("cannot write {}: {e}", path.display()));
    std::fs::write(&tmp, text).map_err(fail)?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        fail(e)
    })
}
