//! The training workflow end to end on a small program written against the HAL directly: a
//! network learns the corridor angle from sonar on recorded runs, validation decides the
//! best epoch, and the trained program runs in closed loop with a report; the report's
//! figures are computed from what the program estimated, and the same seed gives the same
//! report.

use ces_runtime::learn::{self, Credit, Elem, Estimate, FaInput, FaKind, Param};
use ces_runtime::robot::pipeline::{
    deliveries, gesture_score, run_pipeline, tracking, Pipeline, Report,
};
use ces_runtime::robot::{hal, Delivery, Gesture, Log, MissionRecord, Pose, RunMetrics, World};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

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
        let alpha = learn::eval_prob_float(net, &FaInput::Floats(&inputs))
            .unwrap()
            .mul(&ces_runtime::prob::ProbFloat::dirac(std::f64::consts::PI))
            .unwrap();
        if let Some(target) = hal::get_target("alpha_target") {
            learn::train_named("alpha", &alpha, &target).unwrap();
        }
        hal::set_vel(0.0, 0.0);
    }
}

fn worlds() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs/worlds")
}

fn small(dir: &Path, seed: u64) -> Pipeline {
    Pipeline {
        world: worlds().join("corridor.toml"),
        test_world: Some(worlds().join("corridor_day2.toml")),
        seed,
        samples: 60,
        images: 20,
        test_images: 12,
        missions: 8,
        max_epochs: 3,
        patience: 2,
        credit: Credit::FirstTeacher,
        out: dir.join("robot"),
    }
}

/// Each run on its own thread: approximators are thread-local, so every run starts afresh.
fn run(p: Pipeline) -> Report {
    std::thread::spawn(move || run_pipeline(corridor_angle, &p).unwrap())
        .join()
        .unwrap()
}

#[test]
fn records_trains_with_early_stopping_and_evaluates() {
    let dir = tempfile::tempdir().unwrap();
    let pipeline = small(dir.path(), 3);
    let report = run(pipeline.clone());
    let data = &report.training_data;
    assert_eq!((data.training_samples, data.validation_samples), (30, 30));
    assert_eq!(data.labelled_sonar_odometry_samples, 60);
    // 20 images split as the paper's 115 : 84.
    assert_eq!((data.training_images, data.validation_images), (12, 8));
    assert!(!report.epochs.is_empty() && report.epochs.len() <= 3);
    let first = report.epochs[0].validation["alpha"];
    let best = report.epochs[report.best_epoch - 1].validation["alpha"];
    assert!(
        best <= first,
        "the best epoch is no worse than the first: {best} vs {first}"
    );
    // Computed from the validation run's 30 estimates of alpha; the program has no x, y or
    // gestures.
    assert_eq!(report.validation.frames, 30);
    let heading = report.heading_error_deg.unwrap();
    assert!((0.0..=90.0).contains(&heading), "{heading}");
    assert_eq!(report.x_rmse_m, None);
    assert_eq!(report.gestures_test.as_ref().unwrap().images, 0);
    assert_eq!(report.gesture_accuracy, None);
    assert!(report.closed_loop.frames > 0 && report.closed_loop.heading_error_deg.is_some());
    // Two runs of the world's four visits make the 8 missions asked for.
    let world = World::load(&pipeline.world).unwrap();
    assert_eq!(world.missions.len(), 4);
    assert_eq!(report.evaluation.len(), 2);
    let letters = |g: Gesture| usize::from(g.left()) + usize::from(g.right());
    let per_run = |f: &dyn Fn(Gesture) -> usize| -> usize {
        world.missions.iter().map(|m| f(m.gesture)).sum()
    };
    assert_eq!(report.missions, 8);
    assert_eq!(report.deliveries_requested, 2 * per_run(&letters));
    assert_eq!(
        (report.deliveries_correct, report.deliveries_wrong),
        (0, 0),
        "a robot that stands still delivers nothing"
    );
    assert_eq!(
        report.missions_perfect,
        2 * per_run(&|g| usize::from(letters(g) == 0)),
        "only the visits asking for nothing"
    );
    let written: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(pipeline.report()).unwrap()).unwrap();
    assert_eq!(written["best_epoch"], report.best_epoch);
    assert_eq!(written["training_data"]["labelled_images"], 20);
    assert!(pipeline.params().exists(), "the best parameters are saved");
    // The localization tour: a frame per so much motion (none while the robot waits), the
    // whole tour home -> A -> B -> home, and the operator weaving across the corridor.
    let tour = Log::read(&dir.path().join("robot.samples-train.mcap")).unwrap();
    assert_eq!(tour.frames.len(), 30);
    for f in &tour.frames[1..] {
        let o = f.odometry;
        assert!(
            o.transl != 0.0 || o.rotation != 0.0,
            "frame {} did not move",
            f.index
        );
    }
    let ys: Vec<f64> = tour.frames.iter().map(|f| f.truth.y).collect();
    let top = ys.iter().copied().fold(f64::MIN, f64::max);
    assert!(top > world.locations.b.y_cm - 150.0, "reached B: {top}");
    let last = *ys.last().unwrap();
    assert!(
        last < world.locations.home.y_cm + 400.0,
        "back home: {last}"
    );
    let xs = tour.frames.iter().map(|f| f.truth.x);
    let (lo, hi) = xs.fold((f64::MAX, f64::MIN), |(lo, hi), x| (lo.min(x), hi.max(x)));
    assert!(
        hi - lo > world.joystick.weave_cm,
        "weaving across the corridor: x in [{lo}, {hi}]"
    );
}

