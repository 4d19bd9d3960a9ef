//! The control surfaces of both wheels (the paper's Fig. 12): right and left wheel speed of
//! the paper's controller over angle error × distance, as an SVG picture and a CSV.
//!
//! ```text
//! cargo run --release --example surface [-- --out DIR]
//! ```

mod common;

use std::fmt::Write as _;
use std::path::PathBuf;

use common::fail;
use fuzzydrive::controllers::{ANGLE_ERROR, DISTANCE, LEFT, PAPER, RIGHT};
use plotters::prelude::*;

/// The picture shows distances up to this (all sets are flat beyond 8 m), m.
const PLOT_MAX_DISTANCE_M: f64 = 10.0;
/// The CSV covers the whole input range, m.
const CSV_MAX_DISTANCE_M: f64 = 30.0;

fn eval(angle_rad: f64, distance_m: f64) -> [f64; 2] {
    let mut x = [0.0; 2];
    x[ANGLE_ERROR] = angle_rad;
    x[DISTANCE] = distance_m;
    PAPER.eval(&x)
}

fn main() {
    let mut out = PathBuf::from("out/surface");
    let mut parser = lexopt::Parser::from_env();
    while let Some(arg) = parser.next().unwrap_or_else(|e| fail(&e.to_string())) {
        match arg {
            lexopt::Arg::Long("out") => {
                let v = parser.value().ok().and_then(|v| v.into_string().ok());
                out = PathBuf::from(v.unwrap_or_else(|| fail("--out needs a value")));
            }
            lexopt::Arg::Short('h') | lexopt::Arg::Long("help") => {
                println!(
                    "surface: the paper's Fig. 12\n\nUSAGE: cargo run --release --example surface -- [--out DIR]"
                );
                return;
            }
            other => fail(&other.unexpected().to_string()),
        }
    }
    std::fs::create_dir_all(&out).unwrap_or_else(|e| fail(&format!("{}: {e}", out.display())));

    // CSV: 121 angles × 121 distances over the whole input space.
    let pi = std::f64::consts::PI;
    let mut csv = String::from("angle_error_rad,distance_m,right_radps,left_radps\n");
    for i in 0..=120 {
        let a = -pi + 2.0 * pi * f64::from(i) / 120.0;
        for j in 0..=120 {
            let d = CSV_MAX_DISTANCE_M * f64::from(j) / 120.0;
            let y = eval(a, d);
            let _ = writeln!(csv, "{a},{d},{},{}", y[RIGHT], y[LEFT]);
        }
    }
    let csv_path = out.join("surface.csv");
    std::fs::write(&csv_path, csv)
        .unwrap_or_else(|e| fail(&format!("{}: {e}", csv_path.display())));

    let svg = out.join("surface.svg");
    draw(&svg).unwrap_or_else(|e| fail(&format!("{}: {e}", svg.display())));
    println!("wrote {} and {}", csv_path.display(), svg.display());
}

fn draw(path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let pi = std::f64::consts::PI;
    let root = SVGBackend::new(path, (1200, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(40);
    top.titled(
        "Control surfaces of the paper's controller (Fig. 12)",
        ("sans-serif", 22),
    )?;
    let panels = body.split_evenly((1, 2));
    for (area, (wheel, name)) in panels
        .iter()
        .zip([(RIGHT, "right wheel"), (LEFT, "left wheel")])
    {
        let mut chart = ChartBuilder::on(area)
            .caption(format!("{name} speed (rad/s)"), ("sans-serif", 18))
            .margin(20)
            .build_cartesian_3d(-pi..pi, 0.0..9.0, 0.0..PLOT_MAX_DISTANCE_M)?;
        chart.with_projection(|mut p| {
            p.pitch = 0.45;
            p.yaw = -0.7;
            p.scale = 0.85;
            p.into_matrix()
        });
        chart
            .configure_axes()
            .light_grid_style(BLACK.mix(0.1))
            .max_light_lines(3)
            .draw()?;
        let color = |v: &f64| {
            HSLColor(0.66 - 0.66 * (v / 9.0).clamp(0.0, 1.0), 0.8, 0.5)
                .mix(0.9)
                .filled()
        };
        let n = 40;
        chart.draw_series(
            SurfaceSeries::xoz(
                (0..=n).map(|i| -pi + 2.0 * pi * f64::from(i) / f64::from(n)),
                (0..=n).map(|j| PLOT_MAX_DISTANCE_M * f64::from(j) / f64::from(n)),
                |a, d| eval(a, d)[wheel],
            )
            .style_func(&color),
        )?;
        let label = ("sans-serif", 15).into_text_style(area);
        chart.draw_series([
            Text::new("angle error (rad)", (0.3, 0.0, 12.2), label.clone()),
            Text::new("distance (m)", (-pi - 2.2, 0.0, 2.5), label.clone()),
        ])?;
    }
    root.present()?;
    Ok(())
}
