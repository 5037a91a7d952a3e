//! `cargo xtask bench`: the measurements behind BENCHMARKS.md, printed as Markdown.
//!
//! - criterion benches of rbot_core (native): `planar`, `rigid` and `planning` (A* on a 1000 × 1000
//!   grid, against the `pathfinding` crate),
//! - the same rigid-body and planning workloads compiled to wasm (`crates/rbot_bench_wasm`, sharing
//!   `crates/rbot_core/benches/shared/{rigid,planning}_workloads.rs`) and timed under node, once with
//!   the bench profile (opt-level 3, like criterion) and once with the release profile the app ships
//!   (opt-level "z"); tables of native versus wasm with the ratios,
//! - the release `.wasm` size, raw and gzip -9,
//! - navigation → first rendered frame in headless Chromium, median of 5, for a 2D and a 3D lesson,
//!   and frames per second while orbiting a 3D view (tests/e2e/first-frame.mjs).
//!
//! `--no-criterion` reuses criterion's last estimates (target/criterion); `--no-site` skips the web
//! build, its size and the first-frame time.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::util::{self, cargo, check_args, cmd, exec, has_flag, run_captured};
use crate::{tools, web};

/// The rigid-body kernels, each timed as rbot_core's function and as the inline baseline
/// `<name>_inline` (names as in rigid_workloads.rs and criterion's ids).
const RIGID_KERNELS: &[&str] = &["exp3", "log3", "exp6", "log6", "adjoint"];

/// The planning workload (rbot_core) and its `pathfinding` baseline (native only), as criterion ids
/// in the group `planning`.
const PLANNING_WORKLOAD: &str = "astar_octile_1000";
const PLANNING_BASELINE: &str = "pathfinding_astar_1000";
/// The C-space rebuild workload (no baseline), criterion id in the group `planning`.
const CSPACE_WORKLOAD: &str = "cspace_256";

/// `cargo xtask bench [--no-criterion] [--no-site]`.
pub fn run(args: &[String]) -> Result<(), String> {
    check_args(args, &["--no-criterion", "--no-site"], &[])?;
    if !has_flag(args, "--no-criterion") {
        let mut c = cargo();
        c.args([
            "bench",
            "-p",
            "rbot_core",
            "--bench",
            "planar",
            "--bench",
            "rigid",
            "--bench",
            "planning",
        ]);
        exec(c)?;
    }
    tools::ensure_web_build_tools()?;
    let wasm_opt3 = wasm_workloads(&["--profile", "bench"], "opt3")?;
    let wasm_optz = wasm_workloads(&["--release"], "optz")?;
    print_rigid_table(&wasm_opt3, &wasm_optz)?;
    print_planning_table(&wasm_opt3, &wasm_optz)?;
    if has_flag(args, "--no-site") {
        return Ok(());
    }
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
    for line in out.lines().filter(|l| {
        l.starts_with("first-frame") || l.starts_with("drag-fps") || l.starts_with("play-fps")
    }) {
        println!("| {line} |");
    }
    Ok(())
}

/// Builds rbot_bench_wasm with `profile_args`, runs wasm-bindgen (`--target nodejs`) into
/// `target/bench-wasm/<label>`, times the workloads with node and returns `(name, ns per call)`.
fn wasm_workloads(profile_args: &[&str], label: &str) -> Result<Vec<(String, f64)>, String> {
    let mut c = cargo();
    c.arg("build").args(profile_args).args([
        "--target",
        "wasm32-unknown-unknown",
        "-p",
        "rbot_bench_wasm",
    ]);
    exec(c)?;
    // Both the bench and the release profile write to the `release` folder.
    let wasm = util::target_dir().join("wasm32-unknown-unknown/release/rbot_bench_wasm.wasm");
    let out_dir = util::target_dir().join("bench-wasm").join(label);
    let mut c = cmd("wasm-bindgen");
    c.args(["--target", "nodejs", "--out-dir"])
        .arg(&out_dir)
        .arg(&wasm);
    exec(c)?;
    let mut c = Command::new("node");
    c.arg(util::root().join("crates/rbot_bench_wasm/bench.cjs"))
        .arg(&out_dir);
    let (ok, out) = run_captured(c)?;
    if !ok {
        return Err("the wasm benchmark failed under node".to_owned());
    }
    Ok(parse_wasm_output(&out))
}

/// `wasm <name> <ns>` lines.
fn parse_wasm_output(out: &str) -> Vec<(String, f64)> {
    out.lines()
        .filter_map(|l| {
            let mut parts = l.split_whitespace();
            (parts.next()? == "wasm").then_some(())?;
            let name = parts.next()?.to_owned();
            let ns = parts.next()?.parse::<f64>().ok()?;
            Some((name, ns))
        })
        .collect()
}

fn lookup(results: &[(String, f64)], name: &str) -> Option<f64> {
    results.iter().find(|(n, _)| n == name).map(|(_, ns)| *ns)
}

fn criterion_dir() -> PathBuf {
    util::target_dir().join("criterion")
}

/// The median point estimate (ns) of criterion's last run of `group/name`.
fn criterion_median_ns(dir: &Path, group: &str, name: &str) -> Option<f64> {
    let path = dir.join(group).join(name).join("new/estimates.json");
    let json = std::fs::read_to_string(path).ok()?;
    median_point_estimate(&json)
}

