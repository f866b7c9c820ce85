//! `hrg fem --mass-harmonic` (and `--thickness-harmonic`, `--youngs-modulus-harmonic`): the split and the axes of the imperfect resonator from coupled
//! Fourier harmonics (rendering only; the physics is in `hrg-fem-imperfect`).

use crate::error::{CliError, input_error};
use crate::options::values::{numbers, reduce_degrees};
use hrg_fem::Stem;
use hrg_fem::refinement::Extrapolated;
use hrg_fem_imperfect::analysis::{ImperfectAnalysis, Request, analyse};
use hrg_fem_imperfect::coupled::Region;
use hrg_fem_imperfect::mapped::MappedImperfections;
use hrg_fem_imperfect::tilt::RimTilt;
use hrg_model::Resonator;
use hrg_model::density::DensityHarmonic;
use hrg_model::point_mass::PointMass;
use schemars::JsonSchema;
use serde::Serialize;

/// The imperfections of `hrg fem`.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct ImperfectArgs {
    /// Density harmonic ε_k cos k(φ - φ_k) of the 3-D model, repeatable; allowed range an
    /// integer 0 <= K <= 1000, |AMP| < 1 keeping the density positive (no perturbation
    /// theory: every order in ε), any finite PHASE_DEG (reduced modulo 360); default phase 0
    #[arg(
        long = "mass-harmonic",
        value_name = "K,AMP[,PHASE_DEG]",
        allow_hyphen_values = true
    )]
    pub mass_harmonic: Vec<String>,
    /// Where the density harmonics act: shell (the bowl outside the stem radius) or solid
    /// (also the stem and the shell over it); default shell
    #[arg(long, value_name = "REGION", value_parser = ["shell", "solid"])]
    pub mass_harmonic_region: Option<String>,
    /// Point mass added (KG > 0) or removed (KG < 0) at (θ, φ) in degrees on the mid-surface
    /// of the 3-D model, exactly (a rank-3 update of the coupled mass), repeatable; allowed
    /// range KG != 0 with Σ|KG| <= 0.1 · shell mass, θ₀ <= THETA_DEG <= 90, any finite PHI_DEG
    /// (reduced modulo 360)
    #[arg(
        long = "point-mass",
        value_name = "KG,THETA_DEG,PHI_DEG",
        allow_hyphen_values = true
    )]
    pub point_mass: Vec<String>,
    /// Thickness harmonic of the 3-D model, repeatable: the outer surface at
    /// r = R + h/2 + h·η_k·sin^k θ·cos k(φ - ψ_k), the inner one unchanged, the mesh mapped
    /// onto it (every order in η); allowed range an integer 0 <= K <= 1000, the sum of |AMP|
    /// below 1 (positive thickness), any finite PHASE_DEG (reduced modulo 360); default phase 0
    #[arg(
        long = "thickness-harmonic",
        value_name = "K,AMP[,PHASE_DEG]",
        allow_hyphen_values = true
    )]
    pub thickness_harmonic: Vec<String>,
    /// Young's-modulus harmonic ε_k cos k(φ - φ_k) of the 3-D model, repeatable (a stiffness
    /// coupling, exact in φ); allowed range an integer 0 <= K <= 1000, |AMP| < 1 keeping the
    /// modulus positive, any finite PHASE_DEG; default phase 0
    #[arg(
        long = "youngs-modulus-harmonic",
        value_name = "K,AMP[,PHASE_DEG]",
        allow_hyphen_values = true
    )]
    pub youngs_modulus_harmonic: Vec<String>,
    /// Where the Young's-modulus harmonics act: shell or solid; default shell
    #[arg(long, value_name = "REGION", value_parser = ["shell", "solid"])]
    pub youngs_modulus_harmonic_region: Option<String>,
    /// Rim plane tilted by ALPHA degrees through the centre (turned about the axis at
    /// AZIMUTH_DEG + 90°: the rim lowest at AZIMUTH_DEG), the mesh mapped along the meridians
    /// onto the tilted body (every order in α; the stem and a pole cut stay); allowed range
    /// 0 <= ALPHA < (90° - θ_s)/4, θ_s the polar angle where the shell meets the stem or the
    /// cut (22.5° at a closed pole), any finite AZIMUTH_DEG (reduced modulo 360); default
    /// azimuth 0
    #[arg(
        long = "rim-tilt-deg",
        value_name = "ALPHA[,AZIMUTH_DEG]",
        allow_hyphen_values = true
    )]
    pub rim_tilt_deg: Option<String>,
}

