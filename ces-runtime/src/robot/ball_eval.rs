//! BaLL against plain Markov localization (paper Section 5, Table 4): both programs are
//! trained on the same simulated episodes (LOAD_DATA), then localize held-out episodes with
//! every approximator frozen; the report gives each one's localization error there and the
//! time it took.
//!
//! The protocol, per program, on a thread of its own (so each starts from fresh, identically
//! seeded approximators):
//!
//! 1. **Training.** LOAD_DATA gives the training episodes (the world's `dataset`, simulated
//!    with the seed); the program runs to its end (its `PASSES` passes over the data), learning
//!    on. The baseline's p is never trained (its step size is 0), so this pass only runs
//!    Markov localization, as the listing does.
//! 2. **Evaluation.** LOAD_DATA gives the held-out episodes (simulated with seed + 1) followed
//!    by the training episodes, learning frozen. The held-out episodes share one episode
//!    number, so Table 4's line 38 keeps them out of each other's map: each is localized
//!    against the training episodes alone. The run is ended once every held-out record has
//!    been through line 56 (the rest of the pass would localize training data).
//!
//! The error of a record is the distance between the belief's expected (x, y) at line 56 and
//! the record's true position; the heading error is between the belief's circular mean and
//! the true heading. Both come from the trace of `<-` ([`learn::start_trace`]).

use std::path::{Path, PathBuf};
use std::time::Instant;

use serde::Serialize;

use super::backend::{Dataset, RobotError};
use super::sim::RunMetrics;
use super::world::World;
use super::{end_of_run, run_with_robot, Odometry, Pose, Robot, RunEnd, IMAGE_LEN, SONAR_COUNT};
use crate::learn::{self, TraceEntry};

/// What to evaluate on and where to write.
#[derive(Debug, Clone)]
pub struct BallEval {
    pub world: PathBuf,
    pub seed: u64,
    /// Training episodes and frames per episode (default: the world's `dataset`).
    pub episodes: Option<u32>,
    pub frames: Option<u32>,
    /// Held-out episodes, of as many frames.
    pub held_out: u32,
    pub report: PathBuf,
    /// Where the belief pictures go (none if `None`).
    pub figures: Option<PathBuf>,
}

impl BallEval {
    /// From the environment: `CES_WORLD`, `CES_SEED` (default 0), `CES_BALL_EPISODES`,
    /// `CES_BALL_FRAMES`, `CES_BALL_HELD_OUT` (default 2), and `CES_OUT` (default `ball`: the
    /// report is `$CES_OUT.report.json`, the pictures go to `$CES_OUT.figures/`).
    pub fn from_env() -> Result<BallEval, RobotError> {
        let var = |name: &str| std::env::var(name).ok();
        let number = |name: &str| -> Result<Option<u64>, RobotError> {
            var(name)
                .map(|s| {
                    s.parse().map_err(|_| {
                        RobotError::Config(format!("{name}=`{s}` is not an unsigned integer"))
                    })
                })
                .transpose()
        };
        let small = |name: &str| -> Result<Option<u32>, RobotError> {
            number(name)?
                .map(|n| {
                    u32::try_from(n)
                        .map_err(|_| RobotError::Config(format!("{name}={n} is too large")))
                })
                .transpose()
        };
        let world = var("CES_WORLD")
            .ok_or_else(|| RobotError::Config("the BaLL evaluation needs CES_WORLD".into()))?;
        let out = var("CES_OUT").unwrap_or_else(|| "ball".into());
        Ok(BallEval {
            world: world.into(),
            seed: number("CES_SEED")?.unwrap_or(0),
            episodes: small("CES_BALL_EPISODES")?,
            frames: small("CES_BALL_FRAMES")?,
            held_out: small("CES_BALL_HELD_OUT")?.unwrap_or(8),
            report: PathBuf::from(format!("{out}.report.json")),
            figures: Some(PathBuf::from(format!("{out}.figures"))),
        })
    }
}

