//! Instructions per inference of the paper's controller, counted with SysTick under QEMU's
//! `-icount shift=10` (every instruction advances virtual time by 1024 ns, and SysTick follows
//! virtual time; see `../shared/EMBEDDED.md`). Run by `scripts/firmware_cost.sh`; the runner of
//! `cargo run` has no `-icount`, and then this program says so and fails.
//!
//! Method: SysTick runs from the core clock over its whole 24-bit range. A measurement reads it,
//! passes the inputs through `black_box` (so nothing is computed before the first read), calls
//! the function under test (`#[inline(never)]`, so the call is counted too), passes the result
//! through `black_box` (so nothing is left for after the second read) and reads it again. The
//! same window around no call is subtracted. Ticks become instructions by a calibration with
//! `cortex_m::asm::delay`, whose loop is two instructions per iteration: two loop lengths,
//! and their difference in ticks over their difference in instructions. These are instruction
//! counts, not cycles.
//!
//! One measurement per build: set `FUZZYDRIVE_COST` to its name when building (`f32_exact`,
//! `q16_exact`, `q16_101`, `step_f32`, `step_q16`, `step_fixed`, `agile_f32` or `agile_q16`),
//! and the program
//! measures only that. Its
//! controller then has one call site, as in a firmware that flashes one controller, and the
//! optimiser folds the `const` configuration into the code (which rules there are, which
//! defuzzifier, which outputs are chained): that is the cost the README quotes. Without
//! `FUZZYDRIVE_COST` it measures all eight in one program, where each engine's code is shared by
//! several call sites and runs on the configuration as data (`name=...` lines prefixed
//! `shared_`).
//!
//! Measured: [`PAPER_F32`] (exact centroid), [`PAPER_Q16`] (exact centroid),
//! [`PAPER_Q16_SAMPLED`] (MATLAB's 101-point centroid), [`AGILE_F32`] and [`AGILE_Q16`] on 1024
//! inputs spread over the input
//! space (the low-discrepancy sequence of `benches/inference.rs`), and the whole control step
//! (navigator, controller and motor adapter, as `panic_free` runs it) over the first 1024 control
//! steps of case B: `step_f32` and `step_q16` with the navigator in `f32` (the controller in
//! `f32` or Q16), `step_fixed` with everything in Q16 (navigator, controller, duty; the
//! loop closed by the Q16 simulation). Output lines: `cost name=... n=... min=... mean=... max=...` (mean with one
//! decimal), then `calibration ...` and `result PASS`.
#![no_std]
#![no_main]

use core::fmt::Write;
use core::hint::black_box;

use cortex_m::peripheral::{SYST, syst::SystClkSource};
use cortex_m_rt::entry;
use fuzzydrive::control_loop::ControlLoop;
use fuzzydrive::controllers::{AGILE_F32, Fuzzy, PAPER_F32};
use fuzzydrive::diffdrive::{Float, Pose};
use fuzzydrive::fixed_point::{AGILE_Q16, PAPER_Q16, PAPER_Q16_SAMPLED};
use fuzzydrive::fuzzy_core::Q16;
use fuzzydrive::navigator::{self, Decision, Goal, Measurement, Navigator, NavigatorConfig};
use fuzzydrive::scenario::{ROBOT_F32, ROBOT_Q16, Robot, Scenario};
use fuzzydrive::sim::Simulation;
use fuzzydrive_firmware::board::{self, BOARD, Host};
use fuzzydrive_firmware::mission::{self, StandInMotor};

/// Inputs (and control steps) measured per function.
const N: u32 = 1024;

/// The measurement of this build (`FUZZYDRIVE_COST`), or `None` (unset or empty) for all.
const ONLY: Option<&str> = match option_env!("FUZZYDRIVE_COST") {
    Some(name) if !name.is_empty() => Some(name),
    _ => None,
};