const FORM: &str = "K,AMP[,PHASE_DEG]";
const POINT_MASS_FORM: &str = "KG,THETA_DEG,PHI_DEG";

/// The harmonics of option `option` (`K,AMP[,PHASE_DEG]`; validated by the analysis).
fn parse(option: &str, values: &[String]) -> Result<Vec<DensityHarmonic>, CliError> {
    let mut hs = Vec::new();
    for h in values {
        let v = numbers(option, h, 2, 3, FORM)?;
        let k = v[0];
        if !(k.is_finite() && k >= 0.0 && k.fract() == 0.0 && k <= 1000.0) {
            return Err(input_error(format!(
                "invalid {option} = {h}: allowed range is an integer harmonic index \
                 0 <= k <= 1000"
            )));
        }
        hs.push(DensityHarmonic {
            order: k as u32,
            amplitude: v[1],
            phase_deg: reduce_degrees(v.get(2).copied().unwrap_or(0.0)),
        });
    }
    Ok(hs)
}

fn region(name: Option<&str>) -> Region {
    match name {
        Some("solid") => Region::Solid,
        _ => Region::Shell,
    }
}

impl ImperfectArgs {
    /// The first imperfection option given, if any (for the options that refuse them).
    pub fn first_option(&self) -> Option<&'static str> {
        [
            ("--mass-harmonic", &self.mass_harmonic),
            ("--point-mass", &self.point_mass),
        ]
        .into_iter()
        .find(|(_, v)| !v.is_empty())
        .map(|(o, _)| o)
        .or(self.mapped_option())
    }

    /// The first option of a mapped mesh given (thickness, Young's modulus, rim tilt), if any
    /// (for the analyses that do not model a mapped mesh).
    pub fn mapped_option(&self) -> Option<&'static str> {
        [
            ("--thickness-harmonic", &self.thickness_harmonic),
            ("--youngs-modulus-harmonic", &self.youngs_modulus_harmonic),
        ]
        .into_iter()
        .find(|(_, v)| !v.is_empty())
        .map(|(o, _)| o)
        .or(self.rim_tilt_deg.as_ref().map(|_| "--rim-tilt-deg"))
    }

    /// `true` when an imperfection is given.
    pub fn is_given(&self) -> bool {
        self.first_option().is_some()
    }

    /// The point masses, validated as `hrg split` validates them (on the shell, Σ|KG| small).
    pub fn point_masses(&self, r: &Resonator) -> Result<Vec<PointMass>, CliError> {
        let mut out = Vec::new();
        for p in &self.point_mass {
            let v = numbers("--point-mass", p, 3, 3, POINT_MASS_FORM)?;
            let pm = PointMass {
                mass_kg: v[0],
                theta_deg: v[1],
                phi_deg: reduce_degrees(v[2]),
            };
            pm.validate(r.pole_angle_deg).map_err(CliError::from)?;
            out.push(pm);
        }
        hrg_model::point_mass::check_small(&out, r).map_err(CliError::from)?;
        Ok(out)
    }

    /// The tilted rim plane of `--rim-tilt-deg ALPHA[,AZIMUTH_DEG]` (its range validated by the
    /// analysis).
    fn rim_tilt(&self) -> Result<Option<RimTilt>, CliError> {
        let Some(text) = &self.rim_tilt_deg else {
            return Ok(None);
        };
        let v = numbers("--rim-tilt-deg", text, 1, 2, "ALPHA[,AZIMUTH_DEG]")?;
        Ok(Some(RimTilt {
            angle_deg: v[0],
            azimuth_deg: reduce_degrees(v.get(1).copied().unwrap_or(0.0)),
        }))
    }

    /// The density harmonics and the mapped imperfections (validated by the analysis), or
    /// `None` when none is given.
    fn harmonics(&self) -> Result<Option<(Vec<DensityHarmonic>, MappedImperfections)>, CliError> {
        for (region, list, option) in [
            (
                &self.mass_harmonic_region,
                &self.mass_harmonic,
                "--mass-harmonic",
            ),
            (
                &self.youngs_modulus_harmonic_region,
                &self.youngs_modulus_harmonic,
                "--youngs-modulus-harmonic",
            ),
        ] {
            if region.is_some() && list.is_empty() {
                return Err(input_error(format!(
                    "{option}-region needs at least one {option}"
                )));
            }
        }
        if self.first_option().is_none() {
            return Ok(None);
        }
        let mapped = MappedImperfections {
            thickness: parse("--thickness-harmonic", &self.thickness_harmonic)?,
            youngs_modulus: parse("--youngs-modulus-harmonic", &self.youngs_modulus_harmonic)?,
            youngs_region: Some(region(self.youngs_modulus_harmonic_region.as_deref())),
            shell_form: false,
            rim_tilt: self.rim_tilt()?,
        };
        Ok(Some((
            parse("--mass-harmonic", &self.mass_harmonic)?,
            mapped,
        )))
    }
}

