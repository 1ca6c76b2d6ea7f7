//! Offscreen pictures drawn on the CPU: an opaque RGB canvas and the antialiased disc
//! kernel of the particles, shared by the video frames and the panel's particle view.

mod canvas;
mod disc;

pub use canvas::Canvas;
pub use disc::fill_disc;
