//! The UR10's inertial parameters as data: the regressor, the base
//! parameters and a payload given at run time (`cargo run --release -p
//! ur10-generated --example parameters`).
use ur10_generated as ur10;

fn main() {
    let q = [0.0, -1.2, 1.4, -0.2, 1.57, 0.0]; // rad
    let qd = [0.3, -0.2, 0.5, 0.1, -0.4, 0.6]; // rad/s
    let qdd = [0.1; 6]; // rad/s²

    // τ = Y π: the regressor times the standard parameters (ten per link).
    let y = ur10::regressor(&q, &qd, &qdd); // [[f64; 60]; 6]
    let tau = ur10::torques(&q, &qd, &qdd);
    for (row, t) in y.iter().zip(tau) {
        let y_pi: f64 = row.iter().zip(ur10::PARAMETERS).map(|(y, p)| y * p).sum();
        assert!((y_pi - t).abs() < 1e-12 * t.abs().max(1.0));
    }

    // τ = Y_b π_B with the 36 base parameters: what identification can see.
    let yb = ur10::base_regressor(&q, &qd, &qdd); // [[f64; 36]; 6]
    let pib = ur10::base_parameters_of(&ur10::PARAMETERS); // = BASE_PARAMETERS
    let t0: f64 = yb[0].iter().zip(pib).map(|(y, p)| y * p).sum();
    println!(
        "{} base parameters; the first is `{}` = {:.6}",
        ur10::NUM_BASE_PARAMETERS,
        ur10::BASE_PARAMETER_NAMES[0],
        pib[0]
    );
    println!("tau1 = {:.6} N·m, Y_b π_B gives {:.6}", tau[0], t0);

    // A 2 kg tool at run time: [m, m·c, I about the flange origin] in the flange frame.
    let (m, c) = (2.0, [0.0, 0.0, 0.1]);
    let (ixx, izz) = (0.0083 + m * c[2] * c[2], 0.0083); // a 0.2 m cube, moved 0.1 m out
    let payload = [m, m * c[0], m * c[1], m * c[2], ixx, 0.0, 0.0, ixx, 0.0, izz];
    let tau_p = ur10::torques_with_payload(&q, &qd, &qdd, &payload);
    let g_p = ur10::gravity_with_payload(&q, &payload);
    assert_eq!(ur10::torques_with_payload(&q, &qd, &qdd, &[0.0; 10]), tau); // bit for bit
    println!("with the tool: tau2 = {:.3} N·m (without {:.3}); gravity2 {:.3} N·m", tau_p[1], tau[1], g_p[1]);
}
