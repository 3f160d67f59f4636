//! Progress plots: files exist, are real PNG/SVG of the right size, and show what the
//! thesis's figures show (axes, labels, red marks exactly when there were improvements).

use std::path::PathBuf;

use skillopt_output::plots::PLOT_SIZE_PX;
use skillopt_output::{IterationRecord, write_progress_plots};

fn tmp_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("output_plots")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// A run that improves at a few iterations, like figure 6.2's rotate skill.
fn run(improvements: &[u32]) -> Vec<IterationRecord> {
    let mut best = 4.0;
    let mut measure = 20.0;
    (0..60)
        .map(|iteration| {
            let improved = improvements.contains(&iteration);
            if improved {
                best *= 0.8;
                measure += 3.0;
            }
            IterationRecord {
                iteration,
                best_score: best,
                mean_score: best + 1.0 + 0.5 * f64::from(iteration % 7),
                measure: Some(measure),
                improved,
            }
        })
        .collect()
}

/// Decodes a PNG and counts its strongly red pixels (the improvement marks' colour).
fn png_size_and_red_pixels(path: &std::path::Path) -> ((u32, u32), usize) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    assert!(channels >= 3, "colour PNG");
    let red = buf[..info.buffer_size()]
        .chunks(channels)
        .filter(|p| p[0] > 190 && p[1] < 70 && p[2] < 70)
        .count();
    ((info.width, info.height), red)
}

#[test]
fn writes_score_and_measure_plots_with_red_marks_at_improvements() {
    let dir = tmp_dir("improving");
    let records = run(&[0, 5, 12, 30, 47]);
    write_progress_plots(&dir, "rotate40", &records, "rotation (deg)").unwrap();
    for stem in ["score", "measure"] {
        let (size, red) = png_size_and_red_pixels(&dir.join(format!("{stem}.png")));
        assert_eq!(size, PLOT_SIZE_PX);
        // Five marks of radius 5 px (about 80 px each) plus the legend's mark.
        assert!(red > 5 * 50, "{stem}.png has only {red} red pixels");
        let svg = std::fs::read_to_string(dir.join(format!("{stem}.svg"))).unwrap();
        assert!(svg.starts_with("<svg"), "{stem}.svg is SVG");
        // plotters puts each text on its own line inside <text>.
        assert!(
            svg.lines().any(|l| l == "iteration"),
            "x axis label in {stem}.svg"
        );
        // Six red circles: five improvements and the legend's.
        assert_eq!(svg.matches("fill=\"#DC1414\"").count(), 6, "{stem}.svg");
    }
    let score_svg = std::fs::read_to_string(dir.join("score.svg")).unwrap();
    assert!(score_svg.contains("rotate40: score"));
    assert!(score_svg.contains("score (lower is better)"));
    assert!(score_svg.contains("best so far"));
    let measure_svg = std::fs::read_to_string(dir.join("measure.svg")).unwrap();
    assert!(measure_svg.contains("rotate40: rotation (deg)"));
}

#[test]
fn no_improvement_means_no_red_marks() {
    let dir = tmp_dir("flat");
    write_progress_plots(&dir, "flat", &run(&[]), "distance (m)").unwrap();
    let (_, red) = png_size_and_red_pixels(&dir.join("score.png"));
    assert_eq!(red, 0);
    let svg = std::fs::read_to_string(dir.join("score.svg")).unwrap();
    assert_eq!(svg.matches("#DC1414").count(), 0);
}

#[test]
fn missing_measure_still_writes_a_labelled_plot() {
    let dir = tmp_dir("no_measure");
    let mut records = run(&[3]);
    for r in &mut records {
        r.measure = None;
    }
    // One iteration only: a degenerate x range must still draw.
    write_progress_plots(&dir, "kick", &records[..1], "kick distance (m)").unwrap();
    let svg = std::fs::read_to_string(dir.join("measure.svg")).unwrap();
    assert!(svg.contains("no measure recorded for this run"));
    assert!(dir.join("measure.png").is_file());
}

#[test]
fn refuses_empty_or_non_finite_input_naming_the_iteration() {
    let dir = tmp_dir("bad");
    let e = write_progress_plots(&dir, "x", &[], "m")
        .unwrap_err()
        .to_string();
    assert!(e.contains("no iterations to plot"), "{e}");
    let mut records = run(&[1]);
    records[9].mean_score = f64::NAN;
    let e = write_progress_plots(&dir, "x", &records, "m")
        .unwrap_err()
        .to_string();
    assert!(e.contains("iteration 9"), "{e}");
}
