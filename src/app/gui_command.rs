//! `thirdbody gui`: the scene as `run` would load it, handed to the panel (feature
//! `gui`); without the feature, how to get it.

use super::cli::GuiArgs;

/// How to build the panel.
pub const BUILD_HINT: &str = "cargo build --release --features gui";

/// What `thirdbody gui` says in a build without the panel (compiled in every build, so
/// that the default build's message is checked by the tests of the `gui` build too).
pub fn missing_feature_message() -> String {
    format!(
        "this thirdbody was built without the panel (Cargo feature `gui`); build it with `{BUILD_HINT}` \
         (at run time it needs an X11 display and OpenGL, e.g. Mesa's software renderer)"
    )
}

/// Loads the scene and opens the panel on it.
#[cfg(feature = "gui")]
pub fn gui(args: &GuiArgs, command_line: &str) -> anyhow::Result<()> {
    let target = &args.target;
    let mut overrides = target.scene.set.clone();
    if let Some(d) = target.distance {
        overrides.push(format!("run = {{ distance = {d:?} }}"));
    }
    if let Some(s) = target.steps {
        overrides.push(format!("run = {{ steps = {s} }}"));
    }
    let (config, source) =
        crate::runner::load_scene(target.scene.scene.as_deref(), &overrides, target.scene.seed)?;
    let options = crate::runner::SessionOptions {
        config,
        source,
        out: target.out.clone(),
        paused: args.paused,
        exit_at_end: args.exit_at_end,
        command_line: command_line.to_string(),
    };
    let panel = crate::gui::PanelOptions {
        continuous_redraw: args.continuous_redraw,
        exit_at_end: args.exit_at_end,
    };
    crate::gui::run_panel(options, panel, other_views(args))
}

/// Rerun's sinks, when a viewer flag was given (the panel is the only view otherwise).
#[cfg(feature = "gui")]
fn other_views(args: &GuiArgs) -> crate::gui::OtherViews {
    #[cfg(feature = "rerun")]
    {
        let v = args.target.viewer.clone();
        Box::new(move |config, dir, cell| {
            let asked = v.spawn || v.connect.is_some() || v.save.is_some() || v.stdout;
            if !asked || v.headless {
                return Ok(Vec::new());
            }
            let say = |s: String| eprintln!("{s}");
            super::viewer::start_sinks(&v, config, dir, cell, &say)
        })
    }
    #[cfg(not(feature = "rerun"))]
    {
        let _ = args;
        Box::new(|_, _, _| Ok(Vec::new()))
    }
}

/// Without the panel: say how to build it.
#[cfg(not(feature = "gui"))]
pub fn gui(_args: &GuiArgs, _command_line: &str) -> anyhow::Result<()> {
    anyhow::bail!("{}", missing_feature_message())
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_message_of_a_build_without_the_panel_says_how_to_build_it() {
        let m = super::missing_feature_message();
        assert!(m.contains("--features gui") && m.contains("`gui`"), "{m}");
    }
}
