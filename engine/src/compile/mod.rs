//! The compiler: network file -> [`Program`].
//!
//! parse (serde_yaml) -> includes -> templates and groups expanded, kinds and parameters bound
//! (units to SI, `$refs` resolved, `--set` overrides applied) -> ports and connections checked
//! -> petgraph over direct-feedthrough edges -> cycle check -> schedule -> arena layout.
//! Every stage collects all its errors before stopping.

mod elab;
mod figures;
mod layout;
mod link;
mod load;
mod schedule;
mod shape;
mod top;
mod value;

use crate::diag::{Diagnostic, FileId, Loc, Seg, SourceFile, Sources};
use crate::kind::Registry;
use crate::program::Program;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Options of one compilation.
#[derive(Default, Clone, Debug)]
pub struct Options {
    /// `--set path=value`: a network parameter (`G_M`), a template parameter of an instance
    /// (`left_leg.theta`) or a module parameter (`left_leg.knee.gain.k`).
    pub overrides: Vec<(String, String)>,
    /// Where an override came from when not `--set` (e.g. `--set-file best.yaml`), by path:
    /// its error messages name that instead, and point into its set-file.
    pub origins: HashMap<String, Origin>,
    /// Folders searched for an include that is not beside the including file (`--lib DIR`,
    /// `SPINET_LIB`).
    pub lib: Vec<PathBuf>,
    /// Accept absolute include paths (`--absolute-includes`); relative ones are the rule.
    pub absolute_includes: bool,
    /// When set (the daemon's `--allow`): every file read, the network and what it includes,
    /// must lie inside one of these folders.
    pub allow: Option<Vec<PathBuf>>,
}

/// Where an override came from, when not `--set`.
#[derive(Clone, Debug)]
pub struct Origin {
    /// The command-line item that set it, for messages: `--set-file best.yaml`, `--at 0.5 s`.
    pub arg: String,
    /// The set-file it was read from, when one: its messages point at its line there. The
    /// text is the one parsed, so the line is the one that was read.
    pub file: Option<Arc<SourceFile>>,
}

/// Why compilation failed.
#[derive(Debug)]
pub struct Failure {
    pub diags: Vec<Diagnostic>,
    /// The input could not be read (exit code 2), rather than being invalid (exit code 1).
    pub io: Option<String>,
}

impl Failure {
    fn io(m: String) -> Self {
        Failure {
            diags: Vec::new(),
            io: Some(m),
        }
    }

    fn invalid() -> Self {
        Failure {
            diags: Vec::new(),
            io: None,
        }
    }
}

/// The result of one compilation, with the sources kept for rendering diagnostics.
pub struct Compilation {
    pub sources: Sources,
    pub result: Result<Program, Failure>,
}

impl Compilation {
    /// Diagnostics rendered for a terminal (empty when it succeeded).
    pub fn render(&self) -> String {
        match &self.result {
            Ok(_) => String::new(),
            Err(f) => match &f.io {
                Some(m) => format!("error: {m}\n"),
                None => self.sources.render(&f.diags),
            },
        }
    }
}

/// Compile the network file at `path`.
pub fn compile_file(path: &Path, reg: &Registry, opts: &Options) -> Compilation {
    let mut sources = Sources::default();
    let mut diags = Vec::new();
    let result = load::load_root(path, &mut sources, &mut diags, opts).and_then(|files| {
        let places = override_places(&mut sources, opts);
        compile_files(&files, reg, opts, places, &mut diags)
    });
    finish(sources, result, diags)
}

/// Compile `text` as if it were the file `name` (includes resolve relative to it).
pub fn compile_str(name: &str, text: &str, reg: &Registry, opts: &Options) -> Compilation {
    let mut sources = Sources::default();
    let mut diags = Vec::new();
    let result = load::load_text(
        PathBuf::from(name),
        text.as_bytes().to_vec(),
        &mut sources,
        &mut diags,
        opts,
    )
    .and_then(|files| {
        let places = override_places(&mut sources, opts);
        compile_files(&files, reg, opts, places, &mut diags)
    });
    finish(sources, result, diags)
}

/// Where each override of `opts.origins` was written, for its messages: its origin's item
/// (`--set-file best.yaml`, `--at 0.5 s`), and its line in its set-file (each file added to
/// `sources` once), else that item and its path (`--at 0.5 s d.at`). An override without an
/// origin is `--set`'s.
fn override_places(sources: &mut Sources, opts: &Options) -> HashMap<String, (String, At)> {
    let mut ids: HashMap<*const SourceFile, FileId> = HashMap::new();
    let mut places = HashMap::new();
    for (path, origin) in &opts.origins {
        let at = match &origin.file {
            Some(f) => {
                let id = *ids
                    .entry(Arc::as_ptr(f))
                    .or_insert_with(|| sources.add(f.name.clone(), f.text.clone()));
                At::new(id, vec![Seg::from(path.as_str())])
            }
            None => At::arg(&format!("{} {path}", origin.arg)),
        };
        places.insert(path.clone(), (origin.arg.clone(), at));
    }
    places
}

