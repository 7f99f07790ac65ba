//! Whole runs: the end-of-run signal, a closed-loop delivery driven through the HAL, the
//! joystick recording through all missions, determinism by seed, LOAD_DATA, the world file's
//! checks and the choice of backend from the environment.

use ces_runtime::robot::{
    hal, record, robot_from_env, run_with_robot, Dataset, Driver, Log, RunEnd, SimRobot, World,
    IMAGE_LEN,
};
use std::f64::consts::{FRAC_PI_2, PI};
use std::path::{Path, PathBuf};

fn world_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../programs/worlds")
        .join(name)
}

fn corridor() -> World {
    World::load(&world_path("corridor.toml")).unwrap()
}

/// A program that only watches: it never moves.
fn watch() {
    let mut scan = [0.0; 24];
    let mut image = [0.0; IMAGE_LEN];
    loop {
        hal::get_sonar(&mut scan);
        hal::get_odom();
        hal::get_image(&mut image);
    }
}

#[test]
fn the_run_ends_when_the_last_visit_is_over() {
    let robot = SimRobot::new(corridor(), 1, Driver::Program, None).unwrap();
    let (end, robot) = run_with_robot(Box::new(robot), watch);
    assert!(matches!(end, RunEnd::EndOfRun));
    let m = robot.metrics();
    assert_eq!(m.missions.len(), 4);
    assert!(m
        .missions
        .iter()
        .all(|v| v.arrived_s.is_some() && v.closed_s.is_some()));
    assert!(m.deliveries.is_empty());
    // Each visit: the wait, the carrier's show, then 8 s resting at home.
    let expected: f64 = corridor()
        .missions
        .iter()
        .map(|v| v.wait_s + v.show_s + 8.0)
        .sum();
    assert!(
        (m.time_s - expected).abs() < 1.5,
        "{} vs {expected}",
        m.time_s
    );
}

#[test]
fn the_time_limit_ends_a_run_without_missions() {
    let mut w = corridor();
    w.missions.clear();
    w.sim.max_time_s = 10.0;
    let robot = SimRobot::new(w, 1, Driver::Program, None).unwrap();
    let (end, robot) = run_with_robot(Box::new(robot), watch);
    assert!(matches!(end, RunEnd::EndOfRun));
    assert_eq!(robot.metrics().frames, 21);
}

#[test]
fn a_returning_or_panicking_program_is_reported_as_such() {
    let robot = SimRobot::new(corridor(), 1, Driver::Program, None).unwrap();
    let (end, robot) = run_with_robot(Box::new(robot), || 3);
    assert!(matches!(end, RunEnd::Returned(3)));
    let (end, _) = run_with_robot(robot, || -> i32 { panic!("index out of bounds") });
    match end {
        RunEnd::Panicked(p) => assert_eq!(p.downcast_ref::<&str>(), Some(&"index out of bounds")),
        _ => panic!("expected a panic"),
    }
    assert!(
        std::panic::catch_unwind(hal::horn).is_err(),
        "no robot outside a program"
    );
}

/// Drives with ground truth from GET_TARGET: waits for a gesture, goes to A and/or B, honks,
/// waits for the button, returns home, as Table 3's scheduler does.
fn deliver() {
    let mut scan = [0.0; 24];
    let mut image = [0.0; IMAGE_LEN];
    let target = |name| hal::get_target(name).expect("the test world labels everything");
    let mut goals: Vec<(f64, f64, bool)> = Vec::new();
    loop {
        hal::get_sonar(&mut scan);
        hal::get_odom();
        hal::get_image(&mut image);
        let (x, y, theta) = (
            target("x_target"),
            target("y_target"),
            target("theta_target"),
        );
        if goals.is_empty() {
            hal::set_vel(0.0, 0.0);
            let (left, right) = (target("target_left"), target("target_right"));
            if left > 0.5 {
                goals.push((125.0, 1500.0, true));
            }
            if right > 0.5 {
                goals.push((125.0, 2300.0, true));
            }
            if !goals.is_empty() {
                goals.push((125.0, 300.0, false));
            }
            continue;
        }
        let (gx, gy, honk) = goals[0];
        if (gx - x).hypot(gy - y) < 25.0 {
            hal::set_vel(0.0, 0.0);
            if honk {
                hal::horn();
                while !hal::get_button() {}
            }
            goals.remove(0);
            continue;
        }
        let err = ((gy - y).atan2(gx - x) - theta + PI).rem_euclid(2.0 * PI) - PI;
        let trans = if err.abs() < 0.5 && scan[0] > 15.0 && scan[23] > 15.0 {
            40.0
        } else {
            0.0
        };
        hal::set_vel(trans, (1.5 * err).clamp(-1.0, 1.0));
    }
}

