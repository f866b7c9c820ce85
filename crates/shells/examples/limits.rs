//! Prints the rates of the thin-shell limits (`cargo run --release -p hrg-shells --example limits`).
use hrg_model::Resonator;
use hrg_shells::{Model, ShellModel, models};
fn main() {
    let kl = ShellModel::new(Model::KirchhoffLove, 2).unwrap();
    let sd = ShellModel::new(Model::ShearDeformable, 2).unwrap();
    for rh in [10.0, 20.0, 40.0, 80.0, 160.0, 320.0] {
        let mut r = Resonator::default();
        r.thickness = r.radius / rh;
        let i = models::evaluate(Model::Inextensional, &r).unwrap();
        let a = kl.result(&r).unwrap();
        let b = sd.result(&r).unwrap();
        println!(
            "R/h {rh}: fKL/fI-1 {:.4e} dK {:.4e} dc {:.4e} | fSD/fKL-1 {:.4e} dK {:.4e} dc {:.4e} conv {:.1e} {:.1e}",
            a.natural_frequency_hz / i.natural_frequency_hz - 1.0,
            a.precession_factor - i.precession_factor,
            a.split_coefficient - i.split_coefficient,
            b.natural_frequency_hz / a.natural_frequency_hz - 1.0,
            b.precession_factor - a.precession_factor,
            b.split_coefficient - a.split_coefficient,
            a.basis_convergence,
            b.basis_convergence
        );
    }
}
