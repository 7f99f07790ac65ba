//! The simulated world: a round robot driving in the corridor by unicycle kinematics, wheel
//! odometry with systematic and random errors, people walking up and down, and the postal
//! carrier visiting as the mission list says. Time advances in frames of `sim.frame_s`, each
//! integrated in `sim.substeps` steps.
//!
//! Determinism: every random draw comes from a ChaCha8 stream keyed by the seed. Motion, people,
//! visits and the button use one sequential stream each, drawn every step whatever the program
//! reads; sonar and camera noise use a stream positioned at the frame's index, so a frame's
//! readings do not depend on which sensors were read before it.

use super::camera::{
    self, normal, uniform, Appearance, Backdrop, Figure, Lighting, Scenery, Visit,
};
use super::geom::{wrap_angle, Segment, Vec2};
use super::log::Frame;
use super::sonar::{self, Circle};
use super::world::{Gesture, World, WorldError, RANDOM_POINT_CLEAR_CM};
use super::{Odometry, Pose, IMAGE_LEN, SONAR_COUNT};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, VecDeque};
use std::f64::consts::{PI, TAU};

/// Who moves the robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Driver {
    /// The program, through SET_VEL: the closed loop.
    Program,
    /// A simulated operator with a joystick, who knows where the robot is and which gesture the
    /// carrier showed, drives it through the missions (or, with no missions, to random points);
    /// the program's SET_VEL is ignored.
    Joystick,
}

/// What happened in a run, for evaluation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunMetrics {
    pub time_s: f64,
    pub frames: u64,
    /// The true pose now.
    pub pose: Pose,
    pub distance_cm: f64,
    /// Times the robot ran into a wall or a person (each contact counted once).
    pub collisions: u32,
    /// Every HORN, with where the robot was.
    pub deliveries: Vec<Delivery>,
    pub missions: Vec<MissionRecord>,
}

/// One HORN.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Delivery {
    pub time_s: f64,
    pub pose: Pose,
    /// "A", "B" or "home" if the robot was within `rules.delivery_radius_cm` of it (the nearest
    /// if several), else none.
    pub location: Option<String>,
    /// The visit under way (index into the mission list), if any.
    pub mission: Option<usize>,
}

/// One visit of the carrier.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MissionRecord {
    pub gesture: Gesture,
    pub arrived_s: Option<f64>,
    pub closed_s: Option<f64>,
}

const STREAM_MOTION: u64 = 1;
const STREAM_PEOPLE: u64 = 2;
const STREAM_VISITS: u64 = 3;
const STREAM_BUTTON: u64 = 4;
const STREAM_JOYSTICK: u64 = 5;
const STREAM_SONAR: u64 = 6;
const STREAM_CAMERA: u64 = 7;

fn stream(seed: u64, id: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(id);
    rng
}

/// The stream for one frame's readings: 2^24 words per frame are far more than a frame draws.
fn frame_stream(seed: u64, id: u64, frame: u64) -> ChaCha8Rng {
    let mut rng = stream(seed, id);
    rng.set_word_pos(u128::from(frame) << 24);
    rng
}

/// How close the robot's rim must stay to what it ran into for the contact to go on.
const CONTACT_CM: f64 = 2.0;

struct Walker {
    pos: Vec2,
    /// +1 walking towards larger y, -1 towards smaller.
    dir: f64,
    speed: f64,
    pause_until: f64,
    look: Appearance,
}

enum Phase {
    Waiting {
        until: f64,
    },
    Present {
        at: Vec2,
        visit: Visit,
        since: f64,
        robot_then: Vec2,
    },
    Away {
        arrived: f64,
        home_since: Option<f64>,
    },
    Done,
}

/// How far apart the operator's weaving points are.
const WEAVE_SPACING_CM: f64 = 150.0;

enum Task {
    Until(f64),
    GoTo(Vec2),
    Face(f64),
    Honk,
    AwaitButton,
}

