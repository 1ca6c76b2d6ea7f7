//! The viewer layout, in code: the particles large on the left, the two profiles
//! beside them, the time series and the regime log below; the 3D eye looks along −z.
//!
//! The Rust blueprint API (0.36) has no setter for a view's properties, so the
//! blueprint is rendered to messages, and the eye (`EyeControls3D`), the hidden ground
//! grid (`LineGrid3D`) and the time axis of every plot (`TimeAxis`: the whole run, not
//! the viewer's default window of a few frames around the time cursor) are added at the
//! views' blueprint paths, in the same blueprint store, before it is sent.

use super::paths::*;
use rerun::blueprint::components::{PanelState, PlayState};
use rerun::blueprint::{
    Blueprint, BlueprintActivation, BlueprintPanel, ContainerLike, Grid, Horizontal,
    SelectionPanel, Spatial2DView, Spatial3DView, TextLogView, TimePanel, TimeSeriesView, Vertical,
};
use rerun::external::re_log_types::{BlueprintActivationCommand, LogMsg};
use rerun::external::re_sdk_types::blueprint::archetypes::{EyeControls3D, LineGrid3D, TimeAxis};
use rerun::external::re_sdk_types::blueprint::components::Eye3DKind;
use rerun::external::re_sdk_types::datatypes::TimeRange;
use rerun::{RecordingStream, RecordingStreamBuilder, StoreKind};

/// Where the 3D eye starts: centred on the box, looking along −z, far enough to see
/// the whole height; for a block (thickness B above a quarter of L_x and H) from the
/// front, right and above, so that its front, side and top faces show.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eye {
    /// Box lengths L_x, H, B \[L\].
    pub lengths: [f32; 3],
    /// Height of the bottom of the system \[L\].
    pub bottom: f32,
}

impl Eye {
    /// A 3D block rather than the paper's thin slab: B above a quarter of L_x and H.
    pub fn is_block(&self) -> bool {
        let [lx, h, lz] = self.lengths;
        lz > 0.25 * lx.min(h)
    }

    /// The point looked at: the centre of the box [L].
    fn centre(&self) -> [f32; 3] {
        let [lx, h, lz] = self.lengths;
        [0.5 * lx, self.bottom + 0.5 * h, 0.5 * lz]
    }

    /// Where the eye starts [L].
    fn position(&self) -> [f32; 3] {
        let [lx, h, lz] = self.lengths;
        let centre = self.centre();
        // Vertical field of view of the viewer ≈ 55°: the larger side fills ~80%.
        let half_tan = 2.0 * (27.5f32).to_radians().tan();
        if self.is_block() {
            // Along (0.55, 0.35, 1), far enough for the block's diagonal.
            let diagonal = (lx * lx + h * h + lz * lz).sqrt();
            let d = glam::Vec3::new(0.55, 0.35, 1.0).normalize() * (1.1 * diagonal / half_tan);
            [centre[0] + d.x, centre[1] + d.y, centre[2] + d.z]
        } else {
            let distance = 1.25 * lx.max(h) / half_tan;
            [centre[0], centre[1], centre[2] + distance]
        }
    }

    fn archetype(&self) -> EyeControls3D {
        let (centre, position) = (self.centre(), self.position());
        EyeControls3D::new()
            .with_kind(Eye3DKind::Orbital)
            .with_position(position)
            .with_look_target(centre)
            .with_eye_up([0.0, 1.0, 0.0])
    }
}

/// Blueprint path of a view.
fn path_of(view: &ContainerLike) -> String {
    match view {
        ContainerLike::View(v) => v.blueprint_path().to_string(),
        _ => String::new(),
    }
}

/// The blueprint views' paths that get properties beside the layout.
struct ViewPaths {
    /// The 3D particle view.
    particles: String,
    /// Every time-series view.
    series: Vec<String>,
}

