//! `cargo xtask build-web`: the web site in `target/site` (or `--out`).
//!
//! 1. `cargo rustc -p rbot_app --lib --target wasm32-unknown-unknown --crate-type cdylib [--release]`
//!    — building the library as a cdylib *only* lets the release profile's LTO apply (cargo drops
//!    LTO for a crate that is both `cdylib` and `rlib`). It builds in its own target folder,
//!    `target/web` ([`web_target_dir`]): nothing else builds for wasm in release, so nothing is lost,
//!    and the test command can run it alongside the native steps without waiting on their cargo
//!    lock.
//! 2. `wasm-bindgen --target web --no-typescript` into `site/pkg/`.
//! 3. `index.html` and `web/` copied next to it.
//!
//! wasm-opt is not run: wasm-pack would download it from outside the registries, and Debian's
//! binaryen 108 produces broken wasm. The size is measured in `BENCHMARKS.md` without it.

use std::path::PathBuf;

use crate::tools;
use crate::util::{self, cargo, check_args, cmd, exec, flag_value, has_flag};

/// Build profile of the web build.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Profile {
    /// The size-tuned release profile (what users download).
    Release,
    /// Fast to build, large and slow (for debugging).
    Debug,
}

/// `cargo xtask build-web [--debug] [--out DIR]`.
pub fn run(args: &[String]) -> Result<(), String> {
    check_args(args, &["--debug"], &["--out"])?;
    let profile = if has_flag(args, "--debug") {
        Profile::Debug
    } else {
        Profile::Release
    };
    let out = flag_value(args, "--out").map_or_else(default_site_dir, PathBuf::from);
    tools::ensure_web_build_tools()?;
    build(profile, &out)
}

/// `target/site`.
pub fn default_site_dir() -> PathBuf {
    util::target_dir().join("site")
}

/// The `.wasm` file of a built site.
pub fn wasm_path(site: &std::path::Path) -> PathBuf {
    site.join("pkg/rbot_app_bg.wasm")
}

/// Empties `out` for a new build, refusing to delete a folder that is not an earlier site (so that
/// `--out .` or a typo cannot remove anything else).
fn clean_output_dir(out: &std::path::Path) -> Result<(), String> {
    let Ok(mut entries) = std::fs::read_dir(out) else {
        return Ok(()); // Does not exist yet.
    };
    let empty = entries.next().is_none();
    if !empty && !out.join("pkg/rbot_app.js").is_file() {
        return Err(format!(
            "{} is not empty and is not an rbot site (no pkg/rbot_app.js); refusing to delete it",
            out.display()
        ));
    }
    std::fs::remove_dir_all(out).map_err(|e| format!("clean {}: {e}", out.display()))
}

/// The web build's own cargo target folder, `target/web`.
pub fn web_target_dir() -> PathBuf {
    util::target_dir().join("web")
}

/// Builds the site into `out`, streaming the tools' output.
pub fn build(profile: Profile, out: &std::path::Path) -> Result<(), String> {
    let done = build_with(profile, out, &mut |c| exec(c))?;
    println!("{done}");
    Ok(())
}

/// Builds the site into `out` with the tools' output captured into `log` instead (for a build that
/// runs alongside other steps).
pub fn build_logged(
    profile: Profile,
    out: &std::path::Path,
    log: &mut String,
) -> Result<(), String> {
    let done = build_with(profile, out, &mut |c| util::run_logged(c, log))?;
    log.push_str(&done);
    log.push('\n');
    Ok(())
}

fn build_with(
    profile: Profile,
    out: &std::path::Path,
    run: &mut dyn FnMut(std::process::Command) -> Result<(), String>,
) -> Result<String, String> {
    let mut c = cargo();
    c.env("CARGO_TARGET_DIR", web_target_dir());
    c.args([
        "rustc",
        "-p",
        "rbot_app",
        "--lib",
        "--target",
        "wasm32-unknown-unknown",
        "--crate-type",
        "cdylib",
    ]);
    if profile == Profile::Release {
        c.arg("--release");
    }
    run(c)?;
    let dir = if profile == Profile::Release {
        "release"
    } else {
        "debug"
    };
    let wasm = web_target_dir()
        .join("wasm32-unknown-unknown")
        .join(dir)
        .join("rbot_app.wasm");

    clean_output_dir(out)?;
    let pkg = out.join("pkg");
    let mut c = cmd("wasm-bindgen");
    c.arg(&wasm)
        .arg("--out-dir")
        .arg(&pkg)
        .args(["--target", "web", "--no-typescript"]);
    if profile == Profile::Release {
        // Function names are only for stack traces (1 MB raw, ~0.3 MB gzipped); panic messages stay.
        c.arg("--remove-name-section");
    }
    run(c)?;

    let root = util::root();
    std::fs::copy(root.join("index.html"), out.join("index.html"))
        .map_err(|e| format!("copy index.html: {e}"))?;
    util::copy_dir(&root.join("web"), &out.join("web"))?;
    let size = std::fs::metadata(wasm_path(out)).map_or(0, |m| m.len());
    Ok(format!(
        "build-web: {} ({:.2} MB of wasm)",
        out.display(),
        size as f64 / 1e6
    ))
}
