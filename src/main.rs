use clap::Parser;
use std::io::Write;

fn main() {
    let cli = hrg::cli::Cli::parse();
    match hrg::cli::run(&cli) {
        Ok(out) => {
            let mut stdout = std::io::stdout().lock();
            if stdout
                .write_all(out.as_bytes())
                .and_then(|_| stdout.flush())
                .is_err()
            {
                std::process::exit(1);
            }
        }
        Err(e) => {
            eprintln!("hrg: {e}");
            std::process::exit(e.status);
        }
    }
}
