#[test]
fn explore() {
    let t = std::time::Instant::now();
    let d = hrg_balancing::unbalance::derive(2, hrg_algebra::PoleAngle::CLOSED).unwrap();
    println!("{:?} {:?}", t.elapsed(), d.survival);
    println!("uniform {}", d.uniform_transmits_nothing);
    for t in &d.terms {
        println!("{} {} = {}", t.integral.name.text, hrg_algebra::render::expr(&Expr::theta(t.integral.integrand.clone()), hrg_algebra::Style::Text), hrg_algebra::render::expr(&t.integral.exact, hrg_algebra::Style::Text));
    }
}
use hrg_algebra::Expr;
