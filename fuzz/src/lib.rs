//! The checks of the fuzz targets, as functions of the raw fuzz data: `fuzz_targets/*.rs`
//! call them under libFuzzer (`cargo +nightly fuzz run TARGET`), and `tests/corpus.rs` replays
//! the committed corpus through them on the stable toolchain, without libFuzzer (`cargo test
//! --release --no-default-features`, what CI runs on every change).
//!
//! * [`parse_fis`], [`parse_fll`]: any text; the readers return an engine or an error, and an
//!   engine writes out and reads back to the same engine.
//! * [`eval_fis`]: a model and arbitrary `f64` inputs, evaluated in `f64`, `f32` and `Q16`.
//! * [`q16`]: `Q16` arithmetic against an exact `i128` reference.
//! * [`cli_eval`]: `fuzzydrive eval` on arbitrary bytes.
//! * [`closed_loop`]: the navigator and the simulator with arbitrary configurations and
//!   measurements.

use fuzzy_core::fis::{Fis, FisEngine, FisReal, Format};
use fuzzy_core::{DefaultMath, Engine, Literal, Math, Q16, Real, Status};

/// The model text before the first NUL byte of `data` (if it is UTF-8) and the bytes after it.
fn split(data: &[u8]) -> Option<(&str, &[u8])> {
    let at = data.iter().position(|&b| b == 0).unwrap_or(data.len());
    let text = core::str::from_utf8(&data[..at]).ok()?;
    Some((text, data.get(at + 1..).unwrap_or(&[])))
}

// ---------------------------------------------------------------------------------------------
// The readers.

/// The sizes every target reads models with.
const NI: usize = 4;
const NO: usize = 2;
const NT: usize = 8;
const NR: usize = 16;

type Model<T> = Fis<T, NI, NO, NT, NR>;

/// Inputs spread over `fis`'s input ranges: the lower ends, the midpoints, the upper ends.
fn spread<T: FisReal>(fis: &Model<T>) -> [[T; NI]; 3] {
    core::array::from_fn(|k| {
        let mut x = [T::ZERO; NI];
        for (xi, v) in x.iter_mut().zip(fis.inputs()) {
            let (lo, hi) = v.range();
            *xi = lo + (hi - lo) * T::from_f64(k as f64 / 2.0);
        }
        x
    })
}

fn fis_round_trip<T: FisReal>(text: &str)
where
    DefaultMath: Math<T>,
{
    let Ok(fis) = Model::<T>::parse(text) else {
        return;
    };
    let written = fis.to_string();
    let again = Model::<T>::parse(&written)
        .unwrap_or_else(|e| panic!("written text does not parse: {e}\n{written}"));
    assert_eq!(fis, again, "round trip changed the engine\n{written}");
    for x in spread(&fis) {
        for (o, y) in fis.eval(&x).iter().enumerate().take(fis.n_outputs()) {
            assert!(y.is_finite(), "output {o} not finite at {x:?}\n{written}");
        }
    }
}

/// Any text: the `.fis` reader returns an engine or an error, never panics; an engine it
/// returns writes out and reads back to the same engine, and evaluates to finite outputs.
pub fn parse_fis(data: &[u8]) {
    if let Ok(text) = core::str::from_utf8(data) {
        fis_round_trip::<f64>(text);
        fis_round_trip::<f32>(text);
    }
}

fn fll_round_trip<T: FisReal>(text: &str)
where
    DefaultMath: Math<T>,
{
    if let Ok(fis) = Model::<T>::parse_fll(text) {
        fll_checks(&fis);
    }
}

