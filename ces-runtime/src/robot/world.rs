//! The world file: everything the simulator knows about AMELIA's corridor, her sensors, the
//! people in it, the postal carrier and the missions, read from TOML. `docs/simulator.md`
//! documents every key. Units are in the key names: `_cm`, `_s`, `_deg`; colours are RGB in
//! [0, 1]; a two-element array `[lo, hi]` is a range a value is drawn from uniformly.
//!
//! Frame: x runs across the corridor (west wall at x = 0, east wall at x = `width_cm`), y along
//! it (0 to `length_cm`), headings counter-clockwise from +x (east), as Section 4 of the paper
//! implies (its sonar `i = theta / M_PI * 12` points east, its `x` is the across-corridor
//! coordinate).

use super::geom::{Segment, Vec2};
use super::{IMAGE_LEN, SONAR_COUNT, TARGETS};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;

/// An RGB colour, each channel in [0, 1].
pub type Rgb = [f64; 3];

/// A range `[lo, hi]` to draw a value from uniformly.
pub type Range = [f64; 2];

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct World {
    pub name: String,
    pub corridor: CorridorSpec,
    pub doors: DoorSpec,
    #[serde(default)]
    pub niches: Vec<NicheSpec>,
    pub locations: Locations,
    pub robot: RobotSpec,
    pub sonar: SonarSpec,
    pub odometry: OdometrySpec,
    pub camera: CameraSpec,
    pub people: PeopleSpec,
    pub carrier: CarrierSpec,
    pub rules: RulesSpec,
    pub joystick: JoystickSpec,
    pub labels: LabelSpec,
    pub dataset: DatasetSpec,
    pub sim: SimSpec,
    #[serde(default)]
    pub missions: Vec<Mission>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CorridorSpec {
    pub length_cm: f64,
    pub width_cm: f64,
}

/// Identical office doors: shallow recesses in the two long walls.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DoorSpec {
    pub width_cm: f64,
    pub depth_cm: f64,
    /// Door centres along the west wall (x = 0).
    pub west_y_cm: Vec<f64>,
    /// Door centres along the east wall (x = width).
    pub east_y_cm: Vec<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    West,
    East,
}

/// A recess of its own size: the door niche next to location A.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NicheSpec {
    pub side: Side,
    pub y_cm: f64,
    pub width_cm: f64,
    pub depth_cm: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Locations {
    pub home: HomeSpec,
    #[serde(rename = "A")]
    pub a: Place,
    #[serde(rename = "B")]
    pub b: Place,
}

