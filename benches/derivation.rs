//! Benchmarks of the ideal-resonator derivation (release build, `cargo bench --bench derivation`).
//!
//! - the whole derivation from the general Kirchhoff-Love strains to `f0` and `K`
//!   (target: under 50 ms on the 2-core reference machine);
//! - the re-evaluation of `f0` (and every coefficient) for a new material at fixed `n`, `θ0`
//!   (target: under 1 µs).
//!
//! - the main job with the §4 steps, in-process by parts and as a whole `hrg` process
//!   (target: under 50 ms); `cargo bench --bench derivation -- main-job` runs only these.
//!
//! Reports the median and the minimum wall time over repeated runs and, since the machine is
//! shared, the CPU time (user + sys) per run, of this process (in-process parts, all threads)
//! or of the child processes (whole `hrg` process), from `/proc/self/stat` (Linux; clock
//! ticks of 10 ms, summed over all rounds, so the mean per run is good to about
//! `10 ms / rounds`), and the load average at the start.

use hrg_model::{Resonator, derive};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// `(user + sys of this process, user + sys of its waited-for children)` in clock ticks
/// (`/proc/self/stat` fields 14-17); zeros where `/proc` is not available.
fn cpu_ticks() -> (u64, u64) {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // the fields after `pid (comm) ` start with field 3
    let rest = stat.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<u64> = rest
        .split_whitespace()
        .map(|x| x.parse().unwrap_or(0))
        .collect();
    let field = |k: usize| f.get(k - 3).copied().unwrap_or(0);
    (field(14) + field(15), field(16) + field(17))
}

/// Clock ticks per second (`sysconf(_SC_CLK_TCK)`, 100 on Linux x86-64).
const CLK_TCK: f64 = 100.0;

fn measure<F: FnMut()>(name: &str, batch: usize, rounds: usize, mut f: F) -> Duration {
    let mut samples = Vec::with_capacity(rounds);
    let (own0, child0) = cpu_ticks();
    for _ in 0..rounds {
        let t = Instant::now();
        for _ in 0..batch {
            f();
        }
        samples.push(t.elapsed() / batch as u32);
    }
    let (own1, child1) = cpu_ticks();
    // a benchmark either runs child processes or works in-process
    let ticks = if child1 > child0 {
        child1 - child0
    } else {
        own1 - own0
    };
    let cpu_ms = ticks as f64 / CLK_TCK * 1e3 / (rounds * batch) as f64;
    samples.sort();
    let median = samples[rounds / 2];
    println!(
        "{name:<52} median {:>12?}   min {:>12?}   cpu {cpu_ms:>7.2} ms   ({rounds} rounds x {batch})",
        median, samples[0]
    );
    median
}

/// The main job with the §4 steps, as `hrg derive --mass-harmonic 4,1e-3,10 --rate 10` runs
/// it: in-process by parts, and as a whole `hrg` process (target: under 50 ms).
fn main_job() {
    use hrg_derivations::render::{Format, derivation};
    let r = Resonator::default();
    let imp = hrg_docs::site::example_imperfections();
    measure("main job, §3 model (derive)", 1, 20, || {
        black_box(derive(2, 0.0).unwrap());
    });
    measure("main job, §4 model (derive_imperfect)", 1, 10, || {
        black_box(hrg_model::derive_imperfect(2, 0.0).unwrap());
    });
    let ideal = derive(2, 0.0).unwrap();
    let imperfect = hrg_model::derive_imperfect(2, 0.0).unwrap();
    measure("main job, §3 and §4 steps from the models", 1, 20, || {
        let res = ideal.coefficients().evaluate(&r);
        black_box(hrg_derivations::section3::steps(&ideal, &r, &res));
        black_box(hrg_derivations::section4::steps(&ideal, &imperfect, &r, &imp).unwrap());
    });
    let d3 = hrg_derivations::section3::ideal(&r).unwrap();
    let d4 = hrg_derivations::section4::imperfect(&r, &imp).unwrap();
    measure("main job, text rendering of §3 and §4", 1, 20, || {
        black_box(derivation(&d3, Format::Text));
        black_box(derivation(&d4, Format::Text));
    });
    measure(
        "main job in-process (§3 + §4, text), main_job",
        1,
        10,
        || {
            let (d3, d4) = hrg_derivations::main_job::main_job(&r, &imp).unwrap();
            black_box(derivation(&d3, Format::Text) + &derivation(&d4.unwrap(), Format::Text));
        },
    );
    measure(
        "main job in-process, sequential (section3::ideal + section4::imperfect)",
        1,
        10,
        || {
            let d3 = hrg_derivations::section3::ideal(&r).unwrap();
            let d4 = hrg_derivations::section4::imperfect(&r, &imp).unwrap();
            black_box(derivation(&d3, Format::Text) + &derivation(&d4, Format::Text));
        },
    );
    let exe = env!("CARGO_BIN_EXE_hrg");
    for args in [
        vec!["derive"],
        vec!["derive", "--mass-harmonic", "4,1e-3,10", "--rate", "10"],
        vec!["frequency"],
        vec!["split", "--mass-harmonic", "4,1e-3,10"],
    ] {
        measure(
            &format!("whole process: hrg {}", args.join(" ")),
            1,
            30,
            || {
                let out = std::process::Command::new(exe)
                    .args(&args)
                    .output()
                    .unwrap();
                assert!(out.status.success());
                black_box(out.stdout.len());
            },
        );
    }
}

