//! Anchor loss: the power the imperfect resonator's working pair sends through the stem into
//! the mount.
//!
//! Definition. The coupled 3-D mode `y` of each mode of the pair (`M`-unit, eigenvalue
//! `omega^2`; [`hrg_fem_imperfect::pair::solve_with_vectors`]) loads the clamped foot with the
//! force and moment of [`crate::stem_load::reaction_load`]; the mount takes the time-averaged
//! power `P` of [`crate::half_space::Mount::power`] (the foot is taken as rigid and the mount as
//! weakly coupled: the blocked load drives it, the usual attachment-loss approximation of
//! Photiadis & Judge 2004). The stored energy of the `M`-unit mode is `E = omega^2 / 2` (its
//! peak kinetic energy), so
//!
//! ```text
//! Q_anchor = omega E / P = 2 pi E / (energy lost per cycle),   Q_anchor^-1 = 2 P / omega^3
//! ```
//!
//! for each mode; the budget's `Q_anchor^-1` is the mean of the pair's (the gyroscope's mean
//! damping `1/tau`), their difference the anisotropy. The load is linear in the density
//! harmonics of orders `k` that reach the harmonics 0 or 1 from `n` (`k = n` the axial force and
//! torsion, `k = n +- 1` the transverse force and rocking, and their combinations), so
//! `Q_anchor ~ 1 / eps^2` (tested). A point mass ([`hrg_fem_imperfect::point_mass`], its
//! rank-3 part of the coupled mass) couples every harmonic with every other, so any loads the
//! stem; its inertia enters the reaction through the mode (the reaction rows are those of the
//! clamped nodes, which the point's element does not hold on the shell). A perfect resonator, or one whose harmonics reach neither 0
//! nor 1 (the coupled set of [`hrg_fem_imperfect::coupled::harmonic_set`], e.g. `k = 2n`, the
//! harmonic that splits the pair), exerts no net stem load: `Q_anchor` is infinite (`None`,
//! [`NO_STEM_LOAD`]).
//!
//! Estimate. The harmonic set is that of the truncation sequence of
//! [`hrg_fem_imperfect::analysis::truncate`]; the mesh levels of [`hrg_fem::refinement::LEVELS`]
//! are solved until the checked Richardson estimate of the mean `Q_anchor^-1`
//! ([`hrg_fem::refinement::estimate`], monotone) is a bound below the tolerance, or
//! [`MAX_LEVEL`].
//!
//! Requirements. The request as for [`hrg_fem_imperfect::analysis::analyse`], without
//! thickness or Young's-modulus harmonics (refused: the reaction rows hold no `Delta K`); the mount
//! validated ([`crate::half_space::Mount::validate`]).
//!
//! Reference. Photiadis & Judge, Appl. Phys. Lett. 85, 482 (2004); Judge et al., J. Appl.
//! Phys. 101, 013521 (2007) (attachment loss into a half-space); Darvishian et al., J.
//! Microelectromech. Syst. 26, 51 (2017) (anchor loss of hemispherical shells: the imperfection
//! that loads the stem); Lynch (1995) (stem forces of the harmonics `n - 1 .. n + 1`).

use crate::error::DampingError;
use crate::half_space::Mount;
use crate::stem_load::{StemLoad, reaction_load};
use hrg_fem::Material;
use hrg_fem::mesh::Shape;
use hrg_fem::refinement::{Direction, Extrapolated, LEVELS, MIN_MESHES, estimate};
use hrg_fem_imperfect::analysis::{Request, TRUNCATION_LEVEL, sigma, system, truncate};
use hrg_fem_imperfect::pair::solve_with_vectors;

/// Why `Q_anchor` is infinite (module doc).
pub const NO_STEM_LOAD: &str = "no net stem load: the mode's harmonics 0 and 1 vanish (a perfect \
     resonator, or density harmonics that do not reach them from n)";

