//! Robot logs as MCAP files that Foxglove opens: one channel per stream, JSON messages
//! described by JSON Schemas. A log starts with one `/world` message (the world file and seed it
//! was made with); then each frame is a `/ground_truth` message, which opens it, followed by
//! its `/sonar`, `/odometry`, `/camera` and `/labels` messages and any `/commands` the program
//! gave during the frame. Reading checks all of it: a truncated or corrupt file, a malformed
//! message or an incomplete frame is an error naming the message and channel.

use super::world::World;
use super::{Odometry, Pose, IMAGE_HEIGHT, IMAGE_LEN, IMAGE_WIDTH, SONAR_COUNT};
use mcap::read::Options;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::collections::{BTreeMap, HashMap};
use std::fmt;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// One snapshot of the robot's sensors, with the truth and labels that go with it.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub index: u64,
    pub episode: u32,
    pub time_s: f64,
    pub truth: Pose,
    pub sonar: [f32; SONAR_COUNT],
    /// Motion measured since the previous frame.
    pub odometry: Odometry,
    pub image: [f32; IMAGE_LEN],
    /// The labels GET_TARGET gives for this frame; a missing name means unlabelled.
    pub labels: BTreeMap<String, f64>,
    /// What the program commanded during this frame.
    pub commands: Vec<Command>,
}

/// A motor or horn command the program gave.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Command {
    SetVel { trans_cm_s: f64, rot_rad_s: f64 },
    Horn,
}

/// A log that cannot be written or read.
#[derive(Debug)]
pub enum LogError {
    Io {
        path: PathBuf,
        error: std::io::Error,
    },
    /// The MCAP container is broken (truncated, bad CRC, bad record) after `messages` good
    /// messages; `last` names the last good one.
    Container {
        messages: usize,
        last: Option<String>,
        error: mcap::McapError,
    },
    /// A message is not what its channel promises.
    Message {
        index: usize,
        topic: String,
        reason: String,
    },
    /// The log's frames are incomplete.
    Frame { frame: u64, reason: String },
}

impl fmt::Display for LogError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LogError::Io { path, error } => write!(f, "robot log {}: {error}", path.display()),
            LogError::Container {
                messages,
                last,
                error,
            } => {
                write!(
                    f,
                    "robot log is truncated or corrupt after {messages} messages"
                )?;
                if let Some(last) = last {
                    write!(f, " (the last good one: {last})")?;
                }
                write!(f, ": {error}")
            }
            LogError::Message {
                index,
                topic,
                reason,
            } => write!(f, "robot log message #{index} on {topic}: {reason}"),
            LogError::Frame { frame, reason } => write!(f, "robot log frame {frame}: {reason}"),
        }
    }
}

impl std::error::Error for LogError {}

const WORLD: &str = "/world";
const TRUTH: &str = "/ground_truth";
const SONAR: &str = "/sonar";
const ODOMETRY: &str = "/odometry";
const CAMERA: &str = "/camera";
const LABELS: &str = "/labels";
const COMMANDS: &str = "/commands";