/// The layout, and the blueprint paths of its views.
fn layout() -> (Blueprint, ViewPaths) {
    let particles: ContainerLike = Spatial3DView::new("particles (coloured by initial height)")
        .with_origin(format!("/{WORLD}"))
        .into();
    let eye_path = path_of(&particles);
    let top = Horizontal::new([
        particles,
        Spatial2DView::new("velocity profile v/v0")
            .with_origin(format!("/{VELOCITY_PROFILE}"))
            .into(),
        Spatial2DView::new("density profile ρ/ρ0")
            .with_origin(format!("/{DENSITY_PROFILE}"))
            .into(),
    ])
    .with_column_shares([2.0f32, 1.0, 1.0]);
    let plots: Vec<ContainerLike> = [
        ("h_TBL/H", H_TBL),
        ("ρ_TBL/ρ0", RHO_TBL),
        ("p_T [E]", P_T),
        ("p_N [E]", P_N),
        ("kinetic energy [E·L³]", KINETIC_ENERGY),
    ]
    .into_iter()
    .map(|(name, origin)| {
        TimeSeriesView::new(name)
            .with_origin(format!("/{origin}"))
            .into()
    })
    .chain([TimeSeriesView::new("wear particles")
        .with_contents([
            format!("/{WEAR_COUNT}"),
            "/series/largest_wear_particle".into(),
        ])
        .into()])
    .collect();
    let series_paths = plots.iter().map(path_of).collect();
    let series = Grid::new(
        plots
            .into_iter()
            .chain([TextLogView::new("regime").with_origin("/events").into()]),
    )
    .with_grid_columns(4);
    let root = Vertical::new([top.into(), series.into()]).with_row_shares([3.0f32, 2.0]);
    let blueprint = Blueprint::new(root)
        .with_auto_views(false)
        .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
        .with_time_panel(
            TimePanel::new()
                .with_timeline(STEP)
                .with_play_state(PlayState::Following)
                .with_state(PanelState::Collapsed),
        );
    let paths = ViewPaths {
        particles: eye_path,
        series: series_paths,
    };
    (blueprint, paths)
}

/// Sends the blueprint (active at once) to `rec`.
pub fn send(rec: &RecordingStream, eye: Eye) -> anyhow::Result<()> {
    let (blueprint, paths) = layout();
    // Render the blueprint into a memory stream to get its messages.
    let (memory, storage) = RecordingStreamBuilder::new(APPLICATION_ID).memory()?;
    blueprint.send(
        &memory,
        BlueprintActivation {
            make_active: true,
            make_default: true,
        },
    )?;
    memory.flush_blocking()?;
    let mut messages = Vec::new();
    let mut activation: Option<BlueprintActivationCommand> = None;
    for msg in storage.take() {
        match msg {
            LogMsg::BlueprintActivationCommand(cmd) => activation = Some(cmd),
            m if m.store_id().kind() == StoreKind::Blueprint => messages.push(m),
            _ => {}
        }
    }
    let activation =
        activation.ok_or_else(|| anyhow::anyhow!("the blueprint API sent no activation"))?;
    // The eye, in the same blueprint store.
    let (eye_stream, eye_storage) = RecordingStreamBuilder::new(APPLICATION_ID)
        .recording_id(activation.blueprint_id.recording_id().clone())
        .blueprint()
        .memory()?;
    eye_stream.set_time_sequence("blueprint", 0);
    let view_path = &paths.particles;
    eye_stream.log(format!("{view_path}/EyeControls3D"), &eye.archetype())?;
    eye_stream.log(
        format!("{view_path}/LineGrid3D"),
        &LineGrid3D::new().with_visible(false),
    )?;
    for plot in &paths.series {
        eye_stream.log(
            format!("{plot}/TimeAxis"),
            &TimeAxis::new().with_view_range(TimeRange::EVERYTHING),
        )?;
    }
    eye_stream.flush_blocking()?;
    messages.extend(
        eye_storage
            .take()
            .into_iter()
            .filter(|m| matches!(m, LogMsg::ArrowMsg(..))),
    );
    rec.send_blueprint(messages, activation);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_plot_and_the_particle_view_get_their_own_property_path() {
        let (_, paths) = layout();
        assert_eq!(
            paths.series.len(),
            6,
            "five series views and the wear particles"
        );
        let mut all: Vec<&String> = paths.series.iter().chain([&paths.particles]).collect();
        assert!(all.iter().all(|p| !p.is_empty()), "{all:?}");
        all.sort();
        all.dedup();
        assert_eq!(all.len(), 7, "distinct view paths");
    }

    #[test]
    fn a_slab_is_seen_along_minus_z_and_a_block_obliquely_from_outside() {
        let slab = Eye {
            lengths: [1.0, 1.0, 0.03],
            bottom: 0.0,
        };
        assert!(!slab.is_block());
        let p = slab.position();
        assert_eq!([p[0], p[1]], [0.5, 0.5]);
        assert!(p[2] > 1.0);
        let block = Eye {
            lengths: [0.3, 0.3, 0.3],
            bottom: 0.0,
        };
        assert!(block.is_block());
        let (p, c) = (block.position(), block.centre());
        // In front, to the right and above, outside the block by more than its diagonal.
        assert!(p[0] > c[0] && p[1] > c[1] && p[2] > c[2]);
        let d = (0..3).map(|i| (p[i] - c[i]).powi(2)).sum::<f32>().sqrt();
        assert!(d > 0.3 * 3f32.sqrt(), "{d}");
    }
}
