//! Supplementary videos: offscreen 2D frames of the particles (SPEC §8: viewed along z,
//! true radii, coloured by initial height with the viewer's colormap), with a colour
//! bar, an overlay and an optional velocity-profile panel, encoded to H.264 MP4 by the
//! external `ffmpeg` (or written as PNG frames).

mod color_bar;
mod ffmpeg;
mod layout;
mod overlay;
mod picture;
mod profile_panel;
mod renderer;
mod sink;
mod style;
mod text;
mod writer;

pub use crate::output::raster::Canvas;
pub use crate::output::thread_cpu_seconds;
pub use ffmpeg::{find_ffmpeg, INSTALL_HINT as FFMPEG_INSTALL_HINT};
pub use layout::{Layout, PixelRect, Region};
pub use picture::Picture;
pub use renderer::FrameRenderer;
pub use sink::{VideoConsumer, VideoStats};
pub use style::{Theme, VideoStyle};

pub use writer::{fallback_dir, png_frame_name, VideoSummary, VideoTarget, VideoWriter};
