//! Prints the model-error table (`cargo run --release -p hrg-shells --example error_table`).
fn main() {
    let rows = hrg_shells::models::default_error_table().unwrap();
    println!(
        "n  θ0   R/h   f_inext (Hz)   f_KL (Hz)   f_SD (Hz)   KL/inext-1   SD/inext-1  SD/KL-1  conv(KL,SD)"
    );
    for r in rows {
        let [a, b, c] = r.frequencies_hz;
        println!(
            "{} {:>4} {:>5} {:>12.3} {:>12.3} {:>12.3} {:>+10.3}% {:>+10.3}% {:>+8.3}% {:.0e} {:.0e}",
            r.n,
            r.pole_angle_deg,
            r.radius_over_thickness,
            a,
            b,
            c,
            100.0 * (b / a - 1.0),
            100.0 * (c / a - 1.0),
            100.0 * (c / b - 1.0),
            r.basis_convergence[0],
            r.basis_convergence[1]
        );
    }
}
