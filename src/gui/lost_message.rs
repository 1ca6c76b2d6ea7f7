//! The panel's message when particles leave the system through a rigid layer.

use super::display_frame::DisplayFrame;

/// The message for the particles lost since `reported` were, if any: how many, the ids
/// the frame names (those lost since the previous frame), and the total.
pub fn lost_message(reported: usize, f: &DisplayFrame) -> Option<String> {
    if f.lost_particles <= reported {
        return None;
    }
    let ids: Vec<String> = f.newly_lost.iter().map(|id| id.to_string()).collect();
    let which = match ids.is_empty() {
        true => String::new(),
        false => format!(" (id {})", ids.join(", ")),
    };
    Some(format!(
        "step {}: {} particle(s) left the system through a rigid layer{which}, frozen; {} \
         lost in all",
        f.step,
        f.lost_particles - reported,
        f.lost_particles
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(lost: usize, new: Vec<u32>) -> DisplayFrame {
        DisplayFrame {
            step: 120,
            time: 0.0,
            distance: 0.0,
            length_x: 1.0,
            bottom: 0.0,
            height: 1.0,
            discs: Vec::new(),
            highlighted: Vec::new(),
            particles: (0, 0),
            color_range: (0.0, 1.0, 0),
            tbl: (None, None),
            velocity_profile: Vec::new(),
            velocity_fluctuation: Vec::new(),
            density: Default::default(),
            regime: None,
            lost_particles: lost,
            newly_lost: new,
        }
    }

    /// A loss is reported once, with the frame's ids; one seen only through the count
    /// (its frame was skipped) is still counted.
    #[test]
    fn lost_particles_are_reported_once() {
        assert_eq!(lost_message(0, &frame(0, vec![])), None);
        let m = lost_message(0, &frame(1, vec![21288])).unwrap();
        assert!(m.starts_with("step 120: 1 particle(s)"), "{m}");
        assert!(
            m.contains("(id 21288)") && m.ends_with("1 lost in all"),
            "{m}"
        );
        assert_eq!(lost_message(1, &frame(1, vec![])), None);
        let m = lost_message(1, &frame(3, vec![7])).unwrap();
        assert!(m.contains(": 2 particle(s)") && m.contains("(id 7)"), "{m}");
        assert!(m.ends_with("3 lost in all"), "{m}");
    }
}
