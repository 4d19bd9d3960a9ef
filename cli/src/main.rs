//! `fuzzydrive`: evaluate, plot, check and compile MATLAB `.fis` fuzzy inference systems.

use std::io::{self, BufWriter, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use fuzzy_core::fis::{Fis, Format};
use fuzzydrive_cli::model::{self, Tiered};
use fuzzydrive_cli::{DefuzzChoice, Error, bench, check, codegen, eval, surface, tune};

/// Evaluate, plot, check and compile MATLAB Fuzzy Logic Toolbox `.fis` files.
///
/// Numbers follow MATLAB's `evalfis`: inputs are not clipped, Mamdani outputs use a 101-point
/// discretisation of the output range, an output whose rules do not fire takes its range
/// midpoint.
#[derive(Parser, Debug)]
#[command(name = "fuzzydrive", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Evaluate MODEL on rows of input values read from stdin (blank- or comma-separated, one
    /// row per line); print each row's outputs separated by spaces.
    Eval {
        /// The `.fis`, `.fll` or `.fcl` file (read by content).
        model: PathBuf,
        #[command(flatten)]
        defuzz: DefuzzArgs,
        #[command(flatten)]
        policy: PolicyArgs,
    },
    /// Sample one output over a grid of two inputs; write CSV (`x,y,z` rows) and/or an SVG plot.
    Surface {
        /// The `.fis`, `.fll` or `.fcl` file (read by content).
        model: PathBuf,
        /// The input along x (name or 1-based number).
        #[arg(long, default_value = "1")]
        x: String,
        /// The input along y (name or 1-based number).
        #[arg(long, default_value = "2")]
        y: String,
        /// The output (name or 1-based number).
        #[arg(long, default_value = "1")]
        output: String,
        /// Grid points per input (range ends included).
        #[arg(long, default_value_t = 31, value_parser = clap::value_parser!(u16).range(2..=2000))]
        grid: u16,
        /// Value of another input (default: the middle of its range). Repeatable.
        #[arg(long = "at", value_name = "INPUT=VALUE")]
        at: Vec<String>,
        /// Write the CSV here (`-` for stdout). Without --csv and --plot, CSV goes to stdout.
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// Write an SVG heat map here.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
        #[command(flatten)]
        defuzz: DefuzzArgs,
        #[command(flatten)]
        policy: PolicyArgs,
    },
    /// Print Rust source of a `const` controller equal to MODEL, for no_std firmware (needs
    /// only the `fuzzy-core` crate; the compiler validates it).
    Codegen {
        /// The `.fis`, `.fll` or `.fcl` file (read by content).
        model: PathBuf,
        /// Name of the const item (default: the FIS name in upper case).
        #[arg(long, value_name = "IDENT")]
        name: Option<String>,
        /// Generate an `f32` controller (default `f64`).
        #[arg(long)]
        f32: bool,
        /// The math backend of smooth shapes: none, libm or micromath (default: none when
        /// every shape is piecewise linear, else libm). A backend needs the `fuzzy-core`
        /// feature of its name.
        #[arg(long, value_name = "BACKEND", value_parser = ["none", "libm", "micromath"])]
        math: Option<String>,
        /// The path of `fuzzy-core` in the code that includes the output: `fuzzydrive::fuzzy_core`
        /// in a crate that depends on `fuzzydrive` only.
        #[arg(long = "crate", value_name = "PATH", default_value = codegen::FUZZY_CORE)]
        krate: String,
        #[command(flatten)]
        defuzz: DefuzzArgs,
        #[command(flatten)]
        policy: PolicyArgs,
    },
    /// Validate MODEL and report input regions where no rule fires and whether the rule table
    /// is monotone.
    Check {
        /// The `.fis`, `.fll` or `.fcl` file (read by content).
        model: PathBuf,
        /// Grid points per input for the coverage scan (default: up to 1001, at most 20 000
        /// points in all).
        #[arg(long, value_parser = clap::value_parser!(u16).range(2..))]
        grid: Option<u16>,
        /// Exit with status 1 if there are warnings.
        #[arg(long)]
        strict: bool,
    },
    /// Time inference of MODEL over a fixed pseudo-random set of inputs in its ranges (the
    /// same on every run and machine) and print nanoseconds per inference.
    Bench {
        /// The `.fis`, `.fll` or `.fcl` file (read by content).
        model: PathBuf,
        /// Inferences per timed round.
        #[arg(long, default_value_t = 1_000_000, value_parser = clap::value_parser!(u64).range(1..))]
        iterations: u64,
        /// Timed rounds (after one warm-up round); the median is reported.
        #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u64).range(1..=1000))]
        rounds: u64,
        /// Distinct input vectors, cycled through.
        #[arg(long, default_value_t = 1024, value_parser = clap::value_parser!(u64).range(1..=1_000_000))]
        inputs: u64,
        /// Run the engine in `f32` (default `f64`).
        #[arg(long)]
        f32: bool,
        /// Print one JSON object instead of a sentence.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        defuzz: DefuzzArgs,
        #[command(flatten)]
        policy: PolicyArgs,
    },
    /// Convert MODEL between MATLAB's `.fis` and fuzzylite's FLL: read either, or FCL (by
    /// content), write OUT in the format its extension names (`.fis` or `.fll`) or --to gives.
    Convert {
        /// The `.fis`, `.fll` or `.fcl` file (read by content).
        model: PathBuf,
        /// The file to write (`-` for stdout); nothing is written if MODEL cannot be read.
        out: PathBuf,
        /// The format to write: fis or fll (default: OUT's extension).
        #[arg(long, value_parser = ["fis", "fll"])]
        to: Option<String>,
    },
    /// Tune MODEL's membership functions to rows of data (--data: inputs, then target
    /// outputs, per row, comma-separated) or to the closed-loop go-to-goal battery (--task
    /// go-to-goal) and write TUNED.fis. The last line on stdout is one JSON object: task,
    /// initial_cost, tuned_cost, evaluations, seconds, optimizer, seed, and train_rmse,
    /// validation_rmse (data) or initial_score, tuned_score (go-to-goal). Rules, ranges and
    /// operators are kept; shapes stay in order and inside their ranges.
    Tune(TuneArgs),
}

