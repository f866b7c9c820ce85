//! The command line: the options of every command (clap), their help layout, and the dispatch
//! of a parsed command line to the command's module.
//!
//! The argument groups that several commands share are in [`crate::options`], the error type
//! in [`crate::error`]; each command is a module of its own ([`crate::derive`](mod@crate::derive),
//! [`crate::frequency`], [`crate::split`], [`crate::trim`], [`crate::gyro`], [`crate::fem`],
//! [`crate::docs`]), which depends on those and not on this one. The text width and the wrapper
//! are the renderer's ([`hrg_derivations::render::WIDTH`], [`hrg_derivations::render::wrap()`]).

use crate::derive::FormatArg;
use crate::error::{CliError, input_error};
use crate::models::ModelArg;
use crate::options::{ImperfectionArgs, ResonatorArgs};
use crate::standard_streams::refuse_beside_json;
use clap::{Parser, Subcommand};
use hrg_derivations::render::WIDTH;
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
    /// Resonator (used when no command is given, or given before the command).
    #[command(flatten)]
    pub resonator: ResonatorArgs,
}

/// The clap command of [`Cli`] with the one help layout of every command: wrapped at
/// [`WIDTH`] columns, each option's help on the line below it, one blank line between
/// options (every command gets a long `--help`, so that `docs` and `fem`, whose options have
/// one-paragraph help, are laid out as the others are), and one style for the default: the
/// help text ends in `; default VALUE` (clap's own `[default: VALUE]` is not shown; where the
/// text does not state the default, clap's default value is appended in that style).
pub fn command() -> clap::Command {
    fn with_default(arg: clap::Arg) -> clap::Arg {
        let defaults: Vec<String> = arg
            .get_default_values()
            .iter()
            .map(|v| v.to_string_lossy().into_owned())
            .collect();
        if defaults.is_empty() || arg.is_hide_default_value_set() {
            return arg;
        }
        let default = format!("; default {}", defaults.join(","));
        let help = arg.get_help().map(ToString::to_string).unwrap_or_default();
        let long = arg.get_long_help().map(ToString::to_string);
        let mut arg = arg.hide_default_value(true);
        if !help.contains("; default ") {
            arg = arg.help(format!("{help}{default}"));
        }
        if let Some(long) = long.filter(|l| !l.contains("; default ")) {
            arg = arg.long_help(format!("{}{default}", long.trim_end()));
        }
        arg
    }
    fn layout(cmd: clap::Command) -> clap::Command {
        let about = cmd.get_about().cloned();
        let mut cmd = cmd
            .term_width(WIDTH)
            .max_term_width(WIDTH)
            .mut_args(with_default);
        if cmd.get_long_about().is_none()
            && let Some(a) = about
        {
            cmd = cmd.long_about(a);
        }
        let names: Vec<String> = cmd
            .get_subcommands()
            .map(|c| c.get_name().to_string())
            .collect();
        for name in names {
            cmd = cmd.mut_subcommand(name, layout);
        }
        cmd
    }
    layout(<Cli as clap::CommandFactory>::command())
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
        /// Output format
        #[arg(long, value_enum, default_value_t = FormatArg::Text)]
        format: FormatArg,
        /// Shell model whose steps to show; default inextensional (the paper's)
        #[arg(long, value_enum)]
        model: Option<ModelArg>,
        /// Print the steps as one JSON object (hrg schema derive gives its schema) instead of
        /// --format
        #[arg(long, conflicts_with = "format")]
        json: bool,
    },
    /// The frequency split of a resonator with mass non-uniformity and point masses.
    Split {
        /// Resonator.
        #[command(flatten)]
        resonator: ResonatorArgs,
        /// Imperfections.
        #[command(flatten)]
        imperfections: ImperfectionArgs,
        /// Print one JSON object
        #[arg(long)]
        json: bool,
        /// Shell model whose mass-matrix forms, K and stiffness to use; default inextensional
        #[arg(long, value_enum)]
        model: Option<ModelArg>,
    },
    /// Regenerates the documentation (Markdown, SVG figures with CSV, offline HTML) from the steps.
    Docs {
        /// Output directory (checked first, then written as a complete tree or not at all); a
        /// tree of files, so - (standard output) is refused
        #[arg(long, value_name = "DIR", default_value = "docs")]
        out: PathBuf,
    },
    /// Monte Carlo study of the split over random density harmonics.
    Montecarlo {
        /// Resonator.
        #[command(flatten)]
        resonator: ResonatorArgs,
        /// Number of resonators drawn; allowed range 1 <= COUNT <= 20000000
        #[arg(long, value_name = "COUNT", default_value_t = 1_000_000)]
        samples: usize,
        /// Largest relative amplitude ε of a density harmonic (each uniform in [0,
        /// REL_AMPLITUDE]); allowed range 0 < REL_AMPLITUDE <= 0.1 and < 1/(K_MAX + 1)
        #[arg(long, value_name = "REL_AMPLITUDE", default_value_t = 1e-3)]
        max_amplitude: f64,
        /// Highest harmonic order drawn; allowed range 0 <= K_MAX <= 64; default 2n + 2
        #[arg(long, value_name = "K_MAX")]
        harmonics: Option<u32>,
        /// Seed of the random generator; allowed range 0 <= SEED <= 18446744073709551615
        #[arg(long, value_name = "SEED", default_value_t = 1)]
        seed: u64,
        /// Number of histogram bins; allowed range 1 <= COUNT <= 10000
        #[arg(long, value_name = "COUNT", default_value_t = 30)]
        bins: usize,
        /// Number of threads (0: all cores); allowed range 0 <= COUNT <= 256
        #[arg(long, value_name = "COUNT", default_value_t = 0)]
        threads: usize,
        /// Also write the histogram as CSV to FILE (a regular file is replaced atomically; a
        /// device or FIFO is written through); - writes it to standard output instead of the
        /// histogram
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// Print one JSON object instead of the histogram
        #[arg(long)]
        json: bool,
        /// Shell model whose split coefficient to use; default inextensional
        #[arg(long, value_enum)]
        model: Option<ModelArg>,
    },
    /// 3-D axisymmetric solid finite elements of the resonator with its stem: f, K, split.
    Fem {
        /// Resonator file (TOML; as --resonator, with the stem keys stem_radius, ...).
        #[arg(value_name = "RESONATOR")]
        file: Option<PathBuf>,
        /// Resonator.
        #[command(flatten)]
        resonator: ResonatorArgs,
        /// Stem and fillets.
        #[command(flatten)]
        stem: crate::fem::StemArgs,
        /// Relative error to refine to; allowed range 1e-9 <= REL <= 1e-2
        #[arg(
            long,
            value_name = "REL",
            default_value_t = 1e-5,
            allow_negative_numbers = true
        )]
        tolerance: f64,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Mass balancing: plan the removals that cancel the split (and the unbalance), or simulate trimming.
    Trim {
        /// Resonator.
        #[command(flatten)]
        resonator: ResonatorArgs,
        /// Imperfections.
        #[command(flatten)]
        imperfections: ImperfectionArgs,
        /// Trimming.
        #[command(flatten)]
        trim: Box<crate::trim::TrimArgs>,
    },
    /// The gyroscope in time (Lynch's model): whole-angle or force-to-rebalance, simulated next to the averaged equations.
    Gyro {
        /// Resonator.
        #[command(flatten)]
        resonator: ResonatorArgs,
        /// Imperfections.
        #[command(flatten)]
        imperfections: ImperfectionArgs,
        /// Gyroscope options.
        #[command(flatten)]
        gyro: crate::gyro::GyroArgs,
    },
    /// A resonator's two modes identified from a ring-down record: frequencies, axes, decay times, Lynch's parameters, each with its standard error.
    Identify(crate::identify::IdentifyArgs),
    /// The shell completion script (bash, zsh, fish or PowerShell) on standard output.
    Completions {
        /// The shell
        #[arg(value_enum)]
        shell: crate::completions::ShellArg,
    },
    /// The manual page hrg(1), every command in one page (roff) on standard output.
    Man,
    /// The JSON Schema (draft 2020-12) of a command's --json document, on standard output.
    Schema {
        /// The command whose document to describe
        #[arg(value_enum)]
        command: crate::schema::SchemaCommand,
    },
    /// The ideal resonator's results: f₀, K and the coefficients.
    Frequency {
        /// Resonator.
        #[command(flatten)]
        resonator: ResonatorArgs,
        /// Print one JSON object
        #[arg(long)]
        json: bool,
        /// Shell model, or all side by side; default inextensional (the paper's)
        #[arg(long, value_enum)]
        model: Option<ModelArg>,
        /// The frequency as a thermometer (with --temperature-k).
        #[command(flatten)]
        thermometer: crate::temperature::ThermometerArgs,
    },
}

