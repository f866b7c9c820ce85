//! The checks of the tilted rim plane ([`crate::tilt`]) against independent routes (tests
//! only).
//!
//! - A free hemisphere (closed free pole, no stem) with its rim cut by a plane through the
//!   centre is the perfect hemisphere turned rigidly by `alpha`: its pair has the perfect
//!   frequencies and no split. The mapped mesh is not a turned mesh (the map moves the
//!   material along the meridians and distorts the elements), so on each mesh the tilted pair
//!   differs from the perfect one by a discretisation error, which must vanish with the mesh
//!   at the elements' order, and the mesh sequences of both must agree within their bounds
//!   (plus the truncation of the harmonic set, measured directly).
//! - With a stem the tilt is a true imperfection: harmonic 1 at every order, so by the counting
//!   of [`crate::tilt`] the split of mode `n = 2` is `O(alpha^4)` (halving `alpha` divides it
//!   by 16) and the mean frequency moves at `O(alpha^2)` (by 4). The mirror plane `phi = psi`
//!   of the tilted body (its only symmetry) puts the pair's axes at `psi` and `psi + 45°`.

use crate::analysis::{Request, pair_on};
use crate::checks::shell;
use crate::coupled::{Region, harmonic_set};
use crate::mapped::MappedImperfections;
use crate::pair::PairSolution;
use crate::tilt::RimTilt;
use hrg_fem::mesh::Shape;
use hrg_fem::refinement::{Direction, estimate};

const AZIMUTH_DEG: f64 = 20.0;

fn request(alpha_deg: f64) -> Request {
    Request {
        n: 2,
        harmonics: vec![],
        region: Region::Shell,
        tolerance: 1e-6,
        point_masses: vec![],
        mapped: MappedImperfections {
            rim_tilt: (alpha_deg > 0.0).then_some(RimTilt {
                angle_deg: alpha_deg,
                azimuth_deg: AZIMUTH_DEG,
            }),
            ..Default::default()
        },
    }
}

fn stemmed() -> Shape {
    Shape {
        stem: hrg_fem::Stem {
            radius: 0.002,
            inner_length: 0.004,
            outer_length: 0.004,
            ..Default::default()
        },
        ..shell().0
    }
}

/// The free hemisphere tilted by 3°: on the meshes of levels 2…6 (harmonics 0…6, three steps
/// beyond the truncation's change at the rounding level) the tilted pair's frequencies minus
/// the perfect one's fall at the elements' order (each level's difference at most that of the
/// coarser level, the last ones like `level^-4`), the mesh estimates of the two sequences are
/// bounds and agree within them plus twice the measured truncation change (harmonics 0…8 on
/// level 3), and the split, a discretisation error of the distorted mesh, falls with the mesh
/// and its extrapolation is zero within its bound.
#[test]
fn tilted_free_hemisphere_is_the_turned_perfect_one() {
    let (shape, mat) = shell();
    let req = request(3.0);
    let set = harmonic_set(2, &[1], 6);
    let levels = [2usize, 3, 4, 5, 6];
    let tilted: Vec<PairSolution> = levels
        .iter()
        .map(|&l| pair_on(&shape, &mat, &req, &set, l).expect("tilted pair"))
        .collect();
    let perfect: Vec<f64> = levels
        .iter()
        .map(|&l| pair_on(&shape, &mat, &request(0.0), &[2], l).expect("perfect pair"))
        .map(|p| p.frequencies_hz[0])
        .collect();
    let larger = pair_on(&shape, &mat, &req, &harmonic_set(2, &[1], 8), 3).expect("pair");
    let truncation = (0..2)
        .map(|i| (larger.frequencies_hz[i] - tilted[1].frequencies_hz[i]).abs())
        .fold(0.0, f64::max);
    let reference = estimate(&levels, &perfect, Direction::Decreasing);
    assert!(reference.verdict.is_bound(), "{reference:?}");
    let diffs: Vec<[f64; 2]> = tilted
        .iter()
        .zip(&perfect)
        .map(|(p, f)| p.frequencies_hz.map(|x| x - f))
        .collect();
    eprintln!(
        "free tilted: differences {diffs:?}, truncation {truncation:.2e}, perfect {reference:?}"
    );
    for i in 0..2 {
        let values: Vec<f64> = tilted.iter().map(|p| p.frequencies_hz[i]).collect();
        let e = estimate(&levels, &values, Direction::Decreasing);
        assert!(e.verdict.is_bound(), "{e:?}");
        eprintln!("tilted {i}: {} ± {} ({:?})", e.value, e.error, e.verdict);
        let d = (e.value - reference.value).abs();
        assert!(
            d <= e.error + reference.error + 2.0 * truncation,
            "{i}: {} vs {} ± {} ± {} ± {truncation}",
            e.value,
            reference.value,
            e.error,
            reference.error
        );
        // each level's difference is below the coarser one's, finally at order ~4
        for w in diffs.windows(2) {
            assert!(w[1][i].abs() < w[0][i].abs(), "{diffs:?}");
        }
        let rate = (diffs[3][i] / diffs[4][i]).ln() / (6.0f64 / 5.0).ln();
        assert!(rate > 3.0, "{rate}");
    }
    let splits: Vec<f64> = tilted.iter().map(|p| p.split_hz).collect();
    for w in splits.windows(2) {
        assert!(w[1] < w[0], "{splits:?}");
    }
    let s = estimate(&levels, &splits, Direction::Monotone);
    eprintln!("split {splits:?}: {s:?}");
    assert!(s.value.abs() <= s.error, "{s:?}");
    // far below the frequencies' own mesh error on the same meshes
    assert!(splits[4] < 1e-2 * diffs[4][0], "{splits:?} {diffs:?}");
}