#[test]
fn a_closed_loop_program_delivers_the_mail() {
    let mut w = corridor();
    w.labels.live = w.labels.recorded.clone();
    w.missions.truncate(1);
    w.missions[0].gesture = ces_runtime::robot::Gesture::Both;
    let robot = SimRobot::new(w, 2, Driver::Program, None).unwrap();
    let (end, robot) = run_with_robot(Box::new(robot), deliver);
    assert!(matches!(end, RunEnd::EndOfRun));
    let m = robot.metrics();
    let places: Vec<_> = m.deliveries.iter().map(|d| d.location.as_deref()).collect();
    assert_eq!(places, [Some("A"), Some("B")]);
    assert!(m.deliveries.iter().all(|d| d.mission == Some(0)));
    assert!(m.missions[0].closed_s.is_some());
    assert!((m.pose.y - 300.0).abs() < 75.0, "back home: {:?}", m.pose);
    assert!(m.distance_cm > 2.0 * 2000.0 - 100.0);
}

#[test]
fn the_joystick_recording_goes_through_every_mission() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("missions.mcap");
    let m = record(corridor(), 3, &path, None).unwrap();
    let places: Vec<_> = m
        .deliveries
        .iter()
        .map(|d| (d.mission, d.location.as_deref()))
        .collect();
    // left; none; both; right.
    assert_eq!(
        places,
        [
            (Some(0), Some("A")),
            (Some(2), Some("A")),
            (Some(2), Some("B")),
            (Some(3), Some("B"))
        ]
    );
    assert!(m.missions.iter().all(|v| v.closed_s.is_some()));
    let log = Log::read(&path).unwrap();
    assert_eq!(log.frames.len() as u64, m.frames);
    // The operator's wobble turns the robot: the corridor angle label varies around π/2.
    let alphas: Vec<f64> = log
        .frames
        .iter()
        .map(|f| f.labels["alpha_target"])
        .collect();
    assert!(alphas.iter().all(|a| (0.0..PI).contains(a)));
    assert!(alphas.iter().any(|a| (a - FRAC_PI_2).abs() > 0.05));
}

/// One frame as the program saw it: sonar, image (if read), odometry.
type Reading = (Vec<f32>, Option<Vec<f32>>, (f32, f32));

fn stream(seed: u64, read_image: bool) -> Vec<Reading> {
    let robot = SimRobot::new(corridor(), seed, Driver::Program, None).unwrap();
    let out = std::cell::RefCell::new(Vec::new());
    let _ = run_with_robot(Box::new(robot), || {
        let mut scan = [0.0; 24];
        let mut image = [0.0; IMAGE_LEN];
        for i in 0..120 {
            hal::get_sonar(&mut scan);
            let o = hal::get_odom();
            let img = read_image.then(|| {
                hal::get_image(&mut image);
                image.to_vec()
            });
            out.borrow_mut()
                .push((scan.to_vec(), img, (o.rotation, o.transl)));
            hal::set_vel(30.0, if i % 20 < 10 { 0.2 } else { -0.2 });
        }
    });
    out.into_inner()
}

#[test]
fn the_same_seed_gives_the_same_sensor_streams() {
    let a = stream(9, true);
    assert_eq!(a, stream(9, true));
    assert_ne!(a, stream(10, true));
    // Not reading the camera leaves the other streams unchanged.
    let b = stream(9, false);
    for (x, y) in a.iter().zip(&b) {
        assert_eq!((&x.0, x.2), (&y.0, y.2));
    }
}

