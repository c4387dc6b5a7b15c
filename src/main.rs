//! The kanegen command line.
fn main() {
    println!("{}", ur10_generated::DOF);
}
