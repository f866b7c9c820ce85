//! The figures of the docs, as SVG (plotters, SVG backend only, no fonts needed) with the data
//! behind each one as CSV.
//!
//! - `fig7`: natural frequency against `E, ρ, ν, h, R` and `R/h`, each varied around the
//!   default resonator, shell and thin ring (paper Fig. 7(a)-(f));
//! - `fig8`: frequency split against the relative amplitude of the `2n`-th harmonic, exact and
//!   first order (paper Fig. 8);
//! - `precession`: the precession factor against the pole angle (n = 2, 3, 4) and against the
//!   mode number (shell and ring);
//! - `trim_yield`: the yield of the simulated trimming process (issue 11).

use hrg_derivations::render::num;
use hrg_model::density::DensityHarmonic;
use hrg_model::{ModelError, Resonator};
use plotters::prelude::*;

/// A generated figure: its base name, SVG text and CSV text.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// Base name (`fig7`), written as `figures/<name>.svg` and `figures/<name>.csv`.
    pub name: String,
    /// A one-line caption.
    pub caption: String,
    /// The SVG document.
    pub svg: String,
    /// The data, CSV.
    pub csv: String,
}

/// One curve of a panel.
struct Curve {
    width: u32,
    label: String,
    color: RGBColor,
    points: Vec<(f64, f64)>,
}

/// One panel: title, axis labels, curves.
struct Panel {
    legend: SeriesLabelPosition,
    title: String,
    x_label: String,
    y_label: String,
    curves: Vec<Curve>,
}

const BLUE_: RGBColor = RGBColor(31, 119, 180);
const RED_: RGBColor = RGBColor(214, 39, 40);
const GREEN_: RGBColor = RGBColor(44, 160, 44);

fn range(curves: &[Curve], pick: impl Fn(&(f64, f64)) -> f64, pad: f64) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for c in curves {
        for p in &c.points {
            lo = lo.min(pick(p));
            hi = hi.max(pick(p));
        }
    }
    if hi <= lo {
        hi = lo + 1.0;
    }
    let d = (hi - lo) * pad;
    (lo - d, hi + d)
}