/// A system read from FLL or FCL: its FLL text reads back to a system that writes the same
/// text and evaluates the same (names aside, which the FLL writer makes words: `a@b` is
/// written `a_b`), its `.fis` text reads too, and its outputs are finite.
fn fll_checks<T: FisReal>(fis: &Model<T>)
where
    DefaultMath: Math<T>,
{
    let written = fis.fll().to_string();
    let again = Model::<T>::parse_fll(&written)
        .unwrap_or_else(|e| panic!("written FLL does not read: {e}\n{written}"));
    assert_eq!(
        again.fll().to_string(),
        written,
        "FLL text not a fixed point"
    );
    // `.fis` holds every system FLL does but hedge chains without one of fuzzylite's codes,
    // outputs in antecedents (links) and activation methods other than `General`.
    if fis.writable_as(Format::Fis) {
        let fis_text = fis.to_string();
        Model::<T>::parse(&fis_text)
            .unwrap_or_else(|e| panic!("its .fis text does not read: {e}\n{fis_text}"));
    } else {
        let hedged = |l: &Literal| matches!(l, Literal::Hedged(..));
        let linked = |l: &Literal| *l != Literal::Any;
        let activated = fis.activation() != fuzzy_core::activation::Activation::General;
        assert!(
            activated
                || fis.rules().iter().any(|r| r.links().iter().any(linked)
                    || r.antecedent().iter().chain(r.consequent()).any(hedged)),
            "FLL without hedges, links or an activation method that .fis cannot write:\n{written}"
        );
    }
    for x in spread(fis) {
        let (y, z) = (fis.eval(&x), again.eval(&x));
        assert_eq!(
            y, z,
            "the FLL round trip changed the outputs at {x:?}\n{written}"
        );
        for (o, y) in y.iter().enumerate().take(fis.n_outputs()) {
            assert!(y.is_finite(), "output {o} not finite at {x:?}\n{written}");
        }
    }
}

/// Any text: the FLL reader returns an engine or an error, never panics; an engine it returns
/// writes out as FLL and reads back to an engine that writes the same text and evaluates the
/// same, its `.fis` text reads too, and it evaluates to finite outputs.
pub fn parse_fll(data: &[u8]) {
    if let Ok(text) = core::str::from_utf8(data) {
        fll_round_trip::<f64>(text);
        fll_round_trip::<f32>(text);
    }
}

fn fcl_round_trip<T: FisReal>(text: &str)
where
    DefaultMath: Math<T>,
{
    let Ok(fis) = Model::<T>::parse_fcl(text) else {
        return;
    };
    // FCL reads with FLL's semantics: the FLL target's checks hold for it.
    fll_checks(&fis);
    assert!(!fis.writable_as(Format::Fcl), "FCL is read, not written");
}

/// Any text: the FCL reader returns an engine or an error, never panics; an engine it returns
/// is the engine its FLL text reads to, and passes [`parse_fll`]'s checks.
pub fn parse_fcl(data: &[u8]) {
    if let Ok(text) = core::str::from_utf8(data) {
        fcl_round_trip::<f64>(text);
        fcl_round_trip::<f32>(text);
    }
}

// ---------------------------------------------------------------------------------------------
// Evaluation.

/// Rows of inputs for a model with input ranges `ranges`: its range ends and midpoints (as
/// [`spread`]), one row of each special value (NaN, ±∞, MAX, a subnormal, −0), then up to 64
/// rows decoded from `bytes`, `NI` values each: a tag byte, then mostly a point in or just
/// beyond the input's range (2 bytes: from a quarter of the range below it to a quarter above),
/// and one in eight an arbitrary `f64` bit pattern (8 bytes).
fn rows(bytes: &[u8], ranges: &[(f64, f64)]) -> Vec<[f64; NI]> {
    let range = |i: usize| ranges.get(i).copied().unwrap_or((0.0, 1.0));
    let mut rows: Vec<[f64; NI]> = (0..3)
        .map(|k| {
            core::array::from_fn(|i| {
                let (lo, hi) = range(i);
                lo + (hi - lo) * (f64::from(k) / 2.0)
            })
        })
        .collect();
    for v in [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::MAX,
        f64::MIN_POSITIVE / 4.0,
        -0.0,
    ] {
        rows.push([v; NI]);
    }
    let mut u = Values(bytes);
    while !u.0.is_empty() && rows.len() < 64 + 9 {
        rows.push(core::array::from_fn(|i| {
            let tag = u.byte();
            if tag.is_multiple_of(8) {
                let b: [u8; 8] = core::array::from_fn(|_| u.byte());
                f64::from_bits(u64::from_le_bytes(b))
            } else {
                let (lo, hi) = range(i);
                let t = f64::from(u16::from_le_bytes([u.byte(), u.byte()])) / 65535.0;
                lo + (hi - lo) * (1.5 * t - 0.25)
            }
        }));
    }
    rows
}