/// One harmonic's share of a mode's strain energy.
#[derive(Serialize, JsonSchema)]
struct ContentDoc {
    harmonic: u32,
    energy_fraction: f64,
}

#[derive(Serialize, JsonSchema)]
struct HarmonicContentDoc {
    low: Vec<ContentDoc>,
    high: Vec<ContentDoc>,
}

/// The keys `hrg fem --json` gains with `--mass-harmonic`.
#[derive(Serialize, JsonSchema)]
pub struct ImperfectDoc {
    mass_harmonics: Vec<DensityHarmonic>,
    point_masses: Vec<PointMass>,
    mass_harmonic_region: String,
    /// `η_k, ψ_k` of the outer surface `R + h/2 + h η_k sin^k θ cos k(φ - ψ_k)`.
    thickness_harmonics: Vec<DensityHarmonic>,
    youngs_modulus_harmonics: Vec<DensityHarmonic>,
    youngs_modulus_harmonic_region: String,
    /// The rim plane's tilt `α` through the centre, degrees (`null`: not tilted).
    rim_tilt_deg: Option<f64>,
    /// The azimuth of the tilted rim's lowest point, degrees (`null`: not tilted).
    rim_tilt_azimuth_deg: Option<f64>,
    frequencies_hz: [f64; 2],
    frequencies_error_hz: [f64; 2],
    frequencies_truncation_error_hz: [f64; 2],
    /// `0` with zero errors when the pair is degenerate by symmetry (`split_symmetry_order`).
    frequency_split_hz: f64,
    frequency_split_error_hz: f64,
    frequency_split_truncation_error_hz: f64,
    /// The split computed on the finest mesh (for a pair degenerate by symmetry: the rounding).
    frequency_split_finest_mesh_hz: f64,
    /// The order `g` of the body's rotational symmetry (by `360°/g`; `0`: axisymmetric) when
    /// `g` does not divide `2n`: the pair is then degenerate on every mesh and harmonic set,
    /// and the computed split was at the rounding level on every mesh; `null` otherwise.
    split_symmetry_order: Option<u32>,
    /// `null` when the split is not resolved (see `low_frequency_axis_reason`).
    low_frequency_axis_deg: Option<f64>,
    low_frequency_axis_error_deg: Option<f64>,
    low_frequency_axis_truncation_error_deg: Option<f64>,
    /// Why there is no axis, when there is none.
    #[serde(skip_serializing_if = "Option::is_none")]
    low_frequency_axis_reason: Option<String>,
    /// `null` with a tilted rim (see `first_order_split_reason`).
    first_order_split_hz: Option<f64>,
    first_order_split_error_hz: Option<f64>,
    /// Why there is no first-order split, when there is none.
    #[serde(skip_serializing_if = "Option::is_none")]
    first_order_split_reason: Option<String>,
    /// `true` when the mesh errors of the frequencies, the split and the axis (where there is
    /// one) are bounds.
    split_mesh_error_is_bound: bool,
    /// `true` when the truncation estimate is a bound (geometric convergence observed).
    truncation_error_is_bound: bool,
    /// The harmonics of the coupled system.
    coupled_harmonics: Vec<u32>,
    harmonic_content: HarmonicContentDoc,
    split_converged: bool,
    split_meshes: usize,
}