#[test]
fn load_data_simulates_labelled_episodes() {
    let w = corridor();
    let d = Dataset::generate(&w, 5);
    assert_eq!(d.records.len(), 4 * 150);
    assert!(d.records.iter().all(|r| r.sensor_data.len() == 164));
    let starts: Vec<usize> = (0..d.records.len())
        .filter(|&i| d.records[i].new_episode_flag == 1)
        .collect();
    assert_eq!(starts, [0, 150, 300, 450]);
    assert!(d
        .records
        .iter()
        .enumerate()
        .all(|(i, r)| r.episode_num == (i / 150) as i32));
    // The corridor with its recesses: 12 cm doors on the west wall, the 60 cm niche east.
    assert_eq!(
        (d.min_x, d.max_x, d.min_y, d.max_y),
        (-12.0, 310.0, 0.0, 2600.0)
    );
    for r in &d.records {
        let t = r.target;
        assert!((0.0..250.0).contains(&t.x) && (0.0..2600.0).contains(&t.y));
        assert!((0.0..2.0 * PI as f32).contains(&t.theta));
    }
    // The robot moves, and odometry says so.
    assert!(d.records.iter().map(|r| r.transl.abs()).sum::<f32>() > 1000.0);
    assert_eq!(Dataset::generate(&w, 5), d);
}

/// How often each episode goes from more than 3 m below the corridor's middle to more than
/// 3 m above it, or back.
fn crossings(w: &World) -> Vec<usize> {
    let d = Dataset::generate(w, 5);
    let middle = w.corridor.length_cm as f32 / 2.0;
    (0..w.dataset.episodes as i32)
        .map(|episode| {
            let zones = d
                .records
                .iter()
                .filter(|r| r.episode_num == episode)
                .filter_map(|r| match r.target.y - middle {
                    dy if dy < -300.0 => Some(false),
                    dy if dy > 300.0 => Some(true),
                    _ => None,
                });
            let mut last = None;
            zones
                .filter(|&z| last.replace(z).is_some_and(|l| l != z))
                .count()
        })
        .collect()
}

#[test]
fn a_crossing_operator_drives_every_leg_through_the_middle() {
    let mut w = corridor();
    w.dataset.episodes = 6;
    w.dataset.frames = 1000;
    // 500 s at 20 cm/s: some seven legs of 6 m or more, each through the middle.
    w.joystick.cross_cm = 300.0;
    let crossing = crossings(&w);
    assert!(crossing.iter().all(|&c| c >= 6), "{crossing:?}");
    // Random points anywhere: many legs stay in one half.
    w.joystick.cross_cm = 0.0;
    let anywhere = crossings(&w);
    let total = |c: &[usize]| c.iter().sum::<usize>();
    assert!(4 * total(&anywhere) < 3 * total(&crossing), "{anywhere:?}");
}

#[test]
fn world_files_are_checked() {
    // corridor_day2.toml extends corridor.toml: every key not in it is corridor.toml's.
    let day1 = corridor();
    let day2 = World::load(&world_path("corridor_day2.toml")).unwrap();
    assert_eq!(day2.name, "corridor_day2");
    assert_eq!(day2.camera.brightness, [0.7, 1.05]);
    assert_eq!(day2.camera.fov_deg, day1.camera.fov_deg);
    assert_eq!(day2.carrier.trousers[0], [0.25, 0.25, 0.40]);
    assert_eq!(day2.carrier.skin, day1.carrier.skin);
    assert_eq!(
        (day2.sonar, day2.odometry),
        (day1.sonar.clone(), day1.odometry.clone())
    );
    assert_eq!(day2.missions.len(), 4);
    assert_ne!(day2.missions, day1.missions);
    let mut scenery = World::load(&world_path("corridor_scenery.toml")).unwrap();
    assert!(scenery.camera.scenery.is_some() && day1.camera.scenery.is_none());
    // corridor_scenery_ends.toml extends corridor_scenery.toml, which extends corridor.toml.
    let ends = World::load(&world_path("corridor_scenery_ends.toml")).unwrap();
    assert_eq!(ends.joystick.cross_cm, 1000.0);
    assert_eq!(ends.camera.scenery, scenery.camera.scenery);
    assert_eq!(ends.joystick.speed_cm_s, day1.joystick.speed_cm_s);
    scenery.camera.scenery.as_mut().unwrap().ceiling_cm = 100.0;
    let err = scenery.validate().unwrap_err();
    assert!(
        err.to_string().contains("camera.scenery.ceiling_cm"),
        "{err}"
    );
    let text = std::fs::read_to_string(world_path("corridor.toml")).unwrap();
    let err = World::from_toml(&text.replace("cone_deg", "cone_degrees")).unwrap_err();
    assert!(err.to_string().contains("cone_degrees"), "{err}");
    let err = World::from_toml(&text.replace("rays = 7", "rays = 4")).unwrap_err();
    assert!(err.to_string().contains("sonar.rays"), "{err}");
    let err = World::from_toml(&text.replace("y_cm = 1450.0", "y_cm = 1270.0")).unwrap_err();
    assert!(err.to_string().contains("overlaps"), "{err}");
    let err = World::from_toml(&text.replace("\"x_target\",", "\"z_target\",")).unwrap_err();
    assert!(err.to_string().contains("z_target"), "{err}");
    let crossing = text.replace("weave_cm = 50.0", "weave_cm = 50.0\ncross_cm = 1300.0");
    let err = World::from_toml(&crossing).unwrap_err();
    assert!(err.to_string().contains("joystick.cross_cm"), "{err}");
    // A world survives its own serialisation (it is stored in every log).
    let w = corridor();
    assert_eq!(World::from_toml(&w.to_toml()).unwrap(), w);
}

