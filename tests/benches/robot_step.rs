//! The robot programs' step times (issue #5), each beside a baseline measured in the same run:
//!
//! - one BaLL update step (programs/ball.ces, Table 4's lines 31-56 for one record), beside
//!   the same step of plain Markov localization (programs/markov_localization.ces, which
//!   carries the same gradients but takes no training step and does not update the map);
//! - one control cycle of the mail robot (programs/mail_robot.ces, one iteration of its main
//!   loop: localization, nets, probloops, with the simulator answering its HAL calls), beside
//!   the simulator alone producing the same frames (what the HAL costs).
//!
//! docs/benchmarks.md has the figures and how to read them.

use ces_runtime::learn;
use ces_runtime::robot::ball_eval::DatasetRobot;
use ces_runtime::robot::{
    self, end_of_run, Dataset, Driver, Robot, RunEnd, SimRobot, Simulator, World,
};
use criterion::{criterion_group, criterion_main, Criterion};
use std::path::Path;
use std::time::{Duration, Instant};

ces_runtime::include_ces!(ball);
ces_runtime::include_ces!(markov_localization);
ces_runtime::include_ces!(mail_robot);

fn world() -> World {
    World::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../programs/worlds/corridor.toml"
    )))
    .expect("the default world loads")
}

/// Training records of the BaLL benchmark (3 episodes of 20 frames: a map of 40 other-episode
/// records for each step), and the steps timed per run after the map is built.
const EPISODES: u32 = 3;
const FRAMES: u32 = 20;
const STEPS: usize = 20;

/// Times `steps` update steps of a localization program: a run ended by the trace hook once
/// line 56 has run `steps` times, less a run ended after one (LOAD_DATA, the map, one step).
fn localization_steps(main: fn() -> i32, data: &Dataset, iters: u64) -> Duration {
    // On a fresh thread each: approximators are per thread, so every run starts from the same
    // untrained p (BaLL trained on and on would time ever sharper beliefs).
    let run = |steps: usize| {
        let data = data.clone();
        std::thread::spawn(move || timed_run(main, data, steps))
            .join()
            .expect("the run does not panic")
    };
    (0..iters)
        .map(|_| run(STEPS + 1).saturating_sub(run(1)))
        .sum::<Duration>()
        / STEPS as u32
}

fn timed_run(main: fn() -> i32, data: Dataset, steps: usize) -> Duration {
    let mut seen = 0;
    learn::start_trace(Some(Box::new(move |_| {
        seen += 1;
        if seen >= steps {
            end_of_run()
        }
    })));
    let start = Instant::now();
    let (end, _) = robot::run_with_robot(Box::new(DatasetRobot(data)), main);
    let took = start.elapsed();
    assert!(
        matches!(end, RunEnd::EndOfRun),
        "the program ran to its end"
    );
    assert_eq!(learn::take_trace().len(), steps);
    took
}

fn ball_step(c: &mut Criterion) {
    let mut w = world();
    w.dataset.episodes = EPISODES;
    w.dataset.frames = FRAMES;
    let data = Dataset::generate(&w, 0);
    let mut group = c.benchmark_group("ball_update_step");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(20));
    group.bench_function("BaLL (ball.ces)", |b| {
        b.iter_custom(|iters| localization_steps(ball::ces_main, &data, iters))
    });
    group.bench_function("Markov localization (markov_localization.ces)", |b| {
        b.iter_custom(|iters| localization_steps(markov_localization::ces_main, &data, iters))
    });
    group.finish();
}

/// Frames of the mail robot's benchmark run: the time limit ends it.
const CYCLES: u64 = 40;

fn short_world() -> World {
    let mut w = world();
    w.sim.max_time_s = CYCLES as f64 * w.sim.frame_s;
    w
}

/// The same frames from the simulator alone: advance, sonar, odometry, image.
fn simulator_frames(w: &World) -> u64 {
    let mut sim = Simulator::new(w.clone(), 1, Driver::Program).expect("the world is valid");
    let mut frames = 1;
    let _ = (sim.sonar(), sim.odometry(), sim.image());
    while sim.advance() {
        let _ = (sim.sonar(), sim.odometry(), sim.image());
        frames += 1;
    }
    frames
}

fn mail_robot_cycle(c: &mut Criterion) {
    let w = short_world();
    let frames = simulator_frames(&w);
    // As in the closed-loop evaluation: trained nets are frozen, so they carry no gradients.
    learn::set_frozen(true);
    let run = || {
        let mut robot = SimRobot::new(w.clone(), 1, Driver::Program, None).expect("builds");
        let end = mail_robot::run(&mut robot);
        assert!(
            matches!(end, RunEnd::EndOfRun),
            "the time limit ends the run"
        );
        robot.metrics().frames
    };
    assert_eq!(run(), frames, "one program cycle per simulated frame");
    let mut group = c.benchmark_group("mail_robot_cycle");
    group.sample_size(10);
    group.bench_function("mail_robot.ces cycle (with its simulated HAL)", |b| {
        b.iter_custom(|iters| {
            let start = Instant::now();
            for _ in 0..iters {
                run();
            }
            start.elapsed() / frames as u32
        })
    });
    group.bench_function("simulator frame alone", |b| {
        b.iter_custom(|iters| {
            let start = Instant::now();
            for _ in 0..iters {
                simulator_frames(&w);
            }
            start.elapsed() / frames as u32
        })
    });
    group.finish();
    learn::set_frozen(false);
}

criterion_group!(benches, ball_step, mail_robot_cycle);
criterion_main!(benches);
