//! `hrg trim`: the trimming planner, the simulated trimming process and its yield.

use crate::error::{CliError, input_error};
use crate::identify::{Identified, read_identified, with_error};
use crate::options::ImperfectionArgs;
use clap::Args;
use hrg_balancing::bvls::BvlsError;
use hrg_balancing::cancellation::{CANCELLED_BELOW, Cancellation, LOADS, Residual};
use hrg_balancing::error::BalancingError;
use hrg_balancing::identify::Measurement;
use hrg_balancing::plan::{Balancer, Plan, PlanRequest, Site};
use hrg_balancing::process::{ProcessConfig, YieldConfig};
use hrg_balancing::unbalance::HarmonicUnbalance;
use hrg_balancing::uncertainty::{MeasurementErrors, ResidualSplit};
use hrg_derivations::render::{self, float, grid, num};
use hrg_model::density::DensityHarmonic;
use hrg_model::{ModelError, Resonator};
use schemars::JsonSchema;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// The options of `hrg trim`.
#[derive(Args, Debug, Clone, Default)]
pub struct TrimArgs {
    /// Measured frequency split Δf in Hz, identified as the equivalent 2n-th harmonic (with
    /// --measured-axis-deg; instead of --mass-harmonic/--point-mass); allowed range Δf >= 0
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    pub measured_split_hz: Option<f64>,
    /// Measured azimuth of an antinode of the lower-frequency mode in degrees; allowed range any finite value
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub measured_axis_deg: Option<f64>,
    /// The split and axis identified by `hrg identify --json` from a ring-down record, with
    /// their standard errors propagated to the residual split (instead of --measured-split-hz
    /// and --measured-axis-deg); allowed range a document of schema_version 1, of the same
    /// --mode, with the split resolved
    #[arg(long, value_name = "FILE.json")]
    pub identified: Option<PathBuf>,
    /// Number of removal sites per ring, equally spaced in azimuth; allowed range 3 <= N <= 10000
    /// with N / gcd(N, 2n) >= 3 (and, with --harmonics, the residues ±k mod N of 2n and of the
    /// harmonics distinct and nonzero); default 8n
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub sites: Option<i64>,
    /// Latitudes θ of the rings of sites in degrees from the pole, e.g. 90 or 90,60; allowed range
    /// θ₀ <= θ <= 90, at most 8 rings; default 90 (the rim), with --harmonics the rim and a second
    /// ring chosen by the planner
    #[arg(
        long,
        value_name = "DEG[,DEG]",
        allow_negative_numbers = true,
        value_delimiter = ','
    )]
    pub site_theta_deg: Vec<f64>,
    /// Azimuth of the first site in degrees; allowed range any finite value; default 0
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub site_phase_deg: Option<f64>,
    /// Sites from a file: one `THETA_DEG,PHI_DEG` per line (`#` comments); replaces --sites
    #[arg(long, value_name = "FILE")]
    pub sites_file: Option<PathBuf>,
    /// Largest removal per site in kg; allowed range 0 < KG <= a site's share of the shell; default that share
    #[arg(long, value_name = "KG", allow_negative_numbers = true)]
    pub max_removal: Option<f64>,
    /// Harmonics whose unbalance (stem force and moment) is cancelled too, e.g. 1,2,3; allowed range 1 .. 2n-1
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub harmonics: Option<String>,
    /// Simulate K measure-plan-remove cycles; allowed range 1 <= K <= 100
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub iterate: Option<i64>,
    /// Standard deviation of each component of a measured anisotropy (split) in Hz; allowed range >= 0; default 0
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    pub measurement_noise_hz: Option<f64>,
    /// Relative standard deviation of each removal; allowed range 0 <= REL <= 1; default 0
    #[arg(long, value_name = "REL", allow_negative_numbers = true)]
    pub removal_error: Option<f64>,
    /// Seed of the random generator; allowed range 0 <= N <= 18446744073709551615; default 1
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// Monte Carlo yield study over M resonators with a random 2n-th harmonic (with --iterate);
    /// allowed range 1 <= M <= 1e8
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub samples: Option<i64>,
    /// Yield target: a resonator passes with a split below this, in Hz; allowed range HZ > 0;
    /// default 0.01
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    pub target_split_hz: Option<f64>,
    /// Yield study: relative amplitude ε_2n uniform in [0, A]; allowed range 0 <= A < 0.5;
    /// default 1e-4
    #[arg(long, value_name = "A", allow_negative_numbers = true)]
    pub max_amplitude: Option<f64>,
    /// Threads of the yield study (0: all cores); allowed range 0 <= T <= 256
    #[arg(long, value_name = "T", default_value_t = 0)]
    pub threads: usize,
    /// Print the derivation steps of mass balancing (B.1-B.5) for the resonator instead.
    #[arg(long)]
    pub steps: bool,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// The model the plan is made with: inextensional (the paper's shell, default) or fem (the
    /// 3-D coupled-harmonic FE of `hrg fem`, the plan verified by its coupled solve)
    #[arg(long, value_name = "MODEL", value_parser = ["inextensional", "fem"])]
    pub model: Option<String>,
    /// The stem of the 3-D model (with --model fem), as `hrg fem`'s.
    #[command(flatten)]
    pub stem: crate::fem::StemDimensions,
}

/// A balancing error for the command line: a model error as every command maps it, a failure
/// of the plan's least squares (exit 1) with what failed and what the user can change.
impl From<BalancingError> for CliError {
    fn from(e: BalancingError) -> Self {
        match e {
            BalancingError::Model(e) => CliError::from(e),
            BalancingError::Bvls(e) => CliError {
                message: format!(
                    "the trimming plan's bounded least squares failed: {e}; {}",
                    bvls_remedy(&e)
                ),
                status: 1,
            },
        }
    }
}

/// What a user can change when the least squares of a plan fails.
fn bvls_remedy(e: &BvlsError) -> &'static str {
    match e {
        BvlsError::NotConverged { .. } | BvlsError::NotPositiveDefinite { .. } => {
            "fewer sites (--sites), sites further apart, or fewer --harmonics make the problem \
             smaller and better conditioned"
        }
        BvlsError::NotFinite { .. } | BvlsError::NegativeBound { .. } => {
            "check the imperfection, the sites and --max-removal for extreme values"
        }
        BvlsError::Ridge { .. } | BvlsError::Dimensions { .. } => {
            "this is a defect of hrg, not of the input: please report it with the command line"
        }
    }
}

fn param(field: &str, value: String, allowed: String) -> CliError {
    CliError::from(ModelError::Parameter {
        field: field.into(),
        value,
        allowed,
    })
}

