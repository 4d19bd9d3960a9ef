//! Shared by the examples: controller choice, one run with its records, CSV, figures, JSON
//! and statistics.
#![allow(dead_code, reason = "each example uses its own subset")]

use std::fmt::Write as _;
use std::path::Path;

use fuzzydrive::baselines::{Kanayama, LinearTracker, MoveToPoint, MoveToPose};
use fuzzydrive::controllers::{
    AGILE, AgileController, Fuzzy, PAPER, PaperController, TRACKER, Tracker, TrackerEngine,
};
use fuzzydrive::diffdrive::{GoalErrors, Pose, TrackingErrors, WheelSpeeds};
use fuzzydrive::navigator::{Controller, NavigatorConfig};
use fuzzydrive::scenario::{NEAR_GOALS, ROBOT, Scenario};
use fuzzydrive::sim::{Record, Simulation, Summary};
use plotters::prelude::*;

/// Which controller drives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// The paper's fuzzy controller.
    Fuzzy,
    /// Proportional move-to-point (Kv 0.5, Kh 1.5).
    Point,
    /// Move-to-pose (1, 5, −2).
    Pose,
    /// The fuzzy controller beyond the paper, `controllers::AGILE`.
    Agile,
}

impl Kind {
    pub const ALL: [Kind; 4] = [Kind::Fuzzy, Kind::Point, Kind::Pose, Kind::Agile];

    pub fn parse(s: &str) -> Result<Self, String> {
        match s {
            "fuzzy" => Ok(Kind::Fuzzy),
            "point" | "move-to-point" => Ok(Kind::Point),
            "pose" | "move-to-pose" => Ok(Kind::Pose),
            "agile" => Ok(Kind::Agile),
            _ => Err(format!(
                "unknown controller {s:?} (fuzzy, point, pose, agile)"
            )),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Kind::Fuzzy => "fuzzy",
            Kind::Point => "move-to-point",
            Kind::Pose => "move-to-pose",
            Kind::Agile => "agile",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Kind::Fuzzy => "fuzzy (paper, Tables II/III)",
            Kind::Point => "move-to-point (Kv 0.5, Kh 1.5)",
            Kind::Pose => "move-to-pose (1, 5, −2)",
            Kind::Agile => "fuzzy AGILE (pivots, full speed, brakes)",
        }
    }

    /// The controller for `scenario` (move-to-pose aims at the heading of the straight line).
    pub fn build(self, scenario: &Scenario<f64>) -> AnyController {
        match self {
            Kind::Fuzzy => AnyController::Fuzzy(Box::new(Fuzzy::new(PAPER))),
            Kind::Agile => AnyController::Agile(Box::new(Fuzzy::new(AGILE))),
            Kind::Point => AnyController::Point(MoveToPoint::corke(ROBOT.geometry)),
            Kind::Pose => {
                let heading = (scenario.goal_y_m - scenario.start.y_m)
                    .atan2(scenario.goal_x_m - scenario.start.x_m);
                AnyController::Pose(MoveToPose::standard(ROBOT.geometry, heading).expect("finite"))
            }
        }
    }
}

/// Any of the four controllers.
pub enum AnyController {
    Fuzzy(Box<Fuzzy<PaperController<f64>>>),
    Agile(Box<Fuzzy<AgileController<f64>>>),
    Point(MoveToPoint<f64>),
    Pose(MoveToPose<f64>),
}

impl Controller<f64> for AnyController {
    fn command(&mut self, e: &GoalErrors<f64>, p: &Pose<f64>) -> WheelSpeeds<f64> {
        match self {
            AnyController::Fuzzy(c) => c.command(e, p),
            AnyController::Agile(c) => c.command(e, p),
            AnyController::Point(c) => c.command(e, p),
            AnyController::Pose(c) => c.command(e, p),
        }
    }
    fn reset(&mut self) {
        match self {
            AnyController::Fuzzy(c) => c.reset(),
            AnyController::Agile(c) => c.reset(),
            AnyController::Point(c) => c.reset(),
            AnyController::Pose(c) => c.reset(),
        }
    }
}

/// Runs `scenario` with `kind`; `keep` decides whether the records are kept.
pub fn run(
    kind: Kind,
    scenario: Scenario<f64>,
    nav: NavigatorConfig<f64>,
    keep: bool,
) -> (Summary<f64>, Vec<Record<f64>>) {
    let sim = Simulation::try_new(ROBOT, scenario, nav, kind.build(&scenario))
        .unwrap_or_else(|e| fail(&format!("bad configuration: {e}")));
    let mut records = Vec::new();
    let summary = sim.run(|r| {
        if keep {
            records.push(*r);
        }
    });
    (summary, records)
}

