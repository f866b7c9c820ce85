use std::io::Write;

fn main() {
    let outcome = hrg::invocation::invoke(std::env::args_os());
    if !outcome.stderr.is_empty() {
        eprint!("{}", outcome.stderr);
    }
    if !outcome.stdout.is_empty() {
        let mut stdout = std::io::stdout().lock();
        if stdout
            .write_all(outcome.stdout.as_bytes())
            .and_then(|_| stdout.flush())
            .is_err()
        {
            std::process::exit(1);
        }
    }
    std::process::exit(outcome.status);
}
