//! # hrg-shells: shell models beyond the inextensional one (issue 9; under construction).
