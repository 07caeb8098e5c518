//! SVG bytes through what `clipflip parts` does: parse into a clipart, resolve the default
//! structure. Any input must give a clipart or an error, never a panic or a hang.
#![no_main]

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_structure::Structure;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(clipart) = Clipart::from_svg(data, &ParseOptions::default()) {
        let _ = Structure::defaults(&clipart);
        let _ = clipart.outline_style();
        let _ = clipart.palette();
    }
});
