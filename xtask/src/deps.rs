//! `cargo xtask check-deps`: the layering of ARCHITECTURE.md, enforced with `cargo tree`.
//!
//! - `rbot_core` depends directly on nalgebra, thiserror and roxmltree only, and on nothing of UI or
//!   web (egui, eframe, wgpu, winit, web-sys, js-sys, wasm-bindgen), on any target.
//! - `rbot_scene` does not depend on `rbot_core` (it draws; it does not know robots).
//! - `rbot_lessons` does not depend on eframe or winit (lessons run in any egui host).

use crate::util::cargo;

/// The only direct (normal) dependencies `rbot_core` may have.
const CORE_ALLOWED: &[&str] = &["nalgebra", "thiserror", "roxmltree"];

const UI_AND_WEB: &[&str] = &[
    "egui",
    "eframe",
    "egui-wgpu",
    "egui-winit",
    "wgpu",
    "winit",
    "web-sys",
    "js-sys",
    "wasm-bindgen",
];

fn tree(package: &str, depth: Option<u32>) -> Result<Vec<String>, String> {
    let mut c = cargo();
    c.args([
        "tree", "-p", package, "-e", "normal", "--target", "all", "--prefix", "none", "--format",
        "{p}",
    ]);
    if let Some(d) = depth {
        c.args(["--depth", &d.to_string()]);
    }
    let out = c.output().map_err(|e| format!("cargo tree: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cargo tree -p {package} failed: {}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    Ok(text
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .map(str::to_owned)
        .collect())
}

/// Runs the checks; `Err` lists every violation.
pub fn run() -> Result<(), String> {
    let mut problems = Vec::new();

    let core_direct = tree("rbot_core", Some(1))?;
    for dep in core_direct.iter().skip(1) {
        if !CORE_ALLOWED.contains(&dep.as_str()) {
            problems.push(format!(
                "rbot_core depends directly on {dep} (only {} are allowed)",
                CORE_ALLOWED.join(", ")
            ));
        }
    }
    for dep in tree("rbot_core", None)? {
        if UI_AND_WEB.contains(&dep.as_str()) {
            problems.push(format!("rbot_core depends (transitively) on {dep}"));
        }
    }
    if tree("rbot_scene", None)?.iter().any(|d| d == "rbot_core") {
        problems.push("rbot_scene depends on rbot_core".to_owned());
    }
    for dep in tree("rbot_lessons", None)? {
        if dep == "eframe" || dep == "winit" {
            problems.push(format!("rbot_lessons depends on {dep}"));
        }
    }
    if problems.is_empty() {
        println!("check-deps: the layering holds");
        Ok(())
    } else {
        Err(format!("layering violations:\n  {}", problems.join("\n  ")))
    }
}
