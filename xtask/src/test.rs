//! `cargo xtask test`: every check and test, then a summary. The README's test command.
//!
//! Steps, in order (a failed step does not stop the others unless they depend on it):
//! 1. set-up (tools, Debian packages, npm packages) — nothing else runs if it fails,
//! 2. `cargo fmt --check`, the layering check, clippy with `-D warnings` (native, while building
//!    every target of the native tests, see [`linting_build_env`]; then wasm),
//! 3. native tests: unit, property, doc and `egui_kittest` snapshot tests (wgpu on lavapipe),
//! 4. rustdoc with `-D warnings`,
//! 5. `wasm-pack test --headless --chrome` of rbot_core in Debian's Chromium (fails unless every
//!    browser test module passed tests),
//! 6. the release web build, then the browser end-to-end tests (playwright-core + Chromium).
//!
//! Step 6 is the longest chain of the run, so it starts right after the set-up on its own thread and
//! runs alongside steps 2–5: the release build in its own target folder (`target/web`, so it never
//! waits for their cargo lock; its long single-threaded end, fat LTO of the whole app into one wasm,
//! uses the core they leave idle), then the end-to-end tests as soon as the build is there. The
//! steps 2–5 run at a lower priority (nice 10, [`yield_to_web_build`]), so the chain gets a core
//! whenever it wants one. Its output is printed, and its steps recorded, after step 5. Each step's
//! time is its own wall-clock time; the total is the wall-clock time of the whole command.

use std::os::unix::fs::PermissionsExt as _;
use std::process::Command;
use std::time::Instant;

use crate::tools::{self, CHROMEDRIVER, CHROMIUM};
use crate::util::{self, cargo, check_args, cmd, exec, run_captured, timed};
use crate::{deps, web};

struct Step {
    name: &'static str,
    result: Result<String, String>,
    secs: f64,
}

/// The outcome of the steps run so far.
#[derive(Default)]
struct Runner {
    steps: Vec<Step>,
}

impl Runner {
    /// Runs one step, records its result and duration, returns whether it passed.
    fn step(&mut self, name: &'static str, f: &mut dyn FnMut() -> Result<String, String>) -> bool {
        println!("\n==== {name} ====");
        let (result, secs) = timed(f);
        self.record(name, result, secs)
    }

    /// Records a step that ran elsewhere (the web build's thread); returns whether it passed.
    fn record(&mut self, name: &'static str, result: Result<String, String>, secs: f64) -> bool {
        if let Err(e) = &result {
            eprintln!("---- {name} FAILED: {e}");
        }
        let ok = result.is_ok();
        self.steps.push(Step { name, result, secs });
        ok
    }

    /// Prints the summary table (each step's own time, then the command's wall-clock time since
    /// `started`); `Err` if any step failed.
    fn summary(&self, started: Instant) -> Result<(), String> {
        println!("\n==== summary ====");
        let mut failed = 0;
        for s in &self.steps {
            let (mark, detail) = match &s.result {
                Ok(d) => ("ok  ", d.clone()),
                Err(e) => {
                    failed += 1;
                    ("FAIL", e.lines().next().unwrap_or("").to_owned())
                }
            };
            println!("{mark}  {:>6.1} s  {:<58} {detail}", s.secs, s.name);
        }
        println!(
            "total {:.1} min (wall clock); browser screenshots in {}",
            started.elapsed().as_secs_f64() / 60.0,
            artefacts_dir().display()
        );
        if failed == 0 {
            println!("all {} steps passed", self.steps.len());
            Ok(())
        } else {
            Err(format!("{failed} of {} steps failed", self.steps.len()))
        }
    }
}

fn cargo_step(
    args: &[&str],
    env: &[(&str, std::ffi::OsString)],
    done: &str,
) -> Result<String, String> {
    let mut c = cargo();
    c.args(args);
    for (k, v) in env {
        c.env(k, v);
    }
    exec(c).map(|()| done.to_owned())
}

