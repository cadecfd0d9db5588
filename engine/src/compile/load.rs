//! Reading network files: bytes -> UTF-8 -> serde_yaml -> [`NetworkFile`], then includes.

use super::Failure;
use crate::diag::{did_you_mean, Diagnostic, FileId, Loc, Seg, Sources};
use crate::spec::{NetworkFile, Template, FORMAT_VERSION};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Files larger than this are refused before parsing (a network is text, not data).
const MAX_FILE_BYTES: u64 = 64 << 20;

pub struct Loaded {
    pub file: FileId,
    pub spec: NetworkFile,
}

/// A template with the file it came from.
pub struct TemplateRef<'a> {
    pub file: FileId,
    pub t: &'a Template,
}

/// The root file and every included file, each parsed once.
pub struct Files {
    pub root: Loaded,
    pub included: Vec<Loaded>,
}

impl Files {
    /// Templates by name: the root's own, then those of its includes (first definition wins,
    /// later ones were reported as duplicates).
    pub fn templates(&self) -> HashMap<&str, TemplateRef<'_>> {
        let mut m = HashMap::new();
        for l in std::iter::once(&self.root).chain(&self.included) {
            for (name, t) in l.spec.templates.iter() {
                m.entry(name.as_str())
                    .or_insert(TemplateRef { file: l.file, t });
            }
        }
        m
    }
}

/// Read and parse `path` and everything it includes.
pub fn load_root(
    path: &Path,
    sources: &mut Sources,
    diags: &mut Vec<Diagnostic>,
) -> Result<Files, Failure> {
    let text = read(path).map_err(|m| Failure::io(format!("{}: {m}", path.display())))?;
    load_text(path.to_path_buf(), text, sources, diags)
}

/// Parse `text` as the root file named `name`; includes resolve relative to `name`'s folder.
pub fn load_text(
    name: PathBuf,
    text: Vec<u8>,
    sources: &mut Sources,
    diags: &mut Vec<Diagnostic>,
) -> Result<Files, Failure> {
    let canon = std::fs::canonicalize(&name).unwrap_or_else(|_| name.clone());
    let Some(root) = parse(name.clone(), text, sources, diags) else {
        return Err(Failure::invalid());
    };
    let mut included = Vec::new();
    let mut seen: HashMap<PathBuf, ()> = HashMap::new();
    seen.insert(canon.clone(), ());
    let mut stack = vec![canon];
    includes(
        &root,
        &name,
        &mut stack,
        &mut seen,
        &mut included,
        sources,
        diags,
    );
    check_template_duplicates(&root, &included, diags);
    Ok(Files { root, included })
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    let meta = std::fs::metadata(path).map_err(|e| io_message(&e))?;
    if meta.is_dir() {
        return Err("is a directory, not a network file".into());
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(format!(
            "is {} bytes; network files are limited to {MAX_FILE_BYTES}",
            meta.len()
        ));
    }
    std::fs::read(path).map_err(|e| io_message(&e))
}

fn io_message(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".into(),
        std::io::ErrorKind::PermissionDenied => "permission denied".into(),
        _ => e.to_string(),
    }
}

