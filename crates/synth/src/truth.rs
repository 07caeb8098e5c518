//! The ground truth of a generated drawing: what each drawn element is and where its 3D
//! part lies along the view axis.

use serde::{Deserialize, Serialize};

use crate::camera::CameraSpec;

/// What a drawn element stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ElementRole {
    /// A 3D part (or several coinciding copies of one).
    Geometry,
    /// Drawn shading: a shadow band, a highlight, a glint, a reflection, a side tone.
    Shading,
}

/// The depth slab of one 3D instance, in the drawing's view frame (SVG user units, `w`
/// towards the viewer, the object's depth extent centred on `w = 0`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Slab {
    /// Centre along the view axis.
    pub z: f64,
    /// Thickness along the view axis.
    pub d: f64,
}

impl Slab {
    pub fn front(&self) -> f64 {
        self.z + self.d / 2.0
    }

    pub fn back(&self) -> f64 {
        self.z - self.d / 2.0
    }
}

/// One element of the drawing, in paint order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ElementTruth {
    /// Its index among the drawing's shape elements in paint order: the `element_index`
    /// the clipart parser gives the parts it makes of it.
    pub index: usize,
    /// The element's `id`, where the drawing writes ids.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub id: Option<String>,
    pub role: ElementRole,
    /// The 3D part (geometry) or the kind of shading (`shadow`, `highlight`, `glint`,
    /// `reflection`, `side`, `ground`).
    pub what: String,
    /// Geometry: the instances it stands for, front to back (more than one where copies
    /// of a part coincide in this view: a side-drawn car's wheel is two). Empty for
    /// shading.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub instances: Vec<Slab>,
    /// Geometry: whether the part is round across the view axis (a cylinder seen from
    /// the side, a ball), the profile truth.
    #[serde(default)]
    pub round: bool,
}

impl ElementTruth {
    pub fn copies(&self) -> usize {
        self.instances.len()
    }

    /// Front face of the front-most instance and back face of the back-most one.
    pub fn span(&self) -> Option<(f64, f64)> {
        if self.instances.is_empty() {
            return None;
        }
        let f = self
            .instances
            .iter()
            .map(Slab::front)
            .fold(f64::MIN, f64::max);
        let b = self
            .instances
            .iter()
            .map(Slab::back)
            .fold(f64::MAX, f64::min);
        Some((b, f))
    }
}

/// The truth of one drawing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Truth {
    pub category: String,
    pub group: String,
    /// The object's seed.
    pub seed: u64,
    pub camera: CameraSpec,
    /// The viewBox side (the drawing is square, `0 0 canvas canvas`).
    pub canvas: f64,
    /// The object's depth: the extent along the view axis of its main masses (drawn
    /// elements covering at least 5 % of the drawn area), SVG units. Details may stand
    /// out of it a little.
    pub depth: f64,
    /// Every shape element, in paint order.
    pub elements: Vec<ElementTruth>,
}