struct Joystick {
    plan: VecDeque<Task>,
    wobble: f64,
    rng: ChaCha8Rng,
    planned: Option<usize>,
}

/// The camera picture of a frame with its gesture labels.
struct View {
    image: [f32; IMAGE_LEN],
    left: bool,
    right: bool,
}

pub struct Simulator {
    world: World,
    walls: Vec<Segment>,
    scenery: Option<Scenery>,
    seed: u64,
    frame: u64,
    time: f64,
    pose: Pose,
    command: (f64, f64),
    /// In a collision: stalled against something and not clear of everything since.
    touching: bool,
    last_speed: f64,
    walkers: Vec<Walker>,
    motion_rng: ChaCha8Rng,
    people_rng: ChaCha8Rng,
    visit_rng: ChaCha8Rng,
    button_rng: ChaCha8Rng,
    frame_odometry: (f64, f64),
    mission: usize,
    phase: Phase,
    lighting: Lighting,
    button_at: Option<f64>,
    button: bool,
    joystick: Option<Joystick>,
    metrics: RunMetrics,
    sonar_cache: Option<[f32; SONAR_COUNT]>,
    view_cache: Option<View>,
}

impl Simulator {
    /// The world at time 0, frame 0, the robot at home.
    pub fn new(world: World, seed: u64, driver: Driver) -> Result<Simulator, WorldError> {
        world.validate()?;
        let walls = world.geometry().walls;
        let scenery = Scenery::new(&world);
        let home = &world.locations.home;
        let pose = Pose {
            x: home.x_cm,
            y: home.y_cm,
            theta: home.heading_deg.to_radians().rem_euclid(TAU),
        };
        let mut people_rng = stream(seed, STREAM_PEOPLE);
        let walkers = (0..world.people.count)
            .map(|_| spawn_walker(&world, pose, &mut people_rng))
            .collect();
        let mut visit_rng = stream(seed, STREAM_VISITS);
        let lighting = Lighting::draw(&world.camera, &mut visit_rng);
        let phase = match world.missions.first() {
            Some(m) => Phase::Waiting { until: m.wait_s },
            None => Phase::Done,
        };
        let metrics = RunMetrics {
            time_s: 0.0,
            frames: 1,
            pose,
            distance_cm: 0.0,
            collisions: 0,
            deliveries: Vec::new(),
            missions: world
                .missions
                .iter()
                .map(|m| MissionRecord {
                    gesture: m.gesture,
                    arrived_s: None,
                    closed_s: None,
                })
                .collect(),
        };
        let joystick = (driver == Driver::Joystick).then(|| Joystick {
            plan: VecDeque::new(),
            wobble: 0.0,
            rng: stream(seed, STREAM_JOYSTICK),
            planned: None,
        });
        Ok(Simulator {
            world,
            walls,
            scenery,
            seed,
            frame: 0,
            time: 0.0,
            pose,
            command: (0.0, 0.0),
            touching: false,
            last_speed: 0.0,
            walkers,
            motion_rng: stream(seed, STREAM_MOTION),
            people_rng,
            visit_rng,
            button_rng: stream(seed, STREAM_BUTTON),
            frame_odometry: (0.0, 0.0),
            mission: 0,
            phase,
            lighting,
            button_at: None,
            button: false,
            joystick,
            metrics,
            sonar_cache: None,
            view_cache: None,
        })
    }

    pub fn world(&self) -> &World {
        &self.world
    }

    /// Whether the carrier is in front of the robot now (showing his gesture).
    pub(crate) fn carrier_present(&self) -> bool {
        matches!(self.phase, Phase::Present { .. })
    }

    /// The current frame's index (0 at the start).
    pub fn frame_index(&self) -> u64 {
        self.frame
    }

    /// Simulated seconds since the start.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The true pose.
    pub fn pose(&self) -> Pose {
        self.pose
    }

