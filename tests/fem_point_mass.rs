//! `hrg fem --point-mass` and `hrg trim --model fem`: the 3-D split of a rim point mass against
//! the 2x2 inextensional estimate of `hrg split --point-mass` with the difference accounted
//! for, the plan of the 3-D trim with its numbers, and bad input (the physics is checked in
//! `crates/fem-imperfect`).

use crate::process::{hrg, one_message};
use serde_json::Value;

fn json(args: &[&str]) -> Value {
    let (code, out, err) = hrg(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).expect("one JSON object")
}

fn f(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("{key}: {v}"))
}

fn mean(v: &Value) -> f64 {
    let fs = v["frequencies_hz"].as_array().expect("frequencies_hz");
    0.5 * (fs[0].as_f64().unwrap() + fs[1].as_f64().unwrap())
}

/// A rim point mass on the default resonator (closed pole, no stem): the relative split of the
/// 3-D model, `Delta f / f = m_p (w^2 + u^2 - v^2) / (2 M)` with the 3-D mode's rim amplitudes
/// (normal `w`, meridional `u = 1`, circumferential `v`) and modal mass `M`, against the 2x2
/// inextensional model's `m_p n^2 / (2 M_inext)` (Rayleigh's rim `w = n`, `u = v = 1`). Their
/// ratio is the product of the rim-shape factor `(w^2 + 1 - v^2) / n^2` (the extensional and
/// through-thickness parts of the 3-D mode lower `w / u` below `n`) and the modal-mass ratio
/// `M_inext / M` (the 3-D mass of the whole section): checked to the mesh tolerance, with the
/// shape factor taking most of the difference; both models put the low mode at the mass.
#[test]
fn rim_point_mass_3d_split_against_the_2x2_estimate() {
    let pm = "1e-8,90,20";
    let shell = json(&["split", "--point-mass", pm, "--json"]);
    let fem = json(&["fem", "--tolerance", "1e-3", "--point-mass", pm, "--json"]);
    let rel_2x2 = f(&shell, "frequency_split_hz") / mean(&shell);
    let rel_3d = f(&fem, "frequency_split_hz") / mean(&fem);
    // the 3-D mode's rim amplitudes from hrg-fem on a fine mesh
    let r = hrg_model::Resonator::default();
    let shape = hrg_fem::analysis::shape(&r, &hrg_fem::Stem::default());
    let mat = hrg_fem::analysis::material(&r);
    let sol = hrg_fem::solution::solve(&shape, &mat, r.mode, 4, 3).expect("hrg-fem");
    let last = sol.mid_surface.theta.len() - 1;
    let (u, v, w) = (
        sol.mid_surface.u[last],
        sol.mid_surface.v[last],
        sol.mid_surface.w[last],
    );
    let ray = hrg_fem::wineglass::rayleigh(r.mode, std::f64::consts::FRAC_PI_2);
    let inext = ray[2] * ray[2] + ray[0] * ray[0] - ray[1] * ray[1];
    assert!((inext - (r.mode * r.mode) as f64).abs() < 1e-12, "{ray:?}");
    let shape_factor = (w * w + u * u - v * v) / (u * u) / inext;
    let mass_ratio = f(&fem, "inextensional_modal_mass_kg") / f(&fem, "modal_mass_kg");
    let ratio = rel_3d / rel_2x2;
    assert!(
        (ratio - shape_factor * mass_ratio).abs() < 2e-3 * ratio,
        "{ratio} vs {shape_factor} x {mass_ratio}"
    );
    // a real difference, mostly the rim shape
    assert!(ratio < 0.95, "{ratio}");
    assert!(
        (1.0 - shape_factor) > 0.8 * (1.0 - ratio),
        "{shape_factor} {ratio}"
    );
    for d in [&shell, &fem] {
        assert!((f(d, "low_frequency_axis_deg") - 20.0).abs() < 1e-6, "{d}");
    }
    // the point masses are in the document, and the first order agrees with the coupled split
    assert_eq!(fem["point_masses"][0]["mass_kg"].as_f64(), Some(1e-8));
    let first = f(&fem, "first_order_split_hz");
    assert!((first - f(&fem, "frequency_split_hz")).abs() < 1e-3 * first);
}

