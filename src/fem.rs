//! `hrg fem`: the 3-D axisymmetric finite-element check of the resonator (rendering only; the
//! physics is in `hrg-fem`).

use crate::error::CliError;
use crate::options::ResonatorArgs;
use hrg_fem::analysis::{Analysis, Termination, analyse};
use hrg_fem::cost::{Cost, MEMORY_BOUND_BYTES, WORK_BOUND};
use hrg_fem::refinement::{Extrapolated, MIN_MESHES, Verdict};
use hrg_fem::{FemError, Stem};
use hrg_model::resonator::StemKeys;
use schemars::JsonSchema;
use serde::Serialize;

/// The stem and its fillets, of `hrg fem` and `hrg trim --model fem` (each overrides the
/// resonator file's key of the same name with underscores).
#[derive(clap::Args, Debug, Clone, Default)]
pub struct StemDimensions {
    /// Stem radius r_s in m; allowed range 0 <= r_s < R - h/2; default 0 (no stem)
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub stem_radius: Option<f64>,
    /// Length of the stem inside the bowl, from the inner pole point down, in m; allowed range
    /// 0 <= M < R - h/2; default 0
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub stem_inner_length: Option<f64>,
    /// Length of the stem outside the bowl, from the outer pole point up, in m; allowed range
    /// 0 <= M <= 10 (R + h/2); default 0
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub stem_outer_length: Option<f64>,
    /// Fillet radius at the inner stem-shell corner in m; allowed range M >= 0 (as large as fits
    /// the stem); default 0 (sharp)
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub inner_fillet_radius: Option<f64>,
    /// Fillet radius at the outer stem-shell corner in m; allowed range M >= 0 (as large as fits
    /// the stem); default 0 (sharp)
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub outer_fillet_radius: Option<f64>,
}

impl StemDimensions {
    /// The first stem option given, if any (for the commands that refuse them).
    pub fn first_option(&self) -> Option<&'static str> {
        [
            ("--stem-radius", self.stem_radius),
            ("--stem-inner-length", self.stem_inner_length),
            ("--stem-outer-length", self.stem_outer_length),
            ("--inner-fillet-radius", self.inner_fillet_radius),
            ("--outer-fillet-radius", self.outer_fillet_radius),
        ]
        .into_iter()
        .find(|(_, v)| v.is_some())
        .map(|(o, _)| o)
    }
}

/// The options of `hrg fem`: the stem, the tables, the imperfections, the Q budget.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct StemArgs {
    /// The stem and its fillets.
    #[command(flatten)]
    pub dimensions: StemDimensions,
    /// The designer's tables (parasitic modes, VTK, sensitivities).
    #[command(flatten)]
    pub design: crate::fem_design::DesignArgs,
    /// The imperfections (density harmonics) and the split they cause.
    #[command(flatten)]
    pub imperfect: crate::fem_imperfect::ImperfectArgs,
    /// The Q budget (thermoelastic damping, surface loss).
    #[command(flatten)]
    pub q_budget: crate::fem_qbudget::QBudgetArgs,
    /// The frequency as a thermometer (with --temperature-k).
    #[command(flatten)]
    pub thermometer: crate::temperature::ThermometerArgs,
}

/// The JSON document of `hrg fem --json`.
#[derive(Serialize, JsonSchema)]
pub(crate) struct FemDoc {
    mode: u32,
    natural_frequency_hz: f64,
    error_estimate_hz: f64,
    observed_order: Option<f64>,
    precession_factor: f64,
    precession_factor_error: f64,
    split_coefficient: f64,
    split_coefficient_error: f64,
    modal_mass_kg: f64,
    relative_error_estimate: f64,
    /// `true` when the errors of f, K and c are bounds (their convergence checks passed).
    error_is_bound: bool,
    /// The check of each quantity's sequence: "asymptotic", "finest", "rounding" (bounds) or
    /// the check that failed.
    checks: ChecksDoc,
    tolerance: f64,
    converged: bool,
    /// Why the mesh sequence ended.
    termination: String,
    inextensional_pole_angle_deg: f64,
    inextensional_frequency_hz: f64,
    inextensional_precession_factor: f64,
    inextensional_split_coefficient: f64,
    inextensional_modal_mass_kg: f64,
    frequency_ratio: f64,
    mode_mac: f64,
    wineglass_mode_index: usize,
    harmonic_frequencies_hz: Vec<f64>,
    dofs: usize,
    elements: usize,
    meshes: Vec<MeshDoc>,
    stem: StemKeys,
    #[serde(flatten)]
    design: crate::fem_design::DesignDoc,
    #[serde(flatten)]
    imperfect: Option<crate::fem_imperfect::ImperfectDoc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    q_budget: Option<crate::fem_qbudget::QBudgetDoc>,
    /// With `--temperature-k`: the temperature, the data used, and the FE frequency's
    /// temperature coefficient.
    #[serde(skip_serializing_if = "Option::is_none")]
    temperature: Option<crate::temperature::TemperatureDoc>,
}