/// Bytes to a parsed file, or diagnostics.
fn parse(
    name: PathBuf,
    bytes: Vec<u8>,
    sources: &mut Sources,
    diags: &mut Vec<Diagnostic>,
) -> Option<Loaded> {
    let text = match String::from_utf8(bytes) {
        Ok(t) => t,
        Err(e) => {
            let valid = e.utf8_error().valid_up_to();
            let bytes = e.into_bytes();
            let prefix = String::from_utf8_lossy(&bytes[..valid]).into_owned();
            let (line, col) = crate::diag::line_col(&prefix, prefix.len());
            let shown = String::from_utf8_lossy(&bytes).into_owned();
            let file = sources.add(name, shown);
            diags.push(
                Diagnostic::new(
                    format!(
                        "the file is not UTF-8 text (invalid byte 0x{:02x})",
                        bytes[valid]
                    ),
                    Some(Loc::Pos { file, line, col }),
                )
                .help("network files are YAML text in UTF-8"),
            );
            return None;
        }
    };
    let file = sources.add(name, text);
    let text = &sources.files[file].text;
    if text.contains('\0') {
        let idx = text.find('\0').unwrap_or(0);
        let (line, col) = crate::diag::line_col(text, idx);
        diags.push(
            Diagnostic::new(
                "the file contains a NUL byte: it is binary, not YAML",
                Some(Loc::Pos { file, line, col }),
            )
            .help("network files are YAML text in UTF-8"),
        );
        return None;
    }
    if text
        .lines()
        .all(|l| l.trim().is_empty() || l.trim_start().starts_with('#'))
    {
        diags.push(
            Diagnostic::new("the file is empty", Some(Loc::File(file))).help(
                "a network file starts with `spinet: 1` and a `name:`; see docs/network-format.md",
            ),
        );
        return None;
    }
    match serde_yaml::from_str::<NetworkFile>(text) {
        Ok(spec) => {
            if spec.spinet != FORMAT_VERSION {
                diags.push(
                    Diagnostic::new(
                        format!("format version {} is not supported; this spinet reads version {FORMAT_VERSION}", spec.spinet),
                        Some(Loc::Path { file, path: vec![Seg::from("spinet")], key: false, offset: None }),
                    )
                    .help(format!("write `spinet: {FORMAT_VERSION}`")),
                );
                return None;
            }
            Some(Loaded { file, spec })
        }
        Err(e) => {
            diags.push(yaml_error(&e, file, text));
            None
        }
    }
}

/// A serde_yaml error as a located diagnostic, with a suggestion for unknown fields.
fn yaml_error(e: &serde_yaml::Error, file: FileId, text: &str) -> Diagnostic {
    let full = e.to_string();
    // serde_yaml appends " at line L column C"; the location is shown separately.
    let msg = match full.find(" at line ") {
        Some(i) => full[..i].to_string(),
        None => full.clone(),
    };
    let mut loc = Some(e.location().map_or(Loc::File(file), |l| Loc::Pos {
        file,
        line: l.line(),
        col: l.column(),
    }));
    for prefix in ["duplicate field `", "duplicate key `"] {
        if let Some(key) = msg.split(prefix).nth(1).and_then(|r| r.split('`').next()) {
            if let Some((line, col)) = crate::diag::duplicate_key_position(text, key) {
                loc = Some(Loc::Pos { file, line, col });
            }
        }
    }
    let mut help = None;
    if let Some(rest) = msg.strip_prefix("unknown field `") {
        if let Some((field, expected)) = rest.split_once('`') {
            let options: Vec<&str> = expected.split('`').skip(1).step_by(2).collect();
            help = did_you_mean(field, options.iter().copied())
                .or_else(|| Some(format!("allowed here: {}", options.join(", "))));
        }
    } else if msg.starts_with("missing field `spinet`") {
        help = Some("a network file starts with `spinet: 1`".into());
    } else if msg.contains("did not match any variant of untagged enum Connection") {
        return Diagnostic::new(
            "a connection is written `from.port -> to.port`, or as a mapping",
            loc,
        )
        .help("e.g. `- a.y -> b.u` or `- { from: a.y, to: b.u, delay: 1 }`");
    } else if msg.contains("did not match any variant of untagged enum Value") {
        return Diagnostic::new(
            "a parameter value is a number, a string such as `110 deg`, true/false or a list",
            loc,
        );
    } else if msg.contains("recursion limit exceeded") {
        return Diagnostic::new("the file nests too deeply (more than 128 levels)", loc).help(
            "networks nest groups a few levels deep; this looks like generated or hostile input",
        );
    } else if msg.contains("repetition limit exceeded") {
        return Diagnostic::new(
            "YAML aliases expand to too many nodes (an alias bomb?)",
            loc,
        )
        .help("aliases may repeat a node a few times, not exponentially");
    }
    Diagnostic::new(msg, loc).help_opt(help)
}