    /// Puts the robot somewhere else (a new episode, a test), without odometry.
    pub fn set_pose(&mut self, pose: Pose) {
        self.pose = Pose {
            theta: pose.theta.rem_euclid(TAU),
            ..pose
        };
        self.sonar_cache = None;
        self.view_cache = None;
    }

    /// Whether the run is over: the time limit reached, or every visit of a non-empty mission
    /// list over.
    pub fn ended(&self) -> bool {
        self.time >= self.world.sim.max_time_s - 1e-9
            || (!self.world.missions.is_empty() && matches!(self.phase, Phase::Done))
    }

    /// Moves on to the next frame; false (and nothing happens) once the run is over.
    pub fn advance(&mut self) -> bool {
        if self.ended() {
            return false;
        }
        let sim = &self.world.sim;
        let steps = sim.substeps;
        let h = sim.frame_s / f64::from(steps);
        let start = self.frame as f64 * sim.frame_s;
        self.frame_odometry = (0.0, 0.0);
        for k in 0..steps {
            self.step(h);
            self.time = start + f64::from(k + 1) * h;
        }
        self.frame += 1;
        self.sonar_cache = None;
        self.view_cache = None;
        true
    }

    /// The odometry measured while entering the current frame (zero in frame 0).
    pub fn odometry(&self) -> Odometry {
        Odometry {
            rotation: self.frame_odometry.0 as f32,
            transl: self.frame_odometry.1 as f32,
        }
    }

    /// The current frame's sonar readings (cm).
    pub fn sonar(&mut self) -> [f32; SONAR_COUNT] {
        if let Some(scan) = self.sonar_cache {
            return scan;
        }
        let mut rng = frame_stream(self.seed, STREAM_SONAR, self.frame);
        let people = self.obstacles();
        let scan = sonar::scan(
            &self.world.sonar,
            &self.walls,
            &people,
            self.pose,
            self.world.robot.radius_cm,
            &mut rng,
        );
        self.sonar_cache = Some(scan);
        scan
    }

    /// The current frame's camera image.
    pub fn image(&mut self) -> [f32; IMAGE_LEN] {
        self.view().image
    }

    /// The ground truth called `name` (one of [`TARGETS`](super::TARGETS)) for the current
    /// frame: `alpha_target` = heading mod π (Section 4.1: α = θ mod π, and it turns with the
    /// odometry's rotation), `theta_target` the heading in [0, 2π), `x_target`, `y_target` in
    /// cm, `target_left`/`target_right` 1 when the carrier is in the picture with that hand
    /// raised, else 0.
    pub fn label(&mut self, name: &str) -> Option<f64> {
        let on = |b: bool| if b { 1.0 } else { 0.0 };
        match name {
            "alpha_target" => Some(self.pose.theta.rem_euclid(PI)),
            "theta_target" => Some(self.pose.theta),
            "x_target" => Some(self.pose.x),
            "y_target" => Some(self.pose.y),
            "target_left" => Some(on(self.view().left)),
            "target_right" => Some(on(self.view().right)),
            _ => None,
        }
    }

    /// The whole current frame, with the labels named.
    pub fn frame(&mut self, episode: u32, labels: &[String]) -> Frame {
        let labels: BTreeMap<String, f64> = labels
            .iter()
            .filter_map(|name| self.label(name).map(|v| (name.clone(), v)))
            .collect();
        Frame {
            index: self.frame,
            episode,
            time_s: self.time,
            truth: self.pose,
            sonar: self.sonar(),
            odometry: self.odometry(),
            image: self.image(),
            labels,
            commands: Vec::new(),
        }
    }

    /// SET_VEL: held until changed, clamped to the robot's limits. Ignored while the joystick
    /// drives.
    pub fn set_velocity(&mut self, trans: f64, rot: f64) {
        if self.joystick.is_none() {
            self.command = (trans, rot);
        }
    }