/// `cargo xtask test`.
pub fn run(args: &[String]) -> Result<(), String> {
    check_args(args, &[], &[])?;
    let started = Instant::now();
    let mut r = Runner::default();
    if !r.step("set-up (tools, Debian and npm packages)", &mut || {
        tools::run(&[]).map(|()| "installed".to_owned())
    }) {
        return r.summary(started);
    }
    let site = web::default_site_dir();
    println!(
        "\n==== web build (release), then the browser end-to-end tests: started alongside the next steps; their log follows later ===="
    );
    let web_job = {
        let site = site.clone();
        std::thread::spawn(move || web_chain(&site))
    };
    yield_to_web_build();
    static_checks(&mut r);
    r.step(
        "native tests (unit, property, doc, kittest snapshots)",
        &mut native_tests,
    );
    r.step("rustdoc -D warnings", &mut || {
        cargo_step(
            &["doc", "--workspace", "--no-deps", "--exclude", "xtask"],
            &[("RUSTDOCFLAGS", "-D warnings".into())],
            "clean",
        )
    });
    r.step(
        "rbot_core in Chromium (wasm-pack test --headless --chrome)",
        &mut browser_unit_tests,
    );
    println!(
        "\n==== web build (release), then the browser end-to-end tests (ran alongside the steps above) ===="
    );
    let chain = web_job.join().unwrap_or_else(|_| WebChain {
        build: (Err("the web build thread panicked".to_owned()), 0.0),
        end_to_end: None,
        log: String::new(),
    });
    print!("{}", chain.log);
    let (result, secs) = chain.build;
    r.record(
        "web build (release, alongside the steps above)",
        result.map(|()| {
            let bytes = std::fs::metadata(web::wasm_path(&site)).map_or(0, |m| m.len());
            format!("{:.2} MB wasm", bytes as f64 / 1e6)
        }),
        secs,
    );
    match chain.end_to_end {
        Some((result, secs)) => {
            r.record(
                "browser end-to-end (playwright-core + Chromium, after the web build)",
                result,
                secs,
            );
        }
        None => steps_skipped("browser end-to-end: skipped because the web build failed"),
    }
    r.summary(started)
}

/// Lowers the priority (nice 10) of this thread, and so of every command it starts from now on, so
/// that the web chain's thread — started before, the longest chain of the run (release build, then
/// the end-to-end tests) — gets a core whenever it wants one, and the other steps fill the rest. On Linux a nice value belongs to one thread (the main thread's id is the process id),
/// so the web build keeps its normal priority. Best effort: without `renice` nothing changes but the
/// order in which the two cores are shared.
fn yield_to_web_build() {
    let pid = std::process::id().to_string();
    let _ = Command::new("renice")
        .args(["-n", "10", "-p", &pid])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status();
}

/// Steps 2: formatting, the layering check and clippy, native and for the browser.
fn static_checks(r: &mut Runner) {
    r.step("rustfmt", &mut || {
        cargo_step(&["fmt", "--all", "--", "--check"], &[], "formatted")
    });
    r.step("layering (cargo tree)", &mut || {
        deps::run().map(|()| "holds".to_owned())
    });
    r.step(
        "clippy -D warnings (native, all targets), linting while it builds the tests",
        &mut || {
            let mut c = cargo();
            c.args(["test", "--workspace", "--all-targets", "--no-run"])
                .envs(linting_build_env());
            exec(c).map(|()| "clean".to_owned())
        },
    );
    r.step(
        "clippy -D warnings (wasm32, browser-safe APIs)",
        &mut || {
            cargo_step(
                &[
                    "clippy",
                    "-p",
                    "rbot_app",
                    "-p",
                    "rbot_lessons",
                    "-p",
                    "rbot_scene",
                    "-p",
                    "rbot_core",
                    "--lib",
                    "--target",
                    "wasm32-unknown-unknown",
                    "--",
                    "-D",
                    "warnings",
                ],
                &[(
                    "CLIPPY_CONF_DIR",
                    util::root().join("xtask/clippy_wasm").into_os_string(),
                )],
                "clean",
            )
        },
    );
}

