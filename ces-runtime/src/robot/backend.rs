//! The backends behind [`Robot`]: the simulation (closed loop, or recording while the joystick
//! drives) and replay of a log; the frame clock they share; LOAD_DATA's data set; and the
//! choice of backend from the environment.

use super::log::{Command, Frame, Log, LogError, LogWriter};
use super::sim::{location_at, Delivery, Driver, RunMetrics, Simulator};
use super::world::{Feature, World, WorldError};
use super::{end_of_run, Odometry, Pose, Robot, IMAGE_LEN, IMAGE_WIDTH, SONAR_COUNT};
use rand::{Rng, RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;
use std::fmt;
use std::path::{Path, PathBuf};

/// A backend that cannot be built or closed.
#[derive(Debug)]
pub enum RobotError {
    World(WorldError),
    Log(LogError),
    /// A bad `CES_*` environment variable.
    Config(String),
}

impl fmt::Display for RobotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RobotError::World(e) => e.fmt(f),
            RobotError::Log(e) => e.fmt(f),
            RobotError::Config(e) => f.write_str(e),
        }
    }
}

impl std::error::Error for RobotError {}

impl From<WorldError> for RobotError {
    fn from(e: WorldError) -> Self {
        RobotError::World(e)
    }
}

impl From<LogError> for RobotError {
    fn from(e: LogError) -> Self {
        RobotError::Log(e)
    }
}

#[derive(Debug, Clone, Copy)]
enum Sensor {
    Sonar,
    Odometry,
    Image,
    Button,
}

/// What reading a sensor does to the frame.
enum Step {
    /// The first read of the run: enter frame 0.
    First,
    /// The sensor was already read in this frame: move on to the next.
    Next,
    Same,
}

/// Which sensors were read in the current frame.
#[derive(Default)]
struct Clock {
    entered: bool,
    read: [bool; 4],
}

impl Clock {
    fn touch(&mut self, sensor: Sensor) -> Step {
        let i = sensor as usize;
        let step = if !self.entered {
            self.entered = true;
            Step::First
        } else if self.read[i] {
            self.read = [false; 4];
            Step::Next
        } else {
            Step::Same
        };
        self.read[i] = true;
        step
    }
}

/// Odometry summed over the frames entered since the last GET_ODOM.
#[derive(Default)]
struct OdometrySum(f64, f64);

impl OdometrySum {
    fn add(&mut self, o: Odometry) {
        self.0 += f64::from(o.rotation);
        self.1 += f64::from(o.transl);
    }

    fn take(&mut self) -> Odometry {
        let sum = std::mem::take(self);
        Odometry {
            rotation: sum.0 as f32,
            transl: sum.1 as f32,
        }
    }
}

/// The simulated robot: closed loop with [`Driver::Program`], or the joystick drives while the
/// program watches with [`Driver::Joystick`]. With a log, every frame entered is written to it,
/// with the world's `labels.recorded` and the program's commands.
pub struct SimRobot {
    sim: Simulator,
    driver: Driver,
    seed: u64,
    clock: Clock,
    odometry: OdometrySum,
    /// The labels GET_TARGET answers.
    answered: Vec<String>,
    log: Option<LogWriter>,
    /// Commands given before the first frame, logged with it.
    pending: Vec<Command>,
    data: Option<PathBuf>,
}

impl SimRobot {
    pub fn new(
        world: World,
        seed: u64,
        driver: Driver,
        log: Option<&Path>,
    ) -> Result<SimRobot, RobotError> {
        let log = log
            .map(|p| LogWriter::create(p, &world, seed))
            .transpose()?;
        let answered = match driver {
            Driver::Program => world.labels.live.clone(),
            Driver::Joystick => world.labels.recorded.clone(),
        };
        Ok(SimRobot {
            sim: Simulator::new(world, seed, driver)?,
            driver,
            seed,
            clock: Clock::default(),
            odometry: OdometrySum::default(),
            answered,
            log,
            pending: Vec::new(),
            data: None,
        })
    }

    /// GET_TARGET then answers these labels too: an evaluation with learning frozen lets
    /// `<-` measure the program's errors.
    pub fn answering(mut self, labels: Vec<String>) -> SimRobot {
        for label in labels {
            if !self.answered.contains(&label) {
                self.answered.push(label);
            }
        }
        self
    }

    /// LOAD_DATA then loads this log instead of simulating the world's data set.
    pub fn with_dataset(mut self, path: PathBuf) -> SimRobot {
        self.data = Some(path);
        self
    }

    pub fn simulator(&self) -> &Simulator {
        &self.sim
    }

