//! The panel's window: status bar, controls, particle view, profiles and series.

use super::display_frame::DisplayFrame;
use super::feed::PanelFeed;
use super::lost_message::lost_message;
use super::parameter_form::{Field, ParameterForm};
use super::particle_canvas::ParticleCanvas;
use super::plots;
use super::redraw_stats::RedrawStats;
use crate::control::{Control, Event, LiveParameters, Mode};
use crate::runner::{Session, Status};
use eframe::egui::{self, Color32, RichText, Ui};
use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// Width of a parameter field, enough for `3.125000e-5` [points].
const FIELD_WIDTH: f32 = 118.0;

/// Messages kept in the panel's log.
const LOG_LINES: usize = 14;

/// The panel's state.
pub struct PanelApp<'a> {
    session: &'a Session,
    feed: PanelFeed,
    form: ParameterForm,
    canvas: ParticleCanvas,
    stats: Arc<Mutex<RedrawStats>>,
    log: VecDeque<(Color32, String)>,
    /// Sliding distances of the accepted changes of the current scene [L].
    change_marks: Vec<f64>,
    step_count: String,
    export_path: String,
    parameters: Option<LiveParameters>,
    continuous: bool,
    exit_at_end: bool,
    /// Set by SIGINT/SIGTERM: save a checkpoint and close.
    interrupted: Arc<AtomicBool>,
    scenes_seen: u64,
    /// Lost particles already reported in the messages (of the current scene).
    lost_reported: usize,
}

impl<'a> PanelApp<'a> {
    /// The panel on a running session.
    pub fn new(
        session: &'a Session,
        feed: PanelFeed,
        stats: Arc<Mutex<RedrawStats>>,
        highlight_wear: bool,
        continuous: bool,
        exit_at_end: bool,
        interrupted: Arc<AtomicBool>,
    ) -> Self {
        PanelApp {
            session,
            feed,
            form: ParameterForm::default(),
            canvas: ParticleCanvas::new(highlight_wear),
            stats,
            log: VecDeque::new(),
            change_marks: Vec::new(),
            step_count: "1".into(),
            export_path: String::new(),
            parameters: None,
            continuous,
            exit_at_end,
            interrupted,
            scenes_seen: 0,
            lost_reported: 0,
        }
    }

    fn say(&mut self, color: Color32, text: String) {
        self.log.push_back((color, text));
        while self.log.len() > LOG_LINES {
            self.log.pop_front();
        }
    }

    fn send(&mut self, c: Control) {
        if !self.session.send(c) {
            self.say(Color32::RED, "the simulation has ended".into());
        }
    }

    /// Says when particles have left the system through a rigid layer (frozen where they
    /// were found; see `sim::lost`). Frames the panel skipped are covered by the count.
    fn report_lost(&mut self, f: &DisplayFrame) {
        if let Some(m) = lost_message(self.lost_reported, f) {
            self.lost_reported = f.lost_particles;
            self.say(Color32::YELLOW, m);
        }
    }

    /// Takes in what the simulation side said since the last redraw.
    fn absorb_events(&mut self) {
        for e in self.session.events() {
            match e {
                Event::Applied {
                    change,
                    step,
                    distance,
                    retuned,
                    parameters,
                } => {
                    self.form.answer(&change, None, &parameters);
                    self.form.refresh(&parameters, false);
                    self.parameters = Some(parameters);
                    if let Some(d) = distance {
                        self.change_marks.push(d);
                    }
                    self.say(
                        Color32::LIGHT_GREEN,
                        format!("step {step}: {} = {}", change.key(), change.value_text()),
                    );
                    for n in retuned.notes {
                        let color = if n.starts_with("new time step") {
                            Color32::YELLOW
                        } else {
                            Color32::GRAY
                        };
                        self.say(color, format!("  {n}"));
                    }
                }
                Event::Refused { change, reason } => {
                    if let Some(p) = self.parameters {
                        self.form.answer(&change, Some(&reason), &p);
                    }
                    self.say(
                        Color32::from_rgb(255, 120, 120),
                        format!("refused: {reason}"),
                    );
                }
                Event::Mode { mode, step } => {
                    self.say(Color32::GRAY, format!("step {step}: {}", mode.as_str()))
                }
                Event::Finished { step } => self.say(
                    Color32::YELLOW,
                    format!("step {step}: run length reached, paused (Resume goes on)"),
                ),
                Event::Resetting => self.say(Color32::GRAY, "building the scene anew…".into()),
                Event::Said(line) if line.starts_with("warning:") => {
                    self.say(Color32::YELLOW, line)
                }
                Event::Said(line) => self.say(Color32::GRAY, line),
                Event::Progress(p) => {
                    if self
                        .log
                        .back()
                        .is_some_and(|(_, l)| l.starts_with("generating packing"))
                    {
                        self.log.pop_back();
                    }
                    self.say(Color32::GRAY, p);
                }
                Event::ResetDone {
                    run_dir,
                    parameters,
                } => {
                    self.form.refresh(&parameters, true);
                    self.parameters = Some(parameters);
                    self.change_marks.clear();
                    self.say(
                        Color32::LIGHT_GREEN,
                        format!("reset: step 0, outputs in {}", run_dir.display()),
                    );
                }
                Event::CheckpointSaved { path, step } => self.say(
                    Color32::LIGHT_GREEN,
                    format!("step {step}: checkpoint {}", path.display()),
                ),
                Event::Exported { path } => self.say(
                    Color32::LIGHT_GREEN,
                    format!("scene written: {} (thirdbody run {0})", path.display()),
                ),
                Event::BlewUp(m) => {
                    self.say(Color32::RED, format!("blew up: {m} — reset to go on"))
                }
                Event::Failed(m) => self.say(Color32::RED, m),
            }
        }
    }

