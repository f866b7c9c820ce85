//! # hrg-gyro: the gyroscope error model and its simulation (issue 10; under construction).
