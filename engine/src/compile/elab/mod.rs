//! Elaboration: groups and templates expanded into module instances with resolved parameters.

use super::load::{Files, TemplateRef};
use super::value::{Eval, SVal, Scope};
use super::At;
use crate::diag::{did_you_mean, Diagnostic, Seg};
use crate::kind::{KindDecl, ParamType, ParamValue, PortInst, Registry};
use crate::spec::{Connection, Map, ModuleSpec, Value};
use crate::units::{Dim, Quantity};
use std::collections::HashMap;

pub use super::value::Reported;

mod templates;

pub struct Inst<'k> {
    pub path: String,
    pub kind: &'k KindDecl,
    pub params: Vec<(String, ParamValue)>,
    pub every: u32,
    pub at: At,
    pub inputs: Vec<PortInst>,
    pub outputs: Vec<PortInst>,
    /// Where each parameter given a value (in the file or by `--set`) was written.
    pub param_at: Vec<(&'k str, At)>,
}

/// A connection as written, with the scope its paths are relative to.
pub struct ConnRef {
    pub from: String,
    pub to: String,
    pub delay: u32,
    /// Group path prefix (`""` at the top, else `left_leg.`).
    pub prefix: String,
    pub at: At,
    /// Where `from` and `to` are written (a location and a byte offset into it).
    pub from_at: (At, usize),
    pub to_at: (At, usize),
}

pub struct Elab<'a, 'd> {
    pub reg: &'a Registry,
    pub files: &'a Files,
    pub templates: HashMap<&'a str, TemplateRef<'a>>,
    pub diags: &'d mut Vec<Diagnostic>,
    pub insts: Vec<Inst<'a>>,
    pub conns: Vec<ConnRef>,
    /// Every group path, for "this is a group" messages.
    pub groups: Vec<(String, At)>,
    /// Modules and template instances that failed (already reported): connections naming
    /// them stay silent rather than piling up follow-on errors.
    pub failed: std::collections::HashSet<String>,
    /// A connection entry was rejected before linking (its destination is unknown).
    pub conn_failed: bool,
    /// Checking a library file: templates elaborated with their defaults.
    pub library: bool,
    /// `--set path=value` overrides, with whether they were used.
    pub overrides: HashMap<String, (String, bool)>,
    /// Where an override was written when not by `--set` (`Options::origins`): the item that
    /// set it, and its set-file line or that item with its path.
    pub places: HashMap<String, (String, At)>,
    /// Every settable path seen, for suggestions on unknown `--set` paths.
    pub known_params: Vec<String>,
    template_stack: Vec<String>,
    /// Module instances per template, worked out before expanding one (see [`MAX_MODULES`]).
    counts: HashMap<String, u64>,
    /// The module limit was reported.
    too_many: bool,
}

/// Deepest chain of template instances inside template instances.
pub const MAX_TEMPLATE_DEPTH: usize = 32;
/// Most module instances one network expands to, and most instances (modules, template
/// instances, groups) one template instance may expand to: a 1 kB file of doubling templates
/// would otherwise ask for millions, of modules or of errors.
pub const MAX_MODULES: u64 = 250_000;

impl<'a, 'd> Elab<'a, 'd> {
    pub fn new(
        reg: &'a Registry,
        files: &'a Files,
        diags: &'d mut Vec<Diagnostic>,
        opts: &super::Options,
        places: HashMap<String, (String, At)>,
    ) -> Self {
        Elab {
            reg,
            files,
            templates: files.templates(),
            diags,
            insts: Vec::new(),
            conns: Vec::new(),
            groups: Vec::new(),
            failed: Default::default(),
            conn_failed: false,
            library: false,
            overrides: opts
                .overrides
                .iter()
                .map(|(k, v)| (k.clone(), (v.clone(), false)))
                .collect(),
            places,
            known_params: Vec::new(),
            template_stack: Vec::new(),
            counts: HashMap::new(),
            too_many: false,
        }
    }

    pub(super) fn err(&mut self, d: Diagnostic) -> Reported {
        self.diags.push(d);
        Reported
    }