#[derive(Serialize, JsonSchema)]
struct ChecksDoc {
    natural_frequency: String,
    precession_factor: String,
    split_coefficient: String,
    modal_mass: String,
}

#[derive(Serialize, JsonSchema)]
struct MeshDoc {
    level: usize,
    dofs: usize,
    elements: usize,
    natural_frequency_hz: f64,
    precession_factor: f64,
    split_coefficient: f64,
}

/// Resolves the stem: the resonator file's keys, then the options.
fn stem(args: &ResonatorArgs, opts: &StemDimensions) -> Result<Stem, CliError> {
    let keys = match &args.resonator {
        Some(path) => {
            let text = crate::input_file::read_text("--resonator", path)?;
            StemKeys::from_toml(&text)
                .map_err(|e| crate::resonator_file::file_error(path, None, e))?
        }
        None => StemKeys::default(),
    };
    let pick = |o: Option<f64>, k: Option<f64>| o.or(k).unwrap_or(0.0);
    Ok(Stem {
        radius: pick(opts.stem_radius, keys.stem_radius),
        inner_length: pick(opts.stem_inner_length, keys.stem_inner_length),
        outer_length: pick(opts.stem_outer_length, keys.stem_outer_length),
        inner_fillet_radius: pick(opts.inner_fillet_radius, keys.inner_fillet_radius),
        outer_fillet_radius: pick(opts.outer_fillet_radius, keys.outer_fillet_radius),
    })
}

/// The stem of the resonator file and the options at the resonator's temperature (the stem's
/// lengths are given at 293.15 K, as the resonator's).
pub(crate) fn stem_at(
    args: &ResonatorArgs,
    opts: &StemDimensions,
    temperature: Option<&crate::temperature::Temperature>,
) -> Result<Stem, CliError> {
    Ok(match temperature {
        Some(t) => stem(args, opts)?.scaled(t.state.length_ratio()),
        None => stem(args, opts)?,
    })
}