/// Reads a sites file: `THETA_DEG,PHI_DEG` per line.
fn read_sites(path: &Path) -> Result<Vec<Site>, CliError> {
    let text = crate::input_file::read_text("--sites-file", path)?;
    let mut sites = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let v: Vec<Option<f64>> = line.split(',').map(|p| p.trim().parse().ok()).collect();
        match v.as_slice() {
            [Some(t), Some(p)] => sites.push(Site {
                theta_deg: *t,
                phi_deg: *p,
            }),
            _ => {
                return Err(input_error(format!(
                    "invalid --sites-file {} line {}: expected THETA_DEG,PHI_DEG",
                    path.display(),
                    i + 1
                )));
            }
        }
    }
    Ok(sites)
}

/// `--harmonics`: a list of the harmonics that reach the stem (`n - 1, n, n + 1`, step B.1);
/// the others transmit nothing, so asking to cancel them is refused.
fn harmonics_list(text: &str, n: u32) -> Result<Vec<u32>, CliError> {
    let stem = hrg_balancing::sites::stem_harmonics(n);
    let allowed = hrg_balancing::plan::harmonics_allowed(n);
    let mut out = Vec::new();
    for p in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let example: Vec<String> = stem.iter().map(u32::to_string).collect();
        let k: i64 = p.parse().map_err(|_| {
            input_error(format!(
                "invalid --harmonics = {text}: '{p}' is not an integer; allowed range is a list \
                 such as {} of {allowed}",
                example.join(",")
            ))
        })?;
        if !u32::try_from(k).is_ok_and(|k| stem.contains(&k)) {
            return Err(param("harmonics", k.to_string(), allowed));
        }
        out.push(k as u32);
    }
    out.sort_unstable();
    out.dedup();
    Ok(out)
}

/// `hrg trim --json` (a plan).
#[derive(Serialize, JsonSchema)]
pub(crate) struct PlanJson<'a> {
    mode: u32,
    imperfection: &'a Imperfection,
    sites: usize,
    site_rings: Vec<RingJson>,
    second_ring_chosen_by_planner: bool,
    max_removal_kg: f64,
    harmonics_requested: &'a [u32],
    harmonics_cancelled: Vec<u32>,
    harmonics_not_cancelled: Vec<u32>,
    split_cancelled: bool,
    split_left_fraction: Option<f64>,
    cancellation_tolerance: f64,
    cancellation_rule: &'static str,
    removals: &'a [hrg_balancing::plan::Removal],
    total_removed_kg: f64,
    sites_at_limit: usize,
    split_before_hz: f64,
    split_after_hz: f64,
    /// `null` where the split is zero or at round-off: then no axis exists.
    low_frequency_axis_before_deg: Option<f64>,
    /// Why `low_frequency_axis_before_deg` is `null` (`null` when it is a number).
    low_frequency_axis_before_reason: Option<String>,
    /// `null` where the split after the trim is zero or at round-off.
    low_frequency_axis_after_deg: Option<f64>,
    /// Why `low_frequency_axis_after_deg` is `null` (`null` when it is a number).
    low_frequency_axis_after_reason: Option<String>,
    unbalance_before: &'a [HarmonicUnbalance],
    unbalance_after: &'a [HarmonicUnbalance],
    unbalance_unit: &'static str,
    stem_load: Vec<HarmonicJson>,
    /// `--identified`: the document, its errors and the residual split with them.
    #[serde(skip_serializing_if = "Option::is_none")]
    identified: Option<IdentifiedJson<'a>>,
}

/// `hrg trim --iterate --json` (a simulated process).
#[derive(Serialize, JsonSchema)]
pub(crate) struct ProcessJson<'a> {
    mode: u32,
    imperfection: &'a Imperfection,
    config: &'a ProcessConfig,
    result: &'a hrg_balancing::process::ProcessResult,
}

/// `hrg trim --samples M --json` (a yield study).
#[derive(Serialize, JsonSchema)]
pub(crate) struct YieldJson<'a> {
    mode: u32,
    config: &'a YieldConfig,
    result: &'a hrg_balancing::process::YieldResult,
}

/// A ring of sites in the JSON.
#[derive(Serialize, JsonSchema)]
struct RingJson {
    theta_deg: f64,
    sites: usize,
}

/// The verdict of one harmonic in the JSON.
#[derive(Serialize, JsonSchema)]
struct HarmonicJson {
    harmonic: u32,
    requested: bool,
    cancelled: bool,
    loads: Vec<LoadJson>,
}

/// One load of a harmonic, before and after, in the JSON.
#[derive(Serialize, JsonSchema)]
struct LoadJson {
    quantity: &'static str,
    unit: &'static str,
    before: f64,
    after: f64,
    cancelled_below: f64,
    cancelled: bool,
    left_fraction: Option<f64>,
}

/// The rule of "cancelled", as the JSON states it.
const CANCELLATION_RULE: &str = "a quantity is cancelled when its value recomputed with the \
    removals is at most cancellation_tolerance times the larger of its value before trimming and \
    the sum of what each removal makes alone";

/// What the plan starts from.
#[derive(Serialize, Clone, Debug, JsonSchema)]
struct Imperfection {
    mass_harmonics: Vec<DensityHarmonic>,
    point_masses: Vec<hrg_model::point_mass::PointMass>,
    /// Set when identified from a measurement.
    measurement: Option<Measurement>,
    /// Set when the measurement is a document of `hrg identify --json` (`--identified`).
    #[serde(skip)]
    identified: Option<Identified>,
}

fn json<T: Serialize>(doc: &T) -> Result<String, CliError> {
    crate::json_document::json_text(doc)
}

/// What `hrg trim` was asked, read and checked before anything is derived.
struct TrimInput {
    /// The imperfection options (density harmonics and point masses).
    imperfections: hrg_derivations::section4::Imperfections,
    /// A measured split and axis, instead of the imperfection options.
    measured: Option<Measurement>,
    /// The document the measurement came from (`--identified`).
    identified: Option<Identified>,
    /// The plan's sites, bound and harmonics (validated).
    request: PlanRequest,
    /// How the sites were given.
    layout: Layout,
}

