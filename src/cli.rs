//! What every subcommand shares: the registry, exit codes, argument parsers, compiling with the
//! diagnostics printed, and the plant modules of a program.

use spinet_engine::compile::Origin;
use spinet_engine::diag::SourceFile;
use spinet_engine::kind::{Registry, Role};
use spinet_engine::units::{parse_expr, Dim};
use spinet_engine::{compile_file, Options, Program};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// How a network file is read: `--set` overrides and where its includes are found.
#[derive(clap::Args, Clone, Default)]
pub struct Compile {
    /// Override a parameter: a network parameter, a template instance's (`inst.param`), a
    /// module's (`module.path.param`), or one element of a list (`path[i]`).
    #[arg(long = "set", value_name = "PATH=VALUE", value_parser = parse_set)]
    pub set: Vec<(String, String)>,
    /// Overrides from a YAML file of `PATH: VALUE` lines (what `spinet optimize` writes as
    /// best.yaml); repeatable, a later file wins over an earlier one and `--set` over both.
    #[arg(long = "set-file", value_name = "FILE.yaml", value_parser = parse_set_file)]
    pub set_file: Vec<SetFile>,
    /// A folder searched for an include that is not beside the including file (repeatable;
    /// also `SPINET_LIB`, folders separated by `:`).
    #[arg(
        long = "lib",
        value_name = "DIR",
        env = "SPINET_LIB",
        value_delimiter = ':'
    )]
    pub lib: Vec<PathBuf>,
    /// Accept absolute include paths (relative ones are the rule).
    #[arg(long)]
    pub absolute_includes: bool,
}

impl Compile {
    /// The compile options with `extra` overrides after the command line's.
    pub fn options_with(&self, extra: &[(String, String)]) -> Options {
        // A set-file's line is where its overrides' errors point, unless a later one replaces it.
        let mut origins = std::collections::HashMap::new();
        for f in &self.set_file {
            for (k, _) in &f.sets {
                let origin = Origin {
                    arg: format!("--set-file {}", f.path),
                    file: Some(f.source.clone()),
                };
                origins.insert(k.clone(), origin);
            }
        }
        for (k, _) in self.set.iter().chain(extra) {
            origins.remove(k);
        }
        Options {
            overrides: self
                .set_file
                .iter()
                .flat_map(|f| &f.sets)
                .chain(&self.set)
                .chain(extra)
                .cloned()
                .collect(),
            origins,
            lib: self.lib.clone(),
            absolute_includes: self.absolute_includes,
            allow: None,
        }
    }

    pub fn options(&self) -> Options {
        self.options_with(&[])
    }
}

/// Exit codes: 0 success, 1 invalid input, 2 usage or I/O error (clap also uses 2).
pub const INVALID: u8 = 1;
pub const USAGE: u8 = 2;

/// Every kind the command knows: the engine's users assemble the registry, not the engine.
pub fn registry() -> Registry {
    let mut r = Registry::new();
    spinet_modules::register(&mut r);
    spinet_sim::register(&mut r);
    r
}

/// The overrides of a `--set-file`, in file order.
#[derive(Clone, Debug)]
pub struct SetFile {
    pub path: String,
    pub sets: Vec<(String, String)>,
    /// Its text as read, so that an override's error can point at its line.
    pub source: Arc<SourceFile>,
}

/// A YAML map `PATH: VALUE` (a number or a quantity such as `117 deg`).
pub fn parse_set_file(path: &str) -> Result<SetFile, String> {
    if path.trim().is_empty() {
        return Err(
            "a set-file needs its name (`--set-file FILE.yaml`, `--at 'T:@FILE.yaml'`)".into(),
        );
    }
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let value: serde_yaml::Value =
        serde_yaml::from_str(&text).map_err(|e| format!("{path}: not YAML: {e}"))?;
    const WHAT: &str = "a set-file is a YAML map of `PATH: VALUE` lines (what `spinet optimize` \
                        writes as best.yaml)";
    let map = match value {
        serde_yaml::Value::Mapping(map) => map,
        serde_yaml::Value::Null => return Err(format!("{path} is empty: {WHAT}")),
        // Not serde's message: it quotes the whole document when that is one string.
        _ => return Err(format!("{path}: {WHAT}, not a single value or a list")),
    };
    let mut v = Vec::new();
    for (k, x) in map {
        let key = k
            .as_str()
            .ok_or_else(|| format!("{path}: a key is not a name"))?;
        let value = match x {
            serde_yaml::Value::Number(n) => n.to_string(),
            serde_yaml::Value::String(s) => s,
            serde_yaml::Value::Bool(b) => b.to_string(),
            _ => {
                return Err(format!(
                    "{path}: the value of `{key}` is a list or a map; a set-file's value is a \
                     number, a quantity such as `115 deg` or a word"
                ))
            }
        };
        v.push((key.to_string(), value));
    }
    Ok(SetFile {
        path: path.to_string(),
        sets: v,
        source: Arc::new(SourceFile {
            name: path.into(),
            text,
        }),
    })
}

