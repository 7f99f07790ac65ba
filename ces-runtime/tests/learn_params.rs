//! Configuration, control parameters, errors, seeding, and saving and loading parameters.

use std::fs;

use ces_runtime::learn::*;
use ces_runtime::prob::ProbFloat;

fn consts(xs: &[f64]) -> Vec<Dual> {
    xs.iter().copied().map(Dual::constant).collect()
}

fn net(name: &str) -> FaId {
    let fa = declare(name);
    configure(fa, FaKind::NeuroNet, 2, Elem::Float, 1, Elem::Float, &[3.0]).unwrap();
    fa
}

/// Trains `fa` a little so its parameters and standardiser are not the initial ones.
fn exercise(fa: FaId) {
    for k in 0..20 {
        let x = consts(&[k as f64, 100.0 - 3.0 * k as f64]);
        let y = eval_floats(fa, &FaInput::Floats(&x)).unwrap();
        train_to(&y[0], &0.7).unwrap();
    }
}

#[test]
fn parameter_counts_and_table_1_defaults() {
    let count = |kind, extra: &[f64]| {
        let fa = declare(&format!("{kind:?}{extra:?}"));
        configure(fa, kind, 24, Elem::Float, 1, Elem::Float, extra).unwrap();
        params(fa).unwrap().len()
    };
    assert_eq!(count(FaKind::NeuroNet, &[]), 5 * 25 + 6);
    assert_eq!(count(FaKind::NeuroNet, &[10.0]), 10 * 25 + 11);
    assert_eq!(count(FaKind::RadialBasis, &[]), 10 * 25 + 11);
    assert_eq!(count(FaKind::Polynomial, &[]), 325);
    assert_eq!(count(FaKind::Linear, &[]), 25);
    // A probabilistic output is one more input and a single score.
    let fa = declare("p");
    configure(
        fa,
        FaKind::NeuroNet,
        24,
        Elem::Float,
        1,
        Elem::ProbFloat,
        &[],
    )
    .unwrap();
    assert_eq!(params(fa).unwrap().len(), 5 * 26 + 6);

    // Table 1 ranges.
    assert!(set(fa, Param::StepSize, -1.0).is_err());
    assert!(set(fa, Param::Momentum, 1.0).is_err());
    assert!(set(fa, Param::StepSize, f64::NAN).is_err());
    set(fa, Param::MaxGradient, 2.0).unwrap();
    assert!(set(fa, Param::MinGradient, 3.0).is_err());
    set(fa, Param::MinGradient, 1.0).unwrap();
    let e = set(fa, Param::Momentum, 2.0).unwrap_err();
    assert_eq!(e.to_string(), "faset momentum: value 2 is out of range");
}

#[test]
fn initial_parameters_respect_the_range_and_the_seed() {
    let a = net("a");
    let p = params(a).unwrap();
    // Hidden units have fan-in 3 (two inputs and a bias), the output 4.
    assert!(p[..9].iter().all(|w| w.abs() <= 1.0 / 3f64.sqrt()));
    assert!(p[9..].iter().all(|w| w.abs() <= 0.5));
    let b = declare("b");
    set(b, Param::ParamsInitRange, 0.1).unwrap();
    configure(b, FaKind::NeuroNet, 2, Elem::Float, 1, Elem::Float, &[3.0]).unwrap();
    assert!(params(b)
        .unwrap()
        .iter()
        .all(|w| w.abs() <= 0.1 / 3f64.sqrt()));

    // The same seed and name give the same start in a fresh thread; another seed does not.
    let again = |seed: u64, name: &'static str| {
        std::thread::spawn(move || {
            set_seed(seed);
            params(net(name)).unwrap()
        })
        .join()
        .unwrap()
    };
    assert_eq!(again(0, "a"), p);
    assert_ne!(again(1, "a"), p);
    assert_ne!(again(0, "other"), p);
}

