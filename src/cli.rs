//! Argument parsing and the commands.

use clap::{Args, Parser, Subcommand, ValueEnum};
use hrg_derivations::{Format, render};
use hrg_model::{ModelError, Resonator};
use std::fmt;
use std::path::PathBuf;

const ABOUT: &str = "Exact, step-by-step derivation of the motion equations of the hemispherical \
resonator gyroscope (Huo, Ren, Yi & Wang 2020): natural frequency, precession factor.\n\n\
Modal coordinates p, q are normalised so that the rim meridional amplitude is 1 (U(π/2) = 1).\n\
With no command, `hrg` runs `hrg derive` on the given (or the default) resonator.";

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
        /// Output format.
        #[arg(long, value_enum, default_value_t = FormatArg::Text)]
        format: FormatArg,
    },
    /// The ideal resonator's results: f₀, K and the coefficients.
    Frequency {
        /// Resonator.
        #[command(flatten)]
        resonator: ResonatorArgs,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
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
    /// Mid-surface radius R, m (default 0.015).
    #[arg(long, value_name = "M", global = true, allow_negative_numbers = true)]
    pub radius: Option<f64>,
    /// Wall thickness h, m (default 0.001).
    #[arg(long, value_name = "M", global = true, allow_negative_numbers = true)]
    pub thickness: Option<f64>,
    /// Young's modulus E, Pa (default 76.7e9).
    #[arg(long, value_name = "PA", global = true, allow_negative_numbers = true)]
    pub youngs_modulus: Option<f64>,
    /// Poisson's ratio ν, -1 < ν < 0.5 (default 0.17).
    #[arg(long, value_name = "X", global = true, allow_negative_numbers = true)]
    pub poisson_ratio: Option<f64>,
    /// Density ρ, kg/m³ (default 2200).
    #[arg(
        long,
        value_name = "KG_PER_M3",
        global = true,
        allow_negative_numbers = true
    )]
    pub density: Option<f64>,
    /// Pole (stem) angle θ₀, degrees, 0 <= θ₀ < 90 (default 0).
    #[arg(long, value_name = "DEG", global = true, allow_negative_numbers = true)]
    pub pole_angle_deg: Option<f64>,
    /// Mode number n >= 2 (default 2).
    #[arg(long, value_name = "N", global = true, allow_negative_numbers = true)]
    pub mode: Option<i64>,
    /// Quality factor Q > 0 (default: no damping).
    #[arg(long, value_name = "Q", global = true, allow_negative_numbers = true)]
    pub quality_factor: Option<f64>,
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

fn input_error(message: String) -> CliError {
    CliError { message, status: 2 }
}

impl ResonatorArgs {
    /// The resonator: the default, then the file, then each option; validated.
    pub fn resolve(&self) -> Result<Resonator, CliError> {
        let mut r = match &self.resonator {
            Some(path) => {
                let text = std::fs::read_to_string(path).map_err(|e| {
                    input_error(format!("cannot read --resonator {}: {e}", path.display()))
                })?;
                Resonator::from_toml(&text).map_err(|e| {
                    input_error(format!(
                        "invalid resonator file {}: {}",
                        path.display(),
                        e.lines().collect::<Vec<_>>().join(" ")
                    ))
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
        None => derive(&cli.resonator, FormatArg::Text),
        Some(Command::Derive { resonator, format }) => {
            let merged = merge(&cli.resonator, resonator);
            derive(&merged, *format)
        }
        Some(Command::Frequency { resonator, json }) => {
            let merged = merge(&cli.resonator, resonator);
            frequency(&merged, *json)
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

fn derive(args: &ResonatorArgs, format: FormatArg) -> Result<String, CliError> {
    let r = args.resolve()?;
    let d = hrg_derivations::section3::ideal(&r)?;
    Ok(render::derivation(&d, format_of(format)))
}

fn frequency(args: &ResonatorArgs, json: bool) -> Result<String, CliError> {
    let r = args.resolve()?;
    let d = hrg_model::derive(r.mode, r.pole_angle_deg)?;
    let res = d.coefficients().evaluate(&r);
    if json {
        let doc = crate::output::frequency(&d, &r, &res);
        let mut s = serde_json::to_string_pretty(&doc).map_err(|e| CliError {
            message: e.to_string(),
            status: 1,
        })?;
        s.push('\n');
        return Ok(s);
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
    for (name, i) in &doc.integrals {
        s.push_str(&format!(
            "  {name:<28} {} = {}\n",
            render::num(i.value),
            i.exact
        ));
    }
    Ok(s)
}