/// Runs `hrg trim`: the steps, a yield study, a simulated process or one plan; `stem` resolves
/// the stem of the 3-D model (the resonator file's keys and the options), for `--model fem`.
pub fn trim(
    r: &Resonator,
    imp_args: &ImperfectionArgs,
    t: &TrimArgs,
    stem: impl FnOnce() -> Result<hrg_fem::Stem, CliError>,
) -> Result<String, CliError> {
    if t.steps {
        let d = hrg_derivations::balancing::balancing(r, 2000)?;
        return Ok(render::derivation(&d, hrg_derivations::Format::Text));
    }
    if t.model.as_deref() == Some("fem") {
        return crate::trim_fem::trim(r, &stem()?, imp_args, t);
    }
    if let Some(o) = t.stem.first_option() {
        return Err(input_error(format!(
            "invalid {o} without --model fem: the shell models have no stem (add --model fem)"
        )));
    }
    let input = read_input(r, imp_args, t)?;
    if let Some(samples) = t.samples {
        return yield_run(r, &input, t, samples);
    }
    process_options_need_iterate(t)?;
    let cfg = match t.iterate {
        Some(k) => Some(process_config(t, &input.request.sites, k)?),
        None => None,
    };
    let b = Balancer::new(r)?;
    let (hs, points, identified) = match &input.measured {
        Some(m) => {
            let h = b.identify(m)?;
            (vec![h], vec![], Some(h))
        }
        None => (
            input.imperfections.harmonics.clone(),
            input.imperfections.point_masses.clone(),
            None,
        ),
    };
    let imperfection = Imperfection {
        mass_harmonics: hs,
        point_masses: points,
        measurement: input.measured,
        identified: input.identified.clone(),
    };
    let start = Start {
        imperfection: &imperfection,
        identified: identified.as_ref(),
    };
    match cfg {
        Some(cfg) => process_run(r, &b, &input.request, &start, &cfg, t),
        None => plan_run(r, &b, &input, &start, t.json),
    }
}

/// The imperfection a plan or process starts from, and the harmonic identified from a
/// measurement.
struct Start<'a> {
    imperfection: &'a Imperfection,
    identified: Option<&'a DensityHarmonic>,
}

/// Reads the imperfection or the measurement, the harmonics and the sites, and validates the
/// plan request (before the models are derived).
fn read_input(
    r: &Resonator,
    imp_args: &ImperfectionArgs,
    t: &TrimArgs,
) -> Result<TrimInput, CliError> {
    if imp_args.rate.is_some() {
        return Err(input_error(
            "hrg trim plans at rest: --rate is not used (remove it)".into(),
        ));
    }
    let imperfections = imp_args.resolve(r)?;
    let (measured, identified) = measured_input(r, t, &imperfections)?;
    let harmonics = match &t.harmonics {
        Some(text) => harmonics_list(text, r.mode)?,
        None => vec![],
    };
    if measured.is_some() && !harmonics.is_empty() {
        return Err(input_error(format!(
            "--harmonics needs the harmonics themselves: a measured split and axis observe only the {}th harmonic",
            2 * r.mode
        )));
    }
    let (sites, layout) = sites(t, r, &harmonics)?;
    let request = PlanRequest {
        sites,
        max_removal_kg: t.max_removal,
        harmonics,
    };
    validate_request(r, &request, t)?;
    Ok(TrimInput {
        imperfections,
        measured,
        identified,
        request,
        layout,
    })
}

/// The measurement: `--identified` (its split and axis, and the document), or
/// `--measured-split-hz` with `--measured-axis-deg`, or none; refused beside the imperfection
/// options.
pub(crate) fn measured_input(
    r: &Resonator,
    t: &TrimArgs,
    imperfections: &hrg_derivations::section4::Imperfections,
) -> Result<(Option<Measurement>, Option<Identified>), CliError> {
    let (measured, identified) = match &t.identified {
        Some(path) => {
            if t.measured_split_hz.is_some() || t.measured_axis_deg.is_some() {
                return Err(input_error(
                    "--identified gives the measured split and axis: remove --measured-split-hz \
                     and --measured-axis-deg (or --identified)"
                        .into(),
                ));
            }
            let id = read_identified("--identified", path, r.mode)?;
            let m = Measurement {
                split_hz: id.split_hz.value,
                low_axis_deg: id.low_axis_deg.value,
            };
            (Some(m), Some(id))
        }
        None => (measurement(t)?, None),
    };
    if measured.is_some()
        && !(imperfections.harmonics.is_empty() && imperfections.point_masses.is_empty())
    {
        return Err(input_error(
            "give the imperfection either as --mass-harmonic/--point-mass or as a measurement, not both".into(),
        ));
    }
    Ok((measured, identified))
}

/// `--measured-split-hz` with `--measured-axis-deg`, or neither.
fn measurement(t: &TrimArgs) -> Result<Option<Measurement>, CliError> {
    match (t.measured_split_hz, t.measured_axis_deg) {
        (Some(s), Some(a)) => Ok(Some(Measurement {
            split_hz: s,
            low_axis_deg: a,
        })),
        (None, None) => Ok(None),
        _ => Err(input_error(
            "--measured-split-hz and --measured-axis-deg go together".into(),
        )),
    }
}

/// How the sites were given: a file, rings of equally spaced sites, or rings with a second
/// latitude that the planner chooses.
#[derive(Clone, Debug, PartialEq)]
enum Layout {
    /// `--sites-file`.
    File,
    /// `--sites` per ring at the latitudes `--site-theta-deg`.
    Rings {
        count: usize,
        thetas: Vec<f64>,
        phase: f64,
    },
    /// `--harmonics` without `--site-theta-deg`: a ring at the rim and one the planner chooses.
    RimAndChosen { count: usize, phase: f64 },
}

/// The sites of `hrg trim --model fem` (`--sites-file`, or rings of `--sites` at
/// `--site-theta-deg`), checked as for the shell model's plan.
pub(crate) fn fem_sites(t: &TrimArgs, r: &Resonator) -> Result<Vec<Site>, CliError> {
    sites(t, r, &[]).map(|s| s.0)
}

/// The largest number of rings.
const MAX_RINGS: usize = 8;

