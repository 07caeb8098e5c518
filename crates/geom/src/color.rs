use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

/// A colour with straight (not premultiplied) alpha, 8 bits per channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Rgba {
    pub r: u8,
    pub g: u8,
    pub b: u8,
    pub a: u8,
}

impl Rgba {
    pub const BLACK: Rgba = Rgba::rgb(0, 0, 0);
    pub const WHITE: Rgba = Rgba::rgb(255, 255, 255);

    pub const fn rgb(r: u8, g: u8, b: u8) -> Rgba {
        Rgba { r, g, b, a: 255 }
    }

    pub const fn new(r: u8, g: u8, b: u8, a: u8) -> Rgba {
        Rgba { r, g, b, a }
    }

    /// Opacity in `[0, 1]`.
    pub fn opacity(self) -> f64 {
        f64::from(self.a) / 255.0
    }

    /// `#rrggbb`, the form SVG and CSS take everywhere (alpha is carried separately).
    pub fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }

    /// Scales the colour channels by `factor` (clamped), keeping alpha: the darker flat
    /// tones of faces turned away from the viewer.
    pub fn scaled(self, factor: f64) -> Rgba {
        let f = |c: u8| (f64::from(c) * factor).round().clamp(0.0, 255.0) as u8;
        Rgba::new(f(self.r), f(self.g), f(self.b), self.a)
    }
}

impl fmt::Display for Rgba {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.a == 255 {
            write!(f, "{}", self.hex())
        } else {
            write!(f, "{}{:02x}", self.hex(), self.a)
        }
    }
}

/// A colour string that is not `#rgb`, `#rrggbb` or `#rrggbbaa`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{0}` is not a colour of the form #rgb, #rrggbb or #rrggbbaa")]
pub struct ParseColorError(pub String);

impl FromStr for Rgba {
    type Err = ParseColorError;

    fn from_str(s: &str) -> Result<Rgba, ParseColorError> {
        let err = || ParseColorError(s.to_string());
        let hex = s.strip_prefix('#').ok_or_else(err)?;
        if !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
            return Err(err());
        }
        let nib = |i: usize| u8::from_str_radix(&hex[i..i + 1], 16).map(|v| v * 17);
        let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16);
        match hex.len() {
            3 => Ok(Rgba::rgb(
                nib(0).map_err(|_| err())?,
                nib(1).map_err(|_| err())?,
                nib(2).map_err(|_| err())?,
            )),
            6 | 8 => {
                let a = if hex.len() == 8 {
                    byte(6).map_err(|_| err())?
                } else {
                    255
                };
                Ok(Rgba::new(
                    byte(0).map_err(|_| err())?,
                    byte(2).map_err(|_| err())?,
                    byte(4).map_err(|_| err())?,
                    a,
                ))
            }
            _ => Err(err()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_prints_hex() {
        assert_eq!(
            "#A4523A".parse::<Rgba>().unwrap(),
            Rgba::rgb(0xa4, 0x52, 0x3a)
        );
        assert_eq!("#fff".parse::<Rgba>().unwrap(), Rgba::WHITE);
        assert_eq!(Rgba::rgb(0xa4, 0x52, 0x3a).to_string(), "#a4523a");
        assert_eq!(Rgba::new(1, 2, 3, 4).to_string(), "#01020304");
        assert!("red".parse::<Rgba>().is_err());
        assert!("#12345".parse::<Rgba>().is_err());
    }

    #[test]
    fn scaling_darkens_and_keeps_alpha() {
        let c = Rgba::new(200, 100, 50, 128).scaled(0.5);
        assert_eq!(c, Rgba::new(100, 50, 25, 128));
    }
}
