//! Annotation JSON against a fixed clipart (the public kitchen chair: copies, groups and
//! overlapping parts): any text must resolve or give an error, never panic.
#![no_main]

use std::sync::OnceLock;

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_structure::{Annotations, Structure};
use libfuzzer_sys::fuzz_target;

fn clipart() -> &'static Clipart {
    static CLIPART: OnceLock<Clipart> = OnceLock::new();
    CLIPART.get_or_init(|| {
        let svg = include_bytes!("../../fixtures/benchmark/kitchen_chair_front/clipart.svg");
        Clipart::from_svg(svg, &ParseOptions::default()).expect("the fixture parses")
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(a) = Annotations::from_json(text) {
        if let Ok(s) = Structure::resolve(&a, clipart()) {
            let _ = s.frame();
        }
        let _ = a.to_json();
    }
});
