//! The pictures a roboticist expects of a run, as PNG files: the belief over time (the paper's
//! Figures 4, 5 and 6: one column per time step, darker where the variable is likelier, the
//! label as a red line), the trajectory with its sonar returns (Figure 7), and the key
//! variables of one delivery (Figure 8). The functions take plain data; [`write_figures`]
//! draws all of them from a trace of `<-` ([`crate::learn::start_trace`]) and a log.
//!
//! The figures carry no text: plotters is built without a font backend (docs/simulator.md
//! says what each axis is), and every series figure writes its numbers beside it as CSV.

use std::fmt;
use std::path::{Path, PathBuf};

use plotters::prelude::*;

use super::log::{Command, Log};
use super::{Pose, SONAR_COUNT};
use crate::learn::TraceEntry;

/// A picture that could not be drawn or written.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotError(pub String);

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "cannot draw: {}", self.0)
    }
}

impl std::error::Error for PlotError {}

fn drawn<T, E: fmt::Display>(r: Result<T, E>) -> Result<T, PlotError> {
    r.map_err(|e| PlotError(e.to_string()))
}

/// Pixels per time step of a belief picture, and its rows (value bins).
const COLUMN_PX: usize = 3;
const BELIEF_ROWS: usize = 120;
const MARGIN: i32 = 10;

/// A white `w` × `h` picture at `path`, inside a margin.
fn canvas(
    path: &Path,
    w: usize,
    h: usize,
) -> Result<DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>, PlotError> {
    let size = (
        (w as i32 + 2 * MARGIN) as u32,
        (h as i32 + 2 * MARGIN) as u32,
    );
    let root = BitMapBackend::new(path, size).into_drawing_area();
    drawn(root.fill(&WHITE))?;
    Ok(root.margin(MARGIN, MARGIN, MARGIN, MARGIN))
}

/// The smallest and largest finite value of `values`, widened when they coincide.
fn span(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        return None;
    }
    let pad = if hi > lo { 0.02 * (hi - lo) } else { 1.0 };
    Some((lo - pad, hi + pad))
}

/// Maps `v` in `[lo, hi]` to a pixel in `[0, px)`, `hi` at the top when `flip`.
fn to_px(v: f64, (lo, hi): (f64, f64), px: usize, flip: bool) -> i32 {
    let f = ((v - lo) / (hi - lo)).clamp(0.0, 1.0);
    let f = if flip { 1.0 - f } else { f };
    (f * (px - 1) as f64).round() as i32
}

/// Figures 4-6: `columns[t]` is the distribution of the variable at time step t as
/// `(value, mass)` pairs; each column is drawn in grey, black at its likeliest value (masses
/// are binned into the picture's rows and scaled by the column's largest bin), and
/// `labels[t]` (the ground truth, where known) is a red line. Values run up the picture over
/// the range of all values and labels.
pub fn belief_over_time(
    path: &Path,
    columns: &[Vec<(f64, f64)>],
    labels: &[Option<f64>],
) -> Result<(), PlotError> {
    let range = span(
        columns
            .iter()
            .flatten()
            .filter(|(_, m)| *m > 0.0)
            .map(|(v, _)| *v)
            .chain(labels.iter().flatten().copied()),
    )
    .ok_or_else(|| PlotError(format!("{}: nothing to draw", path.display())))?;
    let steps = columns.len().max(labels.len());
    let (w, h) = (steps * COLUMN_PX, BELIEF_ROWS * 2);
    let area = canvas(path, w, h)?;
    for (t, column) in columns.iter().enumerate() {
        let mut bins = [0.0f64; BELIEF_ROWS];
        for &(v, m) in column {
            if v.is_finite() && m.is_finite() && m > 0.0 {
                bins[to_px(v, range, BELIEF_ROWS, true) as usize] += m;
            }
        }
        let top = bins.iter().copied().fold(0.0, f64::max);
        if top <= 0.0 {
            continue;
        }
        let x = (t * COLUMN_PX) as i32;
        for (row, mass) in bins.iter().enumerate().filter(|(_, m)| **m > 0.0) {
            let grey = (235.0 * (1.0 - mass / top)).round() as u8;
            let y = (row * 2) as i32;
            // A filled rectangle covers its corners' span without the far edge.
            let cell = [(x, y), (x + COLUMN_PX as i32, y + 2)];
            drawn(area.draw(&Rectangle::new(cell, RGBColor(grey, grey, grey).filled())))?;
        }
    }
    let mut run: Vec<(i32, i32)> = Vec::new();
    let mut lines = Vec::new();
    for (t, label) in labels.iter().enumerate() {
        match label.filter(|v| v.is_finite()) {
            Some(v) => run.push((
                (t * COLUMN_PX + COLUMN_PX / 2) as i32,
                to_px(v, range, h, true),
            )),
            None => lines.push(std::mem::take(&mut run)),
        }
    }
    lines.push(run);
    for line in lines.into_iter().filter(|l| !l.is_empty()) {
        drawn(area.draw(&PathElement::new(line, RED.stroke_width(1))))?;
    }
    drawn(area.draw(&Rectangle::new(
        [(0, 0), (w as i32 - 1, h as i32 - 1)],
        BLACK.stroke_width(1),
    )))?;
    drawn(area.present())
}

