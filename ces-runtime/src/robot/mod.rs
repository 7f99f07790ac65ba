//! AMELIA's world and hardware layer (paper Sections 4 and 5): the robot application interface
//! a CES program calls (`GET_SONAR`, `GET_ODOM`, `GET_IMAGE`, `GET_TARGET`, `SET_VEL`, `HORN`,
//! `GET_BUTTON`, `LOAD_DATA`) as the [`Robot`] trait, and its backends: the closed-loop
//! simulation of the mail-delivery corridor ([`SimRobot`] with [`Driver::Program`]), recording
//! while a simulated operator joysticks the robot through the missions ([`SimRobot`] with
//! [`Driver::Joystick`] and a log), and replay of a recorded MCAP log ([`ReplayRobot`]).
//!
//! Generated code calls the free functions of [`hal`], which act on the robot that
//! [`run_robot_main`] (or [`run_on`]) installed for the running program. A backend that
//! runs out (end of the log, last mission over, time limit) ends the run by unwinding with an
//! [`EndOfRun`] payload from inside the HAL call; the wrapper catches it, so HAL calls simply
//! return their values and generated code needs no error paths. `docs/simulator.md` describes
//! the world model, the world file, units, the HAL contract and the log schema.

mod backend;
pub mod ball_eval;
mod camera;
mod geom;
mod log;
pub mod pipeline;
pub mod plot;
mod sim;
mod sonar;
mod world;

pub use backend::{
    record, robot_from_env, DataRecord, Dataset, PoseTarget, ReplayRobot, RobotError, SimRobot,
};
pub use camera::{gesture_samples, GestureSample};
pub use log::{Command, Frame, Log, LogError, LogWriter};
pub use sim::{Delivery, Driver, MissionRecord, RunMetrics, Simulator};
pub use world::{
    CameraSpec, CarrierSpec, CorridorSpec, DatasetSpec, DoorSpec, Feature, Geometry, Gesture,
    HomeSpec, JoystickSpec, LabelSpec, Locations, Mission, NicheSpec, OdometrySpec, PeopleSpec,
    Place, Range, Rgb, RobotSpec, RulesSpec, Side, SimSpec, SonarSpec, World, WorldError,
};

use serde::{Deserialize, Serialize};
use std::any::Any;
use std::cell::Cell;
use std::panic::{self, AssertUnwindSafe};
use std::ptr::NonNull;

/// Sonars on the ring; `GET_SONAR` fills `float[24]`.
pub const SONAR_COUNT: usize = 24;
/// The camera image is sub-sampled to 10 × 10 RGB pixels; `GET_IMAGE` fills `float[300]`.
pub const IMAGE_WIDTH: usize = 10;
pub const IMAGE_HEIGHT: usize = 10;
pub const IMAGE_LEN: usize = IMAGE_WIDTH * IMAGE_HEIGHT * 3;

/// The names `GET_TARGET` knows: the Table 3 variables, plus `theta_target` (the global
/// heading, Section 4.2).
pub const TARGETS: [&str; 6] = [
    "alpha_target",
    "theta_target",
    "x_target",
    "y_target",
    "target_left",
    "target_right",
];

/// A pose in the world frame: x across the corridor, y along it (cm), heading counter-clockwise
/// from +x (rad, in [0, 2π)).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Pose {
    pub x: f64,
    pub y: f64,
    pub theta: f64,
}

/// `GET_ODOM`'s `{ float rotation, transl; }`: the heading change (rad, counter-clockwise
/// positive) and the distance driven (cm, backwards negative) since the previous `GET_ODOM`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Odometry {
    pub rotation: f32,
    pub transl: f32,
}

/// The robot application interface. Every sensor read (`get_sonar`, `get_odom`, `get_image`,
/// `get_button`) belongs to a frame, one snapshot of the world: reading a sensor a second time
/// in the same frame first moves on to the next frame (`sim.frame_s` later in a simulation,
/// the next record of a log). When there is no next frame the call unwinds with [`EndOfRun`]
/// (see [`end_of_run`]); no other method ends a run.
pub trait Robot {
    /// `GET_SONAR(scan)`: the 24 ranges in cm, capped at the maximum range (300). Sonar i
    /// points `i * 15°` clockwise of the heading (plus the world's `sonar.offset_deg`).
    fn get_sonar(&mut self, scan: &mut [f32; SONAR_COUNT]);

    /// `GET_ODOM(&odometry_data)`: wheel odometry accumulated since the previous call.
    fn get_odom(&mut self) -> Odometry;

