//! Issue 12, presentation: no line of the LaTeX or Markdown source of the derivations exceeds
//! 100 columns (Markdown table rows excepted: a row cannot wrap), and the wrapping changes only
//! where the source breaks its lines: the words are those of the unwrapped source, no blank
//! line appears (it would end a paragraph, or break a LaTeX equation), no continuation line of
//! Markdown begins with a marker, and no break falls inside inline `$...$` math.

use crate::fixtures::{harmonic_point_mass_and_rate, resonator};
use hrg_derivations::Derivation;
use hrg_derivations::render::{self, Format, latex_lines, markdown_lines};
use hrg_model::Resonator;

fn derivations() -> Vec<Derivation> {
    let r = Resonator::default();
    let imp = harmonic_point_mass_and_rate();
    let (gr, gimp, grate) = hrg_derivations::gyro::example();
    vec![
        hrg_derivations::section3::ideal(&r).unwrap(),
        hrg_derivations::section3::ideal(&resonator("pole20")).unwrap(),
        hrg_derivations::section4::imperfect(&r, &imp).unwrap(),
        hrg_derivations::shells::derivation(&r, hrg_shells::Model::KirchhoffLove).unwrap(),
        hrg_derivations::gyro::steps(&gr, &gimp, grate).unwrap(),
    ]
}

#[test]
fn no_latex_or_markdown_line_exceeds_100_columns_except_table_rows() {
    let mut rows = 0;
    for d in derivations() {
        for format in [Format::Latex, Format::Markdown] {
            let out = render::derivation(&d, format);
            for l in out.lines() {
                if format == Format::Markdown && l.starts_with('|') {
                    rows += 1;
                    continue;
                }
                assert!(
                    l.chars().count() <= 100,
                    "{format:?}, {}: {} columns:\n{l}",
                    d.title,
                    l.chars().count()
                );
            }
            // a blank line only where the renderer puts one: never inside an equation
            if format == Format::Latex {
                for block in out.split("\\begin{equation*}").skip(1) {
                    let body = block.split("\\end{equation*}").next().unwrap();
                    assert!(!body.contains("\n\n"), "blank line in\n{body}");
                }
            }
        }
    }
    // the Markdown tables are there (and kept whole)
    assert!(rows > 0);
}

/// A paragraph of `n` copies of `unit`, on one line.
fn long(unit: &str, n: usize) -> String {
    vec![unit; n].join(" ")
}

#[test]
fn wrapping_changes_only_the_line_breaks() {
    // LaTeX: words kept, continuation lines indented, no break at a control space `\ `
    let tex = format!("{} x\\ y {}", long("word", 18), long("a = b + c", 10));
    let out = latex_lines(&tex);
    assert!(out.lines().count() > 1);
    assert_eq!(
        out.split_whitespace().collect::<Vec<_>>(),
        tex.split_whitespace().collect::<Vec<_>>()
    );
    assert!(
        out.lines()
            .all(|l| l.chars().count() <= 100 && !l.trim().is_empty()),
        "{out}"
    );
    assert!(!out.lines().any(|l| l.ends_with('\\')), "{out}");
    // prose never breaks at a sign, an equation prefers to
    assert!(
        out.lines()
            .all(|l| !l.ends_with(" =") && !l.trim_start().starts_with("= ")),
        "{out}"
    );
    let eq = format!(
        "\\begin{{equation*}}\n{}\n\\end{{equation*}}",
        long("a\\,b + c", 20)
    );
    let out = latex_lines(&eq);
    assert!(out.lines().nth(1).unwrap().ends_with(" +"), "{out}");
    // a comment line stays whole (a broken comment would typeset its tail)
    let comment = format!("% {}", long("word", 30));
    assert_eq!(latex_lines(&comment), comment);

    // Markdown: never inside `$...$`, never before a marker, list items continue indented
    let md = format!(
        "- {} ${}$ {} - 1. # > | {}",
        long("word", 15),
        long("x", 30),
        long("w", 20),
        long("v", 60)
    );
    let out = markdown_lines(&md);
    assert_eq!(
        out.split_whitespace().collect::<Vec<_>>(),
        md.split_whitespace().collect::<Vec<_>>()
    );
    for (i, l) in out.lines().enumerate() {
        assert!(l.chars().count() <= 100, "{out}");
        if i > 0 {
            assert!(l.starts_with("  ") && !l.starts_with("   "), "{out}");
            let t = l.trim_start();
            for marker in ["- ", "1. ", "# ", "> ", "| ", "$"] {
                assert!(!t.starts_with(marker), "{marker:?} begins a line:\n{out}");
            }
        }
        assert_eq!(
            l.matches('$').count() % 2,
            0,
            "a break inside $...$:\n{out}"
        );
    }
    // table rows and headings stay whole
    let row = format!("| {} |", long("cell |", 40));
    assert_eq!(markdown_lines(&row), row);
    let heading = format!("## {}", long("Title", 30));
    assert_eq!(markdown_lines(&heading), heading);
}

#[test]
fn prose_keeps_a_function_with_its_argument_and_short_groups_whole() {
    // the summary of a cut-out pole prints K(θ₀) in prose: `(1 + cos θ₀)` and `6 cos θ₀` are
    // never broken across lines, at any mode (the line breaks fall elsewhere for each n)
    let mut seen = 0;
    for n in [2u32, 3, 4] {
        let r = Resonator {
            pole_angle_deg: 20.0,
            mode: n,
            ..Resonator::default()
        };
        let text = render::derivation(&hrg_derivations::section3::ideal(&r).unwrap(), Format::Text);
        seen += text.matches("(1 + cos θ₀)").count();
        for l in text.lines() {
            let t = l.trim();
            for f in [" cos", " sin", " tan", " ln", "(1 +", "(1"] {
                assert!(!t.ends_with(f), "n = {n}: a line ends with {f:?}:\n{l}");
            }
            assert!(
                !t.starts_with("θ₀)") && !t.starts_with("θ₀ "),
                "n = {n}: {l}"
            );
            assert!(l.chars().count() <= 100);
        }
        // a numeric coefficient stays with its factor
        assert!(
            !text
                .lines()
                .any(|l| l.trim_end().ends_with(" 6") || l.trim_end().ends_with(" 42")),
            "{text}"
        );
    }
    assert!(seen > 0);
}
