//! The scaffold as flat shapes: the exact visible region of every instance in each of its
//! tones, the underpaints against anti-aliasing seams, the shading parts and the visible
//! outline stretches, in drawing order. Computed once per view and written both as SVG
//! ([`crate::svg`]) and filled as PNG ([`crate::fill`]), so the two outputs show the same
//! geometry.

use clipflip_geom::Rgba;
use clipflip_model::{Model, Tone};
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::simplify::SimplifyShape;
use i_overlay::float::single::SingleFloatOverlay;
use i_overlay::mesh::float::outline::offset::OutlineOffset;
use i_overlay::mesh::float::style::OutlineStyle;

use crate::scene::{point_key, tint, Contour, PointKey, Scene};
use crate::simplify::simplified;
use crate::style::HIGHLIGHT;
use crate::visibility::{visible_edges, visible_faces};

/// Shapes (outer ring first, then holes) filled in one colour with the non-zero rule.
pub(crate) type Shapes = Vec<Vec<Contour>>;

/// What a layer of an instance's group is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum LayerKind {
    Tone(Tone),
    /// A shading part laid onto the front cap.
    Shading,
}

#[derive(Clone, Debug)]
pub(crate) struct Layer {
    pub kind: LayerKind,
    pub color: Rgba,
    pub shapes: Shapes,
}

/// One instance's visible shapes, drawn in the order of `layers`.
#[derive(Clone, Debug)]
pub(crate) struct Group {
    /// Index into `Model::instances`.
    pub instance: usize,
    pub layers: Vec<Layer>,
}

/// A stroke over the fills: visible outline stretches of some instances.
#[derive(Clone, Debug)]
pub(crate) struct Lines {
    /// `clipflip-outlines` (then `clipflip-outlines-2`, … for each further outline
    /// style) or `clipflip-highlight`.
    pub id: String,
    pub color: Rgba,
    /// Stroke width in image units; round caps and joins.
    pub width: f64,
    /// Per instance (index into `Model::instances`, in drawing order): polylines.
    pub paths: Vec<(usize, Vec<Vec<[f64; 2]>>)>,
}

/// The most vertices an underpaint is inset with (see `Drawing::new`).
const MAX_INSET_VERTICES: usize = 2_500;

/// What the SVG draws under every instance against anti-aliasing seams (see
/// `Drawing::new`).
pub(crate) struct Underpaint {
    /// The visible silhouette of the model's opaque parts inset by a little over half a
    /// pixel: every underpaint is clipped to it.
    pub inset: Shapes,
    /// The inset itself is filled in this colour (the largest opaque part's middle tone).
    pub base: Option<Rgba>,
    /// Per instance (index into `Model::instances`) with several tones: its middle tone
    /// and its visible shapes, all tones together.
    pub instances: Vec<(usize, Rgba, Shapes)>,
}

pub(crate) struct Drawing {
    pub underpaint: Option<Underpaint>,
    /// Back to front.
    pub groups: Vec<Group>,
    /// The input view's style strokes (the clipart's, as it paints them), over the fills.
    pub strokes: Vec<(Rgba, Shapes)>,
    /// The outlines, one entry per outline style, then the step highlights.
    pub lines: Vec<Lines>,
}

