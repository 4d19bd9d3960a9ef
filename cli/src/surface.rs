//! `fuzzydrive surface`: one output over a grid of two inputs, as CSV and as an SVG heat map.

use std::io::Write;
use std::path::Path;

use plotters::prelude::*;

use fuzzy_core::fis::Fis;

use crate::model::Error;

/// An output sampled on a grid of two inputs (the others held fixed).
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    /// Names of the x input, the y input and the output.
    pub names: [String; 3],
    /// The x values (ascending, range ends included).
    pub xs: Vec<f64>,
    /// The y values.
    pub ys: Vec<f64>,
    /// `z[i][j]` is the output at `(xs[i], ys[j])`.
    pub z: Vec<Vec<f64>>,
}

/// `n` evenly spaced points from `lo` to `hi`, both included.
fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let steps = (n.max(2) - 1) as f64;
    (0..n.max(2))
        .map(|i| lo + (hi - lo) * (i as f64 / steps))
        .collect()
}

/// Samples output `output` of `model` over inputs `x` and `y` on a `grid × grid` grid over
/// their ranges; every other input `i` is held at `fixed[i]`.
///
/// # Errors
/// If `x == y`.
pub fn compute<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    model: &Fis<f64, NI, NO, NT, NR>,
    x: usize,
    y: usize,
    output: usize,
    grid: usize,
    fixed: &[f64; NI],
) -> Result<Surface, Error> {
    if x == y {
        return Err(Error::new("the two inputs of a surface must differ"));
    }
    let inputs = model.inputs();
    let (Some(vx), Some(vy)) = (inputs.get(x), inputs.get(y)) else {
        return Err(Error::new("no such input"));
    };
    let Some((out_name, _)) = model.output(output) else {
        return Err(Error::new("no such output"));
    };
    let (xs, ys) = (
        linspace(vx.range().0, vx.range().1, grid),
        linspace(vy.range().0, vy.range().1, grid),
    );
    let mut point = *fixed;
    let z = xs
        .iter()
        .map(|&xv| {
            ys.iter()
                .map(|&yv| {
                    point[x] = xv;
                    point[y] = yv;
                    model.eval(&point)[output]
                })
                .collect()
        })
        .collect();
    let names = [
        vx.name().to_string(),
        vy.name().to_string(),
        out_name.to_string(),
    ];
    Ok(Surface { names, xs, ys, z })
}

/// Writes `x,y,z` rows (header: the variable names), x outer, y inner.
///
/// # Errors
/// I/O.
pub fn write_csv(s: &Surface, mut out: impl Write) -> Result<(), Error> {
    writeln!(
        out,
        "{},{},{}",
        csv_field(&s.names[0]),
        csv_field(&s.names[1]),
        csv_field(&s.names[2])
    )?;
    for (xv, row) in s.xs.iter().zip(&s.z) {
        for (yv, zv) in s.ys.iter().zip(row) {
            writeln!(out, "{xv:?},{yv:?},{zv:?}")?;
        }
    }
    out.flush()?;
    Ok(())
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// A perceptually ordered colour map (viridis, 5 anchors linearly interpolated), t in [0, 1].
fn colour(t: f64) -> RGBColor {
    const ANCHORS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let pos = t * 4.0;
    let i = (pos.floor() as usize).min(3);
    let f = pos - i as f64;
    let (a, b) = (ANCHORS[i], ANCHORS[i + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round().clamp(0.0, 255.0) as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Cell edges around grid points: midpoints between neighbours, the range ends outside.
fn edges(v: &[f64]) -> Vec<f64> {
    let mut e = Vec::with_capacity(v.len() + 1);
    e.push(v[0]);
    e.extend(v.windows(2).map(|w| (w[0] + w[1]) / 2.0));
    e.push(v[v.len() - 1]);
    e
}

/// Draws `s` as an SVG heat map with a colour bar at `path`.
///
/// # Errors
/// If the file cannot be written.
pub fn plot_svg(s: &Surface, title: &str, path: &Path) -> Result<(), Error> {
    draw(s, title, path).map_err(|e| Error::new(format!("cannot draw {}: {e}", path.display())))
}

fn draw(s: &Surface, title: &str, path: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let finite = s.z.iter().flatten().copied().filter(|v| v.is_finite());
    let (mut zmin, mut zmax) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !(zmin.is_finite() && zmax.is_finite()) {
        (zmin, zmax) = (0.0, 1.0);
    }
    if zmax <= zmin {
        (zmin, zmax) = (zmin - 0.5, zmax + 0.5);
    }
    let norm = |v: f64| (v - zmin) / (zmax - zmin);
    let root = SVGBackend::new(path, (860, 640)).into_drawing_area();
    root.fill(&WHITE)?;
    let (main, bar) = root.split_horizontally(740);
    let (xe, ye) = (edges(&s.xs), edges(&s.ys));
    let mut chart = ChartBuilder::on(&main)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(xe[0]..xe[xe.len() - 1], ye[0]..ye[ye.len() - 1])?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(s.names[0].as_str())
        .y_desc(s.names[1].as_str())
        .draw()?;
    chart.draw_series(s.z.iter().enumerate().flat_map(|(i, row)| {
        let (xe, ye) = (&xe, &ye);
        row.iter().enumerate().map(move |(j, &v)| {
            Rectangle::new(
                [(xe[i], ye[j]), (xe[i + 1], ye[j + 1])],
                colour(norm(v)).filled(),
            )
        })
    }))?;
    let mut legend = ChartBuilder::on(&bar)
        .margin_top(44)
        .margin_bottom(57)
        .margin_right(8)
        .y_label_area_size(60)
        .caption(s.names[2].as_str(), ("sans-serif", 16))
        .build_cartesian_2d(0.0..1.0, zmin..zmax)?;
    legend
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .draw()?;
    let steps = 100;
    legend.draw_series((0..steps).map(|k| {
        let (a, b) = (k as f64 / steps as f64, (k + 1) as f64 / steps as f64);
        let (za, zb) = (zmin + (zmax - zmin) * a, zmin + (zmax - zmin) * b);
        Rectangle::new([(0.0, za), (1.0, zb)], colour((a + b) / 2.0).filled())
    }))?;
    root.present()?;
    Ok(())
}
