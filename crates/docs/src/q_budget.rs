//! The page "Where the Q goes" (issue 27): the Q budget of the default resonator, the
//! thermoelastic damping's convergence and its comparison with Zener's beam, the Debye peak of
//! the shell when the conductivity is swept, and where along the meridian the heat is made.
//! The second route (the coupled complex eigenproblem) beside the perturbation, the TED of the
//! parasitic modes, and why a sharp stem's sequence has no bound. Every number is computed here
//! from `hrg_damping`; the page is one list of blocks rendered as Markdown and HTML (the
//! renderers of [`crate::identification`]).

use crate::identification::{Block, Page, html, markdown};
use crate::plot::draw_with;
use crate::plot::{BLUE_, Curve, Figure, GREEN_, Panel, RED_, Style, csv};
use hrg_damping::anchor::{NO_STEM_LOAD, inverse_q};
use hrg_damping::budget::{TOLERANCE, budget, budget_with, quality};
use hrg_damping::coupled_eigen::{CoupledSequence, coupled_sequence};
use hrg_damping::film::{Faces, Film, METALS};
use hrg_damping::half_space::{MOUNT_MATERIALS, Mount, MountMaterial, radiation};
use hrg_damping::parasitic::{ParasiticTed, parasitic_ted};
use hrg_damping::stem_load::reaction_load;
use hrg_damping::strain_state::strain_state;
use hrg_damping::ted::{Mode, ted};
use hrg_damping::zener::{flexure, tau1};
use hrg_damping::{Budget, Layer, Thermal};
use hrg_derivations::render::float;
use hrg_fem::Stem;
use hrg_fem::analysis::{material, shape};
use hrg_fem::solution::solve_deferred;
use hrg_fem_imperfect::analysis::{Request, sigma, system};
use hrg_fem_imperfect::coupled::{Region, harmonic_set};
use hrg_fem_imperfect::pair::solve_with_vectors;
use hrg_model::Resonator;
use hrg_model::density::DensityHarmonic;
use plotters::prelude::SeriesLabelPosition;
use std::f64::consts::PI;
use std::sync::OnceLock;

/// The page's file stem.
pub const STEM: &str = "where-the-q-goes";

/// The page's title.
pub const TITLE: &str =
    "Where the Q goes: thermoelastic damping, surface loss, electrode films, the stem";

/// The mesh level of the anchor-loss table.
const ANCHOR_LEVEL: usize = 4;

/// `[Q_anchor low, high]` of the 20° pole-cut resonator with the density harmonic `k, eps` on
/// the mesh of `level`, into `mount`.
fn anchor_q(k: u32, eps: f64, level: usize, mount: &Mount) -> Result<[f64; 2], String> {
    let r = Resonator {
        pole_angle_deg: 20.0,
        ..Resonator::default()
    };
    let (sh, mat) = (shape(&r, &Stem::default()), material(&r));
    let req = Request {
        n: r.mode,
        harmonics: vec![DensityHarmonic {
            order: k,
            amplitude: eps,
            phase_deg: 0.0,
        }],
        region: Region::Shell,
        tolerance: TOLERANCE,
        point_masses: vec![],
        mapped: Default::default(),
    };
    let set = harmonic_set(r.mode, &[k], r.mode + 3 * k);
    let c = system(&sh, &mat, &req, &set, level).map_err(|e| e.to_string())?;
    let (p, ys) = solve_with_vectors(&c, r.mode, sigma(&sh, &mat)).map_err(|e| e.to_string())?;
    Ok([0, 1].map(|i| {
        let l = reaction_load(&c, p.eigenvalues[i], &ys[i]);
        1.0 / inverse_q(mount, &l, p.eigenvalues[i])
    }))
}