#[test]
fn misuse_is_reported_clearly() {
    let fa = declare("mynet");
    let x = consts(&[1.0, 2.0]);
    let e = eval_floats(fa, &FaInput::Floats(&x)).unwrap_err();
    assert_eq!(
        e.to_string(),
        "function approximator 'mynet' is used before faconfigure"
    );
    configure(fa, FaKind::NeuroNet, 2, Elem::Float, 1, Elem::Float, &[]).unwrap();
    // Configuring identically again is harmless; differently is not.
    configure(fa, FaKind::NeuroNet, 2, Elem::Float, 1, Elem::Float, &[5.0]).unwrap();
    assert!(matches!(
        configure(fa, FaKind::NeuroNet, 3, Elem::Float, 1, Elem::Float, &[]),
        Err(LearnError::Reconfigured { .. })
    ));
    let e = eval_floats(fa, &FaInput::Floats(&x[..1])).unwrap_err();
    assert_eq!(
        e.to_string(),
        "function approximator 'mynet' takes 2 inputs, given 1"
    );
    let p: ProbFloat<Dual> = ProbFloat::dirac(1.0);
    let e = eval_floats(fa, &FaInput::ProbFloat(&p)).unwrap_err();
    assert_eq!(
        e.to_string(),
        "function approximator 'mynet' takes FLOAT inputs, given PROBFLOAT"
    );
    let e = eval_prob_float(fa, &FaInput::Floats(&x)).unwrap_err();
    assert_eq!(
        e.to_string(),
        "function approximator 'mynet' has 1 FLOAT outputs, used as one PROBFLOAT"
    );
    let bad = declare("bad");
    let e = configure(bad, FaKind::Linear, 2, Elem::Float, 1, Elem::Float, &[3.0]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "faconfigure of 'bad': LINEAR takes no extra parameters"
    );
    assert!(configure(bad, FaKind::NeuroNet, 0, Elem::Float, 1, Elem::Float, &[]).is_err());
    assert!(configure(
        bad,
        FaKind::NeuroNet,
        2,
        Elem::Float,
        1,
        Elem::Float,
        &[2.5]
    )
    .is_err());
    assert!(configure(
        bad,
        FaKind::Polynomial,
        1000,
        Elem::Float,
        1,
        Elem::Float,
        &[8.0]
    )
    .is_err());
    let y = eval_floats(fa, &FaInput::Floats(&x)).unwrap();
    assert_eq!(
        y.error(&[1.0, 2.0][..]).unwrap_err().to_string(),
        "training target has 2 values for a variable of 1"
    );
    assert_eq!(
        set_params(fa, &[1.0]).unwrap_err().to_string(),
        "function approximator 'mynet' has 21 parameters, given 1"
    );
}

#[test]
fn the_standardiser_follows_the_inputs_then_freezes() {
    let fa = net("sonar");
    // Raw readings in cm: after standardisation the net sees numbers of order 1, so its
    // output reacts to them instead of saturating.
    for k in 0..STANDARDISE_CALLS + 10 {
        let x = consts(&[200.0 + (k % 7) as f64 * 30.0, 50.0]);
        eval_floats(fa, &FaInput::Floats(&x)).unwrap();
    }
    let at = |v: f64| eval_floats(fa, &FaInput::Floats(&consts(&[v, 50.0]))).unwrap()[0].value();
    let (low, high) = (at(200.0), at(380.0));
    assert!((low - high).abs() > 1e-3 && low > 0.01 && low < 0.99);
    // Frozen: further calls do not change the function.
    let before = at(250.0);
    for _ in 0..10 {
        at(10_000.0);
    }
    assert_eq!(at(250.0), before);
}

#[test]
fn save_and_load_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("params.json");
    let a = net("a");
    exercise(a);
    let b = declare("b");
    configure(
        b,
        FaKind::RadialBasis,
        1,
        Elem::ProbFloat,
        1,
        Elem::ProbFloat,
        &[4.0],
    )
    .unwrap();
    save_params(&path).unwrap();
    // Without the learning flag a call leaves the standardiser as saved.
    set(a, Param::LearningFlag, 0.0).unwrap();
    let x = consts(&[3.0, 70.0]);
    let expected = eval_floats(a, &FaInput::Floats(&x)).unwrap()[0].value();
    let (pa, pb) = (params(a).unwrap(), params(b).unwrap());
    let text = fs::read_to_string(&path).unwrap();
    assert!(text.contains("\"format\": \"ces-params\"") && text.contains("\"version\": 1"));
    assert!(
        text.contains("\"kind\": \"RADIALBASIS\"") && text.contains("\"in_elem\": \"PROBFLOAT\"")
    );

    // A fresh program: loading before configure applies at configure, bit for bit.
    let path2 = path.clone();
    std::thread::spawn(move || {
        set_seed(99);
        load_params(&path2).unwrap();
        let a = net("a");
        assert_eq!(params(a).unwrap(), pa);
        set(a, Param::LearningFlag, 0.0).unwrap();
        let y = eval_floats(a, &FaInput::Floats(&consts(&[3.0, 70.0]))).unwrap()[0].value();
        assert_eq!(y, expected);
        // `b` was not configured here, yet saving keeps its loaded parameters.
        save_params(&path2).unwrap();
        let b = declare("b");
        load_params(&path2).unwrap();
        configure(
            b,
            FaKind::RadialBasis,
            1,
            Elem::ProbFloat,
            1,
            Elem::ProbFloat,
            &[4.0],
        )
        .unwrap();
        assert_eq!(params(b).unwrap(), pb);
    })
    .join()
    .unwrap();

    // Loading onto configured approximators applies at once.
    set_params(a, &vec![0.0; params(a).unwrap().len()]).unwrap();
    load_params(&path).unwrap();
    assert_eq!(params(a).unwrap(), params_of_file(&path, "a"));
}