impl Drawing {
    /// `order` lists the model instances back to front. `underpaints`: compute the
    /// underpaints (the SVG needs them, the filled raster does not).
    /// The scene carries the style (outline strokes, style strokes, decals) and the
    /// options as they apply to its view.
    pub fn new(model: &Model, scene: &Scene, order: &[usize], underpaints: bool) -> Drawing {
        let vb = scene.viewport.view_box;
        let visible = visible_faces(scene);
        // Image units per CSS pixel of the SVG's own size.
        let px = (vb.width() / scene.viewport.width).max(vb.height() / scene.viewport.height);
        let inset = 0.6 * px;

        // Visible shapes per instance and tone.
        let n = model.instances.len();
        let mut tones: Vec<[Shapes; 4]> = (0..n).map(|_| Default::default()).collect();
        let mut host_visible: Vec<Shapes> = vec![Vec::new(); n];
        for (face, shapes) in scene.faces.iter().zip(visible) {
            let s = scene.surfaces[face.surface as usize];
            let slot = Tone::ALL.iter().position(|t| *t == s.tone).unwrap_or(0);
            if s.tone == Tone::Fill && scene.decals.iter().any(|d| d.instance == s.instance) {
                // Shading parts lie on the part's surfaces in its fill: a prism's front
                // cap, a profiled part's facets facing the input viewer.
                host_visible[s.instance].extend(shapes.iter().cloned());
            }
            tones[s.instance][slot].extend(shapes);
        }
        // A profiled part's tone is the visible parts of hundreds of facets: merged into
        // one shape per tone and, but in the input view (whose regions are the clipart's
        // exactly), simplified to a tenth of a pixel (far below what shows; the
        // underpaints cover the seams it may open), so that its SVG stays a few editable
        // paths rather than one polygon per facet.
        for (mi, m) in model.instances.iter().enumerate() {
            if m.mesh.facets.is_empty() {
                continue;
            }
            for t in &mut tones[mi] {
                if t.len() > 1 {
                    let all: Vec<Contour> = t.iter().flatten().cloned().collect();
                    let merged = all.simplify_shape(FillRule::NonZero);
                    *t = if scene.input {
                        merged
                    } else {
                        simplified(&merged, 0.1 * px)
                    };
                }
            }
            let host = &mut host_visible[mi];
            if host.len() > 1 {
                let all: Vec<Contour> = host.iter().flatten().cloned().collect();
                *host = all.simplify_shape(FillRule::NonZero);
            }
        }
        // Underpaints, SVG only. Renderers anti-alias each path on its own, so where two
        // visible shapes meet, both half-covered edge pixels let the background show
        // through (a seam). Under everything lies the visible silhouette of the opaque
        // parts (under a translucent one an underpaint would show) inset by a little over
        // half a pixel (the inset keeps it off the silhouette's edge pixels,
        // which it would darken), in one colour: seams between instances blend with it.
        // Over that, every opaque instance with several tones gets its own shapes in its
        // middle tone, clipped to the same inset, so that seams between its tones blend
        // with its own colour. The visible shapes tile the image, so the underpaints are
        // the shapes already made: one union and one inset per view in all.
        // A highlighted step's colours.
        let lit = |mi: usize, c: Rgba| if scene.highlight[mi] { tint(c) } else { c };
        let underpaint = if underpaints {
            // Opaque parts only: under a translucent one an underpaint would show.
            let opaque = &scene.opaque;
            let largest = model
                .instances
                .iter()
                .zip(opaque)
                .filter(|(_, &o)| o)
                .map(|(m, _)| m)
                .max_by(|a, b| a.region.area().total_cmp(&b.region.area()));
            let mut instances = Vec::new();
            for &mi in order {
                let m = &model.instances[mi];
                let present = tones[mi].iter().filter(|g| !g.is_empty()).count();
                if present > 1 && opaque[mi] {
                    let shapes: Shapes = tones[mi].iter().flatten().cloned().collect();
                    instances.push((mi, lit(mi, model.color(m, Tone::Mid)), shapes));
                }
            }
            let base = largest.map(|m| model.color(m, Tone::Mid));
            if base.is_some() {
                let all: Vec<Contour> = tones
                    .iter()
                    .enumerate()
                    .filter(|(mi, _)| opaque[*mi])
                    .flat_map(|(_, t)| t.iter().flatten().flatten().cloned())
                    .collect();
                // A tenth of a pixel is far below what the inset needs (it keeps the
                // underpaint half a pixel inside), and far coarser than the flattened
                // curves: the inset costs by the vertex.
                let union = simplified(&all.simplify_shape(FillRule::NonZero), 0.1 * px);
                // i_overlay's outline splits every self-crossing of the offset contours,
                // which grows far faster than linearly on unions of thousands of vertices
                // (31 s for one 64 px view of a fuzzed Twemoji with a 9,271-vertex union).
                // Above the cap the underpaint is the union itself: it then also covers the
                // silhouette's edge pixels, a faint darkening of the anti-aliased edge, not
                // a seam.
                let vertices: usize = union.iter().flatten().map(Vec::len).sum();
                let inset = if vertices > MAX_INSET_VERTICES {
                    union
                } else {
                    union.outline(&OutlineStyle::new(-inset))
                };
                (!inset.is_empty()).then_some(Underpaint {
                    inset,
                    base,
                    instances,
                })
            } else {
                None
            }
        } else {
            None
        };

        let mut groups = Vec::new();
        for &mi in order {
            let m = &model.instances[mi];
            if tones[mi].iter().all(|g| g.is_empty()) {
                continue;
            }
            let lit = |c: Rgba| lit(mi, c);
            let mut layers = Vec::new();
            // Darker tones first: they never overlap the others, this only settles which
            // side of a shared edge anti-aliasing favours.
            for tone in [Tone::Dark, Tone::Mid, Tone::Light, Tone::Fill] {
                let slot = Tone::ALL.iter().position(|t| *t == tone).unwrap_or(0);
                let shapes = std::mem::take(&mut tones[mi][slot]);
                if !shapes.is_empty() {
                    layers.push(Layer {
                        kind: LayerKind::Tone(tone),
                        color: lit(model.color(m, tone)),
                        shapes,
                    });
                }
            }
            for d in scene.decals.iter().filter(|d| d.instance == mi) {
                let host = &host_visible[mi];
                if host.is_empty() {
                    continue;
                }
                let clip: Vec<Contour> = host.iter().flatten().cloned().collect();
                let shapes = d
                    .contours
                    .overlay(&clip, OverlayRule::Intersect, FillRule::NonZero);
                if !shapes.is_empty() {
                    layers.push(Layer {
                        kind: LayerKind::Shading,
                        color: d.color,
                        shapes,
                    });
                }
            }
            groups.push(Group {
                instance: mi,
                layers,
            });
        }

        // Translucent parts over every opaque one: what shows through them must be drawn
        // first, and the back-to-front order by mean depth need not say so. (Opaque
        // parts' visible shapes do not overlap, so their order is free.)
        groups.sort_by_key(|g| !scene.opaque[g.instance]);

        // The clipart's style strokes over the fills, as it paints them (input view).
        let strokes: Vec<(Rgba, Shapes)> = scene.strokes.clone();

        // Outlines on top of every fill, as clipart draws its line layer: one stroke per
        // outline style, in the order the styles first appear back to front.
        let mut lines = Vec::new();
        let any_highlight = scene.highlight.iter().any(|&h| h);
        let any_outline = scene.outline.iter().any(Option::is_some);
        if any_outline || any_highlight {
            let stretches = visible_edges(scene);
            let mut segments: Vec<Vec<[[f64; 2]; 2]>> = vec![Vec::new(); n];
            for (e, st) in scene.edges.iter().zip(&stretches) {
                if scene.outline[e.instance].is_none() && !scene.highlight[e.instance] {
                    continue;
                }
                for s in st {
                    // The ends exactly: stretches that meet at a vertex join there.
                    let p = |t: f64| {
                        if t <= 0.0 {
                            [e.a[0], e.a[1]]
                        } else if t >= 1.0 {
                            [e.b[0], e.b[1]]
                        } else {
                            [
                                e.a[0] + t * (e.b[0] - e.a[0]),
                                e.a[1] + t * (e.b[1] - e.a[1]),
                            ]
                        }
                    };
                    segments[e.instance].push([p(s[0]), p(s[1])]);
                }
            }
            let mut styles: Vec<clipflip_clipart::StrokeStyle> = Vec::new();
            for &mi in order {
                if let Some(o) = scene.outline[mi] {
                    if !scene.highlight[mi] && !styles.contains(&o) {
                        styles.push(o);
                    }
                }
            }
            for (k, o) in styles.iter().enumerate() {
                let mut paths = Vec::new();
                for &mi in order {
                    if !scene.highlight[mi]
                        && scene.outline[mi] == Some(*o)
                        && !segments[mi].is_empty()
                    {
                        paths.push((mi, polylines(std::mem::take(&mut segments[mi]))));
                    }
                }
                lines.push(Lines {
                    id: if k == 0 {
                        "clipflip-outlines".to_string()
                    } else {
                        format!("clipflip-outlines-{}", k + 1)
                    },
                    color: o.color,
                    width: o.width,
                    paths,
                });
            }
            if any_highlight {
                let extent = vb.width().max(vb.height());
                let widest = scene.widest_outline();
                let mut paths = Vec::new();
                for &mi in order {
                    if scene.highlight[mi] && !segments[mi].is_empty() {
                        paths.push((mi, polylines(std::mem::take(&mut segments[mi]))));
                    }
                }
                lines.push(Lines {
                    id: "clipflip-highlight".to_string(),
                    color: HIGHLIGHT,
                    width: highlight_width(widest, extent),
                    paths,
                });
            }
        }
        Drawing {
            underpaint,
            groups,
            strokes,
            lines,
        }
    }
}