#[derive(Args, Debug)]
struct TuneArgs {
    /// The `.fis` file to start from.
    model: PathBuf,
    /// The data file: per row the inputs, then the target outputs (an optional header row
    /// names them; `#` lines are comments).
    #[arg(
        long,
        value_name = "ROWS.csv",
        required_unless_present = "task",
        conflicts_with = "task"
    )]
    data: Option<PathBuf>,
    /// A closed-loop task instead of data: `go-to-goal`, the battery of 64 simulated runs
    /// (4 of the paper's case B, 32 goals close by, 28 random starts and goals, all with the
    /// paper's noise; cost: time and path over their limits, effort, command variation, 100
    /// per failed run). The model's inputs are angle error and distance, its outputs right and
    /// left wheel speed, in that order.
    #[arg(long, value_name = "TASK", value_parser = ["go-to-goal"])]
    task: Option<String>,
    /// Go-to-goal: multiply the battery's noise by this (0: none).
    #[arg(long, value_name = "S", default_value_t = 1.0, requires = "task")]
    noise_scale: f64,
    /// Go-to-goal: the battery's runs of case B, goals close by (at most 128) and random
    /// starts and goals.
    #[arg(
        long,
        value_name = "B,N,R",
        default_value = "4,32,28",
        requires = "task"
    )]
    battery: String,
    /// Go-to-goal: the weights of a run's time, path, effort and command-variation ratios
    /// and the penalty of a failed run.
    #[arg(
        long,
        value_name = "T,P,E,S,F",
        default_value = "1,1,0.1,0.1,100",
        requires = "task"
    )]
    weights: String,
    /// Where the tuned model goes (written only when tuning has finished).
    #[arg(long, value_name = "TUNED.fis")]
    out: PathBuf,
    /// The optimiser: de (differential evolution), cmaes, pso or tlbo.
    #[arg(long, default_value = "de")]
    optimizer: String,
    /// The most cost evaluations.
    #[arg(long, value_name = "EVALS", default_value_t = 2000)]
    budget: usize,
    /// The seed: the same seed gives the same model, whatever the thread count.
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
    /// Only these variables' parameters are free (default: every input and output).
    #[arg(long, value_name = "VAR[,VAR...]", value_delimiter = ',')]
    free: Option<Vec<String>>,
    /// Keep these parameters (named variable.term.k, k from 1) as they are.
    #[arg(long, value_name = "PARAM[,PARAM...]", value_delimiter = ',')]
    fix: Vec<String>,
    /// Bound a free parameter: variable.term.k=LO:HI (repeatable).
    #[arg(long = "bound", value_name = "PARAM=LO:HI")]
    bounds: Vec<String>,
    /// Keep the go-to-goal symmetry: inputs with a range symmetric about 0 mirror about 0,
    /// and an output with the same sets as an earlier one keeps sharing them.
    #[arg(long)]
    symmetric: bool,
    /// Keep these variables strong partitions (memberships sum to 1; each foot stays on its
    /// neighbour's peak, so only the peaks move).
    #[arg(long, value_name = "VAR[,VAR...]", value_delimiter = ',')]
    partition: Vec<String>,
    /// Reject candidates that break a monotone direction of the model's rule table (on the
    /// table and on its sampled surface).
    #[arg(long)]
    monotone: bool,
    /// The share of rows held out for validation, in [0, 1).
    #[arg(long, value_name = "SHARE", default_value_t = 0.2)]
    validation: f64,
    /// Fit by mean absolute error instead of RMSE.
    #[arg(long)]
    mae: bool,
    #[command(flatten)]
    defuzz: DefuzzArgs,
}

