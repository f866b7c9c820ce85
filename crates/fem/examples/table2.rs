//! Prints the paper's Table 2 done with the 3-D model, and the fillet sweeps of Fig. 7(g)-(h)
//! (`cargo run --release -p hrg-fem --example table2 [TOLERANCE]`); the data come from
//! `hrg_fem::studies`, which the docs generator can call.
use hrg_fem::studies::{fillet_sweep, table2};

fn main() {
    let tol: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1e-5);
    println!("Table 2 (tolerance {tol:e}): inextensional model against 3-D FE");
    println!(
        "| case | model pole angle | f0 model, Hz | f FE, Hz | FE error estimate, Hz | observed order | f0/f - 1 | K model | K FE | c_n model | c FE |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for row in table2(tol).expect("table 2") {
        let a = &row.analysis;
        println!(
            "| {} | {:.2}° | {:.2} | {:.3} | {:.1e} | {} | {:+.4} | {:.6} | {:.6} | {:.6} | {:.6} |",
            row.label,
            a.inextensional.pole_angle_deg,
            a.inextensional.natural_frequency_hz,
            a.natural_frequency_hz.value,
            a.natural_frequency_hz.error,
            a.natural_frequency_hz
                .order
                .map_or("-".into(), |p| format!("{p:.1}")),
            row.relative_difference(),
            a.inextensional.precession_factor,
            a.precession_factor.value,
            a.inextensional.split_coefficient,
            a.split_coefficient.value,
        );
    }
    let radii = [0.0, 0.00025, 0.0005, 0.001, 0.0015, 0.002];
    for inner in [true, false] {
        println!(
            "\nFE frequency against the {} fillet radius (stem r_s = 3 mm, 5 mm each side; other corner sharp)",
            if inner { "inner" } else { "outer" }
        );
        for (rf, a) in fillet_sweep(inner, &radii, tol).expect("sweep") {
            println!(
                "  r_f = {:.2} mm: f = {:.3} ± {:.1e} Hz",
                rf * 1e3,
                a.natural_frequency_hz.value,
                a.natural_frequency_hz.error
            );
        }
    }
}
