//! The resonator in hand: geometry, material and mode, with validation.
//!
//! The built-in default is a typical fused-silica resonator (physics brief §7; the paper's
//! Table 1 values are not available): `R = 15 mm`, `h = 1 mm`, `E = 76.7 GPa`, `ν = 0.17`,
//! `ρ = 2200 kg/m³`, `θ0 = 0`, `n = 2`, no damping.

use crate::error::ModelError;
use serde::{Deserialize, Serialize};

/// Parameters of a resonator. Field names are the TOML keys and, with dashes, the CLI options.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Resonator {
    /// Mid-surface radius `R`, m.
    pub radius: f64,
    /// Wall thickness `h`, m.
    pub thickness: f64,
    /// Young's modulus `E`, Pa.
    pub youngs_modulus: f64,
    /// Poisson's ratio `ν`.
    pub poisson_ratio: f64,
    /// Density `ρ`, kg/m³.
    pub density: f64,
    /// Pole (stem) angle `θ0`, degrees.
    pub pole_angle_deg: f64,
    /// Mode number `n`.
    pub mode: u32,
    /// Quality factor `Q` (absent: no damping).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quality_factor: Option<f64>,
}

impl Default for Resonator {
    fn default() -> Self {
        Resonator {
            radius: 0.015,
            thickness: 0.001,
            youngs_modulus: 76.7e9,
            poisson_ratio: 0.17,
            density: 2200.0,
            pole_angle_deg: 0.0,
            mode: 2,
            quality_factor: None,
        }
    }
}

/// The largest mode number accepted (the exact algebra grows with `n`).
pub const MAX_MODE: u32 = 12;

