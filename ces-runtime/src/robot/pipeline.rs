//! The paper's training workflow (Sections 4.1, 4.7) for a robot program: record a run in
//! the world (the joystick drives, sensors and labels are logged), split it into training
//! and validation halves, train for epochs — each one the program run from its start over
//! the training half, the approximators' parameters carried over — with early stopping on
//! the validation error, keep the best parameters, and finally run the trained program in
//! closed loop with learning frozen. `CES_ROBOT=pipeline` selects it; the report is JSON.

use std::path::{Path, PathBuf};

use serde::Serialize;

use super::backend::{record, ReplayRobot, RobotError, SimRobot};
use super::log::Log;
use super::sim::{Driver, RunMetrics};
use super::world::{Gesture, World};
use super::{run_with_robot, RunEnd};
use crate::learn;

/// What the workflow runs on and where it writes.
#[derive(Debug, Clone)]
pub struct Pipeline {
    pub world: PathBuf,
    pub seed: u64,
    /// Frames recorded for training and validation (`None`: the whole mission list).
    pub frames: Option<u64>,
    pub max_epochs: usize,
    /// Epochs without a better validation error before training stops.
    pub patience: usize,
    /// The recorded log, the best parameters and the report.
    pub log: PathBuf,
    pub params: PathBuf,
    pub report: PathBuf,
}

impl Pipeline {
    /// From the environment: `CES_WORLD`, `CES_SEED`, `CES_FRAMES`, `CES_EPOCHS`,
    /// `CES_PATIENCE`, and `CES_OUT` (the stem of the files written; default `robot`).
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
        let world = var("CES_WORLD")
            .ok_or_else(|| RobotError::Config("CES_ROBOT=pipeline needs CES_WORLD".into()))?;
        let out = var("CES_OUT").unwrap_or_else(|| "robot".into());
        Ok(Pipeline {
            world: world.into(),
            seed: number("CES_SEED", 0)?,
            frames: var("CES_FRAMES")
                .map(|_| number("CES_FRAMES", 0))
                .transpose()?,
            max_epochs: number("CES_EPOCHS", 20)? as usize,
            patience: number("CES_PATIENCE", 3)? as usize,
            log: PathBuf::from(format!("{out}.train.mcap")),
            params: PathBuf::from(format!("{out}.params.json")),
            report: PathBuf::from(format!("{out}.report.json")),
        })
    }
}

/// One epoch's errors: the mean error of every trained variable on each half.
#[derive(Debug, Clone, Serialize)]
pub struct Epoch {
    pub epoch: usize,
    pub training: std::collections::BTreeMap<String, f64>,
    pub validation: std::collections::BTreeMap<String, f64>,
    /// What early stopping minimises: the validation means, each relative to its value in
    /// the first epoch (variables are in different units: cm² for x, rad² for alpha).
    pub validation_error: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub world: String,
    pub seed: u64,
    pub training_frames: usize,
    pub validation_frames: usize,
    pub epochs: Vec<Epoch>,
    pub best_epoch: usize,
    pub missions: usize,
    pub deliveries_requested: usize,
    pub deliveries_correct: usize,
    pub collisions: u32,
    pub evaluation: RunMetrics,
}

/// Runs `main` over `log` once (to its end), returning each trained variable's mean error.
fn pass(main: fn() -> i32, log: Log) -> std::collections::BTreeMap<String, f64> {
    learn::take_error_stats();
    let (end, _) = run_with_robot(Box::new(ReplayRobot::new(log)), main);
    if let RunEnd::Panicked(payload) = end {
        std::panic::resume_unwind(payload);
    }
    learn::take_error_stats()
        .into_iter()
        .filter_map(|(name, s)| Some((name, s.mean()?)))
        .collect()
}

fn halves(log: &Log) -> (Log, Log) {
    let middle = log.frames.len() / 2;
    let part = |frames: &[_]| Log {
        world: log.world.clone(),
        seed: log.seed,
        frames: frames.to_vec(),
    };
    (part(&log.frames[..middle]), part(&log.frames[middle..]))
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

pub fn run_pipeline(main: fn() -> i32, p: &Pipeline) -> Result<Report, RobotError> {
    let world = World::load(&p.world)?;
    eprintln!("recording a joysticked run in {} ...", p.world.display());
    record(world.clone(), p.seed, &p.log, p.frames)?;
    let (train, validate) = halves(&Log::read(&p.log)?);
    let mut epochs: Vec<Epoch> = Vec::new();
    let mut best = (f64::INFINITY, 0);
    for epoch in 1..=p.max_epochs {
        learn::set_frozen(false);
        let training = pass(main, train.clone());
        learn::set_frozen(true);
        let validation = pass(main, validate.clone());
        let first = epochs.first().map_or(&validation, |e| &e.validation);
        let validation_error = validation
            .iter()
            .map(|(name, e)| match first.get(name) {
                Some(f) if *f > 0.0 => e / f,
                _ => 1.0,
            })
            .sum();
        eprintln!("epoch {epoch}: validation error {validation_error:.5}");
        if validation_error < best.0 {
            best = (validation_error, epoch);
            learn::save_params(&p.params).map_err(|e| RobotError::Config(e.to_string()))?;
        }
        epochs.push(Epoch {
            epoch,
            training,
            validation,
            validation_error,
        });
        if epoch - best.1 >= p.patience {
            break;
        }
    }
    learn::load_params(&p.params).map_err(|e| RobotError::Config(e.to_string()))?;
    learn::set_frozen(true);
    eprintln!("running the trained program in closed loop ...");
    let robot = SimRobot::new(world, p.seed + 1, Driver::Program, None)?;
    let (_, mut robot) = run_with_robot(Box::new(robot), main);
    robot.finish()?;
    let evaluation = robot.metrics();
    let mut deliveries_requested = 0;
    let mut deliveries_correct = 0;
    for (i, mission) in evaluation.missions.iter().enumerate() {
        for place in requested(mission.gesture) {
            deliveries_requested += 1;
            let delivered = evaluation
                .deliveries
                .iter()
                .any(|d| d.mission == Some(i) && d.location.as_deref() == Some(place));
            deliveries_correct += usize::from(delivered);
        }
    }
    let report = Report {
        world: p.world.display().to_string(),
        seed: p.seed,
        training_frames: train.frames.len(),
        validation_frames: validate.frames.len(),
        epochs,
        best_epoch: best.1,
        missions: evaluation.missions.len(),
        deliveries_requested,
        deliveries_correct,
        collisions: evaluation.collisions,
        evaluation,
    };
    write_report(&p.report, &report)?;
    Ok(report)
}

fn write_report(path: &Path, report: &Report) -> Result<(), RobotError> {
    let json = serde_json::to_string_pretty(report).expect("reports serialise");
    std::fs::write(path, json + "\n")
        .map_err(|e| RobotError::Config(format!("cannot write {}: {e}", path.display())))
}