    /// The evaluator of values, reporting into this elaboration's diagnostics.
    pub fn values(&mut self) -> Eval<'_> {
        Eval { diags: self.diags }
    }

    /// The network parameters of the root file, in order (later ones may use earlier ones).
    pub fn network_scope(&mut self) -> Scope<'static> {
        let root = &self.files.root;
        let mut scope = Scope {
            parent: None,
            vals: HashMap::new(),
        };
        for (name, v) in root.spec.params.iter() {
            self.known_params.push(name.clone());
            let at = At::new(
                root.file,
                vec![Seg::from("params"), Seg::from(name.as_str())],
            );
            let r = match self.take_override(name) {
                Some((text, oat)) => {
                    let r = self.values().eval_override(&text, &scope, &oat);
                    let what = format!("network parameter `{name}`");
                    self.same_kind(&what, r, (v, &scope, &at), &oat)
                }
                None => self.values().eval(v, &scope, &at).ok(),
            };
            let r = self.element_overrides(name, r, &scope);
            scope.vals.insert(name.clone(), r);
        }
        scope
    }

    /// An override of a network or template parameter (`what`, e.g. "network parameter
    /// `delay`") of the kind and unit of the value the file writes, `v` in `scope` at
    /// `written`: else the mismatch is reported at the override (`over`), not where `$name`
    /// is used. A bare 0 fits every unit (as for a kind's parameter), written or given; a
    /// written list is not compared (the command line sets its elements, each checked where
    /// it is used).
    pub(super) fn same_kind(
        &mut self,
        what: &str,
        r: Option<SVal>,
        (v, scope, written): (&Value, &Scope, &At),
        over: &At,
    ) -> Option<SVal> {
        let o = r.as_ref()?;
        // The written value's own errors are not this override's: they are not reported.
        let mut quiet = Vec::new();
        let Ok(w) = (Eval { diags: &mut quiet }).eval(v, scope, written) else {
            return r;
        };
        let message = match (&w, o) {
            // A bare 0 on either side: a written `0` stands for zero in whatever unit.
            (SVal::Q(w), SVal::Q(q)) if q.dim == w.dim || bare_zero(q) || bare_zero(w) => return r,
            (SVal::Bool(_), SVal::Bool(_))
            | (SVal::Word(_), SVal::Word(_))
            | (SVal::List(_), _) => return r,
            (SVal::Q(w), SVal::Q(q)) => format!(
                "unit mismatch: {what} must be {}, as the file writes it, found {}",
                w.dim.describe(),
                q.dim.describe()
            ),
            (w, o) => format!(
                "{what} must be {}, as the file writes it, found {}",
                w.describe(),
                o.describe()
            ),
        };
        let mut d = Diagnostic::new(message, Some(over.loc())).note("written here", written.loc());
        if let SVal::Q(w) = w {
            d = d.help(w.dim.how_to_write());
        }
        self.err(d);
        None
    }

    /// The override of `path`, if any, marked used, with where it was written.
    pub(super) fn take_override(&mut self, path: &str) -> Option<(String, At)> {
        let text = self.overrides.get_mut(path).map(|(v, used)| {
            *used = true;
            v.clone()
        })?;
        Some((text, self.override_at(path)))
    }

    /// Where the override of `path` was written, for its messages: its set-file line, or its
    /// command-line item (`--set PATH` unless `Options::origins` names another).
    pub(super) fn override_at(&self, path: &str) -> At {
        self.places
            .get(path)
            .map(|(_, at)| at.clone())
            .unwrap_or_else(|| At::arg(&format!("--set {path}")))
    }

    /// What set the override of `path`, to begin its messages: `--set` or its origin's item
    /// (`--set-file best.yaml`, `--at 0.5 s`).
    pub(super) fn override_origin(&self, path: &str) -> &str {
        self.places
            .get(path)
            .map_or("--set", |(arg, _)| arg.as_str())
    }

    /// A list value with its `--set path[i]=value` element overrides applied (one element of a
    /// list parameter, e.g. a Bezier coefficient an optimiser tunes). Every element's path is
    /// known for suggestions; an index past the end stays unused and is reported as such.
    pub(super) fn element_overrides(
        &mut self,
        path: &str,
        v: Option<SVal>,
        scope: &Scope,
    ) -> Option<SVal> {
        // Without overrides there is nothing to apply or to suggest.
        if self.overrides.is_empty() {
            return v;
        }
        let Some(SVal::List(mut items)) = v else {
            return v;
        };
        let mut ok = true;
        for (i, item) in items.iter_mut().enumerate() {
            let full = format!("{path}[{i}]");
            self.known_params.push(full.clone());
            let Some((text, oat)) = self.take_override(&full) else {
                continue;
            };
            match self.values().eval_override(&text, scope, &oat) {
                Some(SVal::Q(q)) => *item = q,
                Some(other) => {
                    self.err(Diagnostic::new(
                        format!(
                            "{} `{full}`: an element of a list is a number, not {}",
                            self.override_origin(&full),
                            other.describe()
                        ),
                        Some(oat.loc()),
                    ));
                    ok = false;
                }
                None => ok = false,
            }
        }
        ok.then_some(SVal::List(items))
    }

    /// Expand the modules and connections of one scope.
    pub fn scope_modules(
        &mut self,
        modules: &'a Map<ModuleSpec>,
        connections: &'a [Connection],
        prefix: &str,
        every: u32,
        scope: &Scope,
        at: &At,
    ) {
        for (name, m) in modules.iter() {
            let mat = at
                .child(Seg::from("modules"))
                .child(Seg::from(name.as_str()));
            if let Some(msg) = bad_name(name) {
                self.err(Diagnostic::new(msg, Some(mat.key_loc())));
                continue;
            }
            let path = format!("{prefix}{name}");
            self.module(m, path, every, scope, mat);
        }
        for (i, c) in connections.iter().enumerate() {
            let cat = at.child(Seg::from("connections")).child(Seg::Index(i));
            match c {
                Connection::Short(s) => match s.split_once("->") {
                    Some((f, t)) if !f.trim().is_empty() && !t.trim().is_empty() => {
                        let from_off = f.len() - f.trim_start().len();
                        let to_off = s.len() - t.len() + (t.len() - t.trim_start().len());
                        self.conns.push(ConnRef {
                            from: f.trim().to_string(),
                            to: t.trim().to_string(),
                            delay: 0,
                            prefix: prefix.to_string(),
                            from_at: (cat.clone(), from_off),
                            to_at: (cat.clone(), to_off),
                            at: cat,
                        })
                    }
                    _ => {
                        self.conn_failed = true;
                        self.err(
                            Diagnostic::new(format!("`{s}` is not a connection"), Some(cat.loc()))
                                .help("write `from_module.output -> to_module.input`"),
                        );
                    }
                },
                Connection::Full(fc) => {
                    let delay = fc.delay.unwrap_or(0);
                    if delay > 10_000 {
                        self.conn_failed = true;
                        self.err(Diagnostic::new(
                            format!("a delay of {delay} ticks is too long (at most 10000)"),
                            Some(cat.child(Seg::from("delay")).loc()),
                        ));
                        continue;
                    }
                    self.conns.push(ConnRef {
                        from: fc.from.trim().to_string(),
                        to: fc.to.trim().to_string(),
                        delay,
                        prefix: prefix.to_string(),
                        from_at: (cat.child(Seg::from("from")), 0),
                        to_at: (cat.child(Seg::from("to")), 0),
                        at: cat,
                    });
                }
            }
        }
    }

    fn module(&mut self, m: &'a ModuleSpec, path: String, every: u32, scope: &Scope, at: At) {
        let insts = self.insts.len();
        self.module_inner(m, path.clone(), every, scope, at);
        // No instance came of it: an error was reported, or a parameter it uses was.
        if self.insts.len() == insts && m.modules.is_none() {
            self.failed.insert(path);
        }
    }

    fn module_inner(&mut self, m: &'a ModuleSpec, path: String, every: u32, scope: &Scope, at: At) {
        let every = match m.every {
            Some(0) => {
                self.err(Diagnostic::new(
                    "`every` must be at least 1",
                    Some(at.child(Seg::from("every")).loc()),
                ));
                return;
            }
            Some(n) => every.saturating_mul(n),
            None => every,
        };
        let forms = [m.kind.is_some(), m.template.is_some(), m.modules.is_some()];
        match forms.iter().filter(|x| **x).count() {
            1 => {}
            0 => {
                self.err(
                    Diagnostic::new(format!("`{path}` needs `kind:`, `template:` or `modules:`"), Some(at.key_loc()))
                        .help("a module is an instance of a kind (`kind: gain`), of a template, or a group of modules"),
                );
                return;
            }
            _ => {
                self.err(Diagnostic::new(
                    format!("`{path}` has more than one of `kind:`, `template:` and `modules:`"),
                    Some(at.key_loc()),
                ));
                return;
            }
        }
        if m.kind.is_some() && !m.connections.is_empty() {
            self.err(
                Diagnostic::new(
                    "a module of a kind has no `connections:`",
                    Some(at.child(Seg::from("connections")).key_loc()),
                )
                .help("connections belong to the enclosing group or to the top level"),
            );
        }
        if let Some(k) = &m.kind {
            self.instance(k, m, path, every, scope, at);
        } else if let Some(t) = &m.template {
            self.template_instance(t, m, path, every, scope, at);
        } else if let Some(mods) = &m.modules {
            if !m.params.is_empty() {
                self.err(
                    Diagnostic::new(
                        "a group has no parameters",
                        Some(at.child(Seg::from("params")).key_loc()),
                    )
                    .help("use a template for a parameterised group"),
                );
            }
            self.groups.push((path.clone(), at.clone()));
            let prefix = format!("{path}.");
            self.scope_modules(mods, &m.connections, &prefix, every, scope, &at);
        }
    }

    fn instance(
        &mut self,
        kname: &str,
        m: &ModuleSpec,
        path: String,
        every: u32,
        scope: &Scope,
        at: At,
    ) {
        if self.insts.len() as u64 >= MAX_MODULES {
            if !self.too_many {
                self.too_many = true;
                self.err(
                    Diagnostic::new(
                        format!("the network has more than {MAX_MODULES} modules"),
                        Some(at.key_loc()),
                    )
                    .help("this looks like generated or hostile input"),
                );
            }
            return;
        }
        let Some(kind) = self.reg.get(kname) else {
            let help = did_you_mean(kname, self.reg.names())
                .unwrap_or_else(|| "`spinet kinds` lists every kind".into());
            self.err(
                Diagnostic::new(
                    format!("unknown kind `{kname}`"),
                    Some(at.child(Seg::from("kind")).loc()),
                )
                .help(help),
            );
            return;
        };
        let mut ok = true;
        for (pname, _) in m.params.iter() {
            if kind.param_decl(pname).is_none() {
                let help =
                    did_you_mean(pname, kind.params.iter().map(|p| p.name)).unwrap_or_else(|| {
                        if kind.params.is_empty() {
                            format!("`{kname}` has no parameters")
                        } else {
                            format!(
                                "parameters of `{kname}`: {}",
                                kind.params
                                    .iter()
                                    .map(|p| p.name)
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            )
                        }
                    });
                self.err(
                    Diagnostic::new(
                        format!("kind `{kname}` has no parameter `{pname}`"),
                        Some(
                            at.child(Seg::from("params"))
                                .child(Seg::from(pname.as_str()))
                                .key_loc(),
                        ),
                    )
                    .help(help),
                );
                ok = false;
            }
        }
        let mut params = Vec::with_capacity(kind.params.len());
        let mut param_at = Vec::new();
        for p in &kind.params {
            let full = format!("{path}.{}", p.name);
            self.known_params.push(full.clone());
            let pat = at.child(Seg::from("params")).child(Seg::from(p.name));
            let what = format!("parameter `{}`", p.name);
            let value = if let Some((text, oat)) = self.take_override(&full) {
                let Some(sv) = self.values().eval_override(&text, scope, &oat) else {
                    ok = false;
                    continue;
                };
                param_at.push((p.name, oat.clone()));
                self.values()
                    .coerce(sv, &p.ty, &what, &oat)
                    .and_then(|v| self.values().check_limits(v, p, &oat))
            } else if let Some(v) = m.params.get(p.name) {
                param_at.push((p.name, pat.clone()));
                match self.values().eval(v, scope, &pat) {
                    Ok(sv) => match self.element_overrides(&full, Some(sv), scope) {
                        Some(sv) => self
                            .values()
                            .coerce(sv, &p.ty, &what, &pat)
                            .and_then(|v| self.values().check_limits(v, p, &pat)),
                        None => Err(Reported),
                    },
                    Err(r) => Err(r),
                }
            } else if let (Some(ParamValue::List(v)), ParamType::List(dim), false) =
                (&p.default, &p.ty, self.overrides.is_empty())
            {
                // A default list: `--set path[i]` may still change one of its elements.
                let sv = SVal::List(
                    v.iter()
                        .map(|&value| Quantity { value, dim: *dim })
                        .collect(),
                );
                // Each element's override was checked as it was applied; the list as a whole
                // was not written anywhere, so it is `--set`'s.
                let whole = self.override_at(&full);
                match self.element_overrides(&full, Some(sv), scope) {
                    Some(sv) => self
                        .values()
                        .coerce(sv, &p.ty, &what, &whole)
                        .and_then(|v| self.values().check_limits(v, p, &whole)),
                    None => Err(Reported),
                }
            } else if let Some(d) = &p.default {
                Ok(d.clone())
            } else {
                self.err(
                    Diagnostic::new(
                        format!("`{path}` needs parameter `{}` ({})", p.name, p.doc),
                        Some(at.key_loc()),
                    )
                    .help(format!(
                        "add `params: {{ {}: ... }}`, {}",
                        p.name,
                        p.ty.describe()
                    )),
                );
                ok = false;
                continue;
            };
            match value {
                Ok(v) => params.push((p.name.to_string(), v)),
                Err(Reported) => ok = false,
            }
        }
        if !ok {
            return;
        }
        let Some((inputs, outputs)) = self.ports(kind, &params, &path, &at) else {
            return;
        };
        self.insts.push(Inst {
            path,
            kind,
            params,
            every,
            at,
            inputs,
            outputs,
            param_at,
        });
    }

    /// Expand a kind's port declarations for the given parameters.
    fn ports(
        &mut self,
        kind: &KindDecl,
        params: &[(String, ParamValue)],
        path: &str,
        at: &At,
    ) -> Option<(Vec<PortInst>, Vec<PortInst>)> {
        match kind.ports(params) {
            Ok(p) => Some(p),
            Err(m) => {
                self.err(Diagnostic::new(
                    format!("`{path}`: {m}"),
                    Some(at.key_loc()),
                ));
                None
            }
        }
    }
}

/// The network's scope: the outermost parent.
fn root_of<'s>(s: &'s Scope<'s>) -> &'s Scope<'s> {
    match s.parent {
        Some(p) => root_of(p),
        None => s,
    }
}

/// Why a module name is not allowed, if it is not.
fn bad_name(name: &str) -> Option<String> {
    if name == "interface" {
        return Some("`interface` is reserved for the network's interface signals".into());
    }
    let ok_first = name
        .chars()
        .next()
        .is_some_and(|c| c.is_alphabetic() || c == '_');
    if !ok_first || !name.chars().all(|c| c.is_alphanumeric() || c == '_') {
        return Some(format!(
            "`{name}` is not a valid module name: use letters, digits and `_`, starting with a letter"
        ));
    }
    None
}

/// A plain 0, which is zero in every unit (all of spinet's units are scale factors).
fn bare_zero(q: &Quantity) -> bool {
    q.dim == Dim::NONE && q.value == 0.0
}