/// The sites and their layout: from `--sites-file`, or `--sites` equally spaced at each
/// latitude of `--site-theta-deg` (checked by the ring rule, [`hrg_balancing::sites`]).
fn sites(t: &TrimArgs, r: &Resonator, harmonics: &[u32]) -> Result<(Vec<Site>, Layout), CliError> {
    let n = r.mode;
    if let Some(path) = &t.sites_file {
        if t.sites.is_some() || !t.site_theta_deg.is_empty() || t.site_phase_deg.is_some() {
            return Err(input_error(
                "--sites-file replaces --sites, --site-theta-deg and --site-phase-deg".into(),
            ));
        }
        return Ok((read_sites(path)?, Layout::File));
    }
    let count = ring_count(t.sites.unwrap_or(8 * n as i64), n, harmonics)?;
    let phase = t.site_phase_deg.unwrap_or(0.0);
    if !phase.is_finite() {
        return Err(param(
            "site_phase_deg",
            hrg_model::resonator::show(phase),
            "a finite azimuth in degrees".into(),
        ));
    }
    if t.site_theta_deg.len() > MAX_RINGS {
        return Err(param(
            "site_theta_deg",
            format!("{} latitudes", t.site_theta_deg.len()),
            format!("1 to {MAX_RINGS} latitudes, one ring of --sites sites at each"),
        ));
    }
    let layout = match (t.site_theta_deg.is_empty(), harmonics.is_empty()) {
        (true, false) => Layout::RimAndChosen { count, phase },
        (true, true) => Layout::Rings {
            count,
            thetas: vec![90.0],
            phase,
        },
        (false, _) => Layout::Rings {
            count,
            thetas: t.site_theta_deg.clone(),
            phase,
        },
    };
    let thetas = match &layout {
        Layout::Rings { thetas, .. } => thetas.clone(),
        // for the checks before the plan: the rim and a candidate of the planner
        _ => {
            let candidates = hrg_balancing::plan::second_ring_candidates(r.pole_angle_deg, 90.0);
            match candidates.last() {
                Some(t) => vec![90.0, *t],
                None => {
                    return Err(input_error(format!(
                        "--harmonics needs a second ring of sites and the shell (θ₀ = {}°) leaves \
                         no latitude below 85° for one: give --site-theta-deg",
                        render::input(r.pole_angle_deg)
                    )));
                }
            }
        }
    };
    Ok((hrg_balancing::sites::rings(count, &thetas, phase), layout))
}

/// `--sites`: 3 to 10 000 sites per ring that reach the `2n`-th harmonic and the requested
/// ones in every direction and independently (the ring rule).
fn ring_count(count: i64, n: u32, harmonics: &[u32]) -> Result<usize, CliError> {
    let mut ks = harmonics.to_vec();
    ks.push(2 * n);
    let max = hrg_balancing::plan::MAX_SITES;
    let allowed = |reason: String| {
        let suggest = hrg_balancing::sites::smallest_ring(count.clamp(3, max as i64) as usize, &ks);
        format!(
            "3 <= sites <= {max} with sites / gcd(sites, {k}) >= 3{also}: {reason}; \
             the next count that works is {suggest}",
            k = 2 * n,
            also = if harmonics.is_empty() {
                String::new()
            } else {
                " and the residues ±k mod sites of the harmonics distinct and nonzero".into()
            },
        )
    };
    if !(3..=max as i64).contains(&count) {
        return Err(param(
            "sites",
            count.to_string(),
            allowed(if count < 3 {
                format!(
                    "fewer than 3 sites cannot reach the {}th harmonic in every direction",
                    2 * n
                )
            } else {
                format!("more than {max} sites")
            }),
        ));
    }
    if let Some(c) = hrg_balancing::sites::ring_conflict(count as usize, &ks) {
        return Err(param(
            "sites",
            count.to_string(),
            allowed(c.reason(count as usize)),
        ));
    }
    Ok(count as usize)
}

/// Validates the request; a count out of range blames the sites file when the sites came
/// from one.
fn validate_request(r: &Resonator, req: &PlanRequest, t: &TrimArgs) -> Result<(), CliError> {
    hrg_balancing::plan::validate(r, req).map_err(|e| match (e, &t.sites_file) {
        (
            ModelError::Parameter {
                field,
                value,
                allowed,
            },
            Some(path),
        ) if field == "sites" => param(
            "sites_file",
            format!("{} ({value} sites)", path.display()),
            allowed,
        ),
        (e, _) => CliError::from(e),
    })?;
    Ok(())
}

/// The options of a simulated process, checked.
fn process_config(t: &TrimArgs, sites: &[Site], cycles: i64) -> Result<ProcessConfig, CliError> {
    let c = ProcessConfig {
        cycles: usize::try_from(cycles).unwrap_or(0),
        noise_hz: t.measurement_noise_hz.unwrap_or(0.0),
        removal_error: t.removal_error.unwrap_or(0.0),
        seed: t.seed.unwrap_or(1),
        sites: sites.to_vec(),
        max_removal_kg: t.max_removal,
    };
    c.validate()?;
    Ok(c)
}

/// The options of a simulated process are refused without `--iterate` (or `--samples`).
fn process_options_need_iterate(t: &TrimArgs) -> Result<(), CliError> {
    for (name, set) in [
        ("--measurement-noise-hz", t.measurement_noise_hz.is_some()),
        ("--removal-error", t.removal_error.is_some()),
        ("--seed", t.seed.is_some()),
        ("--target-split-hz", t.target_split_hz.is_some()),
        ("--max-amplitude", t.max_amplitude.is_some()),
    ] {
        if set && t.iterate.is_none() {
            return Err(input_error(format!(
                "{name} belongs to a simulated process: add --iterate K (or --samples M)"
            )));
        }
    }
    Ok(())
}

/// `hrg trim --samples M`: the Monte Carlo yield study.
fn yield_run(
    r: &Resonator,
    input: &TrimInput,
    t: &TrimArgs,
    samples: i64,
) -> Result<String, CliError> {
    let imp = &input.imperfections;
    if input.measured.is_some() || !imp.harmonics.is_empty() || !imp.point_masses.is_empty() {
        return Err(input_error(
            "--samples draws its own resonators: remove the imperfection options".into(),
        ));
    }
    if !input.request.harmonics.is_empty() {
        return Err(input_error(
            "--samples simulates the split only: remove --harmonics".into(),
        ));
    }
    let cfg = YieldConfig {
        process: process_config(t, &input.request.sites, t.iterate.unwrap_or(3))?,
        samples: usize::try_from(samples)
            .map_err(|_| param("samples", samples.to_string(), "1 <= samples <= 1e8".into()))?,
        max_amplitude: t.max_amplitude.unwrap_or(1e-4),
        target_split_hz: t.target_split_hz.unwrap_or(0.01),
        threads: t.threads,
    };
    cfg.validate()?;
    let b = Balancer::new(r)?;
    let res = hrg_balancing::process::yield_study(&b, &cfg)?;
    yield_output(r, &b, &cfg, &res, t.json)
}