/// The imperfect resonator's analysis, when an imperfection is given.
pub struct Imperfect {
    a: ImperfectAnalysis,
}

/// The request of the options (`None` without any imperfection option),
/// validated: a bad option fails here, before any analysis runs.
pub fn request(
    args: &ImperfectArgs,
    r: &Resonator,
    tolerance: f64,
) -> Result<Option<Request>, CliError> {
    let point_masses = args.point_masses(r)?;
    let Some((harmonics, mapped)) = args.harmonics()? else {
        return Ok(None);
    };
    let req = Request {
        n: r.mode,
        harmonics,
        region: region(args.mass_harmonic_region.as_deref()),
        tolerance,
        point_masses,
        mapped,
    };
    hrg_fem_imperfect::analysis::validate(&req).map_err(crate::fem::fem_error)?;
    Ok(Some(req))
}

/// Checks the request's tilted rim against the body (`--rim-tilt-deg` below `(90° - θ_s)/4`,
/// [`hrg_fem_imperfect::mapped::validate_shape`]) before any analysis runs.
pub fn check_shape(req: &Request, r: &Resonator, st: &Stem) -> Result<(), CliError> {
    let shape = hrg_fem::analysis::shape(r, st);
    hrg_fem_imperfect::mapped::validate_shape(&req.mapped, &shape).map_err(crate::fem::fem_error)
}

/// Runs the analysis of the pair of a request of [`request`].
pub fn run(req: &Request, r: &Resonator, st: &Stem) -> Result<Imperfect, CliError> {
    let shape = hrg_fem::analysis::shape(r, st);
    let mat = hrg_fem::analysis::material(r);
    let a = analyse(&shape, &mat, req).map_err(crate::fem::fem_error)?;
    Ok(Imperfect { a })
}

/// The largest shares of a mode's energy (at most [`SHARES_SHOWN`], those `>= 1e-12`), in the
/// order of `m`, and how many smaller ones are left out (with the largest of them).
fn energy_shares(c: &[(u32, f64)]) -> String {
    let mut big: Vec<(u32, f64)> = c.iter().copied().filter(|(_, e)| *e >= 1e-12).collect();
    big.sort_by(|a, b| b.1.total_cmp(&a.1));
    let rest = big.split_off(big.len().min(SHARES_SHOWN));
    big.sort_by_key(|x| x.0);
    let mut parts: Vec<String> = big.iter().map(|(m, e)| format!("m={m}: {e:.3e}")).collect();
    if let Some(largest) = rest.first() {
        parts.push(format!("{} more ≤ {:.1e}", rest.len(), largest.1));
    }
    parts.join(", ")
}

/// The most harmonics a line of energy shares names.
const SHARES_SHOWN: usize = 3;

/// The harmonic set in words: `0…M` when it is every harmonic up to `M`, else the list.
fn harmonic_list(set: &[u32]) -> String {
    let contiguous = set.len() > 3 && set.iter().enumerate().all(|(i, &m)| m == i as u32);
    if contiguous {
        format!("m = 0…{}", set.len() - 1)
    } else {
        format!("{set:?}")
    }
}

/// The symmetry that keeps the pair of mode `n` degenerate, in words
/// ([`hrg_fem_imperfect::analysis::symmetry_order`]).
fn symmetry(g: u32, n: u32) -> String {
    if g == 0 {
        return "the body is axisymmetric".into();
    }
    format!(
        "{g}-fold symmetry, by {}°, and {g} does not divide 2n = {}",
        hrg_derivations::render::input(360.0 / g as f64),
        2 * n
    )
}

fn region_name(r: Region) -> &'static str {
    match r {
        Region::Shell => "shell",
        Region::Solid => "solid",
    }
}

fn content(c: &[(u32, f64)]) -> Vec<ContentDoc> {
    c.iter()
        .map(|&(harmonic, energy_fraction)| ContentDoc {
            harmonic,
            energy_fraction,
        })
        .collect()
}

/// Why a tilted rim has no first-order split.
const NO_FIRST_ORDER: &str = "a tilted rim (harmonic 1) splits the pair at order α^(2n), \
     through the coupling with the harmonics n ± 1, n ± 2, …; the first-order form on the pair \
     alone is not that order (on a free hemisphere, a turned perfect one, it is not zero)";

