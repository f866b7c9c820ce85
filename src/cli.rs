//! Argument parsing and the commands.

use crate::models::ModelArg;
use clap::{Args, Parser, Subcommand, ValueEnum};
use hrg_derivations::section4::Imperfections;
use hrg_derivations::{Format, render};
use hrg_model::density::DensityHarmonic;
use hrg_model::point_mass::PointMass;
use hrg_model::{ModelError, Resonator};
use std::fmt;
use std::path::PathBuf;

const ABOUT: &str = "Exact, step-by-step derivation of the motion equations of the hemispherical \
resonator gyroscope (Huo, Ren, Yi & Wang 2020): natural frequency, precession factor, and the \
frequency split caused by mass non-uniformity.\n\n\
Modal coordinates p, q are normalised so that the rim meridional amplitude is 1 (U(π/2) = 1).\n\
With no command, `hrg` prints every step of the ideal-resonator derivation (`hrg derive`) for \
the resonator options given, or for the built-in default resonator.";

/// The command line.
#[derive(Parser, Debug)]
#[command(name = "hrg", version, about = ABOUT, long_about = ABOUT)]
pub struct Cli {
    /// What to do (default: derive).
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Resonator (used when no command is given).
    #[command(flatten)]
    pub resonator: ResonatorArgs,
}

/// The commands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Every step of the derivation, as equations, with numbers.
    Derive {
        /// Resonator.
        #[command(flatten)]
        resonator: ResonatorArgs,
        /// Imperfections (when given, the steps of paper §4 follow those of §3).
        #[command(flatten)]
        imperfections: ImperfectionArgs,
        /// Output format.
        #[arg(long, value_enum, default_value_t = FormatArg::Text)]
        format: FormatArg,
        /// Shell model whose steps to show (default: the paper's inextensional model).
        #[arg(long, value_enum)]
        model: Option<ModelArg>,
    },
    /// The frequency split of a resonator with mass non-uniformity and point masses.
    Split {
        /// Resonator.
        #[command(flatten)]
        resonator: ResonatorArgs,
        /// Imperfections.
        #[command(flatten)]
        imperfections: ImperfectionArgs,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
        /// Shell model whose mass-matrix forms, K and stiffness to use (default inextensional).
        #[arg(long, value_enum)]
        model: Option<ModelArg>,
    },
    /// Regenerates the documentation (Markdown, SVG figures with CSV, offline HTML) from the steps.
    Docs {
        /// Output directory.
        #[arg(long, default_value = "docs")]
        out: PathBuf,
    },
    /// Monte Carlo study of the split over random density harmonics.
    Montecarlo {
        /// Resonator.
        #[command(flatten)]
        resonator: ResonatorArgs,
        /// Number of resonators.
        #[arg(long, default_value_t = 1_000_000)]
        samples: usize,
        /// Harmonic amplitudes are uniform in [0, MAX_AMPLITUDE].
        #[arg(long, default_value_t = 1e-3)]
        max_amplitude: f64,
        /// Highest harmonic order drawn (default 2n + 2).
        #[arg(long)]
        harmonics: Option<u32>,
        /// Seed of the random generator.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Histogram bins.
        #[arg(long, default_value_t = 30)]
        bins: usize,
        /// Threads (0: all cores).
        #[arg(long, default_value_t = 0)]
        threads: usize,
        /// Also write the histogram as CSV to this file.
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// Print one JSON object instead of the histogram.
        #[arg(long)]
        json: bool,
        /// Shell model whose split coefficient to use (default inextensional).
        #[arg(long, value_enum)]
        model: Option<ModelArg>,
    },
    /// The ideal resonator's results: f₀, K and the coefficients.
    Frequency {
        /// Resonator.
        #[command(flatten)]
        resonator: ResonatorArgs,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
        /// Shell model: inextensional (default, the paper's), kirchhoff-love, shear-deformable, or all side by side.
        #[arg(long, value_enum)]
        model: Option<ModelArg>,
    },
}

