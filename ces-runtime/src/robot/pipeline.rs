//! The paper's training workflow (Sections 4.1, 4.5, 4.7) for a robot program: record labelled
//! data in the world, train for epochs — each one the program run from its start over every
//! training log, the approximators' parameters carried over — with early stopping on the
//! validation logs, keep the best parameters, test the gestures on another day's data, and
//! run the trained program in closed loop with learning frozen. `CES_ROBOT=pipeline` selects
//! it; the report is JSON. docs/simulator.md describes the data sets and every figure.

use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;

use super::backend::{record, ReplayRobot, RobotError, SimRobot};
use super::log::{Frame, Log, LogWriter};
use super::sim::{Driver, RunMetrics, Simulator};
use super::world::{Gesture, Mission, World};
use super::{run_with_robot, RunEnd};
use crate::learn::{self, Credit, ErrorStats, Estimate};

/// What the workflow runs on and where it writes.
#[derive(Debug, Clone)]
pub struct Pipeline {
    pub world: PathBuf,
    /// The "day 2" world of the independent gesture test set (`None`: no test).
    pub test_world: Option<PathBuf>,
    pub seed: u64,
    /// Labelled sonar/odometry samples, split in two runs from home: training, validation.
    pub samples: usize,
    /// Labelled images, split 115 : 84 as the paper's 199 (training, validation).
    pub images: usize,
    /// Images of the independent test set.
    pub test_images: usize,
    /// Missions the closed-loop evaluation runs at least (whole runs of the world's visits).
    pub missions: usize,
    pub max_epochs: usize,
    /// Epochs without a better validation error before training stops.
    pub patience: usize,
    /// How the program's `<-` statements share the approximators while training.
    pub credit: Credit,
    /// The stem of the files written: `STEM.*.mcap` (the data sets), `STEM.params.json`
    /// (the best parameters), `STEM.report.json`.
    pub out: PathBuf,
}

/// The paper's amounts of data (Sections 4.1 and 4.5).
pub const PAPER_SAMPLES: usize = 317;
pub const PAPER_IMAGES: usize = 199;
pub const PAPER_TEST_IMAGES: usize = 138;

const LOCALIZATION_LABELS: [&str; 4] = ["alpha_target", "theta_target", "x_target", "y_target"];
const GESTURE_LABELS: [&str; 2] = ["target_left", "target_right"];

impl Pipeline {
    /// From the environment: `CES_WORLD`, `CES_TEST_WORLD` (default: `NAME_day2.toml` beside
    /// the world if it exists), `CES_SEED`, `CES_SAMPLES`, `CES_IMAGES`, `CES_TEST_IMAGES`,
    /// `CES_MISSIONS`,
    /// `CES_EPOCHS`, `CES_PATIENCE`, `CES_CREDIT` (`first` or `all`, default `first`) and
    /// `CES_OUT` (default `robot`).
    pub fn from_env() -> Result<Pipeline, RobotError> {
        let var = |name: &str| std::env::var(name).ok();
        let number = |name: &str, default: u64| -> Result<u64, RobotError> {
            match var(name) {
                None => Ok(default),
                Some(s) => s.parse().map_err(|_| {
                    RobotError::Config(format!("{name}=`{s}` is not an unsigned integer"))
                }),
            }
        };
        let world: PathBuf = var("CES_WORLD")
            .ok_or_else(|| RobotError::Config("CES_ROBOT=pipeline needs CES_WORLD".into()))?
            .into();
        let test_world = match var("CES_TEST_WORLD") {
            Some(path) => Some(PathBuf::from(path)),
            None => world
                .file_stem()
                .map(|stem| world.with_file_name(format!("{}_day2.toml", stem.to_string_lossy())))
                .filter(|p| p.exists()),
        };
        Ok(Pipeline {
            world,
            test_world,
            seed: number("CES_SEED", 0)?,
            samples: number("CES_SAMPLES", PAPER_SAMPLES as u64)? as usize,
            images: number("CES_IMAGES", PAPER_IMAGES as u64)? as usize,
            test_images: number("CES_TEST_IMAGES", 400)? as usize,
            missions: number("CES_MISSIONS", 20)? as usize,
            max_epochs: number("CES_EPOCHS", 40)? as usize,
            patience: number("CES_PATIENCE", 8)? as usize,
            credit: match var("CES_CREDIT").as_deref() {
                None | Some("first") => Credit::FirstTeacher,
                Some("all") => Credit::All,
                Some(other) => {
                    return Err(RobotError::Config(format!(
                        "CES_CREDIT=`{other}`: expected `first` or `all`"
                    )))
                }
            },
            out: var("CES_OUT").unwrap_or_else(|| "robot".into()).into(),
        })
    }

