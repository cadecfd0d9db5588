//! Diagnostics: located errors with a source snippet and a suggestion.
//!
//! Semantic errors are located by their YAML path (`modules/left/params/theta`). The path is
//! resolved to line and column only when an error is rendered, by one pass of yaml-rust2's
//! event parser over that file, so valid files never pay for it.

use std::collections::HashMap;
use std::fmt::Write;
use std::path::PathBuf;
use yaml_rust2::parser::{Event, MarkedEventReceiver, Parser};
use yaml_rust2::scanner::Marker;

/// One step of a YAML path: a mapping key or a sequence index.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Seg {
    Key(String),
    Index(usize),
}

impl From<&str> for Seg {
    fn from(s: &str) -> Self {
        Seg::Key(s.to_string())
    }
}

impl From<usize> for Seg {
    fn from(i: usize) -> Self {
        Seg::Index(i)
    }
}

pub type FileId = usize;

/// Where a diagnostic points.
#[derive(Clone, Debug, PartialEq)]
pub enum Loc {
    /// The value at a YAML path (or its key, when `key`), plus a byte offset into the scalar
    /// (for a culprit inside an expression such as `3 dgr`): then one token is underlined,
    /// else the whole value.
    Path {
        file: FileId,
        path: Vec<Seg>,
        key: bool,
        offset: Option<usize>,
    },
    /// A position known directly (parse errors): 1-based line and column.
    Pos {
        file: FileId,
        line: usize,
        col: usize,
    },
    /// A whole file (it is empty, or could not be read).
    File(FileId),
    /// A command-line item, as the user wrote its option: `--set`, `--at 0.5 s`.
    Arg(String),
}

#[derive(Clone, Debug)]
pub struct Diagnostic {
    pub message: String,
    pub loc: Option<Loc>,
    pub help: Option<String>,
    /// Further located remarks ("first defined here").
    pub notes: Vec<(String, Loc)>,
}

impl Diagnostic {
    pub fn new(message: impl Into<String>, loc: Option<Loc>) -> Self {
        Diagnostic {
            message: message.into(),
            loc,
            help: None,
            notes: Vec::new(),
        }
    }

    pub fn help(mut self, h: impl Into<String>) -> Self {
        self.help = Some(h.into());
        self
    }

    pub fn help_opt(mut self, h: Option<String>) -> Self {
        self.help = h;
        self
    }

    pub fn note(mut self, n: impl Into<String>, loc: Loc) -> Self {
        self.notes.push((n.into(), loc));
        self
    }
}

#[derive(Debug)]
pub struct SourceFile {
    /// The path as the user named it (or as reached by an include).
    pub name: PathBuf,
    pub text: String,
}

/// The files of one compilation.
#[derive(Default)]
pub struct Sources {
    pub files: Vec<SourceFile>,
}

impl Sources {
    pub fn add(&mut self, name: PathBuf, text: String) -> FileId {
        self.files.push(SourceFile { name, text });
        self.files.len() - 1
    }

    /// Render every diagnostic, rustc-style. Locators are built once per file that needs one.
    pub fn render(&self, diags: &[Diagnostic]) -> String {
        let mut locators: HashMap<FileId, Locator> = HashMap::new();
        let mut lines: HashMap<FileId, Lines> = HashMap::new();
        let mut out = String::new();
        for d in diags {
            let _ = writeln!(out, "error: {}", clip_quoted(&d.message));
            if let Some(loc) = &d.loc {
                self.render_loc(&mut out, loc, None, &mut locators, &mut lines);
            }
            for (n, l) in &d.notes {
                self.render_loc(&mut out, l, Some(n), &mut locators, &mut lines);
            }
            if let Some(h) = &d.help {
                let _ = writeln!(out, "   = help: {}", clip_quoted(h));
            }
            out.push('\n');
        }
        let n = diags.len();
        let _ = writeln!(out, "{n} error{}", if n == 1 { "" } else { "s" });
        out
    }

    /// Resolve a location to (file, 1-based line, 1-based column, underline length).
    pub fn position(&self, loc: &Loc) -> Option<(FileId, usize, usize, usize)> {
        self.resolve(loc, &mut HashMap::new(), &mut HashMap::new())
    }

