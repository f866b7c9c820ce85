//! # hrg-fem-imperfect: imperfect resonators in 3-D elasticity by coupled Fourier harmonics
//!
//! Definition. A body of revolution whose density (or thickness, or Young's modulus) varies
//! with the azimuth, e.g.
//! `rho = rho0 [1 + sum_k eps_k cos k (phi - phi_k)]`, has no single-harmonic modes: the
//! perturbation of harmonic `k` couples the displacement harmonic `m` with `m ± k`. The
//! displacement is expanded in the axisymmetric fields of `hrg-fem` for a set of harmonics
//! `m` and both families (`u_r ~ cos m phi` and the family turned by `90°/m`), the
//! stiffness stays block-diagonal, the kinetic energy gains coupling blocks integrated exactly
//! over `phi`, and the coupled eigenproblem is solved near the working pair of mode `n`. No
//! perturbation theory enters: the split, the axes and the frequencies hold to every order in
//! `eps`, up to the truncation of the harmonic set and the mesh, both estimated. The steps,
//! one module each:
//!
//! 1. [`fourier`]: the circumferential functions of each block and the exact `phi`-integrals
//!    of products of three cosines/sines; [`coupled`]: the harmonic set reached from `n`, the
//!    assembled blocks and the coupled mass `M = diag(c_m M_m) + Delta M` (tested against the
//!    3-D kinetic energy integrated numerically over `phi`);
//! 2. [`pair`]: the unperturbed wineglass mode, then a preconditioned Davidson iteration
//!    (Rayleigh-Ritz, corrections by the axisymmetric shifted operators) for the pair: its
//!    frequencies, split, the low mode's axis, its harmonic content, and the first order;
//! 3. [`analysis`]: the truncation sequence of the harmonic set with its checked estimate, then
//!    the mesh sequence of `hrg-fem` with its Richardson bounds; [`level`]: what one mesh
//!    shares between its harmonic sets (assembly, factors, the unperturbed mode), on the two
//!    threads of [`threads`];
//! 4. [`perturbation`]: first- and second-order perturbation theory (the independent route of
//!    the checks), and which harmonics split mode `n` at which order; the checks themselves are
//!    the tests of `checks` (`hrg-fem`'s `split_coefficient`, the `eps^3` law of the `2n`-th
//!    harmonic, no split from a `k` that does not divide `2n`, the `eps^2` split of `k = n`
//!    with its sign and axes);
//! 5. [`point_mass`]: point masses on the mid-surface, a rank-3 update of `Delta M` each,
//!    with the harmonic set `0 ..= M` they need (checked in `point_mass_checks`); [`trim`]:
//!    removals planned from the 3-D model (first-order influence, then Newton with the
//!    coupled solve); [`equivalent`]: the `2n`-th density harmonic that reproduces a measured
//!    split and axis in the 3-D model (the secant on the coupled split), to plan from a
//!    measurement;
//! 6. [`mapped`]: thickness harmonics (the mesh mapped onto the outer surface
//!    `R + h/2 + h eta_k sin^k theta cos k(phi - psi_k)`, every order in `eta`) and
//!    Young's-modulus harmonics (exact), as stiffness couplings (and the map's Jacobian in the
//!    mass) formed Gauss point by Gauss point with exact `phi`-integrals; [`first_order`]: the
//!    first-order split's mass and stiffness parts, for the comparison with the shell model's
//!    thickness harmonic; their checks (`mapped_checks`: the thicker shell, the exact scaling
//!    of `E`, the strain-energy first order of a `2n`-th `E` harmonic, equal `E` and `rho`
//!    harmonics, Hadamard's boundary variation).
//!
//! Not done here (issue 22): an eccentric stem and a tilted rim plane. They couple `m`
//! with `m ± 1` through the geometry and would be maps of harmonic 1 in [`mapped`]'s
//! framework, but with a `phi`-component (an offset stem moves its material by
//! `e (cos phi e_r - sin phi e_phi)`), which the map here does not have: it would enter
//! `f_phi` and the connection terms of the cylindrical basis; the tilt needs a map that
//! vanishes toward the clamped stem. By the counting of [`perturbation`] a harmonic 1 splits
//! mode `n` first at order `2n`.
//!
//! Requirements. The density stays positive; the working harmonic `n >= 1`.
//!
//! Reference. Zienkiewicz & Taylor, *The finite element method*, vol. 2, §9 (semi-analytical
//! Fourier elements, non-symmetric properties by coupled harmonics); Davidson, J. Comput.
//! Phys. 17 (1975); Huo, Ren, Yi & Wang, Chinese J. Aeronautics 2020 §4 (the split of the
//! `2n`-th density harmonic); Rayleigh, *Theory of Sound* §90 (perturbation).

pub mod analysis;
#[cfg(test)]
mod checks;
pub mod coupled;
pub mod equivalent;
#[cfg(test)]
mod equivalent_checks;
pub mod first_order;
pub mod fourier;
pub mod level;
pub mod mapped;
#[cfg(test)]
mod mapped_checks;
pub mod pair;
pub mod perturbation;
pub mod point_mass;
#[cfg(test)]
mod point_mass_checks;
pub mod threads;
pub mod tilt;
#[cfg(test)]
mod tilt_checks;
pub mod trim;