    fn file(&self, suffix: &str) -> PathBuf {
        let mut name = self.out.clone().into_os_string();
        name.push(suffix);
        name.into()
    }

    pub fn params(&self) -> PathBuf {
        self.file(".params.json")
    }

    pub fn report(&self) -> PathBuf {
        self.file(".report.json")
    }
}

/// One epoch's errors: the mean error of every trained variable on each half.
#[derive(Debug, Clone, Serialize)]
pub struct Epoch {
    pub epoch: usize,
    pub training: BTreeMap<String, f64>,
    pub validation: BTreeMap<String, f64>,
    /// What early stopping minimises: the validation means, each relative to its value in
    /// the first epoch (variables are in different units: cm² for x, rad² for alpha).
    pub validation_error: f64,
}

/// How much labelled data training used.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TrainingData {
    pub labelled_sonar_odometry_samples: usize,
    pub labelled_images: usize,
    pub training_samples: usize,
    pub validation_samples: usize,
    pub training_images: usize,
    pub validation_images: usize,
}

/// Gesture recognition on a set of images, each classified as the scheduler does (a hand is
/// up when its probability exceeds 0.5). A *positive* image shows some gesture (a hand up):
/// a false positive is an image without a gesture in which one is seen, a false negative an
/// image with a gesture in which none is seen; an image whose gesture is seen as another one
/// (left for both, ...) is neither, but is not correct either.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct GestureScore {
    pub images: usize,
    pub positives: usize,
    pub correct: usize,
    pub false_positives: usize,
    pub false_negatives: usize,
    pub accuracy: Option<f64>,
    pub false_positive_rate: Option<f64>,
    pub false_negative_rate: Option<f64>,
}

/// The program's estimates against the truth.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Tracking {
    pub frames: usize,
    /// Mean absolute error of `alpha` (the corridor angle, modulo 180°).
    pub heading_error_deg: Option<f64>,
    pub x_rmse_m: Option<f64>,
    pub y_rmse_m: Option<f64>,
    /// The largest distance between (x, y) and the true position.
    pub max_position_error_m: Option<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub world: String,
    pub test_world: Option<String>,
    pub seed: u64,
    pub training_data: TrainingData,
    pub epochs: Vec<Epoch>,
    /// The latest of `best_epochs`.
    pub best_epoch: usize,
    /// Per trained variable, the epoch whose parameters its approximators kept.
    pub best_epochs: BTreeMap<String, usize>,
    /// Approximator -> the trained variable that taught it (`CES_CREDIT=first`; empty with
    /// `all`, where every `<-` teaches every approximator its error depends on).
    pub teachers: BTreeMap<String, String>,
    /// On the validation data, with the best parameters.
    pub heading_error_deg: Option<f64>,
    pub x_rmse_m: Option<f64>,
    /// Over the whole closed-loop run.
    pub max_position_error_m: Option<f64>,
    /// On the independent test set (`test_world`).
    pub gesture_accuracy: Option<f64>,
    pub gesture_false_positive_rate: Option<f64>,
    pub gesture_false_negative_rate: Option<f64>,
    pub missions: usize,
    pub deliveries_requested: usize,
    pub deliveries_correct: usize,
    /// HORNs that delivered nothing asked for (elsewhere, or in a visit that asked for none).
    pub deliveries_wrong: usize,
    /// Missions with every letter delivered, no wrong delivery, and the visit closed.
    pub missions_perfect: usize,
    pub collisions: u32,
    pub validation: Tracking,
    pub gestures_validation: GestureScore,
    pub gestures_test: Option<GestureScore>,
    pub closed_loop: Tracking,
    /// Every closed-loop run.
    pub evaluation: Vec<RunMetrics>,
}