/// The anchor-loss blocks: the table of `Q_anchor` against the harmonic, its amplitude and the
/// mount, and the film's row.
fn anchor_blocks(r: &Resonator) -> Result<Vec<Block>, String> {
    let same = Mount::HalfSpace(MountMaterial {
        name: "same",
        youngs_modulus: r.youngs_modulus,
        poisson_ratio: r.poisson_ratio,
        density: r.density,
    });
    let mut rows = Vec::new();
    for k in [1, 2, 3] {
        for eps in [0.003, 0.01, 0.03] {
            let q = anchor_q(k, eps, ANCHOR_LEVEL, &same)?;
            let coarse = anchor_q(k, eps, ANCHOR_LEVEL - 1, &same)?;
            let mean = |q: [f64; 2]| 2.0 / (1.0 / q[0] + 1.0 / q[1]);
            rows.push(vec![
                k.to_string(),
                float(eps, 3),
                format!("{:.3e}", q[0]),
                format!("{:.3e}", q[1]),
                format!("{:.3e}", mean(q)),
                format!("{:.1e}", (mean(q) / mean(coarse) - 1.0).abs()),
            ]);
        }
    }
    let mut mounts = Vec::new();
    for m in MOUNT_MATERIALS {
        let q = anchor_q(1, 0.01, ANCHOR_LEVEL, &Mount::HalfSpace(m))?;
        let c = radiation(m.poisson_ratio);
        mounts.push(vec![
            m.name.to_string(),
            float(m.shear_speed(), 4),
            float(c.normal_force, 4),
            float(c.tangential_force, 4),
            float(c.rocking, 4),
            format!("{:.3e}", 2.0 / (1.0 / q[0] + 1.0 / q[1])),
        ]);
    }
    Ok(vec![
        Block::Heading("Loss through the stem".into()),
        Block::Para(format!(
            "A perfect resonator's wineglass mode loads its support with a cos nφ traction whose resultants vanish: {NO_STEM_LOAD}. A density harmonic ε_k cos kφ couples the mode's harmonic n with n ± k (`hrg fem --mass-harmonic`, the coupled 3-D Fourier harmonics), and where it reaches the harmonics 0 (k = n: axial force, torsion) or 1 (k = n ± 1: transverse force, rocking) the clamped foot carries a net load: the residual (K − ω²M)x of the coupled mode at the clamped freedoms, resolved on the rigid motions (tested equal to the resultant of the whole body's inertia forces, and, to first order, to the shell model's unbalance of `hrg trim` within 6.5 % at h/R = 1/15 and 3.7 % at 1/30). The blocked load radiates into the mount: an elastic half-space (Lamb's surface Green's tensor; P = I_z F²ω²/(4πρc_T³) for a normal force, I_x for a tangential one, I_r M²ω⁴/(4πρc_T⁵) for rocking, 1/6 for torsion; Miller & Pursey 1954-55: the Rayleigh wave takes 67 % of a normal force's power at ν = 1/4, reproduced) or a given resistance (`--mount-impedance`), and Q_anchor = ωE/P. The coupled mode's load exceeds the rigid-stem unbalance by the body's own harmonic-1 response at ω (the clamped shell rocks), which the shell model leaves out. A point mass (`hrg fem --point-mass`, the removals of `hrg trim --model fem`) couples every harmonic with every other, so any loads the stem (Q_anchor⁻¹ tested quadratic in its mass); `--temperature-k` takes the pair and the mount \"same\" to T, and `--ted-method` changes only the TED row. The 20° pole-cut resonator (R = 15 mm, h = 1 mm) into a fused-silica half-space, mesh level {ANCHOR_LEVEL} (the last column: the change of the pair's mean from level {}):",
            ANCHOR_LEVEL - 1
        )),
        Block::Table(
            vec!["k".into(), "ε_k".into(), "Q_anchor, low".into(), "Q_anchor, high".into(), "pair's mean".into(), "mesh change".into()],
            rows,
        ),
        Block::Para("Q_anchor falls as 1/ε² (tested to 4e-3 between ε = 0.005 and 0.01); k = 2n = 4, the harmonic that splits the pair, loads nothing (Q_anchor none, `no net stem load`). The mount: the power of a given load falls as 1/(ρc_T³) (M²ω⁴/(ρc_T⁵) for a moment) times the constants I(ν) of the half-space, so steel takes the least, ε₁ = 0.01:".into()),
        Block::Table(
            vec!["mount".into(), "c_T (m/s)".into(), "I_z".into(), "I_x".into(), "I_r".into(), "Q_anchor (mean)".into()],
            mounts,
        ),
    ])
}

