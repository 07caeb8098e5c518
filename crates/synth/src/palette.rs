//! Colours: the material slots a category grammar paints its parts with, and the
//! per-object palette that fills them, drawn from the flat palettes of real emoji sets
//! (Twemoji, OpenMoji) so generated clipart looks like the clipart the model will meet.

use clipflip_geom::{Rgba, Rng};

/// A colour slot of a part. The palette of each object decides the colour; parts of one
/// slot share it, as the parts of one material do in real clipart.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mat {
    /// The object's main colour (a car's body, a sofa's fabric).
    Main,
    /// A second colour, a darker or related tone of the main one (trim, a base).
    Second,
    /// A contrasting accent (a stripe, a button, a light).
    Accent,
    /// Near black: tyres, screens off, handles, legs of metal furniture.
    Dark,
    /// Light grey or off-white: rims, panels, appliances.
    Light,
    /// Glass: windows, screens on.
    Glass,
    /// Metal grey.
    Metal,
    /// Wood.
    Wood,
    /// A darker wood or the object's frame.
    WoodDark,
    /// Plain white (sheets, porcelain, paper).
    White,
    /// A fixed colour.
    Fixed(Rgba),
}

/// The colours of one object.
#[derive(Clone, Debug, PartialEq)]
pub struct Palette {
    pub main: Rgba,
    pub second: Rgba,
    pub accent: Rgba,
    pub dark: Rgba,
    pub light: Rgba,
    pub glass: Rgba,
    pub metal: Rgba,
    pub wood: Rgba,
    pub wood_dark: Rgba,
    pub white: Rgba,
}

/// The family of main colours a category is drawn in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Theme {
    /// Saturated colours: vehicles, toys, containers.
    Bright,
    /// Wood browns: furniture, boats, barns.
    Wood,
    /// Fabric: sofas, beds, armchairs (bright or muted).
    Fabric,
    /// White, grey or silver with a dark trim: appliances, bathroom.
    Appliance,
    /// Walls of buildings: cream, brick, stone.
    Building,
    /// Greys and blues: aircraft, tools, electronics.
    Metal,
}

const BRIGHT: [u32; 16] = [
    0xDD2E44, 0xEA5A47, 0x55ACEE, 0x3B88C3, 0x77B255, 0x5C9E31, 0xFFCC4D, 0xFCEA2B, 0xF4900C,
    0xE27022, 0x744EAA, 0x8967AA, 0x61B2E4, 0xB1CC33, 0xFFAC33, 0xF4ABBA,
];
const WOOD: [u32; 8] = [
    0xC1694F, 0xD99E82, 0xA57939, 0x8D6E63, 0xA0522D, 0x6D4C41, 0xBF6952, 0xD79E84,
];
const FABRIC: [u32; 12] = [
    0xDD2E44, 0x3B88C3, 0x55ACEE, 0x77B255, 0x744EAA, 0xF4900C, 0xC1694F, 0x99AAB5, 0xEA5A47,
    0x8967AA, 0x5C9E31, 0xD99E82,
];
const APPLIANCE: [u32; 8] = [
    0xE1E8ED, 0xCCD6DD, 0xF5F8FA, 0xD0CFCE, 0x99AAB5, 0xFFFFFF, 0x9B9B9A, 0xE6E7E8,
];
const BUILDING: [u32; 10] = [
    0xFFE8B6, 0xF4E6C8, 0xE1E8ED, 0xD99E82, 0xC1694F, 0xCCD6DD, 0xF1DCB9, 0xFFCC4D, 0xA0041E,
    0xEA5A47,
];
const METAL: [u32; 9] = [
    0x99AAB5, 0xCCD6DD, 0x8899A6, 0x66757F, 0x55ACEE, 0x3B88C3, 0xE1E8ED, 0x9B9B9A, 0x61B2E4,
];
const DARK: [u32; 5] = [0x292F33, 0x3F3F3F, 0x31373D, 0x14171A, 0x444444];
const LIGHT: [u32; 5] = [0xCCD6DD, 0xE1E8ED, 0xD0CFCE, 0xF5F8FA, 0xBDC7CE];
const GLASS: [u32; 6] = [0xBBDDF5, 0x92D3F5, 0x81D4FA, 0x88C9F9, 0xB3E5FC, 0x55ACEE];
const METALS: [u32; 5] = [0x99AAB5, 0x8899A6, 0x9B9B9A, 0x66757F, 0xB0BEC5];

