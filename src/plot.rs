//! PNG figures: stacked time-series panels and parameter maps (plotters, bitmap backend).
//!
//! Text is drawn with ab_glyph from a font compiled into the binary (`src/fonts/DejaVuSans.ttf`,
//! Bitstream Vera / DejaVu licence in `src/fonts/LICENSE`), so plotting needs no fontconfig or
//! freetype on the machine.

use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

static FONT: Once = Once::new();

fn fonts() {
    FONT.call_once(|| {
        let bytes: &'static [u8] = include_bytes!("fonts/DejaVuSans.ttf");
        // The bytes are a valid TrueType font, checked by the `fonts_render` test.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, bytes);
    });
}

pub use spinet_engine::chart::{Cell, Chart, Panel};

/// Draw `chart` into `<dir>/<file>.png`; `marks` are the times of parameter changes.
pub fn chart(dir: &Path, chart: &Chart, marks: &[f64]) -> Result<std::path::PathBuf, String> {
    match chart {
        Chart::Time {
            file,
            title,
            panels: ps,
        } => {
            let f = dir.join(format!("{file}.png"));
            panels(&f, title, "time (s)", ps, marks)?;
            Ok(f)
        }
        Chart::Xy {
            file,
            title,
            xlabel,
            panels: ps,
        } => {
            let f = dir.join(format!("{file}.png"));
            panels(&f, title, xlabel, ps, &[])?;
            Ok(f)
        }
        Chart::Map {
            file,
            title,
            xlabel,
            ylabel,
            cells,
            value_label,
            trail,
            frame,
        } => {
            let f = dir.join(format!("{file}.png"));
            map(&f, title, xlabel, ylabel, cells, value_label, trail, *frame)?;
            Ok(f)
        }
    }
}

fn range(vals: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return None;
    }
    if hi - lo < 1e-9 {
        let d = lo.abs().max(1.0) * 0.05;
        return Some((lo - d, hi + d));
    }
    let pad = (hi - lo) * 0.05;
    Some((lo - pad, hi + pad))
}

/// The series legend, drawn the same way on every chart.
fn legend<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
) -> Result<(), String> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font(("sans-serif", 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(err)
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(90, 90, 90),
];

/// Sorted marks grouped into runs whose neighbours are at most `gap` apart: (first, last).
fn mark_runs(marks: &[f64], gap: f64) -> Vec<(f64, f64)> {
    let mut sorted = marks.to_vec();
    sorted.sort_by(f64::total_cmp);
    let mut runs: Vec<(f64, f64)> = Vec::new();
    for m in sorted {
        match runs.last_mut() {
            Some(run) if m - run.1 <= gap => run.1 = m,
            _ => runs.push((m, m)),
        }
    }
    runs
}

/// Panels stacked vertically over a shared x axis; `marks` are vertical lines (e.g. the times
/// of parameter changes). A panel with its own `xrange` spans that (a declared figure's
/// window); the others share the range of their data.
pub fn panels(
    path: &Path,
    title: &str,
    xlabel: &str,
    panels: &[Panel],
    marks: &[f64],
) -> Result<(), String> {
    fonts();
    let n = panels.len().max(1);
    let root = BitMapBackend::new(path, (1200, 40 + 260 * n as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, ("sans-serif", 24)).map_err(err)?;
    let zoomed = |i: usize| panels[i].xrange;
    let shared = range(
        panels
            .iter()
            .enumerate()
            .filter(|(i, _)| zoomed(*i).is_none())
            .flat_map(|(_, p)| p.series.iter().flat_map(|s| s.x.iter().copied())),
    )
    .unwrap_or((0.0, 1.0));
    for (i, (area, p)) in root.split_evenly((n, 1)).iter().zip(panels).enumerate() {
        let xr = zoomed(i).unwrap_or(shared);
        let yr = range(p.series.iter().flat_map(|s| s.y.iter().copied())).unwrap_or((0.0, 1.0));
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .x_label_area_size(38)
            .y_label_area_size(70)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(xlabel)
            .y_desc(p.ylabel.as_str())
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .draw()
            .map_err(err)?;
        // Marks outside the panel's range would be drawn over its margins. Marks closer than
        // 2 % of the range (a ramp of `--at` changes) are one light band, not a black block.
        let visible: Vec<f64> = marks
            .iter()
            .copied()
            .filter(|&m| m >= xr.0 && m <= xr.1)
            .collect();
        for (a, b) in mark_runs(&visible, 0.02 * (xr.1 - xr.0)) {
            if a == b {
                chart
                    .draw_series(LineSeries::new(
                        [(a, yr.0), (a, yr.1)],
                        BLACK.mix(0.6).stroke_width(2),
                    ))
                    .map_err(err)?;
            } else {
                chart
                    .draw_series([Rectangle::new(
                        [(a, yr.0), (b, yr.1)],
                        BLACK.mix(0.08).filled(),
                    )])
                    .map_err(err)?;
            }
        }
        for (i, s) in p.series.iter().enumerate() {
            let c = COLORS[i % COLORS.len()];
            let pts = decimate(&s.x, &s.y, xr, 2 * 1200);
            // plotters joins wide line segments with mitres, which shoot out as spikes where a
            // dense trace turns back sharply: such traces are drawn one pixel wide.
            let w = if pts.len() > 2 * 1200 { 1 } else { 2 };
            chart
                .draw_series(LineSeries::new(pts, c.stroke_width(w)))
                .map_err(err)?
                .label(s.name.as_str())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], c.stroke_width(3)));
        }
        legend(&mut chart)?;
    }
    root.present().map_err(err)
}

