//! The carrier's gestures are visible in the 10 × 10 image: the hand regions (upper halves) of
//! a raised hand differ in colour from the wall there, for every clothes colour and lighting
//! of both days, and recorded labels follow what the image shows.

use ces_runtime::robot::{
    gesture_samples, record, Gesture, GestureSample, Log, World, IMAGE_WIDTH,
};
use std::path::Path;

fn world(name: &str) -> World {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../programs/worlds")
        .join(name);
    World::load(&path).unwrap()
}

fn px(image: &[f32], row: usize, col: usize, ch: usize) -> f64 {
    f64::from(image[(row * IMAGE_WIDTH + col) * 3 + ch])
}

/// How far the most different pixel of rows 1 to 3 of one image half is from the wall as lit
/// in this image: only a raised hand and arm reach up there (the head's top is at row 4). The
/// light is estimated from the top row of the same half, which is wall above the hands (the
/// light slopes from left to right).
fn hand_signal(world: &World, image: &[f32], cols: std::ops::Range<usize>) -> f64 {
    let wall = world.camera.wall_rgb;
    let light: Vec<f64> = (0..3)
        .map(|ch| {
            let top: f64 = cols.clone().map(|col| px(image, 0, col, ch)).sum();
            top / cols.len() as f64 / wall[ch]
        })
        .collect();
    let mut most: f64 = 0.0;
    for row in 1..4 {
        for col in cols.clone() {
            let d: f64 = (0..3)
                .map(|ch| (px(image, row, col, ch) - wall[ch] * light[ch]).abs())
                .sum();
            most = most.max(d);
        }
    }
    most
}

/// (his left hand: image right, his right hand: image left)
fn signals(world: &World, image: &[f32]) -> (f64, f64) {
    (
        hand_signal(world, image, 5..10),
        hand_signal(world, image, 0..5),
    )
}

fn check_day(name: &str, seed: u64) {
    let w = world(name);
    let samples = gesture_samples(&w, seed, 400);
    let (mut up, mut down) = ([Vec::new(), Vec::new()], [Vec::new(), Vec::new()]);
    for s in &samples {
        let (l, r) = signals(&w, &s.image);
        for (side, (value, raised)) in [(l, s.gesture.left()), (r, s.gesture.right())]
            .into_iter()
            .enumerate()
        {
            if raised {
                up[side].push(value);
            } else {
                down[side].push(value);
            }
        }
    }
    for side in 0..2 {
        let mean = |v: &Vec<f64>| v.iter().sum::<f64>() / v.len() as f64;
        let (m_up, m_down) = (mean(&up[side]), mean(&down[side]));
        assert!(
            m_up > 2.5 * m_down,
            "{name} side {side}: raised {m_up}, lowered {m_down}"
        );
    }
}

#[test]
fn raised_hands_change_the_hand_regions_on_day_one() {
    check_day("corridor.toml", 1);
}

#[test]
fn raised_hands_change_the_hand_regions_on_day_two() {
    check_day("corridor_day2.toml", 2);
}

/// Logistic regression on the 300 raw values, by full-batch gradient descent.
fn train(samples: &[(Vec<f64>, bool)]) -> Vec<f64> {
    let dim = samples[0].0.len() + 1;
    let mut w = vec![0.0; dim];
    for _ in 0..300 {
        let mut grad = vec![0.0; dim];
        for (x, y) in samples {
            let err = predict(&w, x) - f64::from(u8::from(*y));
            for (g, xi) in grad.iter_mut().zip(x.iter().chain([1.0].iter())) {
                *g += err * xi;
            }
        }
        for (wi, g) in w.iter_mut().zip(&grad) {
            *wi -= 2.0 * g / samples.len() as f64;
        }
    }
    w
}

fn predict(w: &[f64], x: &[f64]) -> f64 {
    let z: f64 = x.iter().zip(w).map(|(a, b)| a * b).sum::<f64>() + w[w.len() - 1];
    1.0 / (1.0 + (-z).exp())
}

/// The image relative to its mean brightness, which takes out most of the day's light.
fn relative(s: &GestureSample) -> Vec<f64> {
    let mean = s.image.iter().map(|&v| f64::from(v)).sum::<f64>() / s.image.len() as f64;
    s.image.iter().map(|&v| f64::from(v) / mean - 1.0).collect()
}