/// The film's row: gold on both faces, with an assumed loss angle.
fn film_blocks(r: &Resonator, th: &Thermal, layer: &Layer) -> Result<Vec<Block>, String> {
    let film = Film {
        metal: METALS[0],
        thickness_m: 1e-7,
        loss_angle: 1e-3,
        faces: Faces::Both,
    };
    let b = budget_with(
        &shape(r, &Stem::default()),
        &material(r),
        th,
        layer,
        Some(&film),
        r.mode,
        TOLERANCE,
    )
    .map_err(|e| e.to_string())?;
    let (_, x) = b.film.as_ref().ok_or("a film")?;
    let l = b.finest().film.ok_or("a film on the finest mesh")?;
    Ok(vec![
        Block::Heading("Electrode films".into()),
        Block::Para(format!(
            "A metal film (`--electrode-film METAL,THICKNESS_M,LOSS_ANGLE[,FACES]`, gold or chromium) follows the strains of the face it covers: its share of the strain energy (plane stress, W_f/W) times its loss angle is its internal friction, and its thermal expansion, 28 times fused silica's for gold, heats it by the area change; isothermal through its thickness, the film leaks that heat into the substrate (a half-space of effusivity √(kρc_p)), a relaxation of strength Δ_b = 2E_fα_f²T₀/((1 − ν_f)(ρc)_f) and time τ_c = ((ρc)_f t_f)²/(kρc_p)_s. 0.1 µm of gold on both faces of the default resonator, with an assumed loss angle φ_f = 1e-3 (the loss angle of a film depends on its deposition and adhesion; it is an input without a default): W_f/W = {}, Q of its internal friction {}, of its thermoelastic loss {} (Δ_b = {}, ωτ_c = {}), together Q_film = {}, against the bare resonator's total {}.",
            float(l.energy_share, 4),
            float(1.0 / l.internal_friction_inverse_q, 4),
            float(1.0 / l.ted_inverse_q, 4),
            float(l.relaxation_strength, 3),
            float(l.omega_tau, 3),
            q_text(x.value, x.error, x.verdict.is_bound()),
            {
                let (v, e) = b.total_inverse();
                q_text(
                    v - x.value,
                    e - x.error,
                    b.ted.verdict.is_bound() && b.surface.verdict.is_bound(),
                )
            }
        )),
    ])
}

/// The page (computed once per process).
pub fn page() -> Result<&'static Page, String> {
    static PAGE: OnceLock<Result<Page, String>> = OnceLock::new();
    PAGE.get_or_init(|| {
        let (blocks, figure) = blocks()?;
        Ok(Page {
            markdown: markdown(&blocks, &figure),
            html: html(&blocks, &figure),
            figure,
        })
    })
    .as_ref()
    .map_err(Clone::clone)
}

/// The page's files: the Markdown (with the banner, through `md`) and the figure.
pub fn files(md: &dyn Fn(String) -> Vec<u8>) -> Result<Vec<crate::site::File>, String> {
    Ok(crate::identification::page_files(STEM, page()?, md))
}

/// The conductivity sweep of the figure: `(omega tau_1, Q^-1 / Delta)` of the shell's mode
/// (mechanical level 3, thermal level 2) for 25 conductivities over six decades, and its
/// bending coupling `Gamma_odd`.
fn sweep(r: &Resonator, th: &Thermal) -> Result<(Vec<(f64, f64)>, f64), String> {
    let (sh, mat) = (shape(r, &Stem::default()), material(r));
    let (sol, p) = solve_deferred(&sh, &mat, r.mode, 3, 1).map_err(|e| e.to_string())?;
    let mode = Mode {
        mesh: p.mesh(),
        dofs: p.dofs(),
        vector: p.wineglass_vector(),
        harmonic: r.mode,
        omega: 2.0 * PI * sol.frequency_hz,
    };
    let rc = th.heat_capacity(&mat);
    let k_one = mode.omega * sh.thickness.powi(2) * rc / (PI * PI);
    let delta = th.relaxation_strength(&mat);
    let mut pts = Vec::new();
    for i in 0..25 {
        let k = k_one * 10f64.powf(-3.0 + 0.25 * i as f64);
        let t = Thermal {
            thermal_conductivity: k,
            ..*th
        };
        let q = ted(&mode, &mat, &t, sh.thickness, 2).ok_or("a zero pivot in the heat solve")?;
        pts.push((mode.omega * tau1(sh.thickness, k / rc), q.inverse_q / delta));
    }
    Ok((pts, strain_state(&mode, &mat).bending_coupling))
}

