// build.rs — kanegen-codegen is the only (build-)dependency; the generated code needs nothing
fn main() {
    let result = kanegen_codegen::Config::from_file("arm.urdf") // or a .toml; .tip(LINK), .lock(JOINT, VALUE)
        .write_to_out_dir("arm.rs"); // writes only when the contents change; prints cargo:rerun-if-changed
    if let Err(e) = result {
        println!("cargo:warning={e}"); // Display: file, line, element and reason
        std::process::exit(1);
    }
}
