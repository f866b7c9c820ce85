//! `hrg trim --model fem`: removals planned from the 3-D coupled-harmonic model (rendering
//! only; the physics is in `hrg_fem_imperfect::trim` and `hrg_fem_imperfect::equivalent`).
//!
//! The imperfection is analysed as `hrg fem` analyses it (the mesh sequence and the harmonic
//! truncation, [`FEM_TOLERANCE`]); the plan is made on its finest mesh and on the harmonic set
//! of the truncation with the first-order removals (point masses couple every harmonic), and
//! what is printed after trimming is the coupled solve with the planned removals on that
//! discretisation, recomputed. The removals, given to `hrg fem` as negative `--point-mass`
//! (with the same stem options), are the round trip. The body is the resonator's shell with
//! the stem of `hrg fem`'s options and the resonator file's stem keys (without a stem: the
//! shell, clamped at a cut `θ₀ > 0` or closed); the sites lie on the shell's mid-surface
//! outside the stem and its fillets ([`hrg_fem_imperfect::trim::check_sites`]).
//!
//! A measurement (`--measured-split-hz` with `--measured-axis-deg`, or `--identified`) is
//! replaced by its equivalent `2n`-th density harmonic in the 3-D model with the stem
//! ([`hrg_fem_imperfect::equivalent`]: the secant on the coupled split from the first-order
//! estimate), whose residual against the measurement is printed, and planned as that
//! `--mass-harmonic`. With `--identified` the identified standard errors are propagated to the
//! residual split to first order ([`FEM_PROPAGATION`]), and the first order is checked by the
//! coupled solve of the trimmed body with each error at one standard error.

use crate::error::{CliError, input_error};
use crate::identify::Identified;
use crate::options::ImperfectionArgs;
use crate::trim::{IdentifiedAccount, TrimArgs};
use hrg_balancing::identify::Measurement;
use hrg_balancing::uncertainty::ResidualSplit;
use hrg_derivations::render::{grid, num};
use hrg_fem::Stem;
use hrg_fem::mesh::Shape;
use hrg_fem::{FemError, Material};
use hrg_fem_imperfect::analysis::{
    ImperfectAnalysis, Request, TRUNCATION_LEVEL, analyse, truncate,
};
use hrg_fem_imperfect::coupled::Region;
use hrg_fem_imperfect::equivalent::{Equivalent, Measured, equivalent, error_response};
use hrg_fem_imperfect::pair::PairSolution;
use hrg_fem_imperfect::trim::{
    FemPlan, TrimSite, check_sites, first_order_plan, influence, plan, split_vector,
};
use hrg_model::Resonator;
use hrg_model::density::DensityHarmonic;
use hrg_model::point_mass::PointMass;
use hrg_model::resonator::StemKeys;
use schemars::JsonSchema;
use serde::Serialize;

/// The relative tolerance of the 3-D analysis before trimming.
pub const FEM_TOLERANCE: f64 = 1e-4;

/// A split is cancelled when the recomputed one is at most this fraction of the one before.
pub const FEM_CANCELLED_BELOW: f64 = 1e-6;

/// The propagation of the identified errors in the 3-D path, as the JSON states it.
pub const FEM_PROPAGATION: &str = "first order (the delta method) in the split vector z = \
    split e^{i 2n axis} of the 3-D model: the errors move the measured z by delta z = \
    e^{i 2n axis} (delta_split + i 2n split delta_axis), the planned removals are kept, and z of \
    the trimmed body moves by the same delta z to first order (the removals change dz/d(eps) by \
    their share of the modal mass, neglected); so from_split_error_hz = sigma_split, \
    from_axis_error_hz = 2n split sigma_axis (rad), standard_error_hz their root sum of squares \
    (the two parts are orthogonal: whatever the correlation), bound_hz = predicted_hz + 3 \
    standard_error_hz (at least 0.9973 for Gaussian errors); coupled_check_hz: the split of \
    the trimmed body recomputed by the coupled solve with the equivalent harmonic moved by each \
    error alone at one standard error";