fn figure(
    b: &Budget,
    sweep: &[(f64, f64)],
    gamma: f64,
    temperature: &crate::q_temperature::Study,
) -> Result<Figure, String> {
    let h = b.thickness;
    let zener = |wt: f64| flexure(h, 1.0, wt / tau1(h, 1.0), 0.0);
    let lg = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| (x.log10(), y)).collect::<Vec<_>>();
    let beam: Vec<(f64, f64)> = sweep.iter().map(|&(x, _)| (x, zener(x))).collect();
    let scaled: Vec<(f64, f64)> = sweep.iter().map(|&(x, _)| (x, gamma * zener(x))).collect();
    let fin = b.finest();
    let loss = &fin.ted.meridian_loss;
    let total: f64 = loss.iter().map(|x| x.1).sum();
    let mut acc = 0.0;
    let cumulative: Vec<(f64, f64)> = loss
        .iter()
        .map(|&(t, q)| {
            acc += q;
            (t.to_degrees(), acc / total)
        })
        .collect();
    let curve = |label: &str, color, style, points| Curve {
        width: 2,
        style,
        label: label.into(),
        color,
        points,
    };
    let mut panels = vec![
        Panel {
            legend: SeriesLabelPosition::UpperRight,
            headroom: 0.3,
            title: "Q_TED⁻¹/Δ against log10 ωτ₁ (the conductivity swept)".into(),
            x_label: "log10 ωτ₁".into(),
            y_label: "Q⁻¹ / Δ".into(),
            curves: vec![
                curve("Zener's beam", BLUE_, Style::Line, lg(&beam)),
                curve("shell (FE)", RED_, Style::Points, lg(sweep)),
                curve("Γ × beam", GREEN_, Style::Dashed, lg(&scaled)),
            ],
        },
        Panel {
            legend: SeriesLabelPosition::UpperLeft,
            headroom: 0.2,
            title: "Share of Q_TED⁻¹ made between the pole and θ".into(),
            x_label: "θ (degrees from the pole)".into(),
            y_label: "cumulative share".into(),
            curves: vec![curve(
                "default resonator",
                RED_,
                Style::Line,
                cumulative.clone(),
            )],
        },
    ];
    panels.extend(crate::q_temperature::panels(temperature, gamma)?);
    let svg = draw_with(&panels, 2, (430, 320), false)?;
    let mut rows: Vec<Vec<String>> = sweep
        .iter()
        .map(|&(x, y)| vec!["sweep".into(), float(x, 6), float(y, 8), float(zener(x), 8)])
        .collect();
    rows.extend(
        cumulative
            .iter()
            .map(|&(t, c)| vec!["meridian".into(), float(t, 6), float(c, 8), String::new()]),
    );
    rows.extend(crate::q_temperature::rows(temperature));
    Ok(Figure {
        name: "ted_loss".into(),
        caption: "Left: the thermoelastic loss of the default resonator's wineglass mode (FE mode, heat solve) when the conductivity is swept over six decades, against Zener's beam of the same thickness and that beam scaled by the shell's bending coupling Γ. Right: where along the meridian the heat is made (cumulative share of Q_TED⁻¹ from the pole, finest mesh). Lower left: Q_TED⁻¹ from 100 to 400 K with fused silica's data at each temperature, zero where α(T) crosses zero, against Γ × Zener's beam; lower right: the laws α, c_p, k, E relative to their values at 293.15 K. CSV: kind, x (ωτ₁, θ in degrees or T in K), y, Zener's value.".into(),
        svg,
        csv: csv(&["kind", "x", "y", "zener"], &rows),
    })
}

fn q_text(inv: f64, err: f64, bound: bool) -> String {
    match quality(inv, err) {
        Some((q, e)) if bound => format!("{q:.4e} ± {e:.1e}"),
        Some((q, _)) => format!("{q:.3e} (no bound)"),
        None => "none".into(),
    }
}

fn inv_text(inv: f64, err: f64) -> String {
    format!("{inv:.4e} ± {err:.1e}")
}