    fn status_bar(&self, ui: &mut Ui, s: &Status, regime: Option<&str>) {
        ui.horizontal_wrapped(|ui| {
            let strong = |t: String| RichText::new(t).strong();
            ui.label(strong(format!("step {} / {}", s.step, s.end_step)));
            ui.separator();
            ui.label(format!("t = {:.3}", s.time));
            ui.separator();
            if let Some(d) = s.distance {
                ui.label(format!("distance {d:.4} L"));
                ui.separator();
            }
            ui.label(format!("{:.0} steps/s", s.steps_per_second));
            ui.separator();
            ui.label(strong(format!("regime: {}", regime.unwrap_or("–"))));
            ui.separator();
            let color = match s.mode {
                Mode::Running => Color32::LIGHT_GREEN,
                _ => Color32::YELLOW,
            };
            ui.colored_label(color, &s.activity);
            ui.separator();
            if let Ok(st) = self.stats.lock() {
                ui.label(format!(
                    "redraw {:.0}/s · frames {} drawn, {} skipped",
                    st.recent_rate(),
                    st.frames_drawn,
                    st.frames_replaced
                ))
                .on_hover_text("frames replaced by a newer one before a redraw are skipped for display (never queued)");
            }
            if let Some(d) = &s.run_dir {
                ui.separator();
                ui.label(RichText::new(d.display().to_string()).small());
            }
        });
    }

