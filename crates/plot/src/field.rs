//! Pictures of a flow in a plane and of quantities over time, as PNG files.

use std::path::Path;

use plotters::prelude::*;

use crate::PlotError;

/// A velocity field sampled at the cell centres of a plane: the horizontal axis along the
/// effective stroke (y), the vertical axis the height above the epithelium (x).
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneField {
    /// Cell edges along the horizontal axis \[m\] (`n_h + 1`, increasing).
    pub horizontal: Vec<f64>,
    /// Cell edges along the vertical axis \[m\] (`n_v + 1`, increasing).
    pub vertical: Vec<f64>,
    /// Velocity `[along horizontal, along vertical]` \[m/s\] of each cell, `n_h` per row,
    /// rows from the bottom up.
    pub velocity: Vec<[f64; 2]>,
}

fn draw_error(file: &Path) -> impl Fn(&dyn std::fmt::Display) -> PlotError + '_ {
    move |e| PlotError::Draw {
        file: file.to_path_buf(),
        message: e.to_string(),
    }
}

/// The colour of `t` in `[0, 1]` on a perceptually ordered dark-blue to yellow scale.
fn colour(t: f64) -> RGBColor {
    const STOPS: [(f64, [f64; 3]); 5] = [
        (0.0, [48.0, 18.0, 59.0]),
        (0.25, [50.0, 110.0, 220.0]),
        (0.5, [40.0, 190.0, 160.0]),
        (0.75, [190.0, 220.0, 60.0]),
        (1.0, [250.0, 250.0, 150.0]),
    ];
    let t = t.clamp(0.0, 1.0);
    let i = STOPS.iter().rposition(|s| s.0 <= t).unwrap_or(0).min(3);
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let f = (t - a.0) / (b.0 - a.0);
    let c: [u8; 3] = std::array::from_fn(|k| (a.1[k] + f * (b.1[k] - a.1[k])).round() as u8);
    RGBColor(c[0], c[1], c[2])
}