fn blocks() -> Result<(Vec<Block>, Figure), String> {
    let r = Resonator::default();
    let (th, layer) = (Thermal::default(), Layer::default());
    let b = budget(
        &shape(&r, &Stem::default()),
        &material(&r),
        &th,
        &layer,
        r.mode,
        TOLERANCE,
    )
    .map_err(|e| e.to_string())?;
    let (sw, gamma_sweep) = sweep(&r, &th)?;
    let (sh, mat) = (shape(&r, &Stem::default()), material(&r));
    let coupled = coupled_sequence(&sh, &mat, &th, r.mode, TOLERANCE).map_err(|e| e.to_string())?;
    let parasitic = parasitic_ted(&sh, &mat, &th, r.mode, hrg_fem::parasitic::levels_for(5))
        .map_err(|e| e.to_string())?;
    let temperature = crate::q_temperature::study(&r)?;
    let fig = figure(&b, &sw, gamma_sweep, &temperature)?;
    let fin = b.finest();
    let (inv, err) = b.total_inverse();
    let beam = b.zener_beam_inverse();
    let ss = fin.strain_state;
    let peak = sw.iter().fold(
        (0.0, 0.0),
        |a: (f64, f64), &p| if p.1 > a.1 { p } else { a },
    );
    let order = b.ted.order.map_or("none".into(), |p| float(p, 2));
    // where half of the loss has been made, from the pole (the meridian columns in order)
    let loss = &fin.ted.meridian_loss;
    let total: f64 = loss.iter().map(|x| x.1).sum();
    let mut acc = 0.0;
    let half = loss
        .iter()
        .find(|x| {
            acc += x.1;
            acc >= 0.5 * total
        })
        .map_or(90.0, |x| x.0.to_degrees());
    // the share made in the rim's edge zone, the last sqrt(h / R) rad of the meridian
    let zone = (b.thickness / r.radius).sqrt();
    let edge: f64 = loss
        .iter()
        .filter(|x| x.0 >= 0.5 * PI - zone)
        .map(|x| x.1)
        .sum::<f64>()
        / total;
    let mut blocks = vec![
        Block::Heading(TITLE.into()),
        Block::Para(format!(
            "The gyroscope's drift scales with the damping, so `hrg fem --q-budget` predicts the Q of the wineglass mode from the resonator itself: each mechanism's Q⁻¹ from the FE mode (harmonic n = {}, f = {} Hz on the finest mesh), and Q⁻¹ = Σ Q_i⁻¹. The default resonator (R = 15 mm, h = 1 mm, fused silica, closed free pole), at T₀ = {} K:",
            r.mode,
            float(fin.frequency_hz, 6),
            th.temperature
        )),
        Block::Table(
            vec!["mechanism".into(), "Q".into(), "Q⁻¹".into(), "how".into()],
            vec![
                vec![
                    "thermoelastic damping".into(),
                    q_text(b.ted.value, b.ted.error, b.ted.verdict.is_bound()),
                    inv_text(b.ted.value, b.ted.error),
                    format!("FE mode + heat solve, {} meshes, observed order {order}", b.levels.len()),
                ],
                vec![
                    "surface layer".into(),
                    q_text(b.surface.value, b.surface.error, b.surface.verdict.is_bound()),
                    inv_text(b.surface.value, b.surface.error),
                    format!("d = {:e} m, φ = {:e}", layer.depth_m, layer.loss_angle),
                ],
                vec!["anchor (stem)".into(), "none".into(), "0".into(), "no net stem load (a perfect resonator; see below)".into()],
                vec![
                    "total".into(),
                    q_text(inv, err, b.is_bound()),
                    inv_text(inv, err),
                    "Q⁻¹ = Σ Q_i⁻¹".into(),
                ],
            ],
        ),
        Block::Para(format!(
            "With the default surface layer (φ d = 6.15 pm, flame-polished fused silica, Penn et al., Phys. Lett. A 352, 3 (2006)) the surface loss dominates by a factor {}: the material's thermoelastic limit is far above the Q ≈ 1e7 a lab quotes, and the surface (polish, etch, electrode film) is where the Q goes. Anchor loss: none, {NO_STEM_LOAD}; the imperfect resonator's is below.",
            float(b.ted.value.max(1e-300).recip() * b.surface.value, 3)
        )),
        Block::Heading("Thermoelastic damping from the FE mode".into()),
        Block::Para("Linear coupled thermoelasticity (Biot 1956): σ = Dε − βθI, β = Eα/(1 − 2ν), and the heat equation ρc_p θ_t − k∇²θ = −βT₀ tr ε_t. The coupling is weak (Zener's relaxation strength Δ = Eα²T₀/(ρc_p)), so to first order the isothermal FE mode keeps its shape and frequency and drives the temperature Θ cos nφ e^{iωt}: one complex heat-conduction solve (K + iωC)Θ = −iωβT₀F on the same meridian blocks (harmonic n: −n²/r² in the Laplacian; insulated faces; Θ = 0 on the axis for n ≥ 1). The thermal stress's work per cycle over 2π times the peak strain energy gives Q_TED⁻¹ = β²T₀ω Re(Fᵀ(K + iωC)⁻¹F)/S. The thermal layer at the faces, √(2χ/ω), is a few µm: the through-thickness thermal breaks are a tanh map whose first element is that layer at level 1, and the source tr ε is integrated piecewise between the mechanical element breaks.".into()),
        Block::Table(
            vec!["level".into(), "f (Hz)".into(), "mechanical dofs".into(), "thermal dofs".into(), "elements in h".into(), "Q_TED⁻¹".into()],
            b.levels
                .iter()
                .map(|l| {
                    vec![
                        l.level.to_string(),
                        float(l.frequency_hz, 7),
                        l.dofs.to_string(),
                        l.ted.thermal_dofs.to_string(),
                        l.ted.through_thickness.to_string(),
                        float(l.ted.inverse_q, 7),
                    ]
                })
                .collect(),
        ),
        Block::Para(format!(
            "Richardson on the last three levels gives Q_TED⁻¹ = {} ± {} (observed order {order}; the bound, safety factor 2, is checked in the tests against a mesh of level 14). The order is that of the volumetric strain of the mode, a small residual of large, nearly cancelling strains; the thermal mesh alone converges to 1e-6 by its level 3 (tested).",
            float(b.ted.value, 6),
            float(b.ted.error, 2)
        )),
        Block::Heading("The shell is not a beam".into()),
        Block::Para(format!(
            "Zener's beam of the same thickness at the same frequency (ωτ₁ = {}, far above the Debye peak) has Q = {}; the shell loses {} of that. Only the volume change heats: the shell's coupled fraction of the strain energy, Γ = E∫e²/((1 − 2ν)²∫εᵀDε) (1 for the beam), split by the reflection through the mid-surface, is Γ = {} for the bending (odd) part and {} for the membrane (even) part, which can relax only along the meridian (adiabatic at kHz). The wineglass mode is {} % bending and {} % membrane by strain energy. In plate bending tr ε = (1 − 2ν)/(1 − ν) ζ (κ₁ + κ₂): only the mean-curvature change heats, and an isometric deformation of a sphere keeps its Gauss curvature, whose first-order change is (κ₁ + κ₂)/R; Rayleigh's wineglass mode bends nearly isometrically, as a saddle. Γ × Zener predicts {} of the beam's loss; the FE gives {}.",
            float(b.omega_tau1(), 4),
            float(1.0 / beam, 4),
            float(b.ted.value / beam, 3),
            float(ss.bending_coupling, 3),
            float(ss.membrane_coupling, 3),
            float(100.0 * ss.bending_share, 3),
            float(100.0 * ss.membrane_share, 3),
            float(ss.bending_coupling, 3),
            float(b.ted.value / beam, 3)
        )),
        Block::Para(format!(
            "Sweeping the conductivity over six decades (the figure, left) moves ωτ₁ = ωh²ρc_p/(π²k) through the Debye peak: on the sweep's grid (four points a decade) the shell's loss is largest at ωτ₁ = {}, Q⁻¹ = {} Δ, close to Γ times Zener's peak (0.494 Δ at ωτ₁ ≈ 1); at small ωτ₁ the membrane part relaxes too, along the meridian, and the shell exceeds Γ times the beam. The right panel shows where the heat is made along the meridian: half of Q_TED⁻¹ is made between the pole and θ = {}° (the middle of the meridian column where the cumulative share passes 1/2), half beyond it; {} % is made within √(Rh) = {} mm ({}°) of the rim, the edge zone where the free edge forces the mode away from isometric bending (the columns whose middle lies in it).",
            float(peak.0, 3),
            float(peak.1, 3),
            float(half, 3),
            float(100.0 * edge, 3),
            float(1e3 * (b.thickness * r.radius).sqrt(), 3),
            float(zone.to_degrees(), 3)
        )),
        Block::Figure,
    ];
    blocks.extend(anchor_blocks(&r)?);
    blocks.extend(film_blocks(&r, &th, &layer)?);
    blocks.extend(routes_blocks(&b, &coupled));
    blocks.extend(parasitic_blocks(&parasitic));
    blocks.extend(crate::q_temperature::blocks(&temperature, b.ted.value));
    blocks.extend([
        Block::Heading("What is not computed".into()),
        Block::List(vec![
            "the swaying-rocking cross-coupling of the mount, and the named mount materials' data as functions of temperature (taken at 293.15 K; the mount \"same\" is the resonator at T);".into(),
            "a bound on Q_TED of a stem without fillets (the section above); the parasitic modes' TED is a three-mesh estimate, not checked as a bound;".into(),
            "the temperature dependence of Poisson's ratio (Spinner 1962: 1/6 to 1/5 up to 1400 K, about −1e-5 /K in the TCF) and of the surface loss angle, and the stress of a mount of another material (the TCF assumes free expansion);".into(),
            "the film's mass and stiffness (O(t_f/h) on the mode), and the substrate's own thermoelastic temperature at the film's face.".into(),
        ]),
    ]);
    blocks.shrink_to_fit();
    Ok((blocks, fig))
}

