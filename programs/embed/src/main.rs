//! Calls a CES function from Rust, then runs the CES control loop on the robot of this crate.

use ces_embed_example::{wall_keeper, WallRobot};
use ces_runtime::robot::{Robot, RunEnd};

fn main() {
    let fused = wall_keeper::fuse(100.0, 110.0);
    println!("fuse(100, 110) = {fused:.2} cm");

    let mut robot = WallRobot::new(250.0, 200);
    match wall_keeper::run(&mut robot) {
        RunEnd::EndOfRun => {}
        RunEnd::Returned(status) => println!("main returned {status}"),
        RunEnd::Panicked(payload) => std::panic::resume_unwind(payload),
    }
    println!(
        "after {} frames the robot is {:.1} cm from the wall",
        robot.metrics().frames,
        robot.distance_cm
    );
}