/// Every channel, declared in this order when a log is created.
const TOPICS: [&str; 7] = [WORLD, TRUTH, SONAR, ODOMETRY, CAMERA, LABELS, COMMANDS];

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct WorldMsg {
    seed: u64,
    toml: String,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct TruthMsg {
    frame: u64,
    episode: u32,
    time_s: f64,
    x_cm: f64,
    y_cm: f64,
    theta_rad: f64,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SonarMsg {
    frame: u64,
    ranges_cm: Vec<f32>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct OdometryMsg {
    frame: u64,
    rotation_rad: f32,
    transl_cm: f32,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ImageMsg {
    frame: u64,
    width: u32,
    height: u32,
    encoding: String,
    pixels: Vec<f32>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct LabelsMsg {
    frame: u64,
    labels: BTreeMap<String, f64>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct CommandMsg {
    frame: u64,
    command: Command,
}

const IMAGE_ENCODING: &str = "rgb_f32_rowmajor";

fn schema(topic: &str) -> (&'static str, Value) {
    let number = json!({ "type": "number" });
    let array =
        |n: usize| json!({ "type": "array", "items": number, "minItems": n, "maxItems": n });
    let frame = json!({ "type": "integer", "minimum": 0 });
    let object = |title: &str, props: Value| {
        let required: Vec<&String> = props.as_object().expect("properties").keys().collect();
        json!({ "title": title, "type": "object", "properties": props, "required": required,
                "additionalProperties": false })
    };
    match topic {
        WORLD => (
            "ces.World",
            object(
                "ces.World",
                json!({ "seed": { "type": "integer", "minimum": 0 }, "toml": { "type": "string" } }),
            ),
        ),
        TRUTH => (
            "ces.GroundTruth",
            object(
                "ces.GroundTruth",
                json!({ "frame": frame, "episode": { "type": "integer", "minimum": 0 },
                        "time_s": number, "x_cm": number, "y_cm": number, "theta_rad": number }),
            ),
        ),
        SONAR => (
            "ces.Sonar",
            object(
                "ces.Sonar",
                json!({ "frame": frame, "ranges_cm": array(SONAR_COUNT) }),
            ),
        ),
        ODOMETRY => (
            "ces.Odometry",
            object(
                "ces.Odometry",
                json!({ "frame": frame, "rotation_rad": number, "transl_cm": number }),
            ),
        ),
        CAMERA => (
            "ces.Image",
            object(
                "ces.Image",
                json!({ "frame": frame, "width": { "const": IMAGE_WIDTH },
                        "height": { "const": IMAGE_HEIGHT },
                        "encoding": { "const": IMAGE_ENCODING }, "pixels": array(IMAGE_LEN) }),
            ),
        ),
        LABELS => (
            "ces.Labels",
            object(
                "ces.Labels",
                json!({ "frame": frame,
                        "labels": { "type": "object", "additionalProperties": number } }),
            ),
        ),
        _ => (
            "ces.Command",
            object(
                "ces.Command",
                json!({ "frame": frame, "command": { "oneOf": [
                    { "type": "object", "required": ["kind", "trans_cm_s", "rot_rad_s"],
                      "properties": { "kind": { "const": "set_vel" },
                                      "trans_cm_s": number, "rot_rad_s": number } },
                    { "type": "object", "required": ["kind"],
                      "properties": { "kind": { "const": "horn" } } } ] } }),
            ),
        ),
    }
}

/// Writes a log frame by frame.
pub struct LogWriter {
    out: mcap::Writer<BufWriter<File>>,
    path: PathBuf,
    channels: HashMap<&'static str, u16>,
    sequence: u32,
    current: Option<(u64, f64)>,
}

impl LogWriter {
    /// Creates the file and writes the `/world` message.
    pub fn create(path: &Path, world: &World, seed: u64) -> Result<LogWriter, LogError> {
        let io = |error| LogError::Io {
            path: path.to_path_buf(),
            error,
        };
        let file = File::create(path).map_err(io)?;
        let container = |error| LogError::Container {
            messages: 0,
            last: None,
            error,
        };
        let mut out = mcap::WriteOptions::new()
            .compression(None)
            .profile("")
            .create(BufWriter::new(file))
            .map_err(container)?;
        let mut channels = HashMap::new();
        for topic in TOPICS {
            let (name, schema) = schema(topic);
            let data = serde_json::to_vec(&schema).expect("schemas serialise");
            let schema_id = out
                .add_schema(name, "jsonschema", &data)
                .map_err(container)?;
            let id = out
                .add_channel(schema_id, topic, "json", &BTreeMap::new())
                .map_err(container)?;
            channels.insert(topic, id);
        }
        let mut writer = LogWriter {
            out,
            path: path.to_path_buf(),
            channels,
            sequence: 0,
            current: None,
        };
        writer.put(
            WORLD,
            0.0,
            &WorldMsg {
                seed,
                toml: world.to_toml(),
            },
        )?;
        Ok(writer)
    }

    fn put(
        &mut self,
        topic: &'static str,
        time_s: f64,
        msg: &impl Serialize,
    ) -> Result<(), LogError> {
        let data = serde_json::to_vec(msg).expect("log messages serialise");
        let header = mcap::records::MessageHeader {
            channel_id: self.channels[topic],
            sequence: self.sequence,
            log_time: (time_s * 1e9).round() as u64,
            publish_time: (time_s * 1e9).round() as u64,
        };
        let messages = self.sequence as usize;
        self.sequence += 1;
        self.out
            .write_to_known_channel(&header, &data)
            .map_err(|error| LogError::Container {
                messages,
                last: None,
                error,
            })
    }

    /// Writes a frame: its sensor messages, then its commands.
    pub fn write_frame(&mut self, frame: &Frame) -> Result<(), LogError> {
        let (index, t) = (frame.index, frame.time_s);
        self.current = Some((index, t));
        self.put(
            TRUTH,
            t,
            &TruthMsg {
                frame: index,
                episode: frame.episode,
                time_s: t,
                x_cm: frame.truth.x,
                y_cm: frame.truth.y,
                theta_rad: frame.truth.theta,
            },
        )?;
        self.put(
            SONAR,
            t,
            &SonarMsg {
                frame: index,
                ranges_cm: frame.sonar.to_vec(),
            },
        )?;
        self.put(
            ODOMETRY,
            t,
            &OdometryMsg {
                frame: index,
                rotation_rad: frame.odometry.rotation,
                transl_cm: frame.odometry.transl,
            },
        )?;
        self.put(
            CAMERA,
            t,
            &ImageMsg {
                frame: index,
                width: IMAGE_WIDTH as u32,
                height: IMAGE_HEIGHT as u32,
                encoding: IMAGE_ENCODING.into(),
                pixels: frame.image.to_vec(),
            },
        )?;
        self.put(
            LABELS,
            t,
            &LabelsMsg {
                frame: index,
                labels: frame.labels.clone(),
            },
        )?;
        frame
            .commands
            .iter()
            .try_for_each(|c| self.write_command(*c))
    }

    /// Writes a command given during the last frame written.
    pub fn write_command(&mut self, command: Command) -> Result<(), LogError> {
        let (frame, t) = self
            .current
            .expect("a command is logged after the frame it belongs to");
        self.put(COMMANDS, t, &CommandMsg { frame, command })
    }

    /// Writes the summary and closes the file.
    pub fn finish(mut self) -> Result<(), LogError> {
        let messages = self.sequence as usize;
        self.out.finish().map_err(|error| LogError::Container {
            messages,
            last: None,
            error,
        })?;
        let path = self.path;
        self.out
            .into_inner()
            .flush()
            .map_err(|error| LogError::Io { path, error })
    }
}

/// A whole log, read and checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Log {
    pub world: World,
    pub seed: u64,
    pub frames: Vec<Frame>,
}

/// The frame being assembled while reading, with which of its messages have been seen.
struct Partial {
    frame: Frame,
    seen: [bool; 4],
}

impl Log {
    pub fn read(path: &Path) -> Result<Log, LogError> {
        let bytes = std::fs::read(path).map_err(|error| LogError::Io {
            path: path.to_path_buf(),
            error,
        })?;
        Log::from_bytes(&bytes)
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<Log, LogError> {
        let stream =
            mcap::MessageStream::new_with_options(bytes, Options::ValidateChunkCrcs.into())
                .map_err(|error| LogError::Container {
                    messages: 0,
                    last: None,
                    error,
                })?;
        let mut world: Option<(World, u64)> = None;
        let mut frames: Vec<Frame> = Vec::new();
        let mut partial: Option<Partial> = None;
        let mut last: Option<String> = None;
        for (index, message) in stream.enumerate() {
            let message = message.map_err(|error| LogError::Container {
                messages: index,
                last: last.clone(),
                error,
            })?;
            let topic = message.channel.topic.clone();
            let bad = |reason: String| LogError::Message {
                index,
                topic: topic.clone(),
                reason,
            };
            if message.channel.message_encoding != "json" {
                return Err(bad(format!(
                    "message encoding is `{}`, not json",
                    message.channel.message_encoding
                )));
            }
            let data: &[u8] = &message.data;
            match topic.as_str() {
                WORLD => {
                    if world.is_some() || !frames.is_empty() || partial.is_some() {
                        return Err(bad("a second /world message, or one after frames".into()));
                    }
                    let msg: WorldMsg = parse(data).map_err(&bad)?;
                    let w = World::from_toml(&msg.toml).map_err(|e| bad(e.to_string()))?;
                    world = Some((w, msg.seed));
                }
                TRUTH => {
                    if world.is_none() {
                        return Err(bad("a frame before the /world message".into()));
                    }
                    let msg: TruthMsg = parse(data).map_err(&bad)?;
                    let expected = frames.len() as u64 + u64::from(partial.is_some());
                    if msg.frame != expected {
                        return Err(bad(format!(
                            "frame {} where frame {expected} was due",
                            msg.frame
                        )));
                    }
                    if let Some(p) = partial.take() {
                        frames.push(complete(p)?);
                    }
                    partial = Some(Partial {
                        frame: Frame {
                            index: msg.frame,
                            episode: msg.episode,
                            time_s: msg.time_s,
                            truth: Pose {
                                x: msg.x_cm,
                                y: msg.y_cm,
                                theta: msg.theta_rad,
                            },
                            sonar: [0.0; SONAR_COUNT],
                            odometry: Odometry::default(),
                            image: [0.0; IMAGE_LEN],
                            labels: BTreeMap::new(),
                            commands: Vec::new(),
                        },
                        seen: [false; 4],
                    });
                }
                SONAR | ODOMETRY | CAMERA | LABELS | COMMANDS => {
                    let Some(p) = partial.as_mut() else {
                        return Err(bad("a message before the first /ground_truth".into()));
                    };
                    let slot = [SONAR, ODOMETRY, CAMERA, LABELS]
                        .iter()
                        .position(|t| *t == topic);
                    if let Some(slot) = slot {
                        if p.seen[slot] {
                            return Err(bad(format!(
                                "a second {topic} message in frame {}",
                                p.frame.index
                            )));
                        }
                        p.seen[slot] = true;
                    }
                    let check = |frame: u64| {
                        if frame == p.frame.index {
                            Ok(())
                        } else {
                            Err(bad(format!(
                                "belongs to frame {frame} inside frame {}",
                                p.frame.index
                            )))
                        }
                    };
                    match topic.as_str() {
                        SONAR => {
                            let msg: SonarMsg = parse(data).map_err(&bad)?;
                            check(msg.frame)?;
                            p.frame.sonar = msg.ranges_cm.try_into().map_err(|v: Vec<f32>| {
                                bad(format!("{} ranges, not {SONAR_COUNT}", v.len()))
                            })?;
                        }
                        ODOMETRY => {
                            let msg: OdometryMsg = parse(data).map_err(&bad)?;
                            check(msg.frame)?;
                            p.frame.odometry = Odometry {
                                rotation: msg.rotation_rad,
                                transl: msg.transl_cm,
                            };
                        }
                        CAMERA => {
                            let msg: ImageMsg = parse(data).map_err(&bad)?;
                            check(msg.frame)?;
                            if (
                                msg.width as usize,
                                msg.height as usize,
                                msg.encoding.as_str(),
                            ) != (IMAGE_WIDTH, IMAGE_HEIGHT, IMAGE_ENCODING)
                            {
                                return Err(bad(format!(
                                    "a {}x{} {} image, not {IMAGE_WIDTH}x{IMAGE_HEIGHT} \
                                     {IMAGE_ENCODING}",
                                    msg.width, msg.height, msg.encoding
                                )));
                            }
                            p.frame.image = msg.pixels.try_into().map_err(|v: Vec<f32>| {
                                bad(format!("{} pixel values, not {IMAGE_LEN}", v.len()))
                            })?;
                        }
                        LABELS => {
                            let msg: LabelsMsg = parse(data).map_err(&bad)?;
                            check(msg.frame)?;
                            p.frame.labels = msg.labels;
                        }
                        _ => {
                            let msg: CommandMsg = parse(data).map_err(&bad)?;
                            check(msg.frame)?;
                            p.frame.commands.push(msg.command);
                        }
                    }
                }
                other => return Err(bad(format!("unknown channel {other}"))),
            }
            last = Some(format!("message #{index} on {topic}"));
        }
        if let Some(p) = partial {
            frames.push(complete(p)?);
        }
        let (world, seed) = world.ok_or(LogError::Frame {
            frame: 0,
            reason: "the log has no /world message".into(),
        })?;
        Ok(Log {
            world,
            seed,
            frames,
        })
    }
}

fn parse<T: DeserializeOwned>(data: &[u8]) -> Result<T, String> {
    serde_json::from_slice(data).map_err(|e| format!("malformed message: {e}"))
}

fn complete(p: Partial) -> Result<Frame, LogError> {
    let missing: Vec<&str> = [SONAR, ODOMETRY, CAMERA, LABELS]
        .iter()
        .zip(p.seen)
        .filter(|(_, seen)| !seen)
        .map(|(t, _)| *t)
        .collect();
    if missing.is_empty() {
        Ok(p.frame)
    } else {
        Err(LogError::Frame {
            frame: p.frame.index,
            reason: format!("no {} message", missing.join(", no ")),
        })
    }
}