#[test]
fn bad_point_masses_exit_2_naming_the_option() {
    for args in [
        &["fem", "--point-mass", "0,90,10"][..],
        &["fem", "--point-mass", "1e-8,95,10"][..],
        &["fem", "--point-mass", "1e-8,90"][..],
        &["fem", "--point-mass", "1,90,0"][..],
    ] {
        let (code, out, err) = hrg(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}");
        assert!(
            err.contains("point-mass") || err.contains("point_mass"),
            "{args:?}: {err}"
        );
        assert!(one_message(&err), "{args:?}: {err}");
    }
}

/// `hrg trim --model fem` for a 4th density harmonic of 1e-5 at 10° (a 2 mm shell, for a quick
/// run): the first-order plan uses the two rim sites whose directions `4 phi_s + 180°` bracket
/// `-z_0` (at `4 · 10° + 180°`), in the ratio `tan 40°`; the split recomputed with the final
/// removals is below `1e-6` of the one before, the verdict follows from that number, and the
/// `hrg fem` options of the round trip are the removals.
#[test]
fn trim_with_the_3d_model_cancels_the_split() {
    let v = json(&[
        "trim",
        "--model",
        "fem",
        "--thickness",
        "0.002",
        "--mass-harmonic",
        "4,1e-5,10",
        "--json",
    ]);
    let rem = v["removals"].as_array().expect("removals");
    assert_eq!(rem.len(), 2, "{v}");
    let phis: Vec<f64> = rem.iter().map(|x| f(x, "phi_deg")).collect();
    assert_eq!(phis, vec![0.0, 22.5]);
    let first: Vec<f64> = rem.iter().map(|x| f(x, "first_order_mass_kg")).collect();
    let t = 40f64.to_radians().tan();
    assert!((first[1] / first[0] - t).abs() < 1e-6 * t, "{first:?}");
    let before = f(&v, "planning_split_before_hz");
    let after = f(&v, "split_after_hz");
    let left = f(&v, "split_left_fraction");
    assert!(
        (left - after / before).abs() <= 1e-12 * left.max(1e-300),
        "{left}"
    );
    assert!(left < 1e-6, "{left}");
    assert_eq!(v["split_cancelled"].as_bool(), Some(left <= 1e-6));
    let total: f64 = rem.iter().map(|x| f(x, "mass_kg")).sum();
    assert!((f(&v, "total_removed_kg") - total).abs() <= 1e-15 * total);
    // the Newton steps mattered: the first-order plan left over 100 times more
    let res: Vec<f64> = v["newton_residuals_hz"]
        .as_array()
        .expect("residuals")
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(res[1] > 1e2 * res[res.len() - 1], "{res:?}");
    assert_eq!(*res.last().unwrap(), after);
    let opts = v["fem_point_mass_options"].as_array().expect("options");
    for (o, x) in opts.iter().zip(rem) {
        let s = o.as_str().unwrap().trim_start_matches("--point-mass ");
        let parts: Vec<f64> = s.split(',').map(|p| p.parse().unwrap()).collect();
        // (serde_json's parser may round the last digit: 1e-15)
        let kg = f(x, "mass_kg");
        assert!((parts[0] + kg).abs() <= 1e-15 * kg, "{parts:?} {kg}");
        assert_eq!(parts[1..], [90.0, f(x, "phi_deg")]);
    }
    assert!(v["low_frequency_axis_after_deg"].is_null());
}

#[test]
fn trim_fem_refuses_what_it_does_not_use() {
    for args in [
        &[
            "trim",
            "--model",
            "fem",
            "--mass-harmonic",
            "4,1e-5",
            "--iterate",
            "2",
        ][..],
        &["trim", "--model", "fem"][..],
        &[
            "trim",
            "--model",
            "fem",
            "--harmonics",
            "1",
            "--mass-harmonic",
            "4,1e-5",
        ][..],
    ] {
        let (code, out, err) = hrg(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}");
        assert!(err.contains("--model fem"), "{args:?}: {err}");
        assert!(one_message(&err), "{args:?}: {err}");
    }
}
