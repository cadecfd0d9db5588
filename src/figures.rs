//! The figures `spinet run` draws for the plants and learners of a network, from its trace.
//!
//! Each kind that has figures is listed here by name; a plant kind without an entry gets one
//! panel per output. Everything plotted is a recorded signal: the plant's measurements, the
//! signals driving it, a learner's outputs.

use crate::plot::{self, Panel, Series};
use spinet_engine::kind::Registry;
use spinet_engine::program::Figure;
use spinet_engine::{Program, Recorder};
use std::path::Path;

pub struct Context<'a> {
    pub program: &'a Program,
    pub reg: &'a Registry,
    pub rec: &'a Recorder,
    /// Times of `--at` parameter changes (marked on time plots).
    pub changes: &'a [f64],
    /// A `spinet sweep` CSV to draw parameter paths on.
    pub map: Option<&'a Path>,
    /// `--plot-signals`: drawn in `signals.png`, one panel each.
    pub extra: &'a [String],
}

const DEG: f64 = std::f64::consts::PI / 180.0;

impl Context<'_> {
    fn col(&self, name: &str) -> Option<Vec<f64>> {
        self.rec.column(name)
    }
    /// The traced signal that drives input `port` of module `m`.
    fn driver(&self, m: usize, port: &str) -> Option<String> {
        let slot = *self.program.modules[m]
            .inputs
            .iter()
            .find(|(n, _)| n == port)?
            .1
            .first()?;
        self.rec
            .names
            .iter()
            .find(|n| self.program.signal(n) == Some(slot))
            .cloned()
    }
    fn series(&self, name: &str, label: &str, scale: f64, window: (f64, f64)) -> Option<Series> {
        let y = self.col(name)?;
        let (x, y): (Vec<f64>, Vec<f64>) = self
            .rec
            .times
            .iter()
            .zip(y)
            .filter(|(t, _)| **t >= window.0 && **t <= window.1)
            .map(|(t, v)| (*t, v * scale))
            .unzip();
        Some(Series {
            name: label.to_string(),
            x,
            y,
        })
    }
}

/// Draw every figure; returns one line per file written.
pub fn draw(c: &Context, dir: &Path) -> Result<Vec<String>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut lines = Vec::new();
    for (i, m) in c.program.modules.iter().enumerate() {
        let fam = c.reg.get(&m.kind).map(|k| k.family).unwrap_or("");
        match (m.kind.as_str(), fam) {
            ("runbot", _) => runbot(c, i, dir, &mut lines)?,
            ("policy_gradient", _) => learner(c, i, dir, &mut lines)?,
            (_, "sim") => generic(c, i, dir, &mut lines)?,
            _ => {}
        }
    }
    if !c.extra.is_empty() {
        let all = (f64::NEG_INFINITY, f64::INFINITY);
        let panels: Vec<Panel> = c
            .extra
            .iter()
            .filter_map(|name| {
                Some(Panel {
                    ylabel: name.rsplit('.').next().unwrap_or(name).to_string(),
                    series: vec![c.series(name, name, 1.0, all)?],
                })
            })
            .collect();
        let f = dir.join("signals.png");
        plot::panels(&f, &c.program.name, "time (s)", &panels, c.changes)?;
        lines.push(format!("plot: {}", f.display()));
    }
    // Last, so a declared figure named like a built-in one replaces it.
    for fig in &c.program.figures {
        lines.push(declared(c, fig, dir)?);
    }
    Ok(lines)
}

/// A figure of the network file's `figures:`: one panel per entry, one line per signal, each
/// panel over its own window or the figure's (the compiler checked every name).
fn declared(c: &Context, fig: &Figure, dir: &Path) -> Result<String, String> {
    let all = (f64::NEG_INFINITY, f64::INFINITY);
    let mut panels = Vec::with_capacity(fig.panels.len());
    let mut xranges = Vec::with_capacity(fig.panels.len());
    for p in &fig.panels {
        let window = p.window.or(fig.window);
        let w = window.unwrap_or(all);
        panels.push(Panel {
            ylabel: p.ylabel.clone(),
            series: p
                .signals
                .iter()
                .filter_map(|s| c.series(s, s, 1.0, w))
                .collect(),
        });
        xranges.push(window);
    }
    let f = dir.join(format!("{}.png", fig.name));
    plot::panels_zoomed(&f, &fig.title, "time (s)", &panels, &xranges, c.changes)?;
    Ok(format!("plot: {}", f.display()))
}

fn end(c: &Context) -> f64 {
    c.rec.times.last().copied().unwrap_or(0.0)
}