/// What one epoch's passes measured: each trained variable's errors and, where asked for, what
/// each `<-` estimated, pooled over the logs, so that a variable trained in more than one log
/// (a tour and a gesture session alike) is judged on all of them, not on the last one.
#[derive(Default)]
struct Measured {
    errors: BTreeMap<String, ErrorStats>,
    estimates: BTreeMap<String, Vec<Estimate>>,
}

impl Measured {
    fn absorb(&mut self, other: Measured) {
        for (name, stats) in other.errors {
            self.errors.entry(name).or_default().absorb(stats);
        }
        for (name, list) in other.estimates {
            self.estimates.entry(name).or_default().extend(list);
        }
    }

    /// Each variable's mean error.
    fn mean_errors(&self) -> BTreeMap<String, f64> {
        self.errors
            .iter()
            .filter_map(|(name, s)| Some((name.clone(), s.mean()?)))
            .collect()
    }
}

/// Runs `main` over `log` once (to its end), returning each trained variable's errors and,
/// with `estimates`, what each `<-` estimated.
fn pass(main: fn() -> i32, log: &Log, estimates: bool) -> Measured {
    learn::take_error_stats();
    learn::record_estimates(estimates);
    let (end, _) = run_with_robot(Box::new(ReplayRobot::new(log.clone())), main);
    if let RunEnd::Panicked(payload) = end {
        std::panic::resume_unwind(payload);
    }
    let estimates = learn::take_estimates();
    learn::record_estimates(false);
    Measured {
        errors: learn::take_error_stats(),
        estimates,
    }
}

/// Keeps only the labels called `names`.
fn keep_labels(frame: &mut Frame, names: &[&str]) {
    frame
        .labels
        .retain(|name, _| names.contains(&name.as_str()));
}

/// A joysticked tour of the whole corridor (Section 4.1: "joy-sticked through the corridor"):
/// from home, where the carrier asks for A and B, to A, to B and home again, so that every
/// place and both directions are seen. `samples` frames are kept, evenly spaced in the
/// robot's motion (as a localizer updates after so much travel or turning, not by the
/// clock): a frame every so many centimetres and degrees, so that waiting adds no copies of
/// one scan and turning in place is sampled as densely as driving. The odometry in between
/// is summed; only the localization labels are kept.
fn localization_run(
    world: &World,
    seed: u64,
    samples: usize,
    path: &Path,
) -> Result<Log, RobotError> {
    let mut tour = world.clone();
    tour.missions = vec![Mission {
        wait_s: 5.0,
        gesture: Gesture::Both,
        show_s: 10.0,
    }];
    let raw = path.with_extension("raw.mcap");
    record(tour.clone(), seed, &raw, None)?;
    let log = Log::read(&raw)?;
    let _ = std::fs::remove_file(&raw);
    let motion: Vec<f64> = log
        .frames
        .iter()
        .map(|f| {
            f64::from(f.odometry.transl).abs() / SAMPLE_CM
                + f64::from(f.odometry.rotation).abs() / SAMPLE_RAD
        })
        .collect();
    let per_sample = motion.iter().sum::<f64>() / samples.max(1) as f64;
    let mut frames: Vec<Frame> = Vec::with_capacity(samples);
    let (mut rotation, mut transl, mut moved) = (0.0f64, 0.0f64, per_sample);
    for (mut frame, m) in log.frames.into_iter().zip(motion) {
        rotation += f64::from(frame.odometry.rotation);
        transl += f64::from(frame.odometry.transl);
        moved += m;
        if moved < per_sample || frames.len() == samples {
            continue;
        }
        moved -= per_sample;
        frame.odometry.rotation = rotation as f32;
        frame.odometry.transl = transl as f32;
        (rotation, transl) = (0.0, 0.0);
        frame.index = frames.len() as u64;
        keep_labels(&mut frame, &LOCALIZATION_LABELS);
        frames.push(frame);
    }
    save(&tour, seed, frames, path)
}