/// Runs `hrg fem`.
pub fn fem(
    args: &ResonatorArgs,
    opts: &StemArgs,
    tolerance: f64,
    json: bool,
) -> Result<String, CliError> {
    let l = args.resolve_labelled()?;
    let r = l.resonator.clone();
    let temperature = l.temperature.as_ref();
    let st = stem_at(args, &opts.dimensions, temperature)?;
    let resolution = opts.thermometer.resolution(temperature)?;
    let design = crate::fem_design::DesignRequest::parse(&opts.design, r.mode)?;
    let q_request = crate::fem_qbudget::request(&opts.q_budget, &r, temperature.map(|t| &t.state))?;
    let mapped_option = opts.imperfect.mapped_option();
    if let (Some(_), Some(option)) = (&q_request, mapped_option) {
        return Err(crate::error::input_error(format!(
            "invalid --q-budget with {option}: the anchor loss is of density harmonics and point \
             masses (--mass-harmonic, --point-mass); the stem load of a mapped mesh is not \
             modelled (run them separately)"
        )));
    }
    let imperfect_request = crate::fem_imperfect::request(&opts.imperfect, &r, tolerance)?;
    if let Some(req) = &imperfect_request {
        crate::fem_imperfect::check_shape(req, &r, &st)?;
    }
    // the imperfect pair and the axisymmetric analysis are independent: side by side
    let (imperfect, a) = std::thread::scope(|s| {
        let pair = imperfect_request
            .as_ref()
            .map(|req| s.spawn(|| crate::fem_imperfect::run(req, &r, &st)));
        let a = analyse(&r, &st, tolerance);
        let pair = pair.map(|h| h.join().expect("the imperfect analysis's thread"));
        (pair.transpose(), a)
    });
    let imperfect = imperfect?;
    let a = a.map_err(fem_error)?;
    let tables = crate::fem_design::tables(&design, &a, &r, &st)?;
    let q_budget = match &q_request {
        Some(req) => Some(crate::fem_qbudget::compute(
            req,
            &r,
            &st,
            Some(crate::fem_design::parasitic_levels(&a)),
            imperfect.as_ref().map(|i| i.request()),
        )?),
        None => None,
    };
    let out = if json {
        let mut d = doc(&a, &r, &st);
        d.design = tables.doc();
        d.imperfect = imperfect.as_ref().map(|i| i.doc());
        d.q_budget = q_budget.as_ref().map(crate::fem_qbudget::doc);
        d.temperature = temperature
            .map(|t| crate::temperature::doc(t, Some((a.natural_frequency_hz.value, resolution))));
        crate::json_document::json_text(&d)?
    } else {
        let extra = imperfect.as_ref().map(|i| i.text()).unwrap_or_default();
        let budget = q_budget
            .as_ref()
            .map_or(String::new(), |b| crate::fem_qbudget::text(b, &r));
        let coefficient = temperature.map_or(String::new(), |t| {
            crate::temperature::coefficient_text(
                t,
                "the FE frequency",
                a.natural_frequency_hz.value,
                resolution,
            )
        });
        text(&a, &r, &st) + &coefficient + &tables.text() + &extra + &budget
    };
    tables.write_files()?;
    Ok(out)
}

/// The message and exit status of an FE failure: what failed, and what the user can change.
/// A resonator whose lowest modes are not wineglass-like, or one too thin for the cost
/// bounds, is a result about the input (exit 2); a solver failure is exit 1.
pub fn fem_error(e: FemError) -> CliError {
    let (hint, status) = match &e {
        FemError::Model(_) => ("", 0),
        FemError::NoWineglassMode { .. } => (
            "this resonator (thickness, Poisson's ratio, mode number) has no wineglass mode \
             among its lowest modes of this harmonic; choose another --mode, --thickness or \
             --poisson-ratio",
            2,
        ),
        FemError::BeyondCostBound { .. } => (
            "a thicker shell (--thickness), a smaller --mode or a shorter stem needs smaller \
             meshes; the shell models (hrg frequency --model all) have no such bound",
            2,
        ),
        FemError::NotPositiveDefinite { .. } => (
            "the stiffness of this shape and material is not positive definite on the mesh; \
             check --poisson-ratio and the stem dimensions",
            1,
        ),
        FemError::SparseAnalysis { .. } => ("a larger --tolerance needs smaller meshes", 1),
        FemError::NoRitzValues
        | FemError::TooFewMeshes { .. }
        | FemError::NotConverged { .. }
        | FemError::LanczosNotConverged { .. }
        | FemError::MissedModes { .. } => (
            "an internal failure of the FE eigen-solver; please report it with the command line",
            1,
        ),
    };
    match e {
        FemError::Model(m) => CliError::from(m),
        other => CliError {
            message: format!("the FE computation failed: {other}; {hint}"),
            status,
        },
    }
}

