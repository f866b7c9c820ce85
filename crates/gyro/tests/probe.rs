#[test]
fn probe() {
    let t = std::time::Instant::now();
    let a = hrg_gyro::averaging::averaging(2).unwrap();
    println!("{:?} proj {} lynch {}", t.elapsed(), a.projection_forms_hold, a.lynch_forms_hold);
    for e in &a.averaged { println!("AVG {}", hrg_gyro::averaging::render(e).0); }
    for e in &a.lynch { println!("LYN {}", hrg_gyro::averaging::render(e).0); }
}