/// What counts as one unit of motion when spacing the tour's samples: this much travel, or
/// this much turning.
const SAMPLE_CM: f64 = 25.0;
const SAMPLE_RAD: f64 = PI / 18.0;

/// A gesture session (Section 4.5): the robot stands at home, people walking by, and the
/// carrier poses for it, one picture per pose: he steps onto a mark in front of it, shows one
/// of the four gestures (in turn), the picture is taken, he steps away. He is cooperative as
/// in the paper, "so that the hands appear at roughly the same position": the mark is the
/// middle of where he stands in operation, and he raises (or hangs) his arms the same way
/// every time, up to the world's frame-to-frame arm noise, sway and half-raised arms. Every
/// pose is a visit of its own, with the world's draw of clothes and light. For every four
/// poses one picture of the scene without him is taken too, so that the recogniser also
/// learns the empty corridor the waiting robot sees most of the time. `images` frames,
/// gesture labels only.
fn gesture_session(
    world: &World,
    seed: u64,
    images: usize,
    path: &Path,
) -> Result<Log, RobotError> {
    let mut session = world.clone();
    let middle = |r: [f64; 2]| [(r[0] + r[1]) / 2.0; 2];
    let c = &mut session.carrier;
    c.distance_cm = middle(c.distance_cm);
    c.lateral_cm = middle(c.lateral_cm);
    c.height_scale = middle(c.height_scale);
    c.raised_arm_deg = middle(c.raised_arm_deg);
    c.lowered_arm_deg = middle(c.lowered_arm_deg);
    // He shows each pose for one frame and is back one frame later.
    let frame_s = session.sim.frame_s;
    session.rules.home_dwell_s = 0.0;
    session.missions = (0..images)
        .map(|i| Mission {
            wait_s: frame_s,
            gesture: Gesture::ALL[i % Gesture::ALL.len()],
            show_s: frame_s,
        })
        .collect();
    let recorded = session.labels.recorded.clone();
    // Driven by a program that never moves it: the robot stands still.
    let mut sim = Simulator::new(session.clone(), seed, Driver::Program)?;
    let mut frames = Vec::with_capacity(images);
    let (mut poses, mut empty) = (0, 0);
    while frames.len() < images {
        let present = sim.carrier_present();
        if present || empty * 4 < poses {
            let mut frame = sim.frame(0, &recorded);
            keep_labels(&mut frame, &GESTURE_LABELS);
            frame.index = frames.len() as u64;
            frames.push(frame);
            if present {
                poses += 1;
            } else {
                empty += 1;
            }
        }
        if !sim.advance() {
            break;
        }
    }
    save(&session, seed, frames, path)
}

/// Writes the frames as a log (for Foxglove and replay) and returns them.
fn save(world: &World, seed: u64, frames: Vec<Frame>, path: &Path) -> Result<Log, RobotError> {
    let mut writer = LogWriter::create(path, world, seed)?;
    for frame in &frames {
        writer.write_frame(frame)?;
    }
    writer.finish()?;
    Ok(Log {
        world: world.clone(),
        seed,
        frames,
    })
}

/// Destinations a gesture asks for (Section 4.5): left A, right B, both A then B.
fn requested(gesture: Gesture) -> &'static [&'static str] {
    match gesture {
        Gesture::None => &[],
        Gesture::Left => &["A"],
        Gesture::Right => &["B"],
        Gesture::Both => &["A", "B"],
    }
}

fn mean(values: impl Iterator<Item = f64>) -> Option<f64> {
    let (sum, n) = values.fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    (n > 0).then(|| sum / n as f64)
}