    fn read(&mut self, sensor: Sensor) {
        match self.clock.touch(sensor) {
            Step::Same => return,
            Step::Next if !self.sim.advance() => end_of_run(),
            Step::First | Step::Next => {}
        }
        self.odometry.add(self.sim.odometry());
        if let Some(log) = &mut self.log {
            let recorded = self.sim.world().labels.recorded.clone();
            let mut frame = self.sim.frame(0, &recorded);
            frame.commands = std::mem::take(&mut self.pending);
            if let Err(e) = log.write_frame(&frame) {
                panic!("{e}");
            }
        }
    }

    fn command(&mut self, command: Command) {
        match &mut self.log {
            Some(log) if self.clock.entered => {
                if let Err(e) = log.write_command(command) {
                    panic!("{e}");
                }
            }
            Some(_) => self.pending.push(command),
            None => {}
        }
    }

    fn is_joystick(&self) -> bool {
        self.driver == Driver::Joystick
    }
}

impl Robot for SimRobot {
    fn get_sonar(&mut self, scan: &mut [f32; SONAR_COUNT]) {
        self.read(Sensor::Sonar);
        *scan = self.sim.sonar();
    }

    fn get_odom(&mut self) -> Odometry {
        self.read(Sensor::Odometry);
        self.odometry.take()
    }

    fn get_image(&mut self, image: &mut [f32; IMAGE_LEN]) {
        self.read(Sensor::Image);
        *image = self.sim.image();
    }

    fn get_target(&mut self, name: &str) -> Option<f64> {
        if !self.clock.entered || !self.answered.iter().any(|n| n == name) {
            return None;
        }
        self.sim.label(name)
    }

    fn set_vel(&mut self, trans: f64, rot: f64) {
        self.sim.set_velocity(trans, rot);
        self.command(Command::SetVel {
            trans_cm_s: trans,
            rot_rad_s: rot,
        });
    }

    fn horn(&mut self) {
        self.command(Command::Horn);
        // While the joystick drives, the operator sounds the horn; the program's is only logged.
        if !self.is_joystick() {
            self.sim.horn();
        }
    }

    fn get_button(&mut self) -> bool {
        self.read(Sensor::Button);
        // The operator waits for the recipient; a program waiting too would stall the
        // recording, so it is told the button is pressed.
        self.is_joystick() || self.sim.take_button()
    }

    fn load_data(&mut self) -> Dataset {
        match &self.data {
            Some(path) => match Log::read(path) {
                Ok(log) => Dataset::from_log(&log),
                Err(e) => panic!("LOAD_DATA: {e}"),
            },
            None => Dataset::generate(self.sim.world(), self.seed),
        }
    }

    fn metrics(&self) -> RunMetrics {
        self.sim.metrics()
    }

    fn finish(&mut self) -> Result<(), RobotError> {
        match self.log.take() {
            Some(log) => Ok(log.finish()?),
            None => Ok(()),
        }
    }
}

/// Replays a log: the sensors give the recorded frames, GET_TARGET the recorded labels, the
/// run ends after the last frame. SET_VEL changes nothing, HORN is only counted, GET_BUTTON is
/// always true (nobody can come to a recording).
pub struct ReplayRobot {
    log: Log,
    cursor: usize,
    clock: Clock,
    odometry: OdometrySum,
    distance_cm: f64,
    deliveries: Vec<Delivery>,
    data: Option<PathBuf>,
}

impl ReplayRobot {
    pub fn open(path: &Path) -> Result<ReplayRobot, RobotError> {
        Ok(ReplayRobot::new(Log::read(path)?))
    }

    pub fn new(log: Log) -> ReplayRobot {
        ReplayRobot {
            log,
            cursor: 0,
            clock: Clock::default(),
            odometry: OdometrySum::default(),
            distance_cm: 0.0,
            deliveries: Vec::new(),
            data: None,
        }
    }

    /// LOAD_DATA then loads this log instead of the replayed one.
    pub fn with_dataset(mut self, path: PathBuf) -> ReplayRobot {
        self.data = Some(path);
        self
    }

    fn read(&mut self, sensor: Sensor) -> &Frame {
        match self.clock.touch(sensor) {
            Step::Same => {}
            Step::First if self.log.frames.is_empty() => end_of_run(),
            Step::First => self.odometry.add(self.log.frames[0].odometry),
            Step::Next if self.cursor + 1 >= self.log.frames.len() => end_of_run(),
            Step::Next => {
                let from = self.log.frames[self.cursor].truth;
                self.cursor += 1;
                let to = &self.log.frames[self.cursor];
                self.distance_cm += (to.truth.x - from.x).hypot(to.truth.y - from.y);
                self.odometry.add(to.odometry);
            }
        }
        &self.log.frames[self.cursor]
    }

    fn current(&self) -> Option<&Frame> {
        self.clock.entered.then(|| &self.log.frames[self.cursor])
    }
}

