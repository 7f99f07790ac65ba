//! MCAP logs: a recording reads back equal to what was simulated; replay gives the recorded
//! frames and labels and ends at the end of the log; truncated, corrupt or incomplete logs are
//! errors that name the message or frame.

use ces_runtime::robot::{
    hal, record, run_with_robot, Command, Driver, Frame, Log, LogError, LogWriter, ReplayRobot,
    Robot, RunEnd, Simulator, World, IMAGE_LEN,
};
use std::collections::BTreeMap;
use std::path::Path;

fn corridor() -> World {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs/worlds/corridor.toml");
    World::load(&path).unwrap()
}

/// Frames of a joystick run through the first visit.
fn simulate(frames: usize) -> Vec<Frame> {
    let w = corridor();
    let labels = w.labels.recorded.clone();
    let mut sim = Simulator::new(w, 4, Driver::Joystick).unwrap();
    let mut out = Vec::new();
    for i in 0..frames {
        if i > 0 {
            assert!(sim.advance());
        }
        out.push(sim.frame(0, &labels));
    }
    out
}

fn write(path: &Path, frames: &[Frame]) {
    let mut writer = LogWriter::create(path, &corridor(), 4).unwrap();
    for f in frames {
        writer.write_frame(f).unwrap();
    }
    writer.finish().unwrap();
}

#[test]
fn a_log_reads_back_exactly_what_was_written() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.mcap");
    let mut frames = simulate(60);
    frames[3].commands = vec![
        Command::SetVel {
            trans_cm_s: 12.5,
            rot_rad_s: -0.1,
        },
        Command::Horn,
    ];
    frames[7].labels.clear();
    write(&path, &frames);
    let log = Log::read(&path).unwrap();
    assert_eq!(log.world, corridor());
    assert_eq!(log.seed, 4);
    assert_eq!(log.frames, frames);
    // `record` writes the same frames the simulator gives.
    let path2 = dir.path().join("recorded.mcap");
    record(corridor(), 4, &path2, Some(60)).unwrap();
    let mut expected = simulate(60);
    expected.iter_mut().for_each(|f| f.commands.clear());
    assert_eq!(Log::read(&path2).unwrap().frames, expected);
}

#[test]
fn every_truncation_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.mcap");
    write(&path, &simulate(5));
    let bytes = std::fs::read(&path).unwrap();
    for cut in (0..bytes.len()).step_by(97).chain([bytes.len() - 1]) {
        let err = Log::from_bytes(&bytes[..cut]).expect_err("a truncated log must not read");
        let text = err.to_string();
        assert!(text.contains("robot log"), "{text}");
        if cut > bytes.len() / 2 {
            // Far enough in, the error names the last good message.
            assert!(
                matches!(&err, LogError::Container { messages, last: Some(_), .. } if *messages > 0),
                "cut at {cut}: {text}"
            );
        }
    }
}

#[test]
fn a_flipped_byte_in_a_message_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.mcap");
    write(&path, &simulate(5));
    let bytes = std::fs::read(&path).unwrap();
    let key = b"\"ranges_cm\":[";
    let hits: Vec<usize> = bytes
        .windows(key.len())
        .enumerate()
        .filter(|(_, w)| *w == key)
        .map(|(i, _)| i + key.len())
        .collect();
    assert_eq!(hits.len(), 5);
    for i in hits {
        // A digit of the first range: still valid JSON, so only the chunk CRC can tell.
        let mut bad = bytes.clone();
        assert!(bad[i].is_ascii_digit());
        bad[i] = if bad[i] == b'9' { b'1' } else { bad[i] + 1 };
        let err = Log::from_bytes(&bad)
            .expect_err("a corrupt log must not read")
            .to_string();
        assert!(err.contains("corrupt") && err.contains("CRC"), "{err}");
    }
}

/// A hand-made MCAP with the given (topic, json) messages and the real schemas' names.
fn handmade(messages: &[(&str, String)]) -> Vec<u8> {
    let mut buf = std::io::Cursor::new(Vec::new());
    {
        let mut w = mcap::WriteOptions::new()
            .compression(None)
            .create(&mut buf)
            .unwrap();
        let mut ids = BTreeMap::new();
        for (i, (topic, data)) in messages.iter().enumerate() {
            let id = *ids.entry(*topic).or_insert_with(|| {
                let schema = w.add_schema(topic, "jsonschema", b"{}").unwrap();
                w.add_channel(schema, topic, "json", &BTreeMap::new())
                    .unwrap()
            });
            let header = mcap::records::MessageHeader {
                channel_id: id,
                sequence: i as u32,
                log_time: 0,
                publish_time: 0,
            };
            w.write_to_known_channel(&header, data.as_bytes()).unwrap();
        }
        w.finish().unwrap();
    }
    buf.into_inner()
}