    fn resolve(
        &self,
        loc: &Loc,
        locators: &mut HashMap<FileId, Locator>,
        lines: &mut HashMap<FileId, Lines>,
    ) -> Option<(FileId, usize, usize, usize)> {
        match loc {
            Loc::Pos { file, line, col } => Some((*file, *line, *col, 1)),
            Loc::File(f) => Some((*f, 0, 0, 0)),
            Loc::Arg(_) => None,
            Loc::Path {
                file,
                path,
                key,
                offset,
            } => {
                let text = &self.files.get(*file)?.text;
                let loc = locators.entry(*file).or_insert_with(|| Locator::new(text));
                let lines = lines.entry(*file).or_insert_with(|| Lines::new(text));
                let (k, v) = loc.find(path)?;
                let m = if *key { k.unwrap_or(v) } else { v };
                let mut idx = lines.byte_of(text, m.line(), m.col());
                // Quoted scalars start at the quote; the offset counts from the content.
                if !key && matches!(text.as_bytes().get(idx), Some(b'"' | b'\'')) {
                    idx += 1;
                }
                idx = (idx + offset.unwrap_or(0)).min(text.len());
                // The offset counts bytes of the decoded scalar; escapes or folding can make
                // it land inside a character of the raw text: step back to its start.
                while !text.is_char_boundary(idx) {
                    idx -= 1;
                }
                let (line, col) = lines.line_col(text, idx);
                let len = if *key {
                    key_len(&text[idx..])
                } else {
                    token_len(&text[idx..], offset.is_some())
                };
                Some((*file, line, col, len))
            }
        }
    }

    fn render_loc(
        &self,
        out: &mut String,
        loc: &Loc,
        note: Option<&String>,
        locators: &mut HashMap<FileId, Locator>,
        lines: &mut HashMap<FileId, Lines>,
    ) {
        if let Loc::Arg(arg) = loc {
            let _ = writeln!(out, "  --> command line ({arg})");
            return;
        }
        let Some((file, line, col, len)) = self.resolve(loc, locators, lines) else {
            return;
        };
        let Some(f) = self.files.get(file) else {
            return;
        };
        if line == 0 {
            let _ = writeln!(out, "  --> {}", f.name.display());
            if let Some(n) = note {
                let _ = writeln!(out, "   = note: {}", clip_quoted(n));
            }
            return;
        }
        let _ = writeln!(out, "  --> {}:{line}:{col}", f.name.display());
        let src = lines
            .entry(file)
            .or_insert_with(|| Lines::new(&f.text))
            .line(&f.text, line);
        let shown: String = src.chars().take(200).collect();
        let w = line.to_string().len().max(2);
        let _ = writeln!(out, "{:w$} |", "");
        let _ = writeln!(out, "{line:>w$} | {shown}");
        let pad: String = shown
            .chars()
            .take(col.saturating_sub(1))
            .map(|c| if c == '\t' { '\t' } else { ' ' })
            .collect();
        // The underline stops where the shown line does.
        let room = shown
            .chars()
            .count()
            .saturating_sub(pad.chars().count())
            .max(1);
        let _ = write!(out, "{:w$} | {pad}{}", "", "^".repeat(len.clamp(1, room)));
        match note {
            Some(n) => {
                let _ = writeln!(out, " {}", clip_quoted(n));
            }
            None => out.push('\n'),
        }
    }
}

/// A message quotes names between backticks; a name longer than a screen line is cut to its
/// start and its length, so a hostile million-character key makes a short message.
fn clip_quoted(msg: &str) -> std::borrow::Cow<'_, str> {
    const MAX: usize = 80;
    if msg.len() <= MAX {
        return msg.into();
    }
    let mut out = String::with_capacity(msg.len().min(1024));
    for (i, part) in msg.split('`').enumerate() {
        if i > 0 {
            out.push('`');
        }
        let n = part.chars().count();
        if i % 2 == 1 && n > MAX {
            out.extend(part.chars().take(40));
            let _ = write!(out, "… ({n} characters)");
        } else {
            out.push_str(part);
        }
    }
    out.into()
}

/// Byte offsets of line starts, so locating many errors in a big file stays linear.
struct Lines {
    starts: Vec<usize>,
}

