use hrg_gyro::control::Operation;
use hrg_gyro::gyroscope::{Scenario, run, DEG_PER_H};
use hrg_gyro::imperfections::{DampingAnisotropy, Imperfections};
use hrg_gyro::rate::RateInput;
use hrg_model::Resonator;

#[test]
fn probe() {
    let model = hrg_gyro::equations::GyroModel::new(2, 0.0).unwrap();
    let mut r = Resonator::default();
    r.quality_factor = Some(1e6);
    let sc = |rate: f64, op, ang: f64| Scenario { rate: RateInput::Constant(rate), operation: op, initial_angle_deg: ang, duration_s: 0.05, steps_per_period: 32, samples_per_period: 0, quadrature_loop: true, amplitude_loop: true };
    let imp = Imperfections::default();
    let t = std::time::Instant::now();
    let rep = run(&model, &r, &imp, &sc(10.0, Operation::WholeAngle, 10.0), &mut |_| {}).unwrap();
    println!("perfect: {:?} drift {} avg {} steps {} t {:?}", rep.lynch, rep.drift_rate, rep.averaged_drift_rate, rep.run.steps, t.elapsed());
    println!("end {:?} avg {:?}", rep.run.end, rep.averaged_end);
    let imp = Imperfections { damping_anisotropy: Some(DampingAnisotropy { delta_inv_tau_per_s: 0.01, axis_deg: 0.0 }), ..Default::default() };
    for ang in [0.0, 10.0, 22.5, 30.0] {
        let rep = run(&model, &r, &imp, &sc(0.0, Operation::WholeAngle, ang), &mut |_| {}).unwrap();
        println!("damp ang {ang}: drift {} avg {} closed {} deg/h", rep.drift_rate*DEG_PER_H, rep.averaged_drift_rate*DEG_PER_H, rep.closed_form_drift_rate*DEG_PER_H);
        let rep = run(&model, &r, &imp, &sc(1.0, Operation::ForceToRebalance, ang), &mut |_| {}).unwrap();
        println!("  ftr: bias {:?} closed {:?} sf {:?} ind {:?}", rep.bias.map(|b| b*DEG_PER_H), rep.closed_form_bias.map(|b| b*DEG_PER_H), rep.scale_factor, rep.indicated_rate);
    }
    let imp = Imperfections { mass_harmonics: vec![hrg_model::density::DensityHarmonic { order: 4, amplitude: 1e-5, phase_deg: 0.0 }], ..Default::default() };
    for ang in [0.0, 10.0, 22.5, 30.0] {
        let mut s = sc(0.0, Operation::WholeAngle, ang);
        s.quadrature_loop = false;
        let rep = run(&model, &r, &imp, &s, &mut |_| {}).unwrap();
        println!("split {} ang {ang}: q sim {} avg {} closed {} ; drift {} avg {}", rep.frequency_split_hz, rep.run.end.q, rep.averaged_end[1], hrg_gyro::averaged::quadrature_growth(&rep.lynch, 2, ang.to_radians(), rep.amplitude)*0.05, rep.drift_rate*DEG_PER_H, rep.averaged_drift_rate*DEG_PER_H);
    }
}
