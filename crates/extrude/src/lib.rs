//! Stage 4 of ClipFlip: the layout, every part instance's depth centre `z` and thickness `d`.

mod layout;

pub use layout::{Cost, InstanceLayout, Layout, LayoutSource};