/// Why `Q_anchor` is infinite for a body clamped nowhere.
pub const NO_SUPPORT: &str = "no support: a resonator without a stem or a clamped pole cut is \
     free, and a free body transmits no load (its centre of mass stays at rest)";

/// The finest mesh level of the anchor sequence.
pub const MAX_LEVEL: usize = 10;

/// One mesh level.
#[derive(Clone, Debug, PartialEq)]
pub struct AnchorLevel {
    /// Level.
    pub level: usize,
    /// `[low, high]` frequencies, Hz.
    pub frequencies_hz: [f64; 2],
    /// `[low, high]` loads on the mount.
    pub loads: [StemLoad; 2],
    /// `[low, high]` `Q_anchor^-1`.
    pub inverse_q: [f64; 2],
}

/// The anchor loss of the pair (module doc).
#[derive(Clone, Debug, PartialEq)]
pub struct Anchor {
    /// The mean `Q_anchor^-1` with its mesh estimate (`None`: see `reason`).
    pub inverse_q: Option<Extrapolated>,
    /// Why there is no `Q_anchor^-1` ([`NO_STEM_LOAD`], [`NO_SUPPORT`]).
    pub reason: Option<&'static str>,
    /// The levels, coarse to fine (empty without a stem load).
    pub levels: Vec<AnchorLevel>,
    /// The harmonics of the coupled system.
    pub harmonics: Vec<u32>,
    /// The mount.
    pub mount: Mount,
}

impl Anchor {
    /// The finest level.
    pub fn finest(&self) -> Option<&AnchorLevel> {
        self.levels.last()
    }
}

/// The anchor loss of the perfect resonator: none, [`NO_STEM_LOAD`].
pub fn perfect(mount: &Mount) -> Anchor {
    Anchor {
        inverse_q: None,
        reason: Some(NO_STEM_LOAD),
        levels: Vec::new(),
        harmonics: Vec::new(),
        mount: *mount,
    }
}

/// `Q^-1 = 2 P / omega^3` of an `M`-unit mode at `omega^2` with load `l` (module doc).
pub fn inverse_q(mount: &Mount, load: &StemLoad, omega2: f64) -> f64 {
    let omega = omega2.sqrt();
    2.0 * mount.power(load.force, load.moment, omega) / (omega2 * omega)
}

/// `true` when some harmonic reached from `n` by the orders `k` of `req` is 0 or 1: the steps
/// `m -> m + k, |m - k|` reach exactly the `m >= 0` with `m = +-n (mod g)`, `g` the gcd of the
/// orders, so 0 is reached when `g | n` and 1 when `g | n - 1` or `g | n + 1`. A point mass
/// couples every harmonic with every other ([`hrg_fem_imperfect::point_mass`]): any non-zero
/// one loads the stem.
pub fn loads_the_stem(req: &Request) -> bool {
    if req.point_masses.iter().any(|p| p.mass_kg != 0.0) {
        return true;
    }
    let g = req
        .harmonics
        .iter()
        .filter(|h| h.amplitude != 0.0 && h.order > 0)
        .fold(0u32, |g, h| gcd(g, h.order));
    g > 0
        && (req.n.is_multiple_of(g)
            || req.n.saturating_sub(1).is_multiple_of(g)
            || (req.n + 1).is_multiple_of(g))
}