/// One removal in the JSON.
#[derive(Serialize, JsonSchema)]
pub struct FemRemovalJson {
    site: usize,
    theta_deg: f64,
    phi_deg: f64,
    mass_kg: f64,
    first_order_mass_kg: f64,
}

/// The equivalent harmonic of a measurement in the JSON.
#[derive(Serialize, JsonSchema)]
pub struct FemMeasuredJson {
    split_hz: f64,
    low_axis_deg: f64,
    /// The `2n`-th density harmonic whose coupled solve reproduces them (planned as given).
    equivalent_harmonic: DensityHarmonic,
    /// `Delta f / |c f_0|`, the first-order estimate the secant starts from.
    first_order_amplitude: f64,
    /// The amplitude of each analysis of the secant.
    amplitudes: Vec<f64>,
    /// The split of `hrg fem` with the equivalent harmonic minus the measured one, Hz.
    split_residual_hz: f64,
    /// Its low axis minus the measured one, degrees.
    axis_residual_deg: f64,
}

/// `--identified` in the JSON.
#[derive(Serialize, JsonSchema)]
pub struct FemIdentifiedJson {
    file: String,
    split_hz: f64,
    split_standard_error_hz: f64,
    low_axis_deg: f64,
    low_axis_standard_error_deg: f64,
    record_frequency_hz: f64,
    model_frequency_hz: f64,
    residual_split: ResidualSplit,
    /// The split of the trimmed body with the split's error, then the axis' error, at one
    /// standard error (coupled solve), Hz.
    coupled_check_hz: [f64; 2],
    propagation: &'static str,
}

/// `hrg trim --model fem --json`.
#[derive(Serialize, JsonSchema)]
pub struct FemTrimJson {
    mode: u32,
    model: &'static str,
    stem: StemKeys,
    mass_harmonics: Vec<DensityHarmonic>,
    point_masses: Vec<PointMass>,
    /// Set when the imperfection is a measurement (its equivalent harmonic).
    #[serde(skip_serializing_if = "Option::is_none")]
    measured: Option<FemMeasuredJson>,
    /// Set with `--identified`.
    #[serde(skip_serializing_if = "Option::is_none")]
    identified: Option<FemIdentifiedJson>,
    sites: usize,
    /// The smallest θ of a site (outside the stem and its fillets), degrees.
    site_theta_min_deg: f64,
    max_removal_kg: f64,
    removals: Vec<FemRemovalJson>,
    total_removed_kg: f64,
    /// The split of `hrg fem` before trimming (mesh sequence), with its mesh error.
    split_before_hz: f64,
    split_before_error_hz: f64,
    /// Before and after on the planning discretisation (the after recomputed with the removals).
    planning_split_before_hz: f64,
    split_after_hz: f64,
    split_left_fraction: f64,
    split_cancelled: bool,
    cancellation_tolerance: f64,
    low_frequency_axis_before_deg: Option<f64>,
    low_frequency_axis_after_deg: Option<f64>,
    /// Why `low_frequency_axis_after_deg` is `null`.
    low_frequency_axis_after_reason: Option<String>,
    planning_mesh_level: usize,
    coupled_harmonics: Vec<u32>,
    /// `|z|` after each coupled solve (before, first order, Newton steps), Hz.
    newton_residuals_hz: Vec<f64>,
    /// The removals as `hrg fem` options.
    fem_point_mass_options: Vec<String>,
}

/// The options `hrg trim --model fem` does not use.
fn refuse_unused(imp: &ImperfectionArgs, t: &TrimArgs) -> Result<(), CliError> {
    let unused = [
        ("--harmonics", t.harmonics.is_some()),
        ("--iterate", t.iterate.is_some()),
        ("--measurement-noise-hz", t.measurement_noise_hz.is_some()),
        ("--removal-error", t.removal_error.is_some()),
        ("--seed", t.seed.is_some()),
        ("--samples", t.samples.is_some()),
        ("--target-split-hz", t.target_split_hz.is_some()),
        ("--max-amplitude", t.max_amplitude.is_some()),
        ("--steps", t.steps),
        ("--rate", imp.rate.is_some()),
    ];
    if let Some((name, _)) = unused.iter().find(|u| u.1) {
        return Err(input_error(format!(
            "invalid {name} with --model fem: the 3-D plan takes --mass-harmonic/--point-mass \
             or a measurement, the stem, the sites, --max-removal and --json (use --model \
             inextensional)"
        )));
    }
    Ok(())
}