    /// HORN: logs a delivery where the robot is, and the recipient will press the button.
    pub fn horn(&mut self) {
        let location = location_at(&self.world, self.pose);
        let mission = matches!(self.phase, Phase::Present { .. } | Phase::Away { .. })
            .then_some(self.mission);
        self.metrics.deliveries.push(Delivery {
            time_s: self.time,
            pose: self.pose,
            location,
            mission,
        });
        let delay = uniform(&mut self.button_rng, self.world.rules.button_delay_s);
        self.button_at = Some(self.time + delay);
    }

    /// GET_BUTTON: whether the button was pressed since it was last read.
    pub fn take_button(&mut self) -> bool {
        std::mem::take(&mut self.button)
    }

    pub fn metrics(&self) -> RunMetrics {
        RunMetrics {
            time_s: self.time,
            frames: self.frame + 1,
            pose: self.pose,
            ..self.metrics.clone()
        }
    }

    fn step(&mut self, h: f64) {
        if self.joystick.is_some() {
            self.drive(h);
        }
        self.move_robot(h);
        self.move_people(h);
        self.update_visit();
        if self.button_at.is_some_and(|at| self.time + h >= at) {
            self.button_at = None;
            self.button = true;
        }
    }

    fn move_robot(&mut self, h: f64) {
        let spec = &self.world.robot;
        let max_rot = spec.max_rot_deg_s.to_radians();
        let trans = self
            .command
            .0
            .clamp(-spec.max_trans_cm_s, spec.max_trans_cm_s);
        let rot = self.command.1.clamp(-max_rot, max_rot);
        let turn = rot * h;
        let ds = trans * h;
        let from = Vec2::new(self.pose.x, self.pose.y);
        let to = from + Vec2::unit(self.pose.theta + turn / 2.0) * ds;
        let moved = if ds != 0.0 && self.collides(from, to) {
            // One collision per contact: a robot that creeps after a person stepping aside,
            // stalling on every other step, still touches the same person.
            if !self.touching {
                self.metrics.collisions += 1;
            }
            self.touching = true;
            0.0
        } else {
            if ds != 0.0 {
                self.pose.x = to.x;
                self.pose.y = to.y;
                // The collision ends once the robot is clear of everything.
                self.touching = self.touching && self.touches(to);
            }
            ds
        };
        self.pose.theta = (self.pose.theta + turn).rem_euclid(TAU);
        self.metrics.distance_cm += moved.abs();
        self.last_speed = moved.abs() / h;
        // A stalled robot's wheels do not turn, so its odometry sees no motion either.
        let o = &self.world.odometry;
        let rng = &mut self.motion_rng;
        let transl_sd = o.transl_sd_cm_per_sqrt_m * (moved.abs() / 100.0).sqrt();
        let measured_transl = moved * (1.0 + o.transl_scale) + transl_sd * normal(rng);
        let rot_var = o.rot_sd_deg_per_sqrt_rad.to_radians().powi(2) * turn.abs()
            + o.rot_sd_deg_per_sqrt_m.to_radians().powi(2) * moved.abs() / 100.0;
        let measured_rot = turn * (1.0 + o.rot_scale)
            + o.rot_drift_deg_per_m.to_radians() * moved / 100.0
            + rot_var.sqrt() * normal(rng);
        self.frame_odometry.0 += measured_rot;
        self.frame_odometry.1 += measured_transl;
    }

    /// Whether moving the robot from `from` to `to` runs it into something. A move that takes
    /// it away from something it already touches is allowed, so it can back off.
    fn collides(&self, from: Vec2, to: Vec2) -> bool {
        let r = self.world.robot.radius_cm;
        let walls = self.walls.iter().any(|w| {
            let d = w.distance_to(to);
            d < r && d < w.distance_to(from)
        });
        walls
            || self.obstacles().iter().any(|p| {
                let d = (to - p.centre).norm();
                d < r + p.radius && d < (from - p.centre).norm()
            })
    }