    /// `GET_IMAGE(image)`: the camera image, row-major from the top-left pixel, R, G, B per
    /// pixel, each in [0, 1]: `image[(row * 10 + col) * 3 + channel]`.
    fn get_image(&mut self, image: &mut [f32; IMAGE_LEN]);

    /// `GET_TARGET(&name)`: the ground-truth label called `name` (one of [`TARGETS`]) for the
    /// current frame, `None` when this backend gives no such label (the default: hardware
    /// has no ground truth, and `<-` towards an unlabelled target does nothing).
    fn get_target(&mut self, name: &str) -> Option<f64> {
        let _ = name;
        None
    }

    /// `SET_VEL(trans, rot)`: translational (cm/s, forward positive) and rotational velocity
    /// (rad/s, counter-clockwise positive), held until the next call.
    fn set_vel(&mut self, trans: f64, rot: f64);

    /// `HORN()`: sounds the horn, calling the recipient to the robot.
    fn horn(&mut self);

    /// `GET_BUTTON()`: whether the recipient pressed the button since it was last read.
    fn get_button(&mut self) -> bool;

    /// `LOAD_DATA(&data, &num_data, &min_x, &max_x, &min_y, &max_y)` (Table 4): labelled
    /// episodes of sensor data.
    fn load_data(&mut self) -> Dataset;

    /// What happened so far, for evaluation.
    fn metrics(&self) -> RunMetrics;

    /// Flushes and closes any log; called once when the program is over (default: nothing
    /// to close).
    fn finish(&mut self) -> Result<(), RobotError> {
        Ok(())
    }
}

/// The panic payload with which a HAL call ends the run when its backend is exhausted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EndOfRun;

/// Ends the run from inside a HAL call: unwinds to [`run_on`] without running the
/// panic hook, so nothing is printed.
pub fn end_of_run() -> ! {
    panic::resume_unwind(Box::new(EndOfRun))
}

/// How a program run by [`run_with_robot`] ended.
pub enum RunEnd<T> {
    /// `main` returned.
    Returned(T),
    /// A HAL call found the backend exhausted.
    EndOfRun,
    /// `main` panicked; the payload, as `catch_unwind` gives it.
    Panicked(Box<dyn Any + Send>),
}

thread_local! {
    /// The robot the running program's HAL calls act on, installed by [`run_on`] for the
    /// duration of one run only (the lifetime is erased there; see its safety comment).
    static CURRENT: Cell<Option<NonNull<dyn Robot>>> = const { Cell::new(None) };
}

/// Runs `main` with `robot` as the robot the [`hal`] functions act on (on this thread) and
/// says how the run ended. This is how a Rust application runs a CES control loop against
/// its own hardware: generated modules' `run` calls it. The robot is not finished: call
/// [`Robot::finish`] to close its log.
pub fn run_on<T>(robot: &mut dyn Robot, main: impl FnOnce() -> T) -> RunEnd<T> {
    assert!(
        CURRENT.get().is_none(),
        "a robot program is already running on this thread"
    );
    // SAFETY: only the lifetime is erased. The pointer is removed again before `run_on`
    // returns (the guard also runs when `main` unwinds), and `hal::with` dereferences it only
    // while it is installed, so it never outlives the borrow of `robot`.
    let robot: NonNull<dyn Robot + 'static> = unsafe { std::mem::transmute(NonNull::from(robot)) };
    struct Uninstall;
    impl Drop for Uninstall {
        fn drop(&mut self) {
            CURRENT.set(None);
        }
    }
    CURRENT.set(Some(robot));
    let _uninstall = Uninstall;
    match panic::catch_unwind(AssertUnwindSafe(main)) {
        Ok(value) => RunEnd::Returned(value),
        Err(payload) if payload.is::<EndOfRun>() => RunEnd::EndOfRun,
        Err(payload) => RunEnd::Panicked(payload),
    }
}

/// [`run_on`] for a robot the caller hands over, given back with how the run ended.
pub fn run_with_robot<T>(
    mut robot: Box<dyn Robot>,
    main: impl FnOnce() -> T,
) -> (RunEnd<T>, Box<dyn Robot>) {
    let end = run_on(robot.as_mut(), main);
    (end, robot)
}