fn draw(panels: &[Panel], cols: usize, cell: (u32, u32)) -> Result<String, String> {
    let rows = panels.len().div_ceil(cols);
    let size = (cell.0 * cols as u32, cell.1 * rows as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let areas = root.split_evenly((rows, cols));
        for (panel, area) in panels.iter().zip(areas.iter()) {
            let (x0, x1) = range(&panel.curves, |p| p.0, 0.0);
            let (y0, y1) = range(&panel.curves, |p| p.1, 0.05);
            let mut chart = ChartBuilder::on(area)
                .caption(&panel.title, ("sans-serif", 16))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(64)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(|e| e.to_string())?;
            chart
                .configure_mesh()
                .x_desc(panel.x_label.as_str())
                .y_desc(panel.y_label.as_str())
                .x_labels(6)
                .y_labels(6)
                .x_label_formatter(&|v| short(*v))
                .y_label_formatter(&|v| short(*v))
                .draw()
                .map_err(|e| e.to_string())?;
            for c in &panel.curves {
                let color = c.color;
                chart
                    .draw_series(LineSeries::new(
                        c.points.iter().copied(),
                        color.stroke_width(c.width),
                    ))
                    .map_err(|e| e.to_string())?
                    .label(c.label.as_str())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                    });
            }
            chart
                .configure_series_labels()
                .position(panel.legend.clone())
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()
                .map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

/// Axis tick labels: up to 4 significant digits, no trailing zeros.
fn short(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        let s = format!("{v:.2e}");
        return s;
    }
    let digits = (3 - a.log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.digits$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".into() } else { s }
}

fn csv(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut s = header.join(",");
    s.push('\n');
    for r in rows {
        s.push_str(&r.join(","));
        s.push('\n');
    }
    s
}

fn lin(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
}

/// Paper Fig. 7: `f` against each parameter, shell and ring.
pub fn fig7() -> Result<Figure, ModelError> {
    let base = Resonator::default();
    let d = hrg_model::derive(base.mode, base.pole_angle_deg)?;
    let c = d.coefficients();
    let ring = |r: &Resonator| d.ring.frequency_hz(r);
    type Setter = fn(&mut Resonator, f64);
    /// (CSV key, axis label, from, to, SI scale, setters: one curve pair per setter)
    type Sweep<'a> = (&'a str, &'a str, f64, f64, f64, &'a [(&'a str, Setter)]);
    let params: [Sweep; 6] = [
        (
            "E",
            "E (GPa)",
            50.0,
            100.0,
            1e9,
            &[("", |r, v| r.youngs_modulus = v)],
        ),
        (
            "rho",
            "ρ (kg/m³)",
            1600.0,
            2800.0,
            1.0,
            &[("", |r, v| r.density = v)],
        ),
        (
            "nu",
            "ν",
            0.05,
            0.35,
            1.0,
            &[("", |r, v| r.poisson_ratio = v)],
        ),
        (
            "h",
            "h (mm)",
            0.5,
            1.5,
            1e-3,
            &[("", |r, v| r.thickness = v)],
        ),
        (
            "R",
            "R (mm)",
            10.0,
            25.0,
            1e-3,
            &[("", |r, v| r.radius = v)],
        ),
        (
            "R/h",
            "R/h",
            10.0,
            40.0,
            1.0,
            &[
                (" (R varied; h = 1 mm)", |r, v| r.radius = v * r.thickness),
                (" (h varied; R = 15 mm)", |r, v| r.thickness = r.radius / v),
            ],
        ),
    ];
    let mut panels = Vec::new();
    let mut rows = Vec::new();
    let colors = [(BLUE_, RED_), (GREEN_, RGBColor(148, 103, 189))];
    for (key, label, a, b, scale, setters) in params {
        let mut curves = Vec::new();
        let mut rising = false;
        for (k, (tag, set)) in setters.iter().enumerate() {
            let mut shell = Vec::new();
            let mut rg = Vec::new();
            for x in lin(a, b, 31) {
                let mut r = base.clone();
                set(&mut r, x * scale);
                r.validate()?;
                let f = c.evaluate(&r).natural_frequency_hz;
                let fr = ring(&r);
                shell.push((x, f));
                rg.push((x, fr));
                rows.push(vec![
                    format!("{key}{tag}"),
                    num(x * scale),
                    num(r.radius),
                    num(r.thickness),
                    num(f),
                    num(fr),
                ]);
            }
            rising = shell.last().map(|p| p.1) > shell.first().map(|p| p.1);
            curves.push(Curve {
                width: 2,
                label: format!("shell{tag}"),
                color: colors[k].0,
                points: shell,
            });
            curves.push(Curve {
                width: 2,
                label: format!("ring{tag}"),
                color: colors[k].1,
                points: rg,
            });
        }
        panels.push(Panel {
            legend: if rising {
                SeriesLabelPosition::UpperLeft
            } else {
                SeriesLabelPosition::UpperRight
            },
            title: format!("f against {label}"),
            x_label: label.into(),
            y_label: "f (Hz)".into(),
            curves,
        });
    }
    let svg = draw(&panels, 3, (420, 320)).map_err(ModelError::Structure)?;
    Ok(Figure {
        name: "fig7".into(),
        caption: "Natural frequency of the n = 2 mode against E, ρ, ν, h, R and R/h (R/h once by R at h = 1 mm, once by h at R = 15 mm), each varied around the default resonator; the thin ring of the same R, h and material beside the shell (paper Fig. 7).".into(),
        svg,
        csv: csv(&["parameter", "value_si", "radius_m", "thickness_m", "f_shell_hz", "f_ring_hz"], &rows),
    })
}

/// Paper Fig. 8: split against `ε_2n`, exact and first order.
pub fn fig8() -> Result<Figure, ModelError> {
    let r = Resonator::default();
    let ideal = hrg_model::derive(r.mode, r.pole_angle_deg)?;
    let model = hrg_model::derive_imperfect(r.mode, r.pole_angle_deg)?.split_model(&ideal);
    let k = 2 * r.mode;
    let mut exact = Vec::new();
    let mut first = Vec::new();
    let mut rows = Vec::new();
    let mut rel = Vec::new();
    // the grid of the §4 step 8 table (ε = 0, 0.03, ..., 0.3) refined threefold
    for e in lin(0.0, 0.3, 31) {
        let s = model.split(
            &r,
            &[DensityHarmonic {
                order: k,
                amplitude: e,
                phase_deg: 0.0,
            }],
            &[],
        )?;
        exact.push((e, s.frequency_split_hz));
        first.push((e, s.first_order_split_hz));
        let d = if s.first_order_split_hz > 0.0 {
            100.0 * (s.frequency_split_hz - s.first_order_split_hz) / s.first_order_split_hz
        } else {
            0.0
        };
        rel.push((e, d));
        rows.push(vec![
            num(e),
            num(s.frequency_split_hz),
            num(s.first_order_split_hz),
        ]);
    }
    let panels = [
        Panel {
            legend: SeriesLabelPosition::UpperLeft,
            title: format!("(a) Frequency split against ε_{k} (n = {})", r.mode),
            x_label: format!("relative amplitude ε_{k}"),
            y_label: "Δf (Hz)".into(),
            curves: vec![
                Curve {
                    width: 6,
                    label: "exact (discriminant)".into(),
                    color: RGBColor(158, 202, 225),
                    points: exact,
                },
                Curve {
                    width: 2,
                    label: "first order c₂ ε f₀".into(),
                    color: RED_,
                    points: first,
                },
            ],
        },
        Panel {
            legend: SeriesLabelPosition::UpperLeft,
            title: "(b) Where they part: (exact - first order) / first order".into(),
            x_label: format!("relative amplitude ε_{k}"),
            y_label: "relative difference (%)".into(),
            curves: vec![Curve {
                width: 2,
                label: "(Δf - Δf⁽¹⁾) / Δf⁽¹⁾".into(),
                color: BLUE_,
                points: rel,
            }],
        },
    ];
    let svg = draw(&panels, 2, (1100, 420)).map_err(ModelError::Structure)?;
    Ok(Figure {
        name: "fig8".into(),
        caption: "Frequency split of the default resonator against the relative amplitude of the 4th density harmonic, exact and first order (paper Fig. 8), over the range of the §4 step 8 table (ε to 0.3), and their relative difference, which shows where they part.".into(),
        svg,
        csv: csv(&[&format!("eps_{k}"), "split_exact_hz", "split_first_order_hz"], &rows),
    })
}

/// The precession factor against the pole angle and the mode number.
pub fn precession() -> Result<Figure, ModelError> {
    let mut rows = Vec::new();
    let mut by_pole = Vec::new();
    for (n, color) in [(2u32, BLUE_), (3, RED_), (4, GREEN_)] {
        let mut pts = Vec::new();
        for deg in lin(0.0, 60.0, 13) {
            let d = hrg_model::derive(n, deg)?;
            let k = d.frequency.precession_factor_value;
            pts.push((deg, k));
            rows.push(vec!["pole_angle".into(), n.to_string(), num(deg), num(k)]);
        }
        by_pole.push(Curve {
            width: 2,
            label: format!("n = {n}"),
            color,
            points: pts,
        });
    }
    let mut shell = Vec::new();
    let mut ring = Vec::new();
    for n in 2..=8u32 {
        let d = hrg_model::derive(n, 0.0)?;
        let k = d.frequency.precession_factor_value;
        let kr = d.ring.precession_factor_value();
        shell.push((n as f64, k));
        ring.push((n as f64, kr));
        rows.push(vec!["mode".into(), n.to_string(), "0".into(), num(k)]);
        rows.push(vec!["mode_ring".into(), n.to_string(), "0".into(), num(kr)]);
    }
    let panels = [
        Panel {
            legend: SeriesLabelPosition::MiddleRight,
            title: "K against the pole angle θ₀".into(),
            x_label: "θ₀ (degrees)".into(),
            y_label: "K".into(),
            curves: by_pole,
        },
        Panel {
            legend: SeriesLabelPosition::UpperRight,
            title: "K against the mode number (θ₀ = 0)".into(),
            x_label: "n".into(),
            y_label: "K".into(),
            curves: vec![
                Curve {
                    width: 2,
                    label: "shell".into(),
                    color: BLUE_,
                    points: shell,
                },
                Curve {
                    width: 2,
                    label: "ring 2/(n² + 1)".into(),
                    color: RED_,
                    points: ring,
                },
            ],
        },
    ];
    let svg = draw(&panels, 2, (480, 360)).map_err(ModelError::Structure)?;
    Ok(Figure {
        name: "precession".into(),
        caption: "The precession factor K against the pole (stem) angle for n = 2, 3, 4 (Rayleigh's regular mode with the meridian integrals cut at θ₀; no boundary condition is imposed at the stem), and against the mode number, with the thin ring.".into(),
        svg,
        csv: csv(&["series", "n", "pole_angle_deg", "K"], &rows),
    })
}

/// The yield of trimming (issue 11): the fraction of resonators below 0.01 Hz after each
/// measure-plan-remove cycle, for three removal errors.
pub fn trim_yield() -> Result<Figure, ModelError> {
    use hrg_balancing::plan::{Balancer, equally_spaced};
    use hrg_balancing::process::{ProcessConfig, YieldConfig, yield_study};
    let r = Resonator::default();
    let b = Balancer::new(&r)?;
    let mut rows = Vec::new();
    let mut curves = Vec::new();
    for (rel, color) in [(0.02, BLUE_), (0.05, RED_), (0.1, GREEN_)] {
        let cfg = YieldConfig {
            process: ProcessConfig {
                cycles: 4,
                noise_hz: 0.002,
                removal_error: rel,
                seed: 1,
                sites: equally_spaced(16, 90.0, 0.0),
                max_removal_kg: None,
            },
            samples: 2000,
            max_amplitude: 1e-3,
            target_split_hz: 0.01,
            threads: 1,
        };
        let res = yield_study(&b, &cfg)?;
        let mut pts = Vec::new();
        for row in &res.rows {
            pts.push((row.cycle as f64, row.yield_fraction));
            rows.push(vec![
                num(rel),
                row.cycle.to_string(),
                num(row.yield_fraction),
                num(row.median_split_hz),
                num(row.p90_split_hz),
            ]);
        }
        curves.push(Curve {
            width: 2,
            label: format!("removal error {}", hrg_derivations::render::input(rel)),
            color,
            points: pts,
        });
    }
    let panels = [Panel {
        legend: SeriesLabelPosition::LowerRight,
        title: "Trimming yield: fraction with Δf < 0.01 Hz".into(),
        x_label: "measure-plan-remove cycles".into(),
        y_label: "yield".into(),
        curves,
    }];
    let svg = draw(&panels, 1, (640, 420)).map_err(ModelError::Structure)?;
    Ok(Figure {
        name: "trim_yield".into(),
        caption: "Trimming as a process (hrg trim --samples): 2000 default resonators with ε₄ uniform in [0, 10⁻³], 16 rim sites, measurement noise 0.002 Hz per anisotropy component; the fraction below 0.01 Hz after each cycle for three relative removal errors.".into(),
        svg,
        csv: csv(
            &["removal_error", "cycle", "yield", "median_split_hz", "p90_split_hz"],
            &rows,
        ),
    })
}

/// All figures.
pub fn all() -> Result<Vec<Figure>, ModelError> {
    Ok(vec![
        fig7()?,
        fig8()?,
        precession()?,
        gyro_drift()?,
        trim_yield()?,
    ])
}

/// Issue 10: the drift rate of a whole-angle gyroscope against the pattern angle for the
/// default resonator (`Q = 10⁶`) with a damping anisotropy (`Δ(1/τ) = 0.01 1/s` at 15°) and a
/// 4th density harmonic (`ε₄ = 10⁻⁵` at 10°): the averaged equations (slow manifold, a curve)
/// and the direct simulation (points, 0.02 s each, the exponential integrator with four
/// controller updates per period, plotted at the mean pattern angle of the run).
pub fn gyro_drift() -> Result<Figure, ModelError> {
    use hrg_gyro::averaged::Averaged;
    use hrg_gyro::control::{Loops, Operation, Wave};
    use hrg_gyro::gyroscope::DEG_PER_H;
    use hrg_gyro::rate::RateInput;
    use hrg_gyro::simulation::{Settings, simulate};
    let (r, _, _) = hrg_derivations::gyro::example();
    let imp = hrg_gyro::imperfections::Imperfections {
        mass_harmonics: vec![DensityHarmonic {
            order: 4,
            amplitude: 1e-5,
            phase_deg: 10.0,
        }],
        damping_anisotropy: Some(hrg_gyro::imperfections::DampingAnisotropy {
            delta_inv_tau_per_s: 0.01,
            axis_deg: 15.0,
        }),
        ..Default::default()
    };
    let model = hrg_gyro::equations::GyroModel::new(r.mode, r.pole_angle_deg)?;
    let eqs = model.equations(&r, &imp)?;
    let red = eqs.reduce();
    let a = eqs.mean_mass.sqrt() * 1e-6;
    let n = r.mode as f64;
    let rate = RateInput::Constant(0.0);
    let loops = Loops::new(Operation::WholeAngle, a, 0.0, red.lynch.inv_tau_per_s);
    let avg = Averaged {
        reduced: &red,
        loops,
        rate: &rate,
    };
    let mut rows = Vec::new();
    let curve: Vec<(f64, f64)> = lin(0.0, 90.0, 181)
        .into_iter()
        .map(|deg| {
            let d = avg.pattern_rate(0.0, n * deg.to_radians()) / n * DEG_PER_H;
            rows.push(vec!["averaged".into(), num(deg), num(d)]);
            (deg, d)
        })
        .collect();
    let mut points = Vec::new();
    for i in 0..12 {
        let deg = 3.75 + 7.5 * i as f64;
        let psi = n * deg.to_radians();
        let l = Loops::new(Operation::WholeAngle, a, psi, red.lynch.inv_tau_per_s);
        let s = Settings {
            duration_s: 0.02,
            steps_per_period: 32,
            integrator: hrg_gyro::simulation::Integrator::Exponential,
            sample_every: 0,
        };
        let w0 = Wave {
            a,
            q: 0.0,
            psi,
            phase: 0.0,
        };
        let run = simulate(&red, &l, &rate, w0, model.nominal_gain(), &s, &mut |_| {});
        let mid = (0.5 * (run.start.psi + run.end.psi) / n).to_degrees();
        let d = run.drift_rate(r.mode, red.lynch.angular_gain) * DEG_PER_H;
        rows.push(vec!["simulated".into(), num(mid), num(d)]);
        points.push((mid, d));
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (720, 420)).into_drawing_area();
        let err = |e: &dyn std::fmt::Display| ModelError::Structure(e.to_string());
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let (y0, y1) = range(
            &[Curve {
                width: 1,
                label: String::new(),
                color: BLUE_,
                points: curve.iter().chain(points.iter()).copied().collect(),
            }],
            |p| p.1,
            0.08,
        );
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "Whole-angle drift against the pattern angle (Δ(1/τ) at 15°, ε₄ at 10°)",
                ("sans-serif", 16),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d(0.0..90.0, y0..y1)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc("pattern angle ϑ (degrees, body)")
            .y_desc("drift beyond -KΩ (deg/h)")
            .x_labels(7)
            .y_labels(6)
            .x_label_formatter(&|v| short(*v))
            .y_label_formatter(&|v| short(*v))
            .draw()
            .map_err(|e| err(&e))?;
        chart
            .draw_series(LineSeries::new(
                curve.iter().copied(),
                BLUE_.stroke_width(2),
            ))
            .map_err(|e| err(&e))?
            .label("averaged equations")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE_.stroke_width(2)));
        chart
            .draw_series(
                points
                    .iter()
                    .map(|&(x, y)| Circle::new((x, y), 4, RED_.filled())),
            )
            .map_err(|e| err(&e))?
            .label("direct simulation")
            .legend(|(x, y)| Circle::new((x + 10, y), 4, RED_.filled()));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    Ok(Figure {
        name: "gyro_drift".into(),
        caption: "Whole-angle drift rate against the pattern angle for the default resonator (Q = 10⁶) with a damping anisotropy Δ(1/τ) = 0.01 1/s at θ_τ = 15° and a 4th density harmonic ε₄ = 10⁻⁵ at 10°: the averaged equations (curve, (Δ(1/τ)/(2n)) sin 2n(ϑ - θ_τ) plus the split's quadrature term) and the direct simulation (points, 0.02 s each, exact propagator between controller updates).".into(),
        svg,
        csv: csv(&["series", "pattern_angle_deg", "drift_deg_per_h"], &rows),
    })
}