/// `hrg trim --iterate K`: noisy measure-plan-remove cycles on one resonator.
fn process_run(
    r: &Resonator,
    b: &Balancer,
    req: &PlanRequest,
    start: &Start,
    cfg: &ProcessConfig,
    t: &TrimArgs,
) -> Result<String, CliError> {
    if t.target_split_hz.is_some() || t.max_amplitude.is_some() {
        return Err(input_error(
            "--target-split-hz and --max-amplitude belong to the yield study: add --samples M"
                .into(),
        ));
    }
    if !req.harmonics.is_empty() {
        return Err(input_error(
            "--iterate simulates the split only: remove --harmonics".into(),
        ));
    }
    let imp = start.imperfection;
    let res = hrg_balancing::process::iterate(b, &imp.mass_harmonics, &imp.point_masses, cfg)?;
    if t.json {
        return json(&ProcessJson {
            mode: r.mode,
            imperfection: imp,
            config: cfg,
            result: &res,
        });
    }
    Ok(process_text(r, b, req, start, cfg, &res))
}

/// The text of a simulated process: the header, the settings and one line per cycle.
fn process_text(
    r: &Resonator,
    b: &Balancer,
    req: &PlanRequest,
    start: &Start,
    cfg: &ProcessConfig,
    res: &hrg_balancing::process::ProcessResult,
) -> String {
    let mut s = header(r, start.imperfection, start.identified, b, req, false);
    s.push_str(&format!(
        "  process                      {} cycles, seed {}\n  \
         measurement noise            {} Hz per anisotropy component\n  \
         removal error                {} (relative)\n",
        cfg.cycles,
        cfg.seed,
        render::input(cfg.noise_hz),
        render::input(cfg.removal_error)
    ));
    s.push_str(&format!(
        "  split before trimming        {} Hz\n",
        num(res.initial_split_hz)
    ));
    s.push_str(
        "  cycle  measured Δf (Hz)  axis (°)   planned (kg)      removed (kg)      Δf after (Hz)\n",
    );
    let mut round_off = None;
    for c in &res.cycles {
        // a split at round-off prints as its bound (its digits are the platform's round-off)
        let measured = match (c.measured_axis_deg, round_off) {
            (None, Some(bound)) => format!("< {bound:.1e}"),
            _ => num(c.measured_split_hz),
        };
        let after = if c.split_after_at_round_off {
            format!("< {:.1e} (round-off)", c.split_after_round_off_hz)
        } else {
            num(c.split_after_hz)
        };
        s.push_str(&format!(
            "  {:>5}  {:<16}  {:<9}  {:<16}  {:<16}  {}\n",
            c.cycle,
            measured,
            c.measured_axis_deg.map_or("none".to_string(), grid),
            num(c.planned_kg),
            num(c.removed_kg),
            after
        ));
        round_off = c
            .split_after_at_round_off
            .then_some(c.split_after_round_off_hz);
    }
    s.push_str(&hrg_derivations::render::wrap(
        "  (measured axis: lower-frequency axis; Δf after: recomputed from scratch; round-off: at \
         most 1e-9 of the larger of the split before and the sum of what each removal makes \
         alone; a noise-free measurement of round-off has no axis, and nothing is planned from \
         it)",
        "   ",
    ));
    s
}

/// `hrg trim`: one plan, its outcome recomputed; on a layout with a chosen second ring, the
/// planner's choice.
fn plan_run(
    r: &Resonator,
    b: &Balancer,
    input: &TrimInput,
    start: &Start,
    as_json: bool,
) -> Result<String, CliError> {
    let imp = start.imperfection;
    let req = &input.request;
    let (plan, req, chosen) = match input.layout {
        Layout::RimAndChosen { count, phase } => {
            let (plan, theta) = b.plan_two_rings(
                &imp.mass_harmonics,
                &imp.point_masses,
                (count, 90.0, phase),
                req.max_removal_kg,
                &req.harmonics,
            )?;
            let req = PlanRequest {
                sites: hrg_balancing::sites::rings(count, &[90.0, theta], phase),
                ..req.clone()
            };
            (plan, req, true)
        }
        _ => (
            b.plan(&imp.mass_harmonics, &imp.point_masses, req)?,
            req.clone(),
            false,
        ),
    };
    let account = match (&imp.identified, &imp.measurement) {
        (Some(id), Some(m)) => Some(identified_account(b, id, m, &plan)?),
        _ => None,
    };
    if let Some(a) = &account
        && let Some(w) = frequency_warning(a)
    {
        eprintln!("{w}");
    }
    if as_json {
        return json(&plan_json(r, imp, &req, &plan, chosen, account.as_ref()));
    }
    let view = PlanView {
        imp,
        identified: start.identified,
        req: &req,
        plan: &plan,
        chosen,
        account: account.as_ref(),
    };
    Ok(plan_text(r, b, &view))
}

/// A plan from a document of `hrg identify`: its standard errors propagated to the residual
/// split, and the record's frequency beside the model's.
pub(crate) struct IdentifiedAccount<'a> {
    pub(crate) id: &'a Identified,
    pub(crate) residual: ResidualSplit,
    /// Lynch's `ω/2π` of the record, Hz.
    pub(crate) record_frequency_hz: f64,
    /// The same, `√((f_l² + f_h²)/2)`, of the model with the identified harmonic, Hz.
    pub(crate) model_frequency_hz: f64,
}

fn identified_account<'a>(
    b: &Balancer,
    id: &'a Identified,
    m: &Measurement,
    plan: &Plan,
) -> Result<IdentifiedAccount<'a>, CliError> {
    let errors = MeasurementErrors {
        split_hz: id.split_hz.standard_error,
        axis_deg: id.low_axis_deg.standard_error,
    };
    let [fl, fh] = plan.before.split.frequencies_hz;
    Ok(IdentifiedAccount {
        id,
        residual: b.residual_split(m, &errors, plan)?,
        record_frequency_hz: id.lynch[0] / (2.0 * std::f64::consts::PI),
        model_frequency_hz: (0.5 * (fl * fl + fh * fh)).sqrt(),
    })
}

/// The relative difference of the record's and the model's frequencies beyond which a warning
/// is printed.
const FREQUENCY_WARNING_AT: f64 = 0.01;

/// A warning when the record's frequency is not the model's: the plan converts the split to
/// masses with the model's modal mass.
pub(crate) fn frequency_warning(a: &IdentifiedAccount) -> Option<String> {
    let rel = a.record_frequency_hz / a.model_frequency_hz - 1.0;
    (rel.abs() > FREQUENCY_WARNING_AT).then(|| {
        format!(
            "hrg trim: warning: the record's frequency {} Hz is {} from the model resonator's {} \
             Hz: the planned masses are the model's; give the resonator options of the measured \
             resonator",
            float(a.record_frequency_hz, 7),
            percent(rel),
            float(a.model_frequency_hz, 7)
        )
    })
}

