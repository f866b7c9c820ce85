//! The model-error page: the paper's Table 2 done with the 3-D FE (`hrg_fem::studies`) beside
//! the Kirchhoff-Love and shear-deformable Ritz models (`hrg_shells`), and the fillet sweeps of
//! the paper's Fig. 7(g)-(h). Every number is computed here; the page data are computed once
//! per process (the docs test generates the tree twice).

use hrg_derivations::render::float;
use hrg_fem::analysis::Analysis;
use hrg_fem::studies::{Row, fillet_sweep, table2};
use hrg_model::Resonator;
use hrg_shells::{Model, ShellModel};
use std::sync::OnceLock;

/// The FE tolerance of Table 2.
pub const TABLE2_TOLERANCE: f64 = 1e-5;
/// The FE tolerance of the fillet sweeps.
pub const SWEEP_TOLERANCE: f64 = 1e-4;
/// The fillet radii of the sweeps, m.
pub const FILLET_RADII: [f64; 5] = [0.0, 0.0005, 0.001, 0.0015, 0.002];

/// A table of the page: caption, headers, cells.
#[derive(Clone, Debug)]
pub struct Table {
    /// Caption.
    pub caption: String,
    /// Column headers.
    pub headers: Vec<String>,
    /// Cells, row by row.
    pub rows: Vec<Vec<String>>,
}

/// The page as data: a title, blocks of prose (paragraphs) and tables, in order.
#[derive(Clone, Debug)]
pub enum Block {
    /// A heading (level 2).
    Heading(String),
    /// A paragraph (inline Markdown: `code` only).
    Paragraph(String),
    /// A table.
    Table(Table),
}

const DASH: &str = "—";

fn sig(x: f64, digits: usize) -> String {
    float(x, digits)
}

fn signed(x: f64) -> String {
    let s = float(x, 3);
    if s.starts_with('-') {
        s
    } else {
        format!("+{s}")
    }
}

/// The resonator of a Table 2 row without a stem (default, `R/h`, clamped cut), from its
/// label; `None` for the stem rows.
fn shell_of(row: &Row) -> Option<Resonator> {
    let d = Resonator::default();
    if let Some(rh) = row.label.strip_prefix("R/h = ") {
        let rh: f64 = rh.parse().ok()?;
        return Some(Resonator {
            thickness: d.radius / rh,
            ..d
        });
    }
    if row.label.starts_with("clamped cut") {
        return Some(Resonator {
            pole_angle_deg: row.analysis.inextensional.pole_angle_deg,
            ..d
        });
    }
    if row.label == "default resonator" {
        return Some(d);
    }
    None
}

fn fe_cell(a: &Analysis) -> (String, String, String) {
    let f = a.natural_frequency_hz;
    (
        sig(f.value, 7),
        sig(f.error, 2),
        f.order.map_or(DASH.into(), |p| sig(p, 2)),
    )
}