impl Imperfect {
    /// The first-order split, `None` with a tilted rim ([`NO_FIRST_ORDER`]).
    fn first_order(&self) -> Option<Extrapolated> {
        self.a
            .request
            .mapped
            .rim_tilt
            .is_none()
            .then_some(self.a.first_order_split_hz)
    }

    /// The request analysed (the density harmonics, their region, `n`, the tolerance).
    pub fn request(&self) -> &Request {
        &self.a.request
    }

    /// `None` when the pair's split exceeds its mesh and truncation errors together (then the
    /// low mode's axis exists); otherwise why the pair has no axis: a split within its errors
    /// is not distinguishable from a degenerate pair, whose every direction is a mode.
    fn unresolved(&self) -> Option<String> {
        let a = &self.a;
        if let Some(g) = a.symmetry_order {
            return Some(format!(
                "no axis: the pair is degenerate by symmetry ({}); every direction is a mode",
                symmetry(g, a.request.n)
            ));
        }
        let error = a.split_hz.error + a.truncation.error.split_hz;
        if a.split_hz.value.abs() > error {
            return None;
        }
        Some(format!(
            "no axis: the split {:.1e} Hz is within its errors ({:.1e} Hz, mesh and truncation); the pair is degenerate to that accuracy",
            a.split_hz.value, error
        ))
    }

    /// The JSON keys.
    pub fn doc(&self) -> ImperfectDoc {
        let a = &self.a;
        let t = &a.truncation.error;
        let fin = a.finest();
        let reason = self.unresolved();
        let first = self.first_order();
        let axis = |x: f64| reason.is_none().then_some(x);
        ImperfectDoc {
            mass_harmonics: a.request.harmonics.clone(),
            point_masses: a.request.point_masses.clone(),
            mass_harmonic_region: region_name(a.request.region).into(),
            thickness_harmonics: a.request.mapped.thickness.clone(),
            youngs_modulus_harmonics: a.request.mapped.youngs_modulus.clone(),
            youngs_modulus_harmonic_region: region_name(
                a.request.mapped.youngs_region.unwrap_or(Region::Shell),
            )
            .into(),
            rim_tilt_deg: a.request.mapped.rim_tilt.map(|t| t.angle_deg),
            rim_tilt_azimuth_deg: a.request.mapped.rim_tilt.map(|t| t.azimuth_deg),
            frequencies_hz: a.frequencies_hz.map(|x| x.value),
            frequencies_error_hz: a.frequencies_hz.map(|x| x.error),
            frequencies_truncation_error_hz: t.frequencies_hz,
            frequency_split_hz: a.split_hz.value,
            frequency_split_error_hz: a.split_hz.error,
            frequency_split_truncation_error_hz: t.split_hz,
            frequency_split_finest_mesh_hz: a.split_hz.finest,
            split_symmetry_order: a.symmetry_order,
            low_frequency_axis_deg: axis(a.low_axis_deg.value),
            low_frequency_axis_error_deg: axis(a.low_axis_deg.error),
            low_frequency_axis_truncation_error_deg: axis(t.low_axis_deg),
            low_frequency_axis_reason: reason.clone(),
            first_order_split_hz: first.map(|x| x.value),
            first_order_split_error_hz: first.map(|x| x.error),
            first_order_split_reason: first.is_none().then(|| NO_FIRST_ORDER.to_string()),
            // the axis's bound counts only where there is an axis
            split_mesh_error_is_bound: [a.frequencies_hz[0], a.frequencies_hz[1], a.split_hz]
                .iter()
                .chain(reason.is_none().then_some(&a.low_axis_deg))
                .all(|x| x.verdict.is_bound()),
            truncation_error_is_bound: a.truncation.is_bound,
            coupled_harmonics: a.truncation.harmonics.clone(),
            harmonic_content: HarmonicContentDoc {
                low: content(&fin.content[0]),
                high: content(&fin.content[1]),
            },
            split_converged: a.converged,
            split_meshes: a.meshes.len(),
        }
    }