/// Where the robot starts and waits for the carrier, and which way it faces there.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HomeSpec {
    pub x_cm: f64,
    pub y_cm: f64,
    pub heading_deg: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Place {
    pub x_cm: f64,
    pub y_cm: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    pub radius_cm: f64,
    pub max_trans_cm_s: f64,
    pub max_rot_deg_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SonarSpec {
    /// Sonar i points `offset_deg + 15 * i` degrees clockwise of the heading.
    pub offset_deg: f64,
    /// Full opening angle of a beam.
    pub cone_deg: f64,
    /// Rays cast across the cone (odd, so that one lies on the axis).
    pub rays: u32,
    pub max_range_cm: f64,
    pub min_range_cm: f64,
    /// A wall hit further than this from its normal reflects the ray away.
    pub specular_deg: f64,
    /// A beam whose every ray was reflected away reads `max_range_cm` with this probability,
    /// else a far value.
    pub specular_max_prob: f64,
    pub far_cm: Range,
    pub noise_sd_cm: f64,
    /// Extra noise standard deviation per cm of range.
    pub noise_rel: f64,
    /// Probability that a beam is lost and reads `max_range_cm` anyway.
    pub dropout_prob: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OdometrySpec {
    /// Systematic: measured translation = true × (1 + transl_scale).
    pub transl_scale: f64,
    /// Systematic: measured rotation = true × (1 + rot_scale).
    pub rot_scale: f64,
    /// Systematic heading drift per metre driven (unequal wheel diameters).
    pub rot_drift_deg_per_m: f64,
    /// Random: translation error s.d. after 1 m (grows with √distance).
    pub transl_sd_cm_per_sqrt_m: f64,
    /// Random: rotation error s.d. after turning 1 rad (grows with √angle).
    pub rot_sd_deg_per_sqrt_rad: f64,
    /// Random: rotation error s.d. after driving 1 m (grows with √distance).
    pub rot_sd_deg_per_sqrt_m: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraSpec {
    /// Horizontal and vertical field of view (square pixels).
    pub fov_deg: f64,
    pub height_cm: f64,
    /// Upward tilt, so that raised hands are in the picture.
    pub tilt_deg: f64,
    pub max_range_cm: f64,
    /// Above the optical axis the camera sees wall, below it floor.
    pub wall_rgb: Rgb,
    pub floor_rgb: Rgb,
    /// Scene brightness, drawn at the start and at each carrier arrival (time of day).
    pub brightness: Range,
    /// Per-channel colour cast of the light, s.d. around 1.
    pub tint_sd: f64,
    /// Left-to-right brightness slope (window light), drawn with the brightness.
    pub gradient: Range,
    /// Frame-to-frame brightness flicker, relative s.d.
    pub flicker_sd: f64,
    pub pixel_noise_sd: f64,
    /// Automatic gain and white balance, as a camera's: each channel of a picture scaled so
    /// that its mean is mid-grey (the grey-world rule), before the values are clipped.
    #[serde(default)]
    pub auto_white_balance: bool,
    /// The corridor behind the people; without it the camera sees `wall_rgb` above the
    /// horizon and `floor_rgb` below it wherever it stands.
    #[serde(default)]
    pub scenery: Option<SceneSpec>,
}

/// What the camera sees of the corridor: its walls (`wall_rgb`) with the world's doors and
/// niches, its end walls, its floor (`floor_rgb`) and a ceiling with lights.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneSpec {
    pub ceiling_cm: f64,
    pub ceiling_rgb: Rgb,
    /// Every recess's back wall holds a door this high.
    pub door_rgb: Rgb,
    pub door_height_cm: f64,
    /// The brightness of surfaces facing along the corridor (end walls, the sides of
    /// recesses) relative to the long walls, which the ceiling lights graze.
    pub cross_wall_shade: f64,
    /// Square light panels on the corridor's centre line, the first `light_spacing_cm / 2`
    /// from the south end.
    pub light_rgb: Rgb,
    pub light_size_cm: f64,
    pub light_spacing_cm: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PeopleSpec {
    pub count: u32,
    pub radius_cm: f64,
    pub speed_cm_s: Range,
    /// Chance per second that a walker stops for a while.
    pub pause_per_s: f64,
    pub pause_s: Range,
    /// A walker steps aside when the robot is this close ahead of it.
    pub yield_cm: f64,
    /// Walkers turn back this far from the corridor's ends.
    pub end_margin_cm: f64,
    pub shirts: Vec<Rgb>,
    pub trousers: Vec<Rgb>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CarrierSpec {
    pub radius_cm: f64,
    /// How far in front of the robot he stands.
    pub distance_cm: Range,
    /// How far to the robot's left (positive) or right he stands.
    pub lateral_cm: Range,
    /// Frame-to-frame sway, s.d. of his lateral position.
    pub sway_cm: f64,
    /// His size relative to a 175 cm person.
    pub height_scale: Range,
    pub shirts: Vec<Rgb>,
    pub trousers: Vec<Rgb>,
    pub skin: Vec<Rgb>,
    /// S.d. of the per-visit deviation of each colour channel from the palette entry.
    pub colour_jitter: f64,
    /// Arm angle above the horizontal when a hand is raised (drawn per visit).
    pub raised_arm_deg: Range,
    /// Arm angle of a hanging arm (negative: below the horizontal).
    pub lowered_arm_deg: Range,
    /// Chance per frame that a hanging arm moves half-way up (a hard negative).
    pub ambiguous_prob: f64,
    pub ambiguous_arm_deg: Range,
    /// Frame-to-frame arm angle noise, s.d.
    pub arm_jitter_deg: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RulesSpec {
    /// The carrier leaves once the robot has moved this far from where it was when he came.
    pub leave_when_moved_cm: f64,
    pub home_radius_cm: f64,
    /// A visit is over once the robot has stood this long at home after the carrier left.
    pub home_dwell_s: f64,
    /// ... or this long after the carrier came, whatever the robot does.
    pub timeout_s: f64,
    /// A horn this close to a location counts as a delivery there.
    pub delivery_radius_cm: f64,
    /// The recipient presses the button this long after the horn.
    pub button_delay_s: Range,
}

/// How far a random joystick point stays from the corridor's ends, beyond the robot's radius.
pub(crate) const RANDOM_POINT_CLEAR_CM: f64 = 60.0;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JoystickSpec {
    pub speed_cm_s: f64,
    pub turn_deg_s: f64,
    /// Turn rate (1/s) per radian of heading error.
    pub gain: f64,
    /// The operator's random steering: stationary s.d. of an Ornstein-Uhlenbeck turn rate.
    pub wobble_deg_s: f64,
    pub wobble_tau_s: f64,
    pub arrive_cm: f64,
    /// How long the operator lets the robot look at a gesture before driving off.
    pub react_s: f64,
    /// The operator stops when someone is this close in front.
    pub stop_cm: f64,
    /// How far to either side of the straight line the operator weaves while driving a
    /// delivery, so that a recording sees the robot across the corridor, not on one line.
    #[serde(default)]
    pub weave_cm: f64,
    /// In a world without missions, how far past the corridor's middle each random point
    /// lies, in the half the robot is not in; 0 (the default) draws points anywhere. With it,
    /// every leg drives through the middle of the corridor.
    #[serde(default)]
    pub cross_cm: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LabelSpec {
    /// Targets GET_TARGET answers in the closed-loop simulation.
    pub live: Vec<String>,
    /// Targets written into recorded logs (and answered while recording).
    pub recorded: Vec<String>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Feature {
    /// The 24 sonar readings (cm).
    Sonar,
    /// The 300 image values.
    Image,
    /// The 100 pixel brightnesses (mean of R, G, B).
    Gray,
    /// Mean R, G, B of each of the 10 columns (30 values).
    ColumnRgb,
    /// Mean brightness of each of the 10 rows.
    RowBrightness,
}

impl Feature {
    pub fn size(self) -> usize {
        match self {
            Feature::Sonar => SONAR_COUNT,
            Feature::Image => IMAGE_LEN,
            Feature::Gray => IMAGE_LEN / 3,
            Feature::ColumnRgb => 30,
            Feature::RowBrightness => 10,
        }
    }
}

/// What LOAD_DATA loads when the backend has no log to load it from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DatasetSpec {
    pub episodes: u32,
    pub frames: u32,
    /// The blocks of each record's `sensor_data`, in order.
    pub features: Vec<Feature>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimSpec {
    /// Simulated time between two frames (sensor snapshots).
    pub frame_s: f64,
    /// Physics steps per frame.
    pub substeps: u32,
    /// The run ends at this time even if missions remain.
    pub max_time_s: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Gesture {
    None,
    Left,
    Right,
    Both,
}

impl Gesture {
    pub const ALL: [Gesture; 4] = [Gesture::None, Gesture::Left, Gesture::Right, Gesture::Both];

    /// Whether the carrier raises his left hand (mail for A).
    pub fn left(self) -> bool {
        matches!(self, Gesture::Left | Gesture::Both)
    }

    /// Whether the carrier raises his right hand (mail for B).
    pub fn right(self) -> bool {
        matches!(self, Gesture::Right | Gesture::Both)
    }
}

/// One visit of the postal carrier.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mission {
    /// He comes this long after the previous visit ended (or after the start).
    pub wait_s: f64,
    pub gesture: Gesture,
    /// He shows the gesture this long, unless the robot drives off first.
    pub show_s: f64,
}

/// A world file that cannot be used, with the offending key.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct WorldError(pub String);

impl fmt::Display for WorldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "world file: {}", self.0)
    }
}

impl std::error::Error for WorldError {}

/// An error about the world file at `path`.
fn in_file(path: &Path, e: impl fmt::Display) -> WorldError {
    WorldError(format!("{}: {e}", path.display()))
}

/// A world file's text and its table.
fn read_world_file(path: &Path) -> Result<(String, toml::Table), WorldError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| WorldError(format!("cannot read {}: {e}", path.display())))?;
    let table = text.parse().map_err(|e| in_file(path, e))?;
    Ok((text, table))
}

/// How many files an `extends` chain may have: more is taken to be a cycle.
const MAX_EXTENDS: usize = 8;

/// `table`, read from `path`, on top of the world it extends (and that one on top of its own).
fn merged_world_table(
    path: &Path,
    mut table: toml::Table,
    depth: usize,
) -> Result<toml::Table, WorldError> {
    let Some(base) = table.remove("extends") else {
        return Ok(table);
    };
    let base = base
        .as_str()
        .ok_or_else(|| in_file(path, "`extends` must be a file name"))?;
    if depth + 1 >= MAX_EXTENDS {
        return Err(in_file(
            path,
            format!("more than {MAX_EXTENDS} worlds extend each other (a cycle?)"),
        ));
    }
    let base_path = path.parent().unwrap_or(Path::new(".")).join(base);
    let (_, base_table) = read_world_file(&base_path)?;
    let mut merged = merged_world_table(&base_path, base_table, depth + 1)?;
    overlay(&mut merged, table);
    Ok(merged)
}

fn overlay(base: &mut toml::Table, over: toml::Table) {
    for (key, value) in over {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(inner)), toml::Value::Table(value)) => overlay(inner, value),
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

/// The walls built from a world: the corridor's two long walls with their recesses, and its
/// two end walls.
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    pub walls: Vec<Segment>,
    pub min_x: f64,
    pub max_x: f64,
    pub min_y: f64,
    pub max_y: f64,
}

impl World {
    /// Reads a world file. One that starts with `extends = "OTHER.toml"` (a path relative to
    /// it) is that world with its own keys in place of the other's: tables are merged key by
    /// key, anything else (a value, an array, an array of tables such as `[[missions]]`) is
    /// replaced whole.
    pub fn load(path: &Path) -> Result<World, WorldError> {
        let (text, table) = read_world_file(path)?;
        // From the text when it can be, so that an error names the line.
        if !table.contains_key("extends") {
            return World::from_toml(&text).map_err(|e| in_file(path, e.0));
        }
        let world: World = toml::Value::Table(merged_world_table(path, table, 0)?)
            .try_into()
            .map_err(|e| in_file(path, e))?;
        world.validate().map_err(|e| in_file(path, e.0))?;
        Ok(world)
    }

    pub fn from_toml(text: &str) -> Result<World, WorldError> {
        let world: World = toml::from_str(text).map_err(|e| WorldError(e.to_string()))?;
        world.validate()?;
        Ok(world)
    }

    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a world always serialises")
    }

    /// Checks every value the simulator relies on; the error names the key.
    pub fn validate(&self) -> Result<(), WorldError> {
        let c = &self.corridor;
        positive("corridor.length_cm", c.length_cm)?;
        positive("corridor.width_cm", c.width_cm)?;
        positive("doors.width_cm", self.doors.width_cm)?;
        positive("doors.depth_cm", self.doors.depth_cm)?;
        for side in [Side::West, Side::East] {
            self.openings(side)?;
        }
        for n in &self.niches {
            positive("niches.width_cm", n.width_cm)?;
            positive("niches.depth_cm", n.depth_cm)?;
        }
        let r = &self.robot;
        positive("robot.radius_cm", r.radius_cm)?;
        positive("robot.max_trans_cm_s", r.max_trans_cm_s)?;
        positive("robot.max_rot_deg_s", r.max_rot_deg_s)?;
        let home = &self.locations.home;
        for (key, x, y) in [
            ("locations.home", home.x_cm, home.y_cm),
            ("locations.A", self.locations.a.x_cm, self.locations.a.y_cm),
            ("locations.B", self.locations.b.x_cm, self.locations.b.y_cm),
        ] {
            let m = r.radius_cm;
            if !(m..=c.width_cm - m).contains(&x) || !(m..=c.length_cm - m).contains(&y) {
                return Err(WorldError(format!(
                    "{key} ({x}, {y}) leaves no room for the robot inside the corridor"
                )));
            }
        }
        let s = &self.sonar;
        open_interval("sonar.cone_deg", s.cone_deg, 0.0, 180.0)?;
        if s.rays == 0 || s.rays % 2 == 0 {
            return Err(WorldError("sonar.rays must be odd".into()));
        }
        positive("sonar.max_range_cm", s.max_range_cm)?;
        if !(0.0..s.max_range_cm).contains(&s.min_range_cm) {
            return Err(WorldError(
                "sonar.min_range_cm must be in [0, max_range_cm)".into(),
            ));
        }
        open_interval("sonar.specular_deg", s.specular_deg, 0.0, 90.0 + 1e-9)?;
        probability("sonar.specular_max_prob", s.specular_max_prob)?;
        range("sonar.far_cm", s.far_cm)?;
        if s.far_cm[1] > s.max_range_cm {
            return Err(WorldError(
                "sonar.far_cm must not exceed max_range_cm".into(),
            ));
        }
        non_negative("sonar.noise_sd_cm", s.noise_sd_cm)?;
        non_negative("sonar.noise_rel", s.noise_rel)?;
        probability("sonar.dropout_prob", s.dropout_prob)?;
        let o = &self.odometry;
        non_negative(
            "odometry.transl_sd_cm_per_sqrt_m",
            o.transl_sd_cm_per_sqrt_m,
        )?;
        non_negative(
            "odometry.rot_sd_deg_per_sqrt_rad",
            o.rot_sd_deg_per_sqrt_rad,
        )?;
        non_negative("odometry.rot_sd_deg_per_sqrt_m", o.rot_sd_deg_per_sqrt_m)?;
        let cam = &self.camera;
        open_interval("camera.fov_deg", cam.fov_deg, 0.0, 180.0)?;
        open_interval("camera.tilt_deg", cam.tilt_deg, -90.0, 90.0)?;
        positive("camera.height_cm", cam.height_cm)?;
        positive("camera.max_range_cm", cam.max_range_cm)?;
        colour("camera.wall_rgb", cam.wall_rgb)?;
        colour("camera.floor_rgb", cam.floor_rgb)?;
        range("camera.brightness", cam.brightness)?;
        range("camera.gradient", cam.gradient)?;
        non_negative("camera.tint_sd", cam.tint_sd)?;
        non_negative("camera.flicker_sd", cam.flicker_sd)?;
        non_negative("camera.pixel_noise_sd", cam.pixel_noise_sd)?;
        if let Some(scene) = &cam.scenery {
            positive("camera.scenery.ceiling_cm", scene.ceiling_cm)?;
            if scene.ceiling_cm <= cam.height_cm {
                return Err(WorldError(format!(
                    "camera.scenery.ceiling_cm = {} must be above camera.height_cm = {}",
                    scene.ceiling_cm, cam.height_cm
                )));
            }
            colour("camera.scenery.ceiling_rgb", scene.ceiling_rgb)?;
            colour("camera.scenery.door_rgb", scene.door_rgb)?;
            colour("camera.scenery.light_rgb", scene.light_rgb)?;
            positive("camera.scenery.door_height_cm", scene.door_height_cm)?;
            non_negative("camera.scenery.cross_wall_shade", scene.cross_wall_shade)?;
            positive("camera.scenery.light_size_cm", scene.light_size_cm)?;
            positive("camera.scenery.light_spacing_cm", scene.light_spacing_cm)?;
        }
        let p = &self.people;
        positive("people.radius_cm", p.radius_cm)?;
        range("people.speed_cm_s", p.speed_cm_s)?;
        non_negative("people.pause_per_s", p.pause_per_s)?;
        range("people.pause_s", p.pause_s)?;
        non_negative("people.yield_cm", p.yield_cm)?;
        non_negative("people.end_margin_cm", p.end_margin_cm)?;
        palette("people.shirts", &p.shirts)?;
        palette("people.trousers", &p.trousers)?;
        if 2.0 * (p.radius_cm + 5.0) > c.width_cm {
            return Err(WorldError("people.radius_cm: people do not fit".into()));
        }
        let k = &self.carrier;
        positive("carrier.radius_cm", k.radius_cm)?;
        range("carrier.distance_cm", k.distance_cm)?;
        range("carrier.lateral_cm", k.lateral_cm)?;
        non_negative("carrier.sway_cm", k.sway_cm)?;
        range("carrier.height_scale", k.height_scale)?;
        palette("carrier.shirts", &k.shirts)?;
        palette("carrier.trousers", &k.trousers)?;
        palette("carrier.skin", &k.skin)?;
        non_negative("carrier.colour_jitter", k.colour_jitter)?;
        range("carrier.raised_arm_deg", k.raised_arm_deg)?;
        range("carrier.lowered_arm_deg", k.lowered_arm_deg)?;
        probability("carrier.ambiguous_prob", k.ambiguous_prob)?;
        range("carrier.ambiguous_arm_deg", k.ambiguous_arm_deg)?;
        non_negative("carrier.arm_jitter_deg", k.arm_jitter_deg)?;
        let u = &self.rules;
        non_negative("rules.leave_when_moved_cm", u.leave_when_moved_cm)?;
        positive("rules.home_radius_cm", u.home_radius_cm)?;
        non_negative("rules.home_dwell_s", u.home_dwell_s)?;
        positive("rules.timeout_s", u.timeout_s)?;
        positive("rules.delivery_radius_cm", u.delivery_radius_cm)?;
        range("rules.button_delay_s", u.button_delay_s)?;
        let j = &self.joystick;
        positive("joystick.speed_cm_s", j.speed_cm_s)?;
        positive("joystick.turn_deg_s", j.turn_deg_s)?;
        positive("joystick.gain", j.gain)?;
        non_negative("joystick.wobble_deg_s", j.wobble_deg_s)?;
        positive("joystick.wobble_tau_s", j.wobble_tau_s)?;
        positive("joystick.arrive_cm", j.arrive_cm)?;
        non_negative("joystick.react_s", j.react_s)?;
        non_negative("joystick.stop_cm", j.stop_cm)?;
        non_negative("joystick.weave_cm", j.weave_cm)?;
        let half_free =
            self.corridor.length_cm / 2.0 - self.robot.radius_cm - RANDOM_POINT_CLEAR_CM;
        if !(0.0..half_free).contains(&j.cross_cm) {
            return Err(WorldError(format!(
                "joystick.cross_cm must be in [0, {half_free}): a random point must fit between \
                 it and the corridor's end"
            )));
        }
        for (key, names) in [
            ("labels.live", &self.labels.live),
            ("labels.recorded", &self.labels.recorded),
        ] {
            if let Some(bad) = names.iter().find(|n| !TARGETS.contains(&n.as_str())) {
                return Err(WorldError(format!(
                    "{key}: unknown target `{bad}` (known: {})",
                    TARGETS.join(", ")
                )));
            }
        }
        if self.dataset.features.is_empty() {
            return Err(WorldError("dataset.features must not be empty".into()));
        }
        positive("sim.frame_s", self.sim.frame_s)?;
        if self.sim.substeps == 0 {
            return Err(WorldError("sim.substeps must be at least 1".into()));
        }
        positive("sim.max_time_s", self.sim.max_time_s)?;
        for m in &self.missions {
            non_negative("missions.wait_s", m.wait_s)?;
            non_negative("missions.show_s", m.show_s)?;
        }
        Ok(())
    }

    /// The recesses of one long wall as `(y_from, y_to, depth)`, sorted, checked not to overlap
    /// each other or the corridor's ends.
    fn openings(&self, side: Side) -> Result<Vec<(f64, f64, f64)>, WorldError> {
        let doors = match side {
            Side::West => &self.doors.west_y_cm,
            Side::East => &self.doors.east_y_cm,
        };
        let half = self.doors.width_cm / 2.0;
        let mut open: Vec<(f64, f64, f64)> = doors
            .iter()
            .map(|&y| (y - half, y + half, self.doors.depth_cm))
            .chain(self.niches.iter().filter(|n| n.side == side).map(|n| {
                (
                    n.y_cm - n.width_cm / 2.0,
                    n.y_cm + n.width_cm / 2.0,
                    n.depth_cm,
                )
            }))
            .collect();
        open.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut end = 0.0;
        for &(from, to, _) in &open {
            if from <= end || to >= self.corridor.length_cm {
                return Err(WorldError(format!(
                    "doors/niches: the recess at y = {} cm on the {side:?} wall overlaps another \
                     recess or the corridor's end",
                    (from + to) / 2.0
                )));
            }
            end = to;
        }
        Ok(open)
    }

    /// Builds the walls. The world must have been validated.
    pub fn geometry(&self) -> Geometry {
        let (len, width) = (self.corridor.length_cm, self.corridor.width_cm);
        let mut walls = vec![
            Segment::new(Vec2::new(0.0, 0.0), Vec2::new(width, 0.0)),
            Segment::new(Vec2::new(0.0, len), Vec2::new(width, len)),
        ];
        let mut min_x: f64 = 0.0;
        let mut max_x = width;
        for (side, x, out) in [(Side::West, 0.0, -1.0), (Side::East, width, 1.0)] {
            let mut y = 0.0;
            let openings = self.openings(side).expect("validated world");
            for (from, to, depth) in openings {
                let back = x + out * depth;
                walls.push(Segment::new(Vec2::new(x, y), Vec2::new(x, from)));
                walls.push(Segment::new(Vec2::new(x, from), Vec2::new(back, from)));
                walls.push(Segment::new(Vec2::new(back, from), Vec2::new(back, to)));
                walls.push(Segment::new(Vec2::new(back, to), Vec2::new(x, to)));
                min_x = min_x.min(back);
                max_x = max_x.max(back);
                y = to;
            }
            walls.push(Segment::new(Vec2::new(x, y), Vec2::new(x, len)));
        }
        Geometry {
            walls,
            min_x,
            max_x,
            min_y: 0.0,
            max_y: len,
        }
    }
}

