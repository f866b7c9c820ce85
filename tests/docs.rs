//! The committed `docs/` must be what the generator produces from the current derivation:
//! regenerate everything in memory and compare byte for byte.
//!
//! The site is generated once for the tests of this module ([`generated`]): it is the longest
//! computation of the suite (every FE study of the docs). That the generation is deterministic
//! is shown by [`docs_are_current`]: this generation equals, byte for byte, the committed one,
//! which `hrg docs` wrote in another process at another time.

use hrg_docs::site::File;
use std::path::Path;
use std::sync::OnceLock;

/// The site, generated once ([`hrg_docs::site::generate`]).
fn generated() -> &'static [File] {
    static SITE: OnceLock<Vec<File>> = OnceLock::new();
    SITE.get_or_init(|| hrg_docs::site::generate().expect("the docs generate"))
}

/// The text of the generated file `path`.
fn text(path: &str) -> String {
    let f = generated()
        .iter()
        .find(|f| f.path == path)
        .unwrap_or_else(|| panic!("{path} is generated"));
    String::from_utf8(f.bytes.clone()).expect("UTF-8")
}

#[test]
fn docs_are_current() {
    let files = generated();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");
    let (stale, extra) = hrg_docs::site::stale(&dir, files);
    assert!(
        stale.is_empty(),
        "stale or missing docs files: {}; regenerate them with `{}` and commit",
        stale
            .iter()
            .map(|p| format!("docs/{p}"))
            .collect::<Vec<_>>()
            .join(", "),
        hrg_docs::pages::COMMAND
    );
    assert!(
        extra.is_empty(),
        "files under docs/ that the generator does not produce: {}; remove them or teach the generator",
        extra.join(", ")
    );
    // the files another tool writes are there, and say which tool wrote them
    for (path, command) in hrg_docs::site::WRITTEN_ELSEWHERE {
        assert!(
            files.iter().all(|f| f.path != path),
            "docs/{path} is written by `{command}`, not by the generator"
        );
        let text = std::fs::read_to_string(dir.join(path))
            .unwrap_or_else(|e| panic!("docs/{path}: {e}; write it with `{command}`"));
        assert_eq!(
            text.lines().next(),
            Some(hrg_docs::site::written_by_line(command).as_str()),
            "docs/{path} must be written by `{command}`"
        );
    }
}

/// Every file lies in a directory `hrg docs --out` prepares, every page is there, and every step
/// of the derivations is on its page (determinism: the module doc).
#[test]
fn generation_is_complete() {
    let a = generated();
    for f in a {
        // `hrg docs --out` checks these directories before generating
        let dir = f.path.rsplit_once('/').map_or("", |(d, _)| d);
        assert!(
            dir.is_empty() || hrg_docs::site::DIRECTORIES.contains(&dir),
            "{}: add its directory to hrg_docs::site::DIRECTORIES",
            f.path
        );
    }
    let paths: Vec<&str> = a.iter().map(|f| f.path.as_str()).collect();
    for p in [
        "index.md",
        "ideal-resonator.md",
        "mass-nonuniformity.md",
        "gyroscope.md",
        "model-error.md",
        "conventions.md",
        "figures/gyro_drift.svg",
        "figures/gyro_drift.csv",
        "figures/fig7.svg",
        "figures/fig7.csv",
        "figures/fig8.svg",
        "figures/fig8.csv",
        "figures/precession.svg",
        "figures/precession.csv",
        "figures/split_orders.svg",
        "figures/split_orders.csv",
        "html/index.html",
        "html/model-error.html",
    ] {
        assert!(paths.contains(&p), "{p} missing");
    }
    // Every step of both derivations is on its page, and every equation became MathML.
    let ideal = hrg_derivations::section3::ideal(&hrg_model::Resonator::default()).unwrap();
    let md = text("ideal-resonator.md");
    let html = text("html/ideal-resonator.html");
    for s in &ideal.steps {
        assert!(md.contains(&format!("<a id=\"{}\"></a>", s.id)), "{}", s.id);
        assert!(
            html.contains(&format!("<section id=\"{}\">", s.id)),
            "{}",
            s.id
        );
    }
    let eqs: usize = ideal.steps.iter().map(|s| s.equations.len()).sum();
    assert!(html.matches("<math display=\"block\">").count() >= eqs);
    assert!(
        !html.contains("\\frac") && !html.contains("$$"),
        "raw LaTeX left in the HTML"
    );
    let split = hrg_derivations::section4::imperfect(
        &hrg_model::Resonator::default(),
        &hrg_docs::site::example_imperfections(),
    )
    .unwrap();
    let md4 = text("mass-nonuniformity.md");
    for s in &split.steps {
        assert!(
            md4.contains(&format!("<a id=\"{}\"></a>", s.id)),
            "{}",
            s.id
        );
    }
}