pub fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    std::process::exit(2)
}

/// The value of the option `what` just read by `parser`, as a string; `fail` if it has none.
pub fn option_value(parser: &mut lexopt::Parser, what: &str, fail: fn(&str) -> !) -> String {
    parser
        .value()
        .ok()
        .and_then(|v| v.into_string().ok())
        .unwrap_or_else(|| fail(&format!("{what} needs a value")))
}

/// Parses "a,b" or "a,b,c" into numbers.
pub fn numbers<const N: usize>(s: &str, what: &str) -> [f64; N] {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .unwrap_or_else(|_| fail(&format!("{what}: bad number {x:?}")))
        })
        .collect();
    v.try_into()
        .unwrap_or_else(|_| fail(&format!("{what}: expected {N} comma-separated numbers")))
}

/// One CSV row per record.
pub fn write_csv(path: &Path, records: &[Record<f64>]) -> std::io::Result<()> {
    let mut s = String::from(
        "t_s,x_m,y_m,theta_rad,meas_x_m,meas_y_m,meas_theta_rad,est_x_m,est_y_m,est_theta_rad,\
         distance_m,angle_error_rad,true_distance_m,true_angle_error_rad,cmd_right_radps,\
         cmd_left_radps,right_radps,left_radps,arrived\n",
    );
    for r in records {
        let d = &r.decision;
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.time_s,
            r.pose.x_m,
            r.pose.y_m,
            r.pose.theta_rad,
            r.measured.x_m,
            r.measured.y_m,
            r.measured.theta_rad,
            d.estimate.x_m,
            d.estimate.y_m,
            d.estimate.theta_rad,
            d.errors.distance_m,
            d.errors.angle_error_rad,
            r.true_errors.distance_m,
            r.true_errors.angle_error_rad,
            d.command.right_radps,
            d.command.left_radps,
            r.wheels.right_radps,
            r.wheels.left_radps,
            u8::from(d.arrived)
        );
    }
    std::fs::write(path, s)
}

type Err = Box<dyn std::error::Error>;

const W: u32 = 800;
const H: u32 = 600;
pub const LIGHT: RGBColor = RGBColor(160, 160, 160);
pub const ORANGE: RGBColor = RGBColor(230, 120, 0);

fn range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let span = (hi - lo).max(1e-3);
    (lo - pad * span, hi + pad * span)
}

/// Figs. 15/20: the trajectory against the straight line and the target.
pub fn plot_trajectory(
    path: &Path,
    title: &str,
    records: &[Record<f64>],
    sc: &Scenario<f64>,
) -> Result<(), Err> {
    let root = SVGBackend::new(path, (W, H)).into_drawing_area();
    root.fill(&WHITE)?;
    let xs = records
        .iter()
        .map(|r| r.pose.x_m)
        .chain([sc.goal_x_m, sc.start.x_m]);
    let ys = records
        .iter()
        .map(|r| r.pose.y_m)
        .chain([sc.goal_y_m, sc.start.y_m]);
    let (x0, x1) = range(xs, 0.06);
    let (y0, y1) = range(ys, 0.06);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc("X position (m)")
        .y_desc("Y position (m)")
        .draw()?;
    let noisy = records.iter().any(|r| r.measured != r.pose);
    if noisy {
        chart
            .draw_series(
                records
                    .iter()
                    .step_by(5)
                    .map(|r| Circle::new((r.measured.x_m, r.measured.y_m), 1, LIGHT.filled())),
            )?
            .label("Measured (every 5th)")
            .legend(|(x, y)| Circle::new((x + 10, y), 2, LIGHT.filled()));
    }
    chart
        .draw_series(DashedLineSeries::new(
            [(sc.start.x_m, sc.start.y_m), (sc.goal_x_m, sc.goal_y_m)],
            8,
            5,
            RED.stroke_width(2),
        ))?
        .label("Desired trajectory (straight line)")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED.stroke_width(2)));
    chart
        .draw_series(LineSeries::new(
            records.iter().map(|r| (r.pose.x_m, r.pose.y_m)),
            BLUE.stroke_width(2),
        ))?
        .label("Real trajectory")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLUE.stroke_width(2)));
    chart
        .draw_series([Cross::new(
            (sc.goal_x_m, sc.goal_y_m),
            8,
            BLACK.stroke_width(3),
        )])?
        .label("Target")
        .legend(|(x, y)| Cross::new((x + 10, y), 5, BLACK.stroke_width(2)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

/// A figure of stacked panels sharing the time axis; each panel has curves (label, colour,
/// values).
pub type Curve<'a> = (&'a str, RGBColor, Vec<(f64, f64)>);

/// The reference's colour in the tracking figures.
pub const REFERENCE: RGBColor = RED;
/// The robot's colour.
pub const ROBOT_COLOUR: RGBColor = BLUE;
/// The measurements' colour.
pub const MEASURED: RGBColor = LIGHT;

/// An x–y figure of `paths` (label, colour, points; the first drawn first), equal scales.
pub fn plot_paths(path: &Path, title: &str, paths: &[Curve<'_>]) -> Result<(), Err> {
    let root = SVGBackend::new(path, (W, H)).into_drawing_area();
    root.fill(&WHITE)?;
    let (x0, x1) = range(paths.iter().flat_map(|c| c.2.iter().map(|p| p.0)), 0.08);
    let (y0, y1) = range(paths.iter().flat_map(|c| c.2.iter().map(|p| p.1)), 0.08);
    // Equal scales: widen the narrower span.
    let (cx, cy, half) = (
        (x0 + x1) / 2.0,
        (y0 + y1) / 2.0,
        ((x1 - x0) / 2.0).max((y1 - y0) / 2.0 * f64::from(W) / f64::from(H)),
    );
    let half_y = half * f64::from(H) / f64::from(W);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(cx - half..cx + half, cy - half_y..cy + half_y)?;
    chart
        .configure_mesh()
        .x_desc("X position (m)")
        .y_desc("Y position (m)")
        .draw()?;
    for (label, colour, points) in paths {
        let colour = *colour;
        if colour == MEASURED {
            chart
                .draw_series(
                    points
                        .iter()
                        .step_by(5)
                        .map(|&p| Circle::new(p, 1, colour.filled())),
                )?
                .label(*label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 2, colour.filled()));
        } else {
            chart
                .draw_series(LineSeries::new(
                    points.iter().copied(),
                    colour.stroke_width(2),
                ))?
                .label(*label)
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2))
                });
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

