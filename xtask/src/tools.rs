//! Installing what the builds and tests need, idempotently and only from package registries:
//! the wasm32 target (rustup), pinned `wasm-bindgen-cli` and `wasm-pack` (compiled from crates.io
//! once per machine into a versioned cache outside the clone, [`util::tools_cache`]), Debian
//! packages (Chromium, ChromeDriver, Mesa's lavapipe), and the npm packages of the browser tests
//! (from the committed `package-lock.json`).

use std::path::Path;

use crate::util::{self, cargo, cmd, exec, has_flag, output};

/// The wasm-bindgen version; must equal the `=` pin in the workspace `Cargo.toml` (checked against
/// `Cargo.lock`), because the CLI and the library must match exactly.
pub const WASM_BINDGEN_VERSION: &str = "0.2.130";
/// The wasm-pack version.
pub const WASM_PACK_VERSION: &str = "0.15.1";
/// Debian packages: headless browser, its WebDriver, and the Vulkan software rasterizer (lavapipe).
pub const DEBIAN_PACKAGES: &[&str] = &["chromium", "chromium-driver", "mesa-vulkan-drivers"];
/// The browser the tests drive.
pub const CHROMIUM: &str = "/usr/bin/chromium";
/// Its WebDriver.
pub const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// `cargo xtask setup [--no-system]`.
pub fn run(args: &[String]) -> Result<(), String> {
    util::check_args(args, &["--no-system"], &[])?;
    ensure_web_build_tools()?;
    ensure_wasm_pack()?;
    if !has_flag(args, "--no-system") {
        ensure_debian_packages()?;
    }
    ensure_npm_packages()?;
    println!("setup: everything is installed");
    Ok(())
}

/// What `serve` needs: the wasm32 target and the wasm-bindgen CLI.
pub fn ensure_web_build_tools() -> Result<(), String> {
    ensure_wasm_target()?;
    check_lockfile_pin()?;
    ensure_wasm_bindgen()
}

fn ensure_wasm_target() -> Result<(), String> {
    let installed = output("rustup", &["target", "list", "--installed"]);
    match installed {
        Some(list) if list.lines().any(|l| l.trim() == "wasm32-unknown-unknown") => Ok(()),
        Some(_) => {
            let mut c = cmd("rustup");
            c.args(["target", "add", "wasm32-unknown-unknown"]);
            exec(c)
        }
        None => {
            println!(
                "setup: rustup not found; assuming the wasm32-unknown-unknown target is installed"
            );
            Ok(())
        }
    }
}

/// Fails if `Cargo.lock` resolved a wasm-bindgen other than [`WASM_BINDGEN_VERSION`].
fn check_lockfile_pin() -> Result<(), String> {
    let lock = std::fs::read_to_string(util::root().join("Cargo.lock"))
        .map_err(|e| format!("read Cargo.lock: {e}"))?;
    let mut lines = lock.lines();
    while let Some(line) = lines.next() {
        if line.trim() == "name = \"wasm-bindgen\"" {
            let version = lines.next().unwrap_or_default().trim();
            let expected = format!("version = \"{WASM_BINDGEN_VERSION}\"");
            if version != expected {
                return Err(format!(
                    "Cargo.lock has wasm-bindgen {version}, but xtask pins the CLI at {WASM_BINDGEN_VERSION}; \
                     keep `wasm-bindgen = \"={WASM_BINDGEN_VERSION}\"` in Cargo.toml and xtask/src/tools.rs in sync"
                ));
            }
            return Ok(());
        }
    }
    Err("Cargo.lock has no wasm-bindgen entry".to_owned())
}

/// A tool compiled from crates.io at an exact version.
pub struct PinnedTool {
    /// The program whose `--version` must print `"{program} {version}"`.
    pub program: &'static str,
    /// The crate that provides it.
    pub krate: &'static str,
    /// The exact version.
    pub version: &'static str,
    /// Whether `cargo install --locked` works for this release.
    pub locked: bool,
    /// Extra `cargo install` arguments.
    pub install_args: &'static [&'static str],
}