impl Lines {
    fn new(text: &str) -> Self {
        let starts = std::iter::once(0)
            .chain(text.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        Lines { starts }
    }

    /// Text of 1-based `line`, without its newline.
    fn line<'t>(&self, text: &'t str, line: usize) -> &'t str {
        let Some(&a) = self.starts.get(line.wrapping_sub(1)) else {
            return "";
        };
        let b = self.starts.get(line).map_or(text.len(), |&b| b);
        text[a..b].trim_end_matches(['\n', '\r'])
    }

    /// Byte index of 1-based `line`, 0-based `col` in chars (as yaml-rust2 marks count).
    fn byte_of(&self, text: &str, line: usize, col: usize) -> usize {
        let a = self.starts.get(line.wrapping_sub(1)).copied().unwrap_or(0);
        let l = self.line(text, line);
        a + l.char_indices().nth(col).map_or(l.len(), |(b, _)| b)
    }

    /// 1-based line and column (in chars) of a byte index.
    fn line_col(&self, text: &str, idx: usize) -> (usize, usize) {
        let line = self.starts.partition_point(|&s| s <= idx);
        let a = self.starts[line - 1];
        (line, text[a..idx].chars().count() + 1)
    }
}

/// 1-based line and column (in chars) of a byte index.
pub fn line_col(text: &str, idx: usize) -> (usize, usize) {
    let before = &text[..idx];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// Length of a mapping key (up to its colon).
fn key_len(rest: &str) -> usize {
    let line = rest.lines().next().unwrap_or("");
    line.find(':')
        .map_or(line.chars().count(), |i| {
            line[..i].trim_end().chars().count()
        })
        .max(1)
}

/// Length to underline: one token inside an expression, else the rest of the scalar on the line.
fn token_len(rest: &str, in_expr: bool) -> usize {
    let line = rest.lines().next().unwrap_or("");
    if in_expr {
        let n = line
            .char_indices()
            .skip(1)
            .find(|(_, c)| !(c.is_alphanumeric() || *c == '_' || *c == '.' || *c == '$'))
            .map_or(line.chars().count(), |(i, _)| line[..i].chars().count());
        return n.max(1);
    }
    let mut end = line.len();
    for (i, c) in line.char_indices() {
        if c == '#' && i > 0 && line[..i].ends_with(' ') {
            end = i;
            break;
        }
        if matches!(c, ',' | '}' | ']' | '"' | '\'') && i > 0 {
            end = i;
            break;
        }
    }
    line[..end].trim_end().chars().count().max(1)
}

/// Maps YAML paths to the markers of their keys and values.
struct Locator {
    map: HashMap<Vec<Seg>, (Option<Marker>, Marker)>,
}

enum Frame {
    Map {
        path: Vec<Seg>,
        key: Option<(String, Marker)>,
        expect_key: bool,
        seen: std::collections::HashSet<String>,
    },
    Seq {
        path: Vec<Seg>,
        next: usize,
    },
}

struct Recv {
    stack: Vec<Frame>,
    map: HashMap<Vec<Seg>, (Option<Marker>, Marker)>,
    /// Keys repeated within one mapping, with the marker of the repetition.
    dups: Vec<(String, Marker)>,
}

impl Recv {
    /// The path of the node starting now, and its key marker; advances the parent frame.
    /// Returns `None` for a mapping key (scalar keys are remembered, not recorded).
    fn place(&mut self, ev: &Event, m: Marker) -> Option<(Vec<Seg>, Option<Marker>)> {
        match self.stack.last_mut() {
            None => Some((Vec::new(), None)),
            Some(Frame::Seq { path, next }) => {
                let mut p = path.clone();
                p.push(Seg::Index(*next));
                *next += 1;
                Some((p, None))
            }
            Some(Frame::Map {
                path,
                key,
                expect_key,
                seen,
            }) => {
                if *expect_key {
                    *expect_key = false;
                    let k = match ev {
                        Event::Scalar(s, ..) => s.clone(),
                        _ => String::from("?"),
                    };
                    if !seen.insert(k.clone()) {
                        self.dups.push((k.clone(), m));
                    }
                    *key = Some((k, m));
                    // A complex key (a mapping as key) is skipped by treating it as a value
                    // of the "?" key; its events still nest properly.
                    if matches!(ev, Event::Scalar(..)) {
                        return None;
                    }
                }
                *expect_key = true;
                let (k, km) = key.take().unwrap_or((String::from("?"), m));
                let mut p = path.clone();
                p.push(Seg::Key(k));
                Some((p, Some(km)))
            }
        }
    }
}

impl MarkedEventReceiver for Recv {
    fn on_event(&mut self, ev: Event, m: Marker) {
        match ev {
            Event::Scalar(..) | Event::Alias(..) => {
                if let Some((p, k)) = self.place(&ev, m) {
                    self.map.entry(p).or_insert((k, m));
                }
            }
            Event::MappingStart(..) => {
                if let Some((p, k)) = self.place(&ev, m) {
                    self.map.entry(p.clone()).or_insert((k, m));
                    self.stack.push(Frame::Map {
                        path: p,
                        key: None,
                        expect_key: true,
                        seen: Default::default(),
                    });
                }
            }
            Event::SequenceStart(..) => {
                if let Some((p, k)) = self.place(&ev, m) {
                    self.map.entry(p.clone()).or_insert((k, m));
                    self.stack.push(Frame::Seq { path: p, next: 0 });
                }
            }
            Event::MappingEnd | Event::SequenceEnd => {
                self.stack.pop();
            }
            _ => {}
        }
    }
}

impl Locator {
    fn new(text: &str) -> Self {
        Locator {
            map: Self::scan(text).map,
        }
    }

    fn scan(text: &str) -> Recv {
        let mut r = Recv {
            stack: Vec::new(),
            map: HashMap::new(),
            dups: Vec::new(),
        };
        let mut p = Parser::new_from_str(text);
        // A parse error here only shortens the map; the file already parsed with serde_yaml.
        let _ = p.load(&mut r, false);
        r
    }

    /// Markers of the longest prefix of `path` that exists in the file.
    fn find(&self, path: &[Seg]) -> Option<(Option<Marker>, Marker)> {
        (0..=path.len())
            .rev()
            .find_map(|n| self.map.get(&path[..n]).copied())
    }
}

/// 1-based line and column of the first repetition of `key` within one mapping, for
/// serde's "duplicate field" errors, which point at the start of the mapping instead.
pub fn duplicate_key_position(text: &str, key: &str) -> Option<(usize, usize)> {
    let r = Locator::scan(text);
    let (_, m) = r.dups.into_iter().find(|(k, _)| k == key)?;
    Some((m.line(), m.col() + 1))
}

/// Longest name `did_you_mean` compares.
const MAX_SUGGESTED: usize = 128;

/// The closest candidate to `word` by edit distance, if close enough to be a likely typo.
pub fn did_you_mean<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<String> {
    // A name no one would type (a generated or hostile one) gets no suggestion: comparing it
    // with every candidate would cost its length squared each.
    if word.len() > MAX_SUGGESTED {
        return None;
    }
    let limit = (word.chars().count() / 3).clamp(1, 4);
    candidates
        .into_iter()
        .map(|c| (strsim::damerau_levenshtein(word, c), c))
        .filter(|(d, c)| *d <= limit || (c.len() > 3 && (c.contains(word) && word.len() > 2)))
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| format!("did you mean `{c}`?"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_resolve_to_line_and_column() {
        let text = "spinet: 1\nmodules:\n  a: { kind: gian }\n  b:\n    kind: sum\nconnections:\n  - a.y -> b.u\n";
        let mut s = Sources::default();
        let f = s.add("x.yaml".into(), text.into());
        let p = |segs: &[Seg], key| Loc::Path {
            file: f,
            path: segs.to_vec(),
            key,
            offset: None,
        };
        let kind_a = [Seg::from("modules"), "a".into(), "kind".into()];
        assert_eq!(s.position(&p(&kind_a, false)), Some((f, 3, 14, 4)));
        assert_eq!(s.position(&p(&kind_a, true)), Some((f, 3, 8, 4)));
        let kind_b = [Seg::from("modules"), "b".into(), "kind".into()];
        assert_eq!(
            s.position(&p(&kind_b, false)).map(|x| (x.1, x.2)),
            Some((5, 11))
        );
        let conn = [Seg::from("connections"), 0.into()];
        assert_eq!(
            s.position(&p(&conn, false)).map(|x| (x.1, x.2)),
            Some((7, 5))
        );
        // A missing leaf falls back to its closest existing parent.
        let missing = [Seg::from("modules"), "b".into(), "params".into()];
        assert_eq!(s.position(&p(&missing, false)).map(|x| x.1), Some(5));
    }

    #[test]
    fn long_quoted_names_are_cut() {
        let long = "k".repeat(10_000);
        let msg = format!("unknown kind `{long}` in `a`");
        let m = clip_quoted(&msg);
        assert!(m.starts_with("unknown kind `kkkk"), "{m}");
        assert!(m.ends_with("… (10000 characters)` in `a`"), "{m}");
        assert!(m.len() < 120, "{m}");
        assert_eq!(clip_quoted("short `x`"), "short `x`");
    }

    #[test]
    fn suggestions() {
        assert_eq!(
            did_you_mean("gian", ["gain", "sum"]).as_deref(),
            Some("did you mean `gain`?")
        );
        assert_eq!(did_you_mean("zzz", ["gain", "sum"]), None);
    }
}