pub fn plot_panels(path: &Path, title: &str, panels: &[(&str, Vec<Curve<'_>>)]) -> Result<(), Err> {
    let root = SVGBackend::new(path, (W, 250 * panels.len() as u32 + 40)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(40);
    top.titled(title, ("sans-serif", 22))?;
    let areas = body.split_evenly((panels.len(), 1));
    for (area, (ylabel, curves)) in areas.iter().zip(panels) {
        let t1 = curves
            .iter()
            .flat_map(|c| c.2.iter().map(|p| p.0))
            .fold(0.0, f64::max)
            .max(1e-3);
        let (y0, y1) = range(curves.iter().flat_map(|c| c.2.iter().map(|p| p.1)), 0.08);
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc("Time (s)")
            .y_desc(*ylabel)
            .draw()?;
        for (label, color, pts) in curves {
            let color = *color;
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), color.stroke_width(2)))?
                .label(*label)
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        if curves.len() > 1 {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()?;
        }
    }
    root.present()?;
    Ok(())
}

fn series(records: &[Record<f64>], f: impl Fn(&Record<f64>) -> f64) -> Vec<(f64, f64)> {
    records.iter().map(|r| (r.time_s, f(r))).collect()
}

/// Figs. 16/22: x, y, θ against time.
pub fn plot_pose(path: &Path, title: &str, records: &[Record<f64>]) -> Result<(), Err> {
    plot_panels(
        path,
        title,
        &[
            ("x (m)", vec![("x", BLUE, series(records, |r| r.pose.x_m))]),
            ("y (m)", vec![("y", BLUE, series(records, |r| r.pose.y_m))]),
            (
                "θ (rad)",
                vec![("θ", BLUE, series(records, |r| r.pose.theta_rad))],
            ),
        ],
    )
}

/// Figs. 17/21: wheel speeds against time (commanded, and actual mean per control period).
pub fn plot_wheels(path: &Path, title: &str, records: &[Record<f64>]) -> Result<(), Err> {
    let noisy = records.iter().any(|r| r.measured != r.pose);
    let panel = |name: &'static str, cmd: fn(&Record<f64>) -> f64, act: fn(&Record<f64>) -> f64| {
        let mut curves = Vec::new();
        if noisy {
            curves.push(("actual (mean per 10 ms)", LIGHT, series(records, act)));
        }
        curves.push(("commanded", BLUE, series(records, cmd)));
        (name, curves)
    };
    plot_panels(
        path,
        title,
        &[
            panel(
                "right wheel (rad/s)",
                |r| r.decision.command.right_radps,
                |r| r.wheels.right_radps,
            ),
            panel(
                "left wheel (rad/s)",
                |r| r.decision.command.left_radps,
                |r| r.wheels.left_radps,
            ),
        ],
    )
}

