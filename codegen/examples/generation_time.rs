//! How long `Config::generate` takes for one robot file (all defaults),
//! and a hash of the output, to compare builds and changes:
//! `cargo run -p kanegen-codegen --example generation_time -- robots/panda.toml`
//! (opt-level 0, what a build script gets) or with `--release`.

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: generation_time ROBOT_FILE");
        std::process::exit(2);
    };
    let start = std::time::Instant::now();
    match kanegen_codegen::Config::from_file(&path).generate() {
        Ok(generated) => {
            let seconds = start.elapsed().as_secs_f64();
            // FNV-1a: the same output gives the same hash.
            let hash = generated
                .code
                .bytes()
                .fold(0xcbf2_9ce4_8422_2325_u64, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3));
            println!("{path}: {} bytes, FNV-1a {hash:016x}, {seconds:.3} s", generated.code.len());
        }
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