#[test]
fn a_world_that_extends_another_names_what_is_wrong() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| std::fs::write(dir.path().join(name), text).unwrap();
    write("a.toml", "extends = \"b.toml\"\n");
    write("b.toml", "extends = \"a.toml\"\n");
    let err = World::load(&dir.path().join("a.toml")).unwrap_err();
    assert!(err.to_string().contains("a cycle?"), "{err}");
    write("c.toml", "extends = \"missing.toml\"\n");
    let err = World::load(&dir.path().join("c.toml")).unwrap_err();
    assert!(err.to_string().contains("cannot read") && err.to_string().contains("missing.toml"));
    let base = std::fs::read_to_string(world_path("corridor.toml")).unwrap();
    write("corridor.toml", &base);
    write("d.toml", "extends = \"corridor.toml\"\n[sonar]\nrays = 4\n");
    let err = World::load(&dir.path().join("d.toml")).unwrap_err();
    assert!(err.to_string().contains("d.toml") && err.to_string().contains("sonar.rays"));
    write(
        "e.toml",
        "extends = \"corridor.toml\"\n[sonar]\ncone_degrees = 4.0\n",
    );
    let err = World::load(&dir.path().join("e.toml")).unwrap_err();
    assert!(err.to_string().contains("cone_degrees"), "{err}");
}

#[test]
fn the_environment_chooses_the_backend() {
    // The only test that touches these variables.
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("env.mcap");
    std::env::set_var("CES_ROBOT", "teleport");
    assert!(robot_from_env()
        .err()
        .unwrap()
        .to_string()
        .contains("teleport"));
    std::env::set_var("CES_ROBOT", "record");
    std::env::remove_var("CES_WORLD");
    assert!(robot_from_env()
        .err()
        .unwrap()
        .to_string()
        .contains("CES_WORLD"));
    std::env::set_var("CES_WORLD", world_path("corridor.toml"));
    std::env::set_var("CES_SEED", "x");
    assert!(robot_from_env()
        .err()
        .unwrap()
        .to_string()
        .contains("CES_SEED"));
    std::env::set_var("CES_SEED", "8");
    assert!(robot_from_env()
        .err()
        .unwrap()
        .to_string()
        .contains("CES_LOG"));
    std::env::set_var("CES_LOG", &log);
    let robot = robot_from_env().unwrap();
    let (end, mut robot) = run_with_robot(robot, || {
        let mut scan = [0.0; 24];
        for _ in 0..10 {
            hal::get_sonar(&mut scan);
        }
    });
    assert!(matches!(end, RunEnd::Returned(())));
    robot.finish().unwrap();
    let recorded = Log::read(&log).unwrap();
    assert_eq!((recorded.seed, recorded.frames.len()), (8, 10));
    std::env::set_var("CES_ROBOT", "replay");
    let robot = robot_from_env().unwrap();
    let (end, _) = run_with_robot(robot, watch);
    assert!(matches!(end, RunEnd::EndOfRun));
    for v in ["CES_ROBOT", "CES_WORLD", "CES_SEED", "CES_LOG"] {
        std::env::remove_var(v);
    }
}