/// Output formats of `derive`.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum FormatArg {
    /// Plain text.
    Text,
    /// LaTeX.
    Latex,
    /// Markdown with GitHub math.
    Markdown,
}

/// The resonator options; each overrides the default (or the file).
#[derive(Args, Debug, Clone, Default)]
pub struct ResonatorArgs {
    /// Resonator file (TOML, keys as the options with underscores: radius = 0.015).
    #[arg(long, value_name = "FILE.toml", global = true)]
    pub resonator: Option<PathBuf>,
    /// Mid-surface radius R, m, 1e-4 <= R <= 10 (default 0.015).
    #[arg(long, value_name = "M", global = true, allow_negative_numbers = true)]
    pub radius: Option<f64>,
    /// Wall thickness h, m, 0 < h <= R/5 (default 0.001).
    #[arg(long, value_name = "M", global = true, allow_negative_numbers = true)]
    pub thickness: Option<f64>,
    /// Young's modulus E, Pa, 1e6 <= E <= 1e13 (default 76.7e9).
    #[arg(long, value_name = "PA", global = true, allow_negative_numbers = true)]
    pub youngs_modulus: Option<f64>,
    /// Poisson's ratio ν, -1 < ν < 0.5 (default 0.17).
    #[arg(long, value_name = "X", global = true, allow_negative_numbers = true)]
    pub poisson_ratio: Option<f64>,
    /// Density ρ, kg/m³, 1 <= ρ <= 1e5 (default 2200).
    #[arg(
        long,
        value_name = "KG_PER_M3",
        global = true,
        allow_negative_numbers = true
    )]
    pub density: Option<f64>,
    /// Pole (stem) angle θ₀, degrees, 0 <= θ₀ <= 80 (default 0).
    #[arg(long, value_name = "DEG", global = true, allow_negative_numbers = true)]
    pub pole_angle_deg: Option<f64>,
    /// Mode number n, 2 <= n <= 12 (default 2).
    #[arg(long, value_name = "N", global = true, allow_negative_numbers = true)]
    pub mode: Option<i64>,
    /// Quality factor Q, 1 <= Q <= 1e12 (default: no damping).
    #[arg(long, value_name = "Q", global = true, allow_negative_numbers = true)]
    pub quality_factor: Option<f64>,
}

/// Imperfections of the resonator (repeatable options).
#[derive(Args, Debug, Clone, Default)]
pub struct ImperfectionArgs {
    /// A density harmonic ε_k cos k(φ - φ_k): order k >= 0, relative amplitude |ε_k| < 1,
    /// phase φ_k in degrees (default 0). Repeatable.
    #[arg(
        long = "mass-harmonic",
        value_name = "K,AMP[,PHASE_DEG]",
        allow_hyphen_values = true
    )]
    pub mass_harmonic: Vec<String>,
    /// A point mass added (KG > 0) or removed (KG < 0) at (θ, φ) in degrees. Repeatable.
    #[arg(
        long = "point-mass",
        value_name = "KG,THETA_DEG,PHI_DEG",
        allow_hyphen_values = true
    )]
    pub point_mass: Vec<String>,
    /// Case rate Ω, rad/s (for the eigenvalues with rotation).
    #[arg(long, value_name = "RAD_PER_S", allow_negative_numbers = true)]
    pub rate: Option<f64>,
}

fn numbers(
    option: &str,
    text: &str,
    min: usize,
    max: usize,
    form: &str,
) -> Result<Vec<f64>, CliError> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() < min || parts.len() > max {
        return Err(input_error(format!(
            "invalid {option} {text}: expected {form}"
        )));
    }
    parts
        .iter()
        .map(|p| {
            p.parse::<f64>().map_err(|_| {
                input_error(format!(
                    "invalid {option} {text}: '{p}' is not a number (expected {form})"
                ))
            })
        })
        .collect()
}