    /// The text lines.
    pub fn text(&self) -> String {
        let a = &self.a;
        let t = &a.truncation;
        let n = a.request.n;
        let trunc = |e: f64, unit: &str| {
            let kind = if t.is_bound { "bound" } else { "estimate" };
            format!("truncation {kind} {e:.1e}{unit}")
        };
        let line = |label: &str, x: &Extrapolated, unit: &str, e: f64| {
            let u = if unit.is_empty() {
                String::new()
            } else {
                format!(" {unit}")
            };
            format!(
                "  {label:<27}{}\n",
                crate::fem::with_error(x, unit, &format!("mesh; {}", trunc(e, &u)))
            )
        };
        let list = |hs: &[DensityHarmonic], sym: &str| {
            hs.iter()
                .map(|h| format!("{sym}_{} = {} at {}°", h.order, h.amplitude, h.phase_deg))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let on = |r: Region| match r {
            Region::Shell => "on the shell",
            Region::Solid => "on the whole solid",
        };
        let m = &a.request.mapped;
        let mut s = format!(
            "Imperfect resonator, coupled harmonics {}\n",
            harmonic_list(&t.harmonics)
        );
        if !a.request.harmonics.is_empty() {
            s += &format!(
                "  {:<27}{} {}\n",
                "density harmonics",
                list(&a.request.harmonics, "ε"),
                on(a.request.region)
            );
        }
        if !m.thickness.is_empty() {
            s += &format!(
                "  {:<27}{} (outer surface, × sin^k θ)\n",
                "thickness harmonics",
                list(&m.thickness, "η")
            );
        }
        if !m.youngs_modulus.is_empty() {
            s += &format!(
                "  {:<27}{} {}\n",
                "Young's-modulus harmonics",
                list(&m.youngs_modulus, "ε"),
                on(m.youngs_region.unwrap_or(Region::Shell))
            );
        }
        if let Some(tilt) = &m.rim_tilt {
            let input = hrg_derivations::render::input;
            s += &format!(
                "  {:<27}α = {}° through the centre, lowest at φ = {}° (mesh mapped along the meridians)\n",
                "rim plane tilt",
                input(tilt.angle_deg),
                input(tilt.azimuth_deg)
            );
        }
        for p in &a.request.point_masses {
            let input = hrg_derivations::render::input;
            s += &format!(
                "  {:<27}{} kg at θ = {}°, φ = {}°\n",
                "point mass",
                input(p.mass_kg),
                input(p.theta_deg),
                input(p.phi_deg)
            );
        }
        s += &line(
            "low frequency",
            &a.frequencies_hz[0],
            "Hz",
            t.error.frequencies_hz[0],
        );
        s += &line(
            "high frequency",
            &a.frequencies_hz[1],
            "Hz",
            t.error.frequencies_hz[1],
        );
        match a.symmetry_order {
            None => s += &line("frequency split Δf", &a.split_hz, "Hz", t.error.split_hz),
            Some(g) => {
                s += &format!(
                    "  {:<27}0 Hz exactly  ({}; computed {:.1e} Hz: rounding)\n",
                    "frequency split Δf",
                    symmetry(g, n),
                    a.split_hz.finest
                )
            }
        }
        let axis_label = format!("low mode's axis [0, {}°)", 180 / n);
        match self.unresolved() {
            None => s += &line(&axis_label, &a.low_axis_deg, "°", t.error.low_axis_deg),
            Some(_) if a.symmetry_order.is_some() => {
                s += &format!("  {axis_label:<27}none (degenerate by symmetry)\n")
            }
            Some(_) => {
                s += &format!(
                    "  {axis_label:<27}none (split {:.1e} Hz within its errors {:.1e} Hz)\n",
                    a.split_hz.value,
                    a.split_hz.error + t.error.split_hz
                )
            }
        }
        s += &format!(
            "  {:<27}{}\n",
            "first-order split",
            self.first_order()
                .map_or(format!("none: {NO_FIRST_ORDER}"), |x| {
                    crate::fem::with_error(&x, "Hz", "perturbation, mesh")
                })
        );
        let fin = a.finest();
        for (name, c) in [("low", &fin.content[0]), ("high", &fin.content[1])] {
            s += &format!(
                "  {:<27}{}\n",
                format!("energy by harmonic, {name}"),
                energy_shares(c)
            );
        }
        if !a.converged {
            s += &format!(
                "  split mesh sequence        tolerance NOT reached in {} meshes\n",
                a.meshes.len()
            );
        }
        s
    }
}
