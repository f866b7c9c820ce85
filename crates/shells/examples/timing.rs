use hrg_model::Resonator;
use hrg_shells::{Model, energy, ritz};
fn main() {
    let r = Resonator::default();
    let which = std::env::args().nth(1).unwrap();
    let size: usize = std::env::args().nth(2).unwrap().parse().unwrap();
    let reps: usize = std::env::args().nth(3).unwrap().parse().unwrap();
    let m = if which == "kl" {
        Model::KirchhoffLove
    } else {
        Model::ShearDeformable
    };
    let t = std::time::Instant::now();
    let d = energy::derive(m, 2).unwrap();
    eprintln!("derive {:?}", t.elapsed());
    let b = ritz::default_basis(&d, &r, size);
    let mut f = 0.0;
    for _ in 0..reps {
        f += ritz::solve(&d, &r, &b).unwrap().natural_frequency_hz;
    }
    println!("{f}");
}
