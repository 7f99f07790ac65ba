// The robot programs the benchmarks and the BaLL report run, compiled to Rust modules in
// $OUT_DIR (`ces_runtime::include_ces!(ball)` and so on). Cargo reruns this when they change.
fn main() {
    cesc::build::compile(&[
        "../programs/ball.ces",
        "../programs/markov_localization.ces",
        "../programs/mail_robot.ces",
    ]);
}