fn includes(
    parent: &Loaded,
    parent_name: &Path,
    stack: &mut Vec<PathBuf>,
    seen: &mut HashMap<PathBuf, ()>,
    out: &mut Vec<Loaded>,
    sources: &mut Sources,
    diags: &mut Vec<Diagnostic>,
) {
    let dir = parent_name
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default();
    for (i, inc) in parent.spec.include.iter().enumerate() {
        let loc = Loc::Path {
            file: parent.file,
            path: vec![Seg::from("include"), Seg::Index(i)],
            key: false,
            offset: None,
        };
        let path = dir.join(inc);
        let canon = match std::fs::canonicalize(&path) {
            Ok(c) => c,
            Err(e) => {
                diags.push(
                    Diagnostic::new(
                        format!("cannot include `{inc}`: {}", io_message(&e)),
                        Some(loc),
                    )
                    .help(format!(
                        "include paths are relative to the including file's folder ({})",
                        display_dir(&dir)
                    )),
                );
                continue;
            }
        };
        if let Some(pos) = stack.iter().position(|p| *p == canon) {
            let chain: Vec<String> = stack[pos..]
                .iter()
                .chain(std::iter::once(&canon))
                .map(|p| {
                    p.file_name().map_or_else(
                        || p.display().to_string(),
                        |f| f.to_string_lossy().into_owned(),
                    )
                })
                .collect();
            diags.push(
                Diagnostic::new(format!("include cycle: {}", chain.join(" -> ")), Some(loc))
                    .help("a library file must not include, directly or indirectly, a file that includes it"),
            );
            continue;
        }
        if seen.contains_key(&canon) {
            continue;
        }
        seen.insert(canon.clone(), ());
        let bytes = match read(&path) {
            Ok(b) => b,
            Err(m) => {
                diags.push(Diagnostic::new(
                    format!("cannot include `{inc}`: {m}"),
                    Some(loc),
                ));
                continue;
            }
        };
        let Some(child) = parse(path.clone(), bytes, sources, diags) else {
            continue;
        };
        let template_help = "move them into a template and instantiate it where it is needed";
        // Figures name signals of one whole network, so they belong to its top-level file.
        let figure_help = "move them into the top-level network file";
        for (what, n, help) in [
            ("modules", child.spec.modules.len(), template_help),
            ("connections", child.spec.connections.len(), template_help),
            ("figures", child.spec.figures.len(), figure_help),
        ] {
            if n > 0 {
                diags.push(
                    Diagnostic::new(
                        format!("included file `{inc}` has {what}; an included file contributes only templates"),
                        Some(Loc::Path { file: child.file, path: vec![Seg::from(what)], key: true, offset: None }),
                    )
                    .help(help),
                );
            }
        }
        stack.push(canon);
        includes(&child, &path, stack, seen, out, sources, diags);
        stack.pop();
        out.push(child);
    }
}

fn display_dir(d: &Path) -> String {
    if d.as_os_str().is_empty() {
        ".".into()
    } else {
        d.display().to_string()
    }
}

fn check_template_duplicates(root: &Loaded, included: &[Loaded], diags: &mut Vec<Diagnostic>) {
    let mut first: HashMap<&str, FileId> = HashMap::new();
    for l in std::iter::once(root).chain(included) {
        for name in l.spec.templates.keys() {
            match first.get(name) {
                Some(&f) if f != l.file => diags.push(
                    Diagnostic::new(
                        format!("template `{name}` is defined twice"),
                        Some(Loc::Path {
                            file: l.file,
                            path: vec![Seg::from("templates"), Seg::from(name)],
                            key: true,
                            offset: None,
                        }),
                    )
                    .note(
                        "first defined here",
                        Loc::Path {
                            file: f,
                            path: vec![Seg::from("templates"), Seg::from(name)],
                            key: true,
                            offset: None,
                        },
                    ),
                ),
                Some(_) => {}
                None => {
                    first.insert(name, l.file);
                }
            }
        }
    }
}
