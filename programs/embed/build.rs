// Compiles the CES half of the application into $OUT_DIR; `include_ces!(wall_keeper)` in
// src/lib.rs picks it up. Cargo reruns this when wall_keeper.ces or tuning.h changes.
fn main() {
    cesc::build::compile(&["src/wall_keeper.ces"]);
}