/// `engine` on every row: finite outputs, inside the output's range where `bounded` and the
/// output was computed (a no-fire value, `Default=`, may lie anywhere), rule strengths in
/// [0, 1], the same outputs from `eval` and `infer`, and from `step` where an output fired.
fn check_engine<T, E>(engine: &E, rows: &[[T; NI]], bounded: bool)
where
    T: Real + core::fmt::Debug,
    E: Engine<NI, NO, Num = T, Inference = fuzzy_core::Inference<T, NO, NR>>,
{
    let mut state = engine.state();
    for x in rows {
        let y = engine.eval(x);
        let inf = engine.infer(x);
        assert_eq!(y, inf.outputs, "eval and infer differ at {x:?}");
        let stepped = engine.step(&mut state, x);
        // `step` differs from `eval` only where a `Hold` output keeps its last value.
        #[expect(clippy::needless_range_loop, reason = "o indexes three arrays")]
        for o in 0..engine.output_count() {
            if stepped.status[o] == Status::Fired {
                assert_eq!(stepped.outputs[o], y[o], "step and eval differ at {x:?}");
            }
        }
        #[expect(clippy::needless_range_loop, reason = "o indexes four arrays")]
        for o in 0..engine.output_count() {
            for (v, status) in [
                (y[o], inf.status[o]),
                (stepped.outputs[o], stepped.status[o]),
            ] {
                assert!(v.is_finite(), "output {o} is {v:?} at {x:?}");
                if bounded && status == Status::Fired {
                    let (lo, hi) = engine.output_range(o).unwrap();
                    assert!(
                        v >= lo && v <= hi,
                        "output {o} = {v:?} outside [{lo:?}, {hi:?}] at {x:?}"
                    );
                }
            }
        }
        for w in inf.strengths.iter().take(engine.rule_count()) {
            assert!(
                *w >= T::ZERO && *w <= T::ONE,
                "rule strength {w:?} at {x:?}"
            );
        }
    }
}

fn as_t<T: Real>(rows: &[[f64; NI]]) -> Vec<[T; NI]> {
    rows.iter().map(|r| r.map(T::from_f64)).collect()
}

fn eval_in<T: FisReal + core::fmt::Debug>(text: &str, rows: &[[f64; NI]])
where
    DefaultMath: Math<T>,
{
    if let Ok(fis) = Model::<T>::parse_any(text, |_| {}) {
        check_engine(&fis, &as_t::<T>(rows), fis.is_mamdani());
    }
}