    /// Whether the robot at `at` touches a wall or a person (within `CONTACT_CM`).
    fn touches(&self, at: Vec2) -> bool {
        let r = self.world.robot.radius_cm + CONTACT_CM;
        self.walls.iter().any(|w| w.distance_to(at) < r)
            || self
                .obstacles()
                .iter()
                .any(|p| (at - p.centre).norm() < r + p.radius)
    }

    /// The people as sonar and collision obstacles: the walkers and a present carrier.
    fn obstacles(&self) -> Vec<Circle> {
        let radius = self.world.people.radius_cm;
        let mut circles: Vec<Circle> = self
            .walkers
            .iter()
            .map(|w| Circle {
                centre: w.pos,
                radius,
            })
            .collect();
        if let Phase::Present { at, .. } = self.phase {
            circles.push(Circle {
                centre: at,
                radius: self.world.carrier.radius_cm,
            });
        }
        circles
    }

    fn move_people(&mut self, h: f64) {
        let p = &self.world.people;
        let width = self.world.corridor.width_cm;
        let len = self.world.corridor.length_cm;
        let robot = Vec2::new(self.pose.x, self.pose.y);
        let reach = self.world.robot.radius_cm + p.radius_cm;
        let (x_lo, x_hi) = (p.radius_cm + 5.0, width - p.radius_cm - 5.0);
        for w in &mut self.walkers {
            if self.time < w.pause_until {
                continue;
            }
            if self.people_rng.random_bool((p.pause_per_s * h).min(1.0)) {
                w.pause_until = self.time + uniform(&mut self.people_rng, p.pause_s);
                continue;
            }
            let rel = robot - w.pos;
            let ahead = rel.y * w.dir;
            let step = w.speed * h;
            let clear = reach + 10.0;
            if ahead > -reach && ahead < p.yield_cm + reach && rel.x.abs() < clear {
                // Step aside, away from the robot, or to its other side if the wall leaves no
                // room to pass on this one. Deciding by the room, not by the next step, keeps a
                // walker at the wall from stepping to and fro in front of a waiting robot.
                let room_west = robot.x - x_lo >= clear;
                let room_east = x_hi - robot.x >= clear;
                let side = if room_west && (rel.x > 0.0 || !room_east) {
                    -1.0
                } else {
                    1.0
                };
                w.pos.x = (w.pos.x + side * step).clamp(x_lo, x_hi);
            } else {
                w.pos.y += w.dir * step;
                if w.pos.y > len - p.end_margin_cm {
                    w.dir = -1.0;
                } else if w.pos.y < p.end_margin_cm {
                    w.dir = 1.0;
                }
            }
        }
    }

