//! Prints the mesh sequence of the default resonator (or `R/h` and a stem from the arguments).
use hrg_fem::Stem;
use hrg_fem::analysis::{material, shape};
use hrg_fem::solution::solve;
use hrg_model::Resonator;
use std::time::Instant;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mut r = Resonator::default();
    let mut stem = Stem::default();
    if args.len() > 1 {
        r.thickness = r.radius / args[1].parse::<f64>().unwrap();
    }
    if args.len() > 4 {
        stem.radius = args[2].parse().unwrap();
        stem.inner_length = args[3].parse().unwrap();
        stem.outer_length = args[4].parse().unwrap();
    }
    if args.len() > 6 {
        stem.inner_fillet_radius = args[5].parse().unwrap();
        stem.outer_fillet_radius = args[6].parse().unwrap();
    }
    hrg_fem::analysis::validate(&r, &stem, 1e-5).unwrap();
    let sh = shape(&r, &stem);
    let mat = material(&r);
    for level in [1usize, 2, 3, 4, 6, 8, 11] {
        let t = Instant::now();
        match solve(&sh, &mat, r.mode, level, 3) {
            Ok(s) => println!(
                "m={level} dofs={} el={} f={:.10} K={:.10} c={:.10} mac={:.6} wi={} steps={} freqs={:?} {:.1} ms",
                s.dofs,
                s.elements,
                s.frequency_hz,
                s.precession_factor,
                s.split_coefficient,
                s.mode_mac,
                s.wineglass_index,
                s.lanczos_steps,
                s.harmonic_frequencies_hz,
                t.elapsed().as_secs_f64() * 1e3
            ),
            Err(e) => println!("m={level} error {e}"),
        }
    }
    let inx = hrg_fem::analysis::inextensional(&r, &stem).unwrap();
    println!("{inx:?}");
}
