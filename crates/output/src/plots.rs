//! Progress plots in the style of the thesis's figures 6.2-6.12: the score against the
//! iteration and the skill's main measure against the iteration, with a red mark at every
//! iteration that improved the best score. Each plot is written as PNG and SVG.
//!
//! Text is drawn with an embedded DejaVu Sans subset through plotters' pure-Rust
//! `ab_glyph` backend, so no FreeType or fontconfig is needed on the machine.

use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

pub use super::IterationRecord;
use super::{OutputError, Result, io_err};

/// PNG size in pixels (the SVG uses the same units).
pub const PLOT_SIZE_PX: (u32, u32) = (1024, 640);

static FONT_BYTES: &[u8] = include_bytes!("fonts/DejaVuSans-subset.ttf");
static FONT_ONCE: Once = Once::new();
/// The family name plots use for text once [`register_font`] has run.
pub const FONT: &str = "sans-serif";

/// Registers the embedded DejaVu Sans subset (licence next to it) as [`FONT`] with plotters;
/// every crate that draws with plotters calls this instead of embedding its own copy.
pub fn register_font() {
    FONT_ONCE.call_once(|| {
        // The embedded font is a fixed, valid TrueType file; failing here is a build bug.
        if plotters::style::register_font(FONT, FontStyle::Normal, FONT_BYTES).is_err() {
            panic!("embedded plot font DejaVuSans-subset.ttf failed to load");
        }
    });
}

const BEST_COLOR: RGBColor = RGBColor(31, 90, 180);
const MEAN_COLOR: RGBColor = RGBColor(150, 150, 150);
const MARK_COLOR: RGBColor = RGBColor(220, 20, 20);

struct Line {
    name: String,
    points: Vec<(f64, f64)>,
    color: RGBColor,
    width: u32,
    /// Drawn as a staircase (a best-so-far value holds until the next improvement).
    steps: bool,
}

struct ChartSpec {
    caption: String,
    y_label: String,
    lines: Vec<Line>,
    marks: Vec<(f64, f64)>,
    /// The y range is fitted to these values (other lines may be clipped at the top).
    fit_values: Vec<f64>,
    note: Option<String>,
}

/// Writes `score.png`, `score.svg`, `measure.png` and `measure.svg` into `dir` (created if
/// missing). `title` heads both plots (e.g. the config name); `measure_name` labels the
/// measure axis (e.g. "rotation (deg)"). Iterations without a measure are skipped in the
/// measure plot; if none has one, the plot says so instead of drawing a line.
pub fn write_progress_plots(
    dir: &Path,
    title: &str,
    records: &[IterationRecord],
    measure_name: &str,
) -> Result<()> {
    if records.is_empty() {
        return Err(OutputError::Invalid {
            path: dir.to_path_buf(),
            message: "no iterations to plot".to_string(),
        });
    }
    if let Some(bad) = records
        .iter()
        .find(|r| !r.best_score.is_finite() || !r.mean_score.is_finite())
    {
        return Err(OutputError::Invalid {
            path: dir.to_path_buf(),
            message: format!(
                "iteration {}: scores must be finite to plot (best {}, mean {})",
                bad.iteration, bad.best_score, bad.mean_score
            ),
        });
    }
    std::fs::create_dir_all(dir).map_err(io_err(dir))?;
    register_font();

    let x = |r: &IterationRecord| f64::from(r.iteration);
    let best: Vec<(f64, f64)> = records.iter().map(|r| (x(r), r.best_score)).collect();
    let mean: Vec<(f64, f64)> = records.iter().map(|r| (x(r), r.mean_score)).collect();
    let best_marks: Vec<(f64, f64)> = records
        .iter()
        .filter(|r| r.improved)
        .map(|r| (x(r), r.best_score))
        .collect();
    // Fit the best line fully and the mean line too, unless a few failed candidates
    // (timeout scores) lift its maximum far above the rest: then fit it up to its 90th
    // percentile and let those peaks leave the plot, or they squash the best line flat.
    let mean_values: Vec<f64> = mean.iter().map(|p| p.1).collect();
    let mean_lo = mean_values.iter().copied().fold(f64::INFINITY, f64::min);
    let mean_hi = mean_values
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let mean_p90 = percentile(mean_values, 0.9);
    let mut fit: Vec<f64> = best.iter().map(|p| p.1).collect();
    fit.push(mean_lo);
    fit.push(if mean_hi <= mean_p90 + (mean_p90 - mean_lo) {
        mean_hi
    } else {
        mean_p90
    });
    let score = ChartSpec {
        caption: format!("{title}: score"),
        y_label: "score (lower is better)".to_string(),
        lines: vec![
            Line {
                name: "iteration mean".to_string(),
                points: mean,
                color: MEAN_COLOR,
                width: 1,
                steps: false,
            },
            Line {
                name: "best so far".to_string(),
                points: best,
                color: BEST_COLOR,
                width: 2,
                steps: true,
            },
        ],
        marks: best_marks,
        fit_values: fit,
        note: None,
    };

    let measured: Vec<(f64, f64, bool)> = records
        .iter()
        .filter_map(|r| {
            r.measure
                .filter(|m| m.is_finite())
                .map(|m| (x(r), m, r.improved))
        })
        .collect();
    let measure = ChartSpec {
        caption: format!("{title}: {measure_name}"),
        y_label: measure_name.to_string(),
        fit_values: measured.iter().map(|p| p.1).collect(),
        marks: measured
            .iter()
            .filter(|p| p.2)
            .map(|p| (p.0, p.1))
            .collect(),
        lines: vec![Line {
            name: format!("{measure_name} of the best"),
            points: measured.iter().map(|p| (p.0, p.1)).collect(),
            color: BEST_COLOR,
            width: 2,
            steps: true,
        }],
        note: measured
            .is_empty()
            .then(|| "no measure recorded for this run".to_string()),
    };

    let x_range = {
        let lo = records.iter().map(x).fold(f64::INFINITY, f64::min);
        let hi = records.iter().map(x).fold(f64::NEG_INFINITY, f64::max);
        if hi > lo { lo..hi } else { lo - 1.0..hi + 1.0 }
    };
    for (stem, spec) in [("score", &score), ("measure", &measure)] {
        let png = dir.join(format!("{stem}.png"));
        let svg = dir.join(format!("{stem}.svg"));
        let plot_err = |path: &PathBuf| {
            let path = path.clone();
            move |message: String| OutputError::Plot { path, message }
        };
        {
            let area = BitMapBackend::new(&png, PLOT_SIZE_PX).into_drawing_area();
            draw_chart(&area, spec, x_range.clone()).map_err(plot_err(&png))?;
        }
        {
            let area = SVGBackend::new(&svg, PLOT_SIZE_PX).into_drawing_area();
            draw_chart(&area, spec, x_range.clone()).map_err(plot_err(&svg))?;
        }
    }
    Ok(())
}