impl ImperfectionArgs {
    /// Parses and validates the imperfections for a resonator.
    pub fn resolve(&self, r: &Resonator) -> Result<Imperfections, CliError> {
        let mut harmonics = Vec::new();
        for h in &self.mass_harmonic {
            let v = numbers("--mass-harmonic", h, 2, 3, "K,AMP[,PHASE_DEG]")?;
            let k = v[0];
            if !(k.is_finite() && k >= 0.0 && k.fract() == 0.0 && k <= 1000.0) {
                return Err(input_error(format!(
                    "invalid --mass-harmonic {h}: allowed range is an integer harmonic index 0 <= k <= 1000"
                )));
            }
            harmonics.push(DensityHarmonic {
                order: k as u32,
                amplitude: v[1],
                phase_deg: v.get(2).copied().unwrap_or(0.0),
            });
        }
        let mut point_masses = Vec::new();
        for p in &self.point_mass {
            let v = numbers("--point-mass", p, 3, 3, "KG,THETA_DEG,PHI_DEG")?;
            point_masses.push(PointMass {
                mass_kg: v[0],
                theta_deg: v[1],
                phi_deg: v[2],
            });
        }
        let imp = Imperfections {
            harmonics,
            point_masses,
            rate: self.rate.unwrap_or(0.0),
        };
        imp.validate(r).map_err(CliError::from)?;
        Ok(imp)
    }
}

/// A command-line error: the message is one line; the exit status is 2 for bad input.
#[derive(Debug)]
pub struct CliError {
    /// One line.
    pub message: String,
    /// Exit status.
    pub status: i32,
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

fn option_name(field: &str) -> String {
    format!("--{}", field.replace('_', "-"))
}

impl From<ModelError> for CliError {
    fn from(e: ModelError) -> Self {
        match e {
            ModelError::Parameter {
                field,
                value,
                allowed,
            } => CliError {
                message: format!(
                    "invalid {} ({}) = {value}: allowed range is {allowed}",
                    option_name(&field),
                    field
                ),
                status: 2,
            },
            other => CliError {
                message: other.to_string(),
                status: 1,
            },
        }
    }
}

/// A bad-input error (exit status 2).
pub fn input_error(message: String) -> CliError {
    CliError { message, status: 2 }
}

impl ResonatorArgs {
    /// `true` when any option is given.
    pub fn is_set(&self) -> bool {
        self.resonator.is_some()
            || self.radius.is_some()
            || self.thickness.is_some()
            || self.youngs_modulus.is_some()
            || self.poisson_ratio.is_some()
            || self.density.is_some()
            || self.pole_angle_deg.is_some()
            || self.mode.is_some()
            || self.quality_factor.is_some()
    }