fn doc(a: &Analysis, r: &hrg_model::Resonator, st: &Stem) -> FemDoc {
    let fin = a.finest();
    FemDoc {
        mode: r.mode,
        natural_frequency_hz: a.natural_frequency_hz.value,
        error_estimate_hz: a.natural_frequency_hz.error,
        observed_order: a.natural_frequency_hz.order,
        precession_factor: a.precession_factor.value,
        precession_factor_error: a.precession_factor.error,
        split_coefficient: a.split_coefficient.value,
        split_coefficient_error: a.split_coefficient.error,
        modal_mass_kg: a.modal_mass_kg.value,
        relative_error_estimate: a.relative_error(),
        error_is_bound: a.error_is_bound(),
        checks: ChecksDoc {
            natural_frequency: verdict(&a.natural_frequency_hz.verdict),
            precession_factor: verdict(&a.precession_factor.verdict),
            split_coefficient: verdict(&a.split_coefficient.verdict),
            modal_mass: verdict(&a.modal_mass_kg.verdict),
        },
        tolerance: a.tolerance,
        converged: a.converged(),
        termination: termination(&a.termination),
        inextensional_pole_angle_deg: a.inextensional.pole_angle_deg,
        inextensional_frequency_hz: a.inextensional.natural_frequency_hz,
        inextensional_precession_factor: a.inextensional.precession_factor,
        inextensional_split_coefficient: a.inextensional.split_coefficient,
        inextensional_modal_mass_kg: a.inextensional.modal_mass_kg,
        frequency_ratio: a.inextensional.natural_frequency_hz / a.natural_frequency_hz.value,
        mode_mac: fin.mode_mac,
        wineglass_mode_index: fin.wineglass_index,
        harmonic_frequencies_hz: fin.harmonic_frequencies_hz.clone(),
        dofs: fin.dofs,
        elements: fin.elements,
        meshes: a
            .meshes
            .iter()
            .map(|m| MeshDoc {
                level: m.level,
                dofs: m.dofs,
                elements: m.elements,
                natural_frequency_hz: m.frequency_hz,
                precession_factor: m.precession_factor,
                split_coefficient: m.split_coefficient,
            })
            .collect(),
        stem: stem_keys(st),
        design: Default::default(),
        imperfect: None,
        q_budget: None,
        temperature: None,
    }
}

/// `value ± error unit` with the value rounded to the error's leading digit (plus one guard
/// digit) and the error to two significant digits, then `note` in parentheses; when the error
/// is not a bound (a check of the sequence failed), the finest mesh's value to the digits its
/// change allows, the unit, and why there is no bound instead of the note.
pub fn with_error(x: &Extrapolated, unit: &str, note: &str) -> String {
    let e = x.error.max(x.value.abs() * 1e-15);
    // an exact zero with a zero error (a first-order split that vanishes by symmetry) has no
    // leading digit: print it as 0 ± 0
    let digits = if e > 0.0 {
        (1.0 - e.log10().floor()).clamp(0.0, 17.0) as usize
    } else {
        0
    };
    let unit = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    if x.verdict.is_bound() {
        let note = if note.is_empty() {
            String::new()
        } else {
            format!("  ({note})")
        };
        format!("{:.*} ± {:.1e}{unit}{note}", digits, x.value, e)
    } else {
        format!(
            "{:.*}{unit}  (no error bound: {})",
            digits,
            x.finest,
            verdict(&x.verdict)
        )
    }
}

/// The check of a sequence in words ([`hrg_fem::refinement::Verdict`]), short enough for a
/// line of 100 columns.
pub(crate) fn verdict(v: &Verdict) -> String {
    match v {
        Verdict::Asymptotic => "asymptotic".into(),
        Verdict::Finest => "finest".into(),
        Verdict::Rounding => "rounding".into(),
        Verdict::Symmetry => "zero by symmetry".into(),
        Verdict::Unchecked => "unchecked".into(),
        Verdict::TooFewMeshes => format!("fewer than {MIN_MESHES} meshes"),
        Verdict::NotMonotone { level } => format!("not monotone from level {level}"),
        Verdict::NoOrder => "no observed order".into(),
        Verdict::UnsteadyOrder { orders } => format!(
            "unsteady orders {:.2}, {:.2}, {:.2}",
            orders[0], orders[1], orders[2]
        ),
    }
}

/// Why the mesh sequence ended, in words (within a line of 100 columns).
fn termination(t: &Termination) -> String {
    match t {
        Termination::Converged => "converged".into(),
        Termination::LevelsExhausted => "the refinement levels ran out".into(),
        Termination::CostBound { cost, memory: true } => format!(
            "the memory bound ({:.1} GB): level {} needs {:.2} GB, {} unknowns",
            MEMORY_BOUND_BYTES / 1e9,
            cost.level,
            cost.bytes() / 1e9,
            cost.dofs
        ),
        Termination::CostBound {
            cost,
            memory: false,
        } => format!(
            "the work bound (~{:.0} s): level {} needs ~{:.0} s more, {} unknowns",
            Cost::seconds(WORK_BOUND),
            cost.level,
            Cost::seconds(cost.work()),
            cost.dofs
        ),
    }
}

