//! The dynamics peer of `cargo xtask bench`: pinocchio's CRBA, RNEA and ABA, timed by
//! `crates/rbot_core/benches/pinocchio/dynamics.cpp` on the same URDF files and inputs as
//! rbot_core's `dynamics` bench.
//!
//! pinocchio comes from PyPI: the `pin` wheel (pinned below) pulls in `libpinocchio`, whose wheel
//! carries the C++ headers, with Boost and urdfdom as `cmeel` wheels; `cmeel-urdfdom[build]` adds
//! urdfdom's headers. They go into a virtual environment under `target/pinocchio/venv`; Eigen is
//! Debian's `libeigen3-dev`. The program is compiled header-only with `g++ -O3 -DNDEBUG` (no
//! `-march`, like the Rust bench) and linked to urdfdom for the parser only. Without a C++
//! compiler or Python the peer is skipped with a note, so the rest of the bench still runs.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::tools;
use crate::util::{self, exec, output, run_captured};

/// The `pin` release the peer is built against (with its own pinned dependencies).
pub const PIN_VERSION: &str = "4.1.0";
/// The urdfdom headers, which `pin` leaves out of its runtime dependencies.
const URDFDOM_BUILD: &str = "cmeel-urdfdom[build]==6.0.0";

/// pinocchio's results: `(name, ns per call)` and the checksums `(name, value)`.
pub struct PeerResults {
    /// Median ns per call of each workload (the names of `dynamics_workloads.rs`).
    pub timings: Vec<(String, f64)>,
    /// The checksums the program printed.
    pub checksums: Vec<(String, f64)>,
}

/// The built peer program.
pub struct Peer {
    program: PathBuf,
}

/// Builds the peer when needed. When this machine has no `g++` or no `python3`, or setting the peer
/// up fails (no network for pip, no `sudo` for Eigen), prints why and returns `None`: the rest of
/// the bench goes on without the peer.
pub fn prepare() -> Option<Peer> {
    if output("g++", &["--version"]).is_none() {
        println!("bench: no g++ on this machine, so pinocchio is not timed (install g++)");
        return None;
    }
    if output("python3", &["--version"]).is_none() {
        println!("bench: no python3 on this machine, so pinocchio is not installed or timed");
        return None;
    }
    match build() {
        Ok(peer) => Some(peer),
        Err(e) => {
            println!("bench: pinocchio is not timed: setting it up failed: {e}");
            None
        }
    }
}

fn build() -> Result<Peer, String> {
    // Eigen's headers, and venv for a Debian python3 (a no-op where venv is already there).
    tools::ensure_debian(&["libeigen3-dev", "python3-venv"])?;
    let dir = util::target_dir().join("pinocchio");
    let prefix = ensure_venv(&dir)?;
    // Named by the pin release, so another release is another program; rebuilt when the source or
    // this xtask (which holds the compile flags) is newer.
    let program = dir.join(format!("dynamics-pin-{PIN_VERSION}"));
    let source = util::root().join("crates/rbot_core/benches/pinocchio/dynamics.cpp");
    let xtask = std::env::current_exe().unwrap_or_default();
    if is_stale(&program, &source) || is_stale(&program, &xtask) {
        compile(&source, &prefix, &program)?;
    }
    Ok(Peer { program })
}

impl Peer {
    /// One run of every workload.
    pub fn run(&self) -> Result<PeerResults, String> {
        let mut c = Command::new(&self.program);
        c.arg(util::root().join("assets/robots"));
        let (ok, out) = run_captured(c)?;
        if !ok {
            return Err("the pinocchio benchmark failed".to_owned());
        }
        Ok(PeerResults {
            timings: util::prefixed_values(&out, "pinocchio"),
            checksums: util::prefixed_values(&out, "check"),
        })
    }
}

/// The virtual environment with `pin` installed; returns its `cmeel.prefix` folder.
fn ensure_venv(dir: &Path) -> Result<PathBuf, String> {
    let venv = dir.join("venv");
    let stamp = venv.join(format!("rbot-pin-{PIN_VERSION}"));
    let prefix = venv.join(format!(
        "lib/python{}/site-packages/cmeel.prefix",
        python_version()?
    ));
    if stamp.exists() && prefix.exists() {
        return Ok(prefix);
    }
    println!(
        "bench: installing pin {PIN_VERSION} (pinocchio) from PyPI into {}",
        venv.display()
    );
    let mut c = Command::new("python3");
    c.args(["-m", "venv"]).arg(&venv);
    exec(c)?;
    let mut c = Command::new(venv.join("bin/pip"));
    c.args([
        "install",
        "-q",
        &format!("pin=={PIN_VERSION}"),
        URDFDOM_BUILD,
    ]);
    exec(c)?;
    std::fs::write(&stamp, "").map_err(|e| e.to_string())?;
    if !prefix.exists() {
        return Err(format!(
            "pin installed, but {} is missing",
            prefix.display()
        ));
    }
    Ok(prefix)
}

/// `3.11` for Python 3.11.x.
fn python_version() -> Result<String, String> {
    let out = output(
        "python3",
        &[
            "-c",
            "import sys; print(f'{sys.version_info[0]}.{sys.version_info[1]}')",
        ],
    )
    .ok_or("python3 does not run")?;
    Ok(out.trim().to_owned())
}

fn is_stale(program: &Path, source: &Path) -> bool {
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    match (modified(program), modified(source)) {
        (Some(p), Some(s)) => p < s,
        _ => true,
    }
}

/// `g++ -O3 -DNDEBUG` with pinocchio's compile definitions (those of its CMake target, without
/// the explicit template instantiation: the algorithms are compiled here, header-only).
fn compile(source: &Path, prefix: &Path, program: &Path) -> Result<(), String> {
    println!("bench: compiling the pinocchio peer (a few minutes on 2 cores)");
    let include = prefix.join("include");
    let lib = prefix.join("lib");
    let mut c = Command::new("g++");
    c.args([
        "-std=c++17",
        "-O3",
        "-DNDEBUG",
        "-w",
        "-DBOOST_MPL_LIMIT_LIST_SIZE=30",
        "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30",
        "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
        "-DBOOST_FUSION_INVOKE_MAX_ARITY=12",
        "-DPINOCCHIO_WITH_URDFDOM",
        "-DPINOCCHIO_URDFDOM_HEADERS_MAJOR_VERSION=3",
        "-DPINOCCHIO_URDFDOM_HEADERS_MINOR_VERSION=0",
        "-DPINOCCHIO_URDFDOM_HEADERS_PATCH_VERSION=0",
        "-I/usr/include/eigen3",
    ])
    .arg(format!("-I{}", include.display()))
    .arg(format!("-I{}", include.join("urdfdom_headers").display()))
    .arg(source)
    .arg(format!("-L{}", lib.display()))
    .args([
        "-lpinocchio_parsers",
        "-lpinocchio_default",
        "-lurdfdom_model",
    ])
    .arg(format!("-Wl,-rpath,{}", lib.display()))
    .arg("-o")
    .arg(program);
    exec(c)
}