/// One program's results.
#[derive(Debug, Clone, Serialize)]
pub struct MethodReport {
    /// Localization error over the held-out records (cm): mean and 95th percentile.
    pub mean_error_cm: f64,
    pub p95_error_cm: f64,
    /// The same over the first 10 records of each held-out episode: how fast it localizes.
    pub early_mean_error_cm: f64,
    pub mean_heading_error_deg: f64,
    /// Records localized in the evaluation (the held-out ones).
    pub evaluated_records: usize,
    /// Passes over the training data (line 56 runs per record).
    pub training_passes: f64,
    /// Wall-clock seconds of the training run and of the evaluation run, and per record.
    pub training_s: f64,
    pub evaluation_s: f64,
    pub training_ms_per_record: f64,
    pub evaluation_ms_per_record: f64,
    /// The runtime fault or panic that ended a run early, if any.
    pub fault: Option<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct BallReport {
    pub world: String,
    pub seed: u64,
    pub training_episodes: u32,
    pub training_records: usize,
    pub held_out_episodes: u32,
    pub held_out_records: usize,
    pub ball: MethodReport,
    pub baseline: MethodReport,
    /// BaLL's mean and 95th-percentile errors both below the baseline's, neither run faulted.
    pub ball_better: bool,
}

/// LOAD_DATA's data set and nothing else: a program that reads a sensor ends its run.
pub struct DatasetRobot(pub Dataset);

impl Robot for DatasetRobot {
    fn get_sonar(&mut self, _scan: &mut [f32; SONAR_COUNT]) {
        end_of_run()
    }
    fn get_odom(&mut self) -> Odometry {
        end_of_run()
    }
    fn get_image(&mut self, _image: &mut [f32; IMAGE_LEN]) {
        end_of_run()
    }
    fn set_vel(&mut self, _trans: f64, _rot: f64) {}
    fn horn(&mut self) {}
    fn get_button(&mut self) -> bool {
        end_of_run()
    }
    fn load_data(&mut self) -> Dataset {
        self.0.clone()
    }
    fn metrics(&self) -> RunMetrics {
        RunMetrics {
            time_s: 0.0,
            frames: 0,
            pose: Pose::default(),
            distance_cm: 0.0,
            collisions: 0,
            deliveries: Vec::new(),
            missions: Vec::new(),
        }
    }
}

/// The data sets of the protocol: training, and evaluation (held-out records first).
fn datasets(world: &World, cfg: &BallEval) -> (Dataset, Dataset, u32) {
    let mut world = world.clone();
    if let Some(e) = cfg.episodes {
        world.dataset.episodes = e;
    }
    if let Some(f) = cfg.frames {
        world.dataset.frames = f;
    }
    let training_episodes = world.dataset.episodes;
    let train = Dataset::generate(&world, cfg.seed);
    world.dataset.episodes = cfg.held_out;
    let mut held_out = Dataset::generate(&world, cfg.seed.wrapping_add(1));
    // One episode number for all: line 38 then keeps them out of each other's map.
    let shared = train
        .records
        .iter()
        .map(|r| r.episode_num)
        .max()
        .unwrap_or(0)
        + 1;
    for r in &mut held_out.records {
        r.episode_num = shared;
    }
    let mut evaluation = held_out;
    evaluation.records.extend(train.records.iter().cloned());
    (train, evaluation, training_episodes)
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "the program panicked".into())
}

/// What one program did: its report and the trace of its held-out records.
fn run_method(
    main: fn() -> i32,
    train: Dataset,
    evaluation: Dataset,
    held_out: usize,
    seed: u64,
) -> (MethodReport, Vec<TraceEntry>) {
    learn::set_seed(seed);
    learn::set_frozen(false);
    learn::take_error_stats();
    let records = train.records.len();
    let start = Instant::now();
    let (end, _) = run_with_robot(Box::new(DatasetRobot(train)), main);
    let training_s = start.elapsed().as_secs_f64();
    let steps = learn::take_error_stats()
        .values()
        .map(|s| s.count)
        .max()
        .unwrap_or(0);
    let mut fault = match end {
        RunEnd::Panicked(p) => Some(panic_message(p.as_ref())),
        _ => None,
    };
    let mut trace = Vec::new();
    let mut evaluation_s = 0.0;
    if fault.is_none() {
        learn::set_frozen(true);
        let mut seen = 0;
        learn::start_trace(Some(Box::new(move |entry| {
            if is_pose_belief(entry) {
                seen += 1;
            }
            if seen >= held_out {
                end_of_run()
            }
        })));
        let start = Instant::now();
        let (end, _) = run_with_robot(Box::new(DatasetRobot(evaluation.clone())), main);
        evaluation_s = start.elapsed().as_secs_f64();
        trace = learn::take_trace();
        trace.retain(is_pose_belief);
        if let RunEnd::Panicked(p) = end {
            fault = Some(panic_message(p.as_ref()));
        }
    }
    let report = score(
        &trace,
        &evaluation,
        held_out,
        steps,
        records,
        (training_s, evaluation_s),
        fault,
    );
    (report, trace)
}

/// Whether a trace entry is the belief over (x, y, θ) that Table 4's line 56 trains: a
/// variant of the program may train other variables too, whose entries are not records.
fn is_pose_belief(entry: &TraceEntry) -> bool {
    entry.marginals.len() == 3
}