impl Robot for ReplayRobot {
    fn get_sonar(&mut self, scan: &mut [f32; SONAR_COUNT]) {
        *scan = self.read(Sensor::Sonar).sonar;
    }

    fn get_odom(&mut self) -> Odometry {
        self.read(Sensor::Odometry);
        self.odometry.take()
    }

    fn get_image(&mut self, image: &mut [f32; IMAGE_LEN]) {
        *image = self.read(Sensor::Image).image;
    }

    fn get_target(&mut self, name: &str) -> Option<f64> {
        self.current()?.labels.get(name).copied()
    }

    fn set_vel(&mut self, _trans: f64, _rot: f64) {}

    fn horn(&mut self) {
        if let Some(frame) = self.current() {
            let delivery = Delivery {
                time_s: frame.time_s,
                pose: frame.truth,
                location: location_at(&self.log.world, frame.truth),
                mission: None,
            };
            self.deliveries.push(delivery);
        }
    }

    fn get_button(&mut self) -> bool {
        self.read(Sensor::Button);
        true
    }

    fn load_data(&mut self) -> Dataset {
        match &self.data {
            Some(path) => match Log::read(path) {
                Ok(log) => Dataset::from_log(&log),
                Err(e) => panic!("LOAD_DATA: {e}"),
            },
            None => Dataset::from_log(&self.log),
        }
    }

    fn metrics(&self) -> RunMetrics {
        let frame = self.current();
        RunMetrics {
            time_s: frame.map_or(0.0, |f| f.time_s),
            frames: frame.map_or(0, |f| f.index + 1),
            pose: frame.map_or(Pose::default(), |f| f.truth),
            distance_cm: self.distance_cm,
            collisions: 0,
            deliveries: self.deliveries.clone(),
            missions: Vec::new(),
        }
    }

    fn finish(&mut self) -> Result<(), RobotError> {
        Ok(())
    }
}

/// One record of LOAD_DATA's data set: the fields of Table 4's `data[n]` (less `landmark`,
/// which the program adds), with C's types.
#[derive(Debug, Clone, PartialEq)]
pub struct DataRecord {
    /// 1 for the first record of an episode.
    pub new_episode_flag: i32,
    pub episode_num: i32,
    /// The blocks of the world's `dataset.features`, in order (164 values for the default
    /// sonar, gray, column_rgb, row_brightness).
    pub sensor_data: Vec<f32>,
    /// Odometry since the previous record (rad, cm).
    pub rotation: f32,
    pub transl: f32,
    /// Where the record was taken (cm, cm, rad in [0, 2π)).
    pub target: PoseTarget,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseTarget {
    pub x: f32,
    pub y: f32,
    pub theta: f32,
}

/// LOAD_DATA's result: `data`, `num_data` (= `records.len()`) and the bounds of the robot's
/// pose (the corridor with its recesses, cm).
#[derive(Debug, Clone, PartialEq)]
pub struct Dataset {
    pub records: Vec<DataRecord>,
    pub min_x: f32,
    pub max_x: f32,
    pub min_y: f32,
    pub max_y: f32,
}

impl Dataset {
    pub fn from_log(log: &Log) -> Dataset {
        Dataset::from_frames(&log.world, &log.frames)
    }

    /// Each frame becomes a record; a frame whose episode differs from the previous one's
    /// starts an episode.
    pub fn from_frames(world: &World, frames: &[Frame]) -> Dataset {
        let g = world.geometry();
        let records = frames
            .iter()
            .enumerate()
            .map(|(i, f)| DataRecord {
                new_episode_flag: i32::from(i == 0 || frames[i - 1].episode != f.episode),
                episode_num: f.episode as i32,
                sensor_data: features(&world.dataset.features, f),
                rotation: f.odometry.rotation,
                transl: f.odometry.transl,
                target: PoseTarget {
                    x: f.truth.x as f32,
                    y: f.truth.y as f32,
                    theta: f.truth.theta as f32,
                },
            })
            .collect();
        Dataset {
            records,
            min_x: g.min_x as f32,
            max_x: g.max_x as f32,
            min_y: g.min_y as f32,
            max_y: g.max_y as f32,
        }
    }