/// Runs the command line and returns what to print on standard output (nothing is printed
/// before the whole result exists, so an error leaves no partial output).
pub fn run(cli: &Cli) -> Result<String, CliError> {
    match &cli.command {
        None => crate::derive::derive(
            &cli.resonator,
            &ImperfectionArgs::default(),
            FormatArg::Text,
            None,
            false,
        ),
        Some(Command::Derive {
            resonator,
            imperfections,
            format,
            model,
            json,
        }) => {
            let merged = resonator.or(&cli.resonator);
            crate::derive::derive(&merged, imperfections, *format, *model, *json)
        }
        Some(Command::Split {
            resonator,
            imperfections,
            json,
            model,
        }) => {
            let merged = resonator.or(&cli.resonator);
            let m = model.map_or(Ok(hrg_shells::Model::Inextensional), |m| m.single("split"))?;
            crate::split::split_labelled(&merged.resolve_labelled()?, imperfections, *json, m)
        }
        Some(Command::Docs { out }) => crate::docs::docs(&cli.resonator, out),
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
            refuse_beside_json("--csv", csv.as_deref(), *json)?;
            let merged = resonator.or(&cli.resonator);
            let l = merged.resolve_labelled()?;
            let m = model.map_or(Ok(hrg_shells::Model::Inextensional), |m| {
                m.single("montecarlo")
            })?;
            let cfg = hrg_model::montecarlo::Config {
                samples: *samples,
                max_amplitude: *max_amplitude,
                kmax: harmonics.unwrap_or(2 * l.resonator.mode + 2),
                seed: *seed,
                bins: *bins,
                threads: *threads,
            };
            crate::split::montecarlo_labelled(&l, &cfg, csv.as_deref(), *json, m)
        }
        Some(Command::Fem {
            file,
            resonator,
            stem,
            tolerance,
            json,
        }) => {
            let mut merged = resonator.or(&cli.resonator);
            if let Some(f) = file {
                if merged.resonator.is_some() {
                    return Err(input_error(
                        "give the resonator file either as RESONATOR or as --resonator".into(),
                    ));
                }
                merged.resonator = Some(f.clone());
            }
            let l = merged.resolve_labelled()?;
            let out = crate::fem::fem(&merged, stem, *tolerance, *json)?;
            Ok(if *json { out } else { l.headed(out) })
        }
        Some(Command::Gyro {
            resonator,
            imperfections,
            gyro,
        }) => {
            refuse_beside_json("--csv", gyro.csv.as_deref(), gyro.json)?;
            let merged = resonator.or(&cli.resonator);
            let l = merged.resolve_labelled()?;
            let out = crate::gyro::gyro(&l.resonator, imperfections, gyro, l.temperature.as_ref())?;
            Ok(if gyro.json { out } else { l.headed(out) })
        }
        Some(Command::Trim {
            resonator,
            imperfections,
            trim,
        }) => {
            let merged = resonator.or(&cli.resonator);
            let l = merged.resolve_labelled()?;
            let out = crate::trim::trim(&l.resonator, imperfections, trim, || {
                crate::fem::stem_at(&merged, &trim.stem, l.temperature.as_ref())
            })?;
            Ok(if trim.json {
                out
            } else if trim.steps {
                l.under_title(out, hrg_derivations::Format::Text)
            } else {
                l.headed(out)
            })
        }
        Some(Command::Identify(args)) => crate::identify::identify(&cli.resonator, args),
        Some(Command::Completions { shell }) => crate::completions::completions(*shell),
        Some(Command::Man) => crate::man_page::man_page(),
        Some(Command::Schema { command }) => crate::schema::schema_text(*command),
        Some(Command::Frequency {
            resonator,
            json,
            model,
            thermometer,
        }) => {
            let merged = resonator.or(&cli.resonator);
            crate::frequency::frequency(&merged, *json, *model, thermometer)
        }
    }
}
