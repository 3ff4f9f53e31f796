//! Plots of metachron results, as PNG files a user can open.
//!
//! [`beat_frames`] reads the centreline of one cilium over its last full beat cycle from a
//! `results.csv` written by `metachron run` (columns `<instance>.cilium[i].r[j,a]`, see
//! `docs/interface.md`); [`plot_beat`] draws the shapes like the paper's Fig. 4: the cilium in
//! its power stroke (tip moving towards +y) in red, in its recovery stroke in blue.
//!
//! [`plot_flow_plane`] draws a velocity field in a plane (speed as colour, arrows, the
//! centrelines over it); [`plot_time_series`] draws quantities over time (e.g. `flux_y`),
//! [`plot_curves`] against any variable.
#![forbid(unsafe_code)]

mod field;

pub use field::{PlaneField, plot_curves, plot_flow_plane, plot_time_series};

use std::path::{Path, PathBuf};

use plotters::prelude::*;

/// Why a plot could not be made.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The results file cannot be read or parsed.
    #[error("{}: {message}", file.display())]
    Results {
        /// The file.
        file: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// Drawing or writing the PNG failed.
    #[error("{}: cannot draw the plot: {message}", file.display())]
    Draw {
        /// The PNG file.
        file: PathBuf,
        /// The backend's message.
        message: String,
    },
}

/// One centreline shape.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// Time \[s\].
    pub time: f64,
    /// Node positions (y along the stroke, x height above the wall) \[m\], base first.
    pub points: Vec<(f64, f64)>,
    /// Whether the tip moves towards +y (the effective stroke).
    pub power_stroke: bool,
}

/// Column prefixes (`"cilia.cilium[1]"`) of every cilium whose full centreline a results
/// header holds.
pub fn cilia_in(header: &[String]) -> Vec<String> {
    let mut prefixes: Vec<String> = header
        .iter()
        .filter_map(|c| c.strip_suffix(".r[1,1]").map(str::to_owned))
        .collect();
    prefixes.sort();
    prefixes.dedup();
    prefixes
}

fn results_error(file: &Path, message: impl Into<String>) -> PlotError {
    PlotError::Results {
        file: file.to_path_buf(),
        message: message.into(),
    }
}

/// Reads a results CSV: the header and the rows.
pub fn read_results(file: &Path) -> Result<(Vec<String>, Vec<Vec<f64>>), PlotError> {
    let mut reader =
        csv::Reader::from_path(file).map_err(|e| results_error(file, e.to_string()))?;
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| results_error(file, e.to_string()))?
        .iter()
        .map(str::to_owned)
        .collect();
    let mut rows = Vec::new();
    for (line, record) in reader.records().enumerate() {
        let record = record.map_err(|e| results_error(file, e.to_string()))?;
        let row: Result<Vec<f64>, _> = record.iter().map(str::parse::<f64>).collect();
        rows.push(row.map_err(|e| results_error(file, format!("row {}: {e}", line + 2)))?);
    }
    Ok((header, rows))
}

/// `count` centreline shapes of the cilium with column prefix `prefix`, evenly spaced over
/// the last full beat cycle of the record. The period comes from the recorded beat phase
/// (`<prefix>.phase`, which advances by 2 pi a cycle); without it the whole record is used.
pub fn beat_frames(file: &Path, prefix: &str, count: usize) -> Result<Vec<Frame>, PlotError> {
    let (header, rows) = read_results(file)?;
    beat_frames_of(file, &header, &rows, prefix, count)
}

/// [`beat_frames`] of results already read by [`read_results`] from `file` (named in
/// errors).
pub fn beat_frames_of(
    file: &Path,
    header: &[String],
    rows: &[Vec<f64>],
    prefix: &str,
    count: usize,
) -> Result<Vec<Frame>, PlotError> {
    let column = |name: &str| header.iter().position(|c| c == name);
    let mut nodes = Vec::new();
    for j in 1.. {
        match (
            column(&format!("{prefix}.r[{j},1]")),
            column(&format!("{prefix}.r[{j},2]")),
        ) {
            (Some(x), Some(y)) => nodes.push((y, x)),
            _ => break,
        }
    }
    if nodes.len() < 2 {
        return Err(results_error(
            file,
            format!("no centreline columns {prefix}.r[j,1] and {prefix}.r[j,2] for j = 1, 2, ..."),
        ));
    }
    if rows.len() < 3 {
        return Err(results_error(file, "fewer than 3 rows: nothing to plot"));
    }
    let time = |r: &Vec<f64>| r[0];
    let end = time(&rows[rows.len() - 1]);
    let start = match column(&format!("{prefix}.phase")) {
        Some(p) => {
            let last = rows[rows.len() - 1][p];
            rows.iter()
                .find(|r| r[p] >= last - 2.0 * std::f64::consts::PI)
                .map_or(time(&rows[0]), time)
        }
        None => time(&rows[0]),
    };
    let tip_y = nodes[nodes.len() - 1].0;
    let mut frames = Vec::with_capacity(count);
    for k in 0..count {
        let t = start + (end - start) * k as f64 / count as f64;
        let i = rows.partition_point(|r| time(r) < t).min(rows.len() - 2);
        let (row, next) = (&rows[i], &rows[i + 1]);
        frames.push(Frame {
            time: time(row),
            points: nodes.iter().map(|&(y, x)| (row[y], row[x])).collect(),
            power_stroke: next[tip_y] > row[tip_y],
        });
    }
    Ok(frames)
}