/// A model (`.fis` or FLL, by content), a NUL byte, then inputs: every engine it reads
/// evaluates in `f64`, `f32` and (quantized, where rounding leaves it valid) `Q16` to
/// finite outputs, a Mamdani output inside its range ([`check_engine`]).
pub fn eval_fis(data: &[u8]) {
    let Some((text, inputs)) = split(data) else {
        return;
    };
    let Ok(fis) = Model::<f64>::parse_any(text, |_| {}) else {
        return;
    };
    let ranges: Vec<(f64, f64)> = fis.inputs().iter().map(|v| v.range()).collect();
    let rows = rows(inputs, &ranges);
    eval_in::<f64>(text, &rows);
    eval_in::<f32>(text, &rows);
    let q = as_t::<Q16>(&rows);
    match &fis.engine {
        FisEngine::Mamdani(m) => {
            if let Ok(e) = fuzzy_core::Mamdani::<Q16, NI, NO, NT, NR, _>::try_quantize(m) {
                check_engine(&e, &q, true);
            }
        }
        FisEngine::Sugeno(s) => {
            if let Ok(e) = fuzzy_core::Sugeno::<Q16, NI, NO, NT, NR, _>::try_quantize(s) {
                check_engine(&e, &q, false);
            }
        }
        // Each kind's engine on its own (their placeholders included).
        FisEngine::Hybrid(h) => {
            if let Ok(e) = fuzzy_core::Mamdani::<Q16, NI, NO, NT, NR, _>::try_quantize(h.mamdani())
            {
                check_engine(&e, &q, true);
            }
            if let Ok(e) = fuzzy_core::Sugeno::<Q16, NI, NO, NT, NR, _>::try_quantize(h.sugeno()) {
                check_engine(&e, &q, false);
            }
        }
        _ => {}
    }
}

// ---------------------------------------------------------------------------------------------
// Q16.

fn saturate(v: i128) -> i32 {
    v.clamp(i128::from(i32::MIN), i128::from(i32::MAX)) as i32
}

/// `n / d` for `d > 0`, rounded to nearest, ties away from zero.
fn round_div(n: i128, d: i128) -> i128 {
    let q = (n.abs() + d / 2) / d;
    if n < 0 { -q } else { q }
}

/// Two `Q16` bit patterns (the first 8 bytes, little-endian; missing bytes are 0): `+`, `−`,
/// negation, `×` and `÷` against an exact `i128` reference, rounded to nearest (ties away
/// from zero) and saturated as documented, `x ÷ 0` by the sign of `x`; and the `f64`
/// conversion round-trips.
pub fn q16(data: &[u8]) {
    let mut bytes = [0u8; 8];
    let n = data.len().min(8);
    bytes[..n].copy_from_slice(&data[..n]);
    let a = i32::from_le_bytes(bytes[..4].try_into().unwrap());
    let b = i32::from_le_bytes(bytes[4..].try_into().unwrap());
    let (x, y) = (Q16::from_bits(a), Q16::from_bits(b));
    let (wa, wb) = (i128::from(a), i128::from(b));
    assert_eq!((x + y).to_bits(), saturate(wa + wb), "{a} + {b}");
    assert_eq!((x - y).to_bits(), saturate(wa - wb), "{a} - {b}");
    assert_eq!((-x).to_bits(), saturate(-wa), "-{a}");
    assert_eq!(
        (x * y).to_bits(),
        saturate(round_div(wa * wb, 1 << 16)),
        "{a} * {b}"
    );
    let quotient = match b {
        0 if a > 0 => i128::from(i32::MAX),
        0 if a < 0 => i128::from(i32::MIN),
        0 => 0,
        _ => round_div((wa << 16) * wb.signum(), wb.abs()),
    };
    assert_eq!((x / y).to_bits(), saturate(quotient), "{a} / {b}");
    assert_eq!(
        Q16::from_f64(x.to_f64()).to_bits(),
        a,
        "f64 round trip of {a}"
    );
}

// ---------------------------------------------------------------------------------------------
// The command-line tool.

