//! Benchmarks of the trimming planner (release build, `cargo bench -p hrg-balancing --bench trim`).
//!
//! - one plan: the bounded least squares over 16 rim sites for a 4th harmonic, with the split
//!   and the unbalance before and after recomputed from scratch (target: under 1 ms);
//! - one plan that also cancels the unbalance of the harmonics 1-3 on 32 sites (two rings);
//! - a yield study of 100 000 resonators, 3 measure-plan-remove cycles each (target: under
//!   2 s on the 2-core reference machine), on all cores and on one;
//! - the one-off derivation of the models (`Balancer::new`).
//!
//! Reports the median and the minimum over repeated runs.

use hrg_balancing::plan::{Balancer, PlanRequest, equally_spaced};
use hrg_balancing::process::{ProcessConfig, YieldConfig, yield_study};
use hrg_model::Resonator;
use hrg_model::density::DensityHarmonic;
use std::hint::black_box;
use std::time::{Duration, Instant};

fn measure<F: FnMut()>(name: &str, batch: usize, rounds: usize, mut f: F) -> Duration {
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
        "{name:<60} median {:>12?}   min {:>12?}   ({rounds} rounds x {batch})",
        median, samples[0]
    );
    median
}

fn h(order: u32, amplitude: f64, phase_deg: f64) -> DensityHarmonic {
    DensityHarmonic {
        order,
        amplitude,
        phase_deg,
    }
}

fn main() {
    println!("hrg trim benchmarks (release)");
    // `-- yield`: only the yield study
    let only_yield = std::env::args().any(|a| a == "yield");
    let r = Resonator::default();
    let b = Balancer::new(&r).unwrap();
    if !only_yield {
        plans(&r, &b);
    }
    yields(&b);
}

fn plans(r: &Resonator, b: &Balancer) {
    measure("derive the models (Balancer::new), n = 2", 1, 5, || {
        black_box(Balancer::new(black_box(r)).unwrap());
    });
    let hs = [h(4, 1e-3, 10.0)];
    let req = PlanRequest {
        sites: equally_spaced(16, 90.0, 0.0),
        max_removal_kg: None,
        harmonics: vec![],
    };
    measure("one plan: 16 rim sites, split, recomputed", 100, 30, || {
        black_box(b.plan(black_box(&hs), &[], &req).unwrap());
    });
    let all = [
        h(4, 1e-3, 10.0),
        h(1, 1e-3, 30.0),
        h(2, 1e-3, 0.0),
        h(3, 1e-3, 50.0),
    ];
    let mut sites = equally_spaced(16, 90.0, 0.0);
    sites.extend(equally_spaced(16, 50.0, 0.0));
    let req2 = PlanRequest {
        sites,
        max_removal_kg: None,
        harmonics: vec![1, 2, 3],
    };
    measure(
        "one plan: 32 sites, split and harmonics 1-3, recomputed",
        20,
        30,
        || {
            black_box(b.plan(black_box(&all), &[], &req2).unwrap());
        },
    );
}

fn yields(b: &Balancer) {
    for threads in [0, 1] {
        let cfg = YieldConfig {
            process: ProcessConfig {
                cycles: 3,
                noise_hz: 0.002,
                removal_error: 0.05,
                seed: 1,
                sites: equally_spaced(16, 90.0, 0.0),
                max_removal_kg: None,
            },
            samples: 100_000,
            max_amplitude: 1e-3,
            target_split_hz: 0.01,
            threads,
        };
        measure(
            &format!(
                "yield study: 1e5 resonators x 3 cycles, {} thread(s)",
                if threads == 0 {
                    "all".to_string()
                } else {
                    threads.to_string()
                }
            ),
            1,
            5,
            || {
                black_box(yield_study(b, &cfg).unwrap());
            },
        );
    }
}
