mod alloc;
mod b4lc;
mod bus;
mod cli;
mod engine;
mod fixtures;
mod fuzz_corpus;
mod hostile;
mod optimize;
mod recording;
mod runbot;
mod traces;

use spinet_engine::kind::Registry;
use spinet_engine::{compile_str, Options, Program};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The kinds the `spinet` command registers.
pub fn registry() -> Registry {
    let mut r = Registry::new();
    spinet_modules::register(&mut r);
    spinet_sim::register(&mut r);
    r
}

pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Run the `spinet` binary from the project root.
pub fn spinet(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_spinet"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("spinet runs")
}

/// The plant's report in a `spinet run` printout: its `robot: NAME = VALUE` lines.
pub fn plant_report(out: &str) -> Vec<(String, f64)> {
    out.lines()
        .filter_map(|l| l.strip_prefix("robot: "))
        .filter_map(|l| l.split_once(" = "))
        .filter_map(|(n, v)| Some((n.to_string(), v.trim().parse().ok()?)))
        .collect()
}

/// Compile YAML text, panicking with the rendered diagnostics if it fails.
pub fn compile(text: &str) -> Program {
    compile_with(text, &[])
}

pub fn compile_with(text: &str, set: &[(&str, &str)]) -> Program {
    let opts = Options {
        overrides: set
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect(),
        ..Default::default()
    };
    let name = root().join("tests/inline.yaml");
    let c = compile_str(name.to_str().unwrap(), text, &registry(), &opts);
    let r = c.render();
    c.result
        .unwrap_or_else(|_| panic!("compilation failed:\n{r}"))
}

/// A scratch folder unique to this test process and name.
pub fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("spinet-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Every shipped network file (networks/**.yaml that is not a library).
pub fn shipped_networks() -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![root().join("networks")];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "yaml") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}
