//! `ball.report.json`: BaLL (programs/ball.ces) against plain Markov localization
//! (programs/markov_localization.ces) on held-out episodes, by the protocol of
//! `ces_runtime::robot::ball_eval`. Configured by the environment (`CES_WORLD`, default the
//! corridor; `CES_SEED`, `CES_BALL_EPISODES`, `CES_BALL_FRAMES`, `CES_BALL_HELD_OUT`, `CES_OUT`).
//!
//! ```sh
//! cargo run --release -p ces-tests --bin ball_report
//! ```

use ces_runtime::robot::ball_eval::{evaluate, BallEval};

ces_runtime::include_ces!(ball);
ces_runtime::include_ces!(markov_localization);

fn main() {
    // A runtime fault ends a method's run as a panic, which the evaluation catches and this
    // report prints with the method's figures ("ended by"); Rust's hook would print it first,
    // as a crash.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let fault = info
            .payload()
            .downcast_ref::<String>()
            .is_some_and(|m| m.contains(": runtime error: "));
        if !fault {
            default_hook(info);
        }
    }));
    if std::env::var_os("CES_WORLD").is_none() {
        let world = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../programs/worlds/corridor.toml"
        );
        // SAFETY: single-threaded here, before anything reads the environment.
        unsafe { std::env::set_var("CES_WORLD", world) };
    }
    let report = BallEval::from_env().and_then(|cfg| {
        eprintln!(
            "BaLL and Markov localization on {} (report: {}) ...",
            cfg.world.display(),
            cfg.report.display()
        );
        evaluate(ball::ces_main, markov_localization::ces_main, &cfg)
    });
    match report {
        Ok(r) => {
            // With no record evaluated (a fault in training) the errors are undefined.
            let cm = |v: f64| {
                if v.is_finite() {
                    format!("{v:.1} cm")
                } else {
                    "n/a".to_string()
                }
            };
            for (name, m) in [("BaLL", &r.ball), ("Markov localization", &r.baseline)] {
                println!(
                    "{name}: mean error {}, 95th percentile {} over {} held-out records; training {:.1} s, evaluation {:.1} s{}",
                    cm(m.mean_error_cm),
                    cm(m.p95_error_cm),
                    m.evaluated_records,
                    m.training_s,
                    m.evaluation_s,
                    m.fault.as_deref().map_or(String::new(), |f| format!(" (ended by: {f})"))
                );
            }
        }
        Err(e) => {
            eprintln!("ball_report: {e}");
            std::process::exit(1);
        }
    }
}