/// Draws the speed of `field` as colour, its direction as arrows on a coarser lattice, and
/// the centrelines `cilia` (points `(horizontal, vertical)` \[m\], base first) in black.
///
/// # Errors
/// [`PlotError::Draw`] when the field is malformed or the PNG cannot be written.
pub fn plot_flow_plane(
    field: &PlaneField,
    cilia: &[Vec<(f64, f64)>],
    title: &str,
    file: &Path,
) -> Result<(), PlotError> {
    let error = draw_error(file);
    let (nh, nv) = (
        field.horizontal.len().saturating_sub(1),
        field.vertical.len().saturating_sub(1),
    );
    if nh == 0 || nv == 0 || field.velocity.len() != nh * nv {
        return Err(error(&format!(
            "a field of {} velocities on {nh} x {nv} cells",
            field.velocity.len()
        )));
    }
    plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
        .map_err(|_| error(&"the embedded font does not load"))?;
    let um = 1e6;
    let speed = |v: &[f64; 2]| v[0].hypot(v[1]);
    let top = field.velocity.iter().map(speed).fold(0.0, f64::max);
    if !top.is_finite() {
        return Err(error(&"the field is not finite"));
    }
    let scale = if top > 0.0 { top } else { 1.0 };
    let (h0, h1) = (field.horizontal[0] * um, field.horizontal[nh] * um);
    let (v0, v1) = (field.vertical[0] * um, field.vertical[nv] * um);
    let width = 1000u32;
    let height = ((f64::from(width) - 160.0) * (v1 - v0) / (h1 - h0) + 130.0).clamp(300.0, 1400.0);
    let root = BitMapBackend::new(file, (width, height as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| error(&e))?;
    let (plot_area, legend) = root.split_horizontally(width - 110);
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(h0..h1, v0..v1)
        .map_err(|e| error(&e))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("y along the effective stroke [um]")
        .y_desc("height above the epithelium [um]")
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(|e| error(&e))?;
    let (horizontal, vertical) = (&field.horizontal, &field.vertical);
    chart
        .draw_series((0..nv).flat_map(|b| {
            (0..nh).map(move |a| {
                let v = &field.velocity[b * nh + a];
                Rectangle::new(
                    [
                        (horizontal[a] * um, vertical[b] * um),
                        (horizontal[a + 1] * um, vertical[b + 1] * um),
                    ],
                    colour(speed(v) / scale).filled(),
                )
            })
        }))
        .map_err(|e| error(&e))?;
    // Arrows on about 16 columns, of length proportional to the speed (the fastest spans
    // 1.4 lattice spacings).
    let stride = nh.div_ceil(16).max(1);
    let spacing = (h1 - h0) / nh as f64 * stride as f64;
    let arrows = (0..nv).step_by(stride).flat_map(|b| {
        (0..nh).step_by(stride).filter_map(move |a| {
            let v = field.velocity[b * nh + a];
            let s = speed(&v) / scale;
            (s > 0.02).then(|| {
                let c = (
                    0.5 * (horizontal[a] + horizontal[a + 1]) * um,
                    0.5 * (vertical[b] + vertical[b + 1]) * um,
                );
                let d = (1.4 * spacing * v[0] / scale, 1.4 * spacing * v[1] / scale);
                let tip = (c.0 + 0.5 * d.0, c.1 + 0.5 * d.1);
                let tail = (c.0 - 0.5 * d.0, c.1 - 0.5 * d.1);
                let head = |turn: f64| {
                    let (cs, sn) = (turn.cos(), turn.sin());
                    (
                        tip.0 - 0.3 * (cs * d.0 - sn * d.1),
                        tip.1 - 0.3 * (sn * d.0 + cs * d.1),
                    )
                };
                vec![tail, tip, head(0.5), tip, head(-0.5)]
            })
        })
    });
    for points in arrows {
        chart
            .draw_series(std::iter::once(PathElement::new(
                points,
                WHITE.stroke_width(1),
            )))
            .map_err(|e| error(&e))?;
    }
    for cilium in cilia {
        chart
            .draw_series(LineSeries::new(
                cilium.iter().map(|&(h, v)| (h * um, v * um)),
                BLACK.stroke_width(4),
            ))
            .map_err(|e| error(&e))?;
    }
    // The colour bar.
    let bar = ChartBuilder::on(&legend)
        .margin_top(50)
        .margin_bottom(58)
        .margin_right(10)
        .y_label_area_size(60)
        .caption("|v| [um/s]", ("sans-serif", 14))
        .build_cartesian_2d(0.0..1.0, 0.0..scale * um)
        .map_err(|e| error(&e))?;
    let mut bar = bar;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(|e| error(&e))?;
    bar.draw_series((0..100).map(|i| {
        let (a, b) = (i as f64 / 100.0, (i + 1) as f64 / 100.0);
        Rectangle::new(
            [(0.0, a * scale * um), (1.0, b * scale * um)],
            colour(0.5 * (a + b)).filled(),
        )
    }))
    .map_err(|e| error(&e))?;
    root.present().map_err(|e| error(&e))?;
    Ok(())
}

/// Draws the curves `series` (name, points `(t, value)`) over time, in the units of their
/// values, with `y_label` naming the quantity.
///
/// # Errors
/// [`PlotError::Draw`] when there is nothing finite to draw or the PNG cannot be written.
pub fn plot_time_series(
    series: &[(String, Vec<(f64, f64)>)],
    title: &str,
    y_label: &str,
    file: &Path,
) -> Result<(), PlotError> {
    plot_curves(series, title, "time [s]", y_label, file)
}

/// Draws the curves `series` (name, points `(x, value)`) with the axes `x_label` and
/// `y_label` (points and lines, so that a curve of few points reads as such).
///
/// # Errors
/// [`PlotError::Draw`] when there is nothing finite to draw or the PNG cannot be written.
pub fn plot_curves(
    series: &[(String, Vec<(f64, f64)>)],
    title: &str,
    x_label: &str,
    y_label: &str,
    file: &Path,
) -> Result<(), PlotError> {
    let error = draw_error(file);
    let finite = series
        .iter()
        .flat_map(|(_, s)| s.iter())
        .filter(|(t, v)| t.is_finite() && v.is_finite());
    let (mut t0, mut t1) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &(t, v) in finite {
        (t0, t1, lo, hi) = (t0.min(t), t1.max(t), lo.min(v), hi.max(v));
    }
    if t1 <= t0 {
        return Err(error(&"fewer than two finite points along x"));
    }
    // A constant curve gets a range of a few per cent of its value (or of 1 at zero).
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else if hi != 0.0 {
        0.05 * hi.abs()
    } else {
        1.0
    };
    plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
        .map_err(|_| error(&"the embedded font does not load"))?;
    let root = BitMapBackend::new(file, (1000, 500)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| error(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(90)
        .build_cartesian_2d(t0..t1, (lo - pad)..(hi + pad))
        .map_err(|e| error(&e))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style(("sans-serif", 15))
        .y_label_formatter(&|v| format!("{v:.2e}"))
        .draw()
        .map_err(|e| error(&e))?;
    for (i, (name, points)) in series.iter().enumerate() {
        let style = Palette99::pick(i).stroke_width(2);
        chart
            .draw_series(LineSeries::new(points.iter().copied(), style))
            .map_err(|e| error(&e))?
            .label(name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
        if points.len() <= 40 {
            chart
                .draw_series(points.iter().map(|&p| Circle::new(p, 4, style.filled())))
                .map_err(|e| error(&e))?;
        }
    }
    if series.len() > 1 {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()
            .map_err(|e| error(&e))?;
    }
    root.present().map_err(|e| error(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_a_shear_flow_and_a_series_and_refuses_a_malformed_field() {
        let dir = tempfile_dir();
        let n = 8;
        let edges: Vec<f64> = (0..=n).map(|i| i as f64 * 1e-6).collect();
        let velocity: Vec<[f64; 2]> = (0..n)
            .flat_map(|b| (0..n).map(move |_| [1e-4 * (b as f64 + 0.5) / n as f64, 0.0]))
            .collect();
        let field = PlaneField {
            horizontal: edges.clone(),
            vertical: edges.clone(),
            velocity,
        };
        let png = dir.join("flow.png");
        let cilium = vec![(4e-6, 0.0), (4.5e-6, 3e-6), (5.5e-6, 6e-6)];
        plot_flow_plane(&field, &[cilium], "shear", &png).unwrap();
        assert!(std::fs::metadata(&png).unwrap().len() > 1000);
        let bad = PlaneField {
            velocity: vec![[0.0; 2]; 3],
            ..field
        };
        let message = plot_flow_plane(&bad, &[], "bad", &png)
            .unwrap_err()
            .to_string();
        assert!(message.contains("3 velocities on 8 x 8 cells"), "{message}");
        let series = vec![("q".to_owned(), vec![(0.0, 1.0), (1.0, 2.0)])];
        let png = dir.join("series.png");
        plot_time_series(&series, "flux", "flux [m3/s]", &png).unwrap();
        assert!(std::fs::metadata(&png).unwrap().len() > 1000);
        let message = plot_time_series(&[], "none", "-", &png)
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("fewer than two finite points"),
            "{message}"
        );
    }

    fn tempfile_dir() -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("metachron-plot-field-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }
}