/// Draws centreline shapes into a PNG: y along the stroke horizontally, height above the
/// epithelium vertically, both in micrometres at equal scale.
pub fn plot_beat(frames: &[Frame], title: &str, file: &Path) -> Result<(), PlotError> {
    draw(&[], frames, title, file)
}

/// Draws reference shapes (thin grey, e.g. an observed beat) under simulated ones (red in
/// the power stroke, blue in the recovery stroke), same axes as [`plot_beat`].
pub fn plot_comparison(
    reference: &[Frame],
    frames: &[Frame],
    title: &str,
    file: &Path,
) -> Result<(), PlotError> {
    draw(reference, frames, title, file)
}

fn draw(reference: &[Frame], frames: &[Frame], title: &str, file: &Path) -> Result<(), PlotError> {
    let draw_error = |e: &dyn std::fmt::Display| PlotError::Draw {
        file: file.to_path_buf(),
        message: e.to_string(),
    };
    plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
        .map_err(|_| draw_error(&"the embedded font does not load"))?;
    let um = 1e6;
    let all = reference.iter().chain(frames).flat_map(|f| f.points.iter());
    let (mut y0, mut y1, mut x1) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for &(y, x) in all {
        y0 = y0.min(y * um);
        y1 = y1.max(y * um);
        x1 = x1.max(x * um);
    }
    if !(y0.is_finite() && y1.is_finite()) {
        return Err(draw_error(&"no points"));
    }
    let height = x1.max(1e-3) * 1.1;
    let (centre, half) = (0.5 * (y0 + y1), (0.5 * (y1 - y0)).max(0.75 * height));
    let (width_px, height_px) = (1000u32, (1000.0 * height / (2.0 * half) + 120.0) as u32);
    let root = BitMapBackend::new(file, (width_px, height_px.clamp(300, 1200))).into_drawing_area();
    root.fill(&WHITE).map_err(|e| draw_error(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d((centre - half)..(centre + half), 0.0..height)
        .map_err(|e| draw_error(&e))?;
    chart
        .configure_mesh()
        .x_desc("y along the effective stroke [um]")
        .y_desc("height above the epithelium [um]")
        .label_style(("sans-serif", 15))
        .light_line_style(WHITE)
        .draw()
        .map_err(|e| draw_error(&e))?;
    let grey = RGBColor(150, 150, 150);
    let sets = [(reference, true), (frames, false)];
    for (set, is_reference) in sets {
        for f in set {
            let style = if is_reference {
                grey.stroke_width(1)
            } else if f.power_stroke {
                RED.stroke_width(2)
            } else {
                BLUE.stroke_width(2)
            };
            chart
                .draw_series(LineSeries::new(
                    f.points.iter().map(|&(y, x)| (y * um, x * um)),
                    style,
                ))
                .map_err(|e| draw_error(&e))?;
        }
    }
    root.present().map_err(|e| draw_error(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_cover_the_last_cycle_and_classify_the_stroke() {
        let dir = std::env::temp_dir().join(format!("metachron-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let csv = dir.join("results.csv");
        // A rigid rod rocking about its base: tip y = L sin(a), a = 0.5 sin(omega t).
        let (l, omega) = (7e-6, 2.0 * std::f64::consts::PI * 10.0);
        let mut text = String::from(
            "time,\"c.cilium[1].r[1,1]\",\"c.cilium[1].r[1,2]\",\"c.cilium[1].r[2,1]\",\"c.cilium[1].r[2,2]\",c.cilium[1].phase\n",
        );
        for k in 0..=300 {
            let t = k as f64 * 1e-3;
            let a = 0.5 * (omega * t).sin();
            text += &format!("{t},0,0,{},{},{}\n", l * a.cos(), l * a.sin(), omega * t);
        }
        std::fs::write(&csv, text).unwrap();
        let header = read_results(&csv).unwrap().0;
        assert_eq!(cilia_in(&header), vec!["c.cilium[1]".to_owned()]);
        let frames = beat_frames(&csv, "c.cilium[1]", 20).unwrap();
        assert_eq!(frames.len(), 20);
        // The last cycle is [0.2, 0.3] s.
        assert!((frames[0].time - 0.2).abs() < 1.5e-3, "{}", frames[0].time);
        // Tip moves to +y while cos(omega t) > 0: the first and last quarters of the cycle.
        assert!(frames[1].power_stroke && !frames[10].power_stroke && frames[18].power_stroke);
        let png = dir.join("beat.png");
        plot_beat(&frames, "test", &png).unwrap();
        let bytes = std::fs::read(&png).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        assert!(bytes.len() > 5000);
        let both = dir.join("comparison.png");
        plot_comparison(&frames[..10], &frames[10..], "test", &both).unwrap();
        let compared = std::fs::read(&both).unwrap();
        assert_eq!(&compared[1..4], b"PNG");
        assert!(plot_comparison(&[], &[], "empty", &both).is_err());
        assert!(beat_frames(&csv, "c.cilium[2]", 20).is_err());
    }
}