fn percentile(mut values: Vec<f64>, q: f64) -> f64 {
    values.sort_by(f64::total_cmp);
    let index = ((values.len() - 1) as f64 * q).round() as usize;
    values[index]
}

fn y_range(values: &[f64]) -> std::ops::Range<f64> {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() || !hi.is_finite() {
        return 0.0..1.0;
    }
    let span = hi - lo;
    let pad = if span > 0.0 {
        0.06 * span
    } else {
        (0.1 * hi.abs()).max(0.5)
    };
    lo - pad..hi + pad
}

fn draw_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: &ChartSpec,
    x_range: std::ops::Range<f64>,
) -> std::result::Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    area.fill(&WHITE).map_err(err)?;
    let y_range = y_range(&spec.fit_values);
    // Tick decimals from the axis span: 20..35 needs none, 1.2..1.3 needs three.
    let span = (y_range.end - y_range.start).abs().max(1e-12);
    let decimals = (2 - span.log10().floor() as i32).clamp(0, 6) as usize;
    // The legend goes where the lines are not: below if the lines end high.
    let ends_high = spec
        .lines
        .iter()
        .filter_map(|l| l.points.last())
        .any(|p| p.1 > y_range.start + 0.5 * (y_range.end - y_range.start));
    let mut chart = ChartBuilder::on(area)
        .caption(&spec.caption, (FONT, 26))
        .margin(18)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(x_range.clone(), y_range.clone())
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("iteration")
        .y_desc(spec.y_label.as_str())
        // Ticks only at whole iterations (at most 11 of them).
        .x_labels(((x_range.end - x_range.start) as usize + 1).min(11))
        .x_label_formatter(&|v| {
            if (v - v.round()).abs() < 1e-6 && *v > -0.5 {
                format!("{}", v.round() as i64)
            } else {
                String::new()
            }
        })
        .y_label_formatter(&|v| format_tick(*v, decimals))
        .label_style((FONT, 16))
        .axis_desc_style((FONT, 18))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(err)?;
    for line in &spec.lines {
        if line.points.is_empty() {
            continue;
        }
        let style = line.color.stroke_width(line.width);
        let points = if line.steps {
            staircase(&line.points)
        } else {
            line.points.clone()
        };
        if line.points.len() == 1 {
            // A single iteration has no line to draw: show it as a dot.
            chart
                .draw_series(std::iter::once(Circle::new(
                    line.points[0],
                    3,
                    style.filled(),
                )))
                .map_err(err)?;
        }
        chart
            .draw_series(LineSeries::new(points, style))
            .map_err(err)?
            .label(line.name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style));
    }
    if !spec.marks.is_empty() {
        chart
            .draw_series(
                spec.marks
                    .iter()
                    .map(|&p| Circle::new(p, 5, MARK_COLOR.filled())),
            )
            .map_err(err)?
            .label("improvement")
            .legend(|(x, y)| Circle::new((x + 12, y), 5, MARK_COLOR.filled()));
    }
    if spec.lines.iter().any(|l| !l.points.is_empty()) {
        chart
            .configure_series_labels()
            .position(if ends_high {
                SeriesLabelPosition::LowerRight
            } else {
                SeriesLabelPosition::UpperRight
            })
            .background_style(WHITE.mix(0.85))
            .label_font((FONT, 16))
            .draw()
            .map_err(err)?;
    }
    if let Some(note) = &spec.note {
        let (w, h) = area.dim_in_pixel();
        area.draw(&Text::new(
            note.as_str(),
            (w as i32 / 2 - 150, h as i32 / 2),
            (FONT, 20).into_font().color(&BLACK),
        ))
        .map_err(err)?;
    }
    area.present().map_err(err)?;
    Ok(())
}

/// Tick labels short enough for the axis: `decimals` places in a human range,
/// scientific notation for huge or tiny values.
fn format_tick(v: f64, decimals: usize) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-4..1e6).contains(&a) {
        format!("{v:.2e}")
    } else {
        format!("{v:.decimals$}")
    }
}

/// (x0, y0), (x1, y1) -> (x0, y0), (x1, y0), (x1, y1): hold each value until the next.
fn staircase(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(2 * points.len());
    for (i, &p) in points.iter().enumerate() {
        if i > 0 {
            out.push((p.0, points[i - 1].1));
        }
        out.push(p);
    }
    out
}
