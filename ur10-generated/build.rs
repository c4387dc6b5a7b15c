//! Generates the UR10's kinematics and dynamics into `$OUT_DIR/ur10.rs`.
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if let Err(e) = kanegen_codegen::compile(kanegen_codegen::Robot::ur10(), "ur10.rs") {
        println!("cargo:warning=kanegen: {e}");
        std::process::exit(1);
    }
}
