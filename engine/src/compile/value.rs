//! Values as a network file writes them, evaluated: numbers with units, expressions over
//! `$parameters` in scope, words, flags and lists, converted to what a kind declares.

use super::At;
use crate::diag::{did_you_mean, Diagnostic, Seg};
use crate::kind::{ParamType, ParamValue};
use crate::spec::Value;
use crate::units::{parse_expr, Dim, Quantity};
use std::collections::HashMap;

/// A value a `$name` can stand for.
#[derive(Clone, Debug)]
pub enum SVal {
    Q(Quantity),
    List(Vec<Quantity>),
    Bool(bool),
    Word(String),
}

impl SVal {
    pub(super) fn describe(&self) -> String {
        match self {
            SVal::Q(q) => q.dim.describe(),
            SVal::List(_) => "a list".into(),
            SVal::Bool(_) => "true/false".into(),
            SVal::Word(w) => format!("the word `{w}`"),
        }
    }
}

/// Parameters visible to `$name`: a template instance's own, then the network's.
pub struct Scope<'p> {
    pub(super) parent: Option<&'p Scope<'p>>,
    /// `None`: the value had an error, already reported; uses stay silent.
    pub(super) vals: HashMap<String, Option<SVal>>,
}

impl<'p> Scope<'p> {
    pub(super) fn lookup(&self, name: &str) -> Option<&Option<SVal>> {
        self.vals
            .get(name)
            .or_else(|| self.parent.and_then(|p| p.lookup(name)))
    }

    pub(super) fn names(&self) -> Vec<&str> {
        let mut v: Vec<&str> = self.vals.keys().map(String::as_str).collect();
        if let Some(p) = self.parent {
            v.extend(p.names());
        }
        v
    }
}

/// An error already pushed to the diagnostics.
pub struct Reported;

/// Evaluates values, pushing what is wrong with them to the diagnostics.
pub struct Eval<'d> {
    pub diags: &'d mut Vec<Diagnostic>,
}