fn compute() -> Result<Vec<Block>, String> {
    let e = |x: hrg_model::ModelError| x.to_string();
    let rows = table2(TABLE2_TOLERANCE).map_err(e)?;
    let n = Resonator::default().mode;
    let kl = ShellModel::new(Model::KirchhoffLove, n).map_err(e)?;
    let sd = ShellModel::new(Model::ShearDeformable, n).map_err(e)?;
    let mut t2 = Vec::new();
    for row in &rows {
        let a = &row.analysis;
        let fe = a.natural_frequency_hz.value;
        let (f_kl, f_sd) = match shell_of(row) {
            Some(r) => (
                Some(kl.result(&r).map_err(e)?.natural_frequency_hz),
                Some(sd.result(&r).map_err(e)?.natural_frequency_hz),
            ),
            None => (None, None),
        };
        let (fv, fe_err, order) = fe_cell(a);
        t2.push(vec![
            row.label.clone(),
            format!("{}°", sig(a.inextensional.pole_angle_deg, 4)),
            sig(a.inextensional.natural_frequency_hz, 6),
            f_kl.map_or(DASH.into(), |f| sig(f, 6)),
            f_sd.map_or(DASH.into(), |f| sig(f, 6)),
            fv,
            fe_err,
            order,
            signed(row.relative_difference()),
            f_sd.map_or(DASH.into(), |f| signed(f / fe - 1.0)),
            sig(
                a.inextensional.precession_factor / a.precession_factor.value,
                6,
            ),
            sig(
                a.inextensional.split_coefficient / a.split_coefficient.value,
                6,
            ),
        ]);
    }
    let headers: Vec<String> = [
        "case",
        "model pole angle",
        "f0 inextensional, Hz",
        "f Kirchhoff-Love, Hz",
        "f shear-deformable, Hz",
        "f 3-D FE, Hz",
        "FE error estimate, Hz",
        "observed order",
        "f0/f_FE - 1",
        "f_SD/f_FE - 1",
        "K model / K FE",
        "c_n model / c FE",
    ]
    .map(String::from)
    .to_vec();
    let inner = fillet_sweep(true, &FILLET_RADII, SWEEP_TOLERANCE).map_err(e)?;
    let outer = fillet_sweep(false, &FILLET_RADII, SWEEP_TOLERANCE).map_err(e)?;
    let mut sweep = Vec::new();
    for ((rf, ai), (_, ao)) in inner.iter().zip(&outer) {
        let (fi, ei, _) = fe_cell(ai);
        let (fo, eo, _) = fe_cell(ao);
        sweep.push(vec![sig(rf * 1e3, 2), fi, ei, fo, eo]);
    }
    let rising = |v: &[(f64, Analysis)]| {
        v.windows(2)
            .all(|w| w[1].1.natural_frequency_hz.value > w[0].1.natural_frequency_hz.value)
    };
    let rise = |v: &[(f64, Analysis)]| {
        v[v.len() - 1].1.natural_frequency_hz.value - v[0].1.natural_frequency_hz.value
    };
    let (ri, ro) = (rise(&inner), rise(&outer));
    let both = rising(&inner) && rising(&outer);
    let verdict = if both && ri > ro {
        "hold"
    } else {
        "do not hold"
    };
    let last = FILLET_RADII[FILLET_RADII.len() - 1] * 1e3;
    let claim = format!(
        "The paper's claims (Fig. 7(g)-(h)) {verdict} here: the frequency {} with the inner fillet radius and {} with the outer one; from a sharp corner to {} mm the inner fillet raises it by {} Hz ({} %), the outer one by {} Hz ({} %), so the inner fillet matters {} times as much.",
        if rising(&inner) {
            "rises"
        } else {
            "does not rise monotonically"
        },
        if rising(&outer) {
            "rises"
        } else {
            "does not rise monotonically"
        },
        sig(last, 2),
        sig(ri, 4),
        sig(100.0 * ri / inner[0].1.natural_frequency_hz.value, 3),
        sig(ro, 4),
        sig(100.0 * ro / outer[0].1.natural_frequency_hz.value, 3),
        sig(ri / ro, 3),
    );
    Ok(vec![
        Block::Paragraph(
            "The paper's model (Rayleigh's inextensional mode, bending energy only, mass on the mid-surface) against two shell models solved by Rayleigh-Ritz (`hrg-shells`: Kirchhoff-Love, with membrane and bending energy and `u, v, w` free; first-order shear deformation, with two free rotations, transverse shear `k_s = 5/6` and rotary inertia) and against 3-D elasticity (`hrg-fem`: axisymmetric solid finite elements, Fourier harmonic n, refined until the Richardson error estimate is below the tolerance). At a clamped cut the Ritz models and the FE are clamped at the cut, while the paper's model keeps its free regular branch (no boundary condition at the cut), so f0 is not comparable there; the stem rows have no shell-model value (the shell models have no stem). The FE is verified against exact 3-D elasticity (the torsional modes of a hollow sphere) and against an independent SciPy axisymmetric FE (`crates/fem/tests/reference/`). The same numbers for one resonator: `hrg fem`, `hrg frequency --model all`.".into(),
        ),
        Block::Heading(format!(
            "Table 2 with 3-D elasticity (FE tolerance {})",
            hrg_derivations::render::input(TABLE2_TOLERANCE)
        )),
        Block::Table(Table {
            caption: "The default resonator, R/h from 10 to 60 (R = 15 mm), clamped cuts, and a stem (r_s = 3 mm, 5 mm inside and outside) with sharp corners and 1 mm fillets; the model pole angle of the stem rows is asin(r_s/R).".into(),
            headers,
            rows: t2,
        }),
        Block::Heading(format!(
            "Fillet sweeps, paper Fig. 7(g)-(h) (FE tolerance {})",
            hrg_derivations::render::input(SWEEP_TOLERANCE)
        )),
        Block::Table(Table {
            caption: "FE frequency against one fillet radius of the stem (r_s = 3 mm, 5 mm inside and outside), the other corner sharp.".into(),
            headers: [
                "fillet radius, mm",
                "f, inner fillet, Hz",
                "error estimate, Hz",
                "f, outer fillet, Hz",
                "error estimate, Hz",
            ]
            .map(String::from)
            .to_vec(),
            rows: sweep,
        }),
        Block::Paragraph(claim),
    ])
}

/// The page's blocks (computed once per process).
pub fn blocks() -> Result<&'static [Block], String> {
    static CACHE: OnceLock<Result<Vec<Block>, String>> = OnceLock::new();
    match CACHE.get_or_init(compute) {
        Ok(b) => Ok(b),
        Err(e) => Err(e.clone()),
    }
}

fn md_cell(s: &str) -> String {
    s.replace('|', "\\|")
}

/// The page body as Markdown (after the title).
pub fn markdown(blocks: &[Block]) -> String {
    let mut s = String::new();
    for b in blocks {
        match b {
            Block::Heading(h) => s.push_str(&format!("## {h}\n\n")),
            Block::Paragraph(p) => s.push_str(&format!("{p}\n\n")),
            Block::Table(t) => {
                s.push_str(&format!("*{}*\n\n", t.caption));
                let cells = |r: &[String]| {
                    format!(
                        "| {} |\n",
                        r.iter().map(|c| md_cell(c)).collect::<Vec<_>>().join(" | ")
                    )
                };
                s.push_str(&cells(&t.headers));
                s.push_str(&format!("|{}\n", "---|".repeat(t.headers.len())));
                for r in &t.rows {
                    s.push_str(&cells(r));
                }
                s.push('\n');
            }
        }
    }
    s
}

/// The page body as HTML (after the title).
pub fn html(blocks: &[Block]) -> String {
    use crate::html::{esc, inline};
    let mut s = String::new();
    for b in blocks {
        match b {
            Block::Heading(h) => s.push_str(&format!("<h2>{}</h2>\n", esc(h))),
            Block::Paragraph(p) => s.push_str(&format!("<p>{}</p>\n", inline(p))),
            Block::Table(t) => {
                s.push_str(&format!(
                    "<div class=\"wide\"><table class=\"data\">\n<caption>{}</caption>\n<tr>",
                    esc(&t.caption)
                ));
                for h in &t.headers {
                    s.push_str(&format!("<th>{}</th>", esc(h)));
                }
                s.push_str("</tr>\n");
                for r in &t.rows {
                    s.push_str("<tr>");
                    for c in r {
                        s.push_str(&format!("<td>{}</td>", esc(c)));
                    }
                    s.push_str("</tr>\n");
                }
                s.push_str("</table></div>\n");
            }
        }
    }
    s
}