    /// The resonator: the default, then the file, then each option; validated.
    pub fn resolve(&self) -> Result<Resonator, CliError> {
        let mut r = match &self.resonator {
            Some(path) => {
                let text = std::fs::read_to_string(path).map_err(|e| {
                    input_error(format!("cannot read --resonator {}: {e}", path.display()))
                })?;
                Resonator::from_toml(&text).map_err(|e| {
                    input_error(format!("invalid resonator file {}: {e}", path.display()))
                })?
            }
            None => Resonator::default(),
        };
        let set = |dst: &mut f64, v: Option<f64>| {
            if let Some(x) = v {
                *dst = x;
            }
        };
        set(&mut r.radius, self.radius);
        set(&mut r.thickness, self.thickness);
        set(&mut r.youngs_modulus, self.youngs_modulus);
        set(&mut r.poisson_ratio, self.poisson_ratio);
        set(&mut r.density, self.density);
        set(&mut r.pole_angle_deg, self.pole_angle_deg);
        if let Some(n) = self.mode {
            r.mode = u32::try_from(n).map_err(|_| {
                CliError::from(ModelError::Parameter {
                    field: "mode".into(),
                    value: n.to_string(),
                    allowed: format!("an integer 2 <= mode <= {}", hrg_model::resonator::MAX_MODE),
                })
            })?;
        }
        if self.quality_factor.is_some() {
            r.quality_factor = self.quality_factor;
        }
        r.validate()?;
        Ok(r)
    }
}

fn format_of(f: FormatArg) -> Format {
    match f {
        FormatArg::Text => Format::Text,
        FormatArg::Latex => Format::Latex,
        FormatArg::Markdown => Format::Markdown,
    }
}

/// Runs the command line and returns what to print on standard output (nothing is printed
/// before the whole result exists, so an error leaves no partial output).
pub fn run(cli: &Cli) -> Result<String, CliError> {
    match &cli.command {
        None => derive(
            &cli.resonator,
            &ImperfectionArgs::default(),
            FormatArg::Text,
            None,
        ),
        Some(Command::Derive {
            resonator,
            imperfections,
            format,
            model,
        }) => {
            let merged = merge(&cli.resonator, resonator);
            derive(&merged, imperfections, *format, *model)
        }
        Some(Command::Split {
            resonator,
            imperfections,
            json,
            model,
        }) => {
            let merged = merge(&cli.resonator, resonator);
            let m = model.map_or(Ok(hrg_shells::Model::Inextensional), |m| m.single("split"))?;
            crate::split::split(&merged.resolve()?, imperfections, *json, m)
        }
        Some(Command::Docs { out }) => {
            if cli.resonator.is_set() {
                return Err(input_error(
                    "hrg docs documents the built-in default resonator; remove the resonator options".into(),
                ));
            }
            let files = hrg_docs::site::generate().map_err(|e| CliError {
                message: e,
                status: 1,
            })?;
            hrg_docs::site::write(out, &files).map_err(|e| CliError {
                message: e,
                status: 1,
            })?;
            Ok(format!(
                "wrote {} files under {}\n",
                files.len(),
                out.display()
            ))
        }
        Some(Command::Montecarlo {
            resonator,
            samples,
            max_amplitude,
            harmonics,
            seed,
            bins,
            threads,
            csv,
            json,
            model,
        }) => {
            let merged = merge(&cli.resonator, resonator);
            let r = merged.resolve()?;
            let m = model.map_or(Ok(hrg_shells::Model::Inextensional), |m| {
                m.single("montecarlo")
            })?;
            let cfg = hrg_model::montecarlo::Config {
                samples: *samples,
                max_amplitude: *max_amplitude,
                kmax: harmonics.unwrap_or(2 * r.mode + 2),
                seed: *seed,
                bins: *bins,
                threads: *threads,
            };
            crate::split::montecarlo(&r, &cfg, csv.as_deref(), *json, m)
        }
        Some(Command::Frequency {
            resonator,
            json,
            model,
        }) => {
            let merged = merge(&cli.resonator, resonator);
            frequency(&merged, *json, *model)
        }
    }
}

fn merge(a: &ResonatorArgs, b: &ResonatorArgs) -> ResonatorArgs {
    ResonatorArgs {
        resonator: b.resonator.clone().or_else(|| a.resonator.clone()),
        radius: b.radius.or(a.radius),
        thickness: b.thickness.or(a.thickness),
        youngs_modulus: b.youngs_modulus.or(a.youngs_modulus),
        poisson_ratio: b.poisson_ratio.or(a.poisson_ratio),
        density: b.density.or(a.density),
        pole_angle_deg: b.pole_angle_deg.or(a.pole_angle_deg),
        mode: b.mode.or(a.mode),
        quality_factor: b.quality_factor.or(a.quality_factor),
    }
}

fn derive(
    args: &ResonatorArgs,
    imp: &ImperfectionArgs,
    format: FormatArg,
    model: Option<ModelArg>,
) -> Result<String, CliError> {
    let r = args.resolve()?;
    let imp = imp.resolve(&r)?;
    if let Some(m) = model.filter(|m| *m != ModelArg::Inextensional) {
        if !imp.is_empty() {
            return Err(input_error(
                "invalid --model with imperfections: hrg derive --model kirchhoff-love|shear-deformable|all shows the ideal resonator's shell-model steps (remove --mass-harmonic, --point-mass, --rate)".into(),
            ));
        }
        let mut out = String::new();
        for (i, sm) in m
            .models()
            .into_iter()
            .filter(|x| *x != hrg_shells::Model::Inextensional)
            .enumerate()
        {
            if i > 0 {
                out.push('\n');
            }
            let d = hrg_derivations::shells::derivation(&r, sm)?;
            out.push_str(&render::derivation(&d, format_of(format)));
        }
        return Ok(out);
    }
    let d = hrg_derivations::section3::ideal(&r)?;
    let mut out = render::derivation(&d, format_of(format));
    if !imp.is_empty() {
        let d4 = hrg_derivations::section4::imperfect(&r, &imp)?;
        out.push('\n');
        out.push_str(&render::derivation(&d4, format_of(format)));
    }
    Ok(out)
}

fn frequency(
    args: &ResonatorArgs,
    json: bool,
    model: Option<ModelArg>,
) -> Result<String, CliError> {
    let r = args.resolve()?;
    let d = hrg_model::derive(r.mode, r.pole_angle_deg)?;
    let res = d.coefficients().evaluate(&r);
    let models = match model {
        Some(m) => Some(crate::models::results(&r, &m.models())?),
        None => None,
    };
    if json {
        let doc = crate::output::frequency(&d, &r, &res);
        let mut value = serde_json::to_value(&doc).map_err(|e| CliError {
            message: e.to_string(),
            status: 1,
        })?;
        if let (Some(ms), Some(obj)) = (&models, value.as_object_mut()) {
            obj.insert("models".into(), crate::models::json(ms)?);
        }
        let mut s = serde_json::to_string_pretty(&value).map_err(|e| CliError {
            message: e.to_string(),
            status: 1,
        })?;
        s.push('\n');
        return Ok(s);
    }
    if let (Some(ms), Some(m)) = (&models, model)
        && m != ModelArg::Inextensional
    {
        return Ok(crate::models::text(&r, ms));
    }
    let doc = crate::output::frequency(&d, &r, &res);
    let mut s = String::new();
    s.push_str(&format!(
        "Ideal resonator, mode n = {}, pole angle {}°\n",
        r.mode,
        render::input(r.pole_angle_deg)
    ));
    let line = |s: &mut String, name: &str, v: f64, unit: &str| {
        s.push_str(format!("  {name:<28} {} {unit}", render::num(v)).trim_end());
        s.push('\n');
    };
    line(
        &mut s,
        "natural frequency f₀",
        res.natural_frequency_hz,
        "Hz",
    );
    line(&mut s, "precession factor K", res.precession_factor, "");
    s.push_str(&format!(
        "  {:<28} {}\n",
        "K (exact)", doc.precession_factor_exact
    ));
    line(&mut s, "modal mass m", res.modal_mass_kg, "kg");
    line(
        &mut s,
        "modal stiffness k",
        res.modal_stiffness_n_per_m,
        "N/m",
    );
    line(
        &mut s,
        "gyroscopic coefficient G",
        res.gyroscopic_coefficient_kg,
        "kg",
    );
    line(
        &mut s,
        "centrifugal coefficient c",
        res.centrifugal_coefficient,
        "",
    );
    line(&mut s, "ring: K", doc.ring.precession_factor, "");
    line(&mut s, "ring: f", doc.ring.natural_frequency_hz, "Hz");
    for name in ["I_m", "I_g", "I_c", "I_k"] {
        let Some(i) = doc.integrals.get(name) else {
            continue;
        };
        s.push_str(&format!(
            "  {name:<28} {} = {}\n",
            render::num(i.value),
            i.exact
        ));
    }
    Ok(s)
}
