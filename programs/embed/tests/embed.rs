//! The example does what it promises: the CES functions are callable from Rust with Rust
//! types and give the right values, and the CES loop drives the Rust-side robot.

use ces_embed_example::{wall_keeper, WallRobot};
use ces_runtime::robot::{Robot, RunEnd};
use std::process::Command;

#[test]
fn fusing_two_readings_gives_the_bayes_posterior_mean() {
    // Two Gaussian readings of equal variance: the posterior mean is their average.
    for (first, second) in [(100.0, 110.0), (60.0, 60.0), (42.0, 50.0)] {
        let fused = wall_keeper::fuse(first, second);
        let exact = (first + second) / 2.0;
        assert!(
            (fused - exact).abs() < 0.1,
            "fuse({first}, {second}) = {fused}"
        );
    }
}

#[test]
fn the_controller_is_proportional_and_limited() {
    assert_eq!(wall_keeper::speed_for(70.0), 0.8 * 10.0);
    assert_eq!(wall_keeper::speed_for(300.0), 40.0);
    assert_eq!(wall_keeper::speed_for(0.0), -40.0);
}

#[test]
fn the_ces_loop_brings_the_robot_to_the_target_distance() {
    for start in [250.0, 20.0] {
        let mut robot = WallRobot::new(start, 200);
        let end = wall_keeper::run(&mut robot);
        assert!(
            matches!(end, RunEnd::EndOfRun),
            "the run ends with the robot"
        );
        assert_eq!(robot.metrics().frames, 200);
        assert!(
            (robot.distance_cm - 60.0).abs() < 3.0,
            "from {start} cm the robot ended at {} cm",
            robot.distance_cm
        );
    }
}

#[test]
fn the_binary_runs_the_example() {
    let output = Command::new(env!("CARGO_BIN_EXE_ces-embed-example"))
        .output()
        .expect("the example runs");
    assert!(output.status.success());
    let stdout = String::from_utf8(output.stdout).unwrap();
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 2, "{stdout}");
    assert!(lines[0].starts_with("fuse(100, 110) = 10"), "{stdout}");
    assert!(
        lines[1].starts_with("after 200 frames the robot is 5")
            || lines[1].starts_with("after 200 frames the robot is 6"),
        "{stdout}"
    );
}

#[test]
fn a_fault_in_ces_code_panics_with_the_ces_line() {
    // Readings 10 m apart have no distance in common (each density is cut at ±6 sd): the
    // Bayes product is undefined.
    let payload = std::panic::catch_unwind(|| wall_keeper::fuse(0.0, 1000.0))
        .expect_err("an undefined product does not return");
    let message = payload.downcast_ref::<String>().expect("a message");
    assert!(
        message.starts_with("wall_keeper.ces:14: runtime error: "),
        "{message}"
    );
}
