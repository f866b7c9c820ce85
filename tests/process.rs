//! Running the `hrg` binary as a whole process, shared by the command-line tests.

/// Runs `hrg ARGS` and returns its exit status, standard output and standard error.
pub fn hrg(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hrg"))
        .args(args)
        .output()
        .expect("run hrg");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).expect("standard output is UTF-8"),
        String::from_utf8(out.stderr).expect("standard error is UTF-8"),
    )
}