/// The points of a time series as drawn over `bins` columns of `xr`: in each column its first,
/// lowest, highest and last point, in time order, without repeats. A long trace keeps its
/// envelope and the chart gets a few thousand points instead of a hundred thousand.
fn decimate(x: &[f64], y: &[f64], xr: (f64, f64), bins: usize) -> Vec<(f64, f64)> {
    /// One column: (index, point) of its first, lowest, highest and last point.
    type Column = [(usize, (f64, f64)); 4];
    fn flush(out: &mut Vec<(f64, f64)>, mut c: Column) {
        c.sort_by_key(|e| e.0);
        for (_, p) in c {
            if out.last() != Some(&p) {
                out.push(p);
            }
        }
    }
    let width = (xr.1 - xr.0) / bins as f64;
    let mut out = Vec::new();
    let mut col: Option<(i64, Column)> = None;
    for (k, (&px, &py)) in x.iter().zip(y).enumerate() {
        if !(px.is_finite() && py.is_finite()) {
            continue;
        }
        let b = if width > 0.0 {
            ((px - xr.0) / width).floor() as i64
        } else {
            0
        };
        let p = (k, (px, py));
        match &mut col {
            Some((cb, c)) if *cb == b => {
                if py < c[1].1 .1 {
                    c[1] = p;
                }
                if py > c[2].1 .1 {
                    c[2] = p;
                }
                c[3] = p;
            }
            _ => {
                if let Some((_, c)) = col.take() {
                    flush(&mut out, c);
                }
                col = Some((b, [p; 4]));
            }
        }
    }
    if let Some((_, c)) = col {
        flush(&mut out, c);
    }
    out
}

/// Blue (low) to red (high).
fn heat(t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    let lerp = |a: f64, b: f64| (a + (b - a) * t) as u8;
    RGBColor(lerp(40.0, 220.0), lerp(90.0, 60.0), lerp(200.0, 40.0))
}