/// Heading, x and position errors from what `alpha`, `x` and `y` estimated.
pub fn tracking(estimates: &BTreeMap<String, Vec<Estimate>>) -> Tracking {
    let none = Vec::new();
    let get = |name: &str| estimates.get(name).unwrap_or(&none);
    let (alpha, x, y) = (get("alpha"), get("x"), get("y"));
    let heading_error_deg = mean(alpha.iter().map(|e| {
        let d = (e.estimate - e.target).rem_euclid(PI);
        d.min(PI - d).to_degrees()
    }));
    let rmse = |list: &[Estimate]| {
        mean(list.iter().map(|e| (e.estimate - e.target).powi(2))).map(|m| m.sqrt() / 100.0)
    };
    let max_position_error_m = x
        .iter()
        .zip(y)
        .map(|(x, y)| (x.estimate - x.target).hypot(y.estimate - y.target) / 100.0)
        .reduce(f64::max);
    Tracking {
        frames: alpha.len().max(x.len()),
        heading_error_deg,
        x_rmse_m: rmse(x),
        y_rmse_m: rmse(y),
        max_position_error_m,
    }
}

/// Scores the `gesture_left` and `gesture_right` estimates of the same images.
pub fn gesture_score(estimates: &BTreeMap<String, Vec<Estimate>>) -> GestureScore {
    let none = Vec::new();
    let left = estimates.get("gesture_left").unwrap_or(&none);
    let right = estimates.get("gesture_right").unwrap_or(&none);
    let (mut positives, mut correct, mut fp, mut fn_) = (0, 0, 0, 0);
    for (l, r) in left.iter().zip(right) {
        let shown = (l.target > 0.5, r.target > 0.5);
        let seen = (l.estimate > 0.5, r.estimate > 0.5);
        let (shown_any, seen_any) = (shown.0 || shown.1, seen.0 || seen.1);
        positives += usize::from(shown_any);
        correct += usize::from(shown == seen);
        fp += usize::from(!shown_any && seen_any);
        fn_ += usize::from(shown_any && !seen_any);
    }
    let images = left.len().min(right.len());
    let rate = |k: usize, n: usize| (n > 0).then(|| k as f64 / n as f64);
    GestureScore {
        images,
        positives,
        correct,
        false_positives: fp,
        false_negatives: fn_,
        accuracy: rate(correct, images),
        false_positive_rate: rate(fp, images - positives),
        false_negative_rate: rate(fn_, positives),
    }
}

/// Requested, correct and wrong deliveries, and missions with every letter delivered and no
/// wrong one.
pub fn deliveries(m: &RunMetrics) -> (usize, usize, usize, usize) {
    let (mut requested_n, mut correct, mut perfect) = (0, 0, 0);
    for (i, mission) in m.missions.iter().enumerate() {
        let wanted = requested(mission.gesture);
        let done = wanted
            .iter()
            .filter(|place| {
                m.deliveries
                    .iter()
                    .any(|d| d.mission == Some(i) && d.location.as_deref() == Some(**place))
            })
            .count();
        let wrong = m.deliveries.iter().any(|d| {
            d.mission == Some(i) && !wanted.iter().any(|p| d.location.as_deref() == Some(*p))
        });
        requested_n += wanted.len();
        correct += done;
        perfect += usize::from(done == wanted.len() && !wrong && mission.closed_s.is_some());
    }
    let wrong = m
        .deliveries
        .iter()
        .filter(|d| match d.mission.and_then(|i| m.missions.get(i)) {
            Some(mission) => !requested(mission.gesture)
                .iter()
                .any(|p| d.location.as_deref() == Some(*p)),
            None => true,
        })
        .count();
    (requested_n, correct, wrong, perfect)
}

fn progress(max_epochs: usize) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(max_epochs as u64), ProgressDrawTarget::stderr());
    let style = ProgressStyle::with_template("training {bar:20} epoch {pos}/{len} {msg}")
        .expect("the template is valid");
    bar.set_style(style);
    bar
}

/// Says `line` above the progress bar, or on stderr when the bar is hidden (not a terminal).
fn say(bar: &ProgressBar, line: String) {
    if bar.is_hidden() {
        eprintln!("{line}");
    } else {
        bar.println(line);
    }
}

/// The epochs, the best one and what the validation runs estimated then.
struct Training {
    teachers: BTreeMap<String, String>,
    epochs: Vec<Epoch>,
    best_epoch: usize,
    best_epochs: BTreeMap<String, usize>,
    estimates: BTreeMap<String, Vec<Estimate>>,
}