#[test]
fn the_same_seed_gives_the_same_report() {
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let mut p = small(a.path(), 11);
    p.max_epochs = 2;
    let mut q = p.clone();
    q.out = b.path().join("robot");
    let json = |r: &Report| serde_json::to_value(r).unwrap();
    assert_eq!(json(&run(p)), json(&run(q)));
}

fn estimates(pairs: &[(f64, f64)]) -> Vec<Estimate> {
    pairs
        .iter()
        .map(|&(estimate, target)| Estimate { estimate, target })
        .collect()
}

#[test]
fn tracking_figures_by_hand() {
    let mut e = BTreeMap::new();
    // 10° off, then 3.1 rad against 0.05 rad: 0.0916 rad apart across the wrap at 180°.
    e.insert(
        "alpha".to_string(),
        estimates(&[(1.0, 1.0 + 10f64.to_radians()), (3.1, 0.05)]),
    );
    e.insert("x".to_string(), estimates(&[(100.0, 130.0), (120.0, 80.0)]));
    e.insert(
        "y".to_string(),
        estimates(&[(500.0, 540.0), (900.0, 900.0)]),
    );
    let t = tracking(&e);
    let wrapped = (std::f64::consts::PI - 3.1 + 0.05).to_degrees();
    assert!((t.heading_error_deg.unwrap() - (10.0 + wrapped) / 2.0).abs() < 1e-9);
    // x errors 30 and 40 cm: RMSE sqrt((900 + 1600) / 2) cm.
    assert!((t.x_rmse_m.unwrap() - (1250f64).sqrt() / 100.0).abs() < 1e-12);
    // Position errors hypot(30, 40) = 50 cm and 40 cm.
    assert!((t.max_position_error_m.unwrap() - 0.5).abs() < 1e-12);
    assert_eq!(tracking(&BTreeMap::new()).heading_error_deg, None);
}

#[test]
fn gesture_rates_by_hand() {
    let mut e = BTreeMap::new();
    // Shown: none, none, left, both, right; seen: none, left (false positive), left,
    // left only (wrong, not a false negative), none (false negative).
    e.insert(
        "gesture_left".to_string(),
        estimates(&[(0.1, 0.0), (0.9, 0.0), (0.8, 1.0), (0.7, 1.0), (0.2, 0.0)]),
    );
    e.insert(
        "gesture_right".to_string(),
        estimates(&[(0.2, 0.0), (0.1, 0.0), (0.3, 0.0), (0.4, 1.0), (0.3, 1.0)]),
    );
    let g = gesture_score(&e);
    assert_eq!((g.images, g.positives, g.correct), (5, 3, 2));
    assert_eq!((g.false_positives, g.false_negatives), (1, 1));
    assert_eq!(g.accuracy, Some(0.4));
    assert_eq!(g.false_positive_rate, Some(0.5));
    assert_eq!(g.false_negative_rate, Some(1.0 / 3.0));
}

#[test]
fn deliveries_by_hand() {
    let horn = |mission: Option<usize>, location: Option<&str>| Delivery {
        time_s: 0.0,
        pose: Pose::default(),
        location: location.map(str::to_string),
        mission,
    };
    let visit = |gesture| MissionRecord {
        gesture,
        arrived_s: Some(0.0),
        closed_s: Some(1.0),
    };
    let m = RunMetrics {
        time_s: 0.0,
        frames: 1,
        pose: Pose::default(),
        distance_cm: 0.0,
        collisions: 0,
        // Both delivered; right: B missed and a horn at A; none: nothing asked, a stray horn.
        deliveries: vec![
            horn(Some(0), Some("A")),
            horn(Some(0), Some("B")),
            horn(Some(1), Some("A")),
            horn(None, None),
        ],
        missions: vec![
            visit(Gesture::Both),
            visit(Gesture::Right),
            visit(Gesture::None),
        ],
    };
    assert_eq!(deliveries(&m), (3, 2, 2, 2));
}
