//! A line follower's fuzzy controller driving two motors through a TB6612FNG.
//! `cargo run --release` runs it under QEMU; on your board, replace `board` with your HAL.
#![no_std]
#![no_main]

mod board;

use fuzzydrive::fuzzy_core::{
    InputPolicy, Mamdani, Mf, NoFire, Ops, Options, Term, Variable, rules,
};
use fuzzydrive::motor_driver::{Drive, Duty, Forward, InputPair, Motor};

/// f32 on a core with an FPU (`Q16` without one), 2 inputs, 2 outputs, at most 5 terms per
/// variable, 10 rules; MATLAB's min/max operators and the default math backend, which links
/// nothing when every shape is piecewise linear, as here.
type LineFollower = Mamdani<f32, 2, 2, 5, 10>;

/// Where the line is: −1 far right … 1 far left.
const OFFSET: [Term<f32>; 5] = [
    Term::new("NL", Mf::left_shoulder(-1.0, -0.5)),
    Term::new("NS", Mf::triangle(-1.0, -0.5, 0.0)),
    Term::new("Z", Mf::triangle(-0.5, 0.0, 0.5)),
    Term::new("PS", Mf::triangle(0.0, 0.5, 1.0)),
    Term::new("PL", Mf::right_shoulder(0.5, 1.0)),
];
/// Forward speed as a fraction of the top speed.
const SPEED: [Term<f32>; 2] = [
    Term::new("slow", Mf::left_shoulder(0.0, 1.0)),
    Term::new("fast", Mf::right_shoulder(0.0, 1.0)),
];
/// A wheel's duty: back, stop, half, full.
const DUTY: [Term<f32>; 4] = [
    Term::new("B", Mf::triangle(-1.0, -1.0, 0.0)),
    Term::new("S", Mf::triangle(-1.0, 0.0, 0.5)),
    Term::new("H", Mf::triangle(0.0, 0.5, 1.0)),
    Term::new("F", Mf::triangle(0.5, 1.0, 1.0)),
];
// Fewer terms than the capacity 5: an array of any length up to it.
const INPUTS: [Variable<f32, 5>; 2] = [
    Variable::new("offset", -1.0, 1.0, OFFSET),
    Variable::new("speed", 0.0, 1.0, SPEED),
];
const OUTPUTS: [Variable<f32, 5>; 2] = [
    Variable::new("left", -1.0, 1.0, DUTY),
    Variable::new("right", -1.0, 1.0, DUTY),
];

/// Checked when this crate compiles: a term name that does not exist, shapes out of order or
/// a bad range are compile errors that name the rule, variable or term.
static CONTROLLER: LineFollower = LineFollower::new(
    INPUTS,
    OUTPUTS,
    rules![INPUTS, OUTPUTS;
        // [offset, speed] => [left, right]
        [NL, slow] => [F, B], [NL, fast] => [F, S],
        [NS, slow] => [F, H], [NS, fast] => [H, S],
        [Z, slow] => [F, F],  [Z, fast] => [H, H],
        [PS, slow] => [H, F], [PS, fast] => [S, H],
        [PL, slow] => [B, F], [PL, fast] => [S, F],
    ],
    Ops::MIN_MAX,
    // Exact centroid; a reading past the range counts as the range end; a NaN reading fires
    // no rule, and then both wheels stop.
    Options::exact()
        .with_inputs(InputPolicy::Clamp)
        .with_no_fire_all(NoFire::Value(0.0)),
);

#[cortex_m_rt::entry]
fn main() -> ! {
    let mut b = board::take();
    // TB6612FNG: PWMA/AIN1/AIN2 to the right motor, PWMB/BIN1/BIN2 to the left (mirrored).
    let right = Motor::new(b.pwm_a, InputPair::new(b.ain1, b.ain2), Forward::High);
    let left = Motor::new(b.pwm_b, InputPair::new(b.bin1, b.bin2), Forward::Low);
    let mut drive = Drive::for_duty(right, left);
    loop {
        b.timer.wait(); // 100 Hz
        let [left, right] = CONTROLLER.eval(&[b.sensor.offset(), b.sensor.speed()]);
        if drive.apply_duty(Duty { left, right }).is_err() {
            let _ = drive.stop();
        }
    }
}

// The control step cannot panic (no panic path is linked in release); this is for your code.
#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    cortex_m::interrupt::disable();
    loop {
        cortex_m::asm::wfi();
    }
}