/// The wasm-bindgen CLI (`wasm-bindgen`, `wasm-bindgen-test-runner`). `--locked` fails for this
/// release (a locked dependency is missing from the registry). Without default features it has no
/// TLS stack (rustls and aws-lc-rs are a third of its build): it never downloads anything here.
pub const WASM_BINDGEN: PinnedTool = PinnedTool {
    program: "wasm-bindgen",
    krate: "wasm-bindgen-cli",
    version: WASM_BINDGEN_VERSION,
    locked: false,
    install_args: &["--no-default-features"],
};

/// wasm-pack, for `wasm-pack test --headless --chrome`.
pub const WASM_PACK: PinnedTool = PinnedTool {
    program: "wasm-pack",
    krate: "wasm-pack",
    version: WASM_PACK_VERSION,
    locked: true,
    install_args: &[],
};

/// Every pinned tool; their `bin` folders go first on `PATH` ([`util::path_with_tools`]).
pub const PINNED: &[PinnedTool] = &[WASM_BINDGEN, WASM_PACK];

/// The version line `program --version` prints when run from `dir/bin`.
fn installed_version(dir: &Path, program: &str) -> Option<String> {
    let out = std::process::Command::new(dir.join("bin").join(program))
        .arg("--version")
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_owned())
}

/// Makes sure `tool` is in its cache folder ([`util::tool_dir`]), checked by running it: an absent,
/// broken or other-version install is rebuilt. The build goes to a private temporary folder that is
/// renamed into place only when it works, so an interrupted install (or two clones installing at
/// once) never leaves a half-installed tool to be trusted.
fn ensure_cargo_tool(tool: &PinnedTool) -> Result<(), String> {
    let want = format!("{} {}", tool.program, tool.version);
    let dir = util::tool_dir(tool.krate, tool.version);
    if installed_version(&dir, tool.program).as_deref() == Some(want.as_str()) {
        return Ok(());
    }
    let cache = util::tools_cache();
    std::fs::create_dir_all(&cache).map_err(|e| format!("create {}: {e}", cache.display()))?;
    let staging = cache.join(format!(
        ".{}-{}.partial-{}",
        tool.krate,
        tool.version,
        std::process::id()
    ));
    std::fs::remove_dir_all(&staging).ok();
    println!(
        "setup: compiling {} {} into {} (a few minutes, once per machine)",
        tool.krate,
        tool.version,
        dir.display()
    );
    let mut c = cargo();
    c.args([
        "install",
        tool.krate,
        "--version",
        &format!("={}", tool.version),
        "--root",
    ])
    .arg(&staging)
    .args(tool.install_args)
    // The tools' own build: optimised enough for what they do (rewrite one .wasm, drive a browser),
    // much faster to compile than opt-level 3.
    .env("CARGO_PROFILE_RELEASE_OPT_LEVEL", "1")
    .env("CARGO_TARGET_DIR", staging.join("build"));
    if tool.locked {
        c.arg("--locked");
    }
    let built = exec(c);
    std::fs::remove_dir_all(staging.join("build")).ok();
    if let Err(e) = built {
        std::fs::remove_dir_all(&staging).ok();
        return Err(e);
    }
    match installed_version(&staging, tool.program) {
        Some(v) if v == want => {}
        other => {
            std::fs::remove_dir_all(&staging).ok();
            return Err(format!(
                "{} --version gives {other:?} after installing {want}",
                tool.program
            ));
        }
    }
    // Another clone may have finished first; theirs is as good as ours.
    std::fs::remove_dir_all(&dir).ok();
    if let Err(e) = std::fs::rename(&staging, &dir) {
        std::fs::remove_dir_all(&staging).ok();
        if installed_version(&dir, tool.program).as_deref() != Some(want.as_str()) {
            return Err(format!("move {} into {}: {e}", tool.krate, dir.display()));
        }
    }
    match installed_version(&dir, tool.program) {
        Some(v) if v == want => Ok(()),
        other => Err(format!(
            "{} --version gives {other:?} in {}",
            tool.program,
            dir.display()
        )),
    }
}

