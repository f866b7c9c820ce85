use hrg_model::Resonator;
use hrg_shells::{Model, energy, ritz};
fn main() {
    let mut r = Resonator::default();
    let args: Vec<String> = std::env::args().collect();
    if args.len() > 1 {
        r.thickness = r.radius / args[1].parse::<f64>().unwrap();
    }
    if args.len() > 2 {
        r.pole_angle_deg = args[2].parse().unwrap();
    }
    if args.len() > 3 {
        r.mode = args[3].parse().unwrap();
    }
    let ideal = hrg_model::derive(r.mode, r.pole_angle_deg).unwrap();
    let res = ideal.coefficients().evaluate(&r);
    println!(
        "inext f {} K {}",
        res.natural_frequency_hz, res.precession_factor
    );
    for m in [Model::KirchhoffLove, Model::ShearDeformable] {
        let t = std::time::Instant::now();
        let d = energy::derive(m, r.mode).unwrap();
        println!("{:?}: derive {:?}", m, t.elapsed());
        let mut prev = 0.0;
        for size in [4, 6, 8, 10, 12, 14, 16, 18, 20, 24, 28, 32] {
            let t = std::time::Instant::now();
            let b = ritz::default_basis(&d, &r, size);
            match ritz::solve(&d, &r, &b) {
                Ok(s) => {
                    println!(
                        "  N {size:2} f {:.12} rel {:.2e} K {:.10} c {:.10} m {:.6e} nodes {} qerr {:.1e} t {:?}",
                        s.natural_frequency_hz,
                        (s.natural_frequency_hz - prev) / s.natural_frequency_hz,
                        s.precession_factor,
                        s.split_coefficient,
                        s.modal_mass_kg,
                        s.quadrature_nodes,
                        s.quadrature_error,
                        t.elapsed()
                    );
                    prev = s.natural_frequency_hz;
                }
                Err(e) => println!("  N {size} err {e}"),
            }
        }
    }
}