    fn controls(&mut self, ui: &mut Ui, s: &Status) {
        ui.heading("Parameters");
        ui.label(RichText::new("Enter (or set) applies at the next step boundary").small());
        let p = self.parameters;
        egui::Grid::new("parameters")
            .num_columns(3)
            .spacing([6.0, 4.0])
            .show(ui, |ui| {
                for f in Field::ALL {
                    let available = p.as_ref().is_some_and(|p| f.current(p).is_some());
                    let derived = p.as_ref().is_some_and(|p| f.is_derived(p));
                    let label = if derived {
                        format!("{} (derived)", f.label())
                    } else {
                        f.label().to_string()
                    };
                    ui.label(label).on_hover_text(f.help());
                    let state = self.form.get_mut(f);
                    // Sized, not `desired_width`: a grid cell offers only the width its
                    // column had in the previous frame, so the field would stay as narrow
                    // as on the first frame (and cut γ's exponent off).
                    let height = ui.spacing().interact_size.y;
                    let edit = ui
                        .add_enabled_ui(available, |ui| {
                            ui.add_sized(
                                [FIELD_WIDTH, height],
                                egui::TextEdit::singleline(&mut state.text),
                            )
                        })
                        .inner;
                    if edit.changed() {
                        state.refused = None;
                    }
                    let enter = edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                    let set = ui
                        .add_enabled(available, egui::Button::new("set"))
                        .clicked();
                    ui.end_row();
                    if enter || set {
                        if let Some(c) = self.form.submit(f) {
                            self.send(Control::Set(c));
                        }
                    }
                    if let Some(r) = &self.form.get_mut(f).refused {
                        ui.label("");
                        ui.colored_label(
                            Color32::from_rgb(255, 120, 120),
                            RichText::new(r).small(),
                        );
                        ui.end_row();
                    }
                }
            });
        if let Some(p) = &p {
            ui.label(
                RichText::new(format!(
                    "dt = {:.4e} · frame every {} steps ({:.3} time units)",
                    p.dt,
                    p.frame_steps,
                    p.frame_time()
                ))
                .small(),
            );
        }
        ui.separator();
        ui.heading("Run");
        ui.horizontal(|ui| {
            let running = matches!(s.mode, Mode::Running | Mode::Stepping(_));
            if running {
                if ui.button("Pause").clicked() {
                    self.send(Control::Pause);
                }
            } else if ui.button("Resume").clicked() {
                self.send(Control::Resume);
            }
            ui.add(egui::TextEdit::singleline(&mut self.step_count).desired_width(48.0));
            if ui
                .button("Step")
                .on_hover_text("do this many steps, then pause")
                .clicked()
            {
                match self.step_count.trim().parse::<u64>() {
                    Ok(n) if n > 0 => self.send(Control::Step(n)),
                    _ => self.say(
                        Color32::from_rgb(255, 120, 120),
                        format!(
                            "steps: `{}` is not a whole number ≥ 1",
                            self.step_count.trim()
                        ),
                    ),
                }
            }
        });
        ui.horizontal(|ui| {
            if ui
                .button("Reset")
                .on_hover_text("build the scene anew with the parameters in force (packings from the cache, generated if the material changed), in a new run folder")
                .clicked()
            {
                self.send(Control::Reset);
            }
            if ui
                .button("Save checkpoint")
                .on_hover_text("checkpoint.bin in the run folder (thirdbody run --resume DIR)")
                .clicked()
            {
                self.send(Control::SaveCheckpoint);
            }
        });
        ui.horizontal(|ui| {
            ui.add(
                egui::TextEdit::singleline(&mut self.export_path)
                    .hint_text("<run folder>/scene-step<N>.toml")
                    .desired_width(190.0),
            );
            if ui
                .button("Export scene")
                .on_hover_text("write the parameters in force as a scene file for `thirdbody run`")
                .clicked()
            {
                let path = if self.export_path.trim().is_empty() {
                    s.run_dir
                        .clone()
                        .unwrap_or_default()
                        .join(format!("scene-step{}.toml", s.step))
                } else {
                    PathBuf::from(self.export_path.trim())
                };
                self.send(Control::ExportScene(path));
            }
        });
        ui.checkbox(
            &mut self.canvas.highlight_wear,
            "highlight wear particles (red)",
        );
        ui.separator();
        ui.heading("Messages");
        for (c, l) in &self.log {
            ui.colored_label(*c, RichText::new(l).small());
        }
    }
}

impl eframe::App for PanelApp<'_> {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        let t0 = Instant::now();
        self.absorb_events();
        let status = self.session.status();
        if self.parameters.is_none() {
            if let Some(p) = status.parameters {
                self.form.refresh(&p, true);
                self.parameters = Some(p);
            }
        }
        let (latest, sequence, history, scenes, scene_start) = self
            .feed
            .with(|f| {
                let d = (f.latest.clone(), f.sequence, f.history.clone());
                (d.0, d.1, d.2, f.scenes, f.scene_start)
            })
            .unwrap_or((None, 0, Vec::new(), 0, 0));
        if scenes != self.scenes_seen {
            self.scenes_seen = scenes;
            self.lost_reported = 0;
            if let Ok(mut st) = self.stats.lock() {
                st.restart_numbering(scene_start);
            }
        }
        if let Some(f) = latest.as_deref() {
            self.report_lost(f);
        }
        let regime = latest.as_ref().and_then(|f| f.regime).map(|r| r.as_str());
        egui::Panel::top("status").show(ui, |ui| self.status_bar(ui, &status, regime));
        egui::Panel::left("controls")
            .default_size(370.0)
            .resizable(true)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.controls(ui, &status));
            });
        egui::Panel::right("plots")
            .default_size(560.0)
            .resizable(true)
            .show(ui, |ui| {
                let h = ((ui.available_height() - 90.0) / 4.0).max(80.0);
                ui.label(RichText::new("Profiles (latest frame)").strong());
                plots::profiles(ui, latest.as_deref(), 1.6 * h);
                ui.label(RichText::new("Series").strong());
                plots::series(ui, &history, &self.change_marks, 0.95 * h);
            });
        egui::CentralPanel::default().show(ui, |ui| {
            self.canvas.show(ui, latest.as_deref(), sequence);
        });
        if let Ok(mut st) = self.stats.lock() {
            st.redraw(t0.elapsed(), if latest.is_some() { sequence } else { 0 });
        }
        if status.ended && self.exit_at_end {
            ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
        }
        // (`run_panel` wakes the window when the flag is set.)
        if self.interrupted.swap(false, Ordering::SeqCst) {
            self.session.note_interrupt();
            self.session.send(Control::SaveCheckpoint);
            ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
        }
        if self.continuous {
            ui.ctx().request_repaint();
        }
    }
}