impl Eval<'_> {
    fn err(&mut self, d: Diagnostic) -> Reported {
        self.diags.push(d);
        Reported
    }

    /// An override's value (`--set`, a set-file's line), written at `at`: a number, a flag, or
    /// text evaluated like a file's value.
    pub fn eval_override(&mut self, text: &str, scope: &Scope, at: &At) -> Option<SVal> {
        let v = match text.trim() {
            "true" => Value::Bool(true),
            "false" => Value::Bool(false),
            // Plain numbers only: Rust would also read `NaN` and `inf`, which are no values.
            t => match t.parse::<f64>() {
                Ok(n)
                    if t.bytes()
                        .all(|b| b.is_ascii_digit() || b"+-.eE".contains(&b)) =>
                {
                    Value::Number(n)
                }
                _ => Value::Text(t.to_string()),
            },
        };
        self.eval(&v, scope, at).ok()
    }

    /// Evaluate a written value in `scope`.
    pub fn eval(&mut self, v: &Value, scope: &Scope, at: &At) -> Result<SVal, Reported> {
        match v {
            Value::Bool(b) => Ok(SVal::Bool(*b)),
            Value::Number(n) if n.is_finite() => Ok(SVal::Q(Quantity::plain(*n))),
            Value::Number(n) => Err(self.err(
                Diagnostic::new(
                    format!(
                        "`{}` is not a value a parameter can take",
                        match *n {
                            x if x.is_nan() => ".nan",
                            x if x > 0.0 => ".inf",
                            _ => "-.inf",
                        }
                    ),
                    Some(at.loc()),
                )
                    .help("values are finite numbers: `.nan`, `.inf` and numbers beyond 1.8e308 are refused"),
            )),
            Value::List(items) => {
                let mut out = Vec::with_capacity(items.len());
                for (i, it) in items.iter().enumerate() {
                    match self.eval(it, scope, &at.child(Seg::Index(i)))? {
                        SVal::Q(q) => out.push(q),
                        other => {
                            return Err(self.err(Diagnostic::new(
                                format!(
                                    "list elements must be numbers, found {}",
                                    other.describe()
                                ),
                                Some(at.child(Seg::Index(i)).loc()),
                            )))
                        }
                    }
                }
                Ok(SVal::List(out))
            }
            Value::Text(t) => self.eval_text(t, scope, at),
        }
    }

    fn eval_text(&mut self, t: &str, scope: &Scope, at: &At) -> Result<SVal, Reported> {
        let trimmed = t.trim();
        // A lone `$name` passes any value through (lists, words, flags), not just numbers.
        if let Some(name) = trimmed.strip_prefix('$') {
            if !name.is_empty() && name.chars().all(|c| c.is_alphanumeric() || c == '_') {
                return match scope.lookup(name) {
                    Some(Some(v)) => Ok(v.clone()),
                    Some(None) => Err(Reported),
                    None => Err(self.unknown_ref(name, scope, at, t.find('$').unwrap_or(0))),
                };
            }
        }
        let expr = match parse_expr(t) {
            Ok(e) => e,
            Err(e) => {
                if is_word(trimmed) {
                    return Ok(SVal::Word(trimmed.to_string()));
                }
                return Err(self
                    .err(Diagnostic::new(e.message, Some(at.loc_at(e.offset))).help_opt(e.help)));
            }
        };
        let mut silent = false;
        let mut bad_ref: Option<String> = None;
        let r = expr.eval(&mut |name| match scope.lookup(name) {
            Some(Some(SVal::Q(q))) => Some(Ok(*q)),
            Some(Some(other)) => Some(Err(format!(
                "`${name}` is {}; it cannot be used in arithmetic",
                other.describe()
            ))),
            Some(None) => {
                silent = true;
                Some(Err(String::new()))
            }
            None => {
                bad_ref = Some(name.to_string());
                None
            }
        });
        match r {
            Ok(q) if !q.value.is_finite() => Err(self.err(
                Diagnostic::new("the value is not a finite number", Some(at.loc()))
                    .help("a division by zero, or a result beyond 1.8e308?"),
            )),
            Ok(q) => Ok(SVal::Q(q)),
            Err(_) if silent => Err(Reported),
            Err(e) => match bad_ref {
                Some(name) => Err(self.unknown_ref(&name, scope, at, e.offset)),
                None => Err(self
                    .err(Diagnostic::new(e.message, Some(at.loc_at(e.offset))).help_opt(e.help))),
            },
        }
    }

    fn unknown_ref(&mut self, name: &str, scope: &Scope, at: &At, offset: usize) -> Reported {
        let names = scope.names();
        let help = did_you_mean(name, names.iter().copied()).or_else(|| {
            Some(if names.is_empty() {
                "no parameters are defined here; add it under `params:`".to_string()
            } else {
                format!("parameters here: {}", names.join(", "))
            })
        });
        self.err(
            Diagnostic::new(
                format!("unknown parameter `${name}`"),
                Some(at.loc_at(offset)),
            )
            .help_opt(help),
        )
    }

    /// Convert an evaluated value to what a kind's parameter declares.
    pub fn coerce(
        &mut self,
        v: SVal,
        ty: &ParamType,
        what: &str,
        at: &At,
    ) -> Result<ParamValue, Reported> {
        let mismatch = |found: &SVal| {
            format!(
                "{what} must be {}, found {}",
                ty.describe(),
                found.describe()
            )
        };
        match (ty, v) {
            (ParamType::Number(d), SVal::Q(q)) => {
                self.check_dim(q, *d, what, at).map(ParamValue::Number)
            }
            (ParamType::Integer, SVal::Q(q))
                if q.dim == Dim::NONE && q.value.fract() == 0.0 && q.value.abs() < 1e15 =>
            {
                Ok(ParamValue::Integer(q.value as i64))
            }
            (ParamType::Bool, SVal::Bool(b)) => Ok(ParamValue::Bool(b)),
            (ParamType::Choice(opts), SVal::Word(w)) => {
                if opts.contains(&w.as_str()) {
                    Ok(ParamValue::Choice(w))
                } else {
                    let help = did_you_mean(&w, opts.iter().copied())
                        .unwrap_or_else(|| format!("choose one of: {}", opts.join(", ")));
                    Err(self.err(
                        Diagnostic::new(format!("{what} cannot be `{w}`"), Some(at.loc()))
                            .help(help),
                    ))
                }
            }
            (ParamType::List(d), SVal::List(items)) => {
                let mut out = Vec::with_capacity(items.len());
                for (i, q) in items.into_iter().enumerate() {
                    out.push(self.check_dim(q, *d, what, &at.child(Seg::Index(i)))?);
                }
                Ok(ParamValue::List(out))
            }
            (ParamType::List(d), SVal::Q(q)) => {
                Ok(ParamValue::List(vec![self.check_dim(q, *d, what, at)?]))
            }
            (_, found) => {
                let m = mismatch(&found);
                Err(self.err(Diagnostic::new(m, Some(at.loc()))))
            }
        }
    }

    fn check_dim(&mut self, q: Quantity, want: Dim, what: &str, at: &At) -> Result<f64, Reported> {
        // A bare 0 is zero in every unit (all of spinet's units are scale factors), so
        // `gain: 0` or `--set twist_rate=0` switches something off without a unit to spell.
        if q.dim == want || (q.dim == Dim::NONE && q.value == 0.0) {
            return Ok(q.value);
        }
        if !q.value.is_finite() {
            return Err(self.err(Diagnostic::new(
                format!("{what} is not a finite number"),
                Some(at.loc()),
            )));
        }
        let d = if q.dim == Dim::NONE {
            Diagnostic::new(
                format!("{what} is {} and needs a unit", want.describe()),
                Some(at.loc()),
            )
            .help(want.how_to_write())
        } else {
            Diagnostic::new(
                format!(
                    "unit mismatch: {what} must be {}, found {}",
                    want.describe(),
                    q.dim.describe()
                ),
                Some(at.loc()),
            )
            .help(want.how_to_write())
        };
        Err(self.err(d))
    }

    /// A kind's declared limits on a parameter ([`crate::kind::Check`]), located at the value.
    pub fn check_limits(
        &mut self,
        v: ParamValue,
        p: &crate::kind::ParamDecl,
        at: &At,
    ) -> Result<ParamValue, Reported> {
        match p.check(&v) {
            Ok(()) => Ok(v),
            Err(m) => Err(self.err(Diagnostic::new(m, Some(at.loc())).help(p.doc.to_string()))),
        }
    }
}

pub(super) fn is_word(s: &str) -> bool {
    s.chars().next().is_some_and(|c| c.is_alphabetic())
        && s.chars()
            .all(|c| c.is_alphanumeric() || c == '_' || c == '-')
}
