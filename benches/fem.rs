//! Benchmark of `hrg fem` (release build, `cargo bench --bench fem`): the default resonator's
//! wineglass frequency, precession factor and split coefficient together, to the relative
//! error estimates 1e-5 and 1e-7, in-process (`hrg_fem::analyse`, FE part, and with the
//! inextensional model) and as a whole `hrg fem` process; reports dofs, the median wall time,
//! the CPU time of the process, and the true error against a reference from finer meshes
//! (Richardson on levels 11, 16, 22: up to about 80 000 unknowns).
//!
//! Targets (issue 8): 1e-5 under 50 ms, 1e-7 under 0.5 s, as a process, on the 2-core machine.

use hrg_fem::Stem;
use hrg_fem::analysis::{analyse, material, refine, shape};
use hrg_fem::refinement::richardson;
use hrg_fem::solution::solve;
use hrg_model::Resonator;
use std::process::Command;
use std::time::{Duration, Instant};

/// CPU time of this thread so far (Linux `/proc/thread-self/schedstat`, ns), if available:
/// on a shared machine the wall time includes waiting for a core.
fn cpu() -> Option<Duration> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: u64 = s.split_whitespace().next()?.parse().ok()?;
    Some(Duration::from_nanos(ns))
}

/// CPU time (user + system) of a child process, through `/usr/bin/time` when it exists.
fn child_cpu(exe: &std::path::Path, args: &[&str]) -> Option<Duration> {
    let out = Command::new("/usr/bin/time")
        .args(["-f", "%U %S"])
        .arg(exe)
        .args(args)
        .output()
        .ok()?;
    let err = String::from_utf8(out.stderr).ok()?;
    let last = err.lines().last()?;
    let v: Vec<f64> = last
        .split_whitespace()
        .filter_map(|x| x.parse().ok())
        .collect();
    (v.len() == 2).then(|| Duration::from_secs_f64(v[0] + v[1]))
}

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn main() {
    let r = Resonator::default();
    let st = Stem::default();
    let sh = shape(&r, &st);
    let mat = material(&r);
    println!("hrg fem benchmark (release), default resonator, n = 2");
    // reference
    let t = Instant::now();
    let levels = [11usize, 16, 22];
    let fine: Vec<_> = levels
        .iter()
        .map(|&l| solve(&sh, &mat, 2, l, 1).expect("reference mesh"))
        .collect();
    let reference = |f: fn(&hrg_fem::solution::MeshSolution) -> f64| {
        let v: Vec<f64> = fine.iter().map(f).collect();
        richardson(&levels, &v)
    };
    let f_ref = reference(|m| m.frequency_hz);
    let k_ref = reference(|m| m.precession_factor);
    let c_ref = reference(|m| m.split_coefficient);
    println!(
        "reference: f = {:.9} Hz (order {:.2}, change {:.1e}), K = {:.12}, c = {:.12}; {} dofs; {:.1} s",
        f_ref.value,
        f_ref.order.unwrap_or(f64::NAN),
        f_ref.error / f_ref.value,
        k_ref.value,
        c_ref.value,
        fine[2].dofs,
        t.elapsed().as_secs_f64()
    );
    let exe = std::env::var("CARGO_BIN_EXE_hrg")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|_| std::path::PathBuf::from("target/release/hrg"));
    for tol in [1e-5, 1e-7] {
        let rounds = 11;
        let mut fe = Vec::new();
        let mut fe_cpu = Vec::new();
        let mut whole = Vec::new();
        let mut res = None;
        for _ in 0..rounds {
            let (t, c) = (Instant::now(), cpu());
            let out = refine(&sh, &mat, 2, tol).expect("analysis");
            fe.push(t.elapsed());
            if let (Some(c0), Some(c1)) = (c, cpu()) {
                fe_cpu.push(c1 - c0);
            }
            res = Some(out);
            let t = Instant::now();
            let a = analyse(&r, &st, tol).expect("analysis");
            whole.push(t.elapsed());
            std::hint::black_box(a);
        }
        let (meshes, ex, _) = res.expect("ran");
        let dofs: usize = meshes.iter().map(|m| m.dofs).sum();
        let err = |x: f64, y: f64| ((x - y) / y).abs();
        println!(
            "tolerance {tol:.0e}: {} meshes, finest {} dofs ({} in all); estimate f {:.1e}, K {:.1e}, c {:.1e}; \
             true error f {:.1e}, K {:.1e}, c {:.1e}",
            meshes.len(),
            meshes.last().map_or(0, |m| m.dofs),
            dofs,
            ex[0].error / ex[0].value,
            ex[1].error / ex[1].value,
            ex[2].error / ex[2].value,
            err(ex[0].value, f_ref.value),
            err(ex[1].value, k_ref.value),
            err(ex[2].value, c_ref.value),
        );
        println!(
            "  in-process: FE only median wall {:?} (CPU {:?}), with the inextensional model median wall {:?}",
            median(fe),
            if fe_cpu.is_empty() {
                None
            } else {
                Some(median(fe_cpu))
            },
            median(whole)
        );
        let mut wall = Vec::new();
        for _ in 0..rounds {
            let t = Instant::now();
            let out = Command::new(&exe)
                .args(["fem", "--json", "--tolerance", &format!("{tol:e}")])
                .output()
                .expect("run hrg");
            wall.push(t.elapsed());
            assert!(out.status.success());
        }
        let tol_s = format!("{tol:e}");
        let args = ["fem", "--json", "--tolerance", tol_s.as_str()];
        let cpus: Vec<Duration> = (0..rounds).filter_map(|_| child_cpu(&exe, &args)).collect();
        println!(
            "  process `{} fem --json --tolerance {tol:e}`: median wall {:?}, median CPU {:?}",
            exe.display(),
            median(wall),
            if cpus.is_empty() {
                None
            } else {
                Some(median(cpus))
            }
        );
    }
}