    fn update_visit(&mut self) {
        let here = Vec2::new(self.pose.x, self.pose.y);
        let now = self.time;
        let rules = &self.world.rules;
        match &mut self.phase {
            Phase::Waiting { until } if now >= *until => {
                let m = &self.world.missions[self.mission];
                let c = &self.world.carrier;
                let visit = Visit::draw(c, m.gesture, &mut self.visit_rng);
                self.lighting = Lighting::draw(&self.world.camera, &mut self.visit_rng);
                let d = uniform(&mut self.visit_rng, c.distance_cm);
                let lateral = uniform(&mut self.visit_rng, c.lateral_cm);
                let spot = here
                    + Vec2::unit(self.pose.theta) * d
                    + Vec2::unit(self.pose.theta + PI / 2.0) * lateral;
                let (w, l) = (self.world.corridor.width_cm, self.world.corridor.length_cm);
                let at = Vec2::new(
                    spot.x.clamp(c.radius_cm + 1.0, w - c.radius_cm - 1.0),
                    spot.y.clamp(c.radius_cm + 1.0, l - c.radius_cm - 1.0),
                );
                self.metrics.missions[self.mission].arrived_s = Some(now);
                self.phase = Phase::Present {
                    at,
                    visit,
                    since: now,
                    robot_then: here,
                };
            }
            Phase::Present {
                since, robot_then, ..
            } => {
                let show = self.world.missions[self.mission].show_s;
                if now >= *since + show || (here - *robot_then).norm() > rules.leave_when_moved_cm {
                    self.phase = Phase::Away {
                        arrived: *since,
                        home_since: None,
                    };
                }
            }
            Phase::Away {
                arrived,
                home_since,
            } => {
                let home = Vec2::new(
                    self.world.locations.home.x_cm,
                    self.world.locations.home.y_cm,
                );
                let resting = (here - home).norm() <= rules.home_radius_cm && self.last_speed < 1.0;
                *home_since = if resting {
                    home_since.or(Some(now))
                } else {
                    None
                };
                let rested = home_since.is_some_and(|s| now - s >= rules.home_dwell_s);
                if rested || now - *arrived >= rules.timeout_s {
                    self.metrics.missions[self.mission].closed_s = Some(now);
                    self.mission += 1;
                    self.phase = match self.world.missions.get(self.mission) {
                        Some(m) => Phase::Waiting {
                            until: now + m.wait_s,
                        },
                        None => Phase::Done,
                    };
                }
            }
            Phase::Waiting { .. } | Phase::Done => {}
        }
    }

    fn view(&mut self) -> &View {
        if self.view_cache.is_none() {
            let mut rng = frame_stream(self.seed, STREAM_CAMERA, self.frame);
            let here = Vec2::new(self.pose.x, self.pose.y);
            let forward = Vec2::unit(self.pose.theta);
            let left = Vec2::unit(self.pose.theta + PI / 2.0);
            let lowered = -80.0;
            let mut figures: Vec<Figure> = self
                .walkers
                .iter()
                .map(|w| Figure {
                    depth: (w.pos - here).dot(forward),
                    lateral: (w.pos - here).dot(left),
                    look: w.look,
                    left_arm_deg: lowered,
                    right_arm_deg: lowered,
                })
                .collect();
            let mut labels = (false, false);
            if let Phase::Present { at, visit, .. } = &self.phase {
                let c = &self.world.carrier;
                let (left_arm_deg, right_arm_deg) = visit.arms(c, &mut rng);
                let depth = (*at - here).dot(forward);
                let lateral = (*at - here).dot(left) + c.sway_cm * normal(&mut rng);
                if camera::in_view(&self.world.camera, depth, lateral) {
                    labels = (visit.gesture.left(), visit.gesture.right());
                }
                figures.push(Figure {
                    depth,
                    lateral,
                    look: visit.look,
                    left_arm_deg,
                    right_arm_deg,
                });
            }
            let backdrop = Backdrop::at(self.scenery.as_ref(), self.pose);
            let image = camera::render(
                &self.world.camera,
                &self.lighting,
                &figures,
                backdrop,
                &mut rng,
            );
            self.view_cache = Some(View {
                image,
                left: labels.0,
                right: labels.1,
            });
        }
        self.view_cache.as_ref().expect("just filled")
    }

