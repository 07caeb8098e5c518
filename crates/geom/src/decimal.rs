//! Decimal text for numbers in generated files (SVG path data, OBJ and PLY vertices):
//! formatting floats with `format!` is most of the cost of writing those files.

/// Writes numbers with at most `decimals` decimals, trailing zeros dropped (`1.5`, `2`,
/// `-0.25`; never `-0`).
///
/// Integer arithmetic for magnitudes below 10¹⁵ units of the last decimal, `format!`
/// above. The last digit may differ from `format!`'s exact decimal rounding by one unit
/// (the value is scaled in floating point before it is rounded).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Decimals {
    decimals: usize,
}

const POW10: [u64; 13] = [
    1,
    10,
    100,
    1_000,
    10_000,
    100_000,
    1_000_000,
    10_000_000,
    100_000_000,
    1_000_000_000,
    10_000_000_000,
    100_000_000_000,
    1_000_000_000_000,
];

impl Decimals {
    /// At most 12 decimals (more are clamped to 12).
    pub const fn new(decimals: usize) -> Decimals {
        Decimals {
            decimals: if decimals < 12 { decimals } else { 12 },
        }
    }

    pub fn decimals(&self) -> usize {
        self.decimals
    }

    /// Appends `v` to `out`. Not finite values are written as `format!` does.
    pub fn write(&self, out: &mut String, v: f64) {
        let mut buf = Vec::with_capacity(24);
        self.write_bytes(&mut buf, v);
        out.push_str(std::str::from_utf8(&buf).expect("ASCII"));
    }

    /// Appends `v` to `out` as ASCII bytes: for writers that put many numbers into one
    /// buffer and check it as UTF-8 once.
    pub fn write_bytes(&self, out: &mut Vec<u8>, v: f64) {
        let scale = POW10[self.decimals];
        let scaled = v.abs() * scale as f64 + 0.5;
        if scaled < 1e15 {
            let m = scaled as u64;
            if m == 0 {
                out.push(b'0');
                return;
            }
            if v < 0.0 {
                out.push(b'-');
            }
            let mut buf = [0u8; 24];
            let mut k = buf.len();
            let (mut int, mut frac) = (m / scale, m % scale);
            let mut digits = self.decimals;
            while digits > 0 && frac % 10 == 0 {
                frac /= 10;
                digits -= 1;
            }
            if digits > 0 {
                for _ in 0..digits {
                    k -= 1;
                    buf[k] = b'0' + (frac % 10) as u8;
                    frac /= 10;
                }
                k -= 1;
                buf[k] = b'.';
            }
            loop {
                k -= 1;
                buf[k] = b'0' + (int % 10) as u8;
                int /= 10;
                if int == 0 {
                    break;
                }
            }
            out.extend_from_slice(&buf[k..]);
            return;
        }
        let s = format!("{:.*}", self.decimals, v);
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.')
        } else {
            &s
        };
        out.extend_from_slice(if s == "-0" { "0" } else { s }.as_bytes());
    }
}

#[cfg(test)]
mod tests {
    use super::Decimals;

    /// The integer fast path writes what `format!` does, up to one unit of the last
    /// decimal where the two round a tie differently.
    #[test]
    fn numbers_are_written_like_format_does() {
        let reference = |decimals: usize, v: f64| {
            let s = format!("{:.*}", decimals, v);
            let s = if s.contains('.') {
                s.trim_end_matches('0').trim_end_matches('.').to_string()
            } else {
                s
            };
            if s == "-0" {
                "0".to_string()
            } else {
                s
            }
        };
        let mut x = 0x2545_f491_4f6c_dd1d_u64;
        for (decimals, extent) in [
            (4, 0.5),
            (6, 1.0),
            (3, 36.0),
            (2, 512.0),
            (6, 1e4),
            (0, 3e7),
        ] {
            let num = Decimals::new(decimals);
            for _ in 0..2000 {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                let v = ((x >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 4.0 * extent;
                for v in [v, v.round(), 0.0, -0.0, 1e-9, -1e-9, 1e17, -2.5e16] {
                    let mut out = String::new();
                    num.write(&mut out, v);
                    let want = reference(num.decimals(), v);
                    let unit = 0.1f64.powi(num.decimals() as i32);
                    let (a, b): (f64, f64) = (out.parse().unwrap(), want.parse().unwrap());
                    assert!((a - b).abs() <= 1.01 * unit, "{v}: {out} vs {want}");
                    assert!(!out.ends_with('.') && out != "-0", "{out}");
                    if out.contains('.') {
                        assert!(!out.ends_with('0'), "{out}");
                    }
                }
            }
        }
    }
}
