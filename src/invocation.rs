//! One invocation of `hrg`, in-process: the argument vector in, the exit status and the text
//! for standard output and standard error out. `main` prints what this returns; the tests call
//! it directly.
//!
//! The contract (issue 13): status 0 with the result on standard output, or status 2 with one
//! line on standard error (naming the option, or the file and key) and nothing on standard
//! output; status 1 only for a failure of the program itself.

use crate::cli::{Cli, run};
use clap::FromArgMatches;
use clap::error::ErrorKind;
use std::ffi::OsString;

/// What an invocation prints and returns.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Outcome {
    /// Exit status.
    pub status: i32,
    /// Standard output.
    pub stdout: String,
    /// Standard error (one line, or empty).
    pub stderr: String,
}

fn failure(status: i32, message: &str) -> Outcome {
    // one line, whatever the message
    let line: String = message
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" ");
    Outcome {
        status,
        stdout: String::new(),
        stderr: format!("hrg: {line}\n"),
    }
}

/// Parses an argument vector (the first element is the program name) after
/// [`crate::arguments::normalise`]; a help or version request is an `Err` with status 0.
pub fn parse<I, T>(args: I) -> Result<Cli, Outcome>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString>,
{
    let mut cmd = crate::cli::command();
    cmd.build();
    let (args, path) =
        crate::arguments::normalise(&cmd, args.into_iter().map(Into::into).collect());
    let parsed = cmd
        .clone()
        .try_get_matches_from(args)
        .and_then(|m| Cli::from_arg_matches(&m));
    parsed.map_err(|e| {
        if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
            Outcome {
                status: 0,
                // clap indents the blank line between paragraphs of a help text
                stdout: e
                    .render()
                    .to_string()
                    .lines()
                    .map(|l| format!("{}\n", l.trim_end()))
                    .collect(),
                stderr: String::new(),
            }
        } else {
            let err = crate::arguments::parse_error(&cmd, &path, &e);
            failure(err.status, &err.message)
        }
    })
}

/// Runs `hrg` with an argument vector (the first element is the program name).
pub fn invoke<I, T>(args: I) -> Outcome
where
    I: IntoIterator<Item = T>,
    T: Into<OsString>,
{
    let cli = match parse(args) {
        Ok(cli) => cli,
        Err(outcome) => return outcome,
    };
    match run(&cli) {
        Ok(stdout) => Outcome {
            status: 0,
            stdout,
            stderr: String::new(),
        },
        Err(e) => failure(e.status, &e.message),
    }
}