    /// The simulated operator: plans from what he knows, then steers.
    fn drive(&mut self, h: f64) {
        let mut js = self.joystick.take().expect("driving with a joystick");
        if js.plan.is_empty() {
            if self.world.missions.is_empty() {
                let (w, l, r) = (
                    self.world.corridor.width_cm,
                    self.world.corridor.length_cm,
                    self.world.robot.radius_cm,
                );
                let (lo, hi) = (r + RANDOM_POINT_CLEAR_CM, l - r - RANDOM_POINT_CLEAR_CM);
                let cross = self.world.joystick.cross_cm;
                let x = js.rng.random_range(r + 30.0..w - r - 30.0);
                let y = if cross == 0.0 {
                    js.rng.random_range(lo..hi)
                } else if self.pose.y < l / 2.0 {
                    js.rng.random_range(l / 2.0 + cross..hi)
                } else {
                    js.rng.random_range(lo..l / 2.0 - cross)
                };
                js.plan.push_back(Task::GoTo(Vec2::new(x, y)));
            } else if let Phase::Present { visit, .. } = &self.phase {
                if js.planned != Some(self.mission) && visit.gesture != Gesture::None {
                    js.planned = Some(self.mission);
                    self.plan_delivery(&mut js, visit.gesture);
                }
            }
        }
        let spec = self.world.joystick.clone();
        let turn_max = spec.turn_deg_s.to_radians();
        let sd = spec.wobble_deg_s.to_radians();
        js.wobble += -js.wobble / spec.wobble_tau_s * h
            + sd * (2.0 * h / spec.wobble_tau_s).sqrt() * normal(&mut js.rng);
        let here = Vec2::new(self.pose.x, self.pose.y);
        self.command = (0.0, 0.0);
        while let Some(task) = js.plan.front() {
            let done = match *task {
                Task::Until(t) => self.time >= t,
                Task::GoTo(goal) => {
                    let to = goal - here;
                    if to.norm() < spec.arrive_cm {
                        true
                    } else {
                        let err = wrap_angle(to.y.atan2(to.x) - self.pose.theta);
                        let rot = (spec.gain * err).clamp(-turn_max, turn_max) + js.wobble;
                        let clear = !self.someone_ahead(spec.stop_cm);
                        let trans = if err.abs() < 30f64.to_radians() && clear {
                            spec.speed_cm_s
                        } else {
                            0.0
                        };
                        self.command = (trans, rot);
                        false
                    }
                }
                Task::Face(heading) => {
                    let err = wrap_angle(heading - self.pose.theta);
                    self.command = (0.0, (spec.gain * err).clamp(-turn_max, turn_max));
                    err.abs() < 2f64.to_radians()
                }
                Task::Honk => {
                    self.horn();
                    true
                }
                Task::AwaitButton => self.take_button(),
            };
            if !done {
                break;
            }
            self.command = (0.0, 0.0);
            js.plan.pop_front();
        }
        self.joystick = Some(js);
    }

    fn plan_delivery(&self, js: &mut Joystick, gesture: Gesture) {
        let loc = &self.world.locations;
        js.plan
            .push_back(Task::Until(self.time + self.world.joystick.react_s));
        let home = Vec2::new(loc.home.x_cm, loc.home.y_cm);
        let mut from = home;
        for (wanted, place) in [(gesture.left(), &loc.a), (gesture.right(), &loc.b)] {
            if wanted {
                let to = Vec2::new(place.x_cm, place.y_cm);
                self.plan_drive(js, from, to);
                js.plan.push_back(Task::Honk);
                js.plan.push_back(Task::AwaitButton);
                from = to;
            }
        }
        self.plan_drive(js, from, home);
        js.plan
            .push_back(Task::Face(loc.home.heading_deg.to_radians()));
    }

    /// Drives from `from` to `to`, weaving: every `WEAVE_SPACING_CM` through a point up to
    /// `joystick.weave_cm` to either side of the straight line (kept clear of the walls).
    fn plan_drive(&self, js: &mut Joystick, from: Vec2, to: Vec2) {
        let weave = self.world.joystick.weave_cm;
        let legs = ((to - from).norm() / WEAVE_SPACING_CM).floor().max(1.0) as usize;
        let margin = self.world.robot.radius_cm + 30.0;
        let (lo, hi) = (margin, self.world.corridor.width_cm - margin);
        for k in 1..legs {
            let along = from + (to - from) * (k as f64 / legs as f64);
            let offset = if weave > 0.0 {
                js.rng.random_range(-weave..weave)
            } else {
                0.0
            };
            let x = (along.x + offset).clamp(lo.min(hi), hi.max(lo));
            js.plan.push_back(Task::GoTo(Vec2::new(x, along.y)));
        }
        js.plan.push_back(Task::GoTo(to));
    }