/// The Mamdani defuzzifier (MATLAB's 101-point method by default).
#[derive(Args, Debug, Clone, Copy)]
struct DefuzzArgs {
    /// Discretise the output range with N points instead of MATLAB's 101.
    #[arg(long, value_name = "N", conflicts_with = "exact", value_parser = clap::value_parser!(u16).range(2..))]
    points: Option<u16>,
    /// Use the exact centroid (piecewise-linear output shapes, DefuzzMethod='centroid').
    #[arg(long)]
    exact: bool,
}

/// Inputs outside their ranges and outputs no rule fires for (MATLAB's behaviour by default).
#[derive(Args, Debug, Clone)]
struct PolicyArgs {
    /// Clamp every input to its range first (MATLAB evaluates the shapes beyond it; a model
    /// with `trapmf` feet past the range then fires no rule there).
    #[arg(long)]
    clamp: bool,
    /// An output's value when no rule fires for it: midpoint (MATLAB), hold (the previous
    /// output: the previous row's in eval, `NoFire::Hold` for `step` in codegen's output; the
    /// midpoint in surface and bench, which are stateless) or a number such as 0; one for
    /// every output, or a comma-separated list with one per output. Default: the file's
    /// (MATLAB's midpoint, unless fuzzylite's `Default` or `LockPrevious` key says otherwise).
    #[arg(
        long,
        value_name = "midpoint|hold|VALUE[,...]",
        allow_hyphen_values = true
    )]
    no_fire: Option<String>,
}

impl PolicyArgs {
    fn policy(&self) -> Result<model::Policy, Error> {
        Ok(model::Policy {
            clamp: self.clamp,
            no_fire: match &self.no_fire {
                Some(s) => model::Policy::parse_no_fire(s)?,
                None => Vec::new(),
            },
        })
    }
}

/// The model `source` (the text of `path`) with capacities `NI`, `NO`, `NT` and `NR`.
fn parse<
    T: fuzzy_core::fis::FisReal,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
>(
    source: &str,
    path: &Path,
) -> Result<Box<Fis<T, NI, NO, NT, NR>>, Error>
where
    fuzzy_core::DefaultMath: fuzzy_core::Math<T>,
{
    model::parse_text_in::<T, NI, NO, NT, NR>(source, &path.display().to_string())
}