/// With a stem (r_s = 2 mm, 4 mm in and out): halving the tilt 4° → 2° → 1° divides the
/// split by 16 (order `alpha^4 = alpha^{2n}`, within `O(alpha^2)`) and the mean frequency's
/// shift by 4 (order `alpha^2`), on one mesh (level 2) and harmonic set (0…6; 0…8 changes the
/// split by less than 1e-5 of itself); the axes lie on the mirror plane's `psi` or
/// `psi + 45°`.
#[test]
fn tilted_stemmed_bowl_splits_at_order_2n() {
    let mat = shell().1;
    let shape = stemmed();
    let set = harmonic_set(2, &[1], 6);
    let f0 = pair_on(&shape, &mat, &request(0.0), &[2], 2)
        .expect("perfect pair")
        .frequencies_hz[0];
    let pairs: Vec<PairSolution> = [4.0, 2.0, 1.0]
        .iter()
        .map(|&a| pair_on(&shape, &mat, &request(a), &set, 2).expect("pair"))
        .collect();
    let split: Vec<f64> = pairs.iter().map(|p| p.split_hz).collect();
    let mean: Vec<f64> = pairs
        .iter()
        .map(|p| 0.5 * (p.frequencies_hz[0] + p.frequencies_hz[1]) - f0)
        .collect();
    eprintln!("stemmed tilt 4°, 2°, 1°: split {split:?} Hz, mean shift {mean:?} Hz");
    for i in 0..2 {
        let s = split[i] / split[i + 1];
        let m = mean[i] / mean[i + 1];
        assert!((s / 16.0 - 1.0).abs() < 0.03, "split ratio {s}");
        assert!((m / 4.0 - 1.0).abs() < 0.01, "mean ratio {m}");
    }
    // the ratios approach 16 and 4 as alpha falls (the corrections are O(alpha^2))
    assert!((split[1] / split[2] - 16.0).abs() < (split[0] / split[1] - 16.0).abs());
    // well above the rounding of the frequencies (1e-13 f0)
    assert!(split[2] > 1e6 * 1e-13 * f0);
    for p in &pairs {
        let off = (p.low_axis_deg - AZIMUTH_DEG).rem_euclid(45.0);
        assert!(off.min(45.0 - off) < 1e-3, "{}", p.low_axis_deg);
    }
    let larger = pair_on(&shape, &mat, &request(4.0), &harmonic_set(2, &[1], 8), 2).expect("pair");
    assert!((larger.split_hz / split[0] - 1.0).abs() < 1e-5);
}
