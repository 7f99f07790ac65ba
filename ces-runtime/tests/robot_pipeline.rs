//! The training workflow end to end on a small program written against the HAL directly: a
//! network learns the corridor angle from sonar on a recorded run, validation decides the
//! best epoch, and the trained program runs in closed loop with a report.

use ces_runtime::learn::{self, Elem, FaInput, FaKind, Param};
use ces_runtime::robot::hal;
use ces_runtime::robot::pipeline::{run_pipeline, Pipeline};
use std::path::Path;

/// Table 3's in Rust: sonar in, a distribution over the angle out,
/// trained towards the label; it stands still, so the closed-loop run just observes.
fn corridor_angle() -> i32 {
    let net = learn::declare("net_sonar");
    learn::configure(
        net,
        FaKind::NeuroNet,
        24,
        Elem::Float,
        1,
        Elem::ProbFloat,
        &[5.0],
    )
    .unwrap();
    learn::set(net, Param::StepSize, 0.05).unwrap();
    let mut scan = [0.0f32; 24];
    loop {
        hal::get_sonar(&mut scan);
        let inputs: Vec<learn::Dual> = scan
            .iter()
            .map(|&s| learn::Dual::from(f64::from(s)))
            .collect();
        let alpha = learn::eval_prob_float(net, &FaInput::Floats(&inputs)).unwrap();
        if let Some(target) = hal::get_target("alpha_target") {
            learn::train_named("alpha", &alpha, &(target / std::f64::consts::PI)).unwrap();
        }
        hal::set_vel(0.0, 0.0);
    }
}

#[test]
fn records_trains_with_early_stopping_and_evaluates() {
    let dir = tempfile::tempdir().unwrap();
    let world = Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs/worlds/corridor.toml");
    let pipeline = Pipeline {
        world,
        seed: 3,
        frames: Some(240),
        max_epochs: 4,
        patience: 2,
        log: dir.path().join("run.mcap"),
        params: dir.path().join("params.json"),
        report: dir.path().join("report.json"),
    };
    let report = run_pipeline(corridor_angle, &pipeline).unwrap();
    assert_eq!(
        (report.training_frames, report.validation_frames),
        (120, 120)
    );
    assert!(!report.epochs.is_empty() && report.epochs.len() <= 4);
    let first = report.epochs[0].validation["alpha"];
    let best = report.epochs[report.best_epoch - 1].validation["alpha"];
    assert!(
        best <= first,
        "the best epoch is no worse than the first: {best} vs {first}"
    );
    assert!(report.epochs[0].training["alpha"] > 0.0);
    assert!(
        report.missions > 0,
        "the closed-loop run went through the missions"
    );
    assert_eq!(
        report.deliveries_correct, 0,
        "a robot that stands still delivers nothing"
    );
    let written: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&pipeline.report).unwrap()).unwrap();
    assert_eq!(written["best_epoch"], report.best_epoch);
    assert!(pipeline.params.exists(), "the best parameters are saved");
}
