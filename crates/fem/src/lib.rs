//! # hrg-fem: axisymmetric solid finite elements of the resonator (issue 8; under construction).