/// As [`parse`], with the defuzzifier and policies of the command line.
fn load<
    T: fuzzy_core::fis::FisReal,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
>(
    source: &str,
    path: &Path,
    defuzz: DefuzzArgs,
    policy: &PolicyArgs,
) -> Result<Box<Fis<T, NI, NO, NT, NR>>, Error>
where
    fuzzy_core::DefaultMath: fuzzy_core::Math<T>,
{
    let policy = policy.policy()?;
    model::with_policy(
        model::with_defuzz(parse::<T, NI, NO, NT, NR>(source, path)?, defuzz.choice())?,
        &policy,
    )
}

impl DefuzzArgs {
    fn choice(self) -> DefuzzChoice {
        match (self.points, self.exact) {
            (Some(n), _) => DefuzzChoice::Points(n),
            (None, true) => DefuzzChoice::Exact,
            (None, false) => DefuzzChoice::Matlab,
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli.command) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("fuzzydrive: {e}");
            ExitCode::FAILURE
        }
    }
}

/// `r`, except that writing to a closed pipe (`| head`) is not a failure.
fn ok_if_closed(r: Result<(), Error>) -> Result<(), Error> {
    match r {
        Err(e) if e.is_broken_pipe() => Ok(()),
        other => other,
    }
}

/// `fuzzydrive tune`: a progress bar on a terminal, notes on stderr, the JSON line on stdout.
fn run_tune(a: TuneArgs) -> Result<(), Error> {
    let job = match a.data {
        Some(data) => tune::Job::Data {
            data,
            validation: a.validation,
            metric: if a.mae {
                fuzzydrive_tune::Metric::Mae
            } else {
                fuzzydrive_tune::Metric::Rmse
            },
        },
        None => {
            if !(a.noise_scale.is_finite() && a.noise_scale >= 0.0) {
                return Err(Error::new(format!(
                    "--noise-scale {}: must be finite and >= 0",
                    a.noise_scale
                )));
            }
            let mut task = fuzzydrive_tune::goal::GoToGoal::default();
            task.battery.noise_scale = a.noise_scale;
            let bad_battery = || {
                Error::new(format!(
                    "--battery '{}': expected three counts B,N,R (for example 4,32,28)",
                    a.battery
                ))
            };
            let counts: Vec<u32> = a
                .battery
                .split(',')
                .map(|c| c.trim().parse())
                .collect::<Result<_, _>>()
                .map_err(|_| bad_battery())?;
            let [b, n, r] = counts[..] else {
                return Err(bad_battery());
            };
            if b + n.min(128) + r == 0 {
                return Err(Error::new("--battery 0,0,0: no runs".to_owned()));
            }
            (task.battery.case_b, task.battery.near, task.battery.random) = (b, n, r);
            let bad_weights = || {
                Error::new(format!(
                    "--weights '{}': expected five finite numbers >= 0 T,P,E,S,F (for example 1,1,0.1,0.1,100)",
                    a.weights
                ))
            };
            let w: Vec<f64> = a
                .weights
                .split(',')
                .map(|c| c.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| bad_weights())?;
            let [time, path, effort, smoothness, failure] = w[..] else {
                return Err(bad_weights());
            };
            if !w.iter().all(|x| x.is_finite() && *x >= 0.0) {
                return Err(bad_weights());
            }
            task.weights = fuzzydrive::battery::Weights {
                time,
                path,
                effort,
                smoothness,
                failure,
            };
            tune::Job::GoToGoal(task)
        }
    };
    let options = tune::Options {
        model: a.model,
        job,
        out: a.out,
        settings: fuzzydrive_tune::Settings {
            optimizer: tune::optimizer(&a.optimizer)?,
            budget: a.budget,
            seed: a.seed,
            threads: a.threads,
            ..fuzzydrive_tune::Settings::default()
        },
        free: a.free,
        fix: a.fix,
        bounds: a.bounds,
        symmetric: a.symmetric,
        partition: a.partition,
        defuzz: a.defuzz.choice(),
        monotone: a.monotone,
    };
    let bar = io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(a.budget as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{bar:30} {pos}/{len} evaluations, {per_sec}, {eta} left, best {msg}",
        ) {
            bar.set_style(style);
        }
        bar
    });
    let mut progress = |p: &fuzzydrive_tune::Progress| {
        if let Some(bar) = &bar {
            bar.set_position(p.evaluations as u64);
            bar.set_message(format!("{:.6}", p.best_cost));
        }
    };
    let report = tune::run(&options, &mut progress);
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let report = report?;
    for note in &report.notes {
        eprintln!("fuzzydrive: {note}");
    }
    eprintln!(
        "fuzzydrive: wrote {} ({} evaluations in {:.2} s)",
        options.out.display(),
        report.evaluations,
        report.seconds
    );
    let mut out = io::stdout().lock();
    writeln!(out, "{}", report.json()).and_then(|()| out.flush())?;
    Ok(())
}

