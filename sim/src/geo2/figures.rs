//! What `spinet run` draws for GEO-II: footfall diagrams (which foot is on the ground when) in
//! three windows of the run (at 15 %, half-way and the end), so the development of the gait
//! shows.

use spinet_engine::chart::{Chart, FigureCtx, Figures, Panel, Series};

/// Feet from the top row down: left fore, right fore, left hind, right hind (legs 1, 2, 4, 3).
const ROWS: [(usize, &str); 4] = [(1, "LF"), (2, "RF"), (4, "LH"), (3, "RH")];

pub fn draw(c: &FigureCtx, out: &mut Figures) {
    let p = c.path().to_string();
    let end = c.end();
    let span = 4.0_f64.min(end);
    let mut windows = vec![(end - span).max(0.0)];
    if end > 3.0 * span {
        windows.insert(0, 0.5 * end - 0.5 * span);
        windows.insert(0, 0.15 * end);
    }
    let panels = windows
        .iter()
        .map(|&from| {
            let w = (from, from + span);
            let series = ROWS
                .iter()
                .enumerate()
                .filter_map(|(row, &(leg, name))| {
                    // Stance is the raised line of the foot's row.
                    let base = (ROWS.len() - row) as f64;
                    let s = c.output(&format!("contact{leg}"), name, 0.6, w)?;
                    Some(Series {
                        y: s.y.iter().map(|v| base + v).collect(),
                        ..s
                    })
                })
                .collect();
            Panel {
                ylabel: format!("from {:.0} s: LF RF LH RH", w.0),
                series,
                xrange: Some(w),
            }
        })
        .collect();
    out.charts.push(Chart::Time {
        file: "footfall".into(),
        title: format!("{p}: footfall diagram (raised = foot on the ground)"),
        panels,
    });
}
