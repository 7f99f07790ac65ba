// The robot programs the benchmarks and the BaLL report run, compiled to Rust modules in
// $OUT_DIR (`ces_runtime::include_ces!(ball)` and so on). Cargo reruns this when they change.
// CES_BALL_PASSES=N at build time compiles BaLL and its baseline with N passes over the data
// (their `PASSES`, default 3).
fn main() {
    let mut config = cesc::build::Config::new();
    for file in [
        "../programs/ball.ces",
        "../programs/markov_localization.ces",
        "../programs/mail_robot.ces",
    ] {
        config.file(file);
    }
    println!("cargo:rerun-if-env-changed=CES_BALL_PASSES");
    if let Ok(passes) = std::env::var("CES_BALL_PASSES") {
        config.define(format!("PASSES={passes}"));
    }
    config.compile_or_exit();
}