fn frame_messages(frame: u64, sonar: usize) -> Vec<(&'static str, String)> {
    let ranges = vec![100.0; sonar];
    let pixels = vec![0.5; IMAGE_LEN];
    vec![
        (
            "/ground_truth",
            format!(
                r#"{{"frame":{frame},"episode":0,"time_s":0.0,"x_cm":1.0,"y_cm":2.0,"theta_rad":0.5}}"#
            ),
        ),
        (
            "/sonar",
            format!(r#"{{"frame":{frame},"ranges_cm":{ranges:?}}}"#),
        ),
        (
            "/odometry",
            format!(r#"{{"frame":{frame},"rotation_rad":0.0,"transl_cm":0.0}}"#),
        ),
        (
            "/camera",
            format!(
                r#"{{"frame":{frame},"width":10,"height":10,"encoding":"rgb_f32_rowmajor","pixels":{pixels:?}}}"#
            ),
        ),
        (
            "/labels",
            format!(r#"{{"frame":{frame},"labels":{{"x_target":1.0}}}}"#),
        ),
    ]
}

fn world_message() -> (&'static str, String) {
    let toml = corridor().to_toml();
    (
        "/world",
        serde_json::json!({ "seed": 1, "toml": toml }).to_string(),
    )
}

#[test]
fn hand_made_logs_read_and_their_faults_are_named() {
    let mut good = vec![world_message()];
    good.extend(frame_messages(0, 24));
    good.extend(frame_messages(1, 24));
    let log = Log::from_bytes(&handmade(&good)).unwrap();
    assert_eq!(log.frames.len(), 2);
    assert_eq!(log.frames[1].labels["x_target"], 1.0);

    // 23 sonar ranges in frame 1: message #7 is frame 1's /sonar.
    let mut short = vec![world_message()];
    short.extend(frame_messages(0, 24));
    short.extend(frame_messages(1, 23));
    let err = Log::from_bytes(&handmade(&short)).unwrap_err().to_string();
    assert!(
        err.contains("message #7 on /sonar") && err.contains("23 ranges"),
        "{err}"
    );

    // Frame 0 lacks its camera image.
    let mut missing = vec![world_message()];
    missing.extend(
        frame_messages(0, 24)
            .into_iter()
            .filter(|m| m.0 != "/camera"),
    );
    missing.extend(frame_messages(1, 24));
    let err = Log::from_bytes(&handmade(&missing))
        .unwrap_err()
        .to_string();
    assert!(err.contains("frame 0") && err.contains("/camera"), "{err}");

    // The last frame lacks its labels.
    let mut last = vec![world_message()];
    last.extend(
        frame_messages(0, 24)
            .into_iter()
            .filter(|m| m.0 != "/labels"),
    );
    let err = Log::from_bytes(&handmade(&last)).unwrap_err().to_string();
    assert!(err.contains("frame 0") && err.contains("/labels"), "{err}");

    // A frame skipped.
    let mut skip = vec![world_message()];
    skip.extend(frame_messages(0, 24));
    skip.extend(frame_messages(2, 24));
    let err = Log::from_bytes(&handmade(&skip)).unwrap_err().to_string();
    assert!(
        err.contains("message #6 on /ground_truth") && err.contains("frame 1 was due"),
        "{err}"
    );

    // Malformed JSON.
    let mut junk = vec![world_message()];
    junk.extend(frame_messages(0, 24));
    junk[3].1 = "{\"frame\":0,".into();
    let err = Log::from_bytes(&handmade(&junk)).unwrap_err().to_string();
    assert!(
        err.contains("message #3 on /odometry") && err.contains("malformed"),
        "{err}"
    );

    // No world.
    let err = Log::from_bytes(&handmade(&frame_messages(0, 24)))
        .unwrap_err()
        .to_string();
    assert!(err.contains("/world"), "{err}");
}

#[test]
fn replay_gives_the_recorded_frames_labels_and_ends_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.mcap");
    let mut frames = simulate(6);
    frames[2].labels.clear();
    write(&path, &frames);
    let robot = ReplayRobot::open(&path).unwrap();
    let seen = std::cell::RefCell::new(Vec::new());
    let (end, robot) = run_with_robot(Box::new(robot), || {
        let mut scan = [0.0; 24];
        let mut image = [0.0; IMAGE_LEN];
        assert_eq!(hal::get_target("x_target"), None, "no frame entered yet");
        loop {
            hal::get_sonar(&mut scan);
            hal::get_image(&mut image);
            let odom = hal::get_odom();
            seen.borrow_mut().push((
                scan,
                image,
                odom,
                hal::get_target("y_target"),
                hal::get_target("no_such_target"),
            ));
            assert!(hal::get_button(), "replay never waits for the button");
            hal::set_vel(10.0, 0.0);
        }
    });
    assert!(matches!(end, RunEnd::EndOfRun));
    let seen = seen.into_inner();
    assert_eq!(seen.len(), 6);
    for (f, (scan, image, odom, y, none)) in frames.iter().zip(&seen) {
        assert_eq!(&f.sonar, scan);
        assert_eq!(&f.image, image);
        assert_eq!(&f.odometry, odom);
        assert_eq!(*y, f.labels.get("y_target").copied());
        assert_eq!(*none, None);
    }
    assert_eq!(seen[2].3, None, "an unlabelled frame gives None");
    assert_eq!(robot.metrics().frames, 6);
}

#[test]
fn replay_sums_the_odometry_of_frames_the_program_skipped() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.mcap");
    let frames = simulate(60);
    write(&path, &frames);
    let mut robot = ReplayRobot::open(&path).unwrap();
    let mut scan = [0.0; 24];
    // Frames 0..=3 by sonar reads, then one odometry read covers all four.
    for _ in 0..4 {
        robot.get_sonar(&mut scan);
    }
    let o = robot.get_odom();
    let sum: f64 = frames[..4]
        .iter()
        .map(|f| f64::from(f.odometry.transl))
        .sum();
    assert_eq!(o.transl, sum as f32);
    let dataset = robot.load_data();
    assert_eq!(dataset.records.len(), 60);
    assert_eq!(dataset.records[0].sensor_data.len(), 164);
    assert_eq!(dataset.records[0].new_episode_flag, 1);
    assert!(dataset.records[1..].iter().all(|r| r.new_episode_flag == 0));
}