/// What early stopping judges as one: trained variables, the approximators they teach, and
/// the best epoch so far with those approximators' states (parameters and input
/// standardisation, which is still being fitted in the first epochs) and the variables'
/// estimates.
struct Stopping {
    variables: Vec<String>,
    approximators: Vec<String>,
    best: (f64, usize),
    snapshots: Vec<learn::Snapshot>,
    estimates: BTreeMap<String, Vec<Estimate>>,
}

/// The groups early stopping judges separately. Under `Credit::FirstTeacher` each trained
/// variable with the approximators it teaches (the paper trained and cross-validated each
/// stage of its program on its own); under `Credit::All`, where every error moves every
/// approximator, all of them together.
fn stopping_groups(validation: &BTreeMap<String, f64>, credit: Credit) -> Vec<Stopping> {
    let teachers = learn::teachers();
    let group = |variables: Vec<String>, approximators: Vec<String>| Stopping {
        variables,
        approximators,
        best: (f64::INFINITY, 0),
        snapshots: Vec::new(),
        estimates: BTreeMap::new(),
    };
    match credit {
        Credit::FirstTeacher => validation
            .keys()
            .map(|variable| {
                let taught = teachers
                    .iter()
                    .filter(|(_, teacher)| *teacher == variable)
                    .map(|(fa, _)| fa.clone())
                    .collect();
                group(vec![variable.clone()], taught)
            })
            .collect(),
        Credit::All => vec![group(
            validation.keys().cloned().collect(),
            learn::approximators(),
        )],
    }
}

/// Trains on the `train` logs for epochs, each followed by frozen runs over the `valid` logs,
/// until `p.patience` epochs bring no better validation error for any stopping group (see
/// [`stopping_groups`]); then every approximator gets the parameters of its group's best
/// epoch, which are saved.
fn train(
    main: fn() -> i32,
    p: &Pipeline,
    bar: &ProgressBar,
    train: &[&Log],
    valid: &[&Log],
) -> Result<Training, RobotError> {
    let mut epochs: Vec<Epoch> = Vec::new();
    let mut groups: Vec<Stopping> = Vec::new();
    learn::set_credit(p.credit);
    for epoch in 1..=p.max_epochs {
        learn::set_frozen(false);
        let mut trained = Measured::default();
        for log in train {
            trained.absorb(pass(main, log, false));
        }
        learn::set_frozen(true);
        let mut validated = Measured::default();
        for log in valid {
            validated.absorb(pass(main, log, true));
        }
        let (training, validation) = (trained.mean_errors(), validated.mean_errors());
        let estimates = validated.estimates;
        let first = epochs.first().map_or(&validation, |e| &e.validation);
        let relative = |name: &String| match (validation.get(name), first.get(name)) {
            (Some(e), Some(f)) if *f > 0.0 => e / f,
            _ => 1.0,
        };
        let validation_error = validation.keys().map(relative).sum();
        if groups.is_empty() {
            groups = stopping_groups(&validation, p.credit);
        }
        for g in &mut groups {
            let error: f64 = g.variables.iter().map(relative).sum();
            if error < g.best.0 {
                g.best = (error, epoch);
                g.snapshots = g
                    .approximators
                    .iter()
                    .filter_map(|fa| learn::snapshot(fa))
                    .collect();
                g.estimates = g
                    .variables
                    .iter()
                    .filter_map(|v| Some((v.clone(), estimates.get(v)?.clone())))
                    .collect();
            }
        }
        let errors: Vec<String> = validation
            .iter()
            .map(|(name, e)| format!("{name} {e:.4}"))
            .collect();
        bar.set_position(epoch as u64);
        bar.set_message(format!("validation {validation_error:.4}"));
        say(
            bar,
            format!(
                "epoch {epoch}: validation error {validation_error:.5} ({})",
                errors.join(", ")
            ),
        );
        epochs.push(Epoch {
            epoch,
            training,
            validation,
            validation_error,
        });
        if groups.iter().all(|g| epoch - g.best.1 >= p.patience) {
            break;
        }
    }
    let teachers = learn::teachers();
    learn::set_credit(Credit::All);
    let mut estimates = BTreeMap::new();
    let mut best_epochs = BTreeMap::new();
    for g in groups {
        for snapshot in &g.snapshots {
            learn::restore(snapshot).map_err(|e| RobotError::Config(e.to_string()))?;
        }
        for v in &g.variables {
            best_epochs.insert(v.clone(), g.best.1);
        }
        estimates.extend(g.estimates);
    }
    learn::save_params(p.params()).map_err(|e| RobotError::Config(e.to_string()))?;
    Ok(Training {
        teachers,
        epochs,
        best_epoch: best_epochs.values().copied().max().unwrap_or(0),
        best_epochs,
        estimates,
    })
}