fn generic(c: &Context, i: usize, dir: &Path, lines: &mut Vec<String>) -> Result<(), String> {
    let m = &c.program.modules[i];
    let all = (f64::NEG_INFINITY, f64::INFINITY);
    let panels: Vec<Panel> = m
        .outputs
        .iter()
        .take(8)
        .filter_map(|(port, _)| {
            let name = format!("{}.{port}", m.path);
            Some(Panel {
                ylabel: port.clone(),
                series: vec![c.series(&name, &name, 1.0, all)?],
            })
        })
        .collect();
    // A measuring kind of the family (a probe) has nothing to draw.
    if panels.is_empty() {
        return Ok(());
    }
    let f = dir.join(format!("{}.png", m.path));
    plot::panels(&f, &m.path, "time (s)", &panels, c.changes)?;
    lines.push(format!("plot: {}", f.display()));
    Ok(())
}

/// RunBot: joint angles and motor voltages over a few steps (figure 6; around the first
/// parameter change, figure 7), and the walking speed over the whole run.
fn runbot(c: &Context, i: usize, dir: &Path, lines: &mut Vec<String>) -> Result<(), String> {
    let p = &c.program.modules[i].path;
    let t_end = end(c);
    let window = match c.changes.first() {
        Some(&t) => (t - 2.5, t + 2.5),
        None => ((t_end - 3.0).max(0.0), t_end),
    };
    let s = |port: &str, label: &str, scale: f64| {
        c.series(&format!("{p}.{port}"), label, scale, window)
    };
    let mut panels = vec![
        Panel {
            ylabel: "hip angle (deg)".into(),
            series: [
                s("hip_l", "left hip", 1.0 / DEG),
                s("hip_r", "right hip", 1.0 / DEG),
            ]
            .into_iter()
            .flatten()
            .collect(),
        },
        Panel {
            ylabel: "knee angle (deg)".into(),
            series: [
                s("knee_l", "left knee", 1.0 / DEG),
                s("knee_r", "right knee", 1.0 / DEG),
            ]
            .into_iter()
            .flatten()
            .collect(),
        },
    ];
    let mut volts = Vec::new();
    for (port, label) in [
        ("v_hip_l", "left hip"),
        ("v_hip_r", "right hip"),
        ("v_knee_l", "left knee"),
        ("v_knee_r", "right knee"),
    ] {
        if let Some(sig) = c.driver(i, port) {
            volts.extend(c.series(&sig, label, 1.0, window));
        }
    }
    if !volts.is_empty() {
        let (hips, knees): (Vec<_>, Vec<_>) =
            volts.into_iter().partition(|s| s.name.contains("hip"));
        panels.push(Panel {
            ylabel: "hip motor (V)".into(),
            series: hips,
        });
        panels.push(Panel {
            ylabel: "knee motor (V)".into(),
            series: knees,
        });
    }
    panels.push(Panel {
        ylabel: "foot contact".into(),
        series: [s("contact_l", "left", 1.0), s("contact_r", "right", 1.02)]
            .into_iter()
            .flatten()
            .collect(),
    });
    let f = dir.join("gait.png");
    plot::panels(
        &f,
        &format!("{p}: joint angles and motor voltages"),
        "time (s)",
        &panels,
        c.changes,
    )?;
    lines.push(format!("plot: {}", f.display()));

    // Speed over time: per gait cycle (the plant's measurement from the trunk) and a 1 s
    // moving average of the hip axis's displacement.
    let all = (f64::NEG_INFINITY, f64::INFINITY);
    let mut speed = Vec::new();
    speed.extend(c.series(&format!("{p}.cycle_speed"), "per gait cycle", 1.0, all));
    if let Some(x) = c.col(&format!("{p}.x")) {
        let t = &c.rec.times;
        let mut j = 0;
        let (mut xs, mut ys) = (Vec::new(), Vec::new());
        for k in 0..t.len() {
            while t[k] - t[j] > 1.0 {
                j += 1;
            }
            if t[k] - t[j] >= 0.999 {
                xs.push(t[k]);
                ys.push((x[k] - x[j]) / (t[k] - t[j]));
            }
        }
        speed.push(Series {
            name: "trunk, 1 s average".into(),
            x: xs,
            y: ys,
        });
    }
    let leg = leg_length(c.program, i);
    let f = dir.join("speed.png");
    plot::panels(
        &f,
        &format!(
            "{p}: walking speed (leg {:.0} cm: 1 m/s = {:.2} leg lengths/s)",
            leg * 100.0,
            1.0 / leg
        ),
        "time (s)",
        &[Panel {
            ylabel: "speed (m/s)".into(),
            series: speed,
        }],
        c.changes,
    )?;
    lines.push(format!("plot: {}", f.display()));
    // Mean speed between parameter changes, measured from the trunk's displacement.
    if !c.changes.is_empty() {
        if let Some(x) = c.col(&format!("{p}.x")) {
            let t = &c.rec.times;
            let mut bounds = vec![0.0];
            bounds.extend(c.changes.iter().copied());
            bounds.push(t_end);
            for w in bounds.windows(2) {
                let at = |v: f64| t.iter().position(|&s| s >= v).unwrap_or(t.len() - 1);
                // Skip the first second after a change: the gait settles.
                let a = at(if w[0] > 0.0 { w[0] + 1.0 } else { w[0] });
                let b = at(w[1]);
                if b > a && t[b] > t[a] {
                    let v = (x[b] - x[a]) / (t[b] - t[a]);
                    lines.push(format!(
                        "{p}: {:.1}–{:.1} s: {:.3} m/s = {:.2} leg lengths/s",
                        t[a],
                        t[b],
                        v,
                        v / leg
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Leg length of a RunBot module from its parameters.
fn leg_length(p: &Program, i: usize) -> f64 {
    let get = |n: &str| {
        p.modules[i]
            .params
            .iter()
            .find(|(k, _)| k == n)
            .and_then(|(_, v)| match v {
                spinet_engine::kind::ParamValue::Number(x) => Some(*x),
                _ => None,
            })
    };
    get("thigh_length").unwrap_or(0.115) + get("shank_length").unwrap_or(0.115)
}

/// A policy-gradient learner: the learning curve (figure 12) and the parameter path over the
/// stability map (figure 11).
fn learner(c: &Context, i: usize, dir: &Path, lines: &mut Vec<String>) -> Result<(), String> {
    let m = &c.program.modules[i];
    let p = &m.path;
    let all = (f64::NEG_INFINITY, f64::INFINITY);
    // The speed the learner is fed.
    let mut speed = Vec::new();
    let plant = crate::run::plants(c.program, c.reg).first().copied();
    if let Some(k) = plant {
        let pp = &c.program.modules[k].path;
        speed.extend(c.series(
            &format!("{pp}.cycle_speed"),
            "speed per gait cycle",
            1.0,
            all,
        ));
    }
    speed.extend(c.series(&format!("{p}.score"), "score of the last policy", 1.0, all));
    speed.extend(c.series(&format!("{p}.best"), "best cycle speed", 1.0, all));
    let panels = vec![
        Panel {
            ylabel: "speed (m/s)".into(),
            series: speed,
        },
        Panel {
            ylabel: "θ1 (G_M,h)".into(),
            series: [
                c.series(&format!("{p}.pi1"), "π1", 1.0, all),
                c.series(&format!("{p}.p1"), "policy run", 1.0, all),
            ]
            .into_iter()
            .flatten()
            .collect(),
        },
        Panel {
            ylabel: "θ2 (Θ_ES,h, deg)".into(),
            series: [
                c.series(&format!("{p}.pi2"), "π2", 1.0 / DEG, all),
                c.series(&format!("{p}.p2"), "policy run", 1.0 / DEG, all),
            ]
            .into_iter()
            .flatten()
            .collect(),
        },
    ];
    let f = dir.join("learning.png");
    plot::panels(
        &f,
        &format!("{p}: online learning"),
        "time (s)",
        &panels,
        c.changes,
    )?;
    lines.push(format!("plot: {}", f.display()));

    // π after each iteration.
    let (Some(pi1), Some(pi2), Some(it)) = (
        c.col(&format!("{p}.pi1")),
        c.col(&format!("{p}.pi2")),
        c.col(&format!("{p}.iteration")),
    ) else {
        return Ok(());
    };
    let mut trail = vec![(pi1[0], pi2[0] / DEG)];
    for k in 1..it.len() {
        if it[k] != it[k - 1] {
            trail.push((pi1[k], pi2[k] / DEG));
        }
    }
    let num = |n: &str| {
        m.params
            .iter()
            .find(|(k, _)| k == n)
            .and_then(|(_, v)| match v {
                spinet_engine::kind::ParamValue::Number(x) => Some(*x),
                _ => None,
            })
    };
    let frame = match (num("min1"), num("min2"), num("max1"), num("max2")) {
        (Some(a), Some(b), Some(x), Some(y)) => Some(((a, b / DEG), (x, y / DEG))),
        _ => None,
    };
    let cells = match c.map {
        Some(path) => crate::sweep::read_map(path)?,
        None => Vec::new(),
    };
    let f = dir.join("path.png");
    plot::map(
        &f,
        &format!(
            "{p}: parameter path ({} iterations){}",
            trail.len() - 1,
            if cells.is_empty() {
                ", box = learner's stable area"
            } else {
                " over the stability map"
            }
        ),
        "G_M,h",
        "Θ_ES,h (deg)",
        &cells,
        "speed (m/s)",
        &trail,
        frame,
    )?;
    lines.push(format!("plot: {}", f.display()));
    Ok(())
}
