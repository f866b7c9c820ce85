//! The basis convergence of the shear-deformable model, checked against an independent basis
//! (`cargo run --release -p hrg-shells --example sd_convergence`).
//!
//! For every resonator of the docs' model-error grid: the default result (its size `N` and the
//! `|f(N) - f(N-4)|/f` estimate) against the plain Legendre basis (linear map, no stretch) with
//! 60 and 64 functions at a clamped cut, or the default map with 56 functions at a closed pole
//! (where the linear map is not used: the rim layer needs the stretch). Then, for the thinnest
//! clamped cut, the error against that reference as `N` grows, for the default map and for the
//! rim stretch alone (the map before the cut stretch): the observed convergence rate.
use hrg_model::Resonator;
use hrg_shells::basis::{Basis, Edge};
use hrg_shells::{Model, ShellModel, ritz};

fn resonator(n: u32, pole: f64, rh: f64) -> Resonator {
    Resonator {
        mode: n,
        pole_angle_deg: pole,
        thickness: 0.015 / rh,
        ..Resonator::default()
    }
}

fn linear(m: &ShellModel, r: &Resonator, size: usize) -> f64 {
    let b = Basis::legendre(
        size,
        Edge::of_pole_angle(r.pole_angle()),
        r.mode,
        Model::ShearDeformable.field_names(),
        false,
    );
    ritz::solve(&m.derivation, r, &b)
        .unwrap()
        .natural_frequency_hz
}

fn main() {
    let mut worst: f64 = 0.0;
    println!("n  θ0  R/h   N  estimate   error vs reference   (reference's own change)");
    for n in [2u32, 3] {
        let m = ShellModel::new(Model::ShearDeformable, n).unwrap();
        for pole in [0.0f64, 10.0, 20.0] {
            for rh in [10.0, 15.0, 20.0, 30.0, 40.0, 60.0] {
                let r = resonator(n, pole, rh);
                let res = m.result(&r).unwrap();
                let (coarse, fine) = if pole > 0.0 {
                    (linear(&m, &r, 60), linear(&m, &r, 64))
                } else {
                    let f = |s| m.solve(&r, s).unwrap().natural_frequency_hz;
                    (f(52), f(56))
                };
                let err = res.natural_frequency_hz / fine - 1.0;
                worst = worst.max(err.abs());
                println!(
                    "{n} {pole:>4} {rh:>4} {:>3}  {:.1e}   {err:+.1e}   ({:+.1e})",
                    res.basis_size,
                    res.basis_convergence,
                    coarse / fine - 1.0
                );
            }
        }
    }
    println!("largest |error| of the default result: {worst:.1e}");
    let (m, r) = (
        ShellModel::new(Model::ShearDeformable, 2).unwrap(),
        resonator(2, 20.0, 60.0),
    );
    let fref = linear(&m, &r, 64);
    println!("n = 2, θ0 = 20°, R/h = 60: error against the linear basis, N = 64 ({fref:.10} Hz)");
    for size in (8..=48).step_by(4) {
        let new = m.solve(&r, size).unwrap().natural_frequency_hz;
        let rim = ritz::default_basis(&m.derivation, &r, size).cut_stretched(0.0);
        let old = ritz::solve(&m.derivation, &r, &rim)
            .unwrap()
            .natural_frequency_hz;
        println!(
            "N {size:>2}  default map {:+.2e}   rim stretch alone {:+.2e}",
            new / fref - 1.0,
            old / fref - 1.0
        );
    }
}