fn finish(
    sources: Sources,
    result: Result<Program, Failure>,
    mut diags: Vec<Diagnostic>,
) -> Compilation {
    // A mistake inside a template is met once per instance: say it once.
    let mut seen = std::collections::HashSet::new();
    diags.retain(|d| seen.insert((d.message.clone(), format!("{:?}", d.loc))));
    let result = match result {
        Ok(p) if diags.is_empty() => Ok(p),
        Ok(_) => Err(Failure { diags, io: None }),
        Err(mut f) => {
            if f.io.is_none() {
                f.diags = diags;
            }
            Err(f)
        }
    };
    Compilation { sources, result }
}

fn compile_files(
    files: &load::Files,
    reg: &Registry,
    opts: &Options,
    places: HashMap<String, (String, At)>,
    diags: &mut Vec<Diagnostic>,
) -> Result<Program, Failure> {
    let root = &files.root;
    let top = At::new(root.file, Vec::new());
    // A file of templates only is a library: its templates are checked with their defaults.
    let library = root.spec.name.is_none()
        && root.spec.modules.is_empty()
        && root.spec.rate.is_none()
        && root.spec.figures.is_empty()
        && !root.spec.templates.is_empty();
    let name = match &root.spec.name {
        Some(n) => n.clone(),
        None if library => String::new(),
        None => {
            diags.push(
                Diagnostic::new(
                    "the network has no `name:`",
                    Some(top.child(Seg::from("spinet")).key_loc()),
                )
                .help("add `name: my_network` at the top level"),
            );
            String::new()
        }
    };
    // A part of a file that did not have the right shape was reported and left out: what
    // depends on it (an input it connected) stays silent rather than echo the error.
    let shape_errors = !diags.is_empty();
    let mut el = elab::Elab::new(reg, files, diags, opts, places);
    el.conn_failed |= shape_errors;
    let scope = el.network_scope();
    if library {
        el.library_templates(&scope);
        let linked = link::link(el, top::Iface::default(), &[])?;
        return program(linked, name, 1e-3, diags);
    }
    let dt = top::period(&mut el, &scope, &top);
    let duration = top::duration(&mut el, &scope, &top);
    el.scope_modules(
        &root.spec.modules,
        &root.spec.connections,
        "",
        1,
        &scope,
        &top,
    );
    let iface = top::interface(&mut el, root.spec.interface.as_ref(), &scope, &top);
    let figures = figures::declare(&mut el, &scope, &top);
    top::unused_overrides(&mut el);
    let linked = link::link(el, iface, &figures)?;
    let mut p = program(linked, name, dt.unwrap_or(1e-3), diags)?;
    p.duration = duration;
    p.figures = figures.into_iter().map(|d| d.figure).collect();
    Ok(p)
}

/// A linked network as a program: scheduled, laid out, and every module built once.
fn program(
    linked: link::Linked,
    name: String,
    dt: f64,
    diags: &mut Vec<Diagnostic>,
) -> Result<Program, Failure> {
    let (order, levels) = schedule::schedule(&linked.graph, &linked.insts);
    let mut p = layout::layout(&linked, &order, name, dt);
    for (m, &i) in p.modules.iter_mut().zip(&order) {
        m.level = levels[i];
    }
    // A kind checks in its build step what its declaration cannot express (an order between
    // two parameters): building each module once here turns a refusal into an error located
    // at the module, reported by `spinet check`, instead of a bare message when a run starts.
    for (m, &i) in p.modules.iter().zip(&order) {
        let inst = &linked.insts[i];
        if let Err(e) = (inst.kind.build)(&crate::kind::Build::of(m, p.dt * m.every as f64)) {
            // At the parameter it is about, if the file wrote one; else at the module.
            let loc = e
                .param
                .as_deref()
                .and_then(|n| inst.param_at.iter().find(|(p, _)| *p == n))
                .map_or_else(|| inst.at.key_loc(), |(_, at)| at.loc());
            diags.push(Diagnostic::new(e.message, Some(loc)));
        }
    }
    if !diags.is_empty() {
        return Err(Failure::invalid());
    }
    p.library = linked.library;
    Ok(p)
}

/// A place in a file, as a YAML path, for diagnostics; or a command-line item (`--set`).
#[derive(Clone, Debug)]
pub struct At {
    file: Option<FileId>,
    path: Vec<Seg>,
    /// Without a file: the command-line item, as `Loc::Arg` renders it (empty with one).
    arg: String,
}

impl At {
    fn new(file: FileId, path: Vec<Seg>) -> Self {
        At {
            file: Some(file),
            path,
            arg: String::new(),
        }
    }

    /// A value given on the command line by `arg` (`--set`, `--at 0.5 s`).
    fn arg(arg: &str) -> Self {
        At {
            file: None,
            path: Vec::new(),
            arg: arg.to_string(),
        }
    }

    fn child(&self, s: Seg) -> Self {
        let mut path = self.path.clone();
        path.push(s);
        At {
            file: self.file,
            path,
            arg: self.arg.clone(),
        }
    }

    /// The value (or its key), or the token at byte `offset` of it; or the command-line item.
    fn place(&self, key: bool, offset: Option<usize>) -> Loc {
        match self.file {
            Some(file) => Loc::Path {
                file,
                path: self.path.clone(),
                key,
                offset,
            },
            None => Loc::Arg(self.arg.clone()),
        }
    }

    fn loc(&self) -> Loc {
        self.place(false, None)
    }

    /// The token at byte `offset` of the value (inside an expression or a connection).
    fn loc_at(&self, offset: usize) -> Loc {
        self.place(false, Some(offset))
    }

    fn key_loc(&self) -> Loc {
        self.place(true, None)
    }
}
