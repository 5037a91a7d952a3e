//! Project automation for rbot, run as `cargo xtask <command>` (an alias in `.cargo/config.toml`).
//!
//! - `serve [--port N] [--no-build] [--debug]`: build the release web app and serve it on
//!   `http://127.0.0.1:8080/` (or `--port`).
//! - `test`: install what is missing, then run every check and test, print a summary, exit non-zero
//!   on any failure. This is the README's test command and what `.ci/run` calls.
//! - `build-web [--debug] [--out DIR]`: build the site (default `target/site`).
//! - `setup [--no-system]`: install the tools (idempotent); `--no-system` skips Debian packages.
//! - `check-deps`: enforce the crate layering with `cargo tree`.
//! - `bench`: run the benchmarks behind `BENCHMARKS.md`.
//!
//! Everything is fetched from crates.io, the npm registry and Debian only; tools are pinned and
//! compiled once per machine into a versioned cache outside the clone (`~/.cache/rbot/tools/`), so
//! a second run, and a second clone, reuse them.

#![allow(clippy::print_stdout, reason = "a command-line tool reports on stdout")]

mod bench;
mod deps;
mod pinocchio;
mod serve;
mod test;
mod tools;
mod util;
mod web;

use std::process::ExitCode;

fn usage() -> &'static str {
    "usage: cargo xtask <serve [--port N] [--no-build] [--debug] | test | build-web [--debug] [--out DIR] | \
     setup [--no-system] | check-deps | bench [--no-criterion] [--no-site] [--only-dynamics]>"
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(command) = args.first() else {
        eprintln!("{}", usage());
        return ExitCode::FAILURE;
    };
    let rest = &args[1..];
    let result = match command.as_str() {
        "serve" => serve::run(rest),
        "test" => test::run(rest),
        "build-web" => web::run(rest),
        "setup" => tools::run(rest),
        "check-deps" => deps::run(),
        "bench" => bench::run(rest),
        "-h" | "--help" | "help" => {
            println!("{}", usage());
            Ok(())
        }
        other => Err(format!("unknown command `{other}`\n{}", usage())),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: {message}");
            ExitCode::FAILURE
        }
    }
}