/// The body of the plan, its sites (checked) and their bound.
struct Body {
    shape: Shape,
    mat: Material,
    sites: Vec<TrimSite>,
    max_kg: f64,
}

/// The sites checked as for the shell model's plan (count, reach, bound), then on the 3-D
/// body's shell outside the stem; a site out of range blames `--sites-file` when they came
/// from one.
fn body(r: &Resonator, stem: &Stem, t: &TrimArgs) -> Result<Body, CliError> {
    hrg_fem::analysis::validate(r, stem, FEM_TOLERANCE).map_err(CliError::from)?;
    let sites = crate::trim::fem_sites(t, r)?;
    let req = hrg_balancing::plan::PlanRequest {
        sites: sites.clone(),
        max_removal_kg: t.max_removal,
        harmonics: vec![],
    };
    let max_kg = hrg_balancing::plan::validate(r, &req).map_err(CliError::from)?;
    let sites: Vec<TrimSite> = sites
        .iter()
        .map(|s| TrimSite {
            theta_deg: s.theta_deg,
            phi_deg: s.phi_deg,
        })
        .collect();
    let shape = hrg_fem::analysis::shape(r, stem);
    check_sites(&shape, &sites).map_err(|e| match (e, &t.sites_file) {
        (FemError::Model(hrg_model::ModelError::Parameter { value, allowed, .. }), Some(p)) => {
            CliError::from(hrg_model::ModelError::Parameter {
                field: "sites_file".into(),
                value: format!("{}: θ = {value}", p.display()),
                allowed,
            })
        }
        (e, _) => crate::fem::fem_error(e),
    })?;
    Ok(Body {
        shape,
        mat: hrg_fem::analysis::material(r),
        sites,
        max_kg,
    })
}

/// The imperfection of the plan: the options', or the equivalent harmonic of a measurement.
struct Start {
    analysis: ImperfectAnalysis,
    equivalent: Option<(Measurement, Equivalent)>,
    identified: Option<Identified>,
}

fn start(
    r: &Resonator,
    b: &Body,
    imp_args: &ImperfectionArgs,
    t: &TrimArgs,
) -> Result<Start, CliError> {
    let imp = imp_args.resolve(r)?;
    let (measured, identified) = crate::trim::measured_input(r, t, &imp)?;
    let fe = crate::fem::fem_error;
    let base = Request {
        n: r.mode,
        harmonics: imp.harmonics.clone(),
        region: Region::Shell,
        tolerance: FEM_TOLERANCE,
        point_masses: imp.point_masses.clone(),
        mapped: Default::default(),
    };
    match measured {
        Some(m) => {
            let e = equivalent(
                &b.shape,
                &b.mat,
                &base,
                &Measured {
                    split_hz: m.split_hz,
                    low_axis_deg: m.low_axis_deg,
                },
            )
            .map_err(fe)?;
            Ok(Start {
                analysis: e.analysis.clone(),
                equivalent: Some((m, e)),
                identified,
            })
        }
        None if imp.harmonics.is_empty() && imp.point_masses.is_empty() => Err(input_error(
            "--model fem needs the imperfection: --mass-harmonic or --point-mass, or a \
             measurement (--measured-split-hz with --measured-axis-deg, or --identified)"
                .into(),
        )),
        None => Ok(Start {
            analysis: analyse(&b.shape, &b.mat, &base).map_err(fe)?,
            equivalent: None,
            identified: None,
        }),
    }
}