/// `PATH=VALUE` of `--set`.
pub fn parse_set(s: &str) -> Result<(String, String), String> {
    match s.split_once('=') {
        Some((k, v)) if !k.trim().is_empty() && !v.trim().is_empty() => {
            Ok((k.trim().to_string(), v.trim().to_string()))
        }
        _ => Err(format!(
            "`{s}` is not PATH=VALUE (e.g. `G_M=2.2` or `left.knee.theta=110 deg`)"
        )),
    }
}

/// A duration with its unit, such as `10 s`, `500 ms`, `2 min` (as in network files).
pub fn parse_duration(s: &str) -> Result<f64, String> {
    let q = parse_expr(s)
        .and_then(|e| e.eval(&mut |_| None))
        .map_err(|e| e.message)?;
    if q.dim == Dim::NONE {
        return Err(format!(
            "`{s}` needs a unit, e.g. `{} s` or `{} ms`",
            s.trim(),
            s.trim()
        ));
    }
    if q.dim != Dim::TIME {
        return Err(format!("`{s}` is {}, not a duration", q.dim));
    }
    let secs = q.value;
    if !(secs.is_finite() && secs > 0.0 && secs <= 1e7) {
        return Err(format!("`{s}`: a duration is positive and at most 10^7 s"));
    }
    Ok(secs)
}

/// Lowest and highest tick rate a network may run at.
pub const RATES: (f64, f64) = (1e-3, 1e6);

/// A tick rate: `500` (ticks per second), `500 Hz`, `1 kHz`.
pub fn parse_rate(s: &str) -> Result<f64, String> {
    let q = parse_expr(s)
        .and_then(|e| e.eval(&mut |_| None))
        .map_err(|e| e.message)?;
    if q.dim != Dim::NONE && q.dim != Dim::FREQUENCY {
        return Err(format!("`{s}` is {}, not a rate", q.dim));
    }
    let (lo, hi) = RATES;
    if !(q.value >= lo && q.value <= hi) {
        return Err(format!("`{s}`: a rate is between {lo} Hz and {hi} Hz"));
    }
    Ok(q.value)
}

/// Compile or print the failure; `Err(exit code)` when it failed.
pub fn compile_or_report(file: &Path, reg: &Registry, opts: &Options) -> Result<Program, u8> {
    let c = compile_file(file, reg, opts);
    match c.result {
        Ok(p) => Ok(p),
        Err(ref e) => {
            eprint!("{}", c.render());
            Err(if e.io.is_some() { USAGE } else { INVALID })
        }
    }
}

/// A number without trailing zeros.
pub fn fmt_num(x: f64) -> String {
    let s = format!("{x:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The program modules whose kind has `role`.
pub fn of_role(program: &Program, reg: &Registry, role: Role) -> Vec<usize> {
    (0..program.modules.len())
        .filter(|&i| {
            reg.get(&program.modules[i].kind)
                .is_some_and(|k| k.role == role)
        })
        .collect()
}

/// Modules whose kind is a physics plant.
pub fn plants(program: &Program, reg: &Registry) -> Vec<usize> {
    of_role(program, reg, Role::Plant)
}

/// The fall flags of every plant: its `fallen` output, or one per body (`b1_fallen`, …) of a
/// plant with several.
pub fn fall_flags(program: &Program, reg: &Registry) -> Vec<spinet_engine::kind::Slot> {
    plants(program, reg)
        .into_iter()
        .flat_map(|i| &program.modules[i].outputs)
        .filter(|(name, _)| name == "fallen" || name.ends_with("_fallen"))
        .map(|(_, slot)| *slot)
        .collect()
}