fn text(a: &Analysis, r: &hrg_model::Resonator, st: &Stem) -> String {
    let fin = a.finest();
    let mut s = String::new();
    let stem_text = if st.is_present() {
        "with its stem".to_string()
    } else if r.pole_angle_deg > 0.0 {
        format!(
            "clamped cut at θ₀ = {}°",
            hrg_derivations::render::input(r.pole_angle_deg)
        )
    } else {
        "closed free pole, no stem".to_string()
    };
    s.push_str(&format!(
        "3-D axisymmetric solid FE, harmonic n = {}, {stem_text}\n",
        r.mode
    ));
    if st.is_present() {
        let corner = |rf: f64| {
            if rf > 0.0 {
                format!("fillet {rf} m")
            } else {
                "sharp".to_string()
            }
        };
        s.push_str(&format!(
            "  stem radius r_s            {} m\n  \
             stem inside the bowl       {} m, corner {}\n  \
             stem outside the bowl      {} m, corner {}\n",
            st.radius,
            st.inner_length,
            corner(st.inner_fillet_radius),
            st.outer_length,
            corner(st.outer_fillet_radius)
        ));
    }
    let order = match a.natural_frequency_hz.order {
        Some(p) => format!("Richardson, observed order {p:.1}"),
        None => "not extrapolated".into(),
    };
    s.push_str(&format!(
        "  natural frequency f        {}\n",
        with_error(&a.natural_frequency_hz, "Hz", &order)
    ));
    s.push_str(&format!(
        "  precession factor K        {}\n",
        with_error(&a.precession_factor, "", "")
    ));
    s.push_str(&format!(
        "  split coefficient Δf/(f ε) {}\n",
        with_error(
            &a.split_coefficient,
            "",
            &format!("ε: amplitude of the {}th density harmonic", 2 * r.mode)
        )
    ));
    s.push_str(&format!(
        "  modal mass m               {}\n",
        with_error(&a.modal_mass_kg, "kg", "rim meridional amplitude 1")
    ));
    let reached = if a.converged() { "" } else { ", NOT reached" };
    let kind = if a.error_is_bound() {
        "bound   "
    } else {
        "estimate"
    };
    s.push_str(&format!(
        "  relative error {kind}    {:.1e} (tolerance {:.0e}{reached})\n",
        a.relative_error(),
        a.tolerance,
    ));
    if !a.converged() {
        s.push_str(&format!(
            "  sequence ended at          {}\n",
            termination(&a.termination)
        ));
    }
    s.push_str(&format!(
        "  wineglass mode             mode {} of harmonic {}, MAC with Rayleigh's shape {:.4}\n",
        fin.wineglass_index + 1,
        r.mode,
        fin.mode_mac
    ));
    let hf: Vec<String> = fin
        .harmonic_frequencies_hz
        .iter()
        .map(|f| format!("{f:.0}"))
        .collect();
    s.push_str(&format!(
        "  lowest modes of harmonic {} {} Hz (finest mesh)\n",
        r.mode,
        hf.join(", ")
    ));
    s.push_str(&format!(
        "  meshes                     {} (finest: {} dofs, {} elements)\n",
        a.meshes.len(),
        fin.dofs,
        fin.elements
    ));
    let inx = &a.inextensional;
    s.push_str(&format!(
        "Inextensional shell model (paper §3, pole angle {}°)\n",
        hrg_derivations::render::grid(inx.pole_angle_deg)
    ));
    s.push_str(&format!(
        "  f₀ = {:.2} Hz, K = {:.6}, c_n = {:.6}, m = {:.6e} kg\n",
        inx.natural_frequency_hz, inx.precession_factor, inx.split_coefficient, inx.modal_mass_kg
    ));
    s.push_str(&format!(
        "  frequency ratio model / FE = {:.4}\n",
        inx.natural_frequency_hz / a.natural_frequency_hz.value
    ));
    s.push_str(crate::fem_design::ratio_note(r, st));
    s
}

/// The stem's keys of a resonator file, all given (the JSON echo of the stem analysed).
pub fn stem_keys(st: &Stem) -> StemKeys {
    StemKeys {
        stem_radius: Some(st.radius),
        stem_inner_length: Some(st.inner_length),
        stem_outer_length: Some(st.outer_length),
        inner_fillet_radius: Some(st.inner_fillet_radius),
        outer_fillet_radius: Some(st.outer_fillet_radius),
    }
}
