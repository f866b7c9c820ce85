//! # hrg-fem: axisymmetric solid finite elements of the resonator, with stem and fillets
//!
//! Definition. Semi-analytical (Fourier-harmonic) finite elements for 3-D linear elasticity
//! of an isotropic solid of revolution: for harmonic `n`, `u_r = U cos n phi`,
//! `u_phi = V sin n phi`, `u_z = W cos n phi` with `U, V, W` on the meridian section, all `1/r`
//! terms of the strains kept, no shell theory. The steps, one module each:
//!
//! 1. [`geometry`]: boundary curves and Coons blocks (exact arcs);
//! 2. [`mesh`]: the resonator's blocks (shell, stem), 9-node elements, graded at corners;
//! 3. [`element`]: strains, stiffness, consistent mass of harmonic `n`;
//! 4. [`assembly`]: axis regularity, clamped faces, RCM numbering, profile storage;
//! 5. [`skyline`]: `L D L^T` of `K - sigma M` (and its inertia, for the Sturm count);
//! 6. [`eigen`]: shift-invert Lanczos;
//! 7. [`wineglass`]: the wineglass mode and its MAC with Rayleigh's shape;
//! 8. [`modal`], [`gyroscopic`], [`split`]: the strain-energy Rayleigh quotient, modal mass,
//!    precession factor, split coefficient;
//! 9. [`solution`]: one mesh; [`cost`]: a mesh's memory and work before it is solved;
//!    [`refinement`]: observed order, Richardson and the checked error bound; [`sequence`]: the
//!    tolerance-driven mesh sequence within the cost bounds; [`analysis`]: validation and the
//!    inextensional model beside it; [`studies`]: Table 2 and the fillet sweeps (docs data);
//!    [`error`]: what can fail.
//! 10. the designer's tables: [`parasitic`] (the other modes near the working one),
//!     [`vtk`] (the mode shape for ParaView), [`sensitivity`] (derivatives of f, K, c).
//!
//! Requirements. Inputs validated by [`analysis::validate`]; every discretised result carries
//! an error estimate and an observed order; what fails is a typed [`FemError`].
//!
//! Reference. Zienkiewicz & Taylor, *The finite element method* (vol. 1 ch. 8-9, vol. 2 §9);
//! Huo, Ren, Yi & Wang, Chinese J. Aeronautics 2020 (Fig. 6, 7, Table 2).

pub mod analysis;
pub mod assembly;
pub mod cost;
pub mod eigen;
pub mod element;
pub mod error;
pub mod geometry;
pub mod gyroscopic;
pub mod mesh;
pub mod modal;
pub mod parasitic;
pub mod refinement;
pub mod sensitivity;
pub mod sequence;
pub mod skyline;
pub mod solution;
pub mod sparse;
pub mod split;
pub mod studies;
pub mod vtk;
pub mod wineglass;

pub use analysis::{Analysis, analyse};
pub use element::Material;
pub use error::FemError;
pub use mesh::{Shape, Stem};
