//! SVG bytes through `clipflip build` with the builtin guide: parse, structure, guide,
//! solve, model, and one scaffold rendered (vector and raster). Any input must build or
//! give an error, never panic.
#![no_main]

use std::sync::OnceLock;

use clipflip_pipeline::{BuildOptions, GuideInput, Project};
use libfuzzer_sys::fuzz_target;

fn options() -> &'static BuildOptions {
    static OPTIONS: OnceLock<BuildOptions> = OnceLock::new();
    OPTIONS.get_or_init(|| {
        let mut o = BuildOptions::default();
        // Small scaffolds: the fuzzer is after panics, not pixels.
        o.render.size = 64;
        o
    })
}

fuzz_target!(|data: &[u8]| {
    if let Ok(project) = Project::open(data, None, GuideInput::Builtin, options()) {
        if let Ok(cam) = project.camera("upper45") {
            let _ = project.render(&cam, &project.options().render);
        }
    }
});
