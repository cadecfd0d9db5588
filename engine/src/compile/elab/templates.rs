//! Templates: instances expanded in their own scope, a library's templates checked with their
//! defaults, and the modules a template makes counted before any is expanded.

use super::*;

impl<'a> Elab<'a, '_> {
    /// Elaborate every template of the root file with its defaults (a required parameter
    /// stays unresolved and silent), to check a library file on its own.
    pub fn library_templates(&mut self, scope: &Scope) {
        self.library = true;
        let root = &self.files.root;
        for (tname, t) in root.spec.templates.iter() {
            let tat = At::new(
                root.file,
                vec![Seg::from("templates"), Seg::from(tname.as_str())],
            );
            let mut inner = Scope {
                parent: Some(scope),
                vals: HashMap::new(),
            };
            for (pname, default) in t.params.iter() {
                let dat = tat
                    .child(Seg::from("params"))
                    .child(Seg::from(pname.as_str()));
                let v = default
                    .as_ref()
                    .and_then(|d| self.values().eval(d, &inner, &dat).ok());
                inner.vals.insert(pname.clone(), v);
            }
            self.groups.push((tname.clone(), tat.clone()));
            self.template_stack.push(tname.clone());
            self.scope_modules(
                &t.modules,
                &t.connections,
                &format!("{tname}."),
                1,
                &inner,
                &tat,
            );
            self.template_stack.pop();
        }
    }

    pub(super) fn template_instance(
        &mut self,
        tname: &str,
        m: &'a ModuleSpec,
        path: String,
        every: u32,
        scope: &Scope,
        at: At,
    ) {
        let Some(tr) = self.templates.get(tname) else {
            let names: Vec<&str> = self.templates.keys().copied().collect();
            let help = did_you_mean(tname, names.iter().copied()).unwrap_or_else(|| {
                if names.is_empty() {
                    "no templates are defined; add them under `templates:` or include a library"
                        .into()
                } else {
                    format!("templates: {}", names.join(", "))
                }
            });
            self.err(
                Diagnostic::new(
                    format!("unknown template `{tname}`"),
                    Some(at.child(Seg::from("template")).loc()),
                )
                .help(help),
            );
            return;
        };
        let (tfile, t) = (tr.file, tr.t);
        if self.template_stack.iter().any(|s| s == tname) {
            self.err(Diagnostic::new(
                format!(
                    "template `{tname}` instantiates itself ({} -> {tname})",
                    self.template_stack.join(" -> ")
                ),
                Some(at.child(Seg::from("template")).loc()),
            ));
            return;
        }
        if self.template_stack.len() >= MAX_TEMPLATE_DEPTH {
            self.err(Diagnostic::new(
                format!(
                    "templates nest more than {MAX_TEMPLATE_DEPTH} deep here ({} -> {tname})",
                    self.template_stack.join(" -> ")
                ),
                Some(at.child(Seg::from("template")).loc()),
            ));
            return;
        }
        let n = self.count_template(tname);
        if self.insts.len() as u64 + n > MAX_MODULES {
            self.too_many = true;
            self.err(
                Diagnostic::new(
                    format!(
                        "`{path}` would expand to {n} modules and template instances; a network has at most {MAX_MODULES}"
                    ),
                    Some(at.child(Seg::from("template")).loc()),
                )
                .help("this looks like generated or hostile input"),
            );
            return;
        }
        let tat = At::new(tfile, vec![Seg::from("templates"), Seg::from(tname)]);
        for (pname, _) in m.params.iter() {
            if t.params.get(pname).is_none() {
                let help = did_you_mean(pname, t.params.keys()).unwrap_or_else(|| {
                    format!(
                        "parameters of `{tname}`: {}",
                        t.params.keys().collect::<Vec<_>>().join(", ")
                    )
                });
                self.err(
                    Diagnostic::new(
                        format!("template `{tname}` has no parameter `{pname}`"),
                        Some(
                            at.child(Seg::from("params"))
                                .child(Seg::from(pname.as_str()))
                                .key_loc(),
                        ),
                    )
                    .help(help),
                );
            }
        }
        // Lexical scope: the template body sees its own parameters, then the network's.
        let root_scope = root_of(scope);
        let mut inner = Scope {
            parent: Some(root_scope),
            vals: HashMap::new(),
        };
        for (pname, default) in t.params.iter() {
            let full = format!("{path}.{pname}");
            self.known_params.push(full.clone());
            let pat = at
                .child(Seg::from("params"))
                .child(Seg::from(pname.as_str()));
            let dat = tat
                .child(Seg::from("params"))
                .child(Seg::from(pname.as_str()));
            // The value the files write: the instance's, else the template's default.
            let written = match (m.params.get(pname), default) {
                (Some(v), _) => Some((v, scope, &pat)),
                (None, Some(d)) => Some((d, &inner, &dat)),
                (None, None) => None,
            };
            let v = if let Some((text, oat)) = self.take_override(&full) {
                let r = self.values().eval_override(&text, scope, &oat);
                match written {
                    Some(w) => {
                        let what = format!("template parameter `{full}`");
                        self.same_kind(&what, r, w, &oat)
                    }
                    None => r,
                }
            } else if let Some((v, vscope, vat)) = written {
                self.values().eval(v, vscope, vat).ok()
            } else {
                self.err(
                    Diagnostic::new(
                        format!("`{path}` needs template parameter `{pname}`"),
                        Some(at.key_loc()),
                    )
                    .note(
                        format!("`{tname}` declares it without a default"),
                        tat.child(Seg::from("params"))
                            .child(Seg::from(pname.as_str()))
                            .key_loc(),
                    ),
                );
                None
            };
            let v = self.element_overrides(&full, v, scope);
            inner.vals.insert(pname.clone(), v);
        }
        self.groups.push((path.clone(), at));
        self.template_stack.push(tname.to_string());
        let prefix = format!("{path}.");
        self.scope_modules(&t.modules, &t.connections, &prefix, every, &inner, &tat);
        self.template_stack.pop();
    }

    /// How many instances (modules, template instances, groups) one instance of template
    /// `name` makes, without expanding it — everything expanding it would visit, so an
    /// instance of a missing template counts too. A template on its own chain counts 0 (the
    /// cycle is reported when it is expanded).
    pub(super) fn count_template(&mut self, name: &str) -> u64 {
        self.count_template_at(name, 0)
    }

    /// `depth`: templates above this one in the count; past the nesting limit nothing is
    /// counted (the limit is reported when the chain is expanded), so counting never recurses
    /// deeper than expanding does.
    fn count_template_at(&mut self, name: &str, depth: usize) -> u64 {
        if let Some(&n) = self.counts.get(name) {
            return n;
        }
        if depth > MAX_TEMPLATE_DEPTH {
            return 0;
        }
        let Some(t) = self.templates.get(name).map(|r| r.t) else {
            return 0;
        };
        self.counts.insert(name.to_string(), 0);
        let n = self.count_modules(&t.modules, depth);
        self.counts.insert(name.to_string(), n);
        n
    }

    fn count_modules(&mut self, mods: &Map<ModuleSpec>, depth: usize) -> u64 {
        let mut n: u64 = 0;
        for (_, m) in mods.iter() {
            let k = if m.kind.is_some() {
                1
            } else if let Some(t) = &m.template {
                1 + self.count_template_at(t, depth + 1)
            } else if let Some(g) = &m.modules {
                1 + self.count_modules(g, depth)
            } else {
                1
            };
            n = n.saturating_add(k);
        }
        n
    }
}