fn main() {
    println!(
        "hrg benchmarks (release); load average {}",
        std::fs::read_to_string("/proc/loadavg")
            .unwrap_or_default()
            .split_whitespace()
            .take(3)
            .collect::<Vec<_>>()
            .join(" ")
    );
    if std::env::args().any(|a| a == "main-job") {
        main_job();
        return;
    }
    main_job();
    for (n, pole) in [(2, 0.0), (3, 20.0), (6, 0.0)] {
        measure(
            &format!("full derivation, n = {n}, θ0 = {pole}°"),
            1,
            30,
            || {
                let d = derive(black_box(n), black_box(pole)).unwrap();
                black_box(d.coefficients().evaluate(&Resonator::default()));
            },
        );
    }
    let d = derive(2, 0.0).unwrap();
    let c = d.coefficients();
    let mut r = Resonator::default();
    let mut k = 0u64;
    measure(
        "re-evaluate f0, K, m, k, G, c for a new material",
        100_000,
        50,
        || {
            k = k.wrapping_add(1);
            r.youngs_modulus = 70e9 + (k % 1000) as f64 * 1e7;
            r.density = 2200.0 + (k % 7) as f64;
            black_box(c.evaluate(black_box(&r)).natural_frequency_hz);
        },
    );

    // Paper §4: the split for a new set of harmonics at fixed n, θ0 (target: under 1 µs).
    measure(
        "imperfect derivation (§4), n = 2, θ0 = 0°",
        1,
        10,
        || {
            black_box(hrg_model::derive_imperfect(2, 0.0).unwrap());
        },
    );
    let model = hrg_model::derive_imperfect(2, 0.0).unwrap().split_model(&d);
    let r = Resonator::default();
    let mut k = 0u64;
    let mut hs = [
        hrg_model::density::DensityHarmonic {
            order: 0,
            amplitude: 0.0,
            phase_deg: 0.0,
        },
        hrg_model::density::DensityHarmonic {
            order: 2,
            amplitude: 0.0,
            phase_deg: 0.0,
        },
        hrg_model::density::DensityHarmonic {
            order: 4,
            amplitude: 0.0,
            phase_deg: 0.0,
        },
    ];
    measure(
        "split for a new set of harmonics (k = 0, 2, 4)",
        100_000,
        50,
        || {
            k = k.wrapping_add(1);
            let x = (k % 997) as f64 * 1e-6;
            hs[0].amplitude = x;
            hs[1].amplitude = 2.0 * x;
            hs[2].amplitude = x;
            hs[2].phase_deg = (k % 90) as f64;
            black_box(
                model
                    .split(black_box(&r), black_box(&hs), &[])
                    .unwrap()
                    .frequency_split_hz,
            );
        },
    );
    let cfg = hrg_model::montecarlo::Config {
        samples: 1_000_000,
        max_amplitude: 1e-3,
        kmax: 6,
        seed: 1,
        bins: 30,
        threads: 0,
    };
    measure(
        "Monte Carlo, 1 000 000 resonators, k = 0..6, all cores",
        1,
        5,
        || {
            black_box(hrg_model::montecarlo::run(&model, &r, &cfg).unwrap());
        },
    );
    let one = hrg_model::montecarlo::Config { threads: 1, ..cfg };
    measure("Monte Carlo, 1 000 000 resonators, 1 thread", 1, 3, || {
        black_box(hrg_model::montecarlo::run(&model, &r, &one).unwrap());
    });
}
