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

fn bad(field: &str, value: impl ToString, allowed: &str) -> ModelError {
    ModelError::Parameter {
        field: field.into(),
        value: value.to_string(),
        allowed: allowed.into(),
    }
}

fn positive(field: &str, x: f64) -> Result<(), ModelError> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(bad(field, x, "a finite number > 0"))
    }
}

impl Resonator {
    /// Checks every parameter against its allowed range; the error names the field.
    pub fn validate(&self) -> Result<(), ModelError> {
        positive("radius", self.radius)?;
        positive("thickness", self.thickness)?;
        if self.thickness >= self.radius {
            return Err(bad(
                "thickness",
                self.thickness,
                "0 < thickness < radius (a thin shell)",
            ));
        }
        positive("youngs_modulus", self.youngs_modulus)?;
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
        positive("density", self.density)?;
        if !(self.pole_angle_deg.is_finite()
            && self.pole_angle_deg >= 0.0
            && self.pole_angle_deg < 90.0)
        {
            return Err(bad(
                "pole_angle_deg",
                self.pole_angle_deg,
                "0 <= pole_angle_deg < 90",
            ));
        }
        if !(2..=MAX_MODE).contains(&self.mode) {
            return Err(bad(
                "mode",
                self.mode,
                &format!("an integer 2 <= mode <= {MAX_MODE}"),
            ));
        }
        if let Some(qf) = self.quality_factor {
            positive("quality_factor", qf)?;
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
            #[serde(default)]
            name: Option<String>,
            #[serde(default)]
            description: Option<String>,
        }
        let p: Partial = toml_parse(text)?;
        let _ = (&p.name, &p.description);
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

fn toml_parse<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, String> {
    toml::from_str(text).map_err(|e| e.to_string())
}
