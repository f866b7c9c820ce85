//! # hrg-balancing: mass balancing and the trimming planner (issue 11; under construction).