/// `"median": { …, "point_estimate": X, … }` from criterion's estimates.json (std only, no JSON
/// parser): the first `point_estimate` after the `"median"` key.
fn median_point_estimate(json: &str) -> Option<f64> {
    let after = &json[json.find("\"median\"")?..];
    let key = "\"point_estimate\":";
    let rest = after[after.find(key)? + key.len()..].trim_start();
    let end = rest.find([',', '}']).unwrap_or(rest.len());
    rest[..end].trim().parse().ok()
}

fn fmt_ns(ns: Option<f64>) -> String {
    ns.map_or_else(|| "–".to_owned(), |v| format!("{v:.1} ns"))
}

fn fmt_ratio(a: Option<f64>, b: Option<f64>) -> String {
    match (a, b) {
        (Some(a), Some(b)) if b > 0.0 => format!("{:.2}×", a / b),
        _ => "–".to_owned(),
    }
}

fn print_rigid_table(opt3: &[(String, f64)], optz: &[(String, f64)]) -> Result<(), String> {
    let dir = criterion_dir();
    println!(
        "\n| kernel | native | native inline | ratio | wasm | wasm inline | ratio | wasm/native | wasm opt-z (shipped) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let mut missing = Vec::new();
    for kernel in RIGID_KERNELS {
        let inline = format!("{kernel}_inline");
        let native = criterion_median_ns(&dir, "rigid", kernel);
        let native_inline = criterion_median_ns(&dir, "rigid", &inline);
        if native.is_none() || native_inline.is_none() {
            missing.push(*kernel);
        }
        let wasm = lookup(opt3, kernel);
        let wasm_inline = lookup(opt3, &inline);
        println!(
            "| {kernel} | {} | {} | {} | {} | {} | {} | {} | {} |",
            fmt_ns(native),
            fmt_ns(native_inline),
            fmt_ratio(native, native_inline),
            fmt_ns(wasm),
            fmt_ns(wasm_inline),
            fmt_ratio(wasm, wasm_inline),
            fmt_ratio(wasm, native),
            fmt_ns(lookup(optz, kernel)),
        );
    }
    if missing.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "no criterion estimates for {} in {} (run without --no-criterion)",
            missing.join(", "),
            dir.display()
        ))
    }
}

fn fmt_ms(ns: Option<f64>) -> String {
    ns.map_or_else(|| "–".to_owned(), |v| format!("{:.1} ms", v / 1e6))
}

fn print_planning_table(opt3: &[(String, f64)], optz: &[(String, f64)]) -> Result<(), String> {
    let dir = criterion_dir();
    let native = criterion_median_ns(&dir, "planning", PLANNING_WORKLOAD);
    let baseline = criterion_median_ns(&dir, "planning", PLANNING_BASELINE);
    let wasm = lookup(opt3, PLANNING_WORKLOAD);
    println!(
        "\n| workload | native | native pathfinding | ratio | wasm | wasm/native | wasm opt-z (shipped) |"
    );
    println!("|---|---|---|---|---|---|---|");
    println!(
        "| {PLANNING_WORKLOAD} | {} | {} | {} | {} | {} | {} |",
        fmt_ms(native),
        fmt_ms(baseline),
        fmt_ratio(native, baseline),
        fmt_ms(wasm),
        fmt_ratio(wasm, native),
        fmt_ms(lookup(optz, PLANNING_WORKLOAD)),
    );
    let cspace = criterion_median_ns(&dir, "planning", CSPACE_WORKLOAD);
    let cspace_wasm = lookup(opt3, CSPACE_WORKLOAD);
    println!(
        "| {CSPACE_WORKLOAD} | {} | – | – | {} | {} | {} |",
        fmt_ms(cspace),
        fmt_ms(cspace_wasm),
        fmt_ratio(cspace_wasm, cspace),
        fmt_ms(lookup(optz, CSPACE_WORKLOAD)),
    );
    if native.is_some() && baseline.is_some() {
        Ok(())
    } else {
        Err(format!(
            "no criterion estimates for planning in {} (run without --no-criterion)",
            dir.display()
        ))
    }
}

fn gzip9_len(path: &Path) -> Result<u64, String> {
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

#[cfg(test)]
mod tests {
    use super::{median_point_estimate, parse_wasm_output};

    #[test]
    fn reads_criterion_median_and_node_lines() {
        let json = r#"{"mean":{"confidence_interval":{"confidence_level":0.95,"lower_bound":1.0,"upper_bound":2.0},"point_estimate":1.5,"standard_error":0.1},"median":{"confidence_interval":{"confidence_level":0.95,"lower_bound":40.1,"upper_bound":44.0},"point_estimate":42.25,"standard_error":0.5}}"#;
        assert_eq!(median_point_estimate(json), Some(42.25));
        assert_eq!(median_point_estimate("{}"), None);
        let out = "noise\nwasm exp3 46.77\nwasm log3 x\nwasm adjoint 12.5\n";
        assert_eq!(
            parse_wasm_output(out),
            vec![("exp3".to_owned(), 46.77), ("adjoint".to_owned(), 12.5)]
        );
    }
}