/// The method of the propagation, as the JSON states it.
const PROPAGATION: &str = "first order (the delta method) through the identification of the \
    equivalent 2n-th harmonic and the plan: the errors move the true anisotropic mass by \
    delta z = e^{i 2n axis} (d'(split) delta_split + i 2n d delta_axis); the planned removals \
    leave r0 + delta z; standard_error_hz = s'(|r0|) sqrt((d' sigma_split)^2 + (2n d \
    sigma_axis)^2), whatever the correlation of the two errors; bound_hz = predicted_hz + 3 \
    standard_error_hz, which holds with a probability of at least 0.9973 for Gaussian errors";

/// The lines of a plan from `--identified`: the residual split with the errors, and the
/// frequencies.
pub(crate) fn identified_lines(a: &IdentifiedAccount, cancelled: bool) -> String {
    let r = &a.residual;
    // a split cancelled to round-off is predicted as 0 (its digits are those of the round-off)
    let predicted = with_error(
        if cancelled { 0.0 } else { r.predicted_hz },
        r.standard_error_hz,
        "Hz",
    );
    let mut s = hrg_derivations::render::wrap(
        &format!(
            "  with the identified errors   split after {}, < {} Hz at {}σ (σ: {} Hz from \
             the split's error, {} Hz from the axis'; first order, holds with at least {} for \
             Gaussian errors)",
            predicted,
            float(r.bound_hz, 3),
            r.bound_standard_errors,
            float(r.from_split_error_hz, 3),
            float(r.from_axis_error_hz, 3),
            percent(r.bound_coverage),
        ),
        INDENT,
    );
    s.push_str(&format!(
        "  frequency: record, model     {} Hz, {} Hz ({} apart)\n",
        float(a.record_frequency_hz, 7),
        float(a.model_frequency_hz, 7),
        percent((a.record_frequency_hz / a.model_frequency_hz - 1.0).abs())
    ));
    s
}

/// The JSON of a plan's `--identified` account.
#[derive(Serialize, JsonSchema)]
struct IdentifiedJson<'a> {
    file: &'a str,
    split_hz: f64,
    split_standard_error_hz: f64,
    low_axis_deg: f64,
    low_axis_standard_error_deg: f64,
    record_frequency_hz: f64,
    model_frequency_hz: f64,
    residual_split: ResidualSplit,
    propagation: &'static str,
}

fn identified_json<'a>(a: &IdentifiedAccount<'a>) -> IdentifiedJson<'a> {
    IdentifiedJson {
        file: &a.id.file,
        split_hz: a.id.split_hz.value,
        split_standard_error_hz: a.id.split_hz.standard_error,
        low_axis_deg: a.id.low_axis_deg.value,
        low_axis_standard_error_deg: a.id.low_axis_deg.standard_error,
        record_frequency_hz: a.record_frequency_hz,
        model_frequency_hz: a.model_frequency_hz,
        residual_split: a.residual,
        propagation: PROPAGATION,
    }
}

/// The lower-frequency axis of a recomputed split, or why there is none (a short form for the
/// text and the reason for the JSON): a split that is zero (degenerate modes) or, after the
/// trim (`verdict`), cancelled to round-off has no axis (the eigen-solver's axis is then that of
/// the round-off, not of the resonator).
fn low_frequency_axis(
    x: &hrg_model::frequency_split::SplitResult,
    verdict: Option<&hrg_balancing::cancellation::Residual>,
) -> Result<f64, (&'static str, String)> {
    if x.degenerate || x.frequency_split_hz == 0.0 {
        Err((
            "no split",
            "the two frequencies are equal: no axis exists".into(),
        ))
    } else if let Some(v) = verdict.filter(|v| v.cancelled()) {
        Err((
            "split at round-off",
            format!(
                "the split is at round-off, < {:.1e} Hz: no axis exists",
                v.bound()
            ),
        ))
    } else {
        Ok(x.low_frequency_axis_deg)
    }
}

/// The JSON of a plan: the request, the removals, before and after, and the verdicts.
fn plan_json<'a>(
    r: &Resonator,
    imp: &'a Imperfection,
    req: &PlanRequest,
    plan: &'a Plan,
    chosen: bool,
    account: Option<&IdentifiedAccount<'a>>,
) -> PlanJson<'a> {
    let c = &plan.cancellation;
    let stem_load = c
        .harmonics
        .iter()
        .map(|h| HarmonicJson {
            harmonic: h.harmonic,
            requested: h.requested,
            cancelled: h.cancelled(),
            loads: LOADS
                .iter()
                .zip(&h.loads)
                .map(|((quantity, unit), x)| LoadJson {
                    quantity,
                    unit,
                    before: x.before,
                    after: x.after,
                    cancelled_below: x.bound(),
                    cancelled: x.cancelled(),
                    left_fraction: x.fraction_left(),
                })
                .collect(),
        })
        .collect();
    let before_axis = low_frequency_axis(&plan.before.split, None);
    let after_axis = low_frequency_axis(&plan.after.split, Some(&c.split));
    PlanJson {
        mode: r.mode,
        imperfection: imp,
        sites: req.sites.len(),
        site_rings: ring_groups(&req.sites)
            .into_iter()
            .map(|(theta_deg, sites)| RingJson { theta_deg, sites })
            .collect(),
        second_ring_chosen_by_planner: chosen,
        max_removal_kg: plan.max_removal_kg,
        harmonics_requested: &plan.harmonics_requested,
        harmonics_cancelled: c.harmonics_cancelled(),
        harmonics_not_cancelled: c.harmonics_not_cancelled(),
        split_cancelled: c.split.cancelled() && !c.split.nothing(),
        split_left_fraction: c.split.fraction_left(),
        cancellation_tolerance: CANCELLED_BELOW,
        cancellation_rule: CANCELLATION_RULE,
        removals: &plan.removals,
        total_removed_kg: plan.total_removed_kg,
        sites_at_limit: plan.sites_at_limit,
        split_before_hz: plan.before.split.frequency_split_hz,
        split_after_hz: plan.after.split.frequency_split_hz,
        low_frequency_axis_before_deg: before_axis.as_ref().ok().copied(),
        low_frequency_axis_before_reason: before_axis.err().map(|(_, why)| why),
        low_frequency_axis_after_deg: after_axis.as_ref().ok().copied(),
        low_frequency_axis_after_reason: after_axis.err().map(|(_, why)| why),
        unbalance_before: &plan.before.unbalance,
        unbalance_after: &plan.after.unbalance,
        unbalance_unit: "force per unit modal acceleration p̈ (kg = N per m/s²), maximised over the standing-wave orientation; moments about the pole in kg m",
        stem_load,
        identified: account.map(identified_json),
    }
}

