//! Odometry drift: the systematic and random errors of the world file show up in the
//! measurements with the configured sizes, while the true motion is exactly what was commanded.

use ces_runtime::robot::{Driver, Simulator, World};
use std::path::Path;

/// The corridor, 30 m long, empty, the robot at (125, 100) facing up it.
fn long_corridor() -> World {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs/worlds/corridor.toml");
    let mut w = World::load(&path).unwrap();
    w.corridor.length_cm = 3000.0;
    w.people.count = 0;
    w.missions.clear();
    w.locations.home.y_cm = 100.0;
    let o = &mut w.odometry;
    o.transl_scale = 0.02;
    o.rot_scale = -0.03;
    o.rot_drift_deg_per_m = 3.0;
    o.transl_sd_cm_per_sqrt_m = 2.0;
    o.rot_sd_deg_per_sqrt_rad = 2.0;
    o.rot_sd_deg_per_sqrt_m = 1.0;
    w
}

/// Runs `frames` frames at (trans, rot); returns the summed odometry and the simulator.
fn drive(seed: u64, trans: f64, rot: f64, frames: u32) -> ((f64, f64), Simulator) {
    let mut sim = Simulator::new(long_corridor(), seed, Driver::Program).unwrap();
    sim.set_velocity(trans, rot);
    let mut sum = (0.0, 0.0);
    for _ in 0..frames {
        assert!(sim.advance());
        let o = sim.odometry();
        sum.0 += f64::from(o.rotation);
        sum.1 += f64::from(o.transl);
    }
    (sum, sim)
}

fn mean_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, var.sqrt())
}

#[test]
fn straight_driving_drifts_as_configured() {
    let (mut transl, mut rot) = (Vec::new(), Vec::new());
    for seed in 0..200 {
        // 50 cm/s for 20 s (40 frames of 0.5 s): 10 m.
        let ((r, t), sim) = drive(seed, 50.0, 0.0, 40);
        let truth = sim.pose();
        assert!((truth.y - 1100.0).abs() < 1e-6 && (truth.x - 125.0).abs() < 1e-9);
        transl.push(t);
        rot.push(r);
    }
    let (t_mean, t_sd) = mean_sd(&transl);
    // 2 % scale error; 2 cm/√m random: s.d. 2√10 = 6.3 cm.
    assert!((t_mean - 1020.0).abs() < 2.0, "translation mean {t_mean}");
    assert!((5.0..7.7).contains(&t_sd), "translation sd {t_sd}");
    let (r_mean, r_sd) = mean_sd(&rot);
    // 3°/m systematic drift: 30°; 1°/√m random: 3.16°.
    let expected = 30f64.to_radians();
    assert!((r_mean - expected).abs() < 0.016, "rotation mean {r_mean}");
    let expected_sd = 10f64.sqrt().to_radians();
    assert!((r_sd / expected_sd - 1.0).abs() < 0.2, "rotation sd {r_sd}");
}

#[test]
fn turning_on_the_spot_has_scale_and_random_error_but_no_translation() {
    let mut rot = Vec::new();
    for seed in 0..200 {
        // 0.5 rad/s for 10 s: 5 rad.
        let ((r, t), sim) = drive(seed, 0.0, 0.5, 20);
        assert_eq!(t, 0.0);
        let truth = sim.pose().theta;
        let expected_theta = (std::f64::consts::FRAC_PI_2 + 5.0).rem_euclid(std::f64::consts::TAU);
        assert!((truth - expected_theta).abs() < 1e-9);
        rot.push(r);
    }
    let (mean, sd) = mean_sd(&rot);
    // -3 % scale: 4.85 rad; 2°/√rad random: 2√5 = 4.47°.
    assert!((mean - 4.85).abs() < 0.02, "rotation mean {mean}");
    let expected_sd = (2.0 * 5f64.sqrt()).to_radians();
    assert!((sd / expected_sd - 1.0).abs() < 0.2, "rotation sd {sd}");
}

#[test]
fn a_stalled_robot_measures_no_motion_and_counts_one_collision() {
    // Start 1 m from the far end wall and drive into it at 60 cm/s.
    let mut w = long_corridor();
    w.locations.home.y_cm = 2900.0;
    let mut sim = Simulator::new(w, 5, Driver::Program).unwrap();
    sim.set_velocity(60.0, 0.0);
    for _ in 0..10 {
        assert!(sim.advance());
    }
    // The robot (radius 26) stops at the wall at y = 3000.
    let pose = sim.pose();
    assert!(
        pose.y <= 3000.0 - 26.0 && pose.y > 3000.0 - 26.0 - 4.0,
        "y {}",
        pose.y
    );
    assert!(sim.advance());
    assert_eq!(sim.odometry().transl, 0.0);
    assert_eq!(sim.metrics().collisions, 1);
    // Backing off is allowed.
    sim.set_velocity(-20.0, 0.0);
    assert!(sim.advance());
    assert!(sim.pose().y < pose.y - 5.0);
    assert!(sim.odometry().transl < -5.0);
}