/// The entry point of a generated robot program: `fn main() { run_robot_main(ces_main) }`.
/// Builds the backend from the environment ([`robot_from_env`]), runs `main`, closes the log,
/// writes the metrics as JSON to `$CES_METRICS` if set, flushes stdout and exits with main's
/// status, 0 after an end of run, 101 after a panic (whose message the panic hook printed),
/// or 1 if the backend could not be built or its log not be written.
pub fn run_robot_main(main: fn() -> i32) -> ! {
    let options =
        crate::options::parse(std::env::args_os().skip(1)).unwrap_or_else(crate::options::usage);
    options.apply_before();
    if std::env::var("CES_ROBOT").as_deref() == Ok("pipeline") {
        let report = pipeline::Pipeline::from_env()
            .and_then(|p| Ok((pipeline::run_pipeline(main, &p)?, p.report())));
        match report {
            Ok((r, path)) => print!("{}", r.summary(&path)),
            Err(e) => {
                eprintln!("robot: {e}");
                crate::libc::exit(1)
            }
        }
        crate::libc::exit(0)
    }
    let robot = match robot_from_env() {
        Ok(robot) => robot,
        Err(e) => {
            eprintln!("robot: {e}");
            crate::libc::exit(1)
        }
    };
    let (end, mut robot) = run_with_robot(robot, main);
    let mut status = match end {
        RunEnd::Returned(status) => status,
        RunEnd::EndOfRun => 0,
        RunEnd::Panicked(_) => 101,
    };
    let mut fail = |e: String| {
        eprintln!("robot: {e}");
        if status == 0 {
            status = 1;
        }
    };
    if let Err(e) = robot.finish() {
        fail(e.to_string());
    }
    if let Some(path) = std::env::var_os("CES_METRICS") {
        let json = serde_json::to_string_pretty(&robot.metrics()).expect("metrics serialise");
        if let Err(e) = std::fs::write(&path, json + "\n") {
            fail(format!(
                "cannot write metrics to {}: {e}",
                path.to_string_lossy()
            ));
        }
    }
    crate::libc::exit(status)
}

/// The HAL as free functions with the paper's names in snake case, acting on the robot of the
/// running program, so that generated code calls them from any function without passing a
/// robot around. Each panics if no robot program is running on this thread.
pub mod hal {
    use super::{Dataset, Odometry, Robot, CURRENT, IMAGE_LEN, SONAR_COUNT};
    use std::ptr::NonNull;

    /// Calls `f` on the installed robot. The pointer is taken out of `CURRENT` for the call,
    /// so a robot whose methods called the HAL again would find none rather than alias itself.
    fn with<T>(f: impl FnOnce(&mut dyn Robot) -> T) -> T {
        struct Reinstall(NonNull<dyn Robot>);
        impl Drop for Reinstall {
            fn drop(&mut self) {
                CURRENT.set(Some(self.0));
            }
        }
        let robot = CURRENT.take().expect(
            "robot HAL called outside a robot program (run it with run_robot_main or run_on)",
        );
        let reinstall = Reinstall(robot);
        // SAFETY: `run_on` installed this pointer from a `&mut dyn Robot` that outlives the
        // run, and it is out of `CURRENT` while `f` holds the only reference made from it.
        f(unsafe { &mut *reinstall.0.as_ptr() })
    }

    /// `GET_SONAR(scan)`.
    pub fn get_sonar(scan: &mut [f32; SONAR_COUNT]) {
        with(|r| r.get_sonar(scan))
    }

    /// `GET_ODOM(&odometry_data)`.
    pub fn get_odom() -> Odometry {
        with(|r| r.get_odom())
    }

    /// `GET_IMAGE(image)`.
    pub fn get_image(image: &mut [f32; IMAGE_LEN]) {
        with(|r| r.get_image(image))
    }

    thread_local! {
        /// Whether the latest `GET_TARGET` of each name had a label.
        static LABELLED: std::cell::RefCell<std::collections::HashMap<String, bool>> =
            Default::default();
    }

    /// `GET_TARGET(&name)`.
    pub fn get_target(name: &str) -> Option<f64> {
        let target = with(|r| r.get_target(name));
        LABELLED.with_borrow_mut(|l| l.insert(name.to_string(), target.is_some()));
        target
    }

    /// Whether the latest `GET_TARGET(&name)` had a label: a `<-` towards an unlabelled target
    /// does nothing. A name never asked for counts as labelled.
    pub fn labelled(name: &str) -> bool {
        LABELLED.with_borrow(|l| l.get(name).copied().unwrap_or(true))
    }

    /// `SET_VEL(trans, rot)`.
    pub fn set_vel(trans: f64, rot: f64) {
        with(|r| r.set_vel(trans, rot))
    }

    /// `HORN()`.
    pub fn horn() {
        with(|r| r.horn())
    }

    /// `GET_BUTTON()`.
    pub fn get_button() -> bool {
        with(|r| r.get_button())
    }

    /// `LOAD_DATA(...)`.
    pub fn load_data() -> Dataset {
        with(|r| r.load_data())
    }
}