    /// Simulates the world's `dataset`: episodes of `frames` frames each, the joystick driving
    /// to random points from a random start, without the carrier.
    pub fn generate(world: &World, seed: u64) -> Dataset {
        let mut world = world.clone();
        world.missions.clear();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(DATASET_STREAM);
        let (w, l, r) = (
            world.corridor.width_cm,
            world.corridor.length_cm,
            world.robot.radius_cm,
        );
        let mut frames = Vec::new();
        for episode in 0..world.dataset.episodes {
            let mut sim = Simulator::new(world.clone(), rng.next_u64(), Driver::Joystick)
                .expect("the world was validated");
            sim.set_pose(Pose {
                x: rng.random_range(r + 20.0..w - r - 20.0),
                y: rng.random_range(r + 50.0..l - r - 50.0),
                theta: rng.random_range(0.0..TAU),
            });
            for k in 0..world.dataset.frames {
                if k > 0 && !sim.advance() {
                    break;
                }
                frames.push(sim.frame(episode, &[]));
            }
        }
        Dataset::from_frames(&world, &frames)
    }
}

const DATASET_STREAM: u64 = 9;

fn features(list: &[Feature], frame: &Frame) -> Vec<f32> {
    let img = &frame.image;
    let gray = |p: usize| (img[3 * p] + img[3 * p + 1] + img[3 * p + 2]) / 3.0;
    let mut out = Vec::with_capacity(list.iter().map(|f| f.size()).sum());
    for feature in list {
        match feature {
            Feature::Sonar => out.extend_from_slice(&frame.sonar),
            Feature::Image => out.extend_from_slice(img),
            Feature::Gray => out.extend((0..IMAGE_LEN / 3).map(gray)),
            Feature::ColumnRgb => {
                for col in 0..IMAGE_WIDTH {
                    for ch in 0..3 {
                        let sum: f32 = (0..IMAGE_WIDTH)
                            .map(|row| img[(row * IMAGE_WIDTH + col) * 3 + ch])
                            .sum();
                        out.push(sum / IMAGE_WIDTH as f32);
                    }
                }
            }
            Feature::RowBrightness => {
                for row in 0..IMAGE_WIDTH {
                    let sum: f32 = (0..IMAGE_WIDTH)
                        .map(|col| gray(row * IMAGE_WIDTH + col))
                        .sum();
                    out.push(sum / IMAGE_WIDTH as f32);
                }
            }
        }
    }
    out
}

/// Records a log without a program: the joystick drives through the world's missions (or to
/// random points if it has none) until they are over, the time limit, or `max_frames`.
pub fn record(
    world: World,
    seed: u64,
    path: &Path,
    max_frames: Option<u64>,
) -> Result<RunMetrics, RobotError> {
    let mut writer = LogWriter::create(path, &world, seed)?;
    let recorded = world.labels.recorded.clone();
    let mut sim = Simulator::new(world, seed, Driver::Joystick)?;
    loop {
        writer.write_frame(&sim.frame(0, &recorded))?;
        if max_frames.is_some_and(|n| sim.frame_index() + 1 >= n) || !sim.advance() {
            break;
        }
    }
    writer.finish()?;
    Ok(sim.metrics())
}

/// The backend the environment asks for:
///
/// - `CES_ROBOT`: `sim` (default; closed loop), `record` (the joystick drives, the log is
///   written) or `replay`;
/// - `CES_WORLD`: the world file (sim, record);
/// - `CES_SEED`: the seed, an unsigned integer (default 0);
/// - `CES_LOG`: the log to write (sim: optional; record: required) or to replay;
/// - `CES_DATA`: a log for LOAD_DATA to load instead of the default data set.
pub fn robot_from_env() -> Result<Box<dyn Robot>, RobotError> {
    let var = |name: &str| std::env::var_os(name).map(PathBuf::from);
    let mode = std::env::var("CES_ROBOT").unwrap_or_else(|_| "sim".into());
    let seed = match std::env::var("CES_SEED") {
        Ok(s) => s.parse::<u64>().map_err(|_| {
            RobotError::Config(format!("CES_SEED=`{s}` is not an unsigned integer"))
        })?,
        Err(_) => 0,
    };
    let world = || -> Result<World, RobotError> {
        let path = var("CES_WORLD")
            .ok_or_else(|| RobotError::Config(format!("CES_ROBOT={mode} needs CES_WORLD")))?;
        Ok(World::load(&path)?)
    };
    let log = var("CES_LOG");
    let data = var("CES_DATA");
    match mode.as_str() {
        "sim" | "record" => {
            let driver = if mode == "sim" {
                Driver::Program
            } else {
                Driver::Joystick
            };
            let world = world()?;
            if driver == Driver::Joystick && log.is_none() {
                return Err(RobotError::Config("CES_ROBOT=record needs CES_LOG".into()));
            }
            let robot = SimRobot::new(world, seed, driver, log.as_deref())?;
            Ok(Box::new(match data {
                Some(d) => robot.with_dataset(d),
                None => robot,
            }))
        }
        "replay" => {
            let path =
                log.ok_or_else(|| RobotError::Config("CES_ROBOT=replay needs CES_LOG".into()))?;
            let robot = ReplayRobot::open(&path)?;
            Ok(Box::new(match data {
                Some(d) => robot.with_dataset(d),
                None => robot,
            }))
        }
        other => Err(RobotError::Config(format!(
            "CES_ROBOT=`{other}`: expected sim, record or replay"
        ))),
    }
}