/// The two routes to Q_TED side by side, their agreement, and the sharp stem.
fn routes_blocks(b: &Budget, c: &CoupledSequence) -> Vec<Block> {
    let diff = (c.ted.value - b.ted.value).abs();
    let allowed = c.ted.error + b.ted.error + c.expected_difference() * b.ted.value;
    let verdict = if diff <= allowed && b.ted.verdict.is_bound() && c.ted.verdict.is_bound() {
        "within"
    } else {
        "not within"
    };
    let fin = c.finest();
    let rows = b
        .levels
        .iter()
        .zip(&c.levels)
        .map(|(p, e)| {
            vec![
                p.level.to_string(),
                float(p.ted.inverse_q, 7),
                float(e.ted.inverse_q, 7),
                float(e.ted.inverse_q / p.ted.inverse_q - 1.0, 2),
                float(e.ted.adiabatic_shift, 2),
                e.ted.steps.to_string(),
            ]
        })
        .collect();
    vec![
        Block::Heading("Two routes: perturbation and the coupled eigenproblem".into()),
        Block::Para("The second route solves the coupled problem itself (`--ted-method eigen|both`): on the same meshes, the mechanical equations (K − ω²M)u − βΓᵀΘ = 0 and the heat equation (K_th + iωC)Θ = −iωβT₀Γu, with the coupling matrix Γ_ai = ∫N_a tr(B_i) r dr dz assembled between the two meshes. Eliminating Θ gives the nonlinear eigenproblem (K − ω²M + G(ω))u = 0, G(ω) = iωβ²T₀ΓᵀH(ω)⁻¹Γ, solved by residual inverse iteration (Neumaier 1985) from the isothermal mode, with H refactored at the complex eigenvalue until it no longer moves; Q = Re ω/(2 Im ω), the decay of the free vibration. The perturbation drops terms of relative order ε = β²T₀/(ρc_p(λ + 2μ)), the thermoelastic coupling constant (the adiabatic stiffening, of which the loss is the small out-of-phase part), not of order Q⁻¹: the two routes should differ by a few ε, linearly in ε (tested: α doubled quadruples the difference), far below the mesh error.".into()),
        Block::Table(
            vec![
                "level".into(),
                "Q⁻¹ perturbation".into(),
                "Q⁻¹ eigenproblem".into(),
                "relative difference".into(),
                "adiabatic shift".into(),
                "iterations".into(),
            ],
            rows,
        ),
        Block::Para(format!(
            "Each route has its own mesh sequence and checked estimate: the eigenproblem gives Q_TED⁻¹ = {} ± {} ({} meshes; on the finest f = {} + {} i Hz), the perturbation {} ± {}. They differ by {} of the value, {verdict} the two bounds plus 10ε (ε = {}).",
            float(c.ted.value, 6),
            float(c.ted.error, 2),
            c.levels.len(),
            float(fin.ted.omega.re / (2.0 * PI), 8),
            float(fin.ted.omega.im / (2.0 * PI), 3),
            float(b.ted.value, 6),
            float(b.ted.error, 2),
            float(diff / b.ted.value, 2),
            float(c.coupling_constant, 3)
        )),
        Block::Heading("A stem without fillets".into()),
        Block::Para("With a sharp stem (`--stem-radius`, no fillets) the TED sequence oscillates from about level 5 on and is printed as \"no bound\", with the scatter of its last four levels. The two re-entrant corners of 3π/2 carry Williams' singular field ρ^0.5445, strains ~ ρ^−0.46; at ωτ₁ ≫ 1 the loss is made in the thermal layers √(2χ/ω) along the faces, which end at the corner, so part of the loss sits where the FE field is least accurate. The corner's error depends on how the algebraically graded corner elements (the first shrinking as m⁻³ through 100 µm … 1 µm over the levels) compare with the thermal layer and is not a power of h; added to the regular error C h^p with its own sign, it makes the differences change sign, and the monotonicity check (which a Richardson bound needs) fails. The heat solve on a fixed mechanical mode converges monotonically; the oscillation is the mechanical mode's near the corner (the surface-layer share, purely mechanical, oscillates with it). Fillets remove the singularity: with 0.5 mm fillets the same sequence was observed to decrease monotonically, with a bound, at about half the sharp stem's loss (not computed for this page; `hrg fem --q-budget --stem-radius 0.003 --stem-inner-length 0.004 --stem-outer-length 0.004 [--inner-fillet-radius 0.0005 --outer-fillet-radius 0.0005]`).".into()),
    ]
}