fn run(command: Command) -> Result<ExitCode, Error> {
    match command {
        // The tuner works in the standard tier, on a thread with the tiers' stack (a model is
        // copied by value: 346 KB with this tool's features).
        Command::Tune(a) => {
            std::thread::Builder::new()
                .stack_size(model::STACK_BYTES)
                .spawn(move || run_tune(a))
                .map_err(|e| Error::new(format!("cannot start a thread: {e}")))?
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic))?;
            Ok(ExitCode::SUCCESS)
        }
        command => {
            // Read once: each tier parses the same text (a pipe cannot be read twice).
            let source = model::read_text(command.model())?;
            model::in_tiers(Run(&command, &source))
        }
    }
}

/// A command other than `tune` and its model's text, for [`model::in_tiers`]: every arm
/// parses its model before it writes anything.
struct Run<'a>(&'a Command, &'a str);

impl Tiered<ExitCode> for Run<'_> {
    fn run<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
        &self,
    ) -> Result<ExitCode, Error> {
        run_in::<NI, NO, NT, NR>(self.0, self.1)
    }
}

impl Command {
    /// The model file of the command.
    fn model(&self) -> &Path {
        match self {
            Command::Tune(a) => &a.model,
            Command::Eval { model, .. }
            | Command::Surface { model, .. }
            | Command::Codegen { model, .. }
            | Command::Convert { model, .. }
            | Command::Check { model, .. }
            | Command::Bench { model, .. } => model,
        }
    }
}