pub fn run_pipeline(main: fn() -> i32, p: &Pipeline) -> Result<Report, RobotError> {
    let world = World::load(&p.world)?;
    let test_world = p.test_world.as_deref().map(World::load).transpose()?;
    let bar = progress(p.max_epochs);
    say(
        &bar,
        format!("recording labelled data in {} ...", p.world.display()),
    );
    let samples_train = p.samples.div_ceil(2);
    let images_train = (p.images * 115).div_ceil(199);
    let loc_train = localization_run(
        &world,
        p.seed,
        samples_train,
        &p.file(".samples-train.mcap"),
    )?;
    let loc_valid = localization_run(
        &world,
        p.seed + 1000,
        p.samples - samples_train,
        &p.file(".samples-valid.mcap"),
    )?;
    let gest_train = gesture_session(
        &world,
        p.seed + 2000,
        images_train,
        &p.file(".images-train.mcap"),
    )?;
    let gest_valid = gesture_session(
        &world,
        p.seed + 3000,
        p.images - images_train,
        &p.file(".images-valid.mcap"),
    )?;
    // Every epoch trains on both data sets, so that each approximator's input standardiser
    // (its first calls while learning) sees the images and scans the program meets in
    // operation, not only one kind.
    let training = train(
        main,
        p,
        &bar,
        &[&loc_train, &gest_train],
        &[&loc_valid, &gest_valid],
    )?;
    bar.finish_and_clear();
    learn::set_frozen(true);
    // The paper's Figures 4-8 for the validation tour, with the trained parameters.
    learn::start_trace(None);
    pass(main, &loc_valid, false);
    let figures = p.file(".figures");
    super::plot::write_figures(&figures, &learn::take_trace(), &loc_valid)
        .map_err(|e| RobotError::Config(e.to_string()))?;
    eprintln!("figures of the validation tour: {}", figures.display());
    let gestures_test = match &test_world {
        Some(w) => {
            eprintln!("testing the gestures on another day ...");
            let day2 = gesture_session(
                w,
                p.seed + 4000,
                p.test_images,
                &p.file(".images-test.mcap"),
            )?;
            Some(gesture_score(&pass(main, &day2, true).estimates))
        }
        None => None,
    };
    // As the paper's 8 runs: each run starts the program afresh at home and goes through the
    // world's visits, until at least `p.missions` missions were run.
    let runs = p.missions.div_ceil(world.missions.len().max(1)).max(1);
    let labels: Vec<String> = LOCALIZATION_LABELS.iter().map(|s| s.to_string()).collect();
    let mut evaluation = Vec::with_capacity(runs);
    let mut closed: BTreeMap<String, Vec<Estimate>> = BTreeMap::new();
    for run in 0..runs {
        eprintln!(
            "running the trained program in closed loop ({} of {runs}) ...",
            run + 1
        );
        // Learning is frozen, so the labels only let `<-` measure the program's errors.
        let robot = SimRobot::new(
            world.clone(),
            p.seed + 1 + run as u64,
            Driver::Program,
            None,
        )?
        .answering(labels.clone());
        learn::record_estimates(true);
        let (end, mut robot) = run_with_robot(Box::new(robot), main);
        for (name, list) in learn::take_estimates() {
            closed.entry(name).or_default().extend(list);
        }
        learn::record_estimates(false);
        if let RunEnd::Panicked(payload) = end {
            std::panic::resume_unwind(payload);
        }
        robot.finish()?;
        evaluation.push(robot.metrics());
    }
    let (mut deliveries_requested, mut deliveries_correct) = (0, 0);
    let (mut deliveries_wrong, mut missions_perfect) = (0, 0);
    for m in &evaluation {
        let (requested, correct, wrong, perfect) = deliveries(m);
        deliveries_requested += requested;
        deliveries_correct += correct;
        deliveries_wrong += wrong;
        missions_perfect += perfect;
    }
    let validation = tracking(&training.estimates);
    let closed_loop = tracking(&closed);
    let report = Report {
        world: p.world.display().to_string(),
        test_world: p.test_world.as_ref().map(|w| w.display().to_string()),
        seed: p.seed,
        training_data: TrainingData {
            labelled_sonar_odometry_samples: loc_train.frames.len() + loc_valid.frames.len(),
            labelled_images: gest_train.frames.len() + gest_valid.frames.len(),
            training_samples: loc_train.frames.len(),
            validation_samples: loc_valid.frames.len(),
            training_images: gest_train.frames.len(),
            validation_images: gest_valid.frames.len(),
        },
        best_epoch: training.best_epoch,
        best_epochs: training.best_epochs,
        teachers: training.teachers,
        epochs: training.epochs,
        heading_error_deg: validation.heading_error_deg,
        x_rmse_m: validation.x_rmse_m,
        max_position_error_m: closed_loop.max_position_error_m,
        gesture_accuracy: gestures_test.as_ref().and_then(|g| g.accuracy),
        gesture_false_positive_rate: gestures_test.as_ref().and_then(|g| g.false_positive_rate),
        gesture_false_negative_rate: gestures_test.as_ref().and_then(|g| g.false_negative_rate),
        missions: evaluation.iter().map(|m| m.missions.len()).sum(),
        deliveries_requested,
        deliveries_correct,
        deliveries_wrong,
        missions_perfect,
        collisions: evaluation.iter().map(|m| m.collisions).sum(),
        validation,
        gestures_validation: gesture_score(&training.estimates),
        gestures_test,
        closed_loop,
        evaluation,
    };
    write_report(&p.report(), &report)?;
    Ok(report)
}