fn gcd(a: u32, b: u32) -> u32 {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// One level's pair and its anchor loss.
pub fn level(
    shape: &Shape,
    mat: &Material,
    req: &Request,
    set: &[u32],
    mount: &Mount,
    m: usize,
) -> Result<AnchorLevel, DampingError> {
    let c = system(shape, mat, req, set, m)?;
    let (pair, ys) = solve_with_vectors(&c, req.n, sigma(shape, mat))?;
    let loads = [0, 1].map(|i| reaction_load(&c, pair.eigenvalues[i], &ys[i]));
    Ok(AnchorLevel {
        level: m,
        frequencies_hz: pair.frequencies_hz,
        inverse_q: [0, 1].map(|i| inverse_q(mount, &loads[i], pair.eigenvalues[i])),
        loads,
    })
}

/// The anchor loss (module doc).
pub fn anchor(
    shape: &Shape,
    mat: &Material,
    req: &Request,
    mount: &Mount,
) -> Result<Anchor, DampingError> {
    mount.validate()?;
    let mapped = &req.mapped;
    if !mapped.is_empty() {
        return Err(DampingError::Model(hrg_model::ModelError::parameter(
            "thickness_harmonic",
            "given",
            "none: the anchor loss is of density harmonics and point masses (the reaction rows \
             hold no Delta K of a mapped mesh)",
        )));
    }
    let held = shape.clamped && (shape.pole_angle > 0.0 || shape.stem.is_present());
    let reason = if !held {
        Some(NO_SUPPORT)
    } else if !loads_the_stem(req) {
        Some(NO_STEM_LOAD)
    } else {
        None
    };
    if reason.is_some() {
        return Ok(Anchor {
            inverse_q: None,
            reason,
            levels: Vec::new(),
            harmonics: Vec::new(),
            mount: *mount,
        });
    }
    let set = truncate(shape, mat, req, TRUNCATION_LEVEL)?.harmonics;
    let mut levels: Vec<AnchorLevel> = Vec::new();
    let mut est = None;
    for &m in LEVELS.iter().take_while(|&&m| m <= MAX_LEVEL) {
        levels.push(level(shape, mat, req, &set, mount, m)?);
        if levels.len() < 2 {
            continue;
        }
        let ls: Vec<usize> = levels.iter().map(|l| l.level).collect();
        let v: Vec<f64> = levels
            .iter()
            .map(|l| 0.5 * (l.inverse_q[0] + l.inverse_q[1]))
            .collect();
        let e = estimate(&ls, &v, Direction::Monotone);
        let done = levels.len() >= MIN_MESHES
            && e.verdict.is_bound()
            && e.error <= req.tolerance * e.value.abs();
        est = Some(e);
        if done {
            break;
        }
    }
    Ok(Anchor {
        inverse_q: est,
        reason: None,
        levels,
        harmonics: set,
        mount: *mount,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stem_load::inertia_load;
    use hrg_fem_imperfect::coupled::{Coupled, Region, harmonic_set};
    use hrg_fem_imperfect::fourier::{Block, Family};
    use hrg_fem_imperfect::pair::PairSolution;
    use hrg_model::density::DensityHarmonic;

    pub(crate) fn pole_cut() -> (hrg_model::Resonator, Shape, Material) {
        let r = hrg_model::Resonator {
            pole_angle_deg: 20.0,
            ..hrg_model::Resonator::default()
        };
        let sh = hrg_fem::analysis::shape(&r, &hrg_fem::Stem::default());
        let mat = hrg_fem::analysis::material(&r);
        (r, sh, mat)
    }

    fn request(k: u32, eps: f64) -> Request {
        Request {
            n: 2,
            harmonics: vec![DensityHarmonic {
                order: k,
                amplitude: eps,
                phase_deg: 0.0,
            }],
            region: Region::Shell,
            tolerance: 1e-3,
            point_masses: vec![],
            mapped: Default::default(),
        }
    }

    /// The pair of `req` on `level` with the harmonics up to `n + 3 k`.
    fn pair(
        sh: &Shape,
        mat: &Material,
        req: &Request,
        level: usize,
    ) -> (Coupled, PairSolution, [Vec<f64>; 2]) {
        let k = req.harmonics[0].order;
        let set = harmonic_set(req.n, &[k], req.n + 3 * k);
        let c = system(sh, mat, req, &set, level).expect("a system");
        let (p, ys) = solve_with_vectors(&c, req.n, sigma(sh, mat)).expect("a pair");
        (c, p, ys)
    }

    /// The reaction at the clamped cut equals the resultant of the inertia forces of the
    /// whole body, integrated in 3-D (module doc of `stem_load`: the independent route).
    #[test]
    fn reaction_equals_the_inertia_of_the_whole_body() {
        let (_, sh, mat) = pole_cut();
        for k in [1, 2, 3] {
            let req = request(k, 0.01);
            let (c, p, ys) = pair(&sh, &mat, &req, 3);
            for (y, &l) in ys.iter().zip(&p.eigenvalues) {
                let a = reaction_load(&c, l, y);
                let b = inertia_load(&c, &req.harmonics, req.region, l, y, false, 64);
                let (fs, ms) = (
                    a.force_norm() + a.moment_norm() / sh.radius,
                    a.moment_norm() + a.force_norm() * sh.radius,
                );
                for j in 0..3 {
                    assert!(
                        (a.force[j] - b.force[j]).abs() < 1e-9 * fs,
                        "k {k} F{j}: {a:?} {b:?}"
                    );
                    assert!(
                        (a.moment[j] - b.moment[j]).abs() < 1e-5 * ms,
                        "k {k} M{j}: {a:?} {b:?}"
                    );
                }
                assert!(fs > 0.0);
            }
        }
    }

    /// The first-order load, `omega^2 int rho0 delta u_n dV` of the unperturbed FE mode scaled
    /// to Rayleigh's rim value `u_r = -n`, against the shell model's unbalance of
    /// `hrg-balancing` (`-omega^2 F_p`): the two differ by the thickness (the shell model is
    /// thin, Rayleigh's inextensional profiles), so the difference must shrink with `h / R`.
    #[test]
    fn first_order_load_agrees_with_the_shell_models_unbalance() {
        let mut gaps = Vec::new();
        for h in [1e-3, 0.5e-3] {
            let (mut r, _, _) = pole_cut();
            r.thickness = h;
            let sh = hrg_fem::analysis::shape(&r, &hrg_fem::Stem::default());
            let mat = hrg_fem::analysis::material(&r);
            let bal = hrg_balancing::plan::Balancer::new(&r).expect("a balancer");
            let mut worst: f64 = 0.0;
            for (k, axis) in [(1, 0), (2, 2), (3, 0)] {
                let req = request(k, 0.01);
                let set = harmonic_set(2, &[k], 2 + 3 * k);
                let c = system(&sh, &mat, &req, &set, 3).expect("a system");
                let (l0, phi) =
                    hrg_fem_imperfect::pair::wineglass(&c, 2, sigma(&sh, &mat)).expect("a mode");
                let bc = c
                    .find(Block {
                        m: 2,
                        family: Family::Cos,
                    })
                    .expect("block (2, cos)");
                let p = c.blocks[bc];
                let mut x = vec![0.0; c.len];
                x[p.offset..p.offset + p.len].copy_from_slice(&phi);
                let rim = hrg_fem::modal::at(&c.mesh, c.dofs(bc), c.part(bc, &x), 0, 1.0, 0.5).0[0];
                x.iter_mut().for_each(|v| *v *= -2.0 / rim);
                let fe = inertia_load(&c, &req.harmonics, req.region, l0, &x, true, 64);
                let u = bal.unbalance.of_harmonics(&r, &req.harmonics);
                let shell = -l0 * u.channels[&k][axis];
                let gap = fe.force[axis] / shell - 1.0;
                assert!(
                    gap.abs() < 0.08,
                    "h {h} k {k}: FE {:e} shell {shell:e}",
                    fe.force[axis]
                );
                // nothing on the other axes
                assert!(fe.force_norm() - fe.force[axis].abs() < 1e-9 * fe.force_norm());
                worst = worst.max(gap.abs());
            }
            gaps.push(worst);
        }
        eprintln!("shell-model gaps {gaps:?}");
        assert!(gaps[1] < 0.7 * gaps[0], "gaps {gaps:?}");
    }

    /// `Q_anchor^-1` is quadratic in the amplitude of a harmonic that loads the stem (`k = 1`:
    /// the load is odd in `eps`, the loss even, so the ratio is `4 (1 + O(eps^2))`).
    #[test]
    fn anchor_loss_is_quadratic_in_the_unbalance() {
        let (_, sh, mat) = pole_cut();
        let mount = Mount::HalfSpace(crate::half_space::MOUNT_MATERIALS[0]);
        for k in [1, 2] {
            let q = [0.005, 0.01].map(|e| {
                let req = request(k, e);
                let (c, p, ys) = pair(&sh, &mat, &req, 2);
                let l = [0, 1].map(|i| reaction_load(&c, p.eigenvalues[i], &ys[i]));
                (0..2)
                    .map(|i| inverse_q(&mount, &l[i], p.eigenvalues[i]))
                    .sum::<f64>()
            });
            assert!((q[1] / q[0] - 4.0).abs() < 4e-3, "k {k}: {q:?}");
        }
    }

    #[test]
    fn which_harmonics_load_the_stem() {
        for (ks, n, yes) in [
            (vec![4], 2, false),
            (vec![1], 2, true),
            (vec![2], 2, true),
            (vec![3], 2, true),
            (vec![4, 3], 2, true),
            (vec![6], 3, false),
            (vec![4], 3, true),
            (vec![0], 2, false),
        ] {
            let req = Request {
                n,
                harmonics: ks
                    .iter()
                    .map(|&k| DensityHarmonic {
                        order: k,
                        amplitude: 0.01,
                        phase_deg: 0.0,
                    })
                    .collect(),
                ..request(1, 0.0)
            };
            assert_eq!(loads_the_stem(&req), yes, "{ks:?} n {n}");
            // the rule against the coupled set itself
            let orders: Vec<u32> = ks.iter().copied().filter(|&k| k > 0).collect();
            let reached = !orders.is_empty()
                && harmonic_set(n, &orders, n + 8 * orders.iter().max().unwrap())
                    .iter()
                    .any(|&m| m <= 1);
            assert_eq!(reached, yes);
        }
        // a point mass couples every harmonic: with k = 2n (no load alone) it loads the stem
        let mut req = Request {
            harmonics: vec![DensityHarmonic {
                order: 4,
                amplitude: 0.01,
                phase_deg: 0.0,
            }],
            ..request(1, 0.0)
        };
        assert!(!loads_the_stem(&req));
        req.point_masses.push(hrg_model::point_mass::PointMass {
            mass_kg: -1e-8,
            theta_deg: 90.0,
            phi_deg: 10.0,
        });
        assert!(loads_the_stem(&req));
    }

    /// A point mass on the rim loads the stem, and `Q_anchor^-1` is quadratic in its mass (the
    /// load is odd in `m_p`, the loss even: ratio `4 (1 + O(m_p))` for twice the mass).
    #[test]
    fn a_point_mass_loads_the_stem_quadratically() {
        let (_, sh, mat) = pole_cut();
        let mount = Mount::HalfSpace(crate::half_space::MOUNT_MATERIALS[0]);
        let set = hrg_fem_imperfect::point_mass::harmonic_set(8);
        let q = [1e-7, 2e-7].map(|m| {
            let req = Request {
                point_masses: vec![hrg_model::point_mass::PointMass {
                    mass_kg: -m,
                    theta_deg: 90.0,
                    phi_deg: 10.0,
                }],
                ..request(1, 0.0)
            };
            let c = system(&sh, &mat, &req, &set, 2).expect("a system");
            let (p, ys) = solve_with_vectors(&c, req.n, sigma(&sh, &mat)).expect("a pair");
            let l = [0, 1].map(|i| reaction_load(&c, p.eigenvalues[i], &ys[i]));
            assert!(l.iter().any(|l| l.force_norm() > 0.0), "{l:?}");
            (0..2)
                .map(|i| inverse_q(&mount, &l[i], p.eigenvalues[i]))
                .sum::<f64>()
        });
        assert!(q[0] > 0.0 && (q[1] / q[0] - 4.0).abs() < 4e-2, "{q:?}");
    }
}