/// A map over two parameters: each grid cell coloured by its value (stable points) or grey
/// with a cross (unstable), labelled with the value; `path` is drawn over it (a learner's
/// parameter path, start and end marked).
#[allow(clippy::too_many_arguments)]
pub fn map(
    path: &Path,
    title: &str,
    xlabel: &str,
    ylabel: &str,
    cells: &[Cell],
    value_label: &str,
    trail: &[(f64, f64)],
    frame: Option<((f64, f64), (f64, f64))>,
) -> Result<(), String> {
    fonts();
    let step = |v: Vec<f64>| {
        let mut v = v;
        v.sort_by(f64::total_cmp);
        v.dedup();
        let d = v
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        if d.is_finite() {
            d
        } else {
            0.0
        }
    };
    let dx = step(cells.iter().map(|c| c.x).collect());
    let dy = step(cells.iter().map(|c| c.y).collect());
    let mut xs: Vec<f64> = cells
        .iter()
        .flat_map(|c| [c.x - dx / 2.0, c.x + dx / 2.0])
        .collect();
    let mut ys: Vec<f64> = cells
        .iter()
        .flat_map(|c| [c.y - dy / 2.0, c.y + dy / 2.0])
        .collect();
    xs.extend(trail.iter().map(|p| p.0));
    ys.extend(trail.iter().map(|p| p.1));
    if let Some(((x0, y0), (x1, y1))) = frame {
        xs.extend([x0, x1]);
        ys.extend([y0, y1]);
    }
    let xr = range(xs.into_iter()).unwrap_or((0.0, 1.0));
    let yr = range(ys.into_iter()).unwrap_or((0.0, 1.0));
    let (vlo, vhi) = cells
        .iter()
        .filter_map(|c| c.value)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    let vr = if vhi > vlo {
        (vlo, vhi)
    } else {
        (vlo - 1.0, vlo + 1.0)
    };
    let root = BitMapBackend::new(path, (1000, 800)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, ("sans-serif", 24)).map_err(err)?;
    let mut chart = ChartBuilder::on(&root)
        .margin(16)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .draw()
        .map_err(err)?;
    for c in cells {
        let r = [
            (c.x - dx / 2.0, c.y - dy / 2.0),
            (c.x + dx / 2.0, c.y + dy / 2.0),
        ];
        match c.value {
            Some(v) => {
                let t = (v - vr.0) / (vr.1 - vr.0);
                chart
                    .draw_series([Rectangle::new(r, heat(t).filled())])
                    .map_err(err)?;
                chart
                    .draw_series([Text::new(
                        format!("{v:.2}"),
                        (c.x - dx * 0.3, c.y + dy * 0.15),
                        ("sans-serif", 13).into_font().color(&WHITE),
                    )])
                    .map_err(err)?;
            }
            None => {
                chart
                    .draw_series([Rectangle::new(r, RGBColor(225, 225, 225).filled())])
                    .map_err(err)?;
                let g = RGBColor(170, 170, 170);
                chart
                    .draw_series([
                        PathElement::new([r[0], r[1]], g),
                        PathElement::new([(r[0].0, r[1].1), (r[1].0, r[0].1)], g),
                    ])
                    .map_err(err)?;
            }
        }
    }
    if let Some(((x0, y0), (x1, y1))) = frame {
        chart
            .draw_series([PathElement::new(
                [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)],
                BLACK.stroke_width(2),
            )])
            .map_err(err)?;
    }
    if !trail.is_empty() {
        chart
            .draw_series(LineSeries::new(
                trail.iter().copied(),
                BLACK.stroke_width(2),
            ))
            .map_err(err)?
            .label("parameter path")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 24, y)], BLACK.stroke_width(2)));
        chart
            .draw_series(trail.iter().map(|&p| Circle::new(p, 3, BLACK.filled())))
            .map_err(err)?;
        let (s, e) = (trail[0], trail[trail.len() - 1]);
        chart
            .draw_series([Circle::new(s, 8, GREEN.filled())])
            .map_err(err)?
            .label("start")
            .legend(|(x, y)| Circle::new((x + 12, y), 6, GREEN.filled()));
        chart
            .draw_series([Circle::new(e, 8, MAGENTA.filled())])
            .map_err(err)?
            .label("end")
            .legend(|(x, y)| Circle::new((x + 12, y), 6, MAGENTA.filled()));
        legend(&mut chart)?;
    }
    if cells.iter().any(|c| c.value.is_some()) {
        let note =
            format!("colour: {value_label}, {vlo:.2} (blue) to {vhi:.2} (red); grey ×: unstable");
        root.draw(&Text::new(
            note,
            (90, 750),
            ("sans-serif", 16).into_font().color(&BLACK),
        ))
        .map_err(err)?;
    }
    root.present().map_err(err)
}

#[cfg(test)]
mod tests {
    use super::*;
    use spinet_engine::chart::Series;

    #[test]
    fn fonts_render() {
        fonts();
        let dir = std::env::temp_dir().join(format!("spinet-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("t.png");
        let s = Series {
            name: "sin".into(),
            x: (0..100).map(|i| i as f64 * 0.1).collect(),
            y: (0..100).map(|i| (i as f64 * 0.1).sin()).collect(),
        };
        panels(
            &p,
            "test",
            "t (s)",
            &[Panel {
                ylabel: "y".into(),
                series: vec![s],
                xrange: None,
            }],
            &[5.0],
        )
        .unwrap();
        assert!(std::fs::metadata(&p).unwrap().len() > 1000);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn dense_marks_merge_into_runs_and_lone_marks_stay_lines() {
        // A ramp of changes every 0.5 s from 10 to 12 s, one change at 20 s, on a 2 % gap of
        // 0.6 s: one run and one line, whatever order the marks come in.
        let marks = [20.0, 10.0, 10.5, 11.0, 11.5, 12.0];
        assert_eq!(mark_runs(&marks, 0.6), vec![(10.0, 12.0), (20.0, 20.0)]);
        assert_eq!(mark_runs(&[], 0.6), vec![]);
    }

    #[test]
    fn decimation_keeps_each_columns_ends_and_envelope_in_time_order() {
        // 1000 samples of a sawtooth over [0, 10) into 10 columns: per column the first,
        // lowest, highest and last sample.
        let x: Vec<f64> = (0..1000).map(|k| k as f64 * 0.01).collect();
        let y: Vec<f64> = (0..1000).map(|k| ((k * 7) % 13) as f64).collect();
        let d = decimate(&x, &y, (0.0, 10.0), 10);
        assert!(d.len() <= 40, "{} points", d.len());
        assert_eq!(d.first(), Some(&(0.0, 0.0)));
        assert_eq!(d.last(), Some(&(x[999], y[999])));
        assert!(d.windows(2).all(|w| w[0].0 <= w[1].0 && w[0] != w[1]));
        let (lo, hi) = d
            .iter()
            .fold((f64::MAX, f64::MIN), |a, p| (a.0.min(p.1), a.1.max(p.1)));
        assert_eq!((lo, hi), (0.0, 12.0));
        // A sparse series passes through unchanged.
        let d = decimate(&x[..5], &y[..5], (0.0, 10.0), 2400);
        assert_eq!(d.len(), 5);
    }
}