/// The sites grouped by latitude, in order of appearance: `(θ, count)`.
fn ring_groups(sites: &[Site]) -> Vec<(f64, usize)> {
    let mut out: Vec<(f64, usize)> = Vec::new();
    for x in sites {
        match out.iter_mut().find(|(t, _)| *t == x.theta_deg) {
            Some((_, c)) => *c += 1,
            None => out.push((x.theta_deg, 1)),
        }
    }
    out
}

fn header(
    r: &Resonator,
    imp: &Imperfection,
    identified: Option<&DensityHarmonic>,
    b: &Balancer,
    req: &PlanRequest,
    chosen: bool,
) -> String {
    let n = r.mode;
    let mut s = format!(
        "Trimming, mode n = {n}, pole angle {}°\n",
        render::input(r.pole_angle_deg)
    );
    match (&imp.measurement, identified) {
        (Some(_), Some(h)) if imp.identified.is_some() => {
            let id = imp.identified.as_ref().expect("checked");
            s.push_str(&hrg_derivations::render::wrap(
                &format!(
                    "  measured (hrg identify)      Δf = {}, lower-frequency axis {} ({})",
                    with_error(id.split_hz.value, id.split_hz.standard_error, "Hz"),
                    with_error(id.low_axis_deg.value, id.low_axis_deg.standard_error, "°"),
                    id.file
                ),
                INDENT,
            ));
            s.push_str(&identified_harmonic(n, h));
        }
        (Some(m), Some(h)) => {
            s.push_str(&format!(
                "  measured                     Δf = {} Hz, lower-frequency axis {}°\n",
                render::input(m.split_hz),
                render::input(m.low_axis_deg),
            ));
            s.push_str(&identified_harmonic(n, h));
        }
        _ => {
            let mut parts: Vec<String> = imp
                .mass_harmonics
                .iter()
                .map(|h| {
                    format!(
                        "ε_{} = {} at {}°",
                        h.order,
                        render::input(h.amplitude),
                        render::input(h.phase_deg)
                    )
                })
                .collect();
            parts.extend(imp.point_masses.iter().map(|p| {
                format!(
                    "{} kg at (θ, φ) = ({}°, {}°)",
                    render::input(p.mass_kg),
                    render::input(p.theta_deg),
                    render::input(p.phi_deg)
                )
            }));
            if parts.is_empty() {
                parts.push("none (a uniform resonator)".into());
            }
            s.push_str(&format!(
                "  imperfection                 {}\n",
                parts.join(", ")
            ));
        }
    }
    // the bound as given, or the site's share of the shell to 6 significant digits
    let cap = match req.max_removal_kg {
        Some(given) => render::input(given),
        None => hrg_model::error::bound(b.site_capacity(req.sites.len())),
    };
    let groups = ring_groups(&req.sites);
    let at = match groups.as_slice() {
        [(theta, _)] => format!(" at θ = {}°", render::input(*theta)),
        // rings: each latitude with its count, when the file or the rings keep them apart
        g if g.len() <= MAX_RINGS => {
            let parts: Vec<String> = g
                .iter()
                .map(|(t, c)| format!("{c} at θ = {}°", grid(*t)))
                .collect();
            format!(
                ": {}{}",
                parts.join(" and "),
                if chosen {
                    " (the second latitude chosen by the planner: the least mass removed)"
                } else {
                    ""
                }
            )
        }
        _ => String::new(),
    };
    s.push_str(&hrg_derivations::render::wrap(
        &format!(
            "  sites                        {}{at}, at most {cap} kg removed from each",
            req.sites.len(),
        ),
        INDENT,
    ));
    s
}

/// The lines of the equivalent harmonic of a measurement, and what a measurement cannot see.
fn identified_harmonic(n: u32, h: &DensityHarmonic) -> String {
    format!(
        "  identified                   ε_{} = {} at {}° (the equivalent {}th harmonic)\n  \
         (a measurement does not observe ε₀, the harmonics 1..{} or discrete masses)\n",
        2 * n,
        num(h.amplitude),
        grid(h.phase_deg),
        2 * n,
        2 * n - 1
    )
}

/// The indentation of a continued value in the text.
const INDENT: &str = "                               ";

/// `x` as a percentage to 6 significant digits (`4.30638 %`).
fn percent(x: f64) -> String {
    format!("{} %", hrg_model::error::bound(100.0 * x))
}

/// The value after trimming as printed: the bound when cancelled (round-off digits differ
/// between platforms), the number otherwise.
fn after_value(x: &Residual) -> String {
    if x.cancelled() && !x.nothing() {
        format!("< {:.1e}", x.bound())
    } else {
        num(x.after)
    }
}

/// What is left of a quantity, in words: cancelled, the fraction left, or made by the
/// removals where there was nothing before.
fn left(x: &Residual) -> String {
    match (x.cancelled(), x.fraction_left()) {
        (true, _) => "cancelled".into(),
        (false, Some(f)) => format!("{} left", percent(f)),
        (false, None) => "made by the removals".into(),
    }
}

/// The stem load per harmonic before and after, recomputed, and what is left of each.
fn unbalance_lines(s: &mut String, c: &Cancellation) {
    s.push_str("  stem load per harmonic (per unit modal acceleration, largest over the wave orientation):\n");
    s.push_str(
        "      k  quantity                     before            after (recomputed)  left\n",
    );
    let mut rows = 0;
    for h in &c.harmonics {
        for ((name, unit), x) in LOADS.iter().zip(&h.loads) {
            if x.before == 0.0 && x.after == 0.0 {
                continue;
            }
            rows += 1;
            s.push_str(&format!(
                "  {:>5}  {:<27}  {:<16}  {:<18}  {}\n",
                h.harmonic,
                format!("{name} ({unit})"),
                num(x.before),
                after_value(x),
                left(x)
            ));
        }
    }
    if rows == 0 {
        s.push_str("         none (no harmonic loads the stem, before or after)\n");
    }
}

