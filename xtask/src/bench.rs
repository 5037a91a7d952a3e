//! `cargo xtask bench`: the measurements behind BENCHMARKS.md, printed as Markdown.
//!
//! - criterion benches of rbot_core (native),
//! - the release `.wasm` size, raw and gzip -9,
//! - navigation → first rendered frame in headless Chromium, median of 5 (tests/e2e/first-frame.mjs).

use std::process::Command;

use crate::util::{self, cargo, check_args, exec, has_flag, run_captured};
use crate::{tools, web};

/// `cargo xtask bench [--no-criterion]`.
pub fn run(args: &[String]) -> Result<(), String> {
    check_args(args, &["--no-criterion"], &[])?;
    if !has_flag(args, "--no-criterion") {
        let mut c = cargo();
        c.args(["bench", "-p", "rbot_core", "--bench", "planar"]);
        exec(c)?;
    }
    tools::ensure_web_build_tools()?;
    tools::ensure_npm_packages()?;
    let site = web::default_site_dir();
    web::build(web::Profile::Release, &site)?;
    let wasm = web::wasm_path(&site);
    let raw = std::fs::metadata(&wasm).map_err(|e| e.to_string())?.len();
    let gz = gzip9_len(&wasm)?;
    let mut c = Command::new("node");
    c.current_dir(util::root().join("tests/e2e"))
        .env("SITE_DIR", &site)
        .env("CHROMIUM", tools::CHROMIUM)
        .arg("first-frame.mjs");
    let (ok, out) = run_captured(c)?;
    if !ok {
        return Err("first-frame measurement failed".to_owned());
    }
    println!("\n| measurement | value |\n|---|---|");
    println!(
        "| release wasm, raw | {:.2} MB ({raw} bytes) |",
        raw as f64 / 1e6
    );
    println!(
        "| release wasm, gzip -9 | {:.2} MB ({gz} bytes) |",
        gz as f64 / 1e6
    );
    if let Some(line) = out.lines().find(|l| l.starts_with("first-frame")) {
        println!("| {line} |");
    }
    Ok(())
}

fn gzip9_len(path: &std::path::Path) -> Result<u64, String> {
    let out = Command::new("gzip")
        .args(["-9", "-c"])
        .arg(path)
        .output()
        .map_err(|e| format!("gzip: {e}"))?;
    if !out.status.success() {
        return Err("gzip failed".to_owned());
    }
    Ok(out.stdout.len() as u64)
}