/// The environment that makes cargo compile the workspace's own crates with `clippy-driver`
/// instead of `rustc`, with `-D warnings` — what `cargo clippy` sets, but for a real build:
/// clippy-driver lints and then goes on to generate code. So the native lint and the test build are
/// one compilation of every crate, where `cargo clippy` followed by `cargo test` compiled each
/// dependency twice (once checked, once built) and type-checked each workspace crate twice. The
/// test run uses the same environment, so it reuses that build instead of starting over (cargo
/// fingerprints the wrapper). Dependencies are compiled by plain rustc, as under `cargo clippy`.
fn linting_build_env() -> Vec<(&'static str, std::ffi::OsString)> {
    vec![
        ("RUSTC_WORKSPACE_WRAPPER", clippy_driver().into_os_string()),
        (
            "CLIPPY_ARGS",
            "-D__CLIPPY_HACKERY__warnings__CLIPPY_HACKERY__".into(),
        ),
    ]
}

/// The toolchain's `clippy-driver`: next to the `cargo` running this xtask (as `cargo clippy`
/// finds it), else the rustup proxy on `PATH`.
fn clippy_driver() -> std::path::PathBuf {
    std::env::var_os("CARGO")
        .map(|c| std::path::PathBuf::from(c).with_file_name("clippy-driver"))
        .filter(|p| p.is_file())
        .unwrap_or_else(|| "clippy-driver".into())
}

fn steps_skipped(message: &str) {
    eprintln!("---- {message}");
}

/// Where the browser tests save screenshots.
pub fn artefacts_dir() -> std::path::PathBuf {
    util::target_dir().join("e2e-artifacts")
}

/// A private runtime dir for Mesa (otherwise it prints "XDG_RUNTIME_DIR is invalid").
fn xdg_runtime_dir() -> std::path::PathBuf {
    let dir = util::target_dir().join("xdg-runtime");
    std::fs::create_dir_all(&dir).ok();
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o700)).ok();
    dir
}

fn native_tests() -> Result<String, String> {
    let mut c = cargo();
    c.args(["test", "--workspace", "--no-fail-fast"])
        .envs(linting_build_env())
        .env("XDG_RUNTIME_DIR", xdg_runtime_dir())
        .env_remove("UPDATE_SNAPSHOTS");
    let (ok, out) = run_captured(c)?;
    let passed = count_passed(&out);
    if ok && passed > 0 {
        Ok(format!("{passed} tests passed"))
    } else if ok {
        Err("no native test ran".to_owned())
    } else {
        Err(format!(
            "native tests failed ({passed} passed before the failure)"
        ))
    }
}

/// Sums `N passed` over every `test result:` line.
fn count_passed(output: &str) -> usize {
    output
        .lines()
        .filter(|l| l.contains("test result:"))
        .filter_map(|l| {
            let (before, _) = l.split_once(" passed")?;
            before.rsplit(' ').next()?.parse::<usize>().ok()
        })
        .sum()
}

/// The modules of rbot_core's integration-test binary (`tests/all/`) that run in the browser, each of
/// which must report passed tests there: the known values and seeded samples of the planar,
/// rigid-body, planning, robot (presets, URDF, inertia), inverse-kinematics, mobility, spatial
/// manipulability, dynamics, control, pendulum and mecanum-base (homework 18) checks. The proptest modules are native only and empty on wasm.
const BROWSER_MODULES: &[&str] = &[
    "control_known",
    "double_pendulum_known",
    "dynamics_known",
    "ik_known",
    "inertia_known",
    "known_mobility",
    "known_planning",
    "known_rigid",
    "known_values",
    "manipulability_3d",
    "mecanum_dynamics_known",
    "mecanum_known",
    "robots_known",
    "sampled_dynamics",
    "sampled_ik",
    "sampled_planning",
    "sampled_properties",
    "sampled_rigid",
    "sampled_robots",
    "simulate_known",
];

/// The modules of [`BROWSER_MODULES`] with no `test <module>::… ... ok` line in `output`.
fn browser_modules_missing(output: &str) -> Vec<&'static str> {
    BROWSER_MODULES
        .iter()
        .copied()
        .filter(|m| {
            let prefix = format!("test {m}::");
            !output
                .lines()
                .any(|l| l.trim_start().starts_with(&prefix) && l.trim_end().ends_with("ok"))
        })
        .collect()
}