/// Joins segments that meet end to end (at exactly the same point) into polylines, so
/// that an outline strokes with a join at each vertex rather than two round caps: the
/// same shape, a fraction of the stroker's work and of the SVG's path data.
pub(crate) fn polylines(segments: Vec<[[f64; 2]; 2]>) -> Vec<Vec<[f64; 2]>> {
    use std::collections::HashMap;
    let key = |p: &[f64; 2]| point_key(*p);
    // Segments by each of their ends.
    let mut at: HashMap<PointKey, Vec<usize>> = HashMap::new();
    for (i, s) in segments.iter().enumerate() {
        for p in s {
            at.entry(key(p)).or_default().push(i);
        }
    }
    let mut used = vec![false; segments.len()];
    let mut out = Vec::new();
    // From `end`, the next unused segment there, oriented away from it.
    let next = |end: &[f64; 2], used: &mut [bool]| -> Option<[f64; 2]> {
        let list = at.get(&key(end))?;
        let &i = list.iter().find(|&&i| !used[i])?;
        used[i] = true;
        let [a, b] = segments[i];
        Some(if key(&a) == key(end) { b } else { a })
    };
    for i in 0..segments.len() {
        if used[i] {
            continue;
        }
        used[i] = true;
        let mut line = vec![segments[i][0], segments[i][1]];
        while let Some(p) = next(line.last().expect("two points"), &mut used) {
            line.push(p);
        }
        // Then backwards from the start, for a chain entered in its middle.
        let mut back = Vec::new();
        while let Some(p) = next(back.last().unwrap_or(&line[0]), &mut used) {
            back.push(p);
        }
        if !back.is_empty() {
            back.reverse();
            back.extend(line);
            line = back;
        }
        out.push(line);
    }
    out
}

/// The stroke width of step highlights: a little wider than the outlines, and visible
/// when the clipart has none.
pub(crate) fn highlight_width(outline: Option<f64>, extent: f64) -> f64 {
    let min = 0.008 * extent;
    outline.map_or(min, |w| (1.5 * w).max(min))
}

#[cfg(test)]
mod tests {
    use super::polylines;

    /// Segments that meet end to end become one polyline, whichever way each runs and
    /// wherever the walk starts; segments that do not meet stay apart; nothing is lost.
    #[test]
    fn segments_meeting_end_to_end_join() {
        let (a, b, c, d) = ([0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]);
        let far = [[5.0, 5.0], [6.0, 5.0]];
        // b→c first (the walk starts mid-chain), c→d reversed, then a→b, and one apart.
        let lines = polylines(vec![[b, c], [d, c], [a, b], far]);
        assert_eq!(lines.len(), 2, "{lines:?}");
        assert_eq!(lines[0], vec![a, b, c, d]);
        assert_eq!(lines[1], far.to_vec());
    }
}
