use clipflip_geom::Rgba;
use serde::{Deserialize, Serialize};

/// The flat tone of a face, as clipart shades a solid: the cap facing the input viewer
/// keeps the part's fill; faces turned away get one of three darker tones chosen by
/// their normal in the view frame, so that a wall keeps its tone from every camera.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Tone {
    /// The front cap: the clipart's fill, exactly.
    Fill,
    /// Walls facing up in the clipart (`v` is the larger component of the normal).
    Light,
    /// Walls facing left or right.
    Mid,
    /// Walls facing down, and the back cap.
    Dark,
}

impl Tone {
    pub const ALL: [Tone; 4] = [Tone::Fill, Tone::Light, Tone::Mid, Tone::Dark];

    /// The tone of a wall whose outward normal in the view frame is `(nu, nv, 0)`.
    pub fn of_wall(nu: f64, nv: f64) -> Tone {
        // Ties (a wall at exactly 45°) go to the lighter tone so that a rotated square
        // does not flicker between tones with rounding.
        if nv >= nu.abs() - 1e-9 {
            Tone::Light
        } else if nu.abs() > -nv + 1e-9 {
            Tone::Mid
        } else {
            Tone::Dark
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Tone::Fill => "fill",
            Tone::Light => "light",
            Tone::Mid => "mid",
            Tone::Dark => "dark",
        }
    }
}

/// How much darker each [`Tone`] is than the fill: colour channels are multiplied by the
/// factor ([`Rgba::scaled`]), alpha is kept.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tones {
    /// Default 0.85.
    pub light: f64,
    /// Default 0.70.
    pub mid: f64,
    /// Default 0.55.
    pub dark: f64,
}

impl Default for Tones {
    fn default() -> Tones {
        Tones {
            light: 0.85,
            mid: 0.70,
            dark: 0.55,
        }
    }
}

impl Tones {
    /// The colour of a face of `tone` on a part filled with `fill`.
    pub fn color(&self, fill: Rgba, tone: Tone) -> Rgba {
        match tone {
            Tone::Fill => fill,
            Tone::Light => fill.scaled(self.light),
            Tone::Mid => fill.scaled(self.mid),
            Tone::Dark => fill.scaled(self.dark),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walls_take_tones_by_normal() {
        assert_eq!(Tone::of_wall(0.0, 1.0), Tone::Light);
        assert_eq!(Tone::of_wall(1.0, 0.0), Tone::Mid);
        assert_eq!(Tone::of_wall(-1.0, 0.1), Tone::Mid);
        assert_eq!(Tone::of_wall(0.0, -1.0), Tone::Dark);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(Tone::of_wall(h, h), Tone::Light);
    }
}