    fn someone_ahead(&self, gap: f64) -> bool {
        let here = Vec2::new(self.pose.x, self.pose.y);
        let forward = Vec2::unit(self.pose.theta);
        let left = Vec2::unit(self.pose.theta + PI / 2.0);
        let r = self.world.robot.radius_cm;
        self.obstacles().iter().any(|p| {
            let rel = p.centre - here;
            let reach = r + p.radius;
            let depth = rel.dot(forward);
            depth > 0.0 && depth < gap + reach && rel.dot(left).abs() < reach + 5.0
        })
    }
}

fn spawn_walker(world: &World, robot: Pose, rng: &mut ChaCha8Rng) -> Walker {
    let p = &world.people;
    let (width, len) = (world.corridor.width_cm, world.corridor.length_cm);
    let (x_lo, x_hi) = (p.radius_cm + 5.0, width - p.radius_cm - 5.0);
    let (y_lo, y_hi) = (
        p.end_margin_cm,
        (len - p.end_margin_cm).max(p.end_margin_cm),
    );
    // Not on top of the robot; a corridor too short to avoid it takes the last draw.
    let mut pos = Vec2::new(0.0, 0.0);
    for _ in 0..100 {
        pos = Vec2::new(uniform(rng, [x_lo, x_hi]), uniform(rng, [y_lo, y_hi]));
        if (pos - Vec2::new(robot.x, robot.y)).norm() > 150.0 {
            break;
        }
    }
    let dir = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
    let speed = uniform(rng, p.speed_cm_s);
    let c = &world.carrier;
    let look = Appearance::draw(
        &p.shirts,
        &p.trousers,
        &c.skin,
        c.colour_jitter,
        c.height_scale,
        rng,
    );
    Walker {
        pos,
        dir,
        speed,
        pause_until: 0.0,
        look,
    }
}

/// The location ("A", "B", "home") within `rules.delivery_radius_cm` of `pose`, the nearest if
/// several.
pub(crate) fn location_at(world: &World, pose: Pose) -> Option<String> {
    let here = Vec2::new(pose.x, pose.y);
    let loc = &world.locations;
    [
        ("A", loc.a.x_cm, loc.a.y_cm),
        ("B", loc.b.x_cm, loc.b.y_cm),
        ("home", loc.home.x_cm, loc.home.y_cm),
    ]
    .into_iter()
    .map(|(name, x, y)| (name, (Vec2::new(x, y) - here).norm()))
    .filter(|&(_, d)| d <= world.rules.delivery_radius_cm)
    .min_by(|a, b| a.1.total_cmp(&b.1))
    .map(|(name, _)| name.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn creeping_after_a_person_who_steps_away_is_one_collision() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../programs/worlds/corridor.toml");
        let mut world = World::load(&path).unwrap();
        world.people.count = 1;
        world.missions.clear();
        let mut sim = Simulator::new(world, 3, Driver::Program).unwrap();
        let start = Vec2::new(sim.pose.x, sim.pose.y);
        let ahead = Vec2::unit(sim.pose.theta);
        let gap = sim.world.robot.radius_cm + sim.world.people.radius_cm;
        // A person standing 30 cm beyond touching distance, straight ahead.
        let mut person = start + ahead * (gap + 30.0);
        sim.set_velocity(20.0, 0.0);
        for _ in 0..20 {
            sim.walkers[0].pos = person;
            sim.walkers[0].pause_until = f64::INFINITY;
            assert!(sim.advance());
            // Each frame he steps 2 cm further: the robot stalls, moves, stalls again.
            if sim.metrics().collisions > 0 {
                person = person + ahead * 2.0;
            }
        }
        let travelled = (Vec2::new(sim.pose.x, sim.pose.y) - start).norm();
        assert!(travelled > 40.0, "travelled {travelled}");
        assert_eq!(sim.metrics().collisions, 1);
    }
}