/// The circular mean of a heading distribution.
fn circular_mean(pairs: &[(f64, f64)]) -> f64 {
    let (s, c) = pairs.iter().fold((0.0, 0.0), |(s, c), (v, m)| {
        (s + m * v.sin(), c + m * v.cos())
    });
    s.atan2(c)
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    // Nearest rank.
    let rank = ((p * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    sorted[rank - 1]
}

fn mean(values: &[f64]) -> f64 {
    values.iter().sum::<f64>() / values.len() as f64
}

fn score(
    trace: &[TraceEntry],
    evaluation: &Dataset,
    held_out: usize,
    steps: u64,
    records: usize,
    (training_s, evaluation_s): (f64, f64),
    fault: Option<String>,
) -> MethodReport {
    let mut errors = Vec::new();
    let mut early = Vec::new();
    let mut heading = Vec::new();
    let mut since_start = 0;
    for (entry, record) in trace.iter().zip(&evaluation.records).take(held_out) {
        if record.new_episode_flag != 0 {
            since_start = 0;
        }
        let [x, y, theta] = match entry.marginals.as_slice() {
            [x, y, theta] => [x, y, theta],
            _ => continue,
        };
        let e = (super::plot::expectation(x) - f64::from(record.target.x))
            .hypot(super::plot::expectation(y) - f64::from(record.target.y));
        if !e.is_finite() {
            continue;
        }
        errors.push(e);
        if since_start < 10 {
            early.push(e);
        }
        since_start += 1;
        let d = circular_mean(theta) - f64::from(record.target.theta);
        heading.push(d.sin().atan2(d.cos()).abs().to_degrees());
    }
    let evaluated = errors.len();
    let m = mean(&errors);
    errors.sort_by(f64::total_cmp);
    let per = |s: f64, n: usize| {
        if n == 0 {
            f64::NAN
        } else {
            1000.0 * s / n as f64
        }
    };
    MethodReport {
        mean_error_cm: m,
        p95_error_cm: percentile(&errors, 0.95),
        early_mean_error_cm: mean(&early),
        mean_heading_error_deg: mean(&heading),
        evaluated_records: evaluated,
        training_passes: if records == 0 {
            0.0
        } else {
            steps as f64 / records as f64
        },
        training_s,
        evaluation_s,
        training_ms_per_record: per(training_s, steps as usize),
        evaluation_ms_per_record: per(evaluation_s, evaluated),
        fault,
    }
}

/// Non-finite figures (nothing evaluated) become JSON nulls rather than invalid JSON.
fn finite(report: &MethodReport) -> serde_json::Value {
    let mut v = serde_json::to_value(report).expect("reports serialise");
    if let Some(map) = v.as_object_mut() {
        for value in map.values_mut() {
            if value.as_f64().is_some_and(|f| !f.is_finite()) {
                *value = serde_json::Value::Null;
            }
        }
    }
    v
}

/// Runs the protocol for BaLL (`ball`, programs/ball.ces) and the baseline (`baseline`,
/// programs/markov_localization.ces), writes the report (and the pictures), and returns it.
pub fn evaluate(
    ball: fn() -> i32,
    baseline: fn() -> i32,
    cfg: &BallEval,
) -> Result<BallReport, RobotError> {
    let world = World::load(&cfg.world)?;
    let (train, evaluation, training_episodes) = datasets(&world, cfg);
    let held_out = evaluation.records.len() - train.records.len();
    // A thread each: approximators and the robot are per thread, so both start alike, and
    // the two run side by side.
    let mut runs = Vec::new();
    for main in [ball, baseline] {
        let (train, evaluation, seed) = (train.clone(), evaluation.clone(), cfg.seed);
        runs.push(
            std::thread::Builder::new()
                .stack_size(64 << 20)
                .spawn(move || run_method(main, train, evaluation, held_out, seed))
                .map_err(|e| RobotError::Config(format!("cannot start a thread: {e}")))?,
        );
    }
    let mut results = Vec::new();
    for run in runs {
        results.push(
            run.join()
                .map_err(|p| RobotError::Config(panic_message(p.as_ref())))?,
        );
    }
    let (baseline, baseline_trace) = results.pop().expect("two runs");
    let (ball, ball_trace) = results.pop().expect("two runs");
    let ball_better = ball.fault.is_none()
        && baseline.fault.is_none()
        && ball.mean_error_cm < baseline.mean_error_cm
        && ball.p95_error_cm < baseline.p95_error_cm;
    let report = BallReport {
        world: cfg.world.display().to_string(),
        seed: cfg.seed,
        training_episodes,
        training_records: train.records.len(),
        held_out_episodes: cfg.held_out,
        held_out_records: held_out,
        ball,
        baseline,
        ball_better,
    };
    let mut json = serde_json::to_value(&report).expect("reports serialise");
    json["ball"] = finite(&report.ball);
    json["baseline"] = finite(&report.baseline);
    let text = serde_json::to_string_pretty(&json).expect("reports serialise") + "\n";
    std::fs::write(&cfg.report, text)
        .map_err(|e| RobotError::Config(format!("cannot write {}: {e}", cfg.report.display())))?;
    if let Some(dir) = &cfg.figures {
        write_beliefs(
            dir,
            &evaluation,
            held_out,
            &[("ball", &ball_trace), ("baseline", &baseline_trace)],
        )?;
    }
    Ok(report)
}

/// `NAME_belief_x.png` and `NAME_belief_y.png`: each program's belief over the held-out
/// records (Figures 4-6), the true position as the line.
fn write_beliefs(
    dir: &Path,
    evaluation: &Dataset,
    held_out: usize,
    traces: &[(&str, &[TraceEntry])],
) -> Result<(), RobotError> {
    std::fs::create_dir_all(dir)
        .map_err(|e| RobotError::Config(format!("cannot create {}: {e}", dir.display())))?;
    for (name, trace) in traces {
        for (d, axis) in ["x", "y"].iter().enumerate() {
            let columns: Vec<Vec<(f64, f64)>> = trace
                .iter()
                .take(held_out)
                .map(|e| e.marginals.get(d).cloned().unwrap_or_default())
                .collect();
            if columns.is_empty() {
                continue;
            }
            let labels: Vec<Option<f64>> = evaluation.records[..columns.len()]
                .iter()
                .map(|r| Some(f64::from(if d == 0 { r.target.x } else { r.target.y })))
                .collect();
            let path = dir.join(format!("{name}_belief_{axis}.png"));
            super::plot::belief_over_time(&path, &columns, &labels)
                .map_err(|e| RobotError::Config(e.to_string()))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_are_nearest_rank() {
        let v: Vec<f64> = (1..=20).map(f64::from).collect();
        assert_eq!(percentile(&v, 0.95), 19.0);
        assert_eq!(percentile(&v, 1.0), 20.0);
        assert_eq!(percentile(&[3.0], 0.95), 3.0);
        assert!(percentile(&[], 0.95).is_nan());
    }

    #[test]
    fn headings_wrap_around() {
        let d = circular_mean(&[(0.1, 0.5), (std::f64::consts::TAU - 0.1, 0.5)]);
        assert!(d.abs() < 1e-12);
    }

    #[test]
    fn held_out_episodes_come_first_under_one_episode_number() {
        let world = World::load(Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../programs/worlds/corridor.toml"
        )))
        .unwrap();
        let cfg = BallEval {
            world: PathBuf::new(),
            seed: 3,
            episodes: Some(2),
            frames: Some(4),
            held_out: 2,
            report: PathBuf::new(),
            figures: None,
        };
        let (train, evaluation, episodes) = datasets(&world, &cfg);
        assert_eq!(
            (episodes, train.records.len(), evaluation.records.len()),
            (2, 8, 16)
        );
        let held: Vec<_> = evaluation.records[..8].iter().collect();
        assert!(held.iter().all(|r| r.episode_num == 2));
        assert_eq!(held.iter().filter(|r| r.new_episode_flag == 1).count(), 2);
        assert_eq!(evaluation.records[8..], train.records[..]);
        assert_ne!(held[0].target, train.records[0].target, "another seed");
    }

    /// Scoring: the belief's expected position against the record's.
    #[test]
    fn errors_are_distances_of_the_expected_position() {
        let world = World::load(Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../programs/worlds/corridor.toml"
        )))
        .unwrap();
        let mut data = Dataset::generate(
            &{
                let mut w = world;
                w.dataset.episodes = 1;
                w.dataset.frames = 2;
                w
            },
            0,
        );
        data.records[0].target = super::super::PoseTarget {
            x: 0.0,
            y: 0.0,
            theta: 0.0,
        };
        data.records[1].target = super::super::PoseTarget {
            x: 0.0,
            y: 0.0,
            theta: 0.0,
        };
        let entry = |x: f64, y: f64| TraceEntry {
            name: "pose".into(),
            marginals: vec![
                vec![(x, 1.0)],
                vec![(y - 1.0, 0.5), (y + 1.0, 0.5)],
                vec![(0.0, 1.0)],
            ],
            target: vec![0.0; 3],
        };
        let mut trace = vec![
            entry(3.0, 4.0),
            TraceEntry {
                name: "other".into(),
                marginals: vec![vec![(1.0, 1.0)]],
                target: vec![1.0],
            },
            entry(6.0, 8.0),
        ];
        trace.retain(is_pose_belief);
        let r = score(&trace, &data, 2, 4, 2, (1.0, 0.5), None);
        assert_eq!(r.evaluated_records, 2);
        assert!((r.mean_error_cm - 7.5).abs() < 1e-9);
        assert!((r.p95_error_cm - 10.0).abs() < 1e-9);
        assert_eq!(r.training_passes, 2.0);
        assert!((r.training_ms_per_record - 250.0).abs() < 1e-9);
        assert_eq!(r.mean_heading_error_deg, 0.0);
    }
}