/// Runs `hrg trim --model fem` on the resonator `r` with the stem `stem`.
pub fn trim(
    r: &Resonator,
    stem: &Stem,
    imp_args: &ImperfectionArgs,
    t: &TrimArgs,
) -> Result<String, CliError> {
    refuse_unused(imp_args, t)?;
    let b = body(r, stem, t)?;
    let st = start(r, &b, imp_args, t)?;
    let a = &st.analysis;
    let fem_req = a.request.clone();
    let (shape, mat, sites, max_kg) = (&b.shape, &b.mat, &b.sites, b.max_kg);
    let fe = crate::fem::fem_error;
    let level = a.meshes.last().expect("a mesh").0;
    let sigma = -0.5 * hrg_fem::solution::reference_omega2(shape, mat);
    // the harmonic set: the truncation with the first-order removals (they couple every m)
    let g = influence(shape, mat, &fem_req, sites, level, sigma).map_err(fe)?;
    let z0 = split_vector(a.finest());
    let none = || {
        input_error(format!(
            "no removals within --max-removal = {max_kg:e} kg at these sites cancel the split; \
             a larger --max-removal or more sites"
        ))
    };
    let first = first_order_plan(z0, &g, r.mode, sites, max_kg).ok_or_else(none)?;
    let mut with = fem_req.clone();
    with.point_masses
        .extend(first.iter().map(|&(i, mu)| PointMass {
            mass_kg: -mu,
            theta_deg: sites[i].theta_deg,
            phi_deg: sites[i].phi_deg,
        }));
    let set = truncate(shape, mat, &with, TRUNCATION_LEVEL)
        .map_err(fe)?
        .harmonics;
    let p = plan(shape, mat, &fem_req, sites, max_kg, &set, level, sigma)
        .map_err(fe)?
        .ok_or_else(none)?;
    let account = match (&st.identified, &st.equivalent) {
        (Some(id), Some((m, _))) => Some(identified_account(&b, id, m, a, &p, &set, level)?),
        _ => None,
    };
    if let Some(w) = account
        .as_ref()
        .and_then(|x| crate::trim::frequency_warning(&x.0))
    {
        eprintln!("{w}");
    }
    let view = View {
        r,
        stem,
        imp: &fem_req,
        equivalent: st.equivalent.as_ref(),
        account: account.as_ref(),
        sites: sites.len(),
        site_min_deg: hrg_fem_imperfect::trim::shell_start_deg(shape),
        max_kg,
        before: (a.split_hz.value, a.split_hz.error),
        plan: &p,
        level,
        set: &set,
    };
    if t.json {
        crate::json_document::json_text(&view.json())
    } else {
        Ok(view.text())
    }
}

/// The identified errors propagated to the residual split (first order, [`FEM_PROPAGATION`])
/// and the coupled check of each error alone.
fn identified_account<'a>(
    b: &Body,
    id: &'a Identified,
    m: &Measurement,
    a: &ImperfectAnalysis,
    p: &FemPlan,
    set: &[u32],
    level: usize,
) -> Result<(IdentifiedAccount<'a>, [f64; 2]), CliError> {
    let (sf, sa) = (id.split_hz.standard_error, id.low_axis_deg.standard_error);
    for (field, v) in [
        ("split_standard_error_hz", sf),
        ("axis_standard_error_deg", sa),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(CliError::from(hrg_model::ModelError::Parameter {
                field: field.into(),
                value: hrg_model::resonator::show(v),
                allowed: "a finite standard error >= 0".into(),
            }));
        }
    }
    let from_split = sf;
    let from_axis = 2.0 * a.request.n as f64 * m.split_hz * sa.to_radians();
    let removals: Vec<PointMass> = p.removals.iter().map(|x| x.point_mass()).collect();
    let check = error_response(
        &b.shape,
        &b.mat,
        &a.request,
        &removals,
        m.split_hz,
        [sf, sa],
        set,
        level,
    )
    .map_err(crate::fem::fem_error)?;
    let [fl, fh] = a.frequencies_hz.map(|x| x.value);
    Ok((
        IdentifiedAccount {
            id,
            residual: ResidualSplit::new(p.after.split_hz, from_split, from_axis),
            record_frequency_hz: id.lynch[0] / (2.0 * std::f64::consts::PI),
            model_frequency_hz: (0.5 * (fl * fl + fh * fh)).sqrt(),
        },
        check,
    ))
}