/// The split figure of issue 22: the 3-D split from `ε_4` grows at slope 1 and that from
/// `ε_2` at slope 2 (log-log, between the smallest amplitudes, where the next orders are
/// `ε²` and `ε⁴` relative), the 2x2 model's split from `ε_2` is zero at every `ε`, and its
/// split from `ε_4` is the 3-D one within the shell model's error (the inextensional 2x2
/// model's split coefficient is some 12 % above the 3-D one: the model-error page).
#[test]
fn split_orders_figure_shows_the_orders() {
    let f = hrg_docs::split_figures::split_orders().unwrap();
    let rows: Vec<Vec<f64>> = f
        .csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    let slope = |col: usize| (rows[1][col] / rows[0][col]).ln() / (rows[1][0] / rows[0][0]).ln();
    assert!((slope(1) - 1.0).abs() < 1e-4, "{}", slope(1));
    assert!((slope(3) - 2.0).abs() < 1e-4, "{}", slope(3));
    for r in &rows {
        assert_eq!(r[4], 0.0);
        let d = (r[2] - r[1]) / r[1];
        assert!(d > 0.0 && d < 0.2, "{d}");
    }
    assert!(f.svg.contains("no split from ε_2 at any ε"));
}

#[test]
fn figure_data_have_the_expected_trends() {
    let fig7 = hrg_docs::figures::fig7().unwrap();
    let mut series: std::collections::BTreeMap<String, Vec<(f64, f64, f64)>> = Default::default();
    for line in fig7.csv.lines().skip(1) {
        let c: Vec<&str> = line.split(',').collect();
        series.entry(c[0].to_string()).or_default().push((
            c[1].parse().unwrap(),
            c[4].parse().unwrap(),
            c[5].parse().unwrap(),
        ));
    }
    let rising = |v: &[(f64, f64, f64)]| v.windows(2).all(|w| w[1].1 > w[0].1 && w[1].2 > w[0].2);
    let falling = |v: &[(f64, f64, f64)]| v.windows(2).all(|w| w[1].1 < w[0].1 && w[1].2 < w[0].2);
    assert!(rising(&series["E"]) && rising(&series["h"]));
    assert!(falling(&series["rho"]) && falling(&series["R"]));
    assert!(
        falling(&series["R/h (R varied; h = 1 mm)"])
            && falling(&series["R/h (h varied; R = 15 mm)"])
    );
    // at equal R/h, varying R moves f more than varying h (the paper's remark on Fig. 7(f))
    let by_r = &series["R/h (R varied; h = 1 mm)"];
    let by_h = &series["R/h (h varied; R = 15 mm)"];
    let span = |v: &[(f64, f64, f64)]| v[0].1 / v[v.len() - 1].1;
    assert!(span(by_r) > span(by_h));
    // f falls with ν for the shell (1/√(1+ν)); the ring model has no ν.
    let nu = &series["nu"];
    assert!(nu.windows(2).all(|w| w[1].1 < w[0].1 && w[1].2 == w[0].2));
    let fig8 = hrg_docs::figures::fig8().unwrap();
    let rows: Vec<Vec<f64>> = fig8
        .csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert!(rows.windows(2).all(|w| w[1][1] > w[0][1]));
    assert_eq!(rows[0][1], 0.0);
}
