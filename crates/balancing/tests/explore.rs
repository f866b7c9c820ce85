use hrg_balancing::plan::*;
use hrg_model::density::DensityHarmonic;
#[test]
fn explore() {
    let r = hrg_model::Resonator::default();
    let t = std::time::Instant::now();
    let b = Balancer::new(&r).unwrap();
    println!("setup {:?}", t.elapsed());
    let hs = [DensityHarmonic { order: 4, amplitude: 1e-3, phase_deg: 10.0 }];
    for n_sites in [4, 5, 8, 12, 16] {
        let req = PlanRequest { sites: equally_spaced(n_sites, 90.0, 0.0), max_removal_kg: None, harmonics: vec![] };
        let t = std::time::Instant::now();
        let p = b.plan(&hs, &[], &req).unwrap();
        println!("N={n_sites} {:?} before {} after {} ratio {:e} total {:e} iters {} removals {:?}", t.elapsed(), p.before.split.frequency_split_hz, p.after.split.frequency_split_hz, p.after.split.frequency_split_hz / p.before.split.frequency_split_hz, p.total_removed_kg, p.iterations, p.removals.iter().map(|r| (r.site, r.mass_kg)).collect::<Vec<_>>());
    }
    let hs = [DensityHarmonic { order: 4, amplitude: 1e-3, phase_deg: 10.0 }, DensityHarmonic { order: 1, amplitude: 1e-3, phase_deg: 30.0 }, DensityHarmonic { order: 3, amplitude: 1e-3, phase_deg: 50.0 }, DensityHarmonic { order: 2, amplitude: 1e-3, phase_deg: 0.0 }];
    for th in [90.0, 60.0] {
    let req = PlanRequest { sites: equally_spaced(16, th, 0.0), max_removal_kg: None, harmonics: vec![1,2,3] };
    let p = b.plan(&hs, &[], &req).unwrap();
    println!("before {:?}\nafter {:?}\nsplit {} -> {}", p.before.unbalance, p.after.unbalance, p.before.split.frequency_split_hz, p.after.split.frequency_split_hz);
    let mut sites = equally_spaced(16, 90.0, 0.0); sites.extend(equally_spaced(16, 50.0, 0.0));
    let req = PlanRequest { sites, max_removal_kg: None, harmonics: vec![1,2,3] };
    let p = b.plan(&hs, &[], &req).unwrap();
    println!("two latitudes after {:?}\nsplit {} -> {}", p.after.unbalance, p.before.split.frequency_split_hz, p.after.split.frequency_split_hz);
    }
    let m = hrg_balancing::identify::Measurement { split_hz: 2.111487020, low_axis_deg: 10.0 };
    println!("{:?}", b.identify(&m));
}