/// The verdict lines: what is cancelled, what is not and why, and the tolerance; all decided
/// from the recomputed resonator ([`Cancellation`]).
fn verdict_lines(n: u32, p: &Plan, one_latitude: bool) -> String {
    let c = &p.cancellation;
    let (mut done, mut missed, mut nothing) = (Vec::new(), Vec::new(), Vec::new());
    let split = format!("the {}th harmonic (the split)", 2 * n);
    match (
        c.split.nothing(),
        c.split.cancelled(),
        c.split.fraction_left(),
    ) {
        (true, _, _) => nothing.push(format!("the {}th harmonic (no split before)", 2 * n)),
        (false, true, _) => done.push(split),
        (false, false, f) => missed.push(format!(
            "{split}: {}{}",
            f.map_or("made by the removals".into(), |f| format!(
                "{} left",
                percent(f)
            )),
            if p.sites_at_limit > 0 {
                ", the bound per site binds (--max-removal)"
            } else {
                ""
            }
        )),
    }
    let requested = || c.harmonics.iter().filter(|h| h.requested);
    let list = |ks: Vec<u32>| {
        let ks: Vec<String> = ks.iter().map(u32::to_string).collect();
        format!(
            "the stem load of harmonic{} {}",
            if ks.len() == 1 { "" } else { "s" },
            ks.join(", ")
        )
    };
    let cancelled: Vec<u32> = requested()
        .filter(|h| h.cancelled() && !h.loads.iter().all(Residual::nothing))
        .map(|h| h.harmonic)
        .collect();
    if !cancelled.is_empty() {
        done.push(list(cancelled));
    }
    for h in requested() {
        if h.cancelled() && h.loads.iter().all(Residual::nothing) {
            nothing.push(format!("harmonic {} (no stem load before)", h.harmonic));
        }
        if let Some(w) = h.worst() {
            let x = &h.loads[w];
            missed.push(match x.fraction_left() {
                Some(f) => format!(
                    "harmonic {}: {} of its {} left",
                    h.harmonic,
                    percent(f),
                    LOADS[w].0
                ),
                None => format!(
                    "harmonic {}: its {}, {} {}, is made by the removals",
                    h.harmonic,
                    LOADS[w].0,
                    num(x.after),
                    LOADS[w].1
                ),
            });
        }
    }
    let mut s = String::new();
    let mut line = |label: &str, text: String| {
        s.push_str(&hrg_derivations::render::wrap(
            &format!("  {label:<29}{text}"),
            INDENT,
        ));
    };
    if !done.is_empty() {
        line("cancelled", done.join("; "));
    }
    if !missed.is_empty() {
        line("not cancelled", missed.join("; "));
    }
    if !nothing.is_empty() {
        line("nothing to cancel", nothing.join("; "));
    }
    if one_latitude && !c.harmonics_not_cancelled().is_empty() {
        line(
            "",
            "(one latitude cannot cancel a harmonic's force and its moment together: give two, \
             --site-theta-deg 90,60, or leave --site-theta-deg out for a second ring chosen by the \
             planner)"
                .into(),
        );
    }
    line(
        "",
        format!(
            "(cancelled: recomputed with the removals, at most {CANCELLED_BELOW:e} of the larger \
             of the value before and the sum of what each removal makes alone)"
        ),
    );
    s
}

/// What the text of a plan shows.
struct PlanView<'a> {
    imp: &'a Imperfection,
    identified: Option<&'a DensityHarmonic>,
    req: &'a PlanRequest,
    plan: &'a Plan,
    chosen: bool,
    account: Option<&'a IdentifiedAccount<'a>>,
}

fn plan_text(r: &Resonator, b: &Balancer, v: &PlanView) -> String {
    let (req, p) = (v.req, v.plan);
    let mut s = header(r, v.imp, v.identified, b, req, v.chosen);
    let one_latitude = ring_groups(&req.sites).len() == 1;
    s.push_str(&verdict_lines(r.mode, p, one_latitude));
    s.push_str("  removals   site   θ (°)      φ (°)      mass (kg)\n");
    for x in &p.removals {
        s.push_str(&format!(
            "  {:>14}   {:<9}  {:<9}  {}\n",
            x.site,
            grid(x.theta_deg),
            grid(x.phi_deg),
            num(x.mass_kg)
        ));
    }
    if p.removals.is_empty() {
        s.push_str("             none\n");
    }
    s.push_str(&format!(
        "  total removed                {} kg ({} at the limit)\n",
        num(p.total_removed_kg),
        match p.sites_at_limit {
            0 => "no site".to_string(),
            1 => "1 site".to_string(),
            k => format!("{k} sites"),
        }
    ));
    let split = &p.cancellation.split;
    let after = if split.nothing() {
        "0 Hz (recomputed from scratch)".to_string()
    } else if split.cancelled() {
        format!(
            "< {:.1e} Hz (round-off; recomputed from scratch)",
            split.bound()
        )
    } else {
        format!("{} Hz (after: recomputed from scratch)", num(split.after))
    };
    s.push_str(&format!(
        "  split Δf: before, after      {} Hz, {after}\n",
        num(split.before),
    ));
    if let Some(a) = v.account {
        s.push_str(&identified_lines(a, split.cancelled()));
    }
    let axis = |x, verdict| match low_frequency_axis(x, verdict) {
        Ok(a) => format!("{}°", grid(a)),
        Err((short, _)) => format!("none ({short})"),
    };
    s.push_str(&format!(
        "  lower-frequency axis         {} before, {} after\n",
        axis(&p.before.split, None),
        axis(&p.after.split, Some(split))
    ));
    unbalance_lines(&mut s, &p.cancellation);
    s
}

fn yield_output(
    r: &Resonator,
    b: &Balancer,
    cfg: &YieldConfig,
    res: &hrg_balancing::process::YieldResult,
    as_json: bool,
) -> Result<String, CliError> {
    if as_json {
        return json(&YieldJson {
            mode: r.mode,
            config: cfg,
            result: res,
        });
    }
    let p = &cfg.process;
    let cap = match p.max_removal_kg {
        Some(given) => render::input(given),
        None => hrg_model::error::bound(b.site_capacity(p.sites.len())),
    };
    let mut s = format!(
        "Trimming yield: {} resonators, mode n = {}, seed {}\n  \
         relative amplitude ε_{} uniform in [0, {}], with a uniform phase\n  \
         {} cycles at {} sites, at most {} kg removed from each\n  \
         measurement noise {} Hz, removal error {} (relative)\n",
        res.samples,
        r.mode,
        p.seed,
        2 * r.mode,
        render::input(cfg.max_amplitude),
        p.cycles,
        p.sites.len(),
        cap,
        render::input(p.noise_hz),
        render::input(p.removal_error),
    );
    s.push_str(&format!(
        "  cycle  yield (Δf < {} Hz)  median Δf (Hz)    90% Δf (Hz)       mean removed (kg)\n",
        render::input(cfg.target_split_hz)
    ));
    for row in &res.rows {
        s.push_str(&format!(
            "  {:>5}  {:<18}  {:<16}  {:<16}  {}\n",
            row.cycle,
            grid(row.yield_fraction),
            num(row.median_split_hz),
            num(row.p90_split_hz),
            num(row.mean_removed_kg)
        ));
    }
    Ok(s)
}
