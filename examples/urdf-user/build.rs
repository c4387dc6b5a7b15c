//! The whole integration: one call in the build script.
fn main() {
    // `tip` may be omitted: the arm has a single moving leaf (tool0).
    if let Err(e) = kanegen_codegen::Config::from_file("arm.urdf").write_to_out_dir("arm.rs") {
        println!("cargo:warning={e}");
        std::process::exit(1);
    }
}