struct View<'a> {
    r: &'a Resonator,
    stem: &'a Stem,
    imp: &'a Request,
    equivalent: Option<&'a (Measurement, Equivalent)>,
    account: Option<&'a (IdentifiedAccount<'a>, [f64; 2])>,
    sites: usize,
    site_min_deg: f64,
    max_kg: f64,
    before: (f64, f64),
    plan: &'a FemPlan,
    level: usize,
    set: &'a [u32],
}

/// The low axis, or why there is none: a split at the rounding of the frequencies (`1e-12`
/// of them) has no axis.
fn axis(p: &PairSolution) -> Result<f64, String> {
    if p.split_hz.abs() > 1e-12 * p.frequencies_hz[1] {
        Ok(p.low_axis_deg)
    } else {
        Err(format!(
            "no axis: the split {:.1e} Hz is at the rounding of the frequencies (1e-12 of them)",
            p.split_hz
        ))
    }
}

impl View<'_> {
    /// The stem and the measurement's equivalent harmonic, when there are.
    fn body_lines(&self) -> String {
        let st = self.stem;
        let input = hrg_derivations::render::input;
        let mut s = String::new();
        if st.is_present() {
            s += &format!(
                "  stem                         r_s = {} m, {} m inside, {} m outside, fillets {} \
                 m, {} m (sites at θ > {}°)\n",
                input(st.radius),
                input(st.inner_length),
                input(st.outer_length),
                input(st.inner_fillet_radius),
                input(st.outer_fillet_radius),
                grid(self.site_min_deg)
            );
        }
        if let Some((m, e)) = self.equivalent {
            let h = &e.harmonic;
            s += &format!(
                "  measured                     Δf = {} Hz, low axis {}°\n",
                num(m.split_hz),
                grid(m.low_axis_deg)
            );
            s += &format!(
                "  equivalent harmonic          ε_{} = {} at {}° (first order {}; {} analyses)\n",
                h.order,
                num(h.amplitude),
                grid(h.phase_deg),
                num(e.first_order_amplitude),
                e.amplitudes.len()
            );
            s += &format!(
                "  its residual (hrg fem)       {:.1e} Hz in the split, {:.1e}° in the axis\n",
                e.split_residual_hz, e.axis_residual_deg
            );
        }
        s
    }

    fn cancelled(&self) -> bool {
        self.plan.left_fraction() <= FEM_CANCELLED_BELOW
    }

    fn options(&self) -> Vec<String> {
        self.plan
            .removals
            .iter()
            .map(|x| {
                let pm = x.point_mass();
                format!(
                    "--point-mass {:e},{},{}",
                    pm.mass_kg, pm.theta_deg, pm.phi_deg
                )
            })
            .collect()
    }

    fn measured_json(&self) -> Option<FemMeasuredJson> {
        self.equivalent.map(|(m, e)| FemMeasuredJson {
            split_hz: m.split_hz,
            low_axis_deg: m.low_axis_deg,
            equivalent_harmonic: e.harmonic,
            first_order_amplitude: e.first_order_amplitude,
            amplitudes: e.amplitudes.clone(),
            split_residual_hz: e.split_residual_hz,
            axis_residual_deg: e.axis_residual_deg,
        })
    }

    fn identified_json(&self) -> Option<FemIdentifiedJson> {
        self.account.map(|(a, check)| FemIdentifiedJson {
            file: a.id.file.clone(),
            split_hz: a.id.split_hz.value,
            split_standard_error_hz: a.id.split_hz.standard_error,
            low_axis_deg: a.id.low_axis_deg.value,
            low_axis_standard_error_deg: a.id.low_axis_deg.standard_error,
            record_frequency_hz: a.record_frequency_hz,
            model_frequency_hz: a.model_frequency_hz,
            residual_split: a.residual,
            coupled_check_hz: *check,
            propagation: FEM_PROPAGATION,
        })
    }

    fn json(&self) -> FemTrimJson {
        let p = self.plan;
        let st = self.stem;
        FemTrimJson {
            mode: self.r.mode,
            model: "fem",
            stem: crate::fem::stem_keys(st),
            mass_harmonics: self.imp.harmonics.clone(),
            point_masses: self.imp.point_masses.clone(),
            measured: self.measured_json(),
            identified: self.identified_json(),
            site_theta_min_deg: self.site_min_deg,
            sites: self.sites,
            max_removal_kg: self.max_kg,
            removals: p
                .removals
                .iter()
                .map(|x| FemRemovalJson {
                    site: x.site,
                    theta_deg: x.at.theta_deg,
                    phi_deg: x.at.phi_deg,
                    mass_kg: x.mass_kg,
                    first_order_mass_kg: x.first_order_kg,
                })
                .collect(),
            total_removed_kg: p.removals.iter().map(|x| x.mass_kg).sum(),
            split_before_hz: self.before.0,
            split_before_error_hz: self.before.1,
            planning_split_before_hz: p.before.split_hz,
            split_after_hz: p.after.split_hz,
            split_left_fraction: p.left_fraction(),
            split_cancelled: self.cancelled(),
            cancellation_tolerance: FEM_CANCELLED_BELOW,
            low_frequency_axis_before_deg: axis(&p.before).ok(),
            low_frequency_axis_after_deg: axis(&p.after).ok(),
            low_frequency_axis_after_reason: axis(&p.after).err(),
            planning_mesh_level: self.level,
            coupled_harmonics: self.set.to_vec(),
            newton_residuals_hz: p.residuals_hz.clone(),
            fem_point_mass_options: self.options(),
        }
    }

    fn text(&self) -> String {
        let p = self.plan;
        let top = self.set.last().copied().unwrap_or(0);
        let mut s = format!(
            "Trimming plan from the 3-D model (coupled harmonics m = 0…{top}, mesh level {}), \
             mode n = {}\n",
            self.level, self.r.mode
        );
        s += &format!(
            "  sites                        {} (at most {} kg each)\n",
            self.sites,
            num(self.max_kg)
        );
        s += &self.body_lines();
        s += "  removals   site   θ (°)      φ (°)      mass (kg)      first order (kg)\n";
        for x in &p.removals {
            s += &format!(
                "  {:>14}   {:<9}  {:<9}  {:<13}  {}\n",
                x.site,
                grid(x.at.theta_deg),
                grid(x.at.phi_deg),
                num(x.mass_kg),
                num(x.first_order_kg)
            );
        }
        let total: f64 = p.removals.iter().map(|x| x.mass_kg).sum();
        s += &format!("  total removed                {} kg\n", num(total));
        s += &format!(
            "  split Δf before              {} ± {:.1e} Hz (hrg fem, mesh sequence)\n",
            num(self.before.0),
            self.before.1
        );
        let verdict = if self.cancelled() {
            format!("cancelled: ≤ {FEM_CANCELLED_BELOW:.0e} of before")
        } else {
            format!("NOT cancelled: above {FEM_CANCELLED_BELOW:.0e} of before")
        };
        s += &format!(
            "  split Δf, planning mesh      {} Hz before, {:.2e} Hz after (recomputed)\n",
            num(p.before.split_hz),
            p.after.split_hz,
        );
        s += &format!(
            "  split left                   {:.1e} of before ({verdict})\n",
            p.left_fraction()
        );
        let ax = |x: Result<f64, String>| match x {
            Ok(a) => format!("{}°", grid(a)),
            Err(_) => "none (split at rounding)".into(),
        };
        s += &format!(
            "  lower-frequency axis         {} before, {} after\n",
            ax(axis(&p.before)),
            ax(axis(&p.after))
        );
        let res: Vec<String> = p.residuals_hz.iter().map(|r| format!("{r:.1e}")).collect();
        s += &format!(
            "  |split| per coupled solve    {} Hz (before, first order, Newton)\n",
            res.join(", ")
        );
        if let Some((a, check)) = self.account {
            s += &crate::trim::identified_lines(a, self.cancelled());
            s += &format!(
                "  coupled check (1σ each)      {} Hz with the split's error, {} Hz with the \
                 axis' (trimmed body recomputed)\n",
                hrg_derivations::render::float(check[0], 3),
                hrg_derivations::render::float(check[1], 3)
            );
        }
        s += "  round trip: hrg fem with the imperfection and\n";
        for o in self.options() {
            s += &format!("    {o}\n");
        }
        s
    }
}
