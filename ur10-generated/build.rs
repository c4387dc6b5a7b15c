//! Generates the UR10's kinematics and dynamics into `$OUT_DIR/ur10.rs`
//! (with the `na` module, compiled with the crate's `nalgebra` feature, and
//! the eight-lane `f32::x8` batch;
//! with fused multiply–adds with its `fma` feature).
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let fma = std::env::var_os("CARGO_FEATURE_FMA").is_some();
    let config =
        kanegen_codegen::Config::new(kanegen_codegen::Robot::ur10()).nalgebra(true).x8(true).fused_multiply_add(fma);
    if let Err(e) = config.write_to_out_dir("ur10.rs") {
        println!("cargo:warning=kanegen: {e}");
        std::process::exit(1);
    }
}