/// Figure 7: the path `poses` (x, y in cm; black) with the sonar returns `returns` (grey dots)
/// and, if given, an estimated path (blue), on one scale in x and y, y up the picture.
pub fn trajectory(
    path: &Path,
    poses: &[(f64, f64)],
    returns: &[(f64, f64)],
    estimate: &[(f64, f64)],
) -> Result<(), PlotError> {
    let all = || poses.iter().chain(returns).chain(estimate);
    let (xs, ys) = match (span(all().map(|p| p.0)), span(all().map(|p| p.1))) {
        (Some(x), Some(y)) => (x, y),
        _ => return Err(PlotError(format!("{}: nothing to draw", path.display()))),
    };
    // Long corridors: the longer side gets 900 pixels, the other at least 120.
    let scale = 900.0 / (xs.1 - xs.0).max(ys.1 - ys.0);
    let w = (((xs.1 - xs.0) * scale) as usize).max(120);
    let h = (((ys.1 - ys.0) * scale) as usize).max(120);
    let area = canvas(path, w, h)?;
    let px = |&(x, y): &(f64, f64)| (to_px(x, xs, w, false), to_px(y, ys, h, true));
    for p in returns {
        drawn(area.draw(&Circle::new(px(p), 1, RGBColor(150, 150, 150).filled())))?;
    }
    for (points, colour) in [(poses, BLACK), (estimate, BLUE)] {
        if points.len() > 1 {
            let line: Vec<_> = points.iter().map(px).collect();
            drawn(area.draw(&PathElement::new(line, colour.stroke_width(2))))?;
        }
    }
    drawn(area.draw(&Rectangle::new(
        [(0, 0), (w as i32 - 1, h as i32 - 1)],
        BLACK.stroke_width(1),
    )))?;
    drawn(area.present())
}

/// Height of one panel of [`series`].
const PANEL_PX: usize = 80;

/// Figure 8: one panel per named series over the same time steps, stacked top to bottom, each
/// scaled to its own range (non-finite values leave gaps). The numbers are also written
/// beside the picture as CSV (`path` with the extension `csv`, a column per series), since
/// the picture has no text.
pub fn series(path: &Path, named: &[(String, Vec<f64>)]) -> Result<(), PlotError> {
    let steps = named.iter().map(|(_, s)| s.len()).max().unwrap_or(0);
    if steps == 0 {
        return Err(PlotError(format!("{}: nothing to draw", path.display())));
    }
    let w = (steps * COLUMN_PX).max(200);
    let h = named.len() * PANEL_PX;
    let area = canvas(path, w, h)?;
    let x = |t: usize| to_px(t as f64, (0.0, (steps - 1).max(1) as f64), w, false);
    for (i, (_, values)) in named.iter().enumerate() {
        let top = (i * PANEL_PX) as i32;
        let panel = PANEL_PX - 6;
        drawn(area.draw(&Rectangle::new(
            [(0, top), (w as i32 - 1, top + panel as i32)],
            RGBColor(180, 180, 180).stroke_width(1),
        )))?;
        let Some(range) = span(values.iter().copied()) else {
            continue;
        };
        let mut run = Vec::new();
        let mut lines = Vec::new();
        for (t, v) in values.iter().enumerate() {
            if v.is_finite() {
                run.push((x(t), top + to_px(*v, range, panel, true)));
            } else {
                lines.push(std::mem::take(&mut run));
            }
        }
        lines.push(run);
        for line in lines.into_iter().filter(|l| l.len() > 1) {
            drawn(area.draw(&PathElement::new(line, BLACK.stroke_width(1))))?;
        }
    }
    drawn(area.present())?;
    let mut csv = named
        .iter()
        .map(|(n, _)| n.replace(',', ";"))
        .collect::<Vec<_>>()
        .join(",");
    csv.push('\n');
    for t in 0..steps {
        let row: Vec<String> = named
            .iter()
            .map(|(_, s)| {
                s.get(t)
                    .filter(|v| v.is_finite())
                    .map_or(String::new(), f64::to_string)
            })
            .collect();
        csv.push_str(&row.join(","));
        csv.push('\n');
    }
    let csv_path = path.with_extension("csv");
    std::fs::write(&csv_path, csv).map_err(|e| PlotError(format!("{}: {e}", csv_path.display())))
}