/// A model, a NUL byte, then what `fuzzydrive eval` reads on stdin: reading the model and the
/// rows fails with an error or prints, per row that is not blank, one finite number per
/// output (only such lines before an error, too); it never panics.
pub fn cli_eval(data: &[u8]) {
    use fuzzydrive_cli::{eval, model};
    let Some((text, stdin)) = split(data) else {
        return;
    };
    let Ok(m) = model::parse_text::<f64>(text, "fuzz") else {
        return;
    };
    let mut out = Vec::new();
    let ok = eval::run(&m, stdin, &mut out).is_ok();
    let out = String::from_utf8(out).expect("eval prints UTF-8");
    if ok {
        let rows = String::from_utf8_lossy(stdin);
        let blank = |l: &str| {
            l.split(|c: char| c.is_whitespace() || c == ',')
                .all(str::is_empty)
        };
        let n_rows = rows.lines().filter(|l| !blank(l)).count();
        assert_eq!(out.lines().count(), n_rows, "one line per row");
    }
    // Every line printed, before an error too:
    for line in out.lines() {
        let values: Vec<f64> = line
            .split(' ')
            .map(|t| t.parse().expect("a number"))
            .collect();
        assert_eq!(values.len(), m.n_outputs(), "{line}");
        assert!(values.iter().all(|v| v.is_finite()), "{line}");
    }
}

// ---------------------------------------------------------------------------------------------
// The navigator and the simulator.

/// Values decoded from fuzz bytes: mostly of a plausible size (so that most configurations
/// pass validation and the loop runs), sometimes a special value.
struct Values<'a>(&'a [u8]);

impl Values<'_> {
    fn byte(&mut self) -> u8 {
        let (&b, rest) = self.0.split_first().unwrap_or((&0, &[]));
        self.0 = rest;
        b
    }

    /// `typical` × [−2, 2) in most cases; one in eight a special value (NaN, ±∞, ±0, MAX,
    /// a subnormal, a huge finite one).
    fn value(&mut self, typical: f64) -> f64 {
        let tag = self.byte();
        if tag.is_multiple_of(8) {
            return [
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                0.0,
                -0.0,
                f64::MAX,
                f64::MIN_POSITIVE / 8.0,
                1e12 * typical,
            ][usize::from(self.byte() % 8)];
        }
        let m = u16::from_le_bytes([self.byte(), self.byte()]);
        let x = typical * (f64::from(m) / 32768.0);
        if tag & 1 == 1 { -x } else { x }
    }

    /// A plausible positive value, so that a configuration is usually valid.
    fn positive(&mut self, typical: f64) -> f64 {
        let v = self.value(typical);
        if v.is_nan() { v } else { v.abs() }
    }
}

