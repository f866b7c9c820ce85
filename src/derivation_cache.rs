//! The derivations a process has done, kept for the next command with the same mode number and
//! pole angle: the exact derivation depends only on `(n, θ0)`, never on the material, and it is
//! the slow part of `hrg frequency` and `hrg split`. One `hrg` process runs one command, so this
//! matters in-process: the tests that drive [`crate::invocation::invoke`] thousands of times,
//! and any caller that runs several commands.

use hrg_model::{IdealDerivation, ImperfectDerivation, ModelError};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

type Key = (u32, u64);

fn key(n: u32, pole_angle_deg: f64) -> Key {
    (n, (pole_angle_deg + 0.0).to_bits()) // -0 and 0 are one key
}

fn cached<T>(
    cell: &'static OnceLock<Mutex<HashMap<Key, Arc<T>>>>,
    k: Key,
    make: impl FnOnce() -> Result<T, ModelError>,
) -> Result<Arc<T>, ModelError> {
    let map = cell.get_or_init(|| Mutex::new(HashMap::new()));
    // derive under the lock: threads asking for the same derivation wait for one result
    let mut guard = map.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(v) = guard.get(&k) {
        return Ok(Arc::clone(v));
    }
    let v = Arc::new(make()?);
    guard.insert(k, Arc::clone(&v));
    Ok(v)
}

/// [`hrg_model::derive`], once per `(n, θ0)`.
pub fn ideal(n: u32, pole_angle_deg: f64) -> Result<Arc<IdealDerivation>, ModelError> {
    static CELL: OnceLock<Mutex<HashMap<Key, Arc<IdealDerivation>>>> = OnceLock::new();
    cached(&CELL, key(n, pole_angle_deg), || {
        hrg_model::derive(n, pole_angle_deg)
    })
}

/// [`hrg_model::derive_imperfect`], once per `(n, θ0)`.
pub fn imperfect(n: u32, pole_angle_deg: f64) -> Result<Arc<ImperfectDerivation>, ModelError> {
    static CELL: OnceLock<Mutex<HashMap<Key, Arc<ImperfectDerivation>>>> = OnceLock::new();
    cached(&CELL, key(n, pole_angle_deg), || {
        hrg_model::derive_imperfect(n, pole_angle_deg)
    })
}