fn ensure_wasm_bindgen() -> Result<(), String> {
    ensure_cargo_tool(&WASM_BINDGEN)
}

/// The pinned wasm-pack (for `wasm-pack test --headless --chrome`).
pub fn ensure_wasm_pack() -> Result<(), String> {
    ensure_cargo_tool(&WASM_PACK)
}

fn debian_package_installed(name: &str) -> bool {
    output("dpkg-query", &["-W", "-f=${Status}", name])
        .is_some_and(|s| s.trim() == "install ok installed")
}

/// Chromium, ChromeDriver and lavapipe from Debian (with `sudo -n` when not root).
pub fn ensure_debian_packages() -> Result<(), String> {
    ensure_debian(DEBIAN_PACKAGES)
}

/// The Debian `packages` that are not installed yet, installed with apt (with `sudo -n` when not
/// root); on a system without dpkg, a line saying what to install.
pub fn ensure_debian(packages: &[&str]) -> Result<(), String> {
    if output("dpkg-query", &["--version"]).is_none() {
        println!(
            "setup: not a Debian system; install {} yourself",
            packages.join(", ")
        );
        return Ok(());
    }
    let missing: Vec<&str> = packages
        .iter()
        .copied()
        .filter(|p| !debian_package_installed(p))
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    println!("setup: installing Debian packages {}", missing.join(" "));
    let is_root = output("id", &["-u"]).is_some_and(|s| s.trim() == "0");
    let apt = |args: &[&str]| {
        // sudo resets the environment, so the variable goes on the command line.
        let mut c = if is_root { cmd("env") } else { cmd("sudo") };
        if !is_root {
            c.args(["-n", "env"]);
        }
        c.args(["DEBIAN_FRONTEND=noninteractive", "apt-get"])
            .args(args);
        c
    };
    exec(apt(&["update", "-q"]))?;
    let mut install = vec!["install", "-y", "-q"];
    install.extend(&missing);
    exec(apt(&install))
}

/// The oldest Node.js the browser tests run on (`node --test --test-concurrency`, playwright-core).
pub const MIN_NODE: (u32, u32) = (20, 10);

/// Fails with a clear message unless `node` is at least [`MIN_NODE`].
fn check_node_version() -> Result<(), String> {
    let version = output("node", &["--version"])
        .ok_or("node is not installed (Node.js ≥ 20.10 is needed)")?;
    let mut parts = version
        .trim()
        .trim_start_matches('v')
        .split('.')
        .map(|p| p.parse::<u32>().unwrap_or(0));
    let found = (parts.next().unwrap_or(0), parts.next().unwrap_or(0));
    if found >= MIN_NODE {
        Ok(())
    } else {
        Err(format!(
            "Node.js {} is too old: the browser tests need ≥ {}.{} (node --test --test-concurrency, playwright-core)",
            version.trim(),
            MIN_NODE.0,
            MIN_NODE.1
        ))
    }
}

/// `npm ci` in `tests/e2e` when `node_modules` is missing or older than the lock file.
pub fn ensure_npm_packages() -> Result<(), String> {
    check_node_version()?;
    let dir = util::root().join("tests/e2e");
    let lock = dir.join("package-lock.json");
    let marker = dir.join("node_modules/.package-lock.json");
    if is_newer_or_equal(&marker, &lock) {
        return Ok(());
    }
    let mut c = cmd("npm");
    // --ignore-scripts: no install script may run (and download) anything.
    c.args([
        "ci",
        "--ignore-scripts",
        "--no-audit",
        "--no-fund",
        "--loglevel=error",
    ])
    .current_dir(&dir);
    exec(c)
}

fn is_newer_or_equal(a: &Path, b: &Path) -> bool {
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    match (modified(a), modified(b)) {
        (Some(ta), Some(tb)) => ta >= tb,
        _ => false,
    }
}
