//! The profiles of the latest frame and the time series of the scene (egui_plot).

use super::display_frame::DisplayFrame;
use super::feed::SeriesPoint;
use crate::analysis::Regime;
use eframe::egui::{Color32, Ui};
use egui_plot::{Legend, Line, LineStyle, Plot, PlotPoints, VLine};

const BLUE: Color32 = Color32::from_rgb(0x4c, 0x9b, 0xe8);
const ORANGE: Color32 = Color32::from_rgb(0xf0, 0x8c, 0x2e);
const GREEN: Color32 = Color32::from_rgb(0x4c, 0xc0, 0x6a);
const GREY: Color32 = Color32::from_gray(150);
const CHANGE: Color32 = Color32::from_rgb(0xe6, 0x2e, 0x2e);

/// The velocity profile v/v0 (with the frame's rms velocity fluctuation over v0) and the
/// density profile ρ/ρ0 against y/H, side by side, with the TBL bounds as horizontal
/// lines.
pub fn profiles(ui: &mut Ui, f: Option<&DisplayFrame>, height: f32) {
    let width = (ui.available_width() - ui.spacing().item_spacing.x) / 2.0;
    let tbl = f.map(|f| {
        let to_frac = |y: Option<f64>| y.map(|y| (y - f.bottom) / f.height);
        (to_frac(f.tbl.0), to_frac(f.tbl.1))
    });
    ui.horizontal(|ui| {
        Plot::new("velocity_profile")
            .width(width)
            .height(height)
            .x_axis_label("v/v0")
            .y_axis_label("y/H")
            .include_x(0.0)
            .include_x(1.0)
            .include_y(0.0)
            .include_y(1.0)
            .allow_scroll(false)
            .legend(Legend::default())
            .show(ui, |p| {
                if let Some(f) = f {
                    p.line(Line::new("v/v0", f.velocity_profile.clone()).color(BLUE));
                    p.line(
                        Line::new("rms fluctuation/v0", f.velocity_fluctuation.clone())
                            .color(ORANGE),
                    );
                }
                tbl_lines(p, tbl);
            });
        Plot::new("density_profile")
            .width(width)
            .height(height)
            .x_axis_label("ρ/ρ0")
            .include_x(0.0)
            .include_x(1.1)
            .include_y(0.0)
            .include_y(1.0)
            .allow_scroll(false)
            .legend(Legend::default())
            .show(ui, |p| {
                if let Some(f) = f {
                    let [raw, smooth, fit] = &f.density;
                    p.line(Line::new("raw", raw.clone()).color(GREY).width(1.0));
                    p.line(Line::new("Savitzky–Golay", smooth.clone()).color(GREEN));
                    p.line(
                        Line::new("Gaussian fit", fit.clone())
                            .color(ORANGE)
                            .style(LineStyle::dashed_dense()),
                    );
                }
                tbl_lines(p, tbl);
            });
    });
}

fn tbl_lines(p: &mut egui_plot::PlotUi<'_>, tbl: Option<(Option<f64>, Option<f64>)>) {
    if let Some((lo, hi)) = tbl {
        for y in [lo, hi].into_iter().flatten() {
            p.hline(
                egui_plot::HLine::new("TBL bounds", y)
                    .color(Color32::WHITE)
                    .width(1.0),
            );
        }
    }
}

/// One line of a series plot: name, colour, value of a point (None: no point).
type SeriesLine = (&'static str, Color32, fn(&SeriesPoint) -> Option<f64>);

/// What every series plot shows: the points, the parameter changes (sliding distances
/// [L]) and the plot size [points].
struct SeriesData<'a> {
    history: &'a [SeriesPoint],
    changes: &'a [f64],
    height: f32,
    width: f32,
}

/// One time series plot: `lines` against the sliding distance, with the parameter
/// changes as vertical lines.
fn series_plot(ui: &mut Ui, id: &str, y_label: &str, lines: &[SeriesLine], d: &SeriesData) {
    Plot::new(id)
        .height(d.height)
        .width(d.width)
        .y_axis_label(y_label)
        .legend(Legend::default())
        .allow_scroll(false)
        .show(ui, |p| {
            for (name, color, value) in lines {
                let points: PlotPoints = d
                    .history
                    .iter()
                    .filter_map(|s| value(s).map(|v| [s.distance, v]))
                    .collect();
                p.line(Line::new(*name, points).color(*color));
            }
            for &x in d.changes {
                p.vline(VLine::new("parameter change", x).color(CHANGE).width(1.0));
            }
        });
}

/// The time series of the scene against the sliding distance: h_TBL/H, ρ_TBL/ρ0, p_T
/// with the measured p_N, and the regime (0 shear band, 1 mixed, 2 large particles), with the parameter
/// changes (`changes`, sliding distances [L]) marked.
pub fn series(ui: &mut Ui, history: &[SeriesPoint], changes: &[f64], height: f32) {
    let width = (ui.available_width() - ui.spacing().item_spacing.x) / 2.0;
    let d = SeriesData {
        history,
        changes,
        height,
        width,
    };
    ui.horizontal(|ui| {
        series_plot(
            ui,
            "h_tbl",
            "h_TBL/H",
            &[
                ("h_TBL/H", BLUE, |s| Some(s.h_tbl_over_h)),
                ("moving average", ORANGE, |s| Some(s.h_tbl_avg)),
            ],
            &d,
        );
        series_plot(
            ui,
            "rho_tbl",
            "ρ_TBL/ρ0",
            &[("ρ_TBL/ρ0", GREEN, |s| s.rho_tbl)],
            &d,
        );
    });
    ui.horizontal(|ui| {
        series_plot(
            ui,
            "p_t",
            "p_T, p_N [E]",
            &[
                ("p_T top", BLUE, |s| Some(s.p_t_top)),
                ("p_T bottom", ORANGE, |s| Some(s.p_t_bottom)),
                // Measured: under gap control (`sliding.normal = "gap"`) the only p_N.
                ("p_N measured", GREEN, |s| Some(s.p_n)),
            ],
            &d,
        );
        series_plot(
            ui,
            "regime",
            "regime",
            &[("0 shear band · 1 mixed · 2 large particles", GREY, |s| {
                Some(regime_level(s.regime))
            })],
            &d,
        );
    });
    ui.label(egui_plot_hint());
}

/// The regime as a level of the regime plot.
pub fn regime_level(r: Regime) -> f64 {
    r.index() as f64
}

fn egui_plot_hint() -> &'static str {
    "x: sliding distance [L]; red lines: parameter changes. Drag to pan, Ctrl+scroll to zoom, double-click to fit."
}