/// The TED of the parasitic-mode table's modes.
fn parasitic_blocks(rows: &[ParasiticTed]) -> Vec<Block> {
    let q = |m: &ParasiticTed| m.inverse_q.map_or(0.0, |x| x.value);
    let working = rows
        .iter()
        .find(|m| m.harmonic == 2 && m.index == 1)
        .map_or(0.0, q);
    let higher = rows
        .iter()
        .filter(|m| m.frequency_hz > 10_000.0)
        .all(|m| q(m) < working);
    let tail = if higher {
        "so each of them has a higher Q_TED than the wineglass mode"
    } else {
        "yet not all of them have a higher Q_TED than the wineglass mode"
    };
    let table = rows
        .iter()
        .map(|m| {
            let q = match m.inverse_q.and_then(|x| quality(x.value, x.error)) {
                Some((q, e)) => format!("{q:.3e} ± {e:.1e}"),
                None => "none (no volume change)".into(),
            };
            vec![
                m.harmonic.to_string(),
                m.index.to_string(),
                float(m.frequency_hz, 7),
                q,
                float(m.coupling, 3),
            ]
        })
        .collect();
    vec![
        Block::Heading("The other modes".into()),
        Block::Para(format!(
            "Every mode of the parasitic-mode table of `hrg fem` (the lowest elastic modes of harmonics 0 … n + 2) has its own Q_TED at its own frequency (`hrg fem --q-budget`: the list `parasitic` in the JSON): the perturbation route with harmonic j in the heat equation, on the table's three meshes, Richardson over them (an estimate, not checked as a bound). Γ is the coupled fraction of the strain energy, E∫e²/((1 − 2ν)²S): the modes above 10 kHz carry more volume change (Γ up to about 1) but lie further above the Debye peak, where the loss falls as 1/(ωτ₁), {tail} (mode 1 of harmonic 2)."
        )),
        Block::Table(
            vec![
                "harmonic".into(),
                "mode".into(),
                "f (Hz)".into(),
                "Q_TED".into(),
                "Γ".into(),
            ],
            table,
        ),
    ]
}
