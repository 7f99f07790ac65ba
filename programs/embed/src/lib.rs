//! A Rust application with a CES control loop: `build.rs` compiles `src/wall_keeper.ces`,
//! [`wall_keeper`] is the generated module, and [`WallRobot`] is the hardware it runs on, a
//! robot in front of a wall written here, the way an application would wrap its own drivers.

use ces_runtime::robot::{
    self, Dataset, Odometry, Pose, Robot, RunMetrics, IMAGE_LEN, SONAR_COUNT,
};

ces_runtime::include_ces!(wall_keeper);

/// A robot facing a flat wall: sonar `i` looks `i * 15°` clockwise of straight ahead and sees
/// the wall at `distance / cos(angle)` (up to 300 cm), with a small deterministic noise; it
/// moves as `SET_VEL` says for `frame_s` per frame, and runs for a fixed number of frames.
pub struct WallRobot {
    pub distance_cm: f64,
    speed_cm_s: f64,
    frame_s: f64,
    frames_left: u64,
    frames: u64,
    travelled_cm: f64,
}

impl WallRobot {
    pub fn new(distance_cm: f64, frames: u64) -> WallRobot {
        WallRobot {
            distance_cm,
            speed_cm_s: 0.0,
            frame_s: 0.1,
            frames_left: frames,
            frames: 0,
            travelled_cm: 0.0,
        }
    }

    /// One frame passes: the robot moves at its speed.
    fn next_frame(&mut self) {
        if self.frames_left == 0 {
            robot::end_of_run();
        }
        self.frames_left -= 1;
        self.frames += 1;
        let step = self.speed_cm_s * self.frame_s;
        self.distance_cm -= step;
        self.travelled_cm += step.abs();
    }
}

impl Robot for WallRobot {
    fn get_sonar(&mut self, scan: &mut [f32; SONAR_COUNT]) {
        self.next_frame();
        for (i, range) in scan.iter_mut().enumerate() {
            let angle = (i as f64 * 15.0).to_radians();
            // A reading error of up to ±3 cm that changes from frame to frame and sonar to sonar.
            let noise = 3.0 * ((self.frames * 7 + i as u64 * 13) % 11) as f64 / 5.0 - 3.0;
            *range = if angle.cos() > 0.2 {
                (self.distance_cm / angle.cos() + noise).min(300.0) as f32
            } else {
                300.0
            };
        }
    }

    fn get_odom(&mut self) -> Odometry {
        Odometry::default()
    }

    fn get_image(&mut self, image: &mut [f32; IMAGE_LEN]) {
        image.fill(0.5);
    }

    fn set_vel(&mut self, trans: f64, _rot: f64) {
        self.speed_cm_s = trans;
    }

    fn horn(&mut self) {}

    fn get_button(&mut self) -> bool {
        false
    }

    fn load_data(&mut self) -> Dataset {
        Dataset {
            records: Vec::new(),
            min_x: 0.0,
            max_x: 0.0,
            min_y: 0.0,
            max_y: 0.0,
        }
    }

    fn metrics(&self) -> RunMetrics {
        RunMetrics {
            time_s: self.frames as f64 * self.frame_s,
            frames: self.frames,
            pose: Pose {
                x: 0.0,
                y: -self.distance_cm,
                theta: std::f64::consts::FRAC_PI_2,
            },
            distance_cm: self.travelled_cm,
            collisions: u32::from(self.distance_cm <= 0.0),
            deliveries: Vec::new(),
            missions: Vec::new(),
        }
    }
}