fn positive(key: &str, v: f64) -> Result<(), WorldError> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(WorldError(format!("{key} must be positive, is {v}")))
    }
}

fn non_negative(key: &str, v: f64) -> Result<(), WorldError> {
    if v >= 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(WorldError(format!("{key} must be at least 0, is {v}")))
    }
}

fn probability(key: &str, v: f64) -> Result<(), WorldError> {
    if (0.0..=1.0).contains(&v) {
        Ok(())
    } else {
        Err(WorldError(format!(
            "{key} must be a probability in [0, 1], is {v}"
        )))
    }
}

fn open_interval(key: &str, v: f64, lo: f64, hi: f64) -> Result<(), WorldError> {
    if v > lo && v < hi {
        Ok(())
    } else {
        Err(WorldError(format!("{key} must be in ({lo}, {hi}), is {v}")))
    }
}

fn range(key: &str, r: Range) -> Result<(), WorldError> {
    if r[0].is_finite() && r[1].is_finite() && r[0] <= r[1] {
        Ok(())
    } else {
        Err(WorldError(format!(
            "{key} must be [lo, hi] with lo <= hi, is {r:?}"
        )))
    }
}

fn colour(key: &str, c: Rgb) -> Result<(), WorldError> {
    if c.iter().all(|v| (0.0..=1.0).contains(v)) {
        Ok(())
    } else {
        Err(WorldError(format!(
            "{key} must have channels in [0, 1], is {c:?}"
        )))
    }
}

fn palette(key: &str, p: &[Rgb]) -> Result<(), WorldError> {
    if p.is_empty() {
        return Err(WorldError(format!("{key} must list at least one colour")));
    }
    p.iter().try_for_each(|&c| colour(key, c))
}
