//! The README's command-line examples are the program's real output: every ```text block that
//! starts with `$ hrg ...` is run and compared line by line (`...` skips any number of lines;
//! trailing spaces are ignored). An example that drifts from the program fails here.

use std::process::Command;

fn blocks(readme: &str) -> Vec<(Vec<String>, Vec<String>)> {
    let mut out = Vec::new();
    let mut lines = readme.lines();
    while let Some(l) = lines.next() {
        if l.trim() != "```text" {
            continue;
        }
        let body: Vec<String> = lines
            .by_ref()
            .take_while(|x| x.trim() != "```")
            .map(|x| x.trim_end().to_string())
            .collect();
        if let Some(cmd) = body.first().and_then(|c| c.strip_prefix("$ hrg")) {
            let args = cmd.split_whitespace().map(str::to_string).collect();
            out.push((args, body[1..].to_vec()));
        }
    }
    out
}

/// `expected` (with `...` wildcards) matches `actual` in order.
fn matches(expected: &[String], actual: &[String]) -> Result<(), String> {
    let mut i = 0;
    let mut skipping = false;
    for e in expected {
        if e.trim() == "..." {
            skipping = true;
            continue;
        }
        loop {
            match actual.get(i) {
                None => return Err(format!("not found in the output: {e}")),
                Some(a) if a == e => {
                    i += 1;
                    skipping = false;
                    break;
                }
                Some(a) if !skipping => return Err(format!("expected `{e}`, got `{a}`")),
                Some(_) => i += 1,
            }
        }
    }
    if !skipping && i != actual.len() {
        return Err(format!("the output goes on: `{}`", actual[i]));
    }
    Ok(())
}

#[test]
fn examples_match_the_program() {
    let readme = include_str!("../README.md");
    let examples = blocks(readme);
    assert!(examples.len() >= 5, "found {} examples", examples.len());
    for (args, expected) in examples {
        let out = Command::new(env!("CARGO_BIN_EXE_hrg"))
            .args(&args)
            .output()
            .unwrap();
        // an error example shows standard error
        let text = if out.status.success() {
            out.stdout
        } else {
            out.stderr
        };
        let actual: Vec<String> = String::from_utf8(text)
            .unwrap()
            .lines()
            .map(|x| x.trim_end().to_string())
            .collect();
        if let Err(e) = matches(&expected, &actual) {
            panic!("README example `hrg {}`: {e}", args.join(" "));
        }
    }
}
