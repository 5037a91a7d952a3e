//! Small helpers: paths, running commands, argument parsing.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// The workspace root (the parent of this crate's folder).
pub fn root() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.parent().unwrap_or(here).to_path_buf()
}

/// The shared target directory.
pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root().join("target"), PathBuf::from)
}

/// The per-machine cache of pinned tools, outside any clone, so that every clone on the machine
/// reuses one build: `$RBOT_TOOLS_CACHE` if set, else `$XDG_CACHE_HOME/rbot/tools`, else
/// `~/.cache/rbot/tools`; `target/tools` of this clone only when there is no home folder.
pub fn tools_cache() -> PathBuf {
    let non_empty = |k: &str| {
        std::env::var_os(k)
            .filter(|v| !v.is_empty())
            .map(PathBuf::from)
    };
    if let Some(dir) = non_empty("RBOT_TOOLS_CACHE") {
        return dir;
    }
    if let Some(dir) = non_empty("XDG_CACHE_HOME") {
        return dir.join("rbot").join("tools");
    }
    match non_empty("HOME") {
        Some(home) => home.join(".cache").join("rbot").join("tools"),
        None => target_dir().join("tools"),
    }
}

/// Where one pinned tool lives: `<cache>/<crate>-<version>` (`cargo install --root`), its programs
/// in `bin/`. Keyed by crate and version, so another version is another folder.
pub fn tool_dir(krate: &str, version: &str) -> PathBuf {
    tools_cache().join(format!("{krate}-{version}"))
}

/// `PATH` with the pinned tools' `bin` folders first.
pub fn path_with_tools() -> std::ffi::OsString {
    let mut paths: Vec<PathBuf> = crate::tools::PINNED
        .iter()
        .map(|t| tool_dir(t.krate, t.version).join("bin"))
        .collect();
    if let Some(p) = std::env::var_os("PATH") {
        paths.extend(std::env::split_paths(&p));
    }
    std::env::join_paths(paths).unwrap_or_default()
}

/// A command with the pinned tools on `PATH`, run from the workspace root.
pub fn cmd(program: &str) -> Command {
    let mut c = Command::new(program);
    c.current_dir(root()).env("PATH", path_with_tools());
    c
}

/// The `cargo` that runs this xtask (respects the toolchain file).
pub fn cargo() -> Command {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let mut c = cmd(&cargo);
    c.env_remove("RUSTFLAGS");
    c
}

/// Runs a command, streaming its output; `Err` with the command line on failure.
pub fn exec(mut command: Command) -> Result<(), String> {
    let line = describe(&command);
    println!("$ {}", short(&line));
    let status = command
        .status()
        .map_err(|e| format!("could not start {}: {e}", short(&line)))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{} failed ({status})", short(&line)))
    }
}

/// Runs a command, capturing stdout and stderr (also echoed), returning both.
pub fn run_captured(mut command: Command) -> Result<(bool, String), String> {
    let line = describe(&command);
    println!("$ {}", short(&line));
    let output = command
        .output()
        .map_err(|e| format!("could not start {}: {e}", short(&line)))?;
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    print!("{text}");
    Ok((output.status.success(), text))
}

/// Runs a command with its output captured, not echoed (for a job running alongside others, whose
/// log is printed when it ends): the command line and what it printed are appended to `log`.
pub fn run_logged(mut command: Command, log: &mut String) -> Result<(), String> {
    let line = describe(&command);
    log.push_str("$ ");
    log.push_str(&line);
    log.push('\n');
    let output = command
        .output()
        .map_err(|e| format!("could not start {line}: {e}"))?;
    log.push_str(&String::from_utf8_lossy(&output.stdout));
    log.push_str(&String::from_utf8_lossy(&output.stderr));
    if output.status.success() {
        Ok(())
    } else {
        Err(format!("{line} failed ({})", output.status))
    }
}

/// Standard output of `program args…` (with the pinned tools on `PATH`) if it runs and succeeds.
pub fn output(program: &str, args: &[&str]) -> Option<String> {
    let out = cmd(program).args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

fn short(line: &str) -> String {
    line.to_owned()
}

/// `program arg1 arg2 …` for logs (without the environment).
fn describe(command: &Command) -> String {
    let mut s = command.get_program().to_string_lossy().into_owned();
    for a in command.get_args() {
        s.push(' ');
        s.push_str(&a.to_string_lossy());
    }
    s
}

/// Value of `--name VALUE` in `args`.
pub fn flag_value<'a>(args: &'a [String], name: &str) -> Option<&'a str> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .map(String::as_str)
}

/// `true` if `--name` is in `args`.
pub fn has_flag(args: &[String], name: &str) -> bool {
    args.iter().any(|a| a == name)
}

/// Rejects arguments that are not in `known` (flags) or values following a `with_value` flag.
pub fn check_args(args: &[String], known: &[&str], with_value: &[&str]) -> Result<(), String> {
    let mut i = 0;
    while i < args.len() {
        let a = args[i].as_str();
        if with_value.contains(&a) {
            if args.get(i + 1).is_none() {
                return Err(format!("{a} needs a value"));
            }
            i += 2;
        } else if known.contains(&a) {
            i += 1;
        } else {
            return Err(format!("unknown argument `{a}`"));
        }
    }
    Ok(())
}

/// Measures the duration of `f` in seconds.
pub fn timed<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let start = Instant::now();
    let value = f();
    (value, start.elapsed().as_secs_f64())
}

/// Copies a directory tree.
pub fn copy_dir(from: &Path, to: &Path) -> Result<(), String> {
    std::fs::create_dir_all(to).map_err(|e| format!("create {}: {e}", to.display()))?;
    for entry in std::fs::read_dir(from).map_err(|e| format!("read {}: {e}", from.display()))? {
        let entry = entry.map_err(|e| e.to_string())?;
        let path = entry.path();
        let dest = to.join(entry.file_name());
        if path.is_dir() {
            copy_dir(&path, &dest)?;
        } else {
            std::fs::copy(&path, &dest)
                .map_err(|e| format!("copy {} → {}: {e}", path.display(), dest.display()))?;
        }
    }
    Ok(())
}

/// `(name, value)` of each `<prefix> <name> <value>` line of a benchmark program's output (the
/// wasm workloads under node, pinocchio's timings and checksums); other lines are skipped.
pub fn prefixed_values(out: &str, prefix: &str) -> Vec<(String, f64)> {
    out.lines()
        .filter_map(|l| {
            let mut parts = l.split_whitespace();
            (parts.next()? == prefix).then_some(())?;
            let name = parts.next()?.to_owned();
            let value = parts.next()?.parse::<f64>().ok()?;
            Some((name, value))
        })
        .collect()
}