#[test]
fn a_linear_model_learns_the_gestures_and_recognises_them_on_another_day() {
    // The paper's protocol (Section 4.5): train on one day, validate on that day, test on an
    // independent set taken on another day with other clothes and light.
    let day1 = gesture_samples(&world("corridor.toml"), 5, 600);
    let held_out = gesture_samples(&world("corridor.toml"), 7, 400);
    let day2 = gesture_samples(&world("corridor_day2.toml"), 6, 400);
    for hand in ["left", "right"] {
        let raised = |g: Gesture| if hand == "left" { g.left() } else { g.right() };
        let set: Vec<_> = day1
            .iter()
            .map(|s| (relative(s), raised(s.gesture)))
            .collect();
        let w = train(&set);
        let accuracy = |samples: &[GestureSample]| {
            let right = samples
                .iter()
                .filter(|s| (predict(&w, &relative(s)) > 0.5) == raised(s.gesture))
                .count();
            right as f64 / samples.len() as f64
        };
        let (same_day, other_day) = (accuracy(&held_out), accuracy(&day2));
        assert!(same_day > 0.88, "{hand} hand: day-one accuracy {same_day}");
        assert!(
            other_day > 0.88,
            "{hand} hand: day-two accuracy {other_day}"
        );
    }
}

#[test]
fn the_two_days_look_different() {
    let (a, b) = (world("corridor.toml"), world("corridor_day2.toml"));
    let mean_image = |w: &World| {
        let s = gesture_samples(w, 3, 200);
        let mut m = vec![0.0; 300];
        for x in &s {
            for (acc, v) in m.iter_mut().zip(x.image) {
                *acc += f64::from(v) / 200.0;
            }
        }
        m
    };
    // Day two's light is darker: the mean wall brightness (top rows) is lower, before the
    // camera's white balance evens it out (as it partly evens out the clothes' colours).
    let raw = |w: &World| {
        let mut w = w.clone();
        w.camera.auto_white_balance = false;
        mean_image(&w)
    };
    let top = |m: &[f64]| m[..60].iter().sum::<f64>() / 60.0;
    let (ra, rb) = (raw(&a), raw(&b));
    assert!(top(&rb) < top(&ra) - 0.05, "{} vs {}", top(&rb), top(&ra));
    let (ma, mb) = (ra, rb);
    // And its torso (the centre) has other colours.
    let torso = |m: &[f64]| -> Vec<f64> { (0..3).map(|ch| m[(4 * 10 + 5) * 3 + ch]).collect() };
    let d: f64 = torso(&ma)
        .iter()
        .zip(torso(&mb))
        .map(|(x, y)| (x - y).abs())
        .sum();
    assert!(d > 0.05, "torso colours differ by {d}");
}

#[test]
fn a_recording_labels_the_gesture_while_the_carrier_is_in_view() {
    let w = world("corridor.toml");
    assert_eq!(w.missions[0].gesture, Gesture::Left);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("visit.mcap");
    record(w.clone(), 11, &path, Some(80)).unwrap();
    let log = Log::read(&path).unwrap();
    assert_eq!(log.frames.len(), 80);
    let shown: Vec<_> = log
        .frames
        .iter()
        .filter(|f| f.labels["target_left"] == 1.0)
        .collect();
    // He comes at 10 s; the operator lets the robot look 5 s, then drives off, and he leaves
    // once the robot has moved 20 cm.
    assert!(
        (8..=16).contains(&shown.len()),
        "{} frames show the gesture",
        shown.len()
    );
    assert!(shown.iter().all(|f| f.time_s >= 10.0 && f.time_s < 18.0));
    assert!(log.frames.iter().all(|f| f.labels["target_right"] == 0.0));
    // The raised left hand shows in the image's right half, not in its left.
    let mean = |v: &mut dyn Iterator<Item = f64>| {
        let v: Vec<f64> = v.collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    let left = mean(&mut shown.iter().map(|f| signals(&w, &f.image).0));
    let right = mean(&mut shown.iter().map(|f| signals(&w, &f.image).1));
    let before = mean(&mut log.frames[..20].iter().map(|f| signals(&w, &f.image).0));
    assert!(
        left > 2.0 * right && left > 2.0 * before,
        "{left} {right} {before}"
    );
}

/// With `auto_white_balance` every channel of a picture averages mid-grey (up to the values
/// clipped at 0 and 1), whatever the light; without it the darker day-two light shows.
#[test]
fn white_balance_brings_every_channel_to_mid_grey() {
    let channel_means = |w: &World| -> Vec<f64> {
        gesture_samples(w, 5, 20)
            .iter()
            .flat_map(|s| {
                (0..3).map(move |ch| {
                    s.image
                        .iter()
                        .skip(ch)
                        .step_by(3)
                        .map(|&v| f64::from(v))
                        .sum::<f64>()
                        / 100.0
                })
            })
            .collect()
    };
    let day2 = world("corridor_day2.toml");
    assert!(day2.camera.auto_white_balance);
    for m in channel_means(&day2) {
        assert!((m - 0.5).abs() < 0.03, "channel mean {m}");
    }
    let mut raw = day2.clone();
    raw.camera.auto_white_balance = false;
    let means = channel_means(&raw);
    assert!(means.iter().any(|m| (m - 0.5).abs() > 0.05), "{means:?}");
}
