//! The figures: a kymograph (cilium against time, colour = beat phase) and a snapshot of the
//! array's centrelines coloured by phase (the paper's Fig. 8).

use crate::{AnalysisError, Run};
use plotters::prelude::*;
use plotters::style::HSLColor;
use std::f64::consts::TAU;
use std::path::Path;

/// Most time columns a kymograph draws (rows are subsampled evenly beyond).
const MAX_COLUMNS: usize = 1200;

fn draw_err(file: &Path, e: &dyn std::fmt::Display) -> AnalysisError {
    AnalysisError::Write {
        file: file.to_path_buf(),
        message: format!("cannot draw the figure: {e}"),
    }
}

/// The colour of a beat phase: the hue wheel, ψ mod 2π.
pub fn phase_colour(phase: f64) -> HSLColor {
    HSLColor(phase.rem_euclid(TAU) / TAU, 0.85, 0.5)
}

fn register_font(file: &Path) -> Result<(), AnalysisError> {
    plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
        .map_err(|_| draw_err(file, &"the embedded font does not load"))
}

/// The order of the cilia along the array: by z, then y (a row along y or z, or a lattice
/// row by row).
fn row_order(run: &Run) -> Vec<usize> {
    let mut order: Vec<usize> = (0..run.cilia.len()).collect();
    order.sort_by(|&a, &b| {
        let (pa, pb) = (run.cilia[a].base, run.cilia[b].base);
        pa[2].total_cmp(&pb[2]).then(pa[1].total_cmp(&pb[1]))
    });
    order
}

/// Kymograph: beat cycles (mean phase advance) along x, the cilia in row order along y,
/// each cell coloured by the cilium's beat phase.
pub fn kymograph(run: &Run, file: &Path) -> Result<(), AnalysisError> {
    register_font(file)?;
    let rows = &run.rows;
    let n = run.cilia.len();
    let mean = |k: usize| run.phases(k).iter().sum::<f64>() / n as f64;
    let start = mean(0);
    let cycles: Vec<f64> = (0..rows.len()).map(|k| (mean(k) - start) / TAU).collect();
    let stride = rows.len().div_ceil(MAX_COLUMNS).max(1);
    let picked: Vec<usize> = (0..rows.len()).step_by(stride).collect();
    let end = cycles[rows.len() - 1].max(1e-9);
    let root =
        BitMapBackend::new(file, (1100, 200 + (12 * n).clamp(200, 700) as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| draw_err(file, &e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption("beat phase of each cilium", ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..end, 0.0..n as f64)
        .map_err(|e| draw_err(file, &e))?;
    chart
        .configure_mesh()
        .x_desc("beat cycles")
        .y_desc("cilium (row order)")
        .label_style(("sans-serif", 15))
        .disable_mesh()
        .draw()
        .map_err(|e| draw_err(file, &e))?;
    let order = row_order(run);
    let mut cells = Vec::with_capacity(picked.len() * n);
    for (w, &k) in picked.iter().enumerate() {
        let x0 = cycles[k];
        let x1 = picked.get(w + 1).map_or(end, |&k1| cycles[k1]);
        for (slot, &c) in order.iter().enumerate() {
            let colour = phase_colour(rows[k][run.cilia[c].phase]);
            cells.push(Rectangle::new(
                [(x0, slot as f64), (x1, slot as f64 + 1.0)],
                colour.filled(),
            ));
        }
    }
    chart.draw_series(cells).map_err(|e| draw_err(file, &e))?;
    root.present().map_err(|e| draw_err(file, &e))
}

/// Snapshot of the centrelines at row `k`, coloured by beat phase: side view, each cilium's
/// y displacement from its base drawn at its position along the array (y for a row along y;
/// for a row along z, z; for a lattice, its first row of smallest z), height vertically, in
/// micrometres.
pub fn snapshot(run: &Run, k: usize, file: &Path) -> Result<(), AnalysisError> {
    register_font(file)?;
    let row = &run.rows[k];
    let um = 1e6;
    let bases = run.bases();
    let spread = |a: usize| {
        let (lo, hi) = bases
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), b| {
                (l.min(b[a]), h.max(b[a]))
            });
        hi - lo
    };
    // the axis the array extends along: z for a row across the beat plane, else y
    let along_z = spread(2) > 0.0 && spread(1) == 0.0;
    let zmin = bases.iter().map(|b| b[2]).fold(f64::INFINITY, f64::min);
    let shown: Vec<usize> = (0..run.cilia.len())
        .filter(|&c| along_z || (bases[c][2] - zmin).abs() < 1e-9)
        .collect();
    let lines: Vec<(Vec<(f64, f64)>, HSLColor)> = shown
        .iter()
        .map(|&c| {
            let cilium = &run.cilia[c];
            let offset = if along_z { cilium.base[2] } else { 0.0 };
            let points = cilium
                .nodes
                .iter()
                .map(|n| {
                    let (x, y) = (row[n[0].unwrap_or(0)], row[n[1].unwrap_or(0)]);
                    ((offset + y) * um, x * um)
                })
                .collect();
            (points, phase_colour(row[cilium.phase]))
        })
        .collect();
    let (mut y0, mut y1, mut top) = (f64::INFINITY, f64::NEG_INFINITY, 1e-3_f64);
    for (p, _) in &lines {
        for &(y, x) in p {
            y0 = y0.min(y);
            y1 = y1.max(y);
            top = top.max(x);
        }
    }
    if !(y0.is_finite() && y1.is_finite()) {
        return Err(draw_err(file, &"no centreline points"));
    }
    let height = top * 1.15;
    let width = (y1 - y0).max(height) * 1.05;
    let centre = 0.5 * (y0 + y1);
    let px = (1200.0 * height / width).clamp(250.0, 900.0) as u32 + 110;
    let root = BitMapBackend::new(file, (1200, px)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| draw_err(file, &e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!("centrelines at t = {:.4} s, colour = beat phase", row[0]),
            ("sans-serif", 22),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d((centre - 0.5 * width)..(centre + 0.5 * width), 0.0..height)
        .map_err(|e| draw_err(file, &e))?;
    let x_desc = if along_z {
        "base z + y displacement [um]"
    } else {
        "y along the effective stroke [um]"
    };
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc("height above the epithelium [um]")
        .label_style(("sans-serif", 15))
        .light_line_style(WHITE)
        .draw()
        .map_err(|e| draw_err(file, &e))?;
    for (points, colour) in lines {
        chart
            .draw_series(LineSeries::new(points, colour.stroke_width(2)))
            .map_err(|e| draw_err(file, &e))?;
    }
    root.present().map_err(|e| draw_err(file, &e))
}