/// Whether this build measures `name`.
const fn wanted(name: &str) -> bool {
    let Some(only) = ONLY else {
        return true;
    };
    let (a, b) = (only.as_bytes(), name.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The names of the measurements, in the order they run.
const NAMES: [&str; 8] = [
    "f32_exact",
    "q16_exact",
    "q16_101",
    "step_f32",
    "step_q16",
    "step_fixed",
    "agile_f32",
    "agile_q16",
];

/// SysTick's counter is 24 bits wide.
const SYST_MASK: u32 = 0x00FF_FFFF;

/// Ticks between two reads of the (down-counting) SysTick, over at most one wrap.
fn elapsed(t0: u32, t1: u32) -> u32 {
    t0.wrapping_sub(t1) & SYST_MASK
}

/// Ticks taken by `f(x)` (the window of the module docs).
#[inline(always)]
fn ticks<X, Y>(x: X, f: impl FnOnce(X) -> Y) -> u32 {
    let t0 = SYST::get_current();
    let y = f(black_box(x));
    black_box(y);
    let t1 = SYST::get_current();
    elapsed(t0, t1)
}

/// Input `i` of the 1024-point low-discrepancy sequence over angle [−π, π) and distance
/// [0, 30) m (fractional parts of i·(golden ratio − 1) and of i·0.7549, in 32-bit fixed point).
fn input(i: u32) -> [f32; 2] {
    let frac = |k: u32| f64::from(k) / 4_294_967_296.0;
    let u = frac(i.wrapping_mul(2_654_435_769));
    let v = frac(i.wrapping_mul(3_242_174_889));
    [
        ((u * 2.0 - 1.0) * core::f64::consts::PI) as f32,
        (v * 30.0) as f32,
    ]
}

#[inline(never)]
fn infer_f32(x: [f32; 2]) -> [f32; 2] {
    PAPER_F32.eval(&x)
}

#[inline(never)]
fn infer_q16(x: [Q16; 2]) -> [Q16; 2] {
    PAPER_Q16.eval(&x)
}

#[inline(never)]
fn infer_q16_sampled(x: [Q16; 2]) -> [Q16; 2] {
    PAPER_Q16_SAMPLED.eval(&x)
}

#[inline(never)]
fn infer_agile_f32(x: [f32; 2]) -> [f32; 2] {
    AGILE_F32.eval(&x)
}

#[inline(never)]
fn infer_agile_q16(x: [Q16; 2]) -> [Q16; 2] {
    AGILE_Q16.eval(&x)
}

/// Minimum, sum and maximum of instruction counts.
#[derive(Clone, Copy)]
struct Stats {
    n: u32,
    min: u32,
    sum: u64,
    max: u32,
}

impl Stats {
    const EMPTY: Self = Self {
        n: 0,
        min: u32::MAX,
        sum: 0,
        max: 0,
    };

    fn add(&mut self, x: u32) {
        self.n += 1;
        self.min = self.min.min(x);
        self.max = self.max.max(x);
        self.sum += u64::from(x);
    }
}

/// Ticks → instructions: `ticks` × `instructions` / `per` (the calibration), rounded.
#[derive(Clone, Copy)]
struct Calibration {
    ticks: u64,
    instructions: u64,
}

impl Calibration {
    fn instructions(&self, ticks: u32) -> u32 {
        let i = (u64::from(ticks) * self.instructions + self.ticks / 2) / self.ticks.max(1);
        u32::try_from(i).unwrap_or(u32::MAX)
    }
}

/// Ticks of `delay(c)`: 2·(c + 1) loop instructions plus a fixed overhead.
fn delay_ticks(c: u32) -> u32 {
    ticks(c, cortex_m::asm::delay)
}

/// Instruction counts of `f` over the 1024 inputs, net of the empty window.
fn measure<X: Copy>(
    cal: &Calibration,
    empty: u32,
    x: impl Fn(u32) -> X,
    f: impl Fn(X) -> X,
) -> Stats {
    let mut s = Stats::EMPTY;
    for i in 0..N {
        let xi = x(i);
        s.add(cal.instructions(ticks(xi, &f).saturating_sub(empty)));
    }
    s
}

/// `panic_free`'s control step: the library's loop on a pose measurement (`f32`, or with
/// everything in Q16.16: the navigator's estimate, goal errors and motor model, the
/// controller and the duty).
#[inline(never)]
fn control_step<T: Float, C: navigator::Controller<T>>(
    robot: &mut ControlLoop<T, C, StandInMotor, StandInMotor>,
    measured: Pose<T>,
    period_s: T,
    goal: &Goal<T>,
) -> Decision<T> {
    let Ok(decision) = robot.step(Measurement::pose(measured, period_s), goal);
    decision
}

/// Instruction counts of the control step over the first 1024 control steps of case B, the
/// loop closed by the simulation in the robot's number type.
fn measure_step<T: Float, C: navigator::Controller<T> + Copy>(
    cal: &Calibration,
    empty: u32,
    robot_config: Robot<T>,
    controller: C,
) -> Stats {
    let mut s = Stats::EMPTY;
    let scenario = Scenario::<T>::paper_case_b(mission::SEED);
    let config = NavigatorConfig::default();
    let (Ok(sim), Ok(navigator)) = (
        Simulation::try_new(robot_config, scenario, config, controller),
        Navigator::new(robot_config, config, controller),
    ) else {
        return s;
    };
    let (period_s, goal) = (robot_config.control_period_s, scenario.goal());
    let mut robot = ControlLoop::new(navigator, mission::stand_in_drive());
    for record in sim.take(N as usize) {
        let t = ticks(record.measured, |m| {
            control_step(&mut robot, m, period_s, &goal)
        });
        s.add(cal.instructions(t.saturating_sub(empty)));
    }
    s
}

fn report(out: &mut Host, name: &str, s: Stats) -> core::fmt::Result {
    let n = u64::from(s.n.max(1));
    let mean10 = (s.sum * 10 + n / 2) / n;
    let shared = if ONLY.is_none() { "shared_" } else { "" };
    writeln!(
        out,
        "cost name={shared}{name} n={} min={} mean={}.{} max={}",
        s.n,
        s.min,
        mean10 / 10,
        mean10 % 10,
        s.max
    )
}

fn run(out: &mut Host, syst: &mut SYST) -> Result<bool, core::fmt::Error> {
    syst.set_clock_source(SystClkSource::Core);
    syst.set_reload(SYST_MASK);
    syst.clear_current();
    syst.enable_counter();

    // Calibration: 2 instructions per loop iteration; check that the counts are linear (they
    // are not without -icount).
    let (c1, c2, c3) = (1_000, 11_000, 21_000);
    let (t1, t2, t3) = (delay_ticks(c1), delay_ticks(c2), delay_ticks(c3));
    let cal = Calibration {
        ticks: u64::from(t3.saturating_sub(t1)),
        instructions: 2 * u64::from(c3 - c1),
    };
    let half = u64::from(t2.saturating_sub(t1)) * 2;
    let linear = t3 > t2 && t2 > t1 && half.abs_diff(cal.ticks) * 1000 <= cal.ticks;
    // ×1000 ticks per instruction, for the report.
    let tpi1000 = (cal.ticks * 1000 + cal.instructions / 2) / cal.instructions;
    writeln!(out, "# board {BOARD}")?;
    if !linear {
        writeln!(
            out,
            "calibration FAILED: delay ticks {t1}, {t2}, {t3} are not linear: run QEMU with \
             -icount shift=10 (scripts/firmware_cost.sh)"
        )?;
        return Ok(false);
    }
    let empty = ticks([0.0_f32; 2], |x| x);
    let empty_q = ticks([Q16::ZERO; 2], |x| x);
    let q16 = |i| input(i).map(Q16::from_f32);
    let empty_step = ticks(Pose::new(0.0_f32, 0.0, 0.0), |p| p);
    if ONLY.is_some_and(|_| !NAMES.iter().any(|n| wanted(n))) {
        writeln!(
            out,
            "FUZZYDRIVE_COST names no measurement: use one of {NAMES:?}"
        )?;
        return Ok(false);
    }
    // `wanted` is evaluated at compile time: the measurements not wanted are not in the program.
    if const { wanted("f32_exact") } {
        report(out, "f32_exact", measure(&cal, empty, input, infer_f32))?;
    }
    if const { wanted("q16_exact") } {
        report(out, "q16_exact", measure(&cal, empty_q, q16, infer_q16))?;
    }
    if const { wanted("q16_101") } {
        let s = measure(&cal, empty_q, q16, infer_q16_sampled);
        report(out, "q16_101", s)?;
    }
    if const { wanted("step_f32") } {
        let s = measure_step(&cal, empty_step, ROBOT_F32, Fuzzy::new(&PAPER_F32));
        report(out, "step_f32", s)?;
    }
    if const { wanted("step_q16") } {
        let s = measure_step(&cal, empty_step, ROBOT_F32, Fuzzy::new(&PAPER_Q16));
        report(out, "step_q16", s)?;
    }
    if const { wanted("step_fixed") } {
        let empty_fixed = ticks(Pose::new(Q16::ZERO, Q16::ZERO, Q16::ZERO), |p| p);
        let s = measure_step(&cal, empty_fixed, ROBOT_Q16, Fuzzy::new(&PAPER_Q16));
        report(out, "step_fixed", s)?;
    }
    if const { wanted("agile_f32") } {
        report(
            out,
            "agile_f32",
            measure(&cal, empty, input, infer_agile_f32),
        )?;
    }
    if const { wanted("agile_q16") } {
        report(
            out,
            "agile_q16",
            measure(&cal, empty_q, q16, infer_agile_q16),
        )?;
    }
    writeln!(
        out,
        "calibration ticks_per_instruction={}.{:03} (delay loops of {}, {} and {} instructions: \
         {t1}, {t2}, {t3} ticks) empty_window_ticks={empty}",
        tpi1000 / 1000,
        tpi1000 % 1000,
        2 * (c1 + 1),
        2 * (c2 + 1),
        2 * (c3 + 1)
    )?;
    Ok(true)
}

#[entry]
fn main() -> ! {
    let Some(mut out) = Host::stdout() else {
        board::exit(false)
    };
    let Some(mut p) = cortex_m::Peripherals::take() else {
        board::exit(false)
    };
    let passed = run(&mut out, &mut p.SYST).unwrap_or(false);
    let _ = writeln!(out, "result {}", if passed { "PASS" } else { "FAIL" });
    let _ = out.flush();
    board::exit(passed)
}

fuzzydrive_firmware::fault_handlers!(report);