/// A value as the user would write it: scientific when very large or small.
pub fn show(x: f64) -> String {
    if x.is_finite() && x != 0.0 && !(1e-4..1e6).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

fn bad(field: &str, value: impl Shown, allowed: &str) -> ModelError {
    ModelError::Parameter {
        field: field.into(),
        value: value.shown(),
        allowed: allowed.into(),
    }
}

/// Values that an error message shows.
trait Shown {
    fn shown(&self) -> String;
}

impl Shown for f64 {
    fn shown(&self) -> String {
        show(*self)
    }
}

impl Shown for u32 {
    fn shown(&self) -> String {
        self.to_string()
    }
}

fn within(field: &str, x: f64, lo: f64, hi: f64, allowed: &str) -> Result<(), ModelError> {
    if x.is_finite() && x >= lo && x <= hi {
        Ok(())
    } else {
        Err(bad(field, x, allowed))
    }
}

/// The largest pole angle accepted, degrees.
pub const MAX_POLE_ANGLE_DEG: f64 = 80.0;

impl Resonator {
    /// Checks every parameter against its allowed range; the error names the field. The ranges
    /// are those of a thin shell in double precision: `1e-4 <= R <= 10` m, `R/h >= 5`,
    /// `1e6 <= E <= 1e13` Pa, `-1 < ν < 0.5`, `1 <= ρ <= 1e5` kg/m³, `0 <= θ0 <= 80°`
    /// (beyond, the cap leaves a narrow band whose closed forms lose their digits),
    /// `2 <= n <= 12`, `1 <= Q <= 1e12`.
    pub fn validate(&self) -> Result<(), ModelError> {
        within(
            "radius",
            self.radius,
            1e-4,
            10.0,
            "1e-4 <= radius <= 10 (m)",
        )?;
        if !(self.thickness.is_finite()
            && self.thickness > 0.0
            && self.thickness <= self.radius / 5.0)
        {
            return Err(bad(
                "thickness",
                self.thickness,
                &format!(
                    "0 < thickness <= radius/5 = {} m (a thin shell)",
                    self.radius / 5.0
                ),
            ));
        }
        within(
            "youngs_modulus",
            self.youngs_modulus,
            1e6,
            1e13,
            "1e6 <= youngs_modulus <= 1e13 (Pa)",
        )?;
        if !(self.poisson_ratio.is_finite()
            && self.poisson_ratio > -1.0
            && self.poisson_ratio < 0.5)
        {
            return Err(bad(
                "poisson_ratio",
                self.poisson_ratio,
                "-1 < poisson_ratio < 0.5",
            ));
        }
        within(
            "density",
            self.density,
            1.0,
            1e5,
            "1 <= density <= 1e5 (kg/m³)",
        )?;
        within(
            "pole_angle_deg",
            self.pole_angle_deg,
            0.0,
            MAX_POLE_ANGLE_DEG,
            "0 <= pole_angle_deg <= 80 (degrees; 90 is the rim)",
        )?;
        if !(2..=MAX_MODE).contains(&self.mode) {
            return Err(bad(
                "mode",
                self.mode,
                &format!("an integer 2 <= mode <= {MAX_MODE}"),
            ));
        }
        if let Some(qf) = self.quality_factor {
            within(
                "quality_factor",
                qf,
                1.0,
                1e12,
                "1 <= quality_factor <= 1e12",
            )?;
        }
        Ok(())
    }

    /// The pole angle in radians.
    pub fn pole_angle(&self) -> f64 {
        self.pole_angle_deg.to_radians()
    }

    /// Parses a TOML resonator file over the default (unknown keys are errors).
    pub fn from_toml(text: &str) -> Result<Resonator, String> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Partial {
            radius: Option<f64>,
            thickness: Option<f64>,
            youngs_modulus: Option<f64>,
            poisson_ratio: Option<f64>,
            density: Option<f64>,
            pole_angle_deg: Option<f64>,
            mode: Option<u32>,
            quality_factor: Option<f64>,
            // `name` and `description` document the file; they are accepted and ignored.
            #[serde(default)]
            #[allow(dead_code)]
            name: Option<String>,
            #[serde(default)]
            #[allow(dead_code)]
            description: Option<String>,
            // The stem keys are read by `hrg fem` ([`StemKeys::from_toml`]); the shell model
            // accepts and ignores them (it sees the stem through `pole_angle_deg`).
            #[allow(dead_code)]
            stem_radius: Option<f64>,
            #[allow(dead_code)]
            stem_inner_length: Option<f64>,
            #[allow(dead_code)]
            stem_outer_length: Option<f64>,
            #[allow(dead_code)]
            inner_fillet_radius: Option<f64>,
            #[allow(dead_code)]
            outer_fillet_radius: Option<f64>,
        }
        let p: Partial = toml_parse(text)?;
        let d = Resonator::default();
        Ok(Resonator {
            radius: p.radius.unwrap_or(d.radius),
            thickness: p.thickness.unwrap_or(d.thickness),
            youngs_modulus: p.youngs_modulus.unwrap_or(d.youngs_modulus),
            poisson_ratio: p.poisson_ratio.unwrap_or(d.poisson_ratio),
            density: p.density.unwrap_or(d.density),
            pole_angle_deg: p.pole_angle_deg.unwrap_or(d.pole_angle_deg),
            mode: p.mode.unwrap_or(d.mode),
            quality_factor: p.quality_factor.or(d.quality_factor),
        })
    }
}

/// The stem keys of a resonator file (lengths in m), read by the 3-D model (`hrg fem`); the
/// same names with dashes are its options.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StemKeys {
    /// Stem radius.
    pub stem_radius: Option<f64>,
    /// Length of the stem inside the bowl.
    pub stem_inner_length: Option<f64>,
    /// Length of the stem outside the bowl.
    pub stem_outer_length: Option<f64>,
    /// Fillet radius at the inner corner.
    pub inner_fillet_radius: Option<f64>,
    /// Fillet radius at the outer corner.
    pub outer_fillet_radius: Option<f64>,
}

impl StemKeys {
    /// The stem keys present in a resonator file (other keys are left to
    /// [`Resonator::from_toml`]).
    pub fn from_toml(text: &str) -> Result<StemKeys, String> {
        toml_parse(text)
    }
}

/// Parses TOML; the error is one line: the parser's message and its line and column.
fn toml_parse<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, String> {
    toml::from_str(text).map_err(|e: toml::de::Error| {
        let msg = e.message().trim().replace('\n', " ");
        match e.span() {
            Some(span) => {
                let before = &text[..span.start.min(text.len())];
                let line = before.matches('\n').count() + 1;
                let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
                format!("line {line}, column {col}: {msg}")
            }
            None => msg,
        }
    })
}