fn params_of_file(path: &std::path::Path, name: &str) -> Vec<f64> {
    let v: serde_json::Value = serde_json::from_str(&fs::read_to_string(path).unwrap()).unwrap();
    v["approximators"]
        .as_array()
        .unwrap()
        .iter()
        .find(|a| a["name"] == name)
        .unwrap()["params"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn bad_files_are_rejected_and_change_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.json");
    let a = net("a");
    save_params(&path).unwrap();
    let good = fs::read_to_string(&path).unwrap();
    let before = params(a).unwrap();
    let try_text = |text: &str| {
        fs::write(&path, text).unwrap();
        load_params(&path).unwrap_err()
    };

    let e = try_text(&good[..good.len() / 2]);
    assert!(matches!(e, LearnError::Format { .. }), "{e}");
    assert!(e.to_string().contains("not a valid parameter file"));
    let e = try_text(&good.replace("\"version\": 1", "\"version\": 7"));
    assert!(
        e.to_string()
            .contains("version 7; this runtime reads version 1"),
        "{e}"
    );
    let e = try_text(&good.replace("ces-params", "something-else"));
    assert!(
        e.to_string().contains("no \"format\": \"ces-params\""),
        "{e}"
    );
    let v: serde_json::Value = serde_json::from_str(&good).unwrap();
    let mut short = v.clone();
    short["approximators"][0]["params"]
        .as_array_mut()
        .unwrap()
        .pop();
    let e = try_text(&short.to_string());
    assert!(
        e.to_string()
            .contains("'a' has 12 parameters, its configuration needs 13"),
        "{e}"
    );
    let mut other = v.clone();
    other["approximators"][0]["extra"] = serde_json::json!([4.0]);
    let params4 = vec![0.0; 4 * 3 + 5];
    other["approximators"][0]["params"] = serde_json::json!(params4);
    let e = try_text(&other.to_string());
    assert_eq!(
        e.to_string(),
        "saved parameters of 'a' are for NEURONET(2, FLOAT, 1, FLOAT, 4), but it is configured as NEURONET(2, FLOAT, 1, FLOAT, 3)"
    );
    assert_eq!(params(a).unwrap(), before);
    let e = load_params(dir.path().join("missing.json")).unwrap_err();
    assert!(matches!(e, LearnError::Io { .. }));

    // A mismatch found at configure time leaves the approximator unconfigured.
    fs::write(&path, other.to_string()).unwrap();
    std::thread::spawn(move || {
        load_params(&path).unwrap();
        let a = declare("a");
        let e = configure(a, FaKind::NeuroNet, 2, Elem::Float, 1, Elem::Float, &[3.0]).unwrap_err();
        assert!(matches!(e, LearnError::Mismatch { .. }));
        assert!(params(a).is_err());
    })
    .join()
    .unwrap();
}

#[test]
fn saving_is_atomic() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.json");
    fs::write(&path, "old contents").unwrap();
    let a = net("a");
    exercise(a);
    save_params(&path).unwrap();
    // Replaced whole, and no temporary file is left behind.
    assert!(fs::read_to_string(&path).unwrap().starts_with('{'));
    let names: Vec<_> = fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
    // A save that cannot be written leaves the old file as it was.
    fs::write(&path, "old contents").unwrap();
    let blocked = dir.path().join("sub");
    fs::create_dir(&blocked).unwrap();
    // Renaming a file over a non-empty directory fails after the temporary file was written.
    fs::write(blocked.join("inside"), "x").unwrap();
    let e = save_params(&blocked).unwrap_err();
    assert!(matches!(e, LearnError::Io { .. }), "{e}");
    assert_eq!(fs::read_to_string(&path).unwrap(), "old contents");
    let names: Vec<_> = fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 2, "temporary file left: {names:?}");
}

/// A snapshot keeps parameters and input standardisation: restored after more training
/// (which also moves the standardiser, still within its first calls), the approximator
/// computes what it computed when the snapshot was taken.
#[test]
fn a_snapshot_restores_parameters_and_standardiser() {
    let fa = net("snapshot");
    exercise(fa);
    let probe = consts(&[3.0, 40.0]);
    let out = || eval_floats(fa, &FaInput::Floats(&probe)).unwrap()[0].value();
    let taken = snapshot("snapshot").unwrap();
    let (before, params_before) = (out(), params(fa).unwrap());
    exercise(fa);
    // Inputs far from the first ones move the standardiser's mean.
    for k in 0..20 {
        let x = consts(&[500.0 + k as f64, -300.0]);
        eval_floats(fa, &FaInput::Floats(&x)).unwrap();
    }
    assert_ne!(out(), before);
    restore(&taken).unwrap();
    assert_eq!(params(fa).unwrap(), params_before);
    assert_eq!(out(), before, "standardiser restored too");
    assert!(snapshot("never declared").is_none());
}