/// Figs. 18/23: angle error and distance against time (true; and as the controller saw them).
pub fn plot_errors(path: &Path, title: &str, records: &[Record<f64>]) -> Result<(), Err> {
    let noisy = records.iter().any(|r| r.measured != r.pose);
    let mut angle = vec![(
        "true",
        BLUE,
        series(records, |r| r.true_errors.angle_error_rad),
    )];
    let mut dist = vec![("true", BLUE, series(records, |r| r.true_errors.distance_m))];
    if noisy {
        angle.push((
            "controller's (estimate)",
            ORANGE,
            series(records, |r| r.decision.errors.angle_error_rad),
        ));
        dist.push((
            "controller's (estimate)",
            ORANGE,
            series(records, |r| r.decision.errors.distance_m),
        ));
    }
    // The true curves on top.
    angle.reverse();
    dist.reverse();
    plot_panels(
        path,
        title,
        &[("angle error (rad)", angle), ("position error (m)", dist)],
    )
}

/// The goals close by of issue 15: 0.2, 0.5, 1 and 2 m away in the 8 directions (every
/// 45°, world frame) from start headings 0, π/2, −π/2 and π; no disturbance, 30 s at most.
pub fn near_goals() -> Vec<Scenario<f64>> {
    (0..NEAR_GOALS).map(Scenario::near_goal).collect()
}

/// Mean, standard deviation and quantiles of a sample (non-finite values as JSON `null`).
#[derive(serde::Serialize)]
pub struct Stats {
    pub n: usize,
    pub mean: f64,
    pub std: f64,
    pub min: f64,
    pub p50: f64,
    pub p95: f64,
    pub max: f64,
}

impl Stats {
    pub fn of(mut v: Vec<f64>) -> Self {
        v.retain(|x| x.is_finite());
        v.sort_by(f64::total_cmp);
        let n = v.len();
        if n == 0 {
            return Self {
                n,
                mean: f64::NAN,
                std: f64::NAN,
                min: f64::NAN,
                p50: f64::NAN,
                p95: f64::NAN,
                max: f64::NAN,
            };
        }
        let mean = v.iter().sum::<f64>() / n as f64;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n.max(2) - 1) as f64;
        let q = |p: f64| v[((p * (n - 1) as f64).round() as usize).min(n - 1)];
        Self {
            n,
            mean,
            std: var.sqrt(),
            min: v[0],
            p50: q(0.5),
            p95: q(0.95),
            max: v[n - 1],
        }
    }
}

/// A tracking controller of the examples: the fuzzy tracker or a classical law.
#[derive(Clone, Copy, Debug)]
pub enum TrackController {
    Fuzzy(Tracker<&'static TrackerEngine<f64>, f64>),
    Kanayama(Kanayama<f64>),
    Linear(LinearTracker<f64>),
}

impl TrackController {
    /// The fuzzy tracker ([`TRACKER`]) for our robot.
    pub fn fuzzy() -> Self {
        Self::Fuzzy(Tracker::new(&TRACKER, ROBOT.geometry))
    }

    /// The gains, empty for the fuzzy tracker.
    pub fn gains(&self) -> Vec<f64> {
        match self {
            Self::Fuzzy(_) => vec![],
            Self::Kanayama(k) => k.gains().to_vec(),
            Self::Linear(l) => l.gains().to_vec(),
        }
    }
}

impl Controller<f64, TrackingErrors<f64>> for TrackController {
    fn command(&mut self, e: &TrackingErrors<f64>, estimate: &Pose<f64>) -> WheelSpeeds<f64> {
        match self {
            Self::Fuzzy(c) => c.command(e, estimate),
            Self::Kanayama(c) => c.command(e, estimate),
            Self::Linear(c) => c.command(e, estimate),
        }
    }
}

/// The tracking controllers every comparison runs, by name: the fuzzy tracker, and each
/// classical law with its default gains (the best of its presets and the tuned gains on the
/// evaluation battery: the tuned gains of both) and its published ones.
pub fn track_controllers() -> Vec<(&'static str, TrackController)> {
    let g = ROBOT.geometry;
    vec![
        ("fuzzy", TrackController::fuzzy()),
        ("kanayama", TrackController::Kanayama(Kanayama::tuned(g))),
        (
            "kanayama-published",
            TrackController::Kanayama(Kanayama::published(g)),
        ),
        ("linear", TrackController::Linear(LinearTracker::tuned(g))),
        (
            "linear-published",
            TrackController::Linear(LinearTracker::klancar(g)),
        ),
    ]
}
