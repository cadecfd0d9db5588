//! The top-level fields of a network file: `rate:`, `duration:`, `interface:`, and the
//! `--set` overrides that named nothing.

use super::elab::Elab;
use super::value::Scope;
use super::At;
use crate::diag::{did_you_mean, Diagnostic, Seg};
use crate::kind::{ParamType, ParamValue};
use crate::spec::{Interface, Value};
use crate::units::{parse_unit, Dim};

/// The base period from `rate:`.
pub fn period(el: &mut Elab, scope: &Scope, top: &At) -> Option<f64> {
    let root = &el.files.root;
    let at = top.child(Seg::from("rate"));
    let Some(v) = &root.spec.rate else {
        el.diags.push(
            Diagnostic::new(
                "the network has no `rate:`",
                Some(top.child(Seg::from("spinet")).key_loc()),
            )
            .help("add the base tick rate, e.g. `rate: 1 kHz`"),
        );
        return None;
    };
    let sv = el.values().eval(v, scope, &at).ok()?;
    let hz = el
        .values()
        .coerce(sv, &ParamType::Number(Dim::FREQUENCY), "`rate`", &at)
        .ok()?;
    match hz {
        ParamValue::Number(hz) if hz > 0.0 && hz <= 1e6 => Some(1.0 / hz),
        _ => {
            el.diags.push(Diagnostic::new(
                "`rate` must be between 0 and 1 MHz",
                Some(at.loc()),
            ));
            None
        }
    }
}

/// The default run length from `duration:`.
pub fn duration(el: &mut Elab, scope: &Scope, top: &At) -> Option<f64> {
    let v = el.files.root.spec.duration.as_ref()?;
    let at = top.child(Seg::from("duration"));
    let sv = el.values().eval(v, scope, &at).ok()?;
    match el
        .values()
        .coerce(sv, &ParamType::Number(Dim::TIME), "`duration`", &at)
        .ok()?
    {
        ParamValue::Number(s) if s > 0.0 && s <= 1e7 => Some(s),
        _ => {
            el.diags.push(Diagnostic::new(
                "`duration` must be positive (at most 10^7 s)",
                Some(at.loc()),
            ));
            None
        }
    }
}

/// One interface signal: dimension from `unit`, limits and safe value in SI, and where it
/// is declared.
pub struct IfaceSignal {
    pub name: String,
    pub dim: Dim,
    pub min: f64,
    pub max: f64,
    pub safe: f64,
    pub at: At,
}

/// The interface signals of the network.
#[derive(Default)]
pub struct Iface {
    pub inputs: Vec<IfaceSignal>,
    pub outputs: Vec<IfaceSignal>,
}

pub fn interface(el: &mut Elab, iface: Option<&Interface>, scope: &Scope, top: &At) -> Iface {
    let mut out = Iface {
        inputs: Vec::new(),
        outputs: Vec::new(),
    };
    let Some(i) = iface else {
        return out;
    };
    let iat = top.child(Seg::from("interface"));
    for (dir, map, dest) in [
        ("inputs", &i.inputs, &mut out.inputs),
        ("outputs", &i.outputs, &mut out.outputs),
    ] {
        for (name, s) in map.iter() {
            let at = iat.child(Seg::from(dir)).child(Seg::from(name.as_str()));
            let dim = match &s.unit {
                None => Dim::NONE,
                Some(u) => match parse_unit(u) {
                    Ok((_, d)) => d,
                    Err(e) => {
                        el.diags.push(
                            Diagnostic::new(
                                e.message,
                                Some(at.child(Seg::from("unit")).loc_at(e.offset)),
                            )
                            .help_opt(e.help),
                        );
                        Dim::NONE
                    }
                },
            };
            let mut num = |v: &Option<Value>, field: &str, default: f64| -> Option<f64> {
                let Some(v) = v else { return Some(default) };
                let fat = at.child(Seg::from(field));
                let sv = el.values().eval(v, scope, &fat).ok()?;
                match el
                    .values()
                    .coerce(
                        sv,
                        &ParamType::Number(dim),
                        &format!("`{field}` of `{name}`"),
                        &fat,
                    )
                    .ok()?
                {
                    ParamValue::Number(x) => Some(x),
                    _ => None,
                }
            };
            let min = num(&s.min, "min", f64::NEG_INFINITY).unwrap_or(f64::NEG_INFINITY);
            let max = num(&s.max, "max", f64::INFINITY).unwrap_or(f64::INFINITY);
            let safe_default = if dir == "inputs" {
                0.0f64.clamp(min, max.max(min))
            } else {
                0.0
            };
            let safe = num(&s.safe, "safe", safe_default).unwrap_or(safe_default);
            // A signal with an error is still declared, so connections to it say nothing more.
            if dir == "outputs" && s.safe.is_none() {
                el.diags.push(
                    Diagnostic::new(format!("interface output `{name}` has no `safe:` value"), Some(at.key_loc()))
                        .help("the safe value is sent when inputs go stale or the network stops, e.g. `safe: 0 V`"),
                );
            } else if min > max {
                let d = Diagnostic::new(
                    format!("`{name}`: `min` is greater than `max`"),
                    Some(at.child(Seg::from("min")).loc()),
                );
                el.diags.push(d);
            } else if !(min..=max).contains(&safe) {
                let d = Diagnostic::new(
                    format!("`{name}`: the safe value lies outside [min, max]"),
                    Some(at.child(Seg::from("safe")).loc()),
                );
                el.diags.push(d);
            }
            dest.push(IfaceSignal {
                name: name.clone(),
                dim,
                min,
                max,
                safe,
                at,
            });
        }
    }
    for o in &out.outputs {
        if out.inputs.iter().any(|i| i.name == o.name) {
            let n = &o.name;
            el.diags.push(Diagnostic::new(
                format!("`{n}` is both an interface input and an output; `interface.{n}` must name one signal"),
                Some(o.at.key_loc()),
            ));
        }
    }
    out
}

pub fn unused_overrides(el: &mut Elab) {
    let mut unused: Vec<String> = el
        .overrides
        .iter()
        .filter(|(_, (_, used))| !used)
        .map(|(k, _)| k.clone())
        .collect();
    unused.sort();
    for k in unused {
        // `list[i]` past the end of a known list: say how long the list is.
        let list = k
            .strip_suffix(']')
            .and_then(|k| k.rsplit_once('['))
            .map(|(base, _)| base)
            .filter(|base| el.known_params.iter().any(|p| p == base));
        let elements = list.map(|base| {
            let n = (0..)
                .take_while(|i| el.known_params.contains(&format!("{base}[{i}]")))
                .count();
            match n {
                0 => format!("`{base}` is not a list"),
                n => format!("`{base}` has {n} elements, [0] to [{}]", n - 1),
            }
        });
        let help = elements
            .or_else(|| did_you_mean(&k, el.known_params.iter().map(String::as_str)))
            .unwrap_or_else(|| "name a network parameter, or `module.path.param`".into());
        let at = el.override_at(&k);
        el.diags.push(
            Diagnostic::new(
                format!("{} `{k}`: no such parameter", el.override_origin(&k)),
                Some(at.key_loc()),
            )
            .help(help),
        );
    }
}
