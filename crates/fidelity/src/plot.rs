//! Side-by-side plots of one replay: torso height, up-z and the two joints with the largest
//! error against time, SimSpark (blue) and skillopt (red), as PNG and SVG.

use crate::{Replay, joint_rms_deg};
use plotters::coord::Shift;
use plotters::prelude::*;
use skillopt_output::plots::{FONT, register_font};
use std::path::Path;
const SIZE_PX: (u32, u32) = (1000, 1100);
const SIMSPARK: RGBColor = RGBColor(31, 90, 180);
const SKILLOPT: RGBColor = RGBColor(220, 20, 20);

struct Panel {
    title: String,
    simspark: Vec<(f64, f64)>,
    skillopt: Vec<(f64, f64)>,
}

fn panels(r: &Replay) -> Vec<Panel> {
    let series = |f: &dyn Fn(&crate::StateRow) -> f64| {
        (
            r.simspark.iter().map(|s| (s.time_s, f(s))).collect(),
            r.skillopt.iter().map(|s| (s.time_s, f(s))).collect(),
        )
    };
    let mut out = Vec::new();
    let (a, b) = series(&|s| s.torso_z_m);
    out.push(Panel {
        title: "torso height (m)".into(),
        simspark: a,
        skillopt: b,
    });
    let (a, b) = series(&|s| s.torso_up_z);
    out.push(Panel {
        title: "torso up-axis z".into(),
        simspark: a,
        skillopt: b,
    });
    let rms = joint_rms_deg(r);
    let mut order: Vec<usize> = (0..rms.len()).collect();
    order.sort_by(|x, y| rms[*y].total_cmp(&rms[*x]));
    for &j in order.iter().take(2) {
        let (a, b) = series(&|s| s.joint_deg[j]);
        out.push(Panel {
            title: format!(
                "{} (deg), RMS error {:.1}",
                skillopt_sim::JOINT_NAMES_BY_ID[j],
                rms[j]
            ),
            simspark: a,
            skillopt: b,
        });
    }
    out
}

fn draw<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, r: &Replay) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    area.fill(&WHITE).map_err(err)?;
    let area = area
        .titled(
            &format!("{}: SimSpark (blue) vs skillopt (red)", r.name),
            (FONT, 24),
        )
        .map_err(err)?;
    let ps = panels(r);
    let cells = area.split_evenly((ps.len(), 1));
    let t_end = r.simspark.last().map_or(1.0, |s| s.time_s).max(0.02);
    for (p, cell) in ps.iter().zip(&cells) {
        let ys = p.simspark.iter().chain(&p.skillopt).map(|v| v.1);
        let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(v), h.max(v))
        });
        let pad = ((hi - lo) * 0.08).max(0.01);
        let mut chart = ChartBuilder::on(cell)
            .caption(&p.title, (FONT, 18))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t_end, (lo - pad)..(hi + pad))
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 14))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(err)?;
        for (pts, c) in [(&p.simspark, SIMSPARK), (&p.skillopt, SKILLOPT)] {
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))
                .map_err(err)?;
        }
    }
    area.present().map_err(err)
}

/// Writes `<dir>/<name>.png` and `<dir>/<name>.svg`.
pub fn write_plots(dir: &Path, r: &Replay) -> Result<(), String> {
    register_font();
    let png = dir.join(format!("{}.png", r.name));
    let svg = dir.join(format!("{}.svg", r.name));
    draw(&BitMapBackend::new(&png, SIZE_PX).into_drawing_area(), r)
        .map_err(|e| format!("{}: {e}", png.display()))?;
    draw(&SVGBackend::new(&svg, SIZE_PX).into_drawing_area(), r)
        .map_err(|e| format!("{}: {e}", svg.display()))?;
    Ok(())
}
