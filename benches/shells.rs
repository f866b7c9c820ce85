//! Benchmarks of the shell models of issue 9 (release build, `cargo bench --bench shells`).
//!
//! - the symbolic derivation of each model's energy functionals from the general strains
//!   (target: under 100 ms on the 2-core reference machine);
//! - one Ritz solution for a new material or size at the default basis size (target: under
//!   5 ms), and the full result (default size and the size - 4 convergence estimate, i.e. two
//!   Ritz solutions). A `ShellModel` keeps the matrices of its last bases split by parameter
//!   monomial, so a new material is a combination of stored matrices, the quadrature check on
//!   them and one eigen-solve; so is a new size for Kirchhoff-Love (its basis does not depend
//!   on `R, h`), while the shear-deformable basis follows `h/R` (rim stretch) and a new size
//!   assembles new matrices, as does every new basis (timed with new pole angles);
//!
//! Reports the median and the minimum over repeated runs, wall clock in process. Arguments
//! that do not start with `-` filter the benchmarks by name (all must occur), e.g.
//! `cargo bench --bench shells -- "new size" shear` (for profiling one of them);
//! `HRG_BENCH_ROUNDS=r` runs `r` rounds of one call each instead (e.g. under callgrind).

use hrg_model::Resonator;
use hrg_shells::models::default_basis_size;
use hrg_shells::{Model, ShellModel};
use std::hint::black_box;
use std::time::{Duration, Instant};

fn measure<F: FnMut()>(name: &str, batch: usize, rounds: usize, mut f: F) -> Option<Duration> {
    let filters: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    if !filters.iter().all(|f| name.contains(f.as_str())) {
        return None;
    }
    let (batch, rounds) = match std::env::var("HRG_BENCH_ROUNDS").map(|r| r.parse::<usize>()) {
        Ok(Ok(r)) if r > 0 => (1, r),
        _ => (batch, rounds),
    };
    let mut samples = Vec::with_capacity(rounds);
    for _ in 0..rounds {
        let t = Instant::now();
        for _ in 0..batch {
            f();
        }
        samples.push(t.elapsed() / batch as u32);
    }
    samples.sort();
    let median = samples[rounds / 2];
    println!(
        "{name:<58} median {:>12?}   min {:>12?}   ({rounds} rounds x {batch})",
        median, samples[0]
    );
    Some(median)
}

fn main() {
    println!("hrg shell-model benchmarks (release)");
    for model in [Model::KirchhoffLove, Model::ShearDeformable] {
        measure(
            &format!("symbolic derivation, {}, n = 2", model.cli_name()),
            1,
            15,
            || {
                black_box(ShellModel::new(black_box(model), 2).unwrap());
            },
        );
    }
    for model in [Model::KirchhoffLove, Model::ShearDeformable] {
        let m = ShellModel::new(model, 2).unwrap();
        let size = default_basis_size(model);
        let mut k = 0u64;
        measure(
            &format!(
                "Ritz solution, new material, {}, N = {size}",
                model.cli_name()
            ),
            5,
            15,
            || {
                k = k.wrapping_add(1);
                let r = Resonator {
                    youngs_modulus: 70e9 + (k % 100) as f64 * 1e8,
                    poisson_ratio: 0.15 + (k % 7) as f64 * 0.01,
                    ..Resonator::default()
                };
                black_box(m.solve(&r, size).unwrap().natural_frequency_hz);
            },
        );
        measure(
            &format!(
                "Ritz solution, new size (R/h 10..40), {}, N = {size}",
                model.cli_name()
            ),
            5,
            15,
            || {
                k = k.wrapping_add(1);
                let r = Resonator {
                    thickness: 0.015 / (10.0 + (k % 31) as f64),
                    ..Resonator::default()
                };
                black_box(m.solve(&r, size).unwrap().natural_frequency_hz);
            },
        );
        measure(
            &format!(
                "Ritz solution, new basis (pole angle), {}, N = {size}",
                model.cli_name()
            ),
            5,
            15,
            || {
                k = k.wrapping_add(1);
                let r = Resonator {
                    pole_angle_deg: 1.0 + (k % 37) as f64 * 0.5,
                    ..Resonator::default()
                };
                black_box(m.solve(&r, size).unwrap().natural_frequency_hz);
            },
        );
        let r = Resonator::default();
        measure(
            &format!(
                "full result (N and N - 4), new material, {}",
                model.cli_name()
            ),
            2,
            11,
            || {
                k = k.wrapping_add(1);
                let r = Resonator {
                    density: 2200.0 + (k % 50) as f64,
                    poisson_ratio: 0.15 + (k % 7) as f64 * 0.01,
                    ..r.clone()
                };
                black_box(m.result(&r).unwrap().natural_frequency_hz);
            },
        );
    }
}