fn hex(c: u32) -> Rgba {
    Rgba::rgb((c >> 16) as u8, (c >> 8) as u8, c as u8)
}

fn pick(rng: &mut Rng, list: &[u32]) -> Rgba {
    let c = hex(list[rng.below(list.len())]);
    jitter(rng, c)
}

/// A small random change of tone, so no two objects share exact colours.
fn jitter(rng: &mut Rng, c: Rgba) -> Rgba {
    let f = rng.range(0.92, 1.06);
    c.scaled(f)
}

/// Euclidean distance of two colours in RGB.
pub fn distance(a: Rgba, b: Rgba) -> f64 {
    let d = |x: u8, y: u8| f64::from(x) - f64::from(y);
    (d(a.r, b.r).powi(2) + d(a.g, b.g).powi(2) + d(a.b, b.b).powi(2)).sqrt()
}

/// `c` mixed towards `to` by `t` in `[0, 1]`.
pub fn mix(c: Rgba, to: Rgba, t: f64) -> Rgba {
    let m = |a: u8, b: u8| {
        (f64::from(a) + t * (f64::from(b) - f64::from(a)))
            .round()
            .clamp(0.0, 255.0) as u8
    };
    Rgba::new(m(c.r, to.r), m(c.g, to.g), m(c.b, to.b), c.a)
}

impl Palette {
    /// A random palette of the theme.
    pub fn random(rng: &mut Rng, theme: Theme) -> Palette {
        let main = match theme {
            Theme::Bright => pick(rng, &BRIGHT),
            Theme::Wood => pick(rng, &WOOD),
            Theme::Fabric => pick(rng, &FABRIC),
            Theme::Appliance => pick(rng, &APPLIANCE),
            Theme::Building => pick(rng, &BUILDING),
            Theme::Metal => pick(rng, &METAL),
        };
        // The second colour is a darker tone of the main one (trim, frame) or, in a third
        // of the objects, another colour of the theme.
        let second = if rng.unit() < 0.66 {
            main.scaled(rng.range(0.62, 0.82))
        } else {
            pick(rng, &BRIGHT)
        };
        let mut accent = pick(rng, &BRIGHT);
        let wood = pick(rng, &WOOD);
        // Glass and accents must read against the main colour (a blue car's windows are
        // lighter than its body).
        let mut glass = pick(rng, &GLASS);
        if distance(glass, main) < 60.0 {
            glass = mix(glass, Rgba::WHITE, 0.45);
        }
        if distance(accent, main) < 60.0 {
            accent = accent.scaled(0.7);
        }
        Palette {
            main,
            second,
            accent,
            dark: pick(rng, &DARK),
            light: pick(rng, &LIGHT),
            glass,
            metal: pick(rng, &METALS),
            wood,
            wood_dark: wood.scaled(rng.range(0.6, 0.8)),
            white: jitter(rng, Rgba::WHITE),
        }
    }

    pub fn color(&self, m: Mat) -> Rgba {
        match m {
            Mat::Main => self.main,
            Mat::Second => self.second,
            Mat::Accent => self.accent,
            Mat::Dark => self.dark,
            Mat::Light => self.light,
            Mat::Glass => self.glass,
            Mat::Metal => self.metal,
            Mat::Wood => self.wood,
            Mat::WoodDark => self.wood_dark,
            Mat::White => self.white,
            Mat::Fixed(c) => c,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn palettes_repeat_from_a_seed() {
        let a = Palette::random(&mut Rng::new(3), Theme::Wood);
        let b = Palette::random(&mut Rng::new(3), Theme::Wood);
        assert_eq!(a, b);
        assert_eq!(mix(Rgba::BLACK, Rgba::WHITE, 0.5), Rgba::rgb(128, 128, 128));
    }
}