/// The expected value of a `(value, mass)` distribution (NaN when it has no mass).
pub fn expectation(column: &[(f64, f64)]) -> f64 {
    let total: f64 = column.iter().map(|(_, m)| m).sum();
    column.iter().map(|(v, m)| v * m).sum::<f64>() / total
}

/// The world coordinates of a frame's sonar returns: every reading below the maximum range,
/// from the robot's rim along its beam (sonar i points `offset + 15 i` degrees clockwise of
/// the heading; docs/simulator.md).
fn sonar_returns(pose: Pose, ranges: &[f32; SONAR_COUNT], log: &Log) -> Vec<(f64, f64)> {
    let sonar = &log.world.sonar;
    let radius = log.world.robot.radius_cm;
    ranges
        .iter()
        .enumerate()
        .filter(|(_, r)| f64::from(**r) < sonar.max_range_cm - 1e-6)
        .map(|(i, r)| {
            let angle = pose.theta - (sonar.offset_deg + 15.0 * i as f64).to_radians();
            let d = radius + f64::from(*r);
            (pose.x + d * angle.cos(), pose.y + d * angle.sin())
        })
        .collect()
}

/// Every picture of a run, into `dir` (created if needed), from the trace of its `<-`
/// statements and the log of the frames they saw, in step with it (the first trace entry of
/// each variable belongs to the log's first frame, and so on):
///
/// - `belief_NAME.png` for each trained variable (`belief_NAME_D.png` per dimension of a
///   compound): its distribution per frame with its label (Figures 4-6);
/// - `trajectory.png`: the true path with the sonar returns and, if a trained variable is
///   named `x`, `x_target` or `x_est` with one named `y…` likewise, the estimated path
///   (Figure 7);
/// - `delivery.png` (+ `.csv`): the frames up to the first HORN (the whole log if there is
///   none): true x, y and heading, the commanded velocities, and each trained variable's
///   expected value and label (Figure 8).
///
/// Returns the files written.
pub fn write_figures(
    dir: &Path,
    trace: &[TraceEntry],
    log: &Log,
) -> Result<Vec<PathBuf>, PlotError> {
    std::fs::create_dir_all(dir).map_err(|e| PlotError(format!("{}: {e}", dir.display())))?;
    let mut written = Vec::new();
    let mut names: Vec<&str> = Vec::new();
    for e in trace {
        if !names.contains(&e.name.as_str()) {
            names.push(&e.name);
        }
    }
    let safe = |n: &str| -> String {
        n.chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .collect()
    };
    // Per variable and dimension: the columns, the labels and the expected values.
    let mut estimates: Vec<(String, Vec<f64>, Vec<f64>)> = Vec::new();
    for name in &names {
        let entries: Vec<&TraceEntry> = trace.iter().filter(|e| e.name == *name).collect();
        let dims = entries.iter().map(|e| e.marginals.len()).max().unwrap_or(0);
        for d in 0..dims {
            let columns: Vec<Vec<(f64, f64)>> = entries
                .iter()
                .map(|e| e.marginals.get(d).cloned().unwrap_or_default())
                .collect();
            let labels: Vec<Option<f64>> =
                entries.iter().map(|e| e.target.get(d).copied()).collect();
            let file = if dims == 1 {
                format!("belief_{}.png", safe(name))
            } else {
                format!("belief_{}_{d}.png", safe(name))
            };
            let path = dir.join(file);
            belief_over_time(&path, &columns, &labels)?;
            written.push(path);
            let label = if dims == 1 {
                name.to_string()
            } else {
                format!("{name}[{d}]")
            };
            estimates.push((
                label,
                columns.iter().map(|c| expectation(c)).collect(),
                labels.iter().map(|l| l.unwrap_or(f64::NAN)).collect(),
            ));
        }
    }
    if log.frames.is_empty() {
        return Ok(written);
    }
    let poses: Vec<(f64, f64)> = log.frames.iter().map(|f| (f.truth.x, f.truth.y)).collect();
    let returns: Vec<(f64, f64)> = log
        .frames
        .iter()
        .flat_map(|f| sonar_returns(f.truth, &f.sonar, log))
        .collect();
    let find = |axis: &str| {
        estimates.iter().find(|(n, _, _)| {
            [
                axis.to_string(),
                format!("{axis}_target"),
                format!("{axis}_est"),
            ]
            .contains(n)
        })
    };
    let estimate: Vec<(f64, f64)> = match (find("x"), find("y")) {
        (Some((_, x, _)), Some((_, y, _))) => x.iter().zip(y).map(|(x, y)| (*x, *y)).collect(),
        _ => Vec::new(),
    };
    let path = dir.join("trajectory.png");
    trajectory(&path, &poses, &returns, &estimate)?;
    written.push(path);
    let end = log
        .frames
        .iter()
        .position(|f| f.commands.iter().any(|c| matches!(c, Command::Horn)))
        .map_or(log.frames.len(), |i| i + 1);
    let frames = &log.frames[..end];
    let mut velocity = (0.0, 0.0);
    let (mut trans, mut rot) = (Vec::new(), Vec::new());
    for f in frames {
        for c in &f.commands {
            if let Command::SetVel {
                trans_cm_s,
                rot_rad_s,
            } = c
            {
                velocity = (*trans_cm_s, *rot_rad_s);
            }
        }
        trans.push(velocity.0);
        rot.push(velocity.1);
    }
    let mut named = vec![
        (
            "x_cm".to_string(),
            frames.iter().map(|f| f.truth.x).collect(),
        ),
        (
            "y_cm".to_string(),
            frames.iter().map(|f| f.truth.y).collect(),
        ),
        (
            "theta_rad".to_string(),
            frames.iter().map(|f| f.truth.theta).collect(),
        ),
        ("trans_cm_s".to_string(), trans),
        ("rot_rad_s".to_string(), rot),
    ];
    for (name, mean, label) in estimates {
        named.push((
            format!("{name} (expected)"),
            mean.into_iter().take(end).collect(),
        ));
        named.push((
            format!("{name} (label)"),
            label.into_iter().take(end).collect(),
        ));
    }
    let path = dir.join("delivery.png");
    series(&path, &named)?;
    written.push(path);
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The PNG's size and whether the pixel at (x, y) is dark (all channels below 100).
    fn png(path: &Path) -> (u32, u32, impl Fn(u32, u32) -> bool) {
        let img = image::open(path).expect("a PNG").to_rgb8();
        let (w, h) = img.dimensions();
        (w, h, move |x: u32, y: u32| {
            img.get_pixel(x, y).0.iter().all(|c| *c < 100)
        })
    }

    #[test]
    fn belief_columns_are_dark_where_the_mass_is() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("belief.png");
        // Ten steps of all the mass at 0, then ten at 10: the range is [-0.2, 10.2].
        let columns: Vec<Vec<(f64, f64)>> = (0..20)
            .map(|t| vec![(if t < 10 { 0.0 } else { 10.0 }, 1.0)])
            .collect();
        belief_over_time(&path, &columns, &[None; 20]).unwrap();
        let (w, h, dark) = png(&path);
        assert_eq!((w, h), (20 * 3 + 20, 240 + 20));
        // Step 2 (x = 10 + 6..9) is dark only in the bottom quarter (value 0), step 15 only in
        // the top quarter (value 10).
        // (Inside the frame, which is drawn black.)
        let quarter = |x: u32, range: std::ops::Range<u32>| range.into_iter().any(|y| dark(x, y));
        assert!(quarter(17, h * 3 / 4..h - 12) && !quarter(17, 12..h / 4));
        let x = 10 + 15 * 3 + 1;
        assert!(quarter(x, 12..h / 4) && !quarter(x, h * 3 / 4..h - 12));
        // Nothing in between.
        assert!(!quarter(17, h / 4..h * 3 / 4) && !quarter(x, h / 4..h * 3 / 4));
    }

    #[test]
    fn the_label_line_is_red() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("belief.png");
        let columns = vec![vec![(0.0, 0.5), (1.0, 0.5)]; 10];
        let labels = vec![Some(0.5); 10];
        belief_over_time(&path, &columns, &labels).unwrap();
        let img = image::open(&path).unwrap().to_rgb8();
        let red = (0..img.height()).any(|y| {
            let p = img.get_pixel(10 + 3 * 5 + 1, y).0;
            p[0] > 200 && p[1] < 60 && p[2] < 60
        });
        assert!(red, "the label is drawn at step 5");
    }

    #[test]
    fn nothing_to_draw_is_an_error_not_a_panic() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("x.png");
        assert!(belief_over_time(&path, &[], &[]).is_err());
        assert!(belief_over_time(&path, &[vec![(f64::NAN, 1.0)]], &[None]).is_err());
        assert!(trajectory(&path, &[], &[], &[]).is_err());
        assert!(series(&path, &[]).is_err());
    }

    #[test]
    fn trajectory_keeps_the_corridor_s_proportions() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.png");
        let poses: Vec<(f64, f64)> = (0..100).map(|i| (125.0, 30.0 * i as f64)).collect();
        trajectory(&path, &poses, &[(0.0, 1500.0), (250.0, 1500.0)], &[]).unwrap();
        let (w, h, dark) = png(&path);
        assert!(h.abs_diff(900 + 20) <= 1, "the long side is 900 pixels");
        assert!(w < h / 5, "a 250 cm wide corridor drawn {w} wide");
        // The path runs up the middle.
        assert!((0..w).any(|x| dark(x, h / 2)));
    }

    #[test]
    fn a_run_s_figures_from_its_trace_and_log() {
        let dir = tempfile::tempdir().unwrap();
        let world = super::super::World::load(Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../programs/worlds/corridor.toml"
        )))
        .unwrap();
        let path = dir.path().join("run.mcap");
        super::super::record(world, 0, &path, Some(30)).unwrap();
        let log = Log::read(&path).unwrap();
        // One entry per frame for x (labelled every second frame) and y (a compound-free 1-D).
        let trace: Vec<TraceEntry> = log
            .frames
            .iter()
            .enumerate()
            .flat_map(|(i, f)| {
                let x = TraceEntry {
                    name: "x".into(),
                    marginals: vec![vec![(f.truth.x - 5.0, 0.5), (f.truth.x + 5.0, 0.5)]],
                    target: if i % 2 == 0 {
                        vec![f.truth.x]
                    } else {
                        Vec::new()
                    },
                };
                let y = TraceEntry {
                    name: "y".into(),
                    marginals: vec![vec![(f.truth.y, 1.0)]],
                    target: vec![f.truth.y],
                };
                [x, y]
            })
            .collect();
        let out = dir.path().join("figures");
        let written = write_figures(&out, &trace, &log).unwrap();
        let names: Vec<String> = written
            .iter()
            .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        assert_eq!(
            names,
            [
                "belief_x.png",
                "belief_y.png",
                "trajectory.png",
                "delivery.png"
            ]
        );
        for p in &written {
            let (w, h, _) = png(p);
            assert!(w > 20 && h > 20, "{} is {w}x{h}", p.display());
        }
        // A log without a HORN: the delivery figure covers every frame.
        let csv = std::fs::read_to_string(out.join("delivery.csv")).unwrap();
        assert_eq!(csv.lines().count(), 1 + log.frames.len());
        assert!(csv.starts_with("x_cm,y_cm,theta_rad,trans_cm_s,rot_rad_s,x (expected),x (label)"));
    }

    #[test]
    fn series_draws_a_panel_per_series_and_writes_the_numbers() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("s.png");
        let named = vec![
            ("up".to_string(), (0..50).map(f64::from).collect()),
            ("gap".to_string(), vec![1.0, f64::NAN, 2.0]),
        ];
        series(&path, &named).unwrap();
        let (w, h, _) = png(&path);
        assert_eq!((w, h), (200 + 20, 2 * 80 + 20));
        let csv = std::fs::read_to_string(path.with_extension("csv")).unwrap();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "up,gap");
        assert_eq!(lines[2], "1,");
        assert_eq!(lines.len(), 51);
    }
}