fn browser_unit_tests() -> Result<String, String> {
    let mut c = cmd("wasm-pack");
    c.args([
        "test",
        "--headless",
        "--chrome",
        "--chromedriver",
        CHROMEDRIVER,
        "crates/rbot_core",
    ])
    .env("WASM_BINDGEN_TEST_TIMEOUT", "180");
    let (ok, out) = run_captured(c)?;
    let passed = count_passed(&out);
    // wasm-bindgen-test-runner's message for tests not configured to run in a browser.
    if out.lines().any(|l| l.trim_start().starts_with("skipping")) {
        return Err(
            "a browser test binary was skipped instead of run (missing run_in_browser?)".to_owned(),
        );
    }
    if !ok {
        return Err(format!("browser tests failed ({passed} passed)"));
    }
    let missing = browser_modules_missing(&out);
    if !missing.is_empty() {
        return Err(format!(
            "these test modules ran no test in the browser: {} ({passed} tests passed)",
            missing.join(", ")
        ));
    }
    Ok(format!(
        "{passed} tests passed in Chromium ({} modules)",
        BROWSER_MODULES.len()
    ))
}

/// What the web build's thread did: the release build, then (if it passed) the end-to-end tests,
/// each with its result and time, and everything they printed.
struct WebChain {
    build: (Result<(), String>, f64),
    end_to_end: Option<(Result<String, String>, f64)>,
    log: String,
}

/// The longest chain of the run, on its own thread: the release web build (its own target folder,
/// so it never waits on the other steps' cargo lock), then the browser end-to-end tests on it.
fn web_chain(site: &std::path::Path) -> WebChain {
    let mut log = String::new();
    let build = timed(|| web::build_logged(web::Profile::Release, site, &mut log));
    let end_to_end = build.0.is_ok().then(|| {
        log.push_str("\n---- browser end-to-end (playwright-core + Chromium) ----\n");
        timed(|| end_to_end(site, &mut log))
    });
    WebChain {
        build,
        end_to_end,
        log,
    }
}

fn end_to_end(site: &std::path::Path, log: &mut String) -> Result<String, String> {
    let artefacts = artefacts_dir();
    std::fs::create_dir_all(&artefacts).map_err(|e| e.to_string())?;
    let mut c = Command::new("node");
    c.current_dir(util::root().join("tests/e2e"))
        .env("PATH", util::path_with_tools())
        .env("SITE_DIR", site)
        .env("ARTIFACTS_DIR", &artefacts)
        .env("CHROMIUM", CHROMIUM)
        .args(["--test", "--test-reporter=spec", "--test-concurrency=1"]);
    let start = log.len();
    let ran = util::run_logged(c, log);
    let passed = log[start..]
        .lines()
        .find_map(|l| l.trim().strip_prefix("ℹ pass "))
        .and_then(|n| n.trim().parse::<usize>().ok())
        .unwrap_or(0);
    if ran.is_err() {
        return Err(format!("end-to-end tests failed ({passed} passed)"));
    }
    if passed == 0 {
        return Err("no end-to-end test ran".to_owned());
    }
    Ok(format!("{passed} tests passed"))
}

#[cfg(test)]
mod tests {
    use super::{BROWSER_MODULES, browser_modules_missing, count_passed};

    #[test]
    fn counts_passed_tests_over_binaries() {
        let out = "test result: ok. 10 passed; 0 failed\nfoo\ntest result: ok. 3 passed; 0 failed; 0 ignored\n\
                   test result: FAILED. 0 passed; 1 failed";
        assert_eq!(count_passed(out), 13);
        assert_eq!(count_passed("nothing"), 0);
    }

    #[test]
    fn every_browser_module_must_have_passed_a_test() {
        let all = BROWSER_MODULES
            .iter()
            .map(|m| format!("test {m}::some_test ... ok"))
            .collect::<Vec<_>>()
            .join("\n");
        assert!(browser_modules_missing(&all).is_empty());
        let failed = all.replace(
            "test known_values::some_test ... ok",
            "test known_values::some_test ... FAILED",
        );
        assert_eq!(browser_modules_missing(&failed), vec!["known_values"]);
        assert_eq!(browser_modules_missing("").len(), BROWSER_MODULES.len());
    }
}