/// `command`, whose model's text is `source`, with capacities `NI`, `NO`, `NT` and `NR`.
fn run_in<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    command: &Command,
    source: &str,
) -> Result<ExitCode, Error> {
    match command {
        Command::Tune(_) => unreachable!("`run` runs the tuner"),
        Command::Eval {
            model,
            defuzz,
            policy,
        } => {
            let m = load::<f64, NI, NO, NT, NR>(source, model, *defuzz, policy)?;
            if io::stdin().is_terminal() {
                eprintln!(
                    "fuzzydrive: reading rows of {} value(s) from stdin ({}); end with Ctrl-D",
                    m.inputs().len(),
                    m.inputs()
                        .iter()
                        .map(|v| v.name().as_str())
                        .collect::<Vec<_>>()
                        .join(" ")
                );
            }
            let stdout = io::stdout();
            ok_if_closed(eval::run(
                &m,
                io::stdin().lock(),
                BufWriter::new(stdout.lock()),
            ))?;
        }
        Command::Surface {
            model,
            x,
            y,
            output,
            grid,
            at,
            csv,
            plot,
            defuzz,
            policy,
        } => {
            let m = load::<f64, NI, NO, NT, NR>(source, model, *defuzz, policy)?;
            if m.inputs().len() < 2 {
                return Err(Error::new(format!(
                    "a surface needs two inputs; '{}' has one",
                    m.name
                )));
            }
            let (xi, yi) = (model::input_index(&*m, x)?, model::input_index(&*m, y)?);
            let oi = model::output_index(&*m, output)?;
            let mut fixed = [0.0; NI];
            for (slot, v) in fixed.iter_mut().zip(m.inputs()) {
                *slot = (v.range().0 + v.range().1) / 2.0;
            }
            for spec in at {
                let Some((name, value)) = spec.split_once('=') else {
                    return Err(Error::new(format!("--at '{spec}': expected INPUT=VALUE")));
                };
                let i = model::input_index(&*m, name.trim())?;
                if i == xi || i == yi {
                    return Err(Error::new(format!(
                        "--at '{spec}': '{}' is an axis of the surface (--x/--y), not a fixed input",
                        name.trim()
                    )));
                }
                fixed[i] = value
                    .trim()
                    .parse()
                    .map_err(|_| Error::new(format!("--at '{spec}': '{value}' is not a number")))?;
            }
            let s = surface::compute(&*m, xi, yi, oi, usize::from(*grid), &fixed)?;
            if let Some(path) = &plot {
                let title = format!(
                    "{}: {} over {} and {}",
                    m.name, s.names[2], s.names[0], s.names[1]
                );
                surface::plot_svg(&s, &title, path)?;
            }
            match csv.as_deref() {
                Some(p) if p != Path::new("-") => {
                    let file = std::fs::File::create(p)
                        .map_err(|e| Error::new(format!("cannot write {}: {e}", p.display())))?;
                    surface::write_csv(&s, BufWriter::new(file))?;
                }
                None if plot.is_some() => {}
                _ => {
                    ok_if_closed(surface::write_csv(&s, BufWriter::new(io::stdout().lock())))?;
                }
            }
        }
        Command::Codegen {
            model,
            name,
            f32,
            math,
            krate,
            defuzz,
            policy,
        } => {
            let file = format!(
                "`{}`",
                model
                    .file_name()
                    .map_or(model.display().to_string(), |n| n.to_string_lossy().into())
            );
            let math = match math.as_deref() {
                None => None,
                Some("none") => Some(codegen::MathBackend::None),
                Some("libm") => Some(codegen::MathBackend::Libm),
                Some(_) => Some(codegen::MathBackend::Micromath),
            };
            let text = if *f32 {
                let m = load::<f32, NI, NO, NT, NR>(source, model, *defuzz, policy)?;
                let ident = name
                    .clone()
                    .unwrap_or_else(|| codegen::const_name(m.name.as_str()));
                codegen::generate(&*m, &ident, &file, math, krate)?
            } else {
                let m = load::<f64, NI, NO, NT, NR>(source, model, *defuzz, policy)?;
                let ident = name
                    .clone()
                    .unwrap_or_else(|| codegen::const_name(m.name.as_str()));
                codegen::generate(&*m, &ident, &file, math, krate)?
            };
            let mut out = io::stdout().lock();
            if let Err(e) = out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
                if e.kind() != io::ErrorKind::BrokenPipe {
                    return Err(e.into());
                }
            }
        }
        Command::Convert { model, out, to } => {
            let name = out.to_string_lossy().into_owned();
            let format = match to.as_deref() {
                Some("fll") => Format::Fll,
                Some(_) => Format::Fis,
                None => Format::from_extension(&name).ok_or_else(|| {
                    Error::new(format!(
                        "{name}: give --to fis or --to fll, or an OUT ending in .fis or .fll"
                    ))
                })?,
            };
            if format == Format::Fcl {
                return Err(Error::new(format!(
                    "{name}: FCL is read, not written: give an OUT ending in .fis or .fll (or --to)"
                )));
            }
            let m = parse::<f64, NI, NO, NT, NR>(source, model)?;
            let mut text = String::new();
            m.write_as(format, &mut text).map_err(|_| {
                Error::new(format!(
                    "{}: .fis cannot hold this system: a name holds a control character, or a rule's hedges are not written with fuzzylite's codes (one hedge, or very very, with not outside; in a consequent, each output's hedges must extend the previous output's), or an output is in a rule's antecedent (a chained system); write .fll instead",
                    model.display()
                ))
            })?;
            if name == "-" {
                let mut stdout = io::stdout().lock();
                ok_if_closed(
                    stdout
                        .write_all(text.as_bytes())
                        .and_then(|()| stdout.flush())
                        .map_err(Error::from),
                )?;
            } else {
                model::write_atomically(out, &text)?;
            }
        }
        Command::Check {
            model,
            grid,
            strict,
        } => {
            let m = parse::<f64, NI, NO, NT, NR>(source, model)?;
            let mut out = io::stdout().lock();
            let mut warnings = 0;
            ok_if_closed(check::run(&*m, grid.map(usize::from), &mut out).map(|w| warnings = w))?;
            if *strict && warnings > 0 {
                return Err(Error::new(format!("{warnings} warning(s) (--strict)")));
            }
        }
        Command::Bench {
            model,
            iterations,
            rounds,
            inputs,
            f32,
            json,
            defuzz,
            policy,
        } => {
            let (n_inputs, rounds) = (*inputs as usize, *rounds as usize);
            let ((sentence, summary), report) = if *f32 {
                let m = load::<f32, NI, NO, NT, NR>(source, model, *defuzz, policy)?;
                (
                    bench_summary(&*m, "f32"),
                    bench::run(&*m, n_inputs, *iterations, rounds),
                )
            } else {
                let m = load::<f64, NI, NO, NT, NR>(source, model, *defuzz, policy)?;
                (
                    bench_summary(&*m, "f64"),
                    bench::run(&*m, n_inputs, *iterations, rounds),
                )
            };
            let (median, min, max) = (
                report.median_ns(),
                report.rounds_ns[0],
                report.rounds_ns[report.rounds_ns.len() - 1],
            );
            let file = model.display().to_string();
            if *json {
                println!(
                    "{{\"model\":{file:?},{summary},\"inputs\":{},\"iterations\":{},\"rounds\":{},\"ns_per_inference\":{median:.2},\"min_ns\":{min:.2},\"max_ns\":{max:.2}}}",
                    report.inputs,
                    report.iterations,
                    report.rounds_ns.len()
                );
            } else {
                println!(
                    "{file}: {median:.1} ns per inference (median of {} rounds of {} over {} fixed inputs; min {min:.1}, max {max:.1})",
                    report.rounds_ns.len(),
                    report.iterations,
                    report.inputs
                );
                println!("  ({sentence})");
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// The model's kind, number type, defuzzifier and size, as a sentence and as JSON members.
fn bench_summary<
    T: fuzzy_core::fis::FisReal,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
>(
    m: &Fis<T, NI, NO, NT, NR>,
    number: &str,
) -> (String, String) {
    let defuzz = match &m.engine {
        fuzzy_core::fis::FisEngine::Mamdani(e) => {
            let d = e.options().defuzz;
            match d.points() {
                Some(n) => format!("{} with {n} points", model::defuzz_name(d)),
                None => model::defuzz_name(d).to_owned(),
            }
        }
        fuzzy_core::fis::FisEngine::Sugeno(_) => "Sugeno weighted output".to_owned(),
        fuzzy_core::fis::FisEngine::Hybrid(h) => {
            let d = h.mamdani().options().defuzz;
            match d.points() {
                Some(n) => format!("{} with {n} points and weighted", model::defuzz_name(d)),
                None => format!("{} and weighted", model::defuzz_name(d)),
            }
        }
        _ => "unnamed".to_owned(),
    };
    let kind = match &m.engine {
        fuzzy_core::fis::FisEngine::Mamdani(_) => "mamdani",
        fuzzy_core::fis::FisEngine::Sugeno(_) => "sugeno",
        fuzzy_core::fis::FisEngine::Hybrid(_) => "hybrid",
        _ => "other",
    };
    let (ni, no, nr) = (m.inputs().len(), m.n_outputs(), m.n_rules());
    (
        format!("{kind}, {ni} input(s), {no} output(s), {nr} rule(s), {number}, {defuzz}"),
        format!(
            "\"type\":\"{kind}\",\"number\":\"{number}\",\"defuzz\":\"{defuzz}\",\"n_inputs\":{ni},\"n_outputs\":{no},\"n_rules\":{nr}"
        ),
    )
}