/// A robot, a navigator configuration, a controller (the paper's fuzzy one or a classical
/// law) and then either arbitrary measurements for the navigator, or a whole scenario for the
/// simulator. A rejected configuration is an error; with an accepted one the navigator's
/// command is finite and within the wheel-speed limit whatever it measures, and the
/// simulated true pose never becomes NaN. Returns the number of control steps run.
pub fn closed_loop(data: &[u8]) -> usize {
    use fuzzydrive::baselines::{MoveToPoint, MoveToPose};
    use fuzzydrive::controllers::{Fuzzy, PAPER};
    use fuzzydrive::diffdrive::{Geometry, Integrator, MotorModel, Pose, Saturation, WheelLimits};
    use fuzzydrive::navigator::{
        Arrival, Controller, Feedback, Goal, Measurement, Navigator, NavigatorConfig, Supervision,
    };
    use fuzzydrive::scenario::Robot;

    fn drive<C: Controller<f64> + Clone>(
        controller: C,
        robot: Robot<f64>,
        nav: NavigatorConfig<f64>,
        simulate: bool,
        u: &mut Values,
    ) -> usize {
        let max = robot.limits.max_radps();
        let within = |c: fuzzydrive::diffdrive::WheelSpeeds<f64>| {
            c.right_radps.is_finite()
                && c.left_radps.is_finite()
                && c.right_radps.abs() <= max
                && c.left_radps.abs() <= max
        };
        if simulate {
            return simulation(controller, robot, nav, u, &within);
        }
        let Ok(mut navigator) = Navigator::new(robot, nav, controller) else {
            return 0;
        };
        let goal = Goal::new(u.value(20.0), u.value(15.0));
        let mut steps = 0;
        while steps < 256 && !u.0.is_empty() {
            steps += 1;
            let measured = Pose::new(u.value(20.0), u.value(15.0), u.value(3.2));
            let kind = u.byte();
            let d = if kind & 1 == 0 {
                navigator.update(measured, &goal)
            } else {
                // Any sensing: a pose or none, wheel speeds or none, any elapsed time.
                let m = Measurement {
                    pose: (kind & 2 == 0).then_some(measured),
                    wheels: (kind & 4 == 0).then(|| {
                        fuzzydrive::diffdrive::WheelSpeeds::new(u.value(10.0), u.value(10.0))
                    }),
                    elapsed_s: u.value(0.01),
                };
                navigator.update_with(m, &goal)
            };
            assert!(
                within(d.command),
                "command {:?} for {measured:?}",
                d.command
            );
            assert!(
                d.fault.is_none() || d.command == fuzzydrive::diffdrive::WheelSpeeds::ZERO,
                "a fault stops: {d:?}"
            );
            if kind & 8 != 0 {
                navigator.clear_fault();
            }
        }
        steps
    }

    fn simulation<C: Controller<f64>>(
        controller: C,
        robot: Robot<f64>,
        nav: NavigatorConfig<f64>,
        u: &mut Values,
        within: &dyn Fn(fuzzydrive::diffdrive::WheelSpeeds<f64>) -> bool,
    ) -> usize {
        use fuzzydrive::diffdrive::{PoseSigma, Sigma};
        use fuzzydrive::scenario::Scenario;
        use fuzzydrive::sim::Simulation;
        let mut sigma = |typical: f64| match u.byte() % 2 {
            0 => Sigma::PerSample(u.positive(typical)),
            _ => Sigma::Intensity(u.positive(typical)),
        };
        let mut scenario = Scenario::<f64>::paper_case_a();
        scenario.disturbance.wheel_noise = sigma(0.5);
        scenario.disturbance.pose_rate_noise = PoseSigma {
            x: sigma(0.05),
            y: sigma(0.05),
            theta: sigma(0.05),
        };
        scenario.disturbance.measurement_noise = PoseSigma {
            x: sigma(0.05),
            y: sigma(0.05),
            theta: sigma(0.01),
        };
        scenario.start = Pose::new(u.value(1.0), u.value(1.0), u.value(3.2));
        scenario.goal_x_m = u.value(20.0);
        scenario.goal_y_m = u.value(15.0);
        scenario.seed = u64::from(u.byte());
        scenario.tolerance_m = u.positive(0.1);
        scenario.dwell_s = u.positive(1.0);
        scenario.max_time_s = u.positive(5.0);
        let Ok(mut sim) = Simulation::try_new(robot, scenario, nav, controller) else {
            return 0;
        };
        // At most 2000 control steps (a long time limit is valid; the loop stays short).
        let mut steps = 0;
        while steps < 2000 {
            let Some(r) = sim.step() else { break };
            steps += 1;
            assert!(
                !(r.pose.x_m.is_nan() || r.pose.y_m.is_nan() || r.pose.theta_rad.is_nan()),
                "NaN true pose at step {}: {r:?}",
                r.step
            );
            assert!(
                within(r.decision.command),
                "command {:?}",
                r.decision.command
            );
        }
        let s = sim.summary();
        assert!(!s.path_length_m.is_nan(), "{s:?}");
        steps
    }

    let mut u = Values(data);
    let Ok(geometry) = Geometry::<f64>::try_new(u.positive(0.1), u.positive(0.5)) else {
        return 0;
    };
    let Ok(limits) = WheelLimits::<f64>::try_new(u.positive(10.0)) else {
        return 0;
    };
    let Ok(motor) = MotorModel::<f64>::try_new(u.positive(0.05), u.positive(20.0)) else {
        return 0;
    };
    let robot = Robot {
        geometry,
        limits,
        saturation: [
            Saturation::ClipEach,
            Saturation::ScaleBoth,
            Saturation::TurnPriority,
        ][usize::from(u.byte() % 3)],
        motor,
        integrator: [Integrator::ExactArc, Integrator::Rk4, Integrator::Euler]
            [usize::from(u.byte() % 3)],
        control_period_s: u.positive(0.01),
        plant_substeps: u32::from(u.byte() % 12),
    };
    let feedback = match u.byte() % 2 {
        0 => Feedback::Raw,
        _ => Feedback::Smoothed {
            gain: u.positive(0.5),
        },
    };
    let nav = NavigatorConfig {
        feedback,
        arrival: Arrival {
            stop_radius_m: u.positive(0.05),
            resume_radius_m: u.positive(0.25),
        },
        supervision: Supervision {
            max_coast_s: u.positive(0.2),
            max_jump_m: u.positive(0.75),
            max_elapsed_periods: u.positive(5.0),
            wheel_min_radps: u.positive(3.0),
            wheel_window_s: u.positive(0.1),
        },
    };
    let choice = u.byte();
    let simulate = choice & 0x80 != 0;
    match (choice & 0x7f) % 3 {
        0 => drive(Fuzzy::new(PAPER), robot, nav, simulate, &mut u),
        1 => match MoveToPoint::try_new(geometry, u.positive(0.5), u.positive(1.5)) {
            Ok(c) => drive(c, robot, nav, simulate, &mut u),
            Err(_) => 0,
        },
        _ => {
            let (k_rho, k_alpha, k_beta) = (u.value(3.0), u.value(8.0), u.value(-1.5));
            match MoveToPose::try_new(geometry, k_rho, k_alpha, k_beta, u.value(1.0)) {
                Ok(c) => drive(c, robot, nav, simulate, &mut u),
                Err(_) => 0,
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The tuner's data files.

/// Two bytes (the model's input and output counts, 1 to 4 and 1 to 2; a third, odd: a
/// header must name the variables `x1 …`, `y1 …`), then any text as `fuzzydrive tune --data`
/// reads it: an error that names a line of the text, or rows of the right widths, every value
/// finite, each from a line of the text, in order; splitting them for validation never panics
/// and keeps every row.
pub fn tune_data(data: &[u8]) {
    use fuzzydrive_tune::data::Dataset;
    let [a, b, c, rest @ ..] = data else {
        return;
    };
    let Ok(text) = core::str::from_utf8(rest) else {
        return;
    };
    let (inputs, outputs) = (usize::from(a % 4) + 1, usize::from(b % 2) + 1);
    let names: Vec<String> = (1..=inputs)
        .map(|i| format!("x{i}"))
        .chain((1..=outputs).map(|o| format!("y{o}")))
        .collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let n_lines = text.lines().count().max(1);
    match Dataset::parse(text, inputs, outputs, (c % 2 == 1).then_some(&names[..])) {
        Err(e) => {
            if let fuzzydrive_tune::TuneError::Data { line, .. } = e {
                assert!(
                    (1..=n_lines).contains(&line),
                    "line {line} of {n_lines}: {e}"
                );
            }
        }
        Ok(d) => {
            assert!(!d.is_empty(), "no rows accepted");
            let mut last = 0;
            for i in 0..d.len() {
                let (x, y) = d.row(i);
                assert_eq!((x.len(), y.len()), (inputs, outputs));
                assert!(x.iter().chain(y).all(|v| v.is_finite()), "{x:?} {y:?}");
                let line = d.line(i);
                assert!(line > last && line <= n_lines, "row {i} on line {line}");
                last = line;
            }
            let validation = f64::from(c / 2) / 127.0;
            if let Ok((train, valid)) = d.split(validation, u64::from(*a)) {
                assert_eq!(train.len() + valid.len(), d.len());
            }
        }
    }
}