/// A figure with its unit, or "n/a" when nothing was measured.
fn figure(value: Option<f64>, scale: f64, unit: &str) -> String {
    value.map_or("n/a".into(), |v| format!("{:.2}{unit}", v * scale))
}

impl Report {
    /// What the main command prints: the figures of the issue, and where the report is.
    pub fn summary(&self, path: &Path) -> String {
        let d = &self.training_data;
        format!(
            "trained on {} sonar/odometry samples and {} images for {} epochs (best: {})\n\
             heading error {} (validation), x RMSE {} (validation), max position error {} (closed loop)\n\
             gestures on another day: {} correct, {} false positives, {} false negatives\n\
             {} missions: {} of {} deliveries correct, {} wrong, {} missions perfect, {} collisions\n\
             report: {}\n",
            d.labelled_sonar_odometry_samples,
            d.labelled_images,
            self.epochs.len(),
            self.best_epoch,
            figure(self.heading_error_deg, 1.0, "°"),
            figure(self.x_rmse_m, 1.0, " m"),
            figure(self.max_position_error_m, 1.0, " m"),
            figure(self.gesture_accuracy, 100.0, "%"),
            figure(self.gesture_false_positive_rate, 100.0, "%"),
            figure(self.gesture_false_negative_rate, 100.0, "%"),
            self.missions,
            self.deliveries_correct,
            self.deliveries_requested,
            self.deliveries_wrong,
            self.missions_perfect,
            self.collisions,
            path.display(),
        )
    }
}

fn write_report(path: &Path, report: &Report) -> Result<(), RobotError> {
    let json = serde_json::to_string_pretty(report).expect("reports serialise");
    std::fs::write(path, json + "\n")
        .map_err(|e| RobotError::Config(format!("cannot write {}: {e}", path.display())))
}
